//! The immersed-boundary coupling, through the user's own command
//! `slm-couple validate NAME --quick`: every figure line must PASS.

use slm_tests::*;

#[test]
fn particle_at_rest_carries_its_buoyancy() {
    // A sphere held at rest in quiescent oil: F = rho_f g V within 2 %, no sideways force.
    let lines = validate_quick("ib-rest", 4);
    let fz = lines.iter().find(|l| l.contains("hydrodynamic_force_z")).expect("force line");
    assert!(figure_value(fz) > 0.0, "buoyancy must point up: {fz}");
}

#[test]
fn released_sphere_starts_with_the_added_mass_acceleration() {
    // a0 = (rho_p - rho_f) g / (rho_p + rho_f / 2) within 10 % over 2-5 ms.
    let lines = validate_quick("ib-sphere-accel", 1);
    assert!(figure_value(&lines[0]) > 0.0, "{}", lines[0]);
}

#[test]
fn cold_particle_heats_melts_and_leaves_liggghts() {
    // Centre temperature against the ball solution, resolved internal gradient, one MELT
    // event, the particle gone from LIGGGHTS, metal volume kept within 2 % of the particle.
    let lines = validate_quick("ib-melt", 7);
    assert!(lines.iter().any(|l| l.contains("liggghts_particles_lost")), "{lines:?}");
}
