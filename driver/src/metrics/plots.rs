//! The track metrics' pictures (PNG, plotters as in pictures.rs): the hill-shaded top view
//! with the track outline, the centreline profiles with the ripples, the particles by class.

use super::particles::Class;
use super::surface::TrackSurface;
use super::{Inputs, TrackMetrics};
use plotters::prelude::*;
use std::path::Path;

type DrawResult = Result<(), Box<dyn std::error::Error>>;
const UM: f64 = 1e6;

fn extent(inp: &Inputs) -> (f64, f64, f64, f64, f64, f64) {
    let (dx, dy) = inp.map.spacing();
    let (xs, ys) = (&inp.map.xs, &inp.map.ys);
    ((xs[0] - 0.5 * dx) * UM, (xs[xs.len() - 1] + 0.5 * dx) * UM, (ys[0] - 0.5 * dy) * UM, (ys[ys.len() - 1] + 0.5 * dy) * UM, dx, dy)
}

type LineChart<'a, 'b> = ChartContext<'a, BitMapBackend<'b>, Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>>;

/// The axes of a line chart (the profiles and the pool against time): caption, ranges and
/// axis names, one style for all.
fn line_chart<'a, 'b>(
    root: &'a DrawingArea<BitMapBackend<'b>, plotters::coord::Shift>,
    caption: &str,
    x: std::ops::Range<f64>,
    y: std::ops::Range<f64>,
    x_desc: &str,
    y_desc: &str,
) -> Result<LineChart<'a, 'b>, Box<dyn std::error::Error>> {
    let mut chart =
        ChartBuilder::on(root).caption(caption, ("sans-serif", 20)).margin(15).x_label_area_size(45).y_label_area_size(70).build_cartesian_2d(x, y)?;
    chart.configure_mesh().x_desc(x_desc).y_desc(y_desc).axis_desc_style(("sans-serif", 16)).label_style(("sans-serif", 14)).draw()?;
    Ok(chart)
}

/// The series labels of a line chart, on a pale box at `at`.
fn series_labels<'a, 'b: 'a>(chart: &mut LineChart<'a, 'b>, at: SeriesLabelPosition) -> DrawResult {
    chart.configure_series_labels().border_style(BLACK).background_style(WHITE.mix(0.9)).label_font(("sans-serif", 13)).position(at).draw()?;
    Ok(())
}

fn colour_bar(area: &DrawingArea<BitMapBackend, plotters::coord::Shift>, lo: f64, hi: f64, label: &str) -> DrawResult {
    crate::pictures::viridis_colour_bar(area, lo, hi, label, 40)
}

/// Each track's axis (dashed black) and its measured edges (white dots) on a top view.
fn track_outlines<DB: DrawingBackend>(
    chart: &mut ChartContext<'_, DB, Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>>,
    inp: &Inputs,
    tracks: &[TrackSurface],
) -> DrawResult
where
    DB::ErrorType: 'static,
{
    for (seg, t) in inp.path.segments.iter().zip(tracks) {
        let a = seg.point(0.0, 0.0);
        let b = seg.point(seg.length(), 0.0);
        chart.draw_series(DashedLineSeries::new(vec![(a[0] * UM, a[1] * UM), (b[0] * UM, b[1] * UM)], 6, 4, BLACK.stroke_width(1)))?;
        for side in 0..2 {
            let pts: Vec<(f64, f64)> =
                t.profile.iter().filter(|s| s.width > 0.0).map(|s| seg.point(s.s, s.edges[side])).map(|p| (p[0] * UM, p[1] * UM)).collect();
            chart.draw_series(pts.iter().map(|p| Circle::new(*p, 1, WHITE.filled())))?;
        }
    }
    Ok(())
}

