//! Frequency response of the linear(ized) model (thesis §4.2.2): H(jω) = (K − ω²M + jωC)⁻¹ K_f
//! (eq 4.8 with the inverse where it belongs, READING_NOTES).

pub mod linearize;

pub use crate::linalg::C64;
use crate::linalg::{self, CMatrix};
use crate::model::LinearModel;

/// Dynamic stiffness K − ω²M + jωC at `frequency_hz`.
pub fn dynamic_stiffness(model: &LinearModel, frequency_hz: f64) -> CMatrix {
    let w = std::f64::consts::TAU * frequency_hz;
    let n = model.mass.nrows();
    CMatrix::from_fn(n, n, |i, j| {
        C64::new(model.stiffness[(i, j)] - w * w * model.mass[(i, j)], w * model.damping[(i, j)])
    })
}

/// Frequency response matrix H (N × n): coordinates per unit ground input under each wheel.
/// `None` at an undamped resonance (singular dynamic stiffness).
pub fn response_matrix(model: &LinearModel, frequency_hz: f64) -> Option<CMatrix> {
    let kf = CMatrix::from_fn(model.input.nrows(), model.input.ncols(), |i, j| C64::new(model.input[(i, j)], 0.0));
    linalg::solve_complex(&dynamic_stiffness(model, frequency_hz), &kf)
}

/// Response of the coordinates to a unit input at every wheel in phase (the thesis's
/// transmissibility input, §4.6.2): H·[1 … 1]ᵀ. Zeros at an undamped resonance.
pub fn in_phase_response(model: &LinearModel, frequency_hz: f64) -> Vec<C64> {
    let n = model.mass.nrows();
    match response_matrix(model, frequency_hz) {
        Some(h) => (0..n).map(|i| (0..h.ncols()).map(|j| h[(i, j)]).sum()).collect(),
        None => vec![C64::new(0.0, 0.0); n],
    }
}

/// How the road wheels are excited.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum InputPattern {
    /// The same input under every wheel, in phase (the thesis's transmissibility, §4.6.2).
    InPhase,
    /// Input under one wheel only (1-based station).
    Wheel(usize),
    /// The moving vehicle: wheel k sees the first wheel's input delayed by (a_1 − a_k)/V
    /// (the "wheelbase filter", eqs 3.6–3.9), V in m/s.
    Moving {
        /// Speed, m/s.
        speed_m_per_s: f64,
    },
}

/// Input vector u (length n) of `pattern` at `frequency_hz` for wheels at positions
/// `wheel_positions` (m, + ahead): the ground input under wheel k is u_k · y_0.
pub fn input_vector(pattern: InputPattern, wheel_positions: &[f64], frequency_hz: f64) -> Vec<C64> {
    let w = std::f64::consts::TAU * frequency_hz;
    match pattern {
        InputPattern::InPhase => vec![C64::new(1.0, 0.0); wheel_positions.len()],
        InputPattern::Wheel(k) => {
            (0..wheel_positions.len()).map(|i| C64::new(f64::from(u8::from(i + 1 == k)), 0.0)).collect()
        }
        InputPattern::Moving { speed_m_per_s } => {
            let first = wheel_positions.first().copied().unwrap_or(0.0);
            wheel_positions.iter().map(|a| C64::from_polar(1.0, -w * (first - a) / speed_m_per_s)).collect()
        }
    }
}

/// Response of the coordinates to the input pattern `u` at `frequency_hz`: H·u, i.e. the
/// solution of (K − ω²M + jωC) q = K_f u. `None` at an undamped resonance.
pub fn coordinate_response(model: &LinearModel, frequency_hz: f64, u: &[C64]) -> Option<Vec<C64>> {
    let n = model.mass.nrows();
    if n > SMALL {
        let h = response_matrix(model, frequency_hz)?;
        return Some((0..h.nrows()).map(|i| (0..h.ncols()).map(|j| h[(i, j)] * u[j]).sum()).collect());
    }
    let w = std::f64::consts::TAU * frequency_hz;
    let mut a = [[C64::new(0.0, 0.0); SMALL]; SMALL];
    let mut b = [C64::new(0.0, 0.0); SMALL];
    for (i, (row, bi)) in a.iter_mut().zip(b.iter_mut()).enumerate().take(n) {
        for (j, x) in row.iter_mut().enumerate().take(n) {
            *x = C64::new(model.stiffness[(i, j)] - w * w * model.mass[(i, j)], w * model.damping[(i, j)]);
        }
        *bi = u.iter().enumerate().map(|(k, uk)| uk * model.input[(i, k)]).sum();
    }
    solve_small(&mut a, &mut b, n)?;
    Some(b[..n].to_vec())
}

