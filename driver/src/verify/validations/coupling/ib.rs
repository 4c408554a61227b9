//! Validations of the immersed-boundary coupling (issue 6): a particle at rest in a
//! quiescent fluid carries exactly its buoyancy, and a sphere released from rest starts
//! with the acceleration of a body with added mass. Both on the settling-sphere case of
//! ten Cate et al. (2002) (tutorials/validation/settlingSphere), one fluid (alpha = 1).

use crate::error::Failure;
use crate::harness::{self, Figure, Scratch};
use crate::validate::Validation;
use std::path::Path;
use std::time::Instant;

pub const VALIDATIONS: &[Validation] = &[
    Validation {
        name: "ib-rest",
        about: "IB: a sphere held at rest in quiescent fluid (ten Cate E1 oil): hydrodynamic force = buoyancy rho_f g V within 2 %",
        run: rest,
    },
    Validation {
        name: "ib-melt",
        about: "cold particle in a hot melt: centre temperature against the ball-in-infinite-medium solution, deletion reaches LIGGGHTS, metal volume kept",
        run: melt,
    },
    Validation {
        name: "ib-sphere-accel",
        about: "IB: sphere released from rest (ten Cate densities): initial acceleration against (rho_p - rho_f) g / (rho_p + rho_f/2)",
        run: accel,
    },
];

pub const G: f64 = 9.81;
/// ten Cate et al. (2002): sphere diameter and density.
pub const D: f64 = 0.015;
pub const RHO_P: f64 = 1120.0;

/// One run of the settling-sphere case.
pub struct Sphere {
    pub box_m: [f64; 3],
    pub cells: [i64; 3],
    pub centre: [f64; 3],
    pub rho_p: f64,
    pub rho_f: f64,
    pub mu_f: f64,
    pub coupling_interval: f64,
    pub end_time: f64,
    /// false: the sphere is held fixed (no time integration in LIGGGHTS)
    pub integrate: bool,
    pub samples: i64,
    /// Some: graded in x and y (the cells of x, y are then set by it), see `Column`
    pub column: Option<Column>,
}

/// A uniform column of cells of width `dx` around the box's vertical centre line, `width`
/// wide, with cells growing geometrically from `dx` to about `ratio` dx towards the side
/// walls (x and y alike; z stays uniform, the sphere falls through all of it).
#[derive(Debug, Clone, Copy)]
pub struct Column {
    pub width: f64,
    pub dx: f64,
    pub ratio: f64,
}

impl Column {
    /// Cells and the blockMesh multi-section grading across a box side of length `l`:
    /// (cells, "((L_o n_o 1/r) (W n_c 1) (L_o n_o r))").
    pub fn axis(&self, l: f64) -> (i64, String) {
        let n_c = (self.width / self.dx).round().max(1.0) as i64;
        let w = n_c as f64 * self.dx;
        let outer = 0.5 * (l - w);
        // n cells growing by q from dx fill `outer`: dx (q^n - 1)/(q - 1) = outer; take
        // the n whose last/first width q^(n-1) is nearest the asked ratio
        let fill = |n: i64| -> f64 {
            let (mut lo, mut hi) = (1.0_f64, 4.0_f64);
            for _ in 0..200 {
                let q = 0.5 * (lo + hi);
                let sum = if (q - 1.0).abs() < 1e-12 { n as f64 } else { (q.powi(n as i32) - 1.0) / (q - 1.0) };
                if sum * self.dx > outer {
                    hi = q;
                } else {
                    lo = q;
                }
            }
            0.5 * (lo + hi)
        };
        let mut best = (1_i64, f64::MAX, 1.0_f64);
        for n in 1..=((outer / self.dx).ceil() as i64) {
            let q = fill(n);
            let r = q.powi((n - 1) as i32);
            let miss = (r.ln() - self.ratio.ln()).abs();
            if miss < best.1 {
                best = (n, miss, r);
            }
        }
        let (n_o, _, r) = best;
        let spec = format!("(({outer:e} {n_o} {:e}) ({w:e} {n_c} 1) ({outer:e} {n_o} {r:e}))", 1.0 / r);
        (2 * n_o + n_c, spec)
    }
}

