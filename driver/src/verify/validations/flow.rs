//! Validations of the melt flow in slmFoam: surface tension, Marangoni, Darcy, and the
//! numerical stability of the hard cases. The cases here are 2D (one cell across z) under
//! tutorials/validation/<folder>/ (harness::cases::grid2d writes the initial alpha.metal and
//! T from the analytic shapes), then slmFoam runs stand-alone. The 3D drops and the
//! bare-plate track are in flow/.

pub mod bare_plate;
pub mod drop3d;

use crate::error::Failure;
use crate::verify::harness::cases::bare_plate::{run_with, Kind, Size};
use crate::verify::harness::cases::grid2d::{self, drop_case, layer_case, Grid};
use crate::verify::harness::fields::write_field;
use crate::verify::harness::fields::{read_list, times};
use crate::verify::harness::foam::{run_slm_foam, set};
use crate::verify::harness::logs::{flow_lines, series, stability, Bounds};
use crate::verify::harness::math::{crossings, damped_period};
use crate::verify::harness::params::{Kind as ParamKind, Param, Values};
use crate::verify::harness::Figure;
use crate::verify::validations::{Parameterised, Validation};
use std::path::Path;
use std::time::Instant;

pub const VALIDATIONS: &[Validation] = &[
    Validation {
        name: "static-drop",
        about: "2D cylinder of Ti-6Al-4V melt in air: pressure jump sigma/R, largest spurious velocity, no growth",
        run: static_drop,
    },
    Validation {
        name: "oscillating-drop",
        about: "2D drop, mode 2: period against the 2D Lamb omega^2 = n(n^2-1) sigma/(R^3 (rho_d + rho_o))",
        run: oscillating_drop,
    },
    Validation {
        name: "marangoni-layer",
        about: "thin melt layer under a uniform surface temperature gradient (T imposed): surface speed tau h/(4 mu)",
        run: marangoni_layer,
    },
    Validation {
        name: "darcy-still",
        about: "metal below the solidus under gravity and Marangoni forcing stays still (|u| < 1e-6 m/s)",
        run: darcy_still,
    },
    Validation {
        name: "flow-hard",
        about: "hard cases stay stable: density 4420:1 at the capillary time step, mu_s/mu_l 282..1e4, far above boiling with recoil, the 300 W keyhole (laser, recoil past boiling)",
        run: flow_hard,
    },
];

// ------------------------------------------------------------------------------------------
// Case set-up

// ------------------------------------------------------------------------------------------
// The per-step diagnostics line of slmFoam

// ------------------------------------------------------------------------------------------
// Physical constants of the cases (the case files hold the same numbers)

const DSIGMA_DT: f64 = -2.6e-4; // N/(m K), Table 1

// ------------------------------------------------------------------------------------------
// a. Static drop

/// The keys of a drop in gas, 2D here and 3D in flow/drop3d.rs: the resolution `r_dx` (its
/// default and about differ per case), then the two fluids, the melt in air but for the
/// drop's kinematic viscosity `nu_d` (1e-5 where the drop oscillates, see
/// oscillating_drop_with).
const fn drop_params(r_dx: Param, nu_d: &'static str) -> [Param; 6] {
    [
        r_dx,
        Param::new("sigma", "1.5", "N/m", ParamKind::Positive, "surface tension"),
        Param::new("rho_d", "4000", "kg/m^3", ParamKind::Positive, "drop density"),
        Param::new("rho_o", "1", "kg/m^3", ParamKind::Positive, "outer fluid density"),
        Param::new("nu_d", nu_d, "m^2/s", ParamKind::Positive, "drop kinematic viscosity"),
        Param::new("nu_o", "1.5e-5", "m^2/s", ParamKind::Positive, "outer kinematic viscosity"),
    ]
}

/// The keys of the 2D drops (`validate static-drop|oscillating-drop --set`): resolution and
/// the two fluids; the drop radius (0.3 mm) and the 1 mm box stay.
pub const STATIC_DROP_PARAMS: &[Param] = &drop_params(Param::new("R/dx", "12", "1", ParamKind::Positive, "cells per drop radius (box 1 mm, R 0.3 mm)"), "1e-6");

pub const OSCILLATING_DROP_PARAMS: &[Param] =
    &drop_params(Param::new("R/dx", "38.4", "1", ParamKind::Positive, "cells per drop radius (box 1 mm, R 0.3 mm)").quick("19.2"), "1e-5");

