//! AM-Bench 2018 single tracks on a bare IN625 plate (AMB2018-02; Lane et al. 2020, Integr.
//! Mater. Manuf. Innov., doi 10.1007/s40192-020-00169-1): EOS M270, spot D4sigma 100 um,
//! case B 195 W at 0.8 m/s, measured melt pool width 133 um and depth 91 um.
//!
//! The case (tutorials/validation/amBenchIN625): IN625 of the material library (every
//! material figure from its source there), half domain (symmetry y = 0), plate under argon,
//! flow with surface tension, Marangoni (the material's dsigma/dT), recoil (0.54 p0
//! exp(...), Anisimov 1968 / Knight 1979, the model's fixed coefficient), Darcy, latent heat
//! and the surface losses of Eq. 4 (evaporation with its 0.82 coefficient). Absorption
//! `surface` at the material's 0.33 (AdditiveFOAM's calibrated value) or `rayTracing`
//! (`--set absorption=rayTracing`; where slmFoam has no such model its own error says so).
//!
//! Measured as the paper measures: the cross-section at the melt boundary 1563 K (1290 C),
//! width the widest crossing, depth from the original surface z = 0, at the end of a track
//! long enough for the pool to be steady. Figures: width and depth against the measurement
//! (case B; 10 % and 15 %), and whether the depth exceeds the conduction-mode Eagar-Tsai
//! depth at the same absorbed power by more than 5 % (the sign that the recoil depression
//! acts). With `surface` it does not (docs/experiments.md): the validation fails there. --quick: a
//! coarser mesh and a shorter track, same physics; its width and depth are printed without
//! the measurement as reference (the coarse mesh is not the measured case), its Eagar-Tsai
//! figure asserted. Cases A (150 W, 0.4 m/s) and C (195 W, 1.2 m/s) are measured too
//! (`--set power --set speed`). Printed besides: the "why" line (the surface's peak T
//! against the boiling point, the recoil it gives against the capillary pressure, the
//! evaporation loss against the peak absorbed flux, the dent) and the path of the
//! cross-section picture (am_bench_picture.rs: y-z at the station with the measured width
//! and depth as a box, x-z along the track).

use crate::error::Failure;
use crate::verify::harness::cases::bare_plate::{ledger, Field};
use crate::verify::harness::fields::{latest_time, read_scalar_in};
use crate::verify::harness::foam::{prepare, run_slm_foam, set, set_macro};
use crate::verify::harness::logs::flow_lines;
use crate::verify::harness::params::{Kind, Param, Values};
use crate::verify::harness::{Figure, Scratch};
use crate::verify::validations::experiment::am_bench_picture;
use crate::verify::validations::heat::EagarTsai;
use crate::verify::validations::{Parameterised, Validation};
use std::time::Instant;

const NAME: &str = "am-bench-in625";

/// The melt boundary of the measurement: 1290 C (Lane et al. 2020).
pub const T_MELT_BOUNDARY: f64 = 1563.0;

/// IN625 of of-solver/materials/materialProperties (AdditiveFOAM IN625.cfg): density,
/// the solid's conductivity k_s = 8.275 + 0.01472 T and heat capacity, and the surface
/// absorptivity of `surface`; surface tension for the capillary time step.
const RHO: f64 = 7569.92;
const CP_SOLID: f64 = 579.28;
fn k_solid(t: f64) -> f64 {
    8.275 + 0.01472 * t
}
const SIGMA_SURFACE: f64 = 1.78;
const RHO_ARGON: f64 = 1.62;
/// The beam: D4sigma 100 um, so sigma 25 um and the 1/e^2 radius of the case 50 um.
const BEAM_SIGMA: f64 = 25e-6;
const T0: f64 = 298.0;
/// The evaporation and recoil data of IN625 in the library (Ni's, CRC Handbook): boiling
/// point, heat of vaporisation, molar mass; the ambient pressure of the case.
const T_BOIL: f64 = 3186.0;
const LV: f64 = 6.43e6;
const MOLAR_MASS: f64 = 0.0600;
const P_AMBIENT: f64 = 101325.0;
const R_GAS: f64 = 8.314462618;
const BEAM_RADIUS: f64 = 2.0 * BEAM_SIGMA;

