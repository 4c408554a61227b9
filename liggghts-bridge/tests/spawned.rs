//! slm-dem spawned by a stand-in driver (this test, a singleton MPI program), with the real
//! LIGGGHTS and the fallingParticles DEM script, on 1 and 2 DEM ranks:
//! HELLO, free fall z(t) = z0 - g t^2/2, a hydrodynamic force and torque that act at every
//! step until replaced, deletion by id (other ids and states unchanged), STOP with a restart,
//! and the ERROR messages of a bad request, of a missing coupling fix and of a script error.
//!
//! `harness = false`: MPI is initialised once, on the main thread.

use mpi::ffi;
use slm_ffi::wire::*;
use slm_ffi::{Channel, Message, SpawnRequest, Stamp};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

const G: f64 = 9.81;
const DT: f64 = 1e-7;
const SCRIPT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../tutorials/fallingParticles/DEM/in.liggghts_run");

/// Initial positions and radii of ids 1..8 in the script.
fn initial(id: i64) -> ([f64; 3], f64) {
    let i = (id - 1) as usize;
    let x = if i.is_multiple_of(2) { 2.5e-4 } else { 7.5e-4 };
    let y = if (i / 2).is_multiple_of(2) { 2.5e-4 } else { 7.5e-4 };
    let z = if i < 4 { 2.5e-4 } else { 7.5e-4 };
    let r = [30e-6, 35e-6, 40e-6, 45e-6, 50e-6, 55e-6, 60e-6, 40e-6][i];
    ([x, y, z], r)
}

fn mass(p: &slm_particle) -> f64 {
    p.density * 4.0 / 3.0 * std::f64::consts::PI * p.radius.powi(3)
}

struct Child {
    ch: Channel,
    pids: Vec<i32>,
}

fn spawn(case: &Path, script: &str, np: i32) -> Child {
    let args = ["--case", case.to_str().unwrap(), "--script", script, "--log", "log.test"].map(String::from).to_vec();
    let req = SpawnRequest { program: env!("CARGO_BIN_EXE_slm-dem").into(), args, nprocs: np, ..Default::default() };
    let comm = slm_ffi::spawn(&req).expect("MPI_Comm_spawn failed");
    Child { ch: Channel::new(comm, 0), pids: Vec::new() }
}

impl Child {
    /// The next message (from any DEM rank: an Error::one may come from a non-root rank).
    fn recv(&self) -> (Stamp, Message) {
        let deadline = Instant::now() + Duration::from_secs(120);
        let mut check = || {
            if Instant::now() > deadline {
                Err("no message from slm-dem within 120 s")
            } else {
                Ok(())
            }
        };
        let r = self.ch.recv_any(&mut check).unwrap_or_else(|e| panic!("{e}"));
        (r.stamp, r.message)
    }

    fn expect<T>(&self, take: impl FnOnce(Message) -> Result<T, Message>) -> (Stamp, T) {
        let (st, m) = self.recv();
        if let Message::Error(text) = &m {
            panic!("slm-dem sent ERROR: {text}");
        }
        let name = m.name();
        (st, take(m).unwrap_or_else(|_| panic!("unexpected message {name}")))
    }

    fn expect_error(&self) -> String {
        match self.recv() {
            (_, Message::Error(text)) => text,
            (_, m) => panic!("expected ERROR, got {}", m.name()),
        }
    }

    fn send(&self, st: Stamp, m: Message) {
        self.ch.send::<()>(&st, &m).unwrap();
    }

    fn advance(&self, step: i64, nsteps: i64) -> (Vec<slm_particle>, slm_step_report) {
        self.send(Stamp { nsteps, ..Stamp::step(step) }, Message::Advance);
        let (ph, parts) = self.expect(Message::into_particles);
        assert_eq!(ph.step, step);
        let (_, rep) = self.expect(Message::into_done);
        (parts, rep)
    }

    fn hello(&mut self) -> (slm_hello, Vec<slm_rank_info>) {
        let (_, h) = self.expect(Message::into_hello);
        let (_, ranks) = self.expect(Message::into_ranks);
        self.pids = ranks.iter().map(|r| r.pid).collect();
        (h, ranks)
    }

    /// Disconnect, then wait until the DEM processes are gone (their slots are free again).
    fn disconnect(self) {
        let mut comm = self.ch.comm();
        unsafe { ffi::MPI_Comm_disconnect(&mut comm) };
        let deadline = Instant::now() + Duration::from_secs(30);
        for &pid in &self.pids {
            while unsafe { libc::kill(pid, 0) } == 0 {
                assert!(Instant::now() < deadline, "slm-dem process {pid} did not exit");
                std::thread::sleep(Duration::from_millis(20));
            }
        }
    }
}

