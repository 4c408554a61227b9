//! Immersed-boundary benchmarks:
//!
//! * `ib-settling`: the settling sphere of ten Cate et al. (2002) in the full 100 x 100 x
//!   160 mm box, u_max against the experiment for E1 and E2 (E4 on request) at several
//!   resolutions D/dx, with the wall time of each run. Long: select with environment
//!   variables SLM_IB_SETTLING_CASES (default "E1,E2"), SLM_IB_SETTLING_DPD (cells per
//!   diameter, default "4,6,8"), SLM_IB_SETTLING_END (s, default 1.0),
//!   SLM_IB_SETTLING_DT (coupling interval = CFD step, s, default 4e-3) and
//!   SLM_IB_SETTLING_MESH ("graded" (default): uniform cells in a 2 D column around the
//!   sphere's path, growing 3x towards the side walls; "uniform"; or both, "uniform,graded").
//! * `ib-coupling-cost`: the share of the coupling step spent in coupling work (exchange
//!   through the driver, painting, force integration) with the IB on, for about 1e3 and
//!   1e4 particles (tutorials/bench/exchange lattice in the settling-sphere fluid), and the
//!   time per coupling step against the particle count. The particles there are smaller
//!   than the 50 um cells (unresolved), which leaves the CFD almost nothing to do per
//!   particle: an upper bound of the share, not the resolved scene.
//! * `ib-coupling-cost-resolved`: the same figures on resolved beds (tutorials/bench/ibBed):
//!   nside^3 equal spheres of D = 50 um (Ti-6Al-4V density) on a simple cubic lattice of
//!   spacing a in a closed gas-filled cube of side nside a, each sphere resolved at D/dx
//!   cells. Environment: SLM_IB_BED_NSIDE (default "10,22": 1,000 and 10,648 particles),
//!   SLM_IB_BED_DPD (D/dx, default 4), SLM_IB_BED_SPACING (a/D, default 1.25; the cells
//!   per side, nside a/dx, are rounded to a whole number), SLM_IB_BED_STEPS (coupling steps
//!   of 1e-5 s, default 6, the first left out of the means), SLM_IB_BED_CFD_STEPS (CFD steps
//!   per coupling step, default 1), SLM_IB_BED_CFD_PROCS (slmFoam ranks, default 1).
//!   nside 22 at D/dx 4 is 110^3 = 1.33M cells (slmFoam peaks at 3.3 GB).

use crate::error::Failure;
use crate::liggghts_script::set_index_variable;
use crate::verify::benches::Bench;
use crate::verify::harness;
use crate::verify::harness::cases::settling_sphere::{check_mesh, track, Column, Sphere, D};
use crate::verify::harness::params::{print_cost_table, CostRow};
use std::time::Instant;

pub const BENCHES: &[Bench] = &[
    Bench {
        name: "ib-settling",
        about: "ten Cate settling sphere, full box: u_max vs experiment for E1, E2 at D/dx 4, 6, 8, graded mesh (about 20 min; see SLM_IB_SETTLING_*)",
        run: settling,
    },
    Bench {
        name: "ib-coupling-cost",
        about: "IB on: coupling share of the step and time per coupling step for 1,000 and 10,648 particles",
        run: coupling_cost,
    },
    Bench {
        name: "ib-coupling-cost-resolved",
        about: "IB on, resolved beds (D/dx 4): coupling share and time per coupling step for 1,000 and 10,648 spheres (about 4 min; see SLM_IB_BED_*)",
        run: coupling_cost_resolved,
    },
];

/// (name, rho_f, mu_f, u_max of the experiment)
const CASES: &[(&str, f64, f64, f64)] = &[("E1", 970.0, 0.373, 0.0360), ("E2", 965.0, 0.212, 0.0572), ("E4", 960.0, 0.058, 0.1222)];

fn env_list(name: &str, default: &str) -> Vec<String> {
    std::env::var(name).unwrap_or_else(|_| default.into()).split(',').map(|s| s.trim().to_string()).filter(|s| !s.is_empty()).collect()
}

