//! The hard-case envelope of issue 10 (item 7): the paper's single track
//! (tutorials/paper/singleTrack: Ti-6Al-4V, 140 um beam, 0.6 m/s, 8 um cells, a powder layer
//! of the paper's size distribution made by `slm-couple powder`) at 150, 200 and 300 W
//! (quick: one short run at 300 W), checked against bounds a physical melt track keeps:
//!
//! * metal speed at most 20 m/s (flow on);
//! * peak metal temperature at most 4,500 K (recoil, laser and energy on: recoil is what holds
//!   the surface near boiling, 3133 K);
//! * energy ledger within 1 %: the ledger's closing error, and the enthalpy the transport
//!   moved without booking it (the ledger's `VoF` term), both against the absorbed energy;
//! * clipped cell-steps (sigma floored, Marangoni clipped, temperature clipped) at most
//!   0.01 % of the cell-steps;
//! * no NaN, and the time step never at its floor;
//! * contact overlaps below 1 % of the radius (the DEM stiffness, docs/dem.md);
//! * 150 and 300 W both run: the 300 W run costs at most 3 times the 150 W run in slmFoam's
//!   work CPU seconds (docs/paper-track.md; all CPU and the wall time printed beside it).
//!
//! `--set powers=300 end=1e-4` runs a subset of the powers or a shorter track (the shortened
//! benchmark of docs/paper-track.md); the defaults are the three whole tracks (quick: 300 W,
//! 20 us).
//!
//! The fraction of particles ejected is printed beside the paper's statement (Fig. 3), not
//! asserted. A figure reads summary.json's `scene`; where a figure is not there yet it is a
//! failure that says "not reported" and prints what log.slmFoam or particles.csv show instead
//! (never a pass). A bound whose term is switched off in the case is not checked (it would
//! hold by construction) and says so.

use crate::error::Failure;
use crate::verify::harness::params::{Kind, Param, Values};
use crate::verify::harness::{self, foam, logs, Figure, Scratch};
use crate::verify::validations::{Parameterised, Validation};
use serde_json::Value;
use std::path::Path;
use std::process::Command;
use std::time::Instant;

pub const VALIDATIONS: &[Validation] = &[Validation {
    name: "paper-track",
    about: "the paper's single track (Ti-6Al-4V, 0.6 m/s, 8 um cells, powder layer) at 150/200/300 W (quick: 300 W, 20 us): metal speed <= 20 m/s, peak metal T <= 4500 K with recoil, ledger <= 1 %, clipped <= 0.01 %, no NaN, dt above its floor, overlaps < 1 % R",
    run: paper_track,
}];

pub const PARAMS: &[Param] = &[
    Param::new("powers", "150,200,300", "W", Kind::Choice(&["150,200,300", "150,300", "150", "200", "300"]), "laser powers, run one after another")
        .quick("300"),
    Param::new(
        "end",
        "3.4e-4",
        "s",
        Kind::Positive,
        "endTime of each run (the tutorial's 3.4e-4 s is the whole 0.2 mm track; a multiple of the 1e-5 s coupling interval)",
    )
    .quick("2e-5"),
];

pub const PARAMETERISED: &[Parameterised] = &[Parameterised { name: "paper-track", params: PARAMS, run: paper_track_with }];

