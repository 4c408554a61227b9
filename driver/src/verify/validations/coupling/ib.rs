//! Validations of the immersed-boundary coupling: a particle at rest in a
//! quiescent fluid carries exactly its buoyancy, and a sphere released from rest starts
//! with the acceleration of a body with added mass. Both on the settling-sphere case of
//! ten Cate et al. (2002) (tutorials/validation/settlingSphere), one fluid (alpha = 1).

use crate::error::Failure;
use crate::verify::harness::cases::settling_sphere::{check_mesh, track, Column, Sphere, D, G, RHO_P};
use crate::verify::harness::math::{erf, slope};
use crate::verify::harness::params::{Kind, Param, Values};
use crate::verify::harness::{self, Figure, Scratch};
use crate::verify::validations::{Parameterised, Validation};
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
    Validation {
        name: "settling-sphere",
        about: "ten Cate settling sphere on the user's parameters: --quick the added-mass start (4 D box), otherwise u_max in the full box against E1/E2/E4",
        run: settling_sphere,
    },
];

/// settling-sphere takes parameters (`validate settling-sphere --set KEY=VALUE`).
pub const PARAMETERISED: &[Parameterised] = &[Parameterised { name: "settling-sphere", params: SETTLING_SPHERE_PARAMS, run: settling_sphere_with }];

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
        return Err(Failure::check("ib-sphere-accel", format!("only {} records after 2 ms", pts.len())));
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

/// (c) A cold Ti-6Al-4V particle (300 K, R = 50 um, D/dx = 10) held in a 2100 K melt bath
/// (tutorials/validation/ibMelt; conduction only, constant properties, no latent heat).
/// alpha' = alpha1 + (1 - eps) makes the particle metal for the energy equation, so the
/// heat flows in across its surface and the interior lags: the centre temperature is
/// checked against the free-space solution for a ball of the same material at
/// t* = R^2 / (4 a) (xi = 1; the disturbance has not reached the walls 70 um away). When a
/// sample of the particle passes the liquidus (1923 K; meltCheck.H) slmFoam sends the MELT event,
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
        .ok_or_else(|| Failure::output(&s.case.join("log.slmFoam"), "ib-melt: no particleTemperature lines"))?;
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
        _ => return Err(Failure::output(&s.case.join("log.slmFoam"), "ib-melt: the particle did not melt (no afterMelt line)")),
    };
    let melt_time = log_value(after, "time").unwrap_or(f64::NAN);
    let before = log.lines().filter(|l| l.starts_with("metalVolume stage=beforeMelt") && log_value(l, "time") == Some(melt_time)).last().unwrap_or(before);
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
        fig(
            "ib-melt",
            format!("centre_temperature_rise_K(t={t:.2e}s, cold ball R={:.1}um, surface {surface:.0} K)", r_cold * 1e6),
            centre - tp,
            rise_ref,
            5.0,
            wall,
        ),
        fig("ib-melt", "surface_minus_centre_K(resolved gradient, > 0)", surface - centre, surface - centre, 0.0, wall).guard(surface - centre > 50.0),
        fig("ib-melt", "melt_events", n_melted as f64, 1.0, 0.0, wall),
        fig("ib-melt", "liggghts_particles_lost", (first - last) as f64, 1.0, 0.0, wall),
        fig("ib-melt", "particle_1_rows_after_melt", id1_after as f64, 0.0, 0.0, wall),
        fig("ib-melt", "metal_volume_change_pct_of_particle", 100.0 * dv / v_p, 0.0, 2.0, wall),
        fig("ib-melt", "event_volume_m3", event_volume, v_p, 2.0, wall),
    ])
}

// ------------------------------------------------------------------------------------------
// settling-sphere: the ib-settling bench's case as a validation on the user's parameters

/// ten Cate et al. (2002) (validation-targets.md): (case, rho_f, mu_f, u_max of the
/// experiment). E3's fluid (962 kg/m^3, 0.113 Pa s) is ten Cate's Table 1 as recalled, not
/// in validation-targets.md, and its u_max is not there either: E3 runs with reference=none.
const TEN_CATE: &[(&str, f64, f64, Option<f64>)] =
    &[("E1", 970.0, 0.373, Some(0.0360)), ("E2", 965.0, 0.212, Some(0.0572)), ("E3", 962.0, 0.113, None), ("E4", 960.0, 0.058, Some(0.1222))];

