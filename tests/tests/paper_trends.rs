//! Issue 12, test (b): `slm-couple validate paper-power-trend --quick`: the paper's single
//! track (tutorials/paper/singleTrack on 16 um cells, its 0.2 mm track on a 0.4 x 0.32 mm bed,
//! 367 us of cooling after the beam, slmFoam on one rank) at 150 and 300 W; track width,
//! remelt depth and track height each grow with power (a strict comparison of the track
//! metrics in summary.json). Test (c): `validate paper-hatch-trend --quick` (multiTrack at
//! 175 and 105 um hatch, 16 um cells, 280 us of cooling): the gaps' length and the sticking
//! particles no larger at 105 um. Each figure is asserted on its own line so a failure lists
//! every figure that is out, with both values.
//! Both are `--ignored` (not in the default suite): their wall times on the shared machine
//! are in docs/paper-studies.md, tens of minutes per pair, above the suite's budget of a few
//! minutes (the hatch pair passed on 2026-12-16 in 1,565 s of wall at load 11-13; the power
//! pair fails its height figure). Run them with
//! `cargo test --release -p slm-tests --test paper_trends -- --ignored --test-threads=1`.

use slm_tests::*;

fn figures_pass(name: &str, figures: &[&str]) {
    let o = run(&["validate", name, "--quick"]);
    let t = text(&o);
    let lines: Vec<String> = String::from_utf8_lossy(&o.stdout).lines().filter(|l| l.starts_with(&format!("{name} "))).map(String::from).collect();
    let mut out = Vec::new();
    for f in figures {
        match lines.iter().find(|l| l.contains(&format!(" {f}("))) {
            None => out.push(format!("{f}: no figure line")),
            Some(l) if !l.ends_with(" PASS") => out.push(l.clone()),
            Some(_) => {}
        }
    }
    assert!(out.is_empty(), "{name} --quick: {} of {} figures out:\n{}\n\nfull output:\n{t}", out.len(), figures.len(), out.join("\n"));
    assert!(o.status.success(), "every figure passed but validate failed:\n{t}");
    assert!(t.contains(&format!("{name}: paper: Yu & Zhao")), "the paper's statement is missing:\n{t}");
}

#[test]
#[ignore]
fn paper_power_trend_quick_width_depth_height_grow_with_power() {
    figures_pass("paper-power-trend", &["track_width_grows", "remelt_depth_grows", "track_height_grows"]);
}

#[test]
#[ignore]
fn paper_hatch_trend_quick_gaps_and_sticking_no_larger_at_75_percent() {
    figures_pass("paper-hatch-trend", &["discontinuity_length_no_larger", "sticking_particles_no_larger"]);
}