const CASE: &str = "paper/singleTrack";
/// Bounds of issue 10, item 7.
const MAX_METAL_SPEED: f64 = 20.0; // m/s
const MAX_METAL_T: f64 = 4500.0; // K, with recoil on
const LEDGER: f64 = 0.01; // of the absorbed energy
const CLIPPED: f64 = 1e-4; // of the cell-steps
const OVERLAP: f64 = 0.01; // of the radius
const COST_RATIO: f64 = 3.0; // slmFoam work CPU(300 W) / (150 W)
/// The domain's x-y extent, where the DEM walls are (blockMeshDict, DEM lx, ly).
const DOMAIN_XY: (f64, f64) = (4e-4, 2e-4); // m
/// The substrate's bottom (blockMeshDict) and the melt boundary (slmProperties flow.Tliquidus).
const SUBSTRATE_BOTTOM: f64 = -200e-6; // m
const T_LIQUIDUS: f64 = 1923.0; // K
/// The melt must stay two cells (16 um) above the bottom: the plate patch's zeroGradient T
/// must not touch it.
const BOTTOM_CLEARANCE: f64 = 16e-6; // m
/// Quick: the first 20 us (2 coupling steps; PARAMS' quick `end`). At 300 W the beam takes the metal past the
/// liquidus at about 9 us and near boiling at about 13 us (measured, docs/paper-track.md), so
/// the onset of the pool and of recoil is inside; at the capillary time step of 8 um cells
/// (4.3e-7 s) that is about 50 CFD steps.
/// The tutorial's endTime, the whole track (PARAMS' full `end`).
const TRACK_END: f64 = 3.4e-4;
/// The paper's statement the ejected fraction is printed beside.
const PAPER_FIG3: &str = "Yu & Zhao, Fig. 3 (200 W): some particles near the track are swept away from the pool, others collide with it and are drawn in";

/// One run's results, what the figures are made of.
struct Run {
    power: f64,
    summary: Value,
    log: String,
    particles_csv: String,
    wall: f64,
    /// User CPU seconds of every rank of every program (summary.json `programs`).
    cpu: f64,
    /// slmFoam's work: CPU seconds summed over its ranks without the time spent in blocking
    /// MPI calls and waiting for the driver (the stage timers at the end of log.slmFoam).
    /// The cost on a shared machine: the wall time measures the neighbours, and a waiting
    /// rank spins in MPI (79 % of the CPU of the 150 W run at load 20, docs/paper-track.md).
    work_cpu: f64,
    cells: usize,
    switches: Switches,
    /// Lowest cell centre of the melt (metal at or above the liquidus) at the end, m (z = 0
    /// is the substrate top); None without melt.
    pool_bottom: Option<f64>,
}

#[derive(Clone, Copy)]
struct Switches {
    energy: bool,
    laser: bool,
    flow: bool,
    recoil: bool,
    surface_tension: bool,
    marangoni: bool,
}

fn switch(slm: &Path, name: &str) -> Result<bool, Failure> {
    let v = foam::entry(slm, &format!("physics/{name}"))?;
    match v.as_str() {
        "on" | "yes" | "true" | "1" => Ok(true),
        "off" | "no" | "false" | "0" => Ok(false),
        _ => Err(Failure::Entry { file: slm.to_path_buf(), entry: format!("physics/{name}"), message: format!("'{v}': expected on or off") }),
    }
}

