//! Particles classified by what the track did to them (the paper's Fig. 3;
//! docs/track-metrics.md), from their first and last recorded positions in particles.csv.

use super::surface::Segment;
use serde::Serialize;
use std::collections::BTreeMap;

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Class {
    /// Gone before the last record (deleted by a melt event).
    Melted,
    /// Rose by more than its diameter (left the bed upward).
    Ejected,
    /// Moved away from the nearest track axis by more than its diameter.
    Swept,
    /// Moved toward the axis and ended touching the track.
    Collided,
    /// None of these.
    Still,
}

impl Class {
    pub fn name(self) -> &'static str {
        match self {
            Class::Melted => "melted",
            Class::Ejected => "ejected",
            Class::Swept => "swept",
            Class::Collided => "collided",
            Class::Still => "still",
        }
    }
}

/// A particle's first and last record: position, m, radius, m.
#[derive(Debug, Clone, Copy)]
pub struct Path {
    pub id: i64,
    pub first: [f64; 3],
    pub last: [f64; 3],
    pub radius: f64,
    /// Present at the last recorded step.
    pub present: bool,
}

/// Paths of every particle from particles.csv rows.
pub fn paths(rows: &[crate::tracks::Row]) -> Vec<Path> {
    let t_last = rows.iter().map(|r| r.t).fold(f64::MIN, f64::max);
    let mut by: BTreeMap<i64, Path> = BTreeMap::new();
    for r in rows {
        let e = by.entry(r.id).or_insert(Path { id: r.id, first: r.x, last: r.x, radius: r.radius, present: false });
        e.last = r.x;
        e.present = r.t >= t_last;
    }
    by.into_values().collect()
}

/// Where the track is, for the classes: each segment with the half-width of the fused
/// track beside it (left, right of the axis) as a function of the distance along it.
pub struct TrackExtent<'a> {
    pub segment: Segment,
    /// (s, left edge n > 0, right edge n < 0); empty: no fused track measured.
    pub edges: &'a [(f64, f64, f64)],
    /// Crest height of the track (m, absolute z) for the touching test; None: any height.
    pub top: Option<f64>,
}

impl TrackExtent<'_> {
    /// The edges at distance s along the track (the nearest station's).
    fn edges_at(&self, s: f64) -> Option<(f64, f64)> {
        self.edges.iter().min_by(|a, b| (a.0 - s).abs().total_cmp(&(b.0 - s).abs())).filter(|e| (e.0 - s).abs() <= 2.0 * self.spacing()).map(|e| (e.1, e.2))
    }
    fn spacing(&self) -> f64 {
        if self.edges.len() > 1 {
            (self.edges[1].0 - self.edges[0].0).abs()
        } else {
            f64::MAX
        }
    }
}

/// Lateral distance from the nearest track's axis and that track.
fn nearest<'a, 'b>(tracks: &'a [TrackExtent<'b>], p: [f64; 3]) -> Option<(&'a TrackExtent<'b>, f64, f64)> {
    tracks
        .iter()
        .map(|t| {
            let (s, n) = t.segment.coords([p[0], p[1]]);
            (t, s, n)
        })
        .min_by(|a, b| a.2.abs().total_cmp(&b.2.abs()))
}

/// Whether a sphere at `p` of radius `r` reaches within `tol` of the fused track beside it
/// (and not above its crest).
pub fn touches_track(tracks: &[TrackExtent], p: [f64; 3], r: f64, tol: f64) -> bool {
    let Some((t, s, n)) = nearest(tracks, p) else { return false };
    if s < -r || s > t.segment.length() + r {
        return false;
    }
    let Some((left, right)) = t.edges_at(s.clamp(0.0, t.segment.length())) else { return false };
    if left <= right {
        return false; // no fused track at that station
    }
    if t.top.map_or(false, |z| p[2] - r > z + tol) {
        return false;
    }
    n - r <= left + tol && n + r >= right - tol
}

/// The class of one path (first match of melted, ejected, swept, collided, still).
pub fn classify(p: &Path, tracks: &[TrackExtent], tol: f64) -> Class {
    if !p.present {
        return Class::Melted;
    }
    let d = 2.0 * p.radius;
    if p.last[2] - p.first[2] > d {
        return Class::Ejected;
    }
    let lateral = |x: [f64; 3]| nearest(tracks, x).map_or(f64::NAN, |(_, _, n)| n.abs());
    let (n0, n1) = (lateral(p.first), lateral(p.last));
    if n1 - n0 > d {
        return Class::Swept;
    }
    if n1 < n0 - 0.1 * p.radius && touches_track(tracks, p.last, p.radius, tol) {
        return Class::Collided;
    }
    Class::Still
}

