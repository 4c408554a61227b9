//! Parameters of a validation: `slm-couple validate NAME --set KEY=VALUE ...` and
//! `--params`. Each validation that takes parameters declares its keys (default, unit,
//! kind); the values are checked here before anything runs, so a bad key or value is
//! exit 2 with the key named and the valid ones listed.

use crate::error::{CaseError, Failure};
use std::collections::BTreeMap;
use std::path::PathBuf;

/// What a value must be.
#[derive(Clone, Copy, Debug)]
pub enum Kind {
    /// A finite number > 0.
    Positive,
    /// A number in (0, 1].
    Fraction,
    /// A whole number >= 1.
    Count,
    /// One of the words.
    Choice(&'static [&'static str]),
}

/// One key of a validation.
#[derive(Clone, Copy, Debug)]
pub struct Param {
    pub key: &'static str,
    /// Default of the full form; `quick` the default of --quick where it differs. A default
    /// of "-" means "from another key" (for example rho_f from case).
    pub default: &'static str,
    pub quick: Option<&'static str>,
    pub unit: &'static str,
    pub kind: Kind,
    pub about: &'static str,
}

impl Param {
    pub const fn new(key: &'static str, default: &'static str, unit: &'static str, kind: Kind, about: &'static str) -> Param {
        Param { key, default, quick: None, unit, kind, about }
    }

    pub const fn quick(mut self, v: &'static str) -> Param {
        self.quick = Some(v);
        self
    }

    fn kind_text(&self) -> String {
        match self.kind {
            Kind::Positive => "number > 0".into(),
            Kind::Fraction => "number in (0, 1]".into(),
            Kind::Count => "whole number >= 1".into(),
            Kind::Choice(c) => format!("one of {}", c.join(", ")),
        }
    }

    /// `value` checked against the kind; the error says what was expected.
    fn check(&self, value: &str) -> Result<(), String> {
        let num = || value.parse::<f64>().ok().filter(|v| v.is_finite());
        let ok = match self.kind {
            Kind::Positive => num().is_some_and(|v| v > 0.0),
            Kind::Fraction => num().is_some_and(|v| v > 0.0 && v <= 1.0),
            Kind::Count => value.parse::<u64>().is_ok_and(|v| v >= 1),
            Kind::Choice(c) => c.contains(&value),
        };
        match (ok, self.kind) {
            (true, _) => Ok(()),
            (false, Kind::Choice(_)) => Err(format!("expected {}, got '{value}'", self.kind_text())),
            (false, _) => Err(format!("expected a {} (unit {}), got '{value}'", self.kind_text(), self.unit)),
        }
    }
}

/// The values a run uses: every key's default, with the `--set` ones over them.
#[derive(Clone, Debug)]
pub struct Values {
    pub validation: String,
    values: BTreeMap<&'static str, String>,
    set: Vec<&'static str>,
}

fn bad(validation: &str, key: &str, problem: String) -> Failure {
    Failure::Case(CaseError::Entry { file: PathBuf::from(format!("slm-couple validate {validation} --set")), entry: key.into(), problem })
}

impl Values {
    /// Parse `KEY=VALUE` words against `params`.
    pub fn parse(validation: &str, params: &'static [Param], sets: &[String], quick: bool) -> Result<Values, Failure> {
        let valid = || params.iter().map(|p| p.key).collect::<Vec<_>>().join(", ");
        let mut values = BTreeMap::new();
        for p in params {
            values.insert(p.key, if quick { p.quick.unwrap_or(p.default) } else { p.default }.to_string());
        }
        let mut set = Vec::new();
        for s in sets {
            let (k, v) = s.split_once('=').ok_or_else(|| bad(validation, s, format!("expected KEY=VALUE; the keys are {}", valid())))?;
            let (k, v) = (k.trim(), v.trim());
            let p = params.iter().find(|p| p.key == k).ok_or_else(|| bad(validation, k, format!("unknown key; the keys of {validation} are {}", valid())))?;
            p.check(v).map_err(|e| bad(validation, k, e))?;
            if set.contains(&p.key) {
                return Err(bad(validation, k, "set twice".into()));
            }
            values.insert(p.key, v.to_string());
            set.push(p.key);
        }
        Ok(Values { validation: validation.into(), values, set })
    }

    /// Every key at its default.
    pub fn defaults(validation: &str, params: &'static [Param], quick: bool) -> Values {
        Values::parse(validation, params, &[], quick).expect("defaults are valid")
    }

    pub fn text(&self, key: &str) -> &str {
        self.values.get(key).map(String::as_str).unwrap_or_else(|| panic!("{}: no key {key}", self.validation))
    }