fn run_power(power: f64, end: f64) -> Result<Run, Failure> {
    let s = Scratch::of(CASE)?;
    let slm = s.case.join("CFD/constant/slmProperties");
    foam::set_entry(&slm, "laser/power", &format!("{power}"))?;
    if end != TRACK_END {
        let cd = s.case.join("CFD/system/controlDict");
        foam::set_entry(&cd, "endTime", &format!("{end:e}"))?;
        foam::set_entry(&cd, "writeInterval", &format!("{end:e}"))?;
    }
    let switches = Switches {
        energy: switch(&slm, "energy")?,
        laser: switch(&slm, "laser")?,
        flow: switch(&slm, "flow")?,
        recoil: switch(&slm, "recoil")?,
        surface_tension: switch(&slm, "surfaceTension")?,
        marangoni: switch(&slm, "marangoni")?,
    };
    let t0 = Instant::now();
    let out = crate::children::output(Command::new(std::env::current_exe()?).arg("powder").arg(&s.case).arg("-q"))?;
    if !out.status.success() {
        return Err(Failure::program("slm-couple powder", &s.case, out.status, String::from_utf8_lossy(&out.stderr)));
    }
    let powder_wall = t0.elapsed().as_secs_f64();
    let (summary, wall) = harness::run_case(&s.case, &[])?;
    let log = std::fs::read_to_string(s.case.join("log.slmFoam"))?;
    let particles_csv = std::fs::read_to_string(s.case.join("particles.csv")).unwrap_or_default();
    let cfd = s.case.join("CFD");
    // The run leaves the fields decomposed (cfdProcs 2): reconstruct the last time for the pool.
    if cfd.join("processor0").is_dir() {
        foam::tool(&cfd, "reconstructPar", &["-latestTime"])?;
    }
    let centres = harness::fields::cell_centres(&cfd)?;
    let cells = centres.len();
    let last = harness::fields::latest_time(&cfd)?;
    let t = harness::fields::read_scalar_in(&last, "T", cells)?;
    let alpha = harness::fields::read_scalar_in(&last, "alpha.metal", cells)?;
    let pool_bottom = (0..cells).filter(|&i| alpha[i] > 0.5 && t[i] >= T_LIQUIDUS).map(|i| centres[i][2]).reduce(f64::min);
    let cpu = summary["programs"]
        .as_object()
        .map(|p| p.values().flat_map(|c| c["user_cpu_seconds"].as_array().cloned().unwrap_or_default()).filter_map(|v| v.as_f64()).sum::<f64>())
        .unwrap_or(f64::NAN);
    let work_cpu = work_cpu(&log);
    println!(
        "paper-track {power:.0} W: bed {powder_wall:.1} s, run {wall:.1} s wall, {cpu:.1} CPU-s (all ranks), slmFoam work {work_cpu:.1} CPU-s, {cells} cells, {} coupling steps to {end:e} s",
        summary["steps_completed"]
    );
    Ok(Run { power, summary, log, particles_csv, wall, cpu, work_cpu, cells, switches, pool_bottom })
}

/// slmFoam's work CPU over all ranks from the last `Stage times on N rank(s)` block of its
/// log (lines `  STAGE cpu MAX / MEAN wall ...`): N x (mean total - mean mpi - mean
/// driverWait). NaN without the block.
fn work_cpu(log: &str) -> f64 {
    let Some(at) = log.rfind("Stage times on ") else { return f64::NAN };
    let block = &log[at..];
    let ranks = block["Stage times on ".len()..].split_whitespace().next().and_then(|n| n.parse::<f64>().ok()).unwrap_or(f64::NAN);
    let mean = |stage: &str| {
        block
            .lines()
            .map(str::split_whitespace)
            .map(|w| w.collect::<Vec<_>>())
            .find(|w| w.len() >= 5 && w[0] == stage && w[1] == "cpu" && w[3] == "/")
            .and_then(|w| w[4].parse::<f64>().ok())
            .unwrap_or(f64::NAN)
    };
    ranks * (mean("total") - mean("mpi") - mean("driverWait"))
}

/// A figure that is not in summary.json: NaN (a failure) with what else shows it.
fn not_reported(key: &str, instead: String) -> (f64, String) {
    (f64::NAN, format!("NOT REPORTED: summary.json scene.{key} missing; {instead}"))
}

fn scene_f64(r: &Run, key: &str) -> Option<f64> {
    r.summary["scene"].get(key).and_then(Value::as_f64)
}

/// Largest overlap over the smaller radius among the particles (pairs and the five walls of
/// the DEM box) at the exchanges in particles.csv: a lower bound of the run's largest
/// overlap (impacts last tens of ns, the exchanges are 10 us apart). And the largest speed.
fn csv_overlap_and_speed(csv: &str, lx: f64, ly: f64) -> (f64, f64) {
    use std::collections::BTreeMap;
    let mut by_step: BTreeMap<i64, Vec<[f64; 4]>> = BTreeMap::new();
    let mut vmax = 0.0f64;
    for l in csv.lines().skip(1) {
        let v: Vec<f64> = l.split(',').map(|x| x.trim().parse::<f64>().unwrap_or(f64::NAN)).collect();
        if v.len() < 10 {
            continue;
        }
        vmax = vmax.max((v[6] * v[6] + v[7] * v[7] + v[8] * v[8]).sqrt());
        by_step.entry(v[0] as i64).or_default().push([v[3], v[4], v[5], v[9]]);
    }
    let mut worst = 0.0f64;
    for ps in by_step.values() {
        for (i, a) in ps.iter().enumerate() {
            let r = a[3];
            for w in [a[2], a[0], lx - a[0], a[1], ly - a[1]] {
                worst = worst.max((r - w) / r);
            }
            for b in &ps[i + 1..] {
                let d = ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt();
                worst = worst.max((a[3] + b[3] - d) / a[3].min(b[3]));
            }
        }
    }
    (worst, vmax)
}

