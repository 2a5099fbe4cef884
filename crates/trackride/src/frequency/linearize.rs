//! Local equivalent linearization (thesis §4.6.1, eqs 4.35–4.54): at each excitation frequency
//! the shock absorbers, Coulomb friction and bump stops are replaced by linear coefficients
//! that depend on the response amplitude across them, iterated to a fixed point.
//!
//! - Shock absorbers (symmetric averaged curve, eq 4.37/4.38): the energy-balance coefficient of
//!   eq 4.47, C* = C̄2 + (C̄1 − C̄2)(2α + sin 2α)/π with α = asin(v_p / v_r) for a relative
//!   velocity amplitude v_r > v_p, C* = C̄1 below (eq 4.40). (Eq 4.47 as printed,
//!   C̄2 + (C̄1 − C̄2)[sin 2ωt1 − sin 2ωt2 + 4ωt1]/2π, is the same expression: ωt2 = π − ωt1.)
//! - Coulomb friction (eq 4.51): C* = F / v_f while v_r < v_f, 4F/(π v_r) beyond; by default
//!   the continuous describing function of the regularized law the time domain uses (same
//!   limits), since eq 4.51 jumps at v_f.
//! - Bump stops (eq 4.53): the thesis's binary contact factor (full stiffness when the relative
//!   displacement amplitude reaches the clearance), or the describing-function stiffness of a
//!   spring with clearance d at amplitude Y > d:
//!   K* = K [1 − (2/π)(asin(d/Y) + (d/Y)√(1 − (d/Y)²))]. The stop acts between hull and wheel,
//!   so it adds no input term; the thesis's input-side matrix K_C of eq 4.53 is not used.
//!
//! The thesis's iteration (steps i–iv: start from C̄1, recompute, repeat) oscillates near the
//! lightly damped wheel resonances; here each update is relaxed, c ← c + λ(c_new − c) with λ
//! halved whenever the residual grows, and the
//! iteration stops when every coefficient changes by less than `tolerance` (relative) or after
//! `max_iterations`, which is then reported as not converged.

use super::{
    C64, DenseModel, InputPattern, Layout, SmallSystem, SolveCause, SolveError, coordinate_response, form_and_solve,
    input_vector, output,
};
use crate::model::element::ElementKind;
use crate::model::{LinearDamping, RideModel};
use crate::numeric::anderson::{ANDERSON_DEPTH, Anderson};
use crate::numeric::linalg::Matrix;
use crate::numeric::parallel::*;
use serde::{Deserialize, Serialize};

/// Equivalent linear damping of a symmetric piecewise damper, N·s/m (eqs 4.40, 4.47), at
/// relative velocity amplitude `v_r` (m/s), with slopes `c1` below and `c2` above the break
/// velocity `v_p`.
pub fn damper_coefficient(c1: f64, c2: f64, v_p: f64, v_r: f64) -> f64 {
    if v_r <= v_p {
        return c1;
    }
    let alpha = (v_p / v_r).asin();
    c2 + (c1 - c2) * (2.0 * alpha + (2.0 * alpha).sin()) / std::f64::consts::PI
}

/// Equivalent viscous coefficient of Coulomb friction of magnitude `force` (N) at velocity
/// amplitude `v_r` (m/s), eq 4.51 as printed: F/v_f inside the band, 4F/(π v_r) beyond. It jumps
/// by 4/π at v_r = v_f, so a fixed point can sit on the jump and the iteration can cycle.
pub fn friction_coefficient_thesis(force: f64, band: f64, v_r: f64) -> f64 {
    if v_r < band { force / band } else { 4.0 * force / (std::f64::consts::PI * v_r) }
}

/// Equivalent viscous coefficient of the regularized Coulomb law the time domain integrates
/// (linear with slope F/v_f inside ± v_f, saturated at F beyond): the exact describing function
/// of a saturation, (F/v_f)(2/π)[asin r + r√(1 − r²)] with r = v_f/v_r for v_r > v_f, F/v_f
/// below. Continuous; equal to eq 4.51's 4F/(π v_r) far beyond the band.
pub fn friction_coefficient(force: f64, band: f64, v_r: f64) -> f64 {
    if v_r <= band {
        return force / band;
    }
    let r = band / v_r;
    force / band * (2.0 / std::f64::consts::PI) * (r.asin() + r * (1.0 - r * r).sqrt())
}

/// How bump stops enter the linearization.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum BumpStopTreatment {
    /// Ignored.
    Off,
    /// The thesis's contact factor: full stiffness once the amplitude reaches the clearance.
    Binary,
    /// Describing-function stiffness of a spring with clearance.
    DescribingFunction,
}

/// Equivalent stiffness of a bump stop of stiffness `k` and clearance `d` at displacement
/// amplitude `y`, N/m.
pub fn bump_stop_stiffness(treatment: BumpStopTreatment, k: f64, d: f64, y: f64) -> f64 {
    match treatment {
        BumpStopTreatment::Off => 0.0,
        BumpStopTreatment::Binary => {
            if y >= d {
                k
            } else {
                0.0
            }
        }
        BumpStopTreatment::DescribingFunction => {
            if y <= d {
                0.0
            } else {
                let r = d / y;
                k * (1.0 - (2.0 / std::f64::consts::PI) * (r.asin() + r * (1.0 - r * r).sqrt()))
            }
        }
    }
}

