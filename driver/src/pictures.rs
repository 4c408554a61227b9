//! Pictures a run writes to case/pictures/ (PNG, plotters with the system's DejaVu font).

use crate::tracks::Row;
use plotters::prelude::*;
use std::collections::BTreeMap;
use std::path::Path;

type DrawResult = Result<(), Box<dyn std::error::Error>>;

/// Paths of the particles projected on the x-z plane (the scan direction and the height),
/// one line per particle, coloured by id; the first position is a circle of the particle's
/// radius, so the picture also shows the bed.
pub fn particle_paths(rows: &[Row], out: &Path) -> DrawResult {
    let mut by_id: BTreeMap<i64, Vec<&Row>> = BTreeMap::new();
    for r in rows {
        by_id.entry(r.id).or_default().push(r);
    }
    if by_id.is_empty() {
        return Ok(());
    }
    let um = 1e6;
    let (mut x0, mut x1, mut z0, mut z1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for r in rows {
        x0 = x0.min((r.x[0] - r.radius) * um);
        x1 = x1.max((r.x[0] + r.radius) * um);
        z0 = z0.min((r.x[2] - r.radius) * um);
        z1 = z1.max((r.x[2] + r.radius) * um);
    }
    let pad = 0.05 * (x1 - x0).max(z1 - z0);
    let (x0, x1, z0, z1) = (x0 - pad, x1 + pad, (z0 - pad).min(0.0), z1 + pad);
    let w = 1000u32;
    let h = ((w as f64) * (z1 - z0) / (x1 - x0)).clamp(300.0, 1000.0) as u32 + 80;
    let root = BitMapBackend::new(out, (w, h)).into_drawing_area();
    root.fill(&WHITE)?;
    let t_end = rows.iter().map(|r| r.t).fold(0.0, f64::max);
    let mut chart = ChartBuilder::on(&root)
        .caption(format!("particle paths (x-z), {} particles, t = 0 .. {:.3e} s", by_id.len(), t_end), ("sans-serif", 20))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(x0..x1, z0..z1)?;
    chart.configure_mesh().x_desc("x (um)").y_desc("z (um)").draw()?;
    let n = by_id.len().max(1);
    for (i, (_, path)) in by_id.iter().enumerate() {
        let c = ViridisRGB::get_color(i as f64 / n as f64);
        let first = path[0];
        // Circle radius in pixels from the chart's scale.
        let px = (first.radius * um) / (x1 - x0) * (w as f64 - 70.0);
        chart.draw_series(std::iter::once(Circle::new((first.x[0] * um, first.x[2] * um), px.max(1.0) as i32, c.mix(0.35).filled())))?;
        chart.draw_series(LineSeries::new(path.iter().map(|r| (r.x[0] * um, r.x[2] * um)), c.stroke_width(2)))?;
    }
    root.present()?;
    Ok(())
}
