//! Typed messages to and from one rank of an intercommunicator. The Channel is the only Rust
//! code that sees the wire layout: it turns a `Message` into header + payload bytes and back,
//! and checks every received payload against the table (kind known, record count allowed,
//! bytes = count records of the kind's type).

use crate::messages::{Arity, Kind, Message};
use crate::transport::{self, TransportError};
use crate::wire::slm_msg_header;
use mpi::ffi;

/// The header fields a sender chooses; kind and count follow from the message.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Stamp {
    /// Coupling step index (-1 outside the steps).
    pub step: i64,
    /// ADVANCE to the DEM and its PARTICLES: DEM steps; 0 otherwise.
    pub nsteps: i64,
    /// Start and end time of the step, s.
    pub t0: f64,
    pub t1: f64,
    /// Reserved, 0.
    pub flags: i32,
}

impl Stamp {
    /// A stamp of coupling step `step`, every other field 0.
    pub fn step(step: i64) -> Stamp {
        Stamp { step, ..Default::default() }
    }
}

/// A received message with the rank of the remote group that sent it.
pub struct Received {
    pub from: i32,
    pub stamp: Stamp,
    pub message: Message,
}

/// The two programs' wire encoding of one message.
struct Frame {
    header: slm_msg_header,
    payload: Vec<u8>,
}

impl Frame {
    fn of(stamp: &Stamp, m: &Message) -> Frame {
        let (count, payload) = m.encode();
        let header = slm_msg_header { kind: m.kind() as i32, flags: stamp.flags, step: stamp.step, count, nsteps: stamp.nsteps, t0: stamp.t0, t1: stamp.t1 };
        Frame { header, payload }
    }

    /// The kind and stamp, and the message if header and payload agree with the table.
    fn decode<E>(&self) -> Result<(Stamp, Message), TransportError<E>> {
        let h = &self.header;
        let stamp = Stamp { step: h.step, nsteps: h.nsteps, t0: h.t0, t1: h.t1, flags: h.flags };
        let kind = Kind::from_wire(h.kind).ok_or_else(|| TransportError::Protocol(format!("unknown message kind {}{}", h.kind, BUILT_FROM)))?;
        let count_ok = match kind.arity() {
            Arity::None => h.count == 0,
            Arity::One => h.count == 1,
            Arity::Many => h.count >= 0,
        };
        if !count_ok {
            return Err(TransportError::Protocol(format!("{} with {} records{}", kind.name(), h.count, BUILT_FROM)));
        }
        let expected = h.count as usize * kind.record_size();
        if self.payload.len() != expected {
            return Err(TransportError::Protocol(format!(
                "{} payload of {} bytes for {} records of {} bytes{}",
                kind.name(),
                self.payload.len(),
                h.count,
                kind.record_size(),
                BUILT_FROM
            )));
        }
        Ok((stamp, Message::decode(kind, &self.payload)))
    }
}

const BUILT_FROM: &str = " (were both programs built from the same slm_couple.h?)";

/// Typed messages to and from rank `peer` of the intercommunicator `comm`.
#[derive(Clone, Copy)]
pub struct Channel {
    comm: ffi::MPI_Comm,
    peer: i32,
}

impl Channel {
    pub fn new(comm: ffi::MPI_Comm, peer: i32) -> Channel {
        Channel { comm, peer }
    }

    pub fn comm(&self) -> ffi::MPI_Comm {
        self.comm
    }

    /// Send with blocking MPI_Send (for a peer that is known to be receiving).
    pub fn send<E>(&self, stamp: &Stamp, m: &Message) -> Result<(), TransportError<E>> {
        let f = Frame::of(stamp, m);
        transport::send_frame(self.comm, self.peer, &f.header, &f.payload)
    }