/// Largest system solved on the stack by [`coordinate_response`].
pub(crate) const SMALL: usize = 16;

/// Gaussian elimination with partial pivoting of the n×n leading block of `a` x = `b`, in place
/// (x in `b`); `None` if singular.
pub(crate) fn solve_small(a: &mut [[C64; SMALL]; SMALL], b: &mut [C64; SMALL], n: usize) -> Option<()> {
    // Squared moduli throughout: no square roots in the pivot search.
    let scale2 = (0..n).flat_map(|i| (0..n).map(move |j| (i, j))).fold(0.0_f64, |m, (i, j)| m.max(a[i][j].norm_sqr()));
    for col in 0..n {
        let pivot = (col..n).max_by(|&p, &q| a[p][col].norm_sqr().total_cmp(&a[q][col].norm_sqr()))?;
        let p2 = a[pivot][col].norm_sqr();
        if p2 <= 1e-28 * scale2 || !p2.is_finite() {
            return None;
        }
        a.swap(col, pivot);
        b.swap(col, pivot);
        let inv = C64::new(1.0, 0.0) / a[col][col];
        for row in col + 1..n {
            let factor = a[row][col] * inv;
            if factor.norm_sqr() == 0.0 {
                continue;
            }
            let (top, bottom) = a.split_at_mut(row);
            for (x, p) in bottom[0][col..n].iter_mut().zip(&top[col][col..n]) {
                *x -= factor * p;
            }
            let t = b[col];
            b[row] -= factor * t;
        }
    }
    for row in (0..n).rev() {
        let mut x = b[row];
        for k in row + 1..n {
            x -= a[row][k] * b[k];
        }
        b[row] = x / a[row][row];
    }
    Some(())
}

/// The output `row · q` of a coordinate response.
pub fn output(row: &[f64], response: &[C64]) -> C64 {
    row.iter().zip(response).map(|(r, h)| h * *r).sum()
}

/// The thesis's frequency grid: 0.1 to 20 Hz by 0.1 Hz (READING_NOTES: the published peaks
/// depend on it).
pub fn thesis_grid() -> Vec<f64> {
    linear_grid(0.1, 20.0, 0.1)
}

/// start, start + step, … ≤ stop (Hz), computed as start + k·step to avoid drift.
pub fn linear_grid(start: f64, stop: f64, step: f64) -> Vec<f64> {
    let count = ((stop - start) / step + 1e-9).floor().max(0.0) as usize + 1;
    (0..count).map(|k| start + k as f64 * step).collect()
}

/// `count` logarithmically spaced frequencies from start to stop (Hz).
pub fn log_grid(start: f64, stop: f64, count: usize) -> Vec<f64> {
    if count < 2 {
        return vec![start];
    }
    let ratio = (stop / start).ln() / (count - 1) as f64;
    (0..count).map(|k| start * (ratio * k as f64).exp()).collect()
}

/// A peak of a response curve.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Peak {
    /// Frequency of the largest value in the band, Hz.
    pub frequency_hz: f64,
    /// The largest value.
    pub value: f64,
}

/// Upper edge of the thesis's "low" (hull) peak band, Hz.
pub const LOW_BAND_TOP_HZ: f64 = 6.0;
/// Lower edge of the thesis's "high" (road-wheel) peak band, Hz.
pub const HIGH_BAND_BOTTOM_HZ: f64 = 9.0;

/// Largest value of `values` over grid points with `lo ≤ f ≤ hi`.
pub fn peak_in(frequencies: &[f64], values: &[f64], lo: f64, hi: f64) -> Option<Peak> {
    frequencies.iter().zip(values).filter(|(f, _)| **f >= lo - 1e-9 && **f <= hi + 1e-9).fold(
        None,
        |best: Option<Peak>, (f, v)| match best {
            Some(b) if b.value >= *v => Some(b),
            _ => Some(Peak { frequency_hz: *f, value: *v }),
        },
    )
}

/// The thesis's low (≤ 6 Hz) and high (≥ 9 Hz) peaks of a transmissibility curve (Tables
/// 4.6–4.17).
pub fn low_high_peaks(frequencies: &[f64], values: &[f64]) -> (Option<Peak>, Option<Peak>) {
    (
        peak_in(frequencies, values, f64::NEG_INFINITY, LOW_BAND_TOP_HZ),
        peak_in(frequencies, values, HIGH_BAND_BOTTOM_HZ, f64::INFINITY),
    )
}
