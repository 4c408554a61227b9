//! Track metrics from the fields a run wrote (docs/track-metrics.md): per track of the scan
//! path, width and height, remelt depth, ripples, roughness, gaps; and the particles by
//! class. Into summary.json (`track_metrics`) and `slm-couple report`.

pub mod paraview;
pub mod particles;
pub mod plots;
pub mod report;
pub mod surface;

use crate::case::Case;
use crate::env::Environment;
use crate::fields::{read_scalar, Columns};
use crate::foamdict::FoamDict;
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use surface::{HeightMap, Segment, Stats};

/// Fraction of each track's length the statistics are taken over (its centre).
pub const CENTRAL: f64 = 0.8;

#[derive(Debug, Clone, Serialize)]
pub struct TrackFigures {
    pub start: [f64; 2],
    pub end: [f64; 2],
    pub track_width: Option<Stats>,
    pub track_height: Option<Stats>,
    /// Deepest melt below the original substrate surface over the whole run, m (the melt
    /// envelope's pool bottom, `MeltEnvelope`); 0 when the melt never went below it.
    pub remelt_depth: Option<f64>,
    pub ripple_wavelength: Option<f64>,
    pub ripple_amplitude: Option<f64>,
    pub roughness_sa: Option<f64>,
    pub roughness_sq: Option<f64>,
    pub discontinuities: surface::Gaps,
    pub sticking_particles: usize,
    /// Stations along the track used for the statistics, m from its start.
    pub window: [f64; 2],
    /// Stations of the window still molten at the end: not yet solid, so left out of every
    /// statistic and never counted as gap (`discontinuities` is over solid stations only).
    pub molten_stations: usize,
}

#[derive(Debug, Clone, Serialize)]
pub struct TrackMetrics {
    /// The time folder the surface is read from, s.
    pub time: f64,
    /// Time folders searched for the remelt depth.
    pub times_searched: usize,
    /// What the remelt depth saw: "Tpeak" (slmFoam's per-cell running maximum, every time
    /// step) or "written times" (a run without Tpeak: only the written time folders).
    pub remelt_source: &'static str,
    pub tracks: Vec<TrackFigures>,
    /// Between neighbouring tracks i, i+1: the deepest melt below the original substrate
    /// in the strip both tracks' mean widths cover (None: they do not overlap).
    pub overlap_remelt_depth: Vec<Option<f64>>,
    pub particles: particles::ClassCounts,
    /// Elevation above the original substrate counted as track, m (half a cell).
    pub track_threshold: f64,
    /// The gaps' level, m above the substrate: the powder layer's metal per area
    /// (particle volume / bed area at the first record), the "powder layer top" in the
    /// column-integrated measure the metal height uses.
    pub gap_level: f64,
    pub ripple_method: &'static str,
    /// The melt pool per written time (`PoolAt`; the picture melt_pool_vs_time.png).
    pub melt_pool_history: Vec<PoolAt>,
}

/// The scan path's straight tracks from slmProperties `laser/path` (line or tracks), with
/// the speed and the time each starts; None for a table path.
pub struct ScanPath {
    pub segments: Vec<Segment>,
    pub speed: f64,
    /// When each track starts, s (scanPath.C: startTime, then each track's length / speed
    /// plus jumpTime).
    pub starts: Vec<f64>,
    pub hatch: Option<f64>,
}

impl ScanPath {
    /// How far along track i the laser has come at time t, m.
    pub fn scanned(&self, i: usize, t: f64) -> f64 {
        let l = self.segments[i].length();
        if !(self.speed > 0.0) {
            return l;
        }
        ((t - self.starts[i]) * self.speed).clamp(0.0, l)
    }
}

fn vector2(d: &FoamDict, entry: &str) -> Result<Option<[f64; 2]>, String> {
    let Some(v) = d.value(entry).map_err(|e| e.to_string())? else { return Ok(None) };
    let n: Vec<f64> = v.trim_matches(|c| c == '(' || c == ')').split_whitespace().filter_map(|x| x.parse().ok()).collect();
    if n.len() != 2 {
        return Err(format!("{}: entry '{entry}': '{v}' is not a 2-vector (x y)", d.path.display()));
    }
    Ok(Some([n[0], n[1]]))
}

pub fn scan_path(env: &Environment, cfd: &Path) -> Result<Option<ScanPath>, String> {
    if !cfd.join("constant/slmProperties").is_file() {
        return Ok(None); // no laser (a flow or DEM case)
    }
    let d = FoamDict::open(env, &cfd.join("constant/slmProperties")).map_err(|e| e.to_string())?;
    let Some(kind) = d.value("laser/path/type").map_err(|e| e.to_string())? else { return Ok(None) };
    let (Some(start), Some(end)) = (vector2(&d, "laser/path/start")?, vector2(&d, "laser/path/end")?) else { return Ok(None) };
    let speed = d.scalar("laser/path/speed", "m/s").map_err(|e| e.to_string())?.unwrap_or(0.0);
    let t0 = d.scalar("laser/path/startTime", "s").map_err(|e| e.to_string())?.unwrap_or(0.0);
    let first = Segment { start, end };
    match kind.as_str() {
        "line" => Ok(Some(ScanPath { segments: vec![first], speed, starts: vec![t0], hatch: None })),
        "tracks" => {
            let hatch =
                d.scalar("laser/path/hatch", "m").map_err(|e| e.to_string())?.ok_or(format!("{}: entry 'laser/path/hatch' missing", d.path.display()))?;
            let n = d.integer("laser/path/nTracks", "a whole number").map_err(|e| e.to_string())?.unwrap_or(1);
            // Defaults as slmFoam's scanPath.C: bidirectional yes, jumpTime 0.
            let bidir = d.switch("laser/path/bidirectional").map_err(|e| e.to_string())?.unwrap_or(true);
            let jump = d.scalar("laser/path/jumpTime", "s").map_err(|e| e.to_string())?.unwrap_or(0.0);
            let l = first.length().max(1e-300);
            let u = [(end[0] - start[0]) / l, (end[1] - start[1]) / l];
            let dir = vector2(&d, "laser/path/hatchDirection")?.unwrap_or([-u[1], u[0]]);
            let dl = dir[0].hypot(dir[1]).max(1e-300);
            let off = |i: i64| [dir[0] / dl * hatch * i as f64, dir[1] / dl * hatch * i as f64];
            let segments = (0..n)
                .map(|i| {
                    let o = off(i);
                    let (a, b) = ([start[0] + o[0], start[1] + o[1]], [end[0] + o[0], end[1] + o[1]]);
                    if bidir && i % 2 == 1 {
                        Segment { start: b, end: a }
                    } else {
                        Segment { start: a, end: b }
                    }
                })
                .collect();
            let each = if speed > 0.0 { l / speed } else { 0.0 };
            let starts = (0..n).map(|i| t0 + i as f64 * (each + jump)).collect();
            Ok(Some(ScanPath { segments, speed, starts, hatch: Some(hatch) }))
        }
        _ => Ok(None),
    }
}

