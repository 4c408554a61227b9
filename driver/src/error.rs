//! Typed errors with exit codes that mean something.

use std::path::PathBuf;
use thiserror::Error;

/// Exit codes of `slm-couple` (also in `--help` and the README).
pub mod exit {
    pub const OK: i32 = 0;
    /// A solver died or reported an error during the run.
    pub const RUN_FAILED: i32 = 1;
    /// The case (or the command line) is wrong; nothing was spawned or changed.
    pub const BAD_INPUT: i32 = 2;
    /// A validation figure is outside its tolerance.
    pub const VALIDATION_FAILED: i32 = 3;
    /// A program or library the run needs is missing (see `slm-couple doctor`).
    pub const ENVIRONMENT: i32 = 4;
    /// SIGTERM or SIGINT: the run stopped cleanly after the coupling step under way (for
    /// bench, validate, study and powder: the child under way got the SIGTERM and stopped so).
    pub const INTERRUPTED: i32 = 5;
}

/// An error in a case, naming the file and the entry.
#[derive(Debug, Error)]
pub enum CaseError {
    #[error("case directory {0} does not exist")]
    NoCase(PathBuf),
    #[error("{path}: missing {what}")]
    Missing { path: PathBuf, what: String },
    #[error("{file}: entry '{entry}': {problem}")]
    Entry { file: PathBuf, entry: String, problem: String },
    #[error("{file}: {message}")]
    File { file: PathBuf, message: String },
    #[error("{0}")]
    Results(String),
}

impl CaseError {
    pub fn entry(file: &std::path::Path, entry: &str, problem: impl Into<String>) -> Self {
        CaseError::Entry { file: file.to_path_buf(), entry: entry.to_string(), problem: problem.into() }
    }
}

