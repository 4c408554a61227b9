//! `slm-couple run <case>`: check the case, spawn slmFoam and slm-dem, run the coupling
//! loop (the paper's solution procedure, section 2.4), stop both, write the summary.

use crate::case::{Case, Overrides};
use crate::env::Environment;
use crate::error::Failure;
use crate::results;
use crate::solver::{local_host, Solver, SpawnSpec, Watched};
use crate::summary::{Exchange, ProgramCost, RunFigures, SceneSummary, StepRecord, Summary, WatchdogReport};
use mpi::ffi;
use slm_ffi::wire::{slm_hello, slm_particle, slm_rank_info, SLM_PROTOCOL_VERSION, SLM_ROLE_CFD, SLM_ROLE_DEM};
use slm_ffi::{Channel, Message, Stamp, TransportError};
use std::path::PathBuf;
use std::time::{Duration, Instant};

/// The options of `slm-couple run`, parsed by clap straight into this struct (the doc
/// comments are the `--help` text).
#[derive(Debug, Clone, clap::Args)]
pub struct RunOptions {
    /// Case directory with CFD/ and DEM/
    pub case: PathBuf,
    #[command(flatten)]
    pub overrides: Overrides,
    /// Replace the results of an earlier slm-couple run of this case
    #[arg(long)]
    pub overwrite: bool,
    /// Continue from the case's last complete checkpoint (case/checkpoints/<steps>/)
    #[arg(long)]
    pub restart: bool,
    /// No progress lines
    #[arg(long, short)]
    pub quiet: bool,
    /// Open MPI mapping of the spawned ranks (MPI_Comm_spawn info map_by); the default
    /// lets the solvers share cores with the waiting driver; an empty value sets none
    // (spelled out so that clap takes the parser's Option as the value, not as "optional")
    #[arg(long, default_value = "slot:OVERSUBSCRIBE", value_parser = non_empty)]
    pub map_by: ::std::option::Option<String>,
    /// Hostfile for the spawned ranks (MPI_Comm_spawn info hostfile)
    #[arg(long)]
    pub hostfile: Option<PathBuf>,
    /// Open MPI binding of the spawned ranks (MPI_Comm_spawn info bind_to: none, core,
    /// socket ...). `auto` (the default): none when the driver is not under mpirun and has
    /// no hostfile, because each such run places its ranks as if it had the host alone, so
    /// that runs side by side (`study --jobs N`, two runs) were all bound to core 0; under
    /// mpirun or with a hostfile, Open MPI's own. `mpi`: Open MPI's own (docs/scaling.md)
    #[arg(long, default_value = "auto", value_parser = non_empty_word)]
    pub bind_to: String,
    /// End the run if a solver sends nothing for this many seconds (0: no limit;
    /// processes on this host are watched regardless)
    #[arg(long, default_value = "0", value_parser = seconds)]
    pub stall_timeout: Duration,
    /// Progress: one line every N coupling steps (default: a line a second on a terminal,
    /// else every 1/20 of the run)
    #[arg(long)]
    pub progress_every: Option<i64>,
    /// Seconds to wait for a solver to start (MPI_Comm_spawn) and for its first message
    #[arg(long, default_value = "120", value_parser = seconds)]
    pub startup_timeout: Duration,
    /// Open MPI's mpi_yield_when_idle for the spawned solvers: `mpi` leaves it to Open MPI
    /// (which counts the ranks of each spawn alone: 2 slmFoam ranks on 2 cores are not
    /// "oversubscribed" and spin while they wait, beside the driver and slm-dem), `on`
    /// sets it, `auto` sets it when the driver and all ranks outnumber this host's cores
    /// (no hostfile), `off` clears it (docs/scaling.md)
    #[arg(long, default_value = "mpi", value_parser = ["mpi", "auto", "on", "off"])]
    pub mpi_yield: String,
}

/// The OMPI_MCA_mpi_yield_when_idle value the spawned solvers get for `--mpi-yield`, if any.
/// A value already in the environment is the user's and is left alone.
fn mpi_yield_value(mode: &str, hostfile: bool, ranks: i64) -> Option<&'static str> {
    if std::env::var_os("OMPI_MCA_mpi_yield_when_idle").is_some() {
        return None;
    }
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get()) as i64;
    match mode {
        "on" => Some("1"),
        "off" => Some("0"),
        "auto" if !hostfile && 1 + ranks > cores => Some("1"),
        _ => None,
    }
}

/// The bind_to info key the spawns get for `--bind-to`, if any. An
/// OMPI_MCA_hwloc_base_binding_policy in the environment is the user's and is left alone.
pub(crate) fn bind_to_value(mode: &str, hostfile: bool) -> Option<String> {
    let user_policy = std::env::var_os("OMPI_MCA_hwloc_base_binding_policy").is_some();
    match mode {
        "mpi" => None,
        "auto" if user_policy || slm_ffi::spawn::under_mpirun() || hostfile => None,
        "auto" => Some("none".into()),
        other => Some(other.into()),
    }
}

fn non_empty_word(s: &str) -> Result<String, String> {
    if s.is_empty() || s.contains(char::is_whitespace) {
        return Err("expected auto, mpi or an Open MPI binding (none, core, socket ...)".into());
    }
    Ok(s.to_string())
}

/// `--map-by ""` means no map_by at all (Open MPI's own placement).
fn non_empty(s: &str) -> Result<Option<String>, String> {
    Ok((!s.is_empty()).then(|| s.to_string()))
}

/// A number of seconds; negative counts as 0.
fn seconds(s: &str) -> Result<Duration, String> {
    let v: f64 = s.parse().map_err(|e| format!("{e}: expected seconds"))?;
    if v.is_nan() {
        return Err("expected seconds, not NaN".into());
    }
    Ok(Duration::from_secs_f64(v.max(0.0)))
}

/// Why waiting for a solver ended.
#[derive(Debug)]
enum WaitError {
    Died {
        program: &'static str,
        rank: usize,
        pid: i32,
        log: PathBuf,
    },
    Stalled(Duration),
    /// A message from the solver arrived while the driver was sending to it.
    Incoming,
}

struct Link<'a> {
    solver: Solver,
    host: &'a str,
    stall: Duration,
    watch: Vec<Watched>,
}

impl<'a> Link<'a> {
    fn watched(&self) -> Watched {
        Watched { name: self.solver.name, procs: self.solver.procs.clone(), log: self.solver.log.clone() }
    }

