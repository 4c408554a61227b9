//! The MPI underneath the Channel: sends, probes, receives and broadcasts of bytes that
//! never spin while waiting. Only `channel` puts messages through here.
//!
//! Open MPI's blocking receive busy-polls, so a program waiting for the other solver would
//! take a core the working one needs. Every wait here is `MPI_Iprobe` (or `MPI_Test`) +
//! sleep with a back-off from 20 us to 0.5 ms, and it calls a `check` closure between polls
//! so the caller can give up (a solver died, a deadline passed) instead of hanging.

use mpi::ffi;
use std::os::raw::c_int;
use std::time::Duration;

/// A plain-data record that may cross the wire as bytes.
///
/// # Safety
/// Implementors must be `#[repr(C)]` structs made by bindgen from `slm_couple.h` (or plain
/// integers), with no padding that matters and no pointers; any byte pattern is a value.
pub unsafe trait Record: Copy + Default {}
unsafe impl Record for u8 {}
unsafe impl Record for i64 {}
unsafe impl Record for crate::wire::slm_msg_header {}
// The payload records of the message table: in messages.rs, made by build.rs.

#[derive(Debug)]
pub enum TransportError<E> {
    /// The caller's check closure asked to stop waiting.
    Aborted(E),
    /// A message larger than MPI's int count can carry.
    TooLarge(usize),
    /// A message that does not fit the table: unknown kind, a record count its kind does not
    /// allow, or a payload whose size is not count records of its kind (the two programs
    /// were built from different versions of slm_couple.h).
    Protocol(String),
}

impl<E: std::fmt::Display> std::fmt::Display for TransportError<E> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            TransportError::Aborted(e) => write!(f, "{e}"),
            TransportError::TooLarge(n) => write!(f, "message of {n} bytes is larger than 2 GiB"),
            TransportError::Protocol(t) => write!(f, "protocol error: {t}"),
        }
    }
}

impl<E: std::fmt::Debug + std::fmt::Display> std::error::Error for TransportError<E> {}

pub(crate) fn bytes_of<T: Record>(s: &[T]) -> &[u8] {
    // SAFETY: Record types are plain data (see the trait's contract).
    unsafe { std::slice::from_raw_parts(s.as_ptr() as *const u8, std::mem::size_of_val(s)) }
}

pub(crate) fn bytes_of_mut<T: Record>(s: &mut [T]) -> &mut [u8] {
    // SAFETY: as above; any byte pattern is a valid value of these structs.
    unsafe { std::slice::from_raw_parts_mut(s.as_mut_ptr() as *mut u8, std::mem::size_of_val(s)) }
}

/// Records of type T from their bytes (a trailing partial record is dropped; the channel
/// checks sizes before it decodes).
pub(crate) fn records<T: Record>(bytes: &[u8]) -> Vec<T> {
    let n = bytes.len() / std::mem::size_of::<T>();
    let mut v = vec![T::default(); n];
    bytes_of_mut(&mut v).copy_from_slice(&bytes[..n * std::mem::size_of::<T>()]);
    v
}

fn count_of<E>(n: usize) -> Result<c_int, TransportError<E>> {
    c_int::try_from(n).map_err(|_| TransportError::TooLarge(n))
}

const TAG_HEADER: c_int = crate::wire::SLM_TAG_HEADER as c_int;
const TAG_PAYLOAD: c_int = crate::wire::SLM_TAG_PAYLOAD as c_int;

/// Send a header and, when `payload` is not empty, its payload (blocking MPI_Send).
pub(crate) fn send_frame<E>(comm: ffi::MPI_Comm, dest: i32, hdr: &crate::wire::slm_msg_header, payload: &[u8]) -> Result<(), TransportError<E>> {
    for (bytes, tag) in [(bytes_of(std::slice::from_ref(hdr)), TAG_HEADER), (payload, TAG_PAYLOAD)] {
        if bytes.is_empty() {
            continue;
        }
        let count = count_of(bytes.len())?;
        unsafe { ffi::MPI_Send(bytes.as_ptr() as *const _, count, ffi::RSMPI_UINT8_T, dest, tag, comm) };
    }
    Ok(())
}

