//! `slm-couple validate`: validation cases with references from outside the code
//! (analytic solutions, experiments), one line per figure.

use crate::error::Failure;
use crate::harness::Figure;

#[derive(Clone, Copy)]
pub struct Validation {
    pub name: &'static str,
    pub about: &'static str,
    pub run: fn(quick: bool) -> Result<Vec<Figure>, Failure>,
}

/// Every validation; each issue's validations live in their own file under validations/.
pub fn all() -> Vec<Validation> {
    let mut v = Vec::new();
    v.extend_from_slice(crate::validations::coupling::VALIDATIONS);
    v.extend_from_slice(crate::validations::dem::VALIDATIONS);
    v.extend_from_slice(crate::validations::heat::VALIDATIONS);
    v.extend_from_slice(crate::validations::flow::VALIDATIONS);
    v.extend_from_slice(crate::validations::drop3d::VALIDATIONS);
    v.extend_from_slice(crate::validations::bare_plate::VALIDATIONS);
    v.extend_from_slice(crate::validations::ib::VALIDATIONS);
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
            return Err(Failure::Case(crate::error::CaseError::Results(format!(
                "unknown validation '{n}'; `slm-couple validate --list` names them"
            ))));
        }
    }
    let mut failed = Vec::new();
    for v in all().iter().filter(|v| names.is_empty() || names.iter().any(|n| n == v.name)) {
        for f in (v.run)(quick)? {
            println!("{}", f.line());
            if !f.pass() {
                failed.push(format!("{} {}", f.name, f.metric));
            }
        }
    }
    if failed.is_empty() {
        Ok(())
    } else {
        Err(Failure::Validation(format!("outside tolerance: {}", failed.join(", "))))
    }
}

