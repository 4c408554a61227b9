//! Where the programs are: OpenFOAM's utilities, slmFoam, slm-dem, and the variables
//! the Debian OpenFOAM binaries need.

use std::path::{Path, PathBuf};

#[derive(Debug, Clone)]
pub struct Environment {
    /// Parent of OpenFOAM's etc/ (Debian: /usr/share/openfoam).
    pub wm_project_dir: PathBuf,
    pub foam_dictionary: PathBuf,
    /// slmFoam as built by scripts/setup.sh (build/bin/slmFoam), if found.
    pub slm_foam: Option<PathBuf>,
    /// slm-dem next to this executable, if found.
    pub slm_dem: Option<PathBuf>,
    /// The repository this executable was built in, if it can be told.
    pub repo: Option<PathBuf>,
}

fn which(name: &str) -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path).map(|d| d.join(name)).find(|p| p.is_file())
}

/// foamDictionary's significant digits, printing a value or writing a file back: 15 give
/// back any literal of up to 15 digits as written, and so the double slmFoam parses from it
/// (17 would be exact for any double but turn 0.1 into 0.10000000000000001 in messages and
/// in the files a study or `resize` writes).
pub const FOAM_DICTIONARY_DIGITS: u32 = 15;

/// A site directory whose etc/controlDict sets `writePrecision` FOAM_DICTIONARY_DIGITS, in
/// the temporary directory per user, checked or written once per process (to a temporary
/// name and renamed, so that processes at once never read half a file). None if it cannot
/// be written: then OpenFOAM's 6 digits.
fn foam_precision_site() -> Option<&'static PathBuf> {
    static SITE: std::sync::OnceLock<Option<PathBuf>> = std::sync::OnceLock::new();
    SITE.get_or_init(|| {
        let digits = FOAM_DICTIONARY_DIGITS;
        let site = std::env::temp_dir().join(format!("slm-couple-foam-site-{}-{digits}", unsafe { libc::getuid() }));
        let dict = site.join("etc/controlDict");
        let text = format!(
            "FoamFile {{ version 2.0; format ascii; class dictionary; object controlDict; }}\n\
             // slm-couple: foamDictionary's number precision (driver/src/env.rs)\n\
             InfoSwitches {{ writePrecision {digits}; }}\n"
        );
        let written = || std::fs::read_to_string(&dict).ok().as_deref() == Some(text.as_str());
        if !written() {
            let tmp = dict.with_extension(format!("tmp{}", std::process::id()));
            let _ = std::fs::create_dir_all(dict.parent()?).and_then(|_| std::fs::write(&tmp, &text)).and_then(|_| std::fs::rename(&tmp, &dict));
            let _ = std::fs::remove_file(&tmp);
        }
        written().then_some(site)
    })
    .as_ref()
}

fn first_file(cands: impl IntoIterator<Item = PathBuf>) -> Option<PathBuf> {
    cands.into_iter().find(|p| p.is_file())
}

impl Environment {
    pub fn discover() -> Environment {
        let exe = std::env::current_exe().ok();
        let exe_dir = exe.as_ref().and_then(|e| e.parent().map(Path::to_path_buf));
        // target/<profile>/slm-couple -> the repository is two levels up.
        let repo = std::env::var_os("SLM_COUPLE_HOME")
            .map(PathBuf::from)
            .or_else(|| exe_dir.as_ref().and_then(|d| d.parent()?.parent().map(Path::to_path_buf)).filter(|r| r.join("of-solver").is_dir()));
        let wm_project_dir = std::env::var_os("WM_PROJECT_DIR")
            .map(PathBuf::from)
            .filter(|p| p.join("etc/controlDict").is_file())
            .unwrap_or_else(|| PathBuf::from("/usr/share/openfoam"));
        let foam_dictionary = which("foamDictionary").unwrap_or_else(|| "/usr/bin/foamDictionary".into());
        let slm_foam = first_file(
            std::env::var_os("SLM_FOAM")
                .map(PathBuf::from)
                .into_iter()
                .chain(repo.iter().map(|r| r.join("build/bin/slmFoam")))
                .chain(exe_dir.iter().map(|d| d.join("slmFoam")))
                .chain(which("slmFoam")),
        );
        let slm_dem =
            first_file(std::env::var_os("SLM_DEM").map(PathBuf::from).into_iter().chain(exe_dir.iter().map(|d| d.join("slm-dem"))).chain(which("slm-dem")));
        Environment { wm_project_dir, foam_dictionary, slm_foam, slm_dem, repo }
    }

    /// Variables every OpenFOAM program started by the driver gets.
    pub fn foam_vars(&self) -> Vec<(String, String)> {
        vec![("WM_PROJECT_DIR".to_string(), self.wm_project_dir.to_string_lossy().to_string())]
    }

    /// A command for an OpenFOAM program, run in `dir`. OpenFOAM warns on stdout when PWD
    /// does not name the working directory, so PWD is set to match.
    pub fn foam_command(&self, program: &Path, dir: &Path) -> std::process::Command {
        let mut c = std::process::Command::new(program);
        c.envs(self.foam_vars()).current_dir(dir).env("PWD", dir);
        if let Some(p) = self.foam_library_path() {
            c.env("LD_LIBRARY_PATH", p);
        }
        c
    }

    /// foamDictionary, run in `dir`, printing and writing numbers at FOAM_DICTIONARY_DIGITS
    /// significant digits instead of OpenFOAM's 6 (etc/controlDict `InfoSwitches/
    /// writePrecision`). At 6, `-value` reads 60.00000006 as 60, and `-set` writes the whole
    /// file back with every number rounded: 1.23456789012 becomes 1.23457. The switch is read
    /// once at start-up (a static, before `-info-switch` is parsed), so it comes from a site
    /// etc/controlDict: this process's own WM_PROJECT_SITE, whose controlDict holds nothing
    /// but the precision (the rest of etc/ still comes from WM_PROJECT_DIR; a user's own
    /// WM_PROJECT_SITE is not seen by these calls).
    pub fn foam_dictionary_command(&self, dir: &Path) -> std::process::Command {
        let mut c = self.foam_command(&self.foam_dictionary, dir);
        if let Some(site) = foam_precision_site() {
            c.env("WM_PROJECT_SITE", site);
        }
        c
    }

    /// LD_LIBRARY_PATH with the repository's build/lib first when it holds the real
    /// libscotchDecomp.so (scripts/setup-scotch.sh): Debian's decomposePar links the stub
    /// of /usr/lib by name, so the first one found on the path is the one loaded.
    pub fn foam_library_path(&self) -> Option<String> {
        let lib = self.repo.as_ref()?.join("build/lib");
        if !lib.join("libscotchDecomp.so").is_file() {
            return None;
        }
        let lib = lib.to_string_lossy().to_string();
        Some(match std::env::var("LD_LIBRARY_PATH") {
            Ok(old) if old.split(':').any(|d| d == lib) => old,
            Ok(old) if !old.is_empty() => format!("{lib}:{old}"),
            _ => lib,
        })
    }

    /// An OpenFOAM utility by name (blockMesh, setFields, decomposePar, ...).
    pub fn foam_tool(&self, name: &str) -> PathBuf {
        which(name).unwrap_or_else(|| PathBuf::from("/usr/bin").join(name))
    }
}
