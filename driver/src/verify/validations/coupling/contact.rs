//! Validations of melt-particle contact (issue 10 item 1, docs/contact.md): the particles are
//! metal in the free surface of the surface forces (alpha' = alpha1 + (1 - eps)), with a
//! contact angle where melt, particle and gas meet.
//!
//! * particle-on-melt: a particle resting half-immersed on a flat pool at one temperature
//!   stays at rest, and so does the melt;
//! * melt-wets-particle: a droplet set touching a particle spreads on it to the contact angle
//!   set, without pushing the particle.

use crate::error::Failure;
use crate::verify::harness::foam::set_entry;
use crate::verify::harness::params::{Kind, Param, Values};
use crate::verify::harness::{self, fields, Figure, Scratch};
use crate::verify::validations::{Parameterised, Validation};
use std::path::Path;
use std::time::Instant;

pub const VALIDATIONS: &[Validation] = &[
    Validation {
        name: "particle-on-melt",
        about: "particle (R 15 um) half-immersed on a flat melt pool, one temperature, gravity: over 0.2 ms particle speed < 1e-3 m/s, melt speed < 0.05 m/s",
        run: particle_on_melt,
    },
    Validation {
        name: "melt-wets-particle",
        about: "melt droplet set touching a free particle (R 15 um) spreads to the contact angle set (time mean within 10 deg), the particle moves < 1 % of R beyond what the melt's momentum gives it, the melt stays outside the particle (< 5 % of the drop)",
        run: melt_wets_particle,
    },
    Validation {
        name: "wall-contact-angle",
        about: "melt-wets-particle's angle measure on a drop of its volume and cells whose angle OpenFOAM's own wall condition sets (interIsoFoam, constantAlphaContactAngle): time mean within 10 deg of the set angle",
        run: wall_contact_angle,
    },
];

/// melt-wets-particle and wall-contact-angle take the same parameters (`validate NAME --set
/// KEY=VALUE`): the angle set and the times, so that the angle a drop reaches can be measured
/// against more than one set angle (docs/contact.md).
pub const PARAMETERISED: &[Parameterised] = &[
    Parameterised { name: "melt-wets-particle", params: MELT_WETS_PARTICLE_PARAMS, run: melt_wets_particle_with },
    Parameterised { name: "wall-contact-angle", params: MELT_WETS_PARTICLE_PARAMS, run: wall_contact_angle_with },
];

pub const MELT_WETS_PARTICLE_PARAMS: &[Param] = &[
    Param::new("contactAngle", "60", "deg", Kind::Positive, "contact angle set (flow.contactAngle; slmFoam refuses one outside 0-180)"),
    Param::new("end", "2e-4", "s", Kind::Positive, "end time").quick("3e-5"),
    Param::new("averageFrom", "1e-4", "s", Kind::Positive, "the angle's time mean is over the snapshots from here to the end").quick("1.5e-5"),
];

fn fig(name: &str, metric: impl Into<String>, value: f64, reference: f64, tol: f64, wall: f64) -> Figure {
    Figure { name: name.into(), metric: metric.into(), value, reference, tolerance_pct: tol, wall }
}

/// One row of particles.csv: time, centre, velocity (the case's single particle).
struct Row {
    t: f64,
    x: [f64; 3],
    v: [f64; 3],
}

fn rows(case: &Path) -> Result<Vec<Row>, Failure> {
    let p = case.join("particles.csv");
    let s = std::fs::read_to_string(&p)?;
    let mut out = Vec::new();
    for l in s.lines().skip(1) {
        let v: Vec<f64> = l.split(',').map(|x| x.trim().parse().unwrap_or(f64::NAN)).collect();
        if v.len() < 15 {
            return Err(Failure::output(&p, format!("short line '{l}'")));
        }
        out.push(Row { t: v[1], x: [v[3], v[4], v[5]], v: [v[6], v[7], v[8]] });
    }
    if out.is_empty() {
        return Err(Failure::output(&p, "no particle rows"));
    }
    Ok(out)
}

