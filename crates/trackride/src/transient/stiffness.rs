//! Which element makes a run stiff: a rough time constant per element of a [`RideModel`]
//! under chosen [`ForceLaws`], to name the cause when an integration cannot finish.
//!
//! Each element acts along its row r over the coordinates (see [`crate::model::element`]); the
//! mass it moves is the effective mass along that row, m = 1 / (rᵀ M⁻¹ r) (M the mass matrix:
//! for a damper between a light wheel and the heavy hull, about the wheel's mass). A damper of
//! slope c (the steepest of the piecewise curve C1..C4, or C̄1 for the linear law) then has the
//! time constant m/c, regularized Coulomb friction F over ± band the viscous slope c = F/band
//! and m/c, a spring of rate k (suspension, tire, track, bump stop and track segment as if
//! engaged) sqrt(m/k). An explicit integrator (the adaptive Dormand–Prince as much as RK4) needs
//! steps of about the smallest of them, whatever its accuracy: that element is the one to
//! change. The attribution is rough (it looks at one element at a time, not at the coupled
//! modes); [`super::rk4_stable_step`] gives the exact stability limit of the stiffest linear
//! state.

use crate::model::RideModel;
use crate::model::element::ElementKind;
use crate::model::forces::{DamperLaw, ForceLaws, FrictionLaw};
use crate::numeric::linalg;
use serde::Serialize;
use std::fmt;

/// One element's rough time constant.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ElementTimeConstant {
    /// Which element, e.g. `the shock absorber at station 1`.
    pub element: String,
    /// Station it belongs to, 1-based, if any.
    pub station: Option<usize>,
    /// The vehicle-file entry it comes from, if shared with other stations, e.g.
    /// `shock_absorbers[1], fitted at stations 1, 5`.
    pub part_of: Option<String>,
    /// Whether the coefficient is a damping slope c (N·s/m; else a stiffness k, N/m).
    pub damping: bool,
    /// The coefficient per side (one wheel unit): c in N·s/m or k in N/m.
    pub coefficient: f64,
    /// What the coefficient is, e.g. `c = C1`, `c = F/band`, `k`.
    pub coefficient_label: String,
    /// Mass the element moves (effective mass along its row), per side, kg.
    pub mass_kg: f64,
    /// m/c for a damping element, sqrt(m/k) for a spring, s.
    pub time_constant_s: f64,
    /// What to change to make it less stiff.
    pub remedy: String,
}

impl fmt::Display for ElementTimeConstant {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (unit, formula) = if self.damping { ("N·s/m", "m/c") } else { ("N/m", "sqrt(m/k)") };
        let part_of = self.part_of.as_ref().map_or(String::new(), |p| format!("{p}; "));
        write!(
            f,
            "{} ({part_of}{} = {} {unit} per side on the {} kg it moves: time constant {formula} = {} s)",
            self.element,
            self.coefficient_label,
            short(self.coefficient),
            short(self.mass_kg),
            short(self.time_constant_s)
        )
    }
}

