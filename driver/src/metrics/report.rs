//! `slm-couple report CASE`: the track metrics of a finished run (printed, into
//! summary.json's `track_metrics` and CASE/report.md with the scene, pictures and costs) and
//! the scene's melt pool again on the current measure (summary.json `scene.melt_pool`);
//! `--compare CASE...`: one table of the cases side by side.

use super::TrackMetrics;
use crate::case::{Case, Overrides};
use crate::env::Environment;
use crate::error::{CaseError, Failure};
use crate::foamdict::FoamDict;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

#[derive(Debug, clap::Args)]
pub struct ReportOptions {
    /// The case directory (after `slm-couple run`)
    pub case: PathBuf,
    /// More cases to compare with CASE: writes a table of their metrics to --out
    #[arg(long, num_args = 1..)]
    pub compare: Vec<PathBuf>,
    /// Where the comparison table goes (with --compare)
    #[arg(long, default_value = "compare.md")]
    pub out: PathBuf,
}

fn um(v: Option<f64>) -> String {
    v.map_or("-".into(), |v| format!("{:.2}", v * 1e6))
}

/// A track's cells after its width and height, in both the report's and the comparison's
/// table: remelt depth | ripple wavelength / amplitude | Sa / Sq | gaps: count, length |
/// sticking particles (lengths in um).
fn surface_cells(t: &super::TrackFigures) -> String {
    format!(
        "{} | {} / {} | {} / {} | {}, {:.1} | {}",
        um(t.remelt_depth),
        um(t.ripple_wavelength),
        um(t.ripple_amplitude),
        um(t.roughness_sa),
        um(t.roughness_sq),
        t.discontinuities.count,
        t.discontinuities.total_length * 1e6,
        t.sticking_particles
    )
}

/// One line per figure, for the terminal.
pub fn lines(m: &TrackMetrics) -> Vec<String> {
    let mut out = Vec::new();
    for (i, t) in m.tracks.iter().enumerate() {
        let st = |s: Option<super::surface::Stats>| {
            s.map_or("-".into(), |s| format!("mean {:.4e} std {:.4e} min {:.4e} m ({} stations)", s.mean, s.std, s.min, s.samples))
        };
        let o = |v: Option<f64>| v.map_or("-".into(), |v| format!("{v:.4e} m"));
        let k = i + 1;
        out.push(format!("track {k} track_width: {}", st(t.track_width)));
        out.push(format!("track {k} track_height: {}", st(t.track_height)));
        let from = if m.remelt_source == "Tpeak" { String::new() } else { format!(" (the {} written times only: no Tpeak)", m.times_searched) };
        out.push(format!("track {k} remelt_depth: {}{from}", o(t.remelt_depth)));
        out.push(format!("track {k} ripple_wavelength: {}  ripple_amplitude: {}", o(t.ripple_wavelength), o(t.ripple_amplitude)));
        out.push(format!("track {k} roughness_sa: {}  roughness_sq: {}", o(t.roughness_sa), o(t.roughness_sq)));
        out.push(format!("track {k} discontinuities: {} gaps, {:.4e} m in all", t.discontinuities.count, t.discontinuities.total_length));
        out.push(format!("track {k} sticking_particles: {}", t.sticking_particles));
        if t.molten_stations > 0 {
            out.push(format!("track {k}: {} stations still molten at t = {:.4e} s, left out", t.molten_stations, m.time));
        }
    }
    for (i, o) in m.overlap_remelt_depth.iter().enumerate() {
        out.push(format!("tracks {}-{} overlap_remelt_depth: {}", i + 1, i + 2, o.map_or("- (no overlap)".into(), |v| format!("{v:.4e} m"))));
    }
    let p = &m.particles;
    out.push(format!(
        "particles: melted {} swept {} collided {} ejected {} still {}; sticking_particles {}",
        p.melted, p.swept, p.collided, p.ejected, p.still, p.sticking_particles
    ));
    out
}

fn load(env: &Environment, dir: &Path) -> Result<Case, Failure> {
    Ok(Case::load(env, dir, &Overrides::default())?)
}

