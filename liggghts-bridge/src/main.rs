//! slm-dem: LIGGGHTS 3.8 as a separate MPI program of slm-couple.
//!
//! `slm-dem --case <case dir> --script <file in case/DEM> [--log <file>]`
//!
//! Stand-alone (not spawned): runs the script like `liggghts -in <script>` and exits.
//! Spawned by the driver (MPI_Comm_get_parent is not null): runs the script (set-up), sends
//! HELLO and RANKS, then serves ADVANCE / FORCES / MELT / STOP as described in
//! `ffi/include/slm_couple.h`, through `slm_ffi::Channel`.
//! Only rank 0 talks to the driver; it broadcasts every request to the other ranks with a
//! sleeping broadcast, so no rank spins while the CFD works.

mod shim {
    #![allow(non_camel_case_types, non_upper_case_globals, dead_code, clippy::all)]
    include!(concat!(env!("OUT_DIR"), "/liggghts_shim.rs"));
}

use mpi::ffi;
use mpi::traits::*;
use slm_ffi::transport::bcast_nospin;
use slm_ffi::wire::{slm_hello, slm_particle, slm_particle_force, slm_rank_info, SLM_PROTOCOL_VERSION, SLM_ROLE_DEM};
use slm_ffi::{Channel, Message, Stamp};
use std::ffi::{CStr, CString};
use std::os::raw::c_int;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

const USAGE: &str = "usage: slm-dem --case <case dir> --script <file relative to case/DEM> [--log <file>] [--var NAME VALUE ...] [--restart FILE]\n\
  Runs a LIGGGHTS 3.8 input script in <case>/DEM. Stand-alone it behaves like\n\
  `liggghts -in <script>`; spawned by slm-couple it speaks the slm_couple protocol.\n\
  --log  LIGGGHTS log file, relative to case/DEM (default log.<script>)\n\
  --var  defines `variable NAME index VALUE` before the script (like liggghts -var):\n\
         the script's own `variable NAME index ...` then keeps VALUE\n\
  --restart  continue from the LIGGGHTS restart FILE (a coupled checkpoint's): every\n\
         `read_restart` line, and every plain `read_data FILE` line, of the script reads\n\
         FILE with read_restart instead; a script with neither is refused";

struct Args {
    case: PathBuf,
    script: String,
    log: Option<String>,
    vars: Vec<(String, String)>,
    restart: Option<String>,
}

fn parse_args() -> Result<Args, String> {
    let mut case = None;
    let mut script = None;
    let mut log = None;
    let mut vars = Vec::new();
    let mut restart = None;
    let mut it = std::env::args().skip(1);
    while let Some(a) = it.next() {
        let mut val = |name: &str| it.next().ok_or_else(|| format!("{name} needs a value"));
        match a.as_str() {
            "--case" => case = Some(PathBuf::from(val("--case")?)),
            "--script" => script = Some(val("--script")?),
            "--log" => log = Some(val("--log")?),
            "--restart" => restart = Some(val("--restart")?),
            "--var" => {
                let name = val("--var")?;
                let value = it.next().ok_or("--var needs a name and a value")?;
                if name.is_empty() || !name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
                    return Err(format!("--var: '{name}' is not a LIGGGHTS variable name"));
                }
                vars.push((name, value));
            }
            "-h" | "--help" => return Err(String::new()),
            other => return Err(format!("unknown argument '{other}'")),
        }
    }
    Ok(Args { case: case.ok_or("--case is required")?, script: script.ok_or("--script is required")?, log, vars, restart })
}

/// A failure: the text for the driver, and whether LIGGGHTS died on one rank only
/// (then the other ranks may be stuck in LIGGGHTS and the world must be aborted).
struct Failure {
    text: String,
    one_rank: bool,
}

impl Failure {
    fn bridge(text: impl Into<String>) -> Self {
        Failure { text: text.into(), one_rank: false }
    }
}

fn shim_error() -> String {
    unsafe { CStr::from_ptr(shim::slm_lig_error()) }.to_string_lossy().into_owned()
}

