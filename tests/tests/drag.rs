//! The mechanical coupling at melt-pool speeds (issue 10, item 5): the particles'
//! displacement per exchange (docs/coupling.md, "Displacement per exchange"). The implicit
//! drag's DEM side is tested against the analytic exponential in
//! liggghts-bridge/tests/spawned.rs; its reduction to the explicit load by ib-rest and
//! ib-sphere-accel (tests/tests/ib.rs).

use slm_tests::*;
use std::collections::HashMap;

/// One row of particles.csv: (step, id) -> centre.
fn centres(case: &std::path::Path) -> HashMap<(i64, i64), [f64; 3]> {
    let s = std::fs::read_to_string(case.join("particles.csv")).unwrap();
    let mut m = HashMap::new();
    for l in s.lines().skip(1) {
        let w: Vec<&str> = l.split(',').collect();
        let step: i64 = w[0].parse().unwrap();
        let id: i64 = w[2].parse().unwrap();
        let x = [w[3].parse().unwrap(), w[4].parse().unwrap(), w[5].parse().unwrap()];
        m.insert((step, id), x);
    }
    m
}

#[test]
fn the_largest_displacement_per_exchange_is_reported_in_cells() {
    // The main job's first 6 coupling steps (before the first melt event, so every particle
    // is painted in every step): slmFoam's figure per step against the same figure from
    // the driver's particle tracks, |x_k - x_(k-1)| over the 12.5 um cells of the uniform
    // mesh (the DEM's periodic x-y wraps taken the short way across the 500 x 250 um box).
    let (_d, case) = scratch_case("singleTrack");
    let o = run(&["powder", case.to_str().unwrap(), "-q"]);
    assert!(o.status.success(), "powder failed:\n{}", text(&o));
    set_entry(&case.join("CFD/system/controlDict"), "endTime", "6e-5");
    set_entry(&case.join("CFD/system/controlDict"), "writeInterval", "6e-5");
    let o = run(&["run", case.to_str().unwrap(), "--quiet"]);
    assert!(o.status.success(), "run failed:\n{}", text(&o));
    let s = summary(&case);
    let steps = s["steps"].as_array().unwrap();
    assert_eq!(steps.len(), 6);
    let x = centres(&case);
    let (h, span) = (12.5e-6, [500e-6, 250e-6, 250e-6]);
    let mut largest = 0.0_f64;
    for (k, st) in steps.iter().enumerate() {
        let reported = st["max_displacement_cells"].as_f64().expect("max_displacement_cells in the step record");
        let mut want = 0.0_f64;
        if k > 0 {
            for ((step, id), now) in &x {
                if *step != k as i64 {
                    continue;
                }
                let Some(before) = x.get(&(k as i64 - 1, *id)) else { continue };
                let mut d2 = 0.0;
                for c in 0..3 {
                    let mut d = now[c] - before[c];
                    if d.abs() > 0.5 * span[c] {
                        d -= d.signum() * span[c];
                    }
                    d2 += d * d;
                }
                want = want.max(d2.sqrt() / h);
            }
        }
        // the same doubles on both sides (particles.csv prints them round-trip exact): only
        // the cube root of the cell volume differs, by round-off
        assert!((reported - want).abs() <= 1e-9 + 1e-6 * want, "step {k}: slmFoam {reported} cells, tracks {want} cells");
        largest = largest.max(want);
    }
    let total = s["scene"]["max_displacement_cells"].as_f64().expect("scene.max_displacement_cells");
    assert!((total - largest).abs() <= 1e-9 + 1e-6 * largest, "summary {total}, steps {largest}");
    assert!(largest > 0.0, "nothing moved in 6 steps");
}
