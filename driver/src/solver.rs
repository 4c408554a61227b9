//! A solver program spawned by the driver: its intercommunicator, its ranks, its log,
//! and whether its processes are still alive.

use mpi::ffi;
use slm_ffi::wire::slm_rank_info;
use std::os::raw::c_char;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// How to start one solver.
pub struct SpawnSpec {
    /// Name used in messages (slmFoam, slm-dem).
    pub name: &'static str,
    pub program: PathBuf,
    pub args: Vec<String>,
    pub nprocs: i32,
    /// Rank 0 writes here, rank r > 0 to `<log>.<r>`.
    pub log: PathBuf,
    pub env: Vec<(String, String)>,
    /// Working directory of the ranks.
    pub cwd: PathBuf,
    /// Where each rank writes "host pid", so the driver can watch processes from the start.
    pub pid_dir: PathBuf,
    /// Open MPI's mapping for the spawned ranks (MPI_Info key map_by).
    pub map_by: Option<String>,
    /// Open MPI's binding for the spawned ranks (MPI_Info key bind_to).
    pub bind_to: Option<String>,
    pub hostfile: Option<PathBuf>,
    /// Append to the logs (a run continued from a checkpoint keeps the first part's).
    pub append_log: bool,
    /// How long MPI_Comm_spawn may take (zero: no limit); see `SpawnWatch`.
    pub timeout: Duration,
    /// The solvers already started: killed with this one's ranks if its spawn fails. Not
    /// watched here: one that dies meanwhile does not hold up this spawn (another job), and
    /// the run loop then reports it with its ERROR message and writes summary.json.
    pub started: Vec<Watched>,
    /// The last line of a failed start's message: what ends, and how far it got.
    pub ending: &'static str,
}

/// The processes of a solver of the run, watched while the driver waits for any one: the
/// one that dies is often not the one being waited for.
#[derive(Clone)]
pub struct Watched {
    pub name: &'static str,
    pub procs: Vec<(String, i32)>,
    pub log: PathBuf,
}

pub struct Solver {
    pub name: &'static str,
    pub comm: ffi::MPI_Comm,
    pub nprocs: i32,
    pub log: PathBuf,
    pid_dir: PathBuf,
    /// (host, pid) per rank, as the ranks wrote them.
    pub procs: Vec<(String, i32)>,
    pub ranks: Vec<slm_rank_info>,
    connected: bool,
}

fn sh_quote(s: &str) -> String {
    format!("'{}'", s.replace('\'', "'\\''"))
}

pub fn local_host() -> String {
    let mut buf = [0u8; 256];
    let rc = unsafe { libc::gethostname(buf.as_mut_ptr() as *mut c_char, buf.len()) };
    if rc != 0 {
        return String::new();
    }
    let end = buf.iter().position(|&b| b == 0).unwrap_or(buf.len());
    String::from_utf8_lossy(&buf[..end]).to_string()
}

impl Solver {
    /// Start `spec.nprocs` ranks with MPI_Comm_spawn. Each rank is `/bin/sh -c` that records
    /// its pid, sets the environment, sends its output to the log and `exec`s the program,
    /// so the MPI process is the program itself.
    pub fn spawn(spec: &SpawnSpec) -> Result<Solver, String> {
        std::fs::create_dir_all(&spec.pid_dir).map_err(|e| format!("{}: {e}", spec.pid_dir.display()))?;
        for r in 0..spec.nprocs {
            std::fs::remove_file(spec.pid_dir.join(format!("{}.{r}", spec.name))).ok();
        }
        let mut script = format!("cd {} || exit 97; ", sh_quote(&spec.cwd.to_string_lossy()));
        for (k, v) in &spec.env {
            script.push_str(&format!("export {k}={}; ", sh_quote(v)));
        }
        let log = spec.log.to_string_lossy();
        let pidf = spec.pid_dir.join(spec.name).to_string_lossy().to_string();
        script.push_str(&format!(
            "r=${{OMPI_COMM_WORLD_RANK:-0}}; echo \"$(uname -n) $$\" > {pid}.$r; \
             if [ \"$r\" = 0 ]; then l={log}; else l={log}.$r; fi; exec \"$0\" \"$@\" {redirect} \"$l\" 2>&1",
            pid = sh_quote(&pidf),
            log = sh_quote(&log),
            redirect = if spec.append_log { ">>" } else { ">" }
        ));
        let mut args = vec!["-c".to_string(), script, spec.program.to_string_lossy().to_string()];
        args.extend(spec.args.iter().cloned());
        let req = slm_ffi::SpawnRequest {
            program: "/bin/sh".into(),
            args,
            nprocs: spec.nprocs,
            map_by: spec.map_by.clone(),
            hostfile: spec.hostfile.clone(),
            bind_to: spec.bind_to.clone(),
            wdir: None, // the script changes directory, so a missing one fails with exit 97
        };
        let watch = SpawnWatch::start(spec);
        let spawned = slm_ffi::spawn(&req);
        watch.stop();
        let inter = spawned.map_err(|e| match e.bad_text {
            Some(_) => format!("cannot start {}: {e}", spec.name),
            None => format!("MPI_Comm_spawn could not start {} ({} of {} ranks failed; see {})", spec.name, e.failed, spec.nprocs, spec.log.display()),
        })?;
        Ok(Solver {
            name: spec.name,
            comm: inter,
            nprocs: spec.nprocs,
            log: spec.log.clone(),
            pid_dir: spec.pid_dir.clone(),
            procs: Vec::new(),
            ranks: Vec::new(),
            connected: true,
        })
    }

