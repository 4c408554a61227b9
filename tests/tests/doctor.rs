//! `slm-couple doctor` finds what the set-up installed and names the fix for what is missing.

use slm_tests::*;
use std::process::Command;

#[test]
fn doctor_finds_the_installed_stack() {
    let o = run(&["doctor"]);
    let t = text(&o);
    assert_eq!(o.status.code(), Some(0), "{t}");
    for what in ["OpenFOAM (Debian package openfoam)", "LIGGGHTS library", "MPI", "slmFoam (built)", "slm-dem (built)"] {
        let line = t.lines().find(|l| l.contains(what)).unwrap_or_else(|| panic!("no line for {what}:\n{t}"));
        assert!(line.starts_with("ok"), "{line}");
    }
    assert!(t.contains("v1912"), "OpenFOAM version not reported:\n{t}");
    assert!(t.contains("Open MPI") || t.contains("OpenRTE"), "MPI implementation not reported:\n{t}");
}

#[test]
fn doctor_names_the_fix_for_a_missing_solver() {
    // A repository without build/bin/slmFoam: doctor must say so, exit 4, and give the command.
    let d = tempfile::tempdir().unwrap();
    let mut c = Command::new(slm_couple());
    let o = foam_env(&mut c).env("SLM_COUPLE_HOME", d.path()).env("PATH", "/usr/bin:/bin").arg("doctor").output().unwrap();
    let t = text(&o);
    assert_eq!(o.status.code(), Some(4), "{t}");
    let line = t.lines().find(|l| l.contains("slmFoam (built)")).unwrap();
    assert!(line.starts_with("MISSING"), "{line}");
    assert!(line.contains(&format!("bash {}/scripts/setup.sh", d.path().display())), "{line}");
}
