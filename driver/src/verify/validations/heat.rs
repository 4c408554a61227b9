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
use crate::verify::harness::{Figure, Scratch};
use crate::verify::validations::Validation;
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
    let absorbed = after(first, "absorbed").ok_or_else(|| Failure::output(&s.case.join("log.slmFoam"), format!("cannot read the absorbed power from '{first}'")))?;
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
    let absorbed2 = log2
        .lines()
        .find(|l| l.starts_with("Laser: on"))
        .and_then(|l| after(l, "absorbed"))
        .unwrap_or(f64::NAN);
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
        Figure {
            name: "energy".into(),
            metric: "incident_power(W)".into(),
            value: incident,
            reference: eta * p * inside,
            tolerance_pct: 0.1,
            wall: wall1,
        },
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

    /// T(x, y, z), z <= 0 below the surface. tau = u^2 removes the tau^-1/2 singularity;
    /// composite Simpson on u in [0, sqrt(tau_max)].
    pub fn temperature(&self, x: f64, y: f64, z: f64) -> f64 {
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
        let tau_max = 4.0 * (x.abs() + 12.0 * self.sigma) / v + 1e-9;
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

    /// Maximise f on [lo, hi] (golden section; f unimodal).
    fn max_of(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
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
        fc.max(fd)
    }

    /// Melt pool (width, depth, length) of the isotherm tm, m.
    pub fn pool(&self, tm: f64) -> (f64, f64, f64) {
        let scale = 40.0 * self.sigma;
        // rear and front of the pool on the surface centre line
        let front = Self::root(|x| self.temperature(x, 0.0, 0.0) - tm, -self.sigma, scale);
        let rear = Self::root(|x| -(self.temperature(x, 0.0, 0.0) - tm), -50.0 * scale, -self.sigma);
        let rear = -rear.abs();
        let half_width = |x: f64| {
            if self.temperature(x, 0.0, 0.0) <= tm {
                0.0
            } else {
                Self::root(|y| self.temperature(x, y, 0.0) - tm, 0.0, scale)
            }
        };
        let depth_at = |x: f64| {
            if self.temperature(x, 0.0, 0.0) <= tm {
                0.0
            } else {
                Self::root(|z| self.temperature(x, 0.0, -z) - tm, 0.0, scale)
            }
        };
        let w = 2.0 * Self::max_of(half_width, rear, front);
        let d = Self::max_of(depth_at, rear, front);
        (w, d, front - rear)
    }
}