    fn check(&self) -> impl FnMut() -> Result<(), WaitError> + '_ {
        let t0 = Instant::now();
        let mut last = Instant::now();
        move || {
            // Checking processes costs a syscall per rank; every 50 ms is plenty.
            if last.elapsed() >= Duration::from_millis(50) {
                last = Instant::now();
                for w in &self.watch {
                    if let Some(r) = crate::solver::dead_rank(&w.procs, self.host) {
                        return Err(WaitError::Died { program: w.name, rank: r, pid: w.procs[r].1, log: w.log.clone() });
                    }
                }
            }
            if !self.stall.is_zero() && t0.elapsed() > self.stall {
                return Err(WaitError::Stalled(self.stall));
            }
            Ok(())
        }
    }

    fn fail(&self, what: &str, e: TransportError<WaitError>) -> Failure {
        let (program, rank, how, log) = match &e {
            TransportError::Aborted(WaitError::Died { program, rank, pid, log }) => {
                (*program, Some(*rank), format!("rank {rank} (pid {pid}) died"), log.clone())
            }
            TransportError::Aborted(WaitError::Stalled(d)) => {
                (self.solver.name, None, format!("sent nothing for {:.0} s", d.as_secs_f64()), self.solver.log.clone())
            }
            TransportError::Aborted(WaitError::Incoming) => (self.solver.name, None, "sent a message out of turn".to_string(), self.solver.log.clone()),
            TransportError::TooLarge(n) => (self.solver.name, None, format!("sent a message of {n} bytes"), self.solver.log.clone()),
            TransportError::Protocol(t) => (
                self.solver.name,
                None,
                format!("sent a message that does not fit the protocol: {t}; rebuild both (scripts/setup.sh)"),
                self.solver.log.clone(),
            ),
        };
        let message = format!(
            "{program} {how} while the driver waited for {what} from {}.\n  log: {}\n  last lines of the log:\n{}",
            self.solver.name,
            log.display(),
            indent(&crate::solver::tail(&log, 15))
        );
        Failure::Solver { program: program.into(), rank, message }
    }

    fn protocol(&self, message: String) -> Failure {
        Failure::Protocol { program: self.solver.name.into(), message }
    }

    fn channel(&self) -> Channel {
        Channel::new(self.solver.comm, 0)
    }

    /// Receive the next message from rank 0 and take its payload with `take` (one of the
    /// `Message::into_*`); an ERROR message from any rank becomes the solver's own error text.
    fn expect<T>(&self, what: &str, take: impl FnOnce(Message) -> Result<T, Message>) -> Result<(Stamp, T), Failure> {
        let mut check = self.check();
        let r = self.channel().recv_any(&mut check).map_err(|e| self.fail(what, e))?;
        if let Message::Error(text) = &r.message {
            return Err(Failure::Solver {
                program: self.solver.name.into(),
                rank: Some(r.from as usize),
                message: format!("{} (rank {}) reported an error: {}\n  log: {}", self.solver.name, r.from, text.trim(), self.solver.log.display()),
            });
        }
        if r.from != 0 {
            return Err(self.protocol(format!("{} from rank {}; only rank 0 talks to the driver", r.message.name(), r.from)));
        }
        let name = r.message.name();
        take(r.message).map(|t| (r.stamp, t)).map_err(|_| self.protocol(format!("expected {what}, got {name}")))
    }

    /// Send to rank 0 without blocking for good: while the send waits for the solver to
    /// take it, the solver's processes are watched and a message coming the other way (a
    /// solver that stopped to report an error) ends the wait and is read as `expect` reads it.
    fn send(&self, stamp: Stamp, m: &Message, what: &str) -> Result<(), Failure> {
        let ch = self.channel();
        let mut watch = self.check();
        let mut check = move || {
            if ch.message_waiting() {
                return Err(WaitError::Incoming);
            }
            watch()
        };
        match ch.send_checked(&stamp, m, &mut check) {
            Ok(()) => Ok(()),
            Err(TransportError::Aborted(WaitError::Incoming)) => {
                let (_, got) = self.expect(what, Ok::<Message, Message>)?;
                Err(self.protocol(format!("{} while the driver sent {what}", got.name())))
            }
            Err(e) => Err(self.fail(&format!("it to take {what}"), e)),
        }
    }
}

fn indent(s: &str) -> String {
    s.lines().map(|l| format!("    {l}")).collect::<Vec<_>>().join("\n")
}

