//! The settling-sphere case (tutorials/validation/settlingSphere: one sphere in a box of
//! fluid, coupled through slm-dem): its mesh, fluid, sphere and run set per run, and its
//! particles.csv track read back.

use crate::error::Failure;
use crate::liggghts_script::set_index_variable;
use crate::verify::harness::foam::{set_entry, set_macro};
use crate::verify::harness::Scratch;
use std::path::Path;

pub const G: f64 = 9.81;

/// ten Cate et al. (2002): sphere diameter and density.
pub const D: f64 = 0.015;

pub const RHO_P: f64 = 1120.0;

/// One run of the settling-sphere case.
pub struct Sphere {
    pub box_m: [f64; 3],
    pub cells: [i64; 3],
    pub centre: [f64; 3],
    /// sphere diameter (ten Cate's D unless a validation's parameters say otherwise)
    pub d: f64,
    pub rho_p: f64,
    pub rho_f: f64,
    pub mu_f: f64,
    pub coupling_interval: f64,
    pub end_time: f64,
    /// false: the sphere is held fixed (no time integration in LIGGGHTS)
    pub integrate: bool,
    pub samples: i64,
    /// Some: graded in x and y (the cells of x, y are then set by it), see `Column`
    pub column: Option<Column>,
}

/// A uniform column of cells of width `dx` around the box's vertical centre line, `width`
/// wide, with cells growing geometrically from `dx` to about `ratio` dx towards the side
/// walls (x and y alike; z stays uniform, the sphere falls through all of it).
#[derive(Debug, Clone, Copy)]
pub struct Column {
    pub width: f64,
    pub dx: f64,
    pub ratio: f64,
}

impl Column {
    /// Cells and the blockMesh multi-section grading across a box side of length `l`:
    /// (cells, "((L_o n_o 1/r) (W n_c 1) (L_o n_o r))").
    pub fn axis(&self, l: f64) -> (i64, String) {
        let n_c = (self.width / self.dx).round().max(1.0) as i64;
        let w = n_c as f64 * self.dx;
        let outer = 0.5 * (l - w);
        // n cells growing by q from dx fill `outer`: dx (q^n - 1)/(q - 1) = outer; take
        // the n whose last/first width q^(n-1) is nearest the asked ratio
        let fill = |n: i64| -> f64 {
            let (mut lo, mut hi) = (1.0_f64, 4.0_f64);
            for _ in 0..200 {
                let q = 0.5 * (lo + hi);
                let sum = if (q - 1.0).abs() < 1e-12 { n as f64 } else { (q.powi(n as i32) - 1.0) / (q - 1.0) };
                if sum * self.dx > outer {
                    hi = q;
                } else {
                    lo = q;
                }
            }
            0.5 * (lo + hi)
        };
        let mut best = (1_i64, f64::MAX, 1.0_f64);
        for n in 1..=((outer / self.dx).ceil() as i64) {
            let q = fill(n);
            let r = q.powi((n - 1) as i32);
            let miss = (r.ln() - self.ratio.ln()).abs();
            if miss < best.1 {
                best = (n, miss, r);
            }
        }
        let (n_o, _, r) = best;
        let spec = format!("(({outer:e} {n_o} {:e}) ({w:e} {n_c} 1) ({outer:e} {n_o} {r:e}))", 1.0 / r);
        (2 * n_o + n_c, spec)
    }
}

impl Sphere {
    /// A cube box of side `l` with `n` cells per side, sphere at its centre.
    pub fn cube(l: f64, n: i64) -> Sphere {
        Sphere {
            box_m: [l; 3],
            cells: [n; 3],
            centre: [l / 2.0; 3],
            d: D,
            rho_p: RHO_P,
            rho_f: 970.0,
            mu_f: 0.373,
            coupling_interval: 1e-3,
            end_time: 3e-3,
            integrate: true,
            samples: 4,
            column: None,
        }
    }

    /// Scratch copy of the tutorial with this run's settings.
    pub fn prepare(&self) -> Result<Scratch, Failure> {
        let s = Scratch::of("validation/settlingSphere")?;
        let cfd = s.case.join("CFD");
        // By text: foamDictionary -set would write blockMeshDict back with its $macros
        // expanded, and later settings of Lx, nx, gx would no longer reach the block
        let set_macro = |k: &str, v: &str| set_macro(&cfd, "system/blockMeshDict", k, v);
        for (k, v) in [("Lx", self.box_m[0]), ("Ly", self.box_m[1]), ("Lz", self.box_m[2])] {
            set_macro(k, &format!("{v:e}"))?;
        }
        let mut cells = self.cells;
        if let Some(col) = self.column {
            for (d, g) in [(0, "gx"), (1, "gy")] {
                let (n, spec) = col.axis(self.box_m[d]);
                cells[d] = n;
                set_macro(g, &spec)?;
            }
        }
        for (k, v) in [("nx", cells[0]), ("ny", cells[1]), ("nz", cells[2])] {
            set_macro(k, &v.to_string())?;
        }
        let tp = cfd.join("constant/transportProperties");
        set_entry(&tp, "metal.rho", &format!("{:e}", self.rho_f))?;
        set_entry(&tp, "metal.nu", &format!("{:e}", self.mu_f / self.rho_f))?;
        let cp = cfd.join("constant/couplingProperties");
        set_entry(&cp, "couplingInterval", &format!("{:e}", self.coupling_interval))?;
        set_entry(&cp, "voidFractionSamples", &self.samples.to_string())?;
        let cd = cfd.join("system/controlDict");
        set_entry(&cd, "endTime", &format!("{:e}", self.end_time))?;
        set_entry(&cd, "writeInterval", &format!("{:e}", self.end_time))?;
        set_entry(&cd, "deltaT", &format!("{:e}", self.coupling_interval))?;
        set_entry(&cd, "maxDeltaT", &format!("{:e}", self.coupling_interval))?;
        let script = s.case.join("DEM/in.liggghts_run");
        let mut text = std::fs::read_to_string(&script)?;
        let vars = [
            ("Lx", self.box_m[0]),
            ("Ly", self.box_m[1]),
            ("Lz", self.box_m[2]),
            ("x0", self.centre[0]),
            ("y0", self.centre[1]),
            ("z0", self.centre[2]),
            ("rhop", self.rho_p),
            ("d", self.d),
            ("integrate", if self.integrate { 1.0 } else { 0.0 }),
        ];
        for (name, value) in vars {
            text = set_index_variable(&text, name, value).ok_or_else(|| Failure::Entry {
                file: script.clone(),
                entry: name.into(),
                message: "no 'variable NAME index' line".into(),
            })?;
        }
        std::fs::write(&script, text)?;
        Ok(s)
    }

