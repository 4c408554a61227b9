//! ParaView output (issue 12 test d): after a real run, CFD/case.foam is there, every
//! written CFD time has its particle VTK file, and the files hold the particles of the run
//! at that time: the count, the ids and the radii of particles.csv, and at the end those of
//! the last exchange in summary.json.

use slm_tests::*;
use std::collections::BTreeMap;
use std::path::Path;

/// (id -> (radius, position)) from a legacy-VTK polydata file of slm-couple.
fn read_vtk(path: &Path) -> BTreeMap<i64, (f64, [f64; 3])> {
    let s = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let lines: Vec<&str> = s.lines().collect();
    let section = |head: &str| lines.iter().position(|l| l.starts_with(head)).unwrap_or_else(|| panic!("{}: no {head}", path.display()));
    let n: usize = lines[section("POINTS")].split_whitespace().nth(1).unwrap().parse().unwrap();
    let pts: Vec<[f64; 3]> = lines[section("POINTS") + 1..][..n]
        .iter()
        .map(|l| {
            let v: Vec<f64> = l.split_whitespace().map(|x| x.parse().unwrap()).collect();
            [v[0], v[1], v[2]]
        })
        .collect();
    // SCALARS name type 1 / LOOKUP_TABLE default / n values
    let values = |name: &str| -> Vec<f64> { lines[section(&format!("SCALARS {name} ")) + 2..][..n].iter().map(|l| l.trim().parse().unwrap()).collect() };
    let ids = values("id");
    let radii = values("radius");
    assert_eq!(lines[section("VERTICES")], format!("VERTICES {n} {}", 2 * n));
    ids.iter().zip(radii).zip(pts).map(|((id, r), x)| (*id as i64, (r, x))).collect()
}

#[test]
fn case_foam_and_particle_files_hold_the_run() {
    let (_d, case) = scratch_case("fallingParticles");
    // Two written times (5e-4 and 1e-3 s) of the 1e-3 s run, 10 coupling steps.
    set_entry(&case.join("CFD/system/controlDict"), "writeInterval", "5e-4");
    let o = run(&["run", case.to_str().unwrap(), "--quiet"]);
    assert!(o.status.success(), "{}", text(&o));
    assert!(case.join("CFD/case.foam").is_file(), "no CFD/case.foam");
    // The run's own record: particles.csv rows at each time (t, id, x, y, z, ..., radius).
    let csv = std::fs::read_to_string(case.join("particles.csv")).unwrap();
    let rows: Vec<(f64, i64, f64)> = csv
        .lines()
        .skip(1)
        .map(|l| {
            let v: Vec<&str> = l.split(',').collect();
            (v[1].parse().unwrap(), v[2].parse().unwrap(), v[9].parse().unwrap())
        })
        .collect();
    let mut checked = 0;
    for t in ["0.0005", "0.001"] {
        assert!(case.join("CFD").join(t).is_dir(), "no time folder CFD/{t}");
        let vtk = read_vtk(&case.join(format!("paraview/particles_{t}.vtk")));
        let tv: f64 = t.parse().unwrap();
        let at: BTreeMap<i64, f64> = rows.iter().filter(|r| (r.0 - tv).abs() < 1e-9 * tv).map(|r| (r.1, r.2)).collect();
        assert!(!at.is_empty(), "particles.csv has no record at t = {t}");
        assert_eq!(vtk.len(), at.len(), "t = {t}: particle count");
        for (id, r) in &at {
            let (rv, _) = vtk.get(id).unwrap_or_else(|| panic!("t = {t}: particle {id} missing from the VTK file"));
            // Both printed with {:e} (shortest round-trip): the same number.
            assert_eq!(rv, r, "t = {t}: radius of particle {id}");
        }
        checked += 1;
    }
    assert_eq!(checked, 2);
    // The end against what came back from LIGGGHTS at the last exchange.
    let s = summary(&case);
    let last = read_vtk(&case.join("paraview/particles_0.001.vtk"));
    let ex = s["last_exchange"]["particles"].as_array().expect("last_exchange");
    assert_eq!(ex.len(), last.len());
    for p in ex {
        let id = p["id"].as_i64().unwrap();
        let (r, x) = last[&id];
        assert_eq!(r, p["radius"].as_f64().unwrap(), "radius of {id}");
        for k in 0..3 {
            // The exchange is sent before the DEM step of the last interval, the record after:
            // positions differ by that step's motion, less than a radius.
            assert!((x[k] - p["x"][k].as_f64().unwrap()).abs() < r, "position of {id}");
        }
    }
    let series = std::fs::read_to_string(case.join("paraview/particles.vtk.series")).unwrap();
    assert!(series.contains("\"particles_0.0005.vtk\"") && series.contains("\"particles_0.001.vtk\""), "{series}");
    // No laser path, no track metrics: `report` says so, naming the entry (exit 2).
    let o = run(&["report", case.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(text(&o).contains("laser/path"), "{}", text(&o));
}
