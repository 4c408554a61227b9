//! Results belong to whoever wrote them: a run never overwrites what it did not write.
//!
//! Everything the driver (or a solver it started) creates in a case is recorded in
//! `case/.slm-couple/manifest.json`. Before a run, outputs already in the case are looked
//! for; outputs not in the manifest stop the run, outputs of an earlier run need --overwrite.

use crate::case::Case;
use crate::error::CaseError;
use serde::{Deserialize, Serialize};
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

#[derive(Debug, Default, Serialize, Deserialize)]
pub struct Manifest {
    /// Paths relative to the case root.
    pub written: BTreeSet<String>,
    #[serde(skip)]
    file: PathBuf,
}

impl Manifest {
    pub fn load(root: &Path) -> Manifest {
        let file = root.join(".slm-couple/manifest.json");
        let mut m: Manifest = std::fs::read_to_string(&file).ok().and_then(|s| serde_json::from_str(&s).ok()).unwrap_or_default();
        m.file = file;
        m
    }

    pub fn record(&mut self, rel: impl Into<String>) -> std::io::Result<()> {
        if self.written.insert(rel.into()) {
            self.save()?;
        }
        Ok(())
    }

    pub fn save(&self) -> std::io::Result<()> {
        std::fs::create_dir_all(self.file.parent().unwrap())?;
        let tmp = self.file.with_extension("json.tmp");
        std::fs::write(&tmp, serde_json::to_string_pretty(self).unwrap())?;
        std::fs::rename(tmp, &self.file)
    }
}

fn is_time_name(name: &str) -> Option<f64> {
    name.parse::<f64>().ok().filter(|v| v.is_finite())
}

/// The pictures a run draws into case/pictures/.
pub const RUN_PICTURES: &[&str] = &["particle_paths.png", "surface_height.png", "track_top_view.png", "track_profile.png", "particle_classes.png"];

/// Outputs a run would write that are already in the case, relative to its root.
pub fn existing_outputs(case: &Case) -> Vec<String> {
    let mut out = Vec::new();
    if let Ok(rd) = std::fs::read_dir(&case.cfd) {
        for e in rd.flatten() {
            let name = e.file_name().to_string_lossy().to_string();
            let is_output = match is_time_name(&name) {
                Some(t) => (t - case.start_time).abs() > 1e-12 * case.end_time.abs().max(1e-30),
                None => name.starts_with("processor") || name == "postProcessing" || name == "VTK",
            };
            if is_output && e.path().is_dir() {
                out.push(format!("CFD/{name}"));
            }
        }
    }
    if let Ok(rd) = std::fs::read_dir(&case.root) {
        for e in rd.flatten() {
            let name = e.file_name().to_string_lossy().to_string();
            if name.starts_with("log.") || name == "summary.json" || name == "particles.csv" || name == "paraview" {
                out.push(name);
            }
        }
    }
    // pictures/ is shared with `slm-couple powder`: only the run's own pictures count.
    for p in RUN_PICTURES {
        if case.root.join("pictures").join(p).exists() {
            out.push(format!("pictures/{p}"));
        }
    }
    if case.root.join("checkpoints").exists() {
        out.push("checkpoints".into());
    }
    if case.dem_dir.join("post").exists() {
        out.push("DEM/post".into());
    }
    // LIGGGHTS writes its log next to the script (log.<script>).
    if let Ok(rd) = std::fs::read_dir(&case.dem_dir) {
        for e in rd.flatten() {
            let name = e.file_name().to_string_lossy().to_string();
            if name.starts_with("log.") {
                out.push(format!("DEM/{name}"));
            }
        }
    }
    out.sort();
    out
}

/// Check the case may be written to; with `overwrite`, remove what an earlier run wrote;
/// `continuing` (run --restart): the earlier run's results are those of the run being
/// continued, and stay.
pub fn prepare(case: &Case, overwrite: bool, continuing: bool) -> Result<Manifest, CaseError> {
    let manifest = Manifest::load(&case.root);
    let existing = existing_outputs(case);
    let foreign: Vec<&String> = existing.iter().filter(|p| !manifest.written.contains(*p)).collect();
    if !foreign.is_empty() {
        return Err(CaseError::Results(format!(
            "{}: these results were not written by slm-couple and would be overwritten: {}; move them away or run a copy of the case",
            case.root.display(),
            foreign.iter().map(|s| s.as_str()).collect::<Vec<_>>().join(", ")
        )));
    }
    if continuing {
        return Ok(manifest);
    }
    if !existing.is_empty() && !overwrite {
        return Err(CaseError::Results(format!(
            "{}: has results of an earlier run ({}); pass --overwrite to replace them",
            case.root.display(),
            existing.join(", ")
        )));
    }
    if overwrite {
        for rel in &manifest.written {
            let p = case.root.join(rel);
            if p.is_dir() {
                std::fs::remove_dir_all(&p).ok();
            } else if p.exists() {
                std::fs::remove_file(&p).ok();
            }
        }
        let mut m = Manifest::load(&case.root);
        m.written.clear();
        m.save().map_err(|e| CaseError::Results(format!("cannot write the manifest: {e}")))?;
        return Ok(m);
    }
    Ok(manifest)
}
