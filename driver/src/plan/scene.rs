//! The numbers of a scene that the plan rests on, read from the case's dictionaries
//! (through foamDictionary, as the rest of the driver): laser, metal, gas, surface losses,
//! flow settings, mesh, time and whether particles and a free surface are present.

use crate::case::mesh_cells;
use crate::env::Environment;
use crate::error::CaseError;
use crate::foamdict::{closest, FoamDict};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The switches slmFoam knows (physicsSwitches.C), in the order of its log.
pub const TERMS: &[&str] = &[
    "energy",
    "laser",
    "attenuation",
    "latentHeat",
    "convection",
    "radiation",
    "evaporation",
    "viscousDissipation",
    "flow",
    "buoyancy",
    "surfaceTension",
    "marangoni",
    "recoil",
    "darcy",
];

/// slmFoam's defaults (physicsSwitches.C): the isothermal flow.
pub fn default_on(term: &str) -> bool {
    matches!(term, "flow" | "buoyancy" | "surfaceTension")
}

/// Switches of `physics` that are the driver's, not slmFoam's: `coupling` (the exchange;
/// physicsSwitches.C skips it).
pub const DRIVER_TERMS: &[&str] = &["coupling"];

/// Entries of `physics` that are not switches: auto itself and the trigger threshold.
pub const AUTO_ENTRIES: &[&str] = &["auto", "boilingTrigger", "recoilTrigger"];

/// The default and the range of physics.boilingTrigger (fraction of T_boil at which a
/// term left off for boiling is switched on): the "within 10 % of boiling".
pub const BOILING_TRIGGER_DEFAULT: f64 = 0.9;
pub const BOILING_TRIGGER_RANGE: (f64, f64) = (0.5, 1.0);

/// The default and the range of physics.recoilTrigger: the recoil pressure, as a fraction
/// of the capillary pressure sigma / L of the estimated pool, from which recoil is on
/// (docs/physics-auto.md: 1 %, like the other groups' thresholds).
pub const RECOIL_TRIGGER_DEFAULT: f64 = 0.01;
pub const RECOIL_TRIGGER_RANGE: (f64, f64) = (1e-4, 1.0);

/// Universal gas constant, J/(mol K) (as momentumSources/recoil).
pub const R_GAS: f64 = 8.314462618;

/// What recoil reads from flow in slmProperties: its pressure law
/// p_r = 0.54 p0 exp(Lv M (T - Tb) / (R T Tb)) (momentumSources/recoil).
#[derive(Debug, Clone, Copy)]
pub struct RecoilLaw {
    pub lv: f64,
    pub molar_mass: f64,
    pub t_boil: f64,
    pub p0: f64,
}

impl RecoilLaw {
    fn c(&self) -> f64 {
        self.lv * self.molar_mass / (R_GAS * self.t_boil)
    }
    /// The recoil pressure at surface temperature t, Pa.
    pub fn pressure(&self, t: f64) -> f64 {
        0.54 * self.p0 * (self.c() * (t - self.t_boil) / t.max(1e-9)).exp()
    }
    /// The temperature at which the pressure is p (the inverse; above 0.54 p0 exp(c),
    /// the law's bound as T -> infinity, none: infinity).
    pub fn temperature_at(&self, p: f64) -> f64 {
        let c = self.c();
        let q = c - (p / (0.54 * self.p0)).ln();
        if q <= 0.0 {
            f64::INFINITY
        } else {
            c * self.t_boil / q
        }
    }
}

/// A temperature-dependent property: piecewise polynomials in T (materialProperties).
#[derive(Debug, Clone)]
pub struct Table(pub Vec<(f64, f64, Vec<f64>)>);

impl Table {
    pub fn constant(v: f64) -> Table {
        Table(vec![(0.0, f64::INFINITY, vec![v])])
    }

    pub fn at(&self, t: f64) -> f64 {
        let seg = self.0.iter().find(|(lo, hi, _)| t >= *lo && t < *hi).or(if t < self.0[0].0 { self.0.first() } else { self.0.last() });
        let c = &seg.unwrap().2;
        c.iter().rev().fold(0.0, |acc, ci| acc * t + ci)
    }