fn figures(r: &Run, quick: bool) -> Vec<Figure> {
    let tag = format!("{:.0}W{}", r.power, if quick { " quick" } else { "" });
    let wall = r.wall;
    let fig = |metric: String, value: f64, reference: f64, tol: f64| Figure { name: "paper-track".into(), metric, value, reference, tolerance_pct: tol, wall };
    // value = max(0, x - bound): 0 within the bound, the excess otherwise (NaN stays NaN)
    let excess = |x: f64, bound: f64| if x.is_nan() { f64::NAN } else { (x - bound).max(0.0) };
    let lines = logs::flow_lines(&r.log);
    let log_max = |key: &str| logs::series(&lines, key).into_iter().fold(f64::NAN, f64::max);
    let log_sum = |key: &str| logs::series(&lines, key).into_iter().filter(|v| v.is_finite()).sum::<f64>();
    let sw = r.switches;
    let mut figs = Vec::new();

    // No NaN: every diagnostics line finite, and the run ended without an error.
    let finite = !lines.is_empty() && lines.iter().all(|m| m.values().all(|v| v.is_finite()));
    let err = r.summary.get("error").filter(|e| !e.is_null()).map(|e| e.to_string());
    figs.push(fig(
        format!("{tag} non_finite_or_failed(of {} steps{})", lines.len(), err.as_deref().map(|e| format!("; error {e}")).unwrap_or_default()),
        if finite && err.is_none() { 0.0 } else { 1.0 },
        0.0,
        0.0,
    ));

    // Metal speed
    if sw.flow {
        let (v, m) = match scene_f64(r, "max_metal_speed") {
            Some(v) => (v, format!("{v:.3} m/s")),
            None => not_reported("max_metal_speed", format!("log.slmFoam maxU over all cells (gas included) {:.3} m/s", log_max("maxU"))),
        };
        figs.push(fig(format!("{tag} max_metal_speed_over_{MAX_METAL_SPEED}m/s({m})"), excess(v, MAX_METAL_SPEED), 0.0, 0.0));
    } else {
        println!("paper-track {tag}: flow off: metal speed not checked (it stays 0)");
    }

    // Peak metal temperature, with recoil (and the laser and the energy equation) on
    if sw.recoil && sw.laser && sw.energy {
        let (v, m) = match scene_f64(r, "peak_metal_temperature") {
            Some(v) => (v, format!("{v:.0} K")),
            None => not_reported("peak_metal_temperature", format!("log.slmFoam maxT over all cells {:.0} K", log_max("maxT"))),
        };
        figs.push(fig(format!("{tag} peak_metal_T_over_{MAX_METAL_T}K({m})"), excess(v, MAX_METAL_T), 0.0, 0.0));
    } else {
        println!("paper-track {tag}: recoil, laser or energy off: peak metal temperature not checked");
    }

    // Energy ledger: its closing error, and the enthalpy the transport moved unbooked (VoF)
    if sw.energy && sw.laser {
        let ledger = scene_f64(r, "energy_ledger_error");
        figs.push(match ledger {
            Some(e) => fig(format!("{tag} energy_ledger_error({e:.2e})"), e.abs(), 0.0, LEDGER),
            None => {
                let (v, m) = not_reported("energy_ledger_error", "no ledger".into());
                fig(format!("{tag} energy_ledger_error({m})"), v, 0.0, LEDGER)
            }
        });
        // the last cumulative ledger line: "... cumulative absorbed A J ... VoF V J error E"
        let cumulative = r.log.lines().filter(|l| l.starts_with("Energy ledger: cumulative")).last().map(|l| {
            let w: Vec<&str> = l.split_whitespace().collect();
            let after = |k: &str| w.iter().position(|x| *x == k).and_then(|i| w.get(i + 1)).and_then(|v| v.parse::<f64>().ok()).unwrap_or(f64::NAN);
            (after("absorbed"), after("VoF"))
        });
        let (absorbed, vof) = cumulative.unwrap_or((f64::NAN, f64::NAN));
        figs.push(fig(format!("{tag} energy_ledger_vof_term(VoF {vof:.3e} J of {absorbed:.3e} J absorbed, log.slmFoam)"), (vof / absorbed).abs(), 0.0, LEDGER));
    } else {
        println!("paper-track {tag}: energy or laser off: ledger not checked");
    }

    // Clipped cell-steps
    if sw.energy || sw.surface_tension || sw.marangoni {
        let c = r.summary["scene"].get("clipped_cell_steps");
        let get = |k: &str| c.and_then(|c| c.get(k)).and_then(Value::as_f64);
        let (v, m) = match (get("sigma_floored"), get("marangoni_clipped"), get("temperature_clipped"), get("cell_steps")) {
            (Some(s), Some(mc), Some(t), Some(n)) if n > 0.0 => {
                ((s + mc + t) / n, format!("sigma floored {s:.0}, Marangoni clipped {mc:.0}, T clipped {t:.0} of {n:.3e} cell-steps"))
            }
            _ => not_reported(
                "clipped_cell_steps",
                format!(
                    "log.slmFoam: sigmaFloored {:.0}, marangoniClipped {:.0} summed over {} steps of {} cells",
                    log_sum("sigmaFloored"),
                    log_sum("marangoniClipped"),
                    lines.len(),
                    r.cells
                ),
            ),
        };
        figs.push(fig(format!("{tag} clipped_cell_steps_fraction({m})"), v, 0.0, CLIPPED));
    }

    // The time step never at its floor
    if sw.flow {
        let dt_min = logs::series(&lines, "dt").into_iter().fold(f64::INFINITY, f64::min);
        let (v, m) = match scene_f64(r, "delta_t_floor_steps") {
            Some(v) => (v, format!("{v:.0} steps, min dt {dt_min:.3e} s")),
            None => {
                let last = lines.last().and_then(|l| l.get("dtFloored").copied()).unwrap_or(f64::NAN);
                (last, format!("log.slmFoam dtFloored {last:.0} (summary.json scene.delta_t_floor_steps not reported), min dt {dt_min:.3e} s"))
            }
        };
        figs.push(fig(format!("{tag} steps_at_dt_floor({m})"), v, 0.0, 0.0));
    }

    // Contact overlaps below 1 % of the radius (the DEM modulus and time step, docs/dem.md)
    let (snap, vcsv) = csv_overlap_and_speed(&r.particles_csv, DOMAIN_XY.0, DOMAIN_XY.1);
    let vmax = scene_f64(r, "max_particle_speed").unwrap_or(vcsv);
    let overlap = r.summary["scene"].get("max_contact_overlap").and_then(|o| o.as_f64().or_else(|| o.get("relative").and_then(Value::as_f64)));
    let (v, m) = match overlap {
        Some(o) => (o, format!("{o:.3e} of R; max particle speed {vmax:.2} m/s")),
        None => not_reported(
            "max_contact_overlap",
            format!("at the exchanges (particles.csv) {snap:.3e} of R, a lower bound; max particle speed at the exchanges {vcsv:.2} m/s (1 % at 7.2 m/s pair, 6.1 m/s wall)"),
        ),
    };
    figs.push(fig(format!("{tag} max_contact_overlap_over_1%R({m})"), excess(v, OVERLAP), 0.0, 0.0));

    // The substrate is deep enough: the melt at the end (the pool under the beam's last
    // position) stays two cells above its bottom
    let allowed = SUBSTRATE_BOTTOM + BOTTOM_CLEARANCE;
    match r.pool_bottom {
        Some(z) => figs.push(fig(
            format!("{tag} melt_below_allowed_depth(deepest melt z = {:.1} um, substrate bottom {:.0} um)", z * 1e6, SUBSTRATE_BOTTOM * 1e6),
            (allowed - z).max(0.0),
            0.0,
            0.0,
        )),
        None => println!("paper-track {tag}: no melt at the end: substrate depth not checked"),
    }

    // Ejected fraction, printed beside the paper's statement
    let n0 = r.summary["steps"].get(0).and_then(|s| s["n_particles"].as_f64()).unwrap_or(f64::NAN);
    let ejected = scene_f64(r, "particles_ejected").unwrap_or(f64::NAN);
    let melted = scene_f64(r, "particles_melted").unwrap_or(f64::NAN);
    println!(
        "paper-track {tag}: ejected {ejected:.0} of {n0:.0} particles ({:.1} %; rose by more than a diameter), melted {melted:.0}. Paper: {PAPER_FIG3}",
        100.0 * ejected / n0
    );
    figs
}

