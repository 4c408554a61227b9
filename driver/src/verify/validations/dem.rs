//! Validations of the DEM side: single-particle motion, deletion by id, the gather
//! across ranks, and a settled powder bed.
//!
//! (a)-(c) drive the real slm-dem through the real protocol from a stand-in driver: the
//! hidden subcommand `slm-couple dem-probe KIND CASE NP` (below), which harness::slm_dem
//! runs as a child process.

use crate::error::Failure;
use crate::solver::{Solver, SpawnSpec};
use crate::verify::harness::slm_dem::probe;
use crate::verify::harness::{Figure, Scratch};
use crate::verify::validations::Validation;
use mpi::ffi;
use serde_json::{json, Value};
use slm_ffi::wire::{slm_melt_event, slm_particle, slm_particle_force};
use slm_ffi::{Channel, Message, Stamp};
use std::path::Path;
use std::time::{Duration, Instant};

pub const VALIDATIONS: &[Validation] = &[
    Validation {
        name: "dem-motion",
        about: "slm-dem: free fall against z0 - g t^2/2, wall bounce against the set restitution, a force set through the protocol gives F/m",
        run: motion,
    },
    Validation { name: "dem-delete", about: "slm-dem: deleting k of N particles (on both of 2 ranks) leaves N-k with ids and states unchanged", run: delete },
    Validation { name: "dem-gather", about: "slm-dem: the 2-rank gather of a colliding cloud equals the 1-rank gather", run: gather },
    Validation {
        name: "dem-bed",
        about: "slm-couple powder: settled bed's interior packing fraction in [0.50, 0.64], mean diameter within 5 % of the PSD table",
        run: bed,
    },
];

const G: f64 = 9.81;

fn fig(name: &str, metric: impl Into<String>, value: f64, reference: f64, tol: f64, wall: f64) -> Figure {
    Figure { name: name.into(), metric: metric.into(), value, reference, tolerance_pct: tol, wall }
}

fn f(v: &Value, k: &str) -> f64 {
    v[k].as_f64().unwrap_or(f64::NAN)
}

fn motion(_quick: bool) -> Result<Vec<Figure>, Failure> {
    let t0 = Instant::now();
    let s = Scratch::of("validation/demMotion")?;
    let v = probe("motion", &s.case, 1)?;
    let w = t0.elapsed().as_secs_f64();
    let n = "dem-motion";
    Ok(vec![
        // Velocity Verlet is exact for constant acceleration: only round-off is left.
        fig(n, "free_fall_drop(t=2e-4s)", f(&v, "drop"), f(&v, "drop_ref"), 1e-6, w),
        // LIGGGHTS's Hertz damping is built from the restitution coefficient; gravity during
        // the ~10 us contact is accounted for by the energy balance in the probe.
        fig(n, "bounce_restitution", f(&v, "restitution"), 0.5, 5.0, w),
        fig(n, "force_acceleration_x(F/m=1m/s2)", f(&v, "ax"), f(&v, "ax_ref"), 1e-6, w),
        fig(n, "force_acceleration_z(2mg/m-g)", f(&v, "az"), f(&v, "az_ref"), 1e-6, w),
    ])
}

fn delete(quick: bool) -> Result<Vec<Figure>, Failure> {
    let mut out = Vec::new();
    let nps: &[i32] = if quick { &[2] } else { &[1, 2] };
    for &np in nps {
        let t0 = Instant::now();
        let s = Scratch::of("validation/demDelete")?;
        let v = probe("delete", &s.case, np)?;
        let w = t0.elapsed().as_secs_f64();
        let n = "dem-delete";
        let k = f(&v, "k");
        out.push(fig(n, format!("np={np} particles_left(N={},k={k})", f(&v, "n_before")), f(&v, "n_after"), f(&v, "n_before") - k, 0.0, w));
        out.push(fig(n, format!("np={np} deleted_on_rank1_side(x>0.5mm)"), f(&v, "k_high"), (k / 2.0).floor(), 0.0, w));
        out.push(fig(n, format!("np={np} survivor_id_mismatches"), f(&v, "id_mismatches"), 0.0, 0.0, w));
        out.push(fig(n, format!("np={np} survivor_state_change_at_deletion"), f(&v, "max_change"), 0.0, 0.0, w));
        out.push(fig(n, format!("np={np} survivor_free_fall_after_deletion_m"), f(&v, "max_fall_err"), 0.0, 1e-15, w));
    }
    Ok(out)
}

