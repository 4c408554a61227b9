//! Child processes of the commands that run other programs to their end (`bench`,
//! `validate`, `study`, `powder`): a SIGTERM sent to the parent alone (`kill PID`, a scheduler that
//! signals the job's first process) is passed on to every child under way, so none is left
//! running; the parent waits for them and ends with exit code 5.
//!
//! SIGINT is recorded but not passed on: Ctrl-C in a terminal reaches the whole foreground
//! process group, children included, and a second SIGINT would end a child `slm-couple run`
//! at once instead of after its coupling step. A second signal of either kind ends the
//! command at once (after passing a SIGTERM on).

use crate::error::Failure;
use std::process::{Child, Command, ExitStatus, Output};
use std::sync::atomic::{AtomicI32, Ordering};

/// The pids of the children under way (0: a free slot). `study --jobs N` runs N at once.
const SLOTS: usize = 64;
static CHILDREN: [AtomicI32; SLOTS] = [const { AtomicI32::new(0) }; SLOTS];
/// The signal that asked the command to stop, 0 if none.
static STOP: AtomicI32 = AtomicI32::new(0);

extern "C" fn on_signal(sig: libc::c_int) {
    let earlier = STOP.swap(sig, Ordering::SeqCst);
    if sig == libc::SIGTERM {
        // kill(2) is async-signal-safe; the slots are plain atomics
        for slot in CHILDREN.iter() {
            let pid = slot.load(Ordering::SeqCst);
            if pid > 0 {
                unsafe { libc::kill(pid, libc::SIGTERM) };
            }
        }
    }
    if earlier != 0 {
        // a second signal ends the command at once, as it ends `slm-couple run`
        unsafe {
            libc::signal(sig, libc::SIG_DFL);
            libc::raise(sig);
        }
    }
}

/// Install the handlers (once, at the start of a command that runs children).
pub fn forward_stop_signals() {
    on_stop_signals(on_signal, libc::SA_RESTART);
}

/// `handler` for SIGTERM and SIGINT, with sigaction `flags` (the run's handler adds
/// SA_RESETHAND; this one re-raises itself on a second signal).
pub fn on_stop_signals(handler: extern "C" fn(libc::c_int), flags: libc::c_int) {
    for sig in [libc::SIGTERM, libc::SIGINT] {
        unsafe {
            let mut sa: libc::sigaction = std::mem::zeroed();
            sa.sa_sigaction = handler as usize;
            sa.sa_flags = flags;
            libc::sigemptyset(&mut sa.sa_mask);
            libc::sigaction(sig, &sa, std::ptr::null_mut());
        }
    }
}

fn signal_name(sig: i32) -> &'static str {
    if sig == libc::SIGINT {
        "SIGINT"
    } else {
        "SIGTERM"
    }
}

/// The stop, if a signal asked for one: checked before each child and after it.
pub fn check_stop(what: &str) -> Result<(), Failure> {
    match STOP.load(Ordering::SeqCst) {
        0 => Ok(()),
        sig => Err(Failure::Interrupted { signal: signal_name(sig).into(), what: what.into() }),
    }
}

/// A child in a slot for as long as it runs (for a child read while it runs; `output` and
/// `status` hold one themselves).
pub struct Registered {
    slot: usize,
}

impl Registered {
    pub fn new(child: &Child) -> Self {
        let pid = child.id() as i32;
        loop {
            for (i, s) in CHILDREN.iter().enumerate() {
                if s.compare_exchange(0, pid, Ordering::SeqCst, Ordering::SeqCst).is_ok() {
                    // a SIGTERM that came between the spawn and here found no pid to pass on
                    if STOP.load(Ordering::SeqCst) == libc::SIGTERM {
                        unsafe { libc::kill(pid, libc::SIGTERM) };
                    }
                    return Registered { slot: i };
                }
            }
            std::thread::sleep(std::time::Duration::from_millis(10));
        }
    }
}

impl Drop for Registered {
    fn drop(&mut self) {
        CHILDREN[self.slot].store(0, Ordering::SeqCst);
    }
}

fn program(cmd: &Command) -> String {
    std::path::Path::new(cmd.get_program()).file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_default()
}

/// `cmd.output()`, its child in the registry; Err(Interrupted) if a signal stopped it.
pub fn output(cmd: &mut Command) -> Result<Output, Failure> {
    let what = program(cmd);
    check_stop(&what)?;
    // as Command::output: no stdin, stdout and stderr captured
    cmd.stdin(std::process::Stdio::null()).stdout(std::process::Stdio::piped()).stderr(std::process::Stdio::piped());
    let child = cmd.spawn()?;
    let reg = Registered::new(&child);
    let out = child.wait_with_output()?;
    drop(reg);
    check_stop(&what)?;
    Ok(out)
}

/// `cmd.status()`, its child in the registry; Err(Interrupted) if a signal stopped it.
pub fn status(cmd: &mut Command) -> Result<ExitStatus, Failure> {
    let what = program(cmd);
    check_stop(&what)?;
    let mut child = cmd.spawn()?;
    let reg = Registered::new(&child);
    let st = child.wait()?;
    drop(reg);
    check_stop(&what)?;
    Ok(st)
}