/// Options of the local equivalent linearization.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LinearizationOptions {
    /// Harmonic input amplitude y0 at the wheels, m.
    pub amplitude_m: f64,
    /// Whether the shock absorbers' break velocity is honoured (eq 4.47); if not, C̄1 throughout.
    pub piecewise_dampers: bool,
    /// Friction velocity band v_f of eq 4.51, m/s.
    pub friction_band_m_per_s: f64,
    /// Use eq 4.51 as printed (discontinuous at v_f) instead of the continuous describing
    /// function of the regularized law.
    pub thesis_friction_switch: bool,
    /// Shock-absorber Coulomb friction at the damped stations.
    pub damper_friction: bool,
    /// Linkage Coulomb friction at every station.
    pub linkage_friction: bool,
    /// Bump stops.
    pub bump_stops: BumpStopTreatment,
    /// Relative change of every coefficient that ends the iteration.
    pub tolerance: f64,
    /// Iteration cap.
    pub max_iterations: usize,
    /// Relaxation of each update: the factor starts at 1, halves whenever the residual grows and
    /// never falls below 0.2 × this value (0 < relaxation ≤ 1).
    pub relaxation: f64,
}

impl Default for LinearizationOptions {
    /// The reading that reproduces Tables 4.10/4.11/4.17 (docs/thesis-reading.md#linearization,
    /// verified by the tests): y0 = 0.0267 m (fitted on Table 4.10 by the tests; an independent
    /// fit found 0.0265), break velocity honoured, v_f = 0.01 m/s, both frictions, bump stops off.
    fn default() -> Self {
        LinearizationOptions {
            amplitude_m: 0.0267,
            piecewise_dampers: true,
            friction_band_m_per_s: 0.01,
            thesis_friction_switch: false,
            damper_friction: true,
            linkage_friction: true,
            bump_stops: BumpStopTreatment::Off,
            tolerance: 1e-6,
            max_iterations: 500,
            relaxation: 0.5,
        }
    }
}

/// Narrowest friction band v_f the linearization takes, m/s: the equivalent damping of a
/// Coulomb friction F is up to F/v_f (eq 4.51), which beyond this leaves the range a solve can
/// resolve (1e-308 m/s made it infinite). The time domain takes narrower bands and stops,
/// naming the friction, when they stall the integration.
pub const MIN_FRICTION_BAND_M_PER_S: f64 = 1e-9;

/// Bins per run of [`Start::Neighbour`].
pub const CHAIN: usize = 25;

/// Where the iteration at each frequency bin starts ([`Linearizer::over_bins`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Start {
    /// From the initial coefficients (the low-velocity slopes, no bump-stop contact), at
    /// every bin: each bin's result is independent of the others.
    Cold,
    /// From the fixed points of the bins below (extrapolated from the last two, by bin: meant
    /// for a grid of even steps, the random response's), within runs
    /// of [`CHAIN`] bins (the first of each run starts cold, and so does a bin whose neighbour
    /// did not converge). For one input amplitude over the grid the neighbouring fixed points
    /// are close, and the iteration takes about half the steps; the results are the same fixed
    /// points to the iteration's tolerance. The runs do not depend on the number of threads,
    /// so neither do the results.
    Neighbour,
}

/// Why [`LinearizationOptions`] cannot be used.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum LinearizationError {
    /// The harmonic input amplitude y0 is not a positive number.
    #[error("the linearization's input amplitude {}", self.reason())]
    Amplitude {
        /// The amplitude given, m.
        amplitude_m: f64,
    },
    /// The friction band v_f is not positive or narrower than [`MIN_FRICTION_BAND_M_PER_S`].
    #[error("the linearization's friction band {}", self.reason())]
    FrictionBand {
        /// The band given, m/s.
        band_m_per_s: f64,
    },
    /// The relative tolerance of the iteration is not a positive number.
    #[error("the linearization's tolerance {}", self.reason())]
    Tolerance {
        /// The tolerance given.
        tolerance: f64,
    },
    /// The relaxation factor lies outside (0, 1].
    #[error("the linearization's relaxation {}", self.reason())]
    Relaxation {
        /// The factor given.
        relaxation: f64,
    },
    /// No iteration allowed.
    #[error("the linearization needs at least one iteration, got max_iterations = 0")]
    NoIterations,
}

impl LinearizationError {
    /// What is wrong, as a predicate with the value: e.g. "must be at least 1e-9 m/s in the
    /// frequency domain, got 1e-12 m/s".
    pub fn reason(&self) -> String {
        use crate::numbers::compact;
        match *self {
            LinearizationError::Amplitude { amplitude_m } => {
                format!("must be positive, got {} m", compact(amplitude_m))
            }
            LinearizationError::FrictionBand { band_m_per_s } => {
                let why = if band_m_per_s.is_finite() && band_m_per_s > 0.0 {
                    format!("at least {} m/s in the frequency domain", compact(MIN_FRICTION_BAND_M_PER_S))
                } else {
                    "positive".to_string()
                };
                format!("must be {why}, got {} m/s", compact(band_m_per_s))
            }
            LinearizationError::Tolerance { tolerance } => format!("must be positive, got {}", compact(tolerance)),
            LinearizationError::Relaxation { relaxation } => {
                format!("must lie in (0, 1], got {}", compact(relaxation))
            }
            LinearizationError::NoIterations => "must allow at least one iteration".to_string(),
        }
    }
}

impl LinearizationOptions {
    /// Checks the options: a positive amplitude (m), a friction band of at least
    /// [`MIN_FRICTION_BAND_M_PER_S`], a positive tolerance, a relaxation in (0, 1] and at least
    /// one iteration.
    ///
    /// ```
    /// use trackride::frequency::linearize::{LinearizationError, LinearizationOptions};
    /// assert_eq!(LinearizationOptions::default().validate(), Ok(()));
    /// let narrow = LinearizationOptions { friction_band_m_per_s: 1e-12, ..LinearizationOptions::default() };
    /// assert_eq!(narrow.validate(), Err(LinearizationError::FrictionBand { band_m_per_s: 1e-12 }));
    /// ```
    pub fn validate(&self) -> Result<(), LinearizationError> {
        let positive = |x: f64| x.is_finite() && x > 0.0;
        if !positive(self.amplitude_m) {
            return Err(LinearizationError::Amplitude { amplitude_m: self.amplitude_m });
        }
        let band = self.friction_band_m_per_s;
        if !(band.is_finite() && band >= MIN_FRICTION_BAND_M_PER_S) {
            return Err(LinearizationError::FrictionBand { band_m_per_s: band });
        }
        if !positive(self.tolerance) {
            return Err(LinearizationError::Tolerance { tolerance: self.tolerance });
        }
        if !(self.relaxation > 0.0 && self.relaxation <= 1.0) {
            return Err(LinearizationError::Relaxation { relaxation: self.relaxation });
        }
        if self.max_iterations == 0 {
            return Err(LinearizationError::NoIterations);
        }
        Ok(())
    }
}

