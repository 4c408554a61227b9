//! The static drop in three dimensions: a static spherical drop of melt in gas, one octant
//! (symmetry planes x = 0, y = 0, z = 0, the centre in the corner). The pressure jump
//! against Laplace's 2 sigma / R, the largest spurious velocity and its growth, at one mesh
//! (--quick) or three (the full run prints error and wall time per mesh: what accuracy costs).
//! The cases use the height-function curvature; SLM_DROP_CURVATURE=smoothedAlpha runs them
//! with the smoothed one for comparison (docs/flow.md).

use super::{damped_reference, drop_params, set_fluids, set_tag};
use crate::error::Failure;
use crate::verify::harness::cases::grid2d::curvature_override;
use crate::verify::harness::fields::{read_list, times, write_field};
use crate::verify::harness::foam::{prepare, run_slm_foam, set, set_macro};
use crate::verify::harness::logs::{flow_lines, series, stability, Bounds};
use crate::verify::harness::math::crossings;
use crate::verify::harness::params::{print_cost_table, CostRow, Kind as ParamKind, Param, Values};
use crate::verify::harness::{Figure, Scratch};
use crate::verify::validations::{Parameterised, Validation};
use std::time::Instant;

pub const VALIDATIONS: &[Validation] = &[
    Validation {
        name: "static-drop-3d",
        about: "3D drop of melt in gas (one octant): pressure jump 2 sigma/R, largest spurious velocity, no growth",
        run: static_drop_3d,
    },
    Validation {
        name: "oscillating-drop-3d",
        about: "3D drop (one octant), mode 2 (P2 shape): period against Lamb's omega^2 = 24 sigma / (R^3 (3 rho_d + 2 rho_o))",
        run: oscillating_drop_3d,
    },
];

/// The drop's radius and the octant's edge (R of gas between the drop and the walls); the
/// fluids and the resolution are the parameters (tutorials/validation/staticDrop3D holds
/// the defaults).
const R: f64 = 0.3e-3; // m
const BOX: f64 = 0.6e-3; // m

/// The keys of the 3D drops (`validate static-drop-3d|oscillating-drop-3d --set`), the 2D
/// drops' (flow.rs, drop_params): resolution and the two fluids; R and the box stay. R/dx
/// is the coarsest mesh of the full form (which adds 1.5 and 2 x R/dx) and the one mesh of
/// --quick.
const R_DX: Param = Param::new("R/dx", "8", "1", ParamKind::Positive, "cells per drop radius (octant box 0.6 mm, R 0.3 mm; full form: 1, 1.5, 2 x R/dx)");

pub const STATIC_DROP_3D_PARAMS: &[Param] = &drop_params(R_DX, "1e-6");

pub const OSCILLATING_DROP_3D_PARAMS: &[Param] = &drop_params(R_DX.quick("12"), "1e-5");

pub const PARAMETERISED: &[Parameterised] = &[
    Parameterised { name: "static-drop-3d", params: STATIC_DROP_3D_PARAMS, run: static_drop_3d_with },
    Parameterised { name: "oscillating-drop-3d", params: OSCILLATING_DROP_3D_PARAMS, run: oscillating_drop_3d_with },
];

/// Cells per octant edge of each mesh: R/dx (--quick), or R/dx x 1, 1.5, 2 (rounded to whole
/// cells; the cell size follows).
fn meshes(p: &Values, quick: bool) -> Result<Vec<usize>, Failure> {
    let base = p.num("R/dx");
    let factors: &[f64] = if quick { &[1.0] } else { &[1.0, 1.5, 2.0] };
    let n: Vec<usize> = factors.iter().map(|f| (f * base * BOX / R).round() as usize).collect();
    if n[0] < 8 {
        return Err(p.refuse("R/dx", format!("{base} gives {} cells along the octant's edge; at least 8 (R/dx >= 4)", n[0])));
    }
    Ok(n)
}

/// Volume fraction of each cell of an n^3 block of edge `BOX` inside the drop
/// r < R (1 + eps P2(cos theta)) about the origin, theta from the z axis, on 6^3 samples
/// (cells ordered x fastest, then y, then z, as blockMesh).
fn drop_fraction(n: usize, eps: f64) -> Vec<f64> {
    let d = BOX / n as f64;
    let m = 6;
    let mut out = Vec::with_capacity(n * n * n);
    for k in 0..n {
        for j in 0..n {
            for i in 0..n {
                let mut inside = 0;
                for a in 0..m {
                    for b in 0..m {
                        for c in 0..m {
                            let x = (i as f64 + (a as f64 + 0.5) / m as f64) * d;
                            let y = (j as f64 + (b as f64 + 0.5) / m as f64) * d;
                            let z = (k as f64 + (c as f64 + 0.5) / m as f64) * d;
                            let r2 = x * x + y * y + z * z;
                            let c2 = if r2 > 0.0 { z * z / r2 } else { 0.0 };
                            let rs = R * (1.0 + eps * 0.5 * (3.0 * c2 - 1.0));
                            inside += (r2 < rs * rs) as usize;
                        }
                    }
                }
                out.push(inside as f64 / (m * m * m) as f64);
            }
        }
    }
    out
}

