//! The pre-processing a case needs before slmFoam starts, done with OpenFOAM's own
//! utilities, each recorded in the manifest and logged to case/log.<utility>:
//! blockMesh when there is no mesh, 0.orig -> 0 (and setFields) when there is no 0/,
//! decomposePar when slmFoam runs on more than one rank.

use crate::case::Case;
use crate::env::Environment;
use crate::error::Failure;
use crate::results::Manifest;
use std::path::Path;
use std::process::Stdio;

fn run_tool(env: &Environment, case: &Case, m: &mut Manifest, tool: &str, args: &[&str]) -> Result<(), Failure> {
    let log_rel = format!("log.{tool}");
    let log = case.root.join(&log_rel);
    m.record(log_rel)?;
    let f = std::fs::File::create(&log)?;
    let status = env
        .foam_command(&env.foam_tool(tool), &case.cfd)
        .args(args)
        .arg("-case")
        .arg(&case.cfd)
        .stdin(Stdio::null())
        .stdout(f.try_clone()?)
        .stderr(f)
        .status()
        .map_err(|e| Failure::Environment(format!("cannot run {tool}: {e} (is OpenFOAM installed? see slm-couple doctor)")))?;
    if !status.success() {
        return Err(Failure::program(tool, &case.cfd, status, format!("log: {}\n{}", log.display(), crate::solver::tail(&log, 12))));
    }
    Ok(())
}

/// Copy a folder recursively (`cp -r`).
pub fn copy_dir(from: &Path, to: &Path) -> std::io::Result<()> {
    std::fs::create_dir_all(to)?;
    for e in std::fs::read_dir(from)? {
        let e = e?;
        let dst = to.join(e.file_name());
        if e.file_type()?.is_dir() {
            copy_dir(&e.path(), &dst)?;
        } else {
            std::fs::copy(e.path(), dst)?;
        }
    }
    Ok(())
}

pub fn prepare_cfd(env: &Environment, case: &Case, m: &mut Manifest, log: &mut dyn FnMut(&str)) -> Result<(), Failure> {
    let cfd = &case.cfd;
    if !cfd.join("constant/polyMesh/points").exists() && !cfd.join("constant/polyMesh/points.gz").exists() {
        if !cfd.join("system/blockMeshDict").is_file() {
            return Err(
                crate::error::CaseError::Missing { path: cfd.clone(), what: "a mesh (constant/polyMesh) or system/blockMeshDict to make one".into() }.into()
            );
        }
        log("blockMesh");
        m.record("CFD/constant/polyMesh")?;
        run_tool(env, case, m, "blockMesh", &[])?;
    }
    // Initial fields: 0.orig/ -> 0/, or (OpenFOAM tutorial style) 0/<field>.orig -> 0/<field>;
    // either way setFields then paints the initial regions.
    let mut made_fields = false;
    if !cfd.join("0").is_dir() {
        let orig = cfd.join("0.orig");
        if !orig.is_dir() {
            return Err(crate::error::CaseError::Missing { path: cfd.clone(), what: "initial fields: 0/ or 0.orig/".into() }.into());
        }
        log("0.orig -> 0");
        m.record("CFD/0")?;
        copy_dir(&orig, &cfd.join("0"))?;
        made_fields = true;
    } else {
        for e in std::fs::read_dir(cfd.join("0"))?.flatten() {
            let name = e.file_name().to_string_lossy().to_string();
            if let Some(field) = name.strip_suffix(".orig") {
                let dst = cfd.join("0").join(field);
                if !dst.exists() {
                    log(&format!("0/{name} -> 0/{field}"));
                    m.record(format!("CFD/0/{field}"))?;
                    std::fs::copy(e.path(), &dst)?;
                    made_fields = true;
                }
            }
        }
    }
    if made_fields && cfd.join("system/setFieldsDict").is_file() {
        log("setFields");
        run_tool(env, case, m, "setFields", &[])?;
    }
    if case.cfd_procs > 1 {
        log(&format!("decomposePar ({} ranks)", case.cfd_procs));
        for r in 0..case.cfd_procs {
            m.record(format!("CFD/processor{r}"))?;
        }
        let n = case.cfd_procs.to_string();
        // -force: processor dirs the manifest lists are ours to replace.
        let dict = cfd.join("system/decomposeParDict");
        if !dict.is_file() {
            return Err(crate::error::CaseError::Missing { path: cfd.join("system"), what: format!("decomposeParDict (needed for cfdProcs {n})") }.into());
        }
        run_tool(env, case, m, "decomposePar", &["-force", "-decomposeParDict", &dict.to_string_lossy()])?;
        // decomposePar takes numberOfSubdomains from the dictionary; it must agree.
        let made = (0..).take_while(|r| cfd.join(format!("processor{r}")).is_dir()).count() as i64;
        if made != case.cfd_procs {
            return Err(crate::error::CaseError::entry(
                &dict,
                "numberOfSubdomains",
                format!("decomposePar made {made} processor directories; cfdProcs is {}", case.cfd_procs),
            )
            .into());
        }
    }
    Ok(())
}