/// The time constant of every element of `model` active under `laws`, shortest first.
pub fn time_constants(model: &RideModel, laws: &ForceLaws) -> Vec<ElementTimeConstant> {
    let mass = model.mass_matrix();
    let band = match laws.friction {
        FrictionLaw::Regularized { band_m_per_s } => Some(band_m_per_s),
        _ => None,
    };
    let mut out = Vec::new();
    let small_mass = |m: f64| m < 1.0;
    for e in &model.elements {
        // Effective mass along the row, whole vehicle; per side half of it, as the coefficients.
        let Some(minv_r) = linalg::solve(&mass, &e.row) else { continue };
        let whole = 1.0 / linalg::dot(&e.row, &minv_r);
        if !(whole.is_finite() && whole > 0.0) {
            continue;
        }
        let m = 0.5 * whole;
        let at = e.station.map(|i| i + 1);
        let place = at.map_or(String::new(), |k| format!(" at station {k}"));
        let mass_hint = |m: f64, usual: String| {
            if small_mass(m) {
                format!(
                    "the mass it moves is implausibly small: check stations[*].wheel_mass_kg and the hull's mass and inertia (else {usual})"
                )
            } else {
                usual
            }
        };
        let mut push = |element: (String, Option<&str>), damping: bool, per_side: f64, label: &str, remedy: String| {
            let (element, part_of) = element;
            if !(per_side.is_finite() && per_side > 0.0) {
                return;
            }
            let tau = if damping { m / per_side } else { (m / per_side).sqrt() };
            out.push(ElementTimeConstant {
                element,
                station: at,
                part_of: part_of.map(str::to_string),
                damping,
                coefficient: per_side,
                coefficient_label: label.into(),
                mass_kg: m,
                time_constant_s: tau,
                remedy: mass_hint(m, remedy),
            });
        };
        let field = at.map_or("stations[*]".to_string(), |k| format!("stations[{k}]"));
        match e.kind {
            ElementKind::Suspension { rate } => push(
                (format!("the suspension spring{place}"), None),
                false,
                0.5 * rate,
                "k",
                format!("soften the suspension rate of {field}"),
            ),
            ElementKind::Ground { rate } => push(
                (
                    if model.kind.tracked() {
                        format!("the tire and track pad{place}")
                    } else {
                        format!("the tire{place}")
                    },
                    None,
                ),
                false,
                0.5 * rate,
                "k",
                format!("check {field}.tire_stiffness_n_per_m (and the track's pad stiffness)"),
            ),
            ElementKind::TrackSpan { rate } => {
                let wheels: Vec<usize> =
                    e.row.iter().enumerate().skip(2).filter(|(_, c)| **c != 0.0).map(|(j, _)| j - 1).collect();
                let between = match wheels.as_slice() {
                    [a, b] => format!(" between stations {a} and {b}"),
                    _ => String::new(),
                };
                push(
                    (format!("the track{between}"), None),
                    false,
                    0.5 * rate,
                    "k",
                    "check track.inter_wheel_stiffness_n_per_m".into(),
                )
            }
            ElementKind::BumpStop { rate, .. } if laws.bump_stops => push(
                (format!("the bump stop{place} (engaged)"), None),
                false,
                0.5 * rate,
                "k",
                format!("check the bump-stop rate of {field} (or run without bump stops)"),
            ),
            ElementKind::TrackSegment { rate, .. } if laws.track_segments => push(
                (format!("the free track segment{place} (engaged)"), None),
                false,
                0.5 * rate,
                "k",
                "check the track's leading/trailing segment stiffness (or run without track segments)".into(),
            ),
            ElementKind::Damper { shock_absorber } => {
                let sa = &model.vehicle.shock_absorbers[shock_absorber];
                let number = shock_absorber + 1;
                let fitted = sa.stations.iter().map(|k| k.to_string()).collect::<Vec<_>>().join(", ");
                let which = format!("shock_absorbers[{number}], fitted at stations {fitted}");
                let slopes = [sa.c1_ns_per_m, sa.c2_ns_per_m, sa.c3_ns_per_m, sa.c4_ns_per_m];
                let (k, steepest) =
                    slopes.iter().enumerate().fold((0, 0.0_f64), |b, (k, c)| if *c > b.1 { (k, *c) } else { b });
                match laws.dampers {
                    DamperLaw::Piecewise => push(
                        (format!("the shock absorber{place}"), Some(&which)),
                        true,
                        steepest,
                        &format!("c = C{}", k + 1),
                        format!("reduce shock_absorbers[{number}].c{}_ns_per_m", k + 1),
                    ),
                    DamperLaw::Linear => push(
                        (format!("the shock absorber{place}"), Some(&which)),
                        true,
                        sa.c1_bar(),
                        "c = (C1 + C3)/2",
                        format!("reduce shock_absorbers[{number}].c1_ns_per_m and c3_ns_per_m"),
                    ),
                    DamperLaw::Off => {}
                }
                if let Some(band) = band {
                    push(
                        (
                            format!(
                                "the Coulomb friction of the shock absorber{place}, regularized over ±{} m/s",
                                short(band)
                            ),
                            Some(&which),
                        ),
                        true,
                        sa.friction_n / band,
                        "c = F/band",
                        format!(
                            "widen the friction band (--friction-band, 0.01 m/s by default) or reduce shock_absorbers[{number}].friction_n"
                        ),
                    );
                }
            }
            ElementKind::LinkageFriction { force } => {
                if let Some(band) = band {
                    push(
                        (format!("the linkage friction{place}, regularized over ±{} m/s", short(band)), None),
                        true,
                        0.5 * force / band,
                        "c = F/band",
                        format!(
                            "widen the friction band (--friction-band, 0.01 m/s by default) or reduce {field}.linkage_friction_n"
                        ),
                    );
                }
            }
            _ => {}
        }
    }
    out.sort_by(|a, b| a.time_constant_s.total_cmp(&b.time_constant_s));
    out
}