fn check(rc: c_int) -> Result<(), Failure> {
    match rc as u32 {
        shim::SLM_LIG_OK => Ok(()),
        shim::SLM_LIG_ERR_ONE => Err(Failure { text: shim_error(), one_rank: true }),
        _ => Err(Failure { text: shim_error(), one_rank: false }),
    }
}

/// The open LIGGGHTS instance.
struct Dem {
    h: *mut shim::slm_lig,
}

impl Dem {
    fn open(world: ffi::MPI_Comm, log: &str, screen_to_stdout: bool) -> Result<Self, Failure> {
        let log = CString::new(log).map_err(|_| Failure::bridge("log file name has a NUL"))?;
        let comm_f = unsafe { ffi::RSMPI_Comm_c2f(world) };
        let mut h = std::ptr::null_mut();
        check(unsafe { shim::slm_lig_open(comm_f as i32, log.as_ptr(), screen_to_stdout as c_int, &mut h) })?;
        Ok(Dem { h })
    }
    fn file(&self, path: &str) -> Result<(), Failure> {
        let p = CString::new(path).map_err(|_| Failure::bridge("script name has a NUL"))?;
        check(unsafe { shim::slm_lig_file(self.h, p.as_ptr()) })
    }
    /// Every `read_restart` (and plain `read_data FILE`) of the next script reads `file` instead.
    fn restart_from(&self, file: &str) -> Result<(), Failure> {
        let p = CString::new(file).map_err(|_| Failure::bridge("restart name has a NUL"))?;
        check(unsafe { shim::slm_lig_restart_from(self.h, p.as_ptr()) })
    }
    fn command(&self, cmd: &str) -> Result<(), Failure> {
        let c = CString::new(cmd).map_err(|_| Failure::bridge("command has a NUL"))?;
        check(unsafe { shim::slm_lig_command(self.h, c.as_ptr()) })
    }
    fn run(&self, n: i64) -> Result<(), Failure> {
        check(unsafe { shim::slm_lig_run(self.h, n) })
    }
    fn timestep(&self) -> f64 {
        unsafe { shim::slm_lig_timestep(self.h) }
    }
    fn time(&self) -> f64 {
        unsafe { shim::slm_lig_time(self.h) }
    }
    fn gather(&self, root: bool) -> Result<Vec<slm_particle>, Failure> {
        let cap = unsafe { shim::slm_lig_natoms(self.h) }.max(0);
        let mut out = vec![slm_particle::default(); if root { cap as usize } else { 0 }];
        let mut n: i64 = 0;
        let ptr = if root { out.as_mut_ptr() } else { std::ptr::null_mut() };
        check(unsafe { shim::slm_lig_gather(self.h, ptr, cap, &mut n) })?;
        out.truncate(n.max(0) as usize);
        Ok(out)
    }
    fn set_forces(&self, f: &[slm_particle_force]) -> Result<(), Failure> {
        check(unsafe { shim::slm_lig_set_forces(self.h, f.as_ptr(), f.len() as i64) })
    }
    fn delete(&self, ids: &[i64]) -> Result<(), Failure> {
        check(unsafe { shim::slm_lig_delete(self.h, ids.as_ptr(), ids.len() as i64) })
    }
    fn has_restart_output(&self) -> bool {
        unsafe { shim::slm_lig_has_restart_output(self.h) != 0 }
    }
    fn write_restart(&self, path: &str) -> Result<(), Failure> {
        let p = CString::new(path).map_err(|_| Failure::bridge("restart name has a NUL"))?;
        check(unsafe { shim::slm_lig_write_restart(self.h, p.as_ptr()) })
    }
    /// Largest contact overlap over the smaller radius (collective).
    fn max_overlap(&self) -> Result<f64, Failure> {
        let mut v = 0.0;
        check(unsafe { shim::slm_lig_max_overlap(self.h, &mut v) })?;
        Ok(v)
    }
    fn natoms(&self) -> i64 {
        unsafe { shim::slm_lig_natoms(self.h) }
    }
    fn bbox(&self) -> ([f64; 3], [f64; 3], [bool; 3]) {
        let (mut lo, mut hi, mut per) = ([0.0; 3], [0.0; 3], [0 as c_int; 3]);
        unsafe { shim::slm_lig_box(self.h, lo.as_mut_ptr(), hi.as_mut_ptr(), per.as_mut_ptr()) };
        (lo, hi, [per[0] != 0, per[1] != 0, per[2] != 0])
    }
    fn close(self) {
        unsafe { shim::slm_lig_close(self.h) }
    }
    fn abort(&self, code: i32) -> ! {
        unsafe { shim::slm_lig_abort(self.h, code) };
        std::process::exit(code)
    }
}

