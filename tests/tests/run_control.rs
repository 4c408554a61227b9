//! Run control (docs/run-control.md): the figures of the step reports in summary.json and
//! the blow-up watchdog, on the ib-melt case (24^3 cells of 10 um, a Ti-6Al-4V bath at
//! 2100 K around a 300 K particle, energy on, flow off).

use slm_tests::*;
use std::path::Path;

/// The ib-melt case, shortened to `steps` coupling steps of 1e-5 s.
fn ib_melt(steps: usize) -> (tempfile::TempDir, std::path::PathBuf) {
    let (d, case) = scratch_case("validation/ibMelt");
    let end = format!("{:e}", steps as f64 * 1e-5);
    set_entry(&case.join("CFD/system/controlDict"), "endTime", &end);
    set_entry(&case.join("CFD/system/controlDict"), "writeInterval", &end);
    (d, case)
}

fn edit(file: &Path, from: &str, to: &str) {
    let s = std::fs::read_to_string(file).unwrap();
    assert!(s.contains(from), "{} has no '{from}'", file.display());
    std::fs::write(file, s.replacen(from, to, 1)).unwrap();
}

/// Without a source the heat equation's maximum cannot grow (maximum principle), and in
/// 5e-5 s heat diffuses sqrt(k/(rho C) t) = 20 um, far less than the 70 um from the cold
/// particle to the box walls: the hottest metal stays at the bath's 2100 K, to the energy
/// solve's tolerance (1e-6 K; bound 1e-3 K). cells x sub-steps is 24^3 times the sub-steps
/// reported, exactly.
#[test]
fn step_reports_carry_the_metal_maxima_and_the_cell_steps() {
    let (_d, case) = ib_melt(5);
    let o = run(&["run", case.to_str().unwrap(), "--quiet"]);
    assert!(o.status.success(), "run failed:\n{}", text(&o));
    let s = summary(&case);
    let steps = s["steps"].as_array().unwrap();
    assert_eq!(steps.len(), 5);
    let mut sub_steps = 0;
    for st in steps {
        let peak = st["peak_metal_temperature"].as_f64().unwrap();
        assert!((peak - 2100.0).abs() < 1e-3, "step {}: peak metal temperature {peak} K, expected 2100 K", st["step"]);
        sub_steps += st["cfd_sub_steps"].as_i64().unwrap();
        assert_eq!(st["cell_steps"].as_i64().unwrap(), 13824 * sub_steps, "step {}", st["step"]);
        assert_eq!(st["nan_cells"].as_i64().unwrap(), 0);
    }
    let scene = &s["scene"];
    assert!((scene["peak_metal_temperature"].as_f64().unwrap() - 2100.0).abs() < 1e-3);
    assert_eq!(scene["clipped_cell_steps"]["cell_steps"].as_i64().unwrap(), 13824 * sub_steps);
    for key in ["max_metal_speed", "delta_t_floor_steps", "max_particle_speed", "max_contact_overlap"] {
        assert!(scene[key].is_number(), "summary.json scene has no {key}: {scene}");
    }
    for key in ["sigma_floored", "marangoni_clipped", "temperature_clipped"] {
        assert!(scene["clipped_cell_steps"][key].is_number(), "summary.json scene.clipped_cell_steps has no {key}");
    }
    assert!(s["watchdog"].is_null());
}