/// The element of `model` under `laws` with the shortest time constant, if any.
pub fn stiffest_element(model: &RideModel, laws: &ForceLaws) -> Option<ElementTimeConstant> {
    time_constants(model, laws).into_iter().next()
}

/// The cause of a run that could not finish, as far as the model tells: its stiffest element
/// and what an explicit integrator needs for it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Diagnosis {
    /// Simulated time of the run, s.
    pub duration_s: f64,
    /// The element with the shortest time constant.
    pub stiffest: Option<ElementTimeConstant>,
    /// Largest stable RK4 step of the stiffest linear state ([`super::rk4_stable_step`]), s.
    pub rk4_stable_step_s: f64,
    /// The step the run was down to when it stopped, s: the step the error control asked for
    /// (a collapse) or the mean of the stall's last steps; `None` where there is none (a run
    /// refused before it started, a wall-clock limit) or the error estimate was not finite.
    pub step_taken_s: Option<f64>,
    /// Whether the friction law is the ideal F sgn(v), discontinuous where an element sticks.
    pub ideal_friction: bool,
}

/// Steps shorter than this fraction of the stable explicit step are not explained by the
/// model's stiffness: an explicit integrator held by stiffness takes steps of about that step
/// (the adaptive one within a few times it, as its error control hunts at the limit).
const UNEXPLAINED_BELOW: f64 = 0.01;

/// Most RK4 steps a transient may take (its step count is refused beyond this before the run).
pub const RK4_MAX_STEPS: f64 = 1e8;

impl Diagnosis {
    /// The diagnosis as [`fmt::Display`] writes it if the model is stiff — its stable explicit
    /// step, 0.9 × [`Diagnosis::rk4_stable_step_s`], below 20 µs (more than the default 50 000
    /// steps per simulated second of [`super::integrate::Limits`]) — else nothing: a run that
    /// is merely long is not blamed on an element.
    pub fn if_stiff(&self) -> String {
        let limit = 1.0 / super::integrate::Limits::default().max_steps_per_second;
        if 0.9 * self.rk4_stable_step_s < limit { self.to_string() } else { String::new() }
    }

    /// The step the run was down to when it is far below what the model's stiffness needs
    /// (under a hundredth of its stable explicit step): then stiffness is not the cause, and
    /// the stiffest element must not be blamed.
    fn unexplained_step(&self) -> Option<f64> {
        let (taken, stable) = (self.step_taken_s?, 0.9 * self.rk4_stable_step_s);
        (taken.is_finite() && stable.is_finite() && taken < UNEXPLAINED_BELOW * stable).then_some(taken)
    }

