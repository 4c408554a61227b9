//! Bad input: a clear error naming the file and the entry, exit code 2, before anything is
//! spawned, and nothing in the case changed.

use slm_tests::*;
use std::path::Path;

fn expect_bad(case: &Path, needles: &[&str]) {
    expect_bad_with(case, &[], needles)
}

/// `slm-couple run CASE --quiet EXTRA...` must be refused with exit 2 and a message holding
/// every needle, before anything is spawned, with the case unchanged.
fn expect_bad_with(case: &Path, extra: &[&str], needles: &[&str]) {
    let before = snapshot(case);
    let mut args = vec!["run", case.to_str().unwrap(), "--quiet"];
    args.extend_from_slice(extra);
    let o = run(&args);
    let t = text(&o);
    assert_eq!(o.status.code(), Some(2), "expected exit code 2 (bad input), got {:?}:\n{t}", o.status.code());
    for n in needles {
        assert!(t.contains(n), "error message lacks '{n}':\n{t}");
    }
    assert_eq!(before, snapshot(case), "the case was changed by a run that was refused");
    assert!(!case.join("log.slmFoam").exists());
}

#[test]
fn case_path_that_does_not_exist() {
    let o = run(&["run", "/nonexistent/slm-case", "--quiet"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o).contains("/nonexistent/slm-case does not exist"), "{}", text(&o));
}

#[test]
fn case_without_cfd() {
    let (_d, case) = scratch_case("fallingParticles");
    std::fs::rename(case.join("CFD"), case.join("CFD.away")).unwrap();
    expect_bad(&case, &["missing CFD/"]);
}

#[test]
fn case_without_dem() {
    let (_d, case) = scratch_case("fallingParticles");
    std::fs::rename(case.join("DEM"), case.join("DEM.away")).unwrap();
    expect_bad(&case, &["missing DEM/", "dem no;"]);
}

#[test]
fn case_without_coupling_properties() {
    let (_d, case) = scratch_case("fallingParticles");
    std::fs::remove_file(case.join("CFD/constant/couplingProperties")).unwrap();
    expect_bad(&case, &["CFD/constant/couplingProperties", "missing dictionary file"]);
}

#[test]
fn mistyped_entry() {
    let (_d, case) = scratch_case("fallingParticles");
    let f = case.join("CFD/constant/couplingProperties");
    let s = std::fs::read_to_string(&f).unwrap().replace("demProcs", "demProc");
    std::fs::write(&f, s).unwrap();
    expect_bad(&case, &["couplingProperties", "'demProc'", "did you mean 'demProcs'"]);
}

#[test]
fn unknown_entry() {
    let (_d, case) = scratch_case("fallingParticles");
    let f = case.join("CFD/constant/couplingProperties");
    let mut s = std::fs::read_to_string(&f).unwrap();
    s.push_str("\nlaserPowerr 200;\n");
    std::fs::write(&f, s).unwrap();
    expect_bad(&case, &["couplingProperties", "'laserPowerr'", "unknown entry"]);
}

#[test]
fn dictionary_openfoam_cannot_parse() {
    let (_d, case) = scratch_case("fallingParticles");
    let f = case.join("CFD/constant/couplingProperties");
    let mut s = std::fs::read_to_string(&f).unwrap();
    s.push_str("\ndemScript in.liggghts_run\n");
    std::fs::write(&f, s).unwrap();
    expect_bad(&case, &["couplingProperties", "OpenFOAM cannot read it", "line"]);
}

#[test]
fn coupling_interval_not_a_whole_number_of_dem_steps() {
    let (_d, case) = scratch_case("fallingParticles");
    let f = case.join("CFD/constant/couplingProperties");
    // The DEM timestep is read from the script; 2.5 of them cannot be a coupling step.
    let dt = dem_timestep(&case);
    set_entry(&f, "couplingInterval", &format!("{:e}", 2.5 * dt));
    expect_bad(&case, &["couplingProperties", "couplingInterval", "not a whole number of DEM time steps", "in.liggghts_run"]);
}

#[test]
fn coupling_interval_that_does_not_divide_the_run() {
    let (_d, case) = scratch_case("fallingParticles");
    let f = case.join("CFD/system/controlDict");
    let end: f64 = coupling_interval(&case);
    set_entry(&f, "endTime", &format!("{:e}", 3.5 * end));
    expect_bad(&case, &["couplingInterval", "whole coupling steps", "controlDict"]);
}

#[test]
fn missing_dem_script() {
    let (_d, case) = scratch_case("fallingParticles");
    set_entry(&case.join("CFD/constant/couplingProperties"), "demScript", "in.nothere");
    expect_bad(&case, &["demScript", "in.nothere", "does not exist"]);
}

#[test]
fn wrong_rank_count_for_decomposition() {
    let (_d, case) = scratch_case("fallingParticles");
    set_entry(&case.join("CFD/constant/couplingProperties"), "cfdProcs", "3");
    expect_bad(&case, &["decomposeParDict", "numberOfSubdomains", "cfdProcs 3"]);
}

#[test]
fn hostfile_that_does_not_exist() {
    let (_d, case) = scratch_case("fallingParticles");
    expect_bad_with(&case, &["--hostfile", "/nonexistent/hosts"], &["/nonexistent/hosts", "hostfile", "cannot be read"]);
}

