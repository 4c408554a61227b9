//! Case files through OpenFOAM: foamDictionary and macro edits, the OpenFOAM utilities
//! (blockMesh, setFields, decomposePar), and slmFoam run stand-alone (no DEM).

use crate::env::Environment;
use crate::error::Failure;
use crate::verify::harness::tutorials;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The shipped material library.
pub fn material_library() -> Result<PathBuf, Failure> {
    let t = tutorials()?;
    Ok(t.parent().unwrap().join("of-solver/materials/materialProperties"))
}

pub fn slm_foam_exe(env: &Environment) -> Result<PathBuf, Failure> {
    env.slm_foam.clone().ok_or_else(|| Failure::Environment("slmFoam not found (build it: scripts/setup-openfoam.sh)".into()))
}

/// Set an entry of a case file with foamDictionary.
pub fn set(case: &Path, file: &str, entry: &str, value: &str) -> Result<(), Failure> {
    set_entry(&case.join(file), entry, value)
}

/// Set a top-level `name value;` line of a case file by text (blockMeshDict macros:
/// foamDictionary would write the file back with its $macros expanded).
pub fn set_macro(case: &Path, file: &str, name: &str, value: &str) -> Result<(), Failure> {
    let path = case.join(file);
    let text = std::fs::read_to_string(&path)?;
    let mut found = false;
    let out: Vec<String> = text
        .lines()
        .map(|l| {
            let mut w = l.split_whitespace();
            if w.next() == Some(name) && l.trim_end().ends_with(';') && !found {
                found = true;
                format!("{name} {value};")
            } else {
                l.to_string()
            }
        })
        .collect();
    if !found {
        return Err(Failure::Entry { file: path, entry: name.into(), message: format!("no line '{name} ...;'") });
    }
    std::fs::write(&path, out.join("\n") + "\n")?;
    Ok(())
}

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
/// uses macros is refused here: set its macros by text (set_macro). In
/// other files (fvSolution's `$p_rgh`) the expansion leaves the same values, but a later
/// edit of the referenced entry no longer reaches the copies.
pub fn set_entry(file: &Path, entry: &str, value: &str) -> Result<(), Failure> {
    if file.file_name().is_some_and(|n| n == "blockMeshDict") && uses_macros(&std::fs::read_to_string(file)?) {
        return Err(Failure::Entry {
            file: file.to_path_buf(),
            entry: entry.into(),
            message: "not set with foamDictionary: it would expand the file's $macros and freeze the mesh; set the macro by text instead".into(),
        });
    }
    let env = crate::env::Environment::discover();
    let out = env.foam_dictionary_command(file.parent().unwrap_or(Path::new("/"))).args(["-entry", entry, "-set", value]).arg(file).output()?;
    if !out.status.success() {
        return Err(Failure::Entry {
            file: file.to_path_buf(),
            entry: entry.into(),
            message: format!("foamDictionary -set {value} failed: {}", String::from_utf8_lossy(&out.stderr)),
        });
    }
    Ok(())
}

/// An entry's value on one line (foamDictionary -value; a sub-dictionary in braces).
pub fn entry(file: &Path, e: &str) -> Result<String, Failure> {
    let env = crate::env::Environment::discover();
    let out = env.foam_dictionary_command(file.parent().unwrap_or(Path::new("/"))).args(["-entry", e, "-value"]).arg(file).output()?;
    let v = String::from_utf8_lossy(&out.stdout).trim().to_string();
    if !out.status.success() || v.is_empty() {
        return Err(Failure::Entry { file: file.to_path_buf(), entry: e.into(), message: "foamDictionary -value failed".into() });
    }
    Ok(v.split_whitespace().collect::<Vec<_>>().join(" "))
}

pub fn tool(case: &Path, name: &str, args: &[&str]) -> Result<(), Failure> {
    let env = Environment::discover();
    let out = crate::children::output(env.foam_command(&env.foam_tool(name), case).args(args))?;
    // kept as OpenFOAM's runApplication keeps it (the cell-count checks read log.blockMesh)
    std::fs::write(case.join(format!("log.{name}")), &out.stdout)?;
    if !out.status.success() {
        return Err(Failure::program(name, case, out.status, String::from_utf8_lossy(&out.stdout)));
    }
    Ok(())
}

/// blockMesh, 0.orig -> 0, setFields (if the case has a setFieldsDict), the material
/// library when the case has none, decomposePar for np > 1.
pub fn prepare(case: &Path, np: usize) -> Result<(), Failure> {
    if !case.join("constant/materialProperties").is_file() {
        std::fs::copy(material_library()?, case.join("constant/materialProperties"))?;
    }
    tool(case, "blockMesh", &[])?;
    let zero = case.join("0");
    if zero.exists() {
        std::fs::remove_dir_all(&zero)?;
    }
    crate::preprocess::copy_dir(&case.join("0.orig"), &zero)?;
    if case.join("system/setFieldsDict").is_file() {
        tool(case, "setFields", &[])?;
    }
    if np > 1 {
        set(case, "system/decomposeParDict", "numberOfSubdomains", &np.to_string())?;
        tool(case, "decomposePar", &["-force"])?;
    }
    Ok(())
}

/// Run slmFoam in the case (np ranks: mpirun -parallel); returns (log, wall seconds).
pub fn run_slm_foam(case: &Path, np: usize, extra: &[&str]) -> Result<(String, f64), Failure> {
    let env = Environment::discover();
    let exe = slm_foam_exe(&env)?;
    let t0 = Instant::now();
    let mut c = if np > 1 {
        let mut c = env.foam_command(Path::new("mpirun"), case);
        c.env("OMPI_ALLOW_RUN_AS_ROOT", "1").env("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1");
        c.args(["-np", &np.to_string(), "--oversubscribe", "-x", "WM_PROJECT_DIR"]).arg(&exe).arg("-parallel").args(extra);
        c
    } else {
        let mut c = env.foam_command(&exe, case);
        c.args(extra);
        c
    };
    // the log is written as the run goes, so that a long validation can be followed with
    // `tail -f` (SLM_KEEP_SCRATCH keeps the case); stderr beside it
    let (log_path, err_path) = (case.join("log.slmFoam"), case.join("log.slmFoam.stderr"));
    c.stdin(std::process::Stdio::null()).stdout(std::fs::File::create(&log_path)?).stderr(std::fs::File::create(&err_path)?);
    let progress = super::progress::Progress::follow("slmFoam".into(), log_path.clone(), super::progress::end_time(case));
    let status = crate::children::status(&mut c);
    drop(progress);
    let status = status?;
    let wall = t0.elapsed().as_secs_f64();
    let log = String::from_utf8_lossy(&std::fs::read(&log_path)?).to_string();
    if !status.success() {
        let tail: Vec<&str> = log.lines().rev().take(30).collect();
        let stderr = String::from_utf8_lossy(&std::fs::read(&err_path).unwrap_or_default()).to_string();
        let output = format!("{}\n{}", tail.into_iter().rev().collect::<Vec<_>>().join("\n"), stderr);
        return Err(Failure::program("slmFoam", case, status, output));
    }
    Ok((log, wall))
}

#[cfg(test)]
mod tests {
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
