//! What the DEM script says about the scene's mechanics, checked before anything is spawned
//! (issue 10 item 5, docs/dem.md "Contact model" and "Boundaries"):
//!
//! * the contact stiffness: the Hertz overlap the script's Young's modulus gives at the
//!   impact speed the scene is run for (couplingProperties `contactSpeed`) must stay below
//!   1 % of the radius; a warning says when it does not, and summary.json `dem_contact`
//!   keeps the estimate beside the measured largest overlap;
//! * the x-y boundaries: a DEM periodic in x or y where the CFD mesh has walls, or a side
//!   wall (`fix wall/gran ... primitive ... xplane|yplane V`) more than a cell from the CFD
//!   mesh's bound, is refused (exit 2) with the file, the line and the bound expected.

use crate::env::Environment;
use crate::error::CaseError;
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// The bound on the largest contact overlap, of the (smaller) radius (issue 10 item 5).
pub const MAX_OVERLAP: f64 = 0.01;
/// The impact speed checked when couplingProperties has no `contactSpeed`: melt-pool flows
/// move particles at metres per second (docs/coupling.md).
pub const DEFAULT_CONTACT_SPEED: f64 = 1.0;
const G: f64 = 9.81;

/// The Hertz estimate of summary.json `dem_contact`.
#[derive(Debug, Clone, Serialize, Deserialize, Default)]
pub struct ContactCheck {
    pub script: String,
    pub youngs_modulus: f64,
    pub poisson_ratio: f64,
    pub density: f64,
    /// The largest radius of the bed (overlap / R of a Hertz impact does not depend on R;
    /// the static one grows with it).
    pub radius: f64,
    /// couplingProperties contactSpeed (m/s), or the default.
    pub contact_speed: f64,
    pub contact_speed_entry: bool,
    /// Impact at contact_speed on a wall of the same material (the larger of wall and
    /// equal pair), plus the static overlap under the bed's weight, of R.
    pub estimated_overlap: f64,
    pub static_overlap: f64,
    /// The largest approach speed the modulus holds to 1 % of R (wall; equal pairs: x 1.19).
    pub speed_at_max_overlap: f64,
    pub max_overlap: f64,
    /// The measured largest overlap over every DEM step, of the smaller radius (after the run).
    pub measured_overlap: Option<f64>,
}

/// Hertz: the largest overlap of a sphere (radius R, density rho) meeting a half-space of
/// the same material at speed v, over R: (delta/R)^(5/2) = 5 pi (1 - nu^2) rho v^2 / (2 E)
/// (Johnson, Contact Mechanics, 1985, section 11.4: delta = (15 m* v^2 / (16 E* R*^(1/2)))^(2/5),
/// m* = m, R* = R, E* = E / (2 (1 - nu^2))). Two equal spheres (m* = m/2, R* = R/2) give
/// 1/sqrt(2) of that inside the power: the wall is the larger.
pub fn impact_overlap(e: f64, nu: f64, rho: f64, v: f64) -> f64 {
    (5.0 * std::f64::consts::PI * (1.0 - nu * nu) * rho * v * v / (2.0 * e)).powf(0.4)
}

/// Hertz static overlap of a sphere of radius R on a wall under force F, over R:
/// delta = (9 F^2 / (16 E*^2 R))^(1/3) (Johnson 1985, section 4.2). F: the weight of a solid
/// column of the layer's height on the sphere's cross-section, rho g h pi R^2 (every grain
/// above it carried by one contact: an upper bound).
pub fn static_overlap(e: f64, nu: f64, rho: f64, r: f64, layer: f64) -> f64 {
    let f = rho * G * layer * std::f64::consts::PI * r * r;
    let es = e / (2.0 * (1.0 - nu * nu));
    (9.0 * f * f / (16.0 * es * es * r)).cbrt() / r
}

struct Script {
    path: PathBuf,
    lines: Vec<(usize, Vec<String>)>,
}

