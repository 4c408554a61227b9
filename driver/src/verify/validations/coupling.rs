//! Validations of the coupling between slmFoam and slm-dem: the painting of particles into
//! the mesh here; the immersed boundary (forces, heating, melting) in coupling/ib.rs.

pub mod contact;
pub mod ib;
pub mod small_particle;

use crate::error::Failure;
use crate::verify::harness::{self, Figure, Scratch};
use crate::verify::validations::Validation;
use std::time::Instant;

pub const VALIDATIONS: &[Validation] = &[Validation {
    name: "particle-cells",
    about: "particles from LIGGGHTS painted in slmFoam: cells covered per particle against an independent count from OpenFOAM's cell centres",
    run: particle_cells,
}];

/// Real particle data goes from LIGGGHTS into slmFoam and a real number comes back: the
/// number of cells whose centre lies inside each particle, at the particles' positions after
/// they have fallen for the whole run. The reference counts the same from the cell centres
/// that OpenFOAM's postProcess writes, so no number is shared between the two sides.
fn particle_cells(_quick: bool) -> Result<Vec<Figure>, Failure> {
    let t0 = Instant::now();
    let s = Scratch::of("fallingParticles")?;
    let (summary, _) = harness::run_case(&s.case, &[])?;
    let centres = harness::fields::cell_centres(&s.case.join("CFD"))?;
    let parts = summary["last_exchange"]["particles"].as_array().ok_or_else(|| Failure::output(&s.case.join("summary.json"), "no last_exchange"))?;
    let (mut got, mut want, mut vol, mut vol_ref) = (0i64, 0i64, 0.0, 0.0);
    for p in parts {
        let x: Vec<f64> = p["x"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
        let r = p["radius"].as_f64().unwrap();
        got += p["n_cells"].as_i64().unwrap();
        vol += p["solid_volume"].as_f64().unwrap();
        vol_ref += 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
        want += centres.iter().filter(|c| (c[0] - x[0]).powi(2) + (c[1] - x[1]).powi(2) + (c[2] - x[2]).powi(2) < r * r).count() as i64;
    }
    let wall = t0.elapsed().as_secs_f64();
    Ok(vec![
        Figure {
            name: "particle-cells".into(),
            metric: format!("cells_covered({} particles)", parts.len()),
            value: got as f64,
            reference: want as f64,
            tolerance_pct: 0.0,
            wall,
        },
        Figure {
            name: "particle-cells".into(),
            metric: "painted_solid_volume".into(),
            value: vol,
            reference: vol_ref,
            // Painting by cell centres at 2-4 cells per radius: the volume error of a
            // staircase sphere is of order 3 dx / r; sub-cell painting does far better.
            tolerance_pct: 25.0,
            wall,
        },
    ])
}