#[derive(Debug, Clone, Default, Serialize, PartialEq)]
pub struct ClassCounts {
    pub melted: usize,
    pub ejected: usize,
    pub swept: usize,
    pub collided: usize,
    pub still: usize,
    /// Unmelted particles at the end touching the fused track (within half a cell of its
    /// side or on it), whatever their class.
    pub sticking_particles: usize,
}

/// `tracks`: the track with its pool (for `collided`); `solid`: the solidified track only
/// (for `sticking_particles`).
pub fn count(paths: &[Path], tracks: &[TrackExtent], solid: &[TrackExtent], tol: f64) -> (ClassCounts, Vec<Class>) {
    let mut c = ClassCounts::default();
    let mut classes = Vec::with_capacity(paths.len());
    for p in paths {
        let k = classify(p, tracks, tol);
        match k {
            Class::Melted => c.melted += 1,
            Class::Ejected => c.ejected += 1,
            Class::Swept => c.swept += 1,
            Class::Collided => c.collided += 1,
            Class::Still => c.still += 1,
        }
        if p.present && touches_track(solid, p.last, p.radius, tol) {
            c.sticking_particles += 1;
        }
        classes.push(k);
    }
    (c, classes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn known_paths_fall_in_their_classes() {
        // A track along x at y = 100 um, x = 0 .. 400 um, 60 um wide (edges at n = +-30 um),
        // crest at z = 40 um. Particles of radius 10 um.
        let seg = Segment { start: [0.0, 100e-6], end: [400e-6, 100e-6] };
        let edges: Vec<(f64, f64, f64)> = (0..=100).map(|k| (k as f64 * 4e-6, 30e-6, -30e-6)).collect();
        let tracks = [TrackExtent { segment: seg, edges: &edges, top: Some(40e-6) }];
        let r = 10e-6;
        let path = |id, first: [f64; 3], last: [f64; 3], present| Path { id, first, last, radius: r, present };
        let ps = [
            // melted: gone at the end
            path(1, [200e-6, 110e-6, 10e-6], [200e-6, 110e-6, 10e-6], false),
            // ejected: rose 25 um (> 20 um diameter)
            path(2, [150e-6, 150e-6, 10e-6], [160e-6, 150e-6, 35e-6], true),
            // swept: from 50 um beside the axis to 75 um (+25 um > one diameter), same height
            path(3, [100e-6, 150e-6, 10e-6], [100e-6, 175e-6, 10e-6], true),
            // swept on the other side
            path(4, [300e-6, 60e-6, 10e-6], [300e-6, 35e-6, 10e-6], true),
            // collided: from 60 um to 38 um beside the axis, its surface 2 um from the edge
            path(5, [250e-6, 160e-6, 10e-6], [250e-6, 138e-6, 12e-6], true),
            // still: moved 2 um along the track, far from it
            path(6, [50e-6, 180e-6, 10e-6], [52e-6, 180e-6, 10e-6], true),
            // moved toward the axis but does not reach the track (ends 55 um off): still
            path(7, [350e-6, 40e-6, 10e-6], [350e-6, 45e-6, 10e-6], true),
            // never moved but lies against the track's side: still, and sticking
            path(8, [120e-6, 139e-6, 10e-6], [120e-6, 139e-6, 10e-6], true),
        ];
        let (c, k) = count(&ps, &tracks, &tracks, 4e-6);
        assert_eq!(k, vec![Class::Melted, Class::Ejected, Class::Swept, Class::Swept, Class::Collided, Class::Still, Class::Still, Class::Still]);
        assert_eq!(c, ClassCounts { melted: 1, ejected: 1, swept: 2, collided: 1, still: 3, sticking_particles: 2 });
    }

    #[test]
    fn paths_take_first_and_last_records() {
        use crate::tracks::Row;
        let row = |t, id, x: f64| Row { t, id, x: [x, 0.0, 0.0], radius: 1e-5 };
        let rows = [row(0.0, 1, 0.0), row(0.0, 2, 5.0), row(1.0, 1, 1.0), row(2.0, 1, 2.0), row(1.0, 2, 6.0)];
        let p = paths(&rows);
        assert_eq!((p[0].first[0], p[0].last[0], p[0].present), (0.0, 2.0, true));
        assert_eq!((p[1].first[0], p[1].last[0], p[1].present), (5.0, 6.0, false));
    }
}
