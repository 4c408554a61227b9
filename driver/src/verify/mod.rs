//! `slm-couple validate` and `slm-couple bench`: validations (figures against references
//! from outside the code) and benchmarks, each importing only the harness.

pub mod benches;
pub mod harness;
pub mod validations;
