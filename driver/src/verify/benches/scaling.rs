//! `scaling`: strong scaling of the coupled paper single track (tutorials/paper/singleTrack,
//! 300 W, 50,000 cells of 8 um) at 1 and 2 CFD ranks (one DEM rank), side by side in one
//! run, from slmFoam's stage timers (postProcessing/stageTimes/rank<N>.dat, stageTimers.H).
//!
//! Cut to the first SLM_SCALING_STEPS coupling steps of 10 us (default 2, 20 us, the cut of
//! `validate paper-track --quick`): the laser is on from t = 0, the metal passes the
//! liquidus at about 9 us, nears boiling at about 13 us and the pool takes its first
//! particles in the second step, so every stage of the full track (painting and melting,
//! VoF, recoil- and Marangoni-driven flow, IB) is in the cut; what it leaves out is the
//! longer pool of the later track (docs/scaling.md). SLM_SCALING_PROCS
//! (default "1,2") lists the CFD rank counts; the first one is the reference; a count with
//! a trailing `y` (e.g. "1,2,2y,1,2,2y": interleaved, repeated) runs with `--mpi-yield on`.
//! SLM_SCALING_SPLIT (default "(1 N 1)", N the rank count) is the simple decomposition.
//!
//! The machine may be shared, so the wall time of a run is not its cost. Each stage is
//! read as CPU seconds per rank. Open MPI waits by polling, so the CPU of a rank that waits
//! for a descheduled neighbour grows with the machine's load; slmFoam therefore books the
//! time inside blocking MPI calls as the stage `mpi` (slmFoam/stageTimersMpi.C). The work of
//! a rank is its CPU outside `driverWait` (the DEM's turn) and `mpi`; the critical path of a
//! run is the largest work over its ranks; the speed-up is the reference's work per CFD step
//! over that critical path per CFD step (per CFD step: the runs may take a few more or fewer
//! sub-steps). It leaves out the communication a quiet machine would still pay; adding the
//! smallest rank MPI CPU gives a lower bound. The load average is printed with each run, the
//! speed-ups of busy CPU (MPI included) and wall time beside them.

use crate::error::Failure;
use crate::verify::benches::Bench;
use crate::verify::harness::{self, foam, Scratch};
use std::collections::BTreeMap;
use std::path::Path;
use std::process::Command;

pub const BENCHES: &[Bench] = &[Bench {
    name: "scaling",
    about: "paper single track (300 W, 50k cells), first 2 coupling steps at 1 and 2 CFD ranks: speed-up and per-rank stage shares (15-20 min on the loaded 2-core machine; see SLM_SCALING_*)",
    run: scaling,
}];

const CASE: &str = "paper/singleTrack";
const COUPLING_INTERVAL: f64 = 1e-5; // s, the tutorial's couplingProperties

/// One rank's table: stage -> (wall s, cpu s, calls), and "cells" -> (the rank's cells, 0, 0)
/// from the header line.
pub type StageTable = BTreeMap<String, (f64, f64, f64)>;

/// postProcessing/stageTimes/rank<N>.dat of a run, in rank order.
pub fn read_stage_tables(cfd: &Path) -> Result<Vec<StageTable>, Failure> {
    let dir = cfd.join("postProcessing/stageTimes");
    let mut out = Vec::new();
    for rank in 0.. {
        let file = dir.join(format!("rank{rank}.dat"));
        if !file.is_file() {
            break;
        }
        let text = std::fs::read_to_string(&file)?;
        let mut t = StageTable::new();
        // "# slmFoam stage times (stageTimers): rank R of P, N cells, end time T s"
        let cells = text
            .lines()
            .next()
            .and_then(|h| h.split(", ").find(|w| w.ends_with(" cells")))
            .and_then(|w| w.trim_end_matches(" cells").parse::<f64>().ok())
            .ok_or_else(|| Failure::output(&file, "first line: expected '..., N cells, ...'"))?;
        t.insert("cells".into(), (cells, 0.0, 0.0));
        for line in text.lines().filter(|l| !l.starts_with('#') && !l.trim().is_empty()) {
            let w: Vec<&str> = line.split_whitespace().collect();
            let num = |i: usize| -> Result<f64, Failure> {
                w.get(i).and_then(|v| v.parse().ok()).ok_or_else(|| Failure::output(&file, format!("line '{line}': expected 'stage wall_s cpu_s calls'")))
            };
            t.insert(w[0].to_string(), (num(1)?, num(2)?, num(3)?));
        }
        out.push(t);
    }
    if out.is_empty() {
        return Err(Failure::output(&dir, "no rank0.dat: slmFoam wrote no stage times"));
    }
    Ok(out)
}

