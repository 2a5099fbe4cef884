//! Free vibration: undamped natural frequencies and mode shapes (eqs 4.11–4.13) and damped
//! eigenvalues from the state-space form (eqs 4.14–4.16).
//!
//! Undamped: K ψ = ω² M ψ, solved as a symmetric generalized problem (the thesis writes
//! A = M⁻¹K, eq 4.12; same eigenvalues). Damped: the 2N state matrix
//! A_D = [[0, I], [−M⁻¹K, −M⁻¹C]] (eq 4.15 with `[m*]⁻¹[K*]`); each complex pair λ = −σ ± jω_d is
//! an underdamped mode with damped frequency ω_d and damping ratio ζ = σ/|λ| (eq 4.16 with
//! ω_n = |λ|, the mode's own undamped frequency in the damped system); modes that give real
//! eigenvalues are overdamped. Damped modes are matched to undamped ones by the modal assurance
//! criterion of their displacement parts.

use crate::model::LinearModel;
use crate::numbers::compact;
use crate::numeric::linalg::{self, C64, Matrix};
use serde::{Serialize, Serializer};
use std::fmt;
use thiserror::Error;

/// Why a modal analysis failed.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ModalError {
    /// M is not positive definite.
    #[error("the mass matrix is not positive definite")]
    MassNotPositiveDefinite,
    /// K has a negative eigenvalue (the model is statically unstable).
    #[error("the stiffness matrix is not positive semi-definite (eigenvalue {eigenvalue:.3e}): the model is unstable")]
    Unstable {
        /// The offending ω², rad²/s².
        eigenvalue: f64,
    },
    /// The eigenvalue iteration did not converge.
    #[error("the eigenvalue iteration did not converge")]
    NoConvergence,
    /// A matrix of the model holds a non-finite entry (a mass, stiffness or damping beyond the
    /// floating-point range).
    #[error("the {matrix} matrix holds a non-finite entry ({}): a {matrix} beyond the floating-point range", compact(*.value))]
    NonFinite {
        /// `mass`, `stiffness` or `damping`.
        matrix: &'static str,
        /// The entry.
        value: f64,
    },
    /// The eigenvalue problem overflowed: its reduction to standard form (through M's Cholesky
    /// factor) left the floating-point range, so there are no frequencies to report.
    #[error(
        "the undamped eigenvalues leave the floating-point range: the {matrix} matrix's entries are so far out of proportion that the reduced stiffness overflows; bring the extreme {matrix} value (or the geometry that sets it) back towards the physical range"
    )]
    Overflow {
        /// Which matrix is out of proportion: `mass` or `stiffness`.
        matrix: &'static str,
    },
    /// The eigenvalues cannot be resolved in double precision: the matrices' entries are so
    /// far out of proportion that the round-off of the eigen-analysis swamps the slowest mode
    /// (or it gave a growing mode, ζ < 0, impossible for a passive system).
    #[error("{}", ill_conditioned_message(*.damped, .matrix, *.largest, *.slowest, *.round_off, *.growing))]
    IllConditioned {
        /// Whether the damped (state-space) analysis failed, else the undamped one.
        damped: bool,
        /// The matrix whose size causes it: `damping`, `stiffness` or `mass`.
        matrix: &'static str,
        /// The largest magnitude of the problem: the Frobenius norm of the state matrix, 1/s
        /// (damped), or the largest ω², rad²/s² (undamped).
        largest: f64,
        /// Magnitude of the slowest mode: its undamped ω, rad/s (damped), or its ω², rad²/s².
        slowest: f64,
        /// Estimated round-off of the eigenvalues, rad/s (damped) or rad²/s² (undamped).
        round_off: f64,
        /// The (negative) damping ratio of a growing mode, if the analysis gave one.
        growing: Option<f64>,
    },
}

