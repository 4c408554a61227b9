//! ParaView output of a run: CFD/case.foam (ParaView's OpenFOAM reader opens the case
//! through it) and the particles as legacy-VTK polydata per written CFD time,
//! case/paraview/particles_<t>.vtk, with particles.vtk.series naming their times, so that
//! `paraview CFD/case.foam paraview/particles.vtk.series` shows fields and particles together.

use super::particles::Class;
use crate::fields::{read_scalar, Columns};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// One particle at one record of particles.csv.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Record {
    pub t: f64,
    pub id: i64,
    pub x: [f64; 3],
    pub v: [f64; 3],
    pub radius: f64,
}

/// Every record of particles.csv (HEADER of tracks.rs: step,t,id,x,y,z,vx,vy,vz,radius,...).
pub fn read_records(csv: &Path) -> std::io::Result<Vec<Record>> {
    let s = std::fs::read_to_string(csv)?;
    Ok(s.lines()
        .skip(1)
        .filter_map(|l| {
            let v: Vec<f64> = l.split(',').take(10).map(|x| x.parse().unwrap_or(f64::NAN)).collect();
            (v.len() == 10 && v.iter().all(|x| x.is_finite())).then(|| Record {
                t: v[1],
                id: v[2] as i64,
                x: [v[3], v[4], v[5]],
                v: [v[6], v[7], v[8]],
                radius: v[9],
            })
        })
        .collect())
}

/// The particles of one written time as legacy-VTK ASCII polydata: one vertex each; point
/// data id, radius, velocity, temperature (NaN where not sampled), class (0 melted,
/// 1 ejected, 2 swept, 3 collided, 4 still, -1 not classified).
pub fn polydata(t: f64, p: &[Record], temperature: &[f64], class: &[i32]) -> String {
    let n = p.len();
    let mut s = format!("# vtk DataFile Version 3.0\nslm-couple particles t = {t:e} s\nASCII\nDATASET POLYDATA\nPOINTS {n} double\n");
    for r in p {
        let _ = writeln!(s, "{:e} {:e} {:e}", r.x[0], r.x[1], r.x[2]);
    }
    let _ = writeln!(s, "VERTICES {n} {}", 2 * n);
    for i in 0..n {
        let _ = writeln!(s, "1 {i}");
    }
    let _ = writeln!(s, "POINT_DATA {n}\nSCALARS id long 1\nLOOKUP_TABLE default");
    for r in p {
        let _ = writeln!(s, "{}", r.id);
    }
    let _ = writeln!(s, "SCALARS radius double 1\nLOOKUP_TABLE default");
    for r in p {
        let _ = writeln!(s, "{:e}", r.radius);
    }
    let _ = writeln!(s, "VECTORS velocity double");
    for r in p {
        let _ = writeln!(s, "{:e} {:e} {:e}", r.v[0], r.v[1], r.v[2]);
    }
    let _ = writeln!(s, "SCALARS temperature double 1\nLOOKUP_TABLE default");
    for k in 0..n {
        let _ = writeln!(s, "{:e}", temperature.get(k).copied().unwrap_or(f64::NAN));
    }
    let _ = writeln!(s, "SCALARS class int 1\nLOOKUP_TABLE default");
    for k in 0..n {
        let _ = writeln!(s, "{}", class.get(k).copied().unwrap_or(-1));
    }
    s
}

pub fn class_code(c: Class) -> i32 {
    match c {
        Class::Melted => 0,
        Class::Ejected => 1,
        Class::Swept => 2,
        Class::Collided => 3,
        Class::Still => 4,
    }
}