    /// Mean over [t0, t1] (midpoint rule, 64 samples).
    pub fn mean(&self, t0: f64, t1: f64) -> f64 {
        let n = 64;
        (0..n).map(|i| self.at(t0 + (i as f64 + 0.5) * (t1 - t0) / n as f64)).sum::<f64>() / n as f64
    }

    /// Parse "4420" or "( (0 1268 (4420)) (1268 1923 (4465.89 -0.154)) )".
    pub fn parse(s: &str) -> Option<Table> {
        if let Ok(v) = s.trim().parse::<f64>() {
            return Some(Table::constant(v));
        }
        let spaced = s.replace('(', " ( ").replace(')', " ) ");
        let tok: Vec<&str> = spaced.split_whitespace().collect();
        // rows: ( lo hi ( c0 c1 ... ) )
        let mut rows = Vec::new();
        let mut i = 1;
        while i < tok.len() && tok[i] == "(" {
            let lo: f64 = tok.get(i + 1)?.parse().ok()?;
            let hi: f64 = tok.get(i + 2)?.parse().ok()?;
            if tok.get(i + 3) != Some(&"(") {
                return None;
            }
            let mut j = i + 4;
            let mut c = Vec::new();
            while tok.get(j)? != &")" {
                c.push(tok[j].parse().ok()?);
                j += 1;
            }
            if tok.get(j + 1) != Some(&")") || c.is_empty() {
                return None;
            }
            rows.push((lo, hi, c));
            i = j + 2;
        }
        (!rows.is_empty()).then_some(Table(rows))
    }
}

#[derive(Debug, Clone)]
pub struct Metal {
    pub name: String,
    pub rho: Table,
    pub c: Table,
    pub k: Table,
    pub solidus: f64,
    pub liquidus: f64,
    pub boiling: f64,
}

#[derive(Debug, Clone, Copy)]
pub struct Laser {
    /// Incident power, W.
    pub power: f64,
    /// 1/e^2 radius at the focus, m (sigma of the Gaussian = radius / 2).
    pub radius: f64,
    pub absorptivity: f64,
    /// Slowest scan speed of the path, m/s (a table path: its slowest segment).
    pub speed: f64,
    /// laser.absorption paperBeerLambert (needs physics.attenuation on).
    pub beer_lambert: bool,
}

#[derive(Debug, Clone, Copy, Default)]
pub struct Losses {
    pub h: f64,
    pub emissivity: f64,
    pub t_ref: f64,
}

/// Everything the plan reads from a case.
#[derive(Debug, Clone)]
pub struct Scene {
    /// The CFD case (a coupled case's CFD/ or a stand-alone slmFoam case).
    pub cfd: PathBuf,
    pub slm_properties: PathBuf,
    pub auto: bool,
    /// Switches the user wrote in `physics` (overrides under auto).
    pub user: BTreeMap<String, bool>,
    pub boiling_trigger: f64,
    /// physics.recoilTrigger: recoil pressure / capillary pressure that switches recoil on.
    pub recoil_trigger: f64,
    pub laser: Option<Laser>,
    pub metal: Option<Metal>,
    pub t0: f64,
    /// surfaceLosses; None without the dictionary (the losses cannot be built).
    pub losses: Option<Losses>,
    /// flow.dSigmadT, N/(m K).
    pub dsigma_dt: f64,
    /// Surface tension, N/m (transportProperties sigma).
    pub sigma: f64,
    /// Liquid metal viscosity, Pa s (flow.muLiquidus, else transportProperties).
    pub mu_liquid: f64,
    pub rho_gas: f64,
    pub gravity: f64,
    /// flow has what recoil reads (Lv, molarMass, Tboil; p0 101325 Pa by default).
    pub recoil_law: Option<RecoilLaw>,
    /// Gas in the initial fields: a free metal surface exists.
    pub free_surface: bool,
    /// The highest initial temperature, K: 0/T (or 0.orig/T) uniform internalField and
    /// every `volScalarFieldValue T` of setFieldsDict; None without either.
    pub initial_t_max: Option<f64>,
    /// couplingProperties dem (a coupled case with particles); false stand-alone.
    pub particles: bool,
    pub cells: Option<i64>,
    /// Domain extent (x, y, z), m, and the smallest cell size, m (from blockMeshDict).
    pub extent: Option<[f64; 3]>,
    pub dx: Option<f64>,
    pub start_time: f64,
    pub end_time: f64,
    pub delta_t: f64,
    pub max_delta_t: f64,
    pub adjust_time_step: bool,
}

