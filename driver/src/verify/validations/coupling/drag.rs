//! Validation of the implicit drag (docs/coupling.md, "Implicit drag"): a heavy sphere
//! settling in a very viscous fluid, with a coupling interval several of its Stokes
//! relaxation times long (c dt/m >> 1), where an explicit exchange of the load overshoots
//! and grows by a factor c dt/m - 1 per coupling step.

use crate::error::Failure;
use crate::verify::harness::cases::settling_sphere::{check_mesh, track, Sphere, G};
use crate::verify::harness::foam::set_entry;
use crate::verify::harness::{self, Figure};
use crate::verify::validations::Validation;
use std::time::Instant;

pub const VALIDATIONS: &[Validation] = &[Validation {
    name: "ib-drag-relax",
    about: "implicit drag: a heavy sphere in a fluid of 70 Pa s, coupling interval ~6 Stokes times (c dt/m >> 1): relaxes to its terminal velocity as the analytic exponential, without overshoot",
    run: relax,
}];

fn fig(metric: &str, value: f64, reference: f64, tol: f64, wall: f64) -> Figure {
    Figure { name: "ib-drag-relax".into(), metric: metric.into(), value, reference, tolerance_pct: tol, wall }
}

/// The settling-sphere case (D 15 mm, rho_p 1120) in a fluid of rho_f 1.12 kg/m^3 (so that
/// added mass, buoyancy and the Basset force are 1e-3 of the rest: the motion is that of
/// a mass under gravity and a linear drag) and mu 70 Pa s (Re ~ 1e-6), in a box of 8 D
/// (walls stiffen the drag by ~1.4 over Stokes': the figures below use the terminal
/// velocity of the run itself, not Stokes'), coupling interval 1 ms.
///
/// The first coupling step has no fluid force (the DEM moves first), so the sphere
/// reaches v0 = g dt; from then on linear drag gives
///     v(t) = v_inf + (v0 - v_inf) exp(-(t - t1)/tau),   tau = v_inf / g',
/// g' = g (1 - rho_f/rho_p), tau the relaxation time that the terminal velocity implies.
/// Figures: v at t2 = t1 + dt against that exponential, within 5 % of v_inf (the
/// exchange lags by the factor 1 - K/c per step, K the drag the flow shows, c the one
/// sent; 5 % of v_inf is 1 % of v0 - v_inf); the terminal velocity's steadiness over the
/// last steps (within 1 %); and no step below v_inf by more than 1 % (no oscillation). An
/// explicit exchange at this c dt/m ~ 6 gives v(t2) ~ -4 v0 (docs/coupling.md).
/// --quick: 40^3 cells (D/dx 5), 8 coupling steps; full: 60^3 (D/dx 7.5).
fn relax(quick: bool) -> Result<Vec<Figure>, Failure> {
    let t0 = Instant::now();
    let env = |k: &str, d: f64| std::env::var(k).ok().and_then(|v| v.parse().ok()).unwrap_or(d);
    let n = env("SLM_DRAG_N", if quick { 20.0 } else { 30.0 }) as i64;
    let mut sp = Sphere::cube(env("SLM_DRAG_BOX", 0.06), n);
    sp.rho_f = env("SLM_DRAG_RHOF", 1.12);
    sp.mu_f = env("SLM_DRAG_MU", 70.0);
    sp.coupling_interval = 1e-3;
    sp.end_time = env("SLM_DRAG_STEPS", 8.0) * 1e-3;
    let s = sp.prepare()?;
    set_entry(&s.case.join("CFD/constant/couplingProperties"), "particleDrag", &std::env::var("SLM_DRAG_MODE").unwrap_or("implicit".into()))?;
    harness::run_case(&s.case, &[])?;
    check_mesh(&s.case, sp.cells)?;
    let rows = track(&s.case)?;
    let wall = t0.elapsed().as_secs_f64();
    if rows.len() < 6 {
        return Err(Failure::check("ib-drag-relax", format!("only {} coupling steps recorded", rows.len())));
    }
    // settling speed (down is -z) at the end of each coupling step
    let v: Vec<f64> = rows.iter().map(|r| -r.v[2]).collect();
    let dt = sp.coupling_interval;
    let n_last = 3;
    let tail = &v[v.len() - n_last..];
    let v_inf = tail.iter().sum::<f64>() / n_last as f64;
    let spread = tail.iter().map(|x| (x - v_inf).abs()).fold(0.0, f64::max) / v_inf;
    let g_red = G * (1.0 - sp.rho_f / sp.rho_p);
    let tau = v_inf / g_red;
    let (v0, v2) = (v[0], v[1]);
    let v2_ref = v_inf + (v0 - v_inf) * (-dt / tau).exp();
    let undershoot = v[1..].iter().map(|x| (v_inf - x) / v_inf).fold(0.0, f64::max).max(0.0);
    println!(
        "ib-drag-relax: v0 = {v0:.6e} m/s (g dt = {:.6e}), v_inf = {v_inf:.6e} m/s, tau = {tau:.3e} s, dt/tau = {:.2}, v/v_inf by step: {}",
        G * dt,
        dt / tau,
        v.iter().map(|x| format!("{:.4}", x / v_inf)).collect::<Vec<_>>().join(" ")
    );
    Ok(vec![
        fig("v_after_one_relaxation_step_over_v_inf(exponential)", v2 / v_inf, v2_ref / v_inf, 5.0, wall),
        fig("terminal_velocity_spread_last_3_steps", spread, 0.0, 0.01, wall),
        fig("largest_undershoot_below_v_inf(no_oscillation)", undershoot, 0.0, 0.01, wall),
    ])
}
