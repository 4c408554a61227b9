//! The cost of slmFoam's melt flow: slmFoam with every new term off against
//! Debian's own interIsoFoam on the same case and settings, side by side in one run; every
//! term on; the hard cases against the plain ones. Time per step from the solvers' own
//! ExecutionTime over a fixed number of fixed-size steps (2D drop, 64 x 64 cells).

use crate::env::Environment;
use crate::error::Failure;
use crate::verify::benches::Bench;
use crate::verify::harness::cases::grid2d::{drop_case, layer_case, Grid};
use crate::verify::harness::foam::set;
use crate::verify::harness::logs::flow_lines;
use std::path::Path;

pub const BENCHES: &[Bench] = &[Bench {
    name: "flow",
    about: "slmFoam (new terms off) vs /usr/bin/interIsoFoam per step; every term on; mu_s/mu_l 1e4 and rho 4420:1 vs plain",
    run: flow,
}];

const STEPS: usize = 200;

/// Run `exe` in the case; (CPU seconds per step from ExecutionTime, steps).
fn per_step(exe: &Path, case: &Path) -> Result<(f64, usize), Failure> {
    let env = Environment::discover();
    let out = crate::children::output(&mut env.foam_command(exe, case))?;
    let log = String::from_utf8_lossy(&out.stdout).to_string();
    std::fs::write(case.join(format!("log.{}", exe.file_name().unwrap().to_string_lossy())), &log)?;
    if !out.status.success() {
        return Err(Failure::program(
            exe.display().to_string(),
            case,
            out.status,
            log.lines().rev().take(15).collect::<Vec<_>>().into_iter().rev().collect::<Vec<_>>().join("\n"),
        ));
    }
    let steps = log.lines().filter(|l| l.starts_with("Time = ")).count();
    let exec: f64 = log
        .lines()
        .filter_map(|l| l.strip_prefix("ExecutionTime = "))
        .last()
        .and_then(|l| l.split_whitespace().next()?.parse().ok())
        .ok_or_else(|| Failure::output(&case.join(format!("log.{}", exe.file_name().unwrap().to_string_lossy())), "no ExecutionTime"))?;
    Ok((exec / steps.max(1) as f64, steps))
}

fn fixed_steps(case: &Path, dt: f64) -> Result<(), Failure> {
    set(case, "system/controlDict", "adjustTimeStep", "no")?;
    set(case, "system/controlDict", "deltaT", &format!("{dt:e}"))?;
    set(case, "system/controlDict", "endTime", &format!("{:e}", dt * STEPS as f64))?;
    set(case, "system/controlDict", "writeInterval", &format!("{:e}", dt * STEPS as f64))?;
    Ok(())
}