pub const SETTLING_SPHERE_PARAMS: &[Param] = &[
    Param::new("case", "E1", "", Kind::Choice(&["E1", "E2", "E3", "E4"]), "ten Cate experiment: its fluid and u_max"),
    Param::new("rho_f", "-", "kg/m^3", Kind::Positive, "fluid density (default: the case's)"),
    Param::new("mu_f", "-", "Pa s", Kind::Positive, "fluid viscosity (default: the case's; quick: water's 1e-3)"),
    Param::new("rho_p", "1120", "kg/m^3", Kind::Positive, "sphere density"),
    Param::new("D", "0.015", "m", Kind::Positive, "sphere diameter (the box scales with it)"),
    Param::new("dpd", "8", "1", Kind::Positive, "cells per diameter D/dx").quick("10"),
    Param::new("mesh", "graded", "", Kind::Choice(&["uniform", "graded"]), "graded: uniform 2 D column, cells growing 3x to the side walls").quick("uniform"),
    Param::new("end", "1.0", "s", Kind::Positive, "end time").quick("5e-3"),
    Param::new("dt", "4e-3", "s", Kind::Positive, "coupling interval = CFD step").quick("2.5e-4"),
];

/// The Basset history force over the added-mass force of a sphere accelerating uniformly
/// from rest for t: 6 R^2 sqrt(pi rho mu) 2 a sqrt(t) / (C_m rho V a) = 18 sqrt(mu t /
/// (pi rho)) / R. Above HISTORY_SHARE the added-mass start is no reference.
fn history_share(mu: f64, rho: f64, t: f64, r: f64) -> f64 {
    18.0 * (mu * t / (std::f64::consts::PI * rho)).sqrt() / r
}

/// 0.1 at water's viscosity over the 5 ms of --quick (what ib-sphere-accel's 10 % allows).
const HISTORY_SHARE: f64 = 0.15;

fn settling_sphere(quick: bool) -> Result<Vec<Figure>, Failure> {
    settling_sphere_with(quick, &Values::defaults("settling-sphere", SETTLING_SPHERE_PARAMS, quick))
}

