//! `slm-couple resize CASE --cell-size H --out DIR`: a copy of a case at another cell size
//! (the paper's 4 um), with what depends on the cell size scaled with it: the block mesh's
//! cell counts, the time-step limits, the coupling interval, the decomposition; optionally
//! a larger x-y domain (--length, --width) with the powder bed's extent. Prints the cells,
//! the estimated memory and core-hours.

use crate::case::{whole_ratio, Case, Overrides};
use crate::env::Environment;
use crate::error::{CaseError, Failure};
use crate::foamdict::FoamDict;
use crate::liggghts_script::set_index_variable;
use std::path::{Path, PathBuf};

#[derive(Debug, clap::Args)]
pub struct ResizeOptions {
    /// The case to copy
    pub case: PathBuf,
    /// The new cell size, m (cubic cells)
    #[arg(long)]
    pub cell_size: f64,
    /// Where the copy goes (must not exist)
    #[arg(long)]
    pub out: PathBuf,
    /// New domain length in x, m (default: the case's); the bed's extent follows
    #[arg(long)]
    pub length: Option<f64>,
    /// New domain width in y, m (default: the case's); the bed's extent follows
    #[arg(long)]
    pub width: Option<f64>,
    /// slmFoam ranks of the copy (default: the case's ranks times the growth in cells,
    /// so that each rank keeps its number of cells)
    #[arg(long)]
    pub procs: Option<i64>,
}

/// slmFoam CPU per cell and CFD step, core-s: 0.5 s a step of 50,000 cells on this
/// project's 2-core Xeon at 2.6 GHz, the work CPU (outside MPI waits) of the whole paper
/// track, 492.7 / 509.7 / 574.8 s over 996 / 1056 / 1121 steps at 150 / 200 / 300 W
/// (tutorials/paper/singleTrack, docs/paper-track.md). The 1.1 s used before included the
/// ranks' polling under a load of 15-20 and was about 2.2x high.
pub const CPU_PER_CELL_STEP: f64 = 0.5 / 50_000.0;
/// Memory per cell and per slmFoam rank, bytes: the line through two peak resident sizes
/// (VmHWM) of slmFoam ranks measured here (docs/track-metrics.md, "resize"): 204 MB for
/// 8,000 cells (tutorials/fallingParticles, 1 rank) and 380 MB for 36,000 cells a rank
/// (tutorials/paper/powderMotion, 2 ranks, every term on).
pub const BYTES_PER_CELL: f64 = 6.3e3;
pub const BYTES_PER_RANK: f64 = 1.54e8;
/// Fewest cells per smallest particle diameter (docs/track-metrics.md says why diameter).
pub const MIN_CELLS_PER_SMALLEST_DIAMETER: f64 = 3.0;

fn bad(file: &Path, entry: &str, problem: impl Into<String>) -> Failure {
    Failure::Case(CaseError::entry(file, entry, problem))
}

/// The single hex block of a blockMeshDict: cell counts and the x, y, z extents (m).
struct Block {
    counts: [i64; 3],
    lo: [f64; 3],
    hi: [f64; 3],
}

fn numbers(s: &str) -> Vec<f64> {
    s.split(|c: char| c == '(' || c == ')' || c.is_whitespace()).filter_map(|x| x.parse().ok()).collect()
}

fn read_block(env: &Environment, dict: &Path) -> Result<Block, Failure> {
    let d = FoamDict::open(env, dict)?;
    let scale = match d.scalar("scale", "a number")? {
        Some(s) => s,
        None => d.scalar("convertToMeters", "a number")?.unwrap_or(1.0),
    };
    let blocks = d.value("blocks")?.ok_or_else(|| bad(dict, "blocks", "missing"))?;
    let hexes = blocks.matches("hex").count();
    if hexes != 1 || !blocks.contains("simpleGrading") {
        return Err(bad(dict, "blocks", format!("expected one hex block with simpleGrading (1 1 1), found {hexes} hex blocks: {blocks}")));
    }
    let after = blocks.split("hex").nth(1).unwrap_or("");
    let nums = numbers(after);
    // hex (8 vertex labels) (nx ny nz) simpleGrading (gx gy gz)
    if nums.len() < 14 || nums[11..14].iter().any(|g| (*g - 1.0).abs() > 1e-12) {
        return Err(bad(dict, "blocks", format!("expected 'hex (8 labels) (nx ny nz) simpleGrading (1 1 1)', found {blocks}")));
    }
    let counts = [nums[8] as i64, nums[9] as i64, nums[10] as i64];
    let verts = numbers(&d.value("vertices")?.ok_or_else(|| bad(dict, "vertices", "missing"))?);
    if verts.len() < 24 || verts.len() % 3 != 0 {
        return Err(bad(dict, "vertices", "expected a list of (x y z) points"));
    }
    let mut lo = [f64::MAX; 3];
    let mut hi = [f64::MIN; 3];
    for v in verts.chunks(3) {
        for k in 0..3 {
            lo[k] = lo[k].min(v[k] * scale);
            hi[k] = hi[k].max(v[k] * scale);
        }
    }
    Ok(Block { counts, lo, hi })
}