/// The message of [`ModalError::IllConditioned`].
fn ill_conditioned_message(
    damped: bool,
    matrix: &str,
    largest: f64,
    slowest: f64,
    round_off: f64,
    growing: Option<f64>,
) -> String {
    let growing = growing
        .map(|z| format!(" (it gave a growing mode, damping ratio {}, impossible for a passive system)", compact(z)))
        .unwrap_or_default();
    if damped {
        format!(
            "the damped eigenvalues cannot be resolved in double precision: the {matrix} matrix makes the state matrix \
             reach {} 1/s against {} rad/s for the slowest mode, so the round-off (about {} rad/s) swamps the \
             modes{growing}; bring the extreme {matrix} value back towards the physical range",
            compact(largest),
            compact(slowest),
            compact(round_off)
        )
    } else {
        format!(
            "the undamped eigenvalues cannot be resolved in double precision: the {matrix} matrix's entries are so \
             far out of proportion that ω² reaches {} rad²/s² against {} rad²/s² for the slowest mode, below the \
             round-off (about {} rad²/s²); bring the extreme {matrix} value (or the geometry that sets it) back \
             towards the physical range",
            compact(largest),
            compact(slowest),
            compact(round_off)
        )
    }
}

/// Round-off of a dense eigen-analysis of an order-n problem whose largest magnitude is
/// `largest`: 2n ε `largest` (the backward error of the QR algorithm, a little pessimistic).
fn round_off(n: usize, largest: f64) -> f64 {
    2.0 * n as f64 * f64::EPSILON * largest
}

/// Share of the slowest mode's magnitude that the round-off may reach before the analysis is
/// refused as unresolved ([`ModalError::IllConditioned`]).
const RESOLVED_SHARE: f64 = 0.1;

/// Refuses a model with a non-finite matrix entry.
fn check_finite(model: &LinearModel) -> Result<(), ModalError> {
    for (matrix, m) in [("mass", &model.mass), ("stiffness", &model.stiffness), ("damping", &model.damping)] {
        if let Some(value) = m.iter().copied().find(|x| !x.is_finite()) {
            return Err(ModalError::NonFinite { matrix, value });
        }
    }
    Ok(())
}

/// What a mode shape moves, read from the shape itself.
///
/// A mode whose largest share of kinetic energy ψ_j² M_jj is in a hull coordinate is `Pitch` or
/// `Bounce`. Otherwise it is a road-wheel mode: the stations whose amplitude is at least
/// [`PARTICIPATION`] of the largest wheel amplitude take part; one station is `Wheel`, several
/// are `Wheels` with the sign of each one's motion. Modes whose undamped frequencies agree
/// within [`DEGENERATE_RELATIVE`] form a `Degenerate` group: any combination of their shapes is
/// also a mode, so no single shape (and no single wheel) can be named, only the stations the
/// group spans.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ModeLabel {
    /// Hull pitch.
    Pitch,
    /// Hull bounce.
    Bounce,
    /// Road-wheel bounce at one station (1-based).
    Wheel(usize),
    /// Road wheels moving together.
    Wheels {
        /// Stations taking part (1-based, front to rear).
        stations: Vec<usize>,
        /// Whether each moves with (`true`) or against (`false`) the largest one.
        in_phase: Vec<bool>,
    },
    /// A group of road-wheel modes at one undamped frequency.
    Degenerate {
        /// Stations the group spans (1-based, front to rear).
        stations: Vec<usize>,
        /// Number of modes in the group.
        modes: usize,
    },
}

/// Smallest amplitude, relative to the largest road-wheel amplitude, of a station that takes
/// part in a wheel mode.
pub const PARTICIPATION: f64 = 0.2;

/// Undamped frequencies closer than this (relative) are one degenerate group.
pub const DEGENERATE_RELATIVE: f64 = 1e-4;

impl ModeLabel {
    /// Whether the mode is a road-wheel mode (any of the wheel labels).
    pub fn is_wheel(&self) -> bool {
        !matches!(self, ModeLabel::Pitch | ModeLabel::Bounce)
    }
}

