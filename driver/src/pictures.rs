//! Pictures a run writes to case/pictures/ (PNG, plotters with the system's DejaVu font).

use crate::tracks::Row;
use plotters::prelude::*;
use std::collections::BTreeMap;
use std::path::Path;

type DrawResult = Result<(), Box<dyn std::error::Error>>;

/// A vertical viridis colour bar from `lo` to `hi` labelled `label`, filling `area` (the
/// strip beside a map); `margin_top` leaves room for the map's caption.
pub fn viridis_colour_bar<DB: DrawingBackend>(area: &DrawingArea<DB, plotters::coord::Shift>, lo: f64, hi: f64, label: &str, margin_top: u32) -> DrawResult
where
    DB::ErrorType: 'static,
{
    let hi = hi.max(lo + 1e-9);
    let mut bar = ChartBuilder::on(area).margin_top(margin_top).margin_bottom(50).y_label_area_size(70).build_cartesian_2d(0.0..1.0, lo..hi)?;
    bar.configure_mesh().disable_x_axis().disable_mesh().y_desc(label).axis_desc_style(("sans-serif", 16)).label_style(("sans-serif", 14)).draw()?;
    let n = 100;
    bar.draw_series((0..n).map(|k| {
        let (a, b) = (lo + (hi - lo) * k as f64 / n as f64, lo + (hi - lo) * (k + 1) as f64 / n as f64);
        Rectangle::new([(0.0, a), (1.0, b)], ViridisRGB::get_color(k as f64 / n as f64).filled())
    }))?;
    Ok(())
}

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
    chart.configure_mesh().x_desc("x (um)").y_desc("z (um)").axis_desc_style(("sans-serif", 16)).label_style(("sans-serif", 14)).draw()?;
    let n = by_id.len().max(1);
    for (i, (_, path)) in by_id.iter().enumerate() {
        let c = ViridisRGB::get_color(i as f64 / n as f64);
        let first = path[0];
        // Circle radius in pixels from the chart's scale.
        let px = (first.radius * um) / (x1 - x0) * (w as f64 - 70.0);
        chart.draw_series(std::iter::once(Circle::new((first.x[0] * um, first.x[2] * um), px.max(1.0) as i32, c.mix(0.35).filled())))?;
        // A particle that crosses a periodic boundary jumps across the box: a new segment.
        let jump = 0.5 * (x1 - x0);
        let mut seg: Vec<(f64, f64)> = Vec::new();
        for r in path {
            let p = (r.x[0] * um, r.x[2] * um);
            if seg.last().map_or(false, |q: &(f64, f64)| (q.0 - p.0).abs() > jump) {
                chart.draw_series(LineSeries::new(seg.drain(..), c.stroke_width(2)))?;
            }
            seg.push(p);
        }
        chart.draw_series(LineSeries::new(seg, c.stroke_width(2)))?;
    }
    root.present()?;
    Ok(())
}