fn close(a: f64, b: f64, tol: f64, what: &str) {
    let scale = a.abs().max(b.abs()).max(1e-300);
    assert!(((a - b) / scale).abs() < tol, "{what}: got {a:e}, expected {b:e}");
}

fn case_dir(tmp: &Path, name: &str, edit: impl Fn(String) -> String) -> PathBuf {
    let case = tmp.join(name);
    std::fs::create_dir_all(case.join("DEM")).unwrap();
    let text = std::fs::read_to_string(SCRIPT).unwrap();
    std::fs::write(case.join("DEM/in.liggghts_run"), edit(text)).unwrap();
    case
}

fn by_id(parts: &[slm_particle], id: i64) -> slm_particle {
    *parts.iter().find(|p| p.id == id).unwrap_or_else(|| panic!("no particle {id}"))
}

fn coupled_run(tmp: &Path, np: i32) {
    let case = case_dir(tmp, &format!("ok{np}"), |s| s);
    let mut child = spawn(&case, "in.liggghts_run", np);

    let (h, ranks) = child.hello();
    assert_eq!(h.role, SLM_ROLE_DEM as i32);
    assert_eq!(h.version, SLM_PROTOCOL_VERSION as i32);
    assert_eq!(h.nranks, np as i64);
    assert_eq!(ranks.len(), np as usize);
    close(h.time_step, DT, 1e-12, "DEM timestep");
    assert_eq!(ranks.iter().map(|r| r.rank).collect::<Vec<_>>(), (0..np).collect::<Vec<_>>());

    // 0. While the driver keeps it waiting, no DEM rank spins.
    let cpu0: Vec<f64> = child.pids.iter().map(|&p| user_cpu(p)).collect();
    let wait = 1.5;
    std::thread::sleep(Duration::from_secs_f64(wait));
    for (k, &pid) in child.pids.iter().enumerate() {
        let used = user_cpu(pid) - cpu0[k];
        println!("np={np}: DEM rank {k} used {used:.3} s user CPU while waiting {wait} s");
        assert!(used < 0.15 * wait, "DEM rank {k} spins while waiting: {used} s CPU in {wait} s");
    }

    // The initial state (ADVANCE with 0 steps: `run 0`), exactly as the script placed it.
    let (p, rep) = child.advance(0, 0);
    assert_eq!(rep.sub_steps, 0);
    assert_eq!(p.len(), 8);
    for q in &p {
        assert_eq!(q.x, initial(q.id).0, "initial position of {}", q.id);
        assert_eq!(q.v, [0.0; 3]);
    }

    // 1. Free fall of all eight (nothing touches anything yet).
    let (p, rep) = child.advance(0, 1000);
    assert_eq!(rep.sub_steps, 1000);
    assert_eq!(rep.n_particles, 8);
    assert_eq!(p.iter().map(|q| q.id).collect::<Vec<_>>(), (1..=8).collect::<Vec<_>>());
    let t = 1000.0 * DT;
    for q in &p {
        let (x0, r) = initial(q.id);
        close(q.radius, r, 1e-12, "radius");
        close(q.density, 4420.0, 1e-9, "density");
        assert_eq!(q.type_, 1);
        close(q.x[0], x0[0], 1e-12, "x");
        close(q.x[1], x0[1], 1e-12, "y");
        close(x0[2] - q.x[2], 0.5 * G * t * t, 1e-6, "free fall drop z0 - z");
        close(q.v[2], -G * t, 1e-9, "free fall vz");
    }
    // the run-control figures: every particle falls at g t; nothing touches anything
    close(rep.max_particle_speed, G * t, 1e-9, "max_particle_speed in free fall");
    assert_eq!(rep.max_contact_overlap, 0.0, "overlap with nothing in contact");
    println!("np={np}: free fall after {t:e} s: drop {:e} m (exact {:e})", x0_z(8) - by_id(&p, 8).x[2], 0.5 * G * t * t);

    // 2. A force on particle 5 (ax = 1 m/s^2, az = +2g - g = +g) and a torque on 6.
    let p5 = by_id(&p, 5);
    let p6 = by_id(&p, 6);
    let m5 = mass(&p5);
    let i6 = 0.4 * mass(&p6) * p6.radius * p6.radius;
    let alpha = 1000.0; // rad/s^2

    // ... and implicit drags (slm_couple.h, slm_particle_force): the load at the particle's
    // velocity v_p is c (u_f - v_p); the DEM relaxes v to u_f as exp(-c t/m) (the drag's
    // exact solution per DEM step, so in x, where nothing else acts, exactly). Particle 7:
    // c t/m = 20 over the advance (an explicit exchange would overshoot u_f 19 times
    // over), in z it settles at u_f - m g/c; particle 4: c t/m = 2.5; particle 2: spin
    // drag c_w t/I = 5 toward w_f.
    let drag = |q: &slm_particle, ct_m: f64, uf: [f64; 3]| {
        let c = ct_m * mass(q) / t;
        let force = [0, 1, 2].map(|k| c * (uf[k] - q.v[k]));
        slm_particle_force { id: q.id, force, drag_coefficient: c, drag_velocity: uf, ..Default::default() }
    };
    let (p7, p4, p2) = (by_id(&p, 7), by_id(&p, 4), by_id(&p, 2));
    let uf = [0.01, 0.0, 0.0];
    let i2 = 0.4 * mass(&p2) * p2.radius * p2.radius;
    let (cw2, wf2) = (5.0 * i2 / t, [0.0, 0.0, 100.0]);
    let spin2 =
        slm_particle_force { id: 2, torque: [0, 1, 2].map(|k| cw2 * (wf2[k] - p2.omega[k])), spin_drag_coefficient: cw2, drag_spin: wf2, ..Default::default() };
    let forces = [
        slm_particle_force { id: 5, force: [m5 * 1.0, 0.0, 2.0 * m5 * G], ..Default::default() },
        slm_particle_force { id: 6, torque: [0.0, 0.0, i6 * alpha], ..Default::default() },
        drag(&p7, 20.0, uf),
        drag(&p4, 2.5, uf),
        spin2,
    ];
    child.send(Stamp::step(0), Message::Forces(forces.to_vec()));
    let (p, _) = child.advance(1, 1000);
    let (q7, q4, q2) = (by_id(&p, 7), by_id(&p, 4), by_id(&p, 2));
    close(q7.v[0], uf[0] * (1.0 - (-20.0_f64).exp()), 1e-9, "implicit drag, c t/m = 20: vx relaxed to u_f");
    close(q4.v[0], uf[0] * (1.0 - (-2.5_f64).exp()), 1e-9, "implicit drag, c t/m = 2.5: vx = u_f (1 - exp(-c t/m))");
    // z: gravity kicks between the drag's decays: the settling speed m g/c to O(c dt/m) = 2 %
    let c7 = 20.0 * mass(&p7) / t;
    close(q7.v[2], -mass(&p7) * G / c7, 0.02, "implicit drag: settling at u_f - m g / c");
    close(q2.omega[2], wf2[2] * (1.0 - (-5.0_f64).exp()), 1e-9, "implicit spin drag, c_w t/I = 5");
    println!(
        "np={np}: implicit drag: vx {:e} (exact {:e}), vz {:e} (m g/c {:e}), omega_z {:e}",
        q7.v[0],
        uf[0] * (1.0 - (-20.0_f64).exp()),
        q7.v[2],
        -mass(&p7) * G / c7,
        q2.omega[2]
    );
    let q5 = by_id(&p, 5);
    close(q5.x[0] - p5.x[0], 0.5 * 1.0 * t * t, 1e-6, "x drift under Fx");
    close(q5.x[2] - p5.x[2], p5.v[2] * t + 0.5 * G * t * t, 1e-6, "z under F = 2 m g up");
    close(by_id(&p, 6).omega[2], alpha * t, 1e-6, "omega_z under torque");
    close(x0_z(8) - by_id(&p, 8).x[2], 0.5 * G * (2.0 * t).powi(2), 1e-6, "free fall of 8 unaffected");

    // 3. No new FORCES: the same load keeps acting.
    let (p, _) = child.advance(2, 1000);
    close(by_id(&p, 5).x[0] - p5.x[0], 0.5 * 1.0 * (2.0 * t).powi(2), 1e-6, "force persists");
    close(by_id(&p, 6).omega[2], alpha * 2.0 * t, 1e-6, "torque persists");

    // 4. Replace the loads by an empty set (all zero), then melt particle 3.
    child.send(Stamp::step(2), Message::Forces(Vec::new()));
    let melt = vec![slm_melt_event { id: 3, ..Default::default() }];
    child.send(Stamp::step(2), Message::Melt(melt));
    let before = p.clone();
    let (p, rep) = child.advance(3, 10);
    assert_eq!(rep.n_particles, 7);
    assert_eq!(p.iter().map(|q| q.id).collect::<Vec<_>>(), vec![1, 2, 4, 5, 6, 7, 8]);
    let t4 = 3.0 * t + 10.0 * DT;
    close(x0_z(8) - by_id(&p, 8).x[2], 0.5 * G * t4 * t4, 1e-6, "free fall of 8 after deletion");
    // Loads are zero now: 6 spins at the rate it had, 5 moves sideways at its velocity.
    close(by_id(&p, 6).omega[2], by_id(&before, 6).omega[2], 1e-9, "omega kept after deletion");
    close(by_id(&p, 5).v[0], by_id(&before, 5).v[0], 1e-9, "vx kept after deletion");
    for q in &p {
        let (_, r) = initial(q.id);
        close(q.radius, r, 1e-12, "radius after deletion");
    }

    // 5. Melt the last seven. LIGGGHTS 3.8 refuses to run with no atoms; slm-dem stops running
    // it and keeps the DEM clock: two more steps, each 10 DEM steps long, with no particle.
    let rest: Vec<slm_melt_event> = p.iter().map(|q| slm_melt_event { id: q.id, ..Default::default() }).collect();
    child.send(Stamp::step(3), Message::Melt(rest));
    for k in 0..2 {
        child.send(Stamp { nsteps: 10, ..Stamp::step(4 + k) }, Message::Advance);
        let (ph, pb) = child.expect(Message::into_particles);
        assert_eq!(ph.step, 4 + k);
        assert!(pb.is_empty(), "particles left after the last melt");
        let t_k = t4 + (k as f64) * 10.0 * DT;
        close(ph.t0, t_k, 1e-9, "DEM clock at the start of an empty step");
        close(ph.t1, t_k + 10.0 * DT, 1e-9, "DEM clock at the end of an empty step");
        let (_, rep) = child.expect(Message::into_done);
        assert_eq!(rep.n_particles, 0);
        assert_eq!(rep.sub_steps, 10);
    }
    println!("np={np}: no particle left: the DEM clock goes on");

    // 6. STOP: restart written, clean exit.
    child.send(Stamp::step(6), Message::Stop);
    child.disconnect();
    let restart = case.join("DEM/post/restart.final");
    let deadline = Instant::now() + Duration::from_secs(30);
    while !restart.is_file() && Instant::now() < deadline {
        std::thread::sleep(Duration::from_millis(50));
    }
    assert!(restart.is_file(), "no {}", restart.display());
    println!("np={np}: coupled run OK (forces, torque, deletion, restart)");
}

