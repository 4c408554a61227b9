//! Issue 14, item 4: the 300 W keyhole under `auto` against every term on, compared as the
//! means of small ensembles instead of one run each.
//!
//! Why: in the keyhole the pool's width at the end is a local extreme of an unsteady surface.
//! A change of the laser power by one part in 1e9, which no physics can see, changes the step
//! sequence and moves the width by about 1 % (docs/physics-auto.md). One run per plan then
//! compares two noise samples. Each member here is the same scene with the power times
//! (1 + k 1e-9), k = 0..N-1, under each plan; the means are compared against the 2 %,
//! and each ensemble's spread is printed beside them so that the reader sees the noise.
//!
//! Ignored (2 x N runs of about 25 s each on a quiet machine):
//! `cargo test --release -p slm-tests --test keyhole_noise -- --ignored --nocapture`

use slm_tests::*;
use std::path::{Path, PathBuf};

const MEMBERS: usize = 4;

fn keyhole_case(dir: &Path, name: &str, physics: &str, power: &str) -> PathBuf {
    let root = coupled_bare_plate(dir, name);
    let cfd = root.join("CFD");
    let s = cfd.join("constant/slmProperties");
    set_entry(&s, "physics", physics);
    // foamDictionary writes a scalar back at 6 digits, which would undo a 1e-9 change: set a
    // word and put the number in as text
    set_entry(&s, "laser/power", "POWER_OF_THIS_MEMBER");
    for (k, v) in [("Lv", "4.7e6"), ("molarMass", "0.0446"), ("Tboil", "3133"), ("p0", "101325")] {
        set_entry(&s, &format!("flow/{k}"), v);
    }
    // after the last foamDictionary call on this file (each rewrites it whole)
    let text = std::fs::read_to_string(&s).unwrap().replace("POWER_OF_THIS_MEMBER", power);
    std::fs::write(&s, text).unwrap();
    let c = cfd.join("system/controlDict");
    set_entry(&c, "endTime", "2e-4");
    // equal write times in every member: they shape the step sequence (docs/physics-auto.md)
    set_entry(&c, "writeInterval", "2e-4");
    root
}

/// (name, value) of the figures compared, from one run's summary.json.
fn figures(root: &Path) -> Vec<(&'static str, f64)> {
    let s = summary(root);
    let pool = s["scene"]["melt_pool"].as_array().expect("summary.json has no melt_pool");
    let p = |i: usize| pool[i].as_f64().unwrap();
    let f = |k: &str| s["scene"][k].as_f64().unwrap();
    vec![
        ("pool_length", p(0)),
        ("pool_width", p(1)),
        ("pool_depth", p(2)),
        ("max_metal_speed", f("max_metal_speed")),
        ("peak_metal_temperature", f("peak_metal_temperature")),
        ("laser_energy_absorbed_j", f("laser_energy_absorbed_j")),
    ]
}

fn mean_std(x: &[f64]) -> (f64, f64) {
    let n = x.len() as f64;
    let m = x.iter().sum::<f64>() / n;
    let v = x.iter().map(|a| (a - m).powi(2)).sum::<f64>() / (n - 1.0);
    (m, v.sqrt())
}

#[test]
#[ignore]
fn keyhole_auto_and_all_on_agree_as_ensemble_means() {
    let d = tempfile::Builder::new().prefix("slm-test-").tempdir().unwrap();
    let plans = [
        ("auto", "{ auto yes; }"),
        (
            "allOn",
            "{ energy on; laser on; attenuation off; latentHeat on; convection on; radiation on; evaporation on; flow on; buoyancy on; surfaceTension on; marangoni on; recoil on; darcy on; }",
        ),
    ];
    let mut runs: Vec<Vec<Vec<(&str, f64)>>> = vec![];
    for (name, physics) in plans {
        let mut members = vec![];
        for k in 0..MEMBERS {
            let power = format!("{:.10}", 300.0 * (1.0 + k as f64 * 1e-9));
            let root = keyhole_case(d.path(), &format!("{name}{k}"), physics, &power);
            let o = run(&["run", root.to_str().unwrap()]);
            assert!(o.status.success(), "{name} member {k}:\n{}", text(&o));
            let f = figures(&root);
            eprintln!("keyhole {name} k={k} power {power} W: {f:?}");
            members.push(f);
        }
        runs.push(members);
    }
    let mut worst = (0.0f64, "");
    for (i, (figure, _)) in runs[0][0].iter().enumerate() {
        let col = |p: usize| runs[p].iter().map(|m| m[i].1).collect::<Vec<f64>>();
        let ((ma, sa), (mb, sb)) = (mean_std(&col(0)), mean_std(&col(1)));
        let diff = ma / mb - 1.0;
        // the standard error of the difference of the means, relative to all-on's mean
        let se = ((sa * sa + sb * sb) / MEMBERS as f64).sqrt() / mb.abs();
        eprintln!(
            "keyhole {figure}: auto mean {ma:.6e} (std {:.2} %), all on {mb:.6e} (std {:.2} %), auto - all on {:+.2} % (standard error {:.2} %)",
            100.0 * sa / ma.abs(),
            100.0 * sb / mb.abs(),
            100.0 * diff,
            100.0 * se
        );
        if diff.abs() > worst.0 {
            worst = (diff.abs(), figure);
        }
    }
    assert!(worst.0 < 0.02, "{}: ensemble means {:.2} % apart (issue 14: 2 %)", worst.1, 100.0 * worst.0);
}
