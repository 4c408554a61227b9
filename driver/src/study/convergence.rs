//! Mesh convergence of one metric over refine levels: the observed order and the
//! Richardson-extrapolated value from three meshes of any refinement ratios (the procedure
//! of Celik et al., J. Fluids Eng. 130 (2008) 078001), and which runs lie on the
//! cost-error Pareto front.

use serde::Serialize;

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Convergence {
    /// The refine levels used (the three finest), coarse to fine.
    pub levels: Vec<u32>,
    /// Observed order p: f(h) = f0 + C h^p through the three values (None when the values
    /// do not converge monotonically: oscillating or not changing).
    pub order: Option<f64>,
    /// f0, the Richardson-extrapolated value (None without an order).
    pub richardson: Option<f64>,
    /// Why there is no order, if there is none.
    pub note: Option<String>,
}

/// From (refine level, value) pairs with at least three distinct levels.
pub fn converge(points: &[(u32, f64)]) -> Option<Convergence> {
    let mut p: Vec<(u32, f64)> = points.iter().copied().filter(|(_, v)| v.is_finite()).collect();
    p.sort_by_key(|(r, _)| *r);
    p.dedup_by_key(|(r, _)| *r);
    if p.len() < 3 {
        return None;
    }
    let q = &p[p.len() - 3..];
    let levels: Vec<u32> = q.iter().map(|(r, _)| *r).collect();
    let h: Vec<f64> = q.iter().map(|(r, _)| 1.0 / *r as f64).collect();
    let (f1, f2, f3) = (q[0].1, q[1].1, q[2].1);
    let none = |why: &str| Some(Convergence { levels: levels.clone(), order: None, richardson: None, note: Some(why.into()) });
    let (d12, d23) = (f1 - f2, f2 - f3);
    let scale = f1.abs().max(f2.abs()).max(f3.abs()).max(1e-300);
    if d23.abs() <= 1e-12 * scale {
        return none(if d12.abs() <= 1e-12 * scale { "the same value on every mesh" } else { "the two finest meshes give the same value" });
    }
    let ratio = d12 / d23;
    if ratio <= 0.0 {
        return none("oscillating: the changes from mesh to mesh have opposite signs");
    }
    // (h1^p - h2^p) / (h2^p - h3^p) = ratio, increasing in p for h1 > h2 > h3
    let g = |p: f64| (h[0].powf(p) - h[1].powf(p)) / (h[1].powf(p) - h[2].powf(p)) - ratio;
    let (mut lo, mut hi) = (0.01, 20.0);
    if g(lo) > 0.0 || g(hi) < 0.0 {
        return none("no order between 0.01 and 20 fits the three values");
    }
    for _ in 0..200 {
        let m = 0.5 * (lo + hi);
        if g(m) > 0.0 {
            hi = m;
        } else {
            lo = m;
        }
    }
    let order = 0.5 * (lo + hi);
    let richardson = f3 + (f3 - f2) / ((h[1] / h[2]).powf(order) - 1.0);
    Some(Convergence { levels, order: Some(order), richardson: Some(richardson), note: None })
}

/// Relative error of v against r, in %.
pub fn error_pct(v: f64, r: f64) -> f64 {
    100.0 * (v - r).abs() / r.abs()
}

/// The indices of the (cost, error) points on the Pareto front: none other is both no
/// dearer and no worse, and better in one.
pub fn pareto(points: &[(f64, f64)]) -> Vec<usize> {
    (0..points.len())
        .filter(|&i| {
            let (ci, ei) = points[i];
            ci.is_finite() && ei.is_finite() && !points.iter().any(|&(c, e)| c.is_finite() && e.is_finite() && c <= ci && e <= ei && (c < ci || e < ei))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_power_law_gives_its_order_and_limit() {
        // f = 2 + 0.3 h^1.5, h = 1/r
        let f = |r: u32| 2.0 + 0.3 * (1.0 / r as f64).powf(1.5);
        let c = converge(&[(1, f(1)), (2, f(2)), (4, f(4))]).unwrap();
        assert!((c.order.unwrap() - 1.5).abs() < 1e-9, "{c:?}");
        assert!((c.richardson.unwrap() - 2.0).abs() < 1e-12, "{c:?}");
        // ratios that are not constant (1, 2, 3) and a fourth, coarser level ignored
        let c = converge(&[(3, f(3)), (1, f(1)), (2, f(2)), (1, f(1))]).unwrap();
        assert_eq!(c.levels, vec![1, 2, 3]);
        assert!((c.order.unwrap() - 1.5).abs() < 1e-9 && (c.richardson.unwrap() - 2.0).abs() < 1e-12, "{c:?}");
    }

    #[test]
    fn oscillating_or_too_few_levels_give_no_order() {
        assert!(converge(&[(1, 1.0), (2, 2.0)]).is_none());
        let c = converge(&[(1, 1.0), (2, 2.0), (4, 1.5)]).unwrap();
        assert!(c.order.is_none() && c.note.unwrap().contains("oscillating"));
    }

    #[test]
    fn pareto_front() {
        let p = [(1.0, 10.0), (2.0, 5.0), (3.0, 6.0), (4.0, 1.0), (4.0, 2.0)];
        assert_eq!(pareto(&p), vec![0, 1, 3]);
    }
}