impl Script {
    fn read(path: &Path) -> Result<Option<Script>, CaseError> {
        let text = match std::fs::read_to_string(path) {
            Ok(t) => t,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
            Err(e) => return Err(CaseError::File { file: path.to_path_buf(), message: format!("cannot read: {e}") }),
        };
        let mut vars: HashMap<String, String> = HashMap::new();
        let mut lines = Vec::new();
        let mut acc = String::new();
        let mut first = 0;
        for (i, raw) in text.lines().enumerate() {
            let l = raw.split('#').next().unwrap_or("").trim_end();
            if acc.is_empty() {
                first = i + 1;
            }
            if let Some(s) = l.strip_suffix('&') {
                acc.push_str(s);
                acc.push(' ');
                continue;
            }
            acc.push_str(l);
            let words: Vec<String> = acc.split_whitespace().map(|w| expand(w, &vars)).collect();
            acc.clear();
            if words.is_empty() {
                continue;
            }
            // `variable NAME index|equal VALUE`: the first definition of an index wins
            // (as in LIGGGHTS), later equal ones replace
            if words.len() >= 4 && words[0] == "variable" {
                match words[2].as_str() {
                    "index" => {
                        vars.entry(words[1].clone()).or_insert_with(|| words[3].clone());
                    }
                    "equal" => {
                        vars.insert(words[1].clone(), words[3].clone());
                    }
                    _ => {}
                }
            }
            lines.push((first, words));
        }
        Ok(Some(Script { path: path.to_path_buf(), lines }))
    }

    /// The first value after `key` in a `fix ... property/global KEY ...` line.
    fn property(&self, key: &str) -> Result<Option<(usize, f64)>, CaseError> {
        for (n, w) in &self.lines {
            if w.len() >= 6 && w[0] == "fix" && w[3] == "property/global" && w[4] == key {
                let v = w.get(6).and_then(|v| v.parse::<f64>().ok()).filter(|v| *v > 0.0).ok_or_else(|| CaseError::Entry {
                    file: self.path.clone(),
                    entry: format!("{key} (line {n})"),
                    problem: format!("'{}': expected a positive number after '{}' (or a variable NAME index NUMBER it names)", w[5..].join(" "), w[5]),
                })?;
                return Ok(Some((*n, v)));
            }
        }
        Ok(None)
    }

    fn density(&self) -> Option<f64> {
        self.lines.iter().find_map(|(_, w)| {
            let i = w.iter().position(|x| x == "density")?;
            (w.get(i + 1)? == "constant").then(|| w.get(i + 2)?.parse().ok())?
        })
    }

    fn boundary(&self) -> Option<(usize, [String; 3])> {
        self.lines.iter().find(|(_, w)| w.len() >= 4 && w[0] == "boundary").map(|(n, w)| (*n, [w[1].clone(), w[2].clone(), w[3].clone()]))
    }

    fn reads_restart(&self) -> bool {
        self.lines.iter().any(|(_, w)| w[0] == "read_restart")
    }

    /// Primitive planar walls: (line, axis 0|1|2, position).
    fn planes(&self) -> Result<Vec<(usize, usize, f64)>, CaseError> {
        let mut out = Vec::new();
        for (n, w) in &self.lines {
            if !(w.len() >= 4 && w[0] == "fix" && w[3] == "wall/gran" && w.iter().any(|x| x == "primitive")) {
                continue;
            }
            for (axis, key) in ["xplane", "yplane", "zplane"].iter().enumerate() {
                if let Some(i) = w.iter().position(|x| x == key) {
                    let v = w.get(i + 1).and_then(|v| v.parse::<f64>().ok()).ok_or_else(|| CaseError::Entry {
                        file: self.path.clone(),
                        entry: format!("fix {} wall/gran (line {n})", w[1]),
                        problem: format!("'{key} {}': expected a number (or a variable NAME index NUMBER it names)", w.get(i + 1).map_or("", |s| s.as_str())),
                    })?;
                    out.push((*n, axis, v));
                }
            }
        }
        Ok(out)
    }
}

fn expand(w: &str, vars: &HashMap<String, String>) -> String {
    let name = w.strip_prefix("${").and_then(|s| s.strip_suffix('}')).or_else(|| w.strip_prefix('$').filter(|s| s.len() == 1));
    match name.and_then(|n| vars.get(n)) {
        Some(v) => v.clone(),
        None => w.to_string(),
    }
}

