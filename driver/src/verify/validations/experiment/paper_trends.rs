//! The paper's trends (issue 12, tests b and c), measured with the track metrics
//! (driver/src/metrics, docs/track-metrics.md) that every `line`/`tracks` run writes into
//! summary.json's `track_metrics`:
//!
//! * `paper-power-trend`: track width, remelt depth and track height grow from 150 to 300 W
//!   (tutorials/paper/singleTrack; Yu & Zhao, section 3.1: the tracks grow larger with power);
//! * `paper-hatch-trend`: the discontinuities' total length and the sticking particles are no
//!   larger at 75 % hatch (105 um) than at 125 % (175 um) (tutorials/paper/multiTrack; the
//!   paper, section 3.2: at 125 % discontinuity and sticking particles, at 75 % both gone).
//!
//! Each figure is a comparison (strict for the power, "no larger" for the hatch), a figure
//! that passes or fails; its line prints both values and their difference in cells (the
//! measurement resolution: one cell), and the paper's statement. A metric a run did not
//! produce (no solid track behind the pool) fails and says so.
//!
//! Full forms: the tutorials' 8 um cells; the power scene on a bed widened to 0.304 mm with
//! a cooling time after the track (the tutorial's own 0.2 mm bed and 3.4e-4 s end leave no
//! solid track, and the 300 W pool reaches its side walls). Quick forms: the same scenes on
//! 16 um cells (`coarsen`), the power scene likewise widened and cooled (docs/paper-studies.md
//! says why these sizes).

use crate::error::Failure;
use crate::verify::harness::{self, foam, Figure, Scratch};
use crate::verify::validations::Validation;
use serde_json::Value;
use std::path::Path;
use std::process::Command;
use std::time::Instant;

pub const VALIDATIONS: &[Validation] = &[
    Validation {
        name: "paper-power-trend",
        about: "the paper's single track at 150 and 300 W: track width, remelt depth and height grow with power (8 um cells, the 0.2 mm track on a 0.4 x 0.304 mm bed, to 1 ms; quick: 16 um cells, a 0.4 x 0.32 mm bed, to 0.7 ms)",
        run: power_trend,
    },
    Validation {
        name: "paper-hatch-trend",
        about: "the paper's three tracks at 125 % and 75 % hatch (175, 105 um): discontinuity length and sticking particles no larger at 75 % (quick: 16 um cells)",
        run: hatch_trend,
    },
];

const PAPER_POWER: &str = "Yu & Zhao, section 3.1 (150/200/300 W at 0.6 m/s): the track and its Marangoni ripples grow larger with power";
const PAPER_HATCH: &str = "Yu & Zhao, section 3.2 (Fig. 5): at 125 % hatch discontinuity and sticking particles at the step edge; at 75 % both gone";

