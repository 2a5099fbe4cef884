//! Numbers in messages: every error and warning prints a value with at most 6 significant
//! digits (`1e308`, `0.7237`, `1.23457e6`), never hundreds of digits or a round-off tail.

/// `x` with at most 6 significant digits and no trailing zeros, like C's `%g` (`1e20`,
/// `-400000`, `1.23457e6`, `0.000123457`, `NaN`, `inf`): the form of every number in a message.
pub fn compact(x: f64) -> String {
    crate::vehicle::error::compact(x)
}
