//! The bare-plate single track (tutorials/validation/barePlate, and the metal half-space
//! of tutorials/validation/eagarTsai for the conduction-only run): the mesh and track of one
//! size, the three kinds of run, and the melt pool read from the written T (and alpha.metal).
//! Shared by the bare-plate validation and the 300 W keyhole of flow-hard.

use crate::error::Failure;
use crate::verify::harness::fields::{latest_time, read_scalar_in};
use crate::verify::harness::foam::{entry, prepare, run_slm_foam, set, set_macro};
use crate::verify::harness::logs::flow_lines;
use crate::verify::harness::{tutorials, Scratch};
use std::time::Instant;

pub const TM: f64 = 1878.0; // melt boundary: the solidus of Ti-6Al-4V (materialProperties, K)

pub const SPEED: f64 = 0.6;

/// Mesh and track of one size (cubes of dx; metal z in [-zmetal, 0], gas [0, zgas]).
#[derive(Clone, Copy)]
pub struct Size {
    pub dx: f64,
    pub xlen: f64,
    pub ylen: f64,
    pub zmetal: f64,
    pub zgas: f64,
    pub track: (f64, f64),
}

impl Size {
    pub fn n(&self, l: f64) -> usize {
        (l / self.dx).round() as usize
    }
    /// The time step of all three runs: at most 0.8 of the capillary limit
    /// sqrt((rho1 + rho2) dx^3 / (2 pi sigma)) (the flow-on run adapts below it), a whole
    /// number of steps over the track.
    pub fn dt(&self) -> (f64, usize) {
        let cap = ((4420.0 + 1.0) * self.dx.powi(3) / (2.0 * std::f64::consts::PI * 1.5)).sqrt();
        let t_end = (self.track.1 - self.track.0) / SPEED;
        let steps = (t_end / (0.8 * cap)).ceil() as usize;
        (t_end / steps as f64, steps)
    }
}

/// A temperature field on the block mesh nx x ny x nz (cell i + nx (j + ny k)), the metal
/// surface at the face k = nzm (z = 0), and alpha (None: all metal).
pub struct Field {
    pub nx: usize,
    pub ny: usize,
    pub nz: usize,
    pub nzm: usize,
    pub dx: f64,
    pub t: Vec<f64>,
    pub alpha: Option<Vec<f64>>,
}

impl Field {
    pub fn c(&self, i: usize, j: usize, k: usize) -> usize {
        i + self.nx * (j + self.ny * k)
    }
    pub fn metal(&self, c: usize) -> bool {
        self.alpha.as_ref().map_or(true, |a| a[c] >= 0.5)
    }
    pub fn zc(&self, k: usize) -> f64 {
        (k as f64 - self.nzm as f64 + 0.5) * self.dx
    }
    /// Lowest metal surface (sum of alpha dz over a column, relative to z = 0) in the row
    /// next to the symmetry plane, and the highest: the depression and the hump (m).
    pub fn surface_range(&self) -> (f64, f64) {
        let (mut lo, mut hi) = (0.0f64, 0.0f64);
        for i in 0..self.nx {
            let h = match &self.alpha {
                Some(a) => (0..self.nz).map(|k| a[self.c(i, 0, k)]).sum::<f64>() * self.dx - self.nzm as f64 * self.dx,
                None => 0.0,
            };
            lo = lo.min(h);
            hi = hi.max(h);
        }
        (lo, hi)
    }

    /// Depth of the pool below the *deformed* metal surface of its column (m), largest over
    /// x in the row next to the symmetry plane (reported beside the depth below z = 0).
    pub fn depth_below_surface(&self) -> f64 {
        let cross = |a: f64, fa: f64, b: f64, fb: f64| a + (TM - fa) / (fb - fa) * (b - a);
        let mut best: f64 = 0.0;
        for i in 0..self.nx {
            let h = match &self.alpha {
                Some(a) => (0..self.nz).map(|k| a[self.c(i, 0, k)]).sum::<f64>() * self.dx - self.nzm as f64 * self.dx,
                None => 0.0,
            };
            for k in 1..self.nz {
                let (c0, c1) = (self.c(i, 0, k), self.c(i, 0, k - 1));
                if self.metal(c0) && self.metal(c1) && self.t[c0] >= TM && self.t[c1] < TM {
                    best = best.max(h - cross(self.zc(k), self.t[c0], self.zc(k - 1), self.t[c1]));
                }
            }
        }
        best
    }

    /// (width, depth, x of the deepest point) of the region T >= TM inside the metal:
    /// the width is twice the largest y where T crosses TM between two metal cells along y
    /// (any x, any layer), the depth the largest distance below the original surface z = 0
    /// where T crosses TM between two metal cells along z in the row next to the
    /// symmetry plane; linear interpolation between cell centres.
    pub fn pool(&self) -> (f64, f64, usize) {
        self.pool_at(TM)
    }