/// Quick forms: the tutorials' 8 um cells doubled. The time-step limits scale as h^1.5
/// (the capillary limit, as `slm-couple resize` does), the coupling interval as h (a particle
/// moves the same fraction of a cell per exchange).
const QUICK_CELL: f64 = 16e-6; // m
/// The quick power scene: x 0..0.4 mm, y 0..0.32 mm, z -0.128..0.128 mm (25 x 20 x 16 =
/// 8,000 cells); the tutorial's track, x 0.1 -> 0.3 mm (0.2 mm, 3.33e-4 s at 0.6 m/s), along
/// y = 0.16 mm, then 367 us without the beam for the metal behind the pool to solidify. At
/// 8 um cells the 300 W pool was as wide as the tutorial's 0.2 mm domain after 160 us
/// (docs/paper-studies.md): the bed is widened to 0.32 mm. A longer track (0.4 mm, 12,800
/// cells) costs more per us than cooling does (the melt's speed sets the step while the
/// beam is on). Cooling: the earlier 67 us (endTime 4e-4 s) left 338 metal cells at or
/// above the solidus at 300 W, down from 467 at 3.5e-4 s (129 per 50 us): some 130 us more
/// at that rate, so 6.4e-4 s leaves about twice that (the rate falls as the bed warms).
/// 6.4e-4 s still left 9 metal cells at or above the solidus at 300 W (5 of the 11 stations
/// mushy, left out of the height); at 6.8e-4 s none (the same scene run on, 2026-12-17):
/// 7e-4 s, so that both powers are measured on all 11 stations. The crests did not move
/// (within 0.1 um from 6.4e-4 to 7e-4 s): only which stations count changed.
const QUICK_POWER_DOMAIN: [[f64; 2]; 3] = [[0.0, 4.0e-4], [0.0, 3.2e-4], [-1.28e-4, 1.28e-4]];
const QUICK_POWER_PATH: &str = "{ type line; start (1e-4 1.6e-4); end (3e-4 1.6e-4); speed 0.6; }";
const QUICK_POWER_END: f64 = 7e-4; // s: the track ends at 3.33e-4 s; 35 coupling steps of 2e-5 s
/// s: the pool history's resolution (the remelt depth is slmFoam's Tpeak, every time step,
/// since 2026-12-17; before, the deepest melt over these writes)
const QUICK_POWER_WRITE: f64 = 4e-5;
/// The hatch scenes, quick (tutorials/paper/multiTrack's domain and tracks, 0.32 x 0.56 x
/// 0.24 mm: 20 x 35 x 15 cells of 16 um) and full (the tutorial's 8 um cells), run with
/// `endWhenSolid yes` (couplingProperties): each ends at the first coupling step after the
/// third track (which ends at 6.0e-4 s) with no metal at or above the solidus, and at
/// HATCH_END at the latest. The tutorial's 6.2e-4 s leaves the third track molten; a fixed
/// 8.8e-4 s (280 us of cooling, near the 307 us the power scene first gave 300 W) left four
/// stations of track 2 molten at 105 um on 8 um cells (docs/paper-studies.md).
const HATCH_END: f64 = 1.2e-3; // s: the latest end, 600 us after the third track
/// The full power scene: the tutorial's 8 um cells, x 0..0.4 mm, y 0..0.304 mm (38 cells:
/// an even count, so the (1 2 1) cut is the track's mirror plane), z as the tutorial's; the
/// track along y = 0.152 mm, then 667 us without the beam. The tutorial's 0.2 mm bed held the
/// 300 W pool wall to wall (200 um wide at 3.4e-4 s, docs/paper-track.md); 0.304 mm leaves
/// about 50 um each side. 1e-3 s: the 150 W whole track at 8 um was solid at every station
/// by then and 15 of its 21 stations still mushy at 5e-4 s (docs/paper-track.md); 300 W took
/// about twice 150 W's time to solidify at 16 um (above).
const FULL_POWER_DOMAIN: [[f64; 2]; 3] = [[0.0, 4.0e-4], [0.0, 3.04e-4], [-2.0e-4, 1.2e-4]];
const FULL_CELL: f64 = 8e-6; // m: the tutorial's
const FULL_POWER_PATH: &str = "{ type line; start (1e-4 1.52e-4); end (3e-4 1.52e-4); speed 0.6; }";
const FULL_POWER_END: f64 = 1e-3; // s: 100 coupling steps of 1e-5 s
const FULL_POWER_WRITE: f64 = 1e-4; // s
const POWERS: [f64; 2] = [150.0, 300.0];
const HATCHES: [(f64, &str); 2] = [(1.75e-4, "125 %"), (1.05e-4, "75 %")];

/// The results of one run.
struct Run {
    label: String,
    summary: Value,
    wall: f64,
    cell: [f64; 3],
}

fn fmt_m(v: f64) -> String {
    format!("{:.1} um", v * 1e6)
}

