//! One run of a study: a copy of the case with its settings, run the way the case is
//! meant to run, and what it measured.
//!
//! A coupled case (CASE/CFD, CASE/DEM) runs as `slm-couple run` (this program, as a child
//! process: the user's own code path) and its metrics are what summary.json reports. A
//! stand-alone slmFoam case (tutorials/validation/*) runs as the validations run theirs
//! (blockMesh, setFields, slmFoam) and its melt pool is read from the T field the way the
//! eagar-tsai validation reads it; when the scene is the Eagar-Tsai one (laser on a
//! conducting metal, constant properties, no flow, no latent heat, no losses) the reference
//! is the Eagar-Tsai pool of the case's own laser and metal.

use super::keys::{apply, CaseKind, Setting, PHYSICS_SWITCHES};
use crate::env::Environment;
use crate::error::Failure;
use crate::fields::{cell_centres, read_scalar, Columns};
use crate::foamdict::FoamDict;
use std::collections::BTreeMap;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::Instant;

/// Every metric a run can report (coupled: summary.json's scene and run figures and its
/// cost; stand-alone: the T field and the log), for checking `--metric` before anything runs.
pub const METRICS: &[&str] = &[
    "melt_pool_length",
    "melt_pool_width",
    "melt_pool_depth",
    "particles_melted",
    "particles_moved",
    "particles_ejected",
    "max_displacement",
    "surface_height_min",
    "surface_height_mean",
    "surface_height_max",
    "energy_ledger_error",
    "laser_energy_absorbed_j",
    "max_metal_speed",
    "peak_metal_temperature",
    "clipped_cell_steps_sigma_floored",
    "clipped_cell_steps_marangoni_clipped",
    "clipped_cell_steps_temperature_clipped",
    "clipped_cell_steps_cell_steps",
    "delta_t_floor_steps",
    "nan_cells",
    "max_particle_speed",
    "max_contact_overlap",
    "steps_completed",
    "t_completed",
    "wall_seconds",
    "solver_cpu_seconds",
    "peak_temperature",
    "track_width",
    "track_height",
    "remelt_depth",
    "exchanges",
];

/// The metrics a study shows when no --metric is given (those a run reports).
pub const DEFAULT_METRICS: &[&str] = &[
    "melt_pool_width",
    "melt_pool_depth",
    "melt_pool_length",
    "track_width",
    "remelt_depth",
    "peak_metal_temperature",
    "peak_temperature",
    "particles_melted",
    "laser_energy_absorbed_j",
    "energy_ledger_error",
];

/// The melt-pool size: what `--target` looks at unless --metric names others.
pub const POOL_METRICS: &[&str] = &["melt_pool_width", "melt_pool_depth", "melt_pool_length"];

#[derive(Debug, Default, Clone)]
pub struct Outcome {
    pub error: Option<String>,
    /// Wall time of the whole run (copying excluded), s.
    pub wall: f64,
    /// Cores the run held: slmFoam ranks + slm-dem ranks (stand-alone: slmFoam's).
    pub ranks: u32,
    /// CPU the run's processes used, s: coupled, the user CPU summary.json reports for every
    /// program; stand-alone, user + system CPU of the child processes (blockMesh, slmFoam,
    /// ...), known only when runs go one at a time.
    pub cpu_seconds: Option<f64>,
    pub metrics: BTreeMap<String, f64>,
    /// Reference values (validation scenes) and what they are.
    pub reference: BTreeMap<String, f64>,
    pub reference_name: Option<String>,
}

/// Copy `src` to `dir/case`, set `settings`, run it; a failure is in the outcome.
pub fn run(kind: CaseKind, src: &Path, dir: &Path, settings: &[Setting], alone: bool) -> Outcome {
    let mut o = Outcome { ranks: 1, ..Default::default() };
    let case = dir.join("case");
    let step = (|| -> Result<(), Failure> {
        copy_case(src, &case, &kind.cfd(src).strip_prefix(src).unwrap_or(Path::new("")).to_path_buf())?;
        apply(&kind.cfd(&case), settings)?;
        match kind {
            CaseKind::Coupled => run_coupled(&case, dir, &mut o),
            CaseKind::StandAlone => run_stand_alone(&case, &mut o, alone),
        }
    })();
    if let Err(e) = step {
        o.error = Some(e.to_string());
    }
    o
}

