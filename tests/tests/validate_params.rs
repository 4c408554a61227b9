//! Validations on the user's own parameters (issue 13, items 2-3): `slm-couple validate
//! NAME --set KEY=VALUE` recomputes the reference and sizes the case from the parameters;
//! `--params` lists the keys; bad keys and values are exit 2 before anything runs.

use slm_tests::*;

/// The figure lines of a validate run (NAME metric value=... reference=... PASS/FAIL).
fn figures<'a>(name: &str, t: &'a str) -> Vec<&'a str> {
    t.lines().filter(|l| l.starts_with(&format!("{name} ")) && l.contains(" value=")).collect()
}

/// The number after `key` (up to the next space) in a line.
fn after(line: &str, key: &str) -> f64 {
    let i = line.find(key).unwrap_or_else(|| panic!("no '{key}' in '{line}'")) + key.len();
    line[i..].split_whitespace().next().unwrap().trim_end_matches([',', '%']).parse().unwrap_or_else(|_| panic!("'{key}' in '{line}'"))
}

fn validate(args: &[&str]) -> (std::process::Output, String) {
    let mut a = vec!["validate"];
    a.extend_from_slice(args);
    let o = run(&a);
    let t = text(&o);
    (o, t)
}

/// (b) Eagar-Tsai at 300 W and 1.2 m/s, quick size (10 and 20 um cells): the reference is
/// the one of validation-targets.md's table (131 / 54 um, its own numerical integration,
/// to its 1 um), the track is longer than today's fixed 0.45 mm (which left the pool's
/// length 12 % short at this power) and longer than the pool, and every figure is within
/// its 5 %.
#[test]
fn eagar_tsai_at_300_w_and_1_2_m_s() {
    let (o, t) = validate(&["eagar-tsai", "--quick", "--set", "power=300", "--set", "speed=1.2"]);
    assert!(o.status.success(), "{t}");
    let r = t.lines().find(|l| l.starts_with("eagar-tsai reference")).unwrap_or_else(|| panic!("no reference line:\n{t}"));
    let (w, d, l) = (after(r, "width "), after(r, "depth "), after(r, "length "));
    assert!((w - 131.0).abs() < 1.0 && (d - 54.0).abs() < 1.0, "reference {w} x {d} um, table 131 x 54 um:\n{t}");
    let dom = t.lines().find(|l| l.starts_with("eagar-tsai domain")).unwrap_or_else(|| panic!("no domain line:\n{t}"));
    let track = after(dom, "track ") * 1e3;
    assert!(track > 450.0 && track > l, "track {track} um, pool {l} um:\n{t}");
    let f = figures("eagar-tsai", &t);
    assert_eq!(f.len(), 4, "{t}");
    for line in f {
        assert!(line.ends_with(" PASS"), "{line}\n{t}");
        assert!(line.contains("power=300 speed=1.2") || line.contains("error_falls"), "{line}");
    }
    // the accuracy-cost table: both meshes
    assert!(t.contains("eagar-tsai accuracy-cost table:") && t.contains("| dx 20.00 um |") && t.contains("| dx 10.00 um |"), "{t}");
}

/// erf by its Taylor series (|x| < 3 here), independent of the driver's.
fn erf(x: f64) -> f64 {
    let (mut term, mut sum) = (x, x);
    for n in 1..200 {
        term *= -x * x / n as f64;
        sum += term / (2 * n + 1) as f64;
    }
    2.0 / std::f64::consts::PI.sqrt() * sum
}

/// (c) Stefan with a second material: gallium as in Brent, Voller & Reid (1988, Numer.
/// Heat Transfer 13, 297, Table 1; the gallium-melting benchmark of Gau & Viskanta 1986):
/// k 32 W/(m K), c 381.5 J/(kg K), rho 6093 kg/m^3, L 80,160 J/kg, T_m 302.78 K, here with
/// the wall 10 K above it for 600 s (20 times the target set's diffusivity, a quarter of its
/// Stefan number). The reference is recomputed here (lambda by bisection) and the front
/// must be within 3 %.
#[test]
fn stefan_with_gallium() {
    let (k, c, rho, l, tm, tw, time) = (32.0, 381.5, 6093.0, 80160.0, 302.78, 312.78, 600.0);
    let (o, t) = validate(&[
        "stefan",
        "--quick",
        "--set",
        "k=32",
        "--set",
        "c=381.5",
        "--set",
        "rho=6093",
        "--set",
        "L=80160",
        "--set",
        "Tm=302.78",
        "--set",
        "Tw=312.78",
        "--set",
        "time=600",
    ]);
    assert!(o.status.success(), "{t}");
    let st: f64 = c * (tw - tm) / l;
    let (mut lo, mut hi) = (0.0, 3.0);
    for _ in 0..100 {
        let m: f64 = 0.5 * (lo + hi);
        if m * (m * m).exp() * erf(m) > st / std::f64::consts::PI.sqrt() {
            hi = m;
        } else {
            lo = m;
        }
    }
    let s_ref = 2.0 * lo * (k / (rho * c) * time).sqrt();
    let f = figures("stefan", &t);
    assert_eq!(f.len(), 1, "{t}");
    let reference = after(f[0], "reference=");
    assert!((reference - s_ref).abs() < 1e-6 * s_ref, "reference {reference} m, computed here {s_ref} m: {}", f[0]);
    assert!(f[0].ends_with(" PASS"), "{}", f[0]);
    assert!(after(f[0], "error=").is_finite());
}

