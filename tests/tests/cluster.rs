//! Cluster launch (issue 11, item 3): `--hostfile` places the solvers' ranks on its hosts,
//! under `mpirun -np 1` and as a singleton. Here the only machine is this one, so the
//! hostfile names two "hosts", both localhost (Open MPI's one-line-per-slot form); that the
//! file is honoured, not ignored, is shown by a hostfile naming a host that does not exist:
//! Open MPI refuses to place the ranks and the run fails at the spawn.

use slm_tests::*;
use std::path::Path;
use std::process::{Command, Output};

/// The fallingParticles tutorial shortened to two coupling steps (the placement is decided
/// at the spawn; more steps prove nothing more).
fn short_case() -> (tempfile::TempDir, std::path::PathBuf) {
    let (d, case) = scratch_case("fallingParticles");
    let dt = coupling_interval(&case);
    for e in ["endTime", "writeInterval"] {
        set_entry(&case.join("CFD/system/controlDict"), e, &format!("{:e}", 2.0 * dt));
    }
    (d, case)
}

fn hostfile(dir: &Path, text: &str) -> String {
    let f = dir.join("hosts");
    std::fs::write(&f, text).unwrap();
    f.to_string_lossy().to_string()
}

fn run_with(under_mpirun: bool, case: &Path, hosts: &str) -> Output {
    let args = ["run", case.to_str().unwrap(), "--quiet", "--cfd-procs", "2", "--dem-procs", "2", "--hostfile", hosts];
    if under_mpirun {
        let mut c = Command::new("mpirun");
        foam_env(&mut c).args(["-np", "1", "--hostfile", hosts]).arg(slm_couple()).args(args);
        c.output().unwrap()
    } else {
        run(&args)
    }
}

fn this_host() -> String {
    let o = Command::new("uname").arg("-n").output().unwrap();
    String::from_utf8_lossy(&o.stdout).trim().to_string()
}

fn assert_ranks_on_this_host(case: &Path, how: &str) {
    let s = summary(case);
    let host = this_host();
    for program in ["slmFoam", "slm-dem"] {
        let hosts: Vec<String> = s["programs"][program]["hosts"].as_array().unwrap().iter().map(|h| h.as_str().unwrap().to_string()).collect();
        assert_eq!(hosts.len(), 2, "{how}: {program} ran {hosts:?}, expected 2 ranks");
        for h in &hosts {
            assert_eq!(h.split(':').next().unwrap(), host, "{how}: {program} rank at {h}, expected host {host}");
        }
    }
    assert_eq!(s["steps_completed"], 2, "{how}");
}

#[test]
fn a_hostfile_of_two_localhosts_places_the_ranks_there_under_mpirun_and_as_a_singleton() {
    for under_mpirun in [true, false] {
        let (d, case) = short_case();
        let hosts = hostfile(d.path(), "# two slots, each a 'host'\nlocalhost\nlocalhost\n");
        let o = run_with(under_mpirun, &case, &hosts);
        let how = if under_mpirun { "mpirun -np 1" } else { "singleton" };
        assert!(o.status.success(), "{how} with --hostfile failed:\n{}", text(&o));
        assert_ranks_on_this_host(&case, how);
    }
}

#[test]
fn a_hostfile_naming_another_host_is_honoured() {
    // Under mpirun the hostfile picks among mpirun's hosts; one that is not there cannot
    // take ranks, so the spawn fails (as a singleton Open MPI would try ssh to it instead).
    let (d, case) = short_case();
    let bad = hostfile(d.path(), "nosuchhost.invalid slots=4\n");
    let mut c = Command::new("mpirun");
    let good = d.path().join("mpirun-hosts");
    std::fs::write(&good, "localhost slots=1\n").unwrap();
    foam_env(&mut c).args(["-np", "1", "--hostfile"]).arg(&good).arg(slm_couple()).args(["run", case.to_str().unwrap(), "--quiet", "--hostfile", &bad]);
    let o = c.output().unwrap();
    let t = text(&o);
    assert_eq!(o.status.code(), Some(1), "expected the spawn to fail (exit 1):\n{t}");
    assert!(t.contains("MPI_Comm_spawn could not start slmFoam"), "{t}");
}

/// The CPUs a process may run on (`Cpus_allowed_list` of /proc/PID/status).
fn cpus_allowed(pid: &str) -> Option<String> {
    let s = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    s.lines().find_map(|l| l.strip_prefix("Cpus_allowed_list:")).map(|v| v.trim().to_string())
}

/// `slm-couple run` of the ib-melt case with `args`; the CPUs its slmFoam rank may use,
/// read while it runs (from the pid the rank writes into CASE/.slm-couple/slmFoam.0).
fn slm_foam_cpus(args: &[&str]) -> String {
    let (_d, case) = scratch_case("validation/ibMelt");
    let mut c = Command::new(slm_couple());
    foam_env(&mut c).arg("run").arg(&case).arg("--quiet").args(args);
    c.stdout(std::process::Stdio::null()).stderr(std::process::Stdio::null());
    let mut child = c.spawn().unwrap();
    let pid_file = case.join(".slm-couple/slmFoam.0");
    let log = case.join("log.slmFoam");
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(120);
    let cpus = loop {
        // read once the rank is past MPI_Init: hwloc's topology discovery there moves the
        // process from CPU to CPU for a moment (seen: 0-1, then 0, then 0-1 again)
        let started = std::fs::read_to_string(&log).unwrap_or_default().contains("Coupling: step 1 ");
        let pid = std::fs::read_to_string(&pid_file).ok().and_then(|t| t.split_whitespace().nth(1).map(str::to_string));
        if let (true, Some(c)) = (started, pid.as_deref().and_then(cpus_allowed)) {
            break c;
        }
        assert!(child.try_wait().unwrap().is_none(), "the run ended before its slmFoam rank was seen");
        assert!(std::time::Instant::now() < deadline, "no slmFoam rank seen");
        std::thread::sleep(std::time::Duration::from_millis(10));
    };
    let st = child.wait().unwrap();
    assert!(st.success(), "run {args:?} failed: {st}");
    cpus
}

/// Runs side by side on one host (`study --jobs N`, the test suite's two threads): a run
/// that is not under mpirun and has no hostfile places its ranks as if it had the host
/// alone, and Open MPI's default (bind to core for 2 ranks or fewer) put the slmFoam rank of
/// every such run on core 0, so that two runs shared one core and the other stayed idle
/// (seen 2026-12-18: four runs, each slmFoam bound to CPU 0). `--bind-to auto` (the
/// default) leaves such ranks free to use every CPU this process may use; `--bind-to core`
/// is passed on to Open MPI and binds the rank to one CPU.
#[test]
fn a_singleton_run_leaves_its_ranks_unbound_unless_asked() {
    let own = cpus_allowed("self").unwrap();
    assert_eq!(slm_foam_cpus(&[]), own, "by default the slmFoam rank may use every CPU this test may use");
    if own.contains(['-', ',']) {
        let bound = slm_foam_cpus(&["--bind-to", "core"]);
        assert!(!bound.contains(['-', ',']), "--bind-to core: the rank may use CPUs {bound}, expected one");
    }
}
