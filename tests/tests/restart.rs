//! Coupled checkpoints and continuing a run from them (docs/run-control.md, issue 11 item
//! 4): `checkpointInterval` and `--restart` refused when wrong, before anything is spawned;
//! a checkpoint every checkpointInterval steps and at SIGTERM, each complete (slmFoam's time
//! directory, LIGGGHTS's restart, the driver's state), the last two kept, a half-written one
//! never taken; the main job stopped by SIGTERM twice and continued each time ends as the
//! uninterrupted run.
//!
//! The checkpoint tests use the ib-melt case (24^3 cells of 10 um, a Ti-6Al-4V bath at
//! 2100 K around a 300 K particle, energy on, flow off; coupling steps of 1e-5 s). Its DEM
//! script makes its particles with create_atoms, so it cannot be continued (refused).

use slm_tests::*;
use std::path::{Path, PathBuf};

fn ib_melt(steps: usize, checkpoint_interval: &str) -> (tempfile::TempDir, PathBuf) {
    let (d, case) = scratch_case("validation/ibMelt");
    let end = format!("{:e}", steps as f64 * 1e-5);
    set_entry(&case.join("CFD/system/controlDict"), "endTime", &end);
    set_entry(&case.join("CFD/system/controlDict"), "writeInterval", &end);
    set_entry(&case.join("CFD/constant/couplingProperties"), "checkpointInterval", checkpoint_interval);
    (d, case)
}

/// `slm-couple run CASE --quiet EXTRA...` refused with exit 2 and every needle in the
/// message, the case unchanged and nothing spawned.
fn expect_refused(case: &Path, extra: &[&str], needles: &[&str]) -> String {
    let before = snapshot(case);
    let had_log = case.join("log.slmFoam").exists();
    let mut args = vec!["run", case.to_str().unwrap(), "--quiet"];
    args.extend_from_slice(extra);
    let o = run(&args);
    let t = text(&o);
    assert_eq!(o.status.code(), Some(2), "expected exit 2 (bad input), got {:?}:\n{t}", o.status.code());
    for n in needles {
        assert!(t.contains(n), "error message lacks '{n}':\n{t}");
    }
    assert_eq!(before, snapshot(case), "the case was changed by a run that was refused");
    // (snapshot: an earlier run's log is unchanged too)
    assert!(had_log || !case.join("log.slmFoam").exists(), "slmFoam was started");
    t
}

#[test]
fn checkpoint_interval_that_is_not_a_whole_number_of_steps_is_refused() {
    for bad in ["2.5", "1e-5", "-1", "often"] {
        let (_d, case) = ib_melt(4, bad);
        expect_refused(&case, &[], &["couplingProperties", "checkpointInterval", "whole number"]);
    }
}

#[test]
fn restart_without_a_checkpoint_is_refused() {
    let (_d, case) = ib_melt(4, "2");
    expect_refused(&case, &["--restart"], &["checkpoints", "complete", "checkpointInterval"]);
}

fn read_json(p: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))).unwrap()
}

/// A complete checkpoint after `steps` coupling steps of 1e-5 s: the marker, the driver's
/// state with that step count and time and one step record per step, slmFoam's time
/// directory of that time with its fields, LIGGGHTS's restart. Returns the state.
fn check_checkpoint(dir: &Path, steps: i64) -> serde_json::Value {
    assert!(dir.join("complete").is_file(), "{}: no 'complete' marker", dir.display());
    let st = read_json(&dir.join("state.json"));
    assert_eq!(st["steps_completed"].as_i64(), Some(steps), "{}", dir.display());
    let t = st["t_completed"].as_f64().unwrap();
    assert!((t - steps as f64 * 1e-5).abs() < 1e-15, "t_completed {t} after {steps} steps");
    assert_eq!(st["summary"]["steps"].as_array().unwrap().len() as i64, steps);
    let times: Vec<PathBuf> = std::fs::read_dir(dir.join("CFD"))
        .unwrap()
        .flatten()
        .filter(|e| e.file_name().to_string_lossy().parse::<f64>().map(|x| (x - t).abs() < 1e-15).unwrap_or(false))
        .map(|e| e.path())
        .collect();
    assert_eq!(times.len(), 1, "{}: expected the CFD time directory {t}", dir.display());
    for f in ["T", "U", "p_rgh", "alpha.metal"] {
        assert!(times[0].join(f).is_file(), "{}: no {f}", times[0].display());
    }
    assert!(dir.join("DEM/restart.dem").is_file(), "{}: no LIGGGHTS restart", dir.display());
    check_ledger_totals(dir.parent().unwrap().parent().unwrap(), &times[0]);
    st
}

