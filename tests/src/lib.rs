//! Helpers for the integration tests: the built programs, scratch copies of tutorial
//! cases, and running `slm-couple` as a user would.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

pub fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().to_path_buf()
}

/// The slm-couple binary built by scripts/setup.sh (release profile).
pub fn slm_couple() -> PathBuf {
    let p = repo().join("target/release/slm-couple");
    assert!(p.is_file(), "{} is not built: run scripts/setup.sh", p.display());
    p
}

pub fn copy_tree(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let dst = to.join(e.file_name());
        if e.file_type().unwrap().is_dir() {
            copy_tree(&e.path(), &dst);
        } else {
            std::fs::copy(e.path(), dst).unwrap();
        }
    }
}

/// A scratch copy of tutorials/<name>.
pub fn scratch_case(name: &str) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::Builder::new().prefix("slm-test-").tempdir().unwrap();
    let case = dir.path().join(name);
    copy_tree(&repo().join("tutorials").join(name), &case);
    (dir, case)
}

pub fn foam_env(cmd: &mut Command) -> &mut Command {
    cmd.env("WM_PROJECT_DIR", "/usr/share/openfoam").env("OMPI_ALLOW_RUN_AS_ROOT", "1").env("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
}

pub fn run(args: &[&str]) -> Output {
    let mut c = Command::new(slm_couple());
    foam_env(&mut c).args(args);
    c.output().unwrap()
}

/// A site directory whose etc/controlDict sets foamDictionary's `writePrecision` (OpenFOAM's
/// 6 digits round every number of a file it writes back, and every value it prints), as the
/// driver's (driver/src/env.rs `foam_dictionary_command`): 15 digits.
fn foam_dictionary() -> Command {
    static SITE: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    let site = SITE.get_or_init(|| {
        let site = std::env::temp_dir().join(format!("slm-tests-foam-site-{}-15", unsafe { libc::getuid() }));
        let dict = site.join("etc/controlDict");
        let text = "FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }\nInfoSwitches { writePrecision 15; }\n";
        if std::fs::read_to_string(&dict).ok().as_deref() != Some(text) {
            let tmp = dict.with_extension(format!("tmp{}", std::process::id()));
            std::fs::create_dir_all(dict.parent().unwrap()).unwrap();
            std::fs::write(&tmp, text).unwrap();
            std::fs::rename(&tmp, &dict).unwrap();
        }
        site
    });
    let mut c = Command::new("foamDictionary");
    foam_env(&mut c).env("WM_PROJECT_SITE", site);
    c
}

/// Set a dictionary entry with OpenFOAM's own foamDictionary.
pub fn set_entry(file: &Path, entry: &str, value: &str) {
    let st = foam_dictionary().args(["-entry", entry, "-set", value]).arg(file).output().unwrap();
    assert!(st.status.success(), "foamDictionary -set {entry} {value} {}: {}", file.display(), String::from_utf8_lossy(&st.stderr));
}

/// Set `name value;` of a blockMeshDict macro line (foamDictionary -set would write the
/// expanded vertices back and freeze them).
pub fn set_block_macro(file: &Path, name: &str, value: &str) {
    let text = std::fs::read_to_string(file).unwrap();
    let mut found = false;
    let out: Vec<String> = text
        .lines()
        .map(|l| {
            if !found && l.split_whitespace().next() == Some(name) && l.trim_end().ends_with(';') {
                found = true;
                format!("{name} {value};")
            } else {
                l.to_string()
            }
        })
        .collect();
    assert!(found, "no macro {name} in {}", file.display());
    std::fs::write(file, out.join("\n") + "\n").unwrap();
}

/// tutorials/validation/barePlate as the CFD/ of a coupled case without particles
/// (`dem no`, couplingInterval 5e-5 s) in `dir/name`; returns the case's root.
pub fn coupled_bare_plate(dir: &Path, name: &str) -> PathBuf {
    let root = dir.join(name);
    let cfd = root.join("CFD");
    copy_tree(&repo().join("tutorials/validation/barePlate"), &cfd);
    std::fs::remove_file(cfd.join("Allpre")).ok();
    std::fs::write(
        cfd.join("constant/couplingProperties"),
        "FoamFile { version 2.0; format ascii; class dictionary; object couplingProperties; }\ncouplingInterval 5e-5;\ndem no;\n",
    )
    .unwrap();
    root
}

/// The 30 um Ti-6Al-4V foil of tests/tests/plan.rs (the bare-plate scene as a coupled case
/// without particles, `dem no`, in `dir/name`): 0.25 x 0.1 mm, 10 um cells, 20 um of gas,
/// an insulated bottom, `power` W at 0.3 m/s in two passes 20 um apart, under
/// `physics { auto yes; }`, 1e-3 s.
pub fn foil_case(dir: &Path, name: &str, power: &str) -> PathBuf {
    let root = coupled_bare_plate(dir, name);
    let cfd = root.join("CFD");
    let b = cfd.join("system/blockMeshDict");
    for (k, v) in [("nx", "25"), ("ny", "10"), ("nz", "5"), ("xmax", "0.25"), ("ymax", "0.1"), ("zmin", "-0.03"), ("zmax", "0.02")] {
        set_block_macro(&b, k, v);
    }
    let s = cfd.join("constant/slmProperties");
    set_entry(&s, "physics", "{ auto yes; }");
    set_entry(&s, "laser/power", power);
    set_entry(&s, "laser/path", "{ type tracks; start (5e-5 0); end (2e-4 0); speed 0.3; nTracks 2; hatch 2e-5; bidirectional yes; }");
    // what recoil reads (Table 1; materialProperties Ti6Al4V)
    for (k, v) in [("Lv", "4.7e6"), ("molarMass", "0.0446"), ("Tboil", "3133"), ("p0", "101325")] {
        set_entry(&s, &format!("flow/{k}"), v);
    }
    let c = cfd.join("system/controlDict");
    set_entry(&c, "endTime", "1e-3");
    set_entry(&c, "writeInterval", "1e-3");
    root
}

/// Every file below `dir` with its size and modification time, to prove nothing changed.
pub fn snapshot(dir: &Path) -> Vec<(PathBuf, u64, std::time::SystemTime)> {
    let mut out = Vec::new();
    fn walk(d: &Path, out: &mut Vec<(PathBuf, u64, std::time::SystemTime)>) {
        for e in std::fs::read_dir(d).unwrap().flatten() {
            let m = e.metadata().unwrap();
            if m.is_dir() {
                out.push((e.path(), 0, m.modified().unwrap()));
                walk(&e.path(), out);
            } else {
                out.push((e.path(), m.len(), m.modified().unwrap()));
            }
        }
    }
    walk(dir, &mut out);
    out.sort();
    out
}

pub fn summary(case: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(case.join("summary.json")).unwrap()).unwrap()
}