fn gather(_quick: bool) -> Result<Vec<Figure>, Failure> {
    let t0 = Instant::now();
    let s = Scratch::of("validation/demGather")?;
    let a = probe("gather", &s.case, 1)?;
    let s2 = Scratch::of("validation/demGather")?;
    let b = probe("gather", &s2.case, 2)?;
    let w = t0.elapsed().as_secs_f64();
    let n = "dem-gather";
    let mut out = Vec::new();
    for stage in ["initial", "after_2000_steps"] {
        let (pa, pb) = (a[stage].as_array().cloned().unwrap_or_default(), b[stage].as_array().cloned().unwrap_or_default());
        out.push(fig(n, format!("{stage} particles(2 ranks vs 1)"), pb.len() as f64, pa.len() as f64, 0.0, w));
        let ids = |p: &[Value]| p.iter().map(|q| q[0].as_i64().unwrap_or(-1)).collect::<Vec<_>>();
        let mism = ids(&pa).iter().zip(ids(&pb)).filter(|(x, y)| **x != *y).count() + pa.len().abs_diff(pb.len());
        out.push(fig(n, format!("{stage} id_mismatches"), mism as f64, 0.0, 0.0, w));
        let mut dx: f64 = 0.0;
        let mut dr: f64 = 0.0;
        for (qa, qb) in pa.iter().zip(&pb) {
            for k in 1..4 {
                dx = dx.max((qa[k].as_f64().unwrap() - qb[k].as_f64().unwrap()).abs());
            }
            dr = dr.max((qa[7].as_f64().unwrap() - qb[7].as_f64().unwrap()).abs());
        }
        out.push(fig(n, format!("{stage} radius_difference_m"), dr, 0.0, 0.0, w));
        // Bitwise equal at the start; after contacts the two decompositions sum forces in
        // another order, so round-off (1e-16 relative) may grow: allow 1e-6 of the
        // smallest radius (12 um).
        let tol = if stage == "initial" { 0.0 } else { 1.2e-11 };
        out.push(fig(n, format!("{stage} max_position_difference_m"), dx, 0.0, tol, w));
    }
    Ok(out)
}

fn bed(_quick: bool) -> Result<Vec<Figure>, Failure> {
    let t0 = Instant::now();
    let s = Scratch::of("validation/demBed")?;
    let r = crate::powder::powder(&crate::powder::PowderOptions {
        case: s.case.clone(),
        layer: None,
        procs: 1,
        seed: None,
        vars: vec![],
        script: "in.liggghts_init".into(),
        overwrite: false,
        quiet: true,
    })?;
    let w = t0.elapsed().as_secs_f64();
    let n = "dem-bed";
    // Random packings of spheres lie between random loose (~0.55 for frictional grains,
    // lower with high friction, taken as 0.50) and random close packing (0.64): reference
    // the middle, 0.57, tolerance the half-width 0.07 = 12.28 %.
    Ok(vec![
        fig(n, format!("packing_fraction_interior({} particles)", r.n_particles), r.packing_fraction_interior.unwrap_or(f64::NAN), 0.57, 12.28, w),
        fig(n, "mean_diameter_m", r.mean_diameter, r.mean_diameter_table, 5.0, w),
        fig(n, "settled(ke<ke_stop)", if r.settled { 1.0 } else { 0.0 }, 1.0, 0.0, w),
    ])
}

// ------------------------------------------------------------------ the probe (child process)

struct Child {
    ch: Channel,
}

impl Child {
    fn spawn(case: &Path, np: i32, vars: &[(&str, String)]) -> Result<Child, String> {
        let env = crate::env::Environment::discover();
        let exe = env.slm_dem.ok_or("slm-dem is not built")?;
        let mut args: Vec<String> =
            ["--case", &case.to_string_lossy(), "--script", "in.liggghts_run", "--log", &format!("log.probe{np}")].iter().map(|s| s.to_string()).collect();
        for (k, v) in vars {
            args.extend(["--var".to_string(), k.to_string(), v.clone()]);
        }
        // as the driver spawns it: the ranks' output in a log, and the spawn watched, so that
        // a slm-dem that exits before its MPI_Init completes ends the probe instead of hanging it
        let spec = SpawnSpec {
            name: "slm-dem",
            program: exe,
            args,
            nprocs: np,
            log: probe_log(case, np),
            env: Vec::new(),
            cwd: case.to_path_buf(),
            pid_dir: case.join(".slm-couple"),
            map_by: Some("slot:OVERSUBSCRIBE".into()),
            // `--bind-to auto`'s rule: a probe is a singleton of its own, and validations run
            // side by side would otherwise all be bound to the first cores
            bind_to: crate::run::bind_to_value("auto", false),
            hostfile: None,
            append_log: false,
            timeout: Duration::from_secs(120),
            started: Vec::new(),
            ending: "ending the DEM probe (no coupled run was started)",
        };
        let s = Solver::spawn(&spec)?;
        Ok(Child { ch: Channel::new(s.comm, 0) })
    }