/// Rewrite the scratch case's single hex block to cubes of `h`, over `domain` (x, y, z
/// ranges in m) or the case's own; scale the time-step limits and the coupling interval;
/// set the DEM scripts' bed extent lx, ly when the domain changed.
fn coarsen(case: &Path, h: f64, domain: Option<[[f64; 2]; 3]>) -> Result<(), Failure> {
    let dict = case.join("CFD/system/blockMeshDict");
    let scale: f64 = foam::entry(&dict, "scale").ok().and_then(|s| s.parse().ok()).unwrap_or(1.0);
    let nums = |s: &str| -> Vec<f64> { s.split(|c: char| c == '(' || c == ')' || c.is_whitespace()).filter_map(|x| x.parse().ok()).collect() };
    let v = nums(&foam::entry(&dict, "vertices")?);
    if v.len() != 24 {
        return Err(Failure::Entry { file: dict, entry: "vertices".into(), message: format!("{} numbers: expected the 8 vertices of one hex block", v.len()) });
    }
    let old_counts = nums(&foam::entry(&dict, "blocks")?);
    let range = |k: usize| {
        let c: Vec<f64> = (0..8).map(|i| v[3 * i + k] * scale).collect();
        [c.iter().copied().fold(f64::MAX, f64::min), c.iter().copied().fold(f64::MIN, f64::max)]
    };
    let own = [range(0), range(1), range(2)];
    let d = domain.unwrap_or(own);
    let mut counts = [0usize; 3];
    for k in 0..3 {
        let n = (d[k][1] - d[k][0]) / h;
        if (n - n.round()).abs() > 1e-6 || n.round() < 1.0 {
            return Err(Failure::Entry {
                file: dict.clone(),
                entry: "vertices".into(),
                message: format!("the {} extent {:e} m is not a whole number of {h:e} m cells", ["x", "y", "z"][k], d[k][1] - d[k][0]),
            });
        }
        counts[k] = n.round() as usize;
    }
    // the tutorials' vertex order: (x0 y0 z0) (x1 y0 z0) (x1 y1 z0) (x0 y1 z0), then z1
    let corner = |i: usize| {
        let (x, y, z) = ([0, 1, 1, 0][i % 4], [0, 0, 1, 1][i % 4], i / 4);
        format!("({} {} {})", d[0][x] / scale, d[1][y] / scale, d[2][z] / scale)
    };
    let order_ok = (0..8).all(|i| {
        let (x, y, z) = ([0, 1, 1, 0][i % 4], [0, 0, 1, 1][i % 4], i / 4);
        (v[3 * i] * scale - own[0][x]).abs() < 1e-12 && (v[3 * i + 1] * scale - own[1][y]).abs() < 1e-12 && (v[3 * i + 2] * scale - own[2][z]).abs() < 1e-12
    });
    if !order_ok || old_counts.len() < 11 {
        return Err(Failure::Entry {
            file: dict,
            entry: "vertices".into(),
            message: "expected one box-shaped hex block, vertices in blockMesh's order from the low corner".into(),
        });
    }
    let old_h = (own[0][1] - own[0][0]) / old_counts[8];
    foam::set_entry(&dict, "vertices", &format!("( {} )", (0..8).map(corner).collect::<Vec<_>>().join(" ")))?;
    foam::set_entry(&dict, "blocks", &format!("( hex (0 1 2 3 4 5 6 7) ({} {} {}) simpleGrading (1 1 1) )", counts[0], counts[1], counts[2]))?;
    let ratio = h / old_h;
    let control = case.join("CFD/system/controlDict");
    for e in ["deltaT", "maxDeltaT"] {
        let v: f64 = foam::entry(&control, e)?.parse().map_err(|_| Failure::Entry {
            file: control.clone(),
            entry: e.into(),
            message: "expected a number (s)".into(),
        })?;
        foam::set_entry(&control, e, &format!("{:e}", v * ratio.powf(1.5)))?;
    }
    let coupling = case.join("CFD/constant/couplingProperties");
    let ci: f64 = foam::entry(&coupling, "couplingInterval")?.parse().map_err(|_| Failure::Entry {
        file: coupling.clone(),
        entry: "couplingInterval".into(),
        message: "expected a number (s)".into(),
    })?;
    // a whole number of the DEM's 1 ns steps (DEM/in.liggghts_run)
    foam::set_entry(&coupling, "couplingInterval", &format!("{:e}", ((ci * ratio) / 1e-9).round() * 1e-9))?;
    if domain.is_some() {
        for s in ["in.liggghts_init", "in.liggghts_run"] {
            let p = case.join("DEM").join(s);
            let text = std::fs::read_to_string(&p)?;
            let mut found = 0;
            let out: Vec<String> = text
                .lines()
                .map(|l| {
                    let w: Vec<&str> = l.split_whitespace().collect();
                    if w.len() >= 4 && w[0] == "variable" && w[2] == "index" && (w[1] == "lx" || w[1] == "ly") {
                        found += 1;
                        let k = if w[1] == "lx" { 0 } else { 1 };
                        format!("variable        {} index {:e}", w[1], d[k][1] - d[k][0])
                    } else {
                        l.to_string()
                    }
                })
                .collect();
            if found != 2 {
                return Err(Failure::Entry {
                    file: p,
                    entry: "variable lx/ly".into(),
                    message: "expected 'variable lx index ...' and 'variable ly index ...' (the bed's extent)".into(),
                });
            }
            std::fs::write(&p, out.join("\n") + "\n")?;
        }
        let _ = std::fs::remove_dir_all(case.join("DEM/bed"));
    }
    Ok(())
}

