//! Frequency response of the linear(ized) model (thesis §4.2.2): H(jω) = (K − ω²M + jωC)⁻¹ K_f
//! (eq 4.8 with the inverse where it belongs, docs/thesis-reading.md#frequency-response-inverse).

pub mod linearize;
pub mod request;

use crate::model::LinearModel;
pub use crate::numeric::linalg::C64;
use crate::numeric::linalg::{self, CMatrix, Matrix};
use crate::numeric::simd::{Kernel, widest};

/// Dynamic stiffness K − ω²M + jωC at `frequency_hz`.
pub fn dynamic_stiffness(model: &LinearModel, frequency_hz: f64) -> CMatrix {
    let w = std::f64::consts::TAU * frequency_hz;
    let n = model.mass.nrows();
    CMatrix::from_fn(n, n, |i, j| {
        C64::new(model.stiffness[(i, j)] - w * w * model.mass[(i, j)], w * model.damping[(i, j)])
    })
}

/// Why the frequency response at one frequency could not be solved: the dynamic stiffness
/// K − ω²M + jωC (eq 4.8) is singular to working precision or holds a non-finite entry, or the
/// input the solve was given does not fit (its pattern, spectrum or amplitude; for a spectrum's
/// length or bin width the frequency is the grid's first). Never replaced by a zero response:
/// the caller must report it.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("the frequency response cannot be solved at {} Hz: {}", crate::numbers::compact(*.frequency_hz), .cause)]
pub struct SolveError {
    /// The frequency, Hz.
    pub frequency_hz: f64,
    /// What is wrong with the dynamic stiffness or the input there.
    pub cause: SolveCause,
}

/// What makes the dynamic stiffness K − ω²M + jωC unsolvable at a frequency, or the input of
/// the solve unusable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SolveCause {
    /// Singular to working precision (a pivot of the elimination below 1e-13 of the largest
    /// entry of its own row, where rounding alone would move the solution by 0.2 % or more): an undamped resonance exactly on the frequency, or elements so far out of
    /// proportion (a damping or stiffness many decades above the rest) that the matrix cannot
    /// be solved in double precision.
    Singular,
    /// An entry (or the solution) is not a finite number: a mass, stiffness, damping or input
    /// beyond the floating-point range.
    NonFinite,
    /// The input pattern u has another length than the model's number of road wheels (the
    /// columns of K_f): a wheel would be left without input, or an entry ignored.
    InputLength {
        /// Road wheels of the model.
        wheels: usize,
        /// Entries of the pattern.
        entries: usize,
    },
    /// A spectral input (the statistical linearization's) has another number of values than
    /// the grid has frequency bins.
    SpectrumLength {
        /// Frequency bins of the grid.
        bins: usize,
        /// Values of the input spectrum.
        values: usize,
    },
    /// A spectral input's value at this frequency is negative or not finite.
    SpectrumValue,
    /// The width of the frequency bins of a spectral input is not a positive finite number.
    BinWidth,
    /// The input amplitude of a harmonic linearization is not a positive finite number.
    Amplitude,
}

impl std::fmt::Display for SolveCause {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            SolveCause::Singular => {
                "the dynamic stiffness K − ω²M + jωC is singular to working precision (an undamped resonance \
                 exactly on this frequency, or a damping, stiffness or mass so many decades out of proportion \
                 to the others that double precision cannot solve it); move the frequency, add damping, or \
                 bring the extreme value back towards the physical range"
            }
            SolveCause::NonFinite => {
                "the dynamic stiffness K − ω²M + jωC or its solution is not finite (a mass, stiffness, damping \
                 or input beyond the floating-point range)"
            }
            SolveCause::InputLength { wheels, entries } => {
                return write!(f, "the input pattern has {entries} entries for the model's {wheels} road wheels");
            }
            SolveCause::SpectrumLength { bins, values } => {
                return write!(f, "the input spectrum has {values} values for {bins} frequency bins");
            }
            SolveCause::SpectrumValue => "the input spectrum's value there is negative or not finite",
            SolveCause::BinWidth => "the width of the frequency bins is not a positive finite number",
            SolveCause::Amplitude => "the input amplitude of the linearization is not a positive finite number",
        })
    }
}

impl SolveCause {
    /// [`SolveCause::InputLength`] at `frequency_hz` unless the pattern `u` has an entry for
    /// each of the `wheels` road wheels.
    pub(crate) fn check_input(wheels: usize, u: &[C64], frequency_hz: f64) -> Result<(), SolveError> {
        if u.len() == wheels {
            Ok(())
        } else {
            Err(SolveCause::InputLength { wheels, entries: u.len() }.at(frequency_hz))
        }
    }

    /// This cause at `frequency_hz` (Hz).
    pub fn at(self, frequency_hz: f64) -> SolveError {
        SolveError { frequency_hz, cause: self }
    }
}

