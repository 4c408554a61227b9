//! The test command's own arrangement (scripts/test.sh): the tests named in
//! tests/run-alone.txt run one at a time after the others, which run two at a time. A name
//! there that is no test of the suite (renamed, removed, mistyped) would leave a test that
//! keeps both cores busy running beside another, so each name must be a test here.

use slm_tests::repo;

#[test]
fn every_test_listed_to_run_alone_is_a_test_of_the_suite() {
    let list_path = repo().join("tests/run-alone.txt");
    let list = std::fs::read_to_string(&list_path).unwrap();
    let names: Vec<&str> = list.lines().filter_map(|l| l.split('#').next().unwrap().split_whitespace().next()).collect();
    assert!(!names.is_empty(), "{}: no test named", list_path.display());
    let mut sources = Vec::new();
    for e in std::fs::read_dir(repo().join("tests/tests")).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "rs") {
            sources.push(std::fs::read_to_string(&p).unwrap());
        }
    }
    for n in &names {
        let decl = format!("fn {n}()");
        // a #[test] among the lines just before the declaration (doc comments and #[ignore] between)
        let is_test = sources.iter().any(|s| {
            let lines: Vec<&str> = s.lines().collect();
            lines.iter().enumerate().any(|(i, l)| l.trim_start().starts_with(&decl) && lines[i.saturating_sub(3)..i].iter().any(|a| a.trim() == "#[test]"))
        });
        assert!(is_test, "{}: `{n}` is not a #[test] fn in tests/tests/*.rs", list_path.display());
    }
    let mut sorted = names.clone();
    sorted.sort();
    sorted.dedup();
    assert_eq!(sorted.len(), names.len(), "{}: a name is listed twice", list_path.display());
}