/// An element the linearization replaces.
#[derive(Debug, Clone)]
struct Nonlinear {
    row: Vec<f64>,
    /// The row's non-zero entries (coordinate, coefficient), in coordinate order.
    entries: Vec<(usize, f64)>,
    /// Non-zero products row[a]·row[b] (a, b, product): where the coefficient enters the matrices.
    pairs: Vec<(usize, usize, f64)>,
    law: Equivalent,
}

impl Nonlinear {
    /// The element's relative displacement in the response `q`: [`output`] of its row, summed
    /// over the non-zero entries only (the zero ones add exact zeros to a sum that starts from
    /// zero, so the result is the same to the bit; `q` is finite, as the solver returns it).
    fn output(&self, q: &[C64]) -> C64 {
        self.entries.iter().map(|&(j, r)| q[j] * r).sum()
    }
}

#[derive(Debug, Clone, Copy)]
enum Equivalent {
    /// Whole-vehicle slopes 2C̄1, 2C̄2, break velocity, and 2F_sa.
    Damper { c1: f64, c2: f64, v_p: f64, friction: f64 },
    /// 2F_L.
    Friction { force: f64 },
    /// 2K_b, clearance.
    Stop { rate: f64, clearance: f64 },
}

/// The linearized model at one frequency.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LinearizedPoint {
    /// Frequency, Hz.
    pub frequency_hz: f64,
    /// Coordinate response per metre of input (H·u of the linearized model).
    #[serde(skip)]
    pub response: Vec<C64>,
    /// Whether the iteration converged.
    pub converged: bool,
    /// Iterations used.
    pub iterations: usize,
    /// Equivalent damping of each shock absorber (per side, N·s/m), front to rear.
    pub damper_coefficients: Vec<f64>,
    /// Whether each shock absorber's velocity amplitude exceeds its break velocity.
    pub beyond_break: Vec<bool>,
    /// Whether each bump stop's amplitude reaches its clearance.
    pub bump_contact: Vec<bool>,
}

/// A model prepared for linearization: its fixed matrices and its nonlinear elements.
#[derive(Debug, Clone)]
pub struct Linearizer {
    /// Positions of the road wheels' ground contacts, m (+ ahead), for the input patterns.
    wheels: Vec<f64>,
    mass: Matrix,
    stiffness: Matrix,
    input: Matrix,
    /// The fixed matrices (K and M of the undamped model, K_f) laid out for the stack solver once:
    /// every solve of every iteration starts from them.
    layout: Layout,
    elements: Vec<Nonlinear>,
    options: LinearizationOptions,
}

impl Linearizer {
    /// Prepares `model` (its shock absorbers' C̄1, C̄2 and v_p1, eq 4.37) for the linearization
    /// `options`, which must be valid ([`LinearizationOptions::validate`]: a friction band below
    /// its minimum, say, would give each coefficient an empty range and no fixed point).
    pub fn new(model: &RideModel, options: LinearizationOptions) -> Result<Self, LinearizationError> {
        options.validate()?;
        let lin = model.linear(LinearDamping::Undamped);
        let mut elements = Vec::new();
        for e in &model.elements {
            let law = match e.kind {
                ElementKind::Damper { shock_absorber } => {
                    let sa = &model.vehicle.shock_absorbers[shock_absorber];
                    let friction = if options.damper_friction { 2.0 * sa.friction_n } else { 0.0 };
                    Some(Equivalent::Damper {
                        c1: 2.0 * sa.c1_bar(),
                        c2: 2.0 * sa.c2_bar(),
                        v_p: sa.vp1_m_per_s,
                        friction,
                    })
                }
                ElementKind::LinkageFriction { force } if options.linkage_friction => {
                    Some(Equivalent::Friction { force })
                }
                ElementKind::BumpStop { clearance, rate } if options.bump_stops != BumpStopTreatment::Off => {
                    Some(Equivalent::Stop { rate, clearance })
                }
                _ => None,
            };
            if let Some(law) = law {
                let nz: Vec<(usize, f64)> = e.row.iter().copied().enumerate().filter(|(_, r)| *r != 0.0).collect();
                let pairs = nz.iter().flat_map(|&(a, ra)| nz.iter().map(move |&(b, rb)| (a, b, ra * rb))).collect();
                elements.push(Nonlinear { row: e.row.clone(), entries: nz, pairs, law });
            }
        }
        let wheels = model.contact_points()[..model.station_count()].to_vec();
        let layout = Layout::new(&lin.stiffness, &lin.mass, None, &lin.input);
        Ok(Linearizer { wheels, mass: lin.mass, stiffness: lin.stiffness, input: lin.input, layout, elements, options })
    }

    /// Initial coefficient of each element (damping N·s/m or stiffness N/m): the low-velocity
    /// slope, the friction band slope, no bump-stop contact (step i).
    fn initial(&self) -> Vec<f64> {
        self.elements
            .iter()
            .map(|e| match e.law {
                Equivalent::Damper { c1, friction, .. } => c1 + friction / self.options.friction_band_m_per_s,
                Equivalent::Friction { force } => force / self.options.friction_band_m_per_s,
                Equivalent::Stop { .. } => 0.0,
            })
            .collect()
    }

