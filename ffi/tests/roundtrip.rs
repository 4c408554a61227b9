//! Test (b): every message kind of the table, from the Rust Channel through the C++
//! slm::Channel and back, byte for byte.
//!
//! The C++ end is tests/echo.cpp, compiled here with mpicxx and started with the one
//! `slm_ffi::spawn`. For every kind the test sends messages with recognisable payloads; the
//! echo writes each message's fields as the C++ compiler lays them out (doubles as bits) and
//! sends it back through the typed C++ send. The test then asks that
//! * the echoed message is the same bytes (header and payload) as the one sent,
//! * the echo's field dump equals the same dump made from the Rust structs (so bindgen's
//!   layout and g++'s agree field by field, not only in size),
//! * a payload whose size does not fit its kind, and a kind the table does not have, are
//!   refused by the C++ channel, and by the Rust channel too.
//!
//! `harness = false`: MPI is initialised once, on the main thread.

use mpi::ffi;
use slm_ffi::wire::*;
use slm_ffi::{to_wire, Channel, Kind, Message, SpawnRequest, Stamp, TransportError};
use std::fmt::Write as _;
use std::os::raw::c_int;
use std::path::Path;
use std::time::{Duration, Instant};

/// Distinct, recognisable values: every field of every record differs from the others.
struct Values(u32);

impl Values {
    fn f(&mut self) -> f64 {
        self.0 += 1;
        // a fraction with bits in the low mantissa too, and a sign that alternates
        let s = if self.0.is_multiple_of(2) { 1.0 } else { -1.0 };
        s * (self.0 as f64 + 1.0 / 3.0) * 1e-3
    }
    fn i(&mut self) -> i64 {
        self.0 += 1;
        1_000_000_007 * self.0 as i64
    }
    fn i32(&mut self) -> i32 {
        self.0 += 1;
        70_000 + self.0 as i32
    }
    fn v3(&mut self) -> [f64; 3] {
        [self.f(), self.f(), self.f()]
    }
}

fn host(name: &str) -> [std::os::raw::c_char; 56] {
    let mut h = [0; 56];
    for (d, s) in h.iter_mut().zip(name.bytes()) {
        *d = s as std::os::raw::c_char;
    }
    h
}

/// Messages of `kind` to send (a MANY kind also goes once empty). Exhaustive over the
/// table: a kind added to SLM_MESSAGES does not compile here until it has samples.
fn samples(kind: Kind, v: &mut Values) -> Vec<Message> {
    match kind {
        Kind::Hello => vec![Message::Hello(slm_hello { version: v.i32(), role: v.i32(), nranks: v.i(), time_step: v.f(), start_time: v.f() })],
        Kind::Ranks => vec![
            Message::Ranks(vec![
                slm_rank_info { rank: v.i32(), pid: v.i32(), host: host("node-a.example") },
                slm_rank_info { rank: v.i32(), pid: v.i32(), host: host(&"h".repeat(55)) },
            ]),
            Message::Ranks(vec![]),
        ],
        Kind::Advance => vec![Message::Advance],
        Kind::Particles => vec![
            Message::Particles(
                (0..3)
                    .map(|_| slm_particle { id: v.i(), type_: v.i32(), flags: v.i32(), x: v.v3(), v: v.v3(), omega: v.v3(), radius: v.f(), density: v.f() })
                    .collect(),
            ),
            Message::Particles(vec![]),
        ],
        Kind::Forces => vec![
            Message::Forces(
                (0..2)
                    .map(|_| slm_particle_force {
                        id: v.i(),
                        n_cells: v.i(),
                        force: v.v3(),
                        torque: v.v3(),
                        solid_volume: v.f(),
                        mean_temperature: v.f(),
                        drag_coefficient: v.f(),
                        drag_velocity: v.v3(),
                        spin_drag_coefficient: v.f(),
                        drag_spin: v.v3(),
                    })
                    .collect(),
            ),
            Message::Forces(vec![]),
        ],
        Kind::Melt => {
            vec![Message::Melt((0..2).map(|_| slm_melt_event { id: v.i(), volume: v.f(), temperature: v.f(), x: v.v3() }).collect()), Message::Melt(vec![])]
        }
        Kind::Done => vec![Message::Done(slm_step_report {
            wall_seconds: v.f(),
            cpu_seconds: v.f(),
            coupling_seconds: v.f(),
            sub_steps: v.i(),
            n_particles: v.i(),
            n_cells_painted: v.i(),
            laser_absorbed_w: v.f(),
            laser_transmitted_w: v.f(),
            ledger_error: v.f(),
            losses_w: v.f(),
            max_metal_speed: v.f(),
            peak_metal_temperature: v.f(),
            nan_cells: v.i(),
            cell_steps: v.i(),
            sigma_floored: v.i(),
            marangoni_clipped: v.i(),
            temperature_clipped: v.i(),
            delta_t_floor_steps: v.i(),
            watch_kind: v.i32(),
            watch_rank: v.i32(),
            watch_cell: v.i(),
            watch_x: v.v3(),
            watch_value: v.f(),
            max_particle_speed: v.f(),
            max_contact_overlap: v.f(),
            max_displacement_cells: v.f(),
        })],
        Kind::Stop => vec![Message::Stop],
        Kind::Error => vec![Message::Error("slmFoam rank 1: a recognisable error, 100 % (\u{b0}C)".into()), Message::Error(String::new())],
        Kind::Checkpoint => vec![Message::Checkpoint("/case/checkpoints/.tmp-6 (\u{b0})".into())],
    }
}