fn env_f64(name: &str, default: f64) -> f64 {
    std::env::var(name).ok().and_then(|v| v.parse().ok()).unwrap_or(default)
}

/// u_max is taken from t >= U_MAX_FROM on: the explicit coupling's first step has no
/// fluid force yet (the sphere falls freely, u = g dt, 0.039 m/s for dt = 4 ms), an
/// artefact of the start that would otherwise pass for the maximum of the slower cases.
const U_MAX_FROM: f64 = 0.1;

fn settling() -> Result<Vec<(String, f64, String)>, Failure> {
    let mut out = Vec::new();
    let end = env_f64("SLM_IB_SETTLING_END", 1.0);
    let dt = env_f64("SLM_IB_SETTLING_DT", 4e-3);
    let meshes = env_list("SLM_IB_SETTLING_MESH", "graded");
    for name in env_list("SLM_IB_SETTLING_CASES", "E1,E2") {
        let &(n, rho_f, mu_f, u_ref) = CASES
            .iter()
            .find(|c| c.0 == name)
            .ok_or_else(|| Failure::check("ib-settling", format!("SLM_IB_SETTLING_CASES: unknown case {name} (E1, E2, E4)")))?;
        let mut cost_rows = Vec::new();
        for dpd in env_list("SLM_IB_SETTLING_DPD", "4,6,8") {
            let dpd: f64 = dpd.parse().map_err(|_| Failure::check("ib-settling", format!("SLM_IB_SETTLING_DPD: bad D/dx '{dpd}'")))?;
            for mesh in &meshes {
                let dx = D / dpd;
                let column = match mesh.as_str() {
                    "uniform" => None,
                    // 2 D wide: the sphere's surface stays D/2 inside the uniform part
                    "graded" => Some(Column { width: 2.0 * D, dx, ratio: 3.0 }),
                    m => return Err(Failure::check("ib-settling", format!("SLM_IB_SETTLING_MESH: mesh '{m}' (uniform, graded)"))),
                };
                let sp = Sphere::ten_cate_box(D, dx, crate::verify::harness::cases::settling_sphere::RHO_P, rho_f, mu_f, dt, end, column);
                let cells = match column {
                    Some(c) => [c.axis(0.1).0, c.axis(0.1).0, sp.cells[2]],
                    None => sp.cells,
                };
                let t0 = Instant::now();
                let s = sp.prepare()?;
                let (summary, _) = harness::run_case(&s.case, &[])?;
                check_mesh(&s.case, cells)?;
                let rows = track(&s.case)?;
                let wall = t0.elapsed().as_secs_f64();
                let steps = summary["steps"].as_array().cloned().unwrap_or_default();
                let cpu: f64 = steps.iter().skip(1).filter_map(|s| s["cfd_cpu"].as_f64()).sum::<f64>() / (steps.len().max(2) - 1) as f64;
                let (t_max, u_max, z_max) = rows
                    .iter()
                    .filter(|r| r.t >= U_MAX_FROM - 1e-9)
                    .map(|r| (r.t, -r.v[2], r.z))
                    .fold((f64::NAN, f64::MIN, f64::NAN), |a, b| if b.1 > a.1 { b } else { a });
                let at = |t: f64| rows.iter().min_by(|a, b| (a.t - t).abs().total_cmp(&(b.t - t).abs())).map_or(f64::NAN, |r| -r.v[2]);
                let tag =
                    format!("{n} D/dx={dpd} {mesh} cells={}x{}x{}={} dt={dt:e}s end={end}s", cells[0], cells[1], cells[2], cells[0] * cells[1] * cells[2]);
                let u_t: Vec<String> = [0.2, 0.4, 0.6, 0.8, 1.0, 1.2].iter().filter(|&&t| t <= end + 1e-9).map(|&t| format!("{:.4}", at(t))).collect();
                out.push((format!("{tag} u(0.2,0.4,..s)"), at(0.2), format!("m/s: {}", u_t.join(" / "))));
                out.push((
                    format!("{tag} u_max"),
                    u_max,
                    format!("m/s (t >= {U_MAX_FROM} s; at t = {t_max:.3} s, z = {:.1} mm; experiment {u_ref})", 1e3 * z_max),
                ));
                out.push((format!("{tag} u_max_error"), 100.0 * (u_max - u_ref) / u_ref, "%".into()));
                out.push((format!("{tag} cfd_cpu_per_step"), cpu, "s".into()));
                out.push((format!("{tag} wall"), wall, "s".into()));
                cost_rows.push(CostRow {
                    mesh: format!("D/dx {dpd} {mesh}"),
                    cells: (cells[0] * cells[1] * cells[2]) as usize,
                    errors: vec![("u_max".into(), 100.0 * (u_max - u_ref).abs() / u_ref)],
                    wall,
                });
            }
        }
        // what accuracy costs, per case: the error and wall time per mesh (issue 13 item 3)
        print_cost_table(&format!("ib-settling {n}"), &cost_rows);
    }
    Ok(out)
}