/// The metrics of a case, written into its summary.json (`track_metrics`) when there is one.
pub fn metrics_of(env: &Environment, case: &Case) -> Result<(TrackMetrics, Vec<PathBuf>), Failure> {
    let sj = case.root.join("summary.json");
    let melted: Vec<i64> = std::fs::read_to_string(&sj)
        .ok()
        .and_then(|s| serde_json::from_str::<serde_json::Value>(&s).ok())
        .and_then(|v| v["melted_ids"].as_array().map(|a| a.iter().filter_map(|x| x.as_i64()).collect()))
        .unwrap_or_default();
    let (m, pics, classes) = super::for_case(env, case, &case.root.join("pictures"), &melted).map_err(|e| Failure::output(&case.cfd, e))?.ok_or_else(|| {
        Failure::Case(CaseError::entry(
            &case.cfd.join("constant/slmProperties"),
            "laser/path",
            "no track metrics: expected a path of type line or tracks and time folders with alpha.metal",
        ))
    })?;
    if let Err(e) = super::paraview::write(&case.root, &case.cfd, &classes) {
        eprintln!("slm-couple: warning: no ParaView particle files: {e}");
    }
    // The scene's melt pool again from the last fields, on the current measure (a run made
    // before the measure changed gets the figure a run made now would report).
    let mut scene = crate::post::Scene::default();
    let pool = crate::post::surface(env, case, &mut scene, &case.root.join("pictures")).ok().map(|_| scene.melt_pool);
    if let Some(Some(p)) = pool {
        println!("melt_pool (summary.json scene): {:.4} x {:.4} x {:.4} um", p[0] * 1e6, p[1] * 1e6, p[2] * 1e6);
    }
    if let Ok(s) = std::fs::read_to_string(&sj) {
        if let Ok(mut v) = serde_json::from_str::<serde_json::Value>(&s) {
            v["track_metrics"] = serde_json::to_value(&m).unwrap_or_default();
            if let (true, Some(p)) = (v["scene"].is_object(), pool) {
                v["scene"]["melt_pool"] = serde_json::to_value(p).unwrap_or_default();
            }
            let tmp = sj.with_extension("json.tmp");
            std::fs::write(&tmp, serde_json::to_string_pretty(&v).unwrap())?;
            std::fs::rename(tmp, &sj)?;
        }
    }
    Ok((m, pics))
}

pub fn report(o: &ReportOptions) -> Result<(), Failure> {
    let env = Environment::discover();
    if !o.compare.is_empty() {
        return compare(&env, o);
    }
    let case = load(&env, &o.case)?;
    let (m, pics) = metrics_of(&env, &case)?;
    for l in lines(&m) {
        println!("{l}");
    }
    let md = markdown(&env, &case, &m, &pics);
    let out = case.root.join("report.md");
    std::fs::write(&out, md)?;
    println!("report: {}", out.display());
    Ok(())
}

fn scene_rows(env: &Environment, case: &Case) -> Vec<(String, String)> {
    let mut rows = Vec::new();
    let slm = FoamDict::open(env, &case.cfd.join("constant/slmProperties")).ok();
    let get = |e: &str| slm.as_ref().and_then(|d| d.value(e).ok().flatten());
    for (label, entry, unit) in [
        ("metal", "metal", ""),
        ("laser power", "laser/power", "W"),
        ("beam radius (1/e^2)", "laser/radius", "m"),
        ("absorption", "laser/absorption", ""),
        ("scan path", "laser/path/type", ""),
        ("scan speed", "laser/path/speed", "m/s"),
        ("track start", "laser/path/start", "m"),
        ("track end", "laser/path/end", "m"),
        ("hatch", "laser/path/hatch", "m"),
        ("tracks", "laser/path/nTracks", ""),
    ] {
        if let Some(v) = get(entry) {
            rows.push((label.to_string(), format!("{v} {unit}").trim().to_string()));
        }
    }
    if let Ok(Some((n, _))) = crate::case::mesh_cells(env, &case.cfd) {
        rows.push(("cells".into(), n.to_string()));
    }
    rows.push(("end time".into(), format!("{:e} s", case.end_time)));
    rows.push(("coupling interval".into(), format!("{:e} s ({} coupling steps)", case.coupling_interval, case.n_coupling_steps)));
    rows.push(("ranks".into(), format!("slmFoam {}, slm-dem {}", case.cfd_procs, case.dem_procs)));
    rows
}

