//! `slm-couple study`: the eagar-tsai case over meshes (rows in order of cost, errors
//! against the Eagar-Tsai reference; the long form checks the observed order and the
//! Richardson value), a study in which one run fails, and bad input.

use slm_tests::*;
use std::path::{Path, PathBuf};

fn eagar_tsai() -> PathBuf {
    repo().join("tutorials/validation/eagarTsai")
}

fn study(args: &[&str]) -> (std::process::Output, tempfile::TempDir, PathBuf) {
    let d = tempfile::Builder::new().prefix("slm-study-").tempdir().unwrap();
    let out = d.path().join("study");
    let mut a = vec!["study"];
    a.extend_from_slice(args);
    let o_s = out.to_string_lossy().to_string();
    a.extend_from_slice(&["--out", &o_s]);
    (run(&a), d, out)
}

fn json(out: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(out.join("study.json")).unwrap()).unwrap()
}

fn f(v: &serde_json::Value, path: &[&str]) -> f64 {
    let mut x = v;
    for p in path {
        x = &x[*p];
    }
    x.as_f64().unwrap_or_else(|| panic!("{path:?} is not a number in {v}"))
}

/// The case's files, to check that the study leaves the user's case as it was.
fn snapshot(case: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    let mut v = Vec::new();
    fn walk(p: &Path, v: &mut Vec<(PathBuf, Vec<u8>)>) {
        for e in std::fs::read_dir(p).unwrap() {
            let e = e.unwrap();
            if e.file_type().unwrap().is_dir() {
                walk(&e.path(), v);
            } else {
                v.push((e.path(), std::fs::read(e.path()).unwrap()));
            }
        }
    }
    walk(case, &mut v);
    v.sort();
    v
}

/// (a), quick form: 20 and 10 um cells (refine 1, 2).
#[test]
fn eagar_tsai_refine_1_2_rows_in_order_of_cost() {
    let before = snapshot(&eagar_tsai());
    let case = eagar_tsai().to_string_lossy().to_string();
    let (o, _d, out) = study(&[&case, "--vary", "refine=2,1"]);
    let t = text(&o);
    assert!(o.status.success(), "study failed:\n{t}");
    assert_eq!(snapshot(&eagar_tsai()), before, "the study changed the user's case");
    let v = json(&out);
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 2, "{t}");
    // given as 2,1: the table puts the cheaper mesh first, and the finer mesh costs more
    assert_eq!(rows[0]["refine"], 1, "{t}");
    assert_eq!(rows[1]["refine"], 2, "{t}");
    assert!(f(&rows[0], &["core_seconds"]) < f(&rows[1], &["core_seconds"]), "{t}");
    // the reference is the Eagar-Tsai pool of the case's laser and metal:
    // validation-targets.md's table gives 129 x 52 um at 200 W, 0.35, 0.8 m/s (to 1 um)
    assert!((f(&v, &["reference", "melt_pool_width"]) * 1e6 - 129.0).abs() < 1.0, "{t}");
    assert!((f(&v, &["reference", "melt_pool_depth"]) * 1e6 - 52.0).abs() < 1.0, "{t}");
    // the error against it falls with the mesh and is within the validation's 5 % at 10 um
    for m in ["melt_pool_width", "melt_pool_depth", "melt_pool_length"] {
        let (e1, e2) = (f(&rows[0], &["reference_error_pct", m]), f(&rows[1], &["reference_error_pct", m]));
        assert!(e2 < e1 && e2 < 5.0, "{m}: error {e1} % at refine 1, {e2} % at refine 2\n{t}");
    }
    let md = std::fs::read_to_string(out.join("study.md")).unwrap();
    assert!(md.contains("| run-02 | refine=1 |") && md.contains("| run-01 | refine=2 |"), "{md}");
    assert!(out.join("study.png").is_file() && out.join("runs/run-01/case/log.slmFoam").is_file());
}

/// (a), long form: 20, 10, 5 um (about 3 min here); docs/accuracy-cost.md has its result.
#[test]
#[ignore]
fn eagar_tsai_refine_1_2_4_order_and_richardson() {
    let case = eagar_tsai().to_string_lossy().to_string();
    let (o, _d, out) = study(&[&case, "--vary", "refine=1,2,4", "--target", "1"]);
    let t = text(&o);
    println!("{t}");
    assert!(o.status.success(), "study failed:\n{t}");
    let v = json(&out);
    let rows = v["rows"].as_array().unwrap();
    let refines: Vec<i64> = rows.iter().map(|r| r["refine"].as_i64().unwrap()).collect();
    assert_eq!(refines, vec![1, 2, 4], "rows in order of cost\n{t}");
    let c = &v["groups"][0]["convergence"]["melt_pool_width"];
    let p = c["order"].as_f64().unwrap_or(f64::NAN);
    assert!((1.0..=3.0).contains(&p), "observed order of the width {p}\n{t}");
    let w = f(c, &["richardson"]);
    let r = f(&v, &["reference", "melt_pool_width"]);
    assert!((w - r).abs() / r < 0.01, "Richardson width {w} vs Eagar-Tsai {r}\n{t}");
}

