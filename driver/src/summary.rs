//! What a run writes to case/summary.json: steps, costs per program, and the first and
//! last particle exchange (what went from LIGGGHTS into slmFoam and what came back).

use crate::case::Case;
use serde::{Deserialize, Serialize};
use slm_ffi::wire::{slm_particle, slm_particle_force};
use std::collections::BTreeMap;
use std::path::Path;

#[derive(Debug, Default, Clone, Copy, Serialize, Deserialize)]
#[serde(default)]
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
    /// Run-control figures (docs/run-control.md). slmFoam: the metal's (alpha' > 0.5)
    /// largest |U|, m/s, and T, K, over the step's sub-steps; cells with a non-finite T, U
    /// or p_rgh; cumulative counts since the start: cells x sub-steps and the cell-steps
    /// each clipping term held, the sub-steps at the deltaT floor.
    pub max_metal_speed: f64,
    pub peak_metal_temperature: f64,
    pub nan_cells: i64,
    pub cell_steps: i64,
    pub sigma_floored: i64,
    pub marangoni_clipped: i64,
    pub temperature_clipped: i64,
    pub delta_t_floor_steps: i64,
    /// slm-dem at the end of the step: the fastest particle, m/s, and the largest contact
    /// overlap over the smaller radius.
    pub max_particle_speed: f64,
    pub max_contact_overlap: f64,
    /// slmFoam: the largest particle displacement over this exchange, in cells (the
    /// coupling interval keeps it under 1/2 where it can, docs/coupling.md).
    pub max_displacement_cells: f64,
    /// Exchanges the coupling step was split into (adaptiveCoupling; 1: one exchange).
    pub exchanges: i64,
    /// Of those, the exchanges skipped while the coupling waited for particles
    /// (on-when(particles): no particle's sphere in the CFD domain).
    pub exchanges_skipped: i64,
}

/// Cell-steps clipped by kind, over the whole run, and the cell-steps they count against.
#[derive(Debug, Default, Clone, Copy, Serialize, PartialEq)]
pub struct ClippedCellSteps {
    pub sigma_floored: i64,
    pub marangoni_clipped: i64,
    pub temperature_clipped: i64,
    pub cell_steps: i64,
}

/// The run-control figures of the whole run (maxima over the steps; the counts are
/// cumulative in slmFoam, so the last step's).
#[derive(Debug, Default, Clone, Copy, Serialize, PartialEq)]
pub struct RunFigures {
    pub max_metal_speed: f64,
    pub peak_metal_temperature: f64,
    pub clipped_cell_steps: ClippedCellSteps,
    pub delta_t_floor_steps: i64,
    pub nan_cells: i64,
    pub max_particle_speed: f64,
    pub max_contact_overlap: f64,
    pub max_displacement_cells: f64,
}

impl RunFigures {
    pub fn of(steps: &[StepRecord]) -> RunFigures {
        let mut f = RunFigures::default();
        for s in steps {
            f.max_metal_speed = f.max_metal_speed.max(s.max_metal_speed);
            f.peak_metal_temperature = f.peak_metal_temperature.max(s.peak_metal_temperature);
            f.nan_cells = f.nan_cells.max(s.nan_cells);
            f.max_particle_speed = f.max_particle_speed.max(s.max_particle_speed);
            f.max_contact_overlap = f.max_contact_overlap.max(s.max_contact_overlap);
            f.max_displacement_cells = f.max_displacement_cells.max(s.max_displacement_cells);
        }
        if let Some(s) = steps.last() {
            f.clipped_cell_steps = ClippedCellSteps {
                sigma_floored: s.sigma_floored,
                marangoni_clipped: s.marangoni_clipped,
                temperature_clipped: s.temperature_clipped,
                cell_steps: s.cell_steps,
            };
            f.delta_t_floor_steps = s.delta_t_floor_steps;
        }
        f
    }
}

/// What summary.json says under `scene`: the figures of the scene from what the solvers
/// wrote (post::Scene; none when the run failed) and the run-control figures.
#[derive(Debug, Default, Serialize)]
pub struct SceneSummary {
    #[serde(flatten)]
    pub scene: Option<crate::post::Scene>,
    #[serde(flatten)]
    pub run: RunFigures,
}

/// Where and why the watchdog stopped the run (summary.json `watchdog`).
#[derive(Debug, Clone, Serialize)]
pub struct WatchdogReport {
    /// The field: "T", "U" or "p_rgh".
    pub field: String,
    /// "non-finite", "above maxTemperature" or "above maxSpeed".
    pub reason: String,
    /// The value found (null for a non-finite one).
    pub value: Option<f64>,
    pub rank: i32,
    /// Cell index on that rank.
    pub cell: i64,
    /// The cell's centre, m.
    pub x: [f64; 3],
    pub step: i64,
    /// Simulated time the CFD had reached, s.
    pub t: f64,
    pub nan_cells: i64,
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

#[derive(Debug, Clone, Serialize, Deserialize)]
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

#[derive(Debug, Clone, Serialize, Deserialize)]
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
    pub scene: Option<SceneSummary>,
    pub watchdog: Option<WatchdogReport>,
    /// Track metrics from the fields at the end (docs/track-metrics.md; `slm-couple report`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub track_metrics: Option<crate::metrics::TrackMetrics>,
    /// Ids of the particles deleted by melt events in this run, in order (the metrics'
    /// `melted` class: particles.csv's record of a step still holds that step's melted).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub melted_ids: Vec<i64>,
    /// The signal that stopped the run after the step under way ("SIGTERM", "SIGINT").
    pub interrupted: Option<String>,
    /// The run ended before endTime because the metal was solid (couplingProperties
    /// endWhenSolid, driver/src/solid_end.rs).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ended_solid: Option<crate::solid_end::EndedSolid>,
    /// Each time the run was continued from a checkpoint (`run --restart`), in order.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub continued: Vec<Continued>,
    pub steps: Vec<StepRecord>,
    pub error: Option<String>,
    /// The physics plan of the run (physics.auto, driver/src/plan) and the terms its
    /// triggers switched on.
    pub plan: Option<crate::plan::Plan>,
    /// The DEM contact stiffness check (Hertz estimate at contactSpeed) and the measured
    /// largest overlap (driver/src/dem_scene.rs, docs/dem.md).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dem_contact: Option<crate::dem_scene::ContactCheck>,
}

/// One continuation of a run from its checkpoint.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Continued {
    /// Coupling steps the checkpoint held; the continued part ran the steps from here.
    pub from_step: i64,
    pub t: f64,
    pub checkpoint: String,
    /// Wall time from the driver's start to the first continued coupling step (spawning,
    /// LIGGGHTS reading its restart, slmFoam reading the time directory), s.
    pub startup_seconds: f64,
}

/// The part of the summary a checkpoint's state.json gives back to a continued run (the
/// rest is redone at its end from all the steps).
#[derive(Debug, Default, Deserialize)]
#[serde(default)]
pub struct SavedSummary {
    pub steps: Vec<StepRecord>,
    pub first_exchange: Option<Exchange>,
    pub wall_seconds: f64,
    pub continued: Vec<Continued>,
    /// The plan's triggers fired before the checkpoint (carried over, not checked again).
    pub plan: Option<SavedPlan>,
}

/// The part of the plan a continued run takes from its checkpoint.
#[derive(Debug, Default, Deserialize)]
#[serde(default)]
pub struct SavedPlan {
    pub triggered: Vec<crate::plan::Triggered>,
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