impl fmt::Display for ModeLabel {
    /// `pitch`, `bounce`, `wheel-3`, `wheels-1,2,3,4,5(in-phase)`, `wheels-2,4(anti-phase)`,
    /// `wheels-1,2,3,4,5(-+++-)` (the sign of each station's motion), or
    /// `wheels-1,2,3,4,5(3-fold)` for a degenerate group of three modes.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let list = |st: &[usize]| st.iter().map(|k| k.to_string()).collect::<Vec<_>>().join(",");
        match self {
            ModeLabel::Pitch => write!(f, "pitch"),
            ModeLabel::Bounce => write!(f, "bounce"),
            ModeLabel::Wheel(k) => write!(f, "wheel-{k}"),
            ModeLabel::Wheels { stations, in_phase } => {
                let pattern = if in_phase.iter().all(|p| *p) {
                    "in-phase".to_string()
                } else if in_phase.len() == 2 {
                    "anti-phase".to_string()
                } else {
                    in_phase.iter().map(|p| if *p { '+' } else { '-' }).collect()
                };
                write!(f, "wheels-{}({pattern})", list(stations))
            }
            ModeLabel::Degenerate { stations, modes } => write!(f, "wheels-{}({modes}-fold)", list(stations)),
        }
    }
}

impl Serialize for ModeLabel {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

/// Damped behaviour of a mode.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DampedMode {
    /// What the damped mode moves, read from its own (complex) eigenvector; for an overdamped
    /// mode from the real eigenvector that resembles the undamped shape most (MAC). `None`
    /// where no eigenvector could be assigned.
    pub label: Option<ModeLabel>,
    /// Damped natural frequency ω_d/2π, Hz; `None` if overdamped.
    pub damped_hz: Option<f64>,
    /// Damping ratio ζ = σ/|λ|; `None` if overdamped.
    pub damping_ratio: Option<f64>,
    /// Whether the mode is overdamped (its eigenvalues are real).
    pub overdamped: bool,
}

/// One mode of vibration.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mode {
    /// 1-based position in the thesis's Table 4.5 order: pitch, bounce, then wheel modes by
    /// descending frequency.
    pub index: usize,
    /// What the undamped mode moves, read from its shape ([`ModeLabel`]).
    pub label: ModeLabel,
    /// Undamped natural frequency, Hz.
    pub undamped_hz: f64,
    /// Mode shape, scaled so that its largest component is +1 (coordinates as q).
    pub shape: Vec<f64>,
    /// Share of the modal kinetic energy in each coordinate (sums to 1).
    pub energy_share: Vec<f64>,
    /// Damped behaviour (present when damping was analysed).
    pub damped: Option<DampedMode>,
}

/// Which of M and K has entries further out of proportion (largest entry over smallest diagonal
/// entry): `mass` or `stiffness`.
fn out_of_proportion(model: &LinearModel) -> &'static str {
    let stiff = model.stiffness.amax() / model.stiffness.diagonal().amin().max(f64::MIN_POSITIVE);
    let heavy = model.mass.amax() / model.mass.diagonal().amin().max(f64::MIN_POSITIVE);
    if heavy > stiff { "mass" } else { "stiffness" }
}