/// curvatureSmoothing of the case (tutorials/validation/staticDrop3D) at 16 cells per edge.
const SMOOTH_PASSES_AT_16: f64 = 2.0;

/// Writes over a run (the jump is averaged over those of the second half).
const WRITES: usize = 20;

/// Mean p well inside (r < R/2) minus mean p well outside (r > 3R/2) of one written p field
/// (equal cells: plain means).
fn jump_of(p: &[f64], n: usize, what: &str) -> Result<f64, Failure> {
    if p.len() != n * n * n {
        return Err(Failure::check(what, format!("p: {} values, expected {}", p.len(), n * n * n)));
    }
    let d = BOX / n as f64;
    let (mut pin, mut nin, mut pout, mut nout) = (0.0, 0usize, 0.0, 0usize);
    for (c, pc) in p.iter().enumerate() {
        let (i, j, k) = (c % n, (c / n) % n, c / (n * n));
        let (x, y, z) = ((i as f64 + 0.5) * d, (j as f64 + 0.5) * d, (k as f64 + 0.5) * d);
        let r = (x * x + y * y + z * z).sqrt();
        if r < 0.5 * R {
            pin += pc;
            nin += 1;
        } else if r > 1.5 * R {
            pout += pc;
            nout += 1;
        }
    }
    if nin == 0 || nout == 0 {
        return Err(Failure::check(what, "no cell inside r < R/2 or outside r > 3R/2"));
    }
    Ok(pin / nin as f64 - pout / nout as f64)
}

/// The octant case on n^3 cells with the drop r < R (1 + eps P2(cos theta)), run to `end`,
/// written every `write`.
fn octant_case(n: usize, eps: f64, end: f64, write: f64, p: &Values) -> Result<Scratch, Failure> {
    let s = Scratch::of("validation/staticDrop3D")?;
    set_fluids(&s.case, p)?;
    set_macro(&s.case, "system/blockMeshDict", "L", &format!("{BOX:e}"))?;
    set_macro(&s.case, "system/blockMeshDict", "n", &n.to_string())?;
    prepare(&s.case, 1)?;
    write_field(&s.case, "alpha.metal", &drop_fraction(n, eps))?;
    set(&s.case, "system/controlDict", "endTime", &format!("{end:e}"))?;
    set(&s.case, "system/controlDict", "writeInterval", &format!("{write:e}"))?;
    // The case's curvature is the height function's; SLM_DROP_CURVATURE=smoothedAlpha
    // gives the earlier curvature of a smoothed alpha1 for comparison (docs/flow.md), with
    // its smoothing width held in metres, not in cells: a pass of cell-face-cell averaging
    // spreads alpha by about one cell, n passes by sqrt(n) cells, so the 2 passes at R/dx 8
    // become 2 (n/16)^2 passes. With 2 passes on every mesh the jump's error grows with
    // refinement (0.6 / 1.5 / 6.8 % at R/dx 8 / 12 / 16): the curvature of a VoF field
    // smoothed over a fixed number of cells does not converge (Cummins, Francois and Kothe
    // 2005, Comput. Struct. 83).
    if let Some(c) = curvature_override()? {
        set(&s.case, "constant/slmProperties", "flow.curvature", &c)?;
        if c == "smoothedAlpha" {
            let passes = (SMOOTH_PASSES_AT_16 * (n as f64 / 16.0).powi(2)).round();
            set(&s.case, "constant/slmProperties", "flow.curvatureSmoothing", &format!("{passes}"))?;
        }
    }
    Ok(s)
}