fn user_cpu_seconds() -> f64 {
    let mut ru: libc::rusage = unsafe { std::mem::zeroed() };
    unsafe { libc::getrusage(libc::RUSAGE_SELF, &mut ru) };
    ru.ru_utime.tv_sec as f64 + ru.ru_utime.tv_usec as f64 * 1e-6
}

fn rank_info(rank: i32) -> slm_rank_info {
    let mut info = slm_rank_info { rank, pid: std::process::id() as i32, ..Default::default() };
    let mut buf = [0u8; 256];
    unsafe { libc::gethostname(buf.as_mut_ptr() as *mut libc::c_char, buf.len()) };
    let n = buf.iter().position(|&c| c == 0).unwrap_or(buf.len()).min(info.host.len() - 1);
    for (d, s) in info.host.iter_mut().zip(&buf[..n]) {
        *d = *s as libc::c_char;
    }
    info
}

/// Gather one record per rank on rank 0 (plain MPI_Gather: a few bytes, once).
fn gather_rank_info(world: ffi::MPI_Comm, me: i32, n: i32) -> Vec<slm_rank_info> {
    let mine = rank_info(me);
    let mut all = vec![slm_rank_info::default(); if me == 0 { n as usize } else { 0 }];
    let sz = std::mem::size_of::<slm_rank_info>() as c_int;
    unsafe {
        ffi::MPI_Gather(&mine as *const _ as *const _, sz, ffi::RSMPI_UINT8_T, all.as_mut_ptr() as *mut _, sz, ffi::RSMPI_UINT8_T, 0, world);
    }
    all
}

type NoErr = std::convert::Infallible;

fn no_check() -> Result<(), NoErr> {
    Ok(())
}

/// Rank 0 receives the next request from the driver; every rank returns it after a sleeping
/// broadcast. A request rank 0 could not read becomes an ERROR here, so that every rank
/// fails alike (the driver itself sends no ERROR).
fn next_request(world: ffi::MPI_Comm, driver: &Channel, me: i32) -> (Stamp, Message) {
    let held = (me == 0).then(|| {
        driver.recv::<NoErr>(&mut no_check).unwrap_or_else(|e| (Stamp::step(-1), Message::Error(format!("a message from the driver could not be read: {e}"))))
    });
    slm_ffi::bcast::<NoErr>(world, 0, held).unwrap_or_else(|e| (Stamp::step(-1), Message::Error(e.to_string())))
}

