//! What validations and benchmarks share, and all they import besides the driver's own
//! modules: a scratch copy of a tutorial case, a run of `slm-couple run` on it as a separate
//! process (the user's own code path) and its summary, the `Figure` a validation prints;
//! in the submodules, case edits and slmFoam runs (`foam`), fields (`fields`), log lines
//! (`logs`), special functions (`math`), slm-dem probes (`slm_dem`), a long run's progress
//! lines (`progress`), and the case builders more than one validation or benchmark uses
//! (`cases`).

pub mod cases;
pub mod fields;
pub mod foam;
pub mod logs;
pub mod math;
pub mod params;
pub mod progress;
pub mod slm_dem;

use crate::error::Failure;
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

/// The repository's tutorials/ folder.
pub fn tutorials() -> Result<PathBuf, Failure> {
    let env = crate::env::Environment::discover();
    env.repo
        .map(|r| r.join("tutorials"))
        .filter(|t| t.is_dir())
        .ok_or_else(|| Failure::Environment("cannot find the tutorials/ folder (set SLM_COUPLE_HOME to the repository)".into()))
}

use crate::preprocess::copy_dir as copy_tree;

/// A scratch copy of tutorials/<rel>, removed when dropped unless SLM_KEEP_SCRATCH is set.
pub struct Scratch {
    pub dir: tempfile::TempDir,
    pub case: PathBuf,
}

impl Scratch {
    pub fn of(rel: &str) -> Result<Scratch, Failure> {
        let src = tutorials()?.join(rel);
        let dir = tempfile::Builder::new().prefix("slm-couple-").tempdir()?;
        let case = dir.path().join(Path::new(rel).file_name().unwrap());
        copy_tree(&src, &case)?;
        Ok(Scratch { dir, case })
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        if std::env::var_os("SLM_KEEP_SCRATCH").is_some() {
            let p = self.dir.path().to_path_buf();
            eprintln!("slm-couple: kept {}", p.display());
            std::mem::forget(std::mem::replace(&mut self.dir, tempfile::tempdir().unwrap()));
        }
    }
}

/// Run `slm-couple run case args...`; returns (summary.json, wall seconds).
pub fn run_case(case: &Path, args: &[&str]) -> Result<(Value, f64), Failure> {
    let exe = std::env::current_exe()?;
    let t0 = Instant::now();
    let end = progress::end_time(&case.join("CFD")).or_else(|| progress::end_time(case));
    let progress = progress::Progress::follow(format!("slm-couple run {}", case.display()), case.join("log.slmFoam"), end);
    let out = crate::children::output(Command::new(exe).arg("run").arg(case).args(args).arg("--quiet"));
    drop(progress);
    let out = out?;
    let wall = t0.elapsed().as_secs_f64();
    if !out.status.success() {
        return Err(Failure::program("slm-couple run", case, out.status, String::from_utf8_lossy(&out.stderr)));
    }
    let file = case.join("summary.json");
    let v: Value = serde_json::from_str(&std::fs::read_to_string(&file)?).map_err(|e| Failure::output(&file, e.to_string()))?;
    Ok((v, wall))
}

/// One validation figure, printed as the line README.md's "Validation and benchmarks" shows.
pub struct Figure {
    pub name: String,
    pub metric: String,
    pub value: f64,
    pub reference: f64,
    /// Relative error in %, or an absolute error when the reference is 0 (then in its unit).
    pub tolerance_pct: f64,
    pub wall: f64,
}

impl Figure {
    pub fn error_pct(&self) -> f64 {
        if self.reference == 0.0 {
            (self.value - self.reference).abs()
        } else {
            100.0 * (self.value - self.reference).abs() / self.reference.abs()
        }
    }

    /// A figure without a reference (a parameter set outside every reference's range):
    /// its value is printed with `reference=none` and it neither passes nor fails.
    pub fn no_reference(&self) -> bool {
        self.reference.is_nan()
    }

    pub fn pass(&self) -> bool {
        self.no_reference() || (self.value.is_finite() && self.error_pct() <= self.tolerance_pct)
    }

    pub fn line(&self) -> String {
        if self.no_reference() {
            return format!("{} {} value={:.6e} reference=none wall={:.2}s NO-REFERENCE", self.name, self.metric, self.value, self.wall);
        }
        format!(
            "{} {} value={:.6e} reference={:.6e} error={:.3}% tolerance={}% wall={:.2}s {}",
            self.name,
            self.metric,
            self.value,
            self.reference,
            self.error_pct(),
            self.tolerance_pct,
            self.wall,
            if self.pass() { "PASS" } else { "FAIL" }
        )
    }
}