/// static-drop and oscillating-drop take parameters.
pub const PARAMETERISED: &[Parameterised] = &[
    Parameterised { name: "static-drop", params: STATIC_DROP_PARAMS, run: static_drop_with },
    Parameterised { name: "oscillating-drop", params: OSCILLATING_DROP_PARAMS, run: oscillating_drop_with },
];

/// Drop radius and box side of the 2D drops (m).
const DROP_R: f64 = 0.3e-3;
const DROP_BOX: f64 = 1e-3;

/// The square grid of the box at `R/dx` (whole cells; the cell size follows).
fn drop_grid(p: &Values) -> Result<Grid, Failure> {
    let n = (DROP_BOX / (DROP_R / p.num("R/dx"))).round() as usize;
    if n < 8 {
        return Err(p.refuse("R/dx", format!("{} gives {n} cells across the box; at least 8", p.num("R/dx"))));
    }
    Ok(Grid { nx: n, ny: n, d: DROP_BOX / n as f64 })
}

/// The fluids of the parameters (`drop_params`) into the scratch case of a 2D or 3D drop.
fn set_fluids(case: &Path, p: &Values) -> Result<(), Failure> {
    let tp = "constant/transportProperties";
    set(case, tp, "sigma", &format!("{:e}", p.num("sigma")))?;
    set(case, tp, "metal.rho", &format!("{:e}", p.num("rho_d")))?;
    set(case, tp, "gas.rho", &format!("{:e}", p.num("rho_o")))?;
    set(case, tp, "metal.nu", &format!("{:e}", p.num("nu_d")))?;
    set(case, tp, "gas.nu", &format!("{:e}", p.num("nu_o")))?;
    Ok(())
}

/// " key=value ..." of the set keys for the figure lines, empty without any.
fn set_tag(p: &Values) -> String {
    let t = p.set_text();
    if t.is_empty() {
        t
    } else {
        format!(" {t}")
    }
}

fn static_drop(quick: bool) -> Result<Vec<Figure>, Failure> {
    static_drop_with(quick, &Values::defaults("static-drop", STATIC_DROP_PARAMS, quick))
}

fn static_drop_with(quick: bool, p: &Values) -> Result<Vec<Figure>, Failure> {
    let t0 = Instant::now();
    let grid = drop_grid(p)?;
    let r = DROP_R;
    let sigma = p.num("sigma");
    let s = drop_case("staticDrop", grid, r, 0.0)?;
    set_fluids(&s.case, p)?;
    let end = if quick { 1e-3 } else { 3e-3 };
    set(&s.case, "system/controlDict", "endTime", &format!("{end:e}"))?;
    set(&s.case, "system/controlDict", "writeInterval", &format!("{:e}", end / 2.0))?;
    let (log, _) = run_slm_foam(&s.case, 1, &[])?;
    let wall = t0.elapsed().as_secs_f64();
    let last = times(&s.case)?.last().cloned().ok_or_else(|| Failure::field(&s.case, "no time folder"))?;
    let p_field = read_list(&last.1.join("p"))?;
    let (xc, yc) = (0.5 * grid.nx as f64 * grid.d, 0.5 * grid.ny as f64 * grid.d);
    let (mut pin, mut nin, mut pout, mut nout) = (0.0, 0, 0.0, 0);
    for (c, pc) in p_field.iter().enumerate() {
        let (x, y) = grid.centre(c);
        let d = ((x - xc).powi(2) + (y - yc).powi(2)).sqrt();
        if d < 0.5 * r {
            pin += pc;
            nin += 1;
        } else if d > 1.5 * r {
            pout += pc;
            nout += 1;
        }
    }
    let jump = pin / nin as f64 - pout / nout as f64;
    let l = flow_lines(&log);
    let u = series(&l, "maxU");
    let umax = u.iter().cloned().fold(0.0, f64::max);
    let n = u.len();
    let early = u[n / 4..n / 2].iter().cloned().fold(0.0, f64::max);
    let late = u[3 * n / 4..].iter().cloned().fold(0.0, f64::max);
    let mu = p.num("rho_d") * p.num("nu_d");
    let tag = set_tag(p);
    let fig = |metric: &str, value: f64, reference: f64, tol: f64| Figure {
        name: "static-drop".into(),
        metric: metric.into(),
        value,
        reference,
        tolerance_pct: tol,
        wall,
    };
    let mut v = vec![
        fig(&format!("pressure_jump_2d_cylinder(sigma/R, R/dx {:.1}{tag})", r / grid.d), jump, sigma / r, 5.0),
        // capillary number of the spurious currents mu u / sigma: absolute tolerance 1e-2
        fig(&format!("spurious_capillary_number(max |u| {umax:.3e} m/s)"), mu * umax / sigma, 0.0, 1e-2),
        // growth: max |u| over the last quarter against the second quarter, at least 1
        fig(&format!("spurious_velocity_growth(late {late:.3e} / early {early:.3e})"), (late / early).max(1.0), 1.0, 50.0),
    ];
    v.extend(stability("static-drop", "run", &log, &Bounds { t_max: 1e9, dt_floor: 1e-12 }, wall));
    Ok(v)
}

