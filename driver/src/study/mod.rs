//! `slm-couple study CASE --vary KEY=V1,V2,...`: what accuracy costs. Runs a copy of the
//! case for each combination of the varied keys (the user's case is never touched),
//! tabulates the metrics against the cost (wall and core-seconds), and, when `refine`
//! takes three or more levels, gives each metric's observed order of convergence, its
//! Richardson-extrapolated value and each run's estimated error against it; for a
//! validation scene also the error against its reference. Writes study.json, study.md and
//! study.png to the output folder.

pub mod convergence;
pub mod keys;
pub mod report;
pub mod runs;

use crate::error::{CaseError, Failure};
use convergence::{converge, error_pct, Convergence};
use keys::{parse_vary, CaseKind, Setting, Vary};
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

#[derive(Debug, Clone, clap::Args)]
pub struct StudyOptions {
    /// The case: a coupled case (CFD/, DEM/) or a stand-alone slmFoam case
    /// (tutorials/validation/*); it is copied, never changed
    pub case: PathBuf,
    /// KEY=V1,V2,...: refine, couplingInterval, maxCo, maxAlphaCo, maxCapillaryCo,
    /// voidFractionSamples, nOuterCorrectors, physics.TERM, or FILE:ENTRY; repeat for more
    /// keys (every combination runs)
    #[arg(long, required = true, value_name = "KEY=V1,V2,...")]
    pub vary: Vec<String>,
    /// Metrics to tabulate (default: melt-pool size, peak temperature, particles melted,
    /// absorbed energy, ledger); also what --target looks at (default: melt-pool size)
    #[arg(long, value_name = "NAME")]
    pub metric: Vec<String>,
    /// Name the cheapest run whose estimated error is within PCT % on every target metric
    #[arg(long, value_name = "PCT")]
    pub target: Option<f64>,
    /// Runs at the same time
    #[arg(long, default_value = "1")]
    pub jobs: usize,
    /// Output folder (default: ./study-<case name>); must not hold an earlier study
    #[arg(long)]
    pub out: Option<PathBuf>,
}
// Exit codes: 0 every run done; 1 some run failed (the study is written, the failed rows
// say why); 2 bad input, nothing run.

/// One run of the study: its settings, cost, metrics and errors.
#[derive(Debug, Serialize, Clone)]
pub struct Row {
    /// Its folder: out/runs/<id>/ (its case, its log).
    pub id: String,
    /// key=value, ... as given on the command line.
    pub label: String,
    pub settings: BTreeMap<String, String>,
    pub refine: u32,
    pub ok: bool,
    pub error: Option<String>,
    pub wall_seconds: f64,
    /// wall x the cores the run held (slmFoam and slm-dem ranks).
    pub core_seconds: f64,
    pub ranks: u32,
    /// CPU its processes used, s (runs::Outcome::cpu_seconds).
    pub cpu_seconds: Option<f64>,
    pub metrics: BTreeMap<String, f64>,
    /// Error against the Richardson value of its group, % (refine over >= 3 levels).
    pub estimated_error_pct: BTreeMap<String, f64>,
    /// Error against the validation's reference, %.
    pub reference_error_pct: BTreeMap<String, f64>,
    /// Difference to the finest run, % (one key with a direction of refinement varied
    /// alone, e.g. couplingInterval: the smallest interval is the finest).
    pub finest_error_pct: BTreeMap<String, f64>,
    /// On the Pareto front of (core-seconds, worst error over the target metrics).
    pub pareto: bool,
}

/// Runs that differ only in `refine`, and the convergence of each metric over them.
#[derive(Debug, Serialize)]
pub struct Group {
    /// The other keys' values.
    pub settings: BTreeMap<String, String>,
    pub runs: Vec<String>,
    pub convergence: BTreeMap<String, Convergence>,
}

