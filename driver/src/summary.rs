//! What a run writes to case/summary.json: steps, costs per program, and the first and
//! last particle exchange (what went from LIGGGHTS into slmFoam and what came back).

use crate::case::Case;
use serde::Serialize;
use slm_ffi::wire::{slm_particle, slm_particle_force};
use std::collections::BTreeMap;
use std::path::Path;

#[derive(Debug, Default, Clone, Copy, Serialize)]
pub struct StepRecord {
    pub step: i64,
    pub t1: f64,
    pub n_particles: i64,
    pub n_melted: i64,
    /// Driver's wall time for the whole coupling step, s.
    pub wall: f64,
    pub cfd_wall: f64,
    pub cfd_cpu: f64,
    /// Of cfd_wall: painting, exchange and force integration inside slmFoam.
    pub cfd_coupling: f64,
    pub cfd_sub_steps: i64,
    pub cells_painted: i64,
    pub dem_wall: f64,
    pub dem_cpu: f64,
    /// Driver's wall time from sending ADVANCE to DEM until its DONE arrived, s.
    pub dem_phase: f64,
    /// Driver's wall time from sending ADVANCE to the CFD until its DONE arrived, s.
    pub cfd_phase: f64,
    /// Driver's wall time to hand FORCES and MELT to DEM, s.
    pub dem_send: f64,
    /// slmFoam's report at the end of the step (0 without the energy equation): laser
    /// power absorbed and transmitted to the substrate bottom, surface losses, W, and the
    /// cumulative energy ledger error (absorbed - losses - change of enthalpy, relative).
    pub laser_absorbed_w: f64,
    pub laser_transmitted_w: f64,
    pub losses_w: f64,
    pub ledger_error: f64,
}

#[derive(Debug, Default, Serialize)]
pub struct ProgramCost {
    pub ranks: i32,
    /// User CPU per rank from /proc (null for ranks on other hosts).
    pub user_cpu_seconds: Vec<Option<f64>>,
    /// Sum over steps of the wall time the program reported working.
    pub working_wall_seconds: f64,
    pub hosts: Vec<String>,
}

#[derive(Debug, Serialize)]
pub struct ParticleExchange {
    pub id: i64,
    pub x: [f64; 3],
    pub v: [f64; 3],
    pub radius: f64,
    pub n_cells: i64,
    pub solid_volume: f64,
    pub force: [f64; 3],
    pub torque: [f64; 3],
}

#[derive(Debug, Serialize)]
pub struct Exchange {
    pub step: i64,
    pub particles: Vec<ParticleExchange>,
}

impl Exchange {
    pub fn new(step: i64, p: &[slm_particle], f: &[slm_particle_force]) -> Exchange {
        Exchange {
            step,
            particles: p
                .iter()
                .zip(f)
                .map(|(p, f)| ParticleExchange {
                    id: p.id,
                    x: p.x,
                    v: p.v,
                    radius: p.radius,
                    n_cells: f.n_cells,
                    solid_volume: f.solid_volume,
                    force: f.force,
                    torque: f.torque,
                })
                .collect(),
        }
    }
}

#[derive(Debug, Default, Serialize)]
pub struct Summary {
    pub case: String,
    pub n_coupling_steps: i64,
    pub coupling_interval: f64,
    pub dem_steps_per_coupling: i64,
    pub steps_completed: i64,
    pub t_completed: f64,
    pub wall_seconds: f64,
    pub programs: BTreeMap<String, ProgramCost>,
    pub first_exchange: Option<Exchange>,
    pub last_exchange: Option<Exchange>,
    pub scene: Option<crate::post::Scene>,
    pub steps: Vec<StepRecord>,
    pub error: Option<String>,
}

impl Summary {
    pub fn new(case: &Case) -> Summary {
        Summary {
            case: case.root.to_string_lossy().to_string(),
            n_coupling_steps: case.n_coupling_steps,
            coupling_interval: case.coupling_interval,
            dem_steps_per_coupling: case.dem_steps_per_coupling,
            t_completed: case.start_time,
            ..Default::default()
        }
    }

    /// Written to a temporary file and renamed, so a reader never sees half a summary.
    pub fn write(&self, path: &Path) -> std::io::Result<()> {
        let tmp = path.with_extension("json.tmp");
        std::fs::write(&tmp, serde_json::to_string_pretty(self).unwrap())?;
        std::fs::rename(tmp, path)
    }
}