/// Frequency response matrix H (N × n): coordinates per unit ground input under each wheel.
/// An error where the dynamic stiffness cannot be solved ([`SolveError`]: an undamped resonance,
/// an ill-conditioned or a non-finite matrix).
///
/// ```
/// use trackride::frequency;
/// use trackride::model::{LinearDamping, ModelKind, RideModel};
/// use trackride::vehicle::Vehicle;
/// let model = RideModel::new(&Vehicle::load("m113a2")?, ModelKind::I)?;
/// let h = frequency::response_matrix(&model.linear(LinearDamping::Nominal), 1.2)?;
/// // One row per coordinate, one column per road wheel.
/// assert_eq!((h.nrows(), h.ncols()), (model.dof(), model.station_count()));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn response_matrix(model: &LinearModel, frequency_hz: f64) -> Result<CMatrix, SolveError> {
    let kf = CMatrix::from_fn(model.input.nrows(), model.input.ncols(), |i, j| C64::new(model.input[(i, j)], 0.0));
    let a = dynamic_stiffness(model, frequency_hz);
    if !(all_finite(a.as_slice()) && all_finite(kf.as_slice())) {
        return Err(SolveCause::NonFinite.at(frequency_hz));
    }
    let h = linalg::solve_complex(&a, &kf).ok_or(SolveCause::Singular.at(frequency_hz))?;
    if all_finite(h.as_slice()) { Ok(h) } else { Err(SolveCause::NonFinite.at(frequency_hz)) }
}

/// Whether every value has a finite real and imaginary part.
fn all_finite(values: &[C64]) -> bool {
    values.iter().all(|z| z.re.is_finite() && z.im.is_finite())
}

/// Response of the coordinates to a unit input at every wheel in phase (the thesis's
/// transmissibility input, §4.6.2): H·[1 … 1]ᵀ. An error at an undamped resonance or where the
/// dynamic stiffness cannot be solved ([`SolveError`]).
pub fn in_phase_response(model: &LinearModel, frequency_hz: f64) -> Result<Vec<C64>, SolveError> {
    let n = model.mass.nrows();
    let h = response_matrix(model, frequency_hz)?;
    Ok((0..n).map(|i| (0..h.ncols()).map(|j| h[(i, j)]).sum()).collect())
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
/// solution of (K − ω²M + jωC) q = K_f u. An error at an undamped resonance or where the
/// dynamic stiffness cannot be solved ([`SolveError`]).
///
/// ```
/// use trackride::frequency::{self, InputPattern};
/// use trackride::model::{LinearDamping, ModelKind, OutputKind, RideModel};
/// use trackride::vehicle::Vehicle;
/// let model = RideModel::new(&Vehicle::load("m113a1")?, ModelKind::II)?;
/// let linear = model.linear(LinearDamping::Nominal);
/// let bounce = model.output_row(OutputKind::HullBounce)?;
/// let u = frequency::input_vector(InputPattern::InPhase, &vec![0.0; model.station_count()], 0.01);
/// let q = frequency::coordinate_response(&linear, 0.01, &u)?;
/// // Far below the first mode the hull follows the ground: transmissibility 1.
/// assert!((frequency::output(&bounce, &q).norm() - 1.0).abs() < 1e-3);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn coordinate_response(model: &LinearModel, frequency_hz: f64, u: &[C64]) -> Result<Vec<C64>, SolveError> {
    // One frequency: the system formed from the model's matrices where they are (a grid's or a
    // linearizer's layout would be a copy made for a single use).
    SolveCause::check_input(model.input.ncols(), u, frequency_hz)?;
    let in_place = InPlace(model);
    by_capacity(
        model.mass.nrows(),
        || in_place.solve::<8>(frequency_hz, u),
        || in_place.solve::<SMALL>(frequency_hz, u),
    )
    .unwrap_or_else(|| Layout::General.coordinate_response(model, frequency_hz, u))
}

/// The result of the stack solver of the capacity a model of `order` coordinates needs:
/// `small()` (capacity 8) up to order 8, `medium()` ([`SMALL`]) up to [`SMALL`], `None` above
/// (the general solver) or where the chosen one gives `None`.
fn by_capacity<R>(order: usize, small: impl FnOnce() -> Option<R>, medium: impl FnOnce() -> Option<R>) -> Option<R> {
    match order {
        0..=8 => small(),
        9..=SMALL => medium(),
        _ => None,
    }
}

/// [`coordinate_response`] at each of `frequencies` (Hz), with the input pattern `pattern(f)` at
/// frequency f: the same responses, bit for bit, with the model's matrices laid out once for
/// the whole grid (as stack arrays) rather than at every frequency. The error of the first
/// frequency (in order) that cannot be solved ([`SolveError`]).
pub fn coordinate_responses(
    model: &LinearModel,
    frequencies: &[f64],
    pattern: impl Fn(f64) -> Vec<C64>,
) -> Result<Vec<Vec<C64>>, SolveError> {
    let layout = Layout::of(model);
    frequencies.iter().map(|&f| layout.coordinate_response(model, f, &pattern(f))).collect()
}

