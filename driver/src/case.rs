//! Reading and checking a case before anything is spawned or written.
//!
//! Layout (CFDEM-like):
//!   case/CFD/{0,constant,system}           an OpenFOAM case for slmFoam
//!   case/CFD/constant/couplingProperties   the driver's settings (this module)
//!   case/DEM/<demScript>                   the LIGGGHTS input script slm-dem runs

use crate::env::Environment;
use crate::error::CaseError;
use crate::foamdict::{closest, FoamDict};
use crate::liggghts_script;
use std::path::{Path, PathBuf};

/// Entries of couplingProperties that the driver knows, with what each expects.
pub const COUPLING_ENTRIES: &[(&str, &str)] = &[
    ("couplingInterval", "the CFD-DEM exchange period in s, a whole number of DEM time steps"),
    ("dem", "yes/no: whether the scene has particles (no: no DEM program is started)"),
    ("cfdProcs", "number of slmFoam ranks (>= 1); > 1 decomposes the case"),
    ("demProcs", "number of slm-dem ranks (>= 1)"),
    ("demScript", "LIGGGHTS input script in DEM/ that slm-dem runs (default in.liggghts_run)"),
    ("meltCriterion", "liquidus or solidus: the temperature at which a particle is deleted"),
    ("checkpointInterval", "coupling steps between checkpoints in case/checkpoints/ (a whole number >= 0; 0 or absent: none)"),
    ("endWhenSolid", "yes/no (default no): end the run after the first coupling step that ends after the scan path and in which no metal cell reached the solidus; endTime is the latest end (docs/run-control.md)"),
    ("particleTrackInterval", "coupling steps between records of every particle in case/particles.csv (0: none; default 1)"),
    ("voidFractionSamples", "slmFoam: sub-cell samples per direction when painting partly covered cells (>= 1)"),
    ("immersedBoundary", "slmFoam: on/off (default off): impose the particles' rigid-body velocity in the flow (IB correction and projection)"),
    ("ibLoad", "slmFoam: solidFraction (default) or viscousOutside: how the IB load is integrated over the painted cells (immersedBoundary.H, docs/coupling.md)"),
    ("displaceMelt", "slmFoam: yes/no (default yes): at the first coupling step the particles displace the melt (alpha1 <= eps), so alpha' = alpha1 + 1 - eps counts no metal twice; no: one fluid inside and outside the particles"),
    ("surfaceForcesOnParticles", "slmFoam: yes/no (default yes): the particles' load includes the surface forces (CSF, Marangoni, recoil) in their cells, which balance the pressure jump where melt touches a particle; no: -grad p + div tau only"),
    ("ibLoadViscosity", "slmFoam: momentum (default) or mixture: the viscosity of the IB load's viscous stress, the momentum equation's (Eq. 9 where the flow has it) or the two-phase mixture's"),
    ("particleDrag", "slmFoam: implicit (default) or explicit: the load's drag linearised and integrated by the DEM at every DEM step, or the whole load constant over the coupling step (docs/coupling.md)"),
    ("ibMomentumExchange", "slmFoam: stress (default) or reaction: the IB load is the stress over the painted volume, or minus the momentum the rigid velocity gives the fluid in the particle's cells (docs/contact.md)"),
    ("ibSolidFaces", "slmFoam: free (default) or rigid: the faces of the cells more solid than fluid are projected like any face, or carry the particle's rigid flux so that melt cannot flow into a particle (docs/contact.md)"),
    ("ibClosedFaceCells", "slmFoam: flux (default) or keep, with ibSolidFaces rigid: the fluid cells next to a closed face take the velocity of their face fluxes (the change booked on the particle), or keep the projection's (docs/contact.md)"),
    ("ibMomentumLog", "slmFoam: yes/no (default no): log the fluid + particle momentum budget of every time step (docs/contact.md)"),
    ("loadTermsLog", "slmFoam: particles per coupling step whose load terms (pressure, viscous, surface) are logged, largest load/weight first (default 0: none)"),
    ("adaptiveCoupling", "on/off (default on): split a coupling step into shorter exchanges so that no particle moves more than maxDisplacementCells per exchange (docs/coupling.md)"),
    ("maxDisplacementCells", "the largest particle displacement per exchange in cells that adaptiveCoupling allows (> 0; default 0.5)"),
    ("contactSpeed", "the largest particle impact speed in m/s the DEM contact stiffness must hold to 1 % of the radius (Hertz; default 1; docs/dem.md)"),
    ("liquidusTemperature", "slmFoam: T_l in K for meltCriterion liquidus when constant/materialProperties gives none"),
    ("solidusTemperature", "slmFoam: T_s in K for meltCriterion solidus when constant/materialProperties gives none"),
];