    /// `pool` of the isotherm `tm` (another material's melt boundary).
    pub fn pool_at(&self, tm: f64) -> (f64, f64, usize) {
        let cross = |a: f64, fa: f64, b: f64, fb: f64| a + (tm - fa) / (fb - fa) * (b - a);
        let mut hw: f64 = 0.0;
        for k in 0..self.nz {
            for i in 0..self.nx {
                for j in 0..self.ny - 1 {
                    let (c0, c1) = (self.c(i, j, k), self.c(i, j + 1, k));
                    if self.metal(c0) && self.metal(c1) && self.t[c0] >= tm && self.t[c1] < tm {
                        hw = hw.max(cross((j as f64 + 0.5) * self.dx, self.t[c0], (j as f64 + 1.5) * self.dx, self.t[c1]));
                    }
                }
            }
        }
        let (mut depth, mut ix) = (0.0, 0);
        for i in 0..self.nx {
            for k in 1..self.nz {
                let (c0, c1) = (self.c(i, 0, k), self.c(i, 0, k - 1));
                if self.metal(c0) && self.metal(c1) && self.t[c0] >= tm && self.t[c1] < tm {
                    let d = -cross(self.zc(k), self.t[c0], self.zc(k - 1), self.t[c1]);
                    if d > depth {
                        depth = d;
                        ix = i;
                    }
                }
            }
        }
        (2.0 * hw, depth, ix)
    }
}

pub struct Run {
    pub field: Field,
    pub width: f64,
    pub depth: f64,
    pub ix: usize,
    pub max_t: f64,
    pub max_u: f64,
    pub clipped: u64,
    pub floored: u64,
    pub bounded: u64,
    pub steps: usize,
    pub wall: f64,
}

/// The entries of the bare plate's constant/slmProperties that make its scene (material,
/// latent heat, surface losses), copied into the conduction-only run.
pub const SCENE: &[&str] = &["metal", "physics/latentHeat", "physics/convection", "physics/radiation", "physics/evaporation", "surfaceLosses"];

/// (absorbed, VoF) of the last cumulative energy ledger line (J).
pub fn ledger(log: &str) -> (f64, f64) {
    let l = log.lines().filter(|l| l.starts_with("Energy ledger: cumulative")).last().unwrap_or("");
    let after = |k: &str| l.split(k).nth(1).and_then(|r| r.split_whitespace().next()).and_then(|v| v.parse::<f64>().ok()).unwrap_or(f64::NAN);
    (after("absorbed "), after(") VoF "))
}

/// Which of the three runs.
#[derive(Clone, Copy, PartialEq)]
pub enum Kind {
    ConductionOnly,
    FlowOff,
    FlowOn,
}

pub fn run(kind: Kind, power: f64, sz: Size) -> Result<Run, Failure> {
    Ok(run_with(kind, power, sz, &[])?.0)
}