impl Sphere {
    /// A cube box of side `l` with `n` cells per side, sphere at its centre.
    pub fn cube(l: f64, n: i64) -> Sphere {
        Sphere {
            box_m: [l; 3],
            cells: [n; 3],
            centre: [l / 2.0; 3],
            rho_p: RHO_P,
            rho_f: 970.0,
            mu_f: 0.373,
            coupling_interval: 1e-3,
            end_time: 3e-3,
            integrate: true,
            samples: 4,
            column: None,
        }
    }

    /// Scratch copy of the tutorial with this run's settings.
    pub fn prepare(&self) -> Result<Scratch, Failure> {
        let s = Scratch::of("validation/settlingSphere")?;
        let cfd = s.case.join("CFD");
        // By text: foamDictionary -set would write blockMeshDict back with its $macros
        // expanded, and later settings of Lx, nx, gx would no longer reach the block
        let set_macro = |k: &str, v: &str| crate::validations::heat::set_macro(&cfd, "system/blockMeshDict", k, v);
        for (k, v) in [("Lx", self.box_m[0]), ("Ly", self.box_m[1]), ("Lz", self.box_m[2])] {
            set_macro(k, &format!("{v:e}"))?;
        }
        let mut cells = self.cells;
        if let Some(col) = self.column {
            for (d, g) in [(0, "gx"), (1, "gy")] {
                let (n, spec) = col.axis(self.box_m[d]);
                cells[d] = n;
                set_macro(g, &spec)?;
            }
        }
        for (k, v) in [("nx", cells[0]), ("ny", cells[1]), ("nz", cells[2])] {
            set_macro(k, &v.to_string())?;
        }
        let tp = cfd.join("constant/transportProperties");
        crate::harness::set_entry(&tp, "metal.rho", &format!("{:e}", self.rho_f))?;
        crate::harness::set_entry(&tp, "metal.nu", &format!("{:e}", self.mu_f / self.rho_f))?;
        let cp = cfd.join("constant/couplingProperties");
        crate::harness::set_entry(&cp, "couplingInterval", &format!("{:e}", self.coupling_interval))?;
        crate::harness::set_entry(&cp, "voidFractionSamples", &self.samples.to_string())?;
        let cd = cfd.join("system/controlDict");
        crate::harness::set_entry(&cd, "endTime", &format!("{:e}", self.end_time))?;
        crate::harness::set_entry(&cd, "writeInterval", &format!("{:e}", self.end_time))?;
        crate::harness::set_entry(&cd, "deltaT", &format!("{:e}", self.coupling_interval))?;
        crate::harness::set_entry(&cd, "maxDeltaT", &format!("{:e}", self.coupling_interval))?;
        let script = s.case.join("DEM/in.liggghts_run");
        let mut text = std::fs::read_to_string(&script)?;
        let vars = [
            ("Lx", self.box_m[0]),
            ("Ly", self.box_m[1]),
            ("Lz", self.box_m[2]),
            ("x0", self.centre[0]),
            ("y0", self.centre[1]),
            ("z0", self.centre[2]),
            ("rhop", self.rho_p),
            ("integrate", if self.integrate { 1.0 } else { 0.0 }),
        ];
        for (name, value) in vars {
            text = set_index_variable(&text, name, value)
                .ok_or_else(|| Failure::Run(format!("{}: no 'variable {name} index' line", script.display())))?;
        }
        std::fs::write(&script, text)?;
        Ok(s)
    }

    pub fn volume(&self) -> f64 {
        std::f64::consts::PI * D.powi(3) / 6.0
    }
}

/// Replace the value of `variable NAME index VALUE` in a LIGGGHTS script.
pub fn set_index_variable(text: &str, name: &str, value: f64) -> Option<String> {
    let mut found = false;
    let out: Vec<String> = text
        .lines()
        .map(|l| {
            let w: Vec<&str> = l.split_whitespace().collect();
            if w.len() >= 4 && w[0] == "variable" && w[1] == name && w[2] == "index" {
                found = true;
                format!("variable        {name} index {value}")
            } else {
                l.to_string()
            }
        })
        .collect();
    found.then(|| out.join("\n") + "\n")
}


