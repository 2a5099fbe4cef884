//! The crate's one error type, [`Error`](enum@Error), and the error of textual values, [`ParseError`].
//!
//! Every module has its own typed error with the data of what went wrong (field, value,
//! reason); [`Error`] holds any of them, so a program that calls several analyses can use one
//! `Result<_, trackride::Error>` and `?`. Its messages are the module errors' own.

pub use crate::parse::ParseError;
use thiserror::Error;

/// Any error of trackride. Each variant wraps the error of one module, whose message it shows
/// unchanged; match on the variant (and then on the module error's own variants) for its data.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum Error {
    /// A textual value could not be read.
    #[error(transparent)]
    Parse(#[from] ParseError),
    /// A vehicle description is unreadable or impossible.
    #[error(transparent)]
    Vehicle(#[from] crate::vehicle::VehicleError),
    /// An override could not be applied.
    #[error(transparent)]
    Override(#[from] crate::vehicle::OverrideError),
    /// A vehicle could not be loaded by name or path with overrides.
    #[error(transparent)]
    Load(#[from] crate::vehicle::LoadError),
    /// A speed outside the range the analyses take.
    #[error(transparent)]
    Speed(#[from] crate::speed::SpeedError),
    /// An input pattern (`in-phase`, `wheel:K`, `moving`) could not be read.
    #[error(transparent)]
    Input(#[from] crate::frequency::request::InputParseError),
    /// Impossible options of the local equivalent linearization.
    #[error(transparent)]
    Linearization(#[from] crate::frequency::linearize::LinearizationError),
    /// A frequency-response request is impossible or failed.
    #[error(transparent)]
    FrequencyRequest(#[from] crate::frequency::request::FrequencyRequestError),
    /// A random-terrain (ride-quality) request is impossible or failed.
    #[error(transparent)]
    RandomRequest(#[from] crate::ride::request::RandomRequestError),
    /// A transient request is impossible or failed.
    #[error(transparent)]
    TransientRequest(#[from] crate::transient::request::TransientRequestError),
    /// A harmonic (steady-state) request is impossible or failed.
    #[error(transparent)]
    HarmonicRequest(#[from] crate::transient::request::HarmonicRequestError),
    /// The model could not be built (static equilibrium, unknown model).
    #[error(transparent)]
    Model(#[from] crate::model::ModelError),
    /// The model has no such output.
    #[error(transparent)]
    Output(#[from] crate::model::OutputError),
    /// The eigen-analysis failed.
    #[error(transparent)]
    Modal(#[from] crate::modal::ModalError),
    /// A frequency-domain solve failed.
    #[error(transparent)]
    Solve(#[from] crate::frequency::SolveError),
    /// A frequency grid cannot be formed.
    #[error(transparent)]
    Grid(#[from] crate::frequency::GridError),
    /// A time-domain simulation could not run or finish.
    #[error(transparent)]
    Transient(#[from] crate::transient::TransientError),
    /// A random-terrain response could not be computed.
    #[error(transparent)]
    Random(#[from] crate::random_response::RandomError),
    /// A ride-quality evaluation failed.
    #[error(transparent)]
    Quality(#[from] crate::ride::quality::QualityError),
    /// A Monte Carlo check of the random-terrain chain could not be completed.
    #[error(transparent)]
    MonteCarlo(#[from] crate::monte_carlo::MonteCarloError),
    /// A ride-quality quantity (spectrum, band, filter) is invalid.
    #[error(transparent)]
    Ride(#[from] crate::ride::RideError),
    /// A signal (time history) is invalid.
    #[error(transparent)]
    Signal(#[from] crate::signal::SignalError),
    /// A terrain profile is invalid.
    #[error(transparent)]
    Profile(#[from] crate::terrain::ProfileError),
    /// A terrain spectrum is unknown or invalid.
    #[error(transparent)]
    Spectrum(#[from] crate::terrain::spectrum::SpectrumError),
    /// A terrain profile could not be synthesized.
    #[error(transparent)]
    Synthesis(#[from] crate::terrain::synthesis::SynthesisError),
    /// A file could not be read.
    #[error(transparent)]
    Read(#[from] crate::io::ReadError),
    /// A comparison with the thesis's published tables could not be computed.
    #[error(transparent)]
    Thesis(#[from] crate::thesis::ThesisError),
    /// A sweep result file is unreadable, damaged or was changed after trackride wrote it.
    #[error(transparent)]
    Results(#[from] crate::study::results::ResultsError),
    /// A sweep or study is impossible, or one of its cases failed for a reason of its own.
    #[error(transparent)]
    Study(#[from] crate::study::StudyError),
}

impl Error {
    /// Whether the error is the caller's input: a description, name, file, option or value the
    /// analysis refuses (the CLI exits with 2), not a
    /// computation that failed: a frequency that cannot be solved, an integration that diverged
    /// or stalled, a non-finite result, a result that cannot be encoded (exit 1). A value so
    /// large that a matrix or a response leaves the floating-point range is bad input.
    pub fn is_bad_input(&self) -> bool {
        use crate::ride::request::RandomRequestError as R;
        use crate::study::StudyError as S;
        use crate::transient::request::{HarmonicRequestError as H, TransientRequestError as T};
        match self {
            Error::Solve(e) => solve_is_bad_input(e),
            Error::Modal(e) => {
                matches!(e, crate::modal::ModalError::NonFinite { .. } | crate::modal::ModalError::Overflow { .. })
            }
            Error::Transient(e) => !e.is_failed_solve(),
            Error::Random(e) => random_is_bad_input(e),
            Error::Quality(e) => quality_is_bad_input(e),
            Error::MonteCarlo(e) => match e {
                crate::monte_carlo::MonteCarloError::Quality(q) => quality_is_bad_input(q),
                crate::monte_carlo::MonteCarloError::Simulation(t) => !t.is_failed_solve(),
                crate::monte_carlo::MonteCarloError::Record(_) => false,
            },
            Error::Study(e) => !matches!(e, S::NotFinite { .. } | S::MissingRecord { .. } | S::Describe { .. }),
            Error::Results(e) => !matches!(e, crate::study::results::ResultsError::Encode { .. }),
            Error::FrequencyRequest(e) | Error::HarmonicRequest(H::Frequencies(e)) => frequency_is_bad_input(e),
            Error::RandomRequest(e) => match e {
                R::Random(r) => random_is_bad_input(r),
                R::Quality(q) => quality_is_bad_input(q),
                R::Output(_) | R::NonFiniteSpectrum { .. } => false,
                _ => true,
            },
            Error::TransientRequest(T::Transient(t)) | Error::HarmonicRequest(H::Transient(t)) => !t.is_failed_solve(),
            // The thesis's comparison takes no input: a damaged embedded table or a failed case.
            Error::Thesis(crate::thesis::ThesisError::Computation { cause, .. }) => cause.is_bad_input(),
            Error::Thesis(_) => false,
            _ => true,
        }
    }
}

/// A frequency response that could not be solved or came out non-finite is a failed
/// computation; a refused option bad input.
fn frequency_is_bad_input(e: &crate::frequency::request::FrequencyRequestError) -> bool {
    use crate::frequency::request::FrequencyRequestError as F;
    match e {
        F::Solve(s) => solve_is_bad_input(s),
        F::NonFiniteResponse { .. } => false,
        _ => true,
    }
}

/// A singular frequency response is a failed solve; a non-finite matrix comes from a value
/// beyond the floating-point range, and an input that does not fit the solve (pattern,
/// spectrum, bin width, amplitude) is the caller's: bad input.
fn solve_is_bad_input(e: &crate::frequency::SolveError) -> bool {
    use crate::frequency::SolveCause as C;
    match e.cause {
        C::Singular => false,
        C::NonFinite
        | C::InputLength { .. }
        | C::SpectrumLength { .. }
        | C::SpectrumValue
        | C::BinWidth
        | C::Amplitude => true,
    }
}

fn random_is_bad_input(e: &crate::random_response::RandomError) -> bool {
    match e {
        crate::random_response::RandomError::Solve(s) => solve_is_bad_input(s),
        _ => true,
    }
}

/// A non-finite result or a failed time-domain run is a failed solve; an impossible terrain or
/// band bad input.
fn quality_is_bad_input(e: &crate::ride::quality::QualityError) -> bool {
    use crate::ride::quality::QualityError as Q;
    match e {
        Q::Random(r) => random_is_bad_input(r),
        Q::Ride(_) | Q::Terrain(_) => true,
        Q::NonFinite { .. } => false,
    }
}

/// `Result` with the crate's [`Error`](enum@Error).
pub type Result<T, E = Error> = std::result::Result<T, E>;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frequency::request::FrequencyRequestError;
    use crate::frequency::{SolveCause, SolveError};
    use crate::transient::TransientError;

    /// Refused values are bad input; failed computations are not, however deeply wrapped.
    #[test]
    fn bad_input_and_failed_computations_are_told_apart() {
        let singular = SolveError { frequency_hz: 2.0, cause: SolveCause::Singular };
        let overflow = SolveError { frequency_hz: 2.0, cause: SolveCause::NonFinite };
        assert!(!Error::from(singular).is_bad_input());
        assert!(Error::from(overflow).is_bad_input());
        assert!(!Error::from(FrequencyRequestError::Solve(singular)).is_bad_input());
        assert!(!Error::from(TransientError::Diverged { time: 1.0 }).is_bad_input());
        let stalled =
            crate::transient::request::HarmonicRequestError::Transient(TransientError::Diverged { time: 1.0 });
        assert!(!Error::from(stalled).is_bad_input());
        // The linearized side of a linearization check failing is a failed solve too.
        let check =
            crate::transient::request::HarmonicRequestError::Frequencies(FrequencyRequestError::Solve(singular));
        assert!(!Error::from(check).is_bad_input());
        let nan = crate::study::StudyError::NotFinite { metric: "total_w".into(), value: f64::NAN };
        assert!(!Error::from(nan).is_bad_input());
        assert!(Error::from(ParseError::new("grid", "1:x", "not a grid")).is_bad_input());
        assert!(Error::from(crate::vehicle::Vehicle::load("no-such-vehicle").unwrap_err()).is_bad_input());
    }
}
