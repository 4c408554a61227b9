//! A bare-plate single track of Ti-6Al-4V (no powder) at 150, 200 and 300 W,
//! 0.6 m/s, with the laser of the Eagar-Tsai table of validation-targets.md (Gaussian
//! sigma 25 um = D4sigma 100 um, absorptivity 0.35, absorbed at the metal surface), on
//! Ti-6Al-4V of Eq. 10 with latent heat and the surface losses of Eq. 4 (convection,
//! radiation, evaporation cooling) in all three runs; no recoil. Melt boundary: the
//! solidus, 1878 K.
//!
//! Three runs per power on the same cell size and time step:
//! * conduction-only: the Eagar-Tsai validation's metal half-space (tutorials/validation/eagarTsai)
//!   given the bare plate's scene (material, latent heat, losses);
//! * flow off: the plate under a gas layer (tutorials/validation/barePlate), flow off;
//! * flow on: the same with momentum, VoF, CSF with sigma(T), Marangoni, Darcy, and the
//!   conservative enthalpy transport (energySolution.transport enthalpy).
//!
//! Figures: flow off equals conduction-only (the gas layer and the VoF fields change
//! nothing while the flow is off; 0.5 %); flow on conserves the enthalpy; flow on changes
//! the pool in the direction of the outward surface flow of a negative dsigma/dT: wider, and
//! shallower below the deformed surface (asserted); the depth below the original surface is
//! reported (deeper: the depression). Widths and depths printed, cross-sections drawn (PNG)
//! into a folder printed.

use crate::error::Failure;
use crate::verify::harness::cases::bare_plate::{ledger, run, run_with, Kind, Run, Size, TM};
use crate::verify::harness::Figure;
use crate::verify::validations::Validation;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

pub const VALIDATIONS: &[Validation] = &[Validation {
    name: "bare-plate",
    about: "single track on bare Ti-6Al-4V (Eq. 10, latent heat, losses), 150/200/300 W at 0.6 m/s: pool width and depth; flow off = conduction-only; flow on conserves H, wider and shallower below the surface (Marangoni, dsigma/dT < 0); cross-section PNG",
    run: bare_plate,
}];

/// Where the pictures go: <repo>/runs/validation/bare-plate (ignored by git), else the
/// system's temporary folder.
fn picture_dir() -> PathBuf {
    let base = crate::verify::harness::tutorials().ok().and_then(|t| t.parent().map(|p| p.join("runs"))).unwrap_or_else(std::env::temp_dir);
    base.join("validation").join("bare-plate")
}

type DrawResult = Result<(), Box<dyn std::error::Error>>;

