//! The main job at a reduced size: a powder bed made by `slm-couple powder`, one laser track
//! over it with every term on and the IB coupling; the energy ledger closes within 1 %, the
//! melting particles leave LIGGGHTS, and the melt events throw no particle out of the bed.

use slm_tests::*;

#[test]
fn coupled_single_track_melts_particles_and_closes_the_energy_ledger() {
    let (_d, case) = scratch_case("singleTrack");
    let o = run(&["powder", case.to_str().unwrap(), "-q"]);
    assert!(o.status.success(), "powder failed:\n{}", text(&o));
    // 15 of the tutorial's 28 coupling steps: the first particles melt after about 9.
    set_entry(&case.join("CFD/system/controlDict"), "endTime", "1.5e-4");
    set_entry(&case.join("CFD/system/controlDict"), "writeInterval", "1.5e-4");
    // The load's terms (pressure, viscous, surface) of the largest loads, for the check that
    // the melt events throw no particle out
    set_entry(&case.join("CFD/constant/couplingProperties"), "loadTermsLog", "6");
    let o = run(&["run", case.to_str().unwrap(), "--quiet"]);
    assert!(o.status.success(), "run failed:\n{}", text(&o));
    let s = summary(&case);
    assert_eq!(s["steps_completed"], 15);
    let scene = &s["scene"];
    let ledger = scene["energy_ledger_error"].as_f64().unwrap();
    assert!(ledger.abs() < 0.01, "energy ledger error {ledger}");
    let absorbed = scene["laser_energy_absorbed_j"].as_f64().unwrap();
    // 60 W for 1.5e-4 s is 9 mJ on the bed; `surface` absorption lets in the metal's
    // absorptivity of it, all in the first metal (nothing reaches the plate bottom). The
    // beam's Gaussian tails beyond the mesh (R0 70 um, 100 um from the start edge, 125 um to
    // the sides) are below 0.3 %: 1 % tolerance.
    let a: f64 = entry(&case.join("CFD/constant/materialProperties"), "Ti6Al4V/absorptivity").parse().unwrap();
    let expected = a * 60.0 * 1.5e-4;
    assert!((absorbed / expected - 1.0).abs() < 0.01, "absorbed {absorbed} J, expected {expected} J (absorptivity {a})");
    let melted = scene["particles_melted"].as_i64().unwrap();
    assert!(melted >= 1, "no particle melted");

    // The DEM contacts (issue 10 item 5): 1 GPa, checked before the run at contactSpeed
    // 0.5 m/s (Hertz: 0.90 % of R on a wall), keep the largest overlap over every DEM step
    // below 1 % of R; with 5 MPa it was 5.5 % (sampled at the exchanges only).
    let overlap = scene["max_contact_overlap"].as_f64().unwrap();
    assert!(overlap > 0.0 && overlap < 0.01, "largest contact overlap {overlap} of R (bound 0.01)");
    assert_eq!(s["dem_contact"]["measured_overlap"].as_f64(), Some(overlap));
    let estimate = s["dem_contact"]["estimated_overlap"].as_f64().unwrap();
    assert!(estimate < 0.01, "the main job's modulus fails its own check: {estimate}");
    // What the stiffer contacts cost: the DEM's share of the coupling steps' wall time
    // (before, 5 MPa at 1e-7 s: 0.25 s of the main job's DEM, docs/dem.md)
    let sum = |k: &str| -> f64 { s["steps"].as_array().unwrap().iter().map(|x| x[k].as_f64().unwrap()).sum() };
    println!(
        "DEM: {:.2} s of {:.1} s coupling-step wall ({:.1} %), {} DEM steps per exchange; largest overlap {overlap:.3e} R (estimate at contactSpeed {estimate:.3e} R); largest particle speed {:.3} m/s",
        sum("dem_wall"),
        sum("wall"),
        100.0 * sum("dem_wall") / sum("wall"),
        s["dem_steps_per_coupling"],
        scene["max_particle_speed"].as_f64().unwrap()
    );
    // Every melt event left LIGGGHTS: the particle count fell by the number melted.
    let steps = s["steps"].as_array().unwrap();
    let first = steps[0]["n_particles"].as_i64().unwrap();
    let last = steps.last().unwrap()["n_particles"].as_i64().unwrap();
    let melted_before_last: i64 = steps[..steps.len() - 1].iter().map(|x| x["n_melted"].as_i64().unwrap()).sum();
    assert_eq!(first - last, melted_before_last, "DEM particle count does not follow the melt events");
    for p in ["pictures/particle_paths.png", "pictures/surface_height.png", "pictures/psd.png"] {
        assert!(case.join(p).is_file(), "{p} not drawn");
    }

    // No particle thrown out by a melt event (docs/coupling.md, the ejection).
    let log = std::fs::read_to_string(case.join("log.slmFoam")).unwrap();

    // The default, conservative enthalpy transport (issue 10 item 3, test e): what the
    // painting, the melt deletions, the open boundaries and the VoF's volume defects move
    // is booked by name, so the ledger's VoF term is round-off (the temperature form left
    // +0.77 % of the absorbed energy there, the enthalpy form before the bookings -3.6 %),
    // and the transport clipped T in at most 1e-4 of the cell-steps.
    let value = |prefix: &str, key: &str| -> f64 {
        let l = log.lines().filter(|l| l.starts_with(prefix)).last().unwrap_or_else(|| panic!("no '{prefix}' line"));
        l.split(key).nth(1).and_then(|r| r.split_whitespace().next()).and_then(|v| v.parse().ok()).unwrap_or_else(|| panic!("no '{key}' in {l}"))
    };
    let ledger_absorbed = value("Energy ledger: cumulative", "absorbed ");
    let vof = value("Energy ledger: cumulative", ") VoF ");
    assert!(vof.abs() < 1e-6 * ledger_absorbed, "ledger VoF {vof} J of {ledger_absorbed} J absorbed");
    let (clipped, cell_steps) = (value("Energy ledger: moved", " clipped "), value("Energy ledger: moved", " of "));
    assert!(clipped <= 1e-4 * cell_steps, "enthalpy transport clipped {clipped} of {cell_steps} cell-steps");
    // The premise: no boiling, so no recoil jet or vapour plume to lift powder
    // (T_LV 3133 K, Table 1, constant/slmProperties Tboil).
    let t_max = log
        .lines()
        .filter(|l| l.starts_with("slmFlow:"))
        .filter_map(|l| l.split_whitespace().find_map(|w| w.strip_prefix("maxT=")))
        .filter_map(|v| v.parse::<f64>().ok())
        .fold(f64::NAN, f64::max);
    assert!(t_max < 3133.0, "peak temperature {t_max} K: boiling, the premise of the checks below fails");
    // The load in the coupling step of the first melt event. The new melt starts at rest (it
    // was a particle moving at mm/s). On a particle it touches, its Laplace pressure (2
    // sigma/R ~ 1e5 Pa) pushes the particle away from the melt (the pressure part points
    // away from it); the surface tension at the same interface balances that push. What may
    // remain of the push is the capillary flow that starts within the step, rho u^2/2 at
    // u <= 2.6 m/s: <= 15 % of 2 sigma/R. So the sent load's component along the pressure
    // part is at most 15 % of it. Without the surface forces in the load (surfaceForcesOnParticles
    // no) sent = pressure, 5e3-2e4 times the particles' weight, and they flew off at
    // 0.5-3.5 m/s: this is the check that catches it.
    // The other way, toward the melt, the wetting melt pulls the particle along the contact
    // line (a liquid bridge); that pull is physics, bounded by the largest capillary force on
    // a sphere, 2 pi sigma R (complete wetting, the bridge at the equator; Israelachvili,
    // Intermolecular and Surface Forces, 3rd ed. 2011, section 17.4). With the walled bed of
    // issue 10 item 5 the first melt (particle 122, r 18 um) wets its neighbour 28 (r 24 um):
    // pressure 1.13e-5 N away, surface 1.53e-5 N toward, sent 4.0e-6 N toward the melt.
    let sigma: f64 = entry(&case.join("CFD/constant/transportProperties"), "sigma").parse().unwrap();
    let radii: std::collections::HashMap<i64, f64> = particle_rows(&case).into_iter().map(|r| (r.1, r.3)).collect();
    let first_melt = log.lines().position(|l| l.starts_with("Melt: particle")).expect("no melt event");
    let mut checked = 0;
    let lines = log.lines().skip(first_melt).skip_while(|l| !l.starts_with("particleLoad "));
    for l in lines.take_while(|l| l.starts_with("particleLoad ")) {
        let vector = |key: &str| -> [f64; 3] {
            let v = l.split(&format!("{key}=(")).nth(1).and_then(|r| r.split(')').next()).unwrap();
            let c: Vec<f64> = v.split_whitespace().map(|x| x.parse::<f64>().unwrap()).collect();
            [c[0], c[1], c[2]]
        };
        let norm = |v: [f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        let f_w: f64 = l.split_whitespace().find_map(|w| w.strip_prefix("F/W=")).unwrap().parse().unwrap();
        let id: i64 = l.split_whitespace().find_map(|w| w.strip_prefix("id=")).unwrap().parse().unwrap();
        let (pressure, sent) = (vector("pressure"), vector("sent"));
        let weight = norm(sent) / f_w;
        // Only the particles the melt touches: a pressure part above 100 weights comes from
        // the melt (buoyancy in the gas is 1/4420 of a weight)
        if norm(pressure) > 100.0 * weight {
            let push = (0..3).map(|i| sent[i] * pressure[i]).sum::<f64>() / norm(pressure);
            assert!(push < 0.15 * norm(pressure), "unbalanced push away from the melt after the first melt event ({push:e} N): {l}");
            let r = radii[&id];
            let capillary = 2.0 * std::f64::consts::PI * sigma * r;
            assert!(norm(sent) < capillary, "load {:e} N above the largest capillary force 2 pi sigma R = {capillary:e} N: {l}", norm(sent));
            checked += 1;
        }
    }
    assert!(checked >= 1, "no particle touched by the first melt event in the particleLoad lines");
    // And none rose by more than its diameter (summary: particles_ejected). Gas drag on a dry
    // particle is a few weights at 1 m/s of gas and melt pulls the particles it touches in,
    // so a rise of a diameter within 0.15 ms (>= 0.12-0.37 m/s upwards for r = 9-28 um) is
    // a throw. (The old load came to 0.98 diameters, id 132, within these 15 steps, and
    // to 13 particles over the 28 steps of the main job: the balance check above is the
    // one that catches it here.)
    assert_eq!(scene["particles_ejected"].as_i64().unwrap(), 0, "particles thrown out of the bed");
}

/// The last particle of a scene melts: LIGGGHTS 3.8 cannot run (nor, with this script, write
/// a restart) without atoms, so slm-dem stops running it and keeps the DEM clock; the coupled
/// run goes on to its end with no particle. The ib-melt case (a cold particle in a 2100 K
/// bath, melted at about 2.5e-4 s) without the second particle it keeps outside the CFD box.
#[test]
fn the_run_goes_on_after_the_last_particle_melts() {
    let (_d, case) = scratch_case("validation/ibMelt");
    let script = case.join("DEM/in.liggghts_run");
    let text = std::fs::read_to_string(&script).unwrap();
    let one: String = text.lines().filter(|l| !l.starts_with("create_atoms    1 single 3.6e-4")).map(|l| format!("{l}\n")).collect();
    assert_eq!(one.matches("create_atoms").count(), 1, "the script's second particle not found");
    std::fs::write(&script, one).unwrap();
    let o = run(&["run", case.to_str().unwrap(), "--quiet"]);
    let out = text_of(&o);
    assert!(o.status.success(), "run failed:\n{out}");
    assert!(!out.contains("non-zero"), "a program exited with an error:\n{out}");
    let s = summary(&case);
    assert_eq!(s["steps_completed"], 30);
    let steps = s["steps"].as_array().unwrap();
    let melted: i64 = steps.iter().map(|x| x["n_melted"].as_i64().unwrap()).sum();
    assert_eq!(melted, 1, "the particle did not melt");
    let last = steps.last().unwrap();
    assert_eq!(last["n_particles"].as_i64().unwrap(), 0);
    // The DEM clock went on: the run ended at endTime, 3e-4 s
    assert!((s["t_completed"].as_f64().unwrap() - 3e-4).abs() < 1e-12);
    let dem_log = std::fs::read_to_string(case.join("log.slm-dem")).unwrap();
    assert!(dem_log.contains("no particle left"), "slm-dem did not note the empty scene:\n{dem_log}");
    assert!(!dem_log.contains("ERROR"), "slm-dem failed:\n{dem_log}");
}

fn text_of(o: &std::process::Output) -> String {
    format!("{}{}", String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr))
}

