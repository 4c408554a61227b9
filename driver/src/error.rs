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
}

/// An error in a case, naming the file and the entry.
#[derive(Debug, Error)]
pub enum CaseError {
    #[error("case directory {0} does not exist")]
    NoCase(PathBuf),
    #[error("{path}: missing {what}")]
    Missing { path: PathBuf, what: String },
    #[error("{file}: entry '{entry}': {problem}")]
    Entry {
        file: PathBuf,
        entry: String,
        problem: String,
    },
    #[error("{file}: {message}")]
    File { file: PathBuf, message: String },
    #[error("{0}")]
    Results(String),
}

impl CaseError {
    pub fn entry(file: &std::path::Path, entry: &str, problem: impl Into<String>) -> Self {
        CaseError::Entry {
            file: file.to_path_buf(),
            entry: entry.to_string(),
            problem: problem.into(),
        }
    }
}

/// Anything that ends a command, with its exit code.
#[derive(Debug, Error)]
pub enum Failure {
    #[error("{0}")]
    Case(#[from] CaseError),
    #[error("{0}")]
    Environment(String),
    #[error("{0}")]
    Run(String),
    #[error("{0}")]
    Validation(String),
    #[error("{0}")]
    Io(#[from] std::io::Error),
}

impl Failure {
    pub fn code(&self) -> i32 {
        match self {
            Failure::Case(_) => exit::BAD_INPUT,
            Failure::Environment(_) => exit::ENVIRONMENT,
            Failure::Run(_) | Failure::Io(_) => exit::RUN_FAILED,
            Failure::Validation(_) => exit::VALIDATION_FAILED,
        }
    }
}