/// A model's fixed matrices laid out for the stack solver of its order ([`DenseModel`] of
/// capacity 8 or [`SMALL`]), or none above [`SMALL`], where the general solver takes the model.
#[derive(Debug, Clone)]
pub(crate) enum Layout {
    /// Order ≤ 8.
    Small(Box<DenseModel<8>>),
    /// Order 9 to [`SMALL`].
    Medium(Box<DenseModel<SMALL>>),
    /// Larger: the general solver.
    General,
}

impl Layout {
    /// K, M, C (`None`: no damping matrix) and K_f laid out for the capacity the order needs.
    pub fn new(stiffness: &Matrix, mass: &Matrix, damping: Option<&Matrix>, input: &Matrix) -> Self {
        let small = || DenseModel::<8>::new(stiffness, mass, damping, input).map(|d| Layout::Small(Box::new(d)));
        let medium = || DenseModel::<SMALL>::new(stiffness, mass, damping, input).map(|d| Layout::Medium(Box::new(d)));
        by_capacity(mass.nrows(), small, medium).unwrap_or(Layout::General)
    }

    /// The linear model's matrices laid out.
    fn of(model: &LinearModel) -> Self {
        Layout::new(&model.stiffness, &model.mass, Some(&model.damping), &model.input)
    }

    /// [`coordinate_response`] of `model`, whose matrices this layout holds.
    fn coordinate_response(&self, model: &LinearModel, frequency_hz: f64, u: &[C64]) -> Result<Vec<C64>, SolveError> {
        SolveCause::check_input(model.input.ncols(), u, frequency_hz)?;
        match self {
            Layout::Small(dense) => dense.solve(frequency_hz, u),
            Layout::Medium(dense) => dense.solve(frequency_hz, u),
            Layout::General => {
                let h = response_matrix(model, frequency_hz)?;
                let q: Vec<C64> = (0..h.nrows()).map(|i| (0..h.ncols()).map(|j| h[(i, j)] * u[j]).sum()).collect();
                // As on the stack: a non-finite input pattern (or an overflow) is an error, not a
                // response.
                if all_finite(&q) { Ok(q) } else { Err(SolveCause::NonFinite.at(frequency_hz)) }
            }
        }
    }
}

/// The matrices K, M, C and K_f of a linear(ized) model copied into stack arrays of capacity N
/// (zero beyond the model's order and its number of wheels), so that the system at each
/// frequency is formed by whole-row arithmetic ([`SmallSystem::load`]) instead of one indexed
/// matrix read per entry. Built once for many frequencies (a grid, or a linearization's
/// iterations).
#[derive(Debug, Clone)]
pub(crate) struct DenseModel<const N: usize> {
    /// Order of the model.
    n: usize,
    /// K, N/m (or N·m/rad).
    stiffness: [[f64; N]; N],
    /// M, kg (or kg·m²).
    mass: [[f64; N]; N],
    /// C, N·s/m; `None`: no damping matrix (the imaginary part starts from zero).
    damping: Option<[[f64; N]; N]>,
    /// K_f, one column per road wheel.
    input: [[f64; N]; N],
}

impl<const N: usize> DenseModel<N> {
    /// The model's matrices laid out; `None` when its order or its number of wheels exceeds N.
    pub fn new(stiffness: &Matrix, mass: &Matrix, damping: Option<&Matrix>, input: &Matrix) -> Option<Self> {
        let n = mass.nrows();
        if !fits::<N>(mass, input) {
            return None;
        }
        let copy = |m: &Matrix| {
            let mut a = [[0.0; N]; N];
            for (i, row) in a.iter_mut().enumerate().take(m.nrows()) {
                for (j, x) in row.iter_mut().enumerate().take(m.ncols()) {
                    *x = m[(i, j)];
                }
            }
            a
        };
        Some(DenseModel {
            n,
            stiffness: copy(stiffness),
            mass: copy(mass),
            damping: damping.map(copy),
            input: copy(input),
        })
    }

    /// [`coordinate_response`] of this model at `frequency_hz` (Hz) for the input pattern `u`.
    pub fn solve(&self, frequency_hz: f64, u: &[C64]) -> Result<Vec<C64>, SolveError> {
        form_and_solve(self, std::f64::consts::TAU * frequency_hz, u, |_| {}).map_err(|cause| cause.at(frequency_hz))
    }
}

/// Whether a model with mass matrix `mass` and input matrix `input` fits a stack system of
/// capacity N (its order and its number of wheels at most N).
fn fits<const N: usize>(mass: &Matrix, input: &Matrix) -> bool {
    mass.nrows() <= N && input.ncols() <= N && input.nrows() == mass.nrows()
}