fn coupling_cost() -> Result<Vec<(String, f64, String)>, Failure> {
    let mut out = Vec::new();
    let mut per_step = Vec::new();
    for nside in [10, 22] {
        // A lattice of small spheres in a 1 mm box of E1 oil (fallingParticles mesh, 20^3
        // cells): the particles are unresolved there, but the coupling work (exchange,
        // painting, IB correction, force integration) is what is measured.
        let s = harness::Scratch::of("fallingParticles")?;
        let script = harness::tutorials()?.join("bench/exchange/DEM/in.liggghts_run");
        let text = std::fs::read_to_string(script)?.replace("variable        nside index 10", &format!("variable        nside index {nside}"));
        std::fs::write(s.case.join("DEM/in.liggghts_run"), text)?;
        let set = crate::verify::harness::foam::set_entry;
        let ci = 1e-6;
        let cp = s.case.join("CFD/constant/couplingProperties");
        set(&cp, "couplingInterval", &format!("{ci:e}"))?;
        set(&cp, "immersedBoundary", "on")?;
        let control = s.case.join("CFD/system/controlDict");
        set(&control, "deltaT", &format!("{ci:e}"))?;
        set(&control, "endTime", &format!("{:e}", 8.0 * ci))?;
        set(&control, "writeInterval", &format!("{:e}", 8.0 * ci))?;
        let (summary, _) = harness::run_case(&s.case, &[])?;
        let steps = summary["steps"].as_array().cloned().unwrap_or_default();
        let n = summary["last_exchange"]["particles"].as_array().map_or(0, |p| p.len());
        let later: Vec<&serde_json::Value> = steps.iter().skip(1).collect();
        let g = |s: &serde_json::Value, k: &str| s[k].as_f64().unwrap_or(0.0);
        let mean = |f: &dyn Fn(&serde_json::Value) -> f64| later.iter().map(|s| f(s)).sum::<f64>() / later.len().max(1) as f64;
        let wall = mean(&|s| g(s, "wall"));
        let through_driver = mean(&|s| g(s, "wall") - g(s, "cfd_wall") - g(s, "dem_wall"));
        let cfd_coupling = mean(&|s| g(s, "cfd_coupling"));
        let coupling = through_driver + cfd_coupling;
        out.push((format!("particles={n} coupling_step_wall"), wall, "s".into()));
        out.push((format!("particles={n} coupling_work(exchange+painting+forces)"), coupling, "s".into()));
        out.push((format!("particles={n} of_which_through_driver"), through_driver, "s".into()));
        out.push((format!("particles={n} of_which_in_slmFoam(painting, loads, exchange)"), cfd_coupling, "s".into()));
        out.push((format!("particles={n} coupling_share"), 100.0 * coupling / wall, "% of the step".into()));
        out.push((format!("particles={n} cfd_wall"), mean(&|s| g(s, "cfd_wall")), "s".into()));
        out.push((format!("particles={n} dem_wall"), mean(&|s| g(s, "dem_wall")), "s".into()));
        per_step.push((n as f64, coupling));
    }
    if let [(n0, c0), (n1, c1)] = per_step[..] {
        out.push(("coupling_work_ratio".into(), c1 / c0, format!("(particle ratio {:.2}; linear growth gives that ratio)", n1 / n0)));
    }
    Ok(out)
}