/// The case without the results of earlier runs (time folders after 0, processor*,
/// summary and pictures) and, when it has a blockMeshDict, without its mesh (made again,
/// refined or not).
pub fn copy_case(src: &Path, dst: &Path, cfd_rel: &Path) -> Result<(), Failure> {
    let cfd_src = src.join(cfd_rel);
    let has_bmd = cfd_src.join("system/blockMeshDict").is_file();
    fn walk(from: &Path, to: &Path, skip: &dyn Fn(&Path) -> bool) -> std::io::Result<()> {
        std::fs::create_dir_all(to)?;
        for e in std::fs::read_dir(from)? {
            let e = e?;
            let p = e.path();
            if skip(&p) {
                continue;
            }
            let dst = to.join(e.file_name());
            if e.file_type()?.is_dir() {
                walk(&p, &dst, skip)?;
            } else if e.file_type()?.is_file() {
                std::fs::copy(&p, dst)?;
            }
        }
        Ok(())
    }
    let skip = |p: &Path| -> bool {
        let name = p.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_default();
        let parent = p.parent().unwrap_or(Path::new(""));
        if parent == cfd_src {
            if name.parse::<f64>().is_ok_and(|t| t != 0.0) || name.starts_with("processor") || name == "postProcessing" {
                return true;
            }
        }
        if parent == src && ["summary.json", "pictures", "checkpoints", "particles.csv"].contains(&name.as_str()) {
            return true;
        }
        has_bmd && p == cfd_src.join("constant/polyMesh")
    };
    walk(src, dst, &skip)?;
    Ok(())
}

fn run_coupled(case: &Path, dir: &Path, o: &mut Outcome) -> Result<(), Failure> {
    let log_path = dir.join("log.run");
    let log = std::fs::File::create(&log_path)?;
    let exe = std::env::current_exe()?;
    let t0 = Instant::now();
    let status = crate::children::status(
        Command::new(exe).arg("run").arg(case).args(["--quiet", "--overwrite"]).stdin(Stdio::null()).stdout(log.try_clone()?).stderr(log),
    )?;
    o.wall = t0.elapsed().as_secs_f64();
    let summary = case.join("summary.json");
    if let Some(v) = std::fs::read_to_string(&summary).ok().and_then(|s| serde_json::from_str::<serde_json::Value>(&s).ok()) {
        summary_metrics(&v, o);
    }
    if !status.success() {
        let text = std::fs::read_to_string(&log_path).unwrap_or_default();
        let why: Vec<&str> = text.lines().filter(|l| l.contains("error")).collect();
        let why = if why.is_empty() { crate::solver::tail_text(&text, 5) } else { why.join(" | ") };
        return Err(Failure::Check {
            name: "slm-couple run".into(),
            message: format!("exit {}: {} (log: {})", status.code().unwrap_or(-1), why.trim(), log_path.display()),
        });
    }
    Ok(())
}

