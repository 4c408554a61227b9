//! Benchmarks, one file per concern. Each file exports `BENCHES`, and `bench::all` lists them.

pub mod exchange;
pub mod dem;
pub mod heat;
pub mod flow;
pub mod ib;
