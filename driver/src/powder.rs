//! `slm-couple powder CASE`: make the powder bed of a case with LIGGGHTS.
//!
//! Runs the case's `DEM/in.liggghts_init` with slm-dem stand-alone (or under `mpirun -np N`):
//! the script inserts particles of its size-distribution table onto the substrate, lets them
//! settle, removes what lies above the layer top, settles again and writes
//! `DEM/bed/restart.bed` and `DEM/bed/bed.data` (the coupled `in.liggghts_run` reads one of them).
//! Everything the bed is made of is in the script; slm-couple passes only `--var` values
//! (layer, seed, bed_dir) and reads the written bed back: packing fraction (solid volume of
//! the spheres between the substrate and the layer top over the layer volume, sphere caps
//! cut exactly), the sampled size distribution against the script's `#PSD` table, and a
//! histogram picture `pictures/psd.png`.
//!
//! Outputs belong to slm-couple: they are listed in `.slm-couple/powder.json`; a bed that
//! slm-couple did not write is never touched, one it wrote is replaced only with --overwrite.

use crate::error::{CaseError, Failure};
use serde::{Deserialize, Serialize};
use std::collections::BTreeSet;
use std::io::BufRead;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// The options of `slm-couple powder`, parsed by clap straight into this struct (the doc
/// comments are the `--help` text).
#[derive(Debug, Clone, clap::Args)]
pub struct PowderOptions {
    /// Case directory with DEM/in.liggghts_init
    pub case: PathBuf,
    /// Layer thickness, m (default: the script's `variable layer index ...`)
    #[arg(long)]
    pub layer: Option<f64>,
    /// slm-dem ranks (mpirun -np N; 1 runs a singleton)
    #[arg(long, default_value_t = 1)]
    pub procs: i64,
    /// Insertion seed (a prime)
    #[arg(long)]
    pub seed: Option<i64>,
    /// More script variables, NAME=VALUE (passed as `slm-dem --var NAME VALUE`)
    #[arg(long = "var", value_name = "NAME=VALUE", value_parser = name_value)]
    pub vars: Vec<(String, String)>,
    /// The script in DEM/
    #[arg(long, default_value = "in.liggghts_init")]
    pub script: String,
    /// Replace a bed an earlier `slm-couple powder` wrote
    #[arg(long)]
    pub overwrite: bool,
    /// No progress lines
    #[arg(long, short)]
    pub quiet: bool,
}

/// `--var NAME=VALUE`.
fn name_value(s: &str) -> Result<(String, String), String> {
    s.split_once('=').map(|(a, b)| (a.to_string(), b.to_string())).ok_or_else(|| "--var wants NAME=VALUE".to_string())
}

/// What the written bed holds.
#[derive(Debug, Clone, Serialize)]
pub struct PowderReport {
    pub n_particles: usize,
    pub layer: f64,
    pub area: [f64; 2],
    /// Solid volume between z = 0 and the layer top over the layer volume.
    pub packing_fraction: f64,
    /// The same in the interior slab [d_max, layer - d_max] (away from the substrate and the
    /// free surface), when the layer is thicker than 3 d_max.
    pub packing_fraction_interior: Option<f64>,
    pub mean_diameter: f64,
    pub mean_diameter_table: f64,
    /// (radius, number fraction in the bed, number fraction in the table)
    pub histogram: Vec<(f64, f64, f64)>,
    pub top: f64,
    pub settled: bool,
    pub bed: PathBuf,
    pub picture: Option<PathBuf>,
    pub wall: f64,
}

#[derive(Default, Serialize, Deserialize)]
struct PowderManifest {
    written: BTreeSet<String>,
}

fn manifest_file(root: &Path) -> PathBuf {
    root.join(".slm-couple/powder.json")
}

fn load_manifest(root: &Path) -> PowderManifest {
    std::fs::read_to_string(manifest_file(root)).ok().and_then(|s| serde_json::from_str(&s).ok()).unwrap_or_default()
}

fn save_manifest(root: &Path, m: &PowderManifest) -> std::io::Result<()> {
    let f = manifest_file(root);
    std::fs::create_dir_all(f.parent().unwrap())?;
    std::fs::write(&f, serde_json::to_string_pretty(m).unwrap())
}

fn walk(d: &Path, out: &mut Vec<PathBuf>) {
    if let Ok(rd) = std::fs::read_dir(d) {
        for e in rd.flatten() {
            if e.path().is_dir() {
                walk(&e.path(), out);
            } else {
                out.push(e.path());
            }
        }
    }
}

/// The `#PSD radius fraction` lines of a script: the number-based size distribution table.
pub fn psd_table(script: &str) -> Vec<(f64, f64)> {
    script
        .lines()
        .filter_map(|l| {
            let mut it = l.trim().strip_prefix("#PSD")?.split_whitespace();
            Some((it.next()?.parse().ok()?, it.next()?.parse().ok()?))
        })
        .collect()
}