#[derive(Debug, Serialize)]
pub struct Study {
    pub case: String,
    pub kind: String,
    pub vary: Vec<String>,
    pub metrics: Vec<String>,
    pub target_metrics: Vec<String>,
    /// Reference values of the validation scene (by metric) and what they are.
    pub reference: BTreeMap<String, f64>,
    pub reference_name: Option<String>,
    /// Rows in order of cost (core-seconds; failed runs last).
    pub rows: Vec<Row>,
    pub groups: Vec<Group>,
    pub target_pct: Option<f64>,
    pub target: Option<String>,
    /// The run the others are compared with when one key other than refine is varied alone
    /// (finest_error_pct), as "id (key=value)".
    pub finest: Option<String>,
    /// What was done once for every run (the powder bed of a coupled case that has none)
    /// and its wall time, s; not in the runs' cost.
    pub preparation: Option<(String, f64)>,
}

fn bad(message: String) -> Failure {
    Failure::Case(CaseError::Results(message))
}

/// Everything checked before a run starts; exit 2 on bad input.
pub fn study(o: &StudyOptions) -> Result<(), Failure> {
    let kind = CaseKind::of(&o.case)?;
    let case = o.case.canonicalize()?;
    let mut vary: Vec<Vary> = Vec::new();
    for a in &o.vary {
        let v = parse_vary(a, &case, kind)?;
        if vary.iter().any(|w| w.key == v.key) {
            return Err(bad(format!("--vary {}: the key is given twice", v.key)));
        }
        vary.push(v);
    }
    for m in &o.metric {
        if !runs::METRICS.contains(&m.as_str()) {
            return Err(bad(format!("--metric '{m}': unknown metric; known: {}", runs::METRICS.join(", "))));
        }
    }
    if let Some(t) = o.target {
        if !(t > 0.0 && t.is_finite()) {
            return Err(bad(format!("--target {t}: expected a percentage > 0")));
        }
    }
    if o.jobs < 1 {
        return Err(bad("--jobs 0: expected at least 1".into()));
    }
    let out = o.out.clone().unwrap_or_else(|| PathBuf::from(format!("study-{}", case.file_name().unwrap_or_default().to_string_lossy())));
    if out.join("study.json").exists() || out.join("runs").exists() {
        return Err(bad(format!("--out {}: holds an earlier study (study.json or runs/); remove it or give another folder", out.display())));
    }
    if out.starts_with(&case) || out.canonicalize().is_ok_and(|p| p.starts_with(&case)) {
        return Err(bad(format!("--out {}: inside the case; the case is copied, not written into", out.display())));
    }

    // every combination, the last key varying fastest
    let mut combos: Vec<Vec<(String, String, Setting)>> = vec![Vec::new()];
    for v in &vary {
        let mut next = Vec::new();
        for c in &combos {
            for (val, s) in v.values.iter().zip(&v.settings) {
                let mut c = c.clone();
                c.push((v.key.clone(), val.clone(), s.clone()));
                next.push(c);
            }
        }
        combos = next;
    }
    let n = combos.len();
    let coupling_steps = if kind == CaseKind::Coupled {
        let runs: Vec<Vec<Setting>> = combos.iter().map(|c| c.iter().map(|(_, _, s)| s.clone()).collect()).collect();
        keys::check_coupling_intervals(&case, &runs)?
    } else {
        vec![None; n]
    };
    std::fs::create_dir_all(out.join("runs"))?;
    let out = out.canonicalize()?;
    println!("study: {} runs of {} in {} ({} at a time)", n, case.display(), out.display(), o.jobs.min(n));
    for (i, steps) in coupling_steps.iter().enumerate() {
        if let Some(k) = steps {
            // the end time stays: a shorter interval is more coupling steps, not a shorter run
            println!("study: run-{:02}: {k} coupling steps", i + 1);
        }
    }
    let (source, preparation) = prepare_base(&case, kind, &out)?;
    let case_for_runs = source.clone();

    let next = AtomicUsize::new(0);
    let done: Mutex<Vec<Option<Row>>> = Mutex::new(vec![None; n]);
    std::thread::scope(|s| {
        for _ in 0..o.jobs.min(n) {
            s.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::SeqCst);
                // a SIGTERM or SIGINT: no new run (the one under way got the SIGTERM)
                if i >= n || crate::children::check_stop("study").is_err() {
                    break;
                }
                let c = &combos[i];
                let id = format!("run-{:02}", i + 1);
                let dir = out.join("runs").join(&id);
                let label = c.iter().map(|(k, v, _)| format!("{k}={v}")).collect::<Vec<_>>().join(", ");
                let settings: Vec<Setting> = c.iter().map(|(_, _, s)| s.clone()).collect();
                let r = runs::run(kind, &case_for_runs, &dir, &settings, o.jobs == 1);
                let refine = settings.iter().find_map(|s| if let Setting::Refine(r) = s { Some(*r) } else { None }).unwrap_or(1);
                let row = Row {
                    id: id.clone(),
                    label: label.clone(),
                    settings: c.iter().map(|(k, v, _)| (k.clone(), v.clone())).collect(),
                    refine,
                    ok: r.error.is_none(),
                    error: r.error.clone(),
                    wall_seconds: r.wall,
                    core_seconds: r.wall * r.ranks as f64,
                    ranks: r.ranks,
                    cpu_seconds: r.cpu_seconds,
                    metrics: r.metrics.clone(),
                    estimated_error_pct: BTreeMap::new(),
                    reference_error_pct: r.reference.iter().filter_map(|(k, rv)| r.metrics.get(k).map(|v| (k.clone(), error_pct(*v, *rv)))).collect(),
                    finest_error_pct: BTreeMap::new(),
                    pareto: false,
                };
                match &r.error {
                    None => println!("study: {id} ({label}) done in {:.1} s", r.wall),
                    Some(e) => println!("study: {id} ({label}) FAILED: {}", e.lines().next().unwrap_or("")),
                }
                let mut d = done.lock().unwrap();
                d[i] = Some(row);
                drop(d);
                if let (Some(name), false) = (&r.reference_name, r.reference.is_empty()) {
                    REFERENCE.lock().unwrap().get_or_insert((name.clone(), r.reference.clone()));
                }
            });
        }
    });
    let rows: Vec<Row> = done.into_inner().unwrap().into_iter().flatten().collect();
    let reference = REFERENCE.lock().unwrap().take();
    let mut st = analyse(&case, kind, o, rows, reference);
    st.preparation = preparation;
    report::write(&st, &out).map_err(|e| Failure::output(&out, format!("cannot write the study: {e}")))?;
    print!("{}", report::summary_lines(&st));
    println!("study: {} (study.json, study.md, study.png)", out.display());
    crate::children::check_stop("study's runs")?;
    let failed = st.rows.iter().filter(|r| !r.ok).count();
    if failed > 0 {
        // the study is written; the exit code still tells a script that runs failed
        return Err(Failure::Check {
            name: "study".into(),
            message: format!("{failed} of {} runs failed; their rows in {} say why", st.rows.len(), out.join("study.md").display()),
        });
    }
    Ok(())
}

