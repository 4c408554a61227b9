//! The 2D block-mesh cases of the flow validations (one cell across z): a grid, a scratch
//! copy with the mesh set to it, and the initial alpha.metal (and T) written cell by cell from
//! the analytic shapes (a perturbed drop, a melt layer).

use crate::error::Failure;
use crate::verify::harness::fields::write_field;
use crate::verify::harness::foam::{prepare, set};
use crate::verify::harness::Scratch;

/// A 2D block mesh: nx x ny cells of size d (cell i + nx j has its centre at ((i+.5)d, (j+.5)d)).
#[derive(Clone, Copy)]
pub struct Grid {
    pub nx: usize,
    pub ny: usize,
    pub d: f64,
}

impl Grid {
    pub fn centre(&self, c: usize) -> (f64, f64) {
        ((((c % self.nx) as f64) + 0.5) * self.d, (((c / self.nx) as f64) + 0.5) * self.d)
    }
    pub fn n(&self) -> usize {
        self.nx * self.ny
    }
    /// Volume fraction of each cell inside `inside(x, y)`, on 8 x 8 samples.
    pub fn fraction(&self, inside: impl Fn(f64, f64) -> bool) -> Vec<f64> {
        let m = 8;
        (0..self.n())
            .map(|c| {
                let (i, j) = ((c % self.nx) as f64, (c / self.nx) as f64);
                let mut k = 0;
                for a in 0..m {
                    for b in 0..m {
                        let x = (i + (a as f64 + 0.5) / m as f64) * self.d;
                        let y = (j + (b as f64 + 0.5) / m as f64) * self.d;
                        k += inside(x, y) as usize;
                    }
                }
                k as f64 / (m * m) as f64
            })
            .collect()
    }
}

/// Scratch copy of tutorials/validation/<folder>, with the mesh set to `grid` and the domain
/// to nx d x ny d.
pub fn case(folder: &str, grid: Grid) -> Result<Scratch, Failure> {
    let s = Scratch::of(&format!("validation/{folder}"))?;
    let bm = s.case.join("system/blockMeshDict");
    let text = std::fs::read_to_string(&bm)?;
    let (lx, ly) = (grid.nx as f64 * grid.d, grid.ny as f64 * grid.d);
    let mut out = String::new();
    for l in text.lines() {
        let t = l.trim_start();
        if t.starts_with("(0 0 0) (") {
            out += &format!("    (0 0 0) ({lx:e} 0 0) ({lx:e} {ly:e} 0) (0 {ly:e} 0)\n");
        } else if t.starts_with("(0 0 ") {
            let dz = grid.d;
            out += &format!("    (0 0 {dz:e}) ({lx:e} 0 {dz:e}) ({lx:e} {ly:e} {dz:e}) (0 {ly:e} {dz:e})\n");
        } else if t.starts_with("blocks") {
            out += &format!("blocks ( hex (0 1 2 3 4 5 6 7) ({} {} 1) simpleGrading (1 1 1) );\n", grid.nx, grid.ny);
        } else {
            out += l;
            out += "\n";
        }
    }
    std::fs::write(&bm, out)?;
    prepare(&s.case, 1)?;
    Ok(s)
}

pub fn drop_case(folder: &str, grid: Grid, r: f64, eps: f64) -> Result<Scratch, Failure> {
    let s = case(folder, grid)?;
    let (xc, yc) = (0.5 * grid.nx as f64 * grid.d, 0.5 * grid.ny as f64 * grid.d);
    let alpha = grid.fraction(|x, y| {
        let (dx, dy) = (x - xc, y - yc);
        let th = dy.atan2(dx);
        (dx * dx + dy * dy).sqrt() < r * (1.0 + eps * (2.0 * th).cos())
    });
    write_field(&s.case, "alpha.metal", &alpha)?;
    if let Some(c) = curvature_override()? {
        set(&s.case, "constant/slmProperties", "flow.curvature", &c)?;
    }
    Ok(s)
}

/// SLM_DROP_CURVATURE (smoothedAlpha or heightFunction) replaces the drop cases' curvature
/// (heightFunction), to compare the two on the same case.
pub fn curvature_override() -> Result<Option<String>, Failure> {
    match std::env::var("SLM_DROP_CURVATURE") {
        Err(_) => Ok(None),
        Ok(c) if c == "smoothedAlpha" || c == "heightFunction" => Ok(Some(c)),
        Ok(c) => Err(Failure::check("SLM_DROP_CURVATURE", format!("{c}: expected smoothedAlpha or heightFunction"))),
    }
}

/// A melt layer of depth h (cells below h are metal) with T = t0 + g x imposed.
pub fn layer_case(folder: &str, grid: Grid, h: f64, t0: f64, g: f64) -> Result<Scratch, Failure> {
    let s = case(folder, grid)?;
    let alpha = grid.fraction(|_, y| y < h);
    write_field(&s.case, "alpha.metal", &alpha)?;
    let t: Vec<f64> = (0..grid.n()).map(|c| t0 + g * grid.centre(c).0).collect();
    write_field(&s.case, "T", &t)?;
    Ok(s)
}