    /// The range [lowest, highest] each element's equivalent coefficient can take under
    /// `options`: a damper between its two slopes plus up to its friction's band slope, a
    /// friction up to 4/π of its band slope (eq 4.51 just beyond the band), a bump stop from no
    /// contact to its full rate.
    fn ranges(&self, options: &LinearizationOptions) -> Vec<(f64, f64)> {
        let band = options.friction_band_m_per_s;
        let friction_most = |force: f64| 4.0 / std::f64::consts::PI * force / band;
        self.elements
            .iter()
            .map(|e| match e.law {
                Equivalent::Damper { c1, c2, friction, .. } => {
                    let (lo, hi) = if options.piecewise_dampers { (c1.min(c2), c1.max(c2)) } else { (c1, c1) };
                    (lo, hi + friction_most(friction))
                }
                Equivalent::Friction { force } => (0.0, friction_most(force)),
                Equivalent::Stop { rate, .. } => (0.0, rate.max(0.0)),
            })
            .collect()
    }

    /// The linear model for the element coefficients `coeffs`.
    fn assemble(&self, coeffs: &[f64]) -> crate::model::LinearModel {
        let n = self.mass.nrows();
        let mut c = Matrix::zeros(n, n);
        let mut k = self.stiffness.clone();
        for (e, &x) in self.elements.iter().zip(coeffs) {
            let target = if matches!(e.law, Equivalent::Stop { .. }) { &mut k } else { &mut c };
            for (a, ra) in e.row.iter().enumerate().filter(|(_, r)| **r != 0.0) {
                for (b, rb) in e.row.iter().enumerate().filter(|(_, r)| **r != 0.0) {
                    target[(a, b)] += x * ra * rb;
                }
            }
        }
        crate::model::LinearModel { mass: self.mass.clone(), damping: c, stiffness: k, input: self.input.clone() }
    }

    /// Response of the coordinates of the model with element coefficients `coeffs` to the input
    /// pattern `u` at `frequency_hz`: as [`coordinate_response`] of [`Linearizer::assemble`], but
    /// built and solved on the stack (the inner loop of every linearization).
    fn response(&self, coeffs: &[f64], frequency_hz: f64, u: &[C64]) -> Result<Vec<C64>, SolveError> {
        super::SolveCause::check_input(self.input.ncols(), u, frequency_hz)?;
        match &self.layout {
            Layout::Small(dense) => self.response_in(dense, coeffs, frequency_hz, u),
            Layout::Medium(dense) => self.response_in(dense, coeffs, frequency_hz, u),
            Layout::General => coordinate_response(&self.assemble(coeffs), frequency_hz, u),
        }
    }

    /// [`Linearizer::response`] in a [`SmallSystem`] of capacity N loaded from `dense`.
    fn response_in<const N: usize>(
        &self,
        dense: &DenseModel<N>,
        coeffs: &[f64],
        frequency_hz: f64,
        u: &[C64],
    ) -> Result<Vec<C64>, SolveError> {
        let w = std::f64::consts::TAU * frequency_hz;
        let add_elements = |system: &mut SmallSystem<N>| {
            for (e, &x) in self.elements.iter().zip(coeffs) {
                // A bump stop adds stiffness (real part), every other element damping (jω c).
                let (target, factor) = if matches!(e.law, Equivalent::Stop { .. }) {
                    (&mut system.re, x)
                } else {
                    (&mut system.im, w * x)
                };
                for &(i, j, rr) in &e.pairs {
                    target[i][j] += factor * rr;
                }
            }
        };
        form_and_solve(dense, w, u, add_elements).map_err(|cause| cause.at(frequency_hz))
    }

    /// New coefficients from the response (per metre of input) `q` at angular frequency `w`.
    fn update(&self, q: &[C64], w: f64, y0: f64) -> Vec<f64> {
        let friction_coefficient =
            if self.options.thesis_friction_switch { friction_coefficient_thesis } else { friction_coefficient };
        self.elements
            .iter()
            .map(|e| {
                let y = e.output(q).norm() * y0;
                let v = w * y;
                match e.law {
                    Equivalent::Damper { c1, c2, v_p, friction } => {
                        let viscous =
                            if self.options.piecewise_dampers { damper_coefficient(c1, c2, v_p, v) } else { c1 };
                        viscous + friction_coefficient(friction, self.options.friction_band_m_per_s, v)
                    }
                    Equivalent::Friction { force } => {
                        friction_coefficient(force, self.options.friction_band_m_per_s, v)
                    }
                    Equivalent::Stop { rate, clearance } => {
                        bump_stop_stiffness(self.options.bump_stops, rate, clearance, y)
                    }
                }
            })
            .collect()
    }

    /// Linearizes at `frequency_hz` (Hz) for the input pattern `u` (length n, see
    /// [`super::input_vector`]). An error where the linearized model cannot be solved there
    /// ([`SolveError`]; never a zero response).
    pub fn at(&self, frequency_hz: f64, u: &[C64]) -> Result<LinearizedPoint, SolveError> {
        self.at_amplitude(frequency_hz, u, self.options.amplitude_m)
    }

    /// As [`Linearizer::at`] for the input amplitude `amplitude_m` (m) instead of the options';
    /// [`SolveCause::Amplitude`] unless it is positive and finite.
    pub fn at_amplitude(&self, frequency_hz: f64, u: &[C64], amplitude_m: f64) -> Result<LinearizedPoint, SolveError> {
        self.at_amplitude_for(frequency_hz, u, u, amplitude_m)
    }