pub fn run(opts: &RunOptions) -> Result<Summary, Failure> {
    let env = Environment::discover();
    let case = Case::load(&env, &opts.case, &opts.overrides)?;
    if opts.restart && opts.overwrite {
        return Err(crate::error::CaseError::File {
            file: case.root.clone(),
            message: "--restart continues the run whose results are in the case; --overwrite would remove them (and its checkpoints): pass one of them".into(),
        }
        .into());
    }
    let resume = if opts.restart { Some(restart_checkpoint(&case)?) } else { None };
    let slm_foam = env.slm_foam.clone().ok_or_else(|| Failure::Environment("slmFoam is not built; run scripts/setup.sh (see slm-couple doctor)".into()))?;
    let slm_dem = if case.dem {
        Some(env.slm_dem.clone().ok_or_else(|| Failure::Environment("slm-dem is not built; run scripts/setup.sh (see slm-couple doctor)".into()))?)
    } else {
        None
    };
    if let Some(h) = &opts.hostfile {
        crate::solver::hostfile_hosts(h)?;
    }
    // The physics plan (physics.auto: the scene's numbers decide the terms; slmFoam reads
    // CFD/constant/physicsPlan, rewritten at every run)
    let plan = crate::plan::plan_for_run(&env, &case.root, &mut |s: &str| {
        if !opts.quiet {
            eprintln!("slm-couple: {s}")
        }
    })?;
    if let Some(p) = &plan {
        crate::plan::write_physics_plan(p, &case.cfd)?;
    }
    let contact = if case.dem { dem_contact_check(&env, &case)? } else { None };
    // the smallest cell, for adaptiveCoupling's prediction of the displacement per exchange
    let cell = crate::dem_scene::smallest_cell(&env, &case.cfd)?;
    // coupling on-when(particles): the CFD domain a particle's sphere must overlap
    let waits_for_particles = plan.as_ref().map_or(false, |p| p.coupling.state == crate::plan::State::OnWhenParticles);
    // the user's `physics { coupling off; }` with particles: no exchange at all
    let coupling_off = case.dem && plan.as_ref().map_or(false, |p| p.coupling.state == crate::plan::State::Off);
    if coupling_off {
        say_early(opts, "coupling off (physics.coupling in slmProperties): every exchange is skipped");
    }
    let domain = if waits_for_particles { crate::dem_scene::cfd_box(&env, &case.cfd)? } else { None };
    if waits_for_particles && domain.is_none() {
        say_early(opts, "coupling: the CFD domain's box is unknown (no hex-block blockMeshDict): the exchange is on from the start");
    }
    crate::preprocess::check_case(&env, &case, &slm_foam)?;
    let mut manifest = results::prepare(&case, opts.overwrite, resume.is_some())?;
    let quiet = opts.quiet;
    let mut say = |s: &str| {
        if !quiet {
            eprintln!("slm-couple: {s}");
        }
    };
    say(&format!(
        "case {}: {} coupling steps of {} s ({} DEM steps each), slmFoam on {} rank(s), {}",
        case.root.display(),
        case.n_coupling_steps,
        case.coupling_interval,
        case.dem_steps_per_coupling,
        case.cfd_procs,
        if case.dem { format!("slm-dem on {} rank(s)", case.dem_procs) } else { "no DEM (dem no)".into() }
    ));
    for line in plan.as_ref().map(|p| p.render(&case.root)).unwrap_or_default().lines() {
        say(line);
    }
    match &resume {
        // the mesh and the decomposition of the run being continued stay; its time
        // directory comes from the checkpoint
        Some(r) => {
            if case.cfd_procs > 1 && !case.cfd.join("processor0/constant").is_dir() {
                crate::preprocess::prepare_cfd(&env, &case, &mut manifest, &mut say)?;
            }
            restore_cfd_time(&case, r)?;
            say(&format!(
                "continuing from {} (after coupling step {}, t = {:.6e} s, CFD time {})",
                r.dir.display(),
                r.state.steps_completed,
                r.state.t_completed,
                r.state.cfd_time
            ));
        }
        None => crate::preprocess::prepare_cfd(&env, &case, &mut manifest, &mut say)?,
    }

    // Results the solvers write: time directories appear as they go; record them after.
    manifest.record("log.slmFoam")?;
    manifest.record("summary.json")?;
    manifest.record("checkpoints")?;
    if case.dem {
        manifest.record("log.slm-dem")?;
        manifest.record("DEM/post")?;
        manifest.record("particles.csv")?;
        for p in results::RUN_PICTURES {
            manifest.record(format!("pictures/{p}"))?;
        }
        manifest.record(format!("DEM/{}", dem_log_name(&case, resume.as_ref())))?;
    }
    for r in 1..case.cfd_procs.max(case.dem_procs) {
        manifest.record(format!("log.slmFoam.{r}"))?;
        manifest.record(format!("log.slm-dem.{r}"))?;
    }

    let universe = mpi::initialize().ok_or_else(|| Failure::Environment("MPI is already initialised".into()))?;
    let host = local_host();
    let pid_dir = case.root.join(".slm-couple");
    let t_start = Instant::now();
    let cpu_start = own_user_cpu();

    let mut solver_env = env.foam_vars();
    let all_ranks = case.cfd_procs + if case.dem { case.dem_procs } else { 0 };
    if let Some(v) = mpi_yield_value(&opts.mpi_yield, opts.hostfile.is_some(), all_ranks) {
        solver_env.push(("OMPI_MCA_mpi_yield_when_idle".into(), v.into()));
    }
    let bind_to = bind_to_value(&opts.bind_to, opts.hostfile.is_some());
    // `started`: the solvers already running, watched while this one is spawned
    let spawn = |name: &'static str, program: PathBuf, args: Vec<String>, n: i64, cwd: PathBuf, started: Vec<Watched>| -> Result<Solver, Failure> {
        let spec = SpawnSpec {
            name,
            program,
            args,
            nprocs: n as i32,
            log: case.root.join(format!("log.{name}")),
            env: solver_env.clone(),
            cwd,
            pid_dir: pid_dir.clone(),
            map_by: opts.map_by.clone(),
            hostfile: opts.hostfile.clone(),
            bind_to: bind_to.clone(),
            append_log: resume.is_some(),
            timeout: opts.startup_timeout,
            started,
            ending: "last completed coupling step: none; ending the run",
        };
        let mut s = Solver::spawn(&spec).map_err(|message| Failure::Spawn { program: name.into(), message })?;
        s.read_pids(Duration::from_secs(5));
        Ok(s)
    };

    let mut cfd_args = vec!["-case".to_string(), case.cfd.to_string_lossy().to_string()];
    if case.cfd_procs > 1 {
        cfd_args.push("-parallel".into());
    }
    if let Some(r) = &resume {
        cfd_args.extend(["-restartFrom".to_string(), r.state.cfd_time.clone()]);
    }
    let cfd = Link {
        solver: spawn("slmFoam", slm_foam, cfd_args, case.cfd_procs, case.cfd.clone(), Vec::new())?,
        host: &host,
        stall: opts.startup_timeout,
        watch: Vec::new(),
    };
    let dem = match &slm_dem {
        Some(p) => {
            let args = vec![
                "--case".to_string(),
                case.root.to_string_lossy().to_string(),
                "--script".to_string(),
                case.dem_script.file_name().unwrap().to_string_lossy().to_string(),
            ];
            let args = match &resume {
                // LIGGGHTS reads the checkpoint's restart where the script says read_restart;
                // its log of the first part stays
                Some(r) => {
                    let mut a = args;
                    a.extend([
                        "--restart".to_string(),
                        r.dir.join("DEM/restart.dem").to_string_lossy().to_string(),
                        "--log".to_string(),
                        dem_log_name(&case, Some(r)),
                    ]);
                    a
                }
                None => args,
            };
            Some(Link {
                solver: spawn("slm-dem", p.clone(), args, case.dem_procs, case.root.clone(), vec![cfd.watched()])?,
                host: &host,
                stall: opts.startup_timeout,
                watch: Vec::new(),
            })
        }
        None => None,
    };

    let mut watch = vec![cfd.watched()];
    watch.extend(dem.as_ref().map(|d| d.watched()));
    let mut cfd = cfd;
    cfd.watch = watch.clone();
    let dem = dem.map(|mut d| {
        d.watch = watch;
        d
    });
    let mut summary = Summary::new(&case);
    summary.plan = plan;
    summary.dem_contact = contact;
    let wall_before = resume.as_ref().map_or(0.0, |r| r.state.summary.wall_seconds);
    let outcome = couple(&case, cell, domain, coupling_off, cfd, dem, opts, resume.as_ref(), t_start, &mut summary, &mut say);
    // the terms slmFoam switched on during the run (its log's trigger lines), beside the
    // coupling's (the driver's own, said when it fired)
    if let (Some(p), Ok(log)) = (summary.plan.as_mut(), std::fs::read_to_string(case.root.join("log.slmFoam"))) {
        // a continued run's log (appended) has a trigger fired before the checkpoint twice:
        // when it fired and slmFoam's carried-over line; listed once, at its first time
        let mut from_log = crate::plan::triggered_in(&log);
        crate::plan::merge_triggered(&mut from_log);
        for t in &from_log {
            say(&format!("physics trigger: {} switched on at t = {} s (max metal surface T {} K >= {} K)", t.term, t.time, t.value, t.threshold));
        }
        p.triggered.retain(|t| t.term == "coupling");
        p.triggered.extend(from_log);
        crate::plan::merge_triggered(&mut p.triggered);
    }
    match outcome {
        Ok((mut cfd, dem)) => {
            summary.wall_seconds = wall_before + t_start.elapsed().as_secs_f64();
            summary.programs.insert("driver".into(), ProgramCost { ranks: 1, user_cpu_seconds: vec![Some(own_user_cpu() - cpu_start)], ..Default::default() });
            cfd.solver.disconnect();
            if let Some(mut d) = dem {
                d.solver.disconnect();
            }
            describe_scene(&env, &case, &mut summary, &mut say);
            if let (Some(c), Some(s)) = (summary.dem_contact.as_mut(), summary.scene.as_ref()) {
                c.measured_overlap = Some(s.run.max_contact_overlap);
                if s.run.max_contact_overlap > c.max_overlap {
                    eprintln!(
                        "slm-couple: warning: the largest DEM contact overlap was {:.3} % of the radius (bound {} %; largest particle speed at the exchanges {:.3} m/s): \
                         the script's youngsModulus {:e} Pa is too soft for this scene (docs/dem.md \"Contact model\")",
                        100.0 * s.run.max_contact_overlap,
                        100.0 * c.max_overlap,
                        s.run.max_particle_speed,
                        c.youngs_modulus
                    );
                }
            }
            record_time_dirs(&case, &mut manifest)?;
            summary.write(&case.root.join("summary.json"))?;
            drop(universe);
            say(&format!(
                "{}: {} coupling steps in {:.2} s; summary in {}",
                match (&summary.interrupted, &summary.ended_solid) {
                    (Some(sig), _) => format!("stopped by {sig}"),
                    (None, Some(e)) => format!("done, solid at t = {:.6e} s (endWhenSolid; endTime {:e} s)", e.t, e.end_time),
                    (None, None) => "done".into(),
                },
                summary.steps_completed,
                summary.wall_seconds,
                case.root.join("summary.json").display()
            ));
            Ok(summary)
        }
        Err(e) => {
            let msg = e.to_string();
            record_time_dirs(&case, &mut manifest).ok();
            summary.wall_seconds = wall_before + t_start.elapsed().as_secs_f64();
            summary.error = Some(msg.clone());
            // the run-control figures of the steps that ran (the paper scene's envelope
            // and a watchdog stop read them)
            summary.scene = Some(SceneSummary { scene: None, run: RunFigures::of(&summary.steps) });
            summary.write(&case.root.join("summary.json")).ok();
            eprintln!(
                "slm-couple: error: {msg}\nslm-couple: last completed coupling step: {} (t = {} s); ending the run",
                if summary.steps_completed > 0 { (summary.steps_completed - 1).to_string() } else { "none".into() },
                summary.t_completed
            );
            // MPI_Abort ends every process of the run, the other solver's included, so none
            // is left waiting; the exit code is the driver's RUN_FAILED.
            unsafe { ffi::MPI_Abort(ffi::RSMPI_COMM_WORLD, crate::error::exit::RUN_FAILED) };
            unreachable!()
        }
    }
}

/// adaptiveCoupling: the exchanges coupling step k is split into (DEM steps shared out
/// evenly), so that no particle moves more than maxDisplacementCells per exchange. Predicted
/// from the step before: its fastest particle at an exchange times the interval over the
/// smallest cell, or its largest measured displacement per exchange times its exchanges,
/// whichever is larger; back to 1 when that is small. The first step (and the first of a
/// continued run without the record) has one.
fn exchanges_for(case: &Case, cell: Option<f64>, steps: &[StepRecord]) -> i64 {
    let n_dem = case.dem_steps_per_coupling;
    if !case.adaptive_coupling || !case.dem || n_dem <= 1 {
        return 1;
    }
    let Some(last) = steps.last() else { return 1 };
    let by_speed = cell.map_or(0.0, |dx| last.max_particle_speed * case.coupling_interval / dx);
    let measured = last.max_displacement_cells * last.exchanges.max(1) as f64;
    let per_interval = by_speed.max(measured);
    ((per_interval / case.max_displacement_cells).ceil() as i64).clamp(1, n_dem)
}