fn flow() -> Result<Vec<(String, f64, String)>, Failure> {
    let env = Environment::discover();
    let slm = env.slm_foam.clone().ok_or_else(|| Failure::Environment("slmFoam not built".into()))?;
    let iso = Path::new("/usr/bin/interIsoFoam");
    let grid = Grid { nx: 64, ny: 64, d: 15.625e-6 };
    let mut out = Vec::new();

    // Side by side: the same drop case, CSF surface tension of interfaceProperties in
    // interIsoFoam; in slmFoam the same CSF (curvatureSmoothing 0,
    // curvatureWeighting off) and every other term off. The drop case's own curvature is
    // the height function's: its cost per step against the smoothed one is the last pair.
    let (mut t_iso, mut t_off, mut t_on) = (f64::INFINITY, f64::INFINITY, f64::INFINITY);
    let (mut t_smooth, mut t_heights) = (f64::INFINITY, f64::INFINITY);
    for _round in 0..2 {
        let a = drop_case("oscillatingDrop", grid, 0.3e-3, 0.05)?;
        fixed_steps(&a.case, 1e-6)?;
        set(&a.case, "constant/slmProperties", "flow.curvatureSmoothing", "0")?;
        set(&a.case, "constant/slmProperties", "flow.curvatureWeighting", "off")?;
        set(&a.case, "constant/slmProperties", "flow.curvature", "smoothedAlpha")?;
        t_iso = t_iso.min(per_step(iso, &a.case)?.0);
        let b = drop_case("oscillatingDrop", grid, 0.3e-3, 0.05)?;
        fixed_steps(&b.case, 1e-6)?;
        set(&b.case, "constant/slmProperties", "flow.curvatureSmoothing", "0")?;
        set(&b.case, "constant/slmProperties", "flow.curvatureWeighting", "off")?;
        set(&b.case, "constant/slmProperties", "flow.curvature", "smoothedAlpha")?;
        t_off = t_off.min(per_step(&slm, &b.case)?.0);
        // every term on: T imposed 1850 .. 2150 K across the drop region
        let c = drop_case("oscillatingDrop", grid, 0.3e-3, 0.05)?;
        fixed_steps(&c.case, 1e-6)?;
        std::fs::write(c.case.join("0/T"), std::fs::read_to_string(crate::verify::harness::tutorials()?.join("validation/marangoniLayer/0.orig/T"))?)?;
        let tv: Vec<f64> = (0..grid.nx * grid.ny).map(|i| 1850.0 + 300.0 * ((i % grid.nx) as f64 / grid.nx as f64)).collect();
        crate::verify::harness::fields::write_field(&c.case, "T", &tv)?;
        for (e, v) in [
            ("physics.buoyancy", "on"),
            ("physics.marangoni", "on"),
            ("physics.recoil", "on"),
            ("physics.darcy", "on"),
            ("flow.curvature", "smoothedAlpha"),
            ("flow.curvatureSmoothing", "2"),
            ("flow.dSigmadT", "-2.6e-4"),
            ("flow.Tsolidus", "1878"),
            ("flow.Tliquidus", "1923"),
            ("flow.Kc", "1e8"),
            ("flow.Ck", "1e-3"),
            ("flow.muSolidus", "1.41"),
            ("flow.muLiquidus", "0.005"),
            ("flow.Lv", "4.7e6"),
            ("flow.molarMass", "0.0446"),
            ("flow.Tboil", "3133"),
            ("flow.p0", "101000"),
        ] {
            set(&c.case, "constant/slmProperties", e, v)?;
        }
        set(&c.case, "constant/g", "value", "(0 -9.81 0)")?;
        t_on = t_on.min(per_step(&slm, &c.case)?.0);
        // what the convergent curvature costs per step (the whole run also takes about
        // twice the steps: its capillary step is 0.5 x Brackbill's, docs/flow.md)
        for (curvature, t) in [("smoothedAlpha", &mut t_smooth), ("heightFunction", &mut t_heights)] {
            let d = drop_case("oscillatingDrop", grid, 0.3e-3, 0.05)?;
            fixed_steps(&d.case, 1e-6)?;
            set(&d.case, "constant/slmProperties", "flow.curvature", curvature)?;
            *t = t.min(per_step(&slm, &d.case)?.0);
        }
    }
    out.push(("interIsoFoam_per_step".into(), t_iso, "s".into()));
    out.push(("slmFoam_terms_off_per_step".into(), t_off, "s".into()));
    out.push(("slmFoam_terms_off_over_interIsoFoam".into(), t_off / t_iso, "ratio (target <= 1.10)".into()));
    out.push(("slmFoam_all_terms_on_per_step".into(), t_on, "s".into()));
    out.push(("slmFoam_all_terms_on_over_terms_off".into(), t_on / t_off, "ratio".into()));
    out.push(("slmFoam_smoothed_curvature_per_step".into(), t_smooth, "s".into()));
    out.push(("slmFoam_height_function_per_step".into(), t_heights, "s".into()));
    out.push(("height_function_over_smoothed_per_step".into(), t_heights / t_smooth, "ratio".into()));

    // Hard cases against plain, whole-run cost with the adaptive time step (as in flow-hard)
    let layer = |ratio: f64| -> Result<(f64, usize, f64), Failure> {
        let g = Grid { nx: 100, ny: 15, d: 20e-6 };
        let s = layer_case("marangoniLayer", g, 0.2e-3, 1850.0, 1e5)?;
        set(&s.case, "constant/transportProperties", "metal.nu", &format!("{:e}", 0.005 / 4000.0))?;
        set(&s.case, "constant/slmProperties", "flow.muSolidus", &format!("{:e}", 0.005 * ratio))?;
        set(&s.case, "constant/slmProperties", "flow.muLiquidus", "0.005")?;
        set(&s.case, "constant/slmProperties", "flow.Tsolidus", "1878")?;
        set(&s.case, "system/fvSolution", "PIMPLE.momentumPredictor", "yes")?;
        set(&s.case, "system/controlDict", "endTime", "5e-4")?;
        set(&s.case, "system/controlDict", "writeInterval", "5e-4")?;
        let (ps, n) = per_step(&slm, &s.case)?;
        let log = std::fs::read_to_string(s.case.join("log.slmFoam"))?;
        let iters: f64 = flow_lines(&log).iter().map(|m| m["pIters"] + m["UIters"]).sum();
        Ok((ps * n as f64, n, iters))
    };
    let (w282, n282, i282) = layer(282.0)?;
    let (w1e4, n1e4, i1e4) = layer(1e4)?;
    out.push(("mu_ratio_282_run(0.5 ms layer)".into(), w282, format!("s CPU, {n282} steps, {i282:.0} p+U iterations")));
    out.push(("mu_ratio_1e4_run(0.5 ms layer)".into(), w1e4, format!("s CPU, {n1e4} steps, {i1e4:.0} p+U iterations")));
    out.push(("mu_ratio_1e4_over_282".into(), w1e4 / w282, "ratio (CPU of the run)".into()));
    let rho = |r: &str| -> Result<f64, Failure> {
        let s = drop_case("oscillatingDrop", grid, 0.3e-3, 0.05)?;
        fixed_steps(&s.case, 1e-6)?;
        set(&s.case, "constant/transportProperties", "metal.rho", r)?;
        Ok(per_step(&slm, &s.case)?.0)
    };
    let (r4000, r4420) = (rho("4000")?, rho("4420")?);
    out.push(("rho_4420_over_4000_per_step".into(), r4420 / r4000, "ratio".into()));
    Ok(out)
}