/// Cells of the mesh blockMesh made (log.blockMesh), checked against what the run asked
/// for: the resolution is what these validations are about.
pub fn check_mesh(case: &Path, cells: [i64; 3]) -> Result<i64, Failure> {
    let log = std::fs::read_to_string(case.join("log.blockMesh"))?;
    let n = log
        .lines()
        .find_map(|l| l.trim().strip_prefix("nCells:").and_then(|v| v.trim().parse::<i64>().ok()))
        .ok_or_else(|| Failure::Run(format!("{}: no nCells in log.blockMesh", case.display())))?;
    let want = cells[0] * cells[1] * cells[2];
    if n != want {
        return Err(Failure::Run(format!("{}: blockMesh made {n} cells, the run asked for {want}", case.display())));
    }
    Ok(n)
}

/// One row of particles.csv (the one particle of the case).
#[derive(Debug, Clone, Copy)]
pub struct TrackRow {
    pub t: f64,
    pub z: f64,
    pub v: [f64; 3],
    pub solid_volume: f64,
    pub f: [f64; 3],
}

pub fn track(case: &Path) -> Result<Vec<TrackRow>, Failure> {
    let p = case.join("particles.csv");
    let s = std::fs::read_to_string(&p)?;
    let mut out = Vec::new();
    for l in s.lines().skip(1) {
        let v: Vec<f64> = l.split(',').map(|x| x.trim().parse().unwrap_or(f64::NAN)).collect();
        if v.len() < 15 {
            return Err(Failure::Run(format!("{}: short line '{l}'", p.display())));
        }
        out.push(TrackRow { t: v[1], z: v[5], v: [v[6], v[7], v[8]], solid_volume: v[11], f: [v[12], v[13], v[14]] });
    }
    if out.is_empty() {
        return Err(Failure::Run(format!("{}: no particle rows", p.display())));
    }
    Ok(out)
}

/// Least-squares slope of y(t).
pub fn slope(pts: &[(f64, f64)]) -> f64 {
    let n = pts.len() as f64;
    let (st, sy) = pts.iter().fold((0.0, 0.0), |(a, b), (t, y)| (a + t, b + y));
    let (mt, my) = (st / n, sy / n);
    let (num, den) = pts.iter().fold((0.0, 0.0), |(a, b), (t, y)| (a + (t - mt) * (y - my), b + (t - mt).powi(2)));
    num / den
}

fn fig(name: &str, metric: impl Into<String>, value: f64, reference: f64, tol: f64, wall: f64) -> Figure {
    Figure { name: name.into(), metric: metric.into(), value, reference, tolerance_pct: tol, wall }
}

/// (b) A sphere held at rest in quiescent E1 oil. Nothing moves, so the fluid's stress
/// over the painted volume must be the hydrostatic one: F = rho_f g V upwards, V the exact
/// sphere volume (the painting's volume error is part of what is tested), no sideways
/// force. Box 60 mm (4 D), 20 cells per side in --quick (D/dx = 5), 32 otherwise.
fn rest(quick: bool) -> Result<Vec<Figure>, Failure> {
    let t0 = Instant::now();
    let mut sp = Sphere::cube(0.06, if quick { 20 } else { 32 });
    sp.integrate = false;
    sp.samples = 8;
    sp.end_time = 3.0 * sp.coupling_interval;
    let s = sp.prepare()?;
    harness::run_case(&s.case, &[])?;
    check_mesh(&s.case, sp.cells)?;
    let rows = track(&s.case)?;
    let last = rows.last().unwrap();
    let wall = t0.elapsed().as_secs_f64();
    let fb = sp.rho_f * G * sp.volume();
    let moved = rows.iter().map(|r| (r.z - sp.centre[2]).abs()).fold(0.0, f64::max);
    Ok(vec![
        fig("ib-rest", "hydrodynamic_force_z_N(buoyancy rho_f g V)", last.f[2], fb, 2.0, wall),
        fig("ib-rest", "horizontal_force_over_buoyancy", (last.f[0].hypot(last.f[1])) / fb, 0.0, 1e-3, wall),
        fig("ib-rest", "painted_volume_m3", last.solid_volume, sp.volume(), 1.0, wall),
        fig("ib-rest", "displacement_m", moved, 0.0, 1e-9, wall),
    ])
}