    /// Linearizes at `frequency_hz` (Hz) for the input pattern `u_linearize` and amplitude
    /// `amplitude_m` (m), then returns the response of that linearized model to `u_response`
    /// (e.g. coefficients from the in-phase input, response to the moving vehicle's input).
    /// An error as soon as a solve of the iteration or the final response fails, and before
    /// any for an amplitude that is not positive and finite ([`SolveCause::Amplitude`]).
    pub fn at_amplitude_for(
        &self,
        frequency_hz: f64,
        u_linearize: &[C64],
        u_response: &[C64],
        amplitude_m: f64,
    ) -> Result<LinearizedPoint, SolveError> {
        Ok(self.point_from(None, frequency_hz, u_linearize, u_response, amplitude_m)?.0)
    }

    /// Linearizes at each frequency of `frequencies` (Hz) for its input pattern `input(f)` and
    /// its amplitude `amplitude(k)` (m, bin k), as [`Linearizer::at_amplitude`] does, every
    /// iteration starting as `start` says (in parallel over the bins, or over runs of
    /// [`CHAIN`] bins). The first failed frequency's error if any fails ([`SolveError`]).
    pub fn over_bins(
        &self,
        frequencies: &[f64],
        input: impl Fn(f64) -> Vec<C64> + Sync,
        amplitude: impl Fn(usize) -> f64 + Sync,
        start: Start,
    ) -> Result<Vec<LinearizedPoint>, SolveError> {
        let run_length = match start {
            Start::Cold => 1,
            Start::Neighbour => CHAIN,
        };
        let runs: Vec<Result<Vec<LinearizedPoint>, SolveError>> = frequencies
            .par_chunks(run_length)
            .enumerate()
            .map(|(run, bins)| {
                // The fixed points of the last two bins, the nearer first.
                let mut last: (Option<Vec<f64>>, Option<Vec<f64>>) = (None, None);
                let mut points = Vec::with_capacity(bins.len());
                let ranges = self.ranges(&self.options);
                for (k, &f) in bins.iter().enumerate() {
                    let u = input(f);
                    let guess = self.predicted(&last, &ranges);
                    let (point, coeffs) =
                        self.point_from(guess.as_deref(), f, &u, &u, amplitude(run * run_length + k))?;
                    // Only a converged fixed point is a start worth taking.
                    last = if point.converged { (Some(coeffs), last.0) } else { (None, None) };
                    points.push(point);
                }
                Ok(points)
            })
            .collect();
        let mut points = Vec::with_capacity(frequencies.len());
        for run in runs {
            points.extend(run?);
        }
        Ok(points)
    }

    /// The start for the next bin from the fixed points of the last two (`last`, the nearer
    /// first): their straight-line extrapolation (about an eighth fewer iterations than the
    /// nearer alone), kept within each coefficient's range; the nearer alone if there is one;
    /// `None` (the cold start) if none.
    fn predicted(&self, last: &(Option<Vec<f64>>, Option<Vec<f64>>), ranges: &[(f64, f64)]) -> Option<Vec<f64>> {
        match last {
            (Some(near), Some(far)) => {
                Some(near.iter().zip(far).zip(ranges).map(|((a, b), &(lo, hi))| (2.0 * a - b).clamp(lo, hi)).collect())
            }
            (near, _) => near.clone(),
        }
    }

    /// As [`Linearizer::at_amplitude_for`], the iteration starting from `start` (the initial
    /// coefficients when `None`): the point and its element coefficients.
    fn point_from(
        &self,
        start: Option<&[f64]>,
        frequency_hz: f64,
        u_linearize: &[C64],
        u_response: &[C64],
        amplitude_m: f64,
    ) -> Result<(LinearizedPoint, Vec<f64>), SolveError> {
        // A zero or negative amplitude would read as the small-amplitude limit, silently.
        if !(amplitude_m.is_finite() && amplitude_m > 0.0) {
            return Err(SolveCause::Amplitude.at(frequency_hz));
        }
        let w = std::f64::consts::TAU * frequency_hz;
        let o = &LinearizationOptions { amplitude_m, ..self.options };
        let mut failed = None;
        let start = start.map_or_else(|| self.initial(), <[f64]>::to_vec);
        let (coeffs, converged, iterations) = self.fixed_point_from(start, o, |coeffs| {
            match self.response(coeffs, frequency_hz, u_linearize) {
                Ok(q) => self.update(&q, w, amplitude_m),
                // No change ends the iteration at once; the failure is returned below.
                Err(e) => {
                    failed = Some(e);
                    coeffs.to_vec()
                }
            }
        });
        if let Some(e) = failed {
            return Err(e);
        }
        let r = self.response(&coeffs, frequency_hz, u_response)?;
        Ok((self.point(frequency_hz, r, &coeffs, converged, iterations, amplitude_m), coeffs))
    }

    fn point(
        &self,
        frequency_hz: f64,
        q: Vec<C64>,
        coeffs: &[f64],
        converged: bool,
        iterations: usize,
        y0: f64,
    ) -> LinearizedPoint {
        let w = std::f64::consts::TAU * frequency_hz;
        let mut damper_coefficients = Vec::new();
        let mut beyond_break = Vec::new();
        let mut bump_contact = Vec::new();
        for (e, c) in self.elements.iter().zip(coeffs) {
            let y = e.output(&q).norm() * y0;
            match e.law {
                Equivalent::Damper { v_p, .. } => {
                    damper_coefficients.push(0.5 * c);
                    beyond_break.push(w * y > v_p);
                }
                Equivalent::Stop { clearance, .. } => bump_contact.push(y >= clearance),
                Equivalent::Friction { .. } => {}
            }
        }
        LinearizedPoint {
            frequency_hz,
            response: q,
            converged,
            iterations,
            damper_coefficients,
            beyond_break,
            bump_contact,
        }
    }

    /// Linearizes at every frequency of `grid` (Hz, in parallel) for the road-wheel input
    /// `pattern`; the first failed frequency's error if any fails ([`SolveError`]).
    pub fn over(&self, grid: &[f64], pattern: InputPattern) -> Result<Vec<LinearizedPoint>, SolveError> {
        let points: Vec<_> = grid.par_iter().map(|&f| self.at(f, &input_vector(pattern, &self.wheels, f))).collect();
        points.into_iter().collect()
    }
}

