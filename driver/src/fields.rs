//! Reading OpenFOAM's ASCII field files and what the summary and pictures derive from
//! them: the metal surface height map and the melt-pool extent.

use std::path::{Path, PathBuf};

/// The internalField of a volScalarField file with `n` cells (uniform or nonuniform).
pub fn read_scalar(path: &Path, n: usize) -> Option<Vec<f64>> {
    let s = std::fs::read_to_string(path).ok()?;
    let start = s.find("internalField")?;
    let rest = &s[start + "internalField".len()..];
    let rest = rest.trim_start();
    if let Some(u) = rest.strip_prefix("uniform") {
        let v: f64 = u.trim_start().split(|c: char| c == ';' || c.is_whitespace()).next()?.parse().ok()?;
        return Some(vec![v; n]);
    }
    let open = rest.find('(')?;
    let count: usize = rest[..open].split_whitespace().last()?.parse().ok()?;
    let close = rest[open..].find(')')? + open;
    let vals: Vec<f64> = rest[open + 1..close].split_whitespace().filter_map(|x| x.parse().ok()).collect();
    (vals.len() == count && count == n).then_some(vals)
}

/// Cell centres grouped into vertical columns of a mesh whose cells are stacked in z
/// (block meshes, as the tutorials use): (x, y) -> indices sorted by z.
pub struct Columns {
    pub xs: Vec<f64>,
    pub ys: Vec<f64>,
    /// columns[iy * xs.len() + ix] = cell indices bottom to top.
    pub columns: Vec<Vec<usize>>,
    pub z: Vec<f64>,
}

fn unique_sorted(mut v: Vec<f64>, tol: f64) -> Vec<f64> {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let mut out: Vec<f64> = Vec::new();
    for x in v {
        if out.last().map_or(true, |l| (x - l).abs() > tol) {
            out.push(x);
        }
    }
    out
}

impl Columns {
    pub fn new(centres: &[[f64; 3]]) -> Option<Columns> {
        let span = centres.iter().fold(0.0f64, |m, c| m.max(c[0].abs()).max(c[1].abs()).max(c[2].abs()));
        let tol = 1e-9 * span.max(1e-30);
        let xs = unique_sorted(centres.iter().map(|c| c[0]).collect(), tol);
        let ys = unique_sorted(centres.iter().map(|c| c[1]).collect(), tol);
        let find = |v: &[f64], x: f64| v.iter().position(|a| (a - x).abs() <= tol);
        let mut columns = vec![Vec::new(); xs.len() * ys.len()];
        for (i, c) in centres.iter().enumerate() {
            let ix = find(&xs, c[0])?;
            let iy = find(&ys, c[1])?;
            columns[iy * xs.len() + ix].push(i);
        }
        let z: Vec<f64> = centres.iter().map(|c| c[2]).collect();
        for col in &mut columns {
            col.sort_by(|a, b| z[*a].partial_cmp(&z[*b]).unwrap());
        }
        Some(Columns { xs, ys, columns, z })
    }

    /// Height of the metal in each column: the bottom face plus the sum of metal
    /// fraction times cell height (cell heights from the centres' spacing).
    pub fn heights(&self, metal: &[f64]) -> Vec<f64> {
        self.columns
            .iter()
            .map(|col| {
                if col.is_empty() {
                    return f64::NAN;
                }
                let zc: Vec<f64> = col.iter().map(|&i| self.z[i]).collect();
                let dz = |k: usize| -> f64 {
                    if zc.len() == 1 {
                        return 0.0;
                    }
                    let lo = if k == 0 { zc[0] - 0.5 * (zc[1] - zc[0]) } else { 0.5 * (zc[k - 1] + zc[k]) };
                    let hi = if k + 1 == zc.len() { zc[k] + 0.5 * (zc[k] - zc[k - 1]) } else { 0.5 * (zc[k] + zc[k + 1]) };
                    hi - lo
                };
                let bottom = if zc.len() > 1 { zc[0] - 0.5 * (zc[1] - zc[0]) } else { zc[0] };
                bottom + col.iter().enumerate().map(|(k, &i)| metal[i].clamp(0.0, 1.0) * dz(k)).sum::<f64>()
            })
            .collect()
    }
}

/// Extent of the molten metal, the cells where `t >= threshold` and the metal fraction
/// (alpha' = alpha1 + 1 - eps) is at least one half: (length in x, width in y, depth in z
/// below `surface`), from the centres of the cells inside, each widened by half a cell. Hot
/// gas above the surface is not pool: without the metal filter a third of the main job's
/// "pool" cells were gas (docs/scaling.md).
pub fn pool_extent(centres: &[[f64; 3]], t: &[f64], metal: &[f64], threshold: f64, surface: f64, cell: [f64; 3]) -> Option<[f64; 3]> {
    let inside: Vec<&[f64; 3]> = centres.iter().zip(t.iter().zip(metal)).filter(|(_, (&v, &m))| v >= threshold && m >= 0.5).map(|(c, _)| c).collect();
    if inside.is_empty() {
        return None;
    }
    let ext = |k: usize| {
        let (lo, hi) = inside.iter().fold((f64::MAX, f64::MIN), |(lo, hi), c| (lo.min(c[k]), hi.max(c[k])));
        (lo - 0.5 * cell[k], hi + 0.5 * cell[k])
    };
    let (x0, x1) = ext(0);
    let (y0, y1) = ext(1);
    let (z0, _) = ext(2);
    Some([x1 - x0, y1 - y0, (surface - z0).max(0.0)])
}