// ------------------------------------------------------------------------------------------
// b. Oscillating drop

/// Period of mode 2 from the second moment sum alpha ((x - xc)^2 - (y - yc)^2) of the
/// written alpha fields.
fn drop_period(case: &Path, grid: Grid) -> Result<(f64, usize), Failure> {
    let (mut t, mut m) = (Vec::new(), Vec::new());
    for (ti, dir) in times(case)? {
        let a = read_list(&dir.join("alpha.metal"))?;
        let (mut s, mut sx, mut sy) = (0.0, 0.0, 0.0);
        for (c, ac) in a.iter().enumerate() {
            let (x, y) = grid.centre(c);
            s += ac;
            sx += ac * x;
            sy += ac * y;
        }
        let (xc, yc) = (sx / s, sy / s);
        let d: f64 = a
            .iter()
            .enumerate()
            .map(|(c, ac)| {
                let (x, y) = grid.centre(c);
                ac * ((x - xc).powi(2) - (y - yc).powi(2))
            })
            .sum();
        t.push(ti);
        m.push(d);
    }
    let z = crossings(&t, &m);
    if z.len() < 2 {
        return Err(Failure::check("oscillating-drop", format!("{} zero crossings of the mode-2 moment", z.len())));
    }
    Ok((2.0 * (z[z.len() - 1] - z[0]) / (z.len() - 1) as f64, z.len()))
}

fn lamb_2d(n: f64, sigma: f64, r: f64, rho_d: f64, rho_o: f64) -> f64 {
    let w2 = n * (n * n - 1.0) * sigma / (r.powi(3) * (rho_d + rho_o));
    2.0 * std::f64::consts::PI / w2.sqrt()
}

/// Viscous decay rate of mode n of a 2D drop (irrotational dissipation, Lamb's method in
/// 2D): gamma = 2 n (n - 1) nu / R^2.
fn decay_2d(n: f64, nu: f64, r: f64) -> f64 {
    2.0 * n * (n - 1.0) * nu / (r * r)
}

/// The damped period of a drop's mode 2 (undamped `period0`, decay rate `gamma`; 2D here,
/// 3D in flow/drop3d.rs) and the reference it gives. The damping is the drop's own
/// (irrotational, Lamb's method); with a damping ratio above 0.2 or an outer fluid of more
/// than a tenth the drop's density its viscous share is not in it: no reference (NaN, said
/// on stdout). From a ratio of 0.9 mode 2 hardly oscillates: nu_d is refused.
fn damped_reference(name: &str, p: &Values, period0: f64, gamma: f64) -> Result<(f64, f64), Failure> {
    let ratio = gamma * period0 / (2.0 * std::f64::consts::PI);
    if ratio >= 0.9 {
        return Err(p.refuse("nu_d", format!("damping ratio gamma / omega0 = {ratio:.2}: mode 2 hardly oscillates; lower nu_d")));
    }
    let period = damped_period(period0, gamma);
    let (rho, rho_o) = (p.num("rho_d"), p.num("rho_o"));
    let reference = if ratio <= 0.2 && rho_o <= 0.1 * rho { period } else { f64::NAN };
    if reference.is_nan() {
        println!("{name}: no reference: damping ratio {ratio:.3} (bound 0.2), rho_o / rho_d {:.3} (bound 0.1)", rho_o / rho);
    }
    Ok((period, reference))
}

fn oscillating_drop(quick: bool) -> Result<Vec<Figure>, Failure> {
    oscillating_drop_with(quick, &Values::defaults("oscillating-drop", OSCILLATING_DROP_PARAMS, quick))
}