fn load_average() -> f64 {
    std::fs::read_to_string("/proc/loadavg").ok().and_then(|s| s.split_whitespace().next().and_then(|v| v.parse().ok())).unwrap_or(f64::NAN)
}

struct Run {
    procs: usize,
    /// Run with `--mpi-yield on`.
    yields: bool,
    ranks: Vec<StageTable>,
    cfd_steps: f64,
    cells: f64,
    wall: f64,
    dem_wall: f64,
    load: (f64, f64),
}

impl Run {
    fn cpu(&self, rank: usize, stage: &str) -> f64 {
        self.ranks[rank].get(stage).map_or(0.0, |v| v.1)
    }
    /// CPU outside the wait for the driver, MPI included.
    fn busy(&self, rank: usize) -> f64 {
        self.cpu(rank, "total") - self.cpu(rank, "driverWait")
    }
    /// CPU of the rank's own work: busy less the time inside blocking MPI calls.
    fn work(&self, rank: usize) -> f64 {
        self.busy(rank) - self.cpu(rank, "mpi")
    }
    /// The critical path of the work: the largest work CPU over the ranks.
    fn critical(&self) -> f64 {
        (0..self.ranks.len()).map(|r| self.work(r)).fold(0.0, f64::max)
    }
    /// The same, plus the smallest MPI CPU of a rank (a rank that never waits still
    /// communicates: an upper bound of the quiet machine's communication).
    fn critical_with_mpi(&self) -> f64 {
        self.critical() + (0..self.ranks.len()).map(|r| self.cpu(r, "mpi")).fold(f64::INFINITY, f64::min)
    }
    fn stage_max(&self, stage: &str) -> f64 {
        (0..self.ranks.len()).map(|r| self.cpu(r, stage)).fold(0.0, f64::max)
    }
    fn busy_wall(&self) -> f64 {
        (0..self.ranks.len())
            .map(|r| self.ranks[r].get("total").map_or(0.0, |v| v.0) - self.ranks[r].get("driverWait").map_or(0.0, |v| v.0))
            .fold(0.0, f64::max)
    }
}

fn run_at(bed: &Path, procs: usize, yields: bool, steps: usize) -> Result<Run, Failure> {
    let s = Scratch::of(CASE)?;
    // the one bed made for the bench, so that both runs start from the same particles
    crate::preprocess::copy_dir(&bed.join("DEM"), &s.case.join("DEM"))?;
    let cfd = s.case.join("CFD");
    foam::set_entry(&cfd.join("constant/slmProperties"), "laser/power", "300")?;
    let end = format!("{:e}", steps as f64 * COUPLING_INTERVAL);
    foam::set_entry(&cfd.join("system/controlDict"), "endTime", &end)?;
    foam::set_entry(&cfd.join("system/controlDict"), "writeInterval", &end)?;
    foam::set_entry(&cfd.join("constant/couplingProperties"), "cfdProcs", &procs.to_string())?;
    if procs > 1 {
        // default across the track (y), as the tutorial's (1 2 1): each rank holds half
        // the pool and every laser column stays on one rank; SLM_SCALING_SPLIT (e.g.
        // "(1 1 N)") cuts the columns instead
        let split = std::env::var("SLM_SCALING_SPLIT").unwrap_or_else(|_| "(1 N 1)".into()).replace('N', &procs.to_string());
        let dd = cfd.join("system/decomposeParDict");
        foam::set_entry(&dd, "numberOfSubdomains", &procs.to_string())?;
        foam::set_entry(&dd, "coeffs/n", &split)?;
    }
    let l0 = load_average();
    let (summary, wall) = harness::run_case(&s.case, if yields { &["--mpi-yield", "on"] } else { &[] })?;
    let l1 = load_average();
    let ranks = read_stage_tables(&cfd)?;
    if ranks.len() != procs {
        return Err(Failure::output(&cfd.join("postProcessing/stageTimes"), format!("{} rank tables for {procs} CFD ranks", ranks.len())));
    }
    let st = summary["steps"].as_array().cloned().unwrap_or_default();
    let sum = |k: &str| st.iter().filter_map(|s| s[k].as_f64()).sum::<f64>();
    let cells = ranks.iter().map(|t| t["cells"].0).sum();
    Ok(Run { procs, yields, ranks, cfd_steps: sum("cfd_sub_steps"), cells, wall, dem_wall: sum("dem_wall"), load: (l0, l1) })
}

