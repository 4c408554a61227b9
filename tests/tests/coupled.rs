//! The pipe, for real: LIGGGHTS particles go into slmFoam and numbers computed there come
//! back, under both launch modes, on 1 and 2 CFD ranks; a run protects results it did not
//! write; the program that waits does not spin a core.

use slm_tests::*;
use std::path::Path;
use std::process::Command;

fn run_ok(case: &Path, extra: &[&str]) -> serde_json::Value {
    let mut args = vec!["run", case.to_str().unwrap(), "--quiet"];
    args.extend_from_slice(extra);
    let o = run(&args);
    assert!(o.status.success(), "slm-couple run failed:\n{}", text(&o));
    summary(case)
}

/// (id, n_cells, solid_volume) of the last exchange.
fn cells(s: &serde_json::Value) -> Vec<(i64, i64, f64)> {
    s["last_exchange"]["particles"]
        .as_array()
        .expect("last_exchange")
        .iter()
        .map(|p| (p["id"].as_i64().unwrap(), p["n_cells"].as_i64().unwrap(), p["solid_volume"].as_f64().unwrap()))
        .collect()
}

#[test]
fn particle_cells_match_an_independent_count() {
    // The validation a user runs: slmFoam's count of cells inside each LIGGGHTS particle,
    // after the particles have moved, against a count from OpenFOAM's own cell centres.
    let o = run(&["validate", "particle-cells", "--quick"]);
    let t = text(&o);
    assert!(o.status.success(), "{t}");
    let line = t.lines().find(|l| l.contains("cells_covered")).expect("cells_covered line");
    assert!(line.ends_with("PASS"), "{line}");
    let value: f64 = line.split("value=").nth(1).unwrap().split_whitespace().next().unwrap().parse().unwrap();
    assert!(value > 0.0, "no cell was covered: {line}");
}

#[test]
fn mpirun_launch_gives_the_same_numbers_as_a_singleton() {
    let (_d1, a) = scratch_case("fallingParticles");
    let (_d2, b) = scratch_case("fallingParticles");
    let sa = run_ok(&a, &[]);
    let mut c = Command::new("mpirun");
    foam_env(&mut c).args(["-np", "1"]).arg(slm_couple()).args(["run", b.to_str().unwrap(), "--quiet"]);
    let o = c.output().unwrap();
    assert!(o.status.success(), "mpirun -np 1 slm-couple run failed:\n{}", text(&o));
    let sb = summary(&b);
    assert_eq!(sa["steps_completed"], sa["n_coupling_steps"]);
    assert_eq!(sb["steps_completed"], sb["n_coupling_steps"]);
    assert_eq!(cells(&sa), cells(&sb));
}

#[test]
fn two_cfd_ranks_paint_like_one() {
    let (_d1, a) = scratch_case("fallingParticles");
    let (_d2, b) = scratch_case("fallingParticles");
    let sa = run_ok(&a, &["--cfd-procs", "1"]);
    let sb = run_ok(&b, &["--cfd-procs", "2"]);
    assert_eq!(sb["programs"]["slmFoam"]["ranks"], 2);
    let (ca, cb) = (cells(&sa), cells(&sb));
    assert_eq!(ca.len(), cb.len());
    for (x, y) in ca.iter().zip(&cb) {
        assert_eq!((x.0, x.1), (y.0, y.1), "particle {} covers different cells on 2 ranks", x.0);
        assert!((x.2 - y.2).abs() <= 1e-9 * x.2.abs().max(1e-30), "solid volume of {} differs: {} vs {}", x.0, x.2, y.2);
    }
    assert!(ca.iter().map(|c| c.1).sum::<i64>() > 0);
}

#[test]
fn a_run_does_not_overwrite_results() {
    let (_d, case) = scratch_case("fallingParticles");
    run_ok(&case, &[]);
    let o = run(&["run", case.to_str().unwrap(), "--quiet"]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(text(&o).contains("--overwrite"), "{}", text(&o));
    run_ok(&case, &["--overwrite"]);
    // A result directory someone else made is never touched, even with --overwrite.
    std::fs::create_dir(case.join("CFD/0.5")).unwrap();
    std::fs::write(case.join("CFD/0.5/mine"), "x").unwrap();
    let o = run(&["run", case.to_str().unwrap(), "--quiet", "--overwrite"]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(text(&o).contains("CFD/0.5") && text(&o).contains("not written by slm-couple"), "{}", text(&o));
    assert!(case.join("CFD/0.5/mine").is_file());
}

#[test]
fn the_waiting_programs_do_not_spin() {
    // slm-dem waits while slmFoam works and the driver waits for both. A busy-polling
    // receive would give each about one core-second per wall second; the non-spinning
    // waits must keep them far below that. Bound: half the run's wall time.
    let (_d, case) = scratch_case("fallingParticles");
    let s = run_ok(&case, &[]);
    let wall = s["wall_seconds"].as_f64().unwrap();
    let dem_cpu: f64 = s["programs"]["slm-dem"]["user_cpu_seconds"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).sum();
    let dem_work = s["programs"]["slm-dem"]["working_wall_seconds"].as_f64().unwrap();
    let driver_cpu = s["programs"]["driver"]["user_cpu_seconds"][0].as_f64().unwrap();
    eprintln!("wall {wall:.2} s, slm-dem user CPU {dem_cpu:.2} s (working {dem_work:.2} s), driver user CPU {driver_cpu:.2} s");
    assert!(wall > 1.0, "run too short to tell spinning from waiting");
    assert!(dem_cpu - dem_work < 0.5 * (wall - dem_work), "slm-dem used {dem_cpu} s CPU in {wall} s");
    assert!(driver_cpu < 0.5 * wall, "the driver used {driver_cpu} s CPU in {wall} s");
}