    /// The next message, from any DEM rank (an ERROR may come from any of them).
    fn recv(&self) -> Result<(Stamp, Message), String> {
        let deadline = Instant::now() + Duration::from_secs(120);
        let mut check = || if Instant::now() > deadline { Err("no message from slm-dem within 120 s") } else { Ok(()) };
        let r = self.ch.recv_any(&mut check).map_err(|e| e.to_string())?;
        if let Message::Error(text) = &r.message {
            return Err(format!("slm-dem sent ERROR: {text}"));
        }
        Ok((r.stamp, r.message))
    }

    fn expect<T>(&self, what: &str, take: impl FnOnce(Message) -> Result<T, Message>) -> Result<(Stamp, T), String> {
        let (st, m) = self.recv()?;
        let name = m.name();
        take(m).map(|t| (st, t)).map_err(|_| format!("expected {what}, got {name}"))
    }

    fn send(&self, st: Stamp, m: &Message) {
        let _ = self.ch.send::<()>(&st, m);
    }

    /// ADVANCE n steps: (particles, time after).
    fn advance(&self, step: i64, n: i64) -> Result<(Vec<slm_particle>, f64), String> {
        self.send(Stamp { nsteps: n, ..Stamp::step(step) }, &Message::Advance);
        let (ph, p) = self.expect("PARTICLES", Message::into_particles)?;
        self.expect("DONE", Message::into_done)?;
        Ok((p, ph.t1))
    }

    fn stop(self) -> Result<(), String> {
        self.send(Stamp::step(-1), &Message::Stop);
        let mut comm = self.ch.comm();
        unsafe { ffi::MPI_Comm_disconnect(&mut comm) };
        Ok(())
    }
}

fn by_id(p: &[slm_particle], id: i64) -> Result<slm_particle, String> {
    p.iter().find(|q| q.id == id).copied().ok_or_else(|| format!("no particle {id}"))
}

fn mass(p: &slm_particle) -> f64 {
    p.density * 4.0 / 3.0 * std::f64::consts::PI * p.radius.powi(3)
}

fn probe_motion(c: &Child) -> Result<Value, String> {
    let (p0, _) = c.advance(0, 0)?;
    let (a1, a2, a3) = (by_id(&p0, 1)?, by_id(&p0, 2)?, by_id(&p0, 3)?);
    let m = mass(&a3);
    let mut f = slm_particle_force { id: 3, ..Default::default() };
    f.force = [m * 1.0, 0.0, 2.0 * m * G];
    c.send(Stamp::step(0), &Message::Forces(vec![f]));
    let (p1, t) = c.advance(1, 2000)?;
    let (b1, b2, b3) = (by_id(&p1, 1)?, by_id(&p1, 2)?, by_id(&p1, 3)?);
    // Bounce: speed at contact from the start (energy, gravity included), speed after the
    // contact from the state now (the particle flies freely again: v^2 + 2 g h is constant).
    let v_in2 = a2.v[2].powi(2) + 2.0 * G * (a2.x[2] - a2.radius);
    let v_out2 = b2.v[2].powi(2) + 2.0 * G * (b2.x[2] - b2.radius);
    Ok(json!({
        "t": t,
        "drop": a1.x[2] - b1.x[2],
        "drop_ref": 0.5 * G * t * t,
        "restitution": (v_out2 / v_in2).sqrt(),
        "bounce_vz_after": b2.v[2],
        "ax": (b3.v[0] - a3.v[0]) / t,
        "ax_ref": f.force[0] / m,
        "az": (b3.v[2] - a3.v[2]) / t,
        "az_ref": f.force[2] / m - G,
    }))
}