#[derive(Debug, Clone)]
pub struct Case {
    pub root: PathBuf,
    pub cfd: PathBuf,
    pub dem_dir: PathBuf,
    pub coupling_interval: f64,
    pub dem: bool,
    pub cfd_procs: i64,
    pub dem_procs: i64,
    pub dem_script: PathBuf,
    /// DEM time step read from the script, s (0 without DEM).
    pub dem_timestep: f64,
    pub dem_steps_per_coupling: i64,
    pub start_time: f64,
    pub end_time: f64,
    pub n_coupling_steps: i64,
    /// Coupling steps between particle records (0: none).
    pub track_interval: i64,
    /// Coupling steps between checkpoints (0: none; SIGTERM/SIGINT write one regardless).
    pub checkpoint_interval: i64,
    /// couplingProperties contactSpeed, m/s (the DEM stiffness check, dem_scene.rs).
    pub contact_speed: Option<f64>,
    /// couplingProperties adaptiveCoupling (default on) and maxDisplacementCells (0.5).
    pub adaptive_coupling: bool,
    pub max_displacement_cells: f64,
    /// couplingProperties endWhenSolid yes: the solidus and the scan path's end it stops at.
    pub end_when_solid: Option<crate::solid_end::SolidEnd>,
}

/// How many whole `step`s fit in `span`, or None if it is not (close to) a whole number.
pub fn whole_ratio(span: f64, step: f64) -> Option<i64> {
    if step <= 0.0 || span < 0.0 {
        return None;
    }
    let r = span / step;
    let n = r.round();
    // Relative tolerance for decimal inputs such as 1e-5 / 1e-7.
    if (r - n).abs() <= 1e-6 * n.max(1.0) {
        Some(n as i64)
    } else {
        None
    }
}

/// Overrides from the command line (options of `slm-couple run`).
#[derive(Debug, Default, Clone, clap::Args)]
pub struct Overrides {
    /// slmFoam ranks (overrides cfdProcs)
    #[arg(long)]
    pub cfd_procs: Option<i64>,
    /// slm-dem ranks (overrides demProcs)
    #[arg(long)]
    pub dem_procs: Option<i64>,
}