fn norm(a: [f64; 3]) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

/// Cell centres of the one uniform hex block of these cases (blockMesh numbers the cells
/// x fastest, then y, then z), checked against the cell count blockMesh reports.
fn centres(case: &Path, l: [f64; 3], n: [usize; 3]) -> Result<Vec<[f64; 3]>, Failure> {
    crate::verify::harness::cases::settling_sphere::check_mesh(case, [n[0] as i64, n[1] as i64, n[2] as i64])?;
    let d = [l[0] / n[0] as f64, l[1] / n[1] as f64, l[2] / n[2] as f64];
    let mut c = Vec::with_capacity(n[0] * n[1] * n[2]);
    for k in 0..n[2] {
        for j in 0..n[1] {
            for i in 0..n[0] {
                c.push([(i as f64 + 0.5) * d[0], (j as f64 + 0.5) * d[1], (k as f64 + 0.5) * d[2]]);
            }
        }
    }
    Ok(c)
}

/// |U| per cell of one time folder (a vector internalField; uniform: zero).
fn speeds(dir: &Path, n: usize) -> Result<Vec<f64>, Failure> {
    let f = dir.join("U");
    let v = fields::read_list(&f)?;
    if v.len() == 1 || v.len() == 3 {
        return Ok(vec![norm([v[0], *v.get(1).unwrap_or(&0.0), *v.get(2).unwrap_or(&0.0)]); n]);
    }
    if v.len() != 3 * n {
        return Err(Failure::field(&f, format!("{} values, expected 3 x {n}", v.len())));
    }
    Ok(v.chunks(3).map(|c| norm([c[0], c[1], c[2]])).collect())
}

/// (a) One Ti-6Al-4V particle (R 15 um) with its centre in the flat surface of a melt pool,
/// everything at 2000 K (above the liquidus; energy off, so T is held and nothing melts),
/// gravity on, 0.2 ms (--quick: the first 0.1 ms, 100 exchanges; the old model threw the
/// particle out at 1.9 m/s within 5 us). The contact angle is 90 deg: a sphere whose equator lies in a flat
/// surface meeting it at 90 deg is the capillary equilibrium, and gravity moves it by only
/// (weight - buoyancy) / (2 pi sigma) ~ 3e-11 m. The case takes surfaceForcesOnParticles yes
/// (the ghost surface inside the particle is booked on it, docs/contact.md). So nothing may move: the bounds are the
/// brief's (issue 10), particle speed < 1e-3 m/s and melt speed < 0.05 m/s (the melt: cells
/// with alpha1 > 0.5 of the fluid, eps = 1, in the written time folders every 20 us).
fn particle_on_melt(quick: bool) -> Result<Vec<Figure>, Failure> {
    let t0 = Instant::now();
    let s = Scratch::of("validation/particleOnMelt")?;
    let cfd = s.case.join("CFD");
    if quick {
        // 0.1 ms: long enough for a growing mode to show (with ibSolidFaces rigid the melt
        // passed 1 m/s by 75 us, but was still 2.7e-3 m/s at 40 us, the quick end before)
        set_entry(&cfd.join("system/controlDict"), "endTime", "1e-4")?;
    }
    harness::run_case(&s.case, &[])?;
    let n = [20usize, 20, 20];
    let nc = n[0] * n[1] * n[2];
    let _ = centres(&s.case, [60e-6; 3], n)?;
    let track = rows(&s.case)?;
    let vmax = track.iter().map(|r| norm(r.v)).fold(0.0, f64::max);
    let z0 = track[0].x[2];
    let dz = track.iter().map(|r| (r.x[2] - z0).abs()).fold(0.0, f64::max);
    let mut umelt: f64 = 0.0;
    let times = fields::times(&cfd)?;
    if times.is_empty() {
        return Err(Failure::output(&cfd, "particle-on-melt: no time folder written"));
    }
    for (_, dir) in &times {
        let a = fields::read_scalar_in(dir, "alpha.metal", nc)?;
        let eps = fields::read_scalar_in(dir, "voidfraction", nc).unwrap_or_else(|_| vec![1.0; nc]);
        let u = speeds(dir, nc)?;
        for i in 0..nc {
            if a[i] > 0.5 && eps[i] >= 1.0 {
                umelt = umelt.max(u[i]);
            }
        }
    }
    let t_end = track.last().unwrap().t;
    let wall = t0.elapsed().as_secs_f64();
    Ok(vec![
        fig("particle-on-melt", format!("particle_speed_max_m_s(0..{t_end:.2e}s, bound 1e-3)"), vmax, 0.0, 1e-3, wall),
        fig("particle-on-melt", format!("melt_speed_max_m_s({} snapshots, bound 0.05)", times.len()), umelt, 0.0, 0.05, wall),
        fig("particle-on-melt", "particle_displacement_over_R(info: < 1)", dz / 15e-6, 0.0, 1.0, wall),
    ])
}