fn req<T>(v: Option<T>, file: &Path, entry: &str, what: &str) -> Result<T, CaseError> {
    v.ok_or_else(|| CaseError::entry(file, entry, format!("missing; expected {what}")))
}

/// The CFD case of `root`: root/CFD for a coupled case, root itself for a slmFoam case.
pub fn cfd_dir(root: &Path) -> Result<PathBuf, CaseError> {
    if !root.is_dir() {
        return Err(CaseError::NoCase(root.to_path_buf()));
    }
    let root = root.canonicalize().map_err(|_| CaseError::NoCase(root.to_path_buf()))?;
    let cfd = if root.join("CFD").is_dir() { root.join("CFD") } else { root.clone() };
    if !cfd.join("constant/slmProperties").is_file() {
        return Err(CaseError::Missing { path: cfd, what: "constant/slmProperties (the scene's physics, laser and metal)".into() });
    }
    Ok(cfd)
}

impl Scene {
    pub fn read(env: &Environment, root: &Path) -> Result<Scene, CaseError> {
        let cfd = cfd_dir(root)?;
        let slm = FoamDict::open(env, &cfd.join("constant/slmProperties"))?;
        let sp = slm.path.clone();

        // physics: switches, auto and its threshold; an unknown entry is an error (slmFoam
        // says so too, but only after the spawn)
        let mut user = BTreeMap::new();
        let mut auto = false;
        let mut boiling_trigger = BOILING_TRIGGER_DEFAULT;
        let mut recoil_trigger = RECOIL_TRIGGER_DEFAULT;
        if let Some(keys) = slm.sub_keywords("physics")? {
            let mut known: Vec<&str> = TERMS.to_vec();
            known.extend(AUTO_ENTRIES);
            known.extend(DRIVER_TERMS);
            for k in keys {
                let entry = format!("physics/{k}");
                if !known.contains(&k.as_str()) {
                    let hint = match closest(&k, &known) {
                        Some(c) => format!("unknown physics term; did you mean '{c}'?"),
                        None => format!("unknown physics term; known: {}", known.join(", ")),
                    };
                    return Err(CaseError::entry(&sp, &entry, hint));
                }
                if k == "boilingTrigger" {
                    let v = req(slm.scalar(&entry, "a fraction of the boiling temperature")?, &sp, &entry, "a number")?;
                    let (lo, hi) = BOILING_TRIGGER_RANGE;
                    if !(v >= lo && v <= hi) {
                        return Err(CaseError::entry(
                            &sp,
                            &entry,
                            format!("{v}: expected a fraction of the boiling temperature in [{lo}, {hi}] (the surface temperature at which recoil and evaporation are switched on)"),
                        ));
                    }
                    boiling_trigger = v;
                } else if k == "recoilTrigger" {
                    let what = "the recoil pressure as a fraction of the capillary pressure sigma/L";
                    let v = req(slm.scalar(&entry, what)?, &sp, &entry, "a number")?;
                    let (lo, hi) = RECOIL_TRIGGER_RANGE;
                    if !(v >= lo && v <= hi) {
                        return Err(CaseError::entry(
                            &sp,
                            &entry,
                            format!("{v}: expected {what} in [{lo}, {hi}] (recoil is switched on where its pressure reaches it)"),
                        ));
                    }
                    recoil_trigger = v;
                } else if k == "auto" {
                    auto = slm.switch(&entry)?.unwrap_or(false);
                } else {
                    user.insert(k.clone(), slm.switch(&entry)?.unwrap_or(false));
                }
            }
            for k in ["boilingTrigger", "recoilTrigger"] {
                if !auto && slm.value(&format!("physics/{k}"))?.is_some() {
                    return Err(CaseError::entry(&sp, &format!("physics/{k}"), "set without physics.auto yes: the trigger is part of the auto plan"));
                }
            }
        }

        let t0 = slm.scalar("initialTemperature", "the initial temperature in K")?.unwrap_or(300.0);

        // metal
        let mat_path = cfd.join("constant/materialProperties");
        let metal = match slm.value("metal")? {
            Some(name) if mat_path.is_file() => {
                let mat = FoamDict::open(env, &mat_path)?;
                let table = |p: &str| -> Result<Table, CaseError> {
                    let e = format!("{name}/{p}");
                    let v = req(mat.value(&e)?, &mat.path, &e, "a number or a table ((Tlo Thi (c0 c1 ..)) ..)")?;
                    Table::parse(&v).ok_or_else(|| CaseError::entry(&mat.path, &e, format!("'{v}': expected a number or a table ((Tlo Thi (c0 c1 ..)) ..)")))
                };
                let temp = |p: &str| -> Result<f64, CaseError> {
                    let e = format!("{name}/{p}");
                    req(mat.scalar(&e, "a temperature in K")?, &mat.path, &e, "a temperature in K")
                };
                Some(Metal {
                    rho: table("rho")?,
                    c: table("C")?,
                    k: table("k")?,
                    solidus: temp("solidus")?,
                    liquidus: temp("liquidus")?,
                    boiling: temp("boiling")?,
                    name,
                })
            }
            _ => None,
        };

        // laser
        let laser = match slm.sub_keywords("laser")? {
            None => None,
            Some(_) => {
                let num = |e: &str, what: &str| -> Result<Option<f64>, CaseError> { slm.scalar(e, what) };
                let power = req(num("laser/power", "the power in W")?, &sp, "laser/power", "the power in W")?;
                let radius = req(num("laser/radius", "the 1/e^2 radius in m")?, &sp, "laser/radius", "the 1/e^2 radius in m")?;
                let absorptivity = match num("laser/absorptivity", "a fraction in [0, 1]")? {
                    Some(a) => a,
                    None => match (&metal, slm.value("metal")?) {
                        (Some(_), Some(name)) => {
                            FoamDict::open(env, &mat_path)?.scalar(&format!("{name}/absorptivity"), "a fraction in [0, 1]")?.unwrap_or(1.0)
                        }
                        _ => 1.0,
                    },
                };
                let speed = match slm.value("laser/path/type")?.as_deref() {
                    Some("line") | Some("tracks") => num("laser/path/speed", "the scan speed in m/s")?.unwrap_or(0.0),
                    Some("table") => table_speed(&slm.value("laser/path/points")?.unwrap_or_default()),
                    _ => 0.0,
                };
                let beer_lambert = slm.value("laser/absorption")?.as_deref() == Some("paperBeerLambert");
                Some(Laser { power, radius, absorptivity, speed, beer_lambert })
            }
        };

        let losses = match slm.sub_keywords("surfaceLosses")? {
            None => None,
            Some(_) => Some(Losses {
                h: slm.scalar("surfaceLosses/convectionCoefficient", "W/(m^2 K)")?.unwrap_or(0.0),
                emissivity: slm.scalar("surfaceLosses/emissivity", "a fraction")?.unwrap_or(0.0),
                t_ref: slm.scalar("surfaceLosses/referenceTemperature", "K")?.unwrap_or(t0),
            }),
        };
        let flow_keys = slm.sub_keywords("flow")?.unwrap_or_default();
        let dsigma_dt = slm.scalar("flow/dSigmadT", "N/(m K)")?.unwrap_or(0.0);
        let recoil_law = if ["Lv", "molarMass", "Tboil"].iter().all(|k| flow_keys.iter().any(|f| f == k)) {
            let num = |k: &str, what: &str| -> Result<f64, CaseError> {
                let e = format!("flow/{k}");
                req(slm.scalar(&e, what)?, &sp, &e, what)
            };
            Some(RecoilLaw {
                lv: num("Lv", "the latent heat of evaporation in J/kg")?,
                molar_mass: num("molarMass", "the molar mass in kg/mol")?,
                t_boil: num("Tboil", "the boiling temperature in K")?,
                p0: slm.scalar("flow/p0", "the ambient pressure in Pa")?.unwrap_or(101325.0),
            })
            .filter(|r| r.lv > 0.0 && r.molar_mass > 0.0 && r.t_boil > 0.0 && r.p0 > 0.0)
        } else {
            None
        };

        // transportProperties: sigma, the metal's nu and rho, the gas's rho
        let tp = cfd.join("constant/transportProperties");
        let (mut sigma, mut mu_liquid, mut rho_gas) = (0.0, 0.0, 1.0);
        if tp.is_file() {
            let t = FoamDict::open(env, &tp)?;
            sigma = t.scalar("sigma", "N/m")?.unwrap_or(0.0);
            let phases = t.value("phases")?.unwrap_or_default();
            let names: Vec<&str> = phases.trim_matches(|c| c == '(' || c == ')').split_whitespace().collect();
            if names.len() == 2 {
                let nu = t.scalar(&format!("{}/nu", names[0]), "m^2/s")?.unwrap_or(0.0);
                let rho = t.scalar(&format!("{}/rho", names[0]), "kg/m^3")?.unwrap_or(0.0);
                mu_liquid = nu * rho;
                rho_gas = t.scalar(&format!("{}/rho", names[1]), "kg/m^3")?.unwrap_or(1.0);
            }
        }
        if let Some(m) = slm.scalar("flow/muLiquidus", "Pa s")? {
            mu_liquid = m;
        }
        let gravity = match FoamDict::open(env, &cfd.join("constant/g")) {
            Ok(g) => g.value("value")?.map_or(9.81, |v| {
                let n: Vec<f64> = v.replace(['(', ')'], " ").split_whitespace().filter_map(|x| x.parse().ok()).collect();
                n.iter().map(|x| x * x).sum::<f64>().sqrt()
            }),
            Err(_) => 9.81,
        };

        let free_surface = free_surface(env, &cfd)?;
        let initial_t_max = initial_t_max(env, &cfd)?;
        let coupling = cfd.join("constant/couplingProperties");
        let particles = cfd.ends_with("CFD") && coupling.is_file() && FoamDict::open(env, &coupling)?.switch("dem")?.unwrap_or(true);

        let cells = mesh_cells(env, &cfd)?.map(|(n, _)| n);
        let (extent, dx) = match block_geometry(env, &cfd)? {
            Some((e, d)) => (Some(e), Some(d)),
            None => (None, None),
        };

        let control = FoamDict::open(env, &cfd.join("system/controlDict"))?;
        let cp = control.path.clone();
        let start_time = control.scalar("startTime", "s")?.unwrap_or(0.0);
        let end_time = req(control.scalar("endTime", "the end time in s")?, &cp, "endTime", "the end time in s")?;
        let delta_t = req(control.scalar("deltaT", "the time step in s")?, &cp, "deltaT", "the time step in s")?;
        let adjust_time_step = control.switch("adjustTimeStep")?.unwrap_or(false);
        let max_delta_t = control.scalar("maxDeltaT", "s")?.unwrap_or(f64::INFINITY);

        Ok(Scene {
            cfd,
            slm_properties: sp,
            auto,
            user,
            boiling_trigger,
            recoil_trigger,
            laser,
            metal,
            t0,
            losses,
            dsigma_dt,
            sigma,
            mu_liquid,
            rho_gas,
            gravity,
            recoil_law,
            free_surface,
            initial_t_max,
            particles,
            cells,
            extent,
            dx,
            start_time,
            end_time,
            delta_t,
            max_delta_t,
            adjust_time_step,
        })
    }
}