impl Case {
    pub fn load(env: &Environment, path: &Path, ov: &Overrides) -> Result<Case, CaseError> {
        if !path.is_dir() {
            return Err(CaseError::NoCase(path.to_path_buf()));
        }
        let root = path.canonicalize().map_err(|_| CaseError::NoCase(path.to_path_buf()))?;
        let cfd = root.join("CFD");
        if !cfd.is_dir() {
            return Err(CaseError::Missing { path: root.clone(), what: "CFD/ (the OpenFOAM case for slmFoam)".into() });
        }
        for sub in ["system", "constant"] {
            if !cfd.join(sub).is_dir() {
                return Err(CaseError::Missing { path: cfd.clone(), what: format!("{sub}/") });
            }
        }
        let control = FoamDict::open(env, &cfd.join("system/controlDict"))?;
        let coupling = FoamDict::open(env, &cfd.join("constant/couplingProperties"))?;

        // Unknown or mistyped entries are errors: a silently ignored setting is a wrong run.
        let known: Vec<&str> = COUPLING_ENTRIES.iter().map(|(k, _)| *k).collect();
        for kw in coupling.keywords()? {
            if !known.contains(&kw.as_str()) {
                let hint = match closest(&kw, &known) {
                    Some(k) => format!("unknown entry; did you mean '{k}'?"),
                    None => format!("unknown entry; known entries are {}", known.join(", ")),
                };
                return Err(CaseError::entry(&coupling.path, &kw, hint));
            }
        }

        let expect = |k: &str| COUPLING_ENTRIES.iter().find(|(n, _)| *n == k).unwrap().1;
        let coupling_interval = coupling
            .scalar("couplingInterval", expect("couplingInterval"))?
            .ok_or_else(|| CaseError::entry(&coupling.path, "couplingInterval", format!("missing; expected {}", expect("couplingInterval"))))?;
        if !(coupling_interval > 0.0) || !coupling_interval.is_finite() {
            return Err(CaseError::entry(&coupling.path, "couplingInterval", format!("{coupling_interval} is not positive")));
        }
        let dem = coupling.switch("dem")?.unwrap_or(true);
        // slmFoam reads it; a value that is not a switch is an error here, before any run
        coupling.switch("immersedBoundary")?;
        coupling.switch("displaceMelt")?;
        coupling.switch("surfaceForcesOnParticles")?;
        coupling.switch("ibMomentumLog")?;
        if let Some(m) = coupling.value("ibMomentumExchange")? {
            if m != "stress" && m != "reaction" {
                return Err(CaseError::entry(&coupling.path, "ibMomentumExchange", format!("'{m}': expected stress or reaction")));
            }
        }
        if let Some(m) = coupling.value("ibSolidFaces")? {
            if m != "free" && m != "rigid" {
                return Err(CaseError::entry(&coupling.path, "ibSolidFaces", format!("'{m}': expected free or rigid")));
            }
        }
        if let Some(m) = coupling.value("ibClosedFaceCells")? {
            if m != "flux" && m != "keep" {
                return Err(CaseError::entry(&coupling.path, "ibClosedFaceCells", format!("'{m}': expected flux or keep")));
            }
        }
        let cfd_procs = match ov.cfd_procs {
            Some(n) => n,
            None => coupling.integer("cfdProcs", expect("cfdProcs"))?.unwrap_or(1),
        };
        if cfd_procs < 1 {
            return Err(CaseError::entry(&coupling.path, "cfdProcs", format!("{cfd_procs}: expected >= 1")));
        }
        let dem_procs = match ov.dem_procs {
            Some(n) => n,
            None => coupling.integer("demProcs", expect("demProcs"))?.unwrap_or(1),
        };
        if dem && dem_procs < 1 {
            return Err(CaseError::entry(&coupling.path, "demProcs", format!("{dem_procs}: expected >= 1 (or dem no;)")));
        }
        // The rigid solid faces' processor-face path is written but has never been run, so
        // it is refused rather than trusted (parallel must equal serial or refuse).
        if cfd_procs > 1 && coupling.value("ibSolidFaces")?.as_deref() == Some("rigid") {
            return Err(CaseError::entry(
                &coupling.path,
                "ibSolidFaces",
                format!("rigid is not verified on a decomposed mesh ({cfd_procs} slmFoam ranks): use cfdProcs 1, or ibSolidFaces free"),
            ));
        }
        // The closed-surface balance joins its surfaces on each rank alone (slmFoam refuses it
        // decomposed too); it acts with the reaction load and the ghost surface's complement.
        if cfd_procs > 1 && coupling.value("ibMomentumExchange")?.as_deref() == Some("reaction") {
            let slm = FoamDict::open(env, &cfd.join("constant/slmProperties"))?;
            let ghost = slm.switch("flow/particlesInSurface")?.unwrap_or(false)
                && slm.value("flow/particleSurface")?.map_or(true, |m| m == "ghost")
                && slm.value("flow/particleSurfaceLoad")?.map_or(true, |m| m == "complement");
            if ghost && slm.switch("flow/particleSurfaceBalance")?.unwrap_or(true) {
                return Err(CaseError::entry(
                    &slm.path,
                    "flow/particleSurfaceBalance",
                    format!("on (the default) with particleSurfaceLoad complement and ibMomentumExchange reaction is not implemented on a decomposed mesh ({cfd_procs} slmFoam ranks): use cfdProcs 1, or particleSurfaceBalance no"),
                ));
            }
        }
        if cfd_procs > 1 {
            // decomposePar takes the rank count from its dictionary; it must agree.
            let dp = FoamDict::open(env, &cfd.join("system/decomposeParDict"))?;
            if let Some(method) = dp.value("method")? {
                if let Some(lib) = stub_decomposition(env, &method) {
                    return Err(CaseError::entry(
                        &dp.path,
                        "method",
                        format!(
                            "{method}: this OpenFOAM's {} is the stub without the {method} library (decomposePar would fail); use simple or hierarchical, or an OpenFOAM built with {method}{}",
                            lib.display(),
                            if method == "scotch" { " (scripts/setup.sh builds the real scotch into build/lib)" } else { "" }
                        ),
                    ));
                }
            }
            let n = dp.integer("numberOfSubdomains", "the number of slmFoam ranks")?;
            if n != Some(cfd_procs) {
                return Err(CaseError::entry(
                    &dp.path,
                    "numberOfSubdomains",
                    format!("{n:?} does not match cfdProcs {cfd_procs} ({})", coupling.path.display()),
                ));
            }
        }
        // More ranks than cells leaves a rank without a cell: decomposePar refuses or
        // slmFoam fails after the spawn, so it is refused here.
        if let Some((cells, from)) = mesh_cells(env, &cfd)? {
            if cfd_procs > cells {
                return Err(CaseError::entry(
                    &coupling.path,
                    "cfdProcs",
                    format!(
                        "{cfd_procs} slmFoam ranks (cfdProcs or --cfd-procs) for a mesh of {cells} cells ({}): expected at most one rank per cell",
                        from.display()
                    ),
                ));
            }
        }
        if let Some(m) = coupling.value("meltCriterion")? {
            if m != "liquidus" && m != "solidus" {
                return Err(CaseError::entry(&coupling.path, "meltCriterion", format!("'{m}': expected liquidus or solidus")));
            }
        }
        let track_interval = coupling.integer("particleTrackInterval", "a whole number of coupling steps")?.unwrap_or(1);
        if track_interval < 0 {
            return Err(CaseError::entry(&coupling.path, "particleTrackInterval", format!("{track_interval}: expected >= 0")));
        }
        let checkpoint_interval = coupling.integer("checkpointInterval", expect("checkpointInterval"))?.unwrap_or(0);
        if checkpoint_interval < 0 {
            return Err(CaseError::entry(&coupling.path, "checkpointInterval", format!("{checkpoint_interval}: expected {}", expect("checkpointInterval"))));
        }
        let adaptive_coupling = coupling.switch("adaptiveCoupling")?.unwrap_or(true);
        let max_displacement_cells = coupling.scalar("maxDisplacementCells", expect("maxDisplacementCells"))?.unwrap_or(0.5);
        if !(max_displacement_cells > 0.0) {
            return Err(CaseError::entry(
                &coupling.path,
                "maxDisplacementCells",
                format!("{max_displacement_cells}: expected {}", expect("maxDisplacementCells")),
            ));
        }
        let contact_speed = coupling.scalar("contactSpeed", expect("contactSpeed"))?;
        if let Some(v) = contact_speed {
            if !(v > 0.0) {
                return Err(CaseError::entry(&coupling.path, "contactSpeed", format!("{v}: expected {}", expect("contactSpeed"))));
            }
        }
        let end_when_solid = match coupling.switch("endWhenSolid")? {
            Some(true) => Some(crate::solid_end::SolidEnd::read(env, &cfd, &coupling.path)?),
            _ => None,
        };
        let script_name = coupling.value("demScript")?.unwrap_or_else(|| "in.liggghts_run".into());
        let dem_dir = root.join("DEM");
        let dem_script = dem_dir.join(&script_name);

        let start_time = control.scalar("startTime", "the start time in s")?.unwrap_or(0.0);
        let end_time =
            control.scalar("endTime", "the end time in s")?.ok_or_else(|| CaseError::entry(&control.path, "endTime", "missing; expected the end time in s"))?;
        if !(end_time > start_time) {
            return Err(CaseError::entry(&control.path, "endTime", format!("{end_time} is not after startTime {start_time}")));
        }
        let n_coupling_steps = whole_ratio(end_time - start_time, coupling_interval).ok_or_else(|| {
            CaseError::entry(
                &coupling.path,
                "couplingInterval",
                format!(
                    "{coupling_interval} s does not divide the run time endTime - startTime = {} s ({}) into whole coupling steps",
                    end_time - start_time,
                    control.path.display()
                ),
            )
        })?;

        let (dem_timestep, dem_steps_per_coupling) = if dem {
            if !dem_dir.is_dir() {
                return Err(CaseError::Missing {
                    path: root.clone(),
                    what: "DEM/ (the LIGGGHTS scripts; or set 'dem no;' in CFD/constant/couplingProperties for a scene without particles)".into(),
                });
            }
            if !dem_script.is_file() {
                return Err(CaseError::entry(&coupling.path, "demScript", format!("the LIGGGHTS script {} does not exist", dem_script.display())));
            }
            let dt = liggghts_script::timestep(&dem_script)?;
            check_restart_files(&root, &dem_dir, &dem_script)?;
            let n = whole_ratio(coupling_interval, dt).filter(|n| *n >= 1).ok_or_else(|| {
                CaseError::entry(
                    &coupling.path,
                    "couplingInterval",
                    format!(
                        "{coupling_interval} s is not a whole number of DEM time steps (timestep {dt} s in {}): {} steps",
                        dem_script.display(),
                        coupling_interval / dt
                    ),
                )
            })?;
            (dt, n)
        } else {
            (0.0, 0)
        };

        Ok(Case {
            root,
            cfd,
            dem_dir,
            coupling_interval,
            dem,
            cfd_procs,
            dem_procs: if dem { dem_procs } else { 0 },
            dem_script,
            dem_timestep,
            dem_steps_per_coupling,
            start_time,
            end_time,
            n_coupling_steps,
            track_interval,
            checkpoint_interval,
            contact_speed,
            adaptive_coupling,
            max_displacement_cells,
            end_when_solid,
        })
    }
}