/// The sphere through the points that fits them best (algebraic least squares:
/// |x|^2 = 2 c.x + (r^2 - |c|^2), linear in c and r^2 - |c|^2): (centre, radius).
fn fit_sphere(p: &[[f64; 3]]) -> Option<([f64; 3], f64)> {
    if p.len() < 8 {
        return None;
    }
    // normal equations of A [cx cy cz k] = |x|^2, A rows (2x 2y 2z 1)
    let mut m = [[0.0f64; 5]; 4];
    for x in p {
        let row = [2.0 * x[0], 2.0 * x[1], 2.0 * x[2], 1.0];
        let b = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
        for i in 0..4 {
            for j in 0..4 {
                m[i][j] += row[i] * row[j];
            }
            m[i][4] += row[i] * b;
        }
    }
    // Gauss-Jordan with partial pivoting
    for c in 0..4 {
        let piv = (c..4).max_by(|&a, &b| m[a][c].abs().partial_cmp(&m[b][c].abs()).unwrap())?;
        m.swap(c, piv);
        if m[c][c].abs() < 1e-300 {
            return None;
        }
        for r in 0..4 {
            if r != c {
                let f = m[r][c] / m[c][c];
                for k in c..5 {
                    m[r][k] -= f * m[c][k];
                }
            }
        }
    }
    let c = [m[0][4] / m[0][0], m[1][4] / m[1][1], m[2][4] / m[2][2]];
    let k = m[3][4] / m[3][3];
    let r2 = k + c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    (r2 > 0.0).then(|| (c, r2.sqrt()))
}

/// Contact angle (through the drop, degrees) of a spherical cap of radius rd centred at
/// distance d from the centre of a sphere of radius r: the angle between the outward
/// normals of the two spheres where they meet, cos = (r^2 + rd^2 - d^2) / (2 r rd).
pub fn cap_contact_angle_deg(r: f64, rd: f64, d: f64) -> f64 {
    ((r * r + rd * rd - d * d) / (2.0 * r * rd)).clamp(-1.0, 1.0).acos().to_degrees()
}

/// The drop's angle on the particle in one time folder: the sphere fitted to the centres of
/// the interface cells (0.1 < alpha1 < 0.9) away from the particle (more than 1.5 cells
/// outside its surface, where the painting and the contact cells blur alpha1).
fn drop_angle(dir: &Path, c: &[[f64; 3]], xp: [f64; 3], r: f64, dx: f64) -> Result<Option<f64>, Failure> {
    let a = fields::read_scalar_in(dir, "alpha.metal", c.len())?;
    let pts: Vec<[f64; 3]> =
        c.iter().zip(&a).filter(|(x, &al)| al > 0.1 && al < 0.9 && norm([x[0] - xp[0], x[1] - xp[1], x[2] - xp[2]]) > r + 1.5 * dx).map(|(x, _)| *x).collect();
    Ok(fit_sphere(&pts).map(|(cd, rd)| {
        let d = norm([cd[0] - xp[0], cd[1] - xp[1], cd[2] - xp[2]]);
        cap_contact_angle_deg(r, rd, d)
    }))
}