/// The number after `key` in a line of words ("... absorbed 0.0123 J ...").
fn number_after(line: &str, key: &str) -> f64 {
    let w: Vec<&str> = line.split_whitespace().collect();
    let i = w.iter().position(|x| *x == key).unwrap_or_else(|| panic!("no '{key}' in: {line}"));
    w[i + 1].parse().unwrap_or_else(|_| panic!("'{key}' is not followed by a number in: {line}"))
}

/// The ledger's cumulative totals in the checkpoint (uniform/energyLedger) are those
/// slmFoam's log printed at the end of the step before its CHECKPOINT (10 digits there).
fn check_ledger_totals(case: &Path, time_dir: &Path) {
    let totals =
        std::fs::read_to_string(time_dir.join("uniform/energyLedger")).unwrap_or_else(|e| panic!("{}: no uniform/energyLedger: {e}", time_dir.display()));
    let saved = |k: &str| -> f64 {
        let line = totals.lines().find(|l| l.split_whitespace().next() == Some(k)).unwrap_or_else(|| panic!("energyLedger has no {k}"));
        line.split_whitespace().nth(1).unwrap().trim_end_matches(';').parse().unwrap()
    };
    let log = std::fs::read_to_string(case.join("log.slmFoam")).unwrap();
    let name = time_dir.file_name().unwrap().to_string_lossy();
    let at = log.find(&format!("Coupling: CHECKPOINT at time {name}\n")).unwrap_or_else(|| panic!("log.slmFoam has no CHECKPOINT at {name}"));
    let before = &log[..at];
    let cumulative = before.lines().rev().find(|l| l.starts_with("Energy ledger: cumulative")).unwrap();
    let moved = before.lines().rev().find(|l| l.starts_with("Energy ledger: moved")).unwrap();
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * a.abs().max(b.abs()) + 1e-18;
    for (k, logged) in [
        ("absorbed", number_after(cumulative, "absorbed")),
        ("losses", number_after(cumulative, "losses")),
        ("error", number_after(cumulative, "error")),
        ("painting", number_after(moved, "painting")),
        ("melt", number_after(moved, "melt")),
        ("cellSteps", number_after(moved, "of")),
    ] {
        assert!(close(saved(k), logged), "{}: energyLedger {k} {} but the log says {logged}", time_dir.display(), saved(k));
    }
    assert!(saved("cellSteps") > 0.0, "the energy equation ran no cell-step before the checkpoint");
}

