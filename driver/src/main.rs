//! slm-couple: resolved semi-coupled CFD-DEM simulation of selective laser melting.
//! The driver: reads a case, spawns slmFoam (OpenFOAM) and slm-dem (LIGGGHTS) with
//! MPI_Comm_spawn, and runs the coupling loop between them.

mod case;
mod checkpoint;
mod doctor;
mod env;
mod error;
mod fields;
mod foamdict;
mod liggghts_script;
mod metrics;
mod powder;
mod pictures;
mod post;
mod preprocess;
mod resize;
mod results;
mod run;
mod solver;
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
(see `slm-couple doctor`); 5 stopped by SIGTERM or SIGINT after the coupling step under way, its state written and a checkpoint in CASE/checkpoints/."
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
    },
    /// Make a case's powder bed: run DEM/in.liggghts_init with slm-dem (rain, settle, cut
    /// to the layer, settle), write DEM/bed/, report packing fraction and size distribution
    Powder(powder::PowderOptions),
    /// Track metrics of a finished run (docs/track-metrics.md): print them, add them to
    /// summary.json (`track_metrics`), write CASE/report.md with pictures and costs
    Report(metrics::report::ReportOptions),
    /// Write a copy of a case at another cell size (the paper's 4 um): mesh, time-step
    /// limits, coupling interval, bed extent and decomposition scaled together; prints
    /// cells, memory and core-hours
    Resize(resize::ResizeOptions),
    /// (internal) one stand-in-driver session with slm-dem for the DEM validations
    #[command(hide = true)]
    DemProbe { kind: String, case: PathBuf, np: i32, n: Option<i64> },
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
        Cmd::Validate { names, quick, list } => {
            if list {
                verify::validations::list();
                exit::OK
            } else {
                report(verify::validations::run(&names, quick))
            }
        }
        Cmd::Powder(o) => report(powder::powder(&o).map(|_| ())),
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
