//! Reading OpenFOAM dictionaries through `foamDictionary`, OpenFOAM's own parser
//! (so #include, $macros and #calc behave exactly as in the solver), not a hand-made grammar.

use crate::env::Environment;
use crate::error::CaseError;
use std::path::{Path, PathBuf};

/// One dictionary file, read on demand.
pub struct FoamDict<'e> {
    pub path: PathBuf,
    env: &'e Environment,
}

impl<'e> FoamDict<'e> {
    pub fn open(env: &'e Environment, path: &Path) -> Result<Self, CaseError> {
        if !path.is_file() {
            return Err(CaseError::Missing { path: path.to_path_buf(), what: "dictionary file".into() });
        }
        Ok(FoamDict { path: path.to_path_buf(), env })
    }

    fn run(&self, args: &[&str]) -> Result<Result<String, String>, CaseError> {
        let dir = self.path.parent().filter(|d| d.is_dir()).unwrap_or(Path::new("/"));
        let out = self
            .env
            .foam_dictionary_command(dir)
            .args(args)
            .arg(&self.path)
            .output()
            .map_err(|e| CaseError::File { file: self.path.clone(), message: format!("cannot run foamDictionary: {e}") })?;
        let stdout = String::from_utf8_lossy(&out.stdout).to_string();
        if out.status.success() {
            Ok(Ok(stdout))
        } else {
            let stderr = String::from_utf8_lossy(&out.stderr).to_string();
            Ok(Err(fatal_text(&stdout, &stderr)))
        }
    }

    /// The top-level keywords (without FoamFile). A file OpenFOAM cannot parse is an error
    /// that carries OpenFOAM's own message and line.
    pub fn keywords(&self) -> Result<Vec<String>, CaseError> {
        match self.run(&["-keywords"])? {
            Ok(s) => Ok(s
                .lines()
                .map(str::trim)
                // Keywords only: a stray warning line is not an entry.
                .filter(|l| !l.is_empty() && *l != "FoamFile" && !l.contains(char::is_whitespace) && !l.starts_with("-->"))
                .map(String::from)
                .collect()),
            Err(msg) => Err(CaseError::File { file: self.path.clone(), message: format!("OpenFOAM cannot read it: {msg}") }),
        }
    }

    /// The keywords of the sub-dictionary `entry` (`a/b` for a nested one); None if absent.
    pub fn sub_keywords(&self, entry: &str) -> Result<Option<Vec<String>>, CaseError> {
        match self.run(&["-entry", entry, "-keywords"])? {
            Ok(s) => Ok(Some(
                s.lines().map(str::trim).filter(|l| !l.is_empty() && !l.contains(char::is_whitespace) && !l.starts_with("-->")).map(String::from).collect(),
            )),
            Err(msg) if msg.contains("Cannot find entry") => Ok(None),
            Err(msg) => Err(CaseError::entry(&self.path, entry, msg)),
        }
    }

    /// The whole file with every #include and $macro expanded (foamDictionary -expand).
    pub fn expanded(&self) -> Result<String, CaseError> {
        self.run(&["-expand"])?.map_err(|msg| CaseError::File { file: self.path.clone(), message: format!("OpenFOAM cannot read it: {msg}") })
    }

    /// The value of an entry (`a/b` for a sub-dictionary entry), or None if it is absent.
    pub fn value(&self, entry: &str) -> Result<Option<String>, CaseError> {
        match self.run(&["-entry", entry, "-value"])? {
            Ok(s) => Ok(Some(s.trim().to_string())),
            Err(msg) if msg.contains("Cannot find entry") => Ok(None),
            Err(msg) => Err(CaseError::entry(&self.path, entry, msg)),
        }
    }

    pub fn scalar(&self, entry: &str, expected: &str) -> Result<Option<f64>, CaseError> {
        match self.value(entry)? {
            None => Ok(None),
            Some(v) => v.parse::<f64>().map(Some).map_err(|_| CaseError::entry(&self.path, entry, format!("'{v}' is not a number; expected {expected}"))),
        }
    }

    pub fn integer(&self, entry: &str, expected: &str) -> Result<Option<i64>, CaseError> {
        match self.value(entry)? {
            None => Ok(None),
            Some(v) => v.parse::<i64>().map(Some).map_err(|_| CaseError::entry(&self.path, entry, format!("'{v}' is not a whole number; expected {expected}"))),
        }
    }

