//! Issue 12: `remelt_depth` is the deepest melt below the original substrate surface over
//! the whole run, whatever the writeInterval (docs/track-metrics.md, "remelt_depth"), and it
//! agrees with the melt-pool history on a real run.
//!
//! The scene: the bare Ti-6Al-4V plate of tests/src/lib.rs's `foil_case` made 100 um thick
//! (10 um cells, 25 x 10 x 12), energy alone (conduction, the laser at the surface, latent
//! heat; no flow, no losses), 80 W along y = 0 (the symmetry plane) from x = 50 to 200 um at
//! 0.6 m/s (0.25 ms), then cooling to 0.5 ms. Run twice, differing only in writeInterval:
//! every coupling step (5e-5 s: the history samples the pool every 50 us) and at the end
//! only (nothing is molten then). slmFoam's Tpeak keeps every time step's metal maximum, so
//! both runs must give the same remelt depth, and it must not be above the history's deepest
//! pool bottom and within one cell of it (a write every 50 us catches the pool within a cell
//! of its deepest; the pool's bottom moves about 1 cell in 50 us at its deepest). The run
//! written at the end is also run on 2 CFD ranks (Tpeak decomposed and reconstructed) and
//! stopped by SIGTERM after the pool has solidified and continued with --restart (Tpeak read
//! back from the checkpoint): the same remelt depth.

use slm_tests::*;
use std::path::{Path, PathBuf};

const CELL: f64 = 1e-5; // m

fn plate(dir: &Path, name: &str, write_interval: &str) -> PathBuf {
    let root = foil_case(dir, name, "80");
    let cfd = root.join("CFD");
    let b = cfd.join("system/blockMeshDict");
    for (k, v) in [("nx", "25"), ("ny", "10"), ("nz", "12"), ("xmax", "0.25"), ("ymax", "0.1"), ("zmin", "-0.1"), ("zmax", "0.02")] {
        set_block_macro(&b, k, v);
    }
    let s = cfd.join("constant/slmProperties");
    set_entry(
        &s,
        "physics",
        "{ energy on; laser on; attenuation off; latentHeat on; convection off; radiation off; evaporation off; recoil off; flow off; buoyancy off; surfaceTension off; marangoni off; darcy off; }",
    );
    set_entry(&s, "laser/path", "{ type line; start (5e-5 0); end (2e-4 0); speed 0.6; }");
    let c = cfd.join("system/controlDict");
    set_entry(&c, "endTime", "5e-4");
    set_entry(&c, "writeInterval", write_interval);
    root
}

/// (remelt_depth, its source, the history's (t, depth) points) of a finished run.
fn remelt_and_history(root: &Path) -> (f64, String, Vec<(f64, f64)>) {
    let s = summary(root);
    let tm = &s["track_metrics"];
    let remelt = tm["tracks"][0]["remelt_depth"].as_f64().unwrap_or_else(|| panic!("no remelt_depth: {tm}"));
    let hist = tm["melt_pool_history"].as_array().unwrap().iter().map(|p| (p["t"].as_f64().unwrap(), p["depth"].as_f64().unwrap())).collect();
    (remelt, tm["remelt_source"].as_str().unwrap_or("").to_string(), hist)
}

#[test]
fn remelt_depth_is_the_whole_runs_deepest_melt_whatever_the_write_interval() {
    let d = tempfile::Builder::new().prefix("slm-test-").tempdir().unwrap();
    let often = plate(d.path(), "everyStep", "5e-5");
    let once = plate(d.path(), "atTheEnd", "5e-4");
    let ranks = plate(d.path(), "twoRanks", "5e-4");
    set_entry(&ranks.join("CFD/system/decomposeParDict"), "coeffs/n", "(2 1 1)");
    let parted = plate(d.path(), "restarted", "5e-4");
    for (root, extra) in [(&often, &[][..]), (&once, &[][..]), (&ranks, &["--cfd-procs", "2"][..])] {
        let t = std::time::Instant::now();
        let mut args = vec!["run", root.to_str().unwrap(), "--quiet"];
        args.extend(extra);
        let o = run(&args);
        assert!(o.status.success(), "run {} failed:\n{}", root.display(), text(&o));
        eprintln!("{}: {:.1} s wall", root.display(), t.elapsed().as_secs_f64());
    }
    // stopped after the pool has solidified (step 7 starts at 0.35 ms), continued to the end:
    // the continued part must take the run's Tpeak from the checkpoint, not from its T
    let o = run_stopped_by_sigterm_at_step(&parted, 7);
    assert_eq!(o.status.code(), Some(5), "expected exit 5 (interrupted):\n{}", text(&o));
    let o = run(&["run", parted.to_str().unwrap(), "--restart", "--quiet"]);
    assert!(o.status.success(), "the continued run failed:\n{}", text(&o));
    let (r_often, src_often, h_often) = remelt_and_history(&often);
    let (r_once, src_once, h_once) = remelt_and_history(&once);
    let (r_ranks, _, _) = remelt_and_history(&ranks);
    let (r_parted, _, _) = remelt_and_history(&parted);
    let deepest = h_often.iter().map(|p| p.1).fold(0.0, f64::max);
    eprintln!("remelt depth {r_often:e} m (written every step), {r_once:e} m (written at the end), {r_ranks:e} m (2 CFD ranks), {r_parted:e} m (stopped at step 7, continued); the history's deepest pool bottom {deepest:e} m; history {h_often:?}; at the end {h_once:?}");
    assert_eq!((src_often.as_str(), src_once.as_str()), ("Tpeak", "Tpeak"));
    // the scene melts below the surface, and at the end nothing is molten: the written times
    // alone would say 0
    assert!(deepest > CELL, "the history's deepest pool bottom {deepest:e} m: the scene should melt more than a cell deep");
    assert!(h_once.len() == 2 && h_once[1].1 == 0.0, "the run written at the end only should have no pool at the end: {h_once:?}");
    // not above any written pool bottom (the envelope's pool contains each time's), within a
    // cell of the deepest
    assert!(
        r_often >= deepest - 1e-12 && r_often - deepest <= CELL,
        "remelt depth {r_often:e} m against the history's deepest {deepest:e} m (cell {CELL:e} m)"
    );
    // the write times change only where a step is cut to hit them: the same melt within a
    // tenth of a cell
    assert!((r_once - r_often).abs() <= 0.1 * CELL, "remelt depth {r_once:e} m written at the end only, {r_often:e} m written every step");
    // decomposed (Tpeak per rank, reconstructed) and continued from a checkpoint: the serial
    // run's, within a tenth of a cell (the parallel solves' round-off; the restart continues
    // the same steps)
    assert!((r_ranks - r_once).abs() <= 0.1 * CELL, "remelt depth {r_ranks:e} m on 2 CFD ranks, {r_once:e} m serial");
    assert!((r_parted - r_once).abs() <= 0.1 * CELL, "remelt depth {r_parted:e} m stopped and continued, {r_once:e} m uninterrupted");
}