fn oscillating_drop_with(quick: bool, p: &Values) -> Result<Vec<Figure>, Failure> {
    let t0 = Instant::now();
    // R/dx 19.2 (quick) or 38.4; the box 1 mm (the gas, 4000 times lighter, does not feel it)
    let grid = drop_grid(p)?;
    // nu 1e-5 m^2/s (Oh = mu/sqrt(rho sigma R) 0.03): at the melt's 1e-6 (Oh 0.003) the
    // spurious currents of the CSF (max |u| ~0.5 m/s in the drop) exceed the oscillation's
    // own speed (eps R omega 0.14 m/s), feed energy into the mode (its amplitude grew 15 %
    // in 1.5 periods) and the period came out 6.6 % (R/dx 19) and 5.3 % (R/dx 38) long;
    // see docs/flow.md. The viscous shift of the period at nu 1e-5 is 0.1 % and is taken
    // into the reference (damped frequency).
    let (r, eps) = (DROP_R, 0.05);
    let (sigma, rho, rho_o, nu) = (p.num("sigma"), p.num("rho_d"), p.num("rho_o"), p.num("nu_d"));
    let s = drop_case("oscillatingDrop", grid, r, eps)?;
    set_fluids(&s.case, p)?;
    let period0 = lamb_2d(2.0, sigma, r, rho, rho_o);
    let gamma = decay_2d(2.0, nu, r);
    let (period, reference) = damped_reference("oscillating-drop", p, period0, gamma)?;
    let end = if quick { 1.8 * period } else { 2.3 * period };
    set(&s.case, "system/controlDict", "endTime", &format!("{end:e}"))?;
    set(&s.case, "system/controlDict", "writeInterval", &format!("{:e}", period / 50.0))?;
    let (log, _) = run_slm_foam(&s.case, 1, &[])?;
    let (got, nz) = drop_period(&s.case, grid)?;
    let wall = t0.elapsed().as_secs_f64();
    let tag = set_tag(p);
    let mut v = vec![Figure {
        name: "oscillating-drop".into(),
        metric: format!(
            "mode2_period_2d_lamb_damped({nz} zero crossings, R/dx {:.1}, eps {eps}, nu {nu:e}, gamma {gamma:.0}/s, undamped {period0:.4e} s{tag})",
            r / grid.d
        ),
        value: got,
        reference,
        tolerance_pct: 5.0,
        wall,
    }];
    v.extend(stability("oscillating-drop", "run", &log, &Bounds { t_max: 1e9, dt_floor: 1e-12 }, wall));
    Ok(v)
}

// ------------------------------------------------------------------------------------------
// c. Marangoni layer, d. Darcy

/// Least-squares u = a z^2 + b z through (z, u): the value at z = h.
fn fit_surface(z: &[f64], u: &[f64], h: f64) -> f64 {
    let (mut s4, mut s3, mut s2, mut su2, mut su1) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for (zi, ui) in z.iter().zip(u) {
        s4 += zi.powi(4);
        s3 += zi.powi(3);
        s2 += zi.powi(2);
        su2 += ui * zi * zi;
        su1 += ui * zi;
    }
    let det = s4 * s2 - s3 * s3;
    let a = (su2 * s2 - su1 * s3) / det;
    let b = (s4 * su1 - s3 * su2) / det;
    a * h * h + b * h
}

fn read_u(dir: &Path, n: usize) -> Result<Vec<[f64; 3]>, Failure> {
    let v = read_list(&dir.join("U"))?;
    if v.len() != 3 * n {
        return Err(Failure::field(&dir.join("U"), format!("{} values, expected {}", v.len(), 3 * n)));
    }
    Ok(v.chunks(3).map(|c| [c[0], c[1], c[2]]).collect())
}

/// A layer case run serially to `end`, written only there: the log, and U and alpha.metal
/// of that last time.
fn run_layer(case: &Path, grid: Grid, end: f64) -> Result<(String, Vec<[f64; 3]>, Vec<f64>), Failure> {
    set(case, "system/controlDict", "endTime", &format!("{end:e}"))?;
    set(case, "system/controlDict", "writeInterval", &format!("{end:e}"))?;
    let (log, _) = run_slm_foam(case, 1, &[])?;
    let last = times(case)?.last().cloned().ok_or_else(|| Failure::field(case, "no time folder"))?;
    Ok((log, read_u(&last.1, grid.n())?, read_list(&last.1.join("alpha.metal"))?))
}