/// The mesh's cell centres (OpenFOAM's writeCellCentres, fields.rs), once per case and
/// process: the metrics and the ParaView output read them after the run, when the mesh no
/// longer changes.
pub fn cell_centres(cfd: &Path) -> Result<std::sync::Arc<Vec<[f64; 3]>>, String> {
    use std::sync::{Arc, Mutex, OnceLock};
    type Key = (PathBuf, Option<std::time::SystemTime>, u64);
    static CACHE: OnceLock<Mutex<BTreeMap<Key, Arc<Vec<[f64; 3]>>>>> = OnceLock::new();
    // Keyed by the mesh file too: a validation may remesh the same scratch case.
    let owner = std::fs::metadata(cfd.join("constant/polyMesh/owner")).ok();
    let key: Key = (cfd.to_path_buf(), owner.as_ref().and_then(|m| m.modified().ok()), owner.as_ref().map_or(0, |m| m.len()));
    let cache = CACHE.get_or_init(|| Mutex::new(BTreeMap::new()));
    if let Some(c) = cache.lock().unwrap().get(&key) {
        return Ok(c.clone());
    }
    let c = Arc::new(crate::fields::cell_centres(cfd).map_err(|e| e.to_string())?);
    cache.lock().unwrap().insert(key, c.clone());
    Ok(c)
}

/// Every time folder of the CFD case (serial layout), oldest first.
pub fn time_dirs(cfd: &Path) -> Vec<(f64, PathBuf)> {
    let mut v: Vec<(f64, PathBuf)> = std::fs::read_dir(cfd)
        .into_iter()
        .flatten()
        .flatten()
        .filter_map(|e| Some((e.file_name().to_string_lossy().parse::<f64>().ok()?, e.path())))
        .filter(|(_, p)| p.is_dir())
        .collect();
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    v
}

/// A decomposed run's written times as serial fields (reconstructPar -newTimes, only the
/// fields read here), so that the remelt depth sees every written time.
pub fn reconstruct_all(env: &Environment, case: &Case) -> Result<(), String> {
    if case.cfd_procs < 2 || !case.cfd.join("processor0").is_dir() {
        return Ok(());
    }
    reconstruct_par(env, case, "-newTimes")?;
    // A time reconstructed before Tpeak was read here (an older slm-couple's report on this
    // case) is not new: its Tpeak, which the remelt depth reads, is reconstructed on its own.
    if let Some((t, dir)) = time_dirs(&case.cfd).into_iter().rev().find(|(_, p)| p.join("alpha.metal").is_file()) {
        let name = dir.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        if !dir.join("Tpeak").is_file() && case.cfd.join("processor0").join(&name).join("Tpeak").is_file() {
            return reconstruct_fields(env, case, &["-time", &name], "(Tpeak)").map_err(|e| format!("{e} (Tpeak at t = {t:e})"));
        }
    }
    Ok(())
}

/// OpenFOAM's reconstructPar on the CFD case at `times` (its time option: -newTimes,
/// -latestTime), only the fields the metrics and the post-run pictures read; its output's
/// tail in the error when it fails.
pub fn reconstruct_par(env: &Environment, case: &Case, times: &str) -> Result<(), String> {
    reconstruct_fields(env, case, &[times], "(alpha.metal voidfraction T Tpeak)")
}

fn reconstruct_fields(env: &Environment, case: &Case, time_args: &[&str], fields: &str) -> Result<(), String> {
    let times = time_args.join(" ");
    let out = env
        .foam_command(&env.foam_tool("reconstructPar"), &case.cfd)
        .args(time_args)
        .args(["-fields", fields, "-case"])
        .arg(&case.cfd)
        .output()
        .map_err(|e| format!("cannot run reconstructPar: {e}"))?;
    if !out.status.success() {
        return Err(format!("reconstructPar {times} failed in {}: {}", case.cfd.display(), crate::solver::tail_text(&String::from_utf8_lossy(&out.stdout), 8)));
    }
    Ok(())
}

fn material(env: &Environment, cfd: &Path, what: &str) -> Option<f64> {
    let slm = FoamDict::open(env, &cfd.join("constant/slmProperties")).ok()?;
    let metal = slm.value("metal").ok()??;
    FoamDict::open(env, &cfd.join("constant/materialProperties")).ok()?.scalar(&format!("{metal}/{what}"), "K").ok()?
}