/// One mesh: n cells per edge, run to `end`. Returns the figures of this mesh and the
/// relative error of the jump.
fn one_mesh(n: usize, end: f64, p: &Values) -> Result<(Vec<Figure>, f64), Failure> {
    let t0 = Instant::now();
    let s = octant_case(n, 0.0, end, end / WRITES as f64, p)?;
    let (log, _) = run_slm_foam(&s.case, 1, &[])?;
    let wall = t0.elapsed().as_secs_f64();
    // The jump is averaged over the writes of the second half of the run: the drop starts
    // from a sampled sphere and rings at its capillary modes (viscous damping time about
    // R^2 / (5 nu) = 18 ms, far longer than the run), so one instant is one phase of that.
    let written = times(&s.case)?;
    let second_half: Vec<_> = written.iter().filter(|(t, _)| *t > 0.5 * end * (1.0 - 1e-9)).collect();
    if second_half.is_empty() {
        return Err(Failure::field(&s.case, "no time folder written in the second half of the run"));
    }
    let mut jumps = Vec::new();
    for (_, dir) in &second_half {
        jumps.push(jump_of(&read_list(&dir.join("p"))?, n, &dir.display().to_string())?);
    }
    let jump = jumps.iter().sum::<f64>() / jumps.len() as f64;
    let spread = jumps.iter().cloned().fold(f64::NEG_INFINITY, f64::max) - jumps.iter().cloned().fold(f64::INFINITY, f64::min);
    let d = BOX / n as f64;
    let sigma = p.num("sigma");
    let reference = 2.0 * sigma / R;
    let l = flow_lines(&log);
    let u = series(&l, "maxU");
    if u.len() < 8 {
        return Err(Failure::check("static-drop-3d", format!("n {n}: only {} slmFlow lines in the log", u.len())));
    }
    let umax = u.iter().cloned().fold(0.0, f64::max);
    let early = u[u.len() / 4..u.len() / 2].iter().cloned().fold(0.0, f64::max);
    let late = u[3 * u.len() / 4..].iter().cloned().fold(0.0, f64::max);
    let label = format!("R/dx {:.1}", R / d);
    let tag = set_tag(p);
    let fig =
        |metric: String, value: f64, reference: f64, tol: f64| Figure { name: "static-drop-3d".into(), metric, value, reference, tolerance_pct: tol, wall };
    let mut v = vec![
        fig(
            format!(
                "pressure_jump(2 sigma/R, {label}, {} cells, {} steps, {wall:.1} s, mean of {} writes, spread {spread:.3e} Pa{tag})",
                n * n * n,
                u.len(),
                jumps.len()
            ),
            jump,
            reference,
            5.0,
        ),
        // capillary number of the spurious currents mu u / sigma, a bound rather than a
        // reference (CSF without balanced-force curvature leaves Ca of order 1e-3; the 2D
        // static drop keeps the same bound): absolute tolerance 1e-2
        fig(format!("spurious_capillary_number({label}, max |u| {umax:.3e} m/s)"), p.num("rho_d") * p.num("nu_d") * umax / sigma, 0.0, 1e-2),
        // growth: max |u| over the last quarter of the run against the second quarter
        fig(format!("spurious_velocity_growth({label}, late {late:.3e} / early {early:.3e})"), (late / early).max(1.0), 1.0, 50.0),
    ];
    v.extend(stability("static-drop-3d", &label, &log, &Bounds { t_max: 1e9, dt_floor: 1e-12 }, wall));
    Ok((v, (jump - reference).abs() / reference))
}

fn static_drop_3d(quick: bool) -> Result<Vec<Figure>, Failure> {
    static_drop_3d_with(quick, &Values::defaults("static-drop-3d", STATIC_DROP_3D_PARAMS, quick))
}

fn static_drop_3d_with(quick: bool, p: &Values) -> Result<Vec<Figure>, Failure> {
    let meshes = meshes(p, quick)?;
    // the capillary time sqrt(rho R^3 / sigma) is 0.28 ms at the defaults: 2 ms is 7 of
    // them; the run spans the same number of capillary times for other fluids
    let t_cap = (p.num("rho_d") * R.powi(3) / p.num("sigma")).sqrt();
    let t_cap0 = (4000.0 * R.powi(3) / 1.5f64).sqrt();
    let end = if quick { 1e-3 } else { 2e-3 } * t_cap / t_cap0;
    let mut all = Vec::new();
    let mut rows = Vec::new();
    for n in meshes {
        let t0 = Instant::now();
        let (v, e) = one_mesh(n, end, p)?;
        all.extend(v);
        rows.push(CostRow {
            mesh: format!("R/dx {:.1}", R * n as f64 / BOX),
            cells: n * n * n,
            errors: vec![("pressure jump".into(), 100.0 * e)],
            wall: t0.elapsed().as_secs_f64(),
        });
    }
    // what accuracy costs: the error and wall time per mesh
    print_cost_table("static-drop-3d", &rows);
    Ok(all)
}

// ------------------------------------------------------------------------------------------
// Oscillating drop, mode 2