/// max_contact_overlap: particle 1 (r 30 um) placed 15 um above the zplane wall overlaps
/// it by 15 um (0.5 of its radius); particle 4 (r 45 um) moved next to 3 (r 40 um), their
/// centres 73 um apart, overlaps it by 12 um (0.3 of the smaller radius). `run 0` moves
/// nothing, so the figures are the geometry's: 0.5 (the wall), then, with 1 deleted, 0.3.
fn contact_overlap(tmp: &Path, np: i32) {
    let case = case_dir(tmp, &format!("overlap{np}"), |s| {
        s.replacen("create_atoms    1 single 2.5e-4   2.5e-4   2.5e-4", "create_atoms    1 single 2.5e-4   2.5e-4   1.5e-5", 1).replacen(
            "create_atoms    1 single 7.5e-4   7.5e-4   2.5e-4",
            "create_atoms    1 single 3.23e-4  7.5e-4   2.5e-4",
            1,
        )
    });
    let mut child = spawn(&case, "in.liggghts_run", np);
    child.hello();
    let (p, rep) = child.advance(0, 0);
    close(by_id(&p, 1).x[2], 1.5e-5, 1e-12, "particle 1 placed at the wall");
    close(by_id(&p, 4).x[0], 3.23e-4, 1e-12, "particle 4 placed at 3");
    close(rep.max_contact_overlap, 0.5, 1e-9, "wall overlap / radius");
    child.send(Stamp::step(0), Message::Melt(vec![slm_melt_event { id: 1, ..Default::default() }]));
    let (_, rep) = child.advance(1, 0);
    close(rep.max_contact_overlap, 0.3, 1e-9, "pair overlap / smaller radius");
    child.send(Stamp::step(2), Message::Stop);
    child.disconnect();
    println!("np={np}: contact overlap OK (wall 0.5, pair 0.3)");
}