    /// Read the pid files the ranks wrote (waits up to `wait` for all of them).
    pub fn read_pids(&mut self, wait: Duration) {
        let t0 = Instant::now();
        loop {
            let procs: Vec<(String, i32)> = (0..self.nprocs).filter_map(|r| pid_file(&self.pid_dir, self.name, r)).collect();
            if procs.len() == self.nprocs as usize || t0.elapsed() > wait {
                self.procs = procs;
                return;
            }
            std::thread::sleep(Duration::from_millis(20));
        }
    }

    /// User CPU seconds of each local rank so far, from /proc (None where not readable).
    pub fn user_cpu(&self, host: &str) -> Vec<Option<f64>> {
        let tck = unsafe { libc::sysconf(libc::_SC_CLK_TCK) } as f64;
        self.procs
            .iter()
            .map(|(h, pid)| {
                if h != host {
                    return None;
                }
                let s = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
                // Fields after the ')' that closes the command name; utime is field 14.
                let rest = &s[s.rfind(')')? + 2..];
                let f: Vec<&str> = rest.split_whitespace().collect();
                Some(f.get(11)?.parse::<f64>().ok()? / tck)
            })
            .collect()
    }

    pub fn disconnect(&mut self) {
        if self.connected {
            unsafe { ffi::MPI_Comm_disconnect(&mut self.comm) };
            self.connected = false;
        }
    }
}

/// The "host pid" a spawned rank wrote before it exec'd its program.
fn pid_file(dir: &Path, name: &str, rank: i32) -> Option<(String, i32)> {
    let s = std::fs::read_to_string(dir.join(format!("{name}.{rank}"))).ok()?;
    let mut it = s.split_whitespace();
    Some((it.next()?.to_string(), it.next()?.parse::<i32>().ok()?))
}

/// A thread that watches an MPI_Comm_spawn under way. Open MPI does not return from the
/// spawn when a spawned rank exits before its MPI_Init completes (a missing library, a
/// failed orte_init): it aborts the child job and the driver would wait for ever. So every
/// 50 ms the thread checks the ranks that wrote their pid files and the time. On a failure
/// it prints the error, kills the run's ranks on this host and ends the driver with exit
/// code 1; the singleton's orted goes with it (its pipe closes).
struct SpawnWatch {
    done: std::sync::Arc<std::sync::atomic::AtomicBool>,
    thread: std::thread::JoinHandle<()>,
}

