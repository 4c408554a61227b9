//! Progress of a long solver run inside a validation or benchmark: a thread that reads the
//! run's log every minute and prints, on stderr, how far the simulated time has come and an
//! estimate of the wall time left. Without it a validation of an hour prints nothing until
//! its end. Short runs print nothing: the first line comes after `FIRST`.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

const FIRST: Duration = Duration::from_secs(60);
const EVERY: Duration = Duration::from_secs(60);

/// Prints progress until dropped.
pub struct Progress {
    done: Arc<AtomicBool>,
    thread: Option<std::thread::JoinHandle<()>>,
}

impl Progress {
    /// Follows `log` (slmFoam's, rank 0) of a run that ends at `end_time` (s, the case's
    /// controlDict); `what` names the run in the lines.
    pub fn follow(what: String, log: PathBuf, end_time: Option<f64>) -> Progress {
        let done = Arc::new(AtomicBool::new(false));
        let flag = done.clone();
        let thread = std::thread::spawn(move || {
            let t0 = Instant::now();
            let mut next = FIRST;
            loop {
                // Drop unparks the thread, so the run's end is not held up by a sleep;
                // park_timeout may also return early for no reason, hence the re-check
                std::thread::park_timeout(next.saturating_sub(t0.elapsed()));
                if flag.load(Ordering::SeqCst) {
                    break;
                }
                if t0.elapsed() < next {
                    continue;
                }
                next += EVERY;
                if let Some(t) = last_time(&log) {
                    eprintln!("{}", line(&what, t, end_time, t0.elapsed().as_secs_f64(), &log));
                }
            }
        });
        Progress { done, thread: Some(thread) }
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.done.store(true, Ordering::SeqCst);
        if let Some(t) = self.thread.take() {
            t.thread().unpark();
            t.join().ok();
        }
    }
}

/// The end time of a case: `endTime` of its system/controlDict, read as written (a plain
/// number; None if it is an expression or missing, and the lines then give no fraction).
pub fn end_time(case: &Path) -> Option<f64> {
    let text = std::fs::read_to_string(case.join("system/controlDict")).ok()?;
    text.lines().find_map(|l| l.trim().strip_prefix("endTime")?.trim().strip_suffix(';')?.trim().parse::<f64>().ok())
}

/// The simulated time of the last "Time = " line of an OpenFOAM log (only its tail is read).
fn last_time(log: &Path) -> Option<f64> {
    use std::io::{Read, Seek, SeekFrom};
    let mut f = std::fs::File::open(log).ok()?;
    let len = f.metadata().ok()?.len();
    f.seek(SeekFrom::Start(len.saturating_sub(64 * 1024))).ok()?;
    let mut buf = Vec::new();
    f.read_to_end(&mut buf).ok()?;
    String::from_utf8_lossy(&buf).lines().rev().find_map(|l| l.strip_prefix("Time = ")?.trim().parse::<f64>().ok())
}

fn line(what: &str, t: f64, end: Option<f64>, wall: f64, log: &Path) -> String {
    let minutes = |s: f64| format!("{:.1} min", s / 60.0);
    match end.filter(|e| *e > 0.0) {
        Some(e) => {
            let f = (t / e).clamp(0.0, 1.0);
            // at the rate so far; the rate changes as the pool grows, so this is a guide
            let left = if f > 0.0 { format!(", about {} left", minutes(wall * (1.0 - f) / f)) } else { String::new() };
            format!("slm-couple: {what}: t = {t:.4e} of {e:.4e} s ({:.0} %), {} so far{left} ({})", 100.0 * f, minutes(wall), log.display())
        }
        None => format!("slm-couple: {what}: t = {t:.4e} s, {} so far ({})", minutes(wall), log.display()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_line_says_the_fraction_and_the_time_left_at_the_rate_so_far() {
        let l = line("slmFoam", 2.5e-4, Some(1e-3), 600.0, Path::new("/x/log.slmFoam"));
        assert!(l.contains("(25 %)"), "{l}");
        assert!(l.contains("10.0 min so far"), "{l}");
        assert!(l.contains("about 30.0 min left"), "{l}");
        let l = line("slmFoam", 2.5e-4, None, 60.0, Path::new("/x/log.slmFoam"));
        assert!(!l.contains('%') && l.contains("1.0 min so far"), "{l}");
    }

    #[test]
    fn dropping_it_ends_the_thread_at_once() {
        let d = tempfile::tempdir().unwrap();
        let p = Progress::follow("x".into(), d.path().join("log"), None);
        std::thread::sleep(Duration::from_millis(20));
        let t0 = Instant::now();
        drop(p);
        // without the unpark the thread would sleep on to its first line, FIRST (60 s)
        assert!(t0.elapsed() < Duration::from_secs(5), "{:?}", t0.elapsed());
    }

    #[test]
    fn the_last_time_and_the_end_time_are_read_from_the_files() {
        let d = tempfile::tempdir().unwrap();
        std::fs::write(d.path().join("log"), "Time = 1e-06\n\nfoo\nTime = 2.5e-06\nbar\n").unwrap();
        assert_eq!(last_time(&d.path().join("log")), Some(2.5e-6));
        assert_eq!(last_time(&d.path().join("none")), None);
        std::fs::create_dir(d.path().join("system")).unwrap();
        std::fs::write(d.path().join("system/controlDict"), "startTime 0;\nendTimeX 3;\nendTime   6.25e-4;\n").unwrap();
        assert_eq!(end_time(d.path()), Some(6.25e-4));
    }
}