    /// An OpenFOAM Switch (yes/no, on/off, true/false, y/n).
    pub fn switch(&self, entry: &str) -> Result<Option<bool>, CaseError> {
        match self.value(entry)? {
            None => Ok(None),
            Some(v) => match v.as_str() {
                "yes" | "on" | "true" | "y" | "t" => Ok(Some(true)),
                "no" | "off" | "false" | "n" | "f" | "none" => Ok(Some(false)),
                _ => Err(CaseError::entry(&self.path, entry, format!("'{v}' is not a switch; expected yes/no, on/off or true/false"))),
            },
        }
    }
}

/// The useful part of an OpenFOAM fatal error: the lines between the banner and "From".
fn fatal_text(stdout: &str, stderr: &str) -> String {
    let all = format!("{stdout}\n{stderr}");
    let mut keep = Vec::new();
    let mut inside = false;
    for line in all.lines() {
        let l = line.trim();
        if l.starts_with("--> FOAM FATAL") {
            inside = true;
            continue;
        }
        if inside {
            if l.starts_with("From function") || l.starts_with("FOAM exiting") {
                break;
            }
            if !l.is_empty() {
                keep.push(l.to_string());
            }
        }
    }
    if keep.is_empty() {
        all.trim().to_string()
    } else {
        keep.join("; ")
    }
}

/// The closest of `known` to `word`, for "did you mean" hints.
pub fn closest<'a>(word: &str, known: &[&'a str]) -> Option<&'a str> {
    known.iter().map(|k| (edit_distance(word, k), *k)).filter(|(d, k)| *d <= 2.max(k.len() / 3)).min_by_key(|(d, _)| *d).map(|(_, k)| k)
}

fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.to_lowercase().chars().collect();
    let b: Vec<char> = b.to_lowercase().chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for i in 1..=a.len() {
        let mut cur = vec![i; b.len() + 1];
        for j in 1..=b.len() {
            let sub = prev[j - 1] + usize::from(a[i - 1] != b[j - 1]);
            cur[j] = sub.min(prev[j] + 1).min(cur[j - 1] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// OpenFOAM's foamDictionary prints and writes 6 digits unless told otherwise: -value read
    /// 60.00000006 as 60, and -set wrote a whole file back with 1.23456789012 as 1.23457
    /// (a study's `--vary FILE:ENTRY` lost its value and rounded the file's other numbers).
    #[test]
    fn numbers_keep_their_digits_through_foam_dictionary() {
        let d = tempfile::tempdir().unwrap();
        let f = d.path().join("d");
        let head = "FoamFile { version 2.0; format ascii; class dictionary; object d; }\n";
        std::fs::write(&f, format!("{head}a 1.23456789012;\nb 60;\nc {{ n 1500000; x -2.6e-4; }}\n")).unwrap();
        let env = Environment::discover();
        crate::verify::harness::foam::set_entry(&f, "b", "60.00000006").unwrap();
        let text = std::fs::read_to_string(&f).unwrap();
        assert!(text.contains("1.23456789012;") && text.contains("60.00000006;"), "{text}");
        let dict = FoamDict::open(&env, &f).unwrap();
        assert_eq!(dict.scalar("a", "").unwrap(), Some(1.23456789012));
        assert_eq!(dict.scalar("b", "").unwrap(), Some(60.00000006));
        // 6 digits printed 1500000 as 1e+06, which is not a whole number to parse
        assert_eq!(dict.integer("c/n", "").unwrap(), Some(1500000));
        assert_eq!(dict.scalar("c/x", "").unwrap(), Some(-2.6e-4));
    }

    #[test]
    fn closest_finds_a_typo() {
        let known = ["couplingInterval", "cfdProcs", "demProcs"];
        assert_eq!(closest("couplingIntervall", &known), Some("couplingInterval"));
        assert_eq!(closest("demprocs", &known), Some("demProcs"));
        assert_eq!(closest("zzz", &known), None);
    }

    #[test]
    fn fatal_text_keeps_the_message() {
        let s = "\n--> FOAM FATAL IO ERROR: \nCannot find entry zz\n\nfile: x at line 6.\n\n    From function main\n";
        assert_eq!(fatal_text(s, ""), "Cannot find entry zz; file: x at line 6.");
    }
}
