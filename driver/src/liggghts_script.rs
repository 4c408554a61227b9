//! What the driver needs to know from a LIGGGHTS input script before starting it:
//! its time step. LIGGGHTS itself runs the script; this only reads `timestep` (and a
//! `variable NAME equal VALUE` it may refer to) so a bad coupling interval is caught
//! before anything is spawned.

use crate::error::CaseError;
use std::collections::HashMap;
use std::path::Path;

/// Logical lines: comments stripped, '&' continuations joined.
fn logical_lines(text: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    let mut acc = String::new();
    let mut first = 0;
    for (i, raw) in text.lines().enumerate() {
        let line = match raw.find('#') {
            Some(p) => &raw[..p],
            None => raw,
        };
        if acc.is_empty() {
            first = i + 1;
        }
        let t = line.trim_end();
        if let Some(s) = t.strip_suffix('&') {
            acc.push_str(s);
            acc.push(' ');
            continue;
        }
        acc.push_str(t);
        if !acc.trim().is_empty() {
            out.push((first, acc.trim().to_string()));
        }
        acc.clear();
    }
    out
}

/// The DEM time step of a script, in s.
pub fn timestep(script: &Path) -> Result<f64, CaseError> {
    let text = std::fs::read_to_string(script).map_err(|e| CaseError::File { file: script.to_path_buf(), message: format!("cannot read: {e}") })?;
    let mut vars: HashMap<String, String> = HashMap::new();
    let mut found = None;
    for (lineno, line) in logical_lines(&text) {
        let words: Vec<&str> = line.split_whitespace().collect();
        match words.as_slice() {
            ["variable", name, "equal", value, ..] => {
                vars.insert(name.to_string(), value.to_string());
            }
            ["timestep", value, ..] => {
                let v = expand(value, &vars);
                let dt: f64 = v.parse().map_err(|_| CaseError::Entry {
                    file: script.to_path_buf(),
                    entry: format!("timestep (line {lineno})"),
                    problem: format!("'{value}' is not a number the driver can read; write the time step as a number or as 'variable NAME equal NUMBER'"),
                })?;
                if !(dt > 0.0) {
                    return Err(CaseError::Entry {
                        file: script.to_path_buf(),
                        entry: format!("timestep (line {lineno})"),
                        problem: format!("{dt} is not positive"),
                    });
                }
                found = Some(dt);
            }
            _ => {}
        }
    }
    found.ok_or_else(|| CaseError::Entry {
        file: script.to_path_buf(),
        entry: "timestep".into(),
        problem: "no 'timestep' command: the driver needs the DEM time step to check couplingInterval".into(),
    })
}

/// The files the script's `read_restart` commands read, with their line numbers.
pub fn restart_files(script: &Path) -> Result<Vec<(usize, String)>, CaseError> {
    let text = std::fs::read_to_string(script).map_err(|e| CaseError::File { file: script.to_path_buf(), message: format!("cannot read: {e}") })?;
    Ok(logical_lines(&text)
        .into_iter()
        .filter_map(|(n, l)| {
            let mut w = l.split_whitespace();
            (w.next() == Some("read_restart")).then(|| w.next().map(|f| (n, f.to_string())))?
        })
        .collect())
}

/// Can a run with this script be continued from a LIGGGHTS restart? Its particles must
/// come from `read_restart` or from a plain `read_data FILE` (slm-dem reads the checkpoint's
/// restart on that line instead); a script that creates particles otherwise would create
/// them again.
pub fn check_continuable(script: &Path) -> Result<(), CaseError> {
    let text = std::fs::read_to_string(script).map_err(|e| CaseError::File { file: script.to_path_buf(), message: format!("cannot read: {e}") })?;
    let lines = logical_lines(&text);
    let creates: Vec<String> = lines
        .iter()
        .filter_map(|(n, l)| {
            let w: Vec<&str> = l.split('#').next().unwrap_or("").split_whitespace().collect();
            let what = match w.as_slice() {
                ["create_atoms", ..] => "create_atoms",
                // `read_data FILE` alone is the particles' source, as read_restart is; with
                // keywords (add, offset, ...) its meaning would not carry to read_restart
                ["read_data", _] => return None,
                ["read_data", ..] => "read_data with keywords",
                ["read_dump", ..] => "read_dump",
                ["fix", _, _, style, ..] if style.starts_with("insert/") => "an insertion fix",
                _ => return None,
            };
            Some(format!("line {n}: {what}"))
        })
        .collect();
    let reads = lines.iter().any(|(_, l)| {
        let w: Vec<&str> = l.split('#').next().unwrap_or("").split_whitespace().collect();
        matches!(w.as_slice(), ["read_restart", ..] | ["read_data", _])
    });
    if !creates.is_empty() || !reads {
        return Err(CaseError::File {
            file: script.to_path_buf(),
            message: format!(
                "this DEM script cannot be continued from a checkpoint: {}; a continued run reads the \
                 checkpoint's LIGGGHTS restart where the script says read_restart or read_data FILE, so its particles \
                 must come from one of those alone (docs/run-control.md)",
                if creates.is_empty() {
                    "it has neither read_restart nor read_data".to_string()
                } else {
                    format!("it creates particles ({})", creates.join(", "))
                }
            ),
        });
    }
    Ok(())
}