fn marangoni_layer(quick: bool) -> Result<Vec<Figure>, Failure> {
    let t0 = Instant::now();
    let grid = Grid { nx: 100, ny: 15, d: 20e-6 };
    let (h, grad_t, mu) = (0.2e-3, 1e5, 4000.0 * 2.5e-5);
    let s = layer_case("marangoniLayer", grid, h, 2000.0, grad_t)?;
    let (log, u, a) = run_layer(&s.case, grid, if quick { 4e-3 } else { 8e-3 })?;
    // the metal cells of the middle column
    let i = grid.nx / 2;
    let (mut z, mut ux) = (Vec::new(), Vec::new());
    for j in 0..grid.ny {
        let c = i + grid.nx * j;
        if a[c] > 0.999 {
            z.push(grid.centre(c).1);
            ux.push(u[c][0]);
        }
    }
    let surf = fit_surface(&z, &ux, h).abs();
    let tau = DSIGMA_DT * grad_t;
    let wall = t0.elapsed().as_secs_f64();
    let mut v = vec![Figure {
        name: "marangoni-layer".into(),
        metric: format!("surface_speed(tau {tau} Pa, h {h} m, mu {mu} Pa s, {} metal cells, quadratic fit)", z.len()),
        value: surf,
        reference: tau.abs() * h / (4.0 * mu),
        tolerance_pct: 10.0,
        wall,
    }];
    v.extend(stability("marangoni-layer", "run", &log, &Bounds { t_max: 2300.0, dt_floor: 1e-12 }, wall));
    Ok(v)
}

fn darcy_still(quick: bool) -> Result<Vec<Figure>, Failure> {
    let t0 = Instant::now();
    let grid = Grid { nx: 100, ny: 15, d: 20e-6 };
    let h = 0.2e-3;
    // 1000 K .. 1200 K, all below the solidus 1878 K; the Marangoni stress is still there
    let s = layer_case("darcyStill", grid, h, 1000.0, 1e5)?;
    let (log, u, a) = run_layer(&s.case, grid, if quick { 1e-3 } else { 2e-3 })?;
    let umax = u.iter().zip(&a).filter(|(_, ac)| **ac > 0.5).map(|(uc, _)| (uc[0] * uc[0] + uc[1] * uc[1] + uc[2] * uc[2]).sqrt()).fold(0.0, f64::max);
    let wall = t0.elapsed().as_secs_f64();
    let mut v = vec![Figure {
        name: "darcy-still".into(),
        metric: "max_speed_in_solid_metal(alpha > 0.5, T < T_s; m/s, absolute tolerance)".into(),
        value: umax,
        reference: 0.0,
        tolerance_pct: 1e-6,
        wall,
    }];
    v.extend(stability("darcy-still", "run", &log, &Bounds { t_max: 1300.0, dt_floor: 1e-12 }, wall));
    Ok(v)
}

// ------------------------------------------------------------------------------------------
// f. Hard cases

/// Cost of a run: p_rgh iterations and steps from the diagnostics lines.
fn cost(log: &str) -> (f64, usize) {
    let l = flow_lines(log);
    (series(&l, "pIters").iter().sum::<f64>() + series(&l, "UIters").iter().sum::<f64>(), l.len())
}