/// The melt's centre-of-mass shift that its momentum does not give it, largest over the run
/// (norm, m): from log.slmFoam's "IB surface budget" lines (ibMomentumLog yes), every CFD
/// time step the melt's centre (alpha1-weighted) and its momentum (P melt, in the cells mostly
/// fluid, + P ghost, the fluid in the cells mostly solid), |d centre - int P dt / m_d|. It was
/// 1.4 um in 24 us while the cells next to the closed faces kept a velocity into the particle
/// that their fluxes did not carry (docs/contact.md, "What pushes the particle").
fn melt_motion_without_momentum(case: &Path, m_d: f64) -> Result<Option<f64>, Failure> {
    let file = case.join("log.slmFoam");
    let log = std::fs::read_to_string(&file)?;
    let vec_after = |line: &str, key: &str| -> Option<[f64; 3]> {
        let rest = &line[line.find(key)? + key.len()..];
        let inner = &rest[rest.find('(')? + 1..rest.find(')')?];
        let v: Vec<f64> = inner.split_whitespace().filter_map(|x| x.parse().ok()).collect();
        (v.len() == 3).then(|| [v[0], v[1], v[2]])
    };
    let (mut t_prev, mut c0, mut int_p, mut worst) = (0.0, None, [0.0; 3], None::<f64>);
    for line in log.lines().filter(|l| l.starts_with("IB surface budget: t= ")) {
        let t: f64 = line["IB surface budget: t= ".len()..]
            .split_whitespace()
            .next()
            .and_then(|x| x.parse().ok())
            .ok_or_else(|| Failure::output(&file, "IB surface budget line without a time"))?;
        let (Some(pm), Some(pg), Some(c)) = (vec_after(line, "P melt="), vec_after(line, "ghost="), vec_after(line, "melt centre=")) else {
            return Err(Failure::output(&file, format!("IB surface budget line not understood: {line}")));
        };
        let dt = t - t_prev;
        t_prev = t;
        let c0 = *c0.get_or_insert(c);
        for k in 0..3 {
            int_p[k] += (pm[k] + pg[k]) * dt;
        }
        let d = norm([c[0] - c0[0] - int_p[0] / m_d, c[1] - c0[1] - int_p[1] / m_d, c[2] - c0[2] - int_p[2] / m_d]);
        worst = Some(worst.map_or(d, |w: f64| w.max(d)));
    }
    Ok(worst)
}

/// The particle's state at the start of each coupling step: particles.csv's row of step k
/// holds the step's end time with the centre and velocity the CFD used over the step (the
/// DEM's state at its start), so the state's time is the row before's (0 for the first).
fn states_at_step_start(track: &[Row]) -> Vec<(f64, [f64; 3], [f64; 3])> {
    let mut t_prev = 0.0;
    track
        .iter()
        .map(|r| {
            let s = (t_prev, r.x, r.v);
            t_prev = r.t;
            s
        })
        .collect()
}