/// Serve the driver until STOP. Returns Ok after STOP (restart written).
fn serve(dem: &Dem, world: ffi::MPI_Comm, driver: &Channel, me: i32, nranks: i32) -> Result<(), Failure> {
    let infos = gather_rank_info(world, me, nranks);
    if me == 0 {
        let hello = slm_hello {
            version: SLM_PROTOCOL_VERSION as i32,
            role: SLM_ROLE_DEM as i32,
            nranks: nranks as i64,
            time_step: dem.timestep(),
            start_time: dem.time(),
        };
        let _ = driver.send::<NoErr>(&Stamp::step(-1), &Message::Hello(hello));
        let _ = driver.send::<NoErr>(&Stamp::step(-1), &Message::Ranks(infos));
    }
    // DEM time not integrated by LIGGGHTS because no particle was left: LIGGGHTS 3.8 refuses
    // to run with no atoms ("Atom types must start from 1 for granular simulations"), but
    // with nothing to integrate the DEM state is just the clock, kept here.
    let mut idle_time = 0.0;
    let mut idle_noted = false;
    loop {
        let (hdr, request) = next_request(world, driver, me);
        match request {
            Message::Advance => {
                if hdr.nsteps < 0 {
                    return Err(Failure::bridge(format!("ADVANCE of step {} asks for {} DEM steps", hdr.step, hdr.nsteps)));
                }
                let wall = Instant::now();
                let cpu = user_cpu_seconds();
                let t0 = dem.time() + idle_time;
                if dem.natoms() == 0 {
                    if !idle_noted && me == 0 {
                        eprintln!("slm-dem: no particle left at coupling step {}: LIGGGHTS is no longer run, the DEM clock goes on", hdr.step);
                    }
                    idle_noted = true;
                    idle_time += hdr.nsteps as f64 * dem.timestep();
                } else {
                    dem.run(hdr.nsteps)?;
                }
                let t_run = wall.elapsed().as_secs_f64();
                let parts = dem.gather(me == 0)?;
                let max_contact_overlap = dem.max_overlap()?;
                if me == 0 {
                    let n_particles = parts.len() as i64;
                    let max_particle_speed = parts.iter().map(|p| (p.v[0] * p.v[0] + p.v[1] * p.v[1] + p.v[2] * p.v[2]).sqrt()).fold(0.0, f64::max);
                    let t1 = dem.time() + idle_time;
                    let st = Stamp { step: hdr.step, nsteps: hdr.nsteps, t0, t1, flags: 0 };
                    let _ = driver.send::<NoErr>(&st, &Message::Particles(parts));
                    let report = slm_ffi::wire::slm_step_report {
                        wall_seconds: wall.elapsed().as_secs_f64(),
                        cpu_seconds: user_cpu_seconds() - cpu,
                        coupling_seconds: wall.elapsed().as_secs_f64() - t_run,
                        sub_steps: hdr.nsteps,
                        n_particles,
                        max_particle_speed,
                        max_contact_overlap,
                        ..Default::default()
                    };
                    let _ = driver.send::<NoErr>(&Stamp { nsteps: 0, ..st }, &Message::Done(report));
                }
            }
            Message::Forces(f) => dem.set_forces(&f)?,
            Message::Melt(m) => {
                let ids: Vec<i64> = m.iter().map(|e| e.id).collect();
                dem.delete(&ids)?;
            }
            Message::Checkpoint(dir) => {
                // The driver made the directory; LIGGGHTS writes the restart (all ranks)
                // and the DONE tells the driver it is complete.
                let wall = Instant::now();
                let path = format!("{}/restart.dem", dir.trim_end_matches('/'));
                match dem.write_restart(&path) {
                    Err(_) if dem.natoms() == 0 => {
                        if me == 0 {
                            eprintln!("slm-dem: no particle left and LIGGGHTS writes no restart without atoms: checkpoint without a DEM restart");
                        }
                    }
                    r => r?,
                }
                if me == 0 {
                    let report = slm_ffi::wire::slm_step_report { wall_seconds: wall.elapsed().as_secs_f64(), n_particles: dem.natoms(), ..Default::default() };
                    let t = dem.time() + idle_time;
                    let _ = driver.send::<NoErr>(&Stamp { step: hdr.step, nsteps: 0, t0: t, t1: t, flags: 0 }, &Message::Done(report));
                }
            }
            Message::Stop => {
                if !dem.has_restart_output() {
                    if me == 0 {
                        std::fs::create_dir_all("post").map_err(|e| Failure::bridge(format!("cannot create DEM/post for the final restart: {e}")))?;
                    }
                    match dem.write_restart("post/restart.final") {
                        // With no particle left some scripts' LIGGGHTS set-up cannot write
                        // one ("Atom types must start from 1"); there is nothing to keep
                        Err(_) if dem.natoms() == 0 => {
                            if me == 0 {
                                eprintln!("slm-dem: no particle left and LIGGGHTS writes no restart without atoms: no final restart");
                            }
                        }
                        r => r?,
                    }
                }
                return Ok(());
            }
            Message::Error(text) => return Err(Failure::bridge(text)),
            other => {
                return Err(Failure::bridge(format!(
                    "slm-dem got message kind {} ({}) from the driver; it expects ADVANCE, FORCES, MELT, CHECKPOINT or STOP",
                    other.kind() as i32,
                    other.name()
                )))
            }
        }
    }
}