/// The saturation pressure of the library's Clausius-Clapeyron law (p0 at T_BOIL), the one
/// slmFoam's recoil (0.54 p_sat) and evaporation (Eq. 4) use.
pub fn p_sat(t: f64) -> f64 {
    P_AMBIENT * (LV * MOLAR_MASS / R_GAS * (1.0 / T_BOIL - 1.0 / t)).exp()
}

/// The evaporative loss of Eq. 4 at T (W/m^2): 0.82 Lv M p_sat / sqrt(2 pi M R T), the
/// Hertz-Knudsen-Langmuir flux with 18 % back-condensation (Anisimov 1968).
pub fn q_evaporation(t: f64) -> f64 {
    0.82 * LV * MOLAR_MASS * p_sat(t) / (2.0 * std::f64::consts::PI * MOLAR_MASS * R_GAS * t).sqrt()
}
/// Measured on the EOS M270 (Lane et al. 2020, Table 4, class means of the cross-sections):
/// (case, power W, speed m/s, width m, depth m). Case B is the one issue 15 quotes; A and C
/// are taken from a public transcription of the same table (a third-party code repository's
/// `nist_ambench_2018_02.py`, CBM_CASES: A 150 W 0.4 m/s 171/151 um, B 195 W 0.8 m/s
/// 133/91 um, C 195 W 1.2 m/s 100/60 um), not re-read from the paper here.
pub const MEASURED: &[(&str, f64, f64, f64, f64)] = &[("A", 150.0, 0.4, 171e-6, 151e-6), ("B", 195.0, 0.8, 133e-6, 91e-6), ("C", 195.0, 1.2, 100e-6, 60e-6)];
const WIDTH_TOL_PCT: f64 = 10.0;
/// "Deeper than conduction mode" means deeper than Eagar-Tsai by more than the 5 % within
/// which the code's conduction pool meets Eagar-Tsai (validate eagar-tsai's tolerance; its
/// depth error is 0.6 % at 10 um cells): a smaller excess is not told apart from the mesh's
/// and the model's (T-dependent k, latent heat) departure from the constant-property pool.
const DEEPER_PCT: f64 = 5.0;
const DEPTH_TOL_PCT: f64 = 15.0;

pub const PARAMS: &[Param] = &[
    Param::new("power", "195", "W", Kind::Positive, "laser power (AMB2018-02 case B: 195 W)"),
    Param::new("speed", "0.8", "m/s", Kind::Positive, "scan speed (case B: 0.8 m/s)"),
    Param::new("absorption", "surface", "-", Kind::Choice(&["surface", "rayTracing"]), "laser absorption model (surface: the material's 0.33)"),
    Param::new("dx", "5e-6", "m", Kind::Positive, "cell size (cubes)").quick("10e-6"),
    Param::new("rays", "40", "-", Kind::Count, "rayTracing: rays across the beam's 2 rayCutoff R' (the ray-count study, docs/experiments.md)"),
    Param::new("n", "-", "-", Kind::Positive, "rayTracing: IN625's refractive index at 1.07 um (default: the material library's)"),
    Param::new("k", "-", "-", Kind::Positive, "rayTracing: IN625's extinction coefficient at 1.07 um (default: the material library's)"),
];

pub const VALIDATIONS: &[Validation] = &[Validation {
    name: NAME,
    about: "AM-Bench 2018 IN625 bare-plate track (AMB2018-02 case B, 195 W, 0.8 m/s; Lane et al. 2020): melt-pool width/depth at 1563 K vs measured 133/91 um (10/15 %); depth vs conduction-mode Eagar-Tsai",
    run: am_bench,
}];

pub const PARAMETERISED: &[Parameterised] = &[Parameterised { name: NAME, params: PARAMS, run: am_bench_with }];

fn am_bench(quick: bool) -> Result<Vec<Figure>, Failure> {
    am_bench_with(quick, &Values::defaults(NAME, PARAMS, quick))
}

/// Domain and track (m): metal z in [-zmetal, 0], gas [0, zgas]; beam from x0 to x1 on y = 0.
struct Domain {
    xlen: f64,
    ylen: f64,
    zmetal: f64,
    zgas: f64,
    x0: f64,
    x1: f64,
}