/// summary.json's scene and run figures (arrays by their components), its steps and times,
/// the solvers' CPU, and the ranks the run held.
pub fn summary_metrics(v: &serde_json::Value, o: &mut Outcome) {
    fn put(prefix: &str, v: &serde_json::Value, out: &mut BTreeMap<String, f64>) {
        match v {
            serde_json::Value::Number(n) => {
                if let Some(x) = n.as_f64() {
                    out.insert(prefix.to_string(), x);
                }
            }
            serde_json::Value::Array(a) => {
                let names: &[&str] = match prefix {
                    "melt_pool" => &["length", "width", "depth"],
                    "surface_height" => &["min", "mean", "max"],
                    _ => &[],
                };
                for (i, x) in a.iter().enumerate() {
                    let n = names.get(i).map_or(i.to_string(), |s| s.to_string());
                    put(&format!("{prefix}_{n}"), x, out);
                }
            }
            serde_json::Value::Object(m) => {
                for (k, x) in m {
                    put(&if prefix.is_empty() { k.clone() } else { format!("{prefix}_{k}") }, x, out);
                }
            }
            _ => {}
        }
    }
    if let Some(scene) = v.get("scene") {
        put("", scene, &mut o.metrics);
    }
    // the first track's solidified size (summary.json track_metrics): read from the height
    // map between cells; the scene's melt_pool is the liquid at the end
    if let Some(t) = v.pointer("/track_metrics/tracks/0") {
        for (k, p) in [("track_width", "/track_width/mean"), ("track_height", "/track_height/mean"), ("remelt_depth", "/remelt_depth")] {
            if let Some(x) = t.pointer(p).and_then(|x| x.as_f64()) {
                o.metrics.insert(k.into(), x);
            }
        }
    }
    // with adaptiveCoupling the exchanges, not the coupling steps, are the DEM-CFD updates
    if let Some(steps) = v.get("steps").and_then(|s| s.as_array()) {
        let n: f64 = steps.iter().filter_map(|s| s.get("exchanges")?.as_f64()).sum();
        if n > 0.0 {
            o.metrics.insert("exchanges".into(), n);
        }
    }
    for k in ["steps_completed", "t_completed", "wall_seconds"] {
        if let Some(x) = v.get(k).and_then(|x| x.as_f64()) {
            o.metrics.insert(k.into(), x);
        }
    }
    if let Some(progs) = v.get("programs").and_then(|p| p.as_object()) {
        let cpu = |p: &serde_json::Value| -> f64 {
            p.get("user_cpu_seconds").and_then(|a| a.as_array()).map_or(0.0, |a| a.iter().filter_map(|x| x.as_f64()).sum::<f64>())
        };
        let solvers = progs.iter().filter(|(k, _)| k.as_str() != "driver");
        o.metrics.insert("solver_cpu_seconds".into(), solvers.clone().map(|(_, p)| cpu(p)).sum());
        o.cpu_seconds = Some(progs.values().map(cpu).sum());
        // the driver waits on a core it shares with the solvers (map_by slot:OVERSUBSCRIBE)
        let ranks: i64 = solvers.filter_map(|(_, p)| p.get("ranks")?.as_i64()).sum();
        if ranks > 0 {
            o.ranks = ranks as u32;
        }
    }
}

/// User + system CPU of this process's reaped children, s.
fn children_cpu() -> f64 {
    let mut u: libc::rusage = unsafe { std::mem::zeroed() };
    unsafe { libc::getrusage(libc::RUSAGE_CHILDREN, &mut u) };
    let t = |v: libc::timeval| v.tv_sec as f64 + 1e-6 * v.tv_usec as f64;
    t(u.ru_utime) + t(u.ru_stime)
}

fn run_stand_alone(case: &Path, o: &mut Outcome, alone: bool) -> Result<(), Failure> {
    use crate::verify::harness::foam::{prepare, run_slm_foam};
    let t0 = Instant::now();
    let c0 = children_cpu();
    let step = prepare(case, 1).and_then(|_| run_slm_foam(case, 1, &[]));
    o.wall = t0.elapsed().as_secs_f64();
    // the children of other runs under way would count too
    o.cpu_seconds = alone.then(|| children_cpu() - c0);
    let (log, _) = step?;
    if let Some(l) = log.lines().filter(|l| l.starts_with("Energy ledger: cumulative")).last() {
        if let Some(e) = after(l, "error") {
            o.metrics.insert("energy_ledger_error".into(), e);
        }
    }
    let env = Environment::discover();
    let dir = crate::post::latest_time(case).ok_or_else(|| Failure::output(case, "slmFoam wrote no time folder"))?;
    let centres = cell_centres(case)?;
    let t = read_scalar(&dir.join("T"), centres.len()).ok_or_else(|| Failure::field(&dir.join("T"), "cannot read T"))?;
    o.metrics.insert("peak_temperature".into(), t.iter().copied().fold(f64::MIN, f64::max));
    let slm = FoamDict::open(&env, &case.join("constant/slmProperties"))?;
    let mat = FoamDict::open(&env, &case.join("constant/materialProperties"))?;
    let metal = slm.value("metal")?.ok_or_else(|| Failure::output(&slm.path, "no entry 'metal'"))?;
    let tm = mat.scalar(&format!("{metal}/solidus"), "K")?.ok_or_else(|| Failure::Entry {
        file: mat.path.clone(),
        entry: format!("{metal}/solidus"),
        message: "missing; the melt pool is bounded by it".into(),
    })?;
    let y_beam = slm.value("laser/path/start")?.and_then(|v| vector(&v)).map(|v| v[1]);
    // a plate under gas (a bare-plate copy of a coupled scene): the pool is measured below
    // the metal's surface, not the mesh top
    let metal_field = dir.join("alpha.metal");
    let alpha = if metal_field.is_file() { read_scalar(&metal_field, centres.len()) } else { None };
    if let Some(p) = pool(&centres, &t, tm, y_beam, alpha.as_deref()) {
        for (k, v) in ["melt_pool_length", "melt_pool_width", "melt_pool_depth"].iter().zip(p) {
            if v.is_finite() {
                o.metrics.insert(k.to_string(), v);
            }
        }
    }
    if let Some((et, name)) = eagar_tsai_scene(&slm, &mat, &metal)? {
        let (w, d, l) = et.pool(tm);
        o.reference.insert("melt_pool_width".into(), w);
        o.reference.insert("melt_pool_depth".into(), d);
        o.reference.insert("melt_pool_length".into(), l);
        o.reference_name = Some(name);
    }
    Ok(())
}

