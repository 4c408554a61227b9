//! `slm-couple validate`: validation cases with references from outside the code
//! (analytic solutions, experiments), one line per figure. Grouped by subject; each file
//! imports only the harness (crate::verify::harness) and exports `VALIDATIONS`.

pub mod coupling;
pub mod dem;
pub mod experiment;
pub mod flow;
pub mod heat;

use crate::error::Failure;
use crate::verify::harness::Figure;

#[derive(Clone, Copy)]
pub struct Validation {
    pub name: &'static str,
    pub about: &'static str,
    pub run: fn(quick: bool) -> Result<Vec<Figure>, Failure>,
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
    v
}

pub fn list() {
    for v in all() {
        println!("{:<20} {}", v.name, v.about);
    }
}

pub fn run(names: &[String], quick: bool) -> Result<(), Failure> {
    for n in names {
        if !all().iter().any(|v| v.name == n) {
            return Err(Failure::Unknown { what: "validation", name: n.clone(), command: "validate" });
        }
    }
    let mut failed = Vec::new();
    for v in all().iter().filter(|v| names.is_empty() || names.iter().any(|n| n == v.name)) {
        for f in (v.run)(quick)? {
            println!("{}", f.line());
            if !f.pass() {
                failed.push((f.name.clone(), f.metric.clone()));
            }
        }
    }
    if failed.is_empty() {
        Ok(())
    } else {
        Err(Failure::OutsideTolerance { figures: failed })
    }
}