/// Before spawning: the DEM's x-y boundaries agree with the CFD mesh (refused otherwise),
/// and the Hertz overlap of the script's modulus at couplingProperties contactSpeed (a
/// warning above 1 % of R). docs/dem.md "Contact model", "Boundaries".
fn dem_contact_check(env: &Environment, case: &Case) -> Result<Option<crate::dem_scene::ContactCheck>, Failure> {
    crate::dem_scene::check_boundaries(env, &case.cfd, &case.dem_dir, &case.dem_script)?;
    // the layer the static overlap is estimated for: the bed's (DEM/bed/powder.json), else
    // 0.1 mm of powder
    let layer = std::fs::read_to_string(case.dem_dir.join("bed/powder.json"))
        .ok()
        .and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok())
        .and_then(|v| v["layer"].as_f64())
        .unwrap_or(1e-4);
    let check = crate::dem_scene::contact_check(&case.dem_script, &case.dem_dir, case.contact_speed, layer)?;
    if let Some(c) = &check {
        if c.estimated_overlap > c.max_overlap {
            eprintln!(
                "slm-couple: warning: {}: youngsModulus {:e} Pa gives an estimated contact overlap of {:.2} % of the radius at {} m/s \
                 (couplingProperties contactSpeed{}), above {} %: it holds {:.3} m/s; for {} m/s use E >= {:.3e} Pa and a time step \
                 below 20 % of the Rayleigh time (docs/dem.md \"Contact model\")",
                case.dem_script.display(),
                c.youngs_modulus,
                100.0 * c.estimated_overlap,
                c.contact_speed,
                if c.contact_speed_entry { "" } else { ", default" },
                100.0 * c.max_overlap,
                c.speed_at_max_overlap,
                c.contact_speed,
                c.youngs_modulus * (c.contact_speed / c.speed_at_max_overlap).powi(2)
            );
        }
    }
    Ok(check)
}

/// The scene's figures and pictures from what the run wrote; one that cannot be made is a
/// warning, since the results themselves are complete.
fn describe_scene(env: &Environment, case: &Case, summary: &mut Summary, say: &mut dyn FnMut(&str)) {
    let run = RunFigures::of(&summary.steps);
    let mut scene = crate::post::Scene {
        particles_melted: summary.steps.iter().map(|s| s.n_melted).sum(),
        energy_ledger_error: summary.steps.last().map_or(0.0, |s| s.ledger_error),
        laser_energy_absorbed_j: summary.steps.iter().map(|s| s.laser_absorbed_w * case.coupling_interval).sum(),
        ..Default::default()
    };
    crate::post::particles(case, &mut scene);
    let dir = case.root.join("pictures");
    if let Err(e) = std::fs::create_dir_all(&dir) {
        eprintln!("slm-couple: warning: cannot create {}: {e}", dir.display());
        summary.scene = Some(SceneSummary { scene: Some(scene), run });
        return;
    }
    let csv = case.root.join("particles.csv");
    if csv.is_file() {
        let out = dir.join("particle_paths.png");
        match crate::tracks::read(&csv).map_err(|e| e.to_string()).and_then(|rows| crate::pictures::particle_paths(&rows, &out).map_err(|e| e.to_string())) {
            Ok(()) => say(&format!("picture: {}", out.display())),
            Err(e) => eprintln!("slm-couple: warning: could not draw {}: {e}", out.display()),
        }
    }
    // A decomposed run's last fields are reconstructed first (post::surface)
    match crate::post::surface(env, case, &mut scene, &dir) {
        Ok(Some(p)) => say(&format!("picture: {}", p.display())),
        Ok(None) => {}
        Err(e) => eprintln!("slm-couple: warning: no surface height map: {e}"),
    }
    // Track metrics (driver/src/metrics, docs/track-metrics.md).
    let classes = match crate::metrics::for_case(env, case, &dir, &summary.melted_ids) {
        Ok(Some((m, pics, classes))) => {
            pics.iter().for_each(|p| say(&format!("picture: {}", p.display())));
            summary.track_metrics = Some(m);
            classes
        }
        Ok(None) => Default::default(),
        Err(e) => {
            eprintln!("slm-couple: warning: no track metrics: {e}");
            Default::default()
        }
    };
    // ParaView: CFD/case.foam and the particles per written time (README).
    match crate::metrics::paraview::write(&case.root, &case.cfd, &classes) {
        Ok(f) => say(&format!("paraview: {} and {} particle files in {}", case.cfd.join("case.foam").display(), f.len(), case.root.join("paraview").display())),
        Err(e) => eprintln!("slm-couple: warning: no ParaView output: {e}"),
    }
    summary.scene = Some(SceneSummary { scene: Some(scene), run });
}

fn record_time_dirs(case: &Case, m: &mut results::Manifest) -> std::io::Result<()> {
    for rel in results::existing_outputs(case) {
        m.record(rel)?;
    }
    Ok(())
}

pub fn own_user_cpu() -> f64 {
    let mut ru: libc::rusage = unsafe { std::mem::zeroed() };
    unsafe { libc::getrusage(libc::RUSAGE_SELF, &mut ru) };
    ru.ru_utime.tv_sec as f64 + ru.ru_utime.tv_usec as f64 * 1e-6
}

fn hello(link: &Link, role: u32) -> Result<(slm_hello, Vec<slm_rank_info>), Failure> {
    let (_, h) = link.expect("its HELLO", Message::into_hello)?;
    if h.version != SLM_PROTOCOL_VERSION as i32 {
        return Err(link.protocol(format!("it speaks protocol version {}, the driver {}: rebuild both (scripts/setup.sh)", h.version, SLM_PROTOCOL_VERSION)));
    }
    if h.role != role as i32 {
        return Err(link.protocol(format!("it introduced itself with role {}, expected {role}", h.role)));
    }
    let (_, ranks) = link.expect("its rank list", Message::into_ranks)?;
    if ranks.len() as i64 != h.nranks {
        return Err(link.protocol(format!("HELLO says {} ranks, RANKS lists {}", h.nranks, ranks.len())));
    }
    Ok((h, ranks))
}

type Links<'a> = (Link<'a>, Option<Link<'a>>);

/// The largest overlap of a particle's sphere with the box [lo, hi]: its index and R - d, d
/// the distance of its centre from the box (0 inside); None when no sphere overlaps.
pub fn deepest_overlap(particles: &[slm_particle], lo: &[f64; 3], hi: &[f64; 3]) -> Option<(usize, f64)> {
    particles
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let d2: f64 = (0..3).map(|a| (lo[a] - p.x[a]).max(p.x[a] - hi[a]).max(0.0).powi(2)).sum();
            (i, p.radius - d2.sqrt())
        })
        .filter(|(_, o)| *o > 0.0)
        .max_by(|a, b| a.1.total_cmp(&b.1))
}

fn say_early(opts: &RunOptions, s: &str) {
    if !opts.quiet {
        eprintln!("slm-couple: {s}");
    }
}

