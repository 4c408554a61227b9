//! Sending and receiving `slm_couple.h` messages over an MPI communicator without spinning.
//!
//! Open MPI's blocking receive busy-polls, so a program waiting for the other solver would
//! take a core the working one needs. Every wait here is `MPI_Iprobe` + sleep with a back-off
//! from 20 us to 0.5 ms, and it calls a `check` closure between polls so the caller can give up
//! (a solver died, a deadline passed) instead of hanging.

use crate::wire::slm_msg_header;
use mpi::ffi;
use std::os::raw::c_int;
use std::time::Duration;

/// A plain-data record that may cross the wire as bytes.
///
/// # Safety
/// Implementors must be `#[repr(C)]` structs made by bindgen from `slm_couple.h` (or u8),
/// with no padding that matters and no pointers.
pub unsafe trait Record: Copy + Default {}
unsafe impl Record for u8 {}
unsafe impl Record for crate::wire::slm_msg_header {}
unsafe impl Record for crate::wire::slm_rank_info {}
unsafe impl Record for crate::wire::slm_particle {}
unsafe impl Record for crate::wire::slm_particle_force {}
unsafe impl Record for crate::wire::slm_melt_event {}
unsafe impl Record for crate::wire::slm_step_report {}

#[derive(Debug)]
pub enum TransportError<E> {
    /// The caller's check closure asked to stop waiting.
    Aborted(E),
    /// A message larger than MPI's int count can carry.
    TooLarge(usize),
}

impl<E: std::fmt::Display> std::fmt::Display for TransportError<E> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            TransportError::Aborted(e) => write!(f, "{e}"),
            TransportError::TooLarge(n) => write!(f, "message of {n} bytes is larger than 2 GiB"),
        }
    }
}

impl<E: std::fmt::Debug + std::fmt::Display> std::error::Error for TransportError<E> {}

fn bytes_of<T: Record>(s: &[T]) -> &[u8] {
    // SAFETY: Record types are plain data (see the trait's contract).
    unsafe { std::slice::from_raw_parts(s.as_ptr() as *const u8, std::mem::size_of_val(s)) }
}

fn bytes_of_mut<T: Record>(s: &mut [T]) -> &mut [u8] {
    // SAFETY: as above; any byte pattern is a valid value of these structs.
    unsafe { std::slice::from_raw_parts_mut(s.as_mut_ptr() as *mut u8, std::mem::size_of_val(s)) }
}

fn count_of<E>(n: usize) -> Result<c_int, TransportError<E>> {
    c_int::try_from(n).map_err(|_| TransportError::TooLarge(n))
}

/// Send a header and, when `payload` is not empty, its payload. `hdr.count` is set here.
pub fn send_msg<T: Record, E>(
    comm: ffi::MPI_Comm,
    dest: i32,
    mut hdr: slm_msg_header,
    payload: &[T],
) -> Result<(), TransportError<E>> {
    hdr.count = payload.len() as i64;
    let hb = bytes_of(std::slice::from_ref(&hdr));
    unsafe {
        ffi::MPI_Send(
            hb.as_ptr() as *const _,
            count_of(hb.len())?,
            ffi::RSMPI_UINT8_T,
            dest,
            crate::wire::SLM_TAG_HEADER as c_int,
            comm,
        );
    }
    if !payload.is_empty() {
        let pb = bytes_of(payload);
        unsafe {
            ffi::MPI_Send(
                pb.as_ptr() as *const _,
                count_of(pb.len())?,
                ffi::RSMPI_UINT8_T,
                dest,
                crate::wire::SLM_TAG_PAYLOAD as c_int,
                comm,
            );
        }
    }
    Ok(())
}

/// As send_msg, but with non-blocking sends waited on without spinning, calling `check`
/// between polls: a blocking MPI_Send of a large payload waits for the receiver to post its
/// receive, and hangs for good when the receiver has died or stopped to report an error.
/// On `Aborted` the sends are left pending (the caller ends the run).
pub fn send_msg_checked<T: Record, E>(
    comm: ffi::MPI_Comm,
    dest: i32,
    mut hdr: slm_msg_header,
    payload: &[T],
    check: &mut dyn FnMut() -> Result<(), E>,
) -> Result<(), TransportError<E>> {
    hdr.count = payload.len() as i64;
    let hb = bytes_of(std::slice::from_ref(&hdr));
    let pb = bytes_of(payload);
    let mut reqs: [ffi::MPI_Request; 2] = unsafe { std::mem::zeroed() };
    let mut n: c_int = 0;
    for (bytes, tag) in [(hb, crate::wire::SLM_TAG_HEADER), (pb, crate::wire::SLM_TAG_PAYLOAD)] {
        if bytes.is_empty() {
            continue;
        }
        let count = count_of(bytes.len())?;
        unsafe {
            ffi::MPI_Isend(bytes.as_ptr() as *const _, count, ffi::RSMPI_UINT8_T, dest, tag as c_int, comm, &mut reqs[n as usize]);
        }
        n += 1;
    }
    let mut sent = || {
        let mut flag: c_int = 0;
        unsafe { ffi::MPI_Testall(n, reqs.as_mut_ptr(), &mut flag, ffi::RSMPI_STATUSES_IGNORE) };
        flag != 0
    };
    match poll_nospin(&mut sent, check) {
        // the receiver may have taken the message and answered between the two calls
        Err(_) if sent() => Ok(()),
        r => r,
    }
}