/// (a, short) The sphere of ten Cate's experiments (D 15 mm, rho_p 1120) released from rest
/// in a fluid of the E1 density (970) but the viscosity of water (1e-3 Pa s) in a 60 mm box
/// (4 D): for the first milliseconds neither drag nor the Basset history force matters
/// much, and the acceleration is that of a body with added mass, a0 = (rho_p - rho_f) g /
/// (rho_p + C_m rho_f), C_m = 1/2. Measured as the least-squares slope of the DEM sphere's
/// velocity over 2-5 ms (after the explicit coupling's start-up transient, which decays
/// by a factor C_m rho_f / rho_p = 0.43 per coupling step of 0.25 ms).
///
/// Tolerance 10 %: what the analytic a0 leaves out is of that order and of one sign, it
/// lowers the acceleration: the wall of the 4 D box raises C_m by about 5 % (sphere in a
/// sphere of radius 4 R: C_m = (1 + 2 (R/b)^3) / (2 (1 - (R/b)^3)) = 0.524, -1.4 % on a0),
/// the history force 6 R^2 sqrt(pi rho mu) int a / sqrt(t - s) ds is 5-10 % of the
/// added-mass force at 2-5 ms, and the mesh smears the boundary: measured (solidFraction
/// and viscousOutside alike, the pressure carries this test) -12.4 % at D/dx 5 (20^3),
/// -9.5 % at 7.5 (30^3), -5.9 % at 10 (40^3, --quick), so --quick runs 40^3 and the full
/// one 50^3 (D/dx 12.5).
fn accel(quick: bool) -> Result<Vec<Figure>, Failure> {
    let t0 = Instant::now();
    let mut sp = Sphere::cube(0.06, if quick { 40 } else { 50 });
    sp.mu_f = 1e-3;
    sp.coupling_interval = 2.5e-4;
    sp.end_time = 5e-3;
    let s = sp.prepare()?;
    harness::run_case(&s.case, &[])?;
    check_mesh(&s.case, sp.cells)?;
    let rows = track(&s.case)?;
    let pts: Vec<(f64, f64)> = rows.iter().filter(|r| r.t >= 2e-3 - 1e-9).map(|r| (r.t, -r.v[2])).collect();
    if pts.len() < 3 {
        return Err(Failure::Run(format!("ib-sphere-accel: only {} records after 2 ms", pts.len())));
    }
    let a = slope(&pts);
    let a0 = (sp.rho_p - sp.rho_f) * G / (sp.rho_p + 0.5 * sp.rho_f);
    let wall = t0.elapsed().as_secs_f64();
    Ok(vec![fig("ib-sphere-accel", "initial_acceleration_m_s2(2-5ms)", a, a0, 10.0, wall)])
}

/// Values of `key=value` words of a log line.
fn log_value(line: &str, key: &str) -> Option<f64> {
    line.split_whitespace().find_map(|w| w.strip_prefix(key).and_then(|v| v.strip_prefix('='))).and_then(|v| v.parse().ok())
}

/// Centre of a ball of radius R, initially T_p in a medium at T_b of the same diffusivity
/// a (heat equation in free space): the remaining fraction of the initial difference is
/// erf(xi) - 2 xi / sqrt(pi) exp(-xi^2), xi = R / (2 sqrt(a t)).
pub fn ball_centre_fraction(r: f64, a: f64, t: f64) -> f64 {
    let xi = r / (2.0 * (a * t).sqrt());
    erf(xi) - 2.0 * xi / std::f64::consts::PI.sqrt() * (-xi * xi).exp()
}

/// erf to 1.2e-7 (Numerical Recipes' erfc by Chebyshev fit).
pub fn erf(x: f64) -> f64 {
    let z = x.abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    let r = t * (-z * z - 1.26551223
        + t * (1.00002368
            + t * (0.37409196
                + t * (0.09678418
                    + t * (-0.18628806 + t * (0.27886807 + t * (-1.13520398 + t * (1.48851587 + t * (-0.82215223 + t * 0.17087277)))))))))
        .exp();
    if x >= 0.0 {
        1.0 - r
    } else {
        r - 1.0
    }
}