/// After the script's set-up and before HELLO: every particle must lie inside the box (in
/// its non-periodic directions) and have a positive radius; otherwise the run is refused
/// with the offending ids. Collective: every rank gets the same verdict.
fn check_particles(dem: &Dem, me: i32, script: &str) -> Result<(), Failure> {
    if dem.natoms() == 0 {
        return Ok(());
    }
    let parts = dem.gather(me == 0)?;
    let (lo, hi, per) = dem.bbox();
    let mut text = String::new();
    if me == 0 {
        let list = |ids: &[i64]| -> String {
            let shown: Vec<String> = ids.iter().take(20).map(|i| i.to_string()).collect();
            let more = if ids.len() > 20 { format!(" (and {} more)", ids.len() - 20) } else { String::new() };
            format!("{}{more}", shown.join(", "))
        };
        let outside: Vec<i64> =
            parts.iter().filter(|p| (0..3).any(|k| !per[k] && (p.x[k] < lo[k] || p.x[k] > hi[k]) || !p.x[k].is_finite())).map(|p| p.id).collect();
        let bad_r: Vec<i64> = parts.iter().filter(|p| !(p.radius > 0.0)).map(|p| p.id).collect();
        let mut msgs = Vec::new();
        if !outside.is_empty() {
            msgs.push(format!(
                "{} particle(s) outside the domain [{:e}, {:e}] x [{:e}, {:e}] x [{:e}, {:e}] m: ids {}",
                outside.len(),
                lo[0],
                hi[0],
                lo[1],
                hi[1],
                lo[2],
                hi[2],
                list(&outside)
            ));
        }
        if !bad_r.is_empty() {
            msgs.push(format!("{} particle(s) with non-positive radius: ids {}", bad_r.len(), list(&bad_r)));
        }
        if !msgs.is_empty() {
            text = format!("{script}: after the set-up, {}", msgs.join("; "));
        }
    }
    let mut bad = [(!text.is_empty()) as u8];
    bcast_nospin(dem_world(dem), 0, &mut bad);
    if bad[0] == 0 {
        return Ok(());
    }
    Err(Failure::bridge(text))
}

fn dem_world(_dem: &Dem) -> ffi::MPI_Comm {
    unsafe { ffi::RSMPI_COMM_WORLD }
}

fn send_error(parent: ffi::MPI_Comm, text: &str) {
    let _ = Channel::new(parent, 0).send::<NoErr>(&Stamp::step(-1), &Message::Error(text.to_string()));
}