/// The quick forms run slmFoam on one rank. The 2-rank 300 W quick run of 2026-12-16
/// (8,000 cells, load 15-18) spent 83 % of its slmFoam time in blocking MPI calls (1.04
/// million, about 1,900 per CFD step: stageTimers' `mpi`), while its compute stages were
/// balanced (37 core-s per rank, within 2 %); the 2.6x between the ranks' user CPU was the
/// wait, busy on one rank and yielding on the other, not the decomposition. At 4,000 cells
/// a rank the wait costs more than the second core gives on a shared machine.
fn serial(case: &Path) -> Result<(), Failure> {
    foam::set_entry(&case.join("CFD/constant/couplingProperties"), "cfdProcs", "1")?;
    foam::set_entry(&case.join("CFD/system/decomposeParDict"), "numberOfSubdomains", "1")
}

/// Make the bed and run the scratch case; the fields' cell size from blockMeshDict.
fn run(s: &Scratch, label: String) -> Result<Run, Failure> {
    let t0 = Instant::now();
    let out = crate::children::output(Command::new(std::env::current_exe()?).arg("powder").arg(&s.case).arg("-q"))?;
    if !out.status.success() {
        return Err(Failure::program("slm-couple powder", &s.case, out.status, String::from_utf8_lossy(&out.stderr)));
    }
    let powder = t0.elapsed().as_secs_f64();
    let (summary, wall) = harness::run_case(&s.case, &[])?;
    let cell = cell_size(&s.case);
    println!(
        "{label}: bed {powder:.1} s, run {wall:.1} s wall, {} coupling steps, slmFoam CPU {:.0} core-s",
        summary["steps_completed"],
        core_seconds(&summary, "slmFoam")
    );
    if let Some(e) = summary.get("error").filter(|e| !e.is_null()) {
        println!("{label}: the run reported an error: {e}");
    }
    Ok(Run { label, summary, wall: wall + powder, cell })
}

/// The programs' user-CPU core-seconds from summary.json (`programs`), when reported.
fn core_seconds(summary: &Value, program: &str) -> f64 {
    // `programs.NAME.user_cpu_seconds`: one entry per rank
    summary["programs"][program]["user_cpu_seconds"].as_array().map_or(f64::NAN, |v| v.iter().filter_map(Value::as_f64).sum())
}

fn cell_size(case: &Path) -> [f64; 3] {
    let dict = case.join("CFD/system/blockMeshDict");
    let nums = |s: &str| -> Vec<f64> { s.split(|c: char| c == '(' || c == ')' || c.is_whitespace()).filter_map(|x| x.parse().ok()).collect() };
    let scale: f64 = foam::entry(&dict, "scale").ok().and_then(|s| s.parse().ok()).unwrap_or(1.0);
    let (Ok(v), Ok(b)) = (foam::entry(&dict, "vertices"), foam::entry(&dict, "blocks")) else { return [f64::NAN; 3] };
    let (v, b) = (nums(&v), nums(&b));
    if v.len() != 24 || b.len() < 11 {
        return [f64::NAN; 3];
    }
    let span = |k: usize| (0..8).map(|i| v[3 * i + k]).fold(f64::MIN, f64::max) - (0..8).map(|i| v[3 * i + k]).fold(f64::MAX, f64::min);
    [span(0) * scale / b[8], span(1) * scale / b[9], span(2) * scale / b[10]]
}

/// A track's metric from summary.json (`track_metrics.tracks[i]`): `key` or `key.mean`.
fn track_metric(r: &Run, i: usize, key: &str) -> Option<f64> {
    let t = &r.summary["track_metrics"]["tracks"][i];
    let v = &t[key];
    v.as_f64().or_else(|| v["mean"].as_f64())
}

