//! Parallel equals serial (issue 11, item 1): the main job (tutorials/singleTrack) serial and
//! on 2 slmFoam + 2 slm-dem ranks, with two decompositions, must give
//! the serial answer: melted count within one particle, melt pool within one cell, the
//! energy ledger's terms within 1 %, the unmelted particles' final positions within 1 % of
//! their diameter. The decompositions: simple and scotch (scotch is built from OpenFOAM's
//! source against Debian's libscotch by scripts/setup-scotch.sh: Debian ships its stub).
//! Beside it: the paper single track's melt pool on its own 2 CFD ranks against 1, and the
//! solidus trigger of plan.rs's foil on 2 CFD ranks against serial, straight through and
//! stopped and continued with --restart.

use slm_tests::*;
use std::collections::BTreeMap;
use std::path::Path;

/// Final position and radius of every particle still there at the last recorded step.
fn final_positions(case: &Path) -> BTreeMap<i64, ([f64; 3], f64)> {
    let rows = particle_rows(case);
    let last = rows.iter().map(|r| r.0).max().unwrap();
    rows.into_iter().filter(|r| r.0 == last).map(|r| (r.1, (r.2, r.3))).collect()
}

fn scene(s: &serde_json::Value, k: &str) -> f64 {
    s["scene"][k].as_f64().unwrap_or_else(|| panic!("summary scene.{k} missing: {}", s["scene"]))
}

/// Energy lost through the surface over the run, J (sum of each step's losses times the
/// coupling interval).
fn losses(s: &serde_json::Value, dt: f64) -> f64 {
    s["steps"].as_array().unwrap().iter().map(|r| r["losses_w"].as_f64().unwrap() * dt).sum()
}