    /// Send with non-blocking sends, waited on without spinning and calling `check` between
    /// polls, so a peer that died or stopped to report an error cannot hang the sender.
    pub fn send_checked<E>(&self, stamp: &Stamp, m: &Message, check: &mut dyn FnMut() -> Result<(), E>) -> Result<(), TransportError<E>> {
        let f = Frame::of(stamp, m);
        transport::send_frame_checked(self.comm, self.peer, &f.header, &f.payload, check)
    }

    /// The next message from the peer.
    pub fn recv<E>(&self, check: &mut dyn FnMut() -> Result<(), E>) -> Result<(Stamp, Message), TransportError<E>> {
        self.recv_from(self.peer, check).map(|r| (r.stamp, r.message))
    }

    /// The next message from whichever rank of the remote group sends first. Normal
    /// messages come from the peer; any rank may send an ERROR before it goes down.
    pub fn recv_any<E>(&self, check: &mut dyn FnMut() -> Result<(), E>) -> Result<Received, TransportError<E>> {
        self.recv_from(unsafe { ffi::RSMPI_ANY_SOURCE }, check)
    }

    fn recv_from<E>(&self, src: i32, check: &mut dyn FnMut() -> Result<(), E>) -> Result<Received, TransportError<E>> {
        let f = self.recv_frame(src, check)?;
        let (stamp, message) = f.1.decode()?;
        Ok(Received { from: f.0, stamp, message })
    }

    fn recv_frame<E>(&self, src: i32, check: &mut dyn FnMut() -> Result<(), E>) -> Result<(i32, Frame), TransportError<E>> {
        let (from, n) = transport::probe(self.comm, src, false, check)?;
        let bytes = transport::recv_bytes(self.comm, from, false, n);
        if n != std::mem::size_of::<slm_msg_header>() {
            return Err(TransportError::Protocol(format!("a header of {n} bytes{BUILT_FROM}")));
        }
        let header = transport::records::<slm_msg_header>(&bytes)[0];
        // A payload follows whenever the sender counted records and its kind has some (an
        // unknown kind's payload cannot be told from here: the decode reports the kind).
        let has_payload = header.count > 0 && Kind::from_wire(header.kind).is_some_and(|k| k.record_size() > 0);
        let payload = if has_payload {
            let (_, n) = transport::probe(self.comm, from, true, check)?;
            transport::recv_bytes(self.comm, from, true, n)
        } else {
            Vec::new()
        };
        Ok((from, Frame { header, payload }))
    }

    /// Is a message from any rank of the remote group waiting to be received?
    pub fn message_waiting(&self) -> bool {
        transport::header_waiting(self.comm)
    }
}

/// The bytes the channel sends for a message: the header, then the payload. For tests that
/// compare what crossed the wire; programs send with a Channel.
pub fn to_wire(stamp: &Stamp, m: &Message) -> Vec<u8> {
    let f = Frame::of(stamp, m);
    let mut out = transport::bytes_of(std::slice::from_ref(&f.header)).to_vec();
    out.extend_from_slice(&f.payload);
    out
}

/// Broadcast a message from `root` of `world` (an intracommunicator: a program's own ranks)
/// to all its ranks, with sleeping waits. `root` passes `Some`; the others get its message.
pub fn bcast<E>(world: ffi::MPI_Comm, root: i32, msg: Option<(Stamp, Message)>) -> Result<(Stamp, Message), TransportError<E>> {
    let mut f = match &msg {
        Some((s, m)) => Frame::of(s, m),
        None => Frame { header: slm_msg_header::default(), payload: Vec::new() },
    };
    transport::bcast_nospin(world, root, std::slice::from_mut(&mut f.header));
    let mut n = [f.payload.len() as i64];
    transport::bcast_nospin(world, root, &mut n);
    f.payload.resize(n[0] as usize, 0);
    if n[0] > 0 {
        transport::bcast_nospin(world, root, &mut f.payload);
    }
    match msg {
        Some(sm) => Ok(sm),
        None => f.decode(),
    }
}