/// What the metrics read from a case: the height maps, the scan path and the particles.
pub struct Inputs {
    pub map: HeightMap,
    pub path: ScanPath,
    pub time: f64,
    pub threshold: f64,
    pub gap_level: f64,
    pub cell: [f64; 3],
    pub paths: Vec<particles::Path>,
    /// The highest metal temperature per cell over the run (None: no liquidus or no T).
    pub melt: Option<MeltEnvelope>,
    /// Per time folder, the melt pool's size (the pool-vs-time picture).
    pub pool_history: Vec<PoolAt>,
    /// y-z sections of the last time folder across the first track (the cross-section picture).
    pub sections: Vec<Section>,
}

/// The melt pool at one written time, the summary's measure (`fields::pool_extent`): the
/// metal (alpha' = alpha.metal + 1 - voidfraction >= 0.5) at or above the liquidus, its
/// length and width interpolated on the projected temperature, detached molten cells left
/// out; depth: its interpolated bottom below the original substrate surface (the mean of the
/// first written time's metal heights). All 0 without melt.
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub struct PoolAt {
    pub t: f64,
    pub length: f64,
    pub width: f64,
    pub depth: f64,
}

/// A y-z section of the mesh at the column centres nearest x: metal fraction and T per
/// cell, `values[iz * ys.len() + iy]`.
#[derive(Debug, Clone)]
pub struct Section {
    pub x: f64,
    /// Distance along the first track, m.
    pub s: f64,
    pub ys: Vec<f64>,
    pub zs: Vec<f64>,
    pub alpha: Vec<f64>,
    pub temperature: Vec<f64>,
}

/// Fractions of the first track's length where the cross-sections are taken.
pub const SECTION_FRACTIONS: [f64; 3] = [0.25, 0.5, 0.75];

/// The melt envelope: per cell the highest temperature it had while it held metal (alpha'
/// >= 0.5), K, 0 where it never did. From slmFoam's `Tpeak` (a running maximum over every
/// time step, written with the fields) where the run has it, raised by every written time's
/// metal T (`raise_envelope`); an older run without Tpeak has only its written times.
/// The remelt depth is this envelope's pool bottom (`deepest_melt`): the pool measure of
/// the history (`fields::pool_extent`) applied to the envelope, so that it is never above
/// any written time's pool bottom and equals the deepest of them when a write caught the
/// pool at its deepest.
pub struct MeltEnvelope {
    pub centres: std::sync::Arc<Vec<[f64; 3]>>,
    /// Each cell's column (`Columns::columns` index, = the height map's `iy * nx + ix`).
    pub column_of: Vec<usize>,
    pub peak: Vec<f64>,
    pub liquidus: f64,
    /// The original substrate surface (mean of the first written time's metal heights), m.
    pub surface: f64,
    pub source: &'static str,
    /// Written time folders read.
    pub times: usize,
}

/// Raise the envelope `peak` by one time's T where the cell holds metal (alpha' >= 0.5,
/// `fields::metal_fraction`), as slmFoam's Tpeak does every time step.
pub fn raise_envelope(peak: &mut [f64], temp: &[f64], metal: &[f64]) {
    for ((p, t), a) in peak.iter_mut().zip(temp).zip(metal) {
        if *a >= 0.5 && *t > *p {
            *p = *t;
        }
    }
}

/// The deepest melt below the original substrate surface among the columns `keep` selects,
/// m: the envelope's pool (`fields::pool_extent` on the cells of those columns that ever
/// held metal) and its interpolated bottom below `surface`; 0 when it stays above it or
/// nothing there reached the liquidus.
pub fn deepest_melt(env: &MeltEnvelope, keep: &dyn Fn(usize) -> bool) -> f64 {
    let ever: Vec<f64> = env.peak.iter().zip(&env.column_of).map(|(p, &k)| if *p > 0.0 && k != usize::MAX && keep(k) { 1.0 } else { 0.0 }).collect();
    crate::fields::pool_extent(&env.centres[..], &env.peak, &ever, env.liquidus).map_or(0.0, |p| p.depth_below(env.surface))
}

/// The pool's size from one time folder's fields (see `PoolAt`); `surface` is the original
/// substrate surface's height.
pub fn pool_at(t: f64, centres: &[[f64; 3]], temp: &[f64], metal: &[f64], liquidus: f64, surface: f64) -> PoolAt {
    match crate::fields::pool_extent(centres, temp, metal, liquidus) {
        Some(p) => PoolAt { t, length: p.length(), width: p.width(), depth: p.depth_below(surface) },
        None => PoolAt { t, length: 0.0, width: 0.0, depth: 0.0 },
    }
}