/// Cross-sections (y-z, mirrored about the symmetry plane) at the x of the deepest point,
/// flow off left and flow on right: T in colour (metal), gas light grey, the melt-pool
/// boundary T = 1878 K as black cell edges, the original surface z = 0 dashed.
fn cross_sections(off: &Run, on: &Run, title: &str, out: &Path) -> DrawResult {
    let um = 1e6;
    let (tlo, thi) = (298.0, 3500.0);
    let root = BitMapBackend::new(out, (1300, 560)).into_drawing_area();
    root.fill(&WHITE)?;
    let (main, legend) = root.split_horizontally(1180);
    let (title_area, panels) = main.split_vertically(40);
    title_area.titled(title, ("sans-serif", 20))?;
    let halves = panels.split_evenly((1, 2));
    for (area, (r, label)) in halves.iter().zip([(off, "flow off"), (on, "flow on")]) {
        let f = &r.field;
        let (ymax, zmin, zmax) = (f.ny as f64 * f.dx * um, -(f.nzm as f64) * f.dx * um, (f.nz - f.nzm) as f64 * f.dx * um);
        let mut chart = ChartBuilder::on(area)
            .caption(
                format!(
                    "{label}: width {:.0} um, depth {:.0} um below z = 0 ({:.0} below the surface), x = {:.0} um",
                    r.width * um,
                    r.depth * um,
                    f.depth_below_surface() * um,
                    (r.ix as f64 + 0.5) * f.dx * um
                ),
                ("sans-serif", 16),
            )
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(55)
            .build_cartesian_2d(-ymax..ymax, zmin..zmax)?;
        chart.configure_mesh().disable_mesh().x_desc("y (um)").y_desc("z (um)").axis_desc_style(("sans-serif", 15)).label_style(("sans-serif", 13)).draw()?;
        let d = f.dx * um;
        let i = r.ix;
        let mut rects = Vec::new();
        let mut edges = Vec::new();
        for k in 0..f.nz {
            for j in 0..f.ny {
                let c = f.c(i, j, k);
                let (z0, z1) = (zmin + k as f64 * d, zmin + (k + 1) as f64 * d);
                let colour = if f.metal(c) { ViridisRGB::get_color(((f.t[c] - tlo) / (thi - tlo)).clamp(0.0, 1.0)) } else { RGBColor(225, 225, 225) };
                let hot = |c: usize| f.metal(c) && f.t[c] >= TM;
                for s in [-1.0, 1.0] {
                    let (y0, y1) = (s * j as f64 * d, s * (j + 1) as f64 * d);
                    rects.push(Rectangle::new([(y0.min(y1), z0), (y0.max(y1), z1)], colour.filled()));
                    // melt boundary: edges between a hot cell and a cell that is not
                    if hot(c) {
                        if j + 1 == f.ny || !hot(f.c(i, j + 1, k)) {
                            edges.push(vec![(y1, z0), (y1, z1)]);
                        }
                        if k == 0 || !hot(f.c(i, j, k - 1)) {
                            edges.push(vec![(y0, z0), (y1, z0)]);
                        }
                        if k + 1 == f.nz || !hot(f.c(i, j, k + 1)) {
                            edges.push(vec![(y0, z1), (y1, z1)]);
                        }
                    }
                }
            }
        }
        chart.draw_series(rects)?;
        chart.draw_series(edges.into_iter().map(|e| PathElement::new(e, BLACK.stroke_width(2))))?;
        chart.draw_series(DashedLineSeries::new(vec![(-ymax, 0.0), (ymax, 0.0)], 6, 4, WHITE.stroke_width(1)))?;
    }
    crate::pictures::viridis_colour_bar(&legend, tlo, thi, "T (K)", 60)?;
    root.present()?;
    Ok(())
}