/// max_contact_overlap is the largest over every DEM step of the ADVANCE, not a sample at
/// its end: particle 1 (r 30 um, 5 MPa, e 0.5) starts 1 um above the wall at 0.05 m/s
/// downwards; within the 1000 steps (1e-4 s) it hits the wall (Hertz contact ~2.4e-5 s,
/// 240 DEM steps) and leaves it, so at the end nothing touches. The peak is that of the
/// damped Hertz contact LIGGGHTS integrates (its normal_model_hertz: F = k_n delta + c_n
/// d(delta)/dt, k_n = 4/3 E* sqrt(R delta), c_n = -2 sqrt(5/6) beta sqrt(2 E* sqrt(R delta) m),
/// beta = ln e / sqrt(ln^2 e + pi^2), E* = E / (2 (1 - nu^2)) against a wall of the same
/// material), integrated here with 1 ns steps: 1 % (the DEM's 1e-7 s step samples the peak
/// to ~1e-4 of it). The elastic Hertz peak (Johnson 1985, 11.4) is printed beside it.
fn impact_overlap_over_the_steps(tmp: &Path, np: i32) {
    let case = case_dir(tmp, &format!("impact{np}"), |s| {
        s.replacen("create_atoms    1 single 2.5e-4   2.5e-4   2.5e-4", "create_atoms    1 single 2.5e-4   2.5e-4   3.1e-5", 1).replacen(
            "velocity        all set 0.0 0.0 0.0 units box",
            "velocity        all set 0.0 0.0 0.0 units box\ngroup           impactor id 1\nvelocity        impactor set 0.0 0.0 -0.05 units box",
            1,
        )
    });
    let mut child = spawn(&case, "in.liggghts_run", np);
    child.hello();
    let (p, rep) = child.advance(0, 1000);
    let p1 = by_id(&p, 1);
    assert!(p1.x[2] > p1.radius && p1.v[2] > 0.0, "particle 1 has not bounced off: z {:e}, vz {:e}", p1.x[2], p1.v[2]);
    let (e, nu, rho, r, rest) = (5e6f64, 0.34f64, 4420.0f64, 30e-6f64, 0.5f64);
    let m = rho * 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
    let es = e / (2.0 * (1.0 - nu * nu));
    let beta = rest.ln() / (rest.ln().powi(2) + std::f64::consts::PI.powi(2)).sqrt();
    let v0: f64 = (0.05f64 * 0.05 + 2.0 * G * 1e-6).sqrt();
    let (mut d, mut dv, mut peak, h) = (0.0f64, v0, 0.0f64, 1e-9);
    let accel = |d: f64, dv: f64| -> f64 {
        let sq = (r * d.max(0.0)).sqrt();
        let f = 4.0 / 3.0 * es * sq * d.max(0.0) - 2.0 * (5.0f64 / 6.0).sqrt() * beta * (2.0 * es * sq * m).sqrt() * dv;
        G - f / m
    };
    while dv > 0.0 {
        // velocity Verlet with the damping at the half-step velocity
        let a = accel(d, dv);
        d += h * dv + 0.5 * h * h * a;
        dv += h * accel(d, dv + 0.5 * h * a) * 0.5 + h * a * 0.5;
        peak = peak.max(d / r);
    }
    let elastic = (5.0 * std::f64::consts::PI * (1.0 - nu * nu) * rho * v0 * v0 / (2.0 * e)).powf(0.4);
    println!(
        "np={np}: impact overlap {:e} R over the steps, damped Hertz {peak:e} R ({:+.3} %), elastic Hertz {elastic:e} R; rebound {:.4} m/s",
        rep.max_contact_overlap,
        100.0 * (rep.max_contact_overlap / peak - 1.0),
        p1.v[2]
    );
    close(rep.max_contact_overlap, peak, 1e-2, "largest overlap of the impact / R");
    // the next ADVANCE starts afresh: nothing touches any more
    let (_, rep) = child.advance(1, 10);
    assert_eq!(rep.max_contact_overlap, 0.0, "the maximum was not reset");
    child.send(Stamp::step(2), Message::Stop);
    child.disconnect();
}