/// (c) A cold Ti-6Al-4V particle (300 K, R = 50 um, D/dx = 10) held in a 2100 K melt bath
/// (tutorials/validation/ibMelt; conduction only, constant properties, no latent heat).
/// alpha' = alpha1 + (1 - eps) makes the particle metal for the energy equation, so the
/// heat flows in across its surface and the interior lags: the centre temperature is
/// checked against the free-space solution for a ball of the same material at
/// t* = R^2 / (4 a) (xi = 1; the disturbance has not reached the walls 70 um away). When a
/// cell at least half inside passes the liquidus (1923 K) slmFoam sends the MELT event,
/// LIGGGHTS deletes the particle (its count drops by one; a second particle outside the
/// CFD box stays), and the metal volume sum(alpha1 V) + sum((1 - eps) V) is the same
/// before and after (error in % of the particle's volume).
fn melt(_quick: bool) -> Result<Vec<Figure>, Failure> {
    let t0 = Instant::now();
    let s = Scratch::of("validation/ibMelt")?;
    let (summary, _) = harness::run_case(&s.case, &[])?;
    let log = std::fs::read_to_string(s.case.join("log.slmFoam"))?;
    let wall = t0.elapsed().as_secs_f64();
    let (r, tp, tb) = (5e-5, 300.0, 2100.0);
    let a = 28.8 / (4420.0 * 800.0);
    let t_star = r * r / (4.0 * a);

    // Centre temperature at the record nearest t*
    let temps: Vec<(f64, f64, f64)> = log
        .lines()
        .filter(|l| l.starts_with("particleTemperature ") && l.contains(" id=1 "))
        .filter_map(|l| Some((log_value(l, "time")?, log_value(l, "centre")?, log_value(l, "surface")?)))
        .collect();
    let &(t, centre, surface) = temps
        .iter()
        .min_by(|x, y| (x.0 - t_star).abs().total_cmp(&(y.0 - t_star).abs()))
        .ok_or_else(|| Failure::Run("ib-melt: no particleTemperature lines in log.slmFoam".into()))?;
    // The cold ball is what setFields made: cells of 10 um whose centre is within
    // 52 um of the particle centre (a cell centre); the reference ball has their volume.
    let dx = 1e-5;
    let mut n_cold = 0usize;
    for i in -6i32..=6 {
        for j in -6i32..=6 {
            for k in -6i32..=6 {
                if ((i * i + j * j + k * k) as f64) * dx * dx <= 5.2e-5 * 5.2e-5 {
                    n_cold += 1;
                }
            }
        }
    }
    let r_cold = (3.0 * n_cold as f64 * dx.powi(3) / (4.0 * std::f64::consts::PI)).cbrt();
    let rise_ref = (tb - tp) * (1.0 - ball_centre_fraction(r_cold, a, t));

    // The melt event and the metal volume around it
    let before = log.lines().filter(|l| l.starts_with("metalVolume stage=beforeMelt")).last();
    let after = log.lines().find(|l| l.starts_with("metalVolume stage=afterMelt"));
    let (before, after) = match (before, after) {
        (Some(b), Some(a)) => (b, a),
        _ => return Err(Failure::Run("ib-melt: the particle did not melt (no afterMelt line in log.slmFoam)".into())),
    };
    let melt_time = log_value(after, "time").unwrap_or(f64::NAN);
    let before = log
        .lines()
        .filter(|l| l.starts_with("metalVolume stage=beforeMelt") && log_value(l, "time") == Some(melt_time))
        .last()
        .unwrap_or(before);
    let v_p = 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
    let dv = (log_value(after, "total").unwrap_or(f64::NAN) - log_value(before, "total").unwrap_or(f64::NAN)).abs();
    let event_volume = log
        .lines()
        .find(|l| l.starts_with("Melt: particle 1 "))
        .and_then(|l| l.split("volume ").nth(1))
        .and_then(|v| v.split_whitespace().next())
        .and_then(|v| v.parse::<f64>().ok())
        .unwrap_or(f64::NAN);

    // LIGGGHTS' particle count before and after (steps[].n_particles is what DEM sent)
    let steps = summary["steps"].as_array().cloned().unwrap_or_default();
    let n_melted: i64 = steps.iter().filter_map(|s| s["n_melted"].as_i64()).sum();
    let first = steps.first().and_then(|s| s["n_particles"].as_i64()).unwrap_or(-1);
    let last = steps.last().and_then(|s| s["n_particles"].as_i64()).unwrap_or(-1);
    let rows = std::fs::read_to_string(s.case.join("particles.csv"))?;
    let id1_after = rows
        .lines()
        .skip(1)
        .filter(|l| {
            let v: Vec<&str> = l.split(',').collect();
            // a row holds the DEM state of its step, sent before that step's MELT
            v.len() > 2 && v[2] == "1" && v[1].parse::<f64>().map_or(false, |t| t > melt_time + 1.5e-5)
        })
        .count();

    Ok(vec![
        fig("ib-melt", format!("centre_temperature_rise_K(t={t:.2e}s, cold ball R={:.1}um, surface {surface:.0} K)", r_cold * 1e6), centre - tp, rise_ref, 5.0, wall),
        fig("ib-melt", "surface_minus_centre_K(resolved gradient, > 0)", surface - centre, surface - centre, 0.0, wall)
            .guard(surface - centre > 50.0),
        fig("ib-melt", "melt_events", n_melted as f64, 1.0, 0.0, wall),
        fig("ib-melt", "liggghts_particles_lost", (first - last) as f64, 1.0, 0.0, wall),
        fig("ib-melt", "particle_1_rows_after_melt", id1_after as f64, 0.0, 0.0, wall),
        fig("ib-melt", "metal_volume_change_pct_of_particle", 100.0 * dv / v_p, 0.0, 2.0, wall),
        fig("ib-melt", "event_volume_m3", event_volume, v_p, 2.0, wall),
    ])
}

