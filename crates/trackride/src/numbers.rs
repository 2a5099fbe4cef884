//! Numbers in messages: every error and warning prints a value with at most 6 significant
//! digits (`1e308`, `0.7237`, `1.23457e6`), never hundreds of digits or a round-off tail.

/// `x` with at most 6 significant digits and no trailing zeros, like C's `%g` (`1e308`,
/// `0.401`, `8351`, `-400000`, `1.23457e6`, `-1.23457e-5`, `NaN`, `inf`): the form of every
/// number in a message.
pub fn compact(x: f64) -> String {
    if !x.is_finite() || x == 0.0 {
        return format!("{x}");
    }
    let sci = format!("{x:.5e}");
    let (mantissa, exponent) = sci.split_once('e').unwrap_or((&sci, "0"));
    let exponent: i32 = exponent.parse().unwrap_or(0);
    if (-4..6).contains(&exponent) {
        let decimals = (5 - exponent) as usize;
        trim_zeros(&format!("{x:.decimals$}")).to_string()
    } else {
        format!("{}e{exponent}", trim_zeros(mantissa))
    }
}

/// `x` with `decimals` decimals (`0.7237`) while that shows at most 6 significant digits, else
/// [`compact`] (so a huge value does not print hundreds of digits).
pub(crate) fn fixed(x: f64, decimals: usize) -> String {
    if !x.is_finite() || x.abs() < 10f64.powi(6 - decimals as i32) { format!("{x:.decimals$}") } else { compact(x) }
}

fn trim_zeros(s: &str) -> &str {
    if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.') } else { s }
}

/// `x` with 4 significant digits (plain or scientific).
pub(crate) fn four_digits(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let magnitude = x.abs().log10().floor() as i32;
    let text = if (-3..6).contains(&magnitude) {
        let decimals = (3 - magnitude).max(0) as usize;
        format!("{x:.decimals$}")
    } else {
        format!("{x:.3e}")
    };
    // Trailing zeros of the mantissa carry nothing: 0.5000 → 0.5, 1.000e-5 → 1e-5.
    let (mantissa, exponent) = text.split_once('e').map_or((text.as_str(), None), |(m, e)| (m, Some(e)));
    let mantissa = if mantissa.contains('.') { mantissa.trim_end_matches('0').trim_end_matches('.') } else { mantissa };
    match exponent {
        Some(e) => format!("{mantissa}e{e}"),
        None => mantissa.to_string(),
    }
}
