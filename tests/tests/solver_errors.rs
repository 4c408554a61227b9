//! An error that a solver finds in its own input reaches the user through the driver:
//! the solver's text, the file and the entry, a non-zero exit, and no process left.

use slm_tests::*;

#[test]
fn a_bad_slm_properties_entry_is_reported_by_the_spawned_solver() {
    let (_d, case) = scratch_case("fallingParticles");
    std::fs::write(
        case.join("CFD/constant/slmProperties"),
        "FoamFile { version 2.0; format ascii; class dictionary; object slmProperties; }\n\
         physics { energy off; flow on; lazer on; }\n",
    )
    .unwrap();
    let o = run(&["run", case.to_str().unwrap(), "--quiet"]);
    let t = text(&o);
    assert_eq!(o.status.code(), Some(1), "{t}");
    assert!(t.contains("slmFoam") && t.contains("reported an error"), "{t}");
    assert!(t.contains("lazer"), "the unknown entry is not named:\n{t}");
    assert!(t.contains("slmProperties"), "the file is not named:\n{t}");
    assert!(t.contains("last completed coupling step: none"), "{t}");
}
