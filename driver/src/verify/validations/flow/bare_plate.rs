//! Issue 4 e: a bare-plate single track of Ti-6Al-4V (no powder) at 150, 200 and 300 W,
//! 0.6 m/s, with the laser of the Eagar-Tsai table of validation-targets.md (Gaussian
//! sigma 25 um = D4sigma 100 um, absorptivity 0.35, absorbed at the metal surface), on
//! Ti-6Al-4V of Eq. 10 with latent heat and the surface losses of Eq. 4 (convection,
//! radiation, evaporation cooling) in all three runs; no recoil. Melt boundary: the
//! solidus, 1878 K.
//!
//! Three runs per power on the same cell size and time step:
//! * conduction-only: the heat issue's metal half-space (tutorials/validation/eagar-tsai)
//!   given the bare plate's scene (material, latent heat, losses);
//! * flow off: the plate under a gas layer (tutorials/validation/bare-plate), flow off;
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
use crate::harness::{Figure, Scratch};
use crate::validate::Validation;
use crate::validations::heat::{prepare, run_slm_foam, set, set_macro};
use plotters::prelude::*;
use std::path::{Path, PathBuf};
use std::time::Instant;

pub const VALIDATIONS: &[Validation] = &[Validation {
    name: "bare-plate",
    about: "single track on bare Ti-6Al-4V (Eq. 10, latent heat, losses), 150/200/300 W at 0.6 m/s: pool width and depth; flow off = conduction-only; flow on conserves H, wider and shallower below the surface (Marangoni, dsigma/dT < 0); cross-section PNG",
    run: bare_plate,
}];

const TM: f64 = 1878.0; // melt boundary: the solidus of Ti-6Al-4V (materialProperties, K)
const SPEED: f64 = 0.6;

/// Mesh and track of one size (cubes of dx; metal z in [-zmetal, 0], gas [0, zgas]).
#[derive(Clone, Copy)]
struct Size {
    dx: f64,
    xlen: f64,
    ylen: f64,
    zmetal: f64,
    zgas: f64,
    track: (f64, f64),
}

impl Size {
    fn n(&self, l: f64) -> usize {
        (l / self.dx).round() as usize
    }
    /// The time step of all three runs: at most 0.8 of the capillary limit
    /// sqrt((rho1 + rho2) dx^3 / (2 pi sigma)) (the flow-on run adapts below it), a whole
    /// number of steps over the track.
    fn dt(&self) -> (f64, usize) {
        let cap = ((4420.0 + 1.0) * self.dx.powi(3) / (2.0 * std::f64::consts::PI * 1.5)).sqrt();
        let t_end = (self.track.1 - self.track.0) / SPEED;
        let steps = (t_end / (0.8 * cap)).ceil() as usize;
        (t_end / steps as f64, steps)
    }
}

/// A temperature field on the block mesh nx x ny x nz (cell i + nx (j + ny k)), the metal
/// surface at the face k = nzm (z = 0), and alpha (None: all metal).
struct Field {
    nx: usize,
    ny: usize,
    nz: usize,
    nzm: usize,
    dx: f64,
    t: Vec<f64>,
    alpha: Option<Vec<f64>>,
}

impl Field {
    fn c(&self, i: usize, j: usize, k: usize) -> usize {
        i + self.nx * (j + self.ny * k)
    }
    fn metal(&self, c: usize) -> bool {
        self.alpha.as_ref().map_or(true, |a| a[c] >= 0.5)
    }
    fn zc(&self, k: usize) -> f64 {
        (k as f64 - self.nzm as f64 + 0.5) * self.dx
    }
    /// Lowest metal surface (sum of alpha dz over a column, relative to z = 0) in the row
    /// next to the symmetry plane, and the highest: the depression and the hump (m).
    fn surface_range(&self) -> (f64, f64) {
        let (mut lo, mut hi) = (0.0f64, 0.0f64);
        for i in 0..self.nx {
            let h = match &self.alpha {
                Some(a) => (0..self.nz).map(|k| a[self.c(i, 0, k)]).sum::<f64>() * self.dx - self.nzm as f64 * self.dx,
                None => 0.0,
            };
            lo = lo.min(h);
            hi = hi.max(h);
        }
        (lo, hi)
    }

