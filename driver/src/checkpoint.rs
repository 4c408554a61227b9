//! Coupled checkpoints: `case/checkpoints/<steps>/` holds, after `steps` coupling steps,
//!
//!   CFD/<time>/ (and CFD/processorN/<time>/)   slmFoam's time directory, copied after its
//!                                              CHECKPOINT answer (all ranks wrote it)
//!   DEM/restart.dem                            LIGGGHTS's write_restart (slm-dem's answer)
//!   state.json                                 the driver's state: step count, time, the
//!                                              particle ids, the melt events so far and
//!                                              the summary so far (steps[] included)
//!   complete                                   written last
//!
//! Everything is written into `checkpoints/.tmp-<steps>/`, fsync'd, `complete` last, and
//! then renamed: a checkpoint cut short (the run killed while writing) is a `.tmp-` folder
//! or has no `complete`, and is never taken; the previous one is. The last two are kept.

use crate::case::Case;
use crate::error::Failure;
use serde::{Deserialize, Serialize};
use std::fs::{self, File};
use std::io::Write;
use std::path::{Path, PathBuf};

/// Complete checkpoints kept; an older one is removed once a newer one is complete.
pub const KEEP: usize = 2;

/// The folder of a case's checkpoints.
pub fn dir(case_root: &Path) -> PathBuf {
    case_root.join("checkpoints")
}

/// One particle deleted by melting, as the driver passed it to the DEM.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct MeltRecord {
    pub step: i64,
    pub id: i64,
    pub volume: f64,
    pub temperature: f64,
    pub x: [f64; 3],
}

/// The hydrodynamic load of one particle as the DEM got it at the last step (a LIGGGHTS
/// restart does not hold it; the continued run sends it before its first ADVANCE).
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
pub struct LoadRecord {
    pub id: i64,
    pub force: [f64; 3],
    pub torque: [f64; 3],
    /// The implicit drag's coefficients and target velocities (docs/coupling.md); absent in
    /// checkpoints written before the implicit drag, where they were zero.
    #[serde(default)]
    pub drag_coefficient: f64,
    #[serde(default)]
    pub drag_velocity: [f64; 3],
    #[serde(default)]
    pub spin_drag_coefficient: f64,
    #[serde(default)]
    pub drag_spin: [f64; 3],
}

impl LoadRecord {
    pub fn of(f: &slm_ffi::wire::slm_particle_force) -> LoadRecord {
        LoadRecord {
            id: f.id,
            force: f.force,
            torque: f.torque,
            drag_coefficient: f.drag_coefficient,
            drag_velocity: f.drag_velocity,
            spin_drag_coefficient: f.spin_drag_coefficient,
            drag_spin: f.drag_spin,
        }
    }

    pub fn to_wire(&self) -> slm_ffi::wire::slm_particle_force {
        slm_ffi::wire::slm_particle_force {
            id: self.id,
            force: self.force,
            torque: self.torque,
            drag_coefficient: self.drag_coefficient,
            drag_velocity: self.drag_velocity,
            spin_drag_coefficient: self.spin_drag_coefficient,
            drag_spin: self.drag_spin,
            ..Default::default()
        }
    }
}

/// The driver's part of a checkpoint (state.json). A field added later must be optional
/// (`#[serde(default)]` in SavedState), so that older checkpoints still read.
#[derive(Debug, Serialize)]
pub struct DriverState<'a> {
    /// Coupling steps completed; the restart continues with this step index.
    pub steps_completed: i64,
    /// Simulated time at the end of the last completed step, s.
    pub t_completed: f64,
    /// The coupling interval the next step would take, s (fixed today; the place for an
    /// adaptive one).
    pub coupling_interval: f64,
    /// slmFoam's time directory of the checkpoint (under CFD/ or CFD/processorN/).
    pub cfd_time: &'a str,
    /// The LIGGGHTS ids of the particles at the end of the last step (melted ones removed).
    pub particle_ids: Vec<i64>,
    /// Their loads, as the DEM applies them from the next DEM step on.
    pub loads: Vec<LoadRecord>,
    pub melt_events: &'a [MeltRecord],
    /// The summary so far, as summary.json would have it.
    pub summary: &'a crate::summary::Summary,
}

