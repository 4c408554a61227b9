//! Validations of slmFoam's heat: laser source and energy ledger, Eagar-Tsai
//! moving Gaussian, one-phase Stefan problem, Ti-6Al-4V property tables.
//!
//! The cases (tutorials/validation/<name>/) are stand-alone OpenFOAM cases (no DEM); each
//! validation copies one to a scratch folder, sets its mesh and run through foamDictionary,
//! runs blockMesh, setFields and slmFoam directly (WM_PROJECT_DIR from the environment
//! discovery) and reads slmFoam's log and written fields. Every reference is computed here
//! from its formula (Eagar-Tsai by numerical integration, the Stefan root, Eq. 10 typed
//! from the paper), never pasted from a run.

use crate::error::Failure;
use crate::verify::harness::fields::read_field;
use crate::verify::harness::foam::{material_library, prepare, run_slm_foam, set, set_macro};
use crate::verify::harness::math::erf;
use crate::verify::harness::params::{print_cost_table, CostRow, Kind, Param, Values};
use crate::verify::harness::{Figure, Scratch};
use crate::verify::validations::{Parameterised, Validation};
use std::time::Instant;

pub const VALIDATIONS: &[Validation] = &[
    Validation {
        name: "energy",
        about: "laser source integral = absorbed power (focus, Beer-Lambert, 1e-3; serial = 2 ranks); energy ledger closes within 1 % over a run that melts and loses heat",
        run: energy,
    },
    Validation {
        name: "eagar-tsai",
        about: "moving Gaussian on a half-space (surface absorption, constant properties): melt-pool width, depth, length vs Eagar-Tsai by numerical integration, error falling over meshes",
        run: eagar_tsai,
    },
    Validation {
        name: "stefan",
        about: "one-phase Stefan problem: melting front within 3 % of 2 lambda sqrt(a t)",
        run: stefan,
    },
    Validation {
        name: "ti64-properties",
        about: "Ti-6Al-4V tables of the shipped material library give Eq. 10 at and between the breakpoints (read by slmFoam -dumpProperties)",
        run: ti64_properties,
    },
];

/// eagar-tsai and stefan take parameters (`validate NAME --set KEY=VALUE`).
pub const PARAMETERISED: &[Parameterised] = &[
    Parameterised { name: "eagar-tsai", params: EAGAR_TSAI_PARAMS, run: eagar_tsai_with },
    Parameterised { name: "stefan", params: STEFAN_PARAMS, run: stefan_with },
];

// ------------------------------------------------------------------------------------------
// Running slmFoam stand-alone

/// The number after `key` in a log line.
fn after(line: &str, key: &str) -> Option<f64> {
    let i = line.find(key)? + key.len();
    line[i..].split_whitespace().next()?.trim_end_matches(')').parse().ok()
}

// ------------------------------------------------------------------------------------------
// Special functions

// ------------------------------------------------------------------------------------------
// a. energy

fn energy(_quick: bool) -> Result<Vec<Figure>, Failure> {
    let t0 = Instant::now();
    let s = Scratch::of("validation/energy")?;
    prepare(&s.case, 1)?;
    let (log, _) = run_slm_foam(&s.case, 1, &[])?;

    // The case: P 100 W, absorptivity 0.5, R0 70 um, focus 10 mm above the metal surface
    // z = 0, lambda 1.07 um, gamma1 1.44e4 1/m, metal 150 um deep, domain +-200 um.
    let (p, eta, r0, zf, lambda, gamma1, depth, half): (f64, f64, f64, f64, f64, f64, f64, f64) = (100.0, 0.5, 70e-6, 0.01, 1.07e-6, 1.44e4, 150e-6, 200e-6);
    let r2 = r0 * r0 + (lambda * (0.0 - zf) / (std::f64::consts::PI * r0)).powi(2);
    let rp = r2.sqrt();
    let inside = erf(2f64.sqrt() * half / rp).powi(2);
    let absorbed_ref = eta * p * inside * (1.0 - (-gamma1 * depth).exp());

    let laser: Vec<&str> = log.lines().filter(|l| l.starts_with("Laser: on")).collect();
    let first = laser.first().ok_or_else(|| Failure::output(&s.case.join("log.slmFoam"), "no 'Laser: on' line"))?;
    let absorbed =
        after(first, "absorbed").ok_or_else(|| Failure::output(&s.case.join("log.slmFoam"), format!("cannot read the absorbed power from '{first}'")))?;
    let incident = after(first, "incident").unwrap_or(f64::NAN);

    let last = log
        .lines()
        .filter(|l| l.starts_with("Energy ledger: cumulative"))
        .last()
        .ok_or_else(|| Failure::output(&s.case.join("log.slmFoam"), "no energy ledger"))?;
    let err = after(last, "error").unwrap_or(f64::NAN);
    let latent = after(last, "latent").unwrap_or(0.0);
    let losses = after(last, "losses").unwrap_or(0.0);
    if !(latent > 0.0 && losses > 0.0) {
        return Err(Failure::Validation {
            name: "energy".into(),
            metric: "ledger".into(),
            message: format!("the run must melt and lose heat (latent {latent} J, losses {losses} J): '{last}'"),
        });
    }
    let wall1 = t0.elapsed().as_secs_f64();

    // The same first step on 2 ranks, the mesh cut across the laser's columns (z)
    let t1 = Instant::now();
    let s2 = Scratch::of("validation/energy")?;
    set(&s2.case, "system/controlDict", "endTime", "2e-5")?;
    prepare(&s2.case, 2)?;
    let (log2, _) = run_slm_foam(&s2.case, 2, &[])?;
    let absorbed2 = log2.lines().find(|l| l.starts_with("Laser: on")).and_then(|l| after(l, "absorbed")).unwrap_or(f64::NAN);
    let wall2 = t1.elapsed().as_secs_f64();

    Ok(vec![
        Figure {
            name: "energy".into(),
            metric: "source_integral_first_step(W)".into(),
            value: absorbed,
            reference: absorbed_ref,
            tolerance_pct: 0.1,
            wall: wall1,
        },
        Figure { name: "energy".into(), metric: "incident_power(W)".into(), value: incident, reference: eta * p * inside, tolerance_pct: 0.1, wall: wall1 },
        Figure {
            name: "energy".into(),
            metric: "ledger_error_pct(absolute)".into(),
            value: 100.0 * err.abs(),
            reference: 0.0,
            tolerance_pct: 1.0,
            wall: wall1,
        },
        Figure {
            name: "energy".into(),
            metric: "absorbed_2_ranks_vs_serial(W)".into(),
            value: absorbed2,
            reference: absorbed,
            tolerance_pct: 1e-4,
            wall: wall2,
        },
    ])
}