/// (b) A Ti-6Al-4V droplet (R_d 12 um, 2000 K) set just touching a cold particle (R 15 um,
/// 300 K; energy off, T held: nothing melts, sigma constant), no gravity, 0.2 ms. Set as two
/// spheres overlapping by one cell, the drop meets the particle at 130 deg; it spreads to
/// the contactAngle of the case (60 deg). The case takes ibSolidFaces rigid (the particle
/// closed to the melt) and ibMomentumExchange reaction (docs/contact.md).
///
/// * Angle: a sphere fitted to the drop's interface cells away from the particle
///   (drop_angle), the angle between the two spheres where they meet, in every snapshot
///   (1 us apart); the figure is its time mean over the last part of the run (--quick: 15-30
///   us; full: 100-200 us), because the drop oscillates (l = 2 period 2 pi / sqrt(8 sigma /
///   (rho R_d^3)) ~ 5 us, damped on R_d^2 / (5 nu) ~ 25 us): one snapshot samples the
///   oscillation (a 40 deg swing between snapshots 5 us apart in the quick run before).
///   Tolerance 10 deg (the issue's).
/// * No spurious push. The particle is free and no gravity holds it: a free particle that a
///   drop wets is pulled in (a grain in a bed is not held either: capillary forces ~1e-4 N
///   against a weight of 6e-10 N), so its own displacement is physical (~0.15-0.3 R here,
///   printed). What may not move is the drop + particle centre of mass; the figure is the
///   particle's displacement beyond what the melt's momentum gives it,
///   |dx_p + (m_d/m_p) dx_d| = (m_p + m_d)/m_p |d COM|, bound 1 % R (the issue's).
/// * The melt stays outside the particle: the largest melt volume in the particle's
///   cells beyond their fluid part, sum max(0, alpha1 - eps) V, over the drop volume,
///   bound 5 % (a partly covered cell, eps 0.5-1, is fluid for the flow and holds melt up to
///   its whole volume in alpha1 while its fluid part is eps of it: under the wetted patch of
///   a 60 deg cap, ~80 such cells at a mean solid share of ~0.25, ~300 um^3, 4 % of the drop;
///   measured 2.5 % with ibSolidFaces rigid, 95 % after 72 us without it).
/// * The melt volume is kept (bound 2 %).
/// The keys both angle validations share, checked: (angle set, end, start of the mean).
fn angle_run(p: &Values) -> Result<(f64, f64, f64), Failure> {
    let theta_set = p.num("contactAngle");
    let (t_end, t_avg) = (p.num("end"), p.num("averageFrom"));
    if theta_set >= 180.0 {
        return Err(p.refuse("contactAngle", format!("expected an angle in (0, 180) deg, got {theta_set}")));
    }
    if t_avg >= t_end {
        return Err(p.refuse("averageFrom", format!("expected a time before end ({t_end:e} s), got {t_avg:e}")));
    }
    Ok((theta_set, t_end, t_avg))
}

/// An angle's course (time, deg): its time mean from t_avg on, the largest deviation from
/// it, the number of snapshots in the mean, and about ten of the values for the metric.
fn angle_course(angles: &[(f64, f64)], t_avg: f64) -> (f64, f64, usize, Vec<String>) {
    let window: Vec<f64> = angles.iter().filter(|a| a.0 >= t_avg - 1e-12).map(|a| a.1).collect();
    let theta = if window.is_empty() { f64::NAN } else { window.iter().sum::<f64>() / window.len() as f64 };
    let spread = window.iter().map(|th| (th - theta).abs()).fold(0.0, f64::max);
    let step = (angles.len() / 10).max(1);
    let series = angles.iter().step_by(step).map(|(t, th)| format!("{:.0}us:{th:.0}", t * 1e6)).collect();
    (theta, spread, window.len(), series)
}

fn melt_wets_particle(quick: bool) -> Result<Vec<Figure>, Failure> {
    melt_wets_particle_with(quick, &Values::defaults("melt-wets-particle", MELT_WETS_PARTICLE_PARAMS, quick))
}