/// Slowest segment speed of a table path "((t x y) ...)".
fn table_speed(points: &str) -> f64 {
    let n: Vec<f64> = points.replace(['(', ')'], " ").split_whitespace().filter_map(|x| x.parse().ok()).collect();
    n.chunks(3)
        .collect::<Vec<_>>()
        .windows(2)
        .filter(|w| w[0].len() == 3 && w[1].len() == 3 && w[1][0] > w[0][0])
        .map(|w| ((w[1][1] - w[0][1]).hypot(w[1][2] - w[0][2])) / (w[1][0] - w[0][0]))
        .fold(f64::INFINITY, f64::min)
        .min(1e3)
}

/// Whether the initial fields hold gas: alpha.metal not uniformly 1 (0/ or 0.orig/), or a
/// setFieldsDict that paints alpha.metal (it sets a region apart from the default).
fn free_surface(env: &Environment, cfd: &Path) -> Result<bool, CaseError> {
    let field = ["0/alpha.metal", "0.orig/alpha.metal"].iter().map(|f| cfd.join(f)).find(|p| p.is_file());
    let uniform_one = match &field {
        Some(f) => FoamDict::open(env, f)?.value("internalField")?.map_or(false, |v| {
            let v: Vec<&str> = v.split_whitespace().collect();
            v.len() == 2 && v[0] == "uniform" && v[1].parse::<f64>().map_or(false, |x| x >= 1.0)
        }),
        None => false,
    };
    let painted =
        cfd.join("system/setFieldsDict").is_file() && std::fs::read_to_string(cfd.join("system/setFieldsDict")).map_or(false, |s| s.contains("alpha.metal"));
    Ok(!uniform_one || painted)
}

