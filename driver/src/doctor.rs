//! `slm-couple doctor`: what is installed and built, and for anything missing the one
//! command that fixes it.

use crate::env::Environment;
use std::path::Path;
use std::process::Command;

struct Check {
    what: &'static str,
    found: Option<String>,
    fix: String,
}

fn dpkg_version(pkg: &str) -> Option<String> {
    let out = Command::new("dpkg-query").args(["-W", "-f=${Status} ${Version}", pkg]).output().ok()?;
    let s = String::from_utf8_lossy(&out.stdout).to_string();
    s.starts_with("install ok installed").then(|| s.rsplit(' ').next().unwrap_or("").to_string())
}

fn first_line(cmd: &str, args: &[&str]) -> Option<String> {
    let out = Command::new(cmd).args(args).output().ok()?;
    let s = String::from_utf8_lossy(&out.stdout).to_string() + &String::from_utf8_lossy(&out.stderr);
    s.lines().find(|l| !l.trim().is_empty()).map(|l| l.trim().to_string())
}

fn file(p: &Path) -> Option<String> {
    p.exists().then(|| p.display().to_string())
}

/// Returns true when everything a run needs is there.
pub fn doctor(env: &Environment) -> bool {
    let setup = match &env.repo {
        Some(r) => format!("bash {}/scripts/setup.sh", r.display()),
        None => "bash scripts/setup.sh (in the slm-couple repository)".into(),
    };
    let apt = |p: &str| format!("apt-get install -y {p}   (or: {setup})");
    let checks = vec![
        Check {
            what: "OpenFOAM (Debian package openfoam)",
            found: dpkg_version("openfoam").map(|v| format!("v{v}, WM_PROJECT_DIR {}", env.wm_project_dir.display())),
            fix: apt("openfoam libopenfoam"),
        },
        Check { what: "OpenFOAM libraries", found: file(Path::new("/usr/lib/libfiniteVolume.so")), fix: apt("libopenfoam") },
        Check {
            what: "OpenFOAM etc/controlDict",
            found: file(&env.wm_project_dir.join("etc/controlDict")),
            fix: "export WM_PROJECT_DIR=/usr/share/openfoam".into(),
        },
        Check {
            what: "LIGGGHTS library (libliggghts-dev)",
            found: dpkg_version("libliggghts-dev").and_then(|v| file(Path::new("/usr/lib/x86_64-linux-gnu/libliggghts.so")).map(|f| format!("{v}, {f}"))),
            fix: apt("liggghts libliggghts-dev"),
        },
        Check { what: "MPI", found: first_line("mpirun", &["--version"]), fix: apt("openmpi-bin libopenmpi-dev") },
        Check { what: "slmFoam (built)", found: env.slm_foam.as_ref().map(|p| p.display().to_string()), fix: setup.clone() },
        Check { what: "slm-dem (built)", found: env.slm_dem.as_ref().map(|p| p.display().to_string()), fix: setup.clone() },
    ];
    let mut ok = true;
    for c in &checks {
        match &c.found {
            Some(f) => println!("ok       {:<38} {f}", c.what),
            None => {
                ok = false;
                println!("MISSING  {:<38} fix: {}", c.what, c.fix);
            }
        }
    }
    if ok {
        println!("everything slm-couple run needs is in place");
    }
    ok
}