/// The validation-targets.md example (Ti-6Al-4V, constant properties, sigma 25 um, eta 0.35).
pub fn ti64_eagar_tsai(p: f64, v: f64) -> EagarTsai {
    EagarTsai { power: 0.35 * p, speed: v, sigma: 25e-6, rho: 4420.0, c: 800.0, k: 28.8, t0: 298.0 }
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

/// One mesh of the Eagar-Tsai case: cell size dx (cubes), the laser from x = 0.1 mm to the
/// end of its track; the pool is measured when the laser is at its end (quasi-steady).
fn eagar_tsai_run(dx: f64, xlen: f64, ylen: f64, zlen: f64, track: (f64, f64), speed: f64) -> Result<PoolRun, Failure> {
    let s = Scratch::of("validation/eagarTsai")?;
    let c = &s.case;
    let (nx, ny, nz) = ((xlen / dx).round() as usize, (ylen / dx).round() as usize, (zlen / dx).round() as usize);
    for (e, v) in [("nx", nx), ("ny", ny), ("nz", nz)] {
        set_macro(c, "system/blockMeshDict", e, &v.to_string())?;
    }
    for (e, v) in [("xmax", xlen), ("ymax", ylen), ("zmin", -zlen)] {
        set_macro(c, "system/blockMeshDict", e, &format!("{}", v * 1e3))?;
    }
    // dt: the laser moves half a cell per step
    let dt = 0.5 * dx / speed;
    let t_end = (track.1 - track.0) / speed;
    let steps = (t_end / dt).round() as usize;
    let dt = t_end / steps as f64;
    set(c, "system/controlDict", "deltaT", &format!("{dt:e}"))?;
    set(c, "system/controlDict", "endTime", &format!("{t_end:e}"))?;
    set(c, "system/controlDict", "writeInterval", &format!("{t_end:e}"))?;
    set(c, "constant/slmProperties", "laser/path/start", &format!("({:e} 0)", track.0))?;
    set(c, "constant/slmProperties", "laser/path/end", &format!("({:e} 0)", track.1))?;
    set(c, "constant/slmProperties", "laser/path/speed", &format!("{speed}"))?;
    prepare(c, 1)?;
    let (_, wall) = run_slm_foam(c, 1, &[])?;
    let n = nx * ny * nz;
    let t = read_field(c, "T", n)?;
    let tm = 1878.0;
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
    let t0 = Instant::now();
    // 200 W, eta 0.35, 0.8 m/s, sigma 25 um (R = 2 sigma = 50 um), Ti-6Al-4V constants
    let et = ti64_eagar_tsai(200.0, 0.8);
    let (w_ref, d_ref, l_ref) = et.pool(1878.0);
    let wall_ref = t0.elapsed().as_secs_f64();
    println!(
        "eagar-tsai reference (numerical integration): width {:.1} um depth {:.1} um length {:.1} um ({:.2} s)",
        w_ref * 1e6,
        d_ref * 1e6,
        l_ref * 1e6,
        wall_ref
    );
    let meshes: &[f64] = if quick { &[20e-6, 10e-6] } else { &[20e-6, 10e-6, 5e-6] };
    // domain: x 0 .. 0.7 mm (track 0.1 .. 0.55 mm), y 0 .. 0.16 mm (symmetry at y = 0),
    // z -0.12 .. 0 mm
    let mut runs = Vec::new();
    for &dx in meshes {
        let r = eagar_tsai_run(dx, 0.7e-3, 0.16e-3, 0.12e-3, (0.1e-3, 0.55e-3), 0.8)?;
        let e = |v: f64, r: f64| 100.0 * (v - r).abs() / r;
        println!(
            "eagar-tsai mesh dx {:.1} um: {} cells, {} steps, width {:.1} um ({:.2} %), depth {:.1} um ({:.2} %), length {:.1} um ({:.2} %), wall {:.2} s",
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
    let fin = runs.last().unwrap();
    let mut figs = Vec::new();
    for (metric, v, r) in [("width(m)", fin.width, w_ref), ("depth(m)", fin.depth, d_ref), ("length(m)", fin.length, l_ref)] {
        figs.push(Figure {
            name: "eagar-tsai".into(),
            metric: format!("{metric} dx={:.0}um", fin.dx * 1e6),
            value: v,
            reference: r,
            tolerance_pct: 5.0,
            wall: fin.wall,
        });
    }
    // the error (sum over width, depth, length) must fall from mesh to mesh
    let total = |r: &PoolRun| {
        (r.width - w_ref).abs() / w_ref + (r.depth - d_ref).abs() / d_ref + (r.length - l_ref).abs() / l_ref
    };
    let falling = runs.windows(2).all(|w| total(&w[1]) < total(&w[0]));
    figs.push(Figure {
        name: "eagar-tsai".into(),
        metric: format!(
            "error_falls_over_meshes({})",
            runs.iter().map(|r| format!("{:.2}%", 100.0 * total(r) / 3.0)).collect::<Vec<_>>().join(">")
        ),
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

fn stefan(quick: bool) -> Result<Vec<Figure>, Failure> {
    let t0 = Instant::now();
    // validation-targets.md: k 1.5, c 2500, rho 870, L 179 kJ/kg, T_m 299.15, T_w 309.15;
    // domain 40 mm (the front reaches 25.8 mm at 1 h; the solid stays at T_m)
    let (k, c, rho, l, tw, tm) = (1.5, 2500.0, 870.0, 179e3, 309.15, 299.15);
    let st = c * (tw - tm) / l;
    let lambda = stefan_lambda(st);
    let a = k / (rho * c);
    let t_end = 3600.0;
    let s_ref = 2.0 * lambda * (a * t_end).sqrt();
    let (n, dt) = if quick { (160, 20.0) } else { (400, 5.0) };
    let len = 0.04;
    let s = Scratch::of("validation/stefan")?;
    set_macro(&s.case, "system/blockMeshDict", "nx", &n.to_string())?;
    set(&s.case, "system/controlDict", "deltaT", &format!("{dt}"))?;
    set(&s.case, "system/controlDict", "endTime", &format!("{t_end}"))?;
    set(&s.case, "system/controlDict", "writeInterval", &format!("{t_end}"))?;
    prepare(&s.case, 1)?;
    run_slm_foam(&s.case, 1, &[])?;
    let fl = read_field(&s.case, "liquidFraction", n)?;
    // front: the liquid volume per area (the initial liquid fraction at T_s taken off)
    let f0 = 0.5 * (1.0 + erf(-2.0));
    let front: f64 = fl.iter().map(|f| (f - f0) / (1.0 - f0) * len / n as f64).sum();
    Ok(vec![Figure {
        name: "stefan".into(),
        metric: format!("front_at_1h(m) St={st:.4} lambda={lambda:.4} cells={n}"),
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
    fn eq10_breakpoints() {
        assert_eq!(eq10(300.0), (4420.0, 411.5, 19.0));
        assert_eq!(eq10(1973.0).2, 34.6);
    }
}