fn main() -> ExitCode {
    let args = match parse_args() {
        Ok(a) => a,
        Err(e) => {
            if !e.is_empty() {
                eprintln!("slm-dem: {e}");
            }
            eprintln!("{USAGE}");
            return ExitCode::from(2);
        }
    };
    let universe = match mpi::initialize() {
        Some(u) => u,
        None => {
            eprintln!("slm-dem: MPI was already initialised");
            return ExitCode::from(2);
        }
    };
    let world_c = universe.world();
    let me = world_c.rank();
    let nranks = world_c.size();
    let world = world_c.as_raw();
    let mut parent: ffi::MPI_Comm = unsafe { ffi::RSMPI_COMM_NULL };
    unsafe { ffi::MPI_Comm_get_parent(&mut parent) };
    let spawned = parent != unsafe { ffi::RSMPI_COMM_NULL };
    if spawned {
        // A scheduler's SIGTERM (or a terminal's SIGINT) reaches every process of the job:
        // the driver finishes the coupling step and sends STOP, so the DEM must not die first
        unsafe {
            libc::signal(libc::SIGTERM, libc::SIG_IGN);
            libc::signal(libc::SIGINT, libc::SIG_IGN);
        }
    }

    let fail_early = |text: String| -> ExitCode {
        if me == 0 {
            eprintln!("slm-dem: {text}");
            if spawned {
                send_error(parent, &text);
            }
        }
        ExitCode::from(1)
    };

    let dem_dir = args.case.join("DEM");
    if let Err(e) = std::env::set_current_dir(&dem_dir) {
        return fail_early(format!("cannot enter {}: {e}", dem_dir.display()));
    }
    if !std::path::Path::new(&args.script).is_file() {
        return fail_early(format!("no DEM script {}/{}", dem_dir.display(), args.script));
    }
    let log = args.log.clone().unwrap_or_else(|| {
        let base = std::path::Path::new(&args.script).file_name().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| "liggghts".into());
        format!("log.{base}")
    });

    let result = (|| -> Result<Option<Dem>, (Failure, Option<Dem>)> {
        let dem = Dem::open(world, &log, !spawned).map_err(|f| (f, None))?;
        for (name, value) in &args.vars {
            if let Err(f) = dem.command(&format!("variable {name} index {value}")) {
                return Err((f, Some(dem)));
            }
        }
        if spawned {
            // Lets a script tell the coupled run from a stand-alone one
            // (`variable slm_coupled index 0` in the script keeps this value).
            if let Err(f) = dem.command("variable slm_coupled index 1") {
                return Err((f, Some(dem)));
            }
        }
        if let Some(r) = &args.restart {
            if let Err(f) = dem.restart_from(r) {
                return Err((f, Some(dem)));
            }
            // Lets a script skip what only a fresh run does, e.g. relaxing the bed
            // (`variable slm_continued index 0` in the script keeps this value).
            if let Err(f) = dem.command("variable slm_continued index 1") {
                return Err((f, Some(dem)));
            }
        }
        if let Err(f) = dem.file(&args.script) {
            return Err((f, Some(dem)));
        }
        if spawned {
            if let Err(f) = check_particles(&dem, me, &args.script) {
                return Err((f, Some(dem)));
            }
        }
        if spawned {
            if let Err(f) = serve(&dem, world, &Channel::new(parent, 0), me, nranks) {
                return Err((f, Some(dem)));
            }
        }
        Ok(Some(dem))
    })();

    match result {
        Ok(dem) => {
            if let Some(d) = dem {
                d.close();
            }
            if spawned {
                unsafe { ffi::MPI_Comm_disconnect(&mut parent) };
            }
            drop(universe);
            ExitCode::SUCCESS
        }
        Err((f, dem)) => {
            let text = format!("slm-dem (LIGGGHTS, {} rank(s)): {}\n  log: {}/{}", nranks, f.text, dem_dir.display(), log);
            if f.one_rank {
                // LIGGGHTS stopped on this rank only: tell the driver from here, then take
                // the whole DEM world down (the other ranks may wait inside LIGGGHTS).
                eprintln!("{text}");
                if spawned {
                    send_error(parent, &text);
                }
                match &dem {
                    Some(d) => d.abort(1),
                    None => unsafe {
                        ffi::MPI_Abort(world, 1);
                        std::process::exit(1)
                    },
                }
            }
            if me == 0 {
                eprintln!("{text}");
                if spawned {
                    send_error(parent, &text);
                }
            }
            // Collective error: every rank is here. The LIGGGHTS instance is not closed (its
            // state is undefined after Error::all); leave the driver and MPI cleanly.
            if spawned {
                unsafe { ffi::MPI_Comm_disconnect(&mut parent) };
            }
            let _ = dem; // not closed: its state is undefined after Error::all
            drop(universe);
            ExitCode::from(1)
        }
    }
}