const STAGES: &[&str] =
    &["pressure", "alpha", "energy", "laserColumns", "momentum", "ibProjection", "painting", "exchange", "particleReductions", "rest", "mpi"];

fn scaling() -> Result<Vec<(String, f64, String)>, Failure> {
    let steps = std::env::var("SLM_SCALING_STEPS").ok().and_then(|v| v.parse().ok()).unwrap_or(2usize).max(1);
    let procs: Vec<(usize, bool)> = std::env::var("SLM_SCALING_PROCS")
        .unwrap_or_else(|_| "1,2".into())
        .split(',')
        .map(|p| {
            let p = p.trim();
            let (n, y) = p.strip_suffix('y').map_or((p, false), |n| (n, true));
            n.parse::<usize>().map(|n| (n, y)).map_err(|_| Failure::check("scaling", format!("SLM_SCALING_PROCS: bad rank count '{p}' (N or Ny)")))
        })
        .collect::<Result<_, _>>()?;
    if procs.is_empty() || procs.iter().any(|p| p.0 == 0) {
        return Err(Failure::check("scaling", "SLM_SCALING_PROCS: give rank counts >= 1, e.g. 1,2"));
    }

    let bed = Scratch::of(CASE)?;
    let out = crate::children::output(Command::new(std::env::current_exe()?).arg("powder").arg(&bed.case).arg("-q"))?;
    if !out.status.success() {
        return Err(Failure::program("slm-couple powder", &bed.case, out.status, String::from_utf8_lossy(&out.stderr)));
    }

    let mut out = vec![(
        "cut".to_string(),
        steps as f64,
        format!("coupling steps of {COUPLING_INTERVAL:e} s at 300 W (of the track's 34; liquidus at about 9 us, first melt events and recoil in step 2)"),
    )];
    let mut runs: Vec<Run> = Vec::new();
    for (k, &(p, y)) in procs.iter().enumerate() {
        let r = run_at(&bed.case, p, y, steps)?;
        // run k (from 1) of the list, so that repeated counts keep apart
        let tag = format!("run{}:cfd_procs={}{}", k + 1, r.procs, if r.yields { "y" } else { "" });
        out.push((format!("{tag} load_average_start_end"), r.load.0, format!("/ {:.2} (2 cores)", r.load.1)));
        out.push((format!("{tag} cfd_steps"), r.cfd_steps, format!("CFD time steps, {} cells", r.cells)));
        out.push((format!("{tag} wall"), r.wall, "s (whole slm-couple run, start-up included)".into()));
        out.push((format!("{tag} dem_wall"), r.dem_wall, "s (the DEM's turns, one rank; not shrunk by CFD ranks)".into()));
        for rank in 0..r.ranks.len() {
            out.push((format!("{tag} rank={rank} busy_cpu"), r.busy(rank), "s (CPU outside driverWait, MPI included)".into()));
            out.push((
                format!("{tag} rank={rank} mpi_cpu"),
                r.cpu(rank, "mpi"),
                "s (inside blocking MPI calls: communication and the wait for the other ranks)".into(),
            ));
            out.push((format!("{tag} rank={rank} work_cpu"), r.work(rank), "s (busy less MPI)".into()));
            // the MPI time by the stage that made the calls (rows mpiOf:<stage>), largest first
            let mut by_caller: Vec<(&str, (f64, f64, f64))> = r.ranks[rank].iter().filter_map(|(k, v)| Some((k.strip_prefix("mpiOf:")?, *v))).collect();
            by_caller.sort_by(|a, b| b.1 .1.total_cmp(&a.1 .1));
            for (stage, (_, cpu, calls)) in by_caller {
                out.push((
                    format!("{tag} rank={rank} mpi_of={stage}"),
                    cpu,
                    format!(
                        "s (inside blocking MPI calls made by {stage}: {calls:.0} calls, {:.2} per CFD step, {:.1} us each)",
                        calls / r.cfd_steps.max(1.0),
                        1e6 * cpu / calls.max(1.0)
                    ),
                ));
            }
        }
        let crit = r.critical();
        out.push((format!("{tag} critical_path_cpu"), crit, format!("s (work, max over ranks; {:.4e} s per CFD step)", crit / r.cfd_steps.max(1.0))));
        out.push((
            format!("{tag} cpu_per_cell_step"),
            crit * r.procs as f64 / (r.cells * r.cfd_steps.max(1.0)),
            "s (critical path x ranks / (cells x CFD steps))".into(),
        ));
        for st in STAGES {
            let m = r.stage_max(st);
            let mean = (0..r.ranks.len()).map(|k| r.cpu(k, st)).sum::<f64>() / r.ranks.len() as f64;
            out.push((
                format!("{tag} stage={st} share"),
                100.0 * m / crit.max(1e-30),
                format!("% of the critical path (cpu max {m:.3} s, mean {mean:.3} s; {:.3e} s per CFD step)", m / r.cfd_steps.max(1.0)),
            ));
        }
        out.push((
            format!("{tag} particle_sums_share"),
            100.0 * (r.stage_max("particleReductions") + r.stage_max("exchange")) / crit.max(1e-30),
            "% (exchange + per-particle reductions: receive, load integration, gather/scatter, send)".into(),
        ));
        runs.push(r);
    }
    let r1 = &runs[0];
    let c1 = r1.critical() / r1.cfd_steps.max(1.0);
    for (k, r) in runs.iter().enumerate().skip(1) {
        let cn = r.critical() / r.cfd_steps.max(1.0);
        let tag = format!("run{}:cfd_procs={}{}_vs_run1", k + 1, r.procs, if r.yields { "y" } else { "" });
        let cm = r.critical_with_mpi() / r.cfd_steps.max(1.0);
        out.push((
            format!("{tag} speedup_cpu_critical_path"),
            c1 / cn,
            format!("x (work CPU per CFD step, reference over max over ranks; ideal {:.0})", r.procs as f64 / r1.procs as f64),
        ));
        out.push((format!("{tag} speedup_cpu_with_least_mpi"), c1 / cm, "x (the same with the smallest rank MPI CPU added: a lower bound)".into()));
        out.push((format!("{tag} parallel_efficiency"), 100.0 * c1 / cn * r1.procs as f64 / r.procs as f64, "% (of the work critical path)".into()));
        let b1 = r1.busy(0) / r1.cfd_steps.max(1.0);
        let bn = (0..r.ranks.len()).map(|k| r.busy(k)).fold(0.0, f64::max) / r.cfd_steps.max(1.0);
        out.push((format!("{tag} speedup_busy_cpu"), b1 / bn, "x (MPI waits included: under load a rank polls while the other is descheduled)".into()));
        let w1 = r1.busy_wall() / r1.cfd_steps.max(1.0);
        let wn = r.busy_wall() / r.cfd_steps.max(1.0);
        out.push((
            format!("{tag} speedup_wall"),
            w1 / wn,
            format!(
                "x (busy wall per CFD step; meaningful on a quiet machine only: load {:.1}-{:.1} and {:.1}-{:.1})",
                r1.load.0, r1.load.1, r.load.0, r.load.1
            ),
        ));
        for st in ["laserColumns", "particleReductions", "exchange"] {
            let a = r1.stage_max(st) / r1.cfd_steps.max(1.0);
            let b = r.stage_max(st) / r.cfd_steps.max(1.0);
            out.push((
                format!("{tag} stage={st} cost_ratio"),
                if a > 0.0 { b / a } else { f64::NAN },
                format!("(per CFD step: {a:.3e} s at {} rank(s), {b:.3e} s at {}; ideal {:.2})", r1.procs, r.procs, r1.procs as f64 / r.procs as f64),
            ));
        }
    }
    Ok(out)
}