/// Undamped modes of M q̈ + K q = 0, in Table 4.5 order, each labelled from its own shape and
/// (nearly) coincident wheel modes labelled as one degenerate group.
pub fn undamped_modes(model: &LinearModel) -> Result<Vec<Mode>, ModalError> {
    check_finite(model)?;
    let (values, vectors) = linalg::symmetric_generalized_eigen(&model.stiffness, &model.mass)
        .ok_or(ModalError::MassNotPositiveDefinite)?;
    // A mass of 1e-308 kg is finite, but L⁻¹ K L⁻ᵀ overflows: NaN eigenvalues, which the folds
    // below would pass over (and `max(0.0)` would report as 0 Hz).
    if values.iter().chain(vectors.iter().flatten()).any(|x| !x.is_finite()) {
        return Err(ModalError::Overflow { matrix: out_of_proportion(model) });
    }
    let scale = values.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    if let Some(&worst) = values.iter().find(|&&v| v < -1e-9 * scale) {
        return Err(ModalError::Unstable { eigenvalue: worst });
    }
    // A supported model has no zero frequency: the slowest ω² must stand clear of the round-off.
    let slowest = values.iter().fold(f64::INFINITY, |m, v| m.min(v.abs()));
    let noise = round_off(values.len(), scale);
    if !values.is_empty() && (noise.is_nan() || noise > RESOLVED_SHARE * slowest) {
        return Err(ModalError::IllConditioned {
            damped: false,
            matrix: out_of_proportion(model),
            largest: scale,
            slowest,
            round_off: noise,
            growing: None,
        });
    }
    let raw = vectors.clone();
    let mut modes: Vec<Mode> = values
        .iter()
        .zip(vectors)
        .map(|(&w2, shape)| {
            let amplitude: Vec<f64> = shape.iter().map(|x| x.abs()).collect();
            let positive: Vec<bool> = shape.iter().map(|x| *x > 0.0).collect();
            Mode {
                index: 0,
                label: shape_label(&amplitude, &positive, &model.mass),
                undamped_hz: w2.max(0.0).sqrt() / std::f64::consts::TAU,
                energy_share: energy_share(&model.mass, &shape),
                shape: normalize_shape(&shape),
                damped: None,
            }
        })
        .collect();
    let frequencies: Vec<f64> = modes.iter().map(|m| m.undamped_hz).collect();
    let labels: Vec<ModeLabel> = modes.iter().map(|m| m.label.clone()).collect();
    // The vectors are M-orthonormal, so Σ_k ψ_jk² over a group is the same for every basis of
    // its eigenspace.
    let group_amplitude = |group: &[usize]| -> Vec<f64> {
        (0..model.mass.nrows()).map(|j| group.iter().map(|&k| raw[k][j] * raw[k][j]).sum::<f64>().sqrt()).collect()
    };
    for (mode, label) in modes.iter_mut().zip(degenerate_labels(&frequencies, &labels, &group_amplitude)) {
        mode.label = label;
    }
    sort_table_order(&mut modes);
    Ok(modes)
}

/// Undamped modes with their damped behaviour under the damping matrix of `model`.
///
/// Each damped mode is labelled from its own eigenvector, which need not resemble the
/// undamped mode it is matched to (by MAC): heavy dampers at some stations change which
/// wheels move together.
///
/// ```
/// use trackride::model::{LinearDamping, ModelKind, RideModel};
/// use trackride::{modal, vehicle::Vehicle};
/// let model = RideModel::new(&Vehicle::load("m113a1")?, ModelKind::I)?;
/// let modes = modal::modes(&model.linear(LinearDamping::Nominal))?;
/// assert_eq!(modes[0].label.to_string(), "pitch");
/// let pitch = modes[0].damped.as_ref().expect("damped behaviour analysed");
/// // Underdamped: a damping ratio ζ = σ/|λ| between 0 and 1 and a damped frequency, Hz.
/// assert!(pitch.damping_ratio.is_some_and(|zeta| zeta > 0.0 && zeta < 1.0));
/// assert!(pitch.damped_hz.is_some_and(|f| (f - 1.13).abs() < 0.01));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn modes(model: &LinearModel) -> Result<Vec<Mode>, ModalError> {
    let mut modes = undamped_modes(model)?;
    let state = state_matrix(model).ok_or(ModalError::MassNotPositiveDefinite)?;
    let eigenvalues = linalg::general_eigenvalues(&state).ok_or(ModalError::NoConvergence)?;
    let n = model.mass.nrows();
    // A passive system has no eigenvalue with a positive real part, and the slowest one must
    // stand clear of the round-off of the analysis (‖A‖ grows with the damping).
    let noise = round_off(2 * n, state.norm());
    let slowest = modes.iter().fold(f64::INFINITY, |m, mode| m.min(std::f64::consts::TAU * mode.undamped_hz));
    let growing = eigenvalues.iter().filter(|l| l.re > noise).map(|l| -l.re / l.norm()).reduce(f64::min);
    if !eigenvalues.is_empty() && (growing.is_some() || (noise.is_nan() || noise > RESOLVED_SHARE * slowest)) {
        let damping = (-&state.view((n, n), (n, n))).norm();
        let stiffness = state.view((n, 0), (n, n)).norm();
        return Err(ModalError::IllConditioned {
            damped: true,
            matrix: if damping > stiffness { "damping" } else { "stiffness" },
            largest: state.norm(),
            slowest,
            round_off: noise,
            growing,
        });
    }
    let oscillating = |l: &C64| l.im > 1e-7 * l.norm().max(1e-12);
    let mut candidates: Vec<(C64, Vec<C64>)> = Vec::new();
    let mut real_modes: Vec<(C64, Vec<C64>)> = Vec::new();
    for lambda in eigenvalues {
        if oscillating(&lambda) {
            let v = linalg::eigenvector(&state, lambda).ok_or(ModalError::NoConvergence)?;
            candidates.push((lambda, v[..n].to_vec()));
        } else if lambda.im.abs() <= 1e-7 * lambda.norm().max(1e-12)
            && let Some(v) = linalg::eigenvector(&state, C64::new(lambda.re, 0.0))
        {
            real_modes.push((lambda, v[..n].to_vec()));
        }
    }
    let assignment = match_by_mac(&modes, &candidates, &model.mass);
    let labels = damped_labels(&state, &candidates, &model.mass);
    let unmatched: Vec<usize> = (0..modes.len()).filter(|&i| assignment[i].is_none()).collect();
    let overdamped_modes: Vec<Mode> = unmatched.iter().map(|&i| modes[i].clone()).collect();
    let real_assignment = match_by_mac(&overdamped_modes, &real_modes, &model.mass);
    for (i, mode) in modes.iter_mut().enumerate() {
        mode.damped = Some(match assignment[i] {
            Some(c) => {
                let lambda = candidates[c].0;
                DampedMode {
                    label: Some(labels[c].clone()),
                    damped_hz: Some(lambda.im / std::f64::consts::TAU),
                    // Within the round-off of zero (an undamped mode) the ratio is 0, never negative.
                    damping_ratio: Some(if lambda.re.abs() <= noise {
                        0.0
                    } else {
                        clean_ratio(-lambda.re / lambda.norm())
                    }),
                    overdamped: false,
                }
            }
            None => {
                let slot = unmatched.iter().position(|&u| u == i);
                let label =
                    slot.and_then(|k| real_assignment[k]).map(|r| complex_shape_label(&real_modes[r].1, &model.mass));
                DampedMode { label, damped_hz: None, damping_ratio: None, overdamped: true }
            }
        });
    }
    Ok(modes)
}

