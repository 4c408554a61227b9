//! Track metrics on a metal height map (docs/track-metrics.md): width and height along the
//! track, ripples of the centreline profile, roughness of the track top and gaps. Pure
//! functions of the map, so that synthetic surfaces with known answers can check them.

use serde::Serialize;

/// Metal height per column over a regular x-y grid of cell centres.
#[derive(Debug, Clone)]
pub struct HeightMap {
    pub xs: Vec<f64>,
    pub ys: Vec<f64>,
    /// Height of the fused metal's top, m, at [iy * xs.len() + ix].
    pub h: Vec<f64>,
    /// The original substrate surface per column, m (same layout).
    pub z0: Vec<f64>,
    /// Columns that hold metal at or above the solidus (the pool; not yet solidified).
    pub molten: Vec<bool>,
}

/// One straight track of the scan path: from `start` to `end` (x, y), m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    pub start: [f64; 2],
    pub end: [f64; 2],
}

impl Segment {
    pub fn length(&self) -> f64 {
        (self.end[0] - self.start[0]).hypot(self.end[1] - self.start[1])
    }
    fn unit(&self) -> [f64; 2] {
        let l = self.length().max(1e-300);
        [(self.end[0] - self.start[0]) / l, (self.end[1] - self.start[1]) / l]
    }
    /// Left normal (the track direction turned +90 deg).
    fn normal(&self) -> [f64; 2] {
        let u = self.unit();
        [-u[1], u[0]]
    }
    /// The point at distance `s` along the track and `n` to its left.
    pub fn point(&self, s: f64, n: f64) -> [f64; 2] {
        let (u, v) = (self.unit(), self.normal());
        [self.start[0] + s * u[0] + n * v[0], self.start[1] + s * u[1] + n * v[1]]
    }
    /// (s along, n to the left) of a point.
    pub fn coords(&self, p: [f64; 2]) -> (f64, f64) {
        let (u, v) = (self.unit(), self.normal());
        let d = [p[0] - self.start[0], p[1] - self.start[1]];
        (d[0] * u[0] + d[1] * u[1], d[0] * v[0] + d[1] * v[1])
    }
}

/// Mean, standard deviation and minimum of a sample.
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub struct Stats {
    pub mean: f64,
    pub std: f64,
    pub min: f64,
    pub samples: usize,
}

impl Stats {
    pub fn of(v: &[f64]) -> Option<Stats> {
        if v.is_empty() {
            return None;
        }
        let n = v.len() as f64;
        let mean = v.iter().sum::<f64>() / n;
        let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n;
        Some(Stats { mean, std: var.sqrt(), min: v.iter().copied().fold(f64::MAX, f64::min), samples: v.len() })
    }
}

/// Ripples of the centreline profile.
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub struct Ripple {
    /// The wavelength of the sinusoid that best fits the linearly detrended profile, m.
    pub wavelength: f64,
    /// Its amplitude (half the crest-to-trough height), m.
    pub amplitude: f64,
    /// Fraction of the detrended profile's variance that sinusoid explains (0..1).
    pub explained: f64,
}

pub const RIPPLE_METHOD: &str =
    "least-squares sinusoid (Lomb-Scargle periodogram) of the linearly detrended centreline height, wavelengths from 3 samples to 2/3 of the profile";

/// Gaps along a track: stretches where the metal is below a level.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Gaps {
    pub count: usize,
    pub total_length: f64,
    /// (from, to) along the track, m from its start.
    pub spans: Vec<[f64; 2]>,
}

/// A track's figures from the height map.
#[derive(Debug, Clone, Serialize)]
pub struct TrackSurface {
    /// Stations used (the central 80 % of the track, behind the pool): from, to, m along it.
    pub window: [f64; 2],
    pub track_width: Option<Stats>,
    pub track_height: Option<Stats>,
    pub ripple: Option<Ripple>,
    pub roughness_sa: Option<f64>,
    pub roughness_sq: Option<f64>,
    pub discontinuities: Gaps,
    /// The level the gaps are measured against, m above the original substrate.
    pub gap_level: f64,
    /// Per station: s along the track, centreline elevation, width, left and right edges (n), m.
    #[serde(skip)]
    pub profile: Vec<Station>,
}