#[allow(clippy::too_many_arguments)]
fn couple<'a>(
    case: &Case,
    cell: Option<f64>,
    domain: Option<([f64; 3], [f64; 3])>,
    coupling_off: bool,
    mut cfd: Link<'a>,
    mut dem: Option<Link<'a>>,
    opts: &RunOptions,
    resume: Option<&Resume>,
    t_start: Instant,
    summary: &mut Summary,
    say: &mut dyn FnMut(&str),
) -> Result<Links<'a>, Failure> {
    cfd.solver.ranks = hello(&cfd, SLM_ROLE_CFD)?.1;
    cfd.stall = opts.stall_timeout;
    if let Some(d) = dem.as_mut() {
        let (h, ranks) = hello(d, SLM_ROLE_DEM)?;
        d.solver.ranks = ranks;
        // The driver checked couplingInterval against the script's timestep; LIGGGHTS
        // must run with that same step, or the DEM would drift from the CFD.
        if (h.time_step - case.dem_timestep).abs() > 1e-9 * case.dem_timestep {
            return Err(Failure::Entry {
                file: case.dem_script.clone(),
                entry: "timestep".into(),
                message: format!("slm-dem runs with timestep {} s, but the script sets {} s", h.time_step, case.dem_timestep),
            });
        }
        d.stall = opts.stall_timeout;
    }

    let mut particles: Vec<slm_particle> = Vec::new();
    // the steps already run (a continued run: those of its checkpoint)
    let first_step = resume.map_or(0, |r| r.state.steps_completed);
    let csv = case.root.join("particles.csv");
    let mut tracks = match (&dem, case.track_interval) {
        (Some(_), n) if n > 0 => Some(
            if resume.is_some() { crate::tracks::Tracks::resume(&csv, n, first_step) } else { crate::tracks::Tracks::create(&csv, n) }
                .map_err(|e| Failure::output(&csv, format!("cannot write it: {e}")))?,
        ),
        _ => None,
    };
    let mut melt_events: Vec<crate::checkpoint::MeltRecord> = Vec::new();
    if let Some(r) = resume {
        let st = &r.state;
        summary.steps = st.summary.steps.clone();
        summary.first_exchange = st.summary.first_exchange.clone();
        summary.continued = st.summary.continued.clone();
        summary.steps_completed = st.steps_completed;
        summary.t_completed = st.t_completed;
        melt_events = st.melt_events.clone();
        // The last step's loads are not in the LIGGGHTS restart: the DEM applies them
        // from its first step on, as it would have without the stop
        if let Some(d) = &dem {
            let loads: Vec<slm_ffi::wire::slm_particle_force> = st.loads.iter().map(|l| l.to_wire()).collect();
            d.send(Stamp::step(first_step - 1), &Message::Forces(loads), "the particle forces of the checkpoint")?;
        }
    }
    // coupling on-when(particles) (physics.auto with particles, docs/physics-auto.md): while
    // no particle's sphere overlaps the CFD domain the exchange is skipped (slmFoam gets no
    // particles, the DEM zero loads); on from the first DEM state in which one does
    let mut waiting_for_particles = domain;
    // a continued run: a coupling that started before the checkpoint (an exchange not
    // skipped) stays on, with its trigger record; it is not checked again
    if let Some(r) = resume {
        if r.state.summary.steps.iter().any(|s| s.exchanges > s.exchanges_skipped) {
            waiting_for_particles = None;
            let carried = r.state.summary.plan.as_ref().map_or(Vec::new(), |p| p.triggered.iter().filter(|t| t.term == "coupling").cloned().collect());
            if let Some(plan) = summary.plan.as_mut() {
                for t in &carried {
                    say(&format!("physics trigger: coupling was switched on at t = {} s, before the checkpoint (carried over)", t.time));
                }
                plan.triggered.extend(carried);
            }
        }
    }
    if let Some(se) = &case.end_when_solid {
        say(&format!(
            "endWhenSolid: the run ends after the first coupling step that ends after the scan path (t = {:.6e} s) with no metal at or above the solidus {} K ({}); endTime {:e} s at the latest",
            se.scan_end, se.solidus, se.solidus_from, case.end_time
        ));
        if se.scan_end >= case.end_time {
            say("endWhenSolid: the scan path ends at or after endTime: the run ends at endTime");
        }
    }
    let mut progress = Progress::new(opts.progress_every, case.n_coupling_steps);
    progress.first = first_step;
    catch_stop_signals();
    if resume.is_some() {
        // in the progress line's form, once a stop signal is caught: a scheduler (or a
        // test) that waits for "step K/" to stop the run while step K + 1 runs sees it for
        // a continued run's first step too
        say(&format!("step {first_step}/{} from the checkpoint: continuing", case.n_coupling_steps));
    }
    for k in first_step..case.n_coupling_steps {
        if let (Some(r), true) = (resume, k == first_step) {
            summary.continued.push(crate::summary::Continued {
                from_step: k,
                t: r.state.t_completed,
                checkpoint: r.dir.to_string_lossy().to_string(),
                startup_seconds: t_start.elapsed().as_secs_f64(),
            });
        }
        let t0 = case.start_time + k as f64 * case.coupling_interval;
        let t1 = if k + 1 == case.n_coupling_steps { case.end_time } else { t0 + case.coupling_interval };
        let step_start = Instant::now();
        let mut rec = StepRecord { step: k, t1, ..Default::default() };

        // adaptiveCoupling: this step's exchanges, from the displacement the last one
        // predicts (docs/coupling.md "Adaptive exchange")
        let n_ex = exchanges_for(case, cell, &summary.steps);
        rec.exchanges = n_ex;
        let n_dem = case.dem_steps_per_coupling;
        let mut forces = Vec::new();
        let mut melts: Vec<slm_ffi::wire::slm_melt_event> = Vec::new();
        let mut dem_phase = 0.0;
        let mut cfd_phase = 0.0;
        for j in 0..n_ex {
            // exchange j: DEM steps [j N / n, (j + 1) N / n) of the step's N
            let (s0, s1) = (j * n_dem / n_ex, (j + 1) * n_dem / n_ex);
            let ta = if j == 0 { t0 } else { t0 + s0 as f64 * case.dem_timestep };
            let tb = if j + 1 == n_ex { t1 } else { t0 + s1 as f64 * case.dem_timestep };
            if j > 0 {
                // the loads and melt events of the exchange before, as at a step's end
                if let Some(d) = &dem {
                    d.send(Stamp::step(k), &Message::Forces(forces.clone()), "the particle forces")?;
                    d.send(Stamp::step(k), &Message::Melt(melts.clone()), "the melt events")?;
                }
                book_melts(k, &melts, &mut rec.n_melted, &mut summary.melted_ids, &mut melt_events);
            }
            // 1. DEM advances couplingInterval with the last forces and torques.
            let phase = Instant::now();
            if let Some(d) = &dem {
                let advance = Stamp { step: k, nsteps: s1 - s0, t0: ta, t1: tb, flags: 0 };
                d.send(advance, &Message::Advance, "ADVANCE")?;
                particles = d.expect("particle states", Message::into_particles)?.1;
                if let (Some(r), true) = (resume, k == first_step && j == 0) {
                    check_continued_particles(d, &r.state.particle_ids, &particles)?;
                }
                let (_, r) = d.expect("the end of the DEM step", Message::into_done)?;
                rec.dem_wall += r.wall_seconds;
                rec.dem_cpu += r.cpu_seconds;
                rec.max_particle_speed = rec.max_particle_speed.max(r.max_particle_speed);
                rec.max_contact_overlap = rec.max_contact_overlap.max(r.max_contact_overlap);
            }
            rec.n_particles = particles.len() as i64;
            dem_phase += phase.elapsed().as_secs_f64();
            let phase = Instant::now();
            if let Some((lo, hi)) = waiting_for_particles {
                if let Some((i, depth)) = deepest_overlap(&particles, &lo, &hi) {
                    waiting_for_particles = None;
                    let n_in = particles.iter().filter(|p| deepest_overlap(std::slice::from_ref(p), &lo, &hi).is_some()).count();
                    if k == first_step && j == 0 {
                        say(&format!("coupling on from the first exchange: {n_in} of {} particles overlap the CFD domain", particles.len()));
                    } else {
                        let p = &particles[i];
                        say(&format!(
                            "physics trigger: coupling switched on at t = {tb} s: particle {} (centre ({:.4e}, {:.4e}, {:.4e}) m, radius {:.4e} m) overlaps the CFD domain ({:.4e} .. {:.4e}, {:.4e} .. {:.4e}, {:.4e} .. {:.4e} m) by {depth:.4e} m; {n_in} of {} particles overlap",
                            p.id, p.x[0], p.x[1], p.x[2], p.radius, lo[0], hi[0], lo[1], hi[1], lo[2], hi[2], particles.len()
                        ));
                        if let Some(plan) = summary.plan.as_mut() {
                            plan.triggered.push(crate::plan::Triggered { term: "coupling".into(), time: tb, value: depth, threshold: 0.0 });
                        }
                    }
                }
            }
            let skip = coupling_off || waiting_for_particles.is_some();
            let exchanged: &[slm_particle] = if skip { &[] } else { &particles };
            if skip {
                rec.exchanges_skipped += 1;
            }

            // 2-6. CFD paints the particles, checks melting, solves heat, interface and flow
            // up to t1 and integrates the hydrodynamic load on each particle.
            cfd.send(Stamp { step: k, t0: ta, t1: tb, ..Default::default() }, &Message::Advance, "ADVANCE")?;
            cfd.send(Stamp::step(k), &Message::Particles(exchanged.to_vec()), "the particles")?;
            forces = cfd.expect("particle forces", Message::into_forces)?.1;
            if forces.len() != exchanged.len() {
                return Err(cfd.protocol(format!("slmFoam returned {} forces for {} particles", forces.len(), exchanged.len())));
            }
            if exchanged.len() != particles.len() {
                // no particle in the domain: no load on any
                forces = particles.iter().map(|p| slm_ffi::wire::slm_particle_force { id: p.id, ..Default::default() }).collect();
            }
            melts = cfd.expect("melt events", Message::into_melt)?.1;
            let (done, r) = cfd.expect("the end of the CFD step", Message::into_done)?;
            rec.cfd_wall += r.wall_seconds;
            rec.cfd_cpu += r.cpu_seconds;
            rec.cfd_coupling += r.coupling_seconds;
            rec.cfd_sub_steps += r.sub_steps;
            rec.cells_painted = r.n_cells_painted;
            rec.laser_absorbed_w = r.laser_absorbed_w;
            rec.laser_transmitted_w = r.laser_transmitted_w;
            rec.ledger_error = r.ledger_error;
            rec.losses_w = r.losses_w;
            rec.max_metal_speed = rec.max_metal_speed.max(r.max_metal_speed);
            rec.peak_metal_temperature = rec.peak_metal_temperature.max(r.peak_metal_temperature);
            rec.nan_cells = r.nan_cells;
            rec.cell_steps = r.cell_steps;
            rec.sigma_floored = r.sigma_floored;
            rec.marangoni_clipped = r.marangoni_clipped;
            rec.temperature_clipped = r.temperature_clipped;
            rec.delta_t_floor_steps = r.delta_t_floor_steps;
            rec.max_displacement_cells = rec.max_displacement_cells.max(r.max_displacement_cells);
            if let Some(w) = watchdog_report(k, done.t1, &r) {
                // slmFoam ended the step where the watchdog tripped: the run ends here, the
                // step's figures are kept and the time directories written before are the good ones
                rec.cfd_phase = cfd_phase + phase.elapsed().as_secs_f64();
                rec.dem_phase = dem_phase;
                rec.wall = step_start.elapsed().as_secs_f64();
                summary.steps.push(rec);
                let message = format!(
                    "watchdog: {} {}{} in cell {} of rank {} at ({:.6e}, {:.6e}, {:.6e}) m, coupling step {} (t = {:.6e} s){}; \
                     limits: couplingProperties watchdog {{ maxTemperature; maxSpeed; }} (docs/run-control.md)\n  log: {}",
                    w.field,
                    w.reason,
                    w.value.map(|v| format!(" ({v:.6e})")).unwrap_or_default(),
                    w.cell,
                    w.rank,
                    w.x[0],
                    w.x[1],
                    w.x[2],
                    k,
                    w.t,
                    if w.nan_cells > 0 { format!(", {} non-finite cells", w.nan_cells) } else { String::new() },
                    cfd.solver.log.display()
                );
                summary.watchdog = Some(w);
                return Err(Failure::Solver { program: "slmFoam".into(), rank: Some(0), message });
            }

            cfd_phase += phase.elapsed().as_secs_f64();
        }
        rec.dem_phase = dem_phase;
        rec.cfd_phase = cfd_phase;
        // Melted particles leave DEM; the new loads apply from the next DEM step on.
        let phase = Instant::now();
        if let Some(d) = &dem {
            d.send(Stamp::step(k), &Message::Forces(forces.clone()), "the particle forces")?;
            d.send(Stamp::step(k), &Message::Melt(melts.clone()), "the melt events")?;
        }
        rec.dem_send = phase.elapsed().as_secs_f64();
        book_melts(k, &melts, &mut rec.n_melted, &mut summary.melted_ids, &mut melt_events);
        if let Some(t) = tracks.as_mut() {
            t.record(k, t1, &particles, &forces).map_err(|e| Failure::output(&case.root.join("particles.csv"), format!("cannot write it: {e}")))?;
        }
        rec.wall = step_start.elapsed().as_secs_f64();
        if k == 0 || k + 1 == case.n_coupling_steps {
            let ex = Exchange::new(k, &particles, &forces);
            if k == 0 {
                summary.first_exchange = Some(ex);
            } else {
                summary.last_exchange = Some(ex);
            }
        }
        summary.steps.push(rec);
        summary.steps_completed = k + 1;
        summary.t_completed = t1;
        summary.wall_seconds = resume.map_or(0.0, |r| r.state.summary.wall_seconds) + t_start.elapsed().as_secs_f64();
        if let Some(se) = case.end_when_solid.as_ref().filter(|se| k + 1 < case.n_coupling_steps && se.reached(t1, rec.peak_metal_temperature)) {
            say(&format!(
                "endWhenSolid: the metal is solid after coupling step {} of {} (t = {t1:.6e} s; highest metal T of the step {:.1} K < solidus {} K; the scan ended at {:.6e} s): ending the run before endTime {:e} s",
                k + 1,
                case.n_coupling_steps,
                rec.peak_metal_temperature,
                se.solidus,
                se.scan_end,
                case.end_time
            ));
            summary.ended_solid = Some(crate::solid_end::EndedSolid {
                step: k,
                t: t1,
                peak_metal_temperature: rec.peak_metal_temperature,
                solidus: se.solidus,
                scan_end: se.scan_end,
                end_time: case.end_time,
            });
            summary.last_exchange = Some(Exchange::new(k, &particles, &forces));
            break;
        }
        let signal = stop_signal();
        if signal != 0 && k + 1 < case.n_coupling_steps {
            let name = if signal == libc::SIGINT { "SIGINT" } else { "SIGTERM" };
            eprintln!(
                "slm-couple: {}",
                format_args!("{name}: stopping after coupling step {} of {} (t = {t1:.6e} s); the solvers write their state", k + 1, case.n_coupling_steps)
            );
            summary.interrupted = Some(name.into());
            // A checkpoint that cannot be written (a full disk) must not cost the clean stop:
            // the solvers still write their state on STOP. A solver that failed fails the run.
            match write_checkpoint(case, &cfd, dem.as_ref(), &particles, &forces, &melts, &melt_events, summary, say) {
                Err(Failure::Output { file, message }) => {
                    eprintln!("slm-couple: warning: no checkpoint of the stop: {}: {message}", file.display())
                }
                r => r?,
            }
            break;
        }
        if case.checkpoint_interval > 0 && (k + 1) % case.checkpoint_interval == 0 && k + 1 < case.n_coupling_steps {
            write_checkpoint(case, &cfd, dem.as_ref(), &particles, &forces, &melts, &melt_events, summary, say)?;
        }
        if progress.due(k + 1, case.n_coupling_steps) {
            say(&progress.line(k + 1, case, t1, particles.len(), melts.len(), &rec));
        }
    }

    // Costs measured from /proc before the programs exit (local ranks only).
    summary.programs.insert("slmFoam".into(), cost_of(&cfd, summary, true));
    if let Some(d) = &dem {
        summary.programs.insert("slm-dem".into(), cost_of(d, summary, false));
    }
    cfd.send(Stamp::step(summary.steps_completed), &Message::Stop, "STOP")?;
    if let Some(d) = &dem {
        d.send(Stamp::step(summary.steps_completed), &Message::Stop, "STOP")?;
    }
    Ok((cfd, dem))
}

