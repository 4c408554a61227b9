//! couplingProperties `endWhenSolid`: end the run once the track has solidified.
//!
//! A user sets endTime by guess: too short and stations of the track are still molten (the
//! track metrics leave them out), too long and the run pays for cooling it does not need.
//! With `endWhenSolid yes` the driver ends the run after the first coupling step that ends
//! after the scan path and in which no metal cell (alpha' > 0.5) reached the solidus;
//! endTime stays the latest end. slmFoam writes its fields at the stop, as at endTime.

use crate::env::Environment;
use crate::error::CaseError;
use crate::foamdict::FoamDict;
use serde::Serialize;
use std::path::Path;

/// What the stop compares against, read before anything is spawned.
#[derive(Debug, Clone, PartialEq)]
pub struct SolidEnd {
    /// K: the metal's solidus.
    pub solidus: f64,
    /// Where the solidus was read, "FILE: ENTRY".
    pub solidus_from: String,
    /// s: when the scan path ends (its last segment's end); 0 without a beam.
    pub scan_end: f64,
}

/// How a run ended early by `endWhenSolid` (summary.json `ended_solid`).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct EndedSolid {
    /// The coupling step after which the run ended (0-based), and its end time, s.
    pub step: i64,
    pub t: f64,
    /// K: that step's highest metal temperature, below the solidus.
    pub peak_metal_temperature: f64,
    pub solidus: f64,
    pub scan_end: f64,
    /// s: the controlDict's endTime, the latest the run would have ended.
    pub end_time: f64,
}

impl SolidEnd {
    /// The run may end after a step ending at `t1` whose highest metal temperature was `peak`.
    pub fn reached(&self, t1: f64, peak: f64) -> bool {
        // a step that ends within round-off of the path's end counts as after it
        t1 >= self.scan_end * (1.0 - 1e-9) && peak < self.solidus
    }

    /// Read from the CFD case `cfd` for couplingProperties `coupling` (only the error
    /// messages name it).
    pub fn read(env: &Environment, cfd: &Path, coupling: &Path) -> Result<SolidEnd, CaseError> {
        let slm_path = cfd.join("constant/slmProperties");
        if !slm_path.is_file() {
            return Err(CaseError::entry(
                coupling,
                "endWhenSolid",
                format!("yes needs the metal's solidus and the scan path, and {} does not exist", slm_path.display()),
            ));
        }
        let slm = FoamDict::open(env, &slm_path)?;
        // no beam (no laser dictionary, or physics.laser off): solid from the start is the end
        let beam = slm.sub_keywords("laser")?.is_some() && slm.switch("physics/laser")?.unwrap_or(true);
        let scan_end = if beam { scan_end(&slm)? } else { 0.0 };
        let (solidus, solidus_from) = solidus(env, cfd, &slm)?.ok_or_else(|| {
            CaseError::entry(
                coupling,
                "endWhenSolid",
                format!(
                    "yes needs the metal's solidus: {}/constant/materialProperties <metal>/solidus (slmProperties `metal`) or slmProperties flow/Tsolidus",
                    cfd.display()
                ),
            )
        })?;
        Ok(SolidEnd { solidus, solidus_from, scan_end })
    }
}

/// The material's solidus (materialProperties `<metal>/solidus`, the one the track metrics
/// read), else the flow's `Tsolidus`; with where it was read.
fn solidus(env: &Environment, cfd: &Path, slm: &FoamDict) -> Result<Option<(f64, String)>, CaseError> {
    let mat = cfd.join("constant/materialProperties");
    if let (Some(metal), true) = (slm.value("metal")?, mat.is_file()) {
        let entry = format!("{metal}/solidus");
        if let Some(t) = FoamDict::open(env, &mat)?.scalar(&entry, "a temperature in K")? {
            return positive(t, &mat, &entry).map(|t| Some((t, format!("{}: {entry}", mat.display()))));
        }
    }
    match slm.scalar("flow/Tsolidus", "a temperature in K")? {
        Some(t) => positive(t, &slm.path, "flow/Tsolidus").map(|t| Some((t, format!("{}: flow/Tsolidus", slm.path.display())))),
        None => Ok(None),
    }
}