/// The CFD mesh's bounds and smallest cell size from system/blockMeshDict (None without one).
fn cfd_bounds(env: &Environment, cfd: &Path) -> Result<Option<(PathBuf, [f64; 3], [f64; 3], f64, bool)>, CaseError> {
    let Some(crate::plan::scene::BlockMeshDict { path: dict, dict: d, scale, text }) = crate::plan::scene::block_mesh_dict(env, cfd)? else { return Ok(None) };
    let Some((_, dx)) = crate::plan::scene::geometry_of(&text, scale) else { return Ok(None) };
    let verts: Vec<f64> =
        d.value("vertices")?.unwrap_or_default().split(|c: char| c == '(' || c == ')' || c.is_whitespace()).filter_map(|x| x.parse().ok()).collect();
    let mut lo = [f64::MAX; 3];
    let mut hi = [f64::MIN; 3];
    for v in verts.chunks(3).filter(|c| c.len() == 3) {
        for k in 0..3 {
            lo[k] = lo[k].min(v[k] * scale);
            hi[k] = hi[k].max(v[k] * scale);
        }
    }
    // cyclic patches: a periodic CFD (the DEM may then be periodic as well)
    let cyclic = text.contains("cyclic");
    Ok(Some((dict, lo, hi, dx, cyclic)))
}

/// The CFD domain's box (lo, hi), m, from system/blockMeshDict (None without one).
pub fn cfd_box(env: &Environment, cfd: &Path) -> Result<Option<([f64; 3], [f64; 3])>, CaseError> {
    Ok(cfd_bounds(env, cfd)?.map(|b| (b.1, b.2)))
}

/// The smallest cell of the CFD mesh from system/blockMeshDict, m (None without one).
pub fn smallest_cell(env: &Environment, cfd: &Path) -> Result<Option<f64>, CaseError> {
    Ok(cfd_bounds(env, cfd)?.map(|b| b.3))
}

/// The x-y boundaries of DEM and CFD agree: refused when the DEM is periodic in x or y
/// against a CFD without cyclic patches, or when a side wall is more than a cell from the
/// CFD's bound (or a walled direction has a wall on one side only). A DEM with open sides
/// (`f`, no wall: a particle that leaves the box is dropped) is not refused.
pub fn check_boundaries(env: &Environment, cfd: &Path, dem_dir: &Path, script: &Path) -> Result<(), CaseError> {
    let Some(run) = Script::read(script)? else { return Ok(()) };
    let Some((dict, lo, hi, dx, cyclic)) = cfd_bounds(env, cfd)? else { return Ok(()) };
    // Periodicity: the script's `boundary`, or for a bed read from a restart, that of the
    // script `slm-couple powder` made it with
    let init_path = dem_dir.join("in.liggghts_init");
    let init = if run.boundary().is_none() && run.reads_restart() { Script::read(&init_path)? } else { None };
    let source = if run.boundary().is_some() { Some(&run) } else { init.as_ref() };
    if let Some((s, (n, b))) = source.and_then(|s| s.boundary().map(|b| (s, b))) {
        for (axis, name) in [(0, "x"), (1, "y")] {
            if b[axis].starts_with('p') && !cyclic {
                return Err(CaseError::Entry {
                    file: s.path.clone(),
                    entry: format!("boundary (line {n})"),
                    problem: format!(
                        "the DEM is periodic in {name} ('boundary {}'{}), but the CFD mesh ({}) has walls at {name} = {:e} and {:e} m: \
                         use 'boundary f f f' with fix wall/gran ... primitive type 1 {name}plane at both (docs/dem.md \"Boundaries\")",
                        b.join(" "),
                        if s.path != run.path {
                            format!(", the bed {} reads", run.path.file_name().unwrap_or_default().to_string_lossy())
                        } else {
                            String::new()
                        },
                        dict.display(),
                        lo[axis],
                        hi[axis]
                    ),
                });
            }
        }
    }
    let planes = run.planes()?;
    for (axis, name) in [(0, "x"), (1, "y")] {
        let mine: Vec<&(usize, usize, f64)> = planes.iter().filter(|p| p.1 == axis).collect();
        for (n, _, v) in &mine {
            let off = (v - lo[axis]).abs().min((v - hi[axis]).abs());
            if off > dx {
                return Err(CaseError::Entry {
                    file: run.path.clone(),
                    entry: format!("{name}plane (line {n})"),
                    problem: format!(
                        "a DEM wall at {name} = {v:e} m, {off:.3e} m from the CFD mesh's bounds {name} = {:e} .. {:e} m ({}), more than a cell ({dx:.3e} m): \
                         put the DEM's side walls at the CFD domain's walls (docs/dem.md \"Boundaries\")",
                        lo[axis],
                        hi[axis],
                        dict.display()
                    ),
                });
            }
        }
        let at_lo = mine.iter().any(|p| (p.2 - lo[axis]).abs() <= dx);
        let at_hi = mine.iter().any(|p| (p.2 - hi[axis]).abs() <= dx);
        if at_lo != at_hi {
            let (missing, n) = if at_lo { (hi[axis], mine[0].0) } else { (lo[axis], mine[0].0) };
            return Err(CaseError::Entry {
                file: run.path.clone(),
                entry: format!("{name}plane (line {n})"),
                problem: format!("a DEM wall on one side only: none at {name} = {missing:e} m, where the CFD mesh ({}) has its other wall", dict.display()),
            });
        }
    }
    Ok(())
}