fn melt_wets_particle_with(_quick: bool, p: &Values) -> Result<Vec<Figure>, Failure> {
    let t0 = Instant::now();
    let (theta_set, t_end, t_avg) = angle_run(p)?;
    let s = Scratch::of("validation/meltWetsParticle")?;
    let cfd = s.case.join("CFD");
    set_entry(&cfd.join("constant/slmProperties"), "flow.contactAngle", &format!("{theta_set}"))?;
    set_entry(&cfd.join("system/controlDict"), "endTime", &format!("{t_end:e}"))?;
    set_entry(&cfd.join("system/controlDict"), "writeInterval", "1e-6")?;
    harness::run_case(&s.case, &[])?;
    let n = [28usize, 24, 24];
    let l = [70e-6, 60e-6, 60e-6];
    let dx = l[0] / n[0] as f64;
    let c = centres(&s.case, l, n)?;
    let track = rows(&s.case)?;
    let states = states_at_step_start(&track);
    let r: f64 = 15e-6;
    let rho = 4420.0;
    let m_p = rho * 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
    let cell_v = dx * (l[1] / n[1] as f64) * (l[2] / n[2] as f64);
    let x0 = states[0].1;
    let disp = states.iter().map(|q| norm([q.1[0] - x0[0], q.1[1] - x0[1], q.1[2] - x0[2]])).fold(0.0, f64::max);
    let times = fields::times(&cfd)?;
    if times.is_empty() {
        return Err(Failure::output(&cfd, "melt-wets-particle: no time folder written"));
    }
    // The particle at a snapshot: the state whose time it is (a snapshot after the last
    // step's start has none: left out)
    let at = |t: f64| states.iter().find(|q| (q.0 - t).abs() < 1e-9).map(|q| q.1);
    // The drop: its melt mass and centre of mass, the melt in the particle beyond the fluid
    // part. At t = 0 (written before the first painting) the melt the painting displaces is
    // left out as the solver does (alpha1 <= eps, eps of the first snapshot: the painting at
    // the start position)
    let eps_first = fields::read_scalar_in(&times[0].1, "voidfraction", c.len())?;
    let drop = |a: &[f64], eps: &[f64]| -> (f64, [f64; 3], f64) {
        let (mut v, mut vx, mut inside) = (0.0, [0.0; 3], 0.0);
        for ((x, &al), &e) in c.iter().zip(a).zip(eps) {
            let al = al.clamp(0.0, 1.0);
            v += al * cell_v;
            for k in 0..3 {
                vx[k] += al * cell_v * x[k];
            }
            inside += (al - e).max(0.0) * cell_v;
        }
        (v, [vx[0] / v, vx[1] / v, vx[2] / v], inside)
    };
    let a0: Vec<f64> = fields::read_scalar_in(&cfd.join("0"), "alpha.metal", c.len())?.iter().zip(&eps_first).map(|(a, e)| a.min(*e)).collect();
    let (vol0, xd0, _) = drop(&a0, &eps_first);
    let m_d = rho * vol0;
    let mut beyond: f64 = 0.0;
    let mut vol_change: f64 = 0.0;
    let mut inside_max: f64 = 0.0;
    let mut angles = Vec::new();
    for (t, dir) in &times {
        let Some(xp) = at(*t) else { continue };
        let a = fields::read_scalar_in(dir, "alpha.metal", c.len())?;
        let eps = fields::read_scalar_in(dir, "voidfraction", c.len())?;
        let (v, xd, inside) = drop(&a, &eps);
        let b: Vec<f64> = (0..3).map(|k| (xp[k] - x0[k]) + m_d / m_p * (xd[k] - xd0[k])).collect();
        beyond = beyond.max(norm([b[0], b[1], b[2]]));
        let dv = v / vol0 - 1.0;
        if dv.abs() > vol_change.abs() {
            vol_change = dv;
        }
        inside_max = inside_max.max(inside / vol0);
        if let Some(th) = drop_angle(dir, &c, xp, r, dx)? {
            angles.push((*t, th));
        }
    }
    let without = melt_motion_without_momentum(&s.case, m_d)?
        .ok_or_else(|| Failure::output(&s.case.join("log.slmFoam"), "no IB surface budget lines (ibMomentumLog yes in CFD/constant/couplingProperties)"))?;
    let (theta, spread, n_avg, series) = angle_course(&angles, t_avg);
    let first = angles.first().map_or(f64::NAN, |a| a.1);
    // The angle as set up: drop R_d 12 um centred 24.5 um from the particle's centre
    let theta0 = cap_contact_angle_deg(r, 12e-6, 24.5e-6);
    let wall = t0.elapsed().as_secs_f64();
    let t_last = states.last().unwrap().0;
    Ok(vec![
        fig(
            "melt-wets-particle",
            format!(
                "contact_angle_deg(set {theta_set}; mean of {} snapshots {:.0}-{:.0} us, largest deviation {spread:.0}; {})",
                n_avg,
                t_avg * 1e6,
                t_last * 1e6,
                series.join(" ")
            ),
            theta,
            theta_set,
            100.0 * 10.0 / theta_set,
            wall,
        ),
        fig(
            "melt-wets-particle",
            format!("gap_to_set_angle_left(|theta - set| / |theta0 - set|, theta0 {theta0:.0} as set up, first snapshot {first:.0}; < 1)"),
            (theta - theta_set).abs() / (theta0 - theta_set).abs(),
            0.0,
            1.0,
            wall,
        ),
        fig("melt-wets-particle", "particle_displacement_beyond_the_melt_momentum_over_R(|dx_p + m_d/m_p dx_d|, bound 0.01)", beyond / r, 0.0, 0.01, wall),
        fig(
            "melt-wets-particle",
            format!("particle_displacement_over_R(info: the free particle pulled in; tracked to {t_last:.1e}s)"),
            disp / r,
            0.0,
            1.0,
            wall,
        ),
        fig(
            "melt-wets-particle",
            "melt_motion_without_momentum_times_m_d_over_m_p_R(the drop's share of the displacement figure, bound 0.01)",
            without * m_d / m_p / r,
            0.0,
            0.01,
            wall,
        ),
        fig("melt-wets-particle", "melt_in_the_particle_largest_over_drop_volume(bound 0.05)", inside_max, 0.0, 0.05, wall),
        fig("melt-wets-particle", "melt_volume_change_largest(bound 0.02)", vol_change, 0.0, 0.02, wall),
    ])
}