/// User CPU seconds of a process (from /proc/<pid>/stat, field 14).
fn user_cpu(pid: i32) -> f64 {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).unwrap();
    let after = &stat[stat.rfind(')').unwrap() + 2..];
    let utime: f64 = after.split_whitespace().nth(11).unwrap().parse().unwrap();
    utime / unsafe { libc::sysconf(libc::_SC_CLK_TCK) } as f64
}

fn x0_z(id: i64) -> f64 {
    initial(id).0[2]
}

fn bad_force_id(tmp: &Path, np: i32) {
    let case = case_dir(tmp, &format!("badid{np}"), |s| s);
    let mut child = spawn(&case, "in.liggghts_run", np);
    child.hello();
    let f = vec![slm_particle_force { id: 99, force: [1e-9, 0.0, 0.0], ..Default::default() }];
    child.send(Stamp::step(0), Message::Forces(f));
    let e = child.expect_error();
    assert!(e.contains("99"), "error text: {e}");
    println!("np={np}: ERROR for an unknown id: {}", e.lines().next().unwrap_or(""));
    child.disconnect();
}

fn missing_fix(tmp: &Path, np: i32) {
    let case = case_dir(tmp, &format!("nofix{np}"), |s| s.lines().filter(|l| !l.contains("couple/cfd")).collect::<Vec<_>>().join("\n"));
    let mut child = spawn(&case, "in.liggghts_run", np);
    child.hello();
    let f = vec![slm_particle_force { id: 1, force: [1e-9, 0.0, 0.0], ..Default::default() }];
    child.send(Stamp::step(0), Message::Forces(f));
    let e = child.expect_error();
    assert!(e.contains("fix cfd all couple/cfd couple_every 0 mpi"), "error text: {e}");
    println!("np={np}: ERROR without the coupling fixes: {}", e.lines().next().unwrap_or(""));
    child.disconnect();
}