/// A run continued from its newest complete checkpoint (`--restart`).
pub struct Resume {
    pub dir: PathBuf,
    pub state: crate::checkpoint::SavedState,
}

/// `--restart`: the checkpoint to continue from, or why there is none or it does not fit
/// the case (before anything is spawned or changed).
fn restart_checkpoint(case: &Case) -> Result<Resume, Failure> {
    use crate::error::CaseError;
    let dir = crate::checkpoint::dir(&case.root);
    let Some((steps, path)) = crate::checkpoint::latest(&case.root) else {
        return Err(CaseError::Missing {
            path: dir,
            what: "a complete checkpoint for --restart (a folder checkpoints/<steps>/ with its 'complete' marker); \
                   a run writes them every checkpointInterval coupling steps (CFD/constant/couplingProperties) and when stopped by SIGTERM or SIGINT"
                .into(),
        }
        .into());
    };
    let state = crate::checkpoint::SavedState::read(&path)?;
    let refuse = |message: String| -> Failure { CaseError::File { file: path.clone(), message: format!("--restart: {message}") }.into() };
    if state.steps_completed != steps {
        return Err(refuse(format!("state.json says {} coupling steps, the folder's name {steps}", state.steps_completed)));
    }
    if steps >= case.n_coupling_steps {
        return Err(refuse(format!(
            "the checkpoint is after {steps} coupling steps and the case has {} (controlDict endTime): nothing is left to run",
            case.n_coupling_steps
        )));
    }
    let props = case.cfd.join("constant/couplingProperties");
    if let Some(ci) = state.coupling_interval {
        if (ci - case.coupling_interval).abs() > 1e-9 * ci {
            return Err(Failure::Entry {
                file: props,
                entry: "couplingInterval".into(),
                message: format!(
                    "{} s, but the checkpoint {} was written with {ci} s; a run is continued with its own coupling interval",
                    case.coupling_interval,
                    path.display()
                ),
            });
        }
    }
    let t = case.start_time + steps as f64 * case.coupling_interval;
    if (t - state.t_completed).abs() > 1e-6 * case.coupling_interval {
        return Err(refuse(format!(
            "the checkpoint is at t = {:e} s, but {steps} coupling steps from the case's startTime end at {t:e} s (CFD/system/controlDict startTime changed?)",
            state.t_completed
        )));
    }
    for base in cfd_time_bases(case, &path.join("CFD")) {
        if !base.join(&state.cfd_time).is_dir() {
            return Err(refuse(format!(
                "no slmFoam time directory {} for slmFoam on {} rank(s) (cfdProcs); a run is continued on the CFD ranks it was written on",
                base.join(&state.cfd_time).display(),
                case.cfd_procs
            )));
        }
    }
    if case.dem {
        crate::liggghts_script::check_continuable(&case.dem_script).map_err(|e| refuse(e.to_string()))?;
        if !path.join("DEM/restart.dem").is_file() {
            return Err(refuse("no DEM/restart.dem (LIGGGHTS writes none without particles): this checkpoint cannot continue the DEM".into()));
        }
    }
    Ok(Resume { dir: path, state })
}

