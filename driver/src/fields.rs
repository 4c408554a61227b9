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

/// The metal fraction of a cell, alpha' = alpha1 + (1 - eps) clipped to [0, 1]: the melt
/// plus the painted particles (paper section 2.2); alpha1 alone without a voidfraction field.
pub fn metal_fraction(alpha: &[f64], voidfraction: Option<&[f64]>) -> Vec<f64> {
    match voidfraction {
        Some(eps) => alpha.iter().zip(eps).map(|(a, e)| (a + 1.0 - e).clamp(0.0, 1.0)).collect(),
        None => alpha.to_vec(),
    }
}

/// The melt pool as the interval it spans along each axis, m: `lo[k]..hi[k]` in x, y, z.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoolSpan {
    pub lo: [f64; 3],
    pub hi: [f64; 3],
}

impl PoolSpan {
    pub fn length(&self) -> f64 {
        self.hi[0] - self.lo[0]
    }
    pub fn width(&self) -> f64 {
        self.hi[1] - self.lo[1]
    }
    /// Depth of the pool's bottom below a surface height (0 if the bottom is above it).
    pub fn depth_below(&self, surface: f64) -> f64 {
        (surface - self.lo[2]).max(0.0)
    }
}

/// The melt pool, measured so that it moves continuously with the fields (docs/track-metrics.md
/// "The melt-pool measure"). Along each axis the metal temperature is projected onto the
/// stations (the distinct cell-centre coordinates): P(s) = the largest T of the metal cells
/// (`metal` >= 0.5) at station s. The pool is the contiguous run of stations with P >=
/// `liquidus` around the station of the hottest metal cell; each end lies where P, linear
/// between the last station inside and the first outside, crosses the liquidus. So a change
/// dT of an end station's T moves the end by about dT over P's drop to the next station, in
/// spacings, not by a cell; and a molten cell separated from the pool by a station with no
/// molten metal does not count.
/// Ends: a station without any metal ends the run half-way to it; at the mesh's edge the end
/// is the boundary face (half the last spacing out). Graded meshes: the interpolation uses
/// the stations' own spacing. One station along an axis: that axis's extent is 0. None if
/// no metal cell reaches the liquidus.
pub fn pool_extent(centres: &[[f64; 3]], t: &[f64], metal: &[f64], liquidus: f64) -> Option<PoolSpan> {
    let is_metal = |i: usize| metal[i] >= 0.5;
    // the first of equally hot cells, so that the seed does not depend on a tie's order
    let hottest =
        (0..centres.len()).filter(|&i| is_metal(i)).fold(None, |best: Option<usize>, i| if best.map_or(true, |b| t[i] > t[b]) { Some(i) } else { best })?;
    if !(t[hottest] >= liquidus) {
        return None;
    }
    let span = centres.iter().fold(0.0f64, |m, c| m.max(c[0].abs()).max(c[1].abs()).max(c[2].abs()));
    let tol = 1e-9 * span.max(1e-30);
    let mut lo = [0.0; 3];
    let mut hi = [0.0; 3];
    for k in 0..3 {
        let st = unique_sorted(centres.iter().map(|c| c[k]).collect(), tol);
        let station = |x: f64| st.partition_point(|&s| s < x - tol).min(st.len() - 1);
        let mut p = vec![f64::NEG_INFINITY; st.len()];
        for i in (0..centres.len()).filter(|&i| is_metal(i)) {
            let s = station(centres[i][k]);
            p[s] = p[s].max(t[i]);
        }
        let seed = station(centres[hottest][k]);
        // the end beyond station `inside` toward its neighbour `outside` (None: the mesh's edge)
        let end = |inside: usize, outside: Option<usize>| -> f64 {
            let x = st[inside];
            match outside {
                None if st.len() == 1 => x,
                None => {
                    let other = if inside == 0 { st[1] } else { st[inside - 1] };
                    x + 0.5 * (x - other)
                }
                Some(o) if p[o] == f64::NEG_INFINITY => 0.5 * (x + st[o]),
                Some(o) => x + (st[o] - x) * (p[inside] - liquidus) / (p[inside] - p[o]),
            }
        };
        let (mut a, mut b) = (seed, seed);
        while a > 0 && p[a - 1] >= liquidus {
            a -= 1;
        }
        while b + 1 < st.len() && p[b + 1] >= liquidus {
            b += 1;
        }
        lo[k] = end(a, a.checked_sub(1));
        hi[k] = end(b, (b + 1 < st.len()).then_some(b + 1));
    }
    Some(PoolSpan { lo, hi })
}