/// The number after `key` in a log line.
fn after(line: &str, key: &str) -> Option<f64> {
    let i = line.find(key)? + key.len();
    line[i..].split_whitespace().next()?.trim_end_matches(')').parse().ok()
}

fn vector(v: &str) -> Option<Vec<f64>> {
    let x: Vec<f64> = v.trim_matches(|c| c == '(' || c == ')' || c == ' ').split_whitespace().filter_map(|x| x.parse().ok()).collect();
    (!x.is_empty()).then_some(x)
}

/// The Eagar-Tsai solution for the case's laser and metal, when the case's physics is the
/// one it solves: energy and laser on, absorbed at the surface (attenuation off), focused
/// on it, a straight track, no flow, no latent heat, no losses, constant rho, C, k.
fn eagar_tsai_scene(slm: &FoamDict, mat: &FoamDict, metal: &str) -> Result<Option<(crate::verify::validations::heat::EagarTsai, String)>, Failure> {
    for (term, default) in PHYSICS_SWITCHES {
        let on = slm.switch(&format!("physics/{term}"))?.unwrap_or(*default);
        let wanted = matches!(*term, "energy" | "laser");
        if on != wanted {
            return Ok(None);
        }
    }
    let num = |d: &FoamDict, e: &str| -> Result<Option<f64>, Failure> { Ok(d.value(e)?.and_then(|v| v.parse::<f64>().ok())) };
    if slm.value("laser/path/type")?.as_deref() != Some("line") || num(slm, "laser/focus")?.unwrap_or(0.0) != 0.0 {
        return Ok(None);
    }
    let (Some(p), Some(eta), Some(r), Some(v)) =
        (num(slm, "laser/power")?, num(slm, "laser/absorptivity")?, num(slm, "laser/radius")?, num(slm, "laser/path/speed")?)
    else {
        return Ok(None);
    };
    let (Some(rho), Some(c), Some(k)) = (num(mat, &format!("{metal}/rho"))?, num(mat, &format!("{metal}/C"))?, num(mat, &format!("{metal}/k"))?) else {
        return Ok(None);
    };
    let t0 = num(slm, "initialTemperature")?.unwrap_or(300.0);
    // the laser's radius is the 1/e^2 radius, 2 sigma of the Gaussian
    let et = crate::verify::validations::heat::EagarTsai { power: eta * p, speed: v, sigma: 0.5 * r, rho, c, k, t0 };
    Ok(Some((et, format!("Eagar-Tsai ({:.4} W absorbed, {v} m/s, sigma {:.3e} m)", eta * p, 0.5 * r))))
}