trait Guard {
    fn guard(self, ok: bool) -> Self;
}

impl Guard for Figure {
    /// A figure that fails when `ok` is false (value made NaN).
    fn guard(mut self, ok: bool) -> Self {
        if !ok {
            self.value = f64::NAN;
        }
        self
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn erf_and_ball() {
        assert!((super::erf(1.0) - 0.8427007929).abs() < 1e-6);
        assert!((super::erf(-0.5) + 0.5204998778).abs() < 1e-6);
        // xi = 1: erf(1) - 2/sqrt(pi)/e
        let f = super::ball_centre_fraction(1.0, 1.0, 0.25);
        assert!((f - (0.8427007929 - 2.0 / std::f64::consts::PI.sqrt() / std::f64::consts::E)).abs() < 1e-6);
    }

    #[test]
    fn slope_of_a_line() {
        let p: Vec<(f64, f64)> = (0..5).map(|i| (i as f64, 3.0 * i as f64 + 1.0)).collect();
        assert!((super::slope(&p) - 3.0).abs() < 1e-12);
    }

    #[test]
    fn graded_column_fills_the_side() {
        // D/dx 8 in the ten Cate box: 16 uniform cells of 1.875 mm in the 30 mm column
        let c = super::Column { width: 0.03, dx: 0.015 / 8.0, ratio: 3.0 };
        let (n, spec) = c.axis(0.1);
        assert!(n > 30 && n < 40, "{n} {spec}");
        let w: Vec<f64> = spec.replace(['(', ')'], " ").split_whitespace().map(|x| x.parse().unwrap()).collect();
        assert!((w[0] + w[3] + w[6] - 0.1).abs() < 1e-12);
        assert_eq!(w[4] as i64, 16);
        assert_eq!(w[1] as i64 * 2 + 16, n);
        assert!((w[8] - 3.0).abs() < 0.5 && (w[2] * w[8] - 1.0).abs() < 1e-12);
    }

    #[test]
    fn sets_index_variables() {
        let s = "variable        x0 index 0.05\nvariable x1 equal 2\n";
        let t = super::set_index_variable(s, "x0", 0.03).unwrap();
        assert!(t.starts_with("variable        x0 index 0.03\n"));
        assert!(super::set_index_variable(s, "x1", 1.0).is_none());
    }
}