/// Per-step means (the first step left out) of a run's summary.json, as the figures of the
/// coupling-cost benches: (wall, through the driver, slmFoam's coupling work, CFD wall,
/// DEM wall, CFD CPU, painted cells, CFD sub-steps).
struct StepMeans {
    wall: f64,
    through_driver: f64,
    cfd_coupling: f64,
    cfd_wall: f64,
    dem_wall: f64,
    cfd_cpu: f64,
    cells_painted: f64,
    sub_steps: f64,
    steps: usize,
}

fn step_means(summary: &serde_json::Value) -> StepMeans {
    let steps = summary["steps"].as_array().cloned().unwrap_or_default();
    let later: Vec<&serde_json::Value> = steps.iter().skip(1).collect();
    let g = |s: &serde_json::Value, k: &str| s[k].as_f64().unwrap_or(0.0);
    let mean = |f: &dyn Fn(&serde_json::Value) -> f64| later.iter().map(|s| f(s)).sum::<f64>() / later.len().max(1) as f64;
    StepMeans {
        wall: mean(&|s| g(s, "wall")),
        through_driver: mean(&|s| g(s, "wall") - g(s, "cfd_wall") - g(s, "dem_wall")),
        cfd_coupling: mean(&|s| g(s, "cfd_coupling")),
        cfd_wall: mean(&|s| g(s, "cfd_wall")),
        dem_wall: mean(&|s| g(s, "dem_wall")),
        cfd_cpu: mean(&|s| g(s, "cfd_cpu")),
        cells_painted: mean(&|s| g(s, "cells_painted")),
        sub_steps: mean(&|s| g(s, "cfd_sub_steps")),
        steps: later.len(),
    }
}

/// Particle diameter of the resolved bed (m): powder size, 12.5 um cells at D/dx 4 as in
/// tutorials/singleTrack.
const BED_D: f64 = 5e-5;
const BED_COUPLING_INTERVAL: f64 = 1e-5;