fn paper_track(quick: bool) -> Result<Vec<Figure>, Failure> {
    paper_track_with(quick, &Values::defaults("paper-track", PARAMS, quick))
}

fn paper_track_with(quick: bool, v: &Values) -> Result<Vec<Figure>, Failure> {
    let powers: Vec<f64> = v.text("powers").split(',').map(|p| p.parse().expect("a Choice of numbers")).collect();
    let end = v.num("end");
    // the quick tag names the default quick run only; any other end is in the figures' text
    let quick = quick && end == 2e-5 && powers == [300.0];
    let mut figs = Vec::new();
    let mut costs = Vec::new();
    // one after another (never at once: the benchmark's wall times, docs/paper-track.md)
    for &p in &powers {
        let r = run_power(p, end)?;
        costs.push((p, r.work_cpu, r.wall, r.cells, r.cpu));
        figs.extend(figures(&r, quick));
    }
    // The bound is on slmFoam's work CPU: on a shared machine the wall time and the spinning
    // in MPI waits follow the others' load (docs/paper-track.md).
    if let (Some(lo), Some(hi)) = (costs.iter().find(|c| c.0 == 150.0), costs.iter().find(|c| c.0 == 300.0)) {
        figs.push(Figure {
            name: "paper-track".into(),
            metric: format!(
                "cost_300W_over_150W(slmFoam work CPU {:.0} s / {:.0} s = {:.2}; all CPU {:.0} s / {:.0} s = {:.2}; wall {:.0} s / {:.0} s = {:.2}; {} cells, to {end:e} s, bound {COST_RATIO} on work CPU)",
                hi.1,
                lo.1,
                hi.1 / lo.1,
                hi.4,
                lo.4,
                hi.4 / lo.4,
                hi.2,
                lo.2,
                hi.2 / lo.2,
                hi.3
            ),
            value: (hi.1 / lo.1 - COST_RATIO).max(0.0),
            reference: 0.0,
            tolerance_pct: 0.0,
            wall: hi.2 + lo.2,
        });
    }
    Ok(figs)
}

#[cfg(test)]
mod tests {
    /// The 150 W run's block (2026-12-16, load 20; docs/paper-track.md), shortened: 2 x
    /// (100.13815 - 77.36306 - 0.01329954) = 45.52 s of work.
    #[test]
    fn work_cpu_is_the_stage_total_without_mpi_and_driver_wait() {
        let log = "Time = 3e-05\n\nStage times on 2 rank(s), 50000 cells (s; CPU max over ranks / mean, wall max; share of the largest rank CPU total); per rank: \"x\"\n    rest cpu 0.54415971 / 0.53948766 wall 4.7804427 share 0.49801118 %\n    mpi cpu 86.320215 / 77.36306 wall 762.10224 share 78.999661 %\n    driverWait cpu 0.023596042 / 0.01329954 wall 0.89324566 share 0.021594934 %\n    total cpu 109.26656 / 100.13815 wall 918.1638 share 100 %\n\nEnd\n";
        let w = super::work_cpu(log);
        assert!((w - 45.5235809).abs() < 1e-6, "{w}");
        assert!(super::work_cpu("no block").is_nan());
    }
}