#[derive(Debug, Clone, Copy)]
pub struct Station {
    pub s: f64,
    /// Centreline metal height above the original substrate, m.
    pub elevation: f64,
    /// Crest height above the original substrate over the cross-section, m.
    pub height: f64,
    pub width: f64,
    /// Edges of the track across it (n, m to the left of the axis); equal when no track.
    pub edges: [f64; 2],
    pub molten: bool,
}

impl HeightMap {
    pub fn spacing(&self) -> (f64, f64) {
        let d = |v: &[f64]| if v.len() > 1 { (v[v.len() - 1] - v[0]) / (v.len() - 1) as f64 } else { 1.0 };
        (d(&self.xs), d(&self.ys))
    }

    fn index(v: &[f64], x: f64) -> Option<(usize, f64)> {
        if v.len() < 2 || x < v[0] || x > v[v.len() - 1] {
            return if v.len() == 1 && (x - v[0]).abs() < 1e-300 { Some((0, 0.0)) } else { None };
        }
        let d = (v[v.len() - 1] - v[0]) / (v.len() - 1) as f64;
        let i = (((x - v[0]) / d).floor() as usize).min(v.len() - 2);
        Some((i, (x - v[i]) / d))
    }

    /// Bilinear interpolation of a per-column field at (x, y); None outside the centres.
    pub fn sample(&self, f: &[f64], p: [f64; 2]) -> Option<f64> {
        let (i, a) = Self::index(&self.xs, p[0])?;
        let (j, b) = Self::index(&self.ys, p[1])?;
        let nx = self.xs.len();
        let at = |i: usize, j: usize| f[j * nx + i];
        let v = (1.0 - a) * (1.0 - b) * at(i, j) + a * (1.0 - b) * at(i + 1, j) + (1.0 - a) * b * at(i, j + 1) + a * b * at(i + 1, j + 1);
        v.is_finite().then_some(v)
    }

    /// Metal height above the original substrate at (x, y).
    pub fn elevation(&self, p: [f64; 2]) -> Option<f64> {
        Some(self.sample(&self.h, p)? - self.sample(&self.z0, p)?)
    }

    /// Whether any column of the interpolation stencil at p is molten (so that no station
    /// mixes pool and solid track).
    fn molten_at(&self, p: [f64; 2]) -> bool {
        let (Some((i, _)), Some((j, _))) = (Self::index(&self.xs, p[0]), Self::index(&self.ys, p[1])) else { return false };
        let nx = self.xs.len();
        let (i1, j1) = ((i + 1).min(nx - 1), (j + 1).min(self.ys.len() - 1));
        [(i, j), (i1, j), (i, j1), (i1, j1)].iter().any(|&(a, b)| self.molten.get(b * nx + a).copied().unwrap_or(false))
    }
}

/// The cross-section of the track at station `s`: the contiguous stretch around the axis
/// where the elevation exceeds `threshold`, searched out to `half_span` [right (n < 0), left].
fn cross_section(map: &HeightMap, seg: &Segment, s: f64, ds: f64, threshold: f64, half_span: [f64; 2]) -> Station {
    let centre = map.elevation(seg.point(s, 0.0)).unwrap_or(f64::NAN);
    let mut st = Station { s, elevation: centre, height: centre.max(0.0), width: 0.0, edges: [0.0, 0.0], molten: map.molten_at(seg.point(s, 0.0)) };
    if !(centre > threshold) {
        return st;
    }
    // Walk out to each side; the edge is where the elevation crosses the threshold
    // (linear between the last sample inside and the first outside).
    let mut edges = [0.0; 2];
    for (k, sign) in [-1.0f64, 1.0].iter().enumerate() {
        let (mut n, mut prev) = (0.0f64, centre);
        loop {
            let next_n = n + ds;
            if next_n > half_span[k] {
                edges[k] = sign * n;
                break;
            }
            match map.elevation(seg.point(s, sign * next_n)) {
                Some(e) if e > threshold => {
                    st.height = st.height.max(e);
                    n = next_n;
                    prev = e;
                }
                Some(e) => {
                    edges[k] = sign * (n + ds * (prev - threshold) / (prev - e));
                    break;
                }
                None => {
                    edges[k] = sign * n;
                    break;
                }
            }
        }
    }
    st.edges = edges;
    st.width = edges[1] - edges[0];
    st
}