/// Labels of the damped (complex) eigenvectors, each from its own shape, with (nearly)
/// coincident wheel modes labelled as one degenerate group spanning the stations of the whole
/// eigenspace (computed afresh: inverse iteration gives every copy the same vector).
fn damped_labels(state: &Matrix, candidates: &[(C64, Vec<C64>)], mass: &Matrix) -> Vec<ModeLabel> {
    let n = mass.nrows();
    let frequencies: Vec<f64> = candidates.iter().map(|(lambda, _)| lambda.norm()).collect();
    let labels: Vec<ModeLabel> = candidates.iter().map(|(_, v)| complex_shape_label(v, mass)).collect();
    let group_amplitude = |group: &[usize]| -> Vec<f64> {
        let mean = group.iter().map(|&k| candidates[k].0).sum::<C64>() / group.len() as f64;
        let basis = linalg::eigenspace(state, mean, group.len()).unwrap_or_default();
        (0..n).map(|j| basis.iter().map(|v| v[j].norm_sqr()).sum::<f64>().sqrt()).collect()
    };
    degenerate_labels(&frequencies, &labels, &group_amplitude)
}

/// The label of a complex mode shape: amplitudes |v_j|, and the sign of each component after
/// the shape is turned so that its component of largest kinetic energy is real and positive.
fn complex_shape_label(v: &[C64], mass: &Matrix) -> ModeLabel {
    let lead = (0..v.len())
        .fold(0, |b, j| if v[j].norm_sqr() * mass[(j, j)] > v[b].norm_sqr() * mass[(b, b)] { j } else { b });
    let turn = if v[lead].norm() > 0.0 { v[lead].conj() / v[lead].norm() } else { C64::new(1.0, 0.0) };
    let amplitude: Vec<f64> = v.iter().map(|x| x.norm()).collect();
    let positive: Vec<bool> = v.iter().map(|x| (x * turn).re > 0.0).collect();
    shape_label(&amplitude, &positive, mass)
}