// ------------------------------------------------------------------ the dump, as echo.cpp writes it

fn put_f(s: &mut String, name: &str, v: f64) {
    write!(s, " {name}={:016x}", v.to_bits()).unwrap();
}
fn put_i(s: &mut String, name: &str, v: impl std::fmt::Display) {
    write!(s, " {name}={v}").unwrap();
}
fn put_3(s: &mut String, name: &str, v: &[f64; 3]) {
    for x in v {
        put_f(s, name, *x);
    }
}

fn dump(st: &Stamp, m: &Message) -> String {
    let mut s = m.name().to_string();
    let count = match m {
        Message::Hello(_) | Message::Done(_) => 1,
        Message::Advance | Message::Stop => 0,
        Message::Particles(p) => p.len(),
        Message::Forces(p) => p.len(),
        Message::Melt(p) => p.len(),
        Message::Ranks(p) => p.len(),
        Message::Error(t) | Message::Checkpoint(t) => t.len(),
    };
    put_i(&mut s, "step", st.step);
    put_i(&mut s, "nsteps", st.nsteps);
    put_f(&mut s, "t0", st.t0);
    put_f(&mut s, "t1", st.t1);
    put_i(&mut s, "flags", st.flags);
    put_i(&mut s, "count", count);
    match m {
        Message::Advance | Message::Stop => {}
        Message::Hello(r) => {
            s += " |";
            put_i(&mut s, "version", r.version);
            put_i(&mut s, "role", r.role);
            put_i(&mut s, "nranks", r.nranks);
            put_f(&mut s, "time_step", r.time_step);
            put_f(&mut s, "start_time", r.start_time);
        }
        Message::Ranks(rs) => {
            for r in rs {
                s += " |";
                put_i(&mut s, "rank", r.rank);
                put_i(&mut s, "pid", r.pid);
                let h: Vec<u8> = r.host.iter().take_while(|&&c| c != 0).map(|&c| c as u8).collect();
                write!(s, " host={}", String::from_utf8_lossy(&h)).unwrap();
            }
        }
        Message::Particles(rs) => {
            for r in rs {
                s += " |";
                put_i(&mut s, "id", r.id);
                put_i(&mut s, "type", r.type_);
                put_i(&mut s, "flags", r.flags);
                put_3(&mut s, "x", &r.x);
                put_3(&mut s, "v", &r.v);
                put_3(&mut s, "omega", &r.omega);
                put_f(&mut s, "radius", r.radius);
                put_f(&mut s, "density", r.density);
            }
        }
        Message::Forces(rs) => {
            for r in rs {
                s += " |";
                put_i(&mut s, "id", r.id);
                put_i(&mut s, "n_cells", r.n_cells);
                put_3(&mut s, "force", &r.force);
                put_3(&mut s, "torque", &r.torque);
                put_f(&mut s, "solid_volume", r.solid_volume);
                put_f(&mut s, "mean_temperature", r.mean_temperature);
                put_f(&mut s, "drag_coefficient", r.drag_coefficient);
                put_3(&mut s, "drag_velocity", &r.drag_velocity);
                put_f(&mut s, "spin_drag_coefficient", r.spin_drag_coefficient);
                put_3(&mut s, "drag_spin", &r.drag_spin);
            }
        }
        Message::Melt(rs) => {
            for r in rs {
                s += " |";
                put_i(&mut s, "id", r.id);
                put_f(&mut s, "volume", r.volume);
                put_f(&mut s, "temperature", r.temperature);
                put_3(&mut s, "x", &r.x);
            }
        }
        Message::Done(r) => {
            s += " |";
            put_f(&mut s, "wall_seconds", r.wall_seconds);
            put_f(&mut s, "cpu_seconds", r.cpu_seconds);
            put_f(&mut s, "coupling_seconds", r.coupling_seconds);
            put_i(&mut s, "sub_steps", r.sub_steps);
            put_i(&mut s, "n_particles", r.n_particles);
            put_i(&mut s, "n_cells_painted", r.n_cells_painted);
            put_f(&mut s, "laser_absorbed_w", r.laser_absorbed_w);
            put_f(&mut s, "laser_transmitted_w", r.laser_transmitted_w);
            put_f(&mut s, "ledger_error", r.ledger_error);
            put_f(&mut s, "losses_w", r.losses_w);
            put_f(&mut s, "max_metal_speed", r.max_metal_speed);
            put_f(&mut s, "peak_metal_temperature", r.peak_metal_temperature);
            put_i(&mut s, "nan_cells", r.nan_cells);
            put_i(&mut s, "cell_steps", r.cell_steps);
            put_i(&mut s, "sigma_floored", r.sigma_floored);
            put_i(&mut s, "marangoni_clipped", r.marangoni_clipped);
            put_i(&mut s, "temperature_clipped", r.temperature_clipped);
            put_i(&mut s, "delta_t_floor_steps", r.delta_t_floor_steps);
            put_i(&mut s, "watch_kind", r.watch_kind);
            put_i(&mut s, "watch_rank", r.watch_rank);
            put_i(&mut s, "watch_cell", r.watch_cell);
            put_3(&mut s, "watch_x", &r.watch_x);
            put_f(&mut s, "watch_value", r.watch_value);
            put_f(&mut s, "max_particle_speed", r.max_particle_speed);
            put_f(&mut s, "max_contact_overlap", r.max_contact_overlap);
            put_f(&mut s, "max_displacement_cells", r.max_displacement_cells);
        }
        Message::Error(t) | Message::Checkpoint(t) => write!(s, " | text={t}").unwrap(),
    }
    s
}

