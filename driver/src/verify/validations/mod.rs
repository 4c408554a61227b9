//! `slm-couple validate`: validation cases with references from outside the code
//! (analytic solutions, experiments), one line per figure. Grouped by subject; each file
//! imports only the harness (crate::verify::harness) and exports `VALIDATIONS`.

pub mod coupling;
pub mod dem;
pub mod experiment;
pub mod flow;
pub mod heat;

use crate::error::{CaseError, Failure};
use crate::verify::harness::params::{listing, Param, Values};
use crate::verify::harness::Figure;

#[derive(Clone, Copy)]
pub struct Validation {
    pub name: &'static str,
    pub about: &'static str,
    pub run: fn(quick: bool) -> Result<Vec<Figure>, Failure>,
}

/// A validation that takes parameters (`validate NAME --set KEY=VALUE`, `--params`): its
/// keys, and its run on a set of values (its `Validation::run` is this at the defaults).
#[derive(Clone, Copy)]
pub struct Parameterised {
    pub name: &'static str,
    pub params: &'static [Param],
    pub run: fn(quick: bool, values: &Values) -> Result<Vec<Figure>, Failure>,
}

/// Every validation that takes parameters.
pub fn parameterised() -> Vec<Parameterised> {
    let mut v = Vec::new();
    v.extend_from_slice(heat::PARAMETERISED);
    v.extend_from_slice(flow::PARAMETERISED);
    v.extend_from_slice(flow::drop3d::PARAMETERISED);
    v.extend_from_slice(coupling::ib::PARAMETERISED);
    v.extend_from_slice(coupling::contact::PARAMETERISED);
    v.extend_from_slice(experiment::am_bench::PARAMETERISED);
    v.extend_from_slice(experiment::paper_track::PARAMETERISED);
    v
}

/// Every validation, in the order `validate` runs and lists them.
pub fn all() -> Vec<Validation> {
    let mut v = Vec::new();
    v.extend_from_slice(coupling::VALIDATIONS);
    v.extend_from_slice(dem::VALIDATIONS);
    v.extend_from_slice(heat::VALIDATIONS);
    v.extend_from_slice(flow::VALIDATIONS);
    v.extend_from_slice(flow::drop3d::VALIDATIONS);
    v.extend_from_slice(flow::bare_plate::VALIDATIONS);
    v.extend_from_slice(coupling::ib::VALIDATIONS);
    v.extend_from_slice(coupling::small_particle::VALIDATIONS);
    v.extend_from_slice(coupling::contact::VALIDATIONS);
    v.extend_from_slice(experiment::VALIDATIONS);
    v.extend_from_slice(experiment::paper_track::VALIDATIONS);
    v.extend_from_slice(experiment::am_bench::VALIDATIONS);
    v.extend_from_slice(experiment::paper_trends::VALIDATIONS);
    v
}

pub fn list() {
    let p = parameterised();
    for v in all() {
        let tag = if p.iter().any(|q| q.name == v.name) { " (takes --set; see --params)" } else { "" };
        println!("{:<20} {}{tag}", v.name, v.about);
    }
}

/// `validate NAME... --params`: each one's keys, defaults and units.
pub fn params(names: &[String]) -> Result<(), Failure> {
    check_names(names)?;
    let p = parameterised();
    let names: Vec<String> = if names.is_empty() { p.iter().map(|q| q.name.to_string()).collect() } else { names.to_vec() };
    for n in &names {
        match p.iter().find(|q| q.name == n) {
            Some(q) => print!("{}", listing(q.name, q.params)),
            None => println!("{n}: takes no parameters"),
        }
    }
    Ok(())
}

fn check_names(names: &[String]) -> Result<(), Failure> {
    for n in names {
        if !all().iter().any(|v| v.name == n) {
            return Err(Failure::Unknown { what: "validation", name: n.clone(), command: "validate" });
        }
    }
    Ok(())
}

pub fn run(names: &[String], quick: bool, sets: &[String]) -> Result<(), Failure> {
    check_names(names)?;
    // --set: one validation that takes parameters, every value checked before it runs
    let with: Option<(Parameterised, Values)> = if sets.is_empty() {
        None
    } else {
        let bad = |problem: String| Failure::Case(CaseError::Entry { file: "slm-couple validate".into(), entry: "--set".into(), problem });
        let [n] = names else {
            return Err(bad(format!("--set needs exactly one validation name, got {}", names.len())));
        };
        let p = parameterised().into_iter().find(|q| q.name == n).ok_or_else(|| {
            bad(format!("validation {n} takes no parameters; these do: {}", parameterised().iter().map(|q| q.name).collect::<Vec<_>>().join(", ")))
        })?;
        let v = Values::parse(p.name, p.params, sets, quick)?;
        Some((p, v))
    };
    let mut failed = Vec::new();
    let mut record = |figs: Vec<Figure>| {
        for f in figs {
            println!("{}", f.line());
            if !f.pass() {
                failed.push((f.name.clone(), f.metric.clone()));
            }
        }
    };
    if let Some((p, v)) = with {
        println!("{} parameters: {}", p.name, v.set_text());
        record((p.run)(quick, &v)?);
    } else {
        for v in all().iter().filter(|v| names.is_empty() || names.iter().any(|n| n == v.name)) {
            record((v.run)(quick)?);
        }
    }
    if failed.is_empty() {
        Ok(())
    } else {
        Err(Failure::OutsideTolerance { figures: failed })
    }
}