#[test]
fn more_cfd_ranks_than_cells() {
    // The tutorial's mesh is made by blockMesh: the count comes from blockMeshDict's blocks.
    let (_d, case) = scratch_case("fallingParticles");
    let n = "1000000";
    set_entry(&case.join("CFD/constant/couplingProperties"), "cfdProcs", n);
    set_entry(&case.join("CFD/system/decomposeParDict"), "numberOfSubdomains", n);
    expect_bad(&case, &["couplingProperties", "cfdProcs", "1000000 slmFoam ranks", "cells", "blockMeshDict"]);
}

#[test]
fn dem_script_reading_a_restart_file_that_is_not_there() {
    // The main job before `slm-couple powder`: the bed it reads is not made yet.
    let (_d, case) = scratch_case("singleTrack");
    expect_bad(&case, &["in.liggghts_run", "read_restart (line 17)", "bed/restart.bed", "does not exist", "slm-couple powder"]);
}

#[test]
fn mistyped_number_in_slm_properties_names_the_file() {
    let (_d, case) = scratch_case("validation/ibMelt");
    set_entry(&case.join("CFD/constant/slmProperties"), "initialTemperature", "abc");
    expect_bad(&case, &["slmFoam -checkCase", "Wrong token type", "abc", "constant/slmProperties", "initialTemperature"]);
}

#[test]
fn mistyped_number_in_material_properties_names_the_file() {
    let (_d, case) = scratch_case("validation/ibMelt");
    set_entry(&case.join("CFD/constant/materialProperties"), "Ti64const/k", "abc");
    expect_bad(&case, &["slmFoam -checkCase", "constant/materialProperties", "Ti64const", "entry 'k'", "expected a number"]);
}

#[test]
fn bad_switch_in_slm_properties() {
    let (_d, case) = scratch_case("validation/ibMelt");
    set_entry(&case.join("CFD/constant/slmProperties"), "physics/energy", "maybe");
    expect_bad(&case, &["slmFoam -checkCase", "maybe", "slmProperties"]);
}

#[test]
fn rigid_solid_faces_on_a_decomposed_mesh() {
    let (_d, case) = scratch_case("fallingParticles");
    set_entry(&case.join("CFD/constant/couplingProperties"), "ibSolidFaces", "rigid");
    expect_bad_with(&case, &["--cfd-procs", "2"], &["couplingProperties", "ibSolidFaces", "decomposed", "cfdProcs 1"]);
}

#[test]
fn closed_surface_balance_on_a_decomposed_mesh() {
    // the balance joins its closed surfaces on each rank alone: refused, not run piecewise
    let (_d, case) = scratch_case("validation/meltWetsParticle");
    set_entry(&case.join("CFD/constant/couplingProperties"), "ibSolidFaces", "free");
    expect_bad_with(&case, &["--cfd-procs", "2"], &["slmProperties", "flow/particleSurfaceBalance", "decomposed", "cfdProcs 1"]);
}

#[test]
fn closed_face_cells_word_unknown() {
    let (_d, case) = scratch_case("fallingParticles");
    set_entry(&case.join("CFD/constant/couplingProperties"), "ibClosedFaceCells", "fluxx");
    expect_bad(&case, &["couplingProperties", "ibClosedFaceCells", "fluxx", "expected flux or keep"]);
}

#[test]
fn a_decomposition_method_whose_library_is_a_stub() {
    // Debian's OpenFOAM v1912 links decomposePar to stub scotch/metis/kahip libraries;
    // scripts/setup-scotch.sh replaces scotch's (build/lib), metis stays the stub.
    let lib = std::process::Command::new("ldd").arg("/usr/bin/decomposePar").output().unwrap();
    let lib = String::from_utf8_lossy(&lib.stdout)
        .lines()
        .find_map(|l| l.trim().strip_prefix("libmetisDecomp.so => ").map(|r| r.split_whitespace().next().unwrap().to_string()));
    let stub = lib.as_ref().map_or(false, |p| String::from_utf8_lossy(&std::fs::read(p).unwrap()).contains("This message is from the dummy"));
    if !stub {
        eprintln!("this OpenFOAM has a real metis ({lib:?}): nothing to refuse");
        return;
    }
    let (_d, case) = scratch_case("fallingParticles");
    set_entry(&case.join("CFD/constant/couplingProperties"), "cfdProcs", "2");
    set_entry(&case.join("CFD/system/decomposeParDict"), "method", "metis");
    expect_bad(&case, &["decomposeParDict", "'method'", "metis", "stub", "simple or hierarchical"]);
}

pub fn dem_timestep(case: &Path) -> f64 {
    let s = std::fs::read_to_string(case.join("DEM/in.liggghts_run")).unwrap();
    s.lines()
        .find_map(|l| l.trim().strip_prefix("timestep").map(|v| v.split_whitespace().next().unwrap().parse().unwrap()))
        .expect("tutorial script writes its timestep as a number")
}

#[test]
fn end_when_solid_not_a_switch() {
    let (_d, case) = scratch_case("fallingParticles");
    set_entry(&case.join("CFD/constant/couplingProperties"), "endWhenSolid", "maybe");
    expect_bad(&case, &["couplingProperties", "endWhenSolid", "maybe"]);
}

#[test]
fn end_when_solid_without_a_scan_speed() {
    // the stop needs the scan path's end: a line without a speed has none
    let d = tempfile::tempdir().unwrap();
    let case = coupled_bare_plate(d.path(), "plate");
    set_entry(&case.join("CFD/constant/couplingProperties"), "endWhenSolid", "yes");
    set_entry(&case.join("CFD/constant/slmProperties"), "laser/path", "{ type line; start (1e-4 0); end (2.5e-4 0); }");
    expect_bad(&case, &["slmProperties", "laser/path/speed", "missing"]);
}
