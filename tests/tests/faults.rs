//! A solver that dies mid-run (kill -9 one of its ranks) ends the whole run within seconds
//! with a message naming the program, its log and the last completed coupling step; the
//! exit code is non-zero and no process of the run is left.

use slm_tests::*;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn pids(case: &Path, name: &str) -> Vec<i32> {
    (0..4)
        .filter_map(|r| std::fs::read_to_string(case.join(format!(".slm-couple/{name}.{r}"))).ok())
        .filter_map(|s| s.split_whitespace().nth(1)?.parse().ok())
        .collect()
}

fn alive(pid: i32) -> bool {
    // A zombie is dead for this purpose: it runs nothing and its parent reaps it.
    match std::fs::read_to_string(format!("/proc/{pid}/stat")) {
        Ok(s) => !s[s.rfind(')').unwrap() + 2..].starts_with('Z'),
        Err(_) => false,
    }
}

fn processes_mentioning(needle: &str) -> Vec<String> {
    let mut out = Vec::new();
    for e in std::fs::read_dir("/proc").unwrap().flatten() {
        if e.file_name().to_string_lossy().parse::<i32>().is_err() {
            continue;
        }
        if let Ok(c) = std::fs::read(e.path().join("cmdline")) {
            let c = String::from_utf8_lossy(&c).replace('\0', " ");
            if c.contains(needle) {
                out.push(format!("{}: {c}", e.file_name().to_string_lossy()));
            }
        }
    }
    out
}

fn kill_one_rank_of(victim: &str, cfd_procs: &str) {
    let (_d, case) = scratch_case("fallingParticles");
    // Long enough that the kill lands mid-run.
    let ci: f64 = coupling_interval(&case);
    set_entry(&case.join("CFD/system/controlDict"), "endTime", &format!("{:e}", 2000.0 * ci));
    set_entry(&case.join("CFD/system/controlDict"), "writeInterval", &format!("{:e}", 2000.0 * ci));
    let mut c = Command::new(slm_couple());
    foam_env(&mut c).args(["run", case.to_str().unwrap(), "--cfd-procs", cfd_procs]).stdout(Stdio::piped()).stderr(Stdio::piped());
    let child = c.spawn().unwrap();
    // Wait until both solvers run and a few coupling steps went by.
    let t0 = Instant::now();
    while pids(&case, "slmFoam").is_empty() || pids(&case, "slm-dem").is_empty() {
        assert!(t0.elapsed() < Duration::from_secs(60), "the solvers did not start");
        std::thread::sleep(Duration::from_millis(100));
    }
    // ... and the first coupling step is done: slmFoam has passed 1.2 coupling intervals
    // (it starts step 2 only after the driver completed step 1). A fixed wait of 3 s was
    // too short on a loaded machine (2 CFD ranks, DEM and the driver on 2 busy cores).
    let log = case.join("log.slmFoam");
    let t2 = Instant::now();
    loop {
        let s = std::fs::read_to_string(&log).unwrap_or_default();
        let t_cfd = s.lines().filter_map(|l| l.strip_prefix("Time = ")?.trim().parse::<f64>().ok()).fold(0.0, f64::max);
        if t_cfd > 1.2 * ci {
            break;
        }
        assert!(t2.elapsed() < Duration::from_secs(180), "no coupling step completed in 180 s (CFD time {t_cfd} s)");
        std::thread::sleep(Duration::from_millis(100));
    }
    let all: Vec<i32> = pids(&case, "slmFoam").into_iter().chain(pids(&case, "slm-dem")).collect();
    let target = *pids(&case, victim).last().unwrap();
    unsafe { libc::kill(target, libc::SIGKILL) };
    let killed_at = Instant::now();
    let out = child.wait_with_output().unwrap();
    let took = killed_at.elapsed();
    let t = text(&out);
    assert!(took < Duration::from_secs(15), "the run took {took:?} to end after the kill");
    assert!(!out.status.success(), "exit code 0 after a solver died:\n{t}");
    assert!(t.contains(&format!("{victim} rank")) && t.contains("died"), "message does not name {victim}:\n{t}");
    assert!(t.contains(&format!("log.{victim}")), "message does not name the log:\n{t}");
    assert!(t.contains("last completed coupling step: "), "message lacks the last completed step:\n{t}");
    assert!(!t.contains("last completed coupling step: none"), "killed before any step completed:\n{t}");
    // No orphans: every rank of both solvers is gone (give the MPI runtime a moment).
    let t1 = Instant::now();
    while all.iter().any(|p| alive(*p)) && t1.elapsed() < Duration::from_secs(5) {
        std::thread::sleep(Duration::from_millis(100));
    }
    let left: Vec<i32> = all.iter().copied().filter(|p| alive(*p)).collect();
    assert!(left.is_empty(), "processes left after the run ended: {left:?}");
    let stray = processes_mentioning(case.to_str().unwrap());
    assert!(stray.is_empty(), "processes of the run still there: {stray:?}");
    // What was written stays valid: the summary records the error and the steps done.
    let s = summary(&case);
    assert!(s["error"].as_str().unwrap().contains(victim));
    assert!(s["steps_completed"].as_i64().unwrap() >= 1);
}

