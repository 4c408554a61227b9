//! slmFoam melt flow (issue 4): the flow validations (--quick): surface tension, Marangoni,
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

#[test]
fn validate_oscillating_drop() {
    validate("oscillating-drop");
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