/// The entries of K, M, C and K_f a system is formed from, zero past the model's order and its
/// wheels: the laid-out arrays of a [`DenseModel`], or a [`LinearModel`]'s matrices read where
/// they are ([`InPlace`]). One formation ([`SmallSystem::load`]) serves both, so a single
/// frequency's response is a grid's bit for bit.
pub(crate) trait Entries<const N: usize> {
    /// Order of the model.
    fn order(&self) -> usize;
    /// K\[i\]\[j\] (j < N).
    fn stiffness(&self, i: usize, j: usize) -> f64;
    /// M\[i\]\[j\] (j < N).
    fn mass(&self, i: usize, j: usize) -> f64;
    /// Whether there is a damping matrix (without one the imaginary part is zero).
    fn damped(&self) -> bool;
    /// C\[i\]\[j\] (j < N).
    fn damping(&self, i: usize, j: usize) -> f64;
    /// K_f\[i\]\[k\] (k < N).
    fn input(&self, i: usize, k: usize) -> f64;
}

impl<const N: usize> Entries<N> for DenseModel<N> {
    #[inline(always)]
    fn order(&self) -> usize {
        self.n
    }
    #[inline(always)]
    fn stiffness(&self, i: usize, j: usize) -> f64 {
        self.stiffness[i][j]
    }
    #[inline(always)]
    fn mass(&self, i: usize, j: usize) -> f64 {
        self.mass[i][j]
    }
    #[inline(always)]
    fn damped(&self) -> bool {
        self.damping.is_some()
    }
    #[inline(always)]
    fn damping(&self, i: usize, j: usize) -> f64 {
        self.damping.as_ref().map_or(0.0, |c| c[i][j])
    }
    #[inline(always)]
    fn input(&self, i: usize, k: usize) -> f64 {
        self.input[i][k]
    }
}

/// A linear model's matrices read in place for one frequency's system.
struct InPlace<'a>(&'a LinearModel);

impl InPlace<'_> {
    /// Entry (i, j) of `m`, zero past its columns (as a [`DenseModel`]'s layout pads).
    #[inline(always)]
    fn entry(m: &Matrix, i: usize, j: usize) -> f64 {
        if j < m.ncols() { m[(i, j)] } else { 0.0 }
    }

    /// [`coordinate_response`] in a system of capacity N; `None` where the model does not fit.
    fn solve<const N: usize>(&self, frequency_hz: f64, u: &[C64]) -> Option<Result<Vec<C64>, SolveError>> {
        if !fits::<N>(&self.0.mass, &self.0.input) {
            return None;
        }
        let w = std::f64::consts::TAU * frequency_hz;
        Some(form_and_solve::<N, _>(self, w, u, |_| {}).map_err(|cause| cause.at(frequency_hz)))
    }
}

impl<const N: usize> Entries<N> for InPlace<'_> {
    #[inline(always)]
    fn order(&self) -> usize {
        self.0.mass.nrows()
    }
    #[inline(always)]
    fn stiffness(&self, i: usize, j: usize) -> f64 {
        Self::entry(&self.0.stiffness, i, j)
    }
    #[inline(always)]
    fn mass(&self, i: usize, j: usize) -> f64 {
        Self::entry(&self.0.mass, i, j)
    }
    #[inline(always)]
    fn damped(&self) -> bool {
        true
    }
    #[inline(always)]
    fn damping(&self, i: usize, j: usize) -> f64 {
        Self::entry(&self.0.damping, i, j)
    }
    #[inline(always)]
    fn input(&self, i: usize, k: usize) -> f64 {
        Self::entry(&self.0.input, i, k)
    }
}

/// Forms the system of `model` at the angular frequency `w` (rad/s) for the input pattern `u`
/// ([`SmallSystem::load`]), lets `adjust` add to it, and solves it ([`SmallSystem::solve`]), all
/// in the copy [`widest`] chooses. One kernel for the three: the system is written and read by
/// the same instructions (four-wide stores read back by four-wide loads; a system formed by the
/// two-wide baseline and read four-wide stalls every load on the store it spans).
#[inline(always)]
pub(crate) fn form_and_solve<const N: usize, E: Entries<N>>(
    model: &E,
    w: f64,
    u: &[C64],
    adjust: impl FnOnce(&mut SmallSystem<N>),
) -> Result<Vec<C64>, SolveCause> {
    /// [`form_and_solve`] as a kernel.
    struct FormAndSolve<'a, const N: usize, E, A>(&'a E, f64, &'a [C64], A);
    impl<const N: usize, E: Entries<N>, A: FnOnce(&mut SmallSystem<N>)> Kernel for FormAndSolve<'_, N, E, A> {
        type Output = Result<Vec<C64>, SolveCause>;
        #[inline(always)]
        fn run(self) -> Self::Output {
            let FormAndSolve(model, w, u, adjust) = self;
            let mut system = SmallSystem::<N>::new(model.order());
            system.load(model, w, u);
            adjust(&mut system);
            system.solve()
        }
    }
    widest(FormAndSolve(model, w, u, adjust))
}