impl SpawnWatch {
    fn start(spec: &SpawnSpec) -> SpawnWatch {
        use std::sync::atomic::Ordering;
        let done = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
        let flag = done.clone();
        let (name, nprocs, log, dir, timeout, ending) = (spec.name, spec.nprocs, spec.log.clone(), spec.pid_dir.clone(), spec.timeout, spec.ending);
        let started = spec.started.clone();
        let thread = std::thread::spawn(move || {
            let host = local_host();
            let t0 = Instant::now();
            while !flag.load(Ordering::SeqCst) {
                let own: Vec<Option<(String, i32)>> = (0..nprocs).map(|r| pid_file(&dir, name, r)).collect();
                let exited = own.iter().enumerate().find_map(|(r, p)| {
                    let (h, pid) = p.as_ref()?;
                    dead_rank(&[(h.clone(), *pid)], &host)
                        .map(|_| format!("rank {r} (pid {pid}) exited before its MPI_Init completed, so MPI_Comm_spawn cannot return"))
                });
                let failure = exited.or_else(|| {
                    (!timeout.is_zero() && t0.elapsed() > timeout).then(|| {
                        format!(
                            "MPI_Comm_spawn has not returned after {:.0} s (--startup-timeout); {} of {nprocs} ranks wrote their pid",
                            timeout.as_secs_f64(),
                            own.iter().flatten().count()
                        )
                    })
                });
                if let Some(why) = failure {
                    if flag.load(Ordering::SeqCst) {
                        return; // the spawn returned meanwhile: the run loop's watch takes over
                    }
                    eprintln!(
                        "slm-couple: error: cannot start {name}: {why}.\n  log: {}\n  last lines of the log:\n{}\nslm-couple: {ending}",
                        log.display(),
                        tail(&log, 15).lines().map(|l| format!("    {l}")).collect::<Vec<_>>().join("\n")
                    );
                    // this spawn's ranks and the solvers started before; only pids of this run
                    // (a pid file of an earlier run may name someone else's process by now)
                    kill_local(&own.iter().flatten().cloned().collect::<Vec<_>>(), &host);
                    for w in &started {
                        kill_local(&w.procs, &host);
                    }
                    // the main thread is inside MPI_Comm_spawn: no unwinding, no MPI_Finalize
                    unsafe { libc::_exit(crate::error::exit::RUN_FAILED) };
                }
                std::thread::sleep(Duration::from_millis(50));
            }
        });
        SpawnWatch { done, thread }
    }

    fn stop(self) {
        self.done.store(true, std::sync::atomic::Ordering::SeqCst);
        self.thread.join().ok();
    }
}

/// SIGKILL the given ranks that run on this host.
fn kill_local(procs: &[(String, i32)], host: &str) {
    for (h, pid) in procs {
        if h == host && *pid > 0 {
            unsafe { libc::kill(*pid, libc::SIGKILL) };
        }
    }
}

pub fn tail(path: &Path, n: usize) -> String {
    tail_text(&std::fs::read_to_string(path).unwrap_or_default(), n)
}

/// The last `n` non-empty lines of a text.
pub fn tail_text(s: &str, n: usize) -> String {
    let lines: Vec<&str> = s.lines().filter(|l| !l.trim().is_empty()).collect();
    let start = lines.len().saturating_sub(n);
    lines[start..].join("\n")
}

/// The first rank on this host whose process is gone, if any. Ranks on other hosts cannot
/// be watched this way (see README, "Faults"); --stall-timeout covers them.
pub fn dead_rank(procs: &[(String, i32)], host: &str) -> Option<usize> {
    procs.iter().position(|(h, pid)| h == host && unsafe { libc::kill(*pid, 0) } != 0 && std::io::Error::last_os_error().raw_os_error() == Some(libc::ESRCH))
}

/// The hosts of a hostfile (Open MPI's format: `host [slots=N] ...`, `#` comments), checked
/// before anything is spawned: a missing, unreadable or empty file is bad input.
pub fn hostfile_hosts(path: &Path) -> Result<Vec<String>, crate::error::CaseError> {
    use crate::error::CaseError;
    let text = std::fs::read_to_string(path).map_err(|e| CaseError::File {
        file: path.to_path_buf(),
        message: format!("the hostfile of --hostfile cannot be read: {e}; expected a file with one host per line (`host slots=N`)"),
    })?;
    let hosts: Vec<String> = text
        .lines()
        .map(|l| l.split('#').next().unwrap_or("").trim())
        .filter(|l| !l.is_empty())
        .filter_map(|l| l.split_whitespace().next().map(String::from))
        .collect();
    if hosts.is_empty() {
        return Err(CaseError::File {
            file: path.to_path_buf(),
            message: "the hostfile of --hostfile names no host; expected one host per line (`host slots=N`)".into(),
        });
    }
    Ok(hosts)
}