pub fn text(o: &Output) -> String {
    format!("{}{}", String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr))
}

/// The value of a dictionary entry, read with OpenFOAM's own foamDictionary.
pub fn entry(file: &Path, entry: &str) -> String {
    let o =
        foam_dictionary().current_dir(file.parent().unwrap()).env("PWD", file.parent().unwrap()).args(["-entry", entry, "-value"]).arg(file).output().unwrap();
    assert!(o.status.success(), "foamDictionary -entry {entry} {}", file.display());
    String::from_utf8_lossy(&o.stdout).trim().to_string()
}

/// couplingInterval of a case, s.
pub fn coupling_interval(case: &Path) -> f64 {
    entry(&case.join("CFD/constant/couplingProperties"), "couplingInterval").parse().unwrap()
}

/// slmFoam built by scripts/setup-openfoam.sh.
pub fn slm_foam() -> PathBuf {
    let p = repo().join("build/bin/slmFoam");
    assert!(p.is_file(), "{} is not built: run scripts/setup-openfoam.sh", p.display());
    p
}

/// Run an OpenFOAM program (by path or name) in `case` with args; returns its output.
pub fn foam_in(case: &Path, program: &Path, args: &[&str]) -> Output {
    let mut c = Command::new(program);
    foam_env(&mut c).current_dir(case).env("PWD", case).args(args);
    c.output().unwrap()
}