fn flow_hard(quick: bool) -> Result<Vec<Figure>, Failure> {
    let mut v = Vec::new();
    let floor = 1e-10;

    // Density ratio 4420:1, the time step at the capillary limit (maxDeltaT above it)
    {
        let t0 = Instant::now();
        let grid = Grid { nx: 40, ny: 40, d: 25e-6 };
        let s = drop_case("oscillatingDrop", grid, 0.25e-3, 0.05)?;
        set(&s.case, "constant/transportProperties", "metal.rho", "4420")?;
        set(&s.case, "system/controlDict", "maxDeltaT", "1")?;
        set(&s.case, "system/controlDict", "maxCo", "5")?;
        set(&s.case, "system/controlDict", "maxAlphaCo", "5")?;
        set(&s.case, "system/controlDict", "deltaT", "1e-6")?;
        set(&s.case, "constant/slmProperties", "flow.minDeltaT", &format!("{floor:e}"))?;
        let end = if quick { 3e-4 } else { 1e-3 };
        set(&s.case, "system/controlDict", "endTime", &format!("{end:e}"))?;
        set(&s.case, "system/controlDict", "writeInterval", &format!("{end:e}"))?;
        let (log, _) = run_slm_foam(&s.case, 1, &[])?;
        let wall = t0.elapsed().as_secs_f64();
        let l = flow_lines(&log);
        // at the limit: within 10 % below it (adjustableRunTime shortens a step to land on
        // the write times), never above
        let at_cap = l.iter().filter(|m| m["dt"] <= m["capDt"] * (1.0 + 1e-9) && m["dt"] >= 0.9 * m["capDt"]).count();
        let above = l.iter().filter(|m| m["dt"] > m["capDt"] * (1.0 + 1e-9)).count();
        v.extend(stability("flow-hard", "rho4420_capillary_dt", &log, &Bounds { t_max: 1e9, dt_floor: floor }, wall));
        v.push(Figure {
            name: "flow-hard".into(),
            metric: format!("rho4420_steps_at_capillary_limit(of {}, {above} above it; share)", l.len()),
            value: at_cap as f64 / l.len().max(1) as f64,
            reference: 1.0,
            tolerance_pct: 10.0,
            wall,
        });
    }

    // mu_s/mu_l from 282 (the paper's 1.41/0.005) up: a layer across the mushy range
    {
        let ratios: &[f64] = if quick { &[282.0, 1e4] } else { &[282.0, 1e3, 3e3, 1e4] };
        let mut base: Option<(f64, f64)> = None;
        for &ratio in ratios {
            let t0 = Instant::now();
            let grid = Grid { nx: 100, ny: 15, d: 20e-6 };
            // 1850 K .. 2050 K: solid, mushy and liquid along the layer
            let s = layer_case("marangoniLayer", grid, 0.2e-3, 1850.0, 1e5)?;
            set(&s.case, "constant/transportProperties", "metal.nu", &format!("{:e}", 0.005 / 4000.0))?;
            set(&s.case, "constant/slmProperties", "flow.muSolidus", &format!("{:e}", 0.005 * ratio))?;
            set(&s.case, "constant/slmProperties", "flow.muLiquidus", "0.005")?;
            set(&s.case, "constant/slmProperties", "flow.Tsolidus", "1878")?;
            set(&s.case, "constant/slmProperties", "flow.minDeltaT", &format!("{floor:e}"))?;
            set(&s.case, "system/fvSolution", "PIMPLE.momentumPredictor", "yes")?;
            let end = if quick { 5e-4 } else { 2e-3 };
            set(&s.case, "system/controlDict", "endTime", &format!("{end:e}"))?;
            set(&s.case, "system/controlDict", "writeInterval", &format!("{end:e}"))?;
            let (log, run_wall) = run_slm_foam(&s.case, 1, &[])?;
            let wall = t0.elapsed().as_secs_f64();
            let (iters, steps) = cost(&log);
            let b = *base.get_or_insert((iters, run_wall));
            v.extend(stability("flow-hard", &format!("mu_ratio_{ratio:.0}"), &log, &Bounds { t_max: 2100.0, dt_floor: floor }, wall));
            // reported, always within tolerance: the cost against the paper's ratio
            v.push(Figure {
                name: "flow-hard".into(),
                metric: format!(
                    "mu_ratio_{ratio:.0}_cost(p+U iterations {iters:.0} over {steps} steps = {:.2}x, wall {run_wall:.2} s = {:.2}x of ratio 282)",
                    iters / b.0,
                    run_wall / b.1
                ),
                value: steps as f64,
                reference: steps as f64,
                tolerance_pct: 0.0,
                wall,
            });
        }
    }

    // A scene far above boiling: a layer with a hot spot of 6000 K (boiling 3133 K),
    // recoil, Marangoni, sigma(T), Darcy, Eq. 9 viscosity
    {
        let t0 = Instant::now();
        let grid = Grid { nx: 60, ny: 30, d: 20e-6 };
        let h = 0.3e-3;
        let s = grid2d::case("marangoniLayer", grid)?;
        let alpha = grid.fraction(|_, y| y < h);
        write_field(&s.case, "alpha.metal", &alpha)?;
        let xc = 0.5 * grid.nx as f64 * grid.d;
        let t: Vec<f64> = (0..grid.n())
            .map(|c| {
                let (x, y) = grid.centre(c);
                1500.0 + 4500.0 * (-((x - xc).powi(2) + (y - h).powi(2)) / (100e-6f64).powi(2)).exp()
            })
            .collect();
        write_field(&s.case, "T", &t)?;
        let sp = "constant/slmProperties";
        for (e, val) in [
            ("physics.recoil", "on"),
            ("physics.darcy", "on"),
            ("flow.Tsolidus", "1878"),
            ("flow.Kc", "1e8"),
            ("flow.Ck", "1e-3"),
            ("flow.muSolidus", "1.41"),
            ("flow.muLiquidus", "0.005"),
            ("flow.p0", "101000"),
            ("flow.Lv", "4.7e6"),
            ("flow.molarMass", "0.0446"),
            ("flow.Tboil", "3133"),
            ("flow.minDeltaT", &format!("{floor:e}")),
        ] {
            set(&s.case, sp, e, val)?;
        }
        set(&s.case, "constant/transportProperties", "metal.nu", &format!("{:e}", 0.005 / 4000.0))?;
        set(&s.case, "system/fvSolution", "PIMPLE.momentumPredictor", "yes")?;
        let end = if quick { 5e-5 } else { 2e-4 };
        set(&s.case, "system/controlDict", "endTime", &format!("{end:e}"))?;
        set(&s.case, "system/controlDict", "writeInterval", &format!("{end:e}"))?;
        let (log, _) = run_slm_foam(&s.case, 1, &[])?;
        let wall = t0.elapsed().as_secs_f64();
        // T is imposed here: the bound is the hot spot's 6000 K
        v.extend(stability("flow-hard", "far_above_boiling_6000K_recoil", &log, &Bounds { t_max: 6000.0, dt_floor: floor }, wall));
    }

    // The 300 W keyhole: the bare plate under the laser with recoil past boiling
    v.extend(keyhole(quick, floor)?);
    Ok(v)
}