/// The track's figures. `threshold`: the elevation above which a column is track;
/// `gap_level`: the elevation below which the centreline is a gap; `half_span`: how far
/// across the track to look on its right (n < 0) and left (half the hatch toward a
/// neighbouring track, else the domain). Statistics are over the central
/// `central` fraction (0.8) of the track's length, stations still molten left out.
/// `scanned`: how far along the track the laser has come by the fields' time (the track
/// exists only behind it; the window ends there).
pub fn track_surface(map: &HeightMap, seg: &Segment, threshold: f64, gap_level: f64, half_span: [f64; 2], central: f64, scanned: f64) -> TrackSurface {
    let (dx, dy) = map.spacing();
    let ds = dx.min(dy);
    let l = seg.length();
    let margin = 0.5 * (1.0 - central) * l;
    let window = [margin, (l - margin).min(scanned)];
    let n = if window[1] >= window[0] { ((window[1] - window[0]) / ds).floor() as usize + 1 } else { 0 };
    // Across the track a quarter of a cell apart, so that the edge is found within the
    // interpolation ramp between the last column inside and the first outside.
    let profile: Vec<Station> = (0..n).map(|k| cross_section(map, seg, window[0] + k as f64 * ds, 0.25 * ds, threshold, half_span)).collect();
    let solid: Vec<&Station> = profile.iter().filter(|s| !s.molten && s.elevation.is_finite()).collect();
    let widths: Vec<f64> = solid.iter().map(|s| s.width).collect();
    let heights: Vec<f64> = solid.iter().map(|s| s.height).collect();
    // Ripples: the longest run of solid stations with track (behind the pool, between gaps).
    let mut best: (usize, usize) = (0, 0);
    let mut start = 0;
    for k in 0..=profile.len() {
        let ok = k < profile.len() && !profile[k].molten && profile[k].elevation > threshold;
        if !ok {
            if k - start > best.1 - best.0 {
                best = (start, k);
            }
            start = k + 1;
        }
    }
    let run: Vec<(f64, f64)> = profile[best.0..best.1].iter().map(|s| (s.s, s.elevation)).collect();
    let ripple = ripple(&run);
    let (sa, sq) = roughness(map, seg, &profile, ds, central);
    let discontinuities = solid_gaps(&profile, gap_level);
    TrackSurface {
        window,
        track_width: Stats::of(&widths),
        track_height: Stats::of(&heights),
        ripple,
        roughness_sa: sa,
        roughness_sq: sq,
        discontinuities,
        gap_level,
        profile,
    }
}

/// Least-squares fit of c + a sin(k s) + b cos(k s) to y(s); returns (a, b, residual SS).
fn sinusoid_fit(p: &[(f64, f64)], k: f64) -> Option<(f64, f64, f64)> {
    // Normal equations of the 3 x 3 system.
    let mut m = [[0.0f64; 3]; 3];
    let mut r = [0.0f64; 3];
    for &(s, y) in p {
        let b = [1.0, (k * s).sin(), (k * s).cos()];
        for i in 0..3 {
            for j in 0..3 {
                m[i][j] += b[i] * b[j];
            }
            r[i] += b[i] * y;
        }
    }
    let c = solve3(m, r)?;
    let ss = p.iter().map(|&(s, y)| (y - c[0] - c[1] * (k * s).sin() - c[2] * (k * s).cos()).powi(2)).sum();
    Some((c[1], c[2], ss))
}

fn solve3(mut m: [[f64; 3]; 3], mut r: [f64; 3]) -> Option<[f64; 3]> {
    for c in 0..3 {
        let p = (c..3).max_by(|a, b| m[*a][c].abs().total_cmp(&m[*b][c].abs()))?;
        if m[p][c].abs() < 1e-300 {
            return None;
        }
        m.swap(c, p);
        r.swap(c, p);
        for i in 0..3 {
            if i != c {
                let f = m[i][c] / m[c][c];
                for j in 0..3 {
                    m[i][j] -= f * m[c][j];
                }
                r[i] -= f * r[c];
            }
        }
    }
    Some([r[0] / m[0][0], r[1] / m[1][1], r[2] / m[2][2]])
}