/// The decomposition library decomposePar links for `method`, if it is OpenFOAM's stub
/// (Debian's OpenFOAM v1912 ships scotch, metis and kahip only as stubs that fail at the
/// first use; scripts/setup-scotch.sh builds the real scotch into build/lib). Found through `ldd decomposePar`; None when it is real or cannot be told.
pub fn stub_decomposition(env: &Environment, method: &str) -> Option<PathBuf> {
    let lib = match method {
        "scotch" => "libscotchDecomp.so",
        "metis" => "libmetisDecomp.so",
        "kahip" => "libkahipDecomp.so",
        _ => return None,
    };
    // ldd with the library path decomposePar gets from the driver (build/lib's scotch first).
    let mut ldd = std::process::Command::new("ldd");
    if let Some(p) = env.foam_library_path() {
        ldd.env("LD_LIBRARY_PATH", p);
    }
    let out = ldd.arg(env.foam_tool("decomposePar")).output().ok()?;
    let text = String::from_utf8_lossy(&out.stdout).to_string();
    let path = text.lines().find_map(|l| {
        let (name, rest) = l.trim().split_once(" => ")?;
        (name == lib).then(|| PathBuf::from(rest.split_whitespace().next().unwrap_or("")))
    })?;
    let bytes = std::fs::read(&path).ok()?;
    let stub = b"This message is from the dummy";
    bytes.windows(stub.len()).any(|w| w == stub).then_some(path)
}