/// The case every run copies: the user's case, or for a coupled case without its powder
/// bed (DEM/in.liggghts_init but no DEM/bed/) a copy in out/base/ with the bed made once by
/// `slm-couple powder`, so that every run starts from the same bed, as the main job does.
fn prepare_base(case: &Path, kind: CaseKind, out: &Path) -> Result<(PathBuf, Option<(String, f64)>), Failure> {
    let has_bed = case.join("DEM/bed").read_dir().is_ok_and(|mut d| d.next().is_some());
    if kind != CaseKind::Coupled || has_bed || !case.join("DEM/in.liggghts_init").is_file() {
        return Ok((case.to_path_buf(), None));
    }
    let base = out.join("base");
    runs::copy_case(case, &base, Path::new("CFD"))?;
    let log_path = out.join("log.powder");
    let log = std::fs::File::create(&log_path)?;
    println!("study: making the powder bed once in {} (slm-couple powder)", base.display());
    let t0 = std::time::Instant::now();
    let st = crate::children::status(
        std::process::Command::new(std::env::current_exe()?).arg("powder").arg(&base).stdin(std::process::Stdio::null()).stdout(log.try_clone()?).stderr(log),
    )?;
    let wall = t0.elapsed().as_secs_f64();
    if !st.success() {
        return Err(Failure::Check {
            name: "study".into(),
            message: format!("slm-couple powder {} failed (exit {}); its log: {}", base.display(), st.code().unwrap_or(-1), log_path.display()),
        });
    }
    let what = format!("slm-couple powder {}", base.display());
    Ok((base, Some((what, wall))))
}