fn positive(t: f64, file: &Path, entry: &str) -> Result<f64, CaseError> {
    if t > 0.0 && t.is_finite() {
        Ok(t)
    } else {
        Err(CaseError::entry(file, entry, format!("{t}: expected a temperature in K above 0")))
    }
}

/// When slmFoam's scanPath (of-solver/.../laser/scanPath.H) ends: `line` at startTime +
/// length / speed; `tracks` after nTracks tracks with jumpTime between them; `table` at its
/// last time.
fn scan_end(slm: &FoamDict) -> Result<f64, CaseError> {
    let file = &slm.path;
    let kind = slm
        .value("laser/path/type")?
        .ok_or_else(|| CaseError::entry(file, "laser/path/type", "missing; endWhenSolid yes needs the scan path (line, tracks or table)"))?;
    let need = |entry: &str, what: &str| -> Result<f64, CaseError> {
        slm.scalar(entry, what)?.ok_or_else(|| CaseError::entry(file, entry, format!("missing; expected {what}")))
    };
    let point = |entry: &str| -> Result<[f64; 2], CaseError> {
        let v = slm.value(entry)?.ok_or_else(|| CaseError::entry(file, entry, "missing; expected a point (x y) in m"))?;
        let n: Vec<f64> = v.replace(['(', ')'], " ").split_whitespace().filter_map(|x| x.parse().ok()).collect();
        match n[..] {
            [x, y] => Ok([x, y]),
            _ => Err(CaseError::entry(file, entry, format!("'{v}': expected a point (x y) in m"))),
        }
    };
    let t0 = slm.scalar("laser/path/startTime", "the path's start time in s")?.unwrap_or(0.0);
    match kind.as_str() {
        "line" | "tracks" => {
            let (a, b) = (point("laser/path/start")?, point("laser/path/end")?);
            let speed = need("laser/path/speed", "the scan speed in m/s (> 0)")?;
            if !(speed > 0.0) {
                return Err(CaseError::entry(file, "laser/path/speed", format!("{speed}: expected the scan speed in m/s (> 0)")));
            }
            let each = (b[0] - a[0]).hypot(b[1] - a[1]) / speed;
            if kind == "line" {
                return Ok(t0 + each);
            }
            let n = slm.integer("laser/path/nTracks", "a whole number of tracks (>= 1)")?.unwrap_or(1).max(1);
            let jump = slm.scalar("laser/path/jumpTime", "the time between tracks in s")?.unwrap_or(0.0);
            Ok(t0 + n as f64 * each + (n - 1) as f64 * jump)
        }
        "table" => {
            let v = slm.value("laser/path/points")?.ok_or_else(|| CaseError::entry(file, "laser/path/points", "missing; expected ((t x y) ...)"))?;
            table_end(&v).ok_or_else(|| CaseError::entry(file, "laser/path/points", format!("'{v}': expected ((t x y) ...)")))
        }
        other => Err(CaseError::entry(file, "laser/path/type", format!("'{other}': expected line, tracks or table"))),
    }
}