/// The highest initial temperature of the fields: 0/T (or 0.orig/T) if its internalField is
/// uniform, and the values setFieldsDict gives T (a melt painted beside cold particles).
fn initial_t_max(env: &Environment, cfd: &Path) -> Result<Option<f64>, CaseError> {
    let mut t: Option<f64> = None;
    if let Some(f) = ["0/T", "0.orig/T"].iter().map(|f| cfd.join(f)).find(|p| p.is_file()) {
        if let Some(v) = FoamDict::open(env, &f)?.value("internalField")? {
            let w: Vec<&str> = v.split_whitespace().collect();
            if w.len() == 2 && w[0] == "uniform" {
                t = w[1].parse::<f64>().ok();
            }
        }
    }
    if let Ok(text) = std::fs::read_to_string(cfd.join("system/setFieldsDict")) {
        let w: Vec<&str> = text.split_whitespace().collect();
        for i in 0..w.len().saturating_sub(2) {
            if w[i] == "volScalarFieldValue" && w[i + 1] == "T" {
                if let Ok(x) = w[i + 2].trim_end_matches([')', ';']).parse::<f64>() {
                    t = Some(t.map_or(x, |y: f64| y.max(x)));
                }
            }
        }
    }
    Ok(t)
}

/// Domain extent and smallest cell size of a one-or-more hex-block blockMeshDict (vertices
/// times scale; cell size = block extent / count, uniform grading assumed).
fn block_geometry(env: &Environment, cfd: &Path) -> Result<Option<([f64; 3], f64)>, CaseError> {
    Ok(block_mesh_dict(env, cfd)?.and_then(|b| geometry_of(&b.text, b.scale)))
}