/// The folders that hold slmFoam's time directories under `cfd` (CFD/ or a checkpoint's
/// CFD/): the case's processorN/ when decomposed.
fn cfd_time_bases(case: &Case, cfd: &std::path::Path) -> Vec<PathBuf> {
    if case.cfd_procs > 1 {
        (0..case.cfd_procs).map(|r| cfd.join(format!("processor{r}"))).collect()
    } else {
        vec![cfd.to_path_buf()]
    }
}

/// slmFoam continues from the checkpoint's copy of its time directory (put back in place
/// of the case's, which may be gone); later time directories of the run being continued
/// are superseded by the checkpoint and removed.
fn restore_cfd_time(case: &Case, r: &Resume) -> Result<(), Failure> {
    let t = r.state.t_completed;
    for (from, to) in cfd_time_bases(case, &r.dir.join("CFD")).into_iter().zip(cfd_time_bases(case, &case.cfd)) {
        for e in std::fs::read_dir(&to).map_err(|e| Failure::output(&to, format!("cannot read it: {e}")))?.flatten() {
            let later = e.file_name().to_str().and_then(|n| n.parse::<f64>().ok()).is_some_and(|v| v > t + 0.5 * case.coupling_interval);
            if later && e.path().is_dir() {
                std::fs::remove_dir_all(e.path())
                    .map_err(|err| Failure::output(&e.path(), format!("cannot remove this time directory after the checkpoint: {err}")))?;
            }
        }
        let target = to.join(&r.state.cfd_time);
        if target.exists() {
            std::fs::remove_dir_all(&target).map_err(|e| Failure::output(&target, format!("cannot replace it with the checkpoint's: {e}")))?;
        }
        crate::checkpoint::copy_tree(&from.join(&r.state.cfd_time), &target)
            .map_err(|e| Failure::output(&target, format!("cannot copy the checkpoint's time directory: {e}")))?;
    }
    Ok(())
}

/// LIGGGHTS's log (in DEM/): log.<script>; a continued part writes its own,
/// log.<script>.from-<steps>, since LIGGGHTS truncates its log.
fn dem_log_name(case: &Case, resume: Option<&Resume>) -> String {
    let base = format!("log.{}", case.dem_script.file_name().unwrap().to_string_lossy());
    match resume {
        Some(r) => format!("{base}.from-{}", r.state.steps_completed),
        None => base,
    }
}

/// The DEM of a continued run holds the checkpoint's particles, no other: a script that
/// made particles of its own besides its read_restart would double them.
fn check_continued_particles(dem: &Link, saved: &[i64], particles: &[slm_particle]) -> Result<(), Failure> {
    let known: std::collections::HashSet<i64> = saved.iter().copied().collect();
    let extra: Vec<String> = particles.iter().filter(|p| !known.contains(&p.id)).take(10).map(|p| p.id.to_string()).collect();
    if extra.is_empty() {
        return Ok(());
    }
    Err(Failure::Solver {
        program: "slm-dem".into(),
        rank: None,
        message: format!(
            "the continued DEM has particles the checkpoint does not (ids {}): the script made particles besides its read_restart\n  log: {}",
            extra.join(", "),
            dem.solver.log.display()
        ),
    })
}

/// A checkpoint after the step just completed: each solver writes its state on CHECKPOINT
/// and answers DONE, then the driver copies slmFoam's time directory and writes its own
/// state (checkpoint.rs); the folder becomes visible only when all of it is on disk.
#[allow(clippy::too_many_arguments)]
fn write_checkpoint(
    case: &Case,
    cfd: &Link,
    dem: Option<&Link>,
    particles: &[slm_particle],
    forces: &[slm_ffi::wire::slm_particle_force],
    melts: &[slm_ffi::wire::slm_melt_event],
    melt_events: &[crate::checkpoint::MeltRecord],
    summary: &Summary,
    say: &mut dyn FnMut(&str),
) -> Result<(), Failure> {
    let wall = Instant::now();
    let steps = summary.steps_completed;
    let t = summary.t_completed;
    let pending = crate::checkpoint::Pending::begin(&case.root, steps)?;
    let stamp = Stamp { step: steps - 1, t0: t, t1: t, ..Default::default() };
    if let Some(d) = dem {
        let text = pending.tmp.join("DEM").to_string_lossy().to_string();
        d.send(stamp, &Message::Checkpoint(text), "CHECKPOINT")?;
        d.expect("the end of its checkpoint", Message::into_done)?;
    }
    cfd.send(stamp, &Message::Checkpoint(String::new()), "CHECKPOINT")?;
    cfd.expect("the end of its checkpoint", Message::into_done)?;
    let time_name = pending.copy_time_dirs(case, t)?;
    let gone: std::collections::HashSet<i64> = melts.iter().map(|m| m.id).collect();
    let state = crate::checkpoint::DriverState {
        steps_completed: steps,
        t_completed: t,
        coupling_interval: case.coupling_interval,
        cfd_time: &time_name,
        particle_ids: particles.iter().map(|p| p.id).filter(|id| !gone.contains(id)).collect(),
        loads: forces.iter().filter(|f| !gone.contains(&f.id)).map(crate::checkpoint::LoadRecord::of).collect(),
        melt_events,
        summary,
    };
    let done = pending.finish(&state)?;
    say(&format!("checkpoint after step {steps} (t = {t:.6e} s, CFD time {time_name}) in {} ({:.2} s)", done.display(), wall.elapsed().as_secs_f64()));
    Ok(())
}

/// The signal (SIGTERM, SIGINT) that asked the run to stop, 0 if none.
static STOP_SIGNAL: std::sync::atomic::AtomicI32 = std::sync::atomic::AtomicI32::new(0);