/// A laser of 100 kW on the bath: 6.5e12 W/m^2 heats the top cells to some 7e4 K in the
/// first 2.5 us sub-step (measured: 67,495 K), far past the default limit of 2 x the boiling
/// temperature (2 x 3133 K). The run must stop in the first coupling step with exit 1, name T, a cell
/// under the beam in the top layer, write summary.json with the error, and write no time
/// directory of the bad state. Run on `procs` CFD ranks; returns the watchdog's report.
fn overheated_run(procs: &str) -> serde_json::Value {
    let (_d, case) = ib_melt(3);
    let props = case.join("CFD/constant/slmProperties");
    edit(&props, "    energy          on;\n", "    energy          on;\n    laser           on;\n    attenuation     on;\n");
    let mut text_props = std::fs::read_to_string(&props).unwrap();
    text_props.push_str(
        "\nlaser\n{\n    power 1e5;\n    radius 70e-6;\n    wavelength 1.07e-6;\n    focus 0;\n    absorptivity 0.5;\n    \
         gamma1 1.44e4;\n    gamma2 auto;\n    path { type line; start (1.2e-4 1.2e-4); end (1.3e-4 1.2e-4); speed 0.1; }\n}\n",
    );
    std::fs::write(&props, text_props).unwrap();

    let o = run(&["run", case.to_str().unwrap(), "--quiet", "--cfd-procs", procs]);
    let out = text(&o);
    assert_eq!(o.status.code(), Some(1), "expected exit 1 (run failed):\n{out}");
    assert!(out.contains("watchdog: T above maxTemperature"), "no watchdog verdict naming T:\n{out}");

    let s = summary(&case);
    let err = s["error"].as_str().unwrap_or_default();
    assert!(err.contains("watchdog"), "summary.json error: {err}");
    let w = s["watchdog"].clone();
    assert_eq!(w["field"], "T", "{w}");
    assert_eq!(w["step"], 0, "{w}");
    let value = w["value"].as_f64().unwrap();
    assert!(value > 2.0 * 3133.0, "T = {value} K is not past the default limit");
    let x: Vec<f64> = w["x"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    assert!(x.iter().all(|xk| (0.0..=2.4e-4).contains(xk)), "watched cell outside the domain: {x:?}");
    let r = ((x[0] - 1.2e-4).powi(2) + (x[1] - 1.2e-4).powi(2)).sqrt();
    assert!(r <= 70e-6, "watched cell {x:?} is {r:e} m from the beam axis (radius 70 um)");
    assert!(x[2] >= 2.4e-4 - 3e-5, "watched cell {x:?} is not in the top three layers");
    assert_eq!(s["steps_completed"], 0);
    assert!(s["steps"][0]["peak_metal_temperature"].as_f64().unwrap() >= value);
    // the bad state is not written: only the start time directory (serial or decomposed)
    let cfd = if procs == "1" { case.join("CFD") } else { case.join("CFD/processor0") };
    let times: Vec<String> =
        std::fs::read_dir(cfd).unwrap().flatten().map(|e| e.file_name().to_string_lossy().to_string()).filter(|n| n.parse::<f64>().is_ok()).collect();
    assert_eq!(times, vec!["0".to_string()], "time directories after the watchdog stop");
    w
}

#[test]
fn the_watchdog_stops_a_run_whose_metal_overheats() {
    overheated_run("1");
}

/// The same on 2 CFD ranks (simple split): the watched cell is found across ranks, at the
/// same centre and with the same temperature as serial (measured: 3e-15 relative; bound
/// 1e-9, the linear solver's sums in another order).
#[test]
fn the_watchdog_finds_the_same_cell_on_two_cfd_ranks() {
    let a = overheated_run("1");
    let b = overheated_run("2");
    for k in 0..3 {
        let (xa, xb) = (a["x"][k].as_f64().unwrap(), b["x"][k].as_f64().unwrap());
        assert!((xa - xb).abs() < 1e-12, "serial {a}, 2 ranks {b}");
    }
    let (ta, tb) = (a["value"].as_f64().unwrap(), b["value"].as_f64().unwrap());
    assert!(((ta - tb) / ta).abs() < 1e-9, "serial {ta} K, 2 ranks {tb} K");
}

/// SIGTERM (a scheduler's preemption) while the run is under way: the driver finishes the
/// coupling step, stops both solvers (slmFoam writes that time, slm-dem its restart), writes
/// summary.json with the signal and exits 5. The solvers ignore the signal while spawned, so
/// a SIGTERM to every process of the job (as Slurm sends) ends the run the same way.
#[test]
fn sigterm_stops_the_run_after_the_step_under_way() {
    let (_d, case) = ib_melt(30);
    let o = run_stopped_by_sigterm_at_step(&case, 3);
    let out = text(&o);
    assert_eq!(o.status.code(), Some(5), "expected exit 5 (interrupted):\n{out}");
    assert!(out.contains("SIGTERM: stopping after coupling step"), "{out}");

    let s = summary(&case);
    assert_eq!(s["interrupted"], "SIGTERM");
    assert!(s["error"].is_null(), "{}", s["error"]);
    let done = s["steps_completed"].as_i64().unwrap();
    assert!((4..30).contains(&done), "steps completed: {done}");
    assert_eq!(s["steps"].as_array().unwrap().len() as i64, done);
    let t = s["t_completed"].as_f64().unwrap();
    assert!((t - done as f64 * 1e-5).abs() < 1e-12, "t_completed {t} after {done} steps");
    // slmFoam wrote the time it stopped at, slm-dem its restart
    let written = std::fs::read_dir(case.join("CFD"))
        .unwrap()
        .flatten()
        .filter_map(|e| e.file_name().to_string_lossy().parse::<f64>().ok())
        .any(|x| (x - t).abs() < 1e-12);
    assert!(written, "no CFD time directory {t}");
    assert!(case.join("DEM/post/restart.final").is_file(), "no DEM restart");
}

/// The internal field of a `volScalarField` file written in ascii (nonuniform or uniform).
fn internal_field(file: &Path) -> Vec<f64> {
    let text = std::fs::read_to_string(file).unwrap();
    let rest = &text[text.find("internalField").unwrap_or_else(|| panic!("{}: no internalField", file.display()))..];
    if let Some(u) = rest.strip_prefix("internalField").map(str::trim_start).and_then(|r| r.strip_prefix("uniform")) {
        return vec![u.trim_start().split(';').next().unwrap().trim().parse().unwrap()];
    }
    let open = rest.find('(').unwrap();
    let close = rest.find(')').unwrap();
    rest[open + 1..close].split_whitespace().map(|v| v.parse().unwrap()).collect()
}

/// The controlDict's `functions` run in a coupled run as they do in any OpenFOAM solver
/// (the coupled loop does not pass through Time::run(), where OpenFOAM executes them; before
/// this, a coupled slmFoam wrote the header of fieldMinMax.dat and no row). A fieldMinMax of
/// T every time step must give one row per CFD step the summary counts, its last row at the
/// run's end time, and that row's maximum must be the maximum of T as written at that time
/// (both at 10 digits: bound 1e-9 relative).
#[test]
fn the_control_dicts_function_objects_run_every_cfd_step_of_a_coupled_run() {
    let (_d, case) = ib_melt(3);
    let control = case.join("CFD/system/controlDict");
    set_entry(&control, "writePrecision", "10");
    set_entry(
        &control,
        "functions",
        "{ Tmax { type fieldMinMax; libs (\"libfieldFunctionObjects.so\"); fields (T); writeControl timeStep; writeInterval 1; } }",
    );
    let o = run(&["run", case.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o));
    let s = summary(&case);
    let steps: u64 = s["steps"].as_array().unwrap().iter().map(|st| st["cfd_sub_steps"].as_u64().unwrap()).sum();
    let end = s["t_completed"].as_f64().unwrap();
    let dat = case.join("CFD/postProcessing/Tmax/0/fieldMinMax.dat");
    let rows: Vec<Vec<String>> = std::fs::read_to_string(&dat)
        .unwrap_or_else(|e| panic!("{}: {e}", dat.display()))
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| l.split('\t').map(|w| w.trim().to_string()).collect())
        .collect();
    assert_eq!(rows.len() as u64, steps, "fieldMinMax rows against the CFD steps of summary.json");
    let last = rows.last().unwrap();
    let t_last: f64 = last[0].parse().unwrap();
    assert!((t_last - end).abs() <= 1e-9 * end, "last row at t = {t_last:e}, the run ended at {end:e}");
    // the time directory of the end: the one whose name parses closest to the end time
    let dir = std::fs::read_dir(case.join("CFD"))
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .find(|p| p.file_name().and_then(|n| n.to_str()).and_then(|n| n.parse::<f64>().ok()).is_some_and(|t| (t - end).abs() <= 1e-9 * end))
        .unwrap_or_else(|| panic!("no time directory at {end:e} in {}", case.join("CFD").display()));
    let t_max = internal_field(&dir.join("T")).into_iter().fold(f64::MIN, f64::max);
    let fo_max: f64 = last[4].parse().unwrap();
    assert!((fo_max - t_max).abs() <= 1e-9 * t_max, "fieldMinMax max(T) {fo_max} against the written field's {t_max} at {end:e}");
}