/// 5 steps, checkpointInterval 2: checkpoints after steps 2 and 4 (none after the last
/// step, the run is then complete), each holding what the run had at that step: its step
/// records are the final summary's first records, figure for figure.
#[test]
fn a_checkpoint_every_interval_holds_the_run_so_far() {
    let (_d, case) = ib_melt(5, "2");
    let o = run(&["run", case.to_str().unwrap(), "--quiet"]);
    assert!(o.status.success(), "run failed:\n{}", text(&o));
    let s = summary(&case);
    let all: Vec<i64> = std::fs::read_dir(case.join("checkpoints"))
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().parse::<i64>().expect("only complete checkpoints are left"))
        .collect::<std::collections::BTreeSet<_>>()
        .into_iter()
        .collect();
    assert_eq!(all, vec![2, 4]);
    for steps in [2, 4] {
        let st = check_checkpoint(&case.join(format!("checkpoints/{steps}")), steps);
        for (a, b) in st["summary"]["steps"].as_array().unwrap().iter().zip(s["steps"].as_array().unwrap()) {
            for key in ["step", "t1", "n_particles", "n_melted", "cfd_sub_steps", "peak_metal_temperature", "ledger_error", "cell_steps"] {
                assert_eq!(a[key], b[key], "checkpoint {steps}, step {}: {key}", a["step"]);
            }
        }
        let melted: i64 = s["steps"].as_array().unwrap()[..steps as usize].iter().map(|r| r["n_melted"].as_i64().unwrap()).sum();
        assert_eq!(st["melt_events"].as_array().unwrap().len() as i64, melted);
        // the DEM's particles of the last step less those melted in it
        let last = &s["steps"][steps as usize - 1];
        let left = last["n_particles"].as_i64().unwrap() - last["n_melted"].as_i64().unwrap();
        assert_eq!(st["particle_ids"].as_array().unwrap().len() as i64, left);
    }
}

/// SIGTERM while 30 steps run, no checkpointInterval: the driver finishes the step, writes a
/// checkpoint of it, stops the solvers and exits 5. A checkpoint folder cut short (no marker,
/// or still the temporary name) is not taken by --restart: the complete one is named.
#[test]
fn sigterm_writes_a_checkpoint_and_a_half_written_one_is_not_taken() {
    let (_d, case) = ib_melt(30, "0");
    let o = run_stopped_by_sigterm_at_step(&case, 3);
    let out = text(&o);
    assert_eq!(o.status.code(), Some(5), "expected exit 5 (interrupted):\n{out}");
    let s = summary(&case);
    let done = s["steps_completed"].as_i64().unwrap();
    assert!((4..30).contains(&done), "steps completed: {done}");
    let st = check_checkpoint(&case.join(format!("checkpoints/{done}")), done);
    assert_eq!(st["summary"]["interrupted"], "SIGTERM");

    // cut-short checkpoints of later steps: a marker-less folder and a temporary one
    std::fs::create_dir_all(case.join("checkpoints/99/CFD")).unwrap();
    std::fs::create_dir_all(case.join("checkpoints/.tmp-100")).unwrap();
    std::fs::write(case.join("checkpoints/.tmp-100/complete"), "100\n").unwrap();
    // ib-melt's DEM script makes its particles itself: refused, naming the complete checkpoint
    let t = expect_refused(&case, &["--restart"], &[&format!("checkpoints/{done}"), "create_atoms", "read_restart"]);
    assert!(!t.contains("checkpoints/99") && !t.contains(".tmp-100"), "a half-written checkpoint was taken:\n{t}");
    // --restart with --overwrite would remove what it continues
    expect_refused(&case, &["--restart", "--overwrite"], &["--restart", "--overwrite"]);
}

/// Every particle still there at the last recorded step of particles.csv: id -> (centre,
/// radius); and the step numbers of its rows, in file order.
fn final_positions(case: &Path) -> (std::collections::BTreeMap<i64, ([f64; 3], f64)>, Vec<i64>) {
    let rows = particle_rows(case);
    let mut steps: Vec<i64> = rows.iter().map(|r| r.0).collect();
    steps.dedup();
    let last = *steps.last().unwrap();
    (rows.into_iter().filter(|r| r.0 == last).map(|r| (r.1, (r.2, r.3))).collect(), steps)
}

type Positions = std::collections::BTreeMap<i64, ([f64; 3], f64)>;

/// The particle of `p0` (the uninterrupted run's) farthest from its place in `p`, in
/// diameters, and its id; every particle of p0 must be in p.
fn worst_displacement(p0: &Positions, p: &Positions) -> (f64, i64) {
    let mut worst = (0.0f64, 0i64);
    for (id, (x0, r)) in p0 {
        let (x, _) = p.get(id).unwrap_or_else(|| panic!("particle {id} missing from the continued run"));
        let d = ((0..3).map(|i| (x[i] - x0[i]).powi(2)).sum::<f64>()).sqrt() / (2.0 * r);
        if d > worst.0 {
            worst = (d, *id);
        }
    }
    worst
}