    /// Depth of the pool below the *deformed* metal surface of its column (m), largest over
    /// x in the row next to the symmetry plane (reported beside the depth below z = 0).
    fn depth_below_surface(&self) -> f64 {
        let cross = |a: f64, fa: f64, b: f64, fb: f64| a + (TM - fa) / (fb - fa) * (b - a);
        let mut best: f64 = 0.0;
        for i in 0..self.nx {
            let h = match &self.alpha {
                Some(a) => (0..self.nz).map(|k| a[self.c(i, 0, k)]).sum::<f64>() * self.dx - self.nzm as f64 * self.dx,
                None => 0.0,
            };
            for k in 1..self.nz {
                let (c0, c1) = (self.c(i, 0, k), self.c(i, 0, k - 1));
                if self.metal(c0) && self.metal(c1) && self.t[c0] >= TM && self.t[c1] < TM {
                    best = best.max(h - cross(self.zc(k), self.t[c0], self.zc(k - 1), self.t[c1]));
                }
            }
        }
        best
    }

    /// (width, depth, x of the deepest point) of the region T >= TM inside the metal:
    /// the width is twice the largest y where T crosses TM between two metal cells along y
    /// (any x, any layer), the depth the largest distance below the original surface z = 0
    /// where T crosses TM between two metal cells along z in the row next to the
    /// symmetry plane; linear interpolation between cell centres.
    fn pool(&self) -> (f64, f64, usize) {
        let cross = |a: f64, fa: f64, b: f64, fb: f64| a + (TM - fa) / (fb - fa) * (b - a);
        let mut hw: f64 = 0.0;
        for k in 0..self.nz {
            for i in 0..self.nx {
                for j in 0..self.ny - 1 {
                    let (c0, c1) = (self.c(i, j, k), self.c(i, j + 1, k));
                    if self.metal(c0) && self.metal(c1) && self.t[c0] >= TM && self.t[c1] < TM {
                        hw = hw.max(cross((j as f64 + 0.5) * self.dx, self.t[c0], (j as f64 + 1.5) * self.dx, self.t[c1]));
                    }
                }
            }
        }
        let (mut depth, mut ix) = (0.0, 0);
        for i in 0..self.nx {
            for k in 1..self.nz {
                let (c0, c1) = (self.c(i, 0, k), self.c(i, 0, k - 1));
                if self.metal(c0) && self.metal(c1) && self.t[c0] >= TM && self.t[c1] < TM {
                    let d = -cross(self.zc(k), self.t[c0], self.zc(k - 1), self.t[c1]);
                    if d > depth {
                        depth = d;
                        ix = i;
                    }
                }
            }
        }
        (2.0 * hw, depth, ix)
    }
}

struct Run {
    field: Field,
    width: f64,
    depth: f64,
    ix: usize,
    max_t: f64,
    max_u: f64,
    clipped: u64,
    floored: u64,
    bounded: u64,
    steps: usize,
    wall: f64,
}

fn latest(case: &Path) -> Result<PathBuf, Failure> {
    let mut v: Vec<(f64, PathBuf)> = std::fs::read_dir(case)?
        .flatten()
        .filter_map(|e| e.file_name().to_string_lossy().parse::<f64>().ok().map(|t| (t, e.path())))
        .collect();
    v.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap());
    v.pop().map(|x| x.1).ok_or_else(|| Failure::Run(format!("no time folder in {}", case.display())))
}

fn read(dir: &Path, name: &str, n: usize) -> Result<Vec<f64>, Failure> {
    let f = dir.join(name);
    crate::fields::read_scalar(&f, n).ok_or_else(|| Failure::Run(format!("cannot read {} ({n} cells)", f.display())))
}

/// The entries of the bare plate's constant/slmProperties that make its scene (material,
/// latent heat, surface losses), copied into the conduction-only run.
const SCENE: &[&str] = &[
    "metal",
    "physics/latentHeat",
    "physics/convection",
    "physics/radiation",
    "physics/evaporation",
    "surfaceLosses",
];

/// An entry's value on one line (foamDictionary -value; a sub-dictionary in braces).
fn entry(file: &Path, e: &str) -> Result<String, Failure> {
    let env = crate::env::Environment::discover();
    let out = env.foam_command(&env.foam_dictionary, file.parent().unwrap_or(Path::new("/"))).args(["-entry", e, "-value"]).arg(file).output()?;
    let v = String::from_utf8_lossy(&out.stdout).trim().to_string();
    if !out.status.success() || v.is_empty() {
        return Err(Failure::Run(format!("foamDictionary -entry {e} -value failed on {}", file.display())));
    }
    Ok(v.split_whitespace().collect::<Vec<_>>().join(" "))
}