/// The T of the cell nearest each point (nearest column, then nearest cell in it).
fn sample_t(cols: &Columns, t: &[f64], p: &[Record]) -> Vec<f64> {
    let nearest = |v: &[f64], x: f64| v.iter().enumerate().min_by(|a, b| (a.1 - x).abs().total_cmp(&(b.1 - x).abs())).map(|a| a.0);
    p.iter()
        .map(|r| {
            let (Some(i), Some(j)) = (nearest(&cols.xs, r.x[0]), nearest(&cols.ys, r.x[1])) else { return f64::NAN };
            let col = &cols.columns[j * cols.xs.len() + i];
            col.iter().min_by(|a, b| (cols.z[**a] - r.x[2]).abs().total_cmp(&(cols.z[**b] - r.x[2]).abs())).map_or(f64::NAN, |&c| t[c])
        })
        .collect()
}

/// Write case.foam and the particles of every written time that has a particle record.
/// `classes`: each particle's class at the end (by id). Returns the VTK files written.
pub fn write(case_root: &Path, cfd: &Path, classes: &BTreeMap<i64, Class>) -> Result<Vec<PathBuf>, String> {
    std::fs::write(cfd.join("case.foam"), "").map_err(|e| format!("cannot write {}: {e}", cfd.join("case.foam").display()))?;
    let csv = case_root.join("particles.csv");
    let Ok(records) = read_records(&csv) else { return Ok(Vec::new()) };
    // Written times: the serial folders, else processor0's.
    let mut times = super::time_dirs(cfd);
    if times.iter().all(|(t, _)| *t == 0.0) {
        times = super::time_dirs(&cfd.join("processor0"));
    }
    let centres = super::cell_centres(cfd).ok();
    let cols = centres.as_ref().and_then(|c| Columns::new(c));
    let n = centres.as_ref().map_or(0, |c| c.len());
    let dir = case_root.join("paraview");
    std::fs::create_dir_all(&dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let mut written = Vec::new();
    let mut series = Vec::new();
    for (t, tdir) in &times {
        let tol = 1e-9 * t.abs().max(1e-30);
        let at: Vec<Record> = records.iter().filter(|r| (r.t - t).abs() <= tol).copied().collect();
        if at.is_empty() {
            continue;
        }
        let temp = match (&cols, read_scalar(&cfd.join(tdir.file_name().unwrap()).join("T"), n)) {
            (Some(c), Some(tf)) => sample_t(c, &tf, &at),
            _ => vec![f64::NAN; at.len()],
        };
        let class: Vec<i32> = at.iter().map(|r| classes.get(&r.id).map_or(-1, |c| class_code(*c))).collect();
        let name = format!("particles_{}.vtk", tdir.file_name().unwrap().to_string_lossy());
        let file = dir.join(&name);
        std::fs::write(&file, polydata(*t, &at, &temp, &class)).map_err(|e| format!("cannot write {}: {e}", file.display()))?;
        series.push(format!("    {{ \"name\": \"{name}\", \"time\": {t:e} }}"));
        written.push(file);
    }
    let s = format!("{{\n  \"file-series-version\": \"1.0\",\n  \"files\": [\n{}\n  ]\n}}\n", series.join(",\n"));
    std::fs::write(dir.join("particles.vtk.series"), s).map_err(|e| format!("cannot write particles.vtk.series: {e}"))?;
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polydata_holds_every_particle() {
        let p = [
            Record { t: 1.0, id: 7, x: [1.0, 2.0, 3.0], v: [0.0, 0.0, -1.0], radius: 1e-5 },
            Record { t: 1.0, id: 9, x: [4.0, 5.0, 6.0], v: [0.0; 3], radius: 2e-5 },
        ];
        let s = polydata(1.0, &p, &[300.0, 310.0], &[4, 2]);
        assert!(s.contains("POINTS 2 double\n1e0 2e0 3e0\n4e0 5e0 6e0\n"), "{s}");
        assert!(s.contains("SCALARS id long 1\nLOOKUP_TABLE default\n7\n9\n"));
        assert!(s.contains("SCALARS class int 1\nLOOKUP_TABLE default\n4\n2\n"));
    }
}