fn print_metrics(r: &Run) {
    let Some(tracks) = r.summary["track_metrics"]["tracks"].as_array() else {
        println!("{}: no track metrics in summary.json", r.label);
        return;
    };
    for (i, t) in tracks.iter().enumerate() {
        let g = |k: &str| t[k].as_f64().or_else(|| t[k]["mean"].as_f64()).map_or("none".to_string(), fmt_m);
        println!(
            "{} track {}: width {} (min {}), height {}, remelt depth {} ({}), ripple {} / {}, Sa {}, Sq {}, gaps {} ({}), sticking {}, molten stations {}",
            r.label,
            i + 1,
            g("track_width"),
            t["track_width"]["min"].as_f64().map_or("none".into(), fmt_m),
            g("track_height"),
            g("remelt_depth"),
            r.summary["track_metrics"]["remelt_source"].as_str().unwrap_or("written times"),
            g("ripple_wavelength"),
            g("ripple_amplitude"),
            g("roughness_sa"),
            g("roughness_sq"),
            t["discontinuities"]["count"],
            t["discontinuities"]["total_length"].as_f64().map_or("none".into(), fmt_m),
            t["sticking_particles"],
            t["molten_stations"],
        );
    }
    let p = &r.summary["track_metrics"]["particles"];
    println!("{} particles: melted {}, swept {}, collided {}, ejected {}, still {}", r.label, p["melted"], p["swept"], p["collided"], p["ejected"], p["still"]);
}

/// One comparison as a figure: value 0 when `holds`, 1 when not (NaN when a value is
/// missing); the line carries both values, the difference in cells and the statement.
fn comparison(name: &str, metric: &str, lo: (&str, Option<f64>), hi: (&str, Option<f64>), cell: f64, holds: fn(f64, f64) -> bool, wall: f64) -> Figure {
    let text = |v: Option<f64>| v.map_or("none (no solid track)".to_string(), fmt_m);
    let (value, diff) = match (lo.1, hi.1) {
        (Some(a), Some(b)) => (if holds(a, b) { 0.0 } else { 1.0 }, format!("{:+.1} um = {:+.2} cells of {:.0} um", (b - a) * 1e6, (b - a) / cell, cell * 1e6)),
        _ => (f64::NAN, "not measured".to_string()),
    };
    Figure {
        name: name.into(),
        metric: format!("{metric}({} {}, {} {}: {diff})", lo.0, text(lo.1), hi.0, text(hi.1)),
        value,
        reference: 0.0,
        tolerance_pct: 0.0,
        wall,
    }
}

/// Make a copy of tutorials/paper/singleTrack into the power scene at `power` W: the full
/// form (8 um, the widened bed, cooled to 1 ms, the tutorial's 2 CFD ranks) or the quick
/// one (16 um, one slmFoam rank).
fn power_case(case: &Path, power: f64, quick: bool) -> Result<(), Failure> {
    let slm = case.join("CFD/constant/slmProperties");
    foam::set_entry(&slm, "laser/power", &format!("{power}"))?;
    let (cell, domain, path, end, write) = if quick {
        (QUICK_CELL, QUICK_POWER_DOMAIN, QUICK_POWER_PATH, QUICK_POWER_END, QUICK_POWER_WRITE)
    } else {
        (FULL_CELL, FULL_POWER_DOMAIN, FULL_POWER_PATH, FULL_POWER_END, FULL_POWER_WRITE)
    };
    coarsen(case, cell, Some(domain))?;
    if quick {
        serial(case)?;
    }
    foam::set_entry(&slm, "laser/path", path)?;
    let cd = case.join("CFD/system/controlDict");
    foam::set_entry(&cd, "endTime", &format!("{end:e}"))?;
    foam::set_entry(&cd, "writeInterval", &format!("{write:e}"))
}

/// Make a copy of tutorials/paper/multiTrack into the hatch scene at `hatch` m: the
/// tutorial's mesh and ranks (full) or 16 um on one slmFoam rank (quick), both run on until
/// the metal is solid (endWhenSolid), HATCH_END at the latest.
fn hatch_case(case: &Path, hatch: f64, quick: bool) -> Result<(), Failure> {
    foam::set_entry(&case.join("CFD/constant/slmProperties"), "laser/path/hatch", &format!("{hatch:e}"))?;
    if quick {
        coarsen(case, QUICK_CELL, None)?;
        serial(case)?;
    }
    // both forms: the tutorial's 6.2e-4 s leaves the third track molten
    foam::set_entry(&case.join("CFD/constant/couplingProperties"), "endWhenSolid", "yes")?;
    foam::set_entry(&case.join("CFD/system/controlDict"), "endTime", &format!("{HATCH_END:e}"))
}

