//! slmFoam melt flow: the flow validations (--quick): surface tension, Marangoni,
//! Darcy, and the hard cases' stability. Each runs 2D cases on small meshes (about 1 min in
//! all on 2 cores).

use slm_tests::*;

fn validate(name: &str) {
    let o = run(&["validate", name, "--quick"]);
    let t = text(&o);
    let lines: Vec<&str> = t.lines().filter(|l| l.starts_with(&format!("{name} ")) && l.contains(" value=")).collect();
    assert!(!lines.is_empty(), "no figure lines from slm-couple validate {name} --quick:\n{t}");
    for l in &lines {
        assert!(l.ends_with(" PASS"), "{l}\n(all output:\n{t})");
    }
    assert!(o.status.success(), "slm-couple validate {name} --quick failed:\n{t}");
}

#[test]
fn validate_static_drop() {
    validate("static-drop");
}

/// The static drop in 3D: one octant of a sphere, R/dx 8 (4,096 cells, about 10 s).
#[test]
fn validate_static_drop_3d() {
    validate("static-drop-3d");
}

#[test]
fn validate_oscillating_drop() {
    validate("oscillating-drop");
}

/// The oscillating drop in 3D: Lamb's mode 2 of an octant drop, R/dx 12 (13,824 cells, about 50 s).
#[test]
fn validate_oscillating_drop_3d() {
    validate("oscillating-drop-3d");
}

#[test]
fn validate_marangoni_layer() {
    validate("marangoni-layer");
}

#[test]
fn validate_darcy_still() {
    validate("darcy-still");
}

#[test]
fn validate_flow_hard() {
    validate("flow-hard");
}

/// The bare-plate single track (--quick: 20 um cells, nine runs, about 1 min):
/// with the flow off the pool equals the conduction-only run (0.5 %); with the flow on the
/// enthalpy is conserved and the pool is wider and shallower below the deformed surface
/// than with the flow off (outward surface flow of dsigma/dT < 0; the widening at 150 W is
/// below what 20 um cells resolve and is printed, not asserted); widths and depths are
/// reported at 150, 200 and 300 W, and the cross-sections drawn into the folder printed.
#[test]
fn validate_bare_plate() {
    let o = run(&["validate", "bare-plate", "--quick"]);
    let t = text(&o);
    let lines: Vec<&str> = t.lines().filter(|l| l.starts_with("bare-plate ") && l.contains(" value=")).collect();
    assert_eq!(lines.len(), 14, "figure lines of bare-plate --quick:\n{t}");
    for l in &lines {
        assert!(l.ends_with(" PASS"), "{l}\n(all output:\n{t})");
    }
    assert!(o.status.success(), "slm-couple validate bare-plate --quick failed:\n{t}");
    let dir = t.lines().find_map(|l| l.strip_prefix("bare-plate pictures: ")).unwrap_or_else(|| panic!("no picture folder printed:\n{t}"));
    for p in ["150", "200", "300"] {
        assert!(t.contains(&format!("bare-plate {p}W dx=20um: um width/depth")), "{p} W not reported:\n{t}");
        let png = std::path::Path::new(dir.trim()).join(format!("cross_section_{p}W_quick.png"));
        let bytes = std::fs::read(&png).unwrap_or_else(|e| panic!("{}: {e}", png.display()));
        assert!(bytes.starts_with(b"\x89PNG"), "{} is not a PNG", png.display());
    }
}

/// The height-function curvature is serial only (its columns do not cross processor
/// boundaries): a decomposed run with it stops with an error naming the entry.
#[test]
fn height_function_curvature_in_parallel_is_refused() {
    let (_d, c) = scratch_case("validation/staticDrop");
    let o = foam_in(&c, std::path::Path::new("blockMesh"), &[]);
    assert!(o.status.success(), "{}", text(&o));
    copy_tree(&c.join("0.orig"), &c.join("0"));
    std::fs::write(
        c.join("system/decomposeParDict"),
        "FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n\
         numberOfSubdomains 2;\nmethod simple;\nsimpleCoeffs { n (2 1 1); delta 0.001; }\n",
    )
    .unwrap();
    let o = foam_in(&c, std::path::Path::new("decomposePar"), &[]);
    assert!(o.status.success(), "{}", text(&o));
    let mut cmd = std::process::Command::new("mpirun");
    foam_env(&mut cmd).current_dir(&c).env("PWD", &c).args(["-np", "2", "--oversubscribe", "-x", "WM_PROJECT_DIR"]).arg(slm_foam()).arg("-parallel");
    let o = cmd.output().unwrap();
    let t = text(&o);
    assert!(!o.status.success(), "slmFoam ran in parallel with curvature heightFunction:\n{t}");
    for needle in ["curvature heightFunction needs a serial run", "slmProperties"] {
        assert!(t.contains(needle), "no '{needle}' in:\n{t}");
    }
}

/// slmFoam on the static drop with one entry of slmProperties set: it must stop, and its
/// error must contain every needle.
fn slm_foam_refuses(entry: &str, value: &str, needles: &[&str]) {
    let (_d, c) = scratch_case("validation/staticDrop");
    let o = foam_in(&c, std::path::Path::new("blockMesh"), &[]);
    assert!(o.status.success(), "{}", text(&o));
    copy_tree(&c.join("0.orig"), &c.join("0"));
    let o = foam_in(&c, std::path::Path::new("foamDictionary"), &["constant/slmProperties", "-entry", entry, "-set", value]);
    assert!(o.status.success(), "{}", text(&o));
    let o = foam_in(&c, &slm_foam(), &[]);
    let t = text(&o);
    assert!(!o.status.success(), "slmFoam ran with {entry} {value}:\n{t}");
    for needle in needles {
        assert!(t.contains(needle), "no '{needle}' in:\n{t}");
    }
}

/// The curvature model is a run-time selection: an unknown `curvature` stops slmFoam with an
/// error naming the entry, its file and the models there are.
#[test]
fn unknown_curvature_model_is_refused_with_the_choices() {
    slm_foam_refuses("flow.curvature", "bogus", &["curvature bogus", "heightFunction", "smoothedAlpha", "slmProperties"]);
}

/// A momentum source without a physics switch is named in `flow { momentumSources (...); }`
/// and built by run-time selection: an unknown name stops slmFoam with the registered ones.
#[test]
fn unknown_momentum_source_is_refused_with_the_registered_ones() {
    slm_foam_refuses("flow.momentumSources", "(bogus)", &["Unknown momentum source bogus", "marangoni", "recoil", "darcy", "buoyancy", "surfaceTension"]);
}