/// Lamb (1932, Hydrodynamics, section 275) for a drop in another fluid:
/// omega^2 = n (n - 1) (n + 1) (n + 2) sigma / (R^3 ((n + 1) rho_d + n rho_o)).
fn lamb_3d(n: f64, sigma: f64, r: f64, rho_d: f64, rho_o: f64) -> f64 {
    let w2 = n * (n - 1.0) * (n + 1.0) * (n + 2.0) * sigma / (r.powi(3) * ((n + 1.0) * rho_d + n * rho_o));
    2.0 * std::f64::consts::PI / w2.sqrt()
}

/// Viscous decay rate of mode n of a drop (Lamb, section 355): (n - 1) (2 n + 1) nu / R^2.
fn decay_3d(n: f64, nu: f64, r: f64) -> f64 {
    (n - 1.0) * (2.0 * n + 1.0) * nu / (r * r)
}

fn oscillating_drop_3d(quick: bool) -> Result<Vec<Figure>, Failure> {
    oscillating_drop_3d_with(quick, &Values::defaults("oscillating-drop-3d", OSCILLATING_DROP_3D_PARAMS, quick))
}

fn oscillating_drop_3d_with(quick: bool, p: &Values) -> Result<Vec<Figure>, Failure> {
    // defaults: the case's drop and gas; nu 1e-5 m^2/s as in the 2D oscillating drop (Oh
    // 0.03: the spurious currents of the CSF stay below the mode's own speed); eps 0.1: the
    // amplitude spans at least a cell at R/dx 12 (the finite-amplitude shift of the period
    // is of order eps^2, about 1 %)
    let (sigma, rho, rho_gas, nu, eps) = (p.num("sigma"), p.num("rho_d"), p.num("rho_o"), p.num("nu_d"), 0.1);
    let period0 = lamb_3d(2.0, sigma, R, rho, rho_gas);
    let gamma = decay_3d(2.0, nu, R);
    // as the 2D drop: the reference is the drop's own damping (Lamb's irrotational
    // estimate), none for a heavy outer fluid or a strong damping
    let (period, reference) = damped_reference("oscillating-drop-3d", p, period0, gamma)?;
    // quick: R/dx 12 (about 50 s); R/dx 8 puts the amplitude eps R under one cell
    let meshes = meshes(p, quick)?;
    let end = if quick { 1.8 * period } else { 2.3 * period };
    let tag = set_tag(p);
    let mut all = Vec::new();
    let mut rows = Vec::new();
    for n in meshes {
        let t0 = Instant::now();
        let s = octant_case(n, eps, end, period / 50.0, p)?;
        let (log, _) = run_slm_foam(&s.case, 1, &[])?;
        // the mode-2 moment sum alpha (z^2 - (x^2 + y^2)/2) of each written alpha field
        let d = BOX / n as f64;
        let (mut t, mut m) = (Vec::new(), Vec::new());
        for (ti, dir) in times(&s.case)? {
            let a = read_list(&dir.join("alpha.metal"))?;
            if a.len() != n * n * n {
                return Err(Failure::field(&dir.join("alpha.metal"), format!("{} values, expected {}", a.len(), n * n * n)));
            }
            let mut sum = 0.0;
            for (c, ac) in a.iter().enumerate() {
                let (i, j, k) = (c % n, (c / n) % n, c / (n * n));
                let (x, y, z) = ((i as f64 + 0.5) * d, (j as f64 + 0.5) * d, (k as f64 + 0.5) * d);
                sum += ac * (z * z - 0.5 * (x * x + y * y));
            }
            t.push(ti);
            m.push(sum);
        }
        let zc = crossings(&t, &m);
        if zc.len() < 2 {
            return Err(Failure::check("oscillating-drop-3d", format!("n {n}: {} zero crossings of the mode-2 moment", zc.len())));
        }
        let got = 2.0 * (zc[zc.len() - 1] - zc[0]) / (zc.len() - 1) as f64;
        let wall = t0.elapsed().as_secs_f64();
        let label = format!("R/dx {:.1}", R / d);
        all.push(Figure {
            name: "oscillating-drop-3d".into(),
            metric: format!(
                "mode2_period_lamb_damped({label}, {} cells, {} zero crossings, eps {eps}, nu {nu:e}, gamma {gamma:.0}/s, undamped {period0:.4e} s{tag})",
                n * n * n,
                zc.len()
            ),
            value: got,
            reference,
            tolerance_pct: 5.0,
            wall,
        });
        all.extend(stability("oscillating-drop-3d", &label, &log, &Bounds { t_max: 1e9, dt_floor: 1e-12 }, wall));
        rows.push(CostRow { mesh: label, cells: n * n * n, errors: vec![("period".into(), 100.0 * (got - reference).abs() / reference)], wall });
    }
    print_cost_table("oscillating-drop-3d", &rows);
    Ok(all)
}