// ------------------------------------------------------------------ helpers

fn build_echo(dir: &Path) -> std::path::PathBuf {
    let exe = dir.join("slm-echo");
    let src = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/echo.cpp");
    let out = std::process::Command::new("mpicxx")
        .args(["-std=c++11", "-O1", "-Wall", "-Werror", "-Wno-cast-function-type", "-I", slm_ffi::INCLUDE_DIR, src, "-o"])
        .arg(&exe)
        .output()
        .expect("mpicxx not found: install libopenmpi-dev");
    assert!(out.status.success(), "mpicxx could not build tests/echo.cpp:\n{}", String::from_utf8_lossy(&out.stderr));
    exe
}

fn recv(ch: &Channel) -> Result<(Stamp, Message), TransportError<&'static str>> {
    let deadline = Instant::now() + Duration::from_secs(60);
    let mut check = || if Instant::now() > deadline { Err("no answer from slm-echo within 60 s") } else { Ok(()) };
    ch.recv(&mut check)
}

/// Send raw bytes as a header and a payload (to make a message the table does not allow).
fn send_raw(comm: ffi::MPI_Comm, dest: i32, wire: &[u8], header_bytes: usize) {
    let (h, p) = wire.split_at(header_bytes);
    unsafe {
        ffi::MPI_Send(h.as_ptr() as *const _, h.len() as c_int, ffi::RSMPI_UINT8_T, dest, SLM_TAG_HEADER as c_int, comm);
        if !p.is_empty() {
            ffi::MPI_Send(p.as_ptr() as *const _, p.len() as c_int, ffi::RSMPI_UINT8_T, dest, SLM_TAG_PAYLOAD as c_int, comm);
        }
    }
}

/// A FORCES message relabelled MELT: 2 records of 144 bytes where MELT has 48.
fn relabelled() -> Vec<u8> {
    let forces = Message::Forces(vec![slm_particle_force { id: 1, ..Default::default() }, slm_particle_force { id: 2, ..Default::default() }]);
    let mut w = to_wire(&Stamp::step(5), &forces);
    w[..4].copy_from_slice(&(Kind::Melt as i32).to_ne_bytes());
    w
}

/// A header of a kind the table does not have.
fn unknown_kind() -> Vec<u8> {
    let mut w = to_wire(&Stamp::step(1), &Message::Stop);
    w[..4].copy_from_slice(&99i32.to_ne_bytes());
    w
}

