//! A textual value that could not be read (a name, a grid, a variation, a shard).

use thiserror::Error;

/// A name or a textual value that could not be read: an unknown output, metric or linkage
/// reading, a malformed variation `FIELD=FROM:TO:COUNT`.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[error("{message}")]
pub struct ParseError {
    /// What was being read, e.g. `output`, `metric`, `variation`.
    pub what: &'static str,
    /// The text as given.
    pub input: String,
    /// The message: what is wrong and what is accepted.
    message: String,
}

impl ParseError {
    /// A parse error of `input` read as `what`, with its full message.
    pub fn new(what: &'static str, input: &str, message: impl Into<String>) -> Self {
        ParseError { what, input: input.to_string(), message: message.into() }
    }
}
