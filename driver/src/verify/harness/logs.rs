//! slmFoam's log lines: the per-step diagnostics line (`slmFlow:`) and the stability
//! figures a hard case must keep.

use crate::verify::harness::Figure;
use std::collections::HashMap;

/// Every `slmFlow:` line of a log as key -> value (NaN for a value that does not parse,
/// e.g. "nan" or "inf": the caller's finiteness check catches it).
pub fn flow_lines(log: &str) -> Vec<HashMap<String, f64>> {
    log.lines()
        .filter_map(|l| l.strip_prefix("slmFlow: "))
        .map(|l| l.split_whitespace().filter_map(|kv| kv.split_once('=')).map(|(k, v)| (k.to_string(), v.parse::<f64>().unwrap_or(f64::NAN))).collect())
        .collect()
}

/// One key of every diagnostics line (NaN where a line lacks it).
pub fn series(lines: &[HashMap<String, f64>], key: &str) -> Vec<f64> {
    lines.iter().map(|l| l.get(key).copied().unwrap_or(f64::NAN)).collect()
}

/// Bounds a hard case must keep.
pub struct Bounds {
    pub t_max: f64,
    pub dt_floor: f64,
}

/// The stability figures of one run: finite, alpha bounds, metal volume, max T, dt floor.
pub fn stability(name: &str, label: &str, log: &str, b: &Bounds, wall: f64) -> Vec<Figure> {
    let l = flow_lines(log);
    let fig = |metric: String, value: f64, reference: f64, tol: f64| Figure { name: name.into(), metric, value, reference, tolerance_pct: tol, wall };
    let all_finite = !l.is_empty() && l.iter().all(|m| m.values().all(|v| v.is_finite()));
    let amin = series(&l, "alphaMin").into_iter().fold(f64::INFINITY, f64::min);
    let amax = series(&l, "alphaMax").into_iter().fold(f64::NEG_INFINITY, f64::max);
    let dv = series(&l, "metalVolumeChange").into_iter().map(f64::abs).fold(0.0, f64::max);
    let tmax = series(&l, "maxT").into_iter().fold(0.0, f64::max);
    let dtmin = series(&l, "dt").into_iter().fold(f64::INFINITY, f64::min);
    let floored = l.last().and_then(|m| m.get("dtFloored").copied()).unwrap_or(f64::NAN);
    vec![
        // 0 non-finite values; reference 0, absolute tolerance 0
        fig(format!("{label} non_finite_steps(of {})", l.len()), if all_finite { 0.0 } else { 1.0 }, 0.0, 0.0),
        // alpha below -1e-6 or above 1 + 1e-6: the excess (absolute, tolerance 1e-6)
        fig(format!("{label} alpha_excess(min {amin:.3e} max {amax:.3e})"), (-amin).max(amax - 1.0).max(0.0), 0.0, 1e-6),
        // |metal volume change| / metal volume, absolute tolerance 1e-3 (0.1 %)
        fig(format!("{label} metal_volume_change"), dv, 0.0, 1e-3),
        // max T under the documented bound: value = max(0, maxT - bound) in K
        fig(format!("{label} max_T_over_bound({tmax:.1} K, bound {} K)", b.t_max), (tmax - b.t_max).max(0.0), 0.0, 0.0),
        // smallest dt above the floor: value = steps held at the floor
        fig(
            format!("{label} steps_at_dt_floor(min dt {dtmin:.3e} s, floor {:.1e} s)", b.dt_floor),
            if dtmin >= b.dt_floor { floored } else { f64::max(floored, 1.0) },
            0.0,
            0.0,
        ),
    ]
}
