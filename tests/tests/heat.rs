//! slmFoam heat: the heat validations (--quick) and bad input of slmProperties
//! and materialProperties: a clear error naming the dictionary and the entry.

use slm_tests::*;
use std::path::{Path, PathBuf};

fn validate(name: &str) {
    let o = run(&["validate", name, "--quick"]);
    let t = text(&o);
    assert!(o.status.success(), "slm-couple validate {name} --quick failed:\n{t}");
    let lines: Vec<&str> = t.lines().filter(|l| l.starts_with(&format!("{name} ")) && l.contains(" value=")).collect();
    assert!(!lines.is_empty(), "no figure lines:\n{t}");
    for l in lines {
        assert!(l.ends_with(" PASS"), "{l}");
    }
}

#[test]
fn validate_energy() {
    validate("energy");
}

#[test]
fn validate_eagar_tsai() {
    validate("eagar-tsai");
}

#[test]
fn validate_stefan() {
    validate("stefan");
}

#[test]
fn validate_ti64_properties() {
    validate("ti64-properties");
}

/// A scratch copy of tutorials/validation/<name> with the material library.
fn case(name: &str) -> (tempfile::TempDir, PathBuf) {
    let (d, c) = scratch_case(&format!("validation/{name}"));
    if !c.join("constant/materialProperties").is_file() {
        std::fs::copy(repo().join("of-solver/materials/materialProperties"), c.join("constant/materialProperties")).unwrap();
    }
    (d, c)
}

fn edit(file: &Path, from: &str, to: &str) {
    let s = std::fs::read_to_string(file).unwrap();
    assert!(s.contains(from), "{} lacks '{from}'", file.display());
    std::fs::write(file, s.replacen(from, to, 1)).unwrap();
}

fn expect_fail(o: std::process::Output, needles: &[&str]) {
    let t = text(&o);
    assert!(!o.status.success(), "slmFoam accepted bad input:\n{t}");
    for n in needles {
        assert!(t.contains(n), "error lacks '{n}':\n{t}");
    }
}

fn dump(case: &Path) -> std::process::Output {
    foam_in(case, &slm_foam(), &["-dumpProperties", "(300 1500)"])
}

#[test]
fn property_table_with_a_gap() {
    let (_d, c) = case("ti64Properties");
    edit(&c.join("constant/materialProperties"), "(1268 1923 (411.5 0.2 5e-7))", "(1300 1923 (411.5 0.2 5e-7))");
    expect_fail(dump(&c), &["materialProperties", "'C'", "gap between intervals 0 and 1"]);
}

#[test]
fn property_table_with_an_overlap() {
    let (_d, c) = case("ti64Properties");
    edit(&c.join("constant/materialProperties"), "(1268 1923 (4465.892 -0.154))", "(1200 1923 (4465.892 -0.154))");
    expect_fail(dump(&c), &["materialProperties", "'rho'", "overlap"]);
}

#[test]
fn property_table_with_a_negative_value() {
    let (_d, c) = case("ti64Properties");
    edit(&c.join("constant/materialProperties"), "(1973 5000 (34.6))", "(1973 5000 (-34.6))");
    expect_fail(dump(&c), &["materialProperties", "'k'", "<= 0"]);
}

#[test]
fn missing_material() {
    let (_d, c) = case("ti64Properties");
    edit(&c.join("constant/slmProperties"), "metal   Ti6Al4V;", "metal   IN625;");
    expect_fail(dump(&c), &["missing material 'IN625'", "materialProperties"]);
}

/// The energy case meshed (no setFields needed to reach the checks).
fn meshed_energy() -> (tempfile::TempDir, PathBuf) {
    let (d, c) = case("energy");
    let o = foam_in(&c, Path::new("blockMesh"), &[]);
    assert!(o.status.success(), "{}", text(&o));
    copy_tree(&c.join("0.orig"), &c.join("0"));
    (d, c)
}

#[test]
fn laser_with_zero_radius() {
    let (_d, c) = meshed_energy();
    edit(&c.join("constant/slmProperties"), "radius          70e-6;", "radius          0;");
    expect_fail(foam_in(&c, &slm_foam(), &[]), &["entry 'radius'", "slmProperties", "must be > 0"]);
}

#[test]
fn laser_with_negative_radius() {
    let (_d, c) = meshed_energy();
    edit(&c.join("constant/slmProperties"), "radius          70e-6;", "radius          -70e-6;");
    expect_fail(foam_in(&c, &slm_foam(), &[]), &["entry 'radius'", "must be > 0"]);
}

#[test]
fn scan_path_outside_the_domain() {
    let (_d, c) = meshed_energy();
    edit(&c.join("constant/slmProperties"), "(1 0 0)", "(1 0.001 0)");
    expect_fail(foam_in(&c, &slm_foam(), &[]), &["scan path point", "entry 'points'", "outside the domain"]);
}

#[test]
fn unknown_physics_switch() {
    let (_d, c) = meshed_energy();
    edit(&c.join("constant/slmProperties"), "    latentHeat      on;", "    latentHeat      on;\n    laserr          on;");
    expect_fail(foam_in(&c, &slm_foam(), &[]), &["unknown entry 'laserr'", "slmProperties"]);
}
