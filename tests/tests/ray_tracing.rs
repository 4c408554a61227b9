//! The `rayTracing` absorption model on scenes with known answers (issue 15, test a):
//! tutorials/validation/rayTracing, one step of slmFoam with a real mesh and alpha'.
//! - a flat plate at normal incidence absorbs the Fresnel value of the n, k given;
//! - a 60 deg V-groove, where every ray meets the walls at 60, 0 and 60 deg and leaves,
//!   absorbs 1 - R(60)^2 R(0) (docs/absorption.md "Ray tracing"), within 2 %;
//! - the rays' power closes: emitted = absorbed + reflected out + transmitted + dropped;
//! - 1 and 2 CFD ranks (cut at the groove's apex, so every ray crosses it) agree;
//! - bad input names the file and the entry.
//! The Fresnel law here is the real form of Born & Wolf (Principles of Optics, 7th ed.,
//! sec. 14.2), written apart from the solver's complex one.

use slm_tests::*;
use std::path::{Path, PathBuf};
use std::process::Command;

const N: f64 = 3.0; // the case's test values (Allpre)
const K: f64 = 4.0;

/// Unpolarised Fresnel reflectance of n + i k at incidence theta (from index 1).
fn reflectance(n: f64, k: f64, theta: f64) -> f64 {
    let (s, c) = theta.sin_cos();
    let p = n * n - k * k - s * s;
    let q = (p * p + 4.0 * n * n * k * k).sqrt();
    let a = ((q + p) / 2.0).sqrt();
    let b2 = (q - p) / 2.0;
    let rs = ((a - c).powi(2) + b2) / ((a + c).powi(2) + b2);
    let st = if c > 0.0 { s * s / c } else { f64::INFINITY };
    let rp = rs * ((a - st).powi(2) + b2) / ((a + st).powi(2) + b2);
    0.5 * (rs + rp)
}

struct Rays {
    emitted: f64,
    absorbed: f64,
    reflected_out: f64,
    transmitted: f64,
    dropped: f64,
    ledger_absorbed: f64,
    max_hits: f64,
}

fn number_after(line: &str, key: &str) -> f64 {
    let i = line.find(key).unwrap_or_else(|| panic!("no '{key}' in: {line}")) + key.len();
    line[i..].split_whitespace().next().unwrap().parse().unwrap()
}

fn rays_of(log: &str) -> Rays {
    let l = log.lines().filter(|l| l.starts_with("Ray tracing: emitted")).last().unwrap_or_else(|| panic!("no ray-tracing line:\n{log}"));
    let e = log.lines().filter(|l| l.starts_with("Energy ledger: step power absorbed")).last().unwrap_or_else(|| panic!("no ledger line:\n{log}"));
    Rays {
        emitted: number_after(l, "emitted "),
        absorbed: number_after(l, " absorbed "),
        reflected_out: number_after(l, "reflected-out "),
        transmitted: number_after(l, "transmitted "),
        dropped: number_after(l, "dropped "),
        ledger_absorbed: number_after(e, "absorbed "),
        max_hits: number_after(l, "max hits "),
    }
}

/// The case meshed for `shape` on `np` ranks with `edit`; slmFoam's output and success.
fn scene(shape: &str, np: u32, edit: impl Fn(&Path)) -> (tempfile::TempDir, PathBuf, String, bool) {
    let (d, case) = scratch_case("validation/rayTracing");
    // Allpre takes the library's from the repository; the scratch copy is elsewhere
    std::fs::copy(repo().join("of-solver/materials/materialProperties"), case.join("constant/materialProperties")).unwrap();
    let np_s = np.to_string();
    let mut args = vec!["./Allpre"];
    if np > 1 {
        args.extend(["-np", np_s.as_str()]);
    }
    args.push(shape);
    let o = foam_in(&case, Path::new("sh"), &args);
    assert!(o.status.success(), "Allpre: {}", text(&o));
    edit(&case);
    let o = if np > 1 {
        let mut c = Command::new("mpirun");
        foam_env(&mut c).current_dir(&case).env("PWD", &case).args(["-np", &np_s, "--oversubscribe"]).arg(slm_foam()).arg("-parallel");
        c.output().unwrap()
    } else {
        foam_in(&case, &slm_foam(), &[])
    };
    let ok = o.status.success();
    (d, case, text(&o), ok)
}

fn closes(r: &Rays) {
    let sum = r.absorbed + r.reflected_out + r.transmitted + r.dropped;
    assert!((sum - r.emitted).abs() <= 1e-12 * r.emitted, "rays do not close: emitted {} vs absorbed + reflected + transmitted + dropped {}", r.emitted, sum);
    // what the rays absorbed is what the energy equation got
    assert!((r.ledger_absorbed - r.absorbed).abs() <= 1e-6 * r.absorbed, "ledger absorbed {} vs rays {}", r.ledger_absorbed, r.absorbed);
}

