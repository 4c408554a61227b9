//! The main job at a reduced size: a powder bed made by `slm-couple powder`, one laser track
//! over it with every term on and the IB coupling; the energy ledger closes within 1 % and
//! the melting particles leave LIGGGHTS.

use slm_tests::*;

#[test]
fn coupled_single_track_melts_particles_and_closes_the_energy_ledger() {
    let (_d, case) = scratch_case("singleTrack");
    let o = run(&["powder", case.to_str().unwrap(), "-q"]);
    assert!(o.status.success(), "powder failed:\n{}", text(&o));
    // 15 of the tutorial's 28 coupling steps: the first particles melt after about 9.
    set_entry(&case.join("CFD/system/controlDict"), "endTime", "1.5e-4");
    set_entry(&case.join("CFD/system/controlDict"), "writeInterval", "1.5e-4");
    let o = run(&["run", case.to_str().unwrap(), "--quiet"]);
    assert!(o.status.success(), "run failed:\n{}", text(&o));
    let s = summary(&case);
    assert_eq!(s["steps_completed"], 15);
    let scene = &s["scene"];
    let ledger = scene["energy_ledger_error"].as_f64().unwrap();
    assert!(ledger.abs() < 0.01, "energy ledger error {ledger}");
    let absorbed = scene["laser_energy_absorbed_j"].as_f64().unwrap();
    // 60 W for 1.5e-4 s is 9 mJ incident; the bed and plate absorb most of it.
    assert!(absorbed > 0.5 * 60.0 * 1.5e-4 && absorbed <= 60.0 * 1.5e-4 * 1.001, "absorbed {absorbed} J");
    let melted = scene["particles_melted"].as_i64().unwrap();
    assert!(melted >= 1, "no particle melted");
    // Every melt event left LIGGGHTS: the particle count fell by the number melted.
    let steps = s["steps"].as_array().unwrap();
    let first = steps[0]["n_particles"].as_i64().unwrap();
    let last = steps.last().unwrap()["n_particles"].as_i64().unwrap();
    let melted_before_last: i64 = steps[..steps.len() - 1].iter().map(|x| x["n_melted"].as_i64().unwrap()).sum();
    assert_eq!(first - last, melted_before_last, "DEM particle count does not follow the melt events");
    for p in ["pictures/particle_paths.png", "pictures/surface_height.png", "pictures/psd.png"] {
        assert!(case.join(p).is_file(), "{p} not drawn");
    }
}