/// A run with extra entries of constant/slmProperties; also returns slmFoam's log.
pub fn run_with(kind: Kind, power: f64, sz: Size, extra: &[(&str, &str)]) -> Result<(Run, String), Failure> {
    let t0 = Instant::now();
    let (dt, steps) = sz.dt();
    let t_end = dt * steps as f64;
    let (nx, ny, nzm) = (sz.n(sz.xlen), sz.n(sz.ylen), sz.n(sz.zmetal));
    let nzg = if kind == Kind::ConductionOnly { 0 } else { sz.n(sz.zgas) };
    let nz = nzm + nzg;
    let s = Scratch::of(if kind == Kind::ConductionOnly { "validation/eagarTsai" } else { "validation/barePlate" })?;
    let c = &s.case;
    for (e, v) in [("nx", nx), ("ny", ny), ("nz", nz)] {
        set_macro(c, "system/blockMeshDict", e, &v.to_string())?;
    }
    set_macro(c, "system/blockMeshDict", "xmax", &format!("{}", sz.xlen * 1e3))?;
    set_macro(c, "system/blockMeshDict", "ymax", &format!("{}", sz.ylen * 1e3))?;
    set_macro(c, "system/blockMeshDict", "zmin", &format!("{}", -(nzm as f64) * sz.dx * 1e3))?;
    if kind != Kind::ConductionOnly {
        set_macro(c, "system/blockMeshDict", "zmax", &format!("{}", nzg as f64 * sz.dx * 1e3))?;
    }
    let sp = "constant/slmProperties";
    set(c, sp, "laser/power", &format!("{power}"))?;
    set(c, sp, "laser/path/start", &format!("({:e} 0)", sz.track.0))?;
    set(c, sp, "laser/path/end", &format!("({:e} 0)", sz.track.1))?;
    set(c, sp, "laser/path/speed", &format!("{SPEED}"))?;
    let cd = "system/controlDict";
    set(c, cd, "endTime", &format!("{t_end:e}"))?;
    set(c, cd, "writeInterval", &format!("{t_end:e}"))?;
    if kind == Kind::FlowOn {
        // adjustable below dt (Courant, interface Courant, capillary limit)
        set(c, cd, "adjustTimeStep", "yes")?;
        set(c, cd, "deltaT", &format!("{:e}", 0.1 * dt))?;
        set(c, cd, "maxDeltaT", &format!("{dt:e}"))?;
    } else {
        set(c, cd, "adjustTimeStep", "no")?;
        set(c, cd, "deltaT", &format!("{dt:e}"))?;
    }
    if kind == Kind::FlowOff {
        for e in ["flow", "surfaceTension", "marangoni", "darcy"] {
            set(c, sp, &format!("physics/{e}"), "off")?;
        }
        // no advection: the energy matrix is symmetric again
        set(c, "system/fvSolution", "solvers/T", "{ solver PCG; preconditioner DIC; tolerance 1e-13; relTol 0; }")?;
    }
    if kind == Kind::ConductionOnly {
        // the bare plate's scene on the metal half-space: its material library, and a top
        // face value of alpha that gives the top metal cell the loss area the plate's has
        // (1/dx: the plate's surface cell and the gas cell above it hold 0.5/dx each).
        // lossArea paper: the face at 0.5, |grad alpha'| = 0.5/dx, weight 2. metalCells
        // (the default): the cell keeps its own area only (no gas cell hands it the other
        // half), so the face at 0, |grad alpha'| = 1/dx.
        let plate = tutorials()?.join("validation/barePlate/constant");
        std::fs::copy(plate.join("materialProperties"), c.join("constant/materialProperties"))?;
        std::fs::copy(plate.join("slmProperties"), c.join("constant/scene"))?;
        for e in SCENE {
            let v = entry(&c.join("constant/scene"), e)?;
            set(c, sp, e, &v)?;
        }
        let paper = entry(&c.join("constant/scene"), "surfaceLosses/lossArea").map_or(false, |v| v == "paper");
        let top = if paper { "0.5" } else { "0" };
        set(c, "0.orig/alpha.metal", "boundaryField/top", &format!("{{ type fixedValue; value uniform {top}; }}"))?;
    }
    for (e, v) in extra {
        set(c, sp, e, v)?;
    }
    if extra.contains(&("energySolution/transport", "temperature")) && kind == Kind::FlowOn {
        // TEqn.H's advection term makes the energy matrix asymmetric
        set(c, "system/fvSolution", "solvers/T", "{ solver PBiCGStab; preconditioner DILU; tolerance 1e-13; relTol 0; }")?;
    }
    prepare(c, 1)?;
    let (log, _) = run_slm_foam(c, 1, &[])?;
    let n = nx * ny * nz;
    let dir = latest_time(c)?;
    let t = read_scalar_in(&dir, "T", n)?;
    let alpha = if kind == Kind::ConductionOnly { None } else { Some(read_scalar_in(&dir, "alpha.metal", n)?) };
    let field = Field { nx, ny, nz, nzm, dx: sz.dx, t, alpha };
    let (width, depth, ix) = field.pool();
    // largest T of any step (TEqn: ... T min/max lo hi K)
    let max_t =
        log.lines().filter_map(|l| l.strip_prefix("TEqn: ")?.split("T min/max ").nth(1)?.split_whitespace().nth(1)?.parse::<f64>().ok()).fold(0.0, f64::max);
    let l = flow_lines(&log);
    let last = |k: &str| l.last().and_then(|m| m.get(k).copied()).unwrap_or(0.0) as u64;
    let (clipped, floored) = (last("marangoniClipped"), last("sigmaFloored"));
    // cells the enthalpy transport held at its neighbours' bounds (slmFoam limit lines)
    let bounded: u64 = log
        .lines()
        .filter_map(|l| {
            l.strip_prefix("slmFoam limit: enthalpy transport held T at its neighbours' bounds in ")?.split_whitespace().next()?.parse::<u64>().ok()
        })
        .sum();
    let max_u = l.iter().filter_map(|m| m.get("maxU").copied()).fold(0.0, f64::max);
    let nsteps = if kind == Kind::FlowOn { l.len() } else { steps };
    Ok((Run { field, width, depth, ix, max_t, max_u, clipped, floored, bounded, steps: nsteps, wall: t0.elapsed().as_secs_f64() }, log))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pool_of_a_known_field() {
        // T = TM + 1000 - 1e7 (y^2 + z^2) ... a half-cylinder of radius 1e-5 sqrt(100)
        // = 1e-4 m along x below z = 0, on cells of 5 um
        let (nx, ny, nzm, dx) = (4, 40, 40, 5e-6);
        let mut t = vec![0.0; nx * ny * nzm];
        for k in 0..nzm {
            for j in 0..ny {
                for i in 0..nx {
                    let (y, z) = ((j as f64 + 0.5) * dx, (k as f64 - nzm as f64 + 0.5) * dx);
                    t[i + nx * (j + ny * k)] = TM + 1000.0 - 1e11 * (y * y + z * z);
                }
            }
        }
        let f = Field { nx, ny, nz: nzm, nzm, dx, t, alpha: None };
        let (w, d, _) = f.pool();
        assert!((w - 2e-4).abs() < 2e-6, "{w}");
        assert!((d - 1e-4).abs() < 2e-6, "{d}");
    }
}