/// The text of a blockMeshDict with the block's cell counts replaced (the first "(nx ny nz)"
/// after "hex (...)"), and the vertices' x and y scaled from the low corner by `fx`, `fy`.
fn rewrite_block(text: &str, old: [i64; 3], new: [i64; 3]) -> Option<String> {
    let hex = text.find("hex")?;
    let rest = &text[hex..];
    let first_close = rest.find(')')?;
    let counts_at = rest[first_close + 1..].find('(')? + first_close + 1;
    let counts_end = rest[counts_at..].find(')')? + counts_at;
    let found: Vec<i64> = rest[counts_at + 1..counts_end].split_whitespace().filter_map(|x| x.parse().ok()).collect();
    if found != old {
        return None; // macros: not rewritten by text
    }
    Some(format!("{}({} {} {}){}", &text[..hex + counts_at], new[0], new[1], new[2], &rest[counts_end + 1..]))
}

fn rewrite_vertices(text: &str, scale: f64, lo: [f64; 3], f: [f64; 2]) -> Option<String> {
    let v = text.find("vertices")?;
    let open = text[v..].find('(')? + v;
    // The list ends at the ')' that closes `open`.
    let mut depth = 0;
    let mut close = None;
    for (i, c) in text[open..].char_indices() {
        match c {
            '(' => depth += 1,
            ')' => {
                depth -= 1;
                if depth == 0 {
                    close = Some(open + i);
                    break;
                }
            }
            _ => {}
        }
    }
    let close = close?;
    let body = &text[open + 1..close];
    let mut out = String::from("(\n");
    for line in body.lines() {
        let l = line.trim();
        if !l.starts_with('(') {
            continue;
        }
        let n = numbers(l);
        if n.len() != 3 {
            return None;
        }
        let x = (lo[0] + (n[0] * scale - lo[0]) * f[0]) / scale;
        let y = (lo[1] + (n[1] * scale - lo[1]) * f[1]) / scale;
        out.push_str(&format!("    ({} {} {})\n", fmt(x), fmt(y), fmt(n[2])));
    }
    out.push(')');
    Some(format!("{}{}{}", &text[..open], out, &text[close + 1..]))
}

fn fmt(v: f64) -> String {
    let s = format!("{:.9}", v);
    let s = s.trim_end_matches('0').trim_end_matches('.').to_string();
    if s == "-0" {
        "0".into()
    } else {
        s
    }
}

fn set(env: &Environment, file: &Path, entry: &str, value: &str) -> Result<(), Failure> {
    let out = env.foam_dictionary_command(file.parent().unwrap_or(Path::new("/"))).args(["-entry", entry, "-set", value]).arg(file).output()?;
    if !out.status.success() {
        return Err(Failure::Entry {
            file: file.to_path_buf(),
            entry: entry.into(),
            message: format!("foamDictionary -set {value} failed: {}", String::from_utf8_lossy(&out.stderr)),
        });
    }
    Ok(())
}

/// The smallest particle radius of the case's powder: the #PSD table of its bed script.
fn smallest_radius(case: &Case) -> Option<(f64, PathBuf)> {
    for s in ["in.liggghts_init", case.dem_script.file_name()?.to_str()?] {
        let p = case.dem_dir.join(s);
        if let Ok(t) = std::fs::read_to_string(&p) {
            let tab = crate::powder::psd_table(&t);
            if let Some(r) = tab.iter().map(|x| x.0).reduce(f64::min) {
                return Some((r, p));
            }
        }
    }
    None
}