pub fn read_inputs(env: &Environment, case: &Case) -> Result<Option<Inputs>, String> {
    let Some(path) = scan_path(env, &case.cfd)? else { return Ok(None) };
    reconstruct_all(env, case)?;
    let times = time_dirs(&case.cfd);
    let Some((time, last)) = times.iter().rev().find(|(_, p)| p.join("alpha.metal").is_file()).cloned() else { return Ok(None) };
    let Some((_, first)) = times.iter().find(|(_, p)| p.join("alpha.metal").is_file()).cloned() else { return Ok(None) };
    let centres = cell_centres(&case.cfd)?;
    let n = centres.len();
    let cols = Columns::new(&centres).ok_or("the mesh is not made of vertical columns")?;
    let alpha = |dir: &Path| read_scalar(&dir.join("alpha.metal"), n).ok_or_else(|| format!("{}: cannot read alpha.metal ({n} cells)", dir.display()));
    let a_last = alpha(&last)?;
    let h = cols.heights(&a_last);
    let z0 = cols.heights(&alpha(&first)?);
    let spacing = |v: &[f64]| if v.len() > 1 { (v[v.len() - 1] - v[0]) / (v.len() - 1) as f64 } else { 0.0 };
    let mut zs: Vec<f64> = cols.columns.first().map(|c| c.iter().map(|&i| cols.z[i]).collect()).unwrap_or_default();
    zs.dedup();
    let cell = [spacing(&cols.xs), spacing(&cols.ys), spacing(&zs)];
    let solidus = material(env, &case.cfd, "solidus");
    let liquidus = material(env, &case.cfd, "liquidus");
    let molten: Vec<bool> = match (solidus, read_scalar(&last.join("T"), n)) {
        (Some(ts), Some(t)) => cols.columns.iter().map(|c| c.iter().any(|&i| a_last[i] > 0.5 && t[i] >= ts)).collect(),
        _ => vec![false; cols.columns.len()],
    };
    let mut pool_history = Vec::new();
    let z0_finite: Vec<f64> = z0.iter().copied().filter(|v| v.is_finite()).collect();
    let surface = z0_finite.iter().sum::<f64>() / z0_finite.len().max(1) as f64;
    let mut melt = None;
    if let Some(tl) = liquidus {
        // slmFoam's running maximum (every time step) where the run wrote it; each written
        // time's metal T as well, which is all an older run without Tpeak has
        let tpeak = read_scalar(&last.join("Tpeak"), n);
        let source = if tpeak.is_some() { "Tpeak" } else { "written times" };
        let mut peak = tpeak.unwrap_or_else(|| vec![0.0; n]);
        let mut searched = 0;
        for (t, dir) in &times {
            let (Some(temp), Some(a)) = (read_scalar(&dir.join("T"), n), read_scalar(&dir.join("alpha.metal"), n)) else { continue };
            let metal = crate::fields::metal_fraction(&a, read_scalar(&dir.join("voidfraction"), n).as_deref());
            pool_history.push(pool_at(*t, &centres[..], &temp, &metal, tl, surface));
            raise_envelope(&mut peak, &temp, &metal);
            searched += 1;
        }
        let mut column_of = vec![usize::MAX; n];
        for (k, c) in cols.columns.iter().enumerate() {
            for &i in c {
                column_of[i] = k;
            }
        }
        melt = Some(MeltEnvelope { centres: centres.clone(), column_of, peak, liquidus: tl, surface, source, times: searched });
    }
    let sections = match read_scalar(&last.join("T"), n) {
        Some(temp) => sections(&cols, &path, &a_last, &temp),
        None => Vec::new(),
    };
    let rows = crate::tracks::read(&case.root.join("particles.csv")).unwrap_or_default();
    let paths = particles::paths(&rows);
    let area = (cols.xs.len() as f64 * cell[0]) * (cols.ys.len() as f64 * cell[1]);
    let t0 = rows.iter().map(|r| r.t).fold(f64::MAX, f64::min);
    let powder_volume: f64 = rows.iter().filter(|r| r.t <= t0).map(|r| 4.0 / 3.0 * std::f64::consts::PI * r.radius.powi(3)).sum();
    let threshold = 0.5 * cell[2];
    let gap_level = if area > 0.0 && powder_volume > 0.0 { powder_volume / area } else { threshold };
    Ok(Some(Inputs {
        map: HeightMap { xs: cols.xs.clone(), ys: cols.ys.clone(), h, z0, molten },
        path,
        time,
        threshold,
        gap_level,
        cell,
        paths,
        melt,
        pool_history,
        sections,
    }))
}

/// The y-z sections at `SECTION_FRACTIONS` of the first track's length (x of the nearest
/// column centres; the tracks of the tutorials run along x).
fn sections(cols: &Columns, path: &ScanPath, alpha: &[f64], temp: &[f64]) -> Vec<Section> {
    let (nx, ny) = (cols.xs.len(), cols.ys.len());
    let Some(seg) = path.segments.first() else { return Vec::new() };
    let Some(first) = cols.columns.first() else { return Vec::new() };
    let zs: Vec<f64> = first.iter().map(|&i| cols.z[i]).collect();
    let nz = zs.len();
    if nx == 0 || ny == 0 || cols.columns.iter().any(|c| c.len() != nz) {
        return Vec::new();
    }
    SECTION_FRACTIONS
        .iter()
        .map(|f| {
            let x = seg.start[0] + f * (seg.end[0] - seg.start[0]);
            let ix = (0..nx).min_by(|a, b| (cols.xs[*a] - x).abs().total_cmp(&(cols.xs[*b] - x).abs())).unwrap_or(0);
            let mut a = vec![0.0; nz * ny];
            let mut t = vec![0.0; nz * ny];
            for iy in 0..ny {
                for (iz, &c) in cols.columns[iy * nx + ix].iter().enumerate() {
                    a[iz * ny + iy] = alpha[c];
                    t[iz * ny + iy] = temp[c];
                }
            }
            Section { x: cols.xs[ix], s: f * seg.length(), ys: cols.ys.clone(), zs: zs.clone(), alpha: a, temperature: t }
        })
        .collect()
}