/// --quick: the added-mass start (as ib-sphere-accel) in a box of 4 D; otherwise the
/// ten Cate box (100 x 100 x 160 mm for D 15 mm, scaled with D), u_max against the
/// experiment (the ib-settling bench's run). The tables of both in docs/validate-params.md.
fn settling_sphere_with(quick: bool, p: &Values) -> Result<Vec<Figure>, Failure> {
    let t0 = Instant::now();
    let name = "settling-sphere";
    let &(case, rho_case, mu_case, u_case) = TEN_CATE.iter().find(|c| c.0 == p.text("case")).unwrap();
    let rho_f = p.num_or("rho_f", rho_case);
    let mu_f = p.num_or("mu_f", if quick { 1e-3 } else { mu_case });
    let (rho_p, d, dpd, end, dt) = (p.num("rho_p"), p.num("D"), p.num("dpd"), p.num("end"), p.num("dt"));
    if dt > end / 3.0 {
        return Err(p.refuse("dt", format!("coupling interval {dt} s leaves fewer than 3 steps before end = {end} s")));
    }
    let dx = d / dpd;
    let column = |l: f64| -> Result<Option<Column>, Failure> {
        match p.text("mesh") {
            "graded" if l > 2.5 * d => Ok(Some(Column { width: 2.0 * d, dx, ratio: 3.0 })),
            "graded" => Err(p.refuse("mesh", format!("graded needs a box side above 2.5 D; this one is {:.2} D", l / d))),
            _ => Ok(None),
        }
    };
    let tag = p.set_text();
    let tag = if tag.is_empty() { String::new() } else { format!(" {tag}") };
    if quick {
        let l = 4.0 * d;
        let n = (l / dx).round() as i64;
        let mut sp = Sphere::cube(l, n);
        (sp.rho_f, sp.mu_f, sp.rho_p, sp.coupling_interval, sp.end_time, sp.d) = (rho_f, mu_f, rho_p, dt, end, d);
        sp.column = column(l)?;
        let cells = sp.mesh_cells();
        let s = sp.prepare()?;
        harness::run_case(&s.case, &[])?;
        check_mesh(&s.case, cells)?;
        let rows = track(&s.case)?;
        // after the explicit coupling's start-up (2 of the 5 ms at the default dt: 8 steps)
        let from = (0.4 * end).max(8.0 * dt);
        let pts: Vec<(f64, f64)> = rows.iter().filter(|r| r.t >= from - 1e-9).map(|r| (r.t, -r.v[2])).collect();
        if pts.len() < 3 {
            return Err(Failure::check(name, format!("only {} records after {from:e} s", pts.len())));
        }
        let a = slope(&pts);
        let a0 = (rho_p - rho_f) * G / (rho_p + 0.5 * rho_f);
        let share = history_share(mu_f, rho_f, end, 0.5 * d);
        let reference = if share <= HISTORY_SHARE { a0 } else { f64::NAN };
        if reference.is_nan() {
            println!(
                "{name}: no reference: the history force is {:.0} % of the added-mass force at {end:e} s (bound {:.0} %)",
                100.0 * share,
                100.0 * HISTORY_SHARE
            );
        }
        let wall = t0.elapsed().as_secs_f64();
        return Ok(vec![fig(
            name,
            format!(
                "initial_acceleration_m_s2({from:.1e}-{end:.1e}s, a0 = (rho_p - rho_f) g / (rho_p + rho_f/2), D/dx={dpd} {} {}^3{tag})",
                p.text("mesh"),
                cells[0]
            ),
            a,
            reference,
            10.0,
            wall,
        )]);
    }
    // the ten Cate box scaled with D (Sphere::ten_cate_box): its width is 100 mm at D 15 mm
    let column = column(0.1 * d / 0.015)?;
    let sp = Sphere::ten_cate_box(d, dx, rho_p, rho_f, mu_f, dt, end, column);
    let cells = sp.mesh_cells();
    let s = sp.prepare()?;
    harness::run_case(&s.case, &[])?;
    check_mesh(&s.case, cells)?;
    let rows = track(&s.case)?;
    let wall = t0.elapsed().as_secs_f64();
    // u_max after the explicit coupling's first steps (the sphere falls freely in the
    // first, u = g dt), as the bench
    let from = (0.1f64).min(0.5 * end).max(3.0 * dt);
    let (t_max, u_max) = rows.iter().filter(|r| r.t >= from - 1e-9).map(|r| (r.t, -r.v[2])).fold((f64::NAN, f64::MIN), |a, b| if b.1 > a.1 { b } else { a });
    // the experiment is the reference only for its own fluid, sphere and a run long enough
    // to reach the largest speed (E1 reaches it at 0.9 s in the bench's runs)
    let same = |v: f64, r: f64| (v - r).abs() <= 1e-9 * r;
    let reference = match u_case {
        Some(u) if same(rho_f, rho_case) && same(mu_f, mu_case) && same(rho_p, RHO_P) && same(d, D) && end >= 1.0 - 1e-9 => u,
        _ => {
            println!(
                "{name}: no reference: {}",
                if u_case.is_none() {
                    format!("{case}'s u_max is not in validation-targets.md")
                } else if end < 1.0 {
                    format!("end {end} s is before the experiment's largest speed (run to 1 s)")
                } else {
                    format!("only {case}'s own fluid ({rho_case} kg/m^3, {mu_case} Pa s), rho_p {RHO_P} and D {D} m have its u_max")
                }
            );
            f64::NAN
        }
    };
    Ok(vec![fig(
        name,
        format!(
            "u_max_m_s({case} D/dx={dpd} {} cells={}x{}x{}={} dt={dt:e}s end={end}s, at t={t_max:.3}s{tag})",
            p.text("mesh"),
            cells[0],
            cells[1],
            cells[2],
            cells[0] * cells[1] * cells[2]
        ),
        u_max,
        reference,
        10.0,
        wall,
    )])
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
    fn ball_centre_at_xi_1() {
        // xi = 1: erf(1) - 2/sqrt(pi)/e
        let f = super::ball_centre_fraction(1.0, 1.0, 0.25);
        assert!((f - (0.8427007929 - 2.0 / std::f64::consts::PI.sqrt() / std::f64::consts::E)).abs() < 1e-6);
    }
}