/// Result of the statistical linearization under a random input.
#[derive(Debug, Clone, PartialEq)]
pub struct StatisticalLinearization {
    /// Coordinate response per unit input at each frequency.
    pub responses: Vec<Vec<C64>>,
    /// Whether the iteration converged.
    pub converged: bool,
    /// Iterations used.
    pub iterations: usize,
    /// Equivalent damping of each shock absorber, per side, N·s/m.
    pub damper_coefficients: Vec<f64>,
    /// rms relative velocity across each shock absorber, m/s.
    pub damper_rms_velocity: Vec<f64>,
    /// Whether each shock absorber's rms velocity exceeds its break velocity.
    pub beyond_break: Vec<bool>,
    /// Whether each bump stop's rms deflection exceeds a third of its clearance (contact in
    /// more than 0.3 % of the time for a Gaussian response).
    pub bump_contact: Vec<bool>,
}

/// E[F(x) x] / σ² for x ~ N(0, σ²): the Gaussian (statistical) equivalent coefficient of a
/// force law F (Simpson's rule over ±8σ; the slope F'(0) as σ → 0).
pub fn gaussian_equivalent(force: &dyn Fn(f64) -> f64, sigma: f64) -> f64 {
    if sigma <= 1e-15 {
        let h = 1e-9;
        return (force(h) - force(-h)) / (2.0 * h);
    }
    let n = 1600;
    let (a, step) = (-8.0, 16.0 / n as f64);
    let mut sum = 0.0;
    for k in 0..=n {
        let x = a + k as f64 * step;
        let weight = if k == 0 || k == n {
            1.0
        } else if k % 2 == 1 {
            4.0
        } else {
            2.0
        };
        sum += weight * force(x * sigma) * x * sigma * (-0.5 * x * x).exp();
    }
    sum * step / 3.0 / (2.0 * std::f64::consts::PI).sqrt() / (sigma * sigma)
}

impl Linearizer {
    /// Statistical (Gaussian) equivalent linearization under a random input: each element's
    /// coefficient is E\[F v\]/E\[v²\] for the Gaussian relative velocity (displacement for bump
    /// stops) whose variance is the integral of its response spectrum over `frequencies`
    /// (bins of width `step_hz`), for the input PSD `input_psd` (m²/Hz, at the first wheel) and
    /// the road-wheel input `pattern` (the wheelbase delays); iterated to a fixed point. An
    /// error as soon as the response at some frequency cannot be solved, and before any, for
    /// a spectrum of another length than the grid, a negative or non-finite spectral value or
    /// a bin width that is not positive and finite ([`SolveError`]).
    pub fn statistical(
        &self,
        frequencies: &[f64],
        step_hz: f64,
        input_psd: &[f64],
        pattern: InputPattern,
    ) -> Result<StatisticalLinearization, SolveError> {
        check_spectrum(frequencies, step_hz, input_psd)?;
        // One hand-over to the thread pool for the whole iteration, rather than one per
        // iteration's parallel loop (each costs a wake-up of the pool's threads).
        crate::numeric::parallel::scope(|_| self.statistical_in_pool(frequencies, step_hz, input_psd, pattern))
    }

    /// [`Linearizer::statistical`], run on a thread of the pool.
    fn statistical_in_pool(
        &self,
        frequencies: &[f64],
        step_hz: f64,
        input_psd: &[f64],
        pattern: InputPattern,
    ) -> Result<StatisticalLinearization, SolveError> {
        let o = &self.options;
        let patterns: Vec<Vec<C64>> = frequencies.iter().map(|&f| input_vector(pattern, &self.wheels, f)).collect();
        let start = self.coarse_start(frequencies, step_hz, input_psd, &patterns);
        let mut responses = Vec::new();
        let mut sigmas = (Vec::new(), Vec::new());
        let mut failed = None;
        let (coeffs, converged, iterations) = self.fixed_point_from(start, o, |coeffs| {
            match self.responses(coeffs, frequencies, &patterns) {
                Ok(r) => responses = r,
                // No change ends the iteration at once; the failure is returned below.
                Err(e) => {
                    failed = Some(e);
                    return coeffs.to_vec();
                }
            }
            sigmas = self.rms(frequencies, step_hz, input_psd, &responses);
            self.gaussian_update(&sigmas.0, &sigmas.1)
        });
        if let Some(e) = failed {
            return Err(e);
        }
        let mut result = StatisticalLinearization {
            responses,
            converged,
            iterations,
            damper_coefficients: Vec::new(),
            damper_rms_velocity: Vec::new(),
            beyond_break: Vec::new(),
            bump_contact: Vec::new(),
        };
        for ((e, c), (sv, sd)) in self.elements.iter().zip(&coeffs).zip(sigmas.0.iter().zip(&sigmas.1)) {
            match e.law {
                Equivalent::Damper { v_p, .. } => {
                    result.damper_coefficients.push(0.5 * c);
                    result.damper_rms_velocity.push(*sv);
                    result.beyond_break.push(*sv > v_p);
                }
                Equivalent::Stop { clearance, .. } => result.bump_contact.push(3.0 * sd > clearance),
                Equivalent::Friction { .. } => {}
            }
        }
        Ok(result)
    }

    /// Responses at every frequency (in parallel) for the coefficients `coeffs`; the error of
    /// the first frequency (in grid order) that cannot be solved.
    fn responses(
        &self,
        coeffs: &[f64],
        frequencies: &[f64],
        patterns: &[Vec<C64>],
    ) -> Result<Vec<Vec<C64>>, SolveError> {
        let solved: Vec<_> = frequencies.par_iter().zip(patterns).map(|(&f, u)| self.response(coeffs, f, u)).collect();
        solved.into_iter().collect()
    }