/// Run the main job serial and on 2 slmFoam + 2 slm-dem ranks with each decomposition
/// (method, coeffs/n), all from one powder bed, to `end_time`, and compare each parallel
/// run with the serial one (the bounds). Prints one line of figures per run.
fn parallel_equals_serial(end_time: &str, decompositions: &[(&str, Option<&str>)]) {
    let (_d, serial) = scratch_case("singleTrack");
    let o = run(&["powder", serial.to_str().unwrap(), "-q"]);
    assert!(o.status.success(), "powder failed:\n{}", text(&o));
    let mut cases = vec![("serial".to_string(), serial.clone(), _d)];
    for (method, n) in decompositions {
        let (d, c) = scratch_case("singleTrack");
        copy_tree(&serial.join("DEM/bed"), &c.join("DEM/bed"));
        set_entry(&c.join("CFD/system/decomposeParDict"), "method", method);
        if let Some(n) = n {
            set_entry(&c.join("CFD/system/decomposeParDict"), "coeffs/n", n);
        }
        cases.push((format!("{method} {}", n.unwrap_or("")), c, d));
    }
    for (_, case, _) in &cases {
        for e in ["endTime", "writeInterval"] {
            set_entry(&case.join("CFD/system/controlDict"), e, end_time);
        }
    }
    let mut walls = Vec::new();
    for (name, case, _) in &cases {
        let mut args = vec!["run", case.to_str().unwrap(), "--quiet"];
        if name != "serial" {
            // yield: the timing only (docs/scaling.md: 2 slmFoam ranks that spin while they
            // wait ran several times slower on the loaded 2-core machine)
            args.extend(["--cfd-procs", "2", "--dem-procs", "2", "--mpi-yield", "on"]);
        }
        let t = std::time::Instant::now();
        let o = run(&args);
        walls.push(t.elapsed().as_secs_f64());
        assert!(o.status.success(), "run ({name}) failed:\n{}", text(&o));
    }
    let dt = coupling_interval(&serial);
    let s0 = summary(&serial);
    let p0 = final_positions(&serial);
    // The mesh's cells are cubes of 12.5 um (blockMeshDict: 0.5 x 0.25 x 0.25 mm in 40 x 20 x 20).
    let cell = 0.5e-3 / 40.0;
    let pool0: Vec<f64> = s0["scene"]["melt_pool"].as_array().expect("serial melt pool").iter().map(|v| v.as_f64().unwrap()).collect();
    let (m0, a0, l0, t0) = (scene(&s0, "particles_melted"), scene(&s0, "laser_energy_absorbed_j"), losses(&s0, dt), transmitted(&s0, dt));
    let mut report = vec![format!(
        "serial: {} steps, melted {m0}, pool {pool0:?} m, absorbed {a0:.6e} J, losses {l0:.6e} J, transmitted {t0:.6e} J, ledger {:.4e}, {:.0} s wall",
        s0["steps"].as_array().unwrap().len(),
        scene(&s0, "energy_ledger_error"),
        walls[0]
    )];
    let mut failures = Vec::new();
    for (k, (name, case, _)) in cases.iter().enumerate().skip(1) {
        let s = summary(case);
        assert_eq!(s["programs"]["slmFoam"]["ranks"], 2);
        assert_eq!(s["programs"]["slm-dem"]["ranks"], 2);
        let m = scene(&s, "particles_melted");
        let pool: Vec<f64> =
            s["scene"]["melt_pool"].as_array().unwrap_or_else(|| panic!("{name}: no melt pool in the summary")).iter().map(|v| v.as_f64().unwrap()).collect();
        let (a, l, t) = (scene(&s, "laser_energy_absorbed_j"), losses(&s, dt), transmitted(&s, dt));
        // The ledger closes on both: its error is a fraction of the energy absorbed.
        let e = scene(&s, "energy_ledger_error");
        let p = final_positions(case);
        let mut worst = (0.0f64, 0i64);
        let mut both = 0;
        for (id, (x0, r)) in &p0 {
            let Some((x, _)) = p.get(id) else { continue };
            both += 1;
            let d = ((0..3).map(|i| (x[i] - x0[i]).powi(2)).sum::<f64>()).sqrt() / (2.0 * r);
            if d > worst.0 {
                worst = (d, *id);
            }
        }
        report.push(format!(
            "{name}: melted {m}, pool {pool:?} m, absorbed {a:.6e} J ({:+.2e}), losses {l:.6e} J ({:+.2e}), transmitted {t:.6e} J, ledger {e:.4e}, {both} of {} particles in both, worst position {:.4} % of a diameter (particle {}), {:.0} s wall",
            a / a0 - 1.0,
            l / l0 - 1.0,
            p0.len(),
            100.0 * worst.0,
            worst.1,
            walls[k]
        ));
        let mut check = |ok: bool, what: String| {
            if !ok {
                failures.push(format!("{name}: {what}"));
            }
        };
        check((m - m0).abs() <= 1.0, format!("{m} particles melted on 2+2 ranks, {m0} serial"));
        check((0..3).all(|k| (pool[k] - pool0[k]).abs() <= cell * (1.0 + 1e-9)), format!("melt pool {pool:?} on 2+2 ranks, {pool0:?} serial (cell {cell} m)"));
        check((a - a0).abs() <= 0.01 * a0, format!("absorbed {a} J on 2+2 ranks, {a0} J serial"));
        check(l0 > 0.0 && (l - l0).abs() <= 0.01 * l0, format!("losses {l} J on 2+2 ranks, {l0} J serial"));
        check((t - t0).abs() <= 0.01 * t0.max(1e-3 * a0), format!("transmitted {t} J on 2+2 ranks, {t0} J serial"));
        check(e.abs() <= 0.01, format!("ledger error {e} on 2+2 ranks"));
        check(both as f64 >= p0.len() as f64 - 1.0, format!("{both} particles in both runs of {} serial", p0.len()));
        check(worst.0 <= 0.01, format!("particle {} ends {:.3} % of its diameter from its serial position", worst.1, 100.0 * worst.0));
    }
    eprintln!("{}", report.join("\n"));
    // SLM_KEEP_SCRATCH keeps the runs (to compare their fields cell by cell)
    if std::env::var_os("SLM_KEEP_SCRATCH").is_some() {
        for (name, case, d) in cases {
            eprintln!("kept {name}: {}", case.display());
            std::mem::forget(d);
        }
    }
    assert!(failures.is_empty(), "{}\n{}", failures.join("\n"), report.join("\n"));
}