fn wall_contact_angle(quick: bool) -> Result<Vec<Figure>, Failure> {
    wall_contact_angle_with(quick, &Values::defaults("wall-contact-angle", MELT_WETS_PARTICLE_PARAMS, quick))
}

/// The reference for melt-wets-particle's angle: the same measure (the sphere fitted to the
/// interface cells' centres more than 1.5 cells from the solid) on a drop on a flat wall
/// whose angle OpenFOAM's own condition imposes (constantAlphaContactAngle, which
/// interfaceProperties::correctContactAngle applies on the wall faces), in Debian's
/// interIsoFoam, with melt-wets-particle's fluids, cells (2.5 um) and drop volume (a 12 um
/// sphere, set as a hemisphere). A quarter of the drop (symmetry planes at x = 0, y = 0):
/// the points are mirrored into the four quadrants before the fit. The wall angle from the
/// fit: cos(theta) = -z_c / R_fit. What it separates: if the measure and the resolution
/// gave the angle melt-wets-particle measures, this would miss the set angle as well.
fn wall_contact_angle_with(_quick: bool, p: &Values) -> Result<Vec<Figure>, Failure> {
    let t0 = Instant::now();
    let (theta_set, t_end, t_avg) = angle_run(p)?;
    // Below 45 deg the cap of this volume is under 4 cells high (30 deg: 2.7 cells, 1.2
    // above the 1.5 cells the fit leaves out) and the fit is ill-conditioned: 30 deg read
    // 114 deg (docs/contact.md)
    if theta_set < 45.0 {
        return Err(p.refuse(
            "contactAngle",
            format!("expected an angle in [45, 180) deg for the wall drop (a flatter cap is too few cells high to fit), got {theta_set}"),
        ));
    }
    let s = Scratch::of("validation/wallDrop")?;
    set_entry(&s.case.join("0.orig/alpha.metal"), "boundaryField.wall.theta0", &format!("{theta_set}"))?;
    set_entry(&s.case.join("system/controlDict"), "endTime", &format!("{t_end:e}"))?;
    crate::verify::harness::foam::prepare(&s.case, 1)?;
    let env = crate::env::Environment::discover();
    let exe = env.foam_tool("interIsoFoam");
    let out = crate::children::output(&mut env.foam_command(&exe, &s.case))?;
    let log = String::from_utf8_lossy(&out.stdout).to_string();
    std::fs::write(s.case.join("log.interIsoFoam"), &log)?;
    if !out.status.success() {
        let tail: Vec<&str> = log.lines().rev().take(20).collect();
        return Err(Failure::program("interIsoFoam", &s.case, out.status, tail.into_iter().rev().collect::<Vec<_>>().join("\n")));
    }
    let n = [16usize; 3];
    let l = [40e-6; 3];
    let dx = l[0] / n[0] as f64;
    let c = centres(&s.case, l, n)?;
    let mut angles = Vec::new();
    for (t, dir) in fields::times(&s.case)? {
        if t <= 0.0 {
            continue;
        }
        let a = fields::read_scalar_in(&dir, "alpha.metal", c.len())?;
        let mut pts = Vec::new();
        for (x, &al) in c.iter().zip(&a) {
            if al > 0.1 && al < 0.9 && x[2] > 1.5 * dx {
                for (sx, sy) in [(1.0, 1.0), (-1.0, 1.0), (1.0, -1.0), (-1.0, -1.0)] {
                    pts.push([sx * x[0], sy * x[1], x[2]]);
                }
            }
        }
        if let Some((cd, rd)) = fit_sphere(&pts) {
            angles.push((t, (-cd[2] / rd).clamp(-1.0, 1.0).acos().to_degrees()));
        }
    }
    let (theta, spread, n_avg, series) = angle_course(&angles, t_avg);
    let wall = t0.elapsed().as_secs_f64();
    Ok(vec![fig(
        "wall-contact-angle",
        format!(
            "contact_angle_deg(set {theta_set} by constantAlphaContactAngle; mean of {} snapshots {:.0}-{:.0} us, largest deviation {spread:.0}; {})",
            n_avg,
            t_avg * 1e6,
            t_end * 1e6,
            series.join(" ")
        ),
        theta,
        theta_set,
        100.0 * 10.0 / theta_set,
        wall,
    )])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sphere_fit_recovers_a_sphere() {
        let mut p = Vec::new();
        for i in 0..20 {
            for j in 0..10 {
                let (th, ph) = (i as f64 * 0.3, j as f64 * 0.15 + 0.2);
                p.push([1.0 + 2.0 * ph.sin() * th.cos(), -0.5 + 2.0 * ph.sin() * th.sin(), 3.0 + 2.0 * ph.cos()]);
            }
        }
        let (c, r) = fit_sphere(&p).unwrap();
        assert!((c[0] - 1.0).abs() < 1e-9 && (c[1] + 0.5).abs() < 1e-9 && (c[2] - 3.0).abs() < 1e-9 && (r - 2.0).abs() < 1e-9);
    }

    #[test]
    fn cap_angle_limits() {
        // orthogonal spheres: 90; touching from outside: 180; drop centre on the surface
        // of a much larger sphere: 90
        assert!((cap_contact_angle_deg(3.0, 4.0, 5.0) - 90.0).abs() < 1e-9);
        assert!((cap_contact_angle_deg(1.0, 1.0, 2.0) - 180.0).abs() < 1e-6);
        assert!((cap_contact_angle_deg(1e6, 1.0, 1e6) - 90.0).abs() < 1e-3);
    }
}