/// Every `read_restart` file of the DEM script must exist (LIGGGHTS runs in DEM/); a
/// missing one is named with the command that makes it.
fn check_restart_files(root: &Path, dem_dir: &Path, script: &Path) -> Result<(), CaseError> {
    for (line, file) in liggghts_script::restart_files(script)? {
        // LIGGGHTS's wildcards ('*' the newest, '%' one file per rank) name no one file.
        if file.contains('*') || file.contains('%') || file.contains('$') {
            continue;
        }
        let path = dem_dir.join(&file);
        if path.is_file() {
            continue;
        }
        let make = if dem_dir.join("in.liggghts_init").is_file() {
            format!("it is the powder bed: make it first with `slm-couple powder {}` (runs DEM/in.liggghts_init)", root.display())
        } else {
            "write it first (LIGGGHTS write_restart) or change the script".to_string()
        };
        return Err(CaseError::entry(script, &format!("read_restart (line {line})"), format!("the restart file {} does not exist; {make}", path.display())));
    }
    Ok(())
}

/// The number of cells of the CFD mesh and the file it is read from: the header of
/// constant/polyMesh/owner ("nCells:N"), or before blockMesh the `blocks` of
/// system/blockMeshDict (hex blocks' cell counts). None when neither can be read this way
/// (a compressed mesh, a blockMeshDict with other block shapes): slmFoam checks it then.
pub fn mesh_cells(env: &Environment, cfd: &Path) -> Result<Option<(i64, PathBuf)>, CaseError> {
    let owner = cfd.join("constant/polyMesh/owner");
    if owner.is_file() {
        let head = std::fs::read(&owner).map_err(|e| CaseError::File { file: owner.clone(), message: format!("cannot read: {e}") })?;
        let head = String::from_utf8_lossy(&head[..head.len().min(4096)]).to_string();
        let n = head.split("nCells:").nth(1).and_then(|r| r.split(|c: char| !c.is_ascii_digit()).next()).and_then(|d| d.parse::<i64>().ok());
        return Ok(n.map(|n| (n, owner)));
    }
    let dict = cfd.join("system/blockMeshDict");
    if cfd.join("constant/polyMesh").is_dir() || !dict.is_file() {
        return Ok(None);
    }
    let text = FoamDict::open(env, &dict)?.expanded()?;
    Ok(block_cells(&text).map(|n| (n, dict)))
}

