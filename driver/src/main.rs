//! slm-couple: resolved semi-coupled CFD-DEM simulation of selective laser melting.
//! The driver: reads a case, spawns slmFoam (OpenFOAM) and slm-dem (LIGGGHTS) with
//! MPI_Comm_spawn, and runs the coupling loop between them.

mod case;
mod checkpoint;
mod children;
mod dem_scene;
mod doctor;
mod env;
mod error;
mod fields;
mod foamdict;
mod liggghts_script;
mod metrics;
mod pictures;
mod plan;
mod post;
mod powder;
mod preprocess;
mod resize;
mod results;
mod run;
mod solid_end;
mod solver;
mod study;
mod summary;
mod tracks;
mod verify;

use clap::{Parser, Subcommand};
use error::{exit, Failure};
use std::path::PathBuf;

#[derive(Parser)]
#[command(
    name = "slm-couple",
    version,
    about = "Resolved semi-coupled CFD-DEM simulation of selective laser melting (slmFoam + LIGGGHTS)",
    after_help = "Exit codes: 0 success; 1 a solver failed during the run; 2 bad input (case or command line), \
nothing spawned or changed; 3 a validation figure is outside its tolerance; 4 something the run needs is missing \
(see `slm-couple doctor`); 5 stopped by SIGTERM or SIGINT after the coupling step under way, its state written and a checkpoint in CASE/checkpoints/ \
(bench, validate, study and powder pass a SIGTERM on to the program they run and start nothing after it)."
)]
struct Cli {
    #[command(subcommand)]
    command: Cmd,
}

#[derive(Subcommand)]
enum Cmd {
    /// Run a case: check it, spawn slmFoam and slm-dem, couple them to endTime.
    ///
    /// Works as `slm-couple run CASE` and as `mpirun -np 1 slm-couple run CASE`; the driver
    /// is always one process, the solvers' ranks come from CFD/constant/couplingProperties
    /// (cfdProcs, demProcs) or the options below.
    Run(run::RunOptions),
    /// Show what is installed and built, and how to fix what is missing
    Doctor,
    /// Run validation cases; one line per figure, exit 3 if any fails
    Validate {
        /// Names (default: all); see --list
        names: Vec<String>,
        /// Reduced sizes, as used by the default test suite
        #[arg(long)]
        quick: bool,
        /// List the validations
        #[arg(long)]
        list: bool,
        /// Run one validation on other parameters (repeatable): the reference is recomputed
        /// and the case sized from them; see --params
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// List each key of the named validations (default: all that take parameters),
        /// its default and its unit
        #[arg(long)]
        params: bool,
    },
    /// Make a case's powder bed: run DEM/in.liggghts_init with slm-dem (rain, settle, cut
    /// to the layer, settle), write DEM/bed/, report packing fraction and size distribution
    Powder(powder::PowderOptions),
    /// Track metrics of a finished run (docs/track-metrics.md): print them, add them to
    /// summary.json (`track_metrics`, and `scene.melt_pool` again on the current measure),
    /// write CASE/report.md with pictures and costs
    Report(metrics::report::ReportOptions),
    /// Write a copy of a case at another cell size (the paper's 4 um): mesh, time-step
    /// limits, coupling interval, bed extent and decomposition scaled together; prints
    /// cells, memory and core-hours
    Resize(resize::ResizeOptions),
    /// (internal) one stand-in-driver session with slm-dem for the DEM validations
    #[command(hide = true)]
    DemProbe { kind: String, case: PathBuf, np: i32, n: Option<i64> },
    /// What accuracy costs: run a copy of the case for each combination of --vary values,
    /// tabulate the metrics against wall and core-seconds (study.json, study.md, study.png)
    Study(study::StudyOptions),
    /// Print which physical terms a case uses and why, from its own numbers (physics.auto,
    /// docs/physics-auto.md): one line per term `TERM on|off|on-when(trigger)  reason`, plus
    /// the estimated cells, steps and cost; nothing is run
    Plan {
        /// The case (a coupled case with CFD/, or a stand-alone slmFoam case)
        case: PathBuf,
        /// Also write CFD/constant/physicsPlan, what slmFoam reads with physics.auto yes
        /// (`slm-couple run` writes it itself)
        #[arg(long)]
        write: bool,
    },
    /// Run benchmarks; one line per figure
    Bench {
        /// Names (default: all); see --list
        names: Vec<String>,
        /// List the benchmarks
        #[arg(long)]
        list: bool,
    },
}

fn main() {
    let cli = Cli::parse();
    if matches!(cli.command, Cmd::Validate { .. } | Cmd::Study(_) | Cmd::Bench { .. } | Cmd::Powder(_)) {
        children::forward_stop_signals();
    }
    let code = match cli.command {
        Cmd::Run(opts) => match run::run(&opts) {
            Ok(s) if s.interrupted.is_some() => exit::INTERRUPTED,
            r => report(r.map(|_| ())),
        },
        Cmd::Doctor => {
            if doctor::doctor(&env::Environment::discover()) {
                exit::OK
            } else {
                exit::ENVIRONMENT
            }
        }
        Cmd::Validate { names, quick, list, set, params } => {
            if list {
                verify::validations::list();
                exit::OK
            } else if params {
                report(verify::validations::params(&names))
            } else {
                report(verify::validations::run(&names, quick, &set))
            }
        }
        Cmd::Plan { case, write } => report(plan::plan_command(&case, write)),
        Cmd::Powder(o) => report(powder::powder(&o).map(|_| ())),
        Cmd::Study(o) => report(study::study(&o)),
        Cmd::Report(o) => report(metrics::report::report(&o)),
        Cmd::Resize(o) => report(resize::resize(&o)),
        Cmd::DemProbe { kind, case, np, n } => verify::validations::dem::probe_main(&kind, &case, np, n),
        Cmd::Bench { names, list } => {
            if list {
                verify::benches::list();
                exit::OK
            } else {
                report(verify::benches::run(&names))
            }
        }
    };
    std::process::exit(code);
}

fn report(r: Result<(), Failure>) -> i32 {
    match r {
        Ok(()) => exit::OK,
        Err(e) => {
            eprintln!("slm-couple: error: {e}");
            e.code()
        }
    }
}