/// Largest system solved on the stack.
pub(crate) const SMALL: usize = 16;

/// A complex linear system A x = b of order n ≤ N on the stack, real and imaginary parts held
/// apart (the elimination's inner loop is then plain real arithmetic over contiguous rows).
#[derive(Debug, Clone)]
pub(crate) struct SmallSystem<const N: usize> {
    /// Order of the system.
    pub n: usize,
    /// Re A (leading n×n block).
    pub re: [[f64; N]; N],
    /// Im A.
    pub im: [[f64; N]; N],
    /// Re b.
    pub b_re: [f64; N],
    /// Im b.
    pub b_im: [f64; N],
}

impl<const N: usize> SmallSystem<N> {
    /// A zero system of order `n` (n ≤ N).
    pub fn new(n: usize) -> Self {
        assert!(n <= N, "a system of order {n} in a SmallSystem of capacity {N}");
        SmallSystem { n, re: [[0.0; N]; N], im: [[0.0; N]; N], b_re: [0.0; N], b_im: [0.0; N] }
    }

    /// Re A = K − ω²M, Im A = ωC (zero without a damping matrix) and b = K_f u at the angular
    /// frequency `w` (rad/s), from the entries of `model` (zero past the order, so whole rows
    /// are computed).
    #[inline(always)]
    pub fn load(&mut self, model: &impl Entries<N>, w: f64, u: &[C64]) {
        debug_assert_eq!(model.order(), self.n);
        let w2 = w * w;
        for i in 0..self.n {
            for j in 0..N {
                self.re[i][j] = model.stiffness(i, j) - w2 * model.mass(i, j);
            }
            if model.damped() {
                for (j, x) in self.im[i].iter_mut().enumerate() {
                    *x = w * model.damping(i, j);
                }
            } else {
                self.im[i] = [0.0; N];
            }
            // Summed from zero in wheel order.
            let mut b = C64::new(0.0, 0.0);
            for (k, uk) in u.iter().enumerate().take(N) {
                b += uk * model.input(i, k);
            }
            (self.b_re[i], self.b_im[i]) = (b.re, b.im);
        }
    }

    /// Gaussian elimination with partial pivoting (squared moduli in the pivot search: no
    /// square roots); the solution x, or the cause of the failure: A singular to working
    /// precision, or a non-finite entry in A, b or x. A system whose entries are so large (or so
    /// small) that their squares would leave the floating-point range is first scaled, A and b
    /// alike, by a power of two (exact: x is unchanged; systems within 1e-140..1e140 are not
    /// touched).
    #[inline(always)]
    pub fn solve(mut self) -> Result<Vec<C64>, SolveCause> {
        let n = self.n;
        let modulus2 = |s: &Self, i: usize, j: usize| s.re[i][j] * s.re[i][j] + s.im[i][j] * s.im[i][j];
        // One pass: every entry finite, and each row's scale (its largest |Re| or |Im|). A pivot
        // is judged against the row it comes from, so a damping many decades above the rest
        // (whose rows dwarf the others) does not make a well-posed wheel row look singular.
        let mut row_scale = [0.0_f64; N];
        for (i, scale) in row_scale.iter_mut().enumerate().take(n) {
            let mut m = 0.0_f64;
            for j in 0..n {
                let (re, im) = (self.re[i][j].abs(), self.im[i][j].abs());
                // `!(x <= MAX)` is also true for NaN.
                if !(re <= f64::MAX && im <= f64::MAX) {
                    return Err(SolveCause::NonFinite);
                }
                // Both finite here: a plain comparison (no NaN case to handle) gives f64::max.
                if re > m {
                    m = re;
                }
                if im > m {
                    m = im;
                }
            }
            if !(self.b_re[i].is_finite() && self.b_im[i].is_finite()) {
                return Err(SolveCause::NonFinite);
            }
            *scale = m;
        }
        let largest = row_scale[..n].iter().fold(0.0_f64, |a, b| a.max(*b));
        if largest > 0.0 && !(1e-140..=1e140).contains(&largest) {
            let factor = 2.0_f64.powi(-largest.log2().round() as i32);
            for i in 0..n {
                for j in 0..n {
                    self.re[i][j] *= factor;
                    self.im[i][j] *= factor;
                }
                self.b_re[i] *= factor;
                self.b_im[i] *= factor;
            }
            for scale in &mut row_scale[..n] {
                *scale *= factor;
            }
        }
        // Squared, as the pivot search compares squared moduli (the largest modulus of a row
        // lies within √2 of its largest |Re| or |Im|).
        let mut row_scale2 = row_scale.map(|x| x * x);
        for col in 0..n {
            let (mut pivot, mut best) = (col, modulus2(&self, col, col));
            for row in col + 1..n {
                let m = modulus2(&self, row, col);
                if m > best {
                    (pivot, best) = (row, m);
                }
            }
            if !(best > 1e-26 * row_scale2[pivot] && best.is_finite()) {
                return Err(SolveCause::Singular);
            }
            if pivot != col {
                self.re.swap(col, pivot);
                self.im.swap(col, pivot);
                self.b_re.swap(col, pivot);
                self.b_im.swap(col, pivot);
                row_scale2.swap(col, pivot);
            }
            // 1 / pivot.
            let (inv_re, inv_im) = (self.re[col][col] / best, -self.im[col][col] / best);
            let (top_re, top_im) = (self.re[col], self.im[col]);
            let (top_b_re, top_b_im) = (self.b_re[col], self.b_im[col]);
            for row in col + 1..n {
                let (a_re, a_im) = (self.re[row][col], self.im[row][col]);
                let (f_re, f_im) = (a_re * inv_re - a_im * inv_im, a_re * inv_im + a_im * inv_re);
                // Over the whole width N: the columns before `col` are no longer read, and those
                // past n stay zero (the top row is zero there), so the live entries get exactly
                // the operations of a loop over col..n, in a loop of fixed length the compiler
                // unrolls and vectorizes.
                let (row_re, row_im) = (&mut self.re[row], &mut self.im[row]);
                for j in 0..N {
                    row_re[j] -= f_re * top_re[j] - f_im * top_im[j];
                    row_im[j] -= f_re * top_im[j] + f_im * top_re[j];
                }
                self.b_re[row] -= f_re * top_b_re - f_im * top_b_im;
                self.b_im[row] -= f_re * top_b_im + f_im * top_b_re;
            }
        }
        let mut x = vec![C64::new(0.0, 0.0); n];
        for row in (0..n).rev() {
            let mut v = C64::new(self.b_re[row], self.b_im[row]);
            for (k, xk) in x.iter().enumerate().skip(row + 1) {
                v -= C64::new(self.re[row][k], self.im[row][k]) * xk;
            }
            x[row] = v / C64::new(self.re[row][row], self.im[row][row]);
        }
        if all_finite(&x) { Ok(x) } else { Err(SolveCause::NonFinite) }
    }
}