fn power_trend(quick: bool) -> Result<Vec<Figure>, Failure> {
    let name = "paper-power-trend";
    let mut runs = Vec::new();
    // one after another, never at once; the higher power first (its pool is the one that
    // may leave no solid track, so a failure shows early)
    for p in POWERS.iter().rev().copied() {
        let s = Scratch::of("paper/singleTrack")?;
        power_case(&s.case, p, quick)?;
        let r = run(&s, format!("{name} {p:.0} W{}", if quick { " quick" } else { "" }))?;
        print_metrics(&r);
        runs.push(r);
    }
    println!("{name}: paper: {PAPER_POWER}");
    let (hi, lo) = (&runs[0], &runs[1]);
    let wall = lo.wall + hi.wall;
    let grows: fn(f64, f64) -> bool = |a, b| b > a;
    let tag = |p: f64| format!("{p:.0} W");
    let (a, b) = (tag(POWERS[0]), tag(POWERS[1]));
    let lateral = lo.cell[1];
    let vertical = lo.cell[2];
    Ok(vec![
        comparison(name, "track_width_grows", (&a, track_metric(lo, 0, "track_width")), (&b, track_metric(hi, 0, "track_width")), lateral, grows, wall),
        comparison(name, "remelt_depth_grows", (&a, track_metric(lo, 0, "remelt_depth")), (&b, track_metric(hi, 0, "remelt_depth")), vertical, grows, wall),
        comparison(name, "track_height_grows", (&a, track_metric(lo, 0, "track_height")), (&b, track_metric(hi, 0, "track_height")), vertical, grows, wall),
    ])
}

/// Sum over the tracks of a per-track figure (None when no track has it).
fn over_tracks(r: &Run, f: impl Fn(&Value) -> Option<f64>) -> Option<f64> {
    let v: Vec<f64> = r.summary["track_metrics"]["tracks"].as_array()?.iter().filter_map(f).collect();
    if v.is_empty() {
        None
    } else {
        Some(v.iter().sum())
    }
}

fn hatch_trend(quick: bool) -> Result<Vec<Figure>, Failure> {
    let name = "paper-hatch-trend";
    let mut runs = Vec::new();
    for (hatch, pct) in HATCHES {
        let s = Scratch::of("paper/multiTrack")?;
        hatch_case(&s.case, hatch, quick)?;
        let r = run(&s, format!("{name} hatch {pct} ({:.0} um){}", hatch * 1e6, if quick { " quick" } else { "" }))?;
        print_metrics(&r);
        runs.push(r);
    }
    println!("{name}: paper: {PAPER_HATCH}");
    let (wide, narrow) = (&runs[0], &runs[1]);
    let wall = wide.wall + narrow.wall;
    let no_larger: fn(f64, f64) -> bool = |a, b| b <= a;
    // a track whose window is all molten has no gap figure: it is left out (its count of
    // molten stations is printed above)
    let gaps = |r: &Run| over_tracks(r, |t| t["track_width"]["mean"].as_f64().and_then(|_| t["discontinuities"]["total_length"].as_f64()));
    let sticking = |r: &Run| over_tracks(r, |t| t["sticking_particles"].as_f64());
    let cell = wide.cell[0];
    let (a, b) = (HATCHES[0].1, HATCHES[1].1);
    let mut figs = vec![comparison(name, "discontinuity_length_no_larger", (a, gaps(wide)), (b, gaps(narrow)), cell, no_larger, wall)];
    // counts, not lengths: printed as counts
    let (sw, sn) = (sticking(wide), sticking(narrow));
    figs.push(Figure {
        name: name.into(),
        metric: format!(
            "sticking_particles_no_larger({a} {}, {b} {})",
            sw.map_or("none".into(), |v| format!("{v:.0}")),
            sn.map_or("none".into(), |v| format!("{v:.0}"))
        ),
        value: match (sw, sn) {
            (Some(w), Some(n)) => {
                if n <= w {
                    0.0
                } else {
                    1.0
                }
            }
            _ => f64::NAN,
        },
        reference: 0.0,
        tolerance_pct: 0.0,
        wall,
    });
    Ok(figs)
}