// ------------------------------------------------------------------------------------------
// b. Eagar-Tsai

/// Eagar-Tsai half-space solution (validation-targets.md), beam at the origin moving in +x.
#[derive(Clone, Copy)]
pub struct EagarTsai {
    pub power: f64, // eta P, W
    pub speed: f64,
    pub sigma: f64,
    pub rho: f64,
    pub c: f64,
    pub k: f64,
    pub t0: f64,
}

impl EagarTsai {
    fn a(&self) -> f64 {
        self.k / (self.rho * self.c)
    }

    /// T(x, y, z), z <= 0 below the surface, in the steady state.
    pub fn temperature(&self, x: f64, y: f64, z: f64) -> f64 {
        self.temperature_after(x, y, z, f64::INFINITY)
    }

    /// T(x, y, z) when the beam has been on for `t_on` (started on a half-space at T0: the
    /// same integral over tau in [0, t_on]). tau = u^2 removes the tau^-1/2 singularity;
    /// composite Simpson on u in [0, sqrt(min(tau_max, t_on))].
    pub fn temperature_after(&self, x: f64, y: f64, z: f64, t_on: f64) -> f64 {
        let (a, s2, v) = (self.a(), self.sigma * self.sigma, self.speed);
        let g = |u: f64| -> f64 {
            let tau = u * u;
            if tau == 0.0 {
                return if z == 0.0 { (-(x * x + y * y) / (2.0 * s2)).exp() / s2 } else { 0.0 };
            }
            let e = -((x + v * tau).powi(2) + y * y) / (2.0 * s2 + 4.0 * a * tau) - z * z / (4.0 * a * tau);
            2.0 * e.exp() / (s2 + 2.0 * a * tau)
        };
        // the integrand is negligible once v tau is far beyond x, and beyond the decay of
        // the spread (sigma^2 + 2 a tau)^-1 for a point behind the beam
        let tau_max = (4.0 * (x.abs() + 12.0 * self.sigma) / v + 1e-9).min(t_on);
        let umax = tau_max.sqrt();
        let n = 4000;
        let h = umax / n as f64;
        let mut sum = g(0.0) + g(umax);
        for i in 1..n {
            sum += g(i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
        }
        let integral = sum * h / 3.0;
        self.t0 + self.power / (std::f64::consts::PI * self.rho * self.c * (4.0 * std::f64::consts::PI * a).sqrt()) * integral
    }

    /// Root of f on [lo, hi] with f(lo) > 0 > f(hi) (bisection).
    fn root(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
        for _ in 0..60 {
            let m = 0.5 * (lo + hi);
            if f(m) > 0.0 {
                lo = m;
            } else {
                hi = m;
            }
        }
        0.5 * (lo + hi)
    }

    /// (x, f(x)) of the maximum of f on [lo, hi] (golden section; f unimodal).
    fn arg_max(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> (f64, f64) {
        let gr = 0.5 * (5f64.sqrt() - 1.0);
        let (mut c, mut d) = (hi - gr * (hi - lo), lo + gr * (hi - lo));
        let (mut fc, mut fd) = (f(c), f(d));
        for _ in 0..50 {
            if fc > fd {
                hi = d;
                d = c;
                fd = fc;
                c = hi - gr * (hi - lo);
                fc = f(c);
            } else {
                lo = c;
                c = d;
                fc = fd;
                d = lo + gr * (hi - lo);
                fd = f(d);
            }
        }
        if fc > fd {
            (c, fc)
        } else {
            (d, fd)
        }
    }

    /// The hottest surface point on the centre line (x, T).
    pub fn peak(&self) -> (f64, f64) {
        Self::arg_max(|x| self.temperature(x, 0.0, 0.0), -20.0 * self.sigma, 2.0 * self.sigma)
    }

    /// Melt pool (width, depth, length) of the isotherm tm, m, in the steady state.
    pub fn pool(&self, tm: f64) -> (f64, f64, f64) {
        let p = self.pool_after(tm, f64::INFINITY);
        (p.width, p.depth, p.length)
    }

    /// Melt pool of the isotherm tm when the beam has been on for t_on. Every position is
    /// relative to the beam (x along the track, rear < 0 < front).
    pub fn pool_after(&self, tm: f64, t_on: f64) -> Pool {
        let t = |x: f64, y: f64, z: f64| self.temperature_after(x, y, z, t_on);
        let scale = 40.0 * self.sigma;
        // rear and front of the pool on the surface centre line (the peak is between them)
        let (x_peak, _) = Self::arg_max(|x| t(x, 0.0, 0.0), -20.0 * self.sigma, 2.0 * self.sigma);
        let front = Self::root(|x| t(x, 0.0, 0.0) - tm, x_peak, scale);
        let rear = Self::root(|x| -(t(x, 0.0, 0.0) - tm), -50.0 * scale, x_peak);
        let half_width = |x: f64| if t(x, 0.0, 0.0) <= tm { 0.0 } else { Self::root(|y| t(x, y, 0.0) - tm, 0.0, scale) };
        let depth_at = |x: f64| if t(x, 0.0, 0.0) <= tm { 0.0 } else { Self::root(|z| t(x, 0.0, -z) - tm, 0.0, scale) };
        let (x_wide, hw) = Self::arg_max(half_width, rear, front);
        let (x_deep, d) = Self::arg_max(depth_at, rear, front);
        Pool { width: 2.0 * hw, depth: d, length: front - rear, front, x_wide, x_deep }
    }
}

/// A melt pool of the Eagar-Tsai solution (m).
#[derive(Clone, Copy, Debug)]
pub struct Pool {
    pub width: f64,
    pub depth: f64,
    pub length: f64,
    pub front: f64,
    /// where the pool is widest and deepest
    pub x_wide: f64,
    pub x_deep: f64,
}

/// The validation-targets.md example (Ti-6Al-4V, constant properties, sigma 25 um, eta 0.35).
#[cfg(test)]
pub fn ti64_eagar_tsai(p: f64, v: f64) -> EagarTsai {
    EagarTsai { power: 0.35 * p, speed: v, sigma: 25e-6, rho: 4420.0, c: 800.0, k: 28.8, t0: 298.0 }
}

/// The keys of `validate eagar-tsai --set`; the defaults are the validation-targets.md
/// example at 200 W and 0.8 m/s.
pub const EAGAR_TSAI_PARAMS: &[Param] = &[
    Param::new("power", "200", "W", Kind::Positive, "laser power P (absorbed: absorptivity x P)"),
    Param::new("speed", "0.8", "m/s", Kind::Positive, "scan speed"),
    Param::new("absorptivity", "0.35", "1", Kind::Fraction, "absorbed share eta of the beam"),
    Param::new("sigma", "25e-6", "m", Kind::Positive, "beam standard deviation (laser radius 2 sigma)"),
    Param::new("rho", "4420", "kg/m^3", Kind::Positive, "density"),
    Param::new("c", "800", "J/(kg K)", Kind::Positive, "specific heat"),
    Param::new("k", "28.8", "W/(m K)", Kind::Positive, "conductivity"),
    Param::new("T0", "298", "K", Kind::Positive, "initial (far-field) temperature"),
    Param::new("Tm", "1878", "K", Kind::Positive, "melt isotherm (the pool's boundary)"),
    Param::new("dx", "5e-6", "m", Kind::Positive, "finest cell size; the meshes are 4, 2, 1 x dx (quick 2, 1 x dx)").quick("10e-6"),
];

/// How far the case's walls and track must reach for the pool it measures to be the
/// steady half-space pool. The walls are adiabatic (zeroGradient T), so each acts as a
/// mirror source: the image's rise at the pool's edge is what the wall adds there.
/// IMAGE_SHARE bounds it as a share of Tm - T0, a tenth of the 5 % tolerance
/// (docs/validate-params.md has the domains it gives).
const IMAGE_SHARE: f64 = 0.005;
/// The track is long enough when the pool the beam has after it equals the steady one
/// to this share in each of width, depth and length (the truncated-history integral).
const STEADY_SHARE: f64 = 0.005;

/// The case's geometry (m): beam from x_start to x_start + track at y = 0 (symmetry
/// plane), domain [0, xlen] x [0, ylen] x [-zlen, 0].
#[derive(Clone, Copy, Debug)]
pub struct EagarTsaiDomain {
    pub x_start: f64,
    pub track: f64,
    pub xlen: f64,
    pub ylen: f64,
    pub zlen: f64,
}

impl EagarTsai {
    /// The domain for the isotherm tm, each side a whole number of `dx_coarse` cells.
    pub fn domain(&self, tm: f64, dx_coarse: f64) -> EagarTsaiDomain {
        let steady = self.pool_after(tm, f64::INFINITY);
        let rise = tm - self.t0;
        let up = |l: f64| (l / dx_coarse).ceil() * dx_coarse;
        // track: grow until the started pool is the steady one
        let mut track = steady.length.max(4.0 * self.sigma);
        loop {
            let p = self.pool_after(tm, track / self.speed);
            let near = |a: f64, b: f64| (a - b).abs() <= STEADY_SHARE * b;
            if near(p.length, steady.length) && near(p.width, steady.width) && near(p.depth, steady.depth) {
                break;
            }
            track *= 1.1;
        }
        // the smallest wall distance whose image adds at most IMAGE_SHARE of the rise at
        // the pool's edge: the image of the edge point at distance e from the wall is at
        // 2 e beyond the edge
        let wall = |image_rise: &dyn Fn(f64) -> f64| {
            let mut e = dx_coarse;
            while image_rise(e) > IMAGE_SHARE * rise {
                e += dx_coarse;
            }
            e
        };
        let hw = 0.5 * steady.width;
        let side = wall(&|e| self.temperature(steady.x_wide, hw + 2.0 * e, 0.0) - self.t0);
        let bottom = wall(&|e| self.temperature(steady.x_deep, 0.0, -(steady.depth + 2.0 * e)) - self.t0);
        let ahead = wall(&|e| self.temperature(steady.front + 2.0 * e, 0.0, 0.0) - self.t0);
        // behind the start: the beam's flux beyond 2 R = 4 sigma is exp(-8) of its peak,
        // so the wall at x = 0 gets none of it directly
        let x_start = 4.0 * self.sigma;
        EagarTsaiDomain { x_start, track, xlen: up(x_start + track + steady.front + ahead), ylen: up(hw + side), zlen: up(steady.depth + bottom) }
    }
}

struct PoolRun {
    dx: f64,
    width: f64,
    depth: f64,
    length: f64,
    cells: usize,
    steps: usize,
    wall: f64,
}

/// One mesh of the Eagar-Tsai case: cell size dx (cubes), the material, laser and domain
/// of `et` and `dom`; the pool (isotherm tm) is measured when the laser is at its end.
fn eagar_tsai_run(et: &EagarTsai, eta: f64, tm: f64, dx: f64, dom: &EagarTsaiDomain) -> Result<PoolRun, Failure> {
    let s = Scratch::of("validation/eagarTsai")?;
    let c = &s.case;
    let (xlen, ylen, zlen) = (dom.xlen, dom.ylen, dom.zlen);
    let (nx, ny, nz) = ((xlen / dx).round() as usize, (ylen / dx).round() as usize, (zlen / dx).round() as usize);
    for (e, v) in [("nx", nx), ("ny", ny), ("nz", nz)] {
        set_macro(c, "system/blockMeshDict", e, &v.to_string())?;
    }
    for (e, v) in [("xmax", xlen), ("ymax", ylen), ("zmin", -zlen)] {
        set_macro(c, "system/blockMeshDict", e, &format!("{}", v * 1e3))?;
    }
    // dt: the laser moves half a cell per step
    let speed = et.speed;
    let dt = 0.5 * dx / speed;
    let t_end = dom.track / speed;
    let steps = (t_end / dt).round().max(1.0) as usize;
    let dt = t_end / steps as f64;
    set(c, "system/controlDict", "deltaT", &format!("{dt:e}"))?;
    set(c, "system/controlDict", "endTime", &format!("{t_end:e}"))?;
    set(c, "system/controlDict", "writeInterval", &format!("{t_end:e}"))?;
    let sp = "constant/slmProperties";
    set(c, sp, "laser/path/start", &format!("({:e} 0)", dom.x_start))?;
    set(c, sp, "laser/path/end", &format!("({:e} 0)", dom.x_start + dom.track))?;
    set(c, sp, "laser/path/speed", &format!("{speed:e}"))?;
    set(c, sp, "laser/power", &format!("{:e}", et.power / eta))?;
    set(c, sp, "laser/absorptivity", &format!("{eta:e}"))?;
    set(c, sp, "laser/radius", &format!("{:e}", 2.0 * et.sigma))?;
    set(c, sp, "initialTemperature", &format!("{:e}", et.t0))?;
    set(c, "0.orig/T", "internalField", &format!("uniform {:e}", et.t0))?;
    let mp = "constant/materialProperties";
    for (e, v) in [("rho", et.rho), ("C", et.c), ("k", et.k), ("solidus", tm), ("liquidus", tm + 45.0)] {
        set(c, mp, &format!("Ti64const/{e}"), &format!("{v:e}"))?;
    }
    // the boiling point only bounds the temperature watch; keep it above any peak
    set(c, mp, "Ti64const/boiling", &format!("{:e}", (et.peak().1 * 2.0).max(3133.0)))?;
    prepare(c, 1)?;
    let (_, wall) = run_slm_foam(c, 1, &[])?;
    let n = nx * ny * nz;
    let t = read_field(c, "T", n)?;
    let at = |i: usize, j: usize, k: usize| t[i + nx * (j + ny * k)];
    let top = nz - 1;
    let xc = |i: usize| (i as f64 + 0.5) * dx;
    let yc = |j: usize| (j as f64 + 0.5) * dx;
    let zc = |k: usize| -zlen + (k as f64 + 0.5) * dx;
    // crossing of tm between two samples
    let cross = |a: f64, fa: f64, b: f64, fb: f64| a + (tm - fa) / (fb - fa) * (b - a);

    // length on the top layer, first row (y = dx/2: symmetric, error O(dx^2))
    let (mut x_front, mut x_rear) = (f64::NAN, f64::NAN);
    for i in 0..nx - 1 {
        let (f0, f1) = (at(i, 0, top), at(i + 1, 0, top));
        if f0 < tm && f1 >= tm && x_rear.is_nan() {
            x_rear = cross(xc(i), f0, xc(i + 1), f1);
        }
        if f0 >= tm && f1 < tm {
            x_front = cross(xc(i), f0, xc(i + 1), f1);
        }
    }
    // width: along y on the top layer, widest over x
    let mut half_w: f64 = 0.0;
    for i in 0..nx {
        if at(i, 0, top) < tm {
            continue;
        }
        let mut y = yc(0);
        for j in 0..ny - 1 {
            let (f0, f1) = (at(i, j, top), at(i, j + 1, top));
            if f0 >= tm && f1 < tm {
                y = cross(yc(j), f0, yc(j + 1), f1);
                break;
            }
        }
        half_w = half_w.max(y);
    }
    // depth: along z in the first row, deepest over x (surface z = 0)
    let mut depth: f64 = 0.0;
    for i in 0..nx {
        if at(i, 0, top) < tm {
            continue;
        }
        let mut d = -zc(top);
        for k in (1..=top).rev() {
            let (f0, f1) = (at(i, 0, k), at(i, 0, k - 1));
            if f0 >= tm && f1 < tm {
                d = -cross(zc(k), f0, zc(k - 1), f1);
                break;
            }
        }
        depth = depth.max(d);
    }
    Ok(PoolRun { dx, width: 2.0 * half_w, depth, length: x_front - x_rear, cells: n, steps, wall })
}

fn eagar_tsai(quick: bool) -> Result<Vec<Figure>, Failure> {
    eagar_tsai_with(quick, &Values::defaults("eagar-tsai", EAGAR_TSAI_PARAMS, quick))
}

fn eagar_tsai_with(quick: bool, p: &Values) -> Result<Vec<Figure>, Failure> {
    let t0 = Instant::now();
    let eta = p.num("absorptivity");
    let et = EagarTsai {
        power: eta * p.num("power"),
        speed: p.num("speed"),
        sigma: p.num("sigma"),
        rho: p.num("rho"),
        c: p.num("c"),
        k: p.num("k"),
        t0: p.num("T0"),
    };
    let tm = p.num("Tm");
    if tm <= et.t0 {
        return Err(p.refuse("Tm", format!("the melt isotherm {tm} K must be above T0 = {} K", et.t0)));
    }
    let (_, peak) = et.peak();
    if peak <= tm * 1.01 {
        return Err(p.refuse(
            "power",
            format!("no melt pool to measure: the Eagar-Tsai peak is {peak:.0} K, not above Tm = {tm} K by 1 % (raise power or absorptivity, or lower speed)"),
        ));
    }
    let dx = p.num("dx");
    let factors: &[f64] = if quick { &[2.0, 1.0] } else { &[4.0, 2.0, 1.0] };
    let dom = et.domain(tm, factors[0] * dx);
    let (w_ref, d_ref, l_ref) = et.pool(tm);
    if w_ref < 4.0 * factors[0] * dx {
        return Err(p.refuse(
            "dx",
            format!("the reference pool is {:.1} um wide: the coarsest mesh ({:.1} um) needs at least 4 cells across it", w_ref * 1e6, factors[0] * dx * 1e6),
        ));
    }
    let wall_ref = t0.elapsed().as_secs_f64();
    println!(
        "eagar-tsai reference (numerical integration): width {:.1} um depth {:.1} um length {:.1} um ({:.2} s)",
        w_ref * 1e6,
        d_ref * 1e6,
        l_ref * 1e6,
        wall_ref
    );
    println!(
        "eagar-tsai domain from the reference pool: {:.3} x {:.3} x {:.3} mm, track {:.3} mm from x = {:.3} mm",
        dom.xlen * 1e3,
        dom.ylen * 1e3,
        dom.zlen * 1e3,
        dom.track * 1e3,
        dom.x_start * 1e3
    );
    let mut runs = Vec::new();
    let e = |v: f64, r: f64| 100.0 * (v - r).abs() / r;
    for &f in factors {
        let r = eagar_tsai_run(&et, eta, tm, f * dx, &dom)?;
        println!(
            "eagar-tsai mesh dx {:.2} um: {} cells, {} steps, width {:.1} um ({:.2} %), depth {:.1} um ({:.2} %), length {:.1} um ({:.2} %), wall {:.2} s",
            r.dx * 1e6,
            r.cells,
            r.steps,
            r.width * 1e6,
            e(r.width, w_ref),
            r.depth * 1e6,
            e(r.depth, d_ref),
            r.length * 1e6,
            e(r.length, l_ref),
            r.wall
        );
        runs.push(r);
    }
    print_cost_table(
        "eagar-tsai",
        &runs
            .iter()
            .map(|r| CostRow {
                mesh: format!("dx {:.2} um", r.dx * 1e6),
                cells: r.cells,
                errors: vec![("width".into(), e(r.width, w_ref)), ("depth".into(), e(r.depth, d_ref)), ("length".into(), e(r.length, l_ref))],
                wall: r.wall,
            })
            .collect::<Vec<_>>(),
    );
    let fin = runs.last().unwrap();
    let tag = p.set_text();
    let mut figs = Vec::new();
    for (metric, v, r) in [("width(m)", fin.width, w_ref), ("depth(m)", fin.depth, d_ref), ("length(m)", fin.length, l_ref)] {
        figs.push(Figure {
            name: "eagar-tsai".into(),
            metric: format!("{metric} dx={:.0}um{}{tag}", fin.dx * 1e6, if tag.is_empty() { "" } else { " " }),
            value: v,
            reference: r,
            tolerance_pct: 5.0,
            wall: fin.wall,
        });
    }
    // the error (sum over width, depth, length) must fall from mesh to mesh
    let total = |r: &PoolRun| (r.width - w_ref).abs() / w_ref + (r.depth - d_ref).abs() / d_ref + (r.length - l_ref).abs() / l_ref;
    let falling = runs.windows(2).all(|w| total(&w[1]) < total(&w[0]));
    figs.push(Figure {
        name: "eagar-tsai".into(),
        metric: format!("error_falls_over_meshes({})", runs.iter().map(|r| format!("{:.2}%", 100.0 * total(r) / 3.0)).collect::<Vec<_>>().join(">")),
        value: if falling { 1.0 } else { 0.0 },
        reference: 1.0,
        tolerance_pct: 0.0,
        wall: runs.iter().map(|r| r.wall).sum(),
    });
    Ok(figs)
}

// ------------------------------------------------------------------------------------------
// c. Stefan

/// lambda e^(lambda^2) erf(lambda) = St / sqrt(pi), by bisection.
pub fn stefan_lambda(st: f64) -> f64 {
    let f = |l: f64| l * (l * l).exp() * erf(l) - st / std::f64::consts::PI.sqrt();
    let (mut lo, mut hi) = (0.0, 3.0);
    for _ in 0..100 {
        let m = 0.5 * (lo + hi);
        if f(m) > 0.0 {
            hi = m;
        } else {
            lo = m;
        }
    }
    0.5 * (lo + hi)
}

/// The keys of `validate stefan --set`; the defaults are the validation-targets.md set
/// (paraffin-like: k 1.5, c 2500, rho 870, L 179 kJ/kg, T_m 299.15 K, T_w 309.15 K).
pub const STEFAN_PARAMS: &[Param] = &[
    Param::new("k", "1.5", "W/(m K)", Kind::Positive, "conductivity (liquid)"),
    Param::new("c", "2500", "J/(kg K)", Kind::Positive, "specific heat (liquid)"),
    Param::new("rho", "870", "kg/m^3", Kind::Positive, "density"),
    Param::new("L", "179e3", "J/kg", Kind::Positive, "latent heat of fusion"),
    Param::new("Tm", "299.15", "K", Kind::Positive, "melting temperature (the solid starts at it)"),
    Param::new("Tw", "309.15", "K", Kind::Positive, "wall temperature, above Tm"),
    Param::new("time", "3600", "s", Kind::Positive, "when the front is measured"),
    Param::new("cells", "400", "1", Kind::Count, "cells along the slab").quick("160"),
];

/// Time steps of a Stefan run (today's 3600 s at 20 s in --quick, 5 s otherwise).
const STEFAN_STEPS: (usize, usize) = (180, 720);

fn stefan(quick: bool) -> Result<Vec<Figure>, Failure> {
    stefan_with(quick, &Values::defaults("stefan", STEFAN_PARAMS, quick))
}

fn stefan_with(quick: bool, p: &Values) -> Result<Vec<Figure>, Failure> {
    let t0 = Instant::now();
    let (k, c, rho, l, tw, tm) = (p.num("k"), p.num("c"), p.num("rho"), p.num("L"), p.num("Tw"), p.num("Tm"));
    if tw <= tm {
        return Err(p.refuse("Tw", format!("the wall ({tw} K) must be above the melting temperature Tm = {tm} K")));
    }
    let st = c * (tw - tm) / l;
    if st > 5.0 {
        return Err(p.refuse("Tw", format!("Stefan number c (Tw - Tm) / L = {st:.2} is above 5: lambda is outside the root's bracket [0, 3]")));
    }
    let lambda = stefan_lambda(st);
    let a = k / (rho * c);
    let t_end = p.num("time");
    let s_ref = 2.0 * lambda * (a * t_end).sqrt();
    let n = p.count("cells");
    let steps = if quick { STEFAN_STEPS.0 } else { STEFAN_STEPS.1 };
    let dt = t_end / steps as f64;
    // the slab is 1.55 fronts long, in whole mm where the front is longer than 10 mm (the
    // target set's 40 mm for its 25.8 mm front): the solid stays at Tm, so the far end
    // only has to lie beyond the front
    let len = if s_ref > 0.01 { (1.55 * s_ref * 1e3).ceil() * 1e-3 } else { 1.55 * s_ref };
    // the solver's melting range: +-1 % of Tw - Tm around Tm (the target set's 0.1 K)
    let half = 0.01 * (tw - tm);
    let s = Scratch::of("validation/stefan")?;
    set_macro(&s.case, "system/blockMeshDict", "nx", &n.to_string())?;
    set_macro(&s.case, "system/blockMeshDict", "L", &format!("{len:e}"))?;
    set(&s.case, "system/controlDict", "deltaT", &format!("{dt:e}"))?;
    set(&s.case, "system/controlDict", "endTime", &format!("{t_end:e}"))?;
    set(&s.case, "system/controlDict", "writeInterval", &format!("{t_end:e}"))?;
    let mp = "constant/materialProperties";
    for (e, v) in
        [("rho", rho), ("C", c), ("k", k), ("latentHeatFusion", l), ("solidus", tm - half), ("liquidus", tm + half), ("boiling", (2.0 * tw).max(1000.0))]
    {
        set(&s.case, mp, &format!("pcm/{e}"), &format!("{v:e}"))?;
    }
    set(&s.case, "constant/slmProperties", "initialTemperature", &format!("{:e}", tm - half))?;
    set(&s.case, "0.orig/T", "internalField", &format!("uniform {:e}", tm - half))?;
    set(&s.case, "0.orig/T", "boundaryField/hot/value", &format!("uniform {tw:e}"))?;
    prepare(&s.case, 1)?;
    run_slm_foam(&s.case, 1, &[])?;
    let fl = read_field(&s.case, "liquidFraction", n)?;
    // front: the liquid volume per area (the initial liquid fraction at T_s taken off)
    let f0 = 0.5 * (1.0 + erf(-2.0));
    let front: f64 = fl.iter().map(|f| (f - f0) / (1.0 - f0) * len / n as f64).sum();
    let tag = p.set_text();
    Ok(vec![Figure {
        name: "stefan".into(),
        metric: format!(
            "front_at_{t_end}s(m) St={st:.4} lambda={lambda:.4} cells={n} dt={dt:.4}s length={:.4}m{}{tag}",
            len,
            if tag.is_empty() { "" } else { " " }
        ),
        value: front,
        reference: s_ref,
        tolerance_pct: 3.0,
        wall: t0.elapsed().as_secs_f64(),
    }])
}

// ------------------------------------------------------------------------------------------
// d. Ti-6Al-4V tables

/// Eq. 10 of the paper, typed from the text (rho kg/m^3, C J/(kg K), k W/(m K)); at a
/// breakpoint the upper branch.
pub fn eq10(t: f64) -> (f64, f64, f64) {
    let rho = if t < 1268.0 {
        4420.0
    } else if t < 1923.0 {
        4420.0 - 0.154 * (t - 298.0)
    } else {
        3920.0 - 0.680 * (t - 1923.0)
    };
    let c = if t < 1268.0 {
        411.5
    } else if t < 1923.0 {
        411.5 + 0.2 * t + 5e-7 * t * t
    } else {
        830.0
    };
    let k = if t < 1268.0 {
        19.0
    } else if t < 1923.0 {
        -0.797 + 0.018 * t - 2e-6 * t * t
    } else if t < 1973.0 {
        33.4
    } else {
        34.6
    };
    (rho, c, k)
}

fn ti64_properties(_quick: bool) -> Result<Vec<Figure>, Failure> {
    let t0 = Instant::now();
    let s = Scratch::of("validation/ti64Properties")?;
    std::fs::copy(material_library()?, s.case.join("constant/materialProperties"))?;
    // at the breakpoints (upper branch), just below them, between them, and in the liquid
    let temps = [300.0, 800.0, 1267.999, 1268.0, 1500.0, 1700.0, 1922.999, 1923.0, 1950.0, 1972.999, 1973.0, 2500.0, 3000.0];
    let list = format!("({})", temps.iter().map(|t| t.to_string()).collect::<Vec<_>>().join(" "));
    let (log, _) = run_slm_foam(&s.case, 1, &["-dumpProperties", &list])?;
    let mut worst = [0.0f64; 3];
    let mut n = 0;
    for line in log.lines().filter(|l| l.starts_with("property Ti6Al4V ")) {
        let v: Vec<f64> = line.split_whitespace().skip(2).filter_map(|x| x.parse().ok()).collect();
        if v.len() < 4 {
            continue;
        }
        let (rho, c, k) = eq10(v[0]);
        for (w, (got, want)) in worst.iter_mut().zip([(v[1], rho), (v[2], c), (v[3], k)]) {
            *w = w.max(100.0 * (got - want).abs() / want);
        }
        n += 1;
    }
    if n != temps.len() {
        return Err(Failure::check("ti64-properties", format!("slmFoam -dumpProperties printed {n} Ti6Al4V lines, expected {}", temps.len())));
    }
    let wall = t0.elapsed().as_secs_f64();
    Ok(["rho", "C", "k"]
        .iter()
        .zip(worst)
        .map(|(p, w)| Figure {
            name: "ti64-properties".into(),
            metric: format!("max_error_pct_{p}({n} temperatures)"),
            value: w,
            reference: 0.0,
            tolerance_pct: 1e-9,
            wall,
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stefan_lambda_of_the_target_set() {
        let st = 2500.0 * 10.0 / 179e3;
        let l = stefan_lambda(st);
        assert!((l - 0.2584).abs() < 5e-4, "lambda {l}");
        let s = 2.0 * l * (1.5 / (870.0 * 2500.0) * 3600.0f64).sqrt();
        assert!((s - 25.8e-3).abs() < 0.1e-3, "s {s}");
    }

    #[test]
    fn eagar_tsai_against_the_table() {
        // validation-targets.md: width / depth in um, to the table's 1 um
        for (p, v, w, d) in [(200.0, 0.8, 129.0, 52.0), (150.0, 0.6, 126.0, 49.0), (300.0, 1.2, 131.0, 54.0)] {
            let (wc, dc, _) = ti64_eagar_tsai(p, v).pool(1878.0);
            assert!((wc * 1e6 - w).abs() < 1.0, "{p} W {v} m/s: width {} um, table {w}", wc * 1e6);
            assert!((dc * 1e6 - d).abs() < 1.0, "{p} W {v} m/s: depth {} um, table {d}", dc * 1e6);
        }
    }

    #[test]
    fn track_long_enough_for_the_steady_pool() {
        // 300 W, 1.2 m/s: the old fixed 0.45 mm track leaves the started pool short (the
        // issue saw the length 12 % short in the runs); the sized track reaches the steady
        // pool to STEADY_SHARE in width, depth and length
        let et = ti64_eagar_tsai(300.0, 1.2);
        let steady = et.pool_after(1878.0, f64::INFINITY);
        let old = et.pool_after(1878.0, 0.45e-3 / 1.2);
        let short = 100.0 * (steady.length - old.length) / steady.length;
        println!("0.45 mm track: length {:.1} um against {:.1} um steady ({short:.1} % short)", old.length * 1e6, steady.length * 1e6);
        assert!(short > 1.0, "{short} %");
        let dom = et.domain(1878.0, 20e-6);
        let p = et.pool_after(1878.0, dom.track / 1.2);
        for (a, b) in [(p.length, steady.length), (p.width, steady.width), (p.depth, steady.depth)] {
            assert!((a - b).abs() <= STEADY_SHARE * b, "{a} {b}");
        }
        assert!(dom.track > 0.45e-3 && dom.ylen > 0.5 * steady.width && dom.zlen > steady.depth, "{dom:?}");
        // whole coarse cells
        for l in [dom.xlen, dom.ylen, dom.zlen] {
            assert!(((l / 20e-6) - (l / 20e-6).round()).abs() < 1e-9, "{l}");
        }
    }

    #[test]
    fn eq10_breakpoints() {
        assert_eq!(eq10(300.0), (4420.0, 411.5, 19.0));
        assert_eq!(eq10(1973.0).2, 34.6);
    }
}