/// The Hertz estimate for the script's modulus at the scene's impact speed (None when the
/// script sets no youngsModulus or no density can be found).
pub fn contact_check(script: &Path, dem_dir: &Path, contact_speed: Option<f64>, layer: f64) -> Result<Option<ContactCheck>, CaseError> {
    let Some(run) = Script::read(script)? else { return Ok(None) };
    let Some((_, e)) = run.property("youngsModulus")? else { return Ok(None) };
    let nu = run.property("poissonsRatio")?.map_or(0.3, |p| p.1);
    let init = Script::read(&dem_dir.join("in.liggghts_init"))?;
    let rho = run.density().or_else(|| init.as_ref().and_then(|s| s.density()));
    let Some(rho) = rho else { return Ok(None) };
    // the largest grain (the static overlap grows with R): the size table of the bed script
    let radius = init
        .as_ref()
        .into_iter()
        .chain(std::iter::once(&run))
        .flat_map(|s| s.lines.iter())
        .filter_map(|(_, w)| {
            let i = w.iter().position(|x| x == "radius")?;
            (w.get(i + 1)? == "constant").then(|| w.get(i + 2)?.parse::<f64>().ok())?
        })
        .fold(0.0, f64::max);
    let radius = if radius > 0.0 { radius } else { 28e-6 };
    let v = contact_speed.unwrap_or(DEFAULT_CONTACT_SPEED);
    let stat = static_overlap(e, nu, rho, radius, layer);
    let estimated = impact_overlap(e, nu, rho, v) + stat;
    // v at which the impact alone reaches MAX_OVERLAP: (MAX_OVERLAP)^(5/2) = k v^2
    let k = 5.0 * std::f64::consts::PI * (1.0 - nu * nu) * rho / (2.0 * e);
    Ok(Some(ContactCheck {
        script: script.to_string_lossy().into(),
        youngs_modulus: e,
        poisson_ratio: nu,
        density: rho,
        radius,
        contact_speed: v,
        contact_speed_entry: contact_speed.is_some(),
        estimated_overlap: estimated,
        static_overlap: stat,
        speed_at_max_overlap: (MAX_OVERLAP.powf(2.5) / k).sqrt(),
        max_overlap: MAX_OVERLAP,
        measured_overlap: None,
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hertz_estimates_match_the_numbers_in_docs_dem() {
        // docs/dem.md: 1 % of R on a wall at 6.1 m/s for 114 GPa (pairs 7.2 m/s)
        let wall = impact_overlap(1.14e11, 0.34, 4420.0, 6.06);
        assert!((wall - 0.01).abs() < 1e-4, "{wall}");
        // pairs: (delta/R)^(5/2) = 4.91 rho v^2 / E, i.e. wall / 2^(1/5)
        let pair = impact_overlap(1.14e11, 0.34, 4420.0, 7.2) / 2f64.powf(0.2);
        assert!((pair - 0.01).abs() < 2e-4, "{pair}");
        // the static overlap of a 28 um grain under 55 um of solid Ti-6Al-4V at 5 MPa:
        // F = 5.9e-9 N gives 4.4e-9 m, the order of the 4e-9 m of the bed (docs/dem.md)
        let s = static_overlap(5e6, 0.34, 4420.0, 28e-6, 5.5e-5) * 28e-6;
        assert!(s > 1e-9 && s < 2e-8, "{s}");
    }

    #[test]
    fn boundaries_of_a_script_are_read_with_its_variables() {
        let d = tempfile::tempdir().unwrap();
        let p = d.path().join("in");
        std::fs::write(&p, "variable lx index 5e-4\nvariable lx index 1\nfix w all wall/gran model hertz primitive type 1 xplane ${lx}\nboundary f p f\n")
            .unwrap();
        let s = Script::read(&p).unwrap().unwrap();
        assert_eq!(s.planes().unwrap(), vec![(3, 0, 5e-4)]);
        assert_eq!(s.boundary().unwrap().1[1], "p");
    }
}
