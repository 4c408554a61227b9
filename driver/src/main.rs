//! slm-couple: resolved semi-coupled CFD-DEM simulation of selective laser melting.
//! The driver: reads a case, spawns slmFoam (OpenFOAM) and slm-dem (LIGGGHTS) with
//! MPI_Comm_spawn, and runs the coupling loop between them.

mod case;
mod doctor;
mod env;
mod error;
mod fields;
mod foamdict;
mod liggghts_script;
mod powder;
mod pictures;
mod post;
mod preprocess;
mod results;
mod run;
mod solver;
mod summary;
mod tracks;
mod verify;

use clap::{Parser, Subcommand};
use error::{exit, Failure};
use std::path::PathBuf;
use std::time::Duration;

#[derive(Parser)]
#[command(
    name = "slm-couple",
    version,
    about = "Resolved semi-coupled CFD-DEM simulation of selective laser melting (slmFoam + LIGGGHTS)",
    after_help = "Exit codes: 0 success; 1 a solver failed during the run; 2 bad input (case or command line), \
nothing spawned or changed; 3 a validation figure is outside its tolerance; 4 something the run needs is missing \
(see `slm-couple doctor`)."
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
    Run {
        /// Case directory with CFD/ and DEM/
        case: PathBuf,
        /// slmFoam ranks (overrides cfdProcs)
        #[arg(long)]
        cfd_procs: Option<i64>,
        /// slm-dem ranks (overrides demProcs)
        #[arg(long)]
        dem_procs: Option<i64>,
        /// Replace the results of an earlier slm-couple run of this case
        #[arg(long)]
        overwrite: bool,
        /// No progress lines
        #[arg(long, short)]
        quiet: bool,
        /// Open MPI mapping of the spawned ranks (MPI_Comm_spawn info map_by); the default
        /// lets the solvers share cores with the waiting driver
        #[arg(long, default_value = "slot:OVERSUBSCRIBE")]
        map_by: String,
        /// Hostfile for the spawned ranks (MPI_Comm_spawn info hostfile)
        #[arg(long)]
        hostfile: Option<PathBuf>,
        /// End the run if a solver sends nothing for this many seconds (0: no limit;
        /// processes on this host are watched regardless)
        #[arg(long, default_value_t = 0.0)]
        stall_timeout: f64,
        /// Seconds to wait for a solver's first message
        #[arg(long, default_value_t = 120.0)]
        startup_timeout: f64,
    },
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
    Powder {
        /// Case directory with DEM/in.liggghts_init
        case: PathBuf,
        /// Layer thickness, m (default: the script's `variable layer index ...`)
        #[arg(long)]
        layer: Option<f64>,
        /// slm-dem ranks (mpirun -np N)
        #[arg(long, default_value_t = 1)]
        procs: i64,
        /// Insertion seed (a prime)
        #[arg(long)]
        seed: Option<i64>,
        /// More script variables, NAME=VALUE (passed as `slm-dem --var NAME VALUE`)
        #[arg(long = "var", value_name = "NAME=VALUE")]
        vars: Vec<String>,
        /// The script in DEM/
        #[arg(long, default_value = "in.liggghts_init")]
        script: String,
        /// Replace a bed an earlier `slm-couple powder` wrote
        #[arg(long)]
        overwrite: bool,
        #[arg(long, short)]
        quiet: bool,
    },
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
        Cmd::Run {
            case,
            cfd_procs,
            dem_procs,
            overwrite,
            quiet,
            map_by,
            hostfile,
            stall_timeout,
            startup_timeout,
        } => {
            let opts = run::RunOptions {
                case,
                overrides: case::Overrides { cfd_procs, dem_procs },
                overwrite,
                quiet,
                map_by: (!map_by.is_empty()).then_some(map_by),
                hostfile,
                stall_timeout: Duration::from_secs_f64(stall_timeout.max(0.0)),
                startup_timeout: Duration::from_secs_f64(startup_timeout.max(0.0)),
            };
            report(run::run(&opts).map(|_| ()))
        }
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
        Cmd::Powder { case, layer, procs, seed, vars, script, overwrite, quiet } => {
            let vars = vars
                .iter()
                .map(|v| v.split_once('=').map(|(a, b)| (a.to_string(), b.to_string())))
                .collect::<Option<Vec<_>>>();
            match vars {
                None => report(Err(Failure::Case(error::CaseError::Results("--var wants NAME=VALUE".into())))),
                Some(vars) => {
                    let o = powder::PowderOptions { case, layer, procs, seed, vars, script, overwrite, quiet };
                    report(powder::powder(&o).map(|_| ()))
                }
            }
        }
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
