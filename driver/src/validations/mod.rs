//! Validation cases, one file per concern. Each file exports `VALIDATIONS`, and
//! `validate::all` lists them.

pub mod coupling;
pub mod dem;
pub mod heat;
pub mod flow;
pub mod drop3d;
pub mod bare_plate;
pub mod ib;