/// The cells of a height map as rectangles (um), coloured by elevation `e_um` (um, on the
/// scale lo..lo + span) and hill-shaded: Lambert shading of the surface normal
/// (-dz/dx, -dz/dy, 1) under a light from (-1, 1, 1.5), the upper left.
fn shaded_cells(m: &super::surface::HeightMap, e_um: &[f64], dx: f64, dy: f64, lo: f64, span: f64) -> Vec<Rectangle<(f64, f64)>> {
    let (nx, ny) = (m.xs.len(), m.ys.len());
    let at = |i: usize, j: usize| e_um[j * nx + i];
    let mut cells = Vec::new();
    for j in 0..ny {
        for i in 0..nx {
            let v = at(i, j);
            if !v.is_finite() {
                continue;
            }
            let gx = (at((i + 1).min(nx - 1), j) - at(i.saturating_sub(1), j)) / (2.0 * dx * UM);
            let gy = (at(i, (j + 1).min(ny - 1)) - at(i, j.saturating_sub(1))) / (2.0 * dy * UM);
            let shade = ((gx - gy + 1.5) / ((gx * gx + gy * gy + 1.0).sqrt() * 4.25f64.sqrt())).clamp(0.0, 1.0);
            let c = ViridisRGB::get_color((v - lo) / span);
            let k = 0.35 + 0.65 * shade;
            let c = RGBColor((c.0 as f64 * k) as u8, (c.1 as f64 * k) as u8, (c.2 as f64 * k) as u8);
            let (x, y) = (m.xs[i] * UM, m.ys[j] * UM);
            cells.push(Rectangle::new([(x - 0.5 * dx * UM, y - 0.5 * dy * UM), (x + 0.5 * dx * UM, y + 0.5 * dy * UM)], c.filled()));
        }
    }
    cells
}

/// Elevation of the metal above the original substrate seen from above, hill-shaded (light
/// from the upper left), with each track's measured edges (white) and axis (dashed black).
pub fn top_view(inp: &Inputs, tracks: &[TrackSurface], out: &Path) -> DrawResult {
    let m = &inp.map;
    if m.xs.len() < 2 || m.ys.len() < 2 {
        return Ok(());
    }
    let (x0, x1, y0, y1, dx, dy) = extent(inp);
    let e: Vec<f64> = m.h.iter().zip(&m.z0).map(|(h, z)| h - z).collect();
    let fin: Vec<f64> = e.iter().copied().filter(|v| v.is_finite()).collect();
    let lo = fin.iter().copied().fold(f64::MAX, f64::min) * UM;
    let hi = fin.iter().copied().fold(f64::MIN, f64::max) * UM;
    let span = (hi - lo).max(1e-9);
    let w = 1100u32;
    let ph = ((w as f64 - 230.0) * (y1 - y0) / (x1 - x0)).clamp(200.0, 900.0) as u32;
    let root = BitMapBackend::new(out, (w, ph + 110)).into_drawing_area();
    root.fill(&WHITE)?;
    let (main, legend) = root.split_horizontally(w - 130);
    let mut chart = ChartBuilder::on(&main)
        .caption(format!("metal above the original substrate, hill-shaded, t = {:.4e} s", inp.time), ("sans-serif", 20))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    chart.configure_mesh().disable_mesh().x_desc("x (um)").y_desc("y (um)").axis_desc_style(("sans-serif", 16)).label_style(("sans-serif", 14)).draw()?;
    let e_um: Vec<f64> = e.iter().map(|v| v * UM).collect();
    chart.draw_series(shaded_cells(m, &e_um, dx, dy, lo, span))?;
    track_outlines(&mut chart, inp, tracks)?;
    colour_bar(&legend, lo, lo + span, "metal above substrate (um)")?;
    root.present()?;
    Ok(())
}

