//! Fields of a case: time folders, and internalField lists read and written.

use crate::error::Failure;
use std::path::{Path, PathBuf};

pub use crate::fields::cell_centres;

/// Newest time folder of a serial case.
pub fn latest_time(case: &Path) -> Result<PathBuf, Failure> {
    let mut best: Option<(f64, PathBuf)> = None;
    for e in std::fs::read_dir(case)?.flatten() {
        if let Ok(t) = e.file_name().to_string_lossy().parse::<f64>() {
            if best.as_ref().map_or(true, |(b, _)| t > *b) {
                best = Some((t, e.path()));
            }
        }
    }
    Ok(best.ok_or_else(|| Failure::field(case, "no time folder"))?.1)
}

/// A scalar field (`n` cells) of the newest time folder of a serial case.
pub fn read_field(case: &Path, name: &str, n: usize) -> Result<Vec<f64>, Failure> {
    let f = latest_time(case)?.join(name);
    crate::fields::read_scalar(&f, n).ok_or_else(|| Failure::field(&f, format!("cannot read {n} cell values")))
}

/// A scalar field (`n` cells) of one time folder.
pub fn read_scalar_in(dir: &Path, name: &str, n: usize) -> Result<Vec<f64>, Failure> {
    let f = dir.join(name);
    crate::fields::read_scalar(&f, n).ok_or_else(|| Failure::field(&f, format!("cannot read {n} cell values")))
}

/// Replace `internalField uniform ...;` of 0/<field> by the list.
pub fn write_field(case: &Path, field: &str, v: &[f64]) -> Result<(), Failure> {
    let f = case.join("0").join(field);
    let text = std::fs::read_to_string(&f)?;
    let i = text.find("internalField").ok_or_else(|| Failure::field(&f, "no internalField"))?;
    let j = i + text[i..].find(';').unwrap();
    let list: Vec<String> = v.iter().map(|x| format!("{x:.12e}")).collect();
    let new = format!("{}internalField nonuniform List<scalar> {}\n(\n{}\n){}", &text[..i], v.len(), list.join("\n"), &text[j..]);
    std::fs::write(&f, new)?;
    Ok(())
}

pub fn read_list(path: &Path) -> Result<Vec<f64>, Failure> {
    let s = std::fs::read_to_string(path)?;
    let bad = || Failure::field(path, "cannot read internalField");
    let i = s.find("internalField").ok_or_else(bad)?;
    let rest = &s[i..];
    if let Some(u) = rest.strip_prefix("internalField").map(str::trim_start).filter(|r| r.starts_with("uniform")) {
        let v = u["uniform".len()..].trim_start().trim_start_matches('(');
        return Ok(vec![v.split(|c: char| c.is_whitespace() || c == ')' || c == ';').next().unwrap_or("0").parse().map_err(|_| bad())?]);
    }
    let open = rest.find('(').ok_or_else(bad)?;
    let close = rest.find(")\n;").or_else(|| rest.find(")\r\n;")).ok_or_else(bad)?;
    Ok(rest[open + 1..close].split(|c: char| c.is_whitespace() || c == '(' || c == ')').filter(|t| !t.is_empty()).filter_map(|t| t.parse().ok()).collect())
}

/// Time folders of a serial case, sorted, with their times.
pub fn times(case: &Path) -> Result<Vec<(f64, std::path::PathBuf)>, Failure> {
    let mut v: Vec<(f64, std::path::PathBuf)> = std::fs::read_dir(case)?
        .flatten()
        .filter_map(|e| e.file_name().to_string_lossy().parse::<f64>().ok().map(|t| (t, e.path())))
        .filter(|(t, _)| *t > 0.0)
        .collect();
    v.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap());
    Ok(v)
}