/// (d) settling-sphere --quick: the added-mass start of ten Cate's sphere in E1's density
/// (water's viscosity, 4 D box, D/dx 10), within 10 % of (rho_p - rho_f) g / (rho_p +
/// rho_f / 2).
#[test]
fn settling_sphere_quick() {
    let (o, t) = validate(&["settling-sphere", "--quick"]);
    assert!(o.status.success(), "{t}");
    let f = figures("settling-sphere", &t);
    assert_eq!(f.len(), 1, "{t}");
    assert!(f[0].ends_with(" PASS"), "{}", f[0]);
    let a0 = (1120.0 - 970.0) * 9.81 / (1120.0 + 0.5 * 970.0);
    assert!((after(f[0], "reference=") - a0).abs() < 1e-6 * a0, "{}", f[0]);
}

/// In E1's own viscosity the history force is larger than the added-mass force after 3 ms:
/// the start has no reference, the figure says reference=none and the run does not fail
/// (a coarse, short run: D/dx 5, 12 coupling steps).
#[test]
fn settling_sphere_without_a_reference() {
    let (o, t) = validate(&["settling-sphere", "--quick", "--set", "mu_f=0.373", "--set", "dpd=5", "--set", "end=3e-3"]);
    assert!(o.status.success(), "{t}");
    let f = figures("settling-sphere", &t);
    assert_eq!(f.len(), 1, "{t}");
    assert!(f[0].contains("reference=none") && f[0].ends_with("NO-REFERENCE"), "{}", f[0]);
    assert!(t.contains("no reference: the history force"), "{t}");
}

/// (d, long form) E1 at D/dx 8 on the graded mesh in the full ten Cate box to 1 s: u_max
/// within 10 % of the experiment's 0.0360 m/s. Measured in docs/validate-params.md.
#[test]
#[ignore = "long form: 6.5 min on a quiet 2-core machine, 30 min loaded (docs/validate-params.md); run with --ignored"]
fn settling_sphere_e1_at_8_cells_per_diameter() {
    let (o, t) = validate(&["settling-sphere", "--set", "case=E1", "--set", "dpd=8"]);
    assert!(o.status.success(), "{t}");
    let f = figures("settling-sphere", &t);
    assert_eq!(f.len(), 1, "{t}");
    assert!((after(f[0], "reference=") - 0.036).abs() < 1e-9, "{}", f[0]);
    assert!(f[0].ends_with(" PASS"), "{}", f[0]);
}

/// --params lists every key with its default and unit; --list marks the validations that
/// take parameters.
/// Item 2 for the 3D drops: static-drop-3d --quick with another drop fluid and mesh (sigma
/// 0.8 N/m, rho 7000 kg/m^3, nu 2e-6 m^2/s: the 2D drop's second set, at R/dx 10, 8,000
/// cells): the reference is Laplace's 2 sigma / R of these parameters (R 0.3 mm: 5333 Pa,
/// not the default 10,000 Pa), the mesh is the one R/dx asks for, and every figure passes
/// (the jump within its 5 %).
#[test]
fn static_drop_3d_with_another_fluid() {
    let (o, t) = validate(&["static-drop-3d", "--quick", "--set", "R/dx=10", "--set", "sigma=0.8", "--set", "rho_d=7000", "--set", "nu_d=2e-6"]);
    assert!(o.status.success(), "{t}");
    let f = figures("static-drop-3d", &t);
    let jump = f.iter().find(|l| l.contains("pressure_jump")).unwrap_or_else(|| panic!("no pressure_jump figure:\n{t}"));
    let reference = after(jump, "reference=");
    assert!((reference - 2.0 * 0.8 / 0.3e-3).abs() < 1e-6 * reference, "reference {reference} Pa, 2 sigma / R = 5333.3 Pa:\n{t}");
    assert!((after(jump, "value=") - reference).abs() < 0.05 * reference, "{jump}");
    assert!(jump.contains("R/dx 10.0") && jump.contains("8000 cells"), "{jump}");
    for line in &f {
        assert!(line.ends_with(" PASS"), "{line}\n{t}");
    }
    assert!(jump.contains("R/dx=10 sigma=0.8 rho_d=7000 nu_d=2e-6"), "{jump}");
}