/// Centreline elevation along each track, the fitted ripple (its crests marked), and the
/// gaps' level.
pub fn profiles(tracks: &[TrackSurface], m: &TrackMetrics, out: &Path) -> DrawResult {
    let all: Vec<(f64, f64)> = tracks.iter().flat_map(|t| t.profile.iter().filter(|s| s.elevation.is_finite()).map(|s| (s.s * UM, s.elevation * UM))).collect();
    if all.is_empty() {
        return Ok(());
    }
    let (s0, s1) = all.iter().fold((f64::MAX, f64::MIN), |a, p| (a.0.min(p.0), a.1.max(p.0)));
    let (e0, e1) = all.iter().fold((m.gap_level * UM, m.gap_level * UM), |a, p| (a.0.min(p.1), a.1.max(p.1)));
    let pad = 0.08 * (e1 - e0).max(1.0);
    let root = BitMapBackend::new(out, (1000, 550)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = line_chart(
        &root,
        "centreline metal height above the original substrate",
        s0..s1.max(s0 + 1.0),
        (e0 - pad)..(e1 + pad),
        "distance along the track (um)",
        "height (um)",
    )?;
    let colours = [RGBColor(40, 90, 180), RGBColor(200, 60, 40), RGBColor(40, 150, 60), RGBColor(150, 80, 170)];
    for (i, t) in tracks.iter().enumerate() {
        let c = colours[i % colours.len()];
        let pts: Vec<(f64, f64)> = t.profile.iter().filter(|s| s.elevation.is_finite()).map(|s| (s.s * UM, s.elevation * UM)).collect();
        let r = m.tracks.get(i);
        let label = match r.and_then(|r| r.ripple_wavelength.zip(r.ripple_amplitude)) {
            Some((l, a)) => format!("track {}: ripple {:.1} um wavelength, {:.2} um amplitude", i + 1, l * UM, a * UM),
            None => format!("track {}: no ripple measured", i + 1),
        };
        chart
            .draw_series(LineSeries::new(pts.clone(), c.stroke_width(2)))?
            .label(label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
        // Molten stations (left out of the statistics) in grey.
        chart.draw_series(
            t.profile
                .iter()
                .filter(|s| s.molten && s.elevation.is_finite())
                .map(|s| Circle::new((s.s * UM, s.elevation * UM), 2, RGBColor(150, 150, 150).filled())),
        )?;
        // The ripple's crests: the local maxima of the profile one wavelength apart.
        if let Some(l) = r.and_then(|r| r.ripple_wavelength) {
            let w = ((l * UM) / (pts.get(1).map_or(1.0, |p| p.0) - pts.first().map_or(0.0, |p| p.0)).max(1e-9) * 0.5).round().max(1.0) as usize;
            let crests: Vec<(f64, f64)> =
                (0..pts.len()).filter(|&k| pts[k.saturating_sub(w)..(k + w + 1).min(pts.len())].iter().all(|q| q.1 <= pts[k].1)).map(|k| pts[k]).collect();
            chart.draw_series(crests.iter().map(|p| TriangleMarker::new(*p, 6, c.filled())))?;
        }
    }
    let g = m.gap_level * UM;
    chart
        .draw_series(DashedLineSeries::new(vec![(s0, g), (s1, g)], 8, 5, BLACK.stroke_width(1)))?
        .label(format!("gap level {:.1} um (powder metal per area)", g))
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK.stroke_width(1)));
    series_labels(&mut chart, SeriesLabelPosition::LowerRight)?;
    root.present()?;
    Ok(())
}

pub fn class_colour(c: Class) -> RGBColor {
    match c {
        Class::Melted => RGBColor(220, 40, 30),
        Class::Ejected => RGBColor(150, 60, 190),
        Class::Swept => RGBColor(30, 110, 220),
        Class::Collided => RGBColor(240, 150, 20),
        Class::Still => RGBColor(150, 150, 150),
    }
}

