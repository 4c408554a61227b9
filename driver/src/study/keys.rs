//! The keys of `slm-couple study --vary`: parsing and checking them (before anything runs)
//! and setting them in a copy of the case.

use crate::error::Failure;
use crate::verify::harness::foam::set_entry;
use std::path::{Path, PathBuf};

/// What the study was pointed at.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CaseKind {
    /// CASE/CFD and CASE/DEM: run as `slm-couple run` runs it.
    Coupled,
    /// CASE/system, CASE/constant: a stand-alone slmFoam case (tutorials/validation/*),
    /// run as the validations run theirs (blockMesh, setFields, slmFoam).
    StandAlone,
}

impl CaseKind {
    pub fn of(case: &Path) -> Result<CaseKind, Failure> {
        if !case.is_dir() {
            return Err(bad(format!("case directory {} does not exist", case.display())));
        }
        if case.join("CFD/system/controlDict").is_file() {
            Ok(CaseKind::Coupled)
        } else if case.join("system/controlDict").is_file() && case.join("constant/slmProperties").is_file() {
            Ok(CaseKind::StandAlone)
        } else {
            Err(bad(format!(
                "{}: not a case: expected CFD/system/controlDict (a coupled case) or system/controlDict and constant/slmProperties (a stand-alone slmFoam case)",
                case.display()
            )))
        }
    }

    /// The OpenFOAM case inside the case directory.
    pub fn cfd(&self, case: &Path) -> PathBuf {
        match self {
            CaseKind::Coupled => case.join("CFD"),
            CaseKind::StandAlone => case.to_path_buf(),
        }
    }
}

/// The physics switches slmFoam knows, with their defaults (the table in
/// of-solver/slmModels/physics/physicsSwitches.C; a unit test keeps the two the same).
pub const PHYSICS_SWITCHES: &[(&str, bool)] = &[
    ("energy", false),
    ("laser", false),
    ("attenuation", false),
    ("latentHeat", false),
    ("convection", false),
    ("radiation", false),
    ("evaporation", false),
    ("viscousDissipation", false),
    ("flow", true),
    ("buoyancy", true),
    ("surfaceTension", true),
    ("marangoni", false),
    ("recoil", false),
    ("darcy", false),
];

/// The named keys: (key, what its values are).
pub const NAMED_KEYS: &[(&str, &str)] = &[
    ("refine", "a whole number >= 1: every block's cell counts in blockMeshDict times it"),
    ("couplingInterval", "seconds > 0 (CFD/constant/couplingProperties; coupled cases)"),
    ("maxCo", "a number > 0 (system/controlDict)"),
    ("maxAlphaCo", "a number > 0 (system/controlDict)"),
    ("maxCapillaryCo", "a number > 0 (constant/slmProperties flow/maxCapillaryCo)"),
    ("voidFractionSamples", "a whole number >= 1 (CFD/constant/couplingProperties; coupled cases)"),
    ("nOuterCorrectors", "a whole number >= 1 (system/fvSolution PIMPLE/nOuterCorrectors)"),
    ("physics.TERM", "on or off (constant/slmProperties physics/TERM)"),
    ("FILE:ENTRY", "any value foamDictionary -set accepts; FILE relative to the case (or its CFD/)"),
];

/// Which way a named key refines the run: Some(true) when a smaller value is finer (an
/// interval, a Courant limit), Some(false) when a larger one is (samples, correctors); None
/// for keys without one (refine has its own analysis; physics switches, FILE:ENTRY).
pub fn finer_when_smaller(key: &str) -> Option<bool> {
    match key {
        "couplingInterval" | "maxCo" | "maxAlphaCo" | "maxCapillaryCo" => Some(true),
        "voidFractionSamples" | "nOuterCorrectors" => Some(false),
        _ => None,
    }
}