/// The metrics of the inputs, and each track's surface (profiles for the pictures).
pub fn compute(inp: &Inputs) -> (TrackMetrics, Vec<surface::TrackSurface>, Vec<particles::Class>) {
    let span = |v: &[f64]| v.last().copied().unwrap_or(0.0) - v.first().copied().unwrap_or(0.0);
    let domain = span(&inp.map.xs).hypot(span(&inp.map.ys));
    let half_hatch = inp.path.hatch.map_or(domain, |h| 0.5 * h.abs());
    // Toward a neighbouring track, half the hatch; on a free side, the whole domain.
    let sides = |seg: &Segment| -> [f64; 2] {
        let others: Vec<f64> = inp.path.segments.iter().filter(|o| *o != seg).map(|o| seg.coords(o.start).1).collect();
        [if others.iter().any(|n| *n < 0.0) { half_hatch } else { domain }, if others.iter().any(|n| *n > 0.0) { half_hatch } else { domain }]
    };
    let surfaces: Vec<surface::TrackSurface> = inp
        .path
        .segments
        .iter()
        .enumerate()
        .map(|(i, seg)| surface::track_surface(&inp.map, seg, inp.threshold, inp.gap_level, sides(seg), CENTRAL, inp.path.scanned(i, inp.time)))
        .collect();
    // The melt counts for `collided` (it touched the melt); only the solid track for
    // `sticking_particles`.
    let edges: Vec<Vec<(f64, f64, f64)>> = surfaces.iter().map(|t| t.profile.iter().map(|s| (s.s, s.edges[1], s.edges[0])).collect()).collect();
    let solid_edges: Vec<Vec<(f64, f64, f64)>> =
        surfaces.iter().map(|t| t.profile.iter().filter(|s| !s.molten).map(|s| (s.s, s.edges[1], s.edges[0])).collect()).collect();
    let zbase = inp.map.z0.iter().copied().filter(|v| v.is_finite()).fold(f64::NAN, f64::max);
    let extents: Vec<particles::TrackExtent> = inp
        .path
        .segments
        .iter()
        .zip(&edges)
        .zip(&surfaces)
        .map(|((seg, e), t)| particles::TrackExtent { segment: *seg, edges: e, top: Some(zbase + t.profile.iter().map(|s| s.height).fold(0.0, f64::max)) })
        .collect();
    let solid: Vec<particles::TrackExtent> =
        extents.iter().zip(&solid_edges).map(|(e, s)| particles::TrackExtent { segment: e.segment, edges: s, top: e.top }).collect();
    let tol = 0.5 * inp.cell[0].min(inp.cell[1]);
    let (counts, classes) = particles::count(&inp.paths, &extents, &solid, tol);
    // Per track: the columns nearest its axis and within its length (+ half a span).
    let nx = inp.map.xs.len();
    let col_xy = |k: usize| [inp.map.xs[k % nx], inp.map.ys[k / nx]];
    let nearest_track = |p: [f64; 2]| -> Option<(usize, f64)> {
        inp.path
            .segments
            .iter()
            .enumerate()
            .map(|(i, s)| (i, s.coords(p)))
            .filter(|(_, (s, _))| *s >= -half_hatch && *s <= inp.path.segments[0].length() + half_hatch)
            .min_by(|a, b| a.1 .1.abs().total_cmp(&b.1 .1.abs()))
            .map(|(i, (_, n))| (i, n))
    };
    let deepest = |keep: &dyn Fn(usize) -> bool| -> Option<f64> { inp.melt.as_ref().filter(|m| m.times > 0).map(|m| deepest_melt(m, keep)) };
    let mut tracks = Vec::new();
    for (i, (seg, t)) in inp.path.segments.iter().zip(&surfaces).enumerate() {
        let sticking = inp
            .paths
            .iter()
            .filter(|p| p.present && nearest(&solid, p.last) == Some(i) && particles::touches_track(&solid[i..=i], p.last, p.radius, tol))
            .count();
        let remelt = deepest(&|k| nearest_track(col_xy(k)).map_or(false, |(j, _)| j == i));
        tracks.push(TrackFigures {
            start: seg.start,
            end: seg.end,
            track_width: t.track_width,
            track_height: t.track_height,
            remelt_depth: remelt,
            ripple_wavelength: t.ripple.map(|r| r.wavelength),
            ripple_amplitude: t.ripple.map(|r| r.amplitude),
            roughness_sa: t.roughness_sa,
            roughness_sq: t.roughness_sq,
            discontinuities: t.discontinuities.clone(),
            sticking_particles: sticking,
            window: t.window,
            molten_stations: t.profile.iter().filter(|s| s.molten).count(),
        });
    }
    let overlap_remelt_depth = (1..surfaces.len())
        .map(|i| {
            let hw = |t: &surface::TrackSurface| t.track_width.map_or(0.0, |w| 0.5 * w.mean);
            let (a, b) = (hw(&surfaces[i - 1]), hw(&surfaces[i]));
            let (sa, sb) = (inp.path.segments[i - 1], inp.path.segments[i]);
            let gap = sa.coords(sb.start).1.abs();
            if a + b <= gap {
                return None;
            }
            deepest(&|k| {
                let p = col_xy(k);
                sa.coords(p).1.abs() <= a && sb.coords(p).1.abs() <= b
            })
        })
        .collect();
    (
        TrackMetrics {
            time: inp.time,
            times_searched: inp.melt.as_ref().map_or(0, |m| m.times),
            remelt_source: inp.melt.as_ref().map_or("none", |m| m.source),
            tracks,
            overlap_remelt_depth,
            particles: counts,
            track_threshold: inp.threshold,
            gap_level: inp.gap_level,
            ripple_method: surface::RIPPLE_METHOD,
            melt_pool_history: inp.pool_history.clone(),
        },
        surfaces,
        classes,
    )
}

/// Index of the track whose axis is nearest a point.
fn nearest(extents: &[particles::TrackExtent], p: [f64; 3]) -> Option<usize> {
    extents.iter().enumerate().min_by(|a, b| a.1.segment.coords([p[0], p[1]]).1.abs().total_cmp(&b.1.segment.coords([p[0], p[1]]).1.abs())).map(|(i, _)| i)
}

