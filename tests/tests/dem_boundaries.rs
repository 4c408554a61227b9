//! The DEM and the CFD agree at the boundaries, and the DEM's contact stiffness is checked,
//! before anything is spawned (issue 10 item 5; driver/src/dem_scene.rs, docs/dem.md).
//! The main job (tutorials/singleTrack) has side walls at the CFD mesh's x-y bounds and a
//! 1 GPa modulus checked at couplingProperties contactSpeed 0.5 m/s.

use slm_tests::*;
use std::path::Path;

/// Refused with exit 2 and every needle in the message, the case unchanged, nothing spawned.
fn expect_bad(case: &Path, needles: &[&str]) -> String {
    let before = snapshot(case);
    let o = run(&["run", case.to_str().unwrap(), "--quiet"]);
    let t = text(&o);
    assert_eq!(o.status.code(), Some(2), "expected exit code 2 (bad input), got {:?}:\n{t}", o.status.code());
    for n in needles {
        assert!(t.contains(n), "error message lacks '{n}':\n{t}");
    }
    assert_eq!(before, snapshot(case), "the case was changed by a run that was refused");
    assert!(!case.join("log.slmFoam").exists());
    t
}

/// The main job with a stand-in bed file (Case::load checks that the bed exists, before
/// these checks) and, for a case these checks accept, a mistyped number that slmFoam
/// -checkCase refuses after them: a refusal that names it shows these checks passed.
fn main_job() -> (tempfile::TempDir, std::path::PathBuf) {
    let (d, case) = scratch_case("singleTrack");
    std::fs::create_dir_all(case.join("DEM/bed")).unwrap();
    std::fs::write(case.join("DEM/bed/restart.bed"), "").unwrap();
    set_entry(&case.join("CFD/constant/slmProperties"), "initialTemperature", "abc");
    (d, case)
}

fn edit(file: &Path, from: &str, to: &str) {
    let s = std::fs::read_to_string(file).unwrap();
    assert!(s.contains(from), "'{from}' not in {}", file.display());
    std::fs::write(file, s.replacen(from, to, 1)).unwrap();
}

#[test]
fn a_dem_side_wall_more_than_a_cell_from_the_cfd_bound_is_refused() {
    let (_d, case) = main_job();
    // 50 um inside the CFD's x = 0.5 mm wall: 4 cells of 12.5 um
    edit(&case.join("DEM/in.liggghts_run"), "xplane ${lx}", "xplane 4.5e-4");
    expect_bad(&case, &["DEM/in.liggghts_run", "xplane (line", "x = 4.5e-4 m", "0e0 .. 5e-4 m", "blockMeshDict", "1.250e-5 m"]);
}

#[test]
fn a_dem_side_wall_within_a_cell_is_accepted_and_one_on_one_side_only_is_not() {
    let (_d, case) = main_job();
    // 10 um off, less than a 12.5 um cell: the check passes (and slmFoam -checkCase refuses
    // the mistyped number after it)
    edit(&case.join("DEM/in.liggghts_run"), "xplane ${lx}", "xplane 4.9e-4");
    let t = expect_bad(&case, &["slmFoam -checkCase", "initialTemperature"]);
    assert!(!t.contains("xplane"), "a wall within a cell was refused:\n{t}");
    let (_d2, case) = main_job();
    let script = case.join("DEM/in.liggghts_run");
    let s = std::fs::read_to_string(&script).unwrap();
    std::fs::write(&script, s.lines().filter(|l| !l.starts_with("fix             wally1")).map(|l| format!("{l}\n")).collect::<String>()).unwrap();
    expect_bad(&case, &["in.liggghts_run", "yplane (line", "one side only", "y = 2.5e-4 m"]);
}

#[test]
fn a_bed_made_periodic_against_cfd_walls_is_refused() {
    // in.liggghts_run reads the bed's restart, whose box the bed script made: periodic in
    // x-y there (the main job before walls), against the CFD's walls
    let (_d, case) = main_job();
    edit(&case.join("DEM/in.liggghts_init"), "boundary        f f f", "boundary        p p f");
    expect_bad(&case, &["DEM/in.liggghts_init", "boundary (line", "periodic in x", "'boundary p p f'", "walls at x = 0e0 and 5e-4 m"]);
}

#[test]
fn the_contact_stiffness_is_checked_at_the_scene_speed() {
    // 1 GPa holds 1 % of R on a wall up to v = sqrt(0.01^2.5 E / (5 pi (1 - nu^2) rho / 2))
    // = 0.571 m/s (Hertz, docs/dem.md): contactSpeed 0.5 passes without a warning, 2 m/s
    // warns with the overlap (1/2 of (6.95 rho v^2 / E)^(2/5) ...) and the modulus it needs,
    // E (2 / 0.571)^2 = 1.23e10 Pa; a contactSpeed that is not positive is refused.
    let (_d, case) = main_job();
    let t = expect_bad(&case, &["slmFoam -checkCase"]);
    assert!(!t.contains("youngsModulus"), "the main job's modulus was warned about:\n{t}");
    let coupling = case.join("CFD/constant/couplingProperties");
    set_entry(&coupling, "contactSpeed", "2");
    let t = expect_bad(&case, &["slmFoam -checkCase"]);
    let v = 2.0f64;
    let impact = (5.0 * std::f64::consts::PI * (1.0 - 0.34f64 * 0.34) * 4420.0 * v * v / (2.0 * 1e9)).powf(0.4);
    assert!(
        t.contains("youngsModulus 1e9 Pa gives an estimated contact overlap of")
            && t.contains("at 2 m/s (couplingProperties contactSpeed)")
            && t.contains("use E >= 1.22"),
        "no stiffness warning:\n{t}"
    );
    let pct: f64 = t.split("contact overlap of ").nth(1).unwrap().split(' ').next().unwrap().parse().unwrap();
    // the static overlap of the bed's weight adds < 1e-3 % at 1 GPa
    assert!((pct / (100.0 * impact) - 1.0).abs() < 5e-3, "estimated {pct} %, Hertz impact {} %", 100.0 * impact);
    set_entry(&coupling, "contactSpeed", "-1");
    expect_bad(&case, &["couplingProperties", "contactSpeed", "-1"]);
}