/// The first validation reference met (the same for every run unless the runs vary the
/// scene's physics: then each row carries its own errors).
static REFERENCE: Mutex<Option<(String, BTreeMap<String, f64>)>> = Mutex::new(None);

/// Groups, convergence, estimated errors, order of cost, Pareto front and target.
pub fn analyse(case: &Path, kind: CaseKind, o: &StudyOptions, mut rows: Vec<Row>, reference: Option<(String, BTreeMap<String, f64>)>) -> Study {
    let metrics: Vec<String> = if o.metric.is_empty() {
        runs::DEFAULT_METRICS.iter().filter(|m| rows.iter().any(|r| r.metrics.contains_key(**m))).map(|m| m.to_string()).collect()
    } else {
        o.metric.clone()
    };
    let target_metrics: Vec<String> = if o.metric.is_empty() { runs::POOL_METRICS.iter().map(|m| m.to_string()).collect() } else { o.metric.clone() };

    // groups: same settings but refine
    let mut groups: Vec<Group> = Vec::new();
    for r in &rows {
        let key: BTreeMap<String, String> = r.settings.iter().filter(|(k, _)| *k != "refine").map(|(k, v)| (k.clone(), v.clone())).collect();
        match groups.iter_mut().find(|g| g.settings == key) {
            Some(g) => g.runs.push(r.id.clone()),
            None => groups.push(Group { settings: key, runs: vec![r.id.clone()], convergence: BTreeMap::new() }),
        }
    }
    let all_metrics: Vec<String> = {
        let mut m: Vec<String> = rows.iter().filter(|r| r.ok).flat_map(|r| r.metrics.keys().cloned()).collect();
        m.sort();
        m.dedup();
        m
    };
    for g in &mut groups {
        let members: Vec<&Row> = rows.iter().filter(|r| r.ok && g.runs.contains(&r.id)).collect();
        for m in &all_metrics {
            let pts: Vec<(u32, f64)> = members.iter().filter_map(|r| r.metrics.get(m).map(|v| (r.refine, *v))).collect();
            if let Some(c) = converge(&pts) {
                g.convergence.insert(m.clone(), c);
            }
        }
    }
    for r in &mut rows {
        let g = groups.iter().find(|g| g.runs.contains(&r.id)).unwrap();
        for (m, c) in &g.convergence {
            if let (Some(f0), Some(v)) = (c.richardson, r.metrics.get(m)) {
                r.estimated_error_pct.insert(m.clone(), error_pct(*v, f0));
            }
        }
    }
    let finest = against_the_finest(o, &mut rows);
    // cost order, failed runs last (in their order)
    rows.sort_by(|a, b| b.ok.cmp(&a.ok).then(if a.ok && b.ok { a.core_seconds.partial_cmp(&b.core_seconds).unwrap() } else { a.id.cmp(&b.id) }));
    let worst = |r: &Row| -> f64 {
        let errs: Vec<f64> = target_metrics.iter().map(|m| error_of(r, m).unwrap_or(f64::NAN)).collect();
        if errs.is_empty() || errs.iter().any(|e| !e.is_finite()) {
            f64::NAN
        } else {
            errs.iter().copied().fold(0.0, f64::max)
        }
    };
    let pts: Vec<(f64, f64)> = rows.iter().map(|r| if r.ok { (r.core_seconds, worst(r)) } else { (f64::NAN, f64::NAN) }).collect();
    for i in convergence::pareto(&pts) {
        rows[i].pareto = true;
    }
    let target = o.target.map(|pct| {
        let hit = rows.iter().zip(&pts).find(|(r, (_, e))| r.ok && e.is_finite() && *e <= pct);
        let kind_of = if rows.iter().any(|r| !r.estimated_error_pct.is_empty()) {
            "estimated, against the Richardson value"
        } else if rows.iter().any(|r| !r.reference_error_pct.is_empty()) {
            "against the reference"
        } else {
            "difference to the finest run"
        };
        match hit {
            Some((r, (_, e))) => format!(
                "target {pct} %: {} (run {}) is the cheapest within it: error {:.3} % ({}) at most on {}, {:.1} core-seconds ({:.1} s wall)",
                r.label,
                r.id,
                e,
                kind_of,
                target_metrics.join(", "),
                r.core_seconds,
                r.wall_seconds
            ),
            None => {
                let best = rows.iter().zip(&pts).filter(|(_, (_, e))| e.is_finite()).min_by(|a, b| a.1 .1.partial_cmp(&b.1 .1).unwrap());
                match best {
                    Some((r, (_, e))) => {
                        format!("target {pct} %: no run reaches it on {}; the best is {} at {:.3} % ({})", target_metrics.join(", "), r.label, e, kind_of)
                    }
                    None => {
                        // some target metrics have estimates and some none (e.g. a depth
                        // that does not converge monotonically): say which, and what the
                        // others reach, rather than nothing
                        let (with, without): (Vec<&String>, Vec<&String>) =
                            target_metrics.iter().partition(|m| rows.iter().any(|r| r.ok && error_of(r, m).is_some()));
                        if with.is_empty() {
                            format!(
                                "target {pct} %: no run has an error estimate on {} (vary refine over >= 3 levels, or use a validation scene)",
                                target_metrics.join(", ")
                            )
                        } else {
                            let per: Vec<String> = with
                                .iter()
                                .map(|m| match rows.iter().find(|r| r.ok && error_of(r, m).is_some_and(|e| e <= pct)) {
                                    Some(r) => format!("{m}: {} ({:.3} %, {:.1} core-seconds)", r.label, error_of(r, m).unwrap(), r.core_seconds),
                                    None => {
                                        let b = rows
                                            .iter()
                                            .filter(|r| r.ok)
                                            .filter_map(|r| error_of(r, m).map(|e| (r, e)))
                                            .min_by(|a, b| a.1.total_cmp(&b.1))
                                            .unwrap();
                                        format!("{m}: no run (best {} at {:.3} %)", b.0.label, b.1)
                                    }
                                })
                                .collect();
                            let why: Vec<String> = without
                                .iter()
                                .map(|m| {
                                    let note = groups.iter().find_map(|g| g.convergence.get(*m).and_then(|c| c.note.clone()));
                                    format!("{m}{}", note.map(|n| format!(" ({n})")).unwrap_or_default())
                                })
                                .collect();
                            format!(
                                "target {pct} %: no error estimate on {}; the cheapest within it per metric: {} ({})",
                                why.join(", "),
                                per.join("; "),
                                kind_of
                            )
                        }
                    }
                }
            }
        }
    });
    let (reference_name, reference) = match reference {
        Some((n, r)) => (Some(n), r),
        None => (None, BTreeMap::new()),
    };
    Study {
        case: case.display().to_string(),
        kind: format!("{kind:?}"),
        vary: o.vary.clone(),
        metrics,
        target_metrics,
        reference,
        reference_name,
        rows,
        groups,
        target_pct: o.target,
        target,
        finest,
        preparation: None,
    }
}