/// The output `row · q` of a coordinate response.
pub fn output(row: &[f64], response: &[C64]) -> C64 {
    row.iter().zip(response).map(|(r, h)| h * *r).sum()
}

/// The thesis's frequency grid: 0.1 to 20 Hz by 0.1 Hz (docs/thesis-reading.md#frequency-grid: the
/// published peaks depend on it).
pub fn thesis_grid() -> Vec<f64> {
    grid_points(0.1, 20.0, 0.1)
}

/// 0.5 to 20 Hz by 0.5 Hz: the default grid of harmonic steady states and linearization checks
/// (a frequency response's default is [`thesis_grid`]).
pub fn response_grid() -> Vec<f64> {
    grid_points(0.5, 20.0, 0.5)
}

/// Why a frequency grid cannot be formed ([`linear_grid`], [`log_grid`]).
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum GridError {
    /// A linear grid's start, stop or step is not a finite number, its step is not positive
    /// or its stop is below its start.
    #[error(
        "a frequency grid from {} to {} Hz by {} Hz: need finite start <= stop and step > 0",
        crate::numbers::compact(*start_hz), crate::numbers::compact(*stop_hz), crate::numbers::compact(*step_hz)
    )]
    Linear {
        /// First frequency asked, Hz.
        start_hz: f64,
        /// Last frequency asked, Hz.
        stop_hz: f64,
        /// Step asked, Hz.
        step_hz: f64,
    },
    /// A logarithmic grid's ends are not 0 < start < stop with a finite ratio, or its count is
    /// under 2.
    #[error(
        "a logarithmic frequency grid of {count} points from {} to {} Hz: need 0 < start < stop, a finite ratio stop/start and at least 2 points",
        crate::numbers::compact(*start_hz), crate::numbers::compact(*stop_hz)
    )]
    Log {
        /// First frequency asked, Hz.
        start_hz: f64,
        /// Last frequency asked, Hz.
        stop_hz: f64,
        /// Points asked.
        count: usize,
    },
    /// The grid would hold more than [`MAX_FREQUENCIES`] frequencies.
    #[error("a frequency grid of {count} points: at most {} allowed", MAX_FREQUENCIES)]
    TooMany {
        /// Points the grid would hold (saturated at `usize::MAX`).
        count: usize,
    },
}

/// Most frequencies any grid may hold, those [`linear_grid`] and [`log_grid`] form among them.
pub use request::MAX_FREQUENCIES;

