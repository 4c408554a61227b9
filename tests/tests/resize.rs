//! `slm-couple resize` (issue 12): the paper-size copy of tutorials/paper/singleTrack, and
//! bad input (a cell size too coarse for the smallest particle, one that does not divide the
//! domain, a hatch that puts a track outside the domain): exit 2 naming the value.

use slm_tests::*;

#[test]
fn paper_size_copy_scales_mesh_time_steps_coupling_and_ranks() {
    let (d, case) = scratch_case("paper/singleTrack");
    let out = d.path().join("paper4um");
    let o = run(&["resize", case.to_str().unwrap(), "--cell-size", "4e-6", "--out", out.to_str().unwrap()]);
    let t = text(&o);
    assert!(o.status.success(), "{t}");
    // 8 um -> 4 um: the 50 x 25 x 40 block doubles in each direction.
    let mesh = std::fs::read_to_string(out.join("CFD/system/blockMeshDict")).unwrap();
    assert!(mesh.contains("(100 50 80)"), "{mesh}");
    assert!(t.contains("= 400000 (was 50000)"), "{t}");
    // Time-step limits x (1/2)^1.5; coupling interval 1e-5 -> 5e-6 s (5000 DEM steps of 1e-9 s).
    let max_dt: f64 = entry(&out.join("CFD/system/controlDict"), "maxDeltaT").parse().unwrap();
    // foamDictionary writes 6 significant digits.
    assert!((max_dt / (1e-6 * 0.5f64.powf(1.5)) - 1.0).abs() < 1e-5, "maxDeltaT {max_dt}");
    let ci: f64 = entry(&out.join("CFD/constant/couplingProperties"), "couplingInterval").parse().unwrap();
    assert!((ci - 5e-6).abs() < 1e-18, "couplingInterval {ci}");
    // 8x the cells: 8x the ranks (16), all across the track as the case split it.
    assert_eq!(entry(&out.join("CFD/constant/couplingProperties"), "cfdProcs"), "16");
    assert_eq!(entry(&out.join("CFD/system/decomposeParDict"), "numberOfSubdomains"), "16");
    assert_eq!(entry(&out.join("CFD/system/decomposeParDict"), "coeffs/n").split_whitespace().collect::<String>(), "(1161)");
    assert!(t.contains("core-hours"), "{t}");
}

#[test]
fn larger_domain_moves_the_bed_extent() {
    let (d, case) = scratch_case("paper/singleTrack");
    let out = d.path().join("wide");
    let o = run(&["resize", case.to_str().unwrap(), "--cell-size", "4e-6", "--width", "3.2e-4", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o));
    let mesh = std::fs::read_to_string(out.join("CFD/system/blockMeshDict")).unwrap();
    assert!(mesh.contains("(100 80 80)") && mesh.contains("(0.4 0.32 0.12)"), "{mesh}");
    assert!(!out.join("DEM/bed").exists());
    for s in ["in.liggghts_init", "in.liggghts_run"] {
        let t = std::fs::read_to_string(out.join("DEM").join(s)).unwrap();
        assert!(t.lines().any(|l| l.starts_with("variable        ly index 3.2e-4")), "{s}");
    }
}

fn refused(case_name: &str, args: &[&str], names: &[&str]) {
    let (d, case) = scratch_case(case_name);
    let out = d.path().join("copy");
    let mut a = vec!["resize", case.to_str().unwrap()];
    a.extend_from_slice(args);
    a.extend_from_slice(&["--out", out.to_str().unwrap()]);
    let o = run(&a);
    let t = text(&o);
    assert_eq!(o.status.code(), Some(2), "{t}");
    for n in names {
        assert!(t.contains(n), "'{n}' not in: {t}");
    }
    assert!(!out.exists(), "a refused resize wrote {}", out.display());
}

#[test]
fn too_coarse_for_the_smallest_particle_is_refused() {
    // The smallest radius of the table is 9 um: 1e-5 m cells leave 1.8 across its diameter.
    refused("paper/singleTrack", &["--cell-size", "1e-5"], &["1e-5", "1.80 cells", "9e-6", "in.liggghts_init"]);
}

#[test]
fn a_cell_size_that_does_not_divide_the_domain_is_refused() {
    refused("paper/singleTrack", &["--cell-size", "3e-6"], &["3e-6", "x extent"]);
}

#[test]
fn a_hatch_beyond_the_domain_is_refused() {
    let (_d, case) = scratch_case("paper/multiTrack");
    set_entry(&case.join("CFD/constant/slmProperties"), "laser/path/hatch", "2.5e-4");
    let out = case.parent().unwrap().join("copy");
    let o = run(&["resize", case.to_str().unwrap(), "--cell-size", "4e-6", "--out", out.to_str().unwrap()]);
    let t = text(&o);
    assert_eq!(o.status.code(), Some(2), "{t}");
    assert!(t.contains("laser/path/hatch") && t.contains("hatch 2.5e-4 m") && t.contains("track 3 of 3"), "{t}");
    assert!(!out.exists());
}
