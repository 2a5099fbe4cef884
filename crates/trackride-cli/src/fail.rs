//! Errors of the command-line interface and their exit codes.

use std::fmt;
use trackride::modal::ModalError;
use trackride::model::ModelError;
use trackride::vehicle::VehicleError;

/// A failure to report: `BadInput` exits with 2, `Failure` with 1.
#[derive(Debug)]
pub enum CliError {
    /// The user's input is wrong (file, name, option value).
    BadInput(String),
    /// Something else went wrong (computation, writing output).
    Failure(String),
}

impl CliError {
    /// Process exit code for this error.
    pub fn exit_code(&self) -> i32 {
        match self {
            CliError::BadInput(_) => 2,
            CliError::Failure(_) => 1,
        }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CliError::BadInput(m) | CliError::Failure(m) => f.write_str(m),
        }
    }
}

impl From<VehicleError> for CliError {
    fn from(e: VehicleError) -> Self {
        CliError::BadInput(e.to_string())
    }
}

impl From<ModelError> for CliError {
    fn from(e: ModelError) -> Self {
        CliError::BadInput(e.to_string())
    }
}

impl From<trackride::transient::TransientError> for CliError {
    /// A failed solve (diverged, or stopped by the run limits: a stiff element, a collapsed
    /// step, the wall clock) exits with 1; a refused option with 2.
    fn from(e: trackride::transient::TransientError) -> Self {
        if e.is_failed_solve() { CliError::Failure(e.to_string()) } else { CliError::BadInput(e.to_string()) }
    }
}

impl From<trackride::frequency::SolveError> for CliError {
    /// A frequency response that cannot be solved is a failed solve (exit 1); one whose matrix
    /// is not finite comes from a value beyond the floating-point range: bad input (exit 2).
    fn from(e: trackride::frequency::SolveError) -> Self {
        match e.cause {
            trackride::frequency::SolveCause::NonFinite => CliError::BadInput(e.to_string()),
            trackride::frequency::SolveCause::Singular => CliError::Failure(e.to_string()),
        }
    }
}

impl From<trackride::random_response::RandomError> for CliError {
    /// A frequency response that cannot be solved is a failed solve (exit 1); an impossible
    /// option, speed or spectrum bad input (exit 2).
    fn from(e: trackride::random_response::RandomError) -> Self {
        match e {
            trackride::random_response::RandomError::Solve(s) => s.into(),
            _ => CliError::BadInput(e.to_string()),
        }
    }
}

impl From<trackride::ride::quality::QualityError> for CliError {
    /// As the random response's errors; a non-finite result or a failed time-domain run is a
    /// failed solve (exit 1), an impossible terrain or band bad input (exit 2).
    fn from(e: trackride::ride::quality::QualityError) -> Self {
        use trackride::ride::quality::QualityError as Q;
        match e {
            Q::Random(r) => r.into(),
            Q::Simulation(t) => t.into(),
            Q::Ride(_) | Q::Terrain(_) => CliError::BadInput(e.to_string()),
            Q::Transient(_) | Q::NonFinite { .. } => CliError::Failure(e.to_string()),
        }
    }
}

impl From<ModalError> for CliError {
    /// A non-finite matrix (a value beyond the floating-point range) is bad input, exit 2; any
    /// other failure of the analysis (ill-conditioned, not converged) a failed solve, exit 1.
    fn from(e: ModalError) -> Self {
        match e {
            ModalError::NonFinite { .. } => CliError::BadInput(format!("modal analysis refused: {e}")),
            _ => CliError::Failure(format!("modal analysis failed: {e}")),
        }
    }
}

/// Bad input (exit 2) with message `m`.
pub fn bad(m: impl Into<String>) -> CliError {
    CliError::BadInput(m.into())
}

/// Result of a command.
pub type CliResult = Result<(), CliError>;

impl From<trackride::ParseError> for CliError {
    /// An unknown name or malformed value: bad input, exit 2.
    fn from(e: trackride::ParseError) -> Self {
        CliError::BadInput(e.to_string())
    }
}

impl From<trackride::model::OutputError> for CliError {
    /// An output the model does not have: bad input, exit 2.
    fn from(e: trackride::model::OutputError) -> Self {
        CliError::BadInput(e.to_string())
    }
}

impl From<trackride::study::StudyError> for CliError {
    /// An impossible study is bad input (exit 2); a case whose metric came out non-finite or
    /// whose run lacks a record, a failure (exit 1).
    fn from(e: trackride::study::StudyError) -> Self {
        use trackride::study::StudyError as S;
        match e {
            S::NotFinite { .. } | S::MissingRecord { .. } | S::Describe { .. } => CliError::Failure(e.to_string()),
            _ => CliError::BadInput(e.to_string()),
        }
    }
}

impl From<trackride::Error> for CliError {
    /// Each module's error keeps its own mapping to an exit code; descriptions, names, files,
    /// terrains and options a user gave are bad input (exit 2).
    fn from(e: trackride::Error) -> Self {
        use trackride::Error as E;
        match e {
            E::Model(e) => e.into(),
            E::Modal(e) => e.into(),
            E::Solve(e) => e.into(),
            E::Transient(e) => e.into(),
            E::Random(e) => e.into(),
            E::Quality(e) => e.into(),
            E::Study(e) => e.into(),
            E::Results(e) => e.into(),
            other => CliError::BadInput(other.to_string()),
        }
    }
}

impl From<trackride_report::Error> for CliError {
    /// An output that may not be written is bad input (exit 2); a failed write or rendering a
    /// failure (exit 1); a failed computation keeps its own mapping.
    fn from(e: trackride_report::Error) -> Self {
        use trackride_report::Error as R;
        match e {
            R::Refused(m) => CliError::BadInput(m),
            R::Trackride(e) => e.into(),
            other => CliError::Failure(other.to_string()),
        }
    }
}

impl From<trackride::study::results::ResultsError> for CliError {
    /// As the report crate maps it (a file that is not a sweep result is bad input).
    fn from(e: trackride::study::results::ResultsError) -> Self {
        trackride_report::Error::from(e).into()
    }
}