/// Run `slm-couple validate NAME --quick`; assert it succeeded and that it printed at
/// least `min_lines` figure lines, every one PASS. Returns the figure lines.
pub fn validate_quick(name: &str, min_lines: usize) -> Vec<String> {
    let o = run(&["validate", name, "--quick"]);
    let t = text(&o);
    let lines: Vec<String> = String::from_utf8_lossy(&o.stdout).lines().filter(|l| l.starts_with(&format!("{name} "))).map(String::from).collect();
    assert!(o.status.success(), "slm-couple validate {name} --quick failed:\n{t}");
    assert!(lines.len() >= min_lines, "expected {min_lines} figure lines from {name}, got:\n{t}");
    for l in &lines {
        assert!(l.ends_with(" PASS"), "{l}");
    }
    lines
}

/// The `value=` of a validation line.
pub fn figure_value(line: &str) -> f64 {
    line.split("value=").nth(1).and_then(|s| s.split_whitespace().next()).and_then(|v| v.parse().ok()).unwrap_or(f64::NAN)
}

/// `slm-couple run CASE`, with SIGTERM sent while coupling step `step` (0-based) runs (a
/// scheduler's preemption in the middle of a run); the run's output after it ends.
pub fn run_stopped_by_sigterm_at_step(case: &Path, step: u32) -> Output {
    run_with_sigterm_at_step(case, &[], step)
}

/// The rows of a run's particles.csv as (step, id, centre, radius), in file order.
pub fn particle_rows(case: &Path) -> Vec<(i64, i64, [f64; 3], f64)> {
    let text = std::fs::read_to_string(case.join("particles.csv")).unwrap();
    text.lines()
        .skip(1)
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            let v = |i: usize| f[i].parse::<f64>().unwrap();
            (f[0].parse().unwrap(), f[2].parse().unwrap(), [v(3), v(4), v(5)], v(9))
        })
        .collect()
}

/// `slm-couple run CASE ARGS` (ARGS e.g. `--restart`, `--mpi-yield on`), stopped by SIGTERM
/// while coupling step `step` (0-based, counting the whole run across continued parts) runs.
pub fn run_with_sigterm_at_step(case: &Path, args: &[&str], step: u32) -> Output {
    use std::io::{BufRead, Read};
    let mut c = Command::new(slm_couple());
    foam_env(&mut c).args(["run", case.to_str().unwrap(), "--progress-every", "1"]).args(args);
    c.stdout(std::process::Stdio::piped()).stderr(std::process::Stdio::piped());
    // The driver's own progress line after `step` steps (or, for a continued run's first
    // step, its "step K/N from the checkpoint" line), on its unbuffered stderr: the signal
    // then comes while step `step` (0-based) runs. slmFoam's log reaches its file in blocks,
    // seconds late on a fast case, so it is no clock to stop by.
    let marker = format!("slm-couple: step {step}/");
    let mut child = c.spawn().unwrap();
    let mut out = child.stdout.take().unwrap();
    let stdout = std::thread::spawn(move || {
        let mut b = Vec::new();
        out.read_to_end(&mut b).ok();
        b
    });
    let (tx, rx) = std::sync::mpsc::channel();
    let err = std::io::BufReader::new(child.stderr.take().unwrap());
    let stderr = std::thread::spawn(move || {
        let mut b = Vec::new();
        for line in err.split(b'\n').map_while(Result::ok) {
            if line.starts_with(marker.as_bytes()) {
                tx.send(()).ok();
            }
            b.extend_from_slice(&line);
            b.push(b'\n');
        }
        b
    });
    // 2-rank steps of the flow take up to a minute each under this machine's load
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(1200);
    loop {
        match rx.recv_timeout(std::time::Duration::from_millis(100)) {
            Ok(()) => break,
            Err(_) => {
                assert!(std::time::Instant::now() < deadline, "{}: the driver did not report step {step}", case.display());
                assert!(child.try_wait().unwrap().is_none(), "{}: the run ended before the signal", case.display());
            }
        }
    }
    unsafe { libc::kill(child.id() as i32, libc::SIGTERM) };
    let status = child.wait().unwrap();
    Output { status, stdout: stdout.join().unwrap(), stderr: stderr.join().unwrap() }
}