fn detrend(p: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let n = p.len() as f64;
    let (ms, my) = (p.iter().map(|q| q.0).sum::<f64>() / n, p.iter().map(|q| q.1).sum::<f64>() / n);
    let sxx: f64 = p.iter().map(|q| (q.0 - ms).powi(2)).sum();
    let sxy: f64 = p.iter().map(|q| (q.0 - ms) * (q.1 - my)).sum();
    let slope = if sxx > 0.0 { sxy / sxx } else { 0.0 };
    p.iter().map(|&(s, y)| (s, y - my - slope * (s - ms))).collect()
}

/// The dominant ripple of a profile (s, elevation): RIPPLE_METHOD. None below 8 samples
/// or for a flat profile.
pub fn ripple(p: &[(f64, f64)]) -> Option<Ripple> {
    if p.len() < 8 {
        return None;
    }
    let d = detrend(p);
    let total: f64 = d.iter().map(|q| q.1 * q.1).sum();
    if !(total > 0.0) {
        return None;
    }
    let len = p[p.len() - 1].0 - p[0].0;
    let ds = len / (p.len() - 1) as f64;
    let (lmin, lmax) = (3.0 * ds, 2.0 * len / 3.0);
    let kmin = std::f64::consts::TAU / lmax;
    let kmax = std::f64::consts::TAU / lmin;
    // A grid finer than the periodogram's peak width (2 pi / len), then golden section.
    let dk = std::f64::consts::TAU / len / 16.0;
    let ss = |k: f64| sinusoid_fit(&d, k).map_or(f64::MAX, |f| f.2);
    let mut kbest = kmin;
    let mut sbest = f64::MAX;
    let mut k = kmin;
    while k <= kmax {
        let s = ss(k);
        if s < sbest {
            (sbest, kbest) = (s, k);
        }
        k += dk;
    }
    let (mut a, mut b) = ((kbest - dk).max(kmin), (kbest + dk).min(kmax));
    let g = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..60 {
        let (c, e) = (b - g * (b - a), a + g * (b - a));
        if ss(c) < ss(e) {
            b = e;
        } else {
            a = c;
        }
    }
    let k = 0.5 * (a + b);
    let (sa, ca, res) = sinusoid_fit(&d, k)?;
    Some(Ripple { wavelength: std::f64::consts::TAU / k, amplitude: sa.hypot(ca), explained: (1.0 - res / total).clamp(0.0, 1.0) })
}

/// Gaps of a profile (s, elevation) below `level` within `window`: stretches between the
/// level's crossings (linear between samples; the window's ends close a gap there).
pub fn gaps(p: &[(f64, f64)], level: f64, window: [f64; 2]) -> Gaps {
    let mut spans: Vec<[f64; 2]> = Vec::new();
    let mut open: Option<f64> = None;
    let below = |e: f64| !(e >= level);
    for (k, &(s, e)) in p.iter().enumerate() {
        if below(e) && open.is_none() {
            open = Some(if k == 0 || !p[k - 1].1.is_finite() || !e.is_finite() {
                if k == 0 {
                    window[0].min(s)
                } else {
                    s
                }
            } else {
                let (s0, e0) = p[k - 1];
                s0 + (s - s0) * (e0 - level) / (e0 - e)
            });
        } else if !below(e) {
            if let Some(a) = open.take() {
                let (s0, e0) = p[k - 1];
                let b = if e0.is_finite() { s0 + (s - s0) * (e0 - level) / (e0 - e) } else { s };
                spans.push([a, b]);
            }
        }
    }
    if let Some(a) = open {
        spans.push([a, window[1].max(p.last().map_or(a, |q| q.0))]);
    }
    // fold from +0.0: an empty f64 sum is -0.0, printed "-0.0 um"
    Gaps { count: spans.len(), total_length: spans.iter().fold(0.0, |a, s| a + s[1] - s[0]), spans }
}

