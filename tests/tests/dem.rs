//! DEM: the DEM validations as a user runs them, the powder-bed command, and bad
//! DEM input: a LIGGGHTS script error surfaces with LIGGGHTS's own message and the line
//! (never a hang), particles outside the domain or with a non-positive radius are refused
//! with their ids.

use slm_tests::*;
use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

/// `slm-couple args...`, killed (and the test failed) if it takes longer than `limit`.
fn run_within(args: &[&str], limit: Duration) -> Output {
    let mut c = Command::new(slm_couple());
    foam_env(&mut c).args(args).stdout(Stdio::piped()).stderr(Stdio::piped());
    let mut child = c.spawn().unwrap();
    let t0 = Instant::now();
    loop {
        if child.try_wait().unwrap().is_some() {
            return child.wait_with_output().unwrap();
        }
        if t0.elapsed() > limit {
            child.kill().ok();
            let o = child.wait_with_output().unwrap();
            panic!("slm-couple {args:?} did not end within {limit:?} (a hang):\n{}", text(&o));
        }
        std::thread::sleep(Duration::from_millis(50));
    }
}

fn validate(name: &str) {
    let o = run_within(&["validate", name, "--quick"], Duration::from_secs(300));
    let out = String::from_utf8_lossy(&o.stdout).to_string();
    let lines: Vec<&str> = out.lines().filter(|l| l.starts_with(name)).collect();
    assert!(!lines.is_empty(), "no figure lines:\n{}", text(&o));
    for l in &lines {
        assert!(l.ends_with(" PASS"), "{l}\n{}", text(&o));
    }
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
}

#[test]
fn validate_dem_motion() {
    validate("dem-motion");
}

#[test]
fn validate_dem_delete() {
    validate("dem-delete");
}

#[test]
fn validate_dem_gather() {
    validate("dem-gather");
}

#[test]
fn validate_dem_bed() {
    validate("dem-bed");
}

/// A scratch fallingParticles without outputs of runs made in the source tree.
fn clean_falling_particles() -> (tempfile::TempDir, std::path::PathBuf) {
    let (d, case) = scratch_case("fallingParticles");
    for e in std::fs::read_dir(case.join("CFD")).unwrap().flatten() {
        let n = e.file_name().to_string_lossy().to_string();
        if (n.parse::<f64>().is_ok() && n != "0") || n.starts_with("processor") || n.starts_with("log.") {
            if e.path().is_dir() {
                std::fs::remove_dir_all(e.path()).unwrap();
            } else {
                std::fs::remove_file(e.path()).unwrap();
            }
        }
    }
    for rel in ["summary.json", ".slm-couple", "DEM/post"] {
        let p = case.join(rel);
        if p.is_dir() {
            std::fs::remove_dir_all(&p).unwrap();
        } else if p.exists() {
            std::fs::remove_file(&p).unwrap();
        }
    }
    (d, case)
}

fn line_of(file: &Path, needle: &str) -> usize {
    std::fs::read_to_string(file).unwrap().lines().position(|l| l.contains(needle)).unwrap() + 1
}

#[test]
fn liggghts_script_error_surfaces_with_its_message_and_line() {
    let (_d, case) = clean_falling_particles();
    let f = case.join("DEM/in.liggghts_run");
    let s = std::fs::read_to_string(&f).unwrap().replace("fix             integr all nve/sphere", "fix             integr all nve/spheer");
    std::fs::write(&f, s).unwrap();
    let line = line_of(&f, "nve/spheer");
    let o = run_within(&["run", case.to_str().unwrap(), "--quiet"], Duration::from_secs(120));
    let t = text(&o);
    assert!(matches!(o.status.code(), Some(c) if c != 0), "expected a failure:\n{t}");
    assert!(t.contains("Invalid fix style"), "LIGGGHTS's own message is missing:\n{t}");
    assert!(t.contains(&format!("in.liggghts_run, line {line}")), "the script line ({line}) is not named:\n{t}");
    assert!(t.contains("nve/spheer"), "{t}");
}

#[test]
fn particles_outside_the_domain_or_with_non_positive_radius_are_refused_with_ids() {
    let (_d, case) = clean_falling_particles();
    let f = case.join("DEM/in.liggghts_run");
    let s = std::fs::read_to_string(&f).unwrap().replace(
        "velocity        all set 0.0 0.0 0.0 units box",
        "velocity        all set 0.0 0.0 0.0 units box\nset             atom 3 z 5e-3\nset             atom 6 z -1e-4\nset             atom 5 diameter 0.0",
    );
    std::fs::write(&f, s).unwrap();
    let o = run_within(&["run", case.to_str().unwrap(), "--quiet"], Duration::from_secs(120));
    let t = text(&o);
    assert!(matches!(o.status.code(), Some(c) if c != 0), "expected a refusal:\n{t}");
    assert!(t.contains("2 particle(s) outside the domain") && t.contains("ids 3, 6"), "{t}");
    assert!(t.contains("1 particle(s) with non-positive radius: ids 5"), "{t}");
}

#[test]
fn powder_bed_is_made_refused_twice_and_read_by_the_coupled_run() {
    let (_d, case) = scratch_case("powderBed");
    let c = case.to_str().unwrap();
    let o = run_within(&["powder", c], Duration::from_secs(300));
    let t = text(&o);
    assert_eq!(o.status.code(), Some(0), "{t}");
    for f in ["DEM/bed/restart.bed", "DEM/bed/bed.data", "DEM/bed/powder.json", "pictures/psd.png"] {
        assert!(case.join(f).is_file(), "{f} not written:\n{t}");
    }
    let rep: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(case.join("DEM/bed/powder.json")).unwrap()).unwrap();
    let n = rep["n_particles"].as_u64().unwrap();
    assert!((100..1000).contains(&n), "{n} particles");
    let phi = rep["packing_fraction"].as_f64().unwrap();
    // The whole layer, substrate wall and free surface included: looser than the bulk.
    assert!((0.40..0.64).contains(&phi), "packing fraction {phi}");
    assert!(rep["settled"].as_bool().unwrap());

    // A second run would overwrite the bed: refused, nothing changed.
    let before = snapshot(&case);
    let o = run_within(&["powder", c], Duration::from_secs(60));
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(text(&o).contains("--overwrite"), "{}", text(&o));
    assert_eq!(before, snapshot(&case));

    // A bed file slm-couple did not write is never replaced, not even with --overwrite.
    std::fs::write(case.join("DEM/bed/mine.txt"), "user file").unwrap();
    let o = run_within(&["powder", c, "--overwrite"], Duration::from_secs(60));
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(text(&o).contains("DEM/bed/mine.txt"), "{}", text(&o));
    std::fs::remove_file(case.join("DEM/bed/mine.txt")).unwrap();

    // The coupled run reads the bed (its pictures/psd.png is not a run output).
    let o = run_within(&["run", c, "--quiet"], Duration::from_secs(300));
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let s = summary(&case);
    let parts = s["last_exchange"]["particles"].as_array().unwrap().len() as u64;
    assert_eq!(parts, n, "the coupled run does not hold the bed's particles");
}