/// state.json as a continued run reads it.
#[derive(Debug, Deserialize)]
pub struct SavedState {
    pub steps_completed: i64,
    pub t_completed: f64,
    #[serde(default)]
    pub coupling_interval: Option<f64>,
    pub cfd_time: String,
    pub particle_ids: Vec<i64>,
    pub loads: Vec<LoadRecord>,
    pub melt_events: Vec<MeltRecord>,
    pub summary: crate::summary::SavedSummary,
}

impl SavedState {
    pub fn read(dir: &Path) -> Result<SavedState, Failure> {
        let file = dir.join("state.json");
        let text =
            fs::read_to_string(&file).map_err(|e| Failure::from(crate::error::CaseError::File { file: file.clone(), message: format!("cannot read: {e}") }))?;
        serde_json::from_str(&text).map_err(|e| {
            crate::error::CaseError::File {
                file,
                message: format!(
                    "not the driver state of a checkpoint: {e} (expected steps_completed, t_completed, cfd_time, particle_ids, loads, melt_events, summary)"
                ),
            }
            .into()
        })
    }
}

/// Complete checkpoints of a case as (steps, folder), oldest first.
pub fn complete(case_root: &Path) -> Vec<(i64, PathBuf)> {
    let mut out: Vec<(i64, PathBuf)> = fs::read_dir(dir(case_root))
        .into_iter()
        .flatten()
        .flatten()
        .filter_map(|e| {
            let steps = e.file_name().to_str()?.parse::<i64>().ok()?;
            e.path().join("complete").is_file().then(|| (steps, e.path()))
        })
        .collect();
    out.sort();
    out
}

/// The newest complete checkpoint, if any.
pub fn latest(case_root: &Path) -> Option<(i64, PathBuf)> {
    complete(case_root).pop()
}

/// A folder being written: `checkpoints/.tmp-<steps>/` (an older one of that name is a
/// checkpoint that was cut short and is removed).
pub struct Pending {
    pub steps: i64,
    pub tmp: PathBuf,
    root: PathBuf,
}

impl Pending {
    pub fn begin(case_root: &Path, steps: i64) -> Result<Pending, Failure> {
        let root = dir(case_root);
        let tmp = root.join(format!(".tmp-{steps}"));
        if tmp.exists() {
            fs::remove_dir_all(&tmp).map_err(|e| Failure::output(&tmp, format!("cannot remove a checkpoint cut short: {e}")))?;
        }
        fs::create_dir_all(tmp.join("DEM")).map_err(|e| Failure::output(&tmp, format!("cannot create it: {e}")))?;
        fs::create_dir_all(tmp.join("CFD")).map_err(|e| Failure::output(&tmp, format!("cannot create it: {e}")))?;
        Ok(Pending { steps, tmp, root })
    }

    /// Copy slmFoam's time directory at `t` (serial: CFD/<time>; decomposed: every
    /// CFD/processorN/<time>) into the checkpoint. Returns the time directory's name.
    pub fn copy_time_dirs(&self, case: &Case, t: f64) -> Result<String, Failure> {
        let mut bases = vec![(case.cfd.clone(), self.tmp.join("CFD"))];
        if case.cfd_procs > 1 {
            bases.clear();
            for r in 0..case.cfd_procs {
                let p = format!("processor{r}");
                bases.push((case.cfd.join(&p), self.tmp.join("CFD").join(&p)));
            }
        }
        let mut name = None;
        for (from, to) in &bases {
            let n = time_dir_at(from, t, case.coupling_interval)
                .ok_or_else(|| Failure::output(from, format!("slmFoam answered CHECKPOINT but there is no time directory for t = {t:e} s")))?;
            copy_tree(&from.join(&n), &to.join(&n)).map_err(|e| Failure::output(&to.join(&n), format!("cannot copy the time directory: {e}")))?;
            name = Some(n);
        }
        Ok(name.unwrap())
    }

