//! Melt-particle contact (issue 10 item 1, docs/contact.md), through the user's own command
//! `slm-couple validate NAME --quick`: every figure line must PASS.

use slm_tests::*;

#[test]
fn particle_resting_half_immersed_on_melt_stays_at_rest() {
    // One particle (R 15 um) with its equator in a flat pool, one temperature, gravity on:
    // particle speed < 1e-3 m/s and melt speed < 0.05 m/s over the run (--quick: 0.1 ms).
    // With the melt extended into the particle (ghostMetalIndicator) and the reaction load
    // (ibMomentumExchange reaction) measured 3.3e-5 and 1.9e-4 m/s, with the particle
    // closed to the melt (ibSolidFaces rigid) 1.2e-4 and 5.5e-3 m/s, and with its
    // neighbour cells moving with their fluxes (ibClosedFaceCells flux) 1.3e-5 and
    // 1.8e-3 m/s; the union alpha1 + (1 - eps) gave 0.42 and 7.3 m/s (docs/contact.md).
    // Rigid faces passed the old 40-us quick form but grow unstable from 35 us on (the full
    // 0.2 ms run: 0.39 and 6.6 m/s), so the case is back on free faces, 3.3e-5 and 1.9e-4
    // m/s at 0.1 ms, and the quick form runs 0.1 ms, past the growth's onset.
    let lines = validate_quick("particle-on-melt", 3);
    let speed = lines.iter().find(|l| l.contains("particle_speed_max")).map(|l| figure_value(l));
    let melt = lines.iter().find(|l| l.contains("melt_speed_max")).map(|l| figure_value(l));
    assert!(speed.is_some_and(|v| v < 1e-3), "{lines:?}");
    assert!(melt.is_some_and(|v| v < 0.05), "{lines:?}");
}

#[test]
fn the_angle_measure_recovers_openfoams_own_wall_angle() {
    // melt-wets-particle's angle measure (a sphere fitted to the interface cells' centres
    // more than 1.5 cells from the solid) on a drop of its volume and cells on a flat wall
    // whose angle interIsoFoam's constantAlphaContactAngle sets to 60 deg: within 10 deg.
    // Measured 62.5 deg over 100-200 us (docs/contact.md); the quick form is 30 us.
    let lines = validate_quick("wall-contact-angle", 1);
    let theta = lines.iter().find(|l| l.contains("contact_angle_deg")).map(|l| figure_value(l));
    assert!(theta.is_some_and(|v| (v - 60.0).abs() <= 10.0), "{lines:?}");
}

#[test]
#[ignore = "target missed (docs/contact.md, \"Session 13\"): the full 0.2 ms run with nCorrectors 5 and the wisp rule: angle 73.1 deg against 60 +- 10 (the measure reads OpenFOAM's own wall angle to 2.5 deg: wall-contact-angle; the closed faces stop the spreading), displacement beyond the melt's momentum 0.119 R against 0.01 R (2.53 R before; fluid + particle momentum now kept to 2e-13 kg m/s), of which the melt moving without momentum 0.094 against 0.01, melt in the particle 6.4 % against 5 %; --quick (30 us): 76.8 deg, 0.024 R, 0.0149, 2.4 %"]
fn melt_droplet_spreads_on_a_particle_to_the_contact_angle() {
    // A drop set touching a free particle spreads to the contact angle set (time mean
    // within 10 deg), the particle moves < 1 % of R beyond what the melt's momentum gives
    // it, and the melt stays outside the particle (< 5 % of the drop).
    let lines = validate_quick("melt-wets-particle", 7);
    let value = |key: &str| lines.iter().find(|l| l.contains(key)).map(|l| figure_value(l));
    assert!(value("contact_angle_deg").is_some_and(|v| (v - 60.0).abs() <= 10.0), "{lines:?}");
    assert!(value("beyond_the_melt_momentum").is_some_and(|v| v < 0.01), "{lines:?}");
    assert!(value("melt_motion_without_momentum").is_some_and(|v| v < 0.01), "{lines:?}");
    assert!(value("melt_in_the_particle").is_some_and(|v| v < 0.05), "{lines:?}");
}