/// Number-mean diameter of a table.
pub fn table_mean_diameter(t: &[(f64, f64)]) -> f64 {
    let w: f64 = t.iter().map(|p| p.1).sum();
    t.iter().map(|(r, f)| 2.0 * r * f).sum::<f64>() / w
}

/// The default of `variable NAME index VALUE` in a script.
fn script_default(script: &str, name: &str) -> Option<String> {
    script.lines().find_map(|l| {
        let w: Vec<&str> = l.split('#').next()?.split_whitespace().collect();
        (w.len() >= 4 && w[0] == "variable" && w[1] == name && w[2] == "index").then(|| w[3].to_string())
    })
}

/// One particle of a LIGGGHTS data file (atom_style granular).
#[derive(Debug, Clone, Copy)]
#[allow(dead_code)] // id and density: for callers that look particles up
pub struct Grain {
    pub id: i64,
    pub radius: f64,
    pub density: f64,
    pub x: [f64; 3],
}

/// Box and Atoms of a `write_data` file (granular: id type diameter density x y z ...).
pub fn read_data(text: &str) -> Option<([f64; 3], [f64; 3], Vec<Grain>)> {
    let (mut lo, mut hi) = ([0.0; 3], [0.0; 3]);
    let mut lines = text.lines();
    let mut grains = Vec::new();
    while let Some(l) = lines.next() {
        let w: Vec<&str> = l.split_whitespace().collect();
        for (k, tag) in ["xlo", "ylo", "zlo"].iter().enumerate() {
            if w.len() >= 4 && w[2] == *tag {
                lo[k] = w[0].parse().ok()?;
                hi[k] = w[1].parse().ok()?;
            }
        }
        if w.first() == Some(&"Atoms") {
            let mut started = false;
            for l in lines.by_ref() {
                let w: Vec<&str> = l.split_whitespace().collect();
                if w.is_empty() {
                    if started {
                        break;
                    }
                    continue;
                }
                started = true;
                if w.len() < 7 {
                    return None;
                }
                let f = |i: usize| w[i].parse::<f64>().ok();
                grains.push(Grain { id: w[0].parse().ok()?, radius: f(2)? / 2.0, density: f(3)?, x: [f(4)?, f(5)?, f(6)?] });
            }
            break;
        }
    }
    Some((lo, hi, grains))
}

/// Volume of a sphere (radius r, centre height zc) below the plane z.
fn below(r: f64, zc: f64, z: f64) -> f64 {
    let d = z - zc;
    if d <= -r {
        0.0
    } else if d >= r {
        4.0 / 3.0 * std::f64::consts::PI * r.powi(3)
    } else {
        let h = r + d;
        std::f64::consts::PI * h * h * (3.0 * r - h) / 3.0
    }
}

/// Solid volume fraction of the slab z0 < z < z1 over an area (sphere caps cut exactly).
pub fn slab_fraction(g: &[Grain], area: f64, z0: f64, z1: f64) -> f64 {
    g.iter().map(|p| below(p.radius, p.x[2], z1) - below(p.radius, p.x[2], z0)).sum::<f64>() / (area * (z1 - z0))
}

fn bad(msg: String) -> Failure {
    Failure::Case(CaseError::Results(msg))
}