fn expand(value: &str, vars: &HashMap<String, String>) -> String {
    let name = value.strip_prefix("${").and_then(|s| s.strip_suffix('}')).or_else(|| value.strip_prefix('$').filter(|s| s.len() == 1));
    match name {
        Some(n) => vars.get(n).cloned().unwrap_or_else(|| value.to_string()),
        None => value.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_timestep_directly_and_through_a_variable() {
        let d = tempfile::tempdir().unwrap();
        let p = d.path().join("in");
        std::fs::write(&p, "atom_style granular\ntimestep 1e-7 # dt\n").unwrap();
        assert_eq!(timestep(&p).unwrap(), 1e-7);
        std::fs::write(&p, "variable dt equal 2e-7\ntimestep ${dt}\n").unwrap();
        assert_eq!(timestep(&p).unwrap(), 2e-7);
        std::fs::write(&p, "run 10\n").unwrap();
        assert!(timestep(&p).is_err());
    }

    #[test]
    fn only_a_script_whose_particles_come_from_read_restart_can_be_continued() {
        let d = tempfile::tempdir().unwrap();
        let p = d.path().join("in");
        std::fs::write(&p, "read_restart bed/restart.bed # the bed\nfix cfd all couple/cfd couple_every 0 mpi\n").unwrap();
        assert!(check_continuable(&p).is_ok());
        std::fs::write(&p, "create_box 1 domain\nfix ins all insert/pack seed 1\n").unwrap();
        let e = check_continuable(&p).unwrap_err().to_string();
        assert!(e.contains("line 2: an insertion fix") && e.contains("read_restart"), "{e}");
        std::fs::write(&p, "read_restart a\ncreate_atoms 1 single 0 0 0\n").unwrap();
        assert!(check_continuable(&p).unwrap_err().to_string().contains("line 2: create_atoms"));
        // the paper tutorials' bed: a plain read_data is the particles' source
        std::fs::write(&p, "boundary f f f\nread_data bed/bed.data # the bed\n").unwrap();
        assert!(check_continuable(&p).is_ok());
        std::fs::write(&p, "read_data bed/bed.data add append\n").unwrap();
        assert!(check_continuable(&p).unwrap_err().to_string().contains("line 1: read_data with keywords"));
        std::fs::write(&p, "region box block 0 1 0 1 0 1\n").unwrap();
        assert!(check_continuable(&p).unwrap_err().to_string().contains("neither read_restart nor read_data"));
    }
}

/// The script with its `variable NAME index VALUE` line set to `value` (a trailing
/// comment kept), or None when the script has no such line. Used by `resize` and the
/// validations that size a case: the script stays the one the user can read and run.
pub fn set_index_variable(text: &str, name: &str, value: impl std::fmt::Display) -> Option<String> {
    let mut found = false;
    let out: Vec<String> = text
        .lines()
        .map(|l| {
            let w: Vec<&str> = l.split_whitespace().collect();
            if w.len() >= 4 && w[0] == "variable" && w[1] == name && w[2] == "index" {
                found = true;
                let comment = l.find('#').map(|i| format!("    {}", &l[i..])).unwrap_or_default();
                format!("variable        {name} index {value}{comment}")
            } else {
                l.to_string()
            }
        })
        .collect();
    found.then(|| out.join("\n") + "\n")
}