/// With one key varied alone that has a direction of refinement (keys::finer_when_smaller;
/// not refine, which gets Richardson values), each run's difference to the finest run, in %:
/// an interval study has no extrapolation, but how far a setting is from the finest one run
/// is what says whether it is fine enough. "id (key=value)" of the finest run, if any.
/// A `--vary` with one value is a fixed setting of every run (the power, the end time), not
/// a varied key: only the keys given two or more values count.
fn against_the_finest(o: &StudyOptions, rows: &mut [Row]) -> Option<String> {
    let varied: Vec<&str> = o
        .vary
        .iter()
        .filter_map(|a| a.split_once('='))
        .filter(|(_, values)| values.split(',').filter(|v| !v.trim().is_empty()).count() > 1)
        .map(|(k, _)| k.trim())
        .collect();
    let [key] = varied.as_slice() else { return None };
    let key = *key;
    let smaller = keys::finer_when_smaller(key)?;
    let value = |r: &Row| r.settings.get(key).and_then(|v| v.parse::<f64>().ok());
    let finest = rows.iter().filter(|r| r.ok && value(r).is_some()).min_by(|a, b| {
        let (x, y) = (value(a).unwrap(), value(b).unwrap());
        if smaller {
            x.total_cmp(&y)
        } else {
            y.total_cmp(&x)
        }
    })?;
    let (id, label, reference) = (finest.id.clone(), finest.label.clone(), finest.metrics.clone());
    for r in rows.iter_mut().filter(|r| r.ok) {
        for (m, f) in &reference {
            if let (Some(v), true) = (r.metrics.get(m), *f != 0.0) {
                r.finest_error_pct.insert(m.clone(), error_pct(*v, *f));
            }
        }
    }
    Some(format!("{id} ({label})"))
}