/// The metal height over the plate, seen from above (x-y), in um: per column, the bottom
/// plus the metal fraction (melt and particles) times the cell heights.
pub fn height_map(xs: &[f64], ys: &[f64], h: &[f64], title: &str, out: &Path) -> DrawResult {
    let um = 1e6;
    if xs.is_empty() || ys.is_empty() {
        return Ok(());
    }
    let dx = if xs.len() > 1 { xs[1] - xs[0] } else { 1e-6 };
    let dy = if ys.len() > 1 { ys[1] - ys[0] } else { 1e-6 };
    let (x0, x1) = ((xs[0] - 0.5 * dx) * um, (xs[xs.len() - 1] + 0.5 * dx) * um);
    let (y0, y1) = ((ys[0] - 0.5 * dy) * um, (ys[ys.len() - 1] + 0.5 * dy) * um);
    let finite: Vec<f64> = h.iter().copied().filter(|v| v.is_finite()).collect();
    let lo = finite.iter().copied().fold(f64::MAX, f64::min) * um;
    let hi = finite.iter().copied().fold(f64::MIN, f64::max) * um;
    let span = (hi - lo).max(1e-9);
    let w = 1000u32;
    let plot_h = ((w as f64 - 200.0) * (y1 - y0) / (x1 - x0)).clamp(200.0, 900.0) as u32;
    let root = BitMapBackend::new(out, (w, plot_h + 110)).into_drawing_area();
    root.fill(&WHITE)?;
    let (main, legend) = root.split_horizontally(w - 130);
    let mut chart =
        ChartBuilder::on(&main).caption(title, ("sans-serif", 20)).margin(10).x_label_area_size(40).y_label_area_size(60).build_cartesian_2d(x0..x1, y0..y1)?;
    chart.configure_mesh().disable_mesh().x_desc("x (um)").y_desc("y (um)").axis_desc_style(("sans-serif", 16)).label_style(("sans-serif", 14)).draw()?;
    chart.draw_series(xs.iter().enumerate().flat_map(|(ix, x)| {
        ys.iter().enumerate().filter_map(move |(iy, y)| {
            let v = h[iy * xs.len() + ix];
            v.is_finite().then(|| {
                let c = ViridisRGB::get_color((v * um - lo) / span);
                Rectangle::new([((x - 0.5 * dx) * um, (y - 0.5 * dy) * um), ((x + 0.5 * dx) * um, (y + 0.5 * dy) * um)], c.filled())
            })
        })
    }))?;
    // Colour scale.
    let mut bar = ChartBuilder::on(&legend).margin_top(40).margin_bottom(50).y_label_area_size(70).build_cartesian_2d(0.0..1.0, lo..(lo + span))?;
    bar.configure_mesh().disable_x_axis().disable_mesh().y_desc("height (um)").axis_desc_style(("sans-serif", 16)).label_style(("sans-serif", 14)).draw()?;
    let n = 100;
    bar.draw_series((0..n).map(|k| {
        let a = lo + span * k as f64 / n as f64;
        let b = lo + span * (k + 1) as f64 / n as f64;
        Rectangle::new([(0.0, a), (1.0, b)], ViridisRGB::get_color(k as f64 / n as f64).filled())
    }))?;
    root.present()?;
    Ok(())
}

/// Particle size distribution of a bed: per table radius, the bed's number fraction (filled)
/// next to the table's (outlined). `h` holds (radius m, bed fraction, table fraction).
pub fn size_histogram(h: &[(f64, f64, f64)], out: &Path) -> DrawResult {
    if h.is_empty() {
        return Ok(());
    }
    let um = 1e6;
    let step = if h.len() > 1 { (h[1].0 - h[0].0) * um } else { 2.0 };
    let x0 = h[0].0 * um - step;
    let x1 = h[h.len() - 1].0 * um + step;
    let fmax = h.iter().map(|x| x.1.max(x.2)).fold(0.0, f64::max).max(1e-12) * 1.15;
    let root = BitMapBackend::new(out, (800, 500)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption("particle size distribution: bed (filled) and table (outline)", ("sans-serif", 20))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, 0.0..fmax)?;
    chart
        .configure_mesh()
        .disable_x_mesh()
        .x_desc("particle radius (um)")
        .y_desc("number fraction")
        .axis_desc_style(("sans-serif", 16))
        .label_style(("sans-serif", 14))
        .draw()?;
    let w = 0.35 * step;
    let blue = RGBColor(40, 90, 180);
    chart
        .draw_series(h.iter().map(|(r, bed, _)| Rectangle::new([(r * um - w, 0.0), (r * um, *bed)], blue.filled())))?
        .label("bed")
        .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 15, y + 5)], blue.filled()));
    chart
        .draw_series(h.iter().map(|(r, _, t)| Rectangle::new([(r * um, 0.0), (r * um + w, *t)], BLACK.stroke_width(2))))?
        .label("table")
        .legend(|(x, y)| Rectangle::new([(x, y - 5), (x + 15, y + 5)], BLACK.stroke_width(2)));
    chart.configure_series_labels().border_style(BLACK).background_style(WHITE).label_font(("sans-serif", 14)).draw()?;
    root.present()?;
    Ok(())
}