    /// Write state.json and `complete` (each fsync'd, `complete` last), rename the folder
    /// to `checkpoints/<steps>/` and remove the checkpoints older than the last KEEP.
    pub fn finish(self, state: &DriverState) -> Result<PathBuf, Failure> {
        let state_file = self.tmp.join("state.json");
        write_synced(&state_file, serde_json::to_string_pretty(state).unwrap().as_bytes())
            .map_err(|e| Failure::output(&state_file, format!("cannot write it: {e}")))?;
        sync_tree(&self.tmp).map_err(|e| Failure::output(&self.tmp, format!("cannot sync it: {e}")))?;
        let marker = self.tmp.join("complete");
        write_synced(&marker, format!("{}\n", self.steps).as_bytes()).map_err(|e| Failure::output(&marker, format!("cannot write it: {e}")))?;
        sync_dir(&self.tmp).map_err(|e| Failure::output(&self.tmp, format!("cannot sync it: {e}")))?;
        let done = self.root.join(self.steps.to_string());
        if done.exists() {
            fs::remove_dir_all(&done).map_err(|e| Failure::output(&done, format!("cannot replace it: {e}")))?;
        }
        fs::rename(&self.tmp, &done).map_err(|e| Failure::output(&done, format!("cannot rename {} to it: {e}", self.tmp.display())))?;
        sync_dir(&self.root).map_err(|e| Failure::output(&self.root, format!("cannot sync it: {e}")))?;
        let all = complete(self.root.parent().unwrap());
        if all.len() > KEEP {
            for (_, old) in &all[..all.len() - KEEP] {
                fs::remove_dir_all(old).ok();
            }
        }
        Ok(done)
    }
}

/// The time directory in `dir` that slmFoam wrote for the time `t`: the one nearest to `t`,
/// and nearer than half a coupling step (a name has only timePrecision digits, default 6).
pub fn time_dir_at(dir: &Path, t: f64, coupling_interval: f64) -> Option<String> {
    fs::read_dir(dir)
        .ok()?
        .flatten()
        .filter(|e| e.path().is_dir())
        .filter_map(|e| {
            let n = e.file_name().to_str()?.to_string();
            let v = n.parse::<f64>().ok().filter(|v| v.is_finite())?;
            Some(((v - t).abs(), n))
        })
        .filter(|(d, _)| *d < 0.5 * coupling_interval)
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, n)| n)
}

pub fn copy_tree(from: &Path, to: &Path) -> std::io::Result<()> {
    fs::create_dir_all(to)?;
    for e in fs::read_dir(from)? {
        let e = e?;
        let target = to.join(e.file_name());
        if e.file_type()?.is_dir() {
            copy_tree(&e.path(), &target)?;
        } else {
            fs::copy(e.path(), &target)?;
        }
    }
    Ok(())
}

fn write_synced(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let mut f = File::create(path)?;
    f.write_all(bytes)?;
    f.sync_all()
}

fn sync_dir(dir: &Path) -> std::io::Result<()> {
    File::open(dir)?.sync_all()
}

/// fsync every file and folder under `dir` (the solvers' files were written by them).
fn sync_tree(dir: &Path) -> std::io::Result<()> {
    for e in fs::read_dir(dir)? {
        let e = e?;
        if e.file_type()?.is_dir() {
            sync_tree(&e.path())?;
        } else {
            File::open(e.path())?.sync_all()?;
        }
    }
    sync_dir(dir)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_checkpoint_without_its_marker_or_still_a_temporary_folder_is_not_taken() {
        let root = std::env::temp_dir().join(format!("slm-ckpt-unit-{}", std::process::id()));
        let _ = fs::remove_dir_all(&root);
        for (name, marker) in [("2", true), ("4", true), ("6", false), (".tmp-8", true)] {
            let d = dir(&root).join(name);
            fs::create_dir_all(&d).unwrap();
            if marker {
                fs::write(d.join("complete"), "x").unwrap();
            }
        }
        assert_eq!(latest(&root).map(|(s, _)| s), Some(4));
        assert_eq!(complete(&root).iter().map(|(s, _)| *s).collect::<Vec<_>>(), vec![2, 4]);
        fs::remove_dir_all(&root).unwrap();
    }

    #[test]
    fn the_time_directory_is_found_at_six_digits_of_time_precision() {
        let root = std::env::temp_dir().join(format!("slm-ckpt-times-{}", std::process::id()));
        let _ = fs::remove_dir_all(&root);
        for n in ["0", "0.000123457", "0.000246914", "constant"] {
            fs::create_dir_all(root.join(n)).unwrap();
        }
        // coupling steps of 1.234567e-4 s: the 6-digit names are 2.4e-6 relative off
        assert_eq!(time_dir_at(&root, 1.234567e-4, 1.234567e-4).as_deref(), Some("0.000123457"));
        assert_eq!(time_dir_at(&root, 2.469134e-4, 1.234567e-4).as_deref(), Some("0.000246914"));
        assert_eq!(time_dir_at(&root, 3.703701e-4, 1.234567e-4), None);
        fs::remove_dir_all(&root).unwrap();
    }
}
