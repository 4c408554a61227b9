//! What the heat costs: slmFoam's cost per cell per step for the conduction-only scene
//! (tutorials/validation/energy: Ti-6Al-4V under a defocused laser, every thermal term on,
//! flow off) against the same mesh with the flow on, and what each thermal term costs (the
//! scene with that term off), measured side by side in one run.
//!
//! Cost per cell per step = (wall(N2 steps) - wall(N1 steps)) / ((N2 - N1) cells): start-up
//! (mesh, fields, column structure) cancels.

use crate::error::Failure;
use crate::verify::benches::Bench;
use crate::verify::harness::foam::{prepare, run_slm_foam, set};
use crate::verify::harness::Scratch;

pub const BENCHES: &[Bench] = &[Bench {
    name: "heat",
    about: "slmFoam cost per cell per step: conduction-only scene vs flow on (same mesh), and each thermal term on vs off",
    run: heat,
}];

const DT: f64 = 2e-5;

/// Wall seconds of n steps of the energy scene with the given slmProperties edits.
fn wall(edits: &[(&str, &str)], n: usize) -> Result<f64, Failure> {
    let s = Scratch::of("validation/energy")?;
    let c = &s.case;
    set(c, "system/controlDict", "endTime", &format!("{:e}", DT * n as f64))?;
    set(c, "system/controlDict", "writeInterval", "1")?;
    for (e, v) in edits {
        set(c, "constant/slmProperties", e, v)?;
    }
    if edits.iter().any(|(e, v)| *e == "physics/flow" && *v == "on") {
        // the advected energy equation is not symmetric
        set(c, "system/fvSolution", "solvers/T", "{ solver PBiCGStab; preconditioner DILU; tolerance 1e-13; relTol 0; }")?;
    }
    prepare(c, 1)?;
    Ok(run_slm_foam(c, 1, &[])?.1)
}

fn per_cell_step(edits: &[(&str, &str)]) -> Result<f64, Failure> {
    let (n1, n2) = (5, 45);
    let cells = 8000.0;
    // best of two: the machine's noise is one-sided
    let w1 = wall(edits, n1)?.min(wall(edits, n1)?);
    let w2 = wall(edits, n2)?.min(wall(edits, n2)?);
    Ok((w2 - w1) / ((n2 - n1) as f64 * cells))
}

fn heat() -> Result<Vec<(String, f64, String)>, Failure> {
    let mut out = Vec::new();
    let base = per_cell_step(&[])?;
    out.push(("conduction_only_per_cell_step".to_string(), base * 1e6, "us".to_string()));
    // flow on: the same scene with momentum, pressure and VoF (surface tension and
    // buoyancy off, as in the scene); a failure of the flow is reported, not hidden
    match per_cell_step(&[("physics/flow", "on")]) {
        Ok(flow) => {
            out.push(("flow_on_per_cell_step".to_string(), flow * 1e6, "us".to_string()));
            out.push(("flow_on_over_conduction_only".to_string(), flow / base, "ratio".to_string()));
        }
        Err(e) => {
            let first = e.to_string().lines().find(|l| l.contains("FATAL") || l.contains("Operator")).unwrap_or("").to_string();
            eprintln!("heat: the flow-on scene failed: {first}");
            out.push(("flow_on_per_cell_step".to_string(), f64::NAN, format!("us (flow-on run failed: {})", first.trim())));
        }
    }
    for term in ["evaporation", "radiation", "convection", "latentHeat", "attenuation"] {
        let off = per_cell_step(&[(&format!("physics/{term}"), "off")])?;
        out.push((format!("{term}_off_per_cell_step"), off * 1e6, "us".to_string()));
        out.push((format!("{term}_cost_share"), (base - off) / base, "fraction of the scene".to_string()));
    }
    // no laser at all (the laser and its column sums): attenuation must go with it
    let off = per_cell_step(&[("physics/laser", "off"), ("physics/attenuation", "off")])?;
    out.push(("laser_off_per_cell_step".to_string(), off * 1e6, "us".to_string()));
    out.push(("laser_cost_share".to_string(), (base - off) / base, "fraction of the scene".to_string()));
    Ok(out)
}