#[cfg(test)]
mod tests {
    //! The scenes the two validations build, read back from the files (foamDictionary and
    //! the DEM scripts): the full forms are hour-long runs outside the default suite, so a
    //! wrong edit (a bed that does not match the mesh, a track off the mirror plane of the
    //! decomposition) would otherwise show only after that hour.
    use super::*;

    fn copy(rel: &str) -> (tempfile::TempDir, std::path::PathBuf) {
        let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tutorials").join(rel);
        let dir = tempfile::Builder::new().prefix("slm-trend-test-").tempdir().unwrap();
        let case = dir.path().join("case");
        crate::preprocess::copy_dir(&src, &case).unwrap();
        (dir, case)
    }

    fn num(case: &Path, file: &str, e: &str) -> f64 {
        foam::entry(&case.join(file), e).unwrap().parse().unwrap()
    }

    fn numbers(s: &str) -> Vec<f64> {
        s.split(|c: char| c == '(' || c == ')' || c.is_whitespace()).filter_map(|x| x.parse().ok()).collect()
    }

    /// (cell counts, [min, max] per axis in m) of the single hex block.
    fn mesh(case: &Path) -> ([f64; 3], [[f64; 2]; 3]) {
        let dict = case.join("CFD/system/blockMeshDict");
        let scale: f64 = foam::entry(&dict, "scale").map(|s| s.parse().unwrap()).unwrap_or(1.0);
        let v = numbers(&foam::entry(&dict, "vertices").unwrap());
        let b = numbers(&foam::entry(&dict, "blocks").unwrap());
        let r = |k: usize| {
            let c: Vec<f64> = (0..8).map(|i| v[3 * i + k] * scale).collect();
            [c.iter().copied().fold(f64::MAX, f64::min), c.iter().copied().fold(f64::MIN, f64::max)]
        };
        ([b[8], b[9], b[10]], [r(0), r(1), r(2)])
    }

    /// The DEM scripts' bed extent (`variable lx/ly index V`), both scripts.
    fn bed(case: &Path) -> Vec<(String, f64)> {
        let mut out = Vec::new();
        for s in ["in.liggghts_init", "in.liggghts_run"] {
            for l in std::fs::read_to_string(case.join("DEM").join(s)).unwrap().lines() {
                let w: Vec<&str> = l.split_whitespace().collect();
                if w.len() >= 4 && w[0] == "variable" && w[2] == "index" && (w[1] == "lx" || w[1] == "ly") {
                    out.push((format!("{s} {}", w[1]), w[3].parse().unwrap()));
                }
            }
        }
        out
    }