fn scene(s: &serde_json::Value, k: &str) -> f64 {
    s["scene"][k].as_f64().unwrap_or_else(|| panic!("summary scene.{k} missing: {}", s["scene"]))
}

/// The main job twice, on one powder bed (made once, copied), both ending at `end` s: the
/// copy that runs straight through and the copy that is stopped and continued.
fn two_copies_of_the_main_job(end: &str) -> ((tempfile::TempDir, PathBuf), (tempfile::TempDir, PathBuf)) {
    let (d, whole) = scratch_case("singleTrack");
    let o = run(&["powder", whole.to_str().unwrap(), "-q"]);
    assert!(o.status.success(), "powder failed:\n{}", text(&o));
    let (d2, parted) = scratch_case("singleTrack");
    copy_tree(&whole.join("DEM/bed"), &parted.join("DEM/bed"));
    for case in [&whole, &parted] {
        for e in ["endTime", "writeInterval"] {
            set_entry(&case.join("CFD/system/controlDict"), e, end);
        }
    }
    ((d, whole), (d2, parted))
}

/// `whole` run straight through, `parted` stopped by SIGTERM at coupling step `step` (exit 5):
/// the straight run's summary and the steps the stopped one completed.
fn straight_and_stopped(whole: &Path, parted: &Path, step: u32) -> (serde_json::Value, i64) {
    let o = run(&["run", whole.to_str().unwrap(), "--quiet"]);
    assert!(o.status.success(), "the uninterrupted run failed:\n{}", text(&o));
    let o = run_stopped_by_sigterm_at_step(parted, step);
    assert_eq!(o.status.code(), Some(5), "expected exit 5 (interrupted):\n{}", text(&o));
    (summary(whole), summary(parted)["steps_completed"].as_i64().unwrap())
}

/// `slm-couple run CASE --restart`, stopped by SIGTERM at coupling step `stop` (None: to
/// the end); its exit code must be `code`.
fn continue_run(case: &Path, stop: Option<u32>, code: i32) -> serde_json::Value {
    let o = match stop {
        Some(k) => run_with_sigterm_at_step(case, &["--restart"], k),
        None => run(&["run", case.to_str().unwrap(), "--restart", "--quiet"]),
    };
    assert_eq!(o.status.code(), Some(code), "continued run: expected exit {code}:\n{}", text(&o));
    summary(case)
}