/// Cells of the `blocks` list of an expanded blockMeshDict: the product of each hex
/// block's three counts, summed; None if any block is not read this way.
fn block_cells(text: &str) -> Option<i64> {
    let at = text.lines().position(|l| l.trim_start().starts_with("blocks"))?;
    let rest: String = text.lines().skip(at).collect::<Vec<_>>().join(" ");
    let rest = rest.trim_start().strip_prefix("blocks")?;
    let spaced = rest.replace('(', " ( ").replace(')', " ) ");
    let tokens: Vec<&str> = spaced.split_whitespace().collect();
    let group_end = |from: usize| -> Option<usize> {
        let mut depth = 0;
        for (i, t) in tokens.iter().enumerate().skip(from) {
            match *t {
                "(" => depth += 1,
                ")" => {
                    depth -= 1;
                    if depth == 0 {
                        return Some(i);
                    }
                }
                _ => {}
            }
        }
        None
    };
    if tokens.first() != Some(&"(") {
        return None;
    }
    let end = group_end(0)?;
    let mut i = 1;
    let mut total = 0i64;
    while i < end {
        if tokens[i] != "hex" {
            return None;
        }
        i = group_end(i + 1)? + 1; // the vertex labels
        if tokens.get(i) != Some(&"(") {
            i += 1; // a cell zone name
        }
        if tokens.get(i) != Some(&"(") {
            return None;
        }
        let counts: Vec<i64> = tokens[i + 1..i + 4].iter().map(|t| t.parse().ok()).collect::<Option<_>>()?;
        total += counts.iter().product::<i64>();
        i = group_end(i)? + 1;
        // the grading: a word (simpleGrading, edgeGrading) and its group
        if tokens.get(i).map_or(false, |t| t.ends_with("Grading")) {
            i = group_end(i + 1)? + 1;
        }
    }
    Some(total)
}

#[cfg(test)]
mod tests {
    use super::whole_ratio;

    #[test]
    fn block_cells_sums_the_hex_blocks() {
        assert_eq!(super::block_cells("blocks          ( hex ( 0 1 2 3 4 5 6 7 ) ( 40 20 20 ) simpleGrading ( 1 1 1 ) );"), Some(16000));
        assert_eq!(
            super::block_cells("blocks\n(\n hex (0 1 2 3 4 5 6 7) zone (2 3 4) simpleGrading (1 1 1)\n hex (0 1 2 3 4 5 6 7) (1 1 1) edgeGrading (1 1 1 1 1 1 1 1 1 1 1 1)\n);"),
            Some(25)
        );
        assert_eq!(super::block_cells("blocks ( prism (0 1 2) (1 1 1) );"), None);
    }

    #[test]
    fn whole_ratio_accepts_decimal_steps() {
        assert_eq!(whole_ratio(2e-5, 1e-7), Some(200));
        assert_eq!(whole_ratio(1e-3, 1e-5), Some(100));
        assert_eq!(whole_ratio(2.5e-5, 1e-5), None);
        assert_eq!(whole_ratio(1e-5, 0.0), None);
    }
}
