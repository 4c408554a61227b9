//! What a run's summary says about the scene, from what the solvers wrote: particles
//! melted, moved and ejected (from particles.csv) and the metal surface height map (from
//! the last CFD time directory), with its picture.

use crate::case::Case;
use crate::env::Environment;
use crate::fields::{read_scalar, Columns};
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

#[derive(Debug, Default, Serialize)]
pub struct Scene {
    /// Particles deleted by melt events.
    pub particles_melted: i64,
    /// Particles whose centre moved by more than 10 % of their radius.
    pub particles_moved: i64,
    /// Particles that rose by more than their diameter above where they started.
    pub particles_ejected: i64,
    /// Largest displacement of any particle, m.
    pub max_displacement: f64,
    /// Metal surface height over the plate: min, mean, max, m (from alpha.metal plus the
    /// painted particles, column by column).
    pub surface_height: Option<[f64; 3]>,
    /// Melt pool at the end (the metal at or above the liquidus, `fields::pool_extent`: ends
    /// interpolated on the projected temperature, detached molten cells left out): length
    /// (x), width (y) and depth below the mean metal surface, m; None without a T field or
    /// no melt.
    pub melt_pool: Option<[f64; 3]>,
    /// Cumulative energy ledger error at the end (slmFoam's own ledger, relative).
    pub energy_ledger_error: f64,
    /// Laser energy absorbed, J, from the power slmFoam reports at the end of each
    /// coupling step times the coupling interval (its own ledger in log.slmFoam is exact).
    pub laser_energy_absorbed_j: f64,
}

pub fn particles(case: &Case, scene: &mut Scene) {
    let Ok(rows) = crate::tracks::read(&case.root.join("particles.csv")) else { return };
    let mut first: BTreeMap<i64, crate::tracks::Row> = BTreeMap::new();
    let mut last: BTreeMap<i64, crate::tracks::Row> = BTreeMap::new();
    for r in rows {
        first.entry(r.id).or_insert(r);
        last.insert(r.id, r);
    }
    for (id, a) in &first {
        let b = last[id];
        let d = ((b.x[0] - a.x[0]).powi(2) + (b.x[1] - a.x[1]).powi(2) + (b.x[2] - a.x[2]).powi(2)).sqrt();
        scene.max_displacement = scene.max_displacement.max(d);
        if d > 0.1 * a.radius {
            scene.particles_moved += 1;
        }
        if b.x[2] - a.x[2] > 2.0 * a.radius {
            scene.particles_ejected += 1;
        }
    }
}

/// The newest time directory of the CFD case (serial layout).
pub fn latest_time(cfd: &Path) -> Option<PathBuf> {
    let mut best: Option<(f64, PathBuf)> = None;
    for e in std::fs::read_dir(cfd).ok()?.flatten() {
        if let Ok(t) = e.file_name().to_string_lossy().parse::<f64>() {
            if e.path().is_dir() && best.as_ref().map_or(true, |(b, _)| t > *b) {
                best = Some((t, e.path()));
            }
        }
    }
    best.map(|b| b.1)
}

/// Height map of the metal surface and its picture (serial or reconstructed results).
pub fn surface(env: &Environment, case: &Case, scene: &mut Scene, pictures: &Path) -> Result<Option<PathBuf>, String> {
    reconstruct_latest(env, case)?;
    let Some(dir) = latest_time(&case.cfd) else { return Ok(None) };
    if !dir.join("alpha.metal").is_file() {
        return Ok(None);
    }
    // Read once per case with the track metrics and the ParaView output (metrics/mod.rs).
    let centres = crate::metrics::cell_centres(&case.cfd)?;
    let n = centres.len();
    let alpha = read_scalar(&dir.join("alpha.metal"), n).ok_or("cannot read alpha.metal")?;
    // Particles count as metal: alpha' = alpha1 + (1 - eps), clipped (paper section 2.2).
    let metal = crate::fields::metal_fraction(&alpha, read_scalar(&dir.join("voidfraction"), n).as_deref());
    let cols = Columns::new(&centres).ok_or("the mesh is not made of vertical columns")?;
    let h = cols.heights(&metal);
    let finite: Vec<f64> = h.iter().copied().filter(|v| v.is_finite()).collect();
    if finite.is_empty() {
        return Ok(None);
    }
    let mean = finite.iter().sum::<f64>() / finite.len() as f64;
    scene.surface_height = Some([finite.iter().copied().fold(f64::MAX, f64::min), mean, finite.iter().copied().fold(f64::MIN, f64::max)]);
    scene.melt_pool = melt_pool(env, case, &dir, &centres, &metal, mean);
    let out = pictures.join("surface_height.png");
    let title = format!("metal height per column (melt + particles), t = {} s", dir.file_name().unwrap().to_string_lossy());
    crate::pictures::height_map(&cols.xs, &cols.ys, &h, &title, &out).map_err(|e| e.to_string())?;
    Ok(Some(out))
}

/// A decomposed run's last time (processor*/<t>) as serial fields in CFD/<t>, made by
/// OpenFOAM's reconstructPar (only the fields read here), so that the height map and the
/// melt pool are computed from the same serial mesh as after a serial run. The time folder
/// is recorded with the run's other time folders.
fn reconstruct_latest(env: &Environment, case: &Case) -> Result<(), String> {
    let p0 = case.cfd.join("processor0");
    if case.cfd_procs < 2 || !p0.is_dir() {
        return Ok(());
    }
    let Some(last) = latest_time(&p0) else { return Ok(()) };
    let serial = case.cfd.join(last.file_name().unwrap());
    if serial.join("alpha.metal").is_file() {
        return Ok(());
    }
    crate::metrics::reconstruct_par(env, case, "-latestTime")
}

/// The liquidus of the case's metal (slmProperties `metal`, materialProperties `<metal>/liquidus`).
fn liquidus(env: &Environment, case: &Case) -> Option<f64> {
    let slm = crate::foamdict::FoamDict::open(env, &case.cfd.join("constant/slmProperties")).ok()?;
    let metal = slm.value("metal").ok()??;
    let mat = crate::foamdict::FoamDict::open(env, &case.cfd.join("constant/materialProperties")).ok()?;
    mat.scalar(&format!("{metal}/liquidus"), "K").ok()?
}

fn melt_pool(env: &Environment, case: &Case, dir: &Path, centres: &[[f64; 3]], metal: &[f64], surface: f64) -> Option<[f64; 3]> {
    let t = read_scalar(&dir.join("T"), centres.len())?;
    let p = crate::fields::pool_extent(centres, &t, metal, liquidus(env, case)?)?;
    Some([p.length(), p.width(), p.depth_below(surface)])
}