/// The processes whose working directory is inside `dir` (none must outlive a stopped study).
fn processes_in(dir: &Path) -> Vec<String> {
    let mut found = Vec::new();
    for e in std::fs::read_dir("/proc").unwrap().flatten() {
        let Ok(cwd) = std::fs::read_link(e.path().join("cwd")) else { continue };
        if cwd.starts_with(dir) {
            let cmd = std::fs::read(e.path().join("cmdline")).unwrap_or_default();
            found.push(format!("{} {}", e.file_name().to_string_lossy(), String::from_utf8_lossy(&cmd).replace('\0', " ")));
        }
    }
    found
}

/// A SIGTERM to `slm-couple study` alone (`kill PID`, not the process group) reaches the
/// `slm-couple run` it has under way: that run stops after its coupling step as a run
/// does (summary.json "interrupted": "SIGTERM", fewer steps than the 30 asked), the study
/// starts no further run, writes what it has and exits 5, and no process is left in its
/// folder. Before, the study died at once and its run went on to the end alone.
#[test]
fn sigterm_to_a_study_is_passed_on_to_its_run() {
    let (d, case) = ib_melt(30);
    let out = d.path().join("study");
    let mut c = std::process::Command::new(slm_couple());
    foam_env(&mut c).arg("study").arg(&case).args(["--vary", "system/controlDict:writeInterval=3e-4,1.5e-4", "--out"]).arg(&out);
    c.stdout(std::process::Stdio::piped()).stderr(std::process::Stdio::piped());
    let mut child = c.spawn().unwrap();
    let log = out.join("runs/run-01/case/log.slmFoam");
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(300);
    while !std::fs::read_to_string(&log).unwrap_or_default().contains("Coupling: step 3 ") {
        assert!(std::time::Instant::now() < deadline, "the study's first run did not reach coupling step 3");
        assert!(child.try_wait().unwrap().is_none(), "the study ended before the signal");
        std::thread::sleep(std::time::Duration::from_millis(100));
    }
    unsafe { libc::kill(child.id() as i32, libc::SIGTERM) };
    let o = child.wait_with_output().unwrap();
    let t = text(&o);
    assert_eq!(o.status.code(), Some(5), "expected exit 5 (interrupted):\n{t}");
    assert!(t.contains("stopped by SIGTERM"), "{t}");
    let s = summary(&out.join("runs/run-01/case"));
    assert_eq!(s["interrupted"], "SIGTERM", "the run under way did not get the signal:\n{t}");
    let done = s["steps_completed"].as_i64().unwrap();
    assert!((3..30).contains(&done), "steps completed: {done}");
    assert!(!out.join("runs/run-02").exists(), "a run was started after the signal:\n{t}");
    let left = processes_in(d.path());
    assert!(left.is_empty(), "left running: {left:?}");
}