/// One key with its value in one run.
#[derive(Debug, Clone, PartialEq)]
pub enum Setting {
    Refine(u32),
    /// A dictionary entry: file relative to the case's OpenFOAM directory (or to the case
    /// root for FILE:ENTRY found there), entry, value as written.
    Entry {
        file: PathBuf,
        entry: String,
        value: String,
    },
}

/// A `--vary KEY=V1,V2,...` checked: the key as given, and one Setting per value.
#[derive(Debug, Clone)]
pub struct Vary {
    pub key: String,
    pub values: Vec<String>,
    pub settings: Vec<Setting>,
}

fn bad(message: String) -> Failure {
    Failure::Case(crate::error::CaseError::Results(message))
}

fn valid_keys() -> String {
    NAMED_KEYS.iter().map(|(k, what)| format!("  {k}: {what}")).collect::<Vec<_>>().join("\n")
}

fn positive(key: &str, v: &str) -> Result<(), Failure> {
    match v.parse::<f64>() {
        Ok(x) if x > 0.0 && x.is_finite() => Ok(()),
        _ => Err(bad(format!("--vary {key}: '{v}' is not a number > 0"))),
    }
}

fn whole_at_least_1(key: &str, v: &str) -> Result<u32, Failure> {
    match v.parse::<f64>() {
        Ok(x) if x < 1.0 => Err(bad(format!("--vary {key}: '{v}' is below 1; expected a whole number >= 1"))),
        Ok(x) if x.fract() == 0.0 && x <= 64.0 => Ok(x as u32),
        _ => Err(bad(format!("--vary {key}: '{v}' is not a whole number >= 1"))),
    }
}

/// Parse and check one `--vary` argument against the case (nothing is written).
pub fn parse_vary(arg: &str, case: &Path, kind: CaseKind) -> Result<Vary, Failure> {
    let Some((key, list)) = arg.split_once('=') else {
        return Err(bad(format!("--vary '{arg}': expected KEY=V1,V2,...; valid keys:\n{}", valid_keys())));
    };
    let key = key.trim();
    let values: Vec<String> = list.split(',').map(|v| v.trim().to_string()).collect();
    if values.iter().any(|v| v.is_empty()) {
        return Err(bad(format!("--vary {key}: empty value in '{list}'")));
    }
    let cfd = |f: &str| PathBuf::from(f);
    let coupled_only = |k: &str| -> Result<(), Failure> {
        if kind == CaseKind::Coupled {
            Ok(())
        } else {
            Err(bad(format!("--vary {k}: {} is a stand-alone slmFoam case (no coupling); {k} applies to coupled cases", case.display())))
        }
    };
    let entry = |file: &str, e: &str, v: &String| Setting::Entry { file: cfd(file), entry: e.into(), value: v.clone() };
    let settings: Vec<Setting> = match key {
        "refine" => values.iter().map(|v| whole_at_least_1(key, v).map(Setting::Refine)).collect::<Result<_, _>>()?,
        "couplingInterval" => {
            coupled_only(key)?;
            for v in &values {
                positive(key, v)?;
            }
            values.iter().map(|v| entry("constant/couplingProperties", key, v)).collect()
        }
        "voidFractionSamples" => {
            coupled_only(key)?;
            for v in &values {
                whole_at_least_1(key, v)?;
            }
            values.iter().map(|v| entry("constant/couplingProperties", key, v)).collect()
        }
        "maxCo" | "maxAlphaCo" => {
            for v in &values {
                positive(key, v)?;
            }
            values.iter().map(|v| entry("system/controlDict", key, v)).collect()
        }
        "maxCapillaryCo" => {
            for v in &values {
                positive(key, v)?;
            }
            values.iter().map(|v| entry("constant/slmProperties", "flow/maxCapillaryCo", v)).collect()
        }
        "nOuterCorrectors" => {
            for v in &values {
                whole_at_least_1(key, v)?;
            }
            values.iter().map(|v| entry("system/fvSolution", "PIMPLE/nOuterCorrectors", v)).collect()
        }
        k if k.starts_with("physics.") => {
            let term = &k["physics.".len()..];
            if !PHYSICS_SWITCHES.iter().any(|(n, _)| *n == term) {
                let known: Vec<&str> = PHYSICS_SWITCHES.iter().map(|(n, _)| *n).collect();
                return Err(bad(format!("--vary {k}: no physics switch '{term}'; known: {}", known.join(", "))));
            }
            let mut out = Vec::new();
            for v in &values {
                let sw = match v.as_str() {
                    "on" | "yes" | "true" => "on",
                    "off" | "no" | "false" => "off",
                    _ => return Err(bad(format!("--vary {k}: '{v}' is not on or off"))),
                };
                out.push(Setting::Entry { file: cfd("constant/slmProperties"), entry: format!("physics/{term}"), value: sw.into() });
            }
            out
        }
        k if k.contains(':') => {
            let (file, e) = k.split_once(':').unwrap();
            if file.is_empty() || e.is_empty() {
                return Err(bad(format!("--vary {k}: expected FILE:ENTRY (e.g. constant/slmProperties:laser/power)")));
            }
            // FILE is taken relative to the case, then (coupled) to its CFD/
            let in_root = case.join(file);
            let in_cfd = kind.cfd(case).join(file);
            let rel = if kind == CaseKind::Coupled && !in_root.is_file() && in_cfd.is_file() {
                PathBuf::from(file)
            } else if in_root.is_file() {
                // relative to the root: for a coupled case, outside CFD/ (marked by "../")
                match kind {
                    CaseKind::Coupled => Path::new("..").join(file),
                    CaseKind::StandAlone => PathBuf::from(file),
                }
            } else {
                return Err(bad(format!("--vary {k}: no file {} (nor {})", in_root.display(), in_cfd.display())));
            };
            values.iter().map(|v| Setting::Entry { file: rel.clone(), entry: e.into(), value: v.clone() }).collect()
        }
        _ => {
            let names: Vec<&str> = NAMED_KEYS.iter().map(|(k, _)| *k).collect();
            let hint = crate::foamdict::closest(key, &names).map(|k| format!(" (did you mean '{k}'?)")).unwrap_or_default();
            return Err(bad(format!("--vary: unknown key '{key}'{hint}; valid keys:\n{}", valid_keys())));
        }
    };
    Ok(Vary { key: key.to_string(), values, settings })
}

