//! What validations and benchmarks share: a scratch copy of a tutorial case, a run of
//! `slm-couple run` on it as a separate process (the user's own code path), its summary.

use crate::error::Failure;
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

/// The repository's tutorials/ folder.
pub fn tutorials() -> Result<PathBuf, Failure> {
    let env = crate::env::Environment::discover();
    env.repo
        .map(|r| r.join("tutorials"))
        .filter(|t| t.is_dir())
        .ok_or_else(|| Failure::Environment("cannot find the tutorials/ folder (set SLM_COUPLE_HOME to the repository)".into()))
}

use crate::preprocess::copy_dir as copy_tree;

/// A scratch copy of tutorials/<rel>, removed when dropped unless SLM_KEEP_SCRATCH is set.
pub struct Scratch {
    pub dir: tempfile::TempDir,
    pub case: PathBuf,
}

impl Scratch {
    pub fn of(rel: &str) -> Result<Scratch, Failure> {
        let src = tutorials()?.join(rel);
        let dir = tempfile::Builder::new().prefix("slm-couple-").tempdir()?;
        let case = dir.path().join(Path::new(rel).file_name().unwrap());
        copy_tree(&src, &case)?;
        Ok(Scratch { dir, case })
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        if std::env::var_os("SLM_KEEP_SCRATCH").is_some() {
            let p = self.dir.path().to_path_buf();
            eprintln!("slm-couple: kept {}", p.display());
            std::mem::forget(std::mem::replace(&mut self.dir, tempfile::tempdir().unwrap()));
        }
    }
}

/// Run `slm-couple run case args...`; returns (summary.json, wall seconds).
pub fn run_case(case: &Path, args: &[&str]) -> Result<(Value, f64), Failure> {
    let exe = std::env::current_exe()?;
    let t0 = Instant::now();
    let out = Command::new(exe).arg("run").arg(case).args(args).arg("--quiet").output()?;
    let wall = t0.elapsed().as_secs_f64();
    if !out.status.success() {
        return Err(Failure::Run(format!(
            "slm-couple run {} failed ({}):\n{}",
            case.display(),
            out.status,
            String::from_utf8_lossy(&out.stderr)
        )));
    }
    let s = std::fs::read_to_string(case.join("summary.json"))?;
    let v: Value = serde_json::from_str(&s).map_err(|e| Failure::Run(format!("summary.json: {e}")))?;
    Ok((v, wall))
}

/// One validation figure, printed as the line architecture.md defines.
pub struct Figure {
    pub name: String,
    pub metric: String,
    pub value: f64,
    pub reference: f64,
    /// Relative error in %, or an absolute error when the reference is 0 (then in its unit).
    pub tolerance_pct: f64,
    pub wall: f64,
}

impl Figure {
    pub fn error_pct(&self) -> f64 {
        if self.reference == 0.0 {
            (self.value - self.reference).abs()
        } else {
            100.0 * (self.value - self.reference).abs() / self.reference.abs()
        }
    }

    pub fn pass(&self) -> bool {
        self.value.is_finite() && self.error_pct() <= self.tolerance_pct
    }

    pub fn line(&self) -> String {
        format!(
            "{} {} value={:.6e} reference={:.6e} error={:.3}% tolerance={}% wall={:.2}s {}",
            self.name,
            self.metric,
            self.value,
            self.reference,
            self.error_pct(),
            self.tolerance_pct,
            self.wall,
            if self.pass() { "PASS" } else { "FAIL" }
        )
    }
}

pub use crate::fields::cell_centres;

/// Whether dictionary text refers to a `$macro` outside comments.
fn uses_macros(text: &str) -> bool {
    // drop the /* ... */ comments, then each line's // tail
    let mut code = String::new();
    let mut rest = text;
    while let Some(i) = rest.find("/*") {
        code.push_str(&rest[..i]);
        rest = rest[i + 2..].find("*/").map_or("", |j| &rest[i + 2 + j + 2..]);
    }
    code.push_str(rest);
    code.lines().any(|l| {
        let b = l.split("//").next().unwrap_or("").as_bytes();
        b.windows(2).any(|w| w[0] == b'$' && (w[1].is_ascii_alphabetic() || w[1] == b'_' || w[1] == b'{'))
    })
}

/// Set a dictionary entry with OpenFOAM's own foamDictionary (`a/b` or `a.b` for
/// sub-dictionary entries).
///
/// foamDictionary writes the whole file back with its `$macro` references expanded. In a
/// blockMeshDict that freezes the geometry (a later edit of `L` or `n` changes nothing: the
/// settling-sphere mesh stayed at D/dx 8 for a session that way), so a blockMeshDict that
/// uses macros is refused here: set its macros by text (validations::heat::set_macro). In
/// other files (fvSolution's `$p_rgh`) the expansion leaves the same values, but a later
/// edit of the referenced entry no longer reaches the copies.
pub fn set_entry(file: &Path, entry: &str, value: &str) -> Result<(), Failure> {
    if file.file_name().is_some_and(|n| n == "blockMeshDict") && uses_macros(&std::fs::read_to_string(file)?) {
        return Err(Failure::Run(format!(
            "{}: not setting {entry} with foamDictionary: it would expand the file's $macros and freeze the mesh; set the macro by text instead",
            file.display()
        )));
    }
    let env = crate::env::Environment::discover();
    let out = env
        .foam_command(&env.foam_dictionary, file.parent().unwrap_or(Path::new("/")))
        .args(["-entry", entry, "-set", value])
        .arg(file)
        .output()?;
    if !out.status.success() {
        return Err(Failure::Run(format!(
            "foamDictionary -entry {entry} -set {value} failed on {}: {}",
            file.display(),
            String::from_utf8_lossy(&out.stderr)
        )));
    }
    Ok(())
}

#[cfg(test)]
mod macro_tests {
    use super::uses_macros;

    #[test]
    fn macros_are_found_outside_comments_only() {
        assert!(uses_macros("vertices ( (0 0 0) ($L 0 0) );"));
        assert!(uses_macros("p_rghFinal { $p_rgh; relTol 0; }"));
        assert!(!uses_macros("// ($L 0 0)\nconvertToMeters 1;"));
        assert!(!uses_macros("/* $L\n $n */ scale 1e-3;"));
        assert!(uses_macros("/* note */ n $n;"));
        assert!(!uses_macros("cost 5 $ per cell;"));
    }

    #[test]
    fn a_blockmeshdict_with_macros_is_refused() {
        let d = std::env::temp_dir().join(format!("slm-macro-test-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        let f = d.join("blockMeshDict");
        let text = "L 1;\nvertices ( (0 0 0) ($L 0 0) );\n";
        std::fs::write(&f, text).unwrap();
        let e = super::set_entry(&f, "L", "2").unwrap_err().to_string();
        assert!(e.contains("blockMeshDict") && e.contains("$macros"), "{e}");
        assert_eq!(std::fs::read_to_string(&f).unwrap(), text, "the file must be left as it was");
        std::fs::remove_dir_all(&d).unwrap();
    }
}