/// start, start + step, … ≤ stop (Hz, within 1e-9 of a step), computed as start + k·step to
/// avoid drift. An error for a start, stop or step that is not finite, a step that is not
/// positive, a stop below the start, or more than [`MAX_FREQUENCIES`] points.
pub fn linear_grid(start: f64, stop: f64, step: f64) -> Result<Vec<f64>, GridError> {
    let finite = start.is_finite() && stop.is_finite() && step.is_finite();
    if !(finite && step > 0.0 && stop >= start) {
        return Err(GridError::Linear { start_hz: start, stop_hz: stop, step_hz: step });
    }
    // A float to integer cast saturates, so a vast count cannot wrap.
    let count = (((stop - start) / step + 1e-9).floor() as usize).saturating_add(1);
    if count > MAX_FREQUENCIES {
        return Err(GridError::TooMany { count });
    }
    Ok(grid_points(start, stop, step))
}

/// [`linear_grid`] for arguments known to be valid (the program's own grids).
pub(crate) fn grid_points(start: f64, stop: f64, step: f64) -> Vec<f64> {
    let count = ((stop - start) / step + 1e-9).floor().max(0.0) as usize + 1;
    (0..count).map(|k| start + k as f64 * step).collect()
}

/// `count` logarithmically spaced frequencies from start to stop (Hz), both included. An
/// error unless 0 < start < stop with a finite ratio stop/start, and 2 ≤ count ≤
/// [`MAX_FREQUENCIES`].
pub fn log_grid(start: f64, stop: f64, count: usize) -> Result<Vec<f64>, GridError> {
    // The ratio of the ends must be finite too (1e-200 to 1e200 overflows it, and the grid
    // would be NaN then infinite).
    if !(start > 0.0 && stop > start && (stop / start).is_finite() && count >= 2) {
        return Err(GridError::Log { start_hz: start, stop_hz: stop, count });
    }
    if count > MAX_FREQUENCIES {
        return Err(GridError::TooMany { count });
    }
    let ratio = (stop / start).ln() / (count - 1) as f64;
    Ok((0..count).map(|k| start * (ratio * k as f64).exp()).collect())
}

/// A peak of a response curve: a local maximum.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Peak {
    /// Frequency of the local maximum, Hz.
    pub frequency_hz: f64,
    /// The value there.
    pub value: f64,
}

/// Upper edge of the thesis's "low" (hull) peak band, Hz.
pub const LOW_BAND_TOP_HZ: f64 = 6.0;
/// Lower edge of the thesis's "high" (road-wheel) peak band, Hz.
pub const HIGH_BAND_BOTTOM_HZ: f64 = 9.0;

/// The largest local maximum of the curve `values(frequencies)` among the grid points with
/// `lo ≤ f ≤ hi`, or `None` when the curve has no local maximum there.
///
/// A local maximum is a grid point above its lower neighbour and not below its upper one *on
/// the whole curve*, so a window edge is a peak only where the curve really turns there, and
/// the first and last grid points (whose outer neighbour is unknown) never are. A curve still
/// falling (or rising) through the whole window has no peak in it: its edge value is not one.
pub fn peak_in(frequencies: &[f64], values: &[f64], lo: f64, hi: f64) -> Option<Peak> {
    let n = frequencies.len().min(values.len());
    (1..n.saturating_sub(1))
        .filter(|&i| frequencies[i] >= lo - 1e-9 && frequencies[i] <= hi + 1e-9)
        .filter(|&i| values[i] > values[i - 1] && values[i] >= values[i + 1])
        .fold(None, |best: Option<Peak>, i| match best {
            Some(b) if b.value >= values[i] => Some(b),
            _ => Some(Peak { frequency_hz: frequencies[i], value: values[i] }),
        })
}

