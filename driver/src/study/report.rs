//! What a study writes: study.json (everything), study.md (the table), study.png (error
//! against core-seconds, log-log, one line per metric, the Pareto front).

use super::{error_of, Study};
use plotters::prelude::*;
use std::path::Path;

pub fn write(st: &Study, out: &Path) -> Result<(), Box<dyn std::error::Error>> {
    std::fs::write(out.join("study.json"), serde_json::to_string_pretty(st)?)?;
    std::fs::write(out.join("study.md"), markdown(st))?;
    picture(st, &out.join("study.png"))?;
    Ok(())
}

/// A value in the table: SI units as the metric has them, 4 significant digits.
fn num(v: f64) -> String {
    if v == 0.0 || (v.abs() >= 1e-2 && v.abs() < 1e5) {
        let s = format!("{v:.4}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        format!("{v:.4e}")
    }
}

pub fn markdown(st: &Study) -> String {
    let mut s = format!("# slm-couple study of {}\n\n", st.case);
    s += &format!("`slm-couple study {} {}`\n\n", st.case, st.vary.iter().map(|v| format!("--vary {v}")).collect::<Vec<_>>().join(" "));
    if let Some(n) = &st.reference_name {
        s += &format!("Reference: {n}: {}\n\n", st.reference.iter().map(|(k, v)| format!("{k} {}", num(*v))).collect::<Vec<_>>().join(", "));
    }
    // error columns only for the metrics that have one
    if let Some((what, wall)) = &st.preparation {
        s += &format!("Made once for every run: `{what}` ({wall:.1} s, not in the runs' cost)\n\n");
    }
    let has_est = |m: &String| st.rows.iter().any(|r| r.estimated_error_pct.contains_key(m));
    let has_ref = |m: &String| st.rows.iter().any(|r| r.reference_error_pct.contains_key(m));
    let has_fin = |m: &String| st.rows.iter().any(|r| r.finest_error_pct.contains_key(m));
    if let Some(f) = &st.finest {
        s += &format!("Differences (\"vs finest %\") are against the finest run, {f}: not an extrapolation, the finest run carries its own error.\n\n");
    }
    let mut head = vec!["run".to_string(), "settings".into()];
    for m in &st.metrics {
        head.push(m.clone());
        if has_est(m) {
            head.push(format!("{m} est. err %"));
        }
        if has_ref(m) {
            head.push(format!("{m} ref. err %"));
        }
        if has_fin(m) {
            head.push(format!("{m} vs finest %"));
        }
    }
    head.extend(["wall (s)".to_string(), "core-s".into(), "CPU-s".into(), "Pareto".into()]);
    s += &format!("| {} |\n|{}\n", head.join(" | "), " --- |".repeat(head.len()));
    for r in &st.rows {
        let mut c = vec![r.id.clone(), r.label.clone()];
        if !r.ok {
            c.push(format!("FAILED: {}", r.error.as_deref().unwrap_or("").replace('\n', " ").replace('|', "/")));
            s += &format!("| {} |\n", c.join(" | "));
            continue;
        }
        for m in &st.metrics {
            c.push(r.metrics.get(m).map_or("-".into(), |v| num(*v)));
            if has_est(m) {
                c.push(r.estimated_error_pct.get(m).map_or("-".into(), |v| format!("{v:.3}")));
            }
            if has_ref(m) {
                c.push(r.reference_error_pct.get(m).map_or("-".into(), |v| format!("{v:.3}")));
            }
            if has_fin(m) {
                c.push(r.finest_error_pct.get(m).map_or("-".into(), |v| format!("{v:.3}")));
            }
        }
        c.push(format!("{:.2}", r.wall_seconds));
        c.push(format!("{:.2}", r.core_seconds));
        c.push(r.cpu_seconds.map_or("-".into(), |v| format!("{v:.2}")));
        c.push(if r.pareto { "yes".into() } else { String::new() });
        s += &format!("| {} |\n", c.join(" | "));
    }
    for g in &st.groups {
        if g.convergence.is_empty() {
            continue;
        }
        let which = if g.settings.is_empty() {
            String::new()
        } else {
            format!(" ({})", g.settings.iter().map(|(k, v)| format!("{k}={v}")).collect::<Vec<_>>().join(", "))
        };
        s += &format!("\nConvergence over refine{which}:\n\n| metric | levels | observed order | Richardson value | reference | Richardson vs reference % |\n| --- | --- | --- | --- | --- | --- |\n");
        for m in &st.metrics {
            let Some(c) = g.convergence.get(m) else { continue };
            let rf = st.reference.get(m);
            s += &format!(
                "| {m} | {} | {} | {} | {} | {} |\n",
                c.levels.iter().map(|l| l.to_string()).collect::<Vec<_>>().join(", "),
                c.order.map_or(c.note.clone().unwrap_or_default(), |p| format!("{p:.3}")),
                c.richardson.map_or("-".into(), num),
                rf.map_or("-".into(), |v| num(*v)),
                match (c.richardson, rf) {
                    (Some(f), Some(r)) => format!("{:.3}", super::error_pct(f, *r)),
                    _ => "-".into(),
                }
            );
        }
    }
    if let Some(t) = &st.target {
        s += &format!("\n{t}\n");
    }
    s
}

/// The lines printed at the end: one per run, the convergence, the target.
pub fn summary_lines(st: &Study) -> String {
    let mut s = String::new();
    for r in &st.rows {
        if !r.ok {
            s += &format!("study: {} {}: FAILED: {}\n", r.id, r.label, r.error.as_deref().unwrap_or("").lines().next().unwrap_or(""));
            continue;
        }
        let ms: Vec<String> = st
            .metrics
            .iter()
            .filter_map(|m| {
                let v = r.metrics.get(m)?;
                Some(match error_of(r, m) {
                    Some(e) => format!("{m}={} ({e:.2} %)", num(*v)),
                    None => format!("{m}={}", num(*v)),
                })
            })
            .collect();
        let cpu = r.cpu_seconds.map_or(String::new(), |c| format!(" cpu-seconds={c:.2}"));
        s += &format!("study: {} {}: {} wall={:.2}s core-seconds={:.2}{cpu}\n", r.id, r.label, ms.join(" "), r.wall_seconds, r.core_seconds);
    }
    for g in &st.groups {
        for m in &st.metrics {
            if let Some(c) = g.convergence.get(m) {
                s += &format!(
                    "study: convergence {m}: order {} Richardson {}\n",
                    c.order.map_or(c.note.clone().unwrap_or_default(), |p| format!("{p:.3}")),
                    c.richardson.map_or("-".into(), num)
                );
            }
        }
    }
    if let Some(t) = &st.target {
        s += &format!("study: {t}\n");
    }
    s
}

/// Error (estimated, else against the reference, else the difference to the finest run) against core-seconds, log-log, one line
/// per metric through the runs in order of cost; the Pareto front of the worst error over
/// the target metrics in black. Without any error, a note in place of the plot.
fn picture(st: &Study, out: &Path) -> Result<(), Box<dyn std::error::Error>> {
    let series: Vec<(String, Vec<(f64, f64)>)> = st
        .metrics
        .iter()
        .map(|m| {
            let pts: Vec<(f64, f64)> = st
                .rows
                .iter()
                .filter(|r| r.ok && r.core_seconds > 0.0)
                .filter_map(|r| error_of(r, m).filter(|e| *e > 0.0).map(|e| (r.core_seconds, e)))
                .collect();
            (m.clone(), pts)
        })
        .filter(|(_, p)| !p.is_empty())
        .collect();
    let root = BitMapBackend::new(out, (900, 600)).into_drawing_area();
    root.fill(&WHITE)?;
    if series.is_empty() {
        // one line each: the whole sentence is wider than the picture
        for (i, line) in [
            "no error to plot:",
            "vary refine over 3 or more levels, study a validation scene,",
            "or vary one interval or limit alone (keys with one value are fixed settings)",
        ]
        .iter()
        .enumerate()
        {
            root.draw(&Text::new(*line, (40, 260 + 30 * i as i32), ("sans-serif", 20)))?;
        }
        root.present()?;
        return Ok(());
    }
    let all: Vec<(f64, f64)> = series.iter().flat_map(|(_, p)| p.iter().copied()).collect();
    let (c0, c1) = all.iter().fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.0), b.max(p.0)));
    let (e0, e1) = all.iter().fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.1), b.max(p.1)));
    let mut chart = ChartBuilder::on(&root)
        .caption(
            if st.rows.iter().any(|r| !r.estimated_error_pct.is_empty()) {
                "error against the Richardson value, by cost"
            } else if st.rows.iter().any(|r| !r.reference_error_pct.is_empty()) {
                "error against the reference, by cost"
            } else {
                "difference to the finest run, by cost"
            },
            ("sans-serif", 22),
        )
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d((c0 / 1.5..c1 * 1.5).log_scale(), (e0 / 2.0..e1 * 2.0).log_scale())?;
    chart.configure_mesh().x_desc("core-seconds").y_desc("error (%)").axis_desc_style(("sans-serif", 16)).label_style(("sans-serif", 14)).draw()?;
    let mut front: Vec<(f64, f64)> = st
        .rows
        .iter()
        .filter(|r| r.pareto && r.core_seconds > 0.0)
        .filter_map(|r| {
            let e = st.target_metrics.iter().map(|m| error_of(r, m)).collect::<Option<Vec<f64>>>()?;
            let w = e.into_iter().fold(0.0, f64::max);
            (w > 0.0).then_some((r.core_seconds, w))
        })
        .collect();
    front.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap());
    if !front.is_empty() {
        chart
            .draw_series(LineSeries::new(front.clone(), RGBColor(170, 170, 170).stroke_width(8)))?
            .label(format!("Pareto front (worst of {})", st.target_metrics.join(", ")))
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RGBColor(170, 170, 170).stroke_width(8)));
        chart.draw_series(front.iter().map(|q| Cross::new(*q, 9, BLACK.stroke_width(2))))?;
    }
    for (i, (m, pts)) in series.iter().enumerate() {
        let c = Palette99::pick(i).to_rgba();
        let mut p = pts.clone();
        p.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap());
        chart
            .draw_series(LineSeries::new(p.clone(), c.stroke_width(2)))?
            .label(m.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
        chart.draw_series(p.iter().map(|q| Circle::new(*q, 4, c.filled())))?;
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .border_style(BLACK)
        .background_style(WHITE)
        .label_font(("sans-serif", 14))
        .draw()?;
    root.present()?;
    Ok(())
}