/// The main job's first 12 of 28 coupling steps (1.2e-4 s; melt events at steps 6, 7 and
/// 10 on the bed `slm-couple powder` makes here), once straight through and once stopped by
/// SIGTERM at step 8, continued with --restart, stopped again at step 9 and continued to the
/// end. The parted run must end as the whole one: step count and time equal, melted count
/// equal, melt pool within one cell, the ledger closing over the whole run, the unmelted
/// particles where the whole run has them (1 % of a diameter; how close is printed). Before
/// the first continued part a cut-short checkpoint after more steps is planted: the complete
/// one is taken.
#[test]
fn the_main_job_stopped_twice_and_continued_ends_as_the_uninterrupted_run() {
    let ((_d, whole), (_d2, parted)) = two_copies_of_the_main_job("1.2e-4");
    // part 1: stopped while step 8 runs
    let (s0, first) = straight_and_stopped(&whole, &parted, 8);
    assert!((9..11).contains(&first), "part 1 completed {first} steps");
    std::fs::create_dir_all(parted.join("checkpoints/99/CFD")).unwrap();
    std::fs::create_dir_all(parted.join("checkpoints/.tmp-100")).unwrap();
    std::fs::write(parted.join("checkpoints/.tmp-100/complete"), "100\n").unwrap();

    // part 2: continued, stopped again at step 9 (or at once, should part 1 have run it)
    let s = continue_run(&parted, Some(first as u32), 5);
    let second = s["steps_completed"].as_i64().unwrap();
    assert_eq!(s["continued"][0]["from_step"].as_i64(), Some(first), "part 2 did not continue from the complete checkpoint");
    assert!(second > first && second < 12, "part 2 ended after {second} steps");
    std::fs::remove_dir_all(parted.join("checkpoints/99")).unwrap();
    std::fs::remove_dir_all(parted.join("checkpoints/.tmp-100")).unwrap();

    // part 3: to the end
    let s = continue_run(&parted, None, 0);
    assert_eq!(s["continued"].as_array().unwrap().len(), 2);
    assert_eq!(s["continued"][1]["from_step"].as_i64(), Some(second));
    assert!(s["interrupted"].is_null(), "the finished run still says interrupted: {}", s["interrupted"]);

    assert_eq!(s["steps_completed"], s0["steps_completed"]);
    assert_eq!(s["t_completed"].as_f64(), s0["t_completed"].as_f64());
    let steps: Vec<i64> = s["steps"].as_array().unwrap().iter().map(|r| r["step"].as_i64().unwrap()).collect();
    assert_eq!(steps, (0..12).collect::<Vec<_>>(), "one step record per step");
    let m0 = scene(&s0, "particles_melted");
    assert!(m0 > 0.0, "no melt event in the uninterrupted run");
    let melted_at = |s: &serde_json::Value, a: i64, b: i64| -> i64 {
        s["steps"].as_array().unwrap()[a as usize..b as usize].iter().map(|r| r["n_melted"].as_i64().unwrap()).sum()
    };
    assert!(melted_at(&s0, 0, first) > 0 && melted_at(&s0, first, 12) > 0, "melt events are not on both sides of the stop");
    let compared = assert_continued_as_uninterrupted(&s0, &s, first);

    let (p0, steps0) = final_positions(&whole);
    let (p, steps1) = final_positions(&parted);
    assert_eq!(steps1, steps0, "particles.csv: the continued run's rows are not one per recorded step");
    let (mut worst, mut equal, mut both) = ((0.0f64, 0i64), 0, 0);
    for (id, (x0, r)) in &p0 {
        let Some((x, _)) = p.get(id) else { continue };
        both += 1;
        equal += (x == x0) as i32;
        let d = ((0..3).map(|i| (x[i] - x0[i]).powi(2)).sum::<f64>()).sqrt() / (2.0 * r);
        if d > worst.0 {
            worst = (d, *id);
        }
    }
    assert_eq!(both, p0.len(), "particles in both runs");
    let figures = format!(
        "stops after steps {first} and {second}; {compared} / {}; \
         unmelted particles {both}, {equal} at the same position to the digit, worst {:.3e} % of a diameter (particle {}); \
         startup of the continued parts {} s and {} s (wall: parted {} s, whole {} s)",
        scene(&s0, "energy_ledger_error"),
        100.0 * worst.0,
        worst.1,
        s["continued"][0]["startup_seconds"],
        s["continued"][1]["startup_seconds"],
        s["wall_seconds"],
        s0["wall_seconds"]
    );
    eprintln!("{figures}");
    assert!(worst.0 <= 0.01, "particle {} ends {:.3} % of its diameter from the uninterrupted run's position\n{figures}", worst.1, 100.0 * worst.0);
}

/// `slm-couple run CASE`, SIGTERM while coupling step `step` runs.
fn stopped_at_step(case: &Path, step: u32) -> std::process::Output {
    run_with_sigterm_at_step(case, &[], step)
}