/// Cell centres of an OpenFOAM case, written by OpenFOAM's own `postProcess -func
/// writeCellCentres` (an independent code path from slmFoam's painting).
pub fn cell_centres(cfd: &Path) -> Result<Vec<[f64; 3]>, crate::error::Failure> {
    let env = crate::env::Environment::discover();
    let out = env
        .foam_command(&env.foam_tool("postProcess"), cfd)
        .args(["-func", "writeCellCentres", "-latestTime", "-case"])
        .arg(cfd)
        .output()?;
    if !out.status.success() {
        return Err(crate::error::Failure::program("postProcess -func writeCellCentres", cfd, out.status, String::from_utf8_lossy(&out.stdout)));
    }
    // The newest time directory holds C.
    let mut best: Option<(f64, PathBuf)> = None;
    for e in std::fs::read_dir(cfd)?.flatten() {
        if let Ok(t) = e.file_name().to_string_lossy().parse::<f64>() {
            if e.path().join("C").is_file() && best.as_ref().map_or(true, |(b, _)| t > *b) {
                best = Some((t, e.path().join("C")));
            }
        }
    }
    let file = best.ok_or_else(|| crate::error::Failure::field(cfd, "writeCellCentres wrote no C field"))?.1;
    parse_vector_internal_field(&std::fs::read_to_string(&file)?)
        .ok_or_else(|| crate::error::Failure::field(&file, "cannot read internalField"))
}

fn parse_vector_internal_field(s: &str) -> Option<Vec<[f64; 3]>> {
    let start = s.find("internalField")?;
    let rest = &s[start..];
    let open = rest.find('(')?;
    let n: usize = rest[..open].split_whitespace().last()?.parse().ok()?;
    let mut out = Vec::with_capacity(n);
    for line in rest[open + 1..].lines() {
        let l = line.trim();
        if l.starts_with('(') {
            let v: Vec<f64> = l.trim_matches(|c| c == '(' || c == ')').split_whitespace().filter_map(|x| x.parse().ok()).collect();
            if v.len() == 3 {
                out.push([v[0], v[1], v[2]]);
            }
            if out.len() == n {
                break;
            }
        } else if l == ")" {
            break;
        }
    }
    (out.len() == n).then_some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_a_vector_field() {
        let s = "internalField   nonuniform List<vector> \n3\n(\n(1 2 3)\n(4 5 6)\n(7 8 9e-1)\n)\n;";
        let v = parse_vector_internal_field(s).unwrap();
        assert_eq!(v.len(), 3);
        assert_eq!(v[2], [7.0, 8.0, 0.9]);
    }

    #[test]
    fn heights_of_a_half_filled_column() {
        // One column of 4 cells of 1 unit, centres 0.5 .. 3.5; metal fills 1.5 cells.
        let c: Vec<[f64; 3]> = (0..4).map(|k| [0.0, 0.0, k as f64 + 0.5]).collect();
        let cols = Columns::new(&c).unwrap();
        let h = cols.heights(&[1.0, 0.5, 0.0, 0.0]);
        assert!((h[0] - 1.5).abs() < 1e-12);
    }

    #[test]
    fn reads_uniform_and_nonuniform() {
        let d = tempfile::tempdir().unwrap();
        let p = d.path().join("T");
        std::fs::write(&p, "FoamFile{}\ninternalField   uniform 300;\nboundaryField{}").unwrap();
        assert_eq!(read_scalar(&p, 3).unwrap(), vec![300.0; 3]);
        std::fs::write(&p, "internalField   nonuniform List<scalar> \n3\n(\n1\n2\n3.5\n)\n;\n").unwrap();
        assert_eq!(read_scalar(&p, 3).unwrap(), vec![1.0, 2.0, 3.5]);
    }

    #[test]
    fn the_pool_is_molten_metal_not_hot_gas() {
        // A 4 x 1 x 3 block of 1 um cells, surface at z = 2 um. Melt (T 2000 K >= 1923 K) in
        // the two metal cells at x = 0.5, 1.5 um of the top metal layer; hot gas (2500 K,
        // metal 0.2) above them and beside them at x = 2.5, 3.5 um must not widen the pool.
        let mut c = Vec::new();
        let (mut t, mut m) = (Vec::new(), Vec::new());
        for k in 0..3 {
            for i in 0..4 {
                c.push([i as f64 + 0.5, 0.5, k as f64 + 0.5]);
                let (temp, metal) = if k == 1 && i < 2 {
                    (2000.0, 1.0)
                } else if k == 2 || (k == 1 && i >= 2) {
                    (2500.0, 0.2)
                } else {
                    (1000.0, 1.0)
                };
                t.push(temp);
                m.push(metal);
            }
        }
        let p = pool_extent(&c, &t, &m, 1923.0, 2.0, [1.0; 3]).unwrap();
        assert!((p[0] - 2.0).abs() < 1e-12 && (p[1] - 1.0).abs() < 1e-12 && (p[2] - 1.0).abs() < 1e-12, "{p:?}");
        // Without metal anywhere there is no pool, however hot the gas.
        assert!(pool_extent(&c, &t, &vec![0.0; c.len()], 1923.0, 2.0, [1.0; 3]).is_none());
    }
}