fn probe_delete(c: &Child) -> Result<Value, String> {
    let (_, _) = c.advance(0, 0)?;
    let (p1, t1) = c.advance(1, 100)?;
    // Delete k = 6: three with x < 0.5 mm (rank 0 on 2 ranks) and three with x > 0.5 mm.
    let mut del: Vec<i64> = p1.iter().filter(|p| p.x[0] < 5e-4).map(|p| p.id).step_by(4).take(3).collect();
    del.extend(p1.iter().filter(|p| p.x[0] > 5e-4).map(|p| p.id).step_by(4).take(3));
    let k_high = p1.iter().filter(|p| del.contains(&p.id) && p.x[0] > 5e-4).count();
    let events: Vec<slm_melt_event> = del.iter().map(|&id| slm_melt_event { id, ..Default::default() }).collect();
    c.send(Stamp::step(1), &Message::Melt(events));
    let (p2, _) = c.advance(2, 0)?;
    let survivors: Vec<&slm_particle> = p1.iter().filter(|p| !del.contains(&p.id)).collect();
    let mism = survivors.iter().zip(&p2).filter(|(a, b)| a.id != b.id).count() + survivors.len().abs_diff(p2.len());
    let mut change: f64 = 0.0;
    for (a, b) in survivors.iter().zip(&p2) {
        for k in 0..3 {
            change = change.max((a.x[k] - b.x[k]).abs()).max((a.v[k] - b.v[k]).abs()).max((a.omega[k] - b.omega[k]).abs());
        }
        change = change.max((a.radius - b.radius).abs()).max((a.density - b.density).abs());
    }
    let (p3, t3) = c.advance(3, 100)?;
    let dt = t3 - t1;
    let mut fall: f64 = 0.0;
    for (a, b) in survivors.iter().zip(&p3) {
        let z = a.x[2] + a.v[2] * dt - 0.5 * G * dt * dt;
        fall = fall.max((b.x[2] - z).abs()).max((b.x[0] - a.x[0]).abs()).max((b.x[1] - a.x[1]).abs());
    }
    Ok(json!({
        "n_before": p1.len(), "n_after": p3.len(), "k": del.len(), "k_high": k_high,
        "deleted": del, "id_mismatches": mism, "max_change": change, "max_fall_err": fall,
    }))
}

fn probe_gather(c: &Child) -> Result<Value, String> {
    let row = |p: &[slm_particle]| -> Vec<Value> { p.iter().map(|q| json!([q.id, q.x[0], q.x[1], q.x[2], q.v[0], q.v[1], q.v[2], q.radius])).collect() };
    let (p0, _) = c.advance(0, 0)?;
    let (p1, _) = c.advance(1, 2000)?;
    Ok(json!({ "initial": row(&p0), "after_2000_steps": row(&p1) }))
}

/// Time `rounds` gather + scatter rounds: ADVANCE(0) -> PARTICLES + DONE, then FORCES for
/// every particle (applied by slm-dem before it serves the next ADVANCE).
fn probe_bench(c: &Child, rounds: usize) -> Result<Value, String> {
    let (p, _) = c.advance(0, 0)?;
    let forces: Vec<slm_particle_force> = p.iter().map(|q| slm_particle_force { id: q.id, force: [1e-12, 0.0, 0.0], ..Default::default() }).collect();
    let n_forces = forces.len();
    let forces = Message::Forces(forces);
    c.send(Stamp::step(0), &forces);
    c.advance(0, 0)?; // warm-up round
    let t0 = Instant::now();
    for k in 0..rounds {
        let (p, _) = c.advance(k as i64 + 1, 0)?;
        if p.len() != n_forces {
            return Err(format!("{} particles, expected {}", p.len(), n_forces));
        }
        c.send(Stamp::step(k as i64 + 1), &forces);
    }
    c.advance(rounds as i64 + 1, 0)?; // the last scatter is done when this answers
    let per = t0.elapsed().as_secs_f64() / rounds as f64;
    Ok(json!({ "n": p.len(), "rounds": rounds, "seconds_per_round": per }))
}

/// Where a probe's slm-dem ranks write their output (rank r > 0: `<log>.<r>`).
fn probe_log(case: &Path, np: i32) -> std::path::PathBuf {
    case.join(format!("log.slm-dem.probe{np}"))
}

/// `slm-couple dem-probe KIND CASE NP [N]` (hidden): one stand-in driver session with slm-dem.
pub fn probe_main(kind: &str, case: &Path, np: i32, n: Option<i64>) -> i32 {
    let Some(_universe) = mpi::initialize() else {
        eprintln!("dem-probe: MPI was already initialised");
        return 4;
    };
    let r = (|| -> Result<Value, String> {
        let vars: Vec<(&str, String)> = match (kind, n) {
            ("bench", Some(n)) => vec![("nside", ((n as f64).cbrt().round() as i64).to_string())],
            _ => vec![],
        };
        let c = Child::spawn(case, np, &vars)?;
        c.expect("HELLO", Message::into_hello)?;
        c.expect("RANKS", Message::into_ranks)?;
        let v = match kind {
            "motion" => probe_motion(&c)?,
            "delete" => probe_delete(&c)?,
            "gather" => probe_gather(&c)?,
            "bench" => probe_bench(
                &c,
                match n.unwrap_or(1000) {
                    n if n <= 2000 => 50,
                    n if n <= 20000 => 20,
                    _ => 5,
                },
            )?,
            other => return Err(format!("unknown probe '{other}'")),
        };
        c.stop()?;
        Ok(v)
    })();
    match r {
        Ok(v) => {
            println!("PROBE {v}");
            0
        }
        Err(e) => {
            let log = probe_log(case, np);
            eprintln!("dem-probe {kind}: {e}\n  slm-dem's output: {}\n{}", log.display(), crate::solver::tail(&log, 15));
            1
        }
    }
}