/// `slmFoam -checkCase` before anything is spawned: slmFoam reads every dictionary and
/// builds every model of the case, then exits without solving. It runs on a scratch view
/// of CFD/ (links to the case's files; blockMesh there if the case has no mesh yet), so
/// that nothing in the case is written. Its error is a bad-input error naming the file.
pub fn check_case(env: &Environment, case: &Case, slm_foam: &Path) -> Result<(), Failure> {
    use std::os::unix::fs::symlink;
    let cfd = &case.cfd;
    let scratch = tempfile::Builder::new().prefix("slm-couple-check.").tempdir()?;
    let view = scratch.path().join("CFD");
    std::fs::create_dir_all(view.join("constant"))?;
    symlink(cfd.join("system"), view.join("system"))?;
    for e in std::fs::read_dir(cfd.join("constant"))?.flatten() {
        symlink(e.path(), view.join("constant").join(e.file_name()))?;
    }
    // Time folders: each file linked, and <field>.orig as <field> where that is missing
    // (what prepare_cfd copies); 0.orig as 0 when there is no time folder.
    let mut times: Vec<std::path::PathBuf> =
        std::fs::read_dir(cfd)?.flatten().filter(|e| e.path().is_dir() && e.file_name().to_string_lossy().parse::<f64>().is_ok()).map(|e| e.path()).collect();
    if times.is_empty() && cfd.join("0.orig").is_dir() {
        times.push(cfd.join("0.orig"));
    }
    for t in &times {
        let name = t.file_name().unwrap().to_string_lossy().replace(".orig", "");
        let dst = view.join(&name);
        std::fs::create_dir_all(&dst)?;
        for e in std::fs::read_dir(t)?.flatten() {
            let f = e.file_name().to_string_lossy().to_string();
            let target = dst.join(f.strip_suffix(".orig").unwrap_or(&f));
            if !target.exists() {
                symlink(e.path(), target)?;
            }
        }
    }
    let run_in_view = |program: &Path, args: &[&str], log: &str| -> Result<(bool, String), Failure> {
        let mut cmd = env.foam_command(program, &view);
        // Under mpirun the driver's launcher variables would make slmFoam take itself for
        // an MPI rank of mpirun's (its coupling looks for them) and fail in MPI_Init: the
        // check is a plain serial process.
        for (k, _) in std::env::vars_os() {
            let k = k.to_string_lossy().to_string();
            if k.starts_with("OMPI_") || k.starts_with("PMIX_") || k.starts_with("PMI_") {
                cmd.env_remove(&k);
            }
        }
        let out = cmd
            .args(args)
            .arg("-case")
            .arg(&view)
            .stdin(Stdio::null())
            .output()
            .map_err(|e| Failure::Environment(format!("cannot run {}: {e} (see slm-couple doctor)", program.display())))?;
        let text = format!("{}\n{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
        std::fs::write(scratch.path().join(log), &text).ok();
        Ok((out.status.success(), text))
    };
    if !cfd.join("constant/polyMesh").is_dir() {
        if !cfd.join("system/blockMeshDict").is_file() {
            return Ok(()); // prepare_cfd names what is missing
        }
        let (ok, text) = run_in_view(&env.foam_tool("blockMesh"), &[], "log.blockMesh")?;
        if !ok {
            return Err(crate::error::CaseError::File {
                file: cfd.join("system/blockMeshDict"),
                message: format!("blockMesh cannot make the mesh: {}", foam_error(&text).replace(&view.to_string_lossy().to_string(), &cfd.to_string_lossy())),
            }
            .into());
        }
    }
    let (ok, text) = run_in_view(slm_foam, &["-checkCase"], "log.slmFoam")?;
    if ok && text.contains("checkCase: OK") {
        return Ok(());
    }
    // The scratch view's paths are the case's files.
    let msg = foam_error(&text).replace(&view.to_string_lossy().to_string(), &cfd.to_string_lossy());
    Err(crate::error::CaseError::File {
        file: cfd.clone(),
        message: format!("slmFoam -checkCase (every dictionary read and every model built before the run) failed: {msg}"),
    }
    .into())
}

/// The message of a failed OpenFOAM program: slmFoam's own "slmFoam rank 0: ..." report
/// when there is one, else the lines of OpenFOAM's FATAL banner, else the output's tail.
fn foam_error(text: &str) -> String {
    if let Some(at) = text.find("slmFoam rank 0: ") {
        let msg: Vec<&str> = text[at + "slmFoam rank 0: ".len()..].lines().take_while(|l| !l.trim().is_empty()).collect();
        return msg.join(" ").trim().to_string();
    }
    let lines: Vec<&str> = text.lines().collect();
    if let Some(start) = lines.iter().position(|l| l.contains("FOAM FATAL")) {
        return lines[start + 1..]
            .iter()
            .map(|l| l.trim())
            .take_while(|l| !l.starts_with("From ") && !l.starts_with("FOAM exiting"))
            .filter(|l| !l.is_empty())
            .collect::<Vec<_>>()
            .join(" ");
    }
    let n = lines.len().saturating_sub(8);
    lines[n..].join("\n")
}