#[test]
fn a_flat_plate_at_normal_incidence_absorbs_the_fresnel_value() {
    let (_d, _c, log, ok) = scene("plate", 1, |_| {});
    assert!(ok, "{log}");
    let r = rays_of(&log);
    let expected = 1.0 - reflectance(N, K, 0.0);
    let got = r.absorbed / r.emitted;
    println!("plate: absorbed/emitted {got} (Fresnel {expected}); emitted {} W", r.emitted);
    assert!((got - expected).abs() < 1e-3, "plate absorbs {got}, Fresnel {expected}");
    assert_eq!(r.transmitted, 0.0);
    assert_eq!(r.max_hits, 1.0, "a flat plate reflects every ray once");
    closes(&r);
}

#[test]
fn a_60_degree_groove_absorbs_what_three_reflections_predict_on_one_and_two_ranks() {
    let (_d, _c, log, ok) = scene("groove", 1, |_| {});
    assert!(ok, "{log}");
    let r = rays_of(&log);
    let r0 = reflectance(N, K, 0.0);
    let r60 = reflectance(N, K, 60f64.to_radians());
    let expected = 1.0 - r60 * r60 * r0;
    let got = r.absorbed / r.emitted;
    println!("groove: absorbed/emitted {got} (1 - R60^2 R0 = {expected}; flat {}); max hits {}", 1.0 - r0, r.max_hits);
    assert!((got / expected - 1.0).abs() < 0.02, "groove absorbs {got}, three reflections predict {expected}");
    assert!(got > 1.0 - r0 + 0.3, "the groove must absorb far more than the plate");
    closes(&r);

    // rays cross the processor boundary at the apex between the walls
    let (_d2, _c2, log2, ok2) = scene("groove", 2, |_| {});
    assert!(ok2, "{log2}");
    let r2 = rays_of(&log2);
    println!("groove on 2 ranks: absorbed {} W vs {} W serial; ledger {} W", r2.absorbed, r.absorbed, r2.ledger_absorbed);
    assert!((r2.absorbed - r.absorbed).abs() <= 1e-12 * r.absorbed, "2 ranks {} vs 1 rank {}", r2.absorbed, r.absorbed);
    assert!((r2.ledger_absorbed - r.ledger_absorbed).abs() <= 1e-9 * r.ledger_absorbed);
    closes(&r2);
}

fn assert_refused(log: &str, ok: bool, file: &str, entry: &str, expected: &str) {
    assert!(!ok, "slmFoam accepted the input:\n{log}");
    assert!(log.contains(file), "the file {file} is not named:\n{log}");
    assert!(log.contains(&format!("'{entry}'")), "the entry {entry} is not named:\n{log}");
    assert!(log.contains(expected), "what was expected ({expected}) is not said:\n{log}");
}

fn one_step_refused(edit: impl Fn(&Path)) -> (String, bool) {
    let (_d, _c, log, ok) = scene("plate", 1, edit);
    (log, ok)
}

#[test]
fn bad_ray_input_names_the_file_and_the_entry() {
    let sp = |c: &Path| c.join("constant/slmProperties");
    let (log, ok) = one_step_refused(|c| set_entry(&sp(c), "laser/rays", "0"));
    assert_refused(&log, ok, "slmProperties", "rays", ">= 1");
    let (log, ok) = one_step_refused(|c| set_entry(&sp(c), "laser/minPowerFraction", "1"));
    assert_refused(&log, ok, "slmProperties", "minPowerFraction", "(0, 1)");
    let (log, ok) = one_step_refused(|c| {
        let m = c.join("constant/materialProperties");
        let s = std::fs::read_to_string(&m).unwrap();
        let s: String = s
            .lines()
            .filter(|l| !l.trim_start().starts_with("refractiveIndex") && !l.trim_start().starts_with("extinctionCoefficient"))
            .map(|l| format!("{l}\n"))
            .collect();
        std::fs::write(&m, s).unwrap();
    });
    assert_refused(&log, ok, "materialProperties", "refractiveIndex", "Ti6Al4V");
    // n without k: a typing error, not a choice
    let (log, ok) = one_step_refused(|c| {
        let m = c.join("constant/materialProperties");
        let s = std::fs::read_to_string(&m).unwrap();
        let s: String = s.lines().filter(|l| !l.trim_start().starts_with("extinctionCoefficient")).map(|l| format!("{l}\n")).collect();
        std::fs::write(&m, s).unwrap();
    });
    assert_refused(&log, ok, "materialProperties", "extinctionCoefficient", "go together");
    // the Fresnel law decides what is absorbed: an absorptivity would be ignored, so it is refused
    let (log, ok) = one_step_refused(|c| set_entry(&sp(c), "laser/absorptivity", "0.3"));
    assert_refused(&log, ok, "slmProperties", "absorptivity", "rayTracing");
}