    /// A number; a default of "-" is NaN (the validation derives it).
    pub fn num(&self, key: &str) -> f64 {
        self.text(key).parse().unwrap_or(f64::NAN)
    }

    pub fn count(&self, key: &str) -> usize {
        self.text(key).parse().unwrap_or(0)
    }

    /// Whether the user set the key.
    pub fn is_set(&self, key: &str) -> bool {
        self.set.contains(&key)
    }

    /// A number from --set, else `derived`.
    pub fn num_or(&self, key: &str, derived: f64) -> f64 {
        if self.is_set(key) || self.text(key) != "-" {
            self.num(key)
        } else {
            derived
        }
    }

    /// "key=value ..." of the set keys (for the figure lines), empty without any.
    pub fn set_text(&self) -> String {
        self.set.iter().map(|k| format!("{k}={}", self.values[k])).collect::<Vec<_>>().join(" ")
    }

    /// An error for a combination the kinds cannot catch (exit 2, the key named).
    pub fn refuse(&self, key: &str, problem: impl Into<String>) -> Failure {
        bad(&self.validation, key, problem.into())
    }
}

/// The `--params` listing.
pub fn listing(validation: &str, params: &[Param]) -> String {
    let mut s = format!("{validation}: key, default (--quick default), unit, what\n");
    for p in params {
        let d = match p.quick {
            Some(q) if q != p.default => format!("{} (quick {q})", p.default),
            _ if p.default == "-" => "(derived)".to_string(),
            _ => p.default.to_string(),
        };
        s += &format!("  {:<13} {:<22} {:<10} {} [{}]\n", p.key, d, p.unit, p.about, p.kind_text());
    }
    s
}

/// One row of an accuracy-cost table: a mesh, its cells, the errors of its figures (%),
/// and its wall time.
pub struct CostRow {
    pub mesh: String,
    pub cells: usize,
    pub errors: Vec<(String, f64)>,
    pub wall: f64,
}

/// The accuracy-cost table of a validation that runs more than one mesh, as markdown rows
/// (docs/validate-params.md gathers them).
pub fn print_cost_table(validation: &str, rows: &[CostRow]) {
    if rows.len() < 2 {
        return;
    }
    let names: Vec<&str> = rows[0].errors.iter().map(|e| e.0.as_str()).collect();
    println!("{validation} accuracy-cost table:");
    println!("| mesh | cells | {} | wall (s) |", names.iter().map(|n| format!("{n} error (%)")).collect::<Vec<_>>().join(" | "));
    println!("|{}", " --- |".repeat(names.len() + 3));
    for r in rows {
        println!("| {} | {} | {} | {:.1} |", r.mesh, r.cells, r.errors.iter().map(|e| format!("{:.2}", e.1)).collect::<Vec<_>>().join(" | "), r.wall);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const P: &[Param] = &[
        Param::new("power", "200", "W", Kind::Positive, "laser power").quick("150"),
        Param::new("eta", "0.35", "1", Kind::Fraction, "absorptivity"),
        Param::new("cells", "160", "1", Kind::Count, "cells"),
        Param::new("mesh", "graded", "", Kind::Choice(&["uniform", "graded"]), "mesh"),
        Param::new("rho", "-", "kg/m^3", Kind::Positive, "density"),
    ];

    #[test]
    fn defaults_and_sets() {
        let v = Values::parse("x", P, &["power=300".into(), "mesh=uniform".into()], true).unwrap();
        assert_eq!(v.num("power"), 300.0);
        assert_eq!(v.text("mesh"), "uniform");
        assert_eq!(Values::defaults("x", P, true).num("power"), 150.0);
        assert_eq!(Values::defaults("x", P, false).num("power"), 200.0);
        assert!(v.is_set("power") && !v.is_set("eta"));
        assert_eq!(v.num_or("rho", 970.0), 970.0);
        assert_eq!(v.set_text(), "power=300 mesh=uniform");
    }

    #[test]
    fn bad_input_names_the_key() {
        for (s, want) in [
            ("powr=3", "unknown key"),
            ("power=abc", "expected a number > 0"),
            ("power=-1", "expected a number > 0"),
            ("eta=1.5", "(0, 1]"),
            ("cells=2.5", "whole number"),
            ("mesh=coarse", "one of uniform, graded"),
            ("power", "KEY=VALUE"),
        ] {
            let e = Values::parse("x", P, &[s.into()], false).unwrap_err();
            assert_eq!(e.code(), 2);
            let m = e.to_string();
            assert!(m.contains(want), "{s}: {m}");
            assert!(m.contains("--set"), "{m}");
        }
        let m = Values::parse("x", P, &["powr=3".into()], false).unwrap_err().to_string();
        assert!(m.contains("power, eta, cells, mesh, rho"), "{m}");
    }
}