    /// Starting coefficients of the statistical iteration: its fixed point, to a loose
    /// tolerance, on every `COARSE`-th bin (each standing for `COARSE` bins). Only a warm start:
    /// the iteration on all bins then converges from here in a few steps, to the same fixed point.
    fn coarse_start(&self, frequencies: &[f64], step_hz: f64, input_psd: &[f64], patterns: &[Vec<C64>]) -> Vec<f64> {
        const COARSE: usize = 4;
        if frequencies.len() < 16 * COARSE {
            return self.initial();
        }
        let pick = |v: &[f64]| v.iter().copied().step_by(COARSE).collect::<Vec<f64>>();
        let (f, s) = (pick(frequencies), pick(input_psd));
        let u: Vec<Vec<C64>> = patterns.iter().step_by(COARSE).cloned().collect();
        let loose = LinearizationOptions { tolerance: self.options.tolerance.max(1e-3), ..self.options };
        let step = step_hz * COARSE as f64;
        let mut failed = false;
        let start = self
            .fixed_point(&loose, |coeffs| match self.responses(coeffs, &f, &u) {
                Ok(r) => {
                    let (sv, sd) = self.rms(&f, step, &s, &r);
                    self.gaussian_update(&sv, &sd)
                }
                Err(_) => {
                    failed = true;
                    coeffs.to_vec()
                }
            })
            .0;
        // A failed solve: the cold start, from which the full iteration reports the failure.
        if failed { self.initial() } else { start }
    }

    /// rms relative velocity and displacement of every element.
    fn rms(&self, frequencies: &[f64], step_hz: f64, psd: &[f64], responses: &[Vec<C64>]) -> (Vec<f64>, Vec<f64>) {
        self.elements
            .iter()
            .map(|e| {
                let (mut v2, mut d2) = (0.0, 0.0);
                for ((f, q), s) in frequencies.iter().zip(responses).zip(psd) {
                    let y2 = e.output(q).norm_sqr() * s * step_hz;
                    d2 += y2;
                    v2 += y2 * (std::f64::consts::TAU * f).powi(2);
                }
                (v2.sqrt(), d2.sqrt())
            })
            .unzip()
    }

    /// Gaussian equivalent coefficients in closed form. For a zero-mean Gaussian x and an
    /// odd, piecewise-linear law F, E[F(x) x]/σ² = E[F'(x)] (Price's theorem): the slope of each
    /// piece weighted by the probability of being on it, P(|x| < a) = erf(a/(σ√2)). So the
    /// damper gives C̄2 + (C̄1 − C̄2) erf(v_p/(σ√2)), the regularized friction
    /// (F/v_f) erf(v_f/(σ√2)) and the bump stop K erfc(d/(σ√2)); [`gaussian_equivalent`]
    /// integrates the same expectations numerically (the tests compare the two).
    fn gaussian_update(&self, sigma_v: &[f64], sigma_d: &[f64]) -> Vec<f64> {
        let band = self.options.friction_band_m_per_s;
        let inside = |limit: f64, sigma: f64| {
            if sigma > 0.0 || sigma.is_nan() {
                libm::erf(limit / (sigma * std::f64::consts::SQRT_2))
            } else {
                f64::from(u8::from(limit > 0.0))
            }
        };
        self.elements
            .iter()
            .zip(sigma_v.iter().zip(sigma_d))
            .map(|(e, (&sv, &sd))| match e.law {
                Equivalent::Damper { c1, c2, v_p, friction } => {
                    let viscous = if self.options.piecewise_dampers { c2 + (c1 - c2) * inside(v_p, sv) } else { c1 };
                    viscous + friction / band * inside(band, sv)
                }
                Equivalent::Friction { force } => force / band * inside(band, sv),
                Equivalent::Stop { rate, clearance } => rate * (1.0 - inside(clearance, sd)),
            })
            .collect()
    }
}

impl Linearizer {
    /// Iterates c ← g(c) from the initial coefficients (Anderson-accelerated) until every
    /// coefficient changes by less than the tolerance or the cap is reached: (coefficients,
    /// converged, iterations).
    fn fixed_point(&self, o: &LinearizationOptions, g: impl FnMut(&[f64]) -> Vec<f64>) -> (Vec<f64>, bool, usize) {
        self.fixed_point_from(self.initial(), o, g)
    }

    /// As [`Linearizer::fixed_point`], from the coefficients `start`.
    fn fixed_point_from(
        &self,
        start: Vec<f64>,
        o: &LinearizationOptions,
        mut g: impl FnMut(&[f64]) -> Vec<f64>,
    ) -> (Vec<f64>, bool, usize) {
        let mut coeffs = start;
        let ranges = self.ranges(o);
        let mut history = Anderson::new(ANDERSON_DEPTH);
        for iterations in 1..=o.max_iterations {
            let target = g(&coeffs);
            if max_relative_change(&coeffs, &target) < o.tolerance {
                return (target, true, iterations);
            }
            coeffs = history.next(&coeffs, &target, o.relaxation);
            // The accelerated step extrapolates and can leave the coefficients' physical range
            // by many decades (2e17 N·s/m of friction damping seen), which makes the next solve
            // singular: keep every iterate within the range its equivalent can take.
            for (c, &(lo, hi)) in coeffs.iter_mut().zip(&ranges) {
                *c = c.clamp(lo, hi);
            }
        }
        (coeffs, false, o.max_iterations)
    }
}