/// Cell centres of an OpenFOAM case, written by OpenFOAM's own `postProcess -func
/// writeCellCentres` (an independent code path from slmFoam's painting).
pub fn cell_centres(cfd: &Path) -> Result<Vec<[f64; 3]>, crate::error::Failure> {
    let env = crate::env::Environment::discover();
    let out = env.foam_command(&env.foam_tool("postProcess"), cfd).args(["-func", "writeCellCentres", "-latestTime", "-case"]).arg(cfd).output()?;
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
    parse_vector_internal_field(&std::fs::read_to_string(&file)?).ok_or_else(|| crate::error::Failure::field(&file, "cannot read internalField"))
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

    /// A block of `n` cubic cells of side `h` starting at the origin, with T and the metal
    /// fraction from functions of the centre.
    fn block(n: [usize; 3], h: f64, t: impl Fn([f64; 3]) -> f64, metal: impl Fn([f64; 3]) -> f64) -> (Vec<[f64; 3]>, Vec<f64>, Vec<f64>) {
        let mut c = Vec::new();
        for k in 0..n[2] {
            for j in 0..n[1] {
                for i in 0..n[0] {
                    c.push([(i as f64 + 0.5) * h, (j as f64 + 0.5) * h, (k as f64 + 0.5) * h]);
                }
            }
        }
        let tv = c.iter().map(|&x| t(x)).collect();
        let mv = c.iter().map(|&x| metal(x)).collect();
        (c, tv, mv)
    }

    #[test]
    fn the_pool_is_molten_metal_not_hot_gas() {
        // 4 x 1 x 3 cells of 1 um, surface at z = 2 um: melt (2000 K) in the two metal cells
        // at x = 0.5, 1.5 um of the top metal layer, the metal around at 1000 K, hot gas
        // (2500 K, metal 0.2) above and beside: only the melt counts. Along x the projected T
        // is 2000, 2000, 1000 (the metal cells of the bottom layer), 1000: the end lies between
        // 1.5 and 2.5 um where 2000 -> 1000 K crosses 1923 K (x = 1.5 + 77/1000), the other
        // end at the boundary face x = 0. Along z: 1000 K at z = 0.5, 2000 K at 1.5 um: the
        // bottom at 1.5 - 77/1000 um, 0.577 um below the surface.
        let (c, t, m) = block(
            [4, 1, 3],
            1.0,
            |x| {
                if x[2] > 2.0 || (x[2] > 1.0 && x[0] > 2.0) {
                    2500.0
                } else if x[2] > 1.0 {
                    2000.0
                } else {
                    1000.0
                }
            },
            |x| if x[2] > 2.0 || (x[2] > 1.0 && x[0] > 2.0) { 0.2 } else { 1.0 },
        );
        let p = pool_extent(&c, &t, &m, 1923.0).unwrap();
        assert!((p.lo[0] - 0.0).abs() < 1e-12 && (p.hi[0] - 1.577).abs() < 1e-12, "{p:?}");
        assert!(p.width().abs() < 1e-12, "one station in y: no width, {p:?}");
        assert!((p.depth_below(2.0) - 0.577).abs() < 1e-12, "{p:?}");
        // Without metal anywhere there is no pool, however hot the gas.
        assert!(pool_extent(&c, &t, &vec![0.0; c.len()], 1923.0).is_none());
        // Below the liquidus everywhere: none.
        assert!(pool_extent(&c, &vec![1900.0; c.len()], &m, 1923.0).is_none());
    }

    #[test]
    fn a_linear_isotherm_is_found_to_round_off() {
        // T = 2400 K - 10 K/um x - 30 K/um |y - 1.25 um| - 30 K/um z, 2.5 um cells, 40 x 10 x
        // 10, all metal. The hottest cell is at (1.25, 1.25, 1.25) um and every projection takes
        // its largest T on the lines through it, so the projections are linear between
        // stations and the interpolated ends are the liquidus isotherm's, to round-off.
        let h = 2.5;
        let t = |x: [f64; 3]| 2400.0 - 10.0 * x[0] - 30.0 * (x[1] - 1.25).abs() - 30.0 * x[2];
        let (c, tv, m) = block([40, 10, 10], h, t, |_| 1.0);
        let p = pool_extent(&c, &tv, &m, 1923.0).unwrap();
        let x_end = (2400.0 - 1923.0 - 30.0 * 1.25) / 10.0;
        let y_end = 1.25 + (2400.0 - 10.0 * 1.25 - 30.0 * 1.25 - 1923.0) / 30.0;
        let z_end = (2400.0 - 10.0 * 1.25 - 1923.0) / 30.0;
        assert!(
            (p.hi[0] - x_end).abs() < 1e-9 && (p.hi[1] - y_end).abs() < 1e-9 && (p.hi[2] - z_end).abs() < 1e-9,
            "{p:?}: expected ends {x_end}, {y_end}, {z_end} um"
        );
        // the hot side is the mesh's edge: its boundary face
        assert!(p.lo.iter().all(|v| v.abs() < 1e-12), "{p:?}");
    }

    #[test]
    fn an_ellipsoidal_pool_is_measured_to_a_small_fraction_of_a_cell() {
        // T = 1923 K + 600 K (1 - (x-x0)^2/a^2 - (y-y0)^2/b^2 - (z-z0)^2/c^2): its liquidus
        // isotherm is the ellipsoid of semi-axes a, b, c about (x0, y0, z0) = a cell centre, so
        // the pool is 2a long, 2b wide and c deep below z0 (the "surface"). Metal below z0 + 0.5
        // cell only. Linear interpolation of the quadratic profile puts an end off by about
        // h^2/(8 a) (the chord's error T'' h^2/8 over the slope at the crossing): 0.03 of a
        // cell for the shortest semi-axis (11.9 um); the bound is 0.1 cell.
        let h = 2.5;
        let (x0, y0, z0) = (51.25, 26.25, 36.25);
        let (a, b, cz) = (37.0, 16.3, 11.9);
        let t = |x: [f64; 3]| 1923.0 + 600.0 * (1.0 - ((x[0] - x0) / a).powi(2) - ((x[1] - y0) / b).powi(2) - ((x[2] - z0) / cz).powi(2));
        let (c, tv, m) = block([44, 22, 16], h, t, |x| if x[2] < z0 + 0.5 * h { 1.0 } else { 0.0 });
        let p = pool_extent(&c, &tv, &m, 1923.0).unwrap();
        for (got, want, axis) in [(p.length(), 2.0 * a, "length"), (p.width(), 2.0 * b, "width"), (p.depth_below(z0), cz, "depth")] {
            assert!((got - want).abs() < 0.1 * h, "{axis}: {got} um against {want} um (cell {h} um)");
        }
    }

    #[test]
    fn a_detached_molten_cell_does_not_count_and_one_kelvin_moves_the_end_by_its_fraction() {
        // A pool along x: T = 2100 - 20 x - y - z (K, x in um, 1 um cells, 30 x 3 x 3, all
        // metal): projected along x, 2099 - 20 x, the liquidus at x = 8.8 um. A lone cell at x = 12.5 um (three stations below the
        // liquidus between it and the pool) at 1930 K must not count.
        let base = |x: [f64; 3]| 2100.0 - 20.0 * x[0] - 1.0 * x[1] - 1.0 * x[2];
        let (c, mut t, m) = block([30, 3, 3], 1.0, base, |_| 1.0);
        let lone = c.iter().position(|x| (x[0] - 12.5).abs() < 1e-9 && (x[1] - 1.5).abs() < 1e-9 && (x[2] - 0.5).abs() < 1e-9).unwrap();
        t[lone] = 1930.0;
        let p = pool_extent(&c, &t, &m, 1923.0).unwrap();
        // the hottest cell is at y = z = 0.5: the projection along x is 2099 - 20 x
        let end = (2099.0 - 1923.0) / 20.0;
        assert!((p.hi[0] - end).abs() < 1e-9, "the lone cell counted: end {} um, expected {end} um", p.hi[0]);
        // Continuity: the last station inside (x = 8.5 um, 1929 K) cooled by dt moves the end
        // by at most dt over that station's drop to the next (19-20 K): a fraction of a cell,
        // not a whole cell (its next hottest cell, 1928 K, then holds the projection).
        let last = c.iter().position(|x| (x[0] - 8.5).abs() < 1e-9 && (x[1] - 0.5).abs() < 1e-9 && (x[2] - 0.5).abs() < 1e-9).unwrap();
        for dt in [1.0, 6.0, 6.5] {
            let mut t2 = t.clone();
            t2[last] -= dt;
            let q = pool_extent(&c, &t2, &m, 1923.0).unwrap();
            // the station's projection is max(that cell, the next hottest at x = 8.5: 2099 - 170 - 1 = 1928 K)
            let p85 = (1929.0 - dt).max(1928.0);
            let want = 8.5 + (p85 - 1923.0) / (p85 - 1909.0);
            assert!(
                (q.hi[0] - want).abs() < 1e-9 && (q.hi[0] - p.hi[0]).abs() <= dt / 19.0 + 1e-9,
                "-{dt} K: end {} um, expected {want} um (before {} um)",
                q.hi[0],
                p.hi[0]
            );
        }
        // The end station dropping through the liquidus: the end moves continuously to it.
        let mut t3 = t.clone();
        for (i, x) in c.iter().enumerate() {
            if (x[0] - 8.5).abs() < 1e-9 {
                t3[i] = t3[i].min(1923.0 - 1e-6);
            }
        }
        let r = pool_extent(&c, &t3, &m, 1923.0).unwrap();
        assert!((r.hi[0] - 8.5).abs() < 1e-6, "just below the liquidus at x = 8.5 um: end {} um", r.hi[0]);
    }

    #[test]
    fn graded_stations_and_empty_stations() {
        // Stations at x = 0.5, 1.5, 3, 5 (graded); T 2000, 1950, 1900, 1800 K: the end between 1.5
        // and 3 at 1.5 + 1.5 * 27/50. With no metal at x = 3 the end is half-way, 2.25.
        let xs = [0.5, 1.5, 3.0, 5.0];
        let c: Vec<[f64; 3]> = xs.iter().map(|&x| [x, 0.5, 0.5]).collect();
        let t = vec![2000.0, 1950.0, 1900.0, 1800.0];
        let p = pool_extent(&c, &t, &[1.0; 4], 1923.0).unwrap();
        assert!((p.hi[0] - (1.5 + 1.5 * 27.0 / 50.0)).abs() < 1e-12 && p.lo[0].abs() < 1e-12, "{p:?}");
        let q = pool_extent(&c, &t, &[1.0, 1.0, 0.0, 1.0], 1923.0).unwrap();
        assert!((q.hi[0] - 2.25).abs() < 1e-12, "{q:?}");
        // The pool at the mesh's far edge: the boundary face, half the last spacing out (6).
        let r = pool_extent(&c, &[1800.0, 1900.0, 1950.0, 2000.0], &[1.0; 4], 1923.0).unwrap();
        assert!((r.hi[0] - 6.0).abs() < 1e-12 && (r.lo[0] - (3.0 - 1.5 * 27.0 / 50.0)).abs() < 1e-12, "{r:?}");
    }
}