/// Check that every track of the scan path lies in the x-y domain.
fn check_path(env: &Environment, cfd: &Path, lo: [f64; 3], hi: [f64; 3]) -> Result<(), Failure> {
    let file = cfd.join("constant/slmProperties");
    let Some(path) = crate::metrics::scan_path(env, cfd).map_err(|e| bad(&file, "laser/path", e))? else { return Ok(()) };
    let inside = |p: [f64; 2]| p[0] >= lo[0] - 1e-12 && p[0] <= hi[0] + 1e-12 && p[1] >= lo[1] - 1e-12 && p[1] <= hi[1] + 1e-12;
    for (i, s) in path.segments.iter().enumerate() {
        if !inside(s.start) || !inside(s.end) {
            let (entry, what) = match path.hatch {
                Some(h) => ("laser/path/hatch", format!("hatch {h:e} m puts track {} of {} at ({:e} {:e}) .. ({:e} {:e}) m, outside the domain x {:e} .. {:e}, y {:e} .. {:e} m; expected a hatch that keeps all tracks inside", i + 1, path.segments.len(), s.start[0], s.start[1], s.end[0], s.end[1], lo[0], hi[0], lo[1], hi[1])),
                None => ("laser/path", format!("the track ({:e} {:e}) .. ({:e} {:e}) m leaves the domain x {:e} .. {:e}, y {:e} .. {:e} m", s.start[0], s.start[1], s.end[0], s.end[1], lo[0], hi[0], lo[1], hi[1])),
            };
            return Err(bad(&file, entry, what));
        }
    }
    Ok(())
}

pub struct Estimate {
    pub cells: i64,
    pub steps: f64,
    pub memory_bytes: f64,
    pub core_hours: f64,
}

/// Cells, CFD steps to endTime at the capillary limit scaled from `dt_old` as h^1.5
/// (Brackbill's limit), memory and slmFoam core-hours.
pub fn estimate(cells: i64, ranks: i64, end_time: f64, dt: f64) -> Estimate {
    let steps = (end_time / dt).ceil();
    Estimate {
        cells,
        steps,
        memory_bytes: ranks as f64 * BYTES_PER_RANK + cells as f64 * BYTES_PER_CELL,
        core_hours: cells as f64 * steps * CPU_PER_CELL_STEP / 3600.0,
    }
}