fn domain(quick: bool) -> Domain {
    // the track: the steady conduction pool at 195 W x 0.33 is ~0.3 mm long (Eagar-Tsai
    // below); quick 0.35 mm of track, full 0.5 mm. Half width 0.12-0.15 mm against the
    // measured half width 67 um; metal 0.16-0.2 mm against the measured depth 91 um.
    if quick {
        Domain { xlen: 0.55e-3, ylen: 0.12e-3, zmetal: 0.16e-3, zgas: 0.06e-3, x0: 0.1e-3, x1: 0.45e-3 }
    } else {
        Domain { xlen: 0.7e-3, ylen: 0.15e-3, zmetal: 0.2e-3, zgas: 0.06e-3, x0: 0.1e-3, x1: 0.6e-3 }
    }
}

/// The conduction-mode reference: Eagar-Tsai with the solid's properties at the mean of T0
/// and the melt boundary (constant properties, no latent heat, flat surface).
pub fn eagar_tsai(absorbed_w: f64, speed: f64) -> EagarTsai {
    let tm = 0.5 * (T0 + T_MELT_BOUNDARY);
    EagarTsai { power: absorbed_w, speed, sigma: BEAM_SIGMA, rho: RHO, c: CP_SOLID, k: k_solid(tm), t0: T0 }
}