fn costs(case: &Case) -> Vec<String> {
    let Ok(s) = std::fs::read_to_string(case.root.join("summary.json")) else { return vec!["no summary.json".into()] };
    let Ok(v) = serde_json::from_str::<serde_json::Value>(&s) else { return vec!["summary.json unreadable".into()] };
    let mut out = vec![format!(
        "| whole run | wall {:.1} s | steps {} of {} |",
        v["wall_seconds"].as_f64().unwrap_or(f64::NAN),
        v["steps_completed"],
        v["n_coupling_steps"]
    )];
    if let Some(t) = v["ended_solid"]["t"].as_f64() {
        // endWhenSolid: fewer steps than endTime's because the metal was solid, not a failure
        out[0] = format!("{} (endWhenSolid: solid at t = {t:.6e} s, before endTime {:e} s) |", out[0].trim_end_matches(" |"), case.end_time);
    }
    if let Some(p) = v["programs"].as_object() {
        for (name, c) in p {
            let cpu: f64 = c["user_cpu_seconds"].as_array().map_or(0.0, |a| a.iter().filter_map(|x| x.as_f64()).sum());
            out.push(format!(
                "| {name} | {} ranks, {:.1} core-seconds (user CPU) | working wall {:.1} s |",
                c["ranks"],
                cpu,
                c["working_wall_seconds"].as_f64().unwrap_or(f64::NAN)
            ));
        }
    }
    out
}

pub fn markdown(env: &Environment, case: &Case, m: &TrackMetrics, pics: &[PathBuf]) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# Report: {}\n", case.root.display());
    let _ = writeln!(s, "Written by `slm-couple report`; the metrics are defined in docs/track-metrics.md (all lengths in m, tables in um).\n");
    let _ = writeln!(s, "## Scene\n\n| | |\n| --- | --- |");
    for (k, v) in scene_rows(env, case) {
        let _ = writeln!(s, "| {k} | {v} |");
    }
    let remelt_from = match m.remelt_source {
        "Tpeak" => "remelt depth over every time step (Tpeak)".to_string(),
        _ => format!("remelt depth over {} written time folders only: no Tpeak in the fields", m.times_searched),
    };
    let _ = writeln!(s, "\n## Track metrics (fields at t = {:e} s; {remelt_from})\n", m.time);
    let _ = writeln!(s, "| track | width mean / std / min (um) | height mean / std / min (um) | remelt depth (um) | ripple wavelength / amplitude (um) | Sa / Sq (um) | gaps: count, length (um) | sticking |");
    let _ = writeln!(s, "| --- | --- | --- | --- | --- | --- | --- | --- |");
    let st = |x: Option<super::surface::Stats>| x.map_or("-".into(), |x| format!("{:.1} / {:.1} / {:.1}", x.mean * 1e6, x.std * 1e6, x.min * 1e6));
    for (i, t) in m.tracks.iter().enumerate() {
        let _ = writeln!(s, "| {} | {} | {} | {} |", i + 1, st(t.track_width), st(t.track_height), surface_cells(t));
    }
    for (i, o) in m.overlap_remelt_depth.iter().enumerate() {
        let _ = writeln!(s, "\nOverlap remelt depth, tracks {}-{}: {} um", i + 1, i + 2, um(*o));
    }
    let p = &m.particles;
    let _ = writeln!(
        s,
        "\nRipples: {}. Gap level {:.1} um above the substrate; track threshold {:.1} um.\n",
        m.ripple_method,
        m.gap_level * 1e6,
        m.track_threshold * 1e6
    );
    let _ = writeln!(s, "## Particles (the paper's Fig. 3 classes)\n\n| melted | swept | collided | ejected | still | sticking to the track |\n| --- | --- | --- | --- | --- | --- |");
    let _ = writeln!(s, "| {} | {} | {} | {} | {} | {} |\n", p.melted, p.swept, p.collided, p.ejected, p.still, p.sticking_particles);
    let _ = writeln!(s, "## Pictures\n");
    for pic in pics.iter().chain([case.root.join("pictures/particle_paths.png"), case.root.join("pictures/surface_height.png")].iter()).filter(|p| p.is_file())
    {
        let rel = pic.strip_prefix(&case.root).unwrap_or(pic);
        let _ = writeln!(s, "![{}]({})\n", rel.display(), rel.display());
    }
    let _ = writeln!(s, "## Costs\n\n| part | | |\n| --- | --- | --- |");
    for l in costs(case) {
        let _ = writeln!(s, "{l}");
    }
    s
}