/// The label of a mode shape given each coordinate's amplitude and whether it moves with the
/// positive sense (q = [y_h, φ_h, y_w1 …]).
fn shape_label(amplitude: &[f64], positive: &[bool], mass: &Matrix) -> ModeLabel {
    let share = |j: usize| amplitude[j] * amplitude[j] * mass[(j, j)];
    let best = (0..amplitude.len()).fold(0, |b, j| if share(j) > share(b) { j } else { b });
    match best {
        0 => ModeLabel::Bounce,
        1 => ModeLabel::Pitch,
        _ => wheel_label(&amplitude[2..], &positive[2..]),
    }
}

/// A wheel mode: the stations moving at least [`PARTICIPATION`] of the largest wheel
/// amplitude, with their sense relative to the largest.
fn wheel_label(amplitude: &[f64], positive: &[bool]) -> ModeLabel {
    let lead = (0..amplitude.len()).fold(0, |b, k| if amplitude[k] > amplitude[b] { k } else { b });
    let taking_part: Vec<usize> =
        (0..amplitude.len()).filter(|&k| amplitude[k] >= PARTICIPATION * amplitude[lead]).collect();
    if taking_part.len() == 1 {
        return ModeLabel::Wheel(lead + 1);
    }
    ModeLabel::Wheels {
        stations: taking_part.iter().map(|k| k + 1).collect(),
        in_phase: taking_part.iter().map(|&k| positive[k] == positive[lead]).collect(),
    }
}

/// Relabels runs of wheel modes whose frequencies agree within [`DEGENERATE_RELATIVE`] as one
/// degenerate group spanning every station with at least [`PARTICIPATION`] of the group's
/// largest wheel amplitude. `group_amplitude` gives, for a group of mode indices, each
/// coordinate's amplitude over the group's eigenspace, independent of the basis chosen in it.
fn degenerate_labels(
    frequencies: &[f64],
    labels: &[ModeLabel],
    group_amplitude: &dyn Fn(&[usize]) -> Vec<f64>,
) -> Vec<ModeLabel> {
    let mut order: Vec<usize> = (0..frequencies.len()).collect();
    order.sort_by(|&a, &b| frequencies[a].total_cmp(&frequencies[b]));
    let mut out = labels.to_vec();
    let mut start = 0;
    while start < order.len() {
        let mut end = start + 1;
        let close =
            |a: usize, b: usize| (frequencies[b] - frequencies[a]).abs() <= DEGENERATE_RELATIVE * frequencies[b];
        while end < order.len()
            && labels[order[start]].is_wheel()
            && labels[order[end]].is_wheel()
            && close(order[end - 1], order[end])
        {
            end += 1;
        }
        if end - start > 1 {
            let group = &order[start..end];
            let amplitude = group_amplitude(group);
            let wheels = &amplitude[2.min(amplitude.len())..];
            let largest = wheels.iter().fold(0.0_f64, |m, a| m.max(*a));
            let stations: Vec<usize> =
                (0..wheels.len()).filter(|&k| wheels[k] >= PARTICIPATION * largest).map(|k| k + 1).collect();
            for &i in group {
                out[i] = ModeLabel::Degenerate { stations: stations.clone(), modes: group.len() };
            }
        }
        start = end;
    }
    out
}

/// Damped frequencies (Hz, `None` = overdamped or not analysed) in the row order of Table
/// 4.5b: bounce, pitch, then wheel modes by descending damped frequency, overdamped last.
pub fn damped_frequencies_in_table_order(modes: &[Mode]) -> Vec<Option<f64>> {
    let freq = |label: ModeLabel| {
        modes.iter().find(|m| m.label == label).and_then(|m| m.damped.as_ref().and_then(|d| d.damped_hz))
    };
    let mut wheels: Vec<Option<f64>> =
        modes.iter().filter(|m| m.label.is_wheel()).map(|m| m.damped.as_ref().and_then(|d| d.damped_hz)).collect();
    wheels.sort_by(|a, b| match (a, b) {
        (Some(x), Some(y)) => y.total_cmp(x),
        (Some(_), None) => std::cmp::Ordering::Less,
        (None, Some(_)) => std::cmp::Ordering::Greater,
        (None, None) => std::cmp::Ordering::Equal,
    });
    let mut rows = vec![freq(ModeLabel::Bounce), freq(ModeLabel::Pitch)];
    rows.extend(wheels);
    rows
}