/// The last time of a table path "((t x y) ...)".
fn table_end(points: &str) -> Option<f64> {
    let n: Vec<f64> = points.replace(['(', ')'], " ").split_whitespace().map(|x| x.parse().ok()).collect::<Option<_>>()?;
    if n.is_empty() || n.len() % 3 != 0 {
        return None;
    }
    n.chunks(3).map(|c| c[0]).reduce(f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn slm_dict(dir: &Path, path: &str) -> FoamDict<'static> {
        let env: &'static Environment = Box::leak(Box::new(Environment::discover()));
        let file = dir.join("slmProperties");
        std::fs::write(
            &file,
            format!("FoamFile {{ version 2.0; format ascii; class dictionary; object slmProperties; }}\nlaser {{ power 100; path {path} }}\n"),
        )
        .unwrap();
        FoamDict::open(env, &file).unwrap()
    }

    #[test]
    fn the_scan_ends_where_slmfoams_path_ends() {
        let dir = tempfile::tempdir().unwrap();
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs().max(1e-30);
        // 0.15 mm at 0.6 m/s, from 1e-5 s
        let d = slm_dict(dir.path(), "{ type line; start (1e-4 0); end (2.5e-4 0); speed 0.6; startTime 1e-5; }");
        assert!(close(scan_end(&d).unwrap(), 1e-5 + 2.5e-4));
        // three 0.2 mm tracks at 0.6 m/s and two jumps of 1e-5 s (multiTrack's form)
        let d = slm_dict(dir.path(), "{ type tracks; start (1e-4 1e-4); end (3e-4 1e-4); speed 0.6; hatch 1.4e-4; nTracks 3; jumpTime 1e-5; }");
        assert!(close(scan_end(&d).unwrap(), 3.0 * 2e-4 / 0.6 + 2e-5));
        let d = slm_dict(dir.path(), "{ type table; points ((0 1e-4 0) (2e-4 2e-4 0) (5e-4 2e-4 1e-4)); }");
        assert!(close(scan_end(&d).unwrap(), 5e-4));
        // no speed: named
        let d = slm_dict(dir.path(), "{ type line; start (1e-4 0); end (2.5e-4 0); }");
        let e = scan_end(&d).unwrap_err().to_string();
        assert!(e.contains("laser/path/speed") && e.contains("slmProperties"), "{e}");
    }

    #[test]
    fn without_a_beam_the_end_is_the_first_solid_step_and_the_solidus_is_named() {
        let env = Environment::discover();
        let dir = tempfile::tempdir().unwrap();
        let cfd = dir.path();
        std::fs::create_dir_all(cfd.join("constant")).unwrap();
        let head = "FoamFile { version 2.0; format ascii; class dictionary; object slmProperties; }\n";
        let write = |body: &str| std::fs::write(cfd.join("constant/slmProperties"), format!("{head}{body}")).unwrap();
        let coupling = cfd.join("constant/couplingProperties");
        // physics.laser off: a path that could not be read does not matter
        write("physics { laser off; }\nlaser { path { type spiral; } }\nflow { Tsolidus 1878; }\n");
        let s = SolidEnd::read(&env, cfd, &coupling).unwrap();
        assert_eq!((s.solidus, s.scan_end), (1878.0, 0.0));
        assert!(s.solidus_from.ends_with("slmProperties: flow/Tsolidus"), "{}", s.solidus_from);
        // the beam on: the path is read, and its type named when unknown
        write("laser { path { type spiral; } }\nflow { Tsolidus 1878; }\n");
        let e = SolidEnd::read(&env, cfd, &coupling).unwrap_err().to_string();
        assert!(e.contains("laser/path/type") && e.contains("spiral"), "{e}");
        // no solidus anywhere: the entry that asked for it is named
        write("physics { laser off; }\n");
        let e = SolidEnd::read(&env, cfd, &coupling).unwrap_err().to_string();
        assert!(e.contains("couplingProperties") && e.contains("endWhenSolid") && e.contains("solidus"), "{e}");
    }

    #[test]
    fn the_run_ends_only_after_the_path_and_below_the_solidus() {
        let s = SolidEnd { solidus: 1878.0, solidus_from: String::new(), scan_end: 2.5e-4 };
        assert!(!s.reached(2.0e-4, 1000.0), "cold before the beam leaves: not the end");
        assert!(!s.reached(3.0e-4, 1878.0), "at the solidus is not solid");
        assert!(s.reached(3.0e-4, 1877.9));
        assert!(s.reached(2.5e-4 * (1.0 - 1e-12), 1000.0), "the step ending at the path's end, within round-off");
        assert_eq!(table_end("((0 1 2) (3 4 5))"), Some(3.0));
        assert_eq!(table_end("((0 1 2) (3 4))"), None);
    }
}
