//! `slm-couple bench`: benchmarks that print `NAME FIGURE value unit`, with ratios
//! measured side by side in one run where two things are compared.

use crate::error::Failure;

pub struct Bench {
    pub name: &'static str,
    pub about: &'static str,
    pub run: fn() -> Result<Vec<(String, f64, String)>, Failure>,
}

pub const BENCHES: &[Bench] = &[];

pub fn list() {
    for b in BENCHES {
        println!("{:<20} {}", b.name, b.about);
    }
}

pub fn run(names: &[String]) -> Result<(), Failure> {
    for n in names {
        if !BENCHES.iter().any(|b| b.name == n) {
            return Err(Failure::Case(crate::error::CaseError::Results(format!(
                "unknown benchmark '{n}'; `slm-couple bench --list` names them"
            ))));
        }
    }
    for b in BENCHES.iter().filter(|b| names.is_empty() || names.iter().any(|n| n == b.name)) {
        for (fig, v, unit) in (b.run)()? {
            println!("{} {} {} {}", b.name, fig, v, unit);
        }
    }
    Ok(())
}