fn coupling_cost_resolved() -> Result<Vec<(String, f64, String)>, Failure> {
    let mut out = Vec::new();
    let mut per_step = Vec::new();
    let dpd = env_f64("SLM_IB_BED_DPD", 4.0);
    let spacing = env_f64("SLM_IB_BED_SPACING", 1.25);
    let n_steps = env_f64("SLM_IB_BED_STEPS", 6.0).round().max(2.0);
    let cfd_steps = env_f64("SLM_IB_BED_CFD_STEPS", 1.0).round().max(1.0);
    let procs = env_f64("SLM_IB_BED_CFD_PROCS", 1.0).round().max(1.0) as i64;
    if !(dpd > 0.0 && spacing > 1.0) {
        return Err(Failure::check("ib-coupling-cost-resolved", format!("D/dx {dpd} must be > 0 and a/D {spacing} > 1")));
    }
    for nside in env_list("SLM_IB_BED_NSIDE", "10,22") {
        let nside: i64 = nside.parse().map_err(|_| Failure::check("ib-coupling-cost-resolved", format!("SLM_IB_BED_NSIDE: bad nside '{nside}'")))?;
        let a = spacing * BED_D;
        let l = nside as f64 * a;
        let n = (l / BED_D * dpd).round().max(1.0) as i64;
        let dx = l / n as f64;
        let s = harness::Scratch::of("bench/ibBed")?;
        let cfd = s.case.join("CFD");
        // By text: foamDictionary -set would expand and freeze the $macros of blockMeshDict
        let set_macro = |k: &str, v: &str| crate::verify::harness::foam::set_macro(&cfd, "system/blockMeshDict", k, v);
        set_macro("L", &format!("{l:e}"))?;
        set_macro("n", &n.to_string())?;
        let script = s.case.join("DEM/in.liggghts_run");
        let mut text = std::fs::read_to_string(&script)?;
        for (name, value) in [("nside", nside as f64), ("d", BED_D), ("a", a)] {
            text = set_index_variable(&text, name, value).ok_or_else(|| Failure::Entry {
                file: script.clone(),
                entry: name.into(),
                message: "no 'variable NAME index' line".into(),
            })?;
        }
        std::fs::write(&script, text)?;
        let set = crate::verify::harness::foam::set_entry;
        let ci = BED_COUPLING_INTERVAL;
        let dt = ci / cfd_steps;
        let cp = cfd.join("constant/couplingProperties");
        set(&cp, "couplingInterval", &format!("{ci:e}"))?;
        set(&cp, "cfdProcs", &procs.to_string())?;
        if procs > 1 {
            let dd = cfd.join("system/decomposeParDict");
            set(&dd, "numberOfSubdomains", &procs.to_string())?;
            set(&dd, "coeffs/n", &format!("(1 1 {procs})"))?;
        }
        let control = cfd.join("system/controlDict");
        set(&control, "deltaT", &format!("{dt:e}"))?;
        set(&control, "maxDeltaT", &format!("{dt:e}"))?;
        set(&control, "endTime", &format!("{:e}", n_steps * ci))?;
        set(&control, "writeInterval", &format!("{:e}", n_steps * ci))?;
        let t0 = Instant::now();
        let (summary, _) = harness::run_case(&s.case, &[])?;
        let run_wall = t0.elapsed().as_secs_f64();
        let cells = check_mesh(&s.case, [n, n, n])?;
        let particles = summary["last_exchange"]["particles"].as_array().map_or(0, |p| p.len());
        if particles as i64 != nside.pow(3) {
            return Err(Failure::check("ib-coupling-cost-resolved", format!("{particles} particles exchanged, the lattice has {}", nside.pow(3))));
        }
        let m = step_means(&summary);
        let coupling = m.through_driver + m.cfd_coupling;
        let tag = format!("particles={particles} cells={n}^3={cells} D/dx={:.2}", BED_D / dx);
        out.push((format!("{tag} coupling_step_wall"), m.wall, format!("s (mean of {} steps, {} CFD step(s) each)", m.steps, m.sub_steps)));
        out.push((format!("{tag} coupling_work(exchange+painting+forces)"), coupling, "s".into()));
        out.push((format!("{tag} of_which_through_driver"), m.through_driver, "s".into()));
        out.push((format!("{tag} of_which_in_slmFoam(painting, loads, exchange)"), m.cfd_coupling, "s".into()));
        out.push((format!("{tag} coupling_share"), 100.0 * coupling / m.wall, "% of the step".into()));
        out.push((format!("{tag} cfd_wall"), m.cfd_wall, "s".into()));
        out.push((format!("{tag} cfd_cpu"), m.cfd_cpu, "s".into()));
        out.push((format!("{tag} dem_wall"), m.dem_wall, "s".into()));
        out.push((format!("{tag} cells_painted"), m.cells_painted, "cells".into()));
        out.push((format!("{tag} run_wall"), run_wall, "s (whole run: meshing, start-up, all steps)".into()));
        per_step.push((particles as f64, coupling, m.cfd_coupling));
    }
    if let [(n0, c0, s0), (n1, c1, s1)] = per_step[..] {
        out.push(("coupling_work_ratio".into(), c1 / c0, format!("(particle ratio {:.2}; linear growth gives that ratio)", n1 / n0)));
        out.push(("in_slmFoam_ratio".into(), s1 / s0, format!("(particle ratio {:.2})", n1 / n0)));
    }
    Ok(out)
}