pub fn resize(o: &ResizeOptions) -> Result<(), Failure> {
    let env = Environment::discover();
    let case = Case::load(&env, &o.case, &Overrides::default())?;
    let dict = case.cfd.join("system/blockMeshDict");
    let h = o.cell_size;
    if !(h > 0.0 && h.is_finite()) {
        return Err(Failure::Case(CaseError::entry(Path::new("--cell-size"), "cell size", format!("{h} is not a positive length in m"))));
    }
    if o.out.exists() {
        return Err(Failure::Case(CaseError::entry(&o.out, "--out", "exists already; expected a new directory")));
    }
    let b = read_block(&env, &dict)?;
    let old_h: Vec<f64> = (0..3).map(|k| (b.hi[k] - b.lo[k]) / b.counts[k] as f64).collect();
    // The new extents and counts: each extent a whole number of cells.
    let ext = [o.length.unwrap_or(b.hi[0] - b.lo[0]), o.width.unwrap_or(b.hi[1] - b.lo[1]), b.hi[2] - b.lo[2]];
    let mut counts = [0i64; 3];
    for k in 0..3 {
        counts[k] = whole_ratio(ext[k], h).ok_or_else(|| {
            Failure::Case(CaseError::entry(
                Path::new("--cell-size"),
                "cell size",
                format!("{h:e} m does not divide the domain's {} extent {:e} m into whole cells", ["x", "y", "z"][k], ext[k]),
            ))
        })?;
    }
    if let Some((r, script)) = smallest_radius(&case) {
        let per = 2.0 * r / h;
        if per < MIN_CELLS_PER_SMALLEST_DIAMETER {
            return Err(Failure::Case(CaseError::entry(
                Path::new("--cell-size"),
                "cell size",
                format!("{h:e} m leaves {per:.2} cells across the smallest particle (radius {r:e} m, {}); expected at least {MIN_CELLS_PER_SMALLEST_DIAMETER}, a cell size of at most {:e} m", script.display(), 2.0 * r / MIN_CELLS_PER_SMALLEST_DIAMETER),
            )));
        }
    }
    let hi = [b.lo[0] + ext[0], b.lo[1] + ext[1], b.hi[2]];
    check_path(&env, &case.cfd, b.lo, hi)?;
    let ratio = h / old_h[0];
    let cells: i64 = counts.iter().product();
    let old_cells: i64 = b.counts.iter().product();
    let ranks = o.procs.unwrap_or_else(|| ((case.cfd_procs as f64) * cells as f64 / old_cells as f64).ceil().max(1.0) as i64);
    if ranks < 1 {
        return Err(Failure::Case(CaseError::entry(Path::new("--procs"), "procs", format!("{ranks}: expected at least 1"))));
    }

    // The copy, without results.
    crate::preprocess::copy_dir(&case.root, &o.out)?;
    let out_cfd = o.out.join("CFD");
    for e in std::fs::read_dir(&out_cfd)?.flatten() {
        let n = e.file_name().to_string_lossy().to_string();
        let result =
            n.parse::<f64>().map_or(n.starts_with("processor") || n == "postProcessing" || n == "VTK", |t| t != 0.0 || out_cfd.join("0.orig").is_dir());
        if result && e.path().is_dir() {
            std::fs::remove_dir_all(e.path())?;
        }
    }
    let _ = std::fs::remove_dir_all(out_cfd.join("constant/polyMesh"));
    for f in ["summary.json", "particles.csv", "report.md", "manifest.json"] {
        let _ = std::fs::remove_file(o.out.join(f));
    }
    for e in std::fs::read_dir(&o.out)?.flatten() {
        if e.file_name().to_string_lossy().starts_with("log.") {
            let _ = std::fs::remove_file(e.path());
        }
    }
    let _ = std::fs::remove_dir_all(o.out.join("checkpoints"));

    // Mesh.
    let out_dict = out_cfd.join("system/blockMeshDict");
    let text = std::fs::read_to_string(&out_dict)?;
    let mut text = rewrite_block(&text, b.counts, counts)
        .ok_or_else(|| bad(&dict, "blocks", "the cell counts are not plain numbers after 'hex (...)' (macros?): set them by hand"))?;
    let domain_changed = (ext[0] - (b.hi[0] - b.lo[0])).abs() > 1e-12 || (ext[1] - (b.hi[1] - b.lo[1])).abs() > 1e-12;
    if domain_changed {
        let d = FoamDict::open(&env, &dict)?;
        let scale = d.scalar("scale", "a number")?.or(d.scalar("convertToMeters", "a number")?).unwrap_or(1.0);
        let f = [ext[0] / (b.hi[0] - b.lo[0]), ext[1] / (b.hi[1] - b.lo[1])];
        text = rewrite_vertices(&text, scale, b.lo, f).ok_or_else(|| bad(&dict, "vertices", "not a plain list of (x y z): set the domain by hand"))?;
    }
    std::fs::write(&out_dict, text)?;

    // Time-step limits: the capillary limit goes as h^1.5, the Courant limit as h; the
    // larger (capillary) exponent keeps maxDeltaT above slmFoam's own capillary limit.
    let control = out_cfd.join("system/controlDict");
    let cd = FoamDict::open(&env, &case.cfd.join("system/controlDict"))?;
    let cap = ratio.powf(1.5);
    let mut dt_limit = f64::NAN;
    for e in ["deltaT", "maxDeltaT"] {
        if let Some(v) = cd.scalar(e, "s")? {
            set(&env, &control, e, &format!("{:e}", v * cap))?;
            if e == "maxDeltaT" {
                dt_limit = v * cap;
            }
        }
    }
    // Coupling interval: the particles move the same fraction of a cell per exchange;
    // a whole number of DEM steps.
    let coupling = out_cfd.join("constant/couplingProperties");
    let mut new_interval = case.coupling_interval;
    if case.dem && case.dem_timestep > 0.0 {
        let n = ((case.coupling_interval * ratio) / case.dem_timestep).round().max(1.0);
        new_interval = n * case.dem_timestep;
        set(&env, &coupling, "couplingInterval", &format!("{:e}", new_interval))?;
    }
    set(&env, &coupling, "cfdProcs", &ranks.to_string())?;

    // Decomposition: the ranks along the direction the case split most (y if none).
    let dec = out_cfd.join("system/decomposeParDict");
    if dec.is_file() {
        let dd = FoamDict::open(&env, &case.cfd.join("system/decomposeParDict"))?;
        let n = dd.value("coeffs/n")?.or(dd.value("simpleCoeffs/n")?).map(|v| numbers(&v)).unwrap_or_default();
        let k = if n.len() == 3 { (0..3).max_by(|a, b| n[*a].total_cmp(&n[*b]).then(b.cmp(a))).unwrap() } else { 1 };
        let mut split = [1i64; 3];
        split[k] = ranks;
        set(&env, &dec, "numberOfSubdomains", &ranks.to_string())?;
        let key = if dd.value("coeffs")?.is_some() { "coeffs/n" } else { "simpleCoeffs/n" };
        set(&env, &dec, key, &format!("({} {} {})", split[0], split[1], split[2]))?;
    }

    // The bed's extent: the DEM scripts' lx, ly; a bed made for the old domain is removed.
    if domain_changed {
        for s in ["in.liggghts_init", "in.liggghts_run"] {
            let p = o.out.join("DEM").join(s);
            if let Ok(t) = std::fs::read_to_string(&p) {
                let t = set_index_variable(&t, "lx", &format!("{:e}", ext[0]))
                    .and_then(|t| set_index_variable(&t, "ly", &format!("{:e}", ext[1])))
                    .ok_or_else(|| bad(&p, "variable lx/ly", "expected 'variable lx index ...' and 'variable ly index ...' (the bed's extent)"))?;
                std::fs::write(&p, t)?;
            }
        }
        let _ = std::fs::remove_dir_all(o.out.join("DEM/bed"));
    }

    let end = case.end_time - case.start_time;
    let dt = if dt_limit.is_finite() { dt_limit.min(4.3e-7 * (h / 8e-6).powf(1.5)) } else { 4.3e-7 * (h / 8e-6).powf(1.5) };
    let est = estimate(cells, ranks, end, dt);
    println!("resize: {} -> {}", case.root.display(), o.out.display());
    println!(
        "cell size {:.4e} m -> {:.4e} m ({:.3}x); cells {} x {} x {} = {} (was {})",
        old_h[0], h, ratio, counts[0], counts[1], counts[2], est.cells, old_cells
    );
    println!(
        "domain {:e} x {:e} x {:e} m{}",
        ext[0],
        ext[1],
        ext[2],
        if domain_changed { " (bed extent lx, ly changed: run `slm-couple powder` on the copy)" } else { "" }
    );
    if let Some(r) = smallest_radius(&case) {
        println!("cells per smallest particle diameter: {:.2}", 2.0 * r.0 / h);
    }
    println!("maxDeltaT/deltaT x {cap:.4} (h^1.5); couplingInterval {:e} s -> {:e} s; slmFoam ranks {ranks}", case.coupling_interval, new_interval);
    println!(
        "estimate: {} CFD steps to endTime at dt {:.3e} s; memory {:.2} GB; slmFoam {:.1} core-hours (CPU_PER_CELL_STEP {:.2e} core-s, measured on 50,000 cells, docs/paper-track.md)",
        est.steps, dt, est.memory_bytes / 1e9, est.core_hours, CPU_PER_CELL_STEP
    );
    println!("  (a lower bound: at the capillary limit throughout; a melt faster than 0.5 h / dt = {:.1} m/s makes the Courant limit smaller)", 0.5 * h / dt);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn block_counts_and_vertices_are_rewritten() {
        let t = "scale 1e-3;\nvertices\n(\n    (0 0 -0.2)\n    (0.4 0 -0.2)\n    (0.4 0.2 0.12)\n);\nblocks\n(\n    hex (0 1 2 3 4 5 6 7) (50 25 40) simpleGrading (1 1 1)\n);\n";
        let r = rewrite_block(t, [50, 25, 40], [100, 50, 80]).unwrap();
        assert!(r.contains("hex (0 1 2 3 4 5 6 7) (100 50 80) simpleGrading (1 1 1)"), "{r}");
        assert!(rewrite_block(t, [1, 2, 3], [1, 2, 3]).is_none());
        let v = rewrite_vertices(t, 1e-3, [0.0, 0.0, -2e-4], [2.0, 1.5]).unwrap();
        assert!(v.contains("(0.8 0 -0.2)") && v.contains("(0.8 0.3 0.12)"), "{v}");
    }

    #[test]
    fn script_variables_are_set() {
        let t = set_index_variable("variable        lx index 4e-4    # x\nvariable ly index 2e-4\n", "lx", "8e-4").unwrap();
        assert!(t.starts_with("variable        lx index 8e-4    # x\n"), "{t}");
    }

    #[test]
    fn estimate_scales_with_cells_and_steps() {
        let e = estimate(400_000, 8, 3.4e-4, 1.52e-7);
        assert_eq!(e.steps, 2237.0);
        assert!((e.core_hours - 400_000.0 * 2237.0 * CPU_PER_CELL_STEP / 3600.0).abs() < 1e-9);
    }
}