/// As send_frame, but with non-blocking sends waited on without spinning, calling `check`
/// between polls: a blocking MPI_Send of a large payload waits for the receiver to post its
/// receive, and hangs for good when the receiver has died or stopped to report an error.
/// On `Aborted` the sends are left pending (the caller ends the run).
pub(crate) fn send_frame_checked<E>(
    comm: ffi::MPI_Comm,
    dest: i32,
    hdr: &crate::wire::slm_msg_header,
    payload: &[u8],
    check: &mut dyn FnMut() -> Result<(), E>,
) -> Result<(), TransportError<E>> {
    let mut reqs: [ffi::MPI_Request; 2] = unsafe { std::mem::zeroed() };
    let mut n: c_int = 0;
    for (bytes, tag) in [(bytes_of(std::slice::from_ref(hdr)), TAG_HEADER), (payload, TAG_PAYLOAD)] {
        if bytes.is_empty() {
            continue;
        }
        let count = count_of(bytes.len())?;
        unsafe {
            ffi::MPI_Isend(bytes.as_ptr() as *const _, count, ffi::RSMPI_UINT8_T, dest, tag, comm, &mut reqs[n as usize]);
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
pub(crate) fn header_waiting(comm: ffi::MPI_Comm) -> bool {
    let mut flag: c_int = 0;
    let mut status: ffi::MPI_Status = unsafe { std::mem::zeroed() };
    unsafe { ffi::MPI_Iprobe(ffi::RSMPI_ANY_SOURCE, TAG_HEADER, comm, &mut flag, &mut status) };
    flag != 0
}

/// Wait (sleeping, not spinning) until a message with the header tag (`payload` false) or
/// the payload tag from `src` (may be any source) is there: its source rank and its bytes.
pub(crate) fn probe<E>(comm: ffi::MPI_Comm, src: i32, payload: bool, check: &mut dyn FnMut() -> Result<(), E>) -> Result<(i32, usize), TransportError<E>> {
    let tag = if payload { TAG_PAYLOAD } else { TAG_HEADER };
    let mut found = (0, 0);
    let mut there = || {
        let mut flag: c_int = 0;
        let mut status: ffi::MPI_Status = unsafe { std::mem::zeroed() };
        unsafe { ffi::MPI_Iprobe(src, tag, comm, &mut flag, &mut status) };
        if flag != 0 {
            let mut n: c_int = 0;
            unsafe { ffi::MPI_Get_count(&status, ffi::RSMPI_UINT8_T, &mut n) };
            found = (status.MPI_SOURCE, n.max(0) as usize);
        }
        flag != 0
    };
    poll_nospin(&mut there, check)?;
    Ok(found)
}

/// Receive the `n` bytes of the message with the header tag (`payload` false) or payload
/// tag from `src`, which `probe` has seen.
pub(crate) fn recv_bytes(comm: ffi::MPI_Comm, src: i32, payload: bool, n: usize) -> Vec<u8> {
    let tag = if payload { TAG_PAYLOAD } else { TAG_HEADER };
    let mut out = vec![0u8; n];
    unsafe {
        ffi::MPI_Recv(out.as_mut_ptr() as *mut _, n as c_int, ffi::RSMPI_UINT8_T, src, tag, comm, ffi::RSMPI_STATUS_IGNORE);
    }
    out
}

/// Broadcast records inside a program's own world with MPI_Ibcast + sleeping waits, so the
/// ranks that wait for rank 0 do not spin either.
pub fn bcast_nospin<T: Record>(comm: ffi::MPI_Comm, root: i32, buf: &mut [T]) {
    let b = bytes_of_mut(buf);
    let mut req: ffi::MPI_Request = unsafe { std::mem::zeroed() };
    unsafe {
        ffi::MPI_Ibcast(b.as_mut_ptr() as *mut _, b.len() as c_int, ffi::RSMPI_UINT8_T, root, comm, &mut req);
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