/// Energy the laser sent through the substrate's bottom over the run, J.
fn transmitted(s: &serde_json::Value, dt: f64) -> f64 {
    s["steps"].as_array().unwrap().iter().map(|r| r["laser_transmitted_w"].as_f64().unwrap_or(0.0) * dt).sum()
}

/// The main job's first half: 14 of its 28 coupling steps (1.4e-4 s). It holds the first
/// melt events and the melt pool's growth under the laser. simple (2 1 1) cuts across the
/// track (x = 250 um, rank 0 at x < 250 um); scotch, run by the driver, chose the same
/// plane of 400 faces with the ranks swapped (rank 0 at x > 250 um; a decomposePar by hand
/// of the same mesh once gave a stepped cut of 440 faces). The whole job is
/// `the_whole_main_job_...` below (ignored: about twice this one's cost).
#[test]
fn the_main_job_on_two_plus_two_ranks_gives_the_serial_answer() {
    parallel_equals_serial("1.4e-4", &[("simple", Some("(2 1 1)")), ("scotch", None)]);
}

/// The whole main job, 28 coupling steps (2.8e-4 s), serial against 2+2 simple and against
/// 2+2 scotch, one test each (each with its own serial run). Too long for the default suite
/// here (docs/scaling.md has their figures). On the whole-cell pool, simple failed the pool
/// length's one-cell bound (62.5 against 87.5 um: one isolated tail cell 1.27 K over the
/// liquidus serial, below it on 2+2); on the interpolated pool (fields::pool_extent, which
/// leaves that detached cell out) it passes: 71.528 against 71.550 um long, widths 0.05 um
/// apart (docs/scaling.md):
/// `cargo test --release -p slm-tests --test parallel -- --ignored --nocapture the_whole_main_job`.
#[test]
#[ignore]
fn the_whole_main_job_on_two_plus_two_simple_ranks_gives_the_serial_answer() {
    parallel_equals_serial("2.8e-4", &[("simple", Some("(2 1 1)"))]);
}

#[test]
#[ignore]
fn the_whole_main_job_on_two_plus_two_scotch_ranks_gives_the_serial_answer() {
    parallel_equals_serial("2.8e-4", &[("scotch", None)]);
}

/// The CFD times of a run's log.slmFoam (`Time = t` lines), in order.
fn log_times(root: &Path) -> Vec<f64> {
    let log = std::fs::read_to_string(root.join("log.slmFoam")).unwrap();
    log.lines().filter_map(|l| l.strip_prefix("Time = ")?.trim().parse().ok()).collect()
}

/// summary.json's plan.triggered entry of `term`: (time, value, threshold).
fn triggered(root: &Path, term: &str) -> (f64, f64, f64) {
    let s = summary(root);
    let trig = s["plan"]["triggered"].as_array().unwrap_or_else(|| panic!("{}: no plan.triggered in summary.json", root.display()));
    let r = trig.iter().find(|x| x["term"] == term).unwrap_or_else(|| panic!("{}: {term} never triggered: {trig:?}", root.display()));
    (r["time"].as_f64().unwrap(), r["value"].as_f64().unwrap(), r["threshold"].as_f64().unwrap())
}

fn melt_pool(root: &Path) -> Vec<f64> {
    let s = summary(root);
    s["scene"]["melt_pool"]
        .as_array()
        .unwrap_or_else(|| panic!("{}: no melt pool in the summary: {}", root.display(), s["scene"]))
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect()
}

/// summary.json's plan.triggered as (term, time, value), in its order.
fn trigger_list(root: &Path) -> Vec<(String, f64, f64)> {
    let s = summary(root);
    let trig = s["plan"]["triggered"].as_array().unwrap_or_else(|| panic!("{}: no plan.triggered in summary.json", root.display()));
    trig.iter().map(|x| (x["term"].as_str().unwrap().to_string(), x["time"].as_f64().unwrap(), x["value"].as_f64().unwrap())).collect()
}