/// The main job's first 7 coupling steps on 2 CFD ranks (the tutorial's simple (2 1 1), a cut
/// across the track; one DEM rank), once straight through and once stopped by SIGTERM while
/// step 3 runs and continued with --restart from the decomposed checkpoint (every
/// CFD/processorN/<time>). The parted run must end as the whole 2-rank run, with the bounds of
/// the serial test above: step count and time equal, melted count equal, melt pool within
/// one cell, ledger closing, absorbed within 1 %, the unmelted particles within 1 % of a
/// diameter. The first melt event (step 6) comes after the stop, so the continued part melts
/// from the restored pool; melt events before a stop are the serial test's. Cut to 7 steps
/// for the suite's time: a 2-rank step costs 1-1.5 min here under the load of eight sessions.
#[test]
fn the_main_job_on_two_cfd_ranks_stopped_and_continued_ends_as_the_uninterrupted_run() {
    let ((_d, whole), (_d2, parted)) = two_copies_of_the_main_job("7e-5");
    for case in [&whole, &parted] {
        // in couplingProperties, not --cfd-procs: the continued run reads the same count
        set_entry(&case.join("CFD/constant/couplingProperties"), "cfdProcs", "2");
    }
    let o = run(&["run", whole.to_str().unwrap(), "--quiet"]);
    assert!(o.status.success(), "the uninterrupted 2-rank run failed:\n{}", text(&o));
    let s0 = summary(&whole);
    assert_eq!(s0["programs"]["slmFoam"]["ranks"], 2);

    let o = stopped_at_step(&parted, 3);
    assert_eq!(o.status.code(), Some(5), "expected exit 5 (interrupted):\n{}", text(&o));
    let first = summary(&parted)["steps_completed"].as_i64().unwrap();
    assert!((4..6).contains(&first), "part 1 completed {first} steps");
    let ck = parted.join(format!("checkpoints/{first}/CFD"));
    for r in 0..2 {
        assert!(ck.join(format!("processor{r}")).is_dir(), "{}: no processor{r}", ck.display());
    }

    let s = continue_run(&parted, None, 0);
    assert_eq!(s["continued"][0]["from_step"].as_i64(), Some(first));
    assert_eq!(s["programs"]["slmFoam"]["ranks"], 2);
    assert!(s["interrupted"].is_null(), "the finished run still says interrupted: {}", s["interrupted"]);
    assert_eq!(s["steps_completed"], s0["steps_completed"]);
    assert_eq!(s["t_completed"].as_f64(), s0["t_completed"].as_f64());
    let steps: Vec<i64> = s["steps"].as_array().unwrap().iter().map(|r| r["step"].as_i64().unwrap()).collect();
    assert_eq!(steps, (0..7).collect::<Vec<_>>(), "one step record per step");
    let melted_at = |s: &serde_json::Value, a: i64, b: i64| -> i64 {
        s["steps"].as_array().unwrap()[a as usize..b as usize].iter().map(|r| r["n_melted"].as_i64().unwrap()).sum()
    };
    assert!(melted_at(&s0, first, 7) > 0, "no melt event after the stop");
    let compared = assert_continued_as_uninterrupted(&s0, &s, first);
    let (p0, steps0) = final_positions(&whole);
    let (p, steps1) = final_positions(&parted);
    assert_eq!(steps1, steps0, "particles.csv: the continued run's rows are not one per recorded step");
    let worst = worst_displacement(&p0, &p);
    let figures = format!(
        "2 CFD ranks: stop after step {first}; {compared} / {}; \
         worst unmelted {:.3e} % of a diameter (particle {}); startup of the continued part {} s (wall: parted {} s, whole {} s)",
        scene(&s0, "energy_ledger_error"),
        100.0 * worst.0,
        worst.1,
        s["continued"][0]["startup_seconds"],
        s["wall_seconds"],
        s0["wall_seconds"]
    );
    eprintln!("{figures}");
    assert!(worst.0 <= 0.01, "particle {} ends {:.3} % of its diameter from the uninterrupted run's position\n{figures}", worst.1, 100.0 * worst.0);
}