/// Gaps over the solid stations only: a station still molten is not yet track, so the
/// profile is cut into its runs of consecutive solid stations and each run's gaps are
/// measured on their own (a molten stretch closes a gap at the last solid station before
/// it and opens one at the first after it). Joining the runs instead would count a low
/// centreline across a molten stretch (a pool's depression) as gap. A low solid station
/// alone between molten ones spans no length and is not counted: its extent is unknown.
pub fn solid_gaps(profile: &[Station], level: f64) -> Gaps {
    let mut spans = Vec::new();
    for run in profile.split(|s| s.molten).filter(|r| !r.is_empty()) {
        let p: Vec<(f64, f64)> = run.iter().map(|s| (s.s, s.elevation)).collect();
        spans.extend(gaps(&p, level, [p[0].0, p[p.len() - 1].0]).spans.into_iter().filter(|g| g[1] > g[0]));
    }
    // fold from +0.0: an empty f64 sum is -0.0, printed "-0.0 um"
    Gaps { count: spans.len(), total_length: spans.iter().fold(0.0, |a, g| a + g[1] - g[0]), spans }
}

/// Sa and Sq of the track top: elevations sampled over the central `central` fraction of
/// each solid station's width, a least-squares plane (in s, n) removed.
fn roughness(map: &HeightMap, seg: &Segment, profile: &[Station], ds: f64, central: f64) -> (Option<f64>, Option<f64>) {
    let mut pts: Vec<(f64, f64, f64)> = Vec::new();
    for st in profile.iter().filter(|s| !s.molten && s.width > 0.0) {
        let mid = 0.5 * (st.edges[0] + st.edges[1]);
        let half = 0.5 * central * st.width;
        let mut n = mid - half;
        while n <= mid + half + 1e-12 * ds {
            if let Some(e) = map.elevation(seg.point(st.s, n)) {
                pts.push((st.s, n, e));
            }
            n += ds;
        }
    }
    if pts.len() < 4 {
        return (None, None);
    }
    // Plane e = c0 + c1 s + c2 n.
    let mut m = [[0.0f64; 3]; 3];
    let mut r = [0.0f64; 3];
    for &(s, n, e) in &pts {
        let b = [1.0, s, n];
        for i in 0..3 {
            for j in 0..3 {
                m[i][j] += b[i] * b[j];
            }
            r[i] += b[i] * e;
        }
    }
    // A plane that cannot be fitted (one line of points): the mean alone.
    let c = solve3(m, r).unwrap_or([pts.iter().map(|p| p.2).sum::<f64>() / pts.len() as f64, 0.0, 0.0]);
    let res: Vec<f64> = pts.iter().map(|&(s, n, e)| e - c[0] - c[1] * s - c[2] * n).collect();
    let k = res.len() as f64;
    (Some(res.iter().map(|v| v.abs()).sum::<f64>() / k), Some((res.iter().map(|v| v * v).sum::<f64>() / k).sqrt()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A map of `nx` x `ny` columns of `d` spacing with elevation f(x, y) on a flat substrate.
    fn map(nx: usize, ny: usize, d: f64, f: impl Fn(f64, f64) -> f64) -> HeightMap {
        let xs: Vec<f64> = (0..nx).map(|i| (i as f64 + 0.5) * d).collect();
        let ys: Vec<f64> = (0..ny).map(|j| (j as f64 + 0.5) * d).collect();
        let mut h = Vec::new();
        for y in &ys {
            for x in &xs {
                h.push(f(*x, *y));
            }
        }
        let n = h.len();
        HeightMap { xs, ys, h, z0: vec![0.0; n], molten: vec![false; n] }
    }

    #[test]
    fn sinusoidal_track_gives_its_wavelength_amplitude_width_and_height() {
        // A 100 um wide flat-topped track, 30 um high with ripples of 47 um wavelength and
        // 3 um amplitude, along y = 200 um, x = 51 .. 751 um, 2 um cells: the stations
        // (2 um apart from x = 121 um) fall on column centres, so the profile is the
        // sinusoid itself (between centres, linear interpolation would shrink the
        // amplitude by up to cos(pi dx / wavelength) = 0.991).
        let (lambda, amp, half_w, h0) = (47e-6, 3e-6, 50e-6, 30e-6);
        let m = map(400, 200, 2e-6, |x, y| if (y - 200e-6).abs() <= half_w { h0 + amp * (std::f64::consts::TAU * x / lambda).sin() } else { 0.0 });
        let seg = Segment { start: [51e-6, 200e-6], end: [751e-6, 200e-6] };
        let t = track_surface(&m, &seg, 1e-6, 10e-6, [150e-6; 2], 0.8, f64::INFINITY);
        let r = t.ripple.unwrap();
        assert!((r.wavelength - lambda).abs() < 0.005 * lambda, "wavelength {}", r.wavelength);
        assert!((r.amplitude - amp).abs() < 0.01 * amp, "amplitude {}", r.amplitude);
        assert!(r.explained > 0.99);
        // Width: the edge lies between the last sample inside (|n| = 50 um) and the first
        // outside (52 um), found by linear interpolation of the threshold crossing: 1 um
        // elevation at (h - 1)/(h) of the 2 um step. Within one cell of the true 100 um.
        let w = t.track_width.unwrap();
        assert!((w.mean - 2.0 * half_w).abs() <= 2e-6, "width {}", w.mean);
        // Height: the crest of each cross-section is the sinusoid's value there (the track
        // top is flat across), so the mean over whole periods is h0 within the sampling of
        // 560 um (11.9 periods); min is h0 - amp.
        let h = t.track_height.unwrap();
        assert!((h.mean - h0).abs() < 0.1 * amp, "height mean {}", h.mean);
        assert!((h.min - (h0 - amp)).abs() < 0.02 * amp, "height min {}", h.min);
        // Roughness of a sinusoid: Sa = 2A/pi, Sq = A/sqrt(2) (whole periods; 11.9 here).
        let sa = t.roughness_sa.unwrap();
        let sq = t.roughness_sq.unwrap();
        assert!((sa - 2.0 * amp / std::f64::consts::PI).abs() < 0.03 * amp, "Sa {sa}");
        assert!((sq - amp / 2f64.sqrt()).abs() < 0.03 * amp, "Sq {sq}");
        assert_eq!(t.discontinuities.count, 0);
    }

    #[test]
    fn a_diagonal_track_is_measured_along_its_axis() {
        // The same kind of track at 45 deg: width 80 um, no ripples (flat top).
        let m = map(300, 300, 2e-6, |x, y| if ((x - y) / 2f64.sqrt()).abs() <= 40e-6 { 20e-6 } else { 0.0 });
        let seg = Segment { start: [100e-6, 100e-6], end: [500e-6, 500e-6] };
        let t = track_surface(&m, &seg, 1e-6, 5e-6, [100e-6; 2], 0.8, f64::INFINITY);
        let w = t.track_width.unwrap();
        // Diagonal sampling of a staircase edge: within two cells.
        assert!((w.mean - 80e-6).abs() <= 4e-6, "width {}", w.mean);
        assert!(t.ripple.map_or(true, |r| r.amplitude < 1e-9));
    }

    #[test]
    fn two_gaps_of_known_length() {
        // Track 30 um high except two stretches where it is absent: x = 200 .. 260 um and
        // 400 .. 430 um (60 and 30 um); the level is 15 um.
        let gap = |x: f64| (200e-6..260e-6).contains(&x) || (400e-6..430e-6).contains(&x);
        let m = map(400, 100, 2e-6, |x, y| if (y - 100e-6).abs() < 40e-6 && !gap(x) { 30e-6 } else { 0.0 });
        let seg = Segment { start: [50e-6, 100e-6], end: [750e-6, 100e-6] };
        let t = track_surface(&m, &seg, 1e-6, 15e-6, [90e-6; 2], 0.8, f64::INFINITY);
        let g = &t.discontinuities;
        assert_eq!(g.count, 2, "{:?}", g.spans);
        // Columns are 2 um wide; the profile is interpolated between centres, so a step
        // edge is found to within one cell: each gap within 2 um.
        assert!((g.spans[0][1] - g.spans[0][0] - 60e-6).abs() <= 2e-6, "{:?}", g.spans);
        assert!((g.spans[1][1] - g.spans[1][0] - 30e-6).abs() <= 2e-6, "{:?}", g.spans);
        assert!((g.total_length - 90e-6).abs() <= 4e-6);
        // The gap starts where expected (x = 200 um is s = 150 um).
        assert!((g.spans[0][0] - 150e-6).abs() <= 2e-6);
        // Width in the gaps is 0: min 0.
        assert_eq!(t.track_width.unwrap().min, 0.0);
    }

    #[test]
    fn molten_stretches_are_not_gaps() {
        // Along y = 100 um, x = 50 .. 750 um (window x = 120 .. 680 um), track 30 um high,
        // gap level 15 um, 2 um cells. Solid gaps: A at x = 200 .. 260 um (60 um) and B at
        // 400 .. 430 um (30 um). Still molten, elevation 0 (a pool's depression): M at
        // 300 .. 340 um, inside the track, and x = 520 .. 560 um inside a low stretch
        // D = 500 .. 580 um. Only the solid parts count: A, B and D's two solid ends of
        // 20 um each (500 .. 520, 560 .. 580); joined across the molten stations D would be
        // one gap of 80 um.
        // And a low stretch x = 610 .. 650 um, molten but for the one station at x = 630 um
        // (between the columns at 629 and 631 um, both solid): alone, it spans no length.
        let low = |x: f64| {
            (200e-6..260e-6).contains(&x)
                || (300e-6..340e-6).contains(&x)
                || (400e-6..430e-6).contains(&x)
                || (500e-6..580e-6).contains(&x)
                || (610e-6..650e-6).contains(&x)
        };
        let hot =
            |x: f64| (300e-6..=340e-6).contains(&x) || (520e-6..=560e-6).contains(&x) || ((610e-6..=650e-6).contains(&x) && !(628e-6..632e-6).contains(&x));
        let mut m = map(400, 100, 2e-6, |x, y| if (y - 100e-6).abs() < 40e-6 && !low(x) { 30e-6 } else { 0.0 });
        for j in 0..m.ys.len() {
            for i in 0..m.xs.len() {
                m.molten[j * m.xs.len() + i] = hot(m.xs[i]);
            }
        }
        let seg = Segment { start: [50e-6, 100e-6], end: [750e-6, 100e-6] };
        let t = track_surface(&m, &seg, 1e-6, 15e-6, [90e-6; 2], 0.8, f64::INFINITY);
        // Stations (2 um apart, between column centres) whose stencil holds a molten column:
        // x = 300 .. 340 and 520 .. 560 um, 21 each, and 610 .. 650 um but 630 (20).
        assert_eq!(t.profile.iter().filter(|s| s.molten).count(), 62);
        assert!(t.profile.iter().any(|s| !s.molten && (s.s - 580e-6).abs() < 1e-9 && s.elevation < 15e-6));
        let g = &t.discontinuities;
        assert_eq!(g.count, 4, "{:?}", g.spans);
        // (from, to) in s = x - 50 um. A gap's solid end next to a molten stretch is the
        // last solid station, within one station (2 um) of the molten column's edge; an
        // end at a level crossing within one cell (2 um), as in two_gaps_of_known_length.
        let expected = [[150e-6, 210e-6], [350e-6, 380e-6], [450e-6, 470e-6], [510e-6, 530e-6]];
        for (got, want) in g.spans.iter().zip(&expected) {
            assert!((got[0] - want[0]).abs() <= 2e-6 + 1e-12 && (got[1] - want[1]).abs() <= 2e-6 + 1e-12, "{:?}", g.spans);
        }
        assert!((g.total_length - 130e-6).abs() <= 8e-6, "{}", g.total_length);
    }

    #[test]
    fn molten_stations_are_left_out() {
        // The pool covers the last 100 um: stats and ripples from the rest only.
        let mut m = map(200, 50, 2e-6, |x, y| {
            if (y - 50e-6).abs() < 20e-6 {
                if x > 300e-6 {
                    60e-6
                } else {
                    20e-6
                }
            } else {
                0.0
            }
        });
        for j in 0..m.ys.len() {
            for i in 0..m.xs.len() {
                m.molten[j * m.xs.len() + i] = m.xs[i] > 300e-6;
            }
        }
        let seg = Segment { start: [0.0, 50e-6], end: [400e-6, 50e-6] };
        let t = track_surface(&m, &seg, 1e-6, 5e-6, [45e-6; 2], 0.8, f64::INFINITY);
        let h = t.track_height.unwrap();
        assert!((h.mean - 20e-6).abs() < 1e-12 && h.std < 1e-12, "{h:?}");
    }

    #[test]
    fn stats_are_plain() {
        let s = Stats::of(&[1.0, 2.0, 3.0, 4.0]).unwrap();
        assert_eq!((s.mean, s.min, s.samples), (2.5, 1.0, 4));
        assert!((s.std - 1.25f64.sqrt()).abs() < 1e-15);
    }
}
