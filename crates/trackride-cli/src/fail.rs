//! Errors of the command-line interface and their exit codes.

use std::fmt;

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

/// A library error of a module: bad input (exit 2) or a failed computation (exit 1) as
/// [`trackride::Error::is_bad_input`] classifies it.
macro_rules! through_library_error {
    ($($module_error:ty),* $(,)?) => {
        $(impl From<$module_error> for CliError {
            fn from(e: $module_error) -> Self {
                trackride::Error::from(e).into()
            }
        })*
    };
}

through_library_error!(
    trackride::vehicle::VehicleError,
    trackride::model::ModelError,
    trackride::transient::TransientError,
    trackride::frequency::SolveError,
    trackride::random_response::RandomError,
    trackride::ride::quality::QualityError,
    trackride::monte_carlo::MonteCarloError,
    trackride::modal::ModalError,
    trackride::ParseError,
    trackride::model::OutputError,
    trackride::study::StudyError,
);

impl From<trackride::Error> for CliError {
    /// Bad input exits with 2, a failed computation with 1 ([`trackride::Error::is_bad_input`]);
    /// a modal analysis says whether it was refused or failed; a sweep result file is mapped as
    /// the report crate maps it (naming the build with Parquet support).
    fn from(e: trackride::Error) -> Self {
        let bad = e.is_bad_input();
        let message = match e {
            trackride::Error::Modal(m) if bad => format!("modal analysis refused: {m}"),
            trackride::Error::Modal(m) => format!("modal analysis failed: {m}"),
            trackride::Error::Results(r) => return trackride_report::Error::from(r).into(),
            // A failed time-domain run of `monte-carlo` says what failed, as `transient` does.
            trackride::Error::MonteCarlo(trackride::monte_carlo::MonteCarloError::Simulation(t)) => t.to_string(),
            e => e.to_string(),
        };
        if bad { CliError::BadInput(message) } else { CliError::Failure(message) }
    }
}

/// Bad input (exit 2) with message `m`.
pub fn bad(m: impl Into<String>) -> CliError {
    CliError::BadInput(m.into())
}

/// Result of a command.
pub type CliResult = Result<(), CliError>;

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