/// The coupling steps one couplingInterval gives, checked as the driver checks it when the
/// run starts (case.rs): the run time endTime - startTime is kept, so the interval must split
/// it into whole coupling steps, each a whole number of DEM time steps (`dem_dt`, when the
/// case has a DEM script). Checked before anything runs, so that a study of intervals does
/// not find out one run at a time.
pub fn coupling_steps(interval: f64, span: f64, dem_dt: Option<f64>) -> Result<i64, String> {
    let n = crate::case::whole_ratio(span, interval).filter(|n| *n >= 1).ok_or_else(|| {
        format!("{interval:e} s does not divide the run time endTime - startTime = {span:e} s into whole coupling steps (the study keeps the case's end time)")
    })?;
    if let Some(dt) = dem_dt {
        crate::case::whole_ratio(interval, dt)
            .filter(|k| *k >= 1)
            .ok_or_else(|| format!("{interval:e} s is not a whole number of DEM time steps (timestep {dt:e} s): {:.4} steps", interval / dt))?;
    }
    Ok(n)
}

/// Every run's couplingInterval (coupled case) against that run's end time and DEM time
/// step (a run may also vary system/controlDict:endTime or startTime); the number of
/// coupling steps of each run, None where the run keeps the case's interval.
pub fn check_coupling_intervals(case: &Path, runs: &[Vec<Setting>]) -> Result<Vec<Option<i64>>, Failure> {
    let cfd = case.join("CFD");
    let control = cfd.join("system/controlDict");
    let coupling = cfd.join("constant/couplingProperties");
    let read = |f: &Path, e: &str| crate::verify::harness::foam::entry(f, e).ok();
    let number = |file: &Path, e: &str, v: &str| -> Result<f64, Failure> {
        v.parse::<f64>().map_err(|_| Failure::Entry { file: file.to_path_buf(), entry: e.into(), message: format!("'{v}' is not a number; expected seconds") })
    };
    let mut out = Vec::with_capacity(runs.len());
    for settings in runs {
        let set = |file: &str, e: &str| {
            settings.iter().find_map(|s| match s {
                Setting::Entry { file: f, entry, value } if f == Path::new(file) && entry == e => Some(value.clone()),
                _ => None,
            })
        };
        let Some(interval) = set("constant/couplingProperties", "couplingInterval") else {
            out.push(None);
            continue;
        };
        let interval = number(&coupling, "couplingInterval", &interval)?;
        let end = set("system/controlDict", "endTime").or_else(|| read(&control, "endTime")).ok_or_else(|| Failure::Entry {
            file: control.clone(),
            entry: "endTime".into(),
            message: "missing; expected the end time in s (the coupling steps are counted from it)".into(),
        })?;
        let start = set("system/controlDict", "startTime").or_else(|| read(&control, "startTime")).unwrap_or_else(|| "0".into());
        let span = number(&control, "endTime", &end)? - number(&control, "startTime", &start)?;
        let script = set("constant/couplingProperties", "demScript").or_else(|| read(&coupling, "demScript")).unwrap_or_else(|| "in.liggghts_run".into());
        let script = case.join("DEM").join(script);
        // no script: the driver says so when the run starts
        let dem_dt = if script.is_file() { Some(crate::liggghts_script::timestep(&script)?) } else { None };
        let n = coupling_steps(interval, span, dem_dt)
            .map_err(|m| bad(format!("--vary couplingInterval: {m} (run time from {}, DEM timestep from {})", control.display(), script.display())))?;
        out.push(Some(n));
    }
    Ok(out)
}

