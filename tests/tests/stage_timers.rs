//! slmFoam's stage timers (stageTimers.H; `slm-couple bench scaling`, docs/scaling.md) on
//! the main job's first 3 coupling steps on 2 CFD ranks: each rank's table must account for
//! the CFD's own clock of the steps, and each stage's scope must sit where it is said to.
//!
//! * Per rank, the time outside `driverWait` equals the sum of the steps' `cfd_wall` of
//!   summary.json (couplingInterface's clock from ADVANCE to DONE, independent of the
//!   timers) within 3 % (+ 0.1 s): a scope around the wrong call, or a wait for the driver
//!   charged to a stage, moves it by a whole DEM turn or a stage.
//! * The scope counts follow the PIMPLE settings: `alpha` and `momentum` once per outer
//!   corrector of each CFD step, `pressure` once per corrector, `energy` once for TEqn plus
//!   once per outer corrector (the enthalpy transport), `painting` once per coupling step.
//! * `rest` (outside every named stage) stays below 25 % of the busy time: the named
//!   stages say where the time goes.
//! * The rows `mpiOf:<stage>` (stage `mpi` by the stage that made the calls) add up to
//!   `mpi`, in seconds and in calls.

use slm_tests::*;
use std::collections::BTreeMap;
use std::path::Path;

/// stage -> (wall s, cpu s, calls) of postProcessing/stageTimes/rank<rank>.dat
fn table(cfd: &Path, rank: usize) -> BTreeMap<String, (f64, f64, f64)> {
    let file = cfd.join(format!("postProcessing/stageTimes/rank{rank}.dat"));
    let text = std::fs::read_to_string(&file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            let w: Vec<&str> = l.split_whitespace().collect();
            assert_eq!(w.len(), 4, "{}: line '{l}'", file.display());
            let v = |i: usize| w[i].parse::<f64>().unwrap_or_else(|_| panic!("{}: line '{l}'", file.display()));
            (w[0].to_string(), (v(1), v(2), v(3)))
        })
        .collect()
}

const STAGES: &[&str] =
    &["rest", "energy", "laserColumns", "alpha", "momentum", "pressure", "ibProjection", "painting", "exchange", "particleReductions", "mpi", "driverWait"];

#[test]
fn stage_times_account_for_the_cfd_steps_on_two_ranks() {
    let (_d, case) = scratch_case("singleTrack");
    let o = run(&["powder", case.to_str().unwrap(), "-q"]);
    assert!(o.status.success(), "powder failed:\n{}", text(&o));
    for e in ["endTime", "writeInterval"] {
        set_entry(&case.join("CFD/system/controlDict"), e, "3e-5");
    }
    let o = run(&["run", case.to_str().unwrap(), "--quiet", "--cfd-procs", "2"]);
    assert!(o.status.success(), "run failed:\n{}", text(&o));
    let s = summary(&case);
    let steps = s["steps"].as_array().unwrap();
    assert_eq!(steps.len(), 3, "coupling steps");
    let cfd_wall: f64 = steps.iter().map(|r| r["cfd_wall"].as_f64().unwrap()).sum();
    let sub_steps: f64 = steps.iter().map(|r| r["cfd_sub_steps"].as_f64().unwrap()).sum();
    let fv = case.join("CFD/system/fvSolution");
    let n_outer: f64 = entry(&fv, "PIMPLE/nOuterCorrectors").parse().unwrap();
    let n_corr: f64 = entry(&fv, "PIMPLE/nCorrectors").parse().unwrap();

    let cfd = case.join("CFD");
    assert!(!cfd.join("postProcessing/stageTimes/rank2.dat").exists(), "a third rank table on 2 ranks");
    for rank in 0..2 {
        let t = table(&cfd, rank);
        for st in STAGES.iter().chain(["total"].iter()) {
            assert!(t.contains_key(*st), "rank {rank}: stage {st} missing");
        }
        let total = t["total"].0;
        let summed: f64 = STAGES.iter().map(|st| t[*st].0).sum();
        assert!((summed - total).abs() <= 1e-6 * total, "rank {rank}: stages sum to {summed} s, total {total} s");

        // stage mpi split by the stage that made the blocking calls: the parts add up to it
        let by_caller: Vec<(f64, f64)> = t.iter().filter(|(k, _)| k.starts_with("mpiOf:")).map(|(_, v)| (v.0, v.2)).collect();
        assert!(!by_caller.is_empty(), "rank {rank}: no mpiOf:<stage> rows on 2 ranks");
        let (w, n) = by_caller.iter().fold((0.0, 0.0), |a, b| (a.0 + b.0, a.1 + b.1));
        assert!((w - t["mpi"].0).abs() <= 1e-6 * t["mpi"].0.max(1e-3), "rank {rank}: mpiOf rows sum to {w} s, mpi {} s", t["mpi"].0);
        assert_eq!(n, t["mpi"].2, "rank {rank}: mpiOf calls against mpi's");
        assert!(!t.contains_key("mpiOf:mpi") && !t.contains_key("mpiOf:driverWait"), "rank {rank}: mpi charged to mpi or driverWait");

        let busy = total - t["driverWait"].0;
        let tol = 0.03 * cfd_wall + 0.1;
        println!("rank {rank}: busy wall {busy:.3} s, steps' cfd_wall {cfd_wall:.3} s, rest {:.3} s, {sub_steps} CFD steps", t["rest"].0);
        assert!((busy - cfd_wall).abs() <= tol, "rank {rank}: busy wall {busy:.3} s against the steps' cfd_wall {cfd_wall:.3} s (tolerance {tol:.3} s)");

        let calls = |st: &str| t[st].2;
        assert_eq!(calls("alpha"), sub_steps * n_outer, "rank {rank}: alpha scopes");
        assert_eq!(calls("momentum"), sub_steps * n_outer, "rank {rank}: momentum scopes");
        assert_eq!(calls("pressure"), sub_steps * n_outer * n_corr, "rank {rank}: pressure scopes");
        assert_eq!(calls("energy"), sub_steps * (1.0 + n_outer), "rank {rank}: energy scopes");
        assert_eq!(calls("painting"), 3.0, "rank {rank}: painting scopes");
        assert!(t["rest"].0 < 0.25 * busy, "rank {rank}: rest {:.3} s of {busy:.3} s busy", t["rest"].0);
    }
}