/// A case's system/blockMeshDict as foamDictionary expands it, with its length factor
/// (`scale`, else `convertToMeters`, else 1); None without one.
pub struct BlockMeshDict<'a> {
    pub path: PathBuf,
    pub dict: FoamDict<'a>,
    pub scale: f64,
    pub text: String,
}

pub fn block_mesh_dict<'a>(env: &'a Environment, cfd: &Path) -> Result<Option<BlockMeshDict<'a>>, CaseError> {
    let path = cfd.join("system/blockMeshDict");
    if !path.is_file() {
        return Ok(None);
    }
    let dict = FoamDict::open(env, &path)?;
    let scale = match dict.scalar("scale", "a length factor")? {
        Some(s) => s,
        None => dict.scalar("convertToMeters", "a length factor")?.unwrap_or(1.0),
    };
    let text = dict.expanded()?;
    Ok(Some(BlockMeshDict { path, dict, scale, text }))
}

fn list_after<'a>(tokens: &'a [&'a str], key: &str) -> Option<&'a [&'a str]> {
    let at = tokens.iter().position(|t| *t == key)?;
    if tokens.get(at + 1) != Some(&"(") {
        return None;
    }
    let mut depth = 0;
    for (i, t) in tokens.iter().enumerate().skip(at + 1) {
        match *t {
            "(" => depth += 1,
            ")" => {
                depth -= 1;
                if depth == 0 {
                    return Some(&tokens[at + 2..i]);
                }
            }
            _ => {}
        }
    }
    None
}

pub fn geometry_of(text: &str, scale: f64) -> Option<([f64; 3], f64)> {
    let spaced = text.replace('(', " ( ").replace(')', " ) ").replace(';', " ; ");
    let tokens: Vec<&str> = spaced.split_whitespace().collect();
    let v: Vec<f64> = list_after(&tokens, "vertices")?.iter().filter(|t| **t != "(" && **t != ")").map(|t| t.parse::<f64>().ok()).collect::<Option<_>>()?;
    if v.len() < 24 || v.len() % 3 != 0 {
        return None;
    }
    let pts: Vec<[f64; 3]> = v.chunks(3).map(|c| [c[0] * scale, c[1] * scale, c[2] * scale]).collect();
    let mut ext = [0.0; 3];
    for a in 0..3 {
        let (lo, hi) = pts.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), p| (l.min(p[a]), h.max(p[a])));
        ext[a] = hi - lo;
    }
    // the blocks: hex (8 labels) [zone] (nx ny nz)
    let blocks = list_after(&tokens, "blocks")?;
    let mut dx = f64::INFINITY;
    let mut i = 0;
    while i < blocks.len() {
        if blocks[i] != "hex" {
            i += 1;
            continue;
        }
        let labels: Vec<usize> = blocks.get(i + 2..i + 10)?.iter().map(|t| t.parse().ok()).collect::<Option<_>>()?;
        let mut j = i + 11;
        if blocks.get(j) != Some(&"(") {
            j += 1;
        }
        let n: Vec<f64> = blocks.get(j + 1..j + 4)?.iter().map(|t| t.parse().ok()).collect::<Option<_>>()?;
        let p = |l: usize| pts.get(l).copied();
        let (p0, p1, p3, p4) = (p(labels[0])?, p(labels[1])?, p(labels[3])?, p(labels[4])?);
        let len = |a: [f64; 3], b: [f64; 3]| ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt();
        for (l, c) in [(len(p0, p1), n[0]), (len(p0, p3), n[1]), (len(p0, p4), n[2])] {
            if c > 0.0 {
                dx = dx.min(l / c);
            }
        }
        i = j + 4;
    }
    dx.is_finite().then_some((ext, dx))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables_are_read_and_evaluated() {
        let t = Table::parse("( ( 0 1268 ( 4420 ) ) ( 1268 1923 ( 4465.89 -0.154 ) ) ( 1923 5000 ( 5227.64 -0.68 ) ) )").unwrap();
        assert_eq!(t.at(300.0), 4420.0);
        assert!((t.at(1500.0) - (4465.89 - 0.154 * 1500.0)).abs() < 1e-9);
        assert!((t.at(2000.0) - (5227.64 - 0.68 * 2000.0)).abs() < 1e-9);
        assert!((Table::parse("28.8").unwrap().mean(300.0, 1800.0) - 28.8).abs() < 1e-12);
        assert!(Table::parse("( (0 1 ) )").is_none());
    }

    #[test]
    fn block_geometry_of_an_expanded_dict() {
        let text = "scale 0.001;\nvertices\n(\n (0 0 -0.16) (0.7 0 -0.16) (0.7 0.2 -0.16) (0 0.2 -0.16)\n (0 0 0.04) (0.7 0 0.04) (0.7 0.2 0.04) (0 0.2 0.04)\n);\nblocks ( hex (0 1 2 3 4 5 6 7) (35 10 10) simpleGrading (1 1 1) );";
        let (e, dx) = geometry_of(text, 1e-3).unwrap();
        assert!((e[0] - 7e-4).abs() < 1e-12 && (e[2] - 2e-4).abs() < 1e-12);
        assert!((dx - 2e-5).abs() < 1e-12);
    }

    #[test]
    fn table_path_speed_is_the_slowest_segment() {
        assert!((table_speed("( (0 0 0) (1e-3 1e-3 0) (2e-3 1.5e-3 0) )") - 0.5).abs() < 1e-9);
    }
}