/// (e): one run fails (a scan path type slmFoam does not know); the study goes on and
/// the failed row says why (and --jobs 2 runs both at once).
#[test]
fn a_failed_run_is_a_row_with_its_error() {
    let case = eagar_tsai().to_string_lossy().to_string();
    // two at a time: the failed run ends while the other one is under way
    let (o, _d, out) = study(&[&case, "--vary", "constant/slmProperties:laser/path/type=zigzag,line", "--jobs", "2"]);
    let t = text(&o);
    assert_eq!(o.status.code(), Some(1), "a study with a failed run exits 1 once written:\n{t}");
    let v = json(&out);
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 2, "{t}");
    // the run that worked first, then the failed one, which names slmFoam's complaint
    assert_eq!(rows[0]["settings"]["constant/slmProperties:laser/path/type"], "line");
    assert!(rows[0]["ok"].as_bool().unwrap());
    assert!(f(&rows[0], &["reference_error_pct", "melt_pool_width"]) < 5.0, "{t}");
    assert!(!rows[1]["ok"].as_bool().unwrap());
    let e = rows[1]["error"].as_str().unwrap();
    assert!(e.contains("unknown scan path type 'zigzag'"), "{e}");
    let md = std::fs::read_to_string(out.join("study.md")).unwrap();
    assert!(md.contains("FAILED") && md.contains("zigzag"), "{md}");
}

/// Bad input: exit 2, the key named, nothing run (no output folder).
#[test]
fn bad_input_is_refused_before_anything_runs() {
    let et = eagar_tsai().to_string_lossy().to_string();
    let st = repo().join("tutorials/singleTrack").to_string_lossy().to_string();
    for (case, args, needles) in [
        (&et, vec!["--vary", "refin=1,2"], vec!["unknown key 'refin'", "did you mean 'refine'", "couplingInterval", "physics.TERM", "FILE:ENTRY"]),
        (&et, vec!["--vary", "refine=0.5,1"], vec!["refine", "'0.5' is below 1"]),
        (&et, vec!["--vary", "refine=1,two"], vec!["refine", "'two' is not a whole number"]),
        (&et, vec!["--vary", "maxCo=0.5,-1"], vec!["maxCo", "'-1' is not a number > 0"]),
        (&et, vec!["--vary", "physics.latenHeat=on,off"], vec!["physics.latenHeat", "no physics switch 'latenHeat'", "latentHeat"]),
        (&et, vec!["--vary", "physics.flow=maybe"], vec!["physics.flow", "'maybe' is not on or off"]),
        (&et, vec!["--vary", "couplingInterval=1e-5"], vec!["couplingInterval", "stand-alone"]),
        (&et, vec!["--vary", "constant/nothing:a/b=1"], vec!["constant/nothing:a/b", "no file"]),
        (&et, vec!["--vary", "refine=1,2", "--metric", "pool_width"], vec!["--metric 'pool_width'", "melt_pool_width"]),
        (&st, vec!["--vary", "nOuterCorrectors=1,1.5"], vec!["nOuterCorrectors", "'1.5' is not a whole number"]),
        (&st, vec!["--vary", "couplingInterval=1e-5,abc"], vec!["couplingInterval", "'abc' is not a number > 0"]),
        // the end time stays 2.8e-4 s: an interval that leaves a part-step is refused up front
        (&st, vec!["--vary", "couplingInterval=1e-5,3e-5"], vec!["couplingInterval", "3e-5 s does not divide the run time", "controlDict"]),
    ] {
        let mut a: Vec<&str> = vec![case.as_str()];
        a.extend(args.iter());
        let (o, _d, out) = study(&a);
        let t = text(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}:\n{t}");
        for n in needles {
            assert!(t.contains(n), "{args:?}: the error lacks '{n}':\n{t}");
        }
        assert!(!out.exists(), "{args:?}: the study wrote {} before refusing", out.display());
    }
}