/// Set one run's settings in its copy of the case (`cfd`: its OpenFOAM directory).
pub fn apply(cfd: &Path, settings: &[Setting]) -> Result<(), Failure> {
    for s in settings {
        match s {
            Setting::Refine(r) => refine(cfd, *r)?,
            Setting::Entry { file, entry, value } => set_entry(&cfd.join(file), entry, value)?,
        }
    }
    Ok(())
}

/// Multiply every block's cell counts by r (whatever macros or #calc the counts come
/// from: the counts are read expanded by foamDictionary and the `blocks` entry is written
/// back with numbers, the rest of the file as it was), and scale what is tied to the cell
/// size: a fixed time step (adjustTimeStep off keeps its Courant number; on, the first
/// step), a write interval counted in steps. maxCo, maxAlphaCo, maxCapillaryCo and
/// maxDeltaT stay as set; a laser's `gamma2 auto` follows the mesh in slmFoam itself.
pub fn refine(cfd: &Path, r: u32) -> Result<(), Failure> {
    if r == 1 {
        return Ok(());
    }
    let bmd = cfd.join("system/blockMeshDict");
    if !bmd.is_file() {
        return Err(Failure::Entry { file: bmd, entry: "blocks".into(), message: "refine needs system/blockMeshDict".into() });
    }
    let blocks = crate::verify::harness::foam::entry(&bmd, "blocks")?;
    let refined = refine_blocks(&blocks, r).map_err(|m| Failure::Entry { file: bmd.clone(), entry: "blocks".into(), message: m })?;
    let text = std::fs::read_to_string(&bmd)?;
    let out = replace_top_level_entry(&text, "blocks", &refined).ok_or_else(|| Failure::Entry {
        file: bmd.clone(),
        entry: "blocks".into(),
        message: "no top-level 'blocks ( ... );' entry found".into(),
    })?;
    std::fs::write(&bmd, out)?;

    let control = cfd.join("system/controlDict");
    let get = |e: &str| crate::verify::harness::foam::entry(&control, e).ok();
    if let Some(dt) = get("deltaT").and_then(|v| v.parse::<f64>().ok()) {
        set_entry(&control, "deltaT", &format!("{:e}", dt / r as f64))?;
    }
    if get("writeControl").as_deref() == Some("timeStep") {
        if let Some(n) = get("writeInterval").and_then(|v| v.parse::<f64>().ok()) {
            set_entry(&control, "writeInterval", &format!("{}", (n * r as f64).round()))?;
        }
    }
    Ok(())
}