#[test]
fn killing_a_cfd_rank_ends_the_run() {
    kill_one_rank_of("slmFoam", "2");
}

#[test]
fn killing_the_dem_ends_the_run() {
    kill_one_rank_of("slm-dem", "1");
}

/// A run whose slm-dem binary is replaced (SLM_DEM) by `script`, slmFoam the real one and
/// started first; ends it after 120 s if it has not ended by itself (the preprocessing,
/// blockMesh, setFields and slmFoam -checkCase, comes first: 120 s is ample on a loaded
/// machine). Asserts exit code 1, a message naming slm-dem with `why`, and that nothing of
/// the run is left.
fn run_with_broken_dem(script: &str, args: &[&str], why: &str) -> String {
    let (dir, case) = scratch_case("fallingParticles");
    let broken = dir.path().join("slm-dem-broken");
    std::fs::write(&broken, script).unwrap();
    std::fs::set_permissions(&broken, std::os::unix::fs::PermissionsExt::from_mode(0o755)).unwrap();
    let mut c = Command::new(slm_couple());
    foam_env(&mut c).env("SLM_DEM", &broken).args(["run", case.to_str().unwrap()]).args(args).stdout(Stdio::piped()).stderr(Stdio::piped());
    let mut child = c.spawn().unwrap();
    let t0 = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if t0.elapsed() > Duration::from_secs(120) {
            child.kill().ok();
            let t = text(&child.wait_with_output().unwrap());
            panic!("the run did not end 120 s after its start with slm-dem unable to start:\n{t}");
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    let out = child.wait_with_output().unwrap();
    let t = text(&out);
    assert_eq!(out.status.code(), Some(1), "exit code (1: the run failed):\n{t}");
    assert!(t.contains("cannot start slm-dem: ") && t.contains(why), "message does not name slm-dem and '{why}':\n{t}");
    assert!(t.contains("log.slm-dem"), "message lacks the log:\n{t}");
    // slmFoam was started first and is gone, as is everything else of the run
    let foam = pids(&case, "slmFoam");
    assert!(!foam.is_empty(), "slmFoam was not started first:\n{t}");
    let all: Vec<i32> = foam.iter().copied().chain(pids(&case, "slm-dem")).collect();
    let t1 = Instant::now();
    while all.iter().any(|p| alive(*p)) && t1.elapsed() < Duration::from_secs(5) {
        std::thread::sleep(Duration::from_millis(100));
    }
    assert!(all.iter().all(|p| !alive(*p)), "ranks left running: {all:?}");
    let stray = processes_mentioning(case.to_str().unwrap());
    assert!(stray.is_empty(), "processes of the run still there: {stray:?}");
    t
}

/// A solver program that exits before its MPI_Init completes (here one that fails as a
/// missing shared library does) ends the run within seconds. Open MPI never returns from
/// MPI_Comm_spawn then; before the spawn watch the driver waited until it was killed.
#[test]
fn a_solver_that_exits_before_mpi_init_ends_the_run() {
    let script = "#!/bin/sh\necho 'slm-dem: error while loading shared libraries: libliggghts.so.3: cannot open shared object file' >&2\nexit 127\n";
    let t = run_with_broken_dem(script, &[], "rank 0 (pid ");
    assert!(t.contains("before its MPI_Init completed"), "message does not say why:\n{t}");
    assert!(t.contains("libliggghts.so.3"), "message lacks the log's last lines:\n{t}");
}

/// A solver that never reaches MPI_Init (here one that sleeps) ends the run after
/// --startup-timeout, its process killed.
#[test]
fn a_solver_that_never_starts_ends_the_run_after_the_startup_timeout() {
    let t = run_with_broken_dem("#!/bin/sh\nexec sleep 600\n", &["--startup-timeout", "5"], "MPI_Comm_spawn has not returned after 5 s");
    assert!(t.contains("1 of 1 ranks wrote their pid"), "message does not say which ranks started:\n{t}");
}