/// A spectral input's [`SolveError`], if any: its length against the grid's, each value (≥ 0,
/// finite), the bin width (> 0, finite).
fn check_spectrum(frequencies: &[f64], step_hz: f64, input_psd: &[f64]) -> Result<(), SolveError> {
    let first = frequencies.first().copied().unwrap_or(0.0);
    if input_psd.len() != frequencies.len() {
        return Err(SolveCause::SpectrumLength { bins: frequencies.len(), values: input_psd.len() }.at(first));
    }
    if let Some((&f, _)) = frequencies.iter().zip(input_psd).find(|(_, s)| !(s.is_finite() && **s >= 0.0)) {
        return Err(SolveCause::SpectrumValue.at(f));
    }
    if !(step_hz.is_finite() && step_hz > 0.0) {
        return Err(SolveCause::BinWidth.at(first));
    }
    Ok(())
}

/// Largest relative difference between two coefficient vectors; NaN if any is NaN (so that a
/// non-finite update never counts as converged: `f64::max` would pass over it).
fn max_relative_change(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).fold(0.0_f64, |m, (x, y)| {
        let d = (x - y).abs() / x.abs().max(y.abs()).max(1e-12);
        if d > m || d.is_nan() { d } else { m }
    })
}

/// Dot product helper re-exported for callers that map outputs.
pub fn amplitude(row: &[f64], point: &LinearizedPoint) -> f64 {
    output(row, &point.response).norm()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The warm start of the statistical iteration (its fixed point on every fourth bin) leads
    /// to the fixed point the cold start from the low-velocity slopes reaches: the same
    /// coefficients to the iteration's tolerance, for the A1 and A2 in Models I and IV.
    #[test]
    fn warm_and_cold_starts_reach_one_statistical_fixed_point() {
        use crate::frequency::{InputPattern, input_vector};
        use crate::model::{ModelKind, RideModel};
        use crate::terrain::spectrum::TerrainSpectrum;
        use crate::vehicle::Vehicle;
        let pasture = TerrainSpectrum::named("pasture").expect("terrain");
        for (vehicle, kind) in [("m113a1", ModelKind::I), ("m113a2", ModelKind::IV)] {
            let model = RideModel::new(&Vehicle::load(vehicle).expect("preset"), kind).expect("model");
            let lin = Linearizer::new(&model, LinearizationOptions::default()).unwrap();
            let (v, step) = (15.0 / 3.6, 0.1);
            let f = super::super::grid_points(step, 20.0, step);
            let psd: Vec<f64> = f.iter().map(|&x| pasture.temporal_psd(x, v)).collect();
            let wheels: Vec<f64> = model.contact_points()[..model.station_count()].to_vec();
            let patterns: Vec<Vec<C64>> =
                f.iter().map(|&x| input_vector(InputPattern::Moving { speed_m_per_s: v }, &wheels, x)).collect();
            let warm = lin.coarse_start(&f, step, &psd, &patterns);
            assert_ne!(warm, lin.initial(), "{vehicle} {kind}: the warm start is used");
            let solve = |start: Vec<f64>| {
                lin.fixed_point_from(start, &lin.options, |c| {
                    let (sv, sd) = lin.rms(&f, step, &psd, &lin.responses(c, &f, &patterns).expect("solved"));
                    lin.gaussian_update(&sv, &sd)
                })
            };
            let ((a, ok_a, _), (b, ok_b, _)) = (solve(warm), solve(lin.initial()));
            assert!(ok_a && ok_b, "{vehicle} {kind}: converged");
            assert!(max_relative_change(&a, &b) < 1e-5, "{vehicle} {kind}: {a:?} vs {b:?}");
        }
    }

    /// E[F(x) x]/σ² for Gaussian x by Simpson's rule on 400 000 intervals over ±9σ (fine
    /// enough to resolve a kink at 0.01σ).
    fn fine_expectation(force: &dyn Fn(f64) -> f64, sigma: f64) -> f64 {
        let n = 400_000;
        let step = 18.0 / n as f64;
        let sum: f64 = (0..=n)
            .map(|k| {
                let x = -9.0 + k as f64 * step;
                let w = if k == 0 || k == n { 1.0 } else { f64::from(2 + 2 * u8::from(k % 2 == 1)) };
                w * force(x * sigma) * x * (-0.5 * x * x).exp()
            })
            .sum();
        sum * step / 3.0 / (2.0 * std::f64::consts::PI).sqrt() / sigma
    }

    /// The closed forms of the statistical update (Price's theorem) equal the numerical
    /// expectation E[F v]/E[v²] of each force law over a Gaussian velocity (displacement), from far
    /// inside the linear range to far beyond the break; so does `gaussian_equivalent` to 1e-4.
    #[test]
    fn closed_form_gaussian_coefficients_match_the_integral() {
        let (c1, c2, v_p, band, force, rate, clearance) = (45_000.0, 9_000.0, 0.4, 0.01, 444.8, 3.0e5, 0.12);
        let inside = |a: f64, s: f64| libm::erf(a / (s * std::f64::consts::SQRT_2));
        for sigma in [1e-4, 3e-3, 0.02, 0.1, 0.4, 1.0, 3.0] {
            let damper = |v: f64| if v.abs() <= v_p { c1 * v } else { (c1 * v_p + c2 * (v.abs() - v_p)) * v.signum() };
            let friction = |v: f64| force * (v / band).clamp(-1.0, 1.0);
            let stop = |d: f64| crate::model::forces::bump_stop_force(clearance, rate, d);
            let laws: [(&dyn Fn(f64) -> f64, f64); 3] = [
                (&damper, c2 + (c1 - c2) * inside(v_p, sigma)),
                (&friction, force / band * inside(band, sigma)),
                (&stop, rate * (1.0 - inside(clearance, sigma))),
            ];
            for (law, closed) in laws {
                let (fine, coarse) = (fine_expectation(law, sigma), gaussian_equivalent(law, sigma));
                let scale = fine.abs().max(1e-9 * rate);
                assert!((fine - closed).abs() <= 1e-8 * scale, "sigma {sigma}: {fine} vs {closed}");
                assert!((coarse - closed).abs() <= 1e-4 * scale, "sigma {sigma}: {coarse} vs {closed}");
            }
        }
    }
}