/// Top view of every particle's move from its first to its last record, an arrow coloured
/// by class (the paper's Fig. 3), over the scan path.
pub fn particle_classes(inp: &Inputs, classes: &[Class], out: &Path) -> DrawResult {
    if inp.paths.is_empty() || inp.map.xs.len() < 2 {
        return Ok(());
    }
    let (x0, x1, y0, y1, _, _) = extent(inp);
    let w = 1000u32;
    let ph = ((w as f64 - 100.0) * (y1 - y0) / (x1 - x0)).clamp(200.0, 900.0) as u32;
    let root = BitMapBackend::new(out, (w, ph + 110)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption("particles from first to last record, by class (top view)", ("sans-serif", 20))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    chart.configure_mesh().disable_mesh().x_desc("x (um)").y_desc("y (um)").axis_desc_style(("sans-serif", 16)).label_style(("sans-serif", 14)).draw()?;
    for seg in &inp.path.segments {
        let (a, b) = (seg.point(0.0, 0.0), seg.point(seg.length(), 0.0));
        chart.draw_series(DashedLineSeries::new(vec![(a[0] * UM, a[1] * UM), (b[0] * UM, b[1] * UM)], 6, 4, BLACK.stroke_width(1)))?;
    }
    let px = (w as f64 - 80.0) / (x1 - x0);
    for (p, c) in inp.paths.iter().zip(classes) {
        let col = class_colour(*c);
        let (a, b) = ((p.first[0] * UM, p.first[1] * UM), (p.last[0] * UM, p.last[1] * UM));
        chart.draw_series(std::iter::once(Circle::new(a, ((p.radius * UM) * px).max(1.0) as i32, col.mix(0.3).filled())))?;
        if *c != Class::Melted {
            chart.draw_series(std::iter::once(PathElement::new(vec![a, b], col.stroke_width(2))))?;
            // Arrow head: two short strokes back from the end.
            let (ddx, ddy) = (b.0 - a.0, b.1 - a.1);
            let l = ddx.hypot(ddy);
            if l > 1e-9 {
                let hl = (0.35 * l).min(8.0);
                let (ux, uy) = (ddx / l, ddy / l);
                for sgn in [-1.0, 1.0] {
                    let q = (b.0 - hl * (ux * 0.87 - sgn * uy * 0.5), b.1 - hl * (uy * 0.87 + sgn * ux * 0.5));
                    chart.draw_series(std::iter::once(PathElement::new(vec![b, q], col.stroke_width(2))))?;
                }
            }
        }
    }
    for c in [Class::Melted, Class::Ejected, Class::Swept, Class::Collided, Class::Still] {
        let n = classes.iter().filter(|k| **k == c).count();
        let col = class_colour(c);
        chart
            .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())?
            .label(format!("{} ({n})", c.name()))
            .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 15, y + 5)], col.filled()));
    }
    chart.configure_series_labels().border_style(BLACK).background_style(WHITE.mix(0.85)).label_font(("sans-serif", 14)).draw()?;
    root.present()?;
    Ok(())
}

/// The data of melt_pool_vs_time.png, written beside it (t in s, sizes in m): what the
/// picture shows, readable without decoding the image.
pub fn pool_csv(h: &[super::PoolAt]) -> String {
    let mut s = String::from("t,length,width,depth\n");
    for p in h {
        s.push_str(&format!("{:e},{:e},{:e},{:e}\n", p.t, p.length, p.width, p.depth));
    }
    s
}