pub fn powder(o: &PowderOptions) -> Result<PowderReport, Failure> {
    let t0 = std::time::Instant::now();
    let root = &o.case;
    if !root.is_dir() {
        return Err(Failure::Case(CaseError::NoCase(root.clone())));
    }
    let dem = root.join("DEM");
    let script_path = dem.join(&o.script);
    let script = std::fs::read_to_string(&script_path)
        .map_err(|_| Failure::Case(CaseError::Missing { path: root.clone(), what: format!("DEM/{} (the powder-bed script)", o.script) }))?;
    let table = psd_table(&script);
    if table.is_empty() || table.iter().any(|(r, f)| !(*r > 0.0) || !(*f >= 0.0)) {
        return Err(Failure::Case(CaseError::File {
            file: script_path.clone(),
            message: "no valid size-distribution table: lines `#PSD <radius m> <number fraction>` (the same radii and fractions as its particletemplate/particledistribution fixes)".into(),
        }));
    }
    let layer = match o.layer {
        Some(l) => l,
        None => script_default(&script, "layer")
            .and_then(|v| v.parse().ok())
            .ok_or_else(|| Failure::Case(CaseError::File { file: script_path.clone(), message: "no `variable layer index <m>`; pass --layer".into() }))?,
    };
    if !(layer > 0.0 && layer < 1.0) {
        return Err(bad(format!("--layer {layer}: a layer thickness in metres (e.g. 5.5e-5)")));
    }
    if o.procs < 1 {
        return Err(bad(format!("--procs {}: at least 1", o.procs)));
    }
    let env = crate::env::Environment::discover();
    let slm_dem = env.slm_dem.clone().ok_or_else(|| Failure::Environment("slm-dem is not built (scripts/setup.sh)".into()))?;

    // Outputs: DEM/bed/ and pictures/psd.png, only if slm-couple wrote what is there.
    let bed_rel = "DEM/bed";
    let pic_rel = "pictures/psd.png";
    let bed_dir = root.join(bed_rel);
    let mut m = load_manifest(root);
    let mut existing = Vec::new();
    walk(&bed_dir, &mut existing);
    if root.join(pic_rel).exists() {
        existing.push(root.join(pic_rel));
    }
    let rel = |p: &Path| p.strip_prefix(root).unwrap().to_string_lossy().to_string();
    let foreign: Vec<String> = existing.iter().map(|p| rel(p)).filter(|r| !m.written.contains(r)).collect();
    if !foreign.is_empty() {
        return Err(bad(format!("{}: {} not written by slm-couple powder and would be overwritten; move them away", root.display(), foreign.join(", "))));
    }
    if !existing.is_empty() {
        if !o.overwrite {
            return Err(bad(format!(
                "{}: has a bed from an earlier `slm-couple powder` ({}); pass --overwrite to replace it",
                root.display(),
                existing.iter().map(|p| rel(p)).collect::<Vec<_>>().join(", ")
            )));
        }
        for p in &existing {
            std::fs::remove_file(p)?;
            m.written.remove(&rel(p));
        }
        save_manifest(root, &m)?;
    }
    std::fs::create_dir_all(&bed_dir)?;

    let mut args: Vec<String> = vec![
        "--case".into(),
        root.to_string_lossy().into(),
        "--script".into(),
        o.script.clone(),
        "--log".into(),
        "bed/log.in.liggghts_init".into(),
        "--var".into(),
        "layer".into(),
        format!("{layer:e}"),
        "--var".into(),
        "bed_dir".into(),
        "bed".into(),
    ];
    if let Some(s) = o.seed {
        args.extend(["--var".into(), "seed".into(), s.to_string()]);
    }
    for (k, v) in &o.vars {
        args.extend(["--var".into(), k.clone(), v.clone()]);
    }
    let mut cmd = if o.procs > 1 {
        let mut c = Command::new("mpirun");
        c.args(["-np", &o.procs.to_string()]).arg(&slm_dem);
        c
    } else {
        Command::new(&slm_dem)
    };
    cmd.args(&args).stdout(Stdio::piped()).stderr(Stdio::piped());
    if unsafe { libc::geteuid() } == 0 {
        cmd.env("OMPI_ALLOW_RUN_AS_ROOT", "1").env("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1");
    }
    // What LIGGGHTS writes is ours from here on (also when it fails half-way).
    for f in ["DEM/bed/log.in.liggghts_init", "DEM/bed/restart.bed", "DEM/bed/bed.data", "DEM/bed/powder.json", pic_rel] {
        m.written.insert(f.to_string());
    }
    save_manifest(root, &m)?;
    if !o.quiet {
        println!("slm-couple powder: {} (layer {layer:e} m, {} rank(s))", script_path.display(), o.procs);
    }
    let mut child = cmd.spawn().map_err(|e| Failure::Environment(format!("cannot start {}: {e}", slm_dem.display())))?;
    let registered = crate::children::Registered::new(&child);
    let stderr = child.stderr.take().unwrap();
    let err_thread = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = std::io::Read::read_to_string(&mut std::io::BufReader::new(stderr), &mut s);
        s
    });
    let mut settled = Vec::new();
    for line in std::io::BufReader::new(child.stdout.take().unwrap()).lines().map_while(Result::ok) {
        if line.starts_with("slm-powder:") {
            if !o.quiet {
                println!("  {line}");
            }
            settled.push(line);
        }
    }
    let status = child.wait()?;
    drop(registered);
    let err = err_thread.join().unwrap_or_default();
    crate::children::check_stop("slm-dem")?;
    if !status.success() {
        return Err(Failure::program(format!("slm-dem {}", script_path.display()), &o.case, status, err.trim_end()));
    }
    // Every "settled" line: "... ke <E> J (stop <S> J)"; settled if the last has E < S.
    let is_settled = settled.last().is_some_and(|l| {
        let w: Vec<&str> = l.split_whitespace().collect();
        let num = |key: &str| w.iter().position(|x| *x == key).and_then(|i| w.get(i + 1)).and_then(|v| v.trim_start_matches('(').parse::<f64>().ok());
        matches!((num("ke"), num("(stop")), (Some(e), Some(s)) if e < s)
    });
    let data_file = bed_dir.join("bed.data");
    for f in ["restart.bed", "bed.data"] {
        if !bed_dir.join(f).is_file() {
            return Err(Failure::output(
                &bed_dir.join(f),
                format!(
                    "{} did not write it (the script must end with `write_restart ${{bed_dir}}/restart.bed` and `write_data ${{bed_dir}}/bed.data`)",
                    script_path.display()
                ),
            ));
        }
    }
    let (lo, hi, grains) = read_data(&std::fs::read_to_string(&data_file)?).ok_or_else(|| Failure::output(&data_file, "cannot read its Atoms section"))?;
    if grains.is_empty() {
        return Err(Failure::output(&data_file, "the bed has no particles"));
    }
    let area = [hi[0] - lo[0], hi[1] - lo[1]];
    let a = area[0] * area[1];
    let packing = slab_fraction(&grains, a, lo[2], lo[2] + layer);
    let dmax = 2.0 * grains.iter().map(|g| g.radius).fold(0.0, f64::max);
    let interior = (layer > 3.0 * dmax).then(|| slab_fraction(&grains, a, lo[2] + dmax, lo[2] + layer - dmax));
    let n = grains.len();
    let mean_d = grains.iter().map(|g| 2.0 * g.radius).sum::<f64>() / n as f64;
    let wsum: f64 = table.iter().map(|t| t.1).sum();
    let histogram: Vec<(f64, f64, f64)> = table
        .iter()
        .map(|&(r, f)| {
            let c = grains.iter().filter(|g| (g.radius - r).abs() <= 1e-3 * r).count();
            (r, c as f64 / n as f64, f / wsum)
        })
        .collect();
    let unmatched = n - grains.iter().filter(|g| table.iter().any(|&(r, _)| (g.radius - r).abs() <= 1e-3 * r)).count();
    let top = grains.iter().map(|g| g.x[2] + g.radius).fold(f64::MIN, f64::max);

    let pic = root.join(pic_rel);
    std::fs::create_dir_all(pic.parent().unwrap())?;
    let picture = match crate::pictures::size_histogram(&histogram, &pic).map_err(|e| e.to_string()) {
        Ok(()) => Some(pic),
        Err(e) => {
            eprintln!("slm-couple powder: warning: no picture ({e})");
            None
        }
    };
    let report = PowderReport {
        n_particles: n,
        layer,
        area,
        packing_fraction: packing,
        packing_fraction_interior: interior,
        mean_diameter: mean_d,
        mean_diameter_table: table_mean_diameter(&table),
        histogram,
        top,
        settled: is_settled,
        bed: bed_dir.join("restart.bed"),
        picture,
        wall: t0.elapsed().as_secs_f64(),
    };
    std::fs::write(bed_dir.join("powder.json"), serde_json::to_string_pretty(&report).unwrap())?;
    if !o.quiet {
        println!("slm-couple powder: {n} particles on {:.3e} m x {:.3e} m, bed top {:.3e} m", area[0], area[1], top);
        println!("  packing fraction (0 < z < layer {layer:.3e} m): {packing:.4}");
        if let Some(p) = interior {
            println!("  packing fraction (interior {:.3e} < z < {:.3e} m): {p:.4}", dmax, layer - dmax);
        }
        println!(
            "  mean diameter {:.3} um (table {:.3} um, {:+.2} %)",
            mean_d * 1e6,
            report.mean_diameter_table * 1e6,
            100.0 * (mean_d / report.mean_diameter_table - 1.0)
        );
        println!("  radius_um  bed_fraction  table_fraction");
        for (r, b, t) in &report.histogram {
            println!("  {:9.2}  {b:12.4}  {t:14.4}", r * 1e6);
        }
        if unmatched > 0 {
            println!("  ({unmatched} particles with a radius not in the table)");
        }
        if !is_settled {
            println!("  warning: the bed did not settle within the script's max_chunks (kinetic energy above ke_stop)");
        }
        println!("  bed: {}", report.bed.display());
        if let Some(p) = &report.picture {
            println!("  picture: {}", p.display());
        }
    }
    Ok(report)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn psd_and_caps() {
        let t = psd_table("#PSD 1e-5 0.5\n# x\n#PSD 2e-5 0.5\n");
        assert_eq!(t.len(), 2);
        assert!((table_mean_diameter(&t) - 3e-5).abs() < 1e-15);
        // A sphere cut through its centre: half the volume.
        let v = below(1.0, 0.0, 0.0);
        assert!((v - 2.0 / 3.0 * std::f64::consts::PI).abs() < 1e-12);
        assert_eq!(script_default("variable        layer index 5.5e-5  # m", "layer").as_deref(), Some("5.5e-5"));
    }
}