/// The thesis's low (≤ 6 Hz) and high (≥ 9 Hz) peaks of a transmissibility curve (Tables
/// 4.6–4.17), each the largest local maximum in its window ([`peak_in`]), `None` where the
/// window holds no local maximum.
pub fn low_high_peaks(frequencies: &[f64], values: &[f64]) -> (Option<Peak>, Option<Peak>) {
    (
        peak_in(frequencies, values, f64::NEG_INFINITY, LOW_BAND_TOP_HZ),
        peak_in(frequencies, values, HIGH_BAND_BOTTOM_HZ, f64::INFINITY),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A seeded model of order `n` with `wheels` inputs: entries of K, M, C and K_f spread over
    /// twelve decades, signs mixed.
    fn seeded_model(rng: &mut crate::numeric::rng::SplitMix64, n: usize, wheels: usize) -> LinearModel {
        let mut entry = || (rng.next_f64() - 0.5) * 10f64.powf(12.0 * rng.next_f64() - 4.0);
        let mut fill = |rows: usize, cols: usize| Matrix::from_fn(rows, cols, |_, _| entry());
        LinearModel { mass: fill(n, n), damping: fill(n, n), stiffness: fill(n, n), input: fill(n, wheels) }
    }

    /// The copy of the formation and the elimination compiled for AVX2 (chosen at run time
    /// where the processor has it) gives the baseline copy's bits: here the baseline is the
    /// same arithmetic inlined into this test, compiled without AVX2. 2 000 seeded systems of
    /// orders 1 to 16 at frequencies from 0 to 50 Hz, some with an added term as the
    /// linearizer's. (On a processor without AVX2 both are the baseline.)
    #[test]
    fn the_vector_copy_of_the_solver_gives_the_baseline_bits() {
        let mut rng = crate::numeric::rng::SplitMix64::new(17);
        let (mut solved, mut failed) = (0, 0);
        for case in 0..2000 {
            let n = 1 + case % SMALL;
            let wheels = 1 + case % 5;
            let model = seeded_model(&mut rng, n, wheels);
            let u: Vec<C64> = (0..wheels).map(|_| C64::new(rng.next_f64() - 0.5, rng.next_f64() - 0.5)).collect();
            let w = std::f64::consts::TAU * 50.0 * rng.next_f64();
            let extra = rng.next_f64() * 1e3;
            let adjust = |s: &mut SmallSystem<SMALL>| {
                if case % 3 == 0 {
                    s.im[0][0] += w * extra;
                }
            };
            let dense =
                DenseModel::<SMALL>::new(&model.stiffness, &model.mass, Some(&model.damping), &model.input).unwrap();
            let dispatched = form_and_solve(&dense, w, &u, adjust);
            let mut baseline = SmallSystem::<SMALL>::new(n);
            baseline.load(&dense, w, &u);
            adjust(&mut baseline);
            match (dispatched, baseline.solve()) {
                (Ok(x), Ok(y)) => {
                    solved += 1;
                    let bits = |v: &[C64]| v.iter().flat_map(|z| [z.re.to_bits(), z.im.to_bits()]).collect::<Vec<_>>();
                    assert_eq!(bits(&x), bits(&y), "case {case}: x");
                }
                (Err(a), Err(b)) => {
                    failed += 1;
                    assert_eq!(a, b, "case {case}");
                }
                (a, b) => panic!("case {case}: {a:?} against {b:?}"),
            }
        }
        assert!(solved > 1500, "{solved} solved, {failed} failed");
    }

    /// A model of order 17, past the stack solver's capacity: n independent unit oscillators,
    /// one road wheel driving them all.
    fn general_order_model() -> LinearModel {
        let n = SMALL + 1;
        LinearModel {
            mass: Matrix::identity(n, n),
            damping: Matrix::identity(n, n) * 0.1,
            stiffness: Matrix::identity(n, n) * 4.0,
            input: Matrix::from_element(n, 1, 4.0),
        }
    }

    #[test]
    fn the_general_solver_reports_a_non_finite_input_as_the_stack_one_does() {
        let model = general_order_model();
        let q = coordinate_response(&model, 0.01, &[C64::new(1.0, 0.0)]).expect("solvable");
        // Far below resonance every oscillator follows the input: K⁻¹ K_f u = 1.
        assert!(q.iter().all(|z| (z - C64::new(1.0, 0.0)).norm() < 1e-2), "{q:?}");
        let e = coordinate_response(&model, 0.01, &[C64::new(f64::NAN, 0.0)]).expect_err("a NaN input");
        assert_eq!(e.cause, SolveCause::NonFinite, "{e}");
    }

    #[test]
    fn a_curve_falling_through_the_window_has_no_peak_there() {
        // A hull resonance at 1.5 Hz, then a curve still falling at and beyond 9 Hz.
        let f = thesis_grid();
        let v: Vec<f64> = f.iter().map(|&x| 1.0 / (1.0 + (x - 1.5).powi(2))).collect();
        let (low, high) = low_high_peaks(&f, &v);
        assert!(low.is_some_and(|p| (p.frequency_hz - 1.5).abs() < 1e-9), "{low:?}");
        assert_eq!(high, None, "the 9 Hz edge value is not a peak");
    }

    #[test]
    fn the_largest_local_maximum_wins_and_an_edge_counts_only_where_the_curve_turns() {
        let f = [8.8, 8.9, 9.0, 9.1, 9.2, 9.3, 9.4];
        // Turns at 9.0 (the window edge) and again at 9.3 with a smaller value.
        let v = [1.0, 2.0, 3.0, 1.0, 1.5, 2.5, 2.0];
        assert_eq!(peak_in(&f, &v, 9.0, f64::INFINITY), Some(Peak { frequency_hz: 9.0, value: 3.0 }));
        assert_eq!(peak_in(&f, &v, 9.1, f64::INFINITY), Some(Peak { frequency_hz: 9.3, value: 2.5 }));
        // The last grid point is never a peak (its upper neighbour is unknown).
        let rising = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0];
        assert_eq!(peak_in(&f, &rising, 0.0, f64::INFINITY), None);
    }
}