    pub fn volume(&self) -> f64 {
        std::f64::consts::PI * self.d.powi(3) / 6.0
    }

    /// The cells blockMesh makes for this run (the graded column sets those of x and y).
    /// ten Cate et al.'s (2002) box scaled with the diameter: 100 x 100 x 160 mm with the
    /// sphere's centre 127.5 mm up at D = 15 mm, cells of `dx`, the sphere free to fall.
    #[allow(clippy::too_many_arguments)]
    pub fn ten_cate_box(d: f64, dx: f64, rho_p: f64, rho_f: f64, mu_f: f64, coupling_interval: f64, end_time: f64, column: Option<Column>) -> Sphere {
        let k = d / 0.015;
        let (lx, lz) = (0.1 * k, 0.16 * k);
        Sphere {
            box_m: [lx, lx, lz],
            cells: [(lx / dx).round() as i64, (lx / dx).round() as i64, (lz / dx).round() as i64],
            centre: [0.5 * lx, 0.5 * lx, 0.1275 * k],
            d,
            rho_p,
            rho_f,
            mu_f,
            coupling_interval,
            end_time,
            integrate: true,
            samples: 4,
            column,
        }
    }

    pub fn mesh_cells(&self) -> [i64; 3] {
        match self.column {
            Some(c) => [c.axis(self.box_m[0]).0, c.axis(self.box_m[1]).0, self.cells[2]],
            None => self.cells,
        }
    }
}

/// Cells of the mesh blockMesh made (log.blockMesh), checked against what the run asked
/// for: the resolution is what these validations are about.
pub fn check_mesh(case: &Path, cells: [i64; 3]) -> Result<i64, Failure> {
    let log = std::fs::read_to_string(case.join("log.blockMesh"))?;
    let n = log
        .lines()
        .find_map(|l| l.trim().strip_prefix("nCells:").and_then(|v| v.trim().parse::<i64>().ok()))
        .ok_or_else(|| Failure::output(&case.join("log.blockMesh"), "no nCells"))?;
    let want = cells[0] * cells[1] * cells[2];
    if n != want {
        return Err(Failure::output(&case.join("log.blockMesh"), format!("blockMesh made {n} cells, the run asked for {want}")));
    }
    Ok(n)
}

/// One row of particles.csv (the one particle of the case).
#[derive(Debug, Clone, Copy)]
pub struct TrackRow {
    pub t: f64,
    pub z: f64,
    pub v: [f64; 3],
    pub solid_volume: f64,
    pub f: [f64; 3],
}

pub fn track(case: &Path) -> Result<Vec<TrackRow>, Failure> {
    let p = case.join("particles.csv");
    let s = std::fs::read_to_string(&p)?;
    let mut out = Vec::new();
    for l in s.lines().skip(1) {
        let v: Vec<f64> = l.split(',').map(|x| x.trim().parse().unwrap_or(f64::NAN)).collect();
        if v.len() < 15 {
            return Err(Failure::output(&p, format!("short line '{l}'")));
        }
        out.push(TrackRow { t: v[1], z: v[5], v: [v[6], v[7], v[8]], solid_volume: v[11], f: [v[12], v[13], v[14]] });
    }
    if out.is_empty() {
        return Err(Failure::output(&p, "no particle rows"));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    #[test]
    fn graded_column_fills_the_side() {
        // D/dx 8 in the ten Cate box: 16 uniform cells of 1.875 mm in the 30 mm column
        let c = super::Column { width: 0.03, dx: 0.015 / 8.0, ratio: 3.0 };
        let (n, spec) = c.axis(0.1);
        assert!(n > 30 && n < 40, "{n} {spec}");
        let w: Vec<f64> = spec.replace(['(', ')'], " ").split_whitespace().map(|x| x.parse().unwrap()).collect();
        assert!((w[0] + w[3] + w[6] - 0.1).abs() < 1e-12);
        assert_eq!(w[4] as i64, 16);
        assert_eq!(w[1] as i64 * 2 + 16, n);
        assert!((w[8] - 3.0).abs() < 0.5 && (w[2] * w[8] - 1.0).abs() < 1e-12);
    }

    #[test]
    fn sets_index_variables() {
        let s = "variable        x0 index 0.05\nvariable x1 equal 2\n";
        let t = crate::liggghts_script::set_index_variable(s, "x0", 0.03).unwrap();
        assert!(t.starts_with("variable        x0 index 0.03\n"));
        assert!(crate::liggghts_script::set_index_variable(s, "x1", 1.0).is_none());
    }
}