/// (absorbed, VoF) of the last cumulative energy ledger line (J).
fn ledger(log: &str) -> (f64, f64) {
    let l = log.lines().filter(|l| l.starts_with("Energy ledger: cumulative")).last().unwrap_or("");
    let after = |k: &str| l.split(k).nth(1).and_then(|r| r.split_whitespace().next()).and_then(|v| v.parse::<f64>().ok()).unwrap_or(f64::NAN);
    (after("absorbed "), after(") VoF "))
}

/// Which of the three runs.
#[derive(Clone, Copy, PartialEq)]
enum Kind {
    ConductionOnly,
    FlowOff,
    FlowOn,
}

fn run(kind: Kind, power: f64, sz: Size) -> Result<Run, Failure> {
    Ok(run_with(kind, power, sz, &[])?.0)
}

/// A run with extra entries of constant/slmProperties; also returns slmFoam's log.
fn run_with(kind: Kind, power: f64, sz: Size, extra: &[(&str, &str)]) -> Result<(Run, String), Failure> {
    let t0 = Instant::now();
    let (dt, steps) = sz.dt();
    let t_end = dt * steps as f64;
    let (nx, ny, nzm) = (sz.n(sz.xlen), sz.n(sz.ylen), sz.n(sz.zmetal));
    let nzg = if kind == Kind::ConductionOnly { 0 } else { sz.n(sz.zgas) };
    let nz = nzm + nzg;
    let s = Scratch::of(if kind == Kind::ConductionOnly { "validation/eagar-tsai" } else { "validation/bare-plate" })?;
    let c = &s.case;
    for (e, v) in [("nx", nx), ("ny", ny), ("nz", nz)] {
        set_macro(c, "system/blockMeshDict", e, &v.to_string())?;
    }
    set_macro(c, "system/blockMeshDict", "xmax", &format!("{}", sz.xlen * 1e3))?;
    set_macro(c, "system/blockMeshDict", "ymax", &format!("{}", sz.ylen * 1e3))?;
    set_macro(c, "system/blockMeshDict", "zmin", &format!("{}", -(nzm as f64) * sz.dx * 1e3))?;
    if kind != Kind::ConductionOnly {
        set_macro(c, "system/blockMeshDict", "zmax", &format!("{}", nzg as f64 * sz.dx * 1e3))?;
    }
    let sp = "constant/slmProperties";
    set(c, sp, "laser/power", &format!("{power}"))?;
    set(c, sp, "laser/path/start", &format!("({:e} 0)", sz.track.0))?;
    set(c, sp, "laser/path/end", &format!("({:e} 0)", sz.track.1))?;
    set(c, sp, "laser/path/speed", &format!("{SPEED}"))?;
    let cd = "system/controlDict";
    set(c, cd, "endTime", &format!("{t_end:e}"))?;
    set(c, cd, "writeInterval", &format!("{t_end:e}"))?;
    if kind == Kind::FlowOn {
        // adjustable below dt (Courant, interface Courant, capillary limit)
        set(c, cd, "adjustTimeStep", "yes")?;
        set(c, cd, "deltaT", &format!("{:e}", 0.1 * dt))?;
        set(c, cd, "maxDeltaT", &format!("{dt:e}"))?;
    } else {
        set(c, cd, "adjustTimeStep", "no")?;
        set(c, cd, "deltaT", &format!("{dt:e}"))?;
    }
    if kind == Kind::FlowOff {
        for e in ["flow", "surfaceTension", "marangoni", "darcy"] {
            set(c, sp, &format!("physics/{e}"), "off")?;
        }
        // no advection: the energy matrix is symmetric again
        set(c, "system/fvSolution", "solvers/T", "{ solver PCG; preconditioner DIC; tolerance 1e-13; relTol 0; }")?;
    }
    if kind == Kind::ConductionOnly {
        // the bare plate's scene on the metal half-space: its material library, and the
        // top face at alpha 0.5, the value the plate's metal surface face has, so that the
        // losses see the same surface density |grad alpha'| = 0.5/dx in the top metal cell
        let plate = crate::harness::tutorials()?.join("validation/bare-plate/constant");
        std::fs::copy(plate.join("materialProperties"), c.join("constant/materialProperties"))?;
        std::fs::copy(plate.join("slmProperties"), c.join("constant/scene"))?;
        for e in SCENE {
            let v = entry(&c.join("constant/scene"), e)?;
            set(c, sp, e, &v)?;
        }
        set(c, "0.orig/alpha.metal", "boundaryField/top", "{ type fixedValue; value uniform 0.5; }")?;
    }
    for (e, v) in extra {
        set(c, sp, e, v)?;
    }
    if extra.contains(&("energySolution/transport", "temperature")) && kind == Kind::FlowOn {
        // TEqn.H's advection term makes the energy matrix asymmetric
        set(c, "system/fvSolution", "solvers/T", "{ solver PBiCGStab; preconditioner DILU; tolerance 1e-13; relTol 0; }")?;
    }
    prepare(c, 1)?;
    let (log, _) = run_slm_foam(c, 1, &[])?;
    let n = nx * ny * nz;
    let dir = latest(c)?;
    let t = read(&dir, "T", n)?;
    let alpha = if kind == Kind::ConductionOnly { None } else { Some(read(&dir, "alpha.metal", n)?) };
    let field = Field { nx, ny, nz, nzm, dx: sz.dx, t, alpha };
    let (width, depth, ix) = field.pool();
    // largest T of any step (TEqn: ... T min/max lo hi K)
    let max_t = log
        .lines()
        .filter_map(|l| l.strip_prefix("TEqn: ")?.split("T min/max ").nth(1)?.split_whitespace().nth(1)?.parse::<f64>().ok())
        .fold(0.0, f64::max);
    let l = crate::validations::flow::flow_lines(&log);
    let last = |k: &str| l.last().and_then(|m| m.get(k).copied()).unwrap_or(0.0) as u64;
    let (clipped, floored) = (last("marangoniClipped"), last("sigmaFloored"));
    // cells the enthalpy transport held at its neighbours' bounds (slmFoam limit lines)
    let bounded: u64 = log
        .lines()
        .filter_map(|l| l.strip_prefix("slmFoam limit: enthalpy transport held T at its neighbours' bounds in ")?.split_whitespace().next()?.parse::<u64>().ok())
        .sum();
    let max_u = l.iter().filter_map(|m| m.get("maxU").copied()).fold(0.0, f64::max);
    let nsteps = if kind == Kind::FlowOn { l.len() } else { steps };
    Ok((Run { field, width, depth, ix, max_t, max_u, clipped, floored, bounded, steps: nsteps, wall: t0.elapsed().as_secs_f64() }, log))
}