    /// Equal to foamDictionary's 6 written digits.
    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-5 * b.abs().max(1e-12)
    }

    fn check_power_scene(case: &Path, cell: f64, domain: [[f64; 2]; 3], track_y: f64, end: f64, ranks: f64) {
        let (n, d) = mesh(case);
        for k in 0..3 {
            assert!(close(d[k][0], domain[k][0]) && close(d[k][1], domain[k][1]), "axis {k}: {:?} against {:?}", d[k], domain[k]);
            assert!(close(n[k], (domain[k][1] - domain[k][0]) / cell), "axis {k}: {} cells of {cell:e} m over {:?}", n[k], d[k]);
        }
        // the bed is the CFD domain's x-y extent, in both DEM scripts
        let b = bed(case);
        assert_eq!(b.len(), 4, "{b:?}");
        for (what, v) in &b {
            let want = if what.ends_with("lx") { d[0][1] - d[0][0] } else { d[1][1] - d[1][0] };
            assert!(close(*v, want), "{what} = {v:e}, the mesh's extent is {want:e}");
        }
        assert!(!case.join("DEM/bed").exists(), "a bed made for the tutorial's extent was left in place");
        // the track on the y mid-plane: the (1 2 1) cut of the 2-rank forms is its mirror plane
        let slm = case.join("CFD/constant/slmProperties");
        let start = numbers(&foam::entry(&slm, "laser/path/start").unwrap());
        let stop = numbers(&foam::entry(&slm, "laser/path/end").unwrap());
        assert!(close(start[1], track_y) && close(stop[1], track_y), "track y {start:?} -> {stop:?}, expected {track_y:e}");
        assert!(close(track_y, 0.5 * (d[1][0] + d[1][1])), "the track y {track_y:e} is not the bed's mid-plane {:?}", d[1]);
        assert!((n[1] as usize).is_multiple_of(2), "an odd cell count across the track ({}) puts the 2-rank cut off its mirror plane", n[1]);
        assert!(start[0] > d[0][0] && stop[0] < d[0][1], "the track {start:?} -> {stop:?} leaves the domain {:?}", d[0]);
        assert!(close(num(case, "CFD/system/controlDict", "endTime"), end));
        assert_eq!(num(case, "CFD/constant/couplingProperties", "cfdProcs"), ranks);
        assert_eq!(num(case, "CFD/system/decomposeParDict", "numberOfSubdomains"), ranks);
    }

    /// The power scene at `power` W built from a fresh copy of the tutorial, with its
    /// time-step limit and coupling interval checked against the tutorial's scaled by
    /// (cell / 8 um)^1.5 and (cell / 8 um), as `coarsen` scales them.
    fn power_scene(power: f64, quick: bool, cell: f64) -> (tempfile::TempDir, std::path::PathBuf) {
        let (d, case) = copy("paper/singleTrack");
        let limits = |c: &Path| (num(c, "CFD/system/controlDict", "deltaT"), num(c, "CFD/constant/couplingProperties", "couplingInterval"));
        let (dt, ci) = limits(&case);
        power_case(&case, power, quick).unwrap();
        let ratio = cell / FULL_CELL;
        let (dt1, ci1) = limits(&case);
        // the capillary limit as h^1.5, the exchange as h (a grain crosses the same share of a cell)
        assert!(close(dt1, dt * ratio.powf(1.5)), "deltaT {dt1:e} from {dt:e} at {ratio} x the cell");
        assert!(close(ci1, ci * ratio), "couplingInterval {ci1:e} from {ci:e} at {ratio} x the cell");
        (d, case)
    }

    #[test]
    fn the_full_power_scene_is_the_widened_8um_bed_on_two_ranks_cooled_to_1ms() {
        let (_d, case) = power_scene(300.0, false, FULL_CELL);
        check_power_scene(&case, FULL_CELL, FULL_POWER_DOMAIN, 1.52e-4, FULL_POWER_END, 2.0);
        assert_eq!(mesh(&case).0, [50.0, 38.0, 40.0]);
        assert_eq!(num(&case, "CFD/constant/slmProperties", "laser/power"), 300.0);
        assert!(close(num(&case, "CFD/system/controlDict", "writeInterval"), FULL_POWER_WRITE));
    }

    #[test]
    fn the_quick_power_scene_is_16um_on_one_rank_with_its_limits_scaled() {
        let (_d, case) = power_scene(150.0, true, QUICK_CELL);
        check_power_scene(&case, QUICK_CELL, QUICK_POWER_DOMAIN, 1.6e-4, QUICK_POWER_END, 1.0);
        assert_eq!(mesh(&case).0, [25.0, 20.0, 16.0]);
    }

    #[test]
    fn the_hatch_scenes_keep_the_tutorials_bed_and_run_on_until_the_third_track_is_solid() {
        for quick in [false, true] {
            let (_d, case) = copy("paper/multiTrack");
            let (n0, d0) = mesh(&case);
            let bed0 = bed(&case);
            hatch_case(&case, 1.05e-4, quick).unwrap();
            let (n, d) = mesh(&case);
            assert_eq!(d, d0, "the domain must stay the tutorial's (quick {quick})");
            let f = if quick { 0.5 } else { 1.0 };
            assert_eq!(n, [n0[0] * f, n0[1] * f, n0[2] * f], "quick {quick}");
            assert_eq!(bed(&case), bed0);
            assert!(close(num(&case, "CFD/constant/slmProperties", "laser/path/hatch"), 1.05e-4));
            assert!(close(num(&case, "CFD/system/controlDict", "endTime"), HATCH_END));
            assert_eq!(foam::entry(&case.join("CFD/constant/couplingProperties"), "endWhenSolid").unwrap(), "yes");
            assert_eq!(num(&case, "CFD/constant/couplingProperties", "cfdProcs"), if quick { 1.0 } else { 2.0 });
        }
    }
}