/// A continued run (summary `s`) against the uninterrupted one (`s0`), `first` steps done
/// before the first stop: melted equal, the melt pool within one cell (12.5 um), the ledger
/// within 1 % over the whole run, absorbed within 1 %, and the steps before the stop the
/// same run. Returns the figures compared, continued / uninterrupted, for the test's line.
fn assert_continued_as_uninterrupted(s0: &serde_json::Value, s: &serde_json::Value, first: i64) -> String {
    let (m0, m) = (scene(s0, "particles_melted"), scene(s, "particles_melted"));
    assert_eq!(m, m0, "melted: {m} continued, {m0} uninterrupted");
    let cell = 0.5e-3 / 40.0;
    let pool = |s: &serde_json::Value| -> Vec<f64> { s["scene"]["melt_pool"].as_array().expect("a melt pool").iter().map(|v| v.as_f64().unwrap()).collect() };
    let (pool0, pool1) = (pool(s0), pool(s));
    for k in 0..3 {
        assert!((pool1[k] - pool0[k]).abs() <= cell * (1.0 + 1e-9), "melt pool {pool1:?} continued, {pool0:?} uninterrupted (cell {cell} m)");
    }
    let e = scene(s, "energy_ledger_error");
    assert!(e.abs() <= 0.01, "ledger error {e} over the continued run");
    let (a0, a) = (scene(s0, "laser_energy_absorbed_j"), scene(s, "laser_energy_absorbed_j"));
    assert!((a - a0).abs() <= 0.01 * a0, "absorbed {a} J continued, {a0} J uninterrupted");
    for k in 0..first as usize {
        for key in ["n_particles", "n_melted", "cfd_sub_steps", "peak_metal_temperature", "ledger_error"] {
            assert_eq!(s["steps"][k][key], s0["steps"][k][key], "step {k}: {key}");
        }
    }
    format!("melted {m} / {m0}; pool {pool1:?} / {pool0:?}; absorbed {a} / {a0} J; ledger {e}")
}

/// The main job's DEM script made to read its bed as data, as the paper tutorials do.
fn read_bed_as_data(case: &Path) {
    let p = case.join("DEM/in.liggghts_run");
    let t = std::fs::read_to_string(&p).unwrap();
    let from = "read_restart    bed/restart.bed";
    assert!(t.contains(from), "{}: no `{from}` line", p.display());
    // the data file carries no boundary; the restart did (f f f, in.liggghts_init)
    std::fs::write(&p, t.replacen(from, "boundary        f f f\nread_data       bed/bed.data", 1)).unwrap();
}

/// A DEM script whose bed comes from `read_data FILE` (as the paper tutorials read theirs,
/// without the softened bed's contact history) can be continued: slm-dem reads the
/// checkpoint's restart on that line. The main job's first 8 coupling steps (melt events at
/// steps 6 and 7) with its bed read as data, straight through and stopped by SIGTERM at
/// step 4 and continued: equal step count and time, every step before the stop equal to the
/// digit, the melted count equal, the ledger and the absorbed energy within 1 %, and the
/// particles where the straight run has them (1 % of a diameter).
#[test]
fn a_bed_read_as_data_is_continued_as_the_uninterrupted_run() {
    let ((_d, whole), (_d2, parted)) = two_copies_of_the_main_job("8e-5");
    for case in [&whole, &parted] {
        read_bed_as_data(case);
    }
    let (s0, first) = straight_and_stopped(&whole, &parted, 4);
    assert!((4..7).contains(&first), "part 1 completed {first} steps");
    let s = continue_run(&parted, None, 0);
    assert_eq!(s["continued"][0]["from_step"].as_i64(), Some(first));
    assert_eq!(s["steps_completed"], s0["steps_completed"]);
    assert_eq!(s["t_completed"].as_f64(), s0["t_completed"].as_f64());
    for k in 0..first as usize {
        for key in ["n_particles", "n_melted", "cfd_sub_steps", "peak_metal_temperature", "ledger_error"] {
            assert_eq!(s["steps"][k][key], s0["steps"][k][key], "step {k}: {key}");
        }
    }
    let (m0, m) = (scene(&s0, "particles_melted"), scene(&s, "particles_melted"));
    assert!(m0 > 0.0, "no melt event in the uninterrupted run");
    assert_eq!(m, m0, "melted: {m} continued, {m0} uninterrupted");
    let e = scene(&s, "energy_ledger_error");
    assert!(e.abs() <= 0.01, "ledger error {e} over the continued run");
    let (a0, a) = (scene(&s0, "laser_energy_absorbed_j"), scene(&s, "laser_energy_absorbed_j"));
    assert!((a - a0).abs() <= 0.01 * a0, "absorbed {a} J continued, {a0} J uninterrupted");
    let (p0, _) = final_positions(&whole);
    let (p, _) = final_positions(&parted);
    let worst = worst_displacement(&p0, &p);
    eprintln!(
        "bed read as data: stop after step {first}; melted {m} / {m0}; absorbed {a} / {a0} J; ledger {e}; worst particle {:.3e} % of a diameter ({})",
        100.0 * worst.0,
        worst.1
    );
    assert!(worst.0 <= 0.01, "particle {} ends {:.3} % of its diameter from the uninterrupted run", worst.1, 100.0 * worst.0);
}