fn script_error(tmp: &Path, np: i32) {
    let case = case_dir(tmp, &format!("typo{np}"), |s| s.replace("fix             integr all nve/sphere", "fix             integr all nve/spheer"));
    let line = std::fs::read_to_string(case.join("DEM/in.liggghts_run")).unwrap().lines().position(|l| l.contains("nve/spheer")).unwrap() + 1;
    let child = spawn(&case, "in.liggghts_run", np);
    let e = child.expect_error();
    assert!(e.contains("ERROR"), "error text: {e}");
    assert!(e.contains(&format!("line {line}")), "error text should name line {line}: {e}");
    println!("np={np}: ERROR for a script typo:\n{e}");
    child.disconnect();
}

/// Error::one (one rank stops, e.g. an `include` of a missing file): the ERROR comes from
/// that rank, then the DEM world is aborted; this stand-in driver must survive it.
fn one_rank_error(tmp: &Path, np: i32) {
    let case = case_dir(tmp, &format!("one{np}"), |s| s.replace("fix             integr all nve/sphere", "include         no_such_file.txt"));
    let child = spawn(&case, "in.liggghts_run", np);
    let e = child.expect_error();
    assert!(e.contains("no_such_file.txt"), "error text: {e}");
    println!("np={np}: ERROR on one rank:\n{e}");
    // No disconnect: the DEM world is aborted, not leaving collectively.
    std::mem::forget(child);
    std::thread::sleep(Duration::from_millis(500));
}

fn main() {
    // The stand-in driver takes one of the machine's slots; let 2 DEM ranks share the rest.
    std::env::set_var("OMPI_MCA_rmaps_base_oversubscribe", "1");
    if unsafe { libc::geteuid() } == 0 {
        std::env::set_var("OMPI_ALLOW_RUN_AS_ROOT", "1");
        std::env::set_var("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1");
    }
    let universe = mpi::initialize().expect("MPI init");
    let tmp = tempfile::tempdir().unwrap();
    let nps: Vec<i32> = std::env::var("SLM_DEM_TEST_NP").map(|s| s.split(',').map(|x| x.trim().parse().unwrap()).collect()).unwrap_or_else(|_| vec![1, 2]);
    for &np in &nps {
        coupled_run(tmp.path(), np);
        contact_overlap(tmp.path(), np);
        impact_overlap_over_the_steps(tmp.path(), np);
        bad_force_id(tmp.path(), np);
        missing_fix(tmp.path(), np);
        script_error(tmp.path(), np);
    }
    if std::env::var("SLM_DEM_TEST_ABORT").is_ok() {
        one_rank_error(tmp.path(), *nps.last().unwrap());
    }
    drop(universe);
    println!("spawned: all passed");
}