fn bare_plate(quick: bool) -> Result<Vec<Figure>, Failure> {
    // quick: 20 um cells, a 0.3 mm track; full: 10 um, 0.45 mm
    let sz = if quick {
        Size { dx: 20e-6, xlen: 0.5e-3, ylen: 0.2e-3, zmetal: 0.16e-3, zgas: 0.12e-3, track: (0.1e-3, 0.4e-3) }
    } else {
        Size { dx: 10e-6, xlen: 0.7e-3, ylen: 0.2e-3, zmetal: 0.16e-3, zgas: 0.12e-3, track: (0.1e-3, 0.55e-3) }
    };
    let dir = picture_dir();
    std::fs::create_dir_all(&dir)?;
    println!("bare-plate pictures: {}", dir.display());
    let mut figs = Vec::new();
    for power in [150.0, 200.0, 300.0] {
        let cond = run(Kind::ConductionOnly, power, sz)?;
        let off = run(Kind::FlowOff, power, sz)?;
        let (on, on_log) = run_with(Kind::FlowOn, power, sz, &[])?;
        // the enthalpy the flow-on run's transport did not conserve (ledger: VoF; the walls
        // are closed, so a conservative transport keeps it at round-off)
        let (absorbed, vof) = ledger(&on_log);
        let tag = format!("{power:.0}W dx={:.0}um", sz.dx * 1e6);
        let (dip, hump) = on.field.surface_range();
        let (below_off, below_on) = (off.field.depth_below_surface(), on.field.depth_below_surface());
        println!(
            "bare-plate {tag}: um width/depth below z = 0: conduction-only {:.1}/{:.1}, flow off {:.1}/{:.1}, flow on {:.1}/{:.1}; \
             below the deformed surface: flow off {:.1}, flow on {:.1} (max T over the run {:.0}/{:.0}/{:.0} K; flow on: max |u| {:.2} m/s, \
             surface {:.1} .. {:.1} um along the track, Marangoni clipped in {} / sigma floored in {} cell evaluations, T of the enthalpy transport bounded in {} cells, {} steps; wall {:.1}/{:.1}/{:.1} s)",
            cond.width * 1e6, cond.depth * 1e6, off.width * 1e6, off.depth * 1e6, on.width * 1e6, on.depth * 1e6,
            below_off * 1e6, below_on * 1e6, cond.max_t, off.max_t, on.max_t, on.max_u, dip * 1e6, hump * 1e6,
            on.clipped, on.floored, on.bounded, on.steps, cond.wall, off.wall, on.wall
        );
        let png = dir.join(format!("cross_section_{power:.0}W{}.png", if quick { "_quick" } else { "" }));
        cross_sections(
            &off,
            &on,
            &format!("bare plate, Ti-6Al-4V, {power:.0} W x 0.35, 0.6 m/s, cells {:.0} um: cross-section at the deepest point", sz.dx * 1e6),
            &png,
        )
        .map_err(|e| Failure::output(&png, e.to_string()))?;
        let wall = cond.wall + off.wall + on.wall;
        let fig =
            |metric: String, value: f64, reference: f64, tol: f64| Figure { name: "bare-plate".into(), metric, value, reference, tolerance_pct: tol, wall };
        figs.push(fig(format!("{tag} flow_off_width_vs_conduction_only(m)"), off.width, cond.width, 0.5));
        figs.push(fig(format!("{tag} flow_off_depth_vs_conduction_only(m)"), off.depth, cond.depth, 0.5));
        // the transport conserves the enthalpy (closed walls): 1 + VoF/absorbed = 1, but for
        // the cells it holds at their neighbours' bounds (counted; nearly only gas): 1e-5 of
        // the absorbed energy at 20 um cells; 0.01 % against the 19-26 % that the
        // temperature form of TEqn.H lost here (docs/flow.md)
        figs.push(fig(
            format!("{tag} flow_on_enthalpy_conserved(VoF {vof:.2e} J of {absorbed:.3e} J absorbed, {} cells bounded)", on.bounded),
            1.0 + vof / absorbed,
            1.0,
            0.01,
        ));
        // The sign of the change (dsigma/dT < 0: outward surface flow): wider (1 if on > off)
        // and shallower below the *deformed* surface (1 if on < off): the outward flow carries
        // the heat sideways instead of down. Below the original surface z = 0 the pool comes
        // out deeper, by about the depression the same flow opens under the beam (reported,
        // not asserted; docs/flow.md).
        let pct = |a: f64, b: f64| 100.0 * (a - b) / b;
        // At 150 W the quick 20 um cells do not resolve the widening: +0.2 um (1 % of a cell)
        // with Eq. 4's loss weighting, -0.1 um with lossArea metalCells, against +9 % at the
        // full form's 10 um (docs/flow.md). A sign below the measure's resolution is not a
        // figure: printed, asserted at 200 and 300 W and in the full form.
        if quick && power < 200.0 {
            println!(
                "bare-plate {tag}: flow on width {:.1} vs off {:.1} um ({:+.2} %): not resolved at these cells, not a figure",
                on.width * 1e6,
                off.width * 1e6,
                pct(on.width, off.width)
            );
        } else {
            figs.push(fig(
                format!("{tag} flow_on_wider(width {:.1} on vs {:.1} off um, {:+.1} %; 1 = wider)", on.width * 1e6, off.width * 1e6, pct(on.width, off.width)),
                if on.width > off.width { 1.0 } else { 0.0 },
                1.0,
                0.0,
            ));
        }
        figs.push(fig(
            format!(
                "{tag} flow_on_shallower_below_surface(depth {:.1} on vs {:.1} off um, {:+.1} %; below z = 0: {:.1} vs {:.1} um; 1 = shallower)",
                below_on * 1e6,
                below_off * 1e6,
                pct(below_on, below_off),
                on.depth * 1e6,
                off.depth * 1e6
            ),
            if below_on < below_off { 1.0 } else { 0.0 },
            1.0,
            0.0,
        ));
    }
    Ok(figs)
}
