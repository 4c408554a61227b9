//! Particle tracks: every particle's state after each recorded coupling step, appended to
//! case/particles.csv. One write per step, flushed, so a run that ends early leaves a file
//! that is valid up to its last whole step.

use slm_ffi::wire::{slm_particle, slm_particle_force};
use std::fs::File;
use std::io::Write;
use std::path::Path;

pub const HEADER: &str = "step,t,id,x,y,z,vx,vy,vz,radius,n_cells,solid_volume,fx,fy,fz\n";

pub struct Tracks {
    file: File,
    every: i64,
}

impl Tracks {
    pub fn create(path: &Path, every: i64) -> std::io::Result<Tracks> {
        let mut file = File::create(path)?;
        file.write_all(HEADER.as_bytes())?;
        Ok(Tracks { file, every })
    }

    /// Continue the file of a run continued after `steps` coupling steps: its rows of the
    /// steps before stay, later ones (written after the checkpoint) are superseded and go.
    /// No file yet: a new one.
    pub fn resume(path: &Path, every: i64, steps: i64) -> std::io::Result<Tracks> {
        let Ok(old) = std::fs::read_to_string(path) else { return Tracks::create(path, every) };
        let mut kept = String::from(HEADER);
        for l in old.lines().skip(1) {
            match l.split(',').next().and_then(|s| s.parse::<i64>().ok()) {
                Some(k) if k < steps => {
                    kept.push_str(l);
                    kept.push('\n');
                }
                _ => {}
            }
        }
        if kept.len() != old.len() {
            let tmp = path.with_extension("csv.tmp");
            std::fs::write(&tmp, &kept)?;
            std::fs::rename(&tmp, path)?;
        }
        let file = std::fs::OpenOptions::new().append(true).open(path)?;
        Ok(Tracks { file, every })
    }

    pub fn record(&mut self, step: i64, t: f64, p: &[slm_particle], f: &[slm_particle_force]) -> std::io::Result<()> {
        if self.every <= 0 || step % self.every != 0 {
            return Ok(());
        }
        let mut s = String::with_capacity(p.len() * 160);
        for (p, f) in p.iter().zip(f) {
            s.push_str(&format!(
                "{step},{t:e},{},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{},{:e},{:e},{:e},{:e}\n",
                p.id, p.x[0], p.x[1], p.x[2], p.v[0], p.v[1], p.v[2], p.radius, f.n_cells, f.solid_volume, f.force[0], f.force[1], f.force[2]
            ));
        }
        self.file.write_all(s.as_bytes())?;
        self.file.flush()
    }
}

/// One row of particles.csv.
#[derive(Debug, Clone, Copy)]
pub struct Row {
    pub t: f64,
    pub id: i64,
    pub x: [f64; 3],
    pub radius: f64,
}

pub fn read(path: &Path) -> std::io::Result<Vec<Row>> {
    let s = std::fs::read_to_string(path)?;
    Ok(s.lines()
        .skip(1)
        .filter_map(|l| {
            let v: Vec<&str> = l.split(',').collect();
            if v.len() < 10 {
                return None;
            }
            Some(Row {
                t: v[1].parse().ok()?,
                id: v[2].parse().ok()?,
                x: [v[3].parse().ok()?, v[4].parse().ok()?, v[5].parse().ok()?],
                radius: v[9].parse().ok()?,
            })
        })
        .collect())
}