#[test]
fn params_lists_keys_defaults_units() {
    let (o, t) = validate(&[
        "eagar-tsai",
        "stefan",
        "settling-sphere",
        "static-drop",
        "oscillating-drop",
        "static-drop-3d",
        "oscillating-drop-3d",
        "melt-wets-particle",
        "energy",
        "--params",
    ]);
    assert!(o.status.success(), "{t}");
    for (key, default, unit) in [
        ("power", "200", "W"),
        ("speed", "0.8", "m/s"),
        ("absorptivity", "0.35", "1"),
        ("Tm", "1878", "K"),
        ("dx", "5e-6 (quick 10e-6)", "m"),
        ("L", "179e3", "J/kg"),
        ("cells", "400 (quick 160)", "1"),
        ("case", "E1", ""),
        ("dpd", "8 (quick 10)", "1"),
        ("R/dx", "12", "1"),
        ("R/dx", "38.4 (quick 19.2)", "1"),
        ("nu_d", "1e-5", "m^2/s"),
        ("R/dx", "8 (quick 12)", "1"),
        ("contactAngle", "60", "deg"),
        ("averageFrom", "1e-4 (quick 1.5e-5)", "s"),
    ] {
        assert!(
            t.lines().any(|l| {
                let w: Vec<&str> = l.split_whitespace().collect();
                w.first() == Some(&key) && l.contains(default) && (unit.is_empty() || w.contains(&unit))
            }),
            "no line for {key} = {default} {unit}:\n{t}"
        );
    }
    assert!(t.contains("energy: takes no parameters"), "{t}");
    let (o, l) = validate(&["--list"]);
    assert!(o.status.success());
    assert!(l.lines().any(|x| x.starts_with("settling-sphere") && x.contains("takes --set")), "{l}");
}

/// Bad input: exit 2 before anything runs, naming the key and what was expected.
#[test]
fn bad_keys_and_values() {
    for (args, want) in [
        (vec!["eagar-tsai", "--set", "powr=300"], vec!["'powr'", "unknown key", "power, speed, absorptivity, sigma, rho, c, k, T0, Tm, dx"]),
        (vec!["eagar-tsai", "--set", "power=lots"], vec!["'power'", "expected a number > 0", "'lots'"]),
        (vec!["eagar-tsai", "--set", "absorptivity=1.4"], vec!["'absorptivity'", "(0, 1]"]),
        (vec!["stefan", "--set", "cells=10.5"], vec!["'cells'", "whole number"]),
        (vec!["stefan", "--set", "Tw=290"], vec!["'Tw'", "above the melting temperature"]),
        (vec!["settling-sphere", "--set", "case=E7"], vec!["'case'", "one of E1, E2, E3, E4"]),
        (vec!["settling-sphere", "--set", "mesh=fine"], vec!["'mesh'", "one of uniform, graded"]),
        (vec!["static-drop", "--set", "sigma"], vec!["KEY=VALUE"]),
        (vec!["static-drop-3d", "--set", "R/dx=3"], vec!["'R/dx'", "at least 8"]),
        (vec!["oscillating-drop-3d", "--set", "mu_d=1"], vec!["'mu_d'", "R/dx, sigma, rho_d, rho_o, nu_d, nu_o"]),
        (vec!["eagar-tsai", "--set", "power=1"], vec!["'power'", "no melt pool"]),
        (vec!["energy", "--set", "power=1"], vec!["energy takes no parameters", "eagar-tsai"]),
        (vec!["eagar-tsai", "stefan", "--set", "k=1"], vec!["exactly one validation"]),
        (vec!["am-bench-in625", "--quick", "--set", "rays=0"], vec!["'rays'", "whole number"]),
        (vec!["am-bench-in625", "--quick", "--set", "n=3"], vec!["'n'", "rayTracing only, not surface"]),
        (vec!["melt-wets-particle", "--set", "contactAngle=200"], vec!["'contactAngle'", "(0, 180)"]),
        (vec!["wall-contact-angle", "--quick", "--set", "averageFrom=1e-3"], vec!["'averageFrom'", "before end"]),
    ] {
        let t0 = std::time::Instant::now();
        let (o, t) = validate(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}:\n{t}");
        for w in want {
            assert!(t.contains(w), "{args:?}: no '{w}' in:\n{t}");
        }
        // nothing ran: no figure lines, and no time for a run (the Eagar-Tsai reference
        // takes seconds; a run takes tens)
        assert!(!t.contains(" value="), "{t}");
        assert!(t0.elapsed().as_secs_f64() < 60.0, "{args:?} took {:?}", t0.elapsed());
    }
}