/// Rounds the round-off residue of an undamped mode (|ζ| < 1e-10) to zero.
fn clean_ratio(zeta: f64) -> f64 {
    if zeta.abs() < 1e-10 { 0.0 } else { zeta }
}

/// The 2N state matrix [[0, I], [−M⁻¹K, −M⁻¹C]] (eq 4.15).
pub fn state_matrix(model: &LinearModel) -> Option<Matrix> {
    let n = model.mass.nrows();
    let m_inv = model.mass.clone().try_inverse()?;
    let mk = -&m_inv * &model.stiffness;
    let mc = -&m_inv * &model.damping;
    Some(Matrix::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
        (true, true) => 0.0,
        (true, false) => f64::from(u8::from(j - n == i)),
        (false, true) => mk[(i - n, j)],
        (false, false) => mc[(i - n, j - n)],
    }))
}

fn energy_share(mass: &Matrix, shape: &[f64]) -> Vec<f64> {
    let parts: Vec<f64> = shape.iter().enumerate().map(|(j, x)| x * x * mass[(j, j)]).collect();
    let total: f64 = parts.iter().sum();
    parts.iter().map(|p| p / total).collect()
}

fn normalize_shape(shape: &[f64]) -> Vec<f64> {
    let peak = shape.iter().fold(0.0_f64, |m, x| if x.abs() > m.abs() { *x } else { m });
    shape.iter().map(|x| x / peak).collect()
}

/// Pitch modes, then bounce modes (each ascending in frequency), then wheel modes by
/// descending frequency, as in Table 4.5.
fn sort_table_order(modes: &mut [Mode]) {
    let rank = |m: &Mode| match m.label {
        ModeLabel::Pitch => (0, m.undamped_hz),
        ModeLabel::Bounce => (1, m.undamped_hz),
        _ => (2, -m.undamped_hz),
    };
    modes.sort_by(|a, b| {
        let (ra, fa) = rank(a);
        let (rb, fb) = rank(b);
        ra.cmp(&rb).then(fa.total_cmp(&fb))
    });
    for (i, m) in modes.iter_mut().enumerate() {
        m.index = i + 1;
    }
}

/// Greedy assignment of damped eigenvectors to undamped modes by descending MAC
/// |ψᵀ M v|² / ((ψᵀ M ψ)(vᴴ M v)). Unmatched undamped modes are overdamped.
fn match_by_mac(modes: &[Mode], candidates: &[(C64, Vec<C64>)], mass: &Matrix) -> Vec<Option<usize>> {
    let mut pairs = Vec::new();
    for (i, mode) in modes.iter().enumerate() {
        let mpsi: Vec<f64> =
            (0..mode.shape.len()).map(|r| (0..mode.shape.len()).map(|c| mass[(r, c)] * mode.shape[c]).sum()).collect();
        let psi_m_psi = linalg::dot(&mode.shape, &mpsi);
        for (c, (_, v)) in candidates.iter().enumerate() {
            let cross: C64 = v.iter().zip(&mpsi).map(|(vi, m)| vi * *m).sum();
            let v_m_v: f64 = (0..v.len())
                .flat_map(|r| (0..v.len()).map(move |s| (r, s)))
                .map(|(r, s)| (v[r].conj() * v[s] * mass[(r, s)]).re)
                .sum();
            pairs.push((cross.norm_sqr() / (psi_m_psi * v_m_v), i, c));
        }
    }
    pairs.sort_by(|a, b| b.0.total_cmp(&a.0));
    let mut assigned = vec![None; modes.len()];
    let mut used = vec![false; candidates.len()];
    for (_, i, c) in pairs {
        if assigned[i].is_none() && !used[c] {
            assigned[i] = Some(c);
            used[c] = true;
        }
    }
    assigned
}