fn am_bench_with(quick: bool, p: &Values) -> Result<Vec<Figure>, Failure> {
    let t0 = Instant::now();
    let (power, speed, dx) = (p.num("power"), p.num("speed"), p.num("dx"));
    let absorption = p.text("absorption").to_string();
    if absorption != "rayTracing" {
        for key in ["rays", "n", "k"] {
            if p.is_set(key) {
                return Err(p.refuse(key, format!("{key} applies to absorption rayTracing only, not {absorption}")));
            }
        }
    }
    let d = domain(quick);
    let n = |l: f64| (l / dx).round() as usize;
    let (nx, ny, nzm, nzg) = (n(d.xlen), n(d.ylen), n(d.zmetal), n(d.zgas));
    if nzm < 4 || ny < 4 {
        return Err(p.refuse("dx", format!("dx {dx} m leaves fewer than 4 cells across the plate or the half width")));
    }
    let nz = nzm + nzg;
    let cells = nx * ny * nz;
    // capillary limit sqrt((rho1 + rho2) dx^3 / (2 pi sigma)); the run adapts below it
    let cap = ((RHO + RHO_ARGON) * dx.powi(3) / (2.0 * std::f64::consts::PI * SIGMA_SURFACE)).sqrt();
    let dt = 0.8 * cap;
    let t_end = (d.x1 - d.x0) / speed;

    let s = Scratch::of("validation/amBenchIN625")?;
    let c = &s.case;
    let bm = "system/blockMeshDict";
    for (e, v) in [("nx", nx), ("ny", ny), ("nz", nz)] {
        set_macro(c, bm, e, &v.to_string())?;
    }
    set_macro(c, bm, "xmax", &format!("{}", nx as f64 * dx * 1e3))?;
    set_macro(c, bm, "ymax", &format!("{}", ny as f64 * dx * 1e3))?;
    set_macro(c, bm, "zmin", &format!("{}", -(nzm as f64) * dx * 1e3))?;
    set_macro(c, bm, "zmax", &format!("{}", nzg as f64 * dx * 1e3))?;
    let sp = "constant/slmProperties";
    set(c, sp, "laser/power", &format!("{power}"))?;
    set(c, sp, "laser/absorption", &absorption)?;
    if absorption == "rayTracing" {
        // 40 rays across the beam: within 1.2e-5 of 320 on the groove, 0.4 % on a bed
        // (docs/absorption.md "Ray tracing"); rays followed down to 1e-4 of their power
        set(c, sp, "laser/rays", &p.count("rays").to_string())?;
        set(c, sp, "laser/minPowerFraction", "1e-4")?;
    }
    set(c, sp, "laser/path/start", &format!("({:e} 0)", d.x0))?;
    set(c, sp, "laser/path/end", &format!("({:e} 0)", d.x1))?;
    set(c, sp, "laser/path/speed", &format!("{speed}"))?;
    let cd = "system/controlDict";
    set(c, cd, "endTime", &format!("{t_end:e}"))?;
    set(c, cd, "writeInterval", &format!("{t_end:e}"))?;
    set(c, cd, "adjustTimeStep", "yes")?;
    set(c, cd, "deltaT", &format!("{:e}", 0.1 * dt))?;
    set(c, cd, "maxDeltaT", &format!("{dt:e}"))?;
    prepare(c, 1)?;
    // an optical-constants sensitivity run: the case's copy of the library is edited, the
    // library itself is not
    for (key, entry) in [("n", "IN625/refractiveIndex"), ("k", "IN625/extinctionCoefficient")] {
        if p.is_set(key) {
            set(c, "constant/materialProperties", entry, &format!("{}", p.num(key)))?;
        }
    }
    let (log, _) = run_slm_foam(c, 1, &[])?;
    let wall = t0.elapsed().as_secs_f64();

    let dir = latest_time(c)?;
    let field = Field { nx, ny, nz, nzm, dx, t: read_scalar_in(&dir, "T", cells)?, alpha: Some(read_scalar_in(&dir, "alpha.metal", cells)?) };
    let (width, depth, ix) = field.pool_at(T_MELT_BOUNDARY);
    let (dip, hump) = field.surface_range();
    let steps = flow_lines(&log).len();
    let max_u = flow_lines(&log).iter().filter_map(|m| m.get("maxU").copied()).fold(0.0, f64::max);
    let max_t =
        log.lines().filter_map(|l| l.strip_prefix("TEqn: ")?.split("T min/max ").nth(1)?.split_whitespace().nth(1)?.parse::<f64>().ok()).fold(0.0, f64::max);
    // the absorbed power of the whole beam: the half domain holds half of it
    let (absorbed_j, vof) = ledger(&log);
    let absorbed_w = 2.0 * absorbed_j / t_end;
    let et = eagar_tsai(absorbed_w, speed);
    let (et_w, et_d_steady, et_l) = et.pool(T_MELT_BOUNDARY);
    // the reference pool after the same time on (the run's track may be shorter than the
    // steady pool needs: the truncated-history integral)
    let et_d = et.pool_after(T_MELT_BOUNDARY, t_end).depth;
    println!(
        "{NAME}: {power} W, {speed} m/s, absorption {absorption}, dx {:.1} um, cells {cells} ({nx} x {ny} x {nz}, half domain), \
         {steps} steps to {:.3e} s, wall {wall:.1} s; pool at {T_MELT_BOUNDARY} K: width {:.1} um, depth {:.1} um below z = 0 \
         (x = {:.0} um); surface {:.1} .. {:.1} um; max T {max_t:.0} K, max |u| {max_u:.2} m/s; absorbed {:.2} W of {power} W \
         ({:.3}), ledger VoF {vof:.2e} J; Eagar-Tsai at {:.2} W (k {:.2} W/(m K) at {:.0} K): steady width {:.1} um, depth {:.1} um, length {:.1} um; depth after the track's {:.3e} s {:.1} um",
        dx * 1e6,
        t_end,
        width * 1e6,
        depth * 1e6,
        (ix as f64 + 0.5) * dx * 1e6,
        dip * 1e6,
        hump * 1e6,
        absorbed_w,
        absorbed_w / power,
        absorbed_w,
        et.k,
        0.5 * (T0 + T_MELT_BOUNDARY),
        et_w * 1e6,
        et_d_steady * 1e6,
        et_l * 1e6,
        t_end,
        et_d * 1e6
    );
    let measured = MEASURED.iter().find(|m| (m.1 - power).abs() < 1e-9 && (m.2 - speed).abs() < 1e-9);
    let optics = if absorption == "rayTracing" {
        let set_or = |key: &str| if p.is_set(key) { format!("{}", p.num(key)) } else { "library".into() };
        format!(" rays={} n={} k={}", p.count("rays"), set_or("n"), set_or("k"))
    } else {
        String::new()
    };
    let tag = format!("{power}W {speed}m/s {absorption}{optics} dx={:.1}um cells={cells}", dx * 1e6);
    let fig = |metric: String, value: f64, reference: f64, tol: f64| Figure { name: NAME.into(), metric, value, reference, tolerance_pct: tol, wall };
    // the quick mesh is not the measured case: its width and depth are printed, not judged
    let (w_ref, d_ref) = match (measured, quick) {
        (Some(m), false) => (m.3, m.4),
        _ => (f64::NAN, f64::NAN),
    };
    let m_text = measured.map_or("no measurement".to_string(), |m| format!("measured {:.0} um, case {}", m.3 * 1e6, m.0));
    let md_text = measured.map_or("no measurement".to_string(), |m| format!("measured {:.0} um, case {}", m.4 * 1e6, m.0));

    // Why the pool is (not) a keyhole: the surface's peak temperature against the boiling
    // point, the recoil it gives against the capillary pressure of a beam-sized dent, the
    // evaporative loss against the peak absorbed flux (at the end of the track, beam on)
    let alpha = field.alpha.as_ref().expect("the case has alpha.metal");
    let t_surface = (0..cells).filter(|&c| alpha[c] > 0.05 && alpha[c] < 0.95).map(|c| field.t[c]).fold(0.0, f64::max);
    let t_metal = (0..cells).filter(|&c| alpha[c] >= 0.5).map(|c| field.t[c]).fold(0.0, f64::max);
    let p_recoil = 0.54 * p_sat(t_surface);
    let p_capillary = 2.0 * SIGMA_SURFACE / BEAM_RADIUS;
    let q_peak = absorbed_w / power * 2.0 * power / (std::f64::consts::PI * BEAM_RADIUS * BEAM_RADIUS);
    println!(
        "{NAME}: why: surface peak T {t_surface:.0} K (interface cells 0.05 < alpha < 0.95; metal cells {t_metal:.0} K) vs boiling {T_BOIL} K; \
         recoil 0.54 p_sat there {:.1} kPa ({:.2} p0) vs capillary 2 sigma / r_beam {:.1} kPa; evaporation loss there {:.3e} W/m^2 = {:.3} of the \
         peak absorbed flux {:.3e} W/m^2 (absorbed fraction {:.3} x 2P/(pi w^2), w {:.0} um); dent {:.1} um at the end of {:.3e} s of track",
        p_recoil * 1e-3,
        p_recoil / P_AMBIENT,
        p_capillary * 1e-3,
        q_evaporation(t_surface),
        q_evaporation(t_surface) / q_peak,
        q_peak,
        absorbed_w / power,
        BEAM_RADIUS * 1e6,
        -dip * 1e6,
        t_end
    );

    let dir = am_bench_picture::picture_dir();
    std::fs::create_dir_all(&dir).map_err(|e| Failure::output(&dir, e.to_string()))?;
    // the set optical keys name the picture too, so that a ray-count or n, k run does not
    // overwrite the default's
    let optics_name: String = ["rays", "n", "k"].iter().filter(|k| p.is_set(k)).map(|k| format!("_{k}{}", p.text(k))).collect();
    let png = dir.join(format!("cross_section_{power:.0}W_{speed}mps_{absorption}{optics_name}_dx{:.1}um{}.png", dx * 1e6, if quick { "_quick" } else { "" }));
    let section = am_bench_picture::Section {
        field: &field,
        melt_boundary: T_MELT_BOUNDARY,
        ix,
        width,
        depth,
        measured: measured.map(|m| (m.3, m.4)),
        title: format!(
            "IN625, {power} W, {speed} m/s, {absorption} (absorbed {:.3}), {:.1} um cells: 1563 K boundary black{}",
            absorbed_w / power,
            dx * 1e6,
            measured.map_or(String::new(), |m| format!(", AMB2018-02 case {} measured red", m.0))
        ),
    };
    am_bench_picture::draw(&section, &png).map_err(|e| Failure::output(&png, e.to_string()))?;
    println!("{NAME}: cross-section picture {}", png.display());
    Ok(vec![
        fig(format!("{tag} width_at_1563K(m; {m_text})"), width, w_ref, WIDTH_TOL_PCT),
        fig(format!("{tag} depth_below_original_surface(m; {md_text})"), depth, d_ref, DEPTH_TOL_PCT),
        fig(
            format!(
                "{tag} depth_exceeds_conduction_eagar_tsai(depth {:.1} um vs Eagar-Tsai {:.1} um at the same absorbed {:.2} W and time on, ratio {:.3}; 1 = deeper by more than {:.0} %)",
                depth * 1e6,
                et_d * 1e6,
                absorbed_w,
                depth / et_d,
                DEEPER_PCT
            ),
            if depth > et_d * (1.0 + DEEPER_PCT / 100.0) { 1.0 } else { 0.0 },
            1.0,
            0.0,
        ),
    ])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eagar_tsai_reference_of_case_b() {
        // 195 W x 0.33 on IN625's solid at 930.5 K: a conduction pool shallower than the
        // measured 91 um (issue 15 quotes about 51 um for Eagar-Tsai at case B)
        let (w, d, _) = eagar_tsai(0.33 * 195.0, 0.8).pool(T_MELT_BOUNDARY);
        assert!(d < 91e-6 && d > 20e-6, "depth {d}");
        assert!(w > d, "width {w} depth {d}");
    }

    #[test]
    fn saturation_pressure_and_evaporation_loss_of_the_library_data() {
        // p_sat is p0 at the boiling point; e-fold per Lv M / (R Tb^2) near it; the loss is
        // Lv times the HKL mass flux 0.82 sqrt(M / (2 pi R T)) p_sat (written out here)
        assert!((p_sat(T_BOIL) - P_AMBIENT).abs() < 1e-9 * P_AMBIENT);
        let t = 3675.0;
        let expect = P_AMBIENT * (LV * MOLAR_MASS * (t - T_BOIL) / (R_GAS * t * T_BOIL)).exp();
        assert!((p_sat(t) - expect).abs() < 1e-12 * expect, "{} vs {expect}", p_sat(t));
        let flux = 0.82 * (MOLAR_MASS / (2.0 * std::f64::consts::PI * R_GAS * t)).sqrt() * p_sat(t);
        assert!((q_evaporation(t) - LV * flux).abs() < 1e-9 * LV * flux);
        // at 3675 K (the surface run's hottest cell, docs/experiments.md) 6.9 p0, 2.07e9 W/m^2
        assert!((p_sat(t) / P_AMBIENT - 6.94).abs() < 0.01, "{}", p_sat(t) / P_AMBIENT);
        assert!((q_evaporation(t) - 2.074e9).abs() < 0.002e9, "{}", q_evaporation(t));
    }

    #[test]
    fn the_measured_cases_are_a_b_c() {
        // Lane et al. 2020 Table 4 (CBM): case B the 133/91 um
        let b = MEASURED.iter().find(|m| m.0 == "B").unwrap();
        assert_eq!((b.1, b.2, b.3, b.4), (195.0, 0.8, 133e-6, 91e-6));
        assert_eq!(MEASURED.len(), 3);
    }

    #[test]
    fn the_quick_track_is_long_enough_for_the_conduction_depth() {
        // the quick form's 0.35 mm at 0.8 m/s: Eagar-Tsai's depth after that time on is the
        // steady one within 1 % (the length is not: 393 um steady)
        let et = eagar_tsai(0.33 * 195.0, 0.8);
        let d = domain(true);
        let steady = et.pool(T_MELT_BOUNDARY).1;
        let after = et.pool_after(T_MELT_BOUNDARY, (d.x1 - d.x0) / 0.8).depth;
        println!("Eagar-Tsai depth steady {:.2} um, after the quick track {:.2} um", steady * 1e6, after * 1e6);
        assert!((after - steady).abs() < 0.01 * steady, "{after} vs {steady}");
    }

    /// Normal-incidence Fresnel absorptance of a metal of index n + i k from vacuum.
    fn absorptance(n: f64, k: f64) -> f64 {
        4.0 * n / ((n + 1.0) * (n + 1.0) + k * k)
    }

    /// n, k of the Drude free-electron model at wavelength `lambda`: eps = 1 - wp^2 tau^2 /
    /// (1 + w^2 tau^2) + i wp^2 tau / (w (1 + w^2 tau^2)), wp^2 = ne e^2 / (eps0 m),
    /// tau = m / (ne e^2 rho_el) (the DC conductivity 1/rho_el); n + i k = sqrt(eps).
    fn drude_nk(rho_el: f64, ne: f64, lambda: f64) -> (f64, f64) {
        let (e, m, eps0, c) = (1.602176634e-19, 9.1093837e-31, 8.8541878128e-12, 299792458.0);
        let w = 2.0 * std::f64::consts::PI * c / lambda;
        let wp2 = ne * e * e / (eps0 * m);
        let tau = m / (ne * e * e * rho_el);
        let d = 1.0 + w * w * tau * tau;
        let (e1, e2) = (1.0 - wp2 * tau * tau / d, wp2 * tau / (w * d));
        let modulus = (e1 * e1 + e2 * e2).sqrt();
        (((modulus + e1) / 2.0).sqrt(), ((modulus - e1) / 2.0).sqrt())
    }

    /// The first line of `key value;` inside the `name { ... }` block of a dictionary text.
    fn entry_of(text: &str, name: &str, key: &str) -> f64 {
        let block = text.split(&format!("\n{name}\n{{")).nth(1).unwrap_or_else(|| panic!("no block {name}"));
        let block = block.split("\n}").next().unwrap();
        block
            .lines()
            .map(|l| l.split("//").next().unwrap().trim())
            .find_map(|l| l.strip_prefix(key).filter(|r| r.starts_with(char::is_whitespace)).map(|r| r.trim().trim_end_matches(';').trim().parse::<f64>()))
            .unwrap_or_else(|| panic!("no {key} in {name}"))
            .expect("a number")
    }

    #[test]
    fn the_library_in625_optics_give_the_absorptance_of_their_source() {
        // IN625's n, k in of-solver/materials are Johnson & Christy's (1974) solid Ni,
        // linearly interpolated to 1.07 um from their 0.984 um (2.48 + 5.55i) and 1.088 um
        // (2.65 + 5.93i) points: normal absorptance 0.2207. Tolerance 0.002: the library
        // rounds n, k to 3 digits (dA about 5e-4), the interpolation in between is linear
        let lib = include_str!("../../../../../of-solver/materials/materialProperties");
        let (n, k) = (entry_of(lib, "IN625", "refractiveIndex"), entry_of(lib, "IN625", "extinctionCoefficient"));
        let t = (1.07 - 0.984) / (1.088 - 0.984);
        let (n_jc, k_jc) = (2.48 + t * (2.65 - 2.48), 5.55 + t * (5.93 - 5.55));
        assert!((absorptance(n_jc, k_jc) - 0.2207).abs() < 1e-4, "J&C at 1.07 um {}", absorptance(n_jc, k_jc));
        assert!((absorptance(n, k) - absorptance(n_jc, k_jc)).abs() < 0.002, "library n {n} k {k}: A {} vs J&C {}", absorptance(n, k), absorptance(n_jc, k_jc));
    }

    #[test]
    fn the_drude_estimate_of_in625_brackets_its_absorptance() {
        // docs/experiments.md "IN625's optical constants": the resistivity 1.29e-6 Ohm m that
        // page quotes for IN625 at room temperature (Special Metals datasheet; not re-read
        // here); one free electron per atom (8.474e28 m^-3: 8440 kg/m^3 over 59.98 g/mol) up
        // to many (the Hagen-Rubens regime w tau << 1)
        let atoms = 8440.0 / 0.05998 * 6.02214076e23;
        let (n1, k1) = drude_nk(1.29e-6, atoms, 1.07e-6);
        assert!((n1 - 3.337).abs() < 2e-3 && (k1 - 5.618).abs() < 2e-3, "n {n1} k {k1}");
        assert!((absorptance(n1, k1) - 0.265).abs() < 1e-3, "A {}", absorptance(n1, k1));
        // the w tau << 1 limit: eps ~ i / (w eps0 rho), n = k = sqrt(eps2 / 2), A 0.331; the
        // first-order Hagen-Rubens formula 2 sqrt(2 w eps0 rho) (0.401) overstates it at n ~ 5
        let (nh, kh) = drude_nk(1.29e-6, 1e3 * atoms, 1.07e-6);
        let w = 2.0 * std::f64::consts::PI * 299792458.0 / 1.07e-6;
        let eps2 = 1.0 / (w * 8.8541878128e-12 * 1.29e-6);
        assert!((nh - (eps2 / 2.0).sqrt()).abs() < 0.05 && (kh - (eps2 / 2.0).sqrt()).abs() < 0.1, "n {nh} k {kh}");
        assert!((absorptance(nh, kh) - 0.331).abs() < 1e-3, "A {}", absorptance(nh, kh));
        // more free electrons absorb more: the estimate lies in [0.265, 0.331], above Ni's 0.221
        let mut last = 0.0;
        for z in [1.0, 2.0, 3.0, 10.0, 1e3] {
            let (n, k) = drude_nk(1.29e-6, z * atoms, 1.07e-6);
            assert!(absorptance(n, k) > last);
            last = absorptance(n, k);
        }
    }
}