/// Melt-pool length, width and depth (PoolAt) against time, one point per written time;
/// the series also as CSV beside the picture (same name, .csv).
pub fn pool_vs_time(h: &[super::PoolAt], out: &Path) -> DrawResult {
    if h.is_empty() {
        return Ok(());
    }
    std::fs::write(out.with_extension("csv"), pool_csv(h))?;
    let t1 = h.iter().map(|p| p.t * UM).fold(0.0, f64::max).max(1.0);
    let top = h.iter().map(|p| p.length.max(p.width).max(p.depth) * UM).fold(0.0, f64::max).max(1.0) * 1.1;
    let root = BitMapBackend::new(out, (1000, 550)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = line_chart(&root, "melt pool (metal at or above the liquidus) at the written times", 0.0..t1, 0.0..top, "time (us)", "size (um)")?;
    let series: [(&str, RGBColor, fn(&super::PoolAt) -> f64); 3] = [
        ("length (x extent)", RGBColor(40, 90, 180), |p| p.length),
        ("width (y extent)", RGBColor(200, 60, 40), |p| p.width),
        ("depth below the original substrate", RGBColor(40, 150, 60), |p| p.depth),
    ];
    for (label, c, f) in series {
        let pts: Vec<(f64, f64)> = h.iter().map(|p| (p.t * UM, f(p) * UM)).collect();
        chart
            .draw_series(LineSeries::new(pts.clone(), c.stroke_width(2)))?
            .label(label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
        chart.draw_series(pts.iter().map(|p| Circle::new(*p, 4, c.filled())))?;
    }
    series_labels(&mut chart, SeriesLabelPosition::UpperLeft)?;
    root.present()?;
    Ok(())
}

/// y-z cross-sections of the last written fields at three stations of the first track:
/// metal fraction (left) and temperature (right), one row per station, each with its bar.
pub fn cross_sections(sections: &[super::Section], time: f64, out: &Path) -> DrawResult {
    if sections.is_empty() {
        return Ok(());
    }
    let s0 = &sections[0];
    let (ny, nz) = (s0.ys.len(), s0.zs.len());
    if ny < 2 || nz < 2 {
        return Ok(());
    }
    let (dy, dz) = ((s0.ys[ny - 1] - s0.ys[0]) / (ny - 1) as f64, (s0.zs[nz - 1] - s0.zs[0]) / (nz - 1) as f64);
    let (y0, y1) = ((s0.ys[0] - 0.5 * dy) * UM, (s0.ys[ny - 1] + 0.5 * dy) * UM);
    let (z0, z1) = ((s0.zs[0] - 0.5 * dz) * UM, (s0.zs[nz - 1] + 0.5 * dz) * UM);
    let t_lo = sections.iter().flat_map(|s| s.temperature.iter().copied()).fold(f64::MAX, f64::min);
    let t_hi = sections.iter().flat_map(|s| s.temperature.iter().copied()).fold(f64::MIN, f64::max).max(t_lo + 1.0);
    let panel_w = 520u32;
    let panel_h = ((panel_w as f64 - 90.0) * (z1 - z0) / (y1 - y0)).clamp(150.0, 500.0) as u32 + 90;
    let root = BitMapBackend::new(out, (2 * (panel_w + 110), panel_h * sections.len() as u32 + 40)).into_drawing_area();
    root.fill(&WHITE)?;
    let (title, body) = root.split_vertically(40);
    title.titled(&format!("cross-sections (y-z) at t = {time:.4e} s: metal fraction and temperature"), ("sans-serif", 20))?;
    let rows = body.split_evenly((sections.len(), 1));
    for (s, row) in sections.iter().zip(rows) {
        let (left, right) = row.split_horizontally(panel_w + 110);
        for (k, half) in [left, right].into_iter().enumerate() {
            let (plot, bar) = half.split_horizontally(panel_w);
            let (vals, lo, hi, what) = if k == 0 { (&s.alpha, 0.0, 1.0, "alpha.metal") } else { (&s.temperature, t_lo, t_hi, "T (K)") };
            let mut chart = ChartBuilder::on(&plot)
                .caption(format!("{what} at x = {:.0} um ({:.0} um along the track)", s.x * UM, s.s * UM), ("sans-serif", 15))
                .margin(8)
                .x_label_area_size(35)
                .y_label_area_size(55)
                .build_cartesian_2d(y0..y1, z0..z1)?;
            chart
                .configure_mesh()
                .disable_mesh()
                .x_desc("y (um)")
                .y_desc("z (um)")
                .axis_desc_style(("sans-serif", 14))
                .label_style(("sans-serif", 12))
                .draw()?;
            chart.draw_series((0..nz).flat_map(|iz| {
                (0..ny).map(move |iy| {
                    let v = vals[iz * ny + iy];
                    let (y, z) = (s.ys[iy], s.zs[iz]);
                    Rectangle::new(
                        [((y - 0.5 * dy) * UM, (z - 0.5 * dz) * UM), ((y + 0.5 * dy) * UM, (z + 0.5 * dz) * UM)],
                        ViridisRGB::get_color(((v - lo) / (hi - lo)).clamp(0.0, 1.0)).filled(),
                    )
                })
            }))?;
            colour_bar(&bar, lo, hi, what)?;
        }
    }
    root.present()?;
    Ok(())
}

/// `report --compare`: overlays of the cases, one colour each: every track's centreline
/// elevation (`profiles_out`) and the melt pool's width and depth against time (`pool_out`).
pub fn compare_overlays(cases: &[(String, TrackMetrics, Vec<TrackSurface>)], profiles_out: &Path, pool_out: &Path) -> DrawResult {
    let colours = [RGBColor(40, 90, 180), RGBColor(200, 60, 40), RGBColor(40, 150, 60), RGBColor(150, 80, 170), RGBColor(230, 140, 20), RGBColor(20, 160, 170)];
    // profiles
    let pts: Vec<Vec<Vec<(f64, f64)>>> = cases
        .iter()
        .map(|(_, _, ts)| ts.iter().map(|t| t.profile.iter().filter(|s| s.elevation.is_finite()).map(|s| (s.s * UM, s.elevation * UM)).collect()).collect())
        .collect();
    let all: Vec<(f64, f64)> = pts.iter().flatten().flatten().copied().collect();
    if !all.is_empty() {
        let (s0, s1) = all.iter().fold((f64::MAX, f64::MIN), |a, p| (a.0.min(p.0), a.1.max(p.0)));
        let (e0, e1) = all.iter().fold((f64::MAX, f64::MIN), |a, p| (a.0.min(p.1), a.1.max(p.1)));
        let pad = 0.08 * (e1 - e0).max(1.0);
        let root = BitMapBackend::new(profiles_out, (1000, 550)).into_drawing_area();
        root.fill(&WHITE)?;
        let mut chart = line_chart(
            &root,
            "centreline metal height above the original substrate, per case and track",
            s0..s1.max(s0 + 1.0),
            (e0 - pad)..(e1 + pad),
            "distance along the track (um)",
            "height (um)",
        )?;
        for (k, ((name, _, _), tracks)) in cases.iter().zip(&pts).enumerate() {
            let c = colours[k % colours.len()];
            for (i, p) in tracks.iter().enumerate() {
                let s = chart.draw_series(LineSeries::new(p.clone(), c.stroke_width(if i == 0 { 2 } else { 1 })))?;
                if i == 0 {
                    s.label(name.clone()).legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
                }
            }
        }
        series_labels(&mut chart, SeriesLabelPosition::LowerRight)?;
        root.present()?;
    }
    // pool against time
    let t1 = cases.iter().flat_map(|(_, m, _)| m.melt_pool_history.iter().map(|p| p.t * UM)).fold(0.0, f64::max).max(1.0);
    let top = cases.iter().flat_map(|(_, m, _)| m.melt_pool_history.iter().map(|p| p.width.max(p.depth) * UM)).fold(0.0, f64::max).max(1.0) * 1.1;
    let root = BitMapBackend::new(pool_out, (1000, 550)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = line_chart(&root, "melt pool width (solid) and depth below the substrate (dashed), per case", 0.0..t1, 0.0..top, "time (us)", "size (um)")?;
    for (k, (name, m, _)) in cases.iter().enumerate() {
        let c = colours[k % colours.len()];
        let w: Vec<(f64, f64)> = m.melt_pool_history.iter().map(|p| (p.t * UM, p.width * UM)).collect();
        let d: Vec<(f64, f64)> = m.melt_pool_history.iter().map(|p| (p.t * UM, p.depth * UM)).collect();
        chart
            .draw_series(LineSeries::new(w, c.stroke_width(2)))?
            .label(name.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
        chart.draw_series(DashedLineSeries::new(d, 8, 5, c.stroke_width(2)))?;
    }
    series_labels(&mut chart, SeriesLabelPosition::UpperLeft)?;
    root.present()?;
    Ok(())
}

/// One panel of [`top_views_side_by_side`]: its plotting area in pixels (left, top, right,
/// bottom) and the x, y ranges it shows (um), so that a point can be found in the picture.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Panel {
    pub pixels: (i32, i32, i32, i32),
    pub x_um: (f64, f64),
    pub y_um: (f64, f64),
}

/// The elevation range (um) over every case's map: one colour scale for all panels, so
/// that equal colours are equal heights across the cases.
pub fn common_scale(maps: &[&super::surface::HeightMap]) -> (f64, f64) {
    let (lo, hi) = maps
        .iter()
        .flat_map(|m| m.h.iter().zip(&m.z0).map(|(h, z)| (h - z) * UM))
        .filter(|v| v.is_finite())
        .fold((f64::MAX, f64::MIN), |a, v| (a.0.min(v), a.1.max(v)));
    if lo > hi {
        (0.0, 1.0)
    } else {
        (lo, hi.max(lo + 1e-9))
    }
}

/// `report --compare` for cases with several tracks (multiTrack at three hatches): each
/// case's metal surface seen from above, side by side on one colour scale, hill-shaded as
/// in [`top_view`], with the tracks' axes (dashed) and measured edges (white); the panel's
/// title is the case's name and its gaps and sticking particles.
pub fn top_views_side_by_side(cases: &[(String, &Inputs, &[TrackSurface], &TrackMetrics)], out: &Path) -> Result<Vec<Panel>, Box<dyn std::error::Error>> {
    let (w, h) = side_by_side_size(cases);
    let root = BitMapBackend::new(out, (w, h)).into_drawing_area();
    let panels = draw_side_by_side(&root, cases)?;
    root.present()?;
    Ok(panels)
}

fn side_by_side_size(cases: &[(String, &Inputs, &[TrackSurface], &TrackMetrics)]) -> (u32, u32) {
    let n = cases.len().max(1) as u32;
    // each panel 420 px wide for its map, its height from the map's aspect
    let aspect = cases.iter().map(|(_, inp, _, _)| extent(inp)).map(|(x0, x1, y0, y1, _, _)| (y1 - y0) / (x1 - x0).max(1e-9)).fold(0.0, f64::max);
    let ph = (360.0 * aspect).clamp(200.0, 900.0) as u32;
    (n * 450 + 130, ph + 120)
}

pub fn draw_side_by_side<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    cases: &[(String, &Inputs, &[TrackSurface], &TrackMetrics)],
) -> Result<Vec<Panel>, Box<dyn std::error::Error>>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let maps: Vec<&super::surface::HeightMap> = cases.iter().map(|(_, inp, _, _)| &inp.map).collect();
    let (lo, hi) = common_scale(&maps);
    let span = hi - lo;
    let (pw, _) = root.dim_in_pixel();
    let (row, legend) = root.split_horizontally(pw.saturating_sub(130));
    let n = cases.len().max(1);
    let cells = row.split_evenly((1, n));
    let mut panels = Vec::new();
    for ((name, inp, tracks, m), area) in cases.iter().zip(cells.iter()) {
        let mp = &inp.map;
        if mp.xs.len() < 2 || mp.ys.len() < 2 {
            continue;
        }
        let (x0, x1, y0, y1, dx, dy) = extent(inp);
        let gaps: f64 = m.tracks.iter().map(|t| t.discontinuities.total_length).sum();
        let sticking: usize = m.tracks.iter().map(|t| t.sticking_particles).sum();
        let mut chart = ChartBuilder::on(area)
            .caption(format!("{name}: gaps {:.0} um, sticking {sticking}", gaps * UM), ("sans-serif", 15))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(55)
            .build_cartesian_2d(x0..x1, y0..y1)?;
        chart.configure_mesh().disable_mesh().x_desc("x (um)").y_desc("y (um)").axis_desc_style(("sans-serif", 15)).label_style(("sans-serif", 13)).draw()?;
        let e: Vec<f64> = mp.h.iter().zip(&mp.z0).map(|(h, z)| (h - z) * UM).collect();
        chart.draw_series(shaded_cells(mp, &e, dx, dy, lo, span))?;
        track_outlines(&mut chart, inp, tracks)?;
        let (xr, yr) = chart.plotting_area().get_pixel_range();
        panels.push(Panel { pixels: (xr.start, yr.start, xr.end, yr.end), x_um: (x0, x1), y_um: (y0, y1) });
    }
    crate::pictures::viridis_colour_bar(&legend, lo, hi, "metal above substrate (um)", 40)?;
    Ok(panels)
}

#[cfg(test)]
mod side_by_side_tests {
    use super::super::surface::{HeightMap, Segment};
    use super::super::{compute, ScanPath};
    use super::*;

    /// A synthetic case on 4 um cells over 400 x 300 um: `height(x, y)` in m.
    fn case(height: impl Fn(f64, f64) -> f64, axes: &[f64]) -> Inputs {
        let d = 4e-6;
        let xs: Vec<f64> = (0..100).map(|i| (i as f64 + 0.5) * d).collect();
        let ys: Vec<f64> = (0..75).map(|j| (j as f64 + 0.5) * d).collect();
        let h: Vec<f64> = ys.iter().flat_map(|&y| xs.iter().map(move |&x| (x, y))).map(|(x, y)| height(x, y)).collect();
        let n = h.len();
        let segs = axes.iter().map(|a| Segment { start: [20e-6, *a], end: [380e-6, *a] }).collect();
        Inputs {
            map: HeightMap { xs, ys, h, z0: vec![0.0; n], molten: vec![false; n] },
            path: ScanPath { segments: segs, speed: 0.6, starts: vec![0.0; axes.len()], hatch: Some(90e-6) },
            time: 1.0,
            threshold: 2e-6,
            gap_level: 10e-6,
            cell: [d; 3],
            paths: vec![],
            melt: None,
            pool_history: vec![],
            sections: vec![],
        }
    }

    #[test]
    fn the_hatches_side_by_side_share_one_colour_scale_and_put_each_point_where_it_is() {
        // Case A: three tracks 30 um high, 40 um wide, at y = 60 / 150 / 240 um; the middle
        // one has a gap at x 180..220 um. Case B: one flat layer 20 um high everywhere.
        let axes = [60e-6, 150e-6, 240e-6];
        let a = case(
            |x, y| if axes.iter().any(|c| (y - c).abs() <= 20e-6) && !((180e-6..220e-6).contains(&x) && (y - 150e-6).abs() <= 20e-6) { 30e-6 } else { 0.0 },
            &axes,
        );
        let b = case(|_, _| 20e-6, &[150e-6]);
        let (ma, sa, _) = compute(&a);
        let (mb, sb, _) = compute(&b);
        assert_eq!(common_scale(&[&a.map, &b.map]), (0.0, 30.0));
        let cases = vec![("hatch A".to_string(), &a, sa.as_slice(), &ma), ("hatch B".to_string(), &b, sb.as_slice(), &mb)];
        let (w, h) = side_by_side_size(&cases);
        let mut buf = vec![0u8; (w * h * 3) as usize];
        let panels = {
            let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
            let p = draw_side_by_side(&root, &cases).unwrap();
            root.present().unwrap();
            p
        };
        assert_eq!(panels.len(), 2);
        assert!(panels[1].pixels.0 > panels[0].pixels.2, "the panels overlap: {panels:?}");
        for p in &panels {
            let r = [p.x_um.0, p.x_um.1, p.y_um.0, p.y_um.1];
            assert!(r.iter().zip([0.0, 400.0, 0.0, 300.0]).all(|(a, b)| (a - b).abs() < 1e-9), "the panel shows {r:?} um, expected the 400 x 300 um map");
        }
        // a flat top's shade: normal (0, 0, 1), light (-1, 1, 1.5)
        let k = 0.35 + 0.65 * 1.5 / 4.25f64.sqrt();
        let expect = |f: f64| {
            let c = ViridisRGB::get_color(f);
            [(c.0 as f64 * k) as u8, (c.1 as f64 * k) as u8, (c.2 as f64 * k) as u8]
        };
        let pixel = |p: &Panel, x: f64, y: f64| {
            let (l, t, r, bm) = p.pixels;
            let px = l as f64 + (x - p.x_um.0) / (p.x_um.1 - p.x_um.0) * (r - l) as f64;
            let py = t as f64 + (p.y_um.1 - y) / (p.y_um.1 - p.y_um.0) * (bm - t) as f64;
            let i = 3 * (py as usize * w as usize + px as usize);
            [buf[i], buf[i + 1], buf[i + 2]]
        };
        // 10 um beside the middle axis (off its dashed line and the edges' dots)
        for (what, got, want) in [
            ("A on the middle track", pixel(&panels[0], 100.0, 140.0), expect(1.0)),
            ("A in the middle track's gap", pixel(&panels[0], 200.0, 140.0), expect(0.0)),
            ("A between tracks", pixel(&panels[0], 300.0, 105.0), expect(0.0)),
            ("B's layer, 20 of 30 um", pixel(&panels[1], 100.0, 140.0), expect(20.0 / 30.0)),
        ] {
            assert!(got.iter().zip(want).all(|(g, w)| (*g as i32 - w as i32).abs() <= 2), "{what}: pixel {got:?}, expected {want:?}");
        }
    }
}