/// The solidus trigger on 2 CFD ranks, straight through and across `--restart` (issue 14
/// item 2, issue 11 item 4). plan.rs's 12 W Ti-6Al-4V foil under auto: the flow and its
/// terms (latent heat, flow, surface tension, Marangoni, Darcy) wait for the solidus and fire
/// on the second pass (0.514 ms, coupling step 10 of 13 here, to 0.65 ms), recoil waits for
/// its pressure (0.575 ms, step 11). Three runs share this test:
/// * serial, straight through;
/// * 2 CFD ranks (`simple (2 1 1)`, the cut at x = 125 um, across both passes), straight
///   through. The trigger reads the largest metal T over the ranks (physicsTriggers.H), so it
///   must fire at the serial step (within one CFD step), and the growing pool at the end must
///   be the serial one within a cell (10 um);
/// * 2 CFD ranks stopped by SIGTERM twice: while step 4 runs (before any trigger: the
///   continued part must fire them itself, at the uninterrupted run's time) and while step
///   10 runs (the solidus triggers' step: each rank's checkpoint
///   processorN/<time>/uniform/physicsTriggers holds them, and the last part carries them
///   over on both ranks and fires recoil itself if the stop came before it), then continued
///   to the end. Its trigger list must be the uninterrupted 2-rank run's term for term and time for
///   time, with its peak, pool (one cell) and a closed ledger. The foil has no particles, so
///   there is no melted count here; the main job's 2-rank restart (restart.rs) has it.
#[test]
fn the_solidus_trigger_fires_at_the_serial_step_on_two_cfd_ranks_and_across_a_restart() {
    let d = tempfile::Builder::new().prefix("slm-test-").tempdir().unwrap();
    let serial = foil_case(d.path(), "serial", "12");
    let par = foil_case(d.path(), "twoRanks", "12");
    let parted = foil_case(d.path(), "twoRanksParted", "12");
    // to 0.65 ms: 134 us of flow after the trigger (the whole 1 ms, 484 us of flow, took 709 s
    // on 2 ranks under load 13: docs/scaling.md), and one step after the second stop
    for root in [&serial, &par, &parted] {
        for e in ["endTime", "writeInterval"] {
            set_entry(&root.join("CFD/system/controlDict"), e, "6.5e-4");
        }
    }
    for root in [&par, &parted] {
        set_entry(&root.join("CFD/system/decomposeParDict"), "coeffs/n", "(2 1 1)");
        // in couplingProperties, not --cfd-procs: the continued parts read the same count
        set_entry(&root.join("CFD/constant/couplingProperties"), "cfdProcs", "2");
    }
    // yield: the timing only (2 spinning ranks run several times slower on the loaded machine)
    let yield_on = ["--mpi-yield", "on"];
    let mut walls = Vec::new();
    for (root, extra) in [(&serial, &[][..]), (&par, &yield_on[..])] {
        let mut args = vec!["run", root.to_str().unwrap(), "--quiet"];
        args.extend(extra);
        let t = std::time::Instant::now();
        let o = run(&args);
        walls.push(t.elapsed().as_secs_f64());
        assert!(o.status.success(), "run {} failed:\n{}", root.display(), text(&o));
    }
    assert_eq!(summary(&par)["programs"]["slmFoam"]["ranks"], 2);
    let (ts, vs, th) = triggered(&serial, "flow");
    let (tp, vp, thp) = triggered(&par, "flow");
    // one CFD step at the trigger (serial log): the step that ends at the trigger's time
    let times = log_times(&serial);
    let k = times.iter().position(|&t| t >= ts * (1.0 - 1e-9)).expect("the trigger's time in the serial log");
    let step = times[k] - if k > 0 { times[k - 1] } else { 0.0 };
    let (ps, pp) = (melt_pool(&serial), melt_pool(&par));
    let cell = 1e-5;
    eprintln!(
        "foil 12 W: flow on at t = {ts:e} s ({vs:.2} K) serial, {tp:e} s ({vp:.2} K) on 2 ranks (step {step:e} s); pool l w d {ps:?} serial, {pp:?} on 2 ranks; {:.0} s / {:.0} s wall",
        walls[0], walls[1]
    );
    assert!((th - 1878.0).abs() < 0.5 && (thp - th).abs() < 1e-9, "thresholds {th} K serial, {thp} K on 2 ranks: Ti-6Al-4V's solidus 1878 K");
    assert!(vs >= th && vp >= thp, "the trigger fired below its threshold: {vs} K serial, {vp} K on 2 ranks");
    assert!((tp - ts).abs() <= step * (1.0 + 1e-6), "flow on at {tp} s on 2 ranks, {ts} s serial: more than one step ({step} s) apart");
    for i in 0..3 {
        assert!((pp[i] - ps[i]).abs() <= cell * (1.0 + 1e-9), "pool {pp:?} on 2 ranks against {ps:?} serial (cell {cell} m)");
    }
    // every trigger (recoil's too, after 60 us of flow) at the serial time, within the
    // serial CFD step that ends there: the ranks reduce the same hottest cell, but the flow's
    // solve on 2 ranks differs from serial's in its last digits (the pool above: 1e-8 m), so
    // a threshold crossed within that of a step's end may fall one step apart
    let ser = trigger_list(&serial);
    let whole = trigger_list(&par);
    eprintln!("triggers serial {ser:?}");
    assert_eq!(whole.iter().map(|t| &t.0).collect::<Vec<_>>(), ser.iter().map(|t| &t.0).collect::<Vec<_>>(), "the terms triggered on 2 ranks against serial");
    for (w, s1) in whole.iter().zip(&ser) {
        let k = times.iter().position(|&t| t >= s1.1 * (1.0 - 1e-9)).expect("the trigger's time in the serial log");
        let step = times[k] - if k > 0 { times[k - 1] } else { 0.0 };
        assert!((w.1 - s1.1).abs() <= step * (1.0 + 1e-6), "{} on at {} s on 2 ranks, {} s serial: more than one step ({step} s) apart", w.0, w.1, s1.1);
    }

    // the parted 2-rank run; part 1: stopped while step 4 runs, before any trigger
    let t = std::time::Instant::now();
    let log_of = |r: &Path| std::fs::read_to_string(r.join("log.slmFoam")).unwrap();
    let o = run_with_sigterm_at_step(&parted, &yield_on, 4);
    assert_eq!(o.status.code(), Some(5), "part 1: expected exit 5 (interrupted):\n{}", text(&o));
    let first = summary(&parted)["steps_completed"].as_i64().unwrap();
    let log1 = log_of(&parted);
    assert!(
        (5..7).contains(&first) && !log1.contains("Physics trigger: "),
        "part 1 completed {first} steps; its triggers: {:?}",
        log1.lines().filter(|l| l.starts_with("Physics trigger: ")).collect::<Vec<_>>()
    );
    // part 2: continued, stopped while step 10 runs (the trigger's step: the checkpoint is
    // after it)
    let o = run_with_sigterm_at_step(&parted, &["--restart", "--mpi-yield", "on"], 10);
    assert_eq!(o.status.code(), Some(5), "part 2: expected exit 5 (interrupted):\n{}", text(&o));
    let s2 = summary(&parted);
    let second = s2["steps_completed"].as_i64().unwrap();
    assert_eq!(s2["continued"][0]["from_step"].as_i64(), Some(first), "part 2 did not continue from part 1's checkpoint");
    let t2 = s2["t_completed"].as_f64().unwrap();
    let log2 = log_of(&parted);
    let part2 = &log2[log1.len()..];
    let part3_start = log2.len();
    assert!(second > 10 && second < 13, "part 2 ended after {second} steps");
    // each trigger of the uninterrupted run: fired by part 2 itself if it came before part
    // 2's checkpoint (the flow and its terms at about 0.514 ms), then carried over by part
    // 3; else fired by part 3 itself (recoil at about 0.575 ms, when part 2 ended at 0.55 ms)
    let lines_of = |part: &str, term: &str| -> Vec<String> {
        part.lines().filter(|l| l.starts_with(&format!("Physics trigger: {term} on at t = "))).map(str::to_string).collect()
    };
    let before_stop: Vec<&(String, f64, f64)> = whole.iter().filter(|w| w.1 <= t2 * (1.0 + 1e-9)).collect();
    assert!(before_stop.iter().any(|w| w.0 == "flow"), "the flow fired after part 2's checkpoint ({t2} s): {whole:?}");
    for (term, time, _) in &whole {
        let own = lines_of(part2, term);
        if *time <= t2 * (1.0 + 1e-9) {
            assert!(own.len() == 1 && !own[0].contains("carried over"), "{term}: part 2 must fire it itself once; its lines {own:?}");
        } else {
            assert!(own.is_empty(), "{term} fired in part 2 (to {t2} s), at {time} s uninterrupted: {own:?}");
        }
    }
    // the decomposed checkpoint: each rank's time directory holds the triggers so far, the
    // same on both. slmFoam reads processor0's back and broadcasts it (an IOdictionary is a
    // global object, and OpenFOAM's etc/controlDict has fileModificationChecking
    // timeStampMaster); under timeStamp each rank would read its own, hence equal files
    let ck = parted.join(format!("checkpoints/{second}/CFD"));
    let mut per_rank = Vec::new();
    for r in 0..2 {
        let proc = ck.join(format!("processor{r}"));
        let name = std::fs::read_dir(&proc)
            .unwrap()
            .flatten()
            .map(|e| e.file_name().to_string_lossy().to_string())
            .find(|n| n.parse::<f64>().is_ok_and(|v| v > 0.0))
            .unwrap_or_else(|| panic!("{}: no time directory", proc.display()));
        let f = proc.join(&name).join("uniform/physicsTriggers");
        let text = std::fs::read_to_string(&f).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
        for (term, _, _) in &before_stop {
            assert!(text.contains(&format!("Physics trigger: {term} on at t = ")), "{}: no {term}:\n{text}", f.display());
        }
        per_rank.push(text);
    }
    assert_eq!(per_rank[0], per_rank[1], "the two ranks' physicsTriggers in {}", ck.display());
    // part 3: to the end, the triggers so far carried over on both ranks
    let o = run(&["run", parted.to_str().unwrap(), "--restart", "--quiet", "--mpi-yield", "on"]);
    assert!(o.status.success(), "part 3 failed:\n{}", text(&o));
    let wall_parted = t.elapsed().as_secs_f64();
    let s = summary(&parted);
    let s0 = summary(&par);
    assert_eq!(s["programs"]["slmFoam"]["ranks"], 2);
    assert_eq!(s["continued"][1]["from_step"].as_i64(), Some(second));
    assert!(s["interrupted"].is_null(), "the finished run still says interrupted: {}", s["interrupted"]);
    assert_eq!((s["steps_completed"].clone(), s["t_completed"].as_f64()), (s0["steps_completed"].clone(), s0["t_completed"].as_f64()));
    let part3 = log_of(&parted)[part3_start..].to_string();
    for (term, time, _) in &whole {
        let own = lines_of(&part3, term);
        let carried = *time <= t2 * (1.0 + 1e-9);
        assert!(
            own.len() == 1 && own[0].ends_with("(carried over from the checkpoint)") == carried,
            "{term} (at {time} s; part 2 to {t2} s): part 3's lines {own:?}"
        );
    }
    let continued = trigger_list(&parted);
    let sc = |s: &serde_json::Value, k: &str| s["scene"][k].as_f64().unwrap_or_else(|| panic!("scene.{k}: {}", s["scene"]));
    let (p0, p1) = (sc(&s0, "peak_metal_temperature"), sc(&s, "peak_metal_temperature"));
    let (a0, a1) = (sc(&s0, "laser_energy_absorbed_j"), sc(&s, "laser_energy_absorbed_j"));
    let (e0, e1) = (sc(&s0, "energy_ledger_error"), sc(&s, "energy_ledger_error"));
    let (m0, m1) = (melt_pool(&par), melt_pool(&parted));
    eprintln!(
        "2 ranks, stopped after steps {first} and {second} and continued / uninterrupted: triggers {continued:?} / {whole:?}; peak {p1} / {p0} K; absorbed {a1:e} / {a0:e} J; ledger {e1:e} / {e0:e}; pool {m1:?} / {m0:?} m; {wall_parted:.0} s / {:.0} s wall",
        walls[1]
    );
    let terms_times = |l: &[(String, f64, f64)]| l.iter().map(|t| (t.0.clone(), t.1)).collect::<Vec<_>>();
    assert_eq!(terms_times(&continued), terms_times(&whole), "the continued run's triggers (term, time) against the uninterrupted 2-rank run's");
    // the same solve on the same cut from the checkpoint's fields (written at 17 digits,
    // which give each double back): the triggers' values, the peak and the energy absorbed
    // to 1e-9 of their size, room for round-off grown over the steps after the stops (2e-16
    // seen), far below a CFD step's rise at a trigger (0.01-1 K)
    for (c, w) in continued.iter().zip(&whole) {
        assert!((c.2 - w.2).abs() <= 1e-9 * w.2, "{}: fired at {} K continued, {} K uninterrupted", c.0, c.2, w.2);
    }
    assert!((p1 - p0).abs() <= 1e-9 * p0, "peak {p1} K continued, {p0} K uninterrupted");
    assert!((a1 - a0).abs() <= 1e-9 * a0, "absorbed {a1} J continued, {a0} J uninterrupted");
    // the ledger (its error a fraction of the energy absorbed) closes over the whole parted run
    assert!(e1.abs() < 0.01, "ledger {e1} continued, {e0} uninterrupted");
    for i in 0..3 {
        assert!((m1[i] - m0[i]).abs() <= cell * (1.0 + 1e-9), "pool {m1:?} continued, {m0:?} uninterrupted (cell {cell} m)");
    }
}