/// Poll `done` until it is true, sleeping between polls with a back-off from 20 us to
/// 0.5 ms and calling `check` between them (its error ends the wait).
fn poll_nospin<E>(done: &mut dyn FnMut() -> bool, check: &mut dyn FnMut() -> Result<(), E>) -> Result<(), TransportError<E>> {
    let mut nap = Duration::from_micros(20);
    let max = Duration::from_micros(500);
    while !done() {
        check().map_err(TransportError::Aborted)?;
        std::thread::sleep(nap);
        if nap < max {
            nap = nap * 3 / 2;
        }
    }
    Ok(())
}

/// Is a header from any rank of `comm` waiting to be received?
pub fn header_waiting(comm: ffi::MPI_Comm) -> bool {
    let mut flag: c_int = 0;
    let mut status: ffi::MPI_Status = unsafe { std::mem::zeroed() };
    unsafe { ffi::MPI_Iprobe(ffi::RSMPI_ANY_SOURCE, crate::wire::SLM_TAG_HEADER as c_int, comm, &mut flag, &mut status) };
    flag != 0
}

/// Wait (sleeping, not spinning) until a message with `tag` from `src` is there.
pub fn probe_nospin<E>(
    comm: ffi::MPI_Comm,
    src: i32,
    tag: i32,
    check: &mut dyn FnMut() -> Result<(), E>,
) -> Result<(), TransportError<E>> {
    probe_source(comm, src, tag, check).map(|_| ())
}

/// As probe_nospin, returning the rank the message comes from (for `src` = any source).
fn probe_source<E>(
    comm: ffi::MPI_Comm,
    src: i32,
    tag: i32,
    check: &mut dyn FnMut() -> Result<(), E>,
) -> Result<i32, TransportError<E>> {
    let mut source = 0;
    let mut there = || {
        let mut flag: c_int = 0;
        let mut status: ffi::MPI_Status = unsafe { std::mem::zeroed() };
        unsafe { ffi::MPI_Iprobe(src, tag, comm, &mut flag, &mut status) };
        source = status.MPI_SOURCE;
        flag != 0
    };
    poll_nospin(&mut there, check)?;
    Ok(source)
}

/// Receive one header from `src`.
pub fn recv_header<E>(
    comm: ffi::MPI_Comm,
    src: i32,
    check: &mut dyn FnMut() -> Result<(), E>,
) -> Result<slm_msg_header, TransportError<E>> {
    probe_nospin(comm, src, crate::wire::SLM_TAG_HEADER as i32, check)?;
    let mut hdr = slm_msg_header::default();
    let hb = bytes_of_mut(std::slice::from_mut(&mut hdr));
    unsafe {
        ffi::MPI_Recv(
            hb.as_mut_ptr() as *mut _,
            hb.len() as c_int,
            ffi::RSMPI_UINT8_T,
            src,
            crate::wire::SLM_TAG_HEADER as c_int,
            comm,
            ffi::RSMPI_STATUS_IGNORE,
        );
    }
    Ok(hdr)
}

/// Receive one header from whichever rank of the remote group sends first, with that rank.
/// Normal messages come from rank 0; any rank may send an ERROR before it goes down.
pub fn recv_header_any<E>(
    comm: ffi::MPI_Comm,
    check: &mut dyn FnMut() -> Result<(), E>,
) -> Result<(slm_msg_header, i32), TransportError<E>> {
    let src = probe_source(comm, unsafe { ffi::RSMPI_ANY_SOURCE }, crate::wire::SLM_TAG_HEADER as i32, check)?;
    recv_header(comm, src, check).map(|h| (h, src))
}

/// Receive the payload that `hdr` announces.
pub fn recv_payload<T: Record, E>(
    comm: ffi::MPI_Comm,
    src: i32,
    hdr: &slm_msg_header,
    check: &mut dyn FnMut() -> Result<(), E>,
) -> Result<Vec<T>, TransportError<E>> {
    let n = hdr.count.max(0) as usize;
    let mut out = vec![T::default(); n];
    if n > 0 {
        probe_nospin(comm, src, crate::wire::SLM_TAG_PAYLOAD as i32, check)?;
        let pb = bytes_of_mut(&mut out);
        let len = count_of(pb.len())?;
        unsafe {
            ffi::MPI_Recv(
                pb.as_mut_ptr() as *mut _,
                len,
                ffi::RSMPI_UINT8_T,
                src,
                crate::wire::SLM_TAG_PAYLOAD as c_int,
                comm,
                ffi::RSMPI_STATUS_IGNORE,
            );
        }
    }
    Ok(out)
}

/// A header with every field zero but kind, step and count.
pub fn header(kind: u32, step: i64) -> slm_msg_header {
    slm_msg_header {
        kind: kind as i32,
        step,
        ..Default::default()
    }
}

/// Broadcast bytes inside a program's own world with MPI_Ibcast + sleeping waits, so the
/// ranks that wait for rank 0 do not spin either.
pub fn bcast_nospin<T: Record>(comm: ffi::MPI_Comm, root: i32, buf: &mut [T]) {
    let b = bytes_of_mut(buf);
    let mut req: ffi::MPI_Request = unsafe { std::mem::zeroed() };
    unsafe {
        ffi::MPI_Ibcast(
            b.as_mut_ptr() as *mut _,
            b.len() as c_int,
            ffi::RSMPI_UINT8_T,
            root,
            comm,
            &mut req,
        );
    }
    wait_nospin(&mut req);
}

/// MPI_Wait without spinning.
pub fn wait_nospin(req: &mut ffi::MPI_Request) {
    let mut done = || {
        let mut flag: c_int = 0;
        unsafe { ffi::MPI_Test(req, &mut flag, ffi::RSMPI_STATUS_IGNORE) };
        flag != 0
    };
    let _ = poll_nospin::<()>(&mut done, &mut || Ok(()));
}