fn compare(env: &Environment, o: &ReportOptions) -> Result<(), Failure> {
    let mut s = String::from("# Track metrics compared (slm-couple report --compare)\n\n| case | track | width mean (um) | height mean (um) | remelt depth (um) | ripple wavelength / amplitude (um) | Sa / Sq (um) | gaps: count, length (um) | sticking | melted / swept / collided / ejected / still |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
    let mut overlays = Vec::new();
    let mut inputs = Vec::new();
    for dir in std::iter::once(&o.case).chain(&o.compare) {
        let case = load(env, dir)?;
        let (m, _) = metrics_of(env, &case)?;
        // the tracks' surfaces for the overlay of the centreline profiles
        if let Ok(Some(inp)) = super::read_inputs(env, &case) {
            overlays.push((dir.display().to_string(), m.clone(), super::compute(&inp).1));
            inputs.push(inp);
        }
        let p = &m.particles;
        for (i, t) in m.tracks.iter().enumerate() {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} | {} / {} / {} / {} / {} |",
                dir.display(),
                i + 1,
                um(t.track_width.map(|w| w.mean)),
                um(t.track_height.map(|w| w.mean)),
                surface_cells(t),
                p.melted,
                p.swept,
                p.collided,
                p.ejected,
                p.still
            );
        }
        println!("{}: {} tracks", dir.display(), m.tracks.len());
    }
    let stem = o.out.file_stem().map_or("compare".into(), |s| s.to_string_lossy().to_string());
    let (profiles, pool) = (o.out.with_file_name(format!("{stem}_profiles.png")), o.out.with_file_name(format!("{stem}_pool.png")));
    match super::plots::compare_overlays(&overlays, &profiles, &pool) {
        Ok(()) => {
            let _ = writeln!(
                s,
                "\n![centreline profiles]({})\n\n![melt pool against time]({})",
                profiles.file_name().unwrap_or_default().to_string_lossy(),
                pool.file_name().unwrap_or_default().to_string_lossy()
            );
            println!("pictures: {} {}", profiles.display(), pool.display());
        }
        Err(e) => eprintln!("slm-couple: warning: could not draw the comparison's overlays: {e}"),
    }
    // the cases' surfaces side by side on one colour scale (multiTrack's hatches)
    let tops = o.out.with_file_name(format!("{stem}_top_views.png"));
    let panels: Vec<(String, &super::Inputs, &[super::surface::TrackSurface], &TrackMetrics)> =
        overlays.iter().zip(&inputs).map(|((n, m, ts), inp)| (n.clone(), inp, ts.as_slice(), m)).collect();
    match super::plots::top_views_side_by_side(&panels, &tops) {
        Ok(_) => {
            let _ = writeln!(s, "\n![the cases' metal surfaces side by side]({})", tops.file_name().unwrap_or_default().to_string_lossy());
            println!("pictures: {}", tops.display());
        }
        Err(e) => eprintln!("slm-couple: warning: could not draw the cases' top views: {e}"),
    }
    std::fs::write(&o.out, s)?;
    println!("comparison: {}", o.out.display());
    Ok(())
}