/// The 300 W keyhole (part of flow-hard): the bare plate under 300 W with
/// recoil pressure and evaporation cooling (Table 1: p0, L_v, M 0.0446 kg/mol, T_LV 3133 K)
/// on top of the flow-on set; the surface passes boiling under the beam. Stability lines
/// as the other hard cases; the temperature bound 2 T_LV (documented in docs/flow.md).
fn keyhole(quick: bool, floor: f64) -> Result<Vec<Figure>, Failure> {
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
    let l = flow_lines(&log);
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
    fn parses_the_diagnostics_line() {
        let l = flow_lines("x\nslmFlow: time=1e-3 dt=2e-6 alphaMin=-0 alphaMax=1 maxT=nan\n");
        assert_eq!(l.len(), 1);
        assert_eq!(l[0]["dt"], 2e-6);
        assert!(l[0]["maxT"].is_nan());
    }

    #[test]
    fn quadratic_fit_recovers_the_return_flow() {
        let (tau, mu, h) = (26.0, 0.1, 2e-4);
        let z: Vec<f64> = (0..10).map(|j| (j as f64 + 0.5) * h / 10.0).collect();
        let u: Vec<f64> = z.iter().map(|z| tau / mu * (3.0 * z * z / (4.0 * h) - z / 2.0)).collect();
        assert!((fit_surface(&z, &u, h) - tau * h / (4.0 * mu)).abs() < 1e-12);
    }

    #[test]
    fn lamb_2d_mode2() {
        // omega^2 = 6 sigma/(R^3 (rho_d + rho_o))
        let p = lamb_2d(2.0, 1.5, 0.25e-3, 4000.0, 1.0);
        let w = (6.0 * 1.5 / (0.25e-3f64.powi(3) * 4001.0)).sqrt();
        assert!((p - 2.0 * std::f64::consts::PI / w).abs() < 1e-15);
    }

    #[test]
    fn damped_period_of_the_2d_drop() {
        // gamma = 4 nu/R^2 for n = 2; no damping gives Lamb's period back
        assert!((decay_2d(2.0, 1e-5, 0.3e-3) - 4e-5 / 9e-8).abs() < 1e-9);
        let p0 = lamb_2d(2.0, 1.5, 0.3e-3, 4000.0, 1.0);
        assert_eq!(damped_period(p0, 0.0), p0);
        let w0 = 2.0 * std::f64::consts::PI / p0;
        let p = damped_period(p0, 0.6 * w0);
        assert!((p - p0 / 0.8).abs() < 1e-12 * p0);
    }
}
