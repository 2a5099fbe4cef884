//! The errors of the comparisons with the thesis.

/// Why a comparison with the thesis could not be made: a reference table that does not read
/// (the tables are embedded, so this is a defect of the data files), or a case that could not
/// be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ThesisError {
    /// A reference table has no such column.
    #[error("{file}: no column `{column}`")]
    MissingColumn {
        /// File name in `tests/data/`.
        file: &'static str,
        /// The column asked for.
        column: String,
    },
    /// A cell that must be a number is not.
    #[error("{file}: column `{column}`: `{value}` is not a number")]
    NotANumber {
        /// File name in `tests/data/`.
        file: &'static str,
        /// The column.
        column: String,
        /// The cell.
        value: String,
    },
    /// A cell that names something (a model, a mode index) names nothing trackride knows.
    #[error("{file}: bad {column} `{value}`")]
    BadCell {
        /// File name in `tests/data/`.
        file: &'static str,
        /// The column.
        column: String,
        /// The cell.
        value: String,
    },
    /// A case of a comparison computed, but without a value it needs.
    #[error("{case}: {what}")]
    Missing {
        /// The case.
        case: String,
        /// What is missing.
        what: &'static str,
    },
    /// A case of a comparison failed to compute (vehicle, model, solve, integration).
    #[error("{case}: {cause}")]
    Computation {
        /// The case, e.g. `m113a1 Model IV`.
        case: String,
        /// The library's error.
        cause: Box<crate::Error>,
    },
}

/// Turns a library error into the failure of computing a case of a comparison.
pub(crate) trait Computing<T> {
    /// The error, if any, as the failure of computing `case`.
    fn computing(self, case: &str) -> Result<T, ThesisError>;
}

impl<T, E> Computing<T> for Result<T, E>
where
    E: Into<crate::Error>,
{
    fn computing(self, case: &str) -> Result<T, ThesisError> {
        self.map_err(|e| ThesisError::Computation { case: case.to_string(), cause: Box::new(e.into()) })
    }
}