#[test]
fn the_coupled_track_on_two_cfd_ranks_loads_the_particles_as_on_one() {
    // The first 4 coupling steps of the main job, serial and on 2 CFD ranks (simple split
    // in x through the bed): the particles straddling the processor boundary take the
    // neighbour cells' U, p, mu and grad U there, so every particle's load must be the
    // serial one. What may differ is the linear solvers' round-off (sums in another order):
    // measured 1.3e-6 of the largest force; bound 1e-4. A load that took the processor
    // patch's own values (p there is p_rgh + rho g.h at the face) or no neighbour at all
    // differs by the pressure across one cell, percents of the load.
    let (_d, a) = scratch_case("singleTrack");
    let o = run(&["powder", a.to_str().unwrap(), "-q"]);
    assert!(o.status.success(), "powder failed:\n{}", text(&o));
    // The same bed for both (the tutorial as it is, with the bed that powder wrote)
    let (_d2, b) = scratch_case("singleTrack");
    copy_tree(&a.join("DEM/bed"), &b.join("DEM/bed"));
    for case in [&a, &b] {
        for f in ["endTime", "writeInterval"] {
            set_entry(&case.join("CFD/system/controlDict"), f, "4e-5");
        }
    }
    for (case, procs) in [(&a, "1"), (&b, "2")] {
        let o = run(&["run", case.to_str().unwrap(), "--quiet", "--cfd-procs", procs]);
        assert!(o.status.success(), "run on {procs} CFD ranks failed:\n{}", text(&o));
    }
    let (sa, sb) = (summary(&a), summary(&b));
    assert_eq!(sb["programs"]["slmFoam"]["ranks"], 2);
    let loads = |s: &serde_json::Value| -> Vec<(i64, [f64; 3])> {
        s["last_exchange"]["particles"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| {
                let f = p["force"].as_array().unwrap();
                (p["id"].as_i64().unwrap(), [0, 1, 2].map(|i| f[i].as_f64().unwrap()))
            })
            .collect()
    };
    let (la, lb) = (loads(&sa), loads(&sb));
    assert_eq!(la.len(), lb.len());
    let fmax = la.iter().map(|(_, f)| f.iter().map(|x| x * x).sum::<f64>().sqrt()).fold(0.0, f64::max);
    assert!(fmax > 0.0, "no load on any particle");
    for ((ia, fa), (ib, fb)) in la.iter().zip(&lb) {
        assert_eq!(ia, ib);
        let d = (0..3).map(|i| (fa[i] - fb[i]).powi(2)).sum::<f64>().sqrt();
        assert!(d <= 1e-4 * fmax, "particle {ia}: load {fb:?} on 2 ranks, {fa:?} serial (largest load {fmax:e} N)");
    }
    let ea = sa["scene"]["laser_energy_absorbed_j"].as_f64().unwrap();
    let eb = sb["scene"]["laser_energy_absorbed_j"].as_f64().unwrap();
    assert!((ea - eb).abs() <= 1e-6 * ea, "absorbed {eb} J on 2 ranks, {ea} J serial");
}