/// The paper single track (tutorials/paper/singleTrack: 300 W, 8 um cells, every term on)
/// on its own 2 CFD ranks (`simple (1 2 1)`, the cut on the track's axis: each rank holds
/// half the pool) against 1, first 2 coupling steps (20 us: the metal passes the liquidus at
/// about 9 us), written every coupling step (two written times, the last reconstructed). The
/// summary's melt pool (the metal at or above the liquidus, interpolated: fields::pool_extent;
/// from the reconstructed last time)
/// and surface heights must be the serial ones within one cell (8 um): #13's session
/// reported no melt pool at all on 2 ranks (docs/scaling.md, "The melt pool on 2 CFD
/// ranks").
#[test]
fn the_paper_track_on_two_cfd_ranks_has_the_serial_melt_pool() {
    let (_d, serial) = scratch_case("paper/singleTrack");
    let o = run(&["powder", serial.to_str().unwrap(), "-q"]);
    assert!(o.status.success(), "powder failed:\n{}", text(&o));
    let (_d2, par) = scratch_case("paper/singleTrack");
    copy_tree(&serial.join("DEM/bed"), &par.join("DEM/bed"));
    for case in [&serial, &par] {
        set_entry(&case.join("CFD/system/controlDict"), "endTime", "2e-5");
        set_entry(&case.join("CFD/system/controlDict"), "writeInterval", "1e-5");
    }
    for (case, procs) in [(&serial, "1"), (&par, "2")] {
        let o = run(&["run", case.to_str().unwrap(), "--quiet", "--cfd-procs", procs, "--mpi-yield", "on"]);
        assert!(o.status.success(), "run on {procs} CFD rank(s) failed:\n{}", text(&o));
    }
    assert_eq!(summary(&par)["programs"]["slmFoam"]["ranks"], 2);
    let cell = 8e-6;
    let vec_of = |case: &Path, k: &str| -> Vec<f64> {
        let s = summary(case);
        s["scene"][k]
            .as_array()
            .unwrap_or_else(|| panic!("{}: no {k} in the summary: {}", case.display(), s["scene"]))
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect()
    };
    let (p1, p2) = (vec_of(&serial, "melt_pool"), vec_of(&par, "melt_pool"));
    let (h1, h2) = (vec_of(&serial, "surface_height"), vec_of(&par, "surface_height"));
    eprintln!("paper track 20 us: melt pool l w d {p1:?} m on 1 rank, {p2:?} m on 2; surface min mean max {h1:?} / {h2:?} m");
    assert!(p1[0] > 0.0 && p1[1] > 0.0, "the serial run has no pool to compare: {p1:?}");
    for k in 0..3 {
        assert!((p2[k] - p1[k]).abs() <= cell * (1.0 + 1e-9), "melt pool {p2:?} on 2 ranks, {p1:?} on 1 (cell {cell} m)");
        assert!((h2[k] - h1[k]).abs() <= cell, "surface heights {h2:?} on 2 ranks, {h1:?} on 1 (cell {cell} m)");
    }
}