/// Anything that ends a command, with its exit code. Each variant names what failed: the
/// program (and rank), the file (and entry), the validation and metric.
#[derive(Debug, Error)]
pub enum Failure {
    /// The case or the command line is wrong; nothing was spawned or changed.
    #[error("{0}")]
    Case(#[from] CaseError),
    /// A name on the command line that is not one of the list (a validation, a benchmark).
    #[error("unknown {what} '{name}'; `slm-couple {command} --list` names them")]
    Unknown { what: &'static str, name: String, command: &'static str },
    /// Something the run needs is not installed or not built.
    #[error("{0}")]
    Environment(String),
    /// A program could not be started (MPI_Comm_spawn, a child process).
    #[error("cannot start {program}: {message}")]
    Spawn { program: String, message: String },
    /// A solver of a coupled run reported an error, died or went silent; the message has its
    /// log and last lines.
    #[error("{message}")]
    Solver { program: String, rank: Option<usize>, message: String },
    /// A solver sent what the protocol does not allow at that point.
    #[error("{program}: protocol error: {message}")]
    Protocol { program: String, message: String },
    /// A program run to its end exited with a failure (an OpenFOAM utility, slmFoam or
    /// slm-dem stand-alone, a child slm-couple); `output` is its log's tail or its stderr.
    #[error("{program} in {} failed ({status}):\n{output}", dir.display())]
    Program { program: String, dir: PathBuf, status: String, output: String },
    /// A dictionary entry could not be set or read.
    #[error("{}: entry '{entry}': {message}", file.display())]
    Entry { file: PathBuf, entry: String, message: String },
    /// A field file (a time folder's T, U, alpha.metal ...) is missing or not what was expected.
    #[error("{}: {message}", file.display())]
    Field { file: PathBuf, message: String },
    /// A log or result file (log.slmFoam, summary.json, particles.csv, bed.data ...) lacks
    /// what is read from it.
    #[error("{}: {message}", file.display())]
    Output { file: PathBuf, message: String },
    /// A validation or benchmark cannot compute its figure (too few samples, a bad setting).
    #[error("{name}: {message}")]
    Check { name: String, message: String },
    /// A validation's run does not show what its figure needs (exit 3, as a figure outside
    /// its tolerance).
    #[error("{name} {metric}: {message}")]
    Validation { name: String, metric: String, message: String },
    /// Figures (validation, metric) outside their tolerance.
    #[error("outside tolerance: {}", figures.iter().map(|(n, m)| format!("{n} {m}")).collect::<Vec<_>>().join(", "))]
    OutsideTolerance { figures: Vec<(String, String)> },
    /// SIGTERM or SIGINT while a command ran its children (bench, validate, study, powder): the
    /// child under way got the SIGTERM too and ended; nothing after it was started.
    #[error("stopped by {signal} while {what} ran: the signal was passed on to it; nothing after it was started")]
    Interrupted { signal: String, what: String },
    #[error("{0}")]
    Io(#[from] std::io::Error),
}

impl Failure {
    pub fn code(&self) -> i32 {
        match self {
            Failure::Case(_) | Failure::Unknown { .. } => exit::BAD_INPUT,
            Failure::Environment(_) => exit::ENVIRONMENT,
            Failure::Validation { .. } | Failure::OutsideTolerance { .. } => exit::VALIDATION_FAILED,
            Failure::Interrupted { .. } => exit::INTERRUPTED,
            Failure::Spawn { .. }
            | Failure::Solver { .. }
            | Failure::Protocol { .. }
            | Failure::Program { .. }
            | Failure::Entry { .. }
            | Failure::Field { .. }
            | Failure::Output { .. }
            | Failure::Check { .. }
            | Failure::Io(_) => exit::RUN_FAILED,
        }
    }

    pub fn field(file: &std::path::Path, message: impl Into<String>) -> Self {
        Failure::Field { file: file.to_path_buf(), message: message.into() }
    }

    pub fn output(file: &std::path::Path, message: impl Into<String>) -> Self {
        Failure::Output { file: file.to_path_buf(), message: message.into() }
    }

    pub fn check(name: &str, message: impl Into<String>) -> Self {
        Failure::Check { name: name.to_string(), message: message.into() }
    }

    /// A program that exited with `status`; `output` is what it printed (its tail).
    pub fn program(program: impl Into<String>, dir: &std::path::Path, status: impl std::fmt::Display, output: impl Into<String>) -> Self {
        Failure::Program { program: program.into(), dir: dir.to_path_buf(), status: status.to_string(), output: output.into() }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exit_codes_follow_the_readme_table() {
        let p = PathBuf::from("x");
        assert_eq!(Failure::Case(CaseError::NoCase(p.clone())).code(), 2);
        assert_eq!(Failure::Unknown { what: "validation", name: "x".into(), command: "validate" }.code(), 2);
        assert_eq!(Failure::Environment("x".into()).code(), 4);
        assert_eq!(Failure::Solver { program: "slmFoam".into(), rank: Some(1), message: "died".into() }.code(), 1);
        assert_eq!(Failure::program("blockMesh", &p, "exit status: 1", "").code(), 1);
        assert_eq!(Failure::field(&p, "short").code(), 1);
        assert_eq!(Failure::OutsideTolerance { figures: vec![("a".into(), "b".into())] }.code(), 3);
        assert_eq!(Failure::Validation { name: "a".into(), metric: "b".into(), message: "c".into() }.code(), 3);
        assert_eq!(Failure::Interrupted { signal: "SIGTERM".into(), what: "slm-couple".into() }.code(), 5);
    }

    #[test]
    fn messages_name_the_file_and_the_entry() {
        let e = Failure::Entry { file: PathBuf::from("case/system/controlDict"), entry: "endTime".into(), message: "foamDictionary failed".into() };
        assert_eq!(e.to_string(), "case/system/controlDict: entry 'endTime': foamDictionary failed");
        let t = Failure::OutsideTolerance { figures: vec![("energy".into(), "ledger".into()), ("stefan".into(), "front".into())] };
        assert_eq!(t.to_string(), "outside tolerance: energy ledger, stefan front");
    }
}