/// The blocks list with each `hex (...) [zone] (nx ny nz)` count multiplied by r.
pub fn refine_blocks(blocks: &str, r: u32) -> Result<String, String> {
    let toks = tokens(blocks);
    let mut out: Vec<String> = Vec::with_capacity(toks.len());
    let mut i = 0;
    let mut n_blocks = 0;
    while i < toks.len() {
        out.push(toks[i].clone());
        if toks[i] == "hex" {
            // the vertex list
            i += 1;
            i = copy_group(&toks, i, &mut out).ok_or("a hex without its vertex list")?;
            // an optional zone name
            if i < toks.len() && toks[i] != "(" {
                out.push(toks[i].clone());
                i += 1;
            }
            if toks.get(i).map(String::as_str) != Some("(") || toks.get(i + 4).map(String::as_str) != Some(")") {
                return Err("a hex without its (nx ny nz) cell counts".into());
            }
            out.push("(".into());
            for k in 1..=3 {
                let n: u64 = toks[i + k].parse().map_err(|_| format!("cell count '{}' is not a whole number", toks[i + k]))?;
                out.push((n * r as u64).to_string());
            }
            out.push(")".into());
            i += 5;
            n_blocks += 1;
            continue;
        }
        i += 1;
    }
    if n_blocks == 0 {
        return Err("no hex block".into());
    }
    Ok(out.join(" "))
}

/// Copy the parenthesised group starting at toks[i]; the index after it.
fn copy_group(toks: &[String], mut i: usize, out: &mut Vec<String>) -> Option<usize> {
    if toks.get(i)? != "(" {
        return None;
    }
    let mut depth = 0;
    loop {
        let t = toks.get(i)?;
        out.push(t.clone());
        if t == "(" {
            depth += 1;
        } else if t == ")" {
            depth -= 1;
            if depth == 0 {
                return Some(i + 1);
            }
        }
        i += 1;
    }
}

fn tokens(s: &str) -> Vec<String> {
    s.replace('(', " ( ").replace(')', " ) ").split_whitespace().map(String::from).collect()
}

