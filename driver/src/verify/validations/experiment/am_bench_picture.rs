//! The cross-section picture of `validate am-bench-in625`: the y-z section of the metal and
//! its temperature at the measuring station (the x of the deepest 1563 K crossing), mirrored
//! about the symmetry plane, with the measured width and depth drawn in as a red box, beside
//! the x-z section along the track's centre plane (the depression and the pool's length).

use crate::verify::harness::cases::bare_plate::Field;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

type DrawResult = Result<(), Box<dyn std::error::Error>>;

/// Where the pictures go: <repo>/runs/validation/am-bench-in625 (ignored by git), else the
/// system's temporary folder.
pub fn picture_dir() -> PathBuf {
    let base = crate::verify::harness::tutorials().ok().and_then(|t| t.parent().map(|p| p.join("runs"))).unwrap_or_else(std::env::temp_dir);
    base.join("validation").join("am-bench-in625")
}

/// What the picture shows besides the field: the melt boundary, the station, the pool the
/// run measured and the measured one (None: no measurement for these settings).
pub struct Section<'a> {
    pub field: &'a Field,
    pub melt_boundary: f64,
    pub ix: usize,
    pub width: f64,
    pub depth: f64,
    pub measured: Option<(f64, f64)>,
    pub title: String,
}

/// Cells at or above the melt boundary inside the metal are outlined in black; gas is light
/// grey; T in colour from 298 K to 3500 K (hotter is the top colour); z = 0 dashed white.
pub fn draw(s: &Section, out: &Path) -> DrawResult {
    let um = 1e6;
    let f = s.field;
    let (tlo, thi) = (298.0, 3500.0);
    let d = f.dx * um;
    let (ymax, xmax) = (f.ny as f64 * d, f.nx as f64 * d);
    let (zmin, zmax) = (-(f.nzm as f64) * d, (f.nz - f.nzm) as f64 * d);
    let root = BitMapBackend::new(out, (1500, 560)).into_drawing_area();
    root.fill(&WHITE)?;
    let (main, legend) = root.split_horizontally(1380);
    let (title_area, panels) = main.split_vertically(40);
    title_area.titled(&s.title, ("sans-serif", 18))?;
    let width_px = (1380.0 * 2.0 * ymax / (2.0 * ymax + xmax)).round() as u32;
    let (left, right) = panels.split_horizontally(width_px.clamp(300, 900));
    let colour = |c: usize| {
        if f.metal(c) {
            ViridisRGB::get_color(((f.t[c] - tlo) / (thi - tlo)).clamp(0.0, 1.0))
        } else {
            RGBColor(225, 225, 225)
        }
    };
    let hot = |c: usize| f.metal(c) && f.t[c] >= s.melt_boundary;

    // y-z at the station
    let measured_text = s.measured.map_or("no measurement".to_string(), |(w, dp)| format!("red {:.0} x {:.0}", w * um, dp * um));
    let mut chart = ChartBuilder::on(&left)
        .caption(format!("y-z, x = {:.0} um: {:.0} x {:.0} um; {measured_text}", (s.ix as f64 + 0.5) * d, s.width * um, s.depth * um), ("sans-serif", 14))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(55)
        .build_cartesian_2d(-ymax..ymax, zmin..zmax)?;
    chart.configure_mesh().disable_mesh().x_desc("y (um)").y_desc("z (um)").axis_desc_style(("sans-serif", 15)).label_style(("sans-serif", 13)).draw()?;
    let (mut rects, mut edges) = (Vec::new(), Vec::new());
    for k in 0..f.nz {
        for j in 0..f.ny {
            let c = f.c(s.ix, j, k);
            let (z0, z1) = (zmin + k as f64 * d, zmin + (k + 1) as f64 * d);
            for sgn in [-1.0, 1.0] {
                let (y0, y1) = (sgn * j as f64 * d, sgn * (j + 1) as f64 * d);
                rects.push(Rectangle::new([(y0.min(y1), z0), (y0.max(y1), z1)], colour(c).filled()));
                if hot(c) {
                    if j + 1 == f.ny || !hot(f.c(s.ix, j + 1, k)) {
                        edges.push(vec![(y1, z0), (y1, z1)]);
                    }
                    if k == 0 || !hot(f.c(s.ix, j, k - 1)) {
                        edges.push(vec![(y0, z0), (y1, z0)]);
                    }
                    if k + 1 == f.nz || !hot(f.c(s.ix, j, k + 1)) {
                        edges.push(vec![(y0, z1), (y1, z1)]);
                    }
                }
            }
        }
    }
    chart.draw_series(rects)?;
    chart.draw_series(edges.into_iter().map(|e| PathElement::new(e, BLACK.stroke_width(2))))?;
    chart.draw_series(DashedLineSeries::new(vec![(-ymax, 0.0), (ymax, 0.0)], 6, 4, WHITE.stroke_width(1)))?;
    if let Some((w, dp)) = s.measured {
        let (hw, dp) = (0.5 * w * um, dp * um);
        chart.draw_series(std::iter::once(PathElement::new(vec![(-hw, 0.0), (-hw, -dp), (hw, -dp), (hw, 0.0)], RED.stroke_width(3))))?;
    }

    // x-z along the centre plane (the row next to y = 0)
    let mut chart = ChartBuilder::on(&right)
        .caption("x-z at the centre plane (beam moving to +x; dashed: the station)", ("sans-serif", 15))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(55)
        .build_cartesian_2d(0.0..xmax, zmin..zmax)?;
    chart.configure_mesh().disable_mesh().x_desc("x (um)").y_desc("z (um)").axis_desc_style(("sans-serif", 15)).label_style(("sans-serif", 13)).draw()?;
    let (mut rects, mut edges) = (Vec::new(), Vec::new());
    for k in 0..f.nz {
        for i in 0..f.nx {
            let c = f.c(i, 0, k);
            let (x0, x1, z0, z1) = (i as f64 * d, (i + 1) as f64 * d, zmin + k as f64 * d, zmin + (k + 1) as f64 * d);
            rects.push(Rectangle::new([(x0, z0), (x1, z1)], colour(c).filled()));
            if hot(c) {
                if i + 1 < f.nx && !hot(f.c(i + 1, 0, k)) {
                    edges.push(vec![(x1, z0), (x1, z1)]);
                }
                if i > 0 && !hot(f.c(i - 1, 0, k)) {
                    edges.push(vec![(x0, z0), (x0, z1)]);
                }
                if k == 0 || !hot(f.c(i, 0, k - 1)) {
                    edges.push(vec![(x0, z0), (x1, z0)]);
                }
                if k + 1 == f.nz || !hot(f.c(i, 0, k + 1)) {
                    edges.push(vec![(x0, z1), (x1, z1)]);
                }
            }
        }
    }
    chart.draw_series(rects)?;
    chart.draw_series(edges.into_iter().map(|e| PathElement::new(e, BLACK.stroke_width(2))))?;
    chart.draw_series(DashedLineSeries::new(vec![(0.0, 0.0), (xmax, 0.0)], 6, 4, WHITE.stroke_width(1)))?;
    let xs = (s.ix as f64 + 0.5) * d;
    chart.draw_series(DashedLineSeries::new(vec![(xs, zmin), (xs, zmax)], 6, 4, WHITE.stroke_width(1)))?;
    if let Some((_, dp)) = s.measured {
        chart.draw_series(DashedLineSeries::new(vec![(0.0, -dp * um), (xmax, -dp * um)], 8, 5, RED.stroke_width(2)))?;
    }

    crate::pictures::viridis_colour_bar(&legend, tlo, thi, "T (K)", 60)?;
    root.present()?;
    Ok(())
}