extern "C" fn on_stop_signal(sig: libc::c_int) {
    STOP_SIGNAL.store(sig, std::sync::atomic::Ordering::SeqCst);
}

fn stop_signal() -> i32 {
    STOP_SIGNAL.load(std::sync::atomic::Ordering::SeqCst)
}

/// SIGTERM and SIGINT end the run after the coupling step under way (the solvers ignore
/// them while spawned). The handler is reset by its first signal: a second one ends the
/// driver at once, as without a handler.
fn catch_stop_signals() {
    crate::children::on_stop_signals(on_stop_signal, libc::SA_RESTART | libc::SA_RESETHAND);
}

/// The watchdog's verdict in a CFD report, if it tripped.
fn watchdog_report(step: i64, t: f64, r: &slm_ffi::wire::slm_step_report) -> Option<WatchdogReport> {
    use slm_ffi::wire::*;
    let (field, reason) = match r.watch_kind as u32 {
        SLM_WATCH_NONE => return None,
        SLM_WATCH_NAN_T => ("T", "non-finite"),
        SLM_WATCH_NAN_U => ("U", "non-finite"),
        SLM_WATCH_NAN_P => ("p_rgh", "non-finite"),
        SLM_WATCH_TEMPERATURE => ("T", "above maxTemperature"),
        SLM_WATCH_SPEED => ("U", "above maxSpeed"),
        _ => ("unknown", "unknown watchdog verdict"),
    };
    Some(WatchdogReport {
        field: field.into(),
        reason: reason.into(),
        value: r.watch_value.is_finite().then_some(r.watch_value),
        rank: r.watch_rank,
        cell: r.watch_cell,
        x: r.watch_x,
        step,
        t,
        nan_cells: r.nan_cells,
    })
}

/// The progress line: simulated time over end time, coupling steps per minute and the
/// time to the end at that rate. On a terminal a line a second; otherwise (a log file, a
/// batch job) one every `every` steps, so the log stays short.
struct Progress {
    start: Instant,
    last: Instant,
    every: Option<i64>,
    /// Steps done before this process started (a continued run's checkpoint)
    first: i64,
}

impl Progress {
    fn new(every: Option<i64>, n_steps: i64) -> Progress {
        use std::io::IsTerminal;
        let every = match every {
            Some(n) => Some(n.max(1)),
            None if std::io::stderr().is_terminal() => None,
            None => Some((n_steps / 20).max(1)),
        };
        Progress { start: Instant::now(), last: Instant::now() - Duration::from_secs(10), every, first: 0 }
    }

    /// A line after `done` of `n` steps?
    fn due(&mut self, done: i64, n: i64) -> bool {
        let due = done == n
            || done == self.first + 1
            || match self.every {
                Some(e) => done % e == 0,
                None => self.last.elapsed() >= Duration::from_secs(1),
            };
        if due {
            self.last = Instant::now();
        }
        due
    }

    fn line(&self, done: i64, case: &Case, t1: f64, particles: usize, melted: usize, rec: &StepRecord) -> String {
        let minutes = self.start.elapsed().as_secs_f64() / 60.0;
        let rate = if minutes > 0.0 { (done - self.first) as f64 / minutes } else { 0.0 };
        let left = (case.n_coupling_steps - done).max(0) as f64;
        let eta = if rate > 0.0 { format_duration(left / rate * 60.0) } else { "?".into() };
        format!(
            "step {}/{}  t = {:.6e} / {:.6e} s  {:.1} steps/min  ETA {}  particles {}  melted {}  step wall {:.3} s (cfd {:.3}, dem {:.3})",
            done, case.n_coupling_steps, t1, case.end_time, rate, eta, particles, melted, rec.wall, rec.cfd_wall, rec.dem_wall
        )
    }
}

/// 75 s -> "1m15s", 3700 s -> "1h01m".
fn format_duration(s: f64) -> String {
    let s = s.round().max(0.0) as u64;
    if s >= 3600 {
        format!("{}h{:02}m", s / 3600, (s % 3600) / 60)
    } else if s >= 60 {
        format!("{}m{:02}s", s / 60, s % 60)
    } else {
        format!("{s}s")
    }
}

fn cost_of(link: &Link, summary: &Summary, is_cfd: bool) -> ProgramCost {
    let wall: f64 = summary.steps.iter().map(|s| if is_cfd { s.cfd_wall } else { s.dem_wall }).sum();
    ProgramCost {
        ranks: link.solver.nprocs,
        user_cpu_seconds: link.solver.user_cpu(link.host),
        working_wall_seconds: wall,
        hosts: link.solver.procs.iter().map(|(h, p)| format!("{h}:{p}")).collect(),
    }
}

/// Books the melt events of one exchange of coupling step `k`: the step's count, the ids of
/// the summary, and the records a checkpoint keeps.
fn book_melts(k: i64, melts: &[slm_ffi::wire::slm_melt_event], n_melted: &mut i64, ids: &mut Vec<i64>, records: &mut Vec<crate::checkpoint::MeltRecord>) {
    *n_melted += melts.len() as i64;
    ids.extend(melts.iter().map(|m| m.id));
    records.extend(melts.iter().map(|m| crate::checkpoint::MeltRecord { step: k, id: m.id, volume: m.volume, temperature: m.temperature, x: m.x }));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sphere_overlaps_the_box_by_its_radius_less_its_centres_distance() {
        let p = |id: i64, x: [f64; 3], radius: f64| slm_particle { id, x, radius, ..Default::default() };
        let (lo, hi) = ([0.0; 3], [1.0; 3]);
        // above the top face by 0.3 (R 0.2: outside), and 0.1 above it (R 0.2: 0.1 in)
        assert_eq!(deepest_overlap(&[p(1, [0.5, 0.5, 1.3], 0.2)], &lo, &hi), None);
        let o = deepest_overlap(&[p(1, [0.5, 0.5, 1.3], 0.2), p(2, [0.5, 0.5, 1.1], 0.2)], &lo, &hi).unwrap();
        assert_eq!(o.0, 1);
        assert!((o.1 - 0.1).abs() < 1e-12, "{o:?}");
        // beyond an edge: the distance to the edge (0.3, 0.4: 0.5)
        assert!((deepest_overlap(&[p(1, [1.3, 0.5, 1.4], 0.6)], &lo, &hi).unwrap().1 - 0.1).abs() < 1e-12);
        // a centre inside: overlap R
        assert!((deepest_overlap(&[p(1, [0.5; 3], 0.2)], &lo, &hi).unwrap().1 - 0.2).abs() < 1e-12);
    }

    #[test]
    fn progress_lines_off_a_terminal_come_every_n_steps_and_at_the_ends() {
        let mut p = Progress::new(Some(5), 12);
        let lines: Vec<i64> = (1..=12).filter(|&k| p.due(k, 12)).collect();
        assert_eq!(lines, vec![1, 5, 10, 12]);
    }

    #[test]
    fn time_to_the_end_reads_as_hours_minutes_seconds() {
        assert_eq!(format_duration(42.4), "42s");
        assert_eq!(format_duration(75.0), "1m15s");
        assert_eq!(format_duration(3700.0), "1h01m");
    }

    #[test]
    fn the_watchdog_verdict_names_the_field() {
        use slm_ffi::wire::*;
        let mut r = slm_step_report { watch_kind: SLM_WATCH_NAN_P as i32, watch_value: f64::NAN, nan_cells: 3, ..Default::default() };
        let w = watchdog_report(4, 1e-4, &r).unwrap();
        assert_eq!((w.field.as_str(), w.reason.as_str(), w.value, w.nan_cells), ("p_rgh", "non-finite", None, 3));
        r.watch_kind = SLM_WATCH_SPEED as i32;
        r.watch_value = 250.0;
        let w = watchdog_report(4, 1e-4, &r).unwrap();
        assert_eq!((w.field.as_str(), w.reason.as_str(), w.value), ("U", "above maxSpeed", Some(250.0)));
        r.watch_kind = SLM_WATCH_NONE as i32;
        assert!(watchdog_report(4, 1e-4, &r).is_none());
    }
}