/// Where the pictures go: <repo>/runs/validation/bare-plate (ignored by git), else the
/// system's temporary folder.
fn picture_dir() -> PathBuf {
    let base = crate::harness::tutorials()
        .ok()
        .and_then(|t| t.parent().map(|p| p.join("runs")))
        .unwrap_or_else(std::env::temp_dir);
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
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("y (um)")
            .y_desc("z (um)")
            .axis_desc_style(("sans-serif", 15))
            .label_style(("sans-serif", 13))
            .draw()?;
        let d = f.dx * um;
        let i = r.ix;
        let mut rects = Vec::new();
        let mut edges = Vec::new();
        for k in 0..f.nz {
            for j in 0..f.ny {
                let c = f.c(i, j, k);
                let (z0, z1) = (zmin + k as f64 * d, zmin + (k + 1) as f64 * d);
                let colour = if f.metal(c) {
                    ViridisRGB::get_color(((f.t[c] - tlo) / (thi - tlo)).clamp(0.0, 1.0))
                } else {
                    RGBColor(225, 225, 225)
                };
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
    let mut bar = ChartBuilder::on(&legend)
        .margin_top(60)
        .margin_bottom(50)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..1.0, tlo..thi)?;
    bar.configure_mesh()
        .disable_x_axis()
        .disable_mesh()
        .y_desc("T (K)")
        .axis_desc_style(("sans-serif", 15))
        .label_style(("sans-serif", 13))
        .draw()?;
    let n = 100;
    bar.draw_series((0..n).map(|k| {
        let a = tlo + (thi - tlo) * k as f64 / n as f64;
        let b = tlo + (thi - tlo) * (k + 1) as f64 / n as f64;
        Rectangle::new([(0.0, a), (1.0, b)], ViridisRGB::get_color(k as f64 / n as f64).filled())
    }))?;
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
        cross_sections(&off, &on, &format!("bare plate, Ti-6Al-4V, {power:.0} W x 0.35, 0.6 m/s, cells {:.0} um: cross-section at the deepest point", sz.dx * 1e6), &png)
            .map_err(|e| Failure::Run(format!("{}: {e}", png.display())))?;
        let wall = cond.wall + off.wall + on.wall;
        let fig = |metric: String, value: f64, reference: f64, tol: f64| Figure { name: "bare-plate".into(), metric, value, reference, tolerance_pct: tol, wall };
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
        figs.push(fig(
            format!("{tag} flow_on_wider(width {:.1} on vs {:.1} off um, {:+.1} %; 1 = wider)", on.width * 1e6, off.width * 1e6, pct(on.width, off.width)),
            if on.width > off.width { 1.0 } else { 0.0 },
            1.0,
            0.0,
        ));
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

/// Issue 4 f, the 300 W keyhole (part of flow-hard): the bare plate under 300 W with
/// recoil pressure and evaporation cooling (Table 1: p0, L_v, M 0.0446 kg/mol, T_LV 3133 K)
/// on top of the flow-on set; the surface passes boiling under the beam. Stability lines
/// as the other hard cases; the temperature bound 2 T_LV (documented in docs/flow.md).
pub(crate) fn keyhole(quick: bool, floor: f64) -> Result<Vec<Figure>, Failure> {
    use crate::validations::flow::{stability, Bounds};
    let t0 = Instant::now();
    let sz = if quick {
        Size { dx: 20e-6, xlen: 0.4e-3, ylen: 0.2e-3, zmetal: 0.16e-3, zgas: 0.08e-3, track: (0.1e-3, 0.25e-3) }
    } else {
        Size { dx: 10e-6, xlen: 0.6e-3, ylen: 0.2e-3, zmetal: 0.2e-3, zgas: 0.08e-3, track: (0.1e-3, 0.45e-3) }
    };
    let floor_s = format!("{floor:e}");
    // the keyhole keeps the constant-property scene it was measured with (docs/flow.md):
    // Ti64const, no latent heat, evaporation the only loss
    let extra: Vec<(&str, &str)> = vec![
        ("metal", "Ti64const"),
        ("energySolution/transport", "temperature"),
        ("physics/latentHeat", "off"),
        ("physics/convection", "off"),
        ("physics/radiation", "off"),
        ("physics/recoil", "on"),
        ("physics/evaporation", "on"),
        ("surfaceLosses", "{ referenceTemperature 298; ambientPressure 101325; }"),
        ("flow/p0", "101325"),
        ("flow/Lv", "4.7e6"),
        ("flow/molarMass", "0.0446"),
        ("flow/Tboil", "3133"),
        ("flow/minDeltaT", &floor_s),
    ];
    let (r, log) = run_with(Kind::FlowOn, 300.0, sz, &extra)?;
    let wall = t0.elapsed().as_secs_f64();
    let l = crate::validations::flow::flow_lines(&log);
    let above = l.iter().filter(|m| m.get("maxT").copied().unwrap_or(0.0) > 3133.0).count();
    println!(
        "flow-hard keyhole_300W dx={:.0}um: {} steps, {above} with max T above boiling (3133 K), max T {:.0} K, max |u| {:.2} m/s, pool width {:.1} um depth {:.1} um, wall {wall:.1} s",
        sz.dx * 1e6,
        l.len(),
        r.max_t,
        r.max_u,
        r.width * 1e6,
        r.depth * 1e6
    );
    let mut v = stability("flow-hard", &format!("keyhole_300W_recoil(dx {:.0} um)", sz.dx * 1e6), &log, &Bounds { t_max: 2.0 * 3133.0, dt_floor: floor }, wall);
    // the case must really pass boiling (else it tests nothing): share of steps above it
    v.push(Figure {
        name: "flow-hard".into(),
        metric: format!("keyhole_300W_recoil_past_boiling(steps with max T > 3133 K: {above} of {}; 1 = some)", l.len()),
        value: if above > 0 { 1.0 } else { 0.0 },
        reference: 1.0,
        tolerance_pct: 0.0,
        wall,
    });
    Ok(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pool_of_a_known_field() {
        // T = TM + 1000 - 1e7 (y^2 + z^2) ... a half-cylinder of radius 1e-5 sqrt(100)
        // = 1e-4 m along x below z = 0, on cells of 5 um
        let (nx, ny, nzm, dx) = (4, 40, 40, 5e-6);
        let mut t = vec![0.0; nx * ny * nzm];
        for k in 0..nzm {
            for j in 0..ny {
                for i in 0..nx {
                    let (y, z) = ((j as f64 + 0.5) * dx, (k as f64 - nzm as f64 + 0.5) * dx);
                    t[i + nx * (j + ny * k)] = TM + 1000.0 - 1e11 * (y * y + z * z);
                }
            }
        }
        let f = Field { nx, ny, nz: nzm, nzm, dx, t, alpha: None };
        let (w, d, _) = f.pool();
        assert!((w - 2e-4).abs() < 2e-6, "{w}");
        assert!((d - 1e-4).abs() < 2e-6, "{d}");
    }
}