/// The text with the top-level entry `name ... ;` (outside comments and braces) replaced
/// by `name value;`.
pub fn replace_top_level_entry(text: &str, name: &str, value: &str) -> Option<String> {
    let b = text.as_bytes();
    let (mut i, mut depth_brace, mut depth_paren) = (0usize, 0i32, 0i32);
    let ident = |c: u8| c.is_ascii_alphanumeric() || c == b'_';
    while i < b.len() {
        if b[i..].starts_with(b"//") {
            while i < b.len() && b[i] != b'\n' {
                i += 1;
            }
            continue;
        }
        if b[i..].starts_with(b"/*") {
            i = text[i + 2..].find("*/").map_or(b.len(), |j| i + 2 + j + 2);
            continue;
        }
        match b[i] {
            b'{' => depth_brace += 1,
            b'}' => depth_brace -= 1,
            b'(' => depth_paren += 1,
            b')' => depth_paren -= 1,
            _ => {}
        }
        if depth_brace == 0
            && depth_paren == 0
            && b[i..].starts_with(name.as_bytes())
            && (i == 0 || !ident(b[i - 1]))
            && b.get(i + name.len()).is_some_and(|c| !ident(*c))
        {
            // the entry ends at the first ';' outside parentheses
            let mut j = i + name.len();
            let mut d = 0i32;
            while j < b.len() {
                match b[j] {
                    b'(' => d += 1,
                    b')' => d -= 1,
                    b';' if d == 0 => break,
                    _ => {}
                }
                j += 1;
            }
            if j >= b.len() {
                return None;
            }
            return Some(format!("{}{name} {value};{}", &text[..i], &text[j + 1..]));
        }
        i += 1;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blocks_are_refined_with_zones_and_gradings() {
        let b =
            "( hex ( 0 1 2 3 4 5 6 7 ) ( 35 8 6 ) simpleGrading ( 1 1 1 ) hex (8 9 10 11 12 13 14 15) zoneA (4 5 6) edgeGrading (1 1 1 1 2 2 2 2 1 1 1 1) )";
        let r = refine_blocks(b, 2).unwrap();
        assert!(r.contains("( 70 16 12 ) simpleGrading"), "{r}");
        assert!(r.contains("zoneA ( 8 10 12 ) edgeGrading"), "{r}");
        assert!(refine_blocks("( hex (0 1 2 3 4 5 6 7) ($n 2 2) simpleGrading (1 1 1) )", 2).is_err());
    }

    #[test]
    fn the_blocks_entry_is_replaced_outside_comments() {
        let t = "// blocks (old);\nnx 3;\nblocks\n(\n    hex (0 1 2 3 4 5 6 7) ($nx 2 2) simpleGrading (1 1 1)\n);\nboundary ();\n";
        let o = replace_top_level_entry(t, "blocks", "( hex ( 0 1 2 3 4 5 6 7 ) ( 6 4 4 ) simpleGrading ( 1 1 1 ) )").unwrap();
        assert!(o.starts_with("// blocks (old);\nnx 3;\nblocks ( hex"), "{o}");
        assert!(o.ends_with(");\nboundary ();\n"), "{o}");
    }

    /// The main job (2.8e-4 s, DEM step 1e-8 s): the intervals of its study give 28, 14, 56
    /// and 112 steps; one that leaves a part-step, or is not a whole number of DEM steps,
    /// or is longer than the run, is refused with the reason.
    #[test]
    fn coupling_intervals_keep_the_end_time() {
        assert_eq!(coupling_steps(1e-5, 2.8e-4, Some(1e-8)), Ok(28));
        assert_eq!(coupling_steps(2e-5, 2.8e-4, Some(1e-8)), Ok(14));
        assert_eq!(coupling_steps(5e-6, 2.8e-4, Some(1e-8)), Ok(56));
        assert_eq!(coupling_steps(2.5e-6, 2.8e-4, Some(1e-8)), Ok(112));
        assert_eq!(coupling_steps(2.5e-6, 2.8e-4, None), Ok(112));
        let e = coupling_steps(3e-5, 2.8e-4, Some(1e-8)).unwrap_err();
        assert!(e.contains("does not divide the run time") && e.contains("2.8e-4"), "{e}");
        let e = coupling_steps(1.5e-8, 3e-8, Some(1e-8)).unwrap_err();
        assert!(e.contains("not a whole number of DEM time steps"), "{e}");
        assert!(coupling_steps(5.6e-4, 2.8e-4, None).is_err());
    }

    #[test]
    fn physics_switches_match_slm_models() {
        let src = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../of-solver/slmModels/physics/physicsSwitches.C")).unwrap();
        let mut found = Vec::new();
        for l in src.lines() {
            let l = l.trim();
            if let Some(rest) = l.strip_prefix("{\"") {
                let name = rest.split('"').next().unwrap().to_string();
                let default = rest.split(',').nth(1).unwrap().trim() == "true";
                found.push((name, default));
            }
        }
        let ours: Vec<(String, bool)> = PHYSICS_SWITCHES.iter().map(|(n, d)| (n.to_string(), *d)).collect();
        assert_eq!(found, ours);
    }
}