fn main() {
    std::env::set_var("OMPI_MCA_rmaps_base_oversubscribe", "1");
    if unsafe { libc::geteuid() } == 0 {
        std::env::set_var("OMPI_ALLOW_RUN_AS_ROOT", "1");
        std::env::set_var("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1");
    }
    let tmp = tempfile::tempdir().unwrap();
    let echo = build_echo(tmp.path());
    let dump_file = tmp.path().join("echo.dump");
    let universe = mpi::initialize().expect("MPI init");
    let header_bytes = std::mem::size_of::<slm_msg_header>();

    // 1. The Rust channel refuses a payload that does not fit its kind (sent to itself).
    let me = Channel::new(unsafe { ffi::RSMPI_COMM_SELF }, 0);
    send_raw(me.comm(), 0, &relabelled(), header_bytes);
    match recv(&me) {
        Err(TransportError::Protocol(t)) => {
            assert!(t.contains("MELT payload of 288 bytes for 2 records of 48 bytes"), "Rust refusal: {t}");
            println!("roundtrip: Rust channel refuses a relabelled payload: {t}");
        }
        other => panic!("the Rust channel took a MELT of FORCES records: {:?}", other.map(|m| m.1)),
    }
    send_raw(me.comm(), 0, &unknown_kind(), header_bytes);
    match recv(&me) {
        Err(TransportError::Protocol(t)) => assert!(t.contains("unknown message kind 99"), "Rust refusal: {t}"),
        other => panic!("the Rust channel took kind 99: {:?}", other.map(|m| m.1)),
    }

    let req = SpawnRequest { program: echo, args: vec![dump_file.to_string_lossy().into()], nprocs: 1, ..Default::default() };
    let comm = slm_ffi::spawn(&req).expect("spawn slm-echo");
    let ch = Channel::new(comm, 0);

    // 2. The C++ channel refuses it too, and says why in an ERROR.
    send_raw(comm, 0, &relabelled(), header_bytes);
    match recv(&ch).expect("answer to the relabelled message") {
        (_, Message::Error(t)) => {
            assert!(t.contains("MELT payload of 288 bytes for 2 records of 48 bytes"), "C++ refusal: {t}");
            println!("roundtrip: C++ channel refuses a relabelled payload: {t}");
        }
        (_, m) => panic!("the C++ channel took a MELT of FORCES records: echoed {}", m.name()),
    }
    send_raw(comm, 0, &unknown_kind(), header_bytes);
    match recv(&ch).expect("answer to kind 99") {
        (_, Message::Error(t)) => assert!(t.contains("unknown message kind 99"), "C++ refusal: {t}"),
        (_, m) => panic!("the C++ channel took kind 99: echoed {}", m.name()),
    }

    // 3. Every kind there and back; STOP last, since it ends the echo.
    let mut v = Values(0);
    let mut sent: Vec<(Stamp, Message)> = Vec::new();
    let kinds = Kind::ALL.iter().filter(|&&k| k != Kind::Stop).chain([Kind::Stop].iter());
    for &kind in kinds {
        for m in samples(kind, &mut v) {
            let st = Stamp { step: v.i(), nsteps: v.i(), t0: v.f(), t1: v.f(), flags: v.i32() };
            ch.send::<()>(&st, &m).unwrap();
            let (est, em) = recv(&ch).unwrap_or_else(|e| panic!("{} did not come back: {e}", m.name()));
            assert_eq!(em.kind(), m.kind(), "sent {}, got {} back ({:?})", m.name(), em.name(), em);
            assert_eq!(to_wire(&est, &em), to_wire(&st, &m), "{} came back with other bytes", m.name());
            sent.push((st, m));
        }
    }
    let mut comm = comm;
    unsafe { ffi::MPI_Comm_disconnect(&mut comm) };
    for k in Kind::ALL {
        assert!(sent.iter().any(|(_, m)| m.kind() == *k), "{} was not sent", k.name());
    }

    // 4. Field by field, as each compiler lays the structs out.
    let cpp = std::fs::read_to_string(&dump_file).expect("the echo's dump");
    let cpp: Vec<&str> = cpp.lines().collect();
    assert_eq!(cpp.len(), sent.len(), "the echo dumped {} messages, {} were sent", cpp.len(), sent.len());
    for ((st, m), line) in sent.iter().zip(&cpp) {
        assert_eq!(*line, dump(st, m), "{}: C++ fields (left) differ from Rust fields (right)", m.name());
    }
    println!("roundtrip: {} messages of all {} kinds, byte for byte and field by field", sent.len(), Kind::ALL.len());
    drop(universe);
    println!("1 passed, 0 failed");
}