    /// What a run does when it stops with steps far below its stiffness limit, and what to
    /// change.
    fn write_not_stiffness(&self, f: &mut fmt::Formatter<'_>, taken: f64) -> fmt::Result {
        let (limit, dt) = (short(self.rk4_stable_step_s), short_down(0.9 * self.rk4_stable_step_s));
        write!(f, ": not the model's stiffness")?;
        if let Some(e) = &self.stiffest {
            write!(f, " (its stiffest element is {})", e.element)?;
        }
        write!(
            f,
            ", which allows explicit steps up to about {limit} s, where the run was down to {} s; ",
            short(taken)
        )?;
        if self.ideal_friction {
            write!(
                f,
                "the ideal friction law (F sgn v, discontinuous at v = 0) makes the error control chatter where a friction element sticks: use the regularized law (--friction regularized, the default; --friction-band) or the fixed-step --integrator rk4 (stable for --dt below about {dt} s; 1e-4 s by default)"
            )
        } else {
            write!(
                f,
                "a discontinuity (an obstacle's face, a contact or bump stop engaging) the error control cannot step over at these tolerances: loosen --atol and --rtol (1e-9 and 1e-6 by default) or use the fixed-step --integrator rk4 (stable for --dt below about {dt} s; 1e-4 s by default)"
            )
        }
    }
}

impl fmt::Display for Diagnosis {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(taken) = self.unexplained_step() {
            return self.write_not_stiffness(f, taken);
        }
        if let Some(e) = &self.stiffest {
            write!(f, ": the stiffest element is {e}; {}", e.remedy)?;
        }
        let h = self.rk4_stable_step_s;
        if h.is_finite() && h > 0.0 {
            let steps = self.duration_s / (0.9 * h);
            write!(
                f,
                "; explicit integrators (the adaptive one and --integrator rk4) need steps below about {} s for this model, {} steps for the {} s run",
                short(h),
                short(steps),
                short(self.duration_s)
            )?;
            if steps <= RK4_MAX_STEPS {
                write!(f, ", or --integrator rk4 --dt {} takes them at a known cost", short_down(0.9 * h))?;
            }
        }
        Ok(())
    }
}

/// A number with 3 significant digits, plain between 0.01 and 1e5, else in e-notation without
/// trailing zeros (1e12, 5.67e-11).
pub fn short(x: f64) -> String {
    if !x.is_finite() {
        return x.to_string();
    }
    let a = x.abs();
    if a == 0.0 || (1e-2..1e5).contains(&a) {
        let digits = if a == 0.0 { 0 } else { (2 - a.log10().floor() as i32).max(0) as usize };
        let s = format!("{x:.digits$}");
        return if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s };
    }
    let s = format!("{x:.2e}");
    match s.split_once('e') {
        Some((mantissa, exponent)) => {
            let mantissa =
                if mantissa.contains('.') { mantissa.trim_end_matches('0').trim_end_matches('.') } else { mantissa };
            format!("{mantissa}e{exponent}")
        }
        None => s,
    }
}

/// `x` rounded down to 2 significant digits, as [`short`] prints it (a step that stays below a
/// limit).
fn short_down(x: f64) -> String {
    if !(x.is_finite() && x > 0.0) {
        return short(x);
    }
    let scale = 10f64.powf(x.log10().floor() - 1.0);
    short((x / scale).floor() * scale)
}

/// A count with thousands separators: 2,000,000.
pub fn count(n: usize) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (k, c) in digits.chars().enumerate() {
        if k > 0 && (digits.len() - k).is_multiple_of(3) {
            out.push(',');
        }
        out.push(c);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_as_written() {
        assert_eq!(short(1e12), "1e12");
        assert_eq!(short(5.6789e-11), "5.68e-11");
        assert_eq!(short(4.135), "4.13");
        assert_eq!(short(56.74), "56.7");
        assert_eq!(short(0.01), "0.01");
        assert_eq!(short(30000.0), "30000");
        assert_eq!(short_down(1.379e-4), "1.3e-4");
        assert_eq!(count(2_000_000), "2,000,000");
        assert_eq!(count(999), "999");
        assert_eq!(count(1000), "1,000");
    }
}