/// Yielding waits for the length of a test (Open MPI reads the variable at spawn): four
/// ranks and the driver on two cores spin against each other otherwise (docs/scaling.md).
/// Yielding changes when a waiting rank polls, not what any rank computes.
struct YieldingMpi;
impl YieldingMpi {
    fn on() -> Self {
        std::env::set_var("OMPI_MCA_mpi_yield_when_idle", "1");
        YieldingMpi
    }
}
impl Drop for YieldingMpi {
    fn drop(&mut self) {
        std::env::remove_var("OMPI_MCA_mpi_yield_when_idle");
    }
}

/// The bed read as data (the paper tutorials' form) on 2 CFD ranks and 2 DEM ranks: the main
/// job's first 7 coupling steps straight through and stopped while step 3 runs, continued
/// from the decomposed checkpoint and the 2-rank LIGGGHTS restart that slm-dem reads on the
/// `read_data` line. The bounds of the 2-CFD-rank test above.
#[test]
fn a_bed_read_as_data_on_two_cfd_and_two_dem_ranks_is_continued_as_the_uninterrupted_run() {
    let _yield = YieldingMpi::on();
    let ((_d, whole), (_d2, parted)) = two_copies_of_the_main_job("7e-5");
    for case in [&whole, &parted] {
        read_bed_as_data(case);
        let cp = case.join("CFD/constant/couplingProperties");
        set_entry(&cp, "cfdProcs", "2");
        set_entry(&cp, "demProcs", "2");
    }
    let o = run(&["run", whole.to_str().unwrap(), "--quiet"]);
    assert!(o.status.success(), "the uninterrupted 2+2 run failed:\n{}", text(&o));
    let s0 = summary(&whole);
    assert_eq!(s0["programs"]["slmFoam"]["ranks"], 2);
    assert_eq!(s0["programs"]["slm-dem"]["ranks"], 2);

    let o = stopped_at_step(&parted, 3);
    assert_eq!(o.status.code(), Some(5), "expected exit 5 (interrupted):\n{}", text(&o));
    let first = summary(&parted)["steps_completed"].as_i64().unwrap();
    assert!((4..6).contains(&first), "part 1 completed {first} steps");

    let s = continue_run(&parted, None, 0);
    assert_eq!(s["continued"][0]["from_step"].as_i64(), Some(first));
    assert_eq!(s["programs"]["slm-dem"]["ranks"], 2);
    assert_eq!(s["steps_completed"], s0["steps_completed"]);
    assert_eq!(s["t_completed"].as_f64(), s0["t_completed"].as_f64());
    let compared = assert_continued_as_uninterrupted(&s0, &s, first);
    let (p0, _) = final_positions(&whole);
    let (p, _) = final_positions(&parted);
    let worst = worst_displacement(&p0, &p);
    eprintln!(
        "bed read as data, 2 CFD + 2 DEM ranks: stop after step {first}; {compared}; worst particle {:.3e} % of a diameter ({})",
        100.0 * worst.0,
        worst.1
    );
    assert!(worst.0 <= 0.01, "particle {} ends {:.3} % of its diameter from the uninterrupted run", worst.1, 100.0 * worst.0);
}
