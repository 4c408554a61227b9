//! Case builders that more than one validation or benchmark uses.

pub mod bare_plate;
pub mod grid2d;
pub mod settling_sphere;
