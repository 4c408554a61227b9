//! `slm-couple bench`: benchmarks that print `NAME FIGURE value unit`, with ratios
//! measured side by side in one run where two things are compared. Each file imports only
//! the harness (crate::verify::harness) and exports `BENCHES`.

pub mod dem;
pub mod exchange;
pub mod flow;
pub mod heat;
pub mod ib;
pub mod scaling;

use crate::error::Failure;

#[derive(Clone, Copy)]
pub struct Bench {
    pub name: &'static str,
    pub about: &'static str,
    pub run: fn() -> Result<Vec<(String, f64, String)>, Failure>,
}

/// Every benchmark, in the order `bench` runs and lists them.
pub fn all() -> Vec<Bench> {
    let mut v = Vec::new();
    v.extend_from_slice(exchange::BENCHES);
    v.extend_from_slice(dem::BENCHES);
    v.extend_from_slice(heat::BENCHES);
    v.extend_from_slice(flow::BENCHES);
    v.extend_from_slice(ib::BENCHES);
    v.extend_from_slice(scaling::BENCHES);
    v
}

pub fn list() {
    for b in all() {
        println!("{:<20} {}", b.name, b.about);
    }
}

pub fn run(names: &[String]) -> Result<(), Failure> {
    for n in names {
        if !all().iter().any(|b| b.name == n) {
            return Err(Failure::Unknown { what: "benchmark", name: n.clone(), command: "bench" });
        }
    }
    for b in all().iter().filter(|b| names.is_empty() || names.iter().any(|n| n == b.name)) {
        for (fig, v, unit) in (b.run)()? {
            println!("{} {} {} {}", b.name, fig, v, unit);
        }
    }
    Ok(())
}