/// The error a row is judged by: against its Richardson value, else against the reference,
/// else against the finest run of a one-key study.
pub fn error_of(r: &Row, metric: &str) -> Option<f64> {
    r.estimated_error_pct.get(metric).or_else(|| r.reference_error_pct.get(metric)).or_else(|| r.finest_error_pct.get(metric)).copied()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(id: &str, refine: u32, cost: f64, m: &[(&str, f64)]) -> Row {
        Row {
            id: id.into(),
            label: format!("refine={refine}"),
            settings: [("refine".to_string(), refine.to_string())].into_iter().collect(),
            refine,
            ok: true,
            error: None,
            wall_seconds: cost,
            core_seconds: cost,
            ranks: 1,
            cpu_seconds: None,
            metrics: m.iter().map(|(k, v)| (k.to_string(), *v)).collect(),
            estimated_error_pct: BTreeMap::new(),
            reference_error_pct: BTreeMap::new(),
            finest_error_pct: BTreeMap::new(),
            pareto: false,
        }
    }

    /// A couplingInterval study (no refine): each run against the smallest interval, and
    /// --target names the cheapest interval within it on the pool (the walled main job's
    /// shape, docs/accuracy-cost.md: 2e-5 a cell short, 1e-5 the finest's pool).
    #[test]
    fn an_interval_study_is_judged_against_the_finest_interval() {
        let o =
            StudyOptions { case: "c".into(), vary: vec!["couplingInterval=2e-5,1e-5,2.5e-6".into()], metric: vec![], target: Some(5.0), jobs: 1, out: None };
        let run = |id: &str, dt: &str, cost: f64, l: f64, w: f64, d: f64| {
            let mut r = row(id, 1, cost, &[("melt_pool_length", l), ("melt_pool_width", w), ("melt_pool_depth", d)]);
            r.settings = [("couplingInterval".to_string(), dt.to_string())].into_iter().collect();
            r.label = format!("couplingInterval={dt}");
            r
        };
        let rows = vec![
            run("run-01", "2e-5", 50.0, 100.0, 50.0, 0.362),
            run("run-02", "1e-5", 60.0, 112.5, 62.5, 0.354),
            run("run-03", "2.5e-6", 80.0, 112.5, 62.5, 0.351),
        ];
        let st = analyse(Path::new("c"), CaseKind::Coupled, &o, rows, None);
        assert_eq!(st.finest.as_deref(), Some("run-03 (couplingInterval=2.5e-6)"));
        let r1 = st.rows.iter().find(|r| r.id == "run-01").unwrap();
        assert!((r1.finest_error_pct["melt_pool_width"] - 20.0).abs() < 1e-9);
        let r2 = st.rows.iter().find(|r| r.id == "run-02").unwrap();
        assert!((r2.finest_error_pct["melt_pool_depth"] - 100.0 * 0.003 / 0.351).abs() < 1e-9);
        let t = st.target.unwrap();
        assert!(t.contains("couplingInterval=1e-5 (run run-02) is the cheapest") && t.contains("difference to the finest run"), "{t}");
        // two keys varied: no single direction, no comparison
        let o2 = StudyOptions { vary: vec!["couplingInterval=2e-5,1e-5".into(), "maxCo=0.5,0.25".into()], ..o };
        let st2 = analyse(Path::new("c"), CaseKind::Coupled, &o2, vec![run("run-01", "2e-5", 1.0, 1.0, 1.0, 1.0)], None);
        assert!(st2.finest.is_none() && st2.rows[0].finest_error_pct.is_empty());
        // keys given one value are the runs' fixed settings: the interval is still the one
        // varied key (docs/accuracy-cost.md's paper-track study sets power and end time so)
        let o3 = StudyOptions {
            vary: vec!["couplingInterval=2e-5,1e-5,2.5e-6".into(), "constant/slmProperties:laser/power=150".into(), "system/controlDict:endTime=1.2e-4".into()],
            ..o2
        };
        let rows3 = vec![
            run("run-01", "2e-5", 50.0, 100.0, 50.0, 0.362),
            run("run-02", "1e-5", 60.0, 112.5, 62.5, 0.354),
            run("run-03", "2.5e-6", 80.0, 112.5, 62.5, 0.351),
        ];
        let st3 = analyse(Path::new("c"), CaseKind::Coupled, &o3, rows3, None);
        assert_eq!(st3.finest.as_deref(), Some("run-03 (couplingInterval=2.5e-6)"));
        assert!((st3.rows.iter().find(|r| r.id == "run-01").unwrap().finest_error_pct["melt_pool_width"] - 20.0).abs() < 1e-9);
    }

    /// --target when one pool metric has no estimate (its changes grow with refinement):
    /// the line names it and why, and gives the cheapest run within the target for the
    /// others (the main job's bare-plate study, docs/accuracy-cost.md, has this shape).
    #[test]
    fn target_names_the_metric_without_an_estimate() {
        let o = StudyOptions { case: "c".into(), vary: vec!["refine=1,2,3".into()], metric: vec![], target: Some(5.0), jobs: 1, out: None };
        // h = 1 / refine. width 1 - h^2 / 2: errors 50, 12.5, 5.6 % (none within 5 %);
        // depth: its changes grow (no order); length 2 - h^4: 50, 3.1, 0.6 %
        let rows = vec![
            row("run-01", 1, 1.0, &[("melt_pool_width", 0.5), ("melt_pool_depth", 1.0), ("melt_pool_length", 1.0)]),
            row("run-02", 2, 10.0, &[("melt_pool_width", 0.875), ("melt_pool_depth", 1.1), ("melt_pool_length", 1.9375)]),
            row("run-03", 3, 60.0, &[("melt_pool_width", 1.0 - 0.5 / 9.0), ("melt_pool_depth", 1.3), ("melt_pool_length", 2.0 - 1.0 / 81.0)]),
        ];
        let st = analyse(Path::new("c"), CaseKind::StandAlone, &o, rows, None);
        let t = st.target.unwrap();
        assert!(t.contains("no error estimate on melt_pool_depth (no order"), "{t}");
        assert!(t.contains("melt_pool_length: refine=2"), "{t}");
        assert!(t.contains("melt_pool_width: no run (best refine=3"), "{t}");
    }
}