/// The metrics and their pictures for a finished run (None: no scan path of straight
/// tracks or no fields). Pictures go to `pictures`.
/// Also each particle's class by id (for the ParaView output).
/// `melted`: ids of particles deleted by melt events (summary.json `melted_ids`).
pub fn for_case(
    env: &Environment,
    case: &Case,
    pictures: &Path,
    melted: &[i64],
) -> Result<Option<(TrackMetrics, Vec<PathBuf>, BTreeMap<i64, particles::Class>)>, String> {
    // A fault here must not cost the run its summary: a panic becomes a warning.
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| for_case_inner(env, case, pictures, melted)))
        .unwrap_or_else(|_| Err("the track metrics failed (a bug: please report it)".into()))
}

fn for_case_inner(
    env: &Environment,
    case: &Case,
    pictures: &Path,
    melted: &[i64],
) -> Result<Option<(TrackMetrics, Vec<PathBuf>, BTreeMap<i64, particles::Class>)>, String> {
    let Some(mut inp) = read_inputs(env, case)? else { return Ok(None) };
    let melted: std::collections::BTreeSet<i64> = melted.iter().copied().collect();
    for p in &mut inp.paths {
        if melted.contains(&p.id) {
            p.present = false;
        }
    }
    let (m, surfaces, classes) = compute(&inp);
    let by_id: BTreeMap<i64, particles::Class> = inp.paths.iter().map(|p| p.id).zip(classes.iter().copied()).collect();
    let mut pics = Vec::new();
    std::fs::create_dir_all(pictures).map_err(|e| format!("cannot create {}: {e}", pictures.display()))?;
    for (name, r) in [
        ("track_top_view.png", plots::top_view(&inp, &surfaces, &pictures.join("track_top_view.png"))),
        ("track_profile.png", plots::profiles(&surfaces, &m, &pictures.join("track_profile.png"))),
        ("particle_classes.png", plots::particle_classes(&inp, &classes, &pictures.join("particle_classes.png"))),
        ("melt_pool_vs_time.png", plots::pool_vs_time(&m.melt_pool_history, &pictures.join("melt_pool_vs_time.png"))),
        ("cross_sections.png", plots::cross_sections(&inp.sections, inp.time, &pictures.join("cross_sections.png"))),
    ] {
        match r {
            Ok(()) => pics.push(pictures.join(name)),
            Err(e) => eprintln!("slm-couple: warning: could not draw {}: {e}", pictures.join(name).display()),
        }
    }
    Ok(Some((m, pics, by_id)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pool_at_measures_a_known_box_of_melt_and_the_picture_data_reads_back() {
        // 4 um cells, 20 x 10 x 10; metal below z = 12 um (the substrate surface at z0 = 0 with
        // a 3-cell-thick layer above it); melt at 2500 K in x 20..60 um, y 8..28 um, z -12..4 um,
        // the metal around at 1000 K. Each end lies between the last molten station and the
        // first cold one, (2500 - 1923)/(2500 - 1000) = 0.3847 of the spacing beyond the last
        // molten centre: the pool 40 - 4 + 2 x 0.3847 x 4 um long. Hot gas (alpha 0) must not
        // count, nor a molten cell (2000 K) that cold stations separate from the pool (x = 78 um).
        let d = 4e-6;
        let mut centres = Vec::new();
        let (mut t, mut a) = (Vec::new(), Vec::new());
        for k in 0..10 {
            for j in 0..10 {
                for i in 0..20 {
                    let c = [(i as f64 + 0.5) * d, (j as f64 + 0.5) * d, (k as f64 - 5.0 + 0.5) * d];
                    let metal = c[2] < 12e-6;
                    let melt = metal && (20e-6..60e-6).contains(&c[0]) && (8e-6..28e-6).contains(&c[1]) && (-12e-6..4e-6).contains(&c[2]);
                    let detached = metal && i == 19 && j == 2 && k == 5;
                    let hot_gas = !metal && c[0] < 8e-6;
                    centres.push(c);
                    a.push(if metal { 1.0 } else { 0.0 });
                    t.push(if melt || hot_gas {
                        2500.0
                    } else if detached {
                        2000.0
                    } else {
                        1000.0
                    });
                }
            }
        }
        let f = (2500.0 - 1923.0) / (2500.0 - 1000.0) * d;
        let p = pool_at(1e-4, &centres, &t, &a, 1923.0, 0.0);
        let (l, w, dep) = (40e-6 - d + 2.0 * f, 20e-6 - d + 2.0 * f, 12e-6 - 0.5 * d + f);
        assert!((p.length - l).abs() < 1e-12 && (p.width - w).abs() < 1e-12 && (p.depth - dep).abs() < 1e-12, "{p:?}: expected {l:e} x {w:e} x {dep:e}");
        let none = pool_at(2e-4, &centres, &vec![300.0; t.len()], &a, 1923.0, 0.0);
        assert_eq!(none, PoolAt { t: 2e-4, length: 0.0, width: 0.0, depth: 0.0 });
        // the picture's data file, parsed back, is the series it was drawn from
        let h = vec![p, none];
        let dir = tempfile::tempdir().unwrap();
        let png = dir.path().join("melt_pool_vs_time.png");
        plots::pool_vs_time(&h, &png).unwrap();
        assert!(std::fs::metadata(&png).unwrap().len() > 1000);
        let csv = std::fs::read_to_string(png.with_extension("csv")).unwrap();
        let back: Vec<Vec<f64>> = csv.lines().skip(1).map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
        assert_eq!(back.len(), 2);
        for (r, p) in back.iter().zip(&h) {
            assert_eq!(r, &vec![p.t, p.length, p.width, p.depth]);
        }
    }

    #[test]
    fn three_tracks_with_overlapping_melt_and_a_particle_stuck_on_the_side() {
        // Three 100 um wide tracks along x at y = 100, 180, 260 um (hatch 80 um: they overlap by
        // 20 um), 30 um high; the melt reached 12 um below z0 under the first, 20 um under the
        // overlap of the second and third.
        let d = 4e-6;
        let (nx, ny) = (100usize, 90usize);
        let xs: Vec<f64> = (0..nx).map(|i| (i as f64 + 0.5) * d).collect();
        let ys: Vec<f64> = (0..ny).map(|j| (j as f64 + 0.5) * d).collect();
        let axes = [100e-6, 180e-6, 260e-6];
        let mut h = Vec::new();
        let mut depth = Vec::new();
        for y in &ys {
            for _ in &xs {
                let on = axes.iter().any(|a| (y - a).abs() <= 50e-6);
                h.push(if on { 30e-6 } else { 0.0 });
                let in23 = (y - axes[1]).abs() <= 50e-6 && (y - axes[2]).abs() <= 50e-6;
                depth.push(if in23 {
                    20e-6
                } else if (y - axes[0]).abs() <= 20e-6 {
                    12e-6
                } else {
                    f64::NAN
                });
            }
        }
        let n = h.len();
        // The substrate's cells, z -40..0 um, as the melt envelope: in a molten column the peak
        // T falls linearly with depth through the liquidus at z = -depth (400 K per cell, so
        // the projection is that line where it crosses), elsewhere 1000 K.
        let (tl, grad) = (1923.0, 1e8);
        let (mut centres, mut column_of, mut peak) = (Vec::new(), Vec::new(), Vec::new());
        for kz in 0..10 {
            let z = -40e-6 + (kz as f64 + 0.5) * d;
            for (k, dep) in depth.iter().enumerate() {
                centres.push([xs[k % nx], ys[k / nx], z]);
                column_of.push(k);
                peak.push(if dep.is_finite() { tl + grad * (z + dep) } else { 1000.0 });
            }
        }
        let melt = MeltEnvelope { centres: std::sync::Arc::new(centres), column_of, peak, liquidus: tl, surface: 0.0, source: "Tpeak", times: 1 };
        let map = HeightMap { xs: xs.clone(), ys: ys.clone(), h, z0: vec![0.0; n], molten: vec![false; n] };
        let segs: Vec<Segment> = axes.iter().map(|a| Segment { start: [20e-6, *a], end: [380e-6, *a] }).collect();
        // One particle of 10 um radius beside the first track's outer edge (y = 50 um), its
        // surface 1 um from it; one far away.
        let p = |id, y: f64| particles::Path { id, first: [200e-6, y, 10e-6], last: [200e-6, y, 10e-6], radius: 10e-6, present: true };
        let inp = Inputs {
            map,
            path: ScanPath { segments: segs, speed: 0.6, starts: vec![0.0; 3], hatch: Some(80e-6) },
            time: 1.0, // long after the three tracks were scanned
            threshold: 2e-6,
            gap_level: 10e-6,
            cell: [d, d, d],
            paths: vec![p(1, 39e-6), p(2, 345e-6)],
            melt: Some(melt),
            pool_history: vec![],
            sections: vec![],
        };
        let (m, _, _) = compute(&inp);
        assert_eq!(m.tracks.len(), 3);
        // Track 1 is 100 um wide (its outer edge free); 2 and 3 are cut at half the hatch
        // from their axes on the shared sides: 40 + 50 and 40 + 40 um.
        let w: Vec<f64> = m.tracks.iter().map(|t| t.track_width.unwrap().mean).collect();
        assert!((w[0] - 90e-6).abs() <= d && (w[1] - 80e-6).abs() <= d && (w[2] - 90e-6).abs() <= d, "{w:?}");
        assert!((m.tracks[0].remelt_depth.unwrap() - 12e-6).abs() < 1e-12, "{:?}", m.tracks[0].remelt_depth);
        assert!((m.tracks[1].remelt_depth.unwrap() - 20e-6).abs() < 1e-12, "{:?}", m.tracks[1].remelt_depth);
        assert!((m.tracks[2].remelt_depth.unwrap() - 20e-6).abs() < 1e-12, "{:?}", m.tracks[2].remelt_depth);
        assert_eq!(m.tracks[0].sticking_particles, 1);
        assert_eq!(m.particles.sticking_particles, 1);
        assert_eq!(m.tracks.iter().map(|t| t.discontinuities.count).sum::<usize>(), 0);
        assert_eq!(m.overlap_remelt_depth.len(), 2);
        assert!((m.overlap_remelt_depth[1].unwrap() - 20e-6).abs() < 1e-12, "{:?}", m.overlap_remelt_depth);
    }

    #[test]
    fn remelt_depth_is_the_deepest_melt_of_the_run_not_of_the_written_times() {
        // A column of 2 um cells, z -40..20 um, metal below z = 0 (the substrate surface),
        // 3 x 3 columns. The melt's peak T falls 300 K per cell (1.5e8 K/m) through the
        // liquidus (1923 K) at a depth D: written time 1 caught it at D = 12 um, the pool then
        // went down to 20 um between the writes, and at the last write (time 2) only 4 um
        // below the surface was still molten. slmFoam's Tpeak held every step's highest
        // metal T: the line through 1923 K at 20 um, capped by nothing. Known answers: the
        // pool history's depths 12 and 4 um, the remelt depth 20 um from Tpeak, and from the
        // written times alone (an older run) the deepest of the history, 12 um. The hot gas
        // above the metal (3000 K) is never melt.
        let (d, tl, grad) = (2e-6, 1923.0, 1.5e8);
        let mut centres = Vec::new();
        let mut column_of = Vec::new();
        for kz in 0..30 {
            for k in 0..9 {
                centres.push([(k % 3) as f64 * d + 0.5 * d, (k / 3) as f64 * d + 0.5 * d, -40e-6 + (kz as f64 + 0.5) * d]);
                column_of.push(k);
            }
        }
        let n = centres.len();
        let metal: Vec<f64> = centres.iter().map(|c| if c[2] < 0.0 { 1.0 } else { 0.0 }).collect();
        let at = |depth: f64| -> Vec<f64> { centres.iter().map(|c| if c[2] < 0.0 { (tl + grad * (c[2] + depth)).max(300.0) } else { 3000.0 }).collect() };
        let (t1, t2) = (at(12e-6), at(4e-6));
        let mut tpeak = at(20e-6);
        for (p, a) in tpeak.iter_mut().zip(&metal) {
            if *a < 0.5 {
                *p = 0.0; // slmFoam: 0 where a cell never held metal
            }
        }
        let history: Vec<PoolAt> = [(1e-4, &t1), (2e-4, &t2)].iter().map(|(t, temp)| pool_at(*t, &centres, temp, &metal, tl, 0.0)).collect();
        assert!((history[0].depth - 12e-6).abs() < 1e-12 && (history[1].depth - 4e-6).abs() < 1e-12, "{history:?}");
        let envelope = |start: Vec<f64>, source| {
            let mut peak = start;
            for temp in [&t1, &t2] {
                raise_envelope(&mut peak, temp, &metal);
            }
            MeltEnvelope { centres: std::sync::Arc::new(centres.clone()), column_of: column_of.clone(), peak, liquidus: tl, surface: 0.0, source, times: 2 }
        };
        let with_tpeak = deepest_melt(&envelope(tpeak, "Tpeak"), &|_| true);
        assert!((with_tpeak - 20e-6).abs() < 1e-12, "remelt depth from Tpeak {with_tpeak:e}, expected 20 um");
        let written = deepest_melt(&envelope(vec![0.0; n], "written times"), &|_| true);
        let deepest_written = history.iter().map(|p| p.depth).fold(0.0, f64::max);
        assert!(
            (written - deepest_written).abs() < 1e-12 && (written - 12e-6).abs() < 1e-12,
            "from the written times {written:e}, the history's deepest {deepest_written:e}"
        );
        // a column the track does not own sees nothing
        assert_eq!(deepest_melt(&envelope(at(20e-6), "Tpeak"), &|_| false), 0.0);
    }
}

/// The pictures of docs/track-metrics.md, drawn by the real plotting code from a synthetic
/// scene with known answers: `cargo test --release -p slm-couple -- --ignored definition_pictures`.
#[cfg(test)]
mod definition_pictures {
    use super::*;

    #[test]
    #[ignore]
    fn definition_pictures() {
        // A 200 um track along x at y = 150 um: 100 um wide, 30 um high, ripples of 40 um
        // wavelength and 4 um amplitude, a 30 um gap at x = 250 um, on 4 um cells.
        let d = 4e-6;
        let (nx, ny) = (100usize, 75usize);
        let xs: Vec<f64> = (0..nx).map(|i| (i as f64 + 0.5) * d).collect();
        let ys: Vec<f64> = (0..ny).map(|j| (j as f64 + 0.5) * d).collect();
        let mut h = Vec::new();
        for y in &ys {
            for x in &xs {
                let across = 1.0 - ((y - 150e-6) / 50e-6).powi(2);
                let gap = (235e-6..265e-6).contains(x);
                h.push(if across > 0.0 && !gap && (50e-6..350e-6).contains(x) {
                    30e-6 * across.sqrt() + 4e-6 * (std::f64::consts::TAU * x / 40e-6).sin() * across.sqrt()
                } else {
                    0.0
                });
            }
        }
        let n = h.len();
        let map = HeightMap { xs, ys, h, z0: vec![0.0; n], molten: vec![false; n] };
        let p = |id, a: [f64; 3], b: [f64; 3], present| particles::Path { id, first: a, last: b, radius: 12e-6, present };
        let paths = vec![
            p(1, [150e-6, 160e-6, 12e-6], [150e-6, 160e-6, 12e-6], false),
            p(2, [200e-6, 215e-6, 12e-6], [205e-6, 250e-6, 12e-6], true),
            p(3, [300e-6, 230e-6, 12e-6], [300e-6, 212e-6, 12e-6], true),
            p(4, [120e-6, 60e-6, 12e-6], [125e-6, 60e-6, 12e-6], true),
            p(5, [280e-6, 90e-6, 12e-6], [290e-6, 95e-6, 45e-6], true),
        ];
        let inp = Inputs {
            map,
            path: ScanPath { segments: vec![Segment { start: [50e-6, 150e-6], end: [350e-6, 150e-6] }], speed: 0.0, starts: vec![0.0], hatch: None },
            time: 0.0,
            threshold: 2e-6,
            gap_level: 12e-6,
            cell: [d; 3],
            paths,
            melt: None,
            pool_history: vec![],
            sections: vec![],
        };
        let (m, surfaces, classes) = compute(&inp);
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/pictures/track-metrics");
        std::fs::create_dir_all(&dir).unwrap();
        plots::top_view(&inp, &surfaces, &dir.join("top_view.png")).unwrap();
        plots::profiles(&surfaces, &m, &dir.join("profile.png")).unwrap();
        plots::particle_classes(&inp, &classes, &dir.join("particle_classes.png")).unwrap();
        println!("{}", report::lines(&m).join("\n"));
    }
}