/// The bare plate without particles (tests/src/lib.rs `coupled_bare_plate`), 18 x 10 x 10
/// cells of 20 um, 200 W along 0.15 mm at 0.6 m/s (the beam leaves at 2.5e-4 s), to `end`
/// s; writeInterval 3e-3 s whatever the end (so that the time steps do not depend on it: a
/// coupled slmFoam writes at its stop).
fn short_track(dir: &Path, name: &str, end: &str, end_when_solid: bool) -> std::path::PathBuf {
    let case = coupled_bare_plate(dir, name);
    let cfd = case.join("CFD");
    set_block_macro(&cfd.join("system/blockMeshDict"), "nx", "18");
    set_block_macro(&cfd.join("system/blockMeshDict"), "xmax", "0.36");
    set_entry(&cfd.join("constant/slmProperties"), "laser/path/end", "(2.5e-4 0)");
    set_entry(&cfd.join("system/controlDict"), "endTime", end);
    set_entry(&cfd.join("system/controlDict"), "writeInterval", "3e-3");
    if end_when_solid {
        set_entry(&cfd.join("constant/couplingProperties"), "endWhenSolid", "yes");
    }
    case
}

/// `endWhenSolid yes` (docs/run-control.md): the run ends after the first coupling step
/// that ends after the scan path and whose hottest metal is below the solidus (1878 K,
/// materialProperties Ti6Al4V), long before endTime; every step before it that ended after
/// the path was still at or above the solidus. The fields slmFoam writes at that stop must
/// hold no metal (alpha.metal > 0.5) at or above the solidus, no station of the track is
/// left out as molten, and they must be those of the same case run to endTime = that step's
/// end (T to 1e-9 K relative: the same steps, one write). On 2 CFD ranks it ends at the same
/// step.
#[test]
fn end_when_solid_ends_the_run_at_the_first_solid_step_with_the_fields_of_that_time() {
    let d = tempfile::tempdir().unwrap();
    let case = short_track(d.path(), "solid", "3e-3", true);
    let o = run(&["run", case.to_str().unwrap(), "--quiet"]);
    assert!(o.status.success(), "run failed:\n{}", text(&o));
    let s = summary(&case);
    let e = &s["ended_solid"];
    assert!(e.is_object(), "summary.json has no ended_solid:\n{s}");
    let (solidus, scan_end) = (e["solidus"].as_f64().unwrap(), e["scan_end"].as_f64().unwrap());
    assert_eq!(solidus, 1878.0);
    assert!((scan_end - 2.5e-4).abs() < 1e-12, "scan end {scan_end}");
    let steps = s["steps"].as_array().unwrap();
    let k = e["step"].as_i64().unwrap() as usize;
    assert_eq!(steps.len(), k + 1);
    let t_end = s["t_completed"].as_f64().unwrap();
    assert!(t_end < 1.5e-3, "ended at {t_end} s: the plate should be solid within 1.25 ms of the beam leaving");
    let peak = |i: usize| steps[i]["peak_metal_temperature"].as_f64().unwrap();
    let t1 = |i: usize| steps[i]["t1"].as_f64().unwrap();
    assert!(peak(k) < solidus && t1(k) >= scan_end);
    assert!(steps.iter().any(|st| st["peak_metal_temperature"].as_f64().unwrap() > solidus), "the plate never melted: nothing tested");
    for i in 0..k {
        assert!(t1(i) < scan_end || peak(i) >= solidus, "step {i} (t1 {}) was already solid ({} K)", t1(i), peak(i));
    }
    // the written fields at the stop
    let dir = time_dir(&case, t_end);
    let (temp, alpha) = (internal_field(&dir.join("T")), internal_field(&dir.join("alpha.metal")));
    let hottest = temp.iter().zip(&alpha).filter(|(_, a)| **a > 0.5).map(|(t, _)| *t).fold(0.0, f64::max);
    assert!(hottest > 0.0 && hottest < solidus, "hottest metal in {}: {hottest} K", dir.display());
    for t in s["track_metrics"]["tracks"].as_array().expect("no track metrics") {
        assert_eq!(t["molten_stations"].as_i64(), Some(0), "{t}");
    }
    // on 2 CFD ranks (barePlate's decomposeParDict: simple, (1 1 2), the laser's columns cut)
    // the stop is at the same step: the hottest metal is reduced over the ranks (measured:
    // the last step's 1,690.6 K serial, 1,691.2 K on 2 ranks, against the solidus 1,878 K)
    let par = short_track(d.path(), "two_ranks", "3e-3", true);
    let o = run(&["run", par.to_str().unwrap(), "--quiet", "--cfd-procs", "2"]);
    assert!(o.status.success(), "2-rank run failed:\n{}", text(&o));
    let p = summary(&par);
    assert_eq!(p["ended_solid"]["step"], e["step"], "2 ranks ended at another step:\n{}", p["ended_solid"]);
    assert_eq!(p["t_completed"].as_f64(), Some(t_end));
    // the same case to endTime = the stop's time, without endWhenSolid
    let twin = short_track(d.path(), "twin", &format!("{t_end:e}"), false);
    let o = run(&["run", twin.to_str().unwrap(), "--quiet"]);
    assert!(o.status.success(), "run failed:\n{}", text(&o));
    let s2 = summary(&twin);
    assert!(s2["ended_solid"].is_null());
    assert_eq!(s2["steps_completed"].as_i64().unwrap() as usize, k + 1);
    let temp2 = internal_field(&time_dir(&twin, t_end).join("T"));
    assert_eq!(temp.len(), temp2.len());
    let worst = temp.iter().zip(&temp2).map(|(a, b)| (a - b).abs() / b.abs()).fold(0.0, f64::max);
    assert!(worst < 1e-9, "T differs from the run to endTime by {worst:e} relative");
}

/// CASE/CFD's time directory of time t.
fn time_dir(case: &Path, t: f64) -> std::path::PathBuf {
    std::fs::read_dir(case.join("CFD"))
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().parse::<f64>().map_or(false, |x| (x - t).abs() <= 1e-9 * t))
        .map(|e| e.path())
        .next()
        .unwrap_or_else(|| panic!("no time directory for t = {t} s in {}", case.join("CFD").display()))
}
