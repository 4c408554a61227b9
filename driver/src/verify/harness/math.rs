//! Special functions and signal analysis the references and the figures use.

/// erf to round-off, by its Taylor series (|x| < 3) or the continued fraction of erfc
/// (|x| >= 3). The one erf of the harness (a 1.2e-7 Chebyshev fit that ib-melt used moves
/// its reference by 1e-8 relative, below the printed digits).
pub fn erf(x: f64) -> f64 {
    if x < 0.0 {
        return -erf(-x);
    }
    if x < 3.0 {
        let (mut term, mut sum, x2) = (x, x, x * x);
        for n in 1..200 {
            term *= -x2 / n as f64;
            let t = term / (2 * n + 1) as f64;
            sum += t;
            if t.abs() < 1e-17 * sum.abs() {
                break;
            }
        }
        2.0 / std::f64::consts::PI.sqrt() * sum
    } else {
        // erfc(x) = exp(-x^2)/sqrt(pi) * 1/(x + 1/2/(x + 1/(x + 3/2/(x + ...))))
        let mut f = x;
        for k in (1..60).rev() {
            f = x + (k as f64 / 2.0) / f;
        }
        1.0 - (-x * x).exp() / std::f64::consts::PI.sqrt() / f
    }
}

/// Least-squares slope of y(t).
pub fn slope(pts: &[(f64, f64)]) -> f64 {
    let n = pts.len() as f64;
    let (st, sy) = pts.iter().fold((0.0, 0.0), |(a, b), (t, y)| (a + t, b + y));
    let (mt, my) = (st / n, sy / n);
    let (num, den) = pts.iter().fold((0.0, 0.0), |(a, b), (t, y)| (a + (t - mt) * (y - my), b + (t - mt).powi(2)));
    num / den
}

/// Zero crossings of a sampled signal, by linear interpolation.
pub fn crossings(t: &[f64], y: &[f64]) -> Vec<f64> {
    let mut out = Vec::new();
    for i in 1..y.len() {
        if (y[i - 1] > 0.0) != (y[i] > 0.0) {
            out.push(t[i - 1] + (t[i] - t[i - 1]) * y[i - 1] / (y[i - 1] - y[i]));
        }
    }
    out
}

/// Period of the damped oscillation 2 pi / sqrt(omega0^2 - gamma^2).
pub fn damped_period(period0: f64, gamma: f64) -> f64 {
    let w0 = 2.0 * std::f64::consts::PI / period0;
    2.0 * std::f64::consts::PI / (w0 * w0 - gamma * gamma).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn erf_values() {
        assert!((erf(0.5) - 0.5204998778130465).abs() < 1e-14);
        assert!((erf(-0.5) + 0.5204998778130465).abs() < 1e-14);
        assert!((erf(1.0) - 0.8427007929497149).abs() < 1e-14);
        assert!((erf(2.0) - 0.9953222650189527).abs() < 1e-14);
        assert!((erf(3.5) - 0.9999992569016276).abs() < 1e-14);
    }

    #[test]
    fn slope_of_a_line() {
        let p: Vec<(f64, f64)> = (0..5).map(|i| (i as f64, 3.0 * i as f64 + 1.0)).collect();
        assert!((slope(&p) - 3.0).abs() < 1e-12);
    }

    #[test]
    fn damped_period_without_damping_is_the_undamped_one() {
        assert_eq!(damped_period(1e-3, 0.0), 1e-3);
        let w0 = 2.0 * std::f64::consts::PI / 1e-3;
        assert!((damped_period(1e-3, 0.6 * w0) - 1e-3 / 0.8).abs() < 1e-15);
    }

    #[test]
    fn zero_crossings() {
        let t: Vec<f64> = (0..100).map(|i| i as f64 * 0.01).collect();
        let y: Vec<f64> = t.iter().map(|t| (2.0 * std::f64::consts::PI * t / 0.4).cos()).collect();
        let z = crossings(&t, &y);
        assert!((2.0 * (z[z.len() - 1] - z[0]) / (z.len() - 1) as f64 - 0.4).abs() < 1e-3);
    }
}