/// Melt pool (length, width, depth) of the region at or above `tm`, by linear
/// interpolation of T between cell centres, as the eagar-tsai validation measures it:
/// along the beam's row of cells on the top layer (length), across it on the top layer,
/// widest over x (width), down the beam's row, deepest over x (depth below the mesh top).
/// A beam on the domain's low-y side (a symmetry plane) counts the pool twice across.
/// With `metal` (alpha.metal), each column's top is its highest cell at alpha >= 0.5 and
/// the cells above it (gas) are left out, so the pool is measured below the metal surface.
pub fn pool(centres: &[[f64; 3]], t: &[f64], tm: f64, y_beam: Option<f64>, metal: Option<&[f64]>) -> Option<[f64; 3]> {
    let mut cols = Columns::new(centres)?;
    if let Some(a) = metal {
        for col in &mut cols.columns {
            let n = col.iter().rposition(|c| a[*c] >= 0.5).map_or(0, |k| k + 1);
            col.truncate(n);
        }
    }
    let (nx, ny) = (cols.xs.len(), cols.ys.len());
    if nx < 2 || ny < 1 {
        return None;
    }
    let top = |ix: usize, iy: usize| -> Option<usize> { cols.columns[iy * nx + ix].last().copied() };
    let dy = if ny > 1 { cols.ys[1] - cols.ys[0] } else { 0.0 };
    // the beam's row: given, else the hottest top cell's
    let y_b = match y_beam {
        Some(y) => y,
        None => {
            let mut best = (f64::MIN, 0.0);
            for iy in 0..ny {
                for ix in 0..nx {
                    if let Some(c) = top(ix, iy) {
                        if t[c] > best.0 {
                            best = (t[c], cols.ys[iy]);
                        }
                    }
                }
            }
            best.1
        }
    };
    let row = (0..ny).min_by(|a, b| (cols.ys[*a] - y_b).abs().partial_cmp(&(cols.ys[*b] - y_b).abs()).unwrap())?;
    let half_domain = ny > 1 && y_b <= cols.ys[0] - 0.5 * dy + 1e-6 * dy.abs();
    let cross = |a: f64, fa: f64, b: f64, fb: f64| a + (tm - fa) / (fb - fa) * (b - a);
    let tt = |ix: usize, iy: usize| top(ix, iy).map_or(f64::NAN, |c| t[c]);

    let (mut rear, mut front) = (f64::NAN, f64::NAN);
    for ix in 0..nx - 1 {
        let (f0, f1) = (tt(ix, row), tt(ix + 1, row));
        if f0 < tm && f1 >= tm && rear.is_nan() {
            rear = cross(cols.xs[ix], f0, cols.xs[ix + 1], f1);
        }
        if f0 >= tm && f1 < tm {
            front = cross(cols.xs[ix], f0, cols.xs[ix + 1], f1);
        }
    }
    let mut width: f64 = 0.0;
    let mut depth: f64 = 0.0;
    let mut melted = false;
    for ix in 0..nx {
        if !(tt(ix, row) >= tm) {
            continue;
        }
        melted = true;
        let edge = |dir: i64| -> f64 {
            let mut j = row as i64;
            loop {
                let k = j + dir;
                if k < 0 || k >= ny as i64 {
                    return cols.ys[j as usize];
                }
                let (f0, f1) = (tt(ix, j as usize), tt(ix, k as usize));
                if f1 < tm {
                    return cross(cols.ys[j as usize], f0, cols.ys[k as usize], f1);
                }
                j = k;
            }
        };
        let up = edge(1);
        let w = if half_domain { 2.0 * (up - y_b) } else { up - edge(-1) };
        width = width.max(w);
        let col = &cols.columns[row * nx + ix];
        let z = |k: usize| cols.z[col[k]];
        let n = col.len();
        let surface = if n > 1 { z(n - 1) + 0.5 * (z(n - 1) - z(n - 2)) } else { z(0) };
        let mut d = surface - z(n - 1);
        for k in (1..n).rev() {
            let (f0, f1) = (t[col[k]], t[col[k - 1]]);
            if f0 >= tm && f1 < tm {
                d = surface - cross(z(k), f0, z(k - 1), f1);
                break;
            }
        }
        depth = depth.max(d);
    }
    melted.then_some([front - rear, width, depth])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pool_of_a_linear_field_on_a_half_domain() {
        // 10 x 4 x 3 cells of 1 m, top at z = 0, beam on y = 0; T = 10 - |x - 5| - y - 2 |z|
        let mut c = Vec::new();
        let mut t = Vec::new();
        for k in 0..3 {
            for j in 0..4 {
                for i in 0..10 {
                    let (x, y, z) = (i as f64 + 0.5, j as f64 + 0.5, -3.0 + k as f64 + 0.5);
                    c.push([x, y, z]);
                    t.push(10.0 - (x - 5.0).abs() - y - 2.0 * z.abs());
                }
            }
        }
        // tm 7: on the top layer (z = -0.5) row y = 0.5: 10 - |x-5| - 1.5 >= 7 -> |x - 5| <= 1.5
        let p = pool(&c, &t, 7.0, Some(0.0), None).unwrap();
        assert!((p[0] - 3.0).abs() < 1e-12, "length {p:?}");
        // widest at x = 5.5 (|x-5| 0.5): 10 - 0.5 - y - 1 = 7 at y = 1.5, twice across
        assert!((p[1] - 3.0).abs() < 1e-12, "width {p:?}");
        // deepest at x = 5.5, y 0.5: 10 - 0.5 - 0.5 - 2|z| = 7 at |z| = 1
        assert!((p[2] - 1.0).abs() < 1e-12, "depth {p:?}");
    }

    #[test]
    fn pool_below_the_metal_surface_leaves_the_gas_out() {
        // the field above, the metal (alpha 1) in z < 0 and two layers of hot gas above it:
        // the same pool as without the gas
        let (mut c, mut t, mut a) = (Vec::new(), Vec::new(), Vec::new());
        for k in 0..5 {
            for j in 0..4 {
                for i in 0..10 {
                    let (x, y, z) = (i as f64 + 0.5, j as f64 + 0.5, -3.0 + k as f64 + 0.5);
                    c.push([x, y, z]);
                    let gas = z > 0.0;
                    t.push(if gas { 50.0 } else { 10.0 - (x - 5.0).abs() - y - 2.0 * z.abs() });
                    a.push(if gas { 0.0 } else { 1.0 });
                }
            }
        }
        let p = pool(&c, &t, 7.0, Some(0.0), Some(&a)).unwrap();
        for (got, want) in p.iter().zip([3.0, 3.0, 1.0]) {
            assert!((got - want).abs() < 1e-12, "{p:?}");
        }
    }

    #[test]
    fn summary_metrics_are_flattened() {
        let v: serde_json::Value = serde_json::from_str(
            r#"{"steps_completed": 3, "wall_seconds": 2.5, "programs": {"slmFoam": {"ranks": 1, "user_cpu_seconds": [1.5]}, "slm-dem": {"ranks": 1, "user_cpu_seconds": [0.5, null]}, "driver": {"ranks": 1, "user_cpu_seconds": [0.25]}},
               "scene": {"particles_melted": 2, "melt_pool": [3e-4, 1e-4, 5e-5], "clipped_cell_steps": {"cell_steps": 10}, "surface_height": null},
               "steps": [{"step": 0, "exchanges": 1}, {"step": 1, "exchanges": 3}],
               "track_metrics": {"tracks": [{"track_width": {"mean": 6e-5, "std": 1e-6}, "track_height": {"mean": 2e-5}, "remelt_depth": 1e-5}]}}"#,
        )
        .unwrap();
        let mut o = Outcome::default();
        summary_metrics(&v, &mut o);
        assert_eq!(o.metrics["melt_pool_width"], 1e-4);
        assert_eq!(o.metrics["particles_melted"], 2.0);
        assert_eq!(o.metrics["clipped_cell_steps_cell_steps"], 10.0);
        assert_eq!(o.metrics["solver_cpu_seconds"], 2.0);
        assert_eq!(o.ranks, 2);
        assert_eq!(o.cpu_seconds, Some(2.25));
        assert_eq!(o.metrics["track_width"], 6e-5);
        assert_eq!(o.metrics["track_height"], 2e-5);
        assert_eq!(o.metrics["remelt_depth"], 1e-5);
        assert_eq!(o.metrics["exchanges"], 4.0);
        for k in o.metrics.keys() {
            assert!(METRICS.contains(&k.as_str()), "{k} is not in METRICS");
        }
    }
}
