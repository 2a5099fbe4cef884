//! Time integrators: the thesis's fixed-step classical Runge–Kutta (RK4, §4.2.1) and an
//! adaptive Dormand–Prince 5(4) with error control, landing on known time events (obstacle
//! edges) and locating state events (force-law kinks: break velocities, bump-stop contact,
//! friction band edges, lift-off) so that no step straddles one (to the location's precision).
//!
//! Both feed an observer at the requested output times. The adaptive method lands a step on
//! each of them by default; with [`Schedule::dense`] it samples them on its steps' dense output
//! instead (Shampine's fourth-order interpolant, Hairer's `contd5`) and locates the kinks by the
//! Illinois variant of regula falsi instead of bisection. Between RK4's steps the samples are
//! cubic Hermite interpolants (from the states and derivatives at both ends).
//!
//! A run that cannot finish stops with a [`Halt`] instead of running for hours: the adaptive
//! step may not collapse below a minimum, the adaptive integrator may not sustain more than a
//! set number of its own steps per simulated second, and an optional wall-clock limit applies
//! to both methods (see [`Limits`]). A monitor receives the [`Progress`] of a run every
//! [`PROGRESS_EVERY`] steps, for a progress display.

use serde::Serialize;
use std::ops::ControlFlow;
use std::time::Instant;

/// A first-order system y' = f(t, y).
pub trait OdeSystem {
    /// Dimension of y.
    fn dim(&self) -> usize;
    /// Writes f(t, y) into `dy`.
    fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64]);
    /// Values of the switching functions at (t, y): a sign change between two states marks
    /// a kink of the right-hand side. Default: none.
    fn switching(&self, _t: f64, _y: &[f64], _out: &mut Vec<f64>) {}
    /// The switching functions `which` (indices into [`OdeSystem::switching`]'s values) at
    /// (t, y), each written at its index of `out`, which is left holding at least the largest
    /// of them (the other entries are unspecified). Event location evaluates only the
    /// functions that changed sign. Default: every function, as [`OdeSystem::switching`].
    fn switching_some(&self, t: f64, y: &[f64], _which: &[usize], out: &mut Vec<f64>) {
        out.clear();
        self.switching(t, y, out);
    }
}

/// Which integrator, with its parameters.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum Method {
    /// Classical fourth-order Runge–Kutta with fixed step `dt` (s).
    Rk4 {
        /// Step, s.
        dt: f64,
    },
    /// Dormand–Prince 5(4) with relative tolerance `rtol`, absolute tolerance `atol` (state
    /// units: m, rad, m/s, rad/s) and optional state-event location.
    Adaptive {
        /// Relative tolerance.
        rtol: f64,
        /// Absolute tolerance.
        atol: f64,
        /// Largest step, s.
        max_step: f64,
        /// Whether to locate kinks of the right-hand side (recommended).
        events: bool,
    },
}

/// Counters of one integration.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct Stats {
    /// Accepted steps.
    pub steps: usize,
    /// Rejected steps (adaptive).
    pub rejected: usize,
    /// Right-hand-side evaluations.
    pub rhs_evaluations: usize,
    /// State events located (adaptive).
    pub events: usize,
}

/// Caps on the work of one integration, so that a run which cannot finish stops with a
/// [`Halt`] naming why.
///
/// The adaptive method's own steps are those that do not end at a landing time (an output
/// sample or an obstacle edge), counted with the rejected ones. They are checked over a window
/// of the last [`Limits::window_steps`] of them (sliding by a sixteenth of it): a window that
/// advances the simulated time by less than `window_steps / max_steps_per_second` stops the
/// run. So at most `window_steps + max_steps_per_second × t_end` own steps are taken (with the
/// defaults 100 000 + 50 000 per simulated second: 306 500 for a 4.13 s crossing of the
/// 20.32 cm semicircle at 15 km/h, which takes 5 847 steps in all, most of them landing on its
/// 4 135 samples), plus one step per landing time, and a stiff run stops after the first window
/// (about 100 000 steps, 1–2 s of computing) however long its duration. The standard runs take at most 4 000 steps per simulated second (tight
/// tolerances included), a twelfth of the cap.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Limits {
    /// Smallest step the adaptive error control may ask for after a rejection, relative to the
    /// simulated time: below `min_step_relative × t_end` (s) the run stops with
    /// [`Halt::StepTooSmall`]. Default 1e-12 (4e-12 s for a 4 s run).
    pub min_step_relative: f64,
    /// Largest sustained rate of the adaptive method's own steps, per simulated second (1/s).
    /// Default 50 000 (a mean step of 20 µs; the standard runs' mean step is 0.25–0.7 ms).
    pub max_steps_per_second: f64,
    /// Own steps per window of the rate check (a multiple of 16). Default 100 000.
    pub window_steps: usize,
    /// Wall-clock limit of the integration, s (both methods); `None`, the default: none.
    pub max_wall_s: Option<f64>,
}

impl Default for Limits {
    /// Minimum step 1e-12 of the duration, at most 50 000 own steps per simulated second over
    /// windows of 100 000 steps, no wall-clock limit.
    fn default() -> Self {
        Limits { min_step_relative: 1e-12, max_steps_per_second: 5e4, window_steps: 100_000, max_wall_s: None }
    }
}

impl Limits {
    /// No limits at all (for comparisons; a run that cannot finish then runs forever).
    pub fn none() -> Self {
        Limits {
            min_step_relative: 0.0,
            max_steps_per_second: f64::INFINITY,
            window_steps: usize::MAX,
            max_wall_s: None,
        }
    }
}

/// How far a run has got, for a progress display.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Progress {
    /// Simulated time reached, s.
    pub time_s: f64,
    /// Simulated time at the end of the run, s.
    pub end_s: f64,
    /// Accepted steps so far.
    pub steps: usize,
    /// Wall-clock time since the integration started, s.
    pub elapsed_s: f64,
}

/// Steps (accepted or rejected) between two calls of the monitor.
pub const PROGRESS_EVERY: usize = 1024;

/// Receives the progress of a run every [`PROGRESS_EVERY`] steps; [`ControlFlow::Break`]
/// stops the run with [`Halt::Interrupted`] (a caller's cancellation, e.g. Ctrl-C in Python).
pub type Monitor<'a> = dyn FnMut(&Progress) -> ControlFlow<()> + 'a;

/// A monitor that lets every run finish.
pub fn unmonitored(_: &Progress) -> ControlFlow<()> {
    ControlFlow::Continue(())
}

/// Where and how the adaptive method stalled ([`Halt::TooManySteps`]): more of its own steps
/// per simulated second than [`Limits::max_steps_per_second`] over a window of
/// [`Limits::window_steps`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stall {
    /// Time, s.
    pub time: f64,
    /// Accepted steps until then.
    pub steps: usize,
    /// Own steps in the window (accepted and rejected).
    pub window_steps: usize,
    /// Simulated time the window advanced, s.
    pub window_s: f64,
    /// Own steps in the last sixteenth of the window.
    pub recent_steps: usize,
    /// Simulated time they advanced, s.
    pub recent_s: f64,
    /// The limit, 1/s.
    pub max_steps_per_second: f64,
}

/// Why an integration stopped early. (The time-domain analyses report it as a
/// [`super::TransientError`], with a diagnosis of the model's stiffest element.)
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Halt {
    /// The state became non-finite or exceeded `limit` at time `time`.
    #[error("the integration diverged at t = {time} s")]
    Diverged {
        /// Time, s.
        time: f64,
    },
    /// The adaptive step fell below the minimum of [`Limits::min_step_relative`] at `time`.
    #[error(
        "the adaptive step fell to {step_s} s, below its minimum of {min_step_s} s, at t = {time} s after {steps} steps"
    )]
    StepTooSmall {
        /// Time, s.
        time: f64,
        /// The step the error control asked for, s (NaN if the error was not finite).
        step_s: f64,
        /// The minimum step, s.
        min_step_s: f64,
        /// Accepted steps until then.
        steps: usize,
    },
    /// The adaptive method took more of its own steps per simulated second than
    /// [`Limits::max_steps_per_second`] over a window of [`Limits::window_steps`].
    #[error(
        "the adaptive method took {} steps for {} s of simulated time, more than {} per second, at t = {} s",
        .0.window_steps, .0.window_s, .0.max_steps_per_second, .0.time
    )]
    TooManySteps(Stall),
    /// The monitor asked the run to stop ([`Monitor`]).
    #[error("the run was interrupted at t = {time} s after {steps} steps")]
    Interrupted {
        /// Time, s.
        time: f64,
        /// Accepted steps until then.
        steps: usize,
    },
    /// The wall-clock limit [`Limits::max_wall_s`] was reached.
    #[error("the wall-clock limit of {limit_s} s was reached at t = {time} s after {steps} steps")]
    WallClock {
        /// Time, s.
        time: f64,
        /// Accepted steps until then.
        steps: usize,
        /// Wall-clock time, s.
        elapsed_s: f64,
        /// The limit, s.
        limit_s: f64,
    },
}

/// Receives (t, y, y') at each output time.
pub type Observer<'a> = dyn FnMut(f64, &[f64], &[f64]) + 'a;

/// When to report and where to land.
#[derive(Debug, Clone, Copy)]
pub struct Schedule<'a> {
    /// Output times, increasing, in [0, t_end].
    pub outputs: &'a [f64],
    /// Times the adaptive method must land on (known discontinuities of the input).
    pub stops: &'a [f64],
    /// Bound on |y_i|: beyond it (or non-finite) the run stops as diverged.
    pub limit: f64,
    /// The adaptive method samples the outputs on its steps' dense output (Shampine's
    /// fourth-order interpolant of Dormand–Prince, free of extra stages) instead of landing on
    /// them: the step size follows the error control alone.
    pub dense: bool,
}

/// Integrates from t = 0, y0 to `t_end`, calling `observe(t, y, dy)` at each output time,
/// under the default [`Limits`].
pub fn integrate<S: OdeSystem>(
    sys: &S,
    y0: &[f64],
    t_end: f64,
    method: Method,
    schedule: &Schedule,
    observe: &mut Observer,
) -> Result<Stats, Halt> {
    integrate_limited(sys, y0, t_end, method, schedule, &Limits::default(), observe, &mut unmonitored)
}

/// As [`integrate`], under `limits`, calling `monitor` with the progress every
/// [`PROGRESS_EVERY`] steps.
#[allow(clippy::too_many_arguments)]
pub fn integrate_limited<S: OdeSystem>(
    sys: &S,
    y0: &[f64],
    t_end: f64,
    method: Method,
    schedule: &Schedule,
    limits: &Limits,
    observe: &mut Observer,
    monitor: &mut Monitor,
) -> Result<Stats, Halt> {
    let (outputs, stops, limit) = (schedule.outputs, schedule.stops, schedule.limit);
    let mut run = Run::new(sys, y0, outputs, limit);
    run.guard = Guard::new(*limits, t_end);
    run.dense = schedule.dense && matches!(method, Method::Adaptive { .. });
    match method {
        Method::Rk4 { dt } => run.rk4(t_end, dt, observe, monitor)?,
        Method::Adaptive { rtol, atol, max_step, events } => {
            run.rtol = rtol;
            run.atol = atol;
            run.dopri(t_end, max_step, events, stops, (observe, monitor))?
        }
    }
    Ok(run.stats)
}

struct Run<'a, S: OdeSystem> {
    sys: &'a S,
    t: f64,
    y: Vec<f64>,
    f: Vec<f64>,
    outputs: &'a [f64],
    next_output: usize,
    limit: f64,
    stats: Stats,
    rtol: f64,
    atol: f64,
    stages: Vec<Vec<f64>>,
    /// Outputs from the dense output instead of landing on them ([`Schedule::dense`]).
    dense: bool,
    guard: Guard,
    /// The trial step's end state and its derivative, evaluated at `f1_time`.
    y1: Vec<f64>,
    f1: Vec<f64>,
    f1_time: f64,
    /// Work space of the samples (state, derivative) and of the dense output's quartic term.
    sample: (Vec<f64>, Vec<f64>),
    quartic: Vec<f64>,
}

/// Enforces the [`Limits`] and calls the monitor.
struct Guard {
    limits: Limits,
    t_end: f64,
    started: Instant,
    /// Steps attempted (accepted and rejected), for the monitor's period.
    attempts: usize,
    /// Own steps of the adaptive method (not ending at a landing time).
    own: usize,
    /// (own steps, time) every sixteenth of a window, the last 17 of them.
    marks: std::collections::VecDeque<(usize, f64)>,
}

impl Guard {
    fn new(limits: Limits, t_end: f64) -> Self {
        let marks = std::collections::VecDeque::from([(0, 0.0)]);
        Guard { limits, t_end, started: Instant::now(), attempts: 0, own: 0, marks }
    }

    /// Counts one attempted step at time `t` (after `steps` accepted ones), `own` if it is one
    /// of the adaptive method's own; every [`PROGRESS_EVERY`] attempts reports the progress and
    /// checks the wall clock.
    fn attempt(&mut self, t: f64, steps: usize, own: bool, monitor: &mut Monitor) -> Result<(), Halt> {
        self.attempts += 1;
        if own {
            self.own += 1;
            let sub = (self.limits.window_steps / 16).max(1);
            if self.own.is_multiple_of(sub) {
                let (recent_own, recent_t) = self.marks.back().copied().unwrap_or((0, 0.0));
                self.marks.push_back((self.own, t));
                if self.marks.len() > 17 {
                    self.marks.pop_front();
                }
                let (first_own, first_t) = self.marks.front().copied().unwrap_or((0, 0.0));
                let (window_steps, window_s) = (self.own - first_own, t - first_t);
                if window_steps >= 16 * sub && window_s * self.limits.max_steps_per_second < window_steps as f64 {
                    return Err(Halt::TooManySteps(Stall {
                        time: t,
                        steps,
                        window_steps,
                        window_s,
                        recent_steps: self.own - recent_own,
                        recent_s: t - recent_t,
                        max_steps_per_second: self.limits.max_steps_per_second,
                    }));
                }
            }
        }
        if self.attempts.is_multiple_of(PROGRESS_EVERY) {
            let elapsed_s = self.started.elapsed().as_secs_f64();
            if monitor(&Progress { time_s: t, end_s: self.t_end, steps, elapsed_s }).is_break() {
                return Err(Halt::Interrupted { time: t, steps });
            }
            if let Some(limit_s) = self.limits.max_wall_s.filter(|l| elapsed_s > *l) {
                return Err(Halt::WallClock { time: t, steps, elapsed_s, limit_s });
            }
        }
        Ok(())
    }

    /// The smallest step the error control may ask for, s.
    fn min_step(&self) -> f64 {
        self.limits.min_step_relative * self.t_end
    }
}

impl<'a, S: OdeSystem> Run<'a, S> {
    fn new(sys: &'a S, y0: &[f64], outputs: &'a [f64], limit: f64) -> Self {
        let mut f = vec![0.0; y0.len()];
        sys.rhs(0.0, y0, &mut f);
        Run {
            sys,
            t: 0.0,
            y: y0.to_vec(),
            f,
            outputs,
            next_output: 0,
            limit,
            stats: Stats { rhs_evaluations: 1, ..Stats::default() },
            rtol: 1e-6,
            atol: 1e-9,
            stages: Vec::new(),
            guard: Guard::new(Limits::none(), 0.0),
            dense: false,
            y1: vec![0.0; y0.len()],
            f1: vec![0.0; y0.len()],
            f1_time: f64::NAN,
            sample: (vec![0.0; y0.len()], vec![0.0; y0.len()]),
            quartic: vec![0.0; y0.len()],
        }
    }

    /// Emits every output time in (t, t1] (and t = 0 at the start) by Hermite interpolation, or
    /// on the dense output of the step just taken ([`Schedule::dense`]), then moves to
    /// (t1, y1, f1) (the trial step's end, `self.y1` and `self.f1`).
    fn advance(&mut self, t1: f64, observe: &mut Observer) -> Result<(), Halt> {
        if self.y1.iter().any(|v| !v.is_finite() || v.abs() > self.limit) {
            return Err(Halt::Diverged { time: t1 });
        }
        let (mut y, mut dy) = std::mem::take(&mut self.sample);
        let mut quartic_ready = false;
        while self.next_output < self.outputs.len() && self.outputs[self.next_output] <= t1 + 1e-12 * t1.abs().max(1.0)
        {
            let to = self.outputs[self.next_output];
            self.next_output += 1;
            if self.dense && self.stages.len() == 7 {
                if !quartic_ready {
                    self.fill_quartic_term(t1 - self.t);
                    quartic_ready = true;
                }
                self.dense_output(t1 - self.t, (to - self.t) / (t1 - self.t), &mut y);
            } else if to == t1 && t1 == self.f1_time {
                // A sample on the step's end: the interpolant is the end state there, and its
                // derivative is the one the step evaluated at that very time.
                observe(to, &self.y1, &self.f1);
                continue;
            } else {
                let (a, b) = (Knot { t: self.t, y: &self.y, f: &self.f }, Knot { t: t1, y: &self.y1, f: &self.f1 });
                hermite(a, b, to, &mut y);
            }
            self.sys.rhs(to, &y, &mut dy);
            observe(to, &y, &dy);
        }
        self.sample = (y, dy);
        self.t = t1;
        std::mem::swap(&mut self.y, &mut self.y1);
        std::mem::swap(&mut self.f, &mut self.f1);
        self.f1_time = f64::NAN;
        self.stats.steps += 1;
        Ok(())
    }

    /// h Σ d_i k_i, the quartic term of the dense output over the last step of size h
    /// (Hairer's `contd5` coefficients), into `self.quartic`.
    fn fill_quartic_term(&mut self, h: f64) {
        const D: [f64; 7] = [
            -12715105075.0 / 11282082432.0,
            0.0,
            87487479700.0 / 32700410799.0,
            -10690763975.0 / 1880347072.0,
            701980252875.0 / 199316789632.0,
            -1453857185.0 / 822651844.0,
            69997945.0 / 29380423.0,
        ];
        let k = &self.stages;
        for (i, r5) in self.quartic.iter_mut().enumerate() {
            *r5 = h * (0..7).map(|j| D[j] * k[j][i]).sum::<f64>();
        }
    }

    /// The state at θ ∈ [0, 1] of the last step of size h from (t, y) to y1:
    /// y + θ(Δ + (1 − θ)(h f₀ − Δ + θ(Δ − h f₁ − (h f₀ − Δ) + (1 − θ) r5))), Δ = y1 − y.
    fn dense_output(&self, h: f64, theta: f64, out: &mut [f64]) {
        let (f0, f1) = (&self.stages[0], &self.stages[6]);
        let (y1, r5) = (&self.y1, &self.quartic);
        for i in 0..out.len() {
            let diff = y1[i] - self.y[i];
            let bspl = h * f0[i] - diff;
            let r4 = diff - h * f1[i] - bspl;
            out[i] = self.y[i] + theta * (diff + (1.0 - theta) * (bspl + theta * (r4 + (1.0 - theta) * r5[i])));
        }
    }

    fn rk4(&mut self, t_end: f64, dt: f64, observe: &mut Observer, monitor: &mut Monitor) -> Result<(), Halt> {
        let n = self.y.len();
        let steps = (t_end / dt - 1e-9).ceil().max(1.0) as usize;
        let (mut k2, mut k3, mut k4, mut tmp) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        self.emit_start(observe);
        for s in 0..steps {
            let t = self.t;
            let h = if s + 1 == steps { t_end - t } else { dt };
            let k1 = &self.f;
            axpy(&self.y, h / 2.0, k1, &mut tmp);
            self.sys.rhs(t + h / 2.0, &tmp, &mut k2);
            axpy(&self.y, h / 2.0, &k2, &mut tmp);
            self.sys.rhs(t + h / 2.0, &tmp, &mut k3);
            axpy(&self.y, h, &k3, &mut tmp);
            self.sys.rhs(t + h, &tmp, &mut k4);
            for i in 0..n {
                self.y1[i] = self.y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
            self.sys.rhs(t + h, &self.y1, &mut self.f1);
            self.f1_time = t + h;
            self.stats.rhs_evaluations += 4;
            self.advance(t + h, observe)?;
            // RK4's steps are fixed in advance: only the monitor and the wall clock apply.
            self.guard.attempt(self.t, self.stats.steps, false, monitor)?;
        }
        Ok(())
    }

    fn emit_start(&mut self, observe: &mut Observer) {
        while self.next_output < self.outputs.len() && self.outputs[self.next_output] <= 0.0 {
            observe(0.0, &self.y, &self.f);
            self.next_output += 1;
        }
    }

    fn dopri(
        &mut self,
        t_end: f64,
        max_step: f64,
        events: bool,
        stops: &[f64],
        (observe, monitor): (&mut Observer, &mut Monitor),
    ) -> Result<(), Halt> {
        self.emit_start(observe);
        // Land on the output times too: samples are then step ends (fifth order), not
        // interpolated, which matters for accelerations behind stiff tire springs.
        let landings: &[f64] = if self.dense { &[] } else { self.outputs };
        let mut stops: Vec<f64> =
            stops.iter().chain(landings.iter()).copied().filter(|&s| s > 0.0 && s < t_end).collect();
        stops.push(t_end);
        stops.sort_by(f64::total_cmp);
        stops.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * t_end.max(1.0));
        let mut next_stop = 0;
        let mut h = (1e-4_f64).min(max_step);
        let mut just_rejected = false;
        // The switching functions at the current state (valid while `g0_current`) and at a
        // trial step's end: an accepted step's end values serve as the next step's start.
        let (mut g0, mut g1) = (Vec::new(), Vec::new());
        let mut g0_current = false;
        // A stop within `reached` of the present time counts as passed; a step that would end
        // within `snap` (> `reached`, so that its end rounded is still outside `reached`) short
        // of the next stop lands on it instead. Otherwise a step could end a hair before the
        // end time, and the next one would look for a stop past the last.
        let (reached, snap) = (1e-14 * t_end, 1e-13 * t_end);
        while self.t < t_end {
            // The last stop is t_end itself, never passed while self.t < t_end.
            while next_stop + 1 < stops.len() && stops[next_stop] <= self.t + reached {
                next_stop += 1;
            }
            let to_stop = stops[next_stop] - self.t;
            let landing = h >= to_stop - snap;
            let step = if landing { to_stop } else { h };
            let err = self.dopri_step(step);
            let located = events && err.is_finite();
            if located {
                // A kink inside the trial step: end the step at the kink instead (before
                // judging the error, which the kink itself would inflate).
                if !g0_current {
                    g0.clear();
                    self.sys.switching(self.t, &self.y, &mut g0);
                    g0_current = true;
                }
                g1.clear();
                self.sys.switching(self.t + step, &self.y1, &mut g1);
                if let Some(te) = self.first_crossing(step, &g0, &g1) {
                    let short = te - self.t;
                    let err_s = self.dopri_step(short);
                    if err_s <= 1.0 {
                        self.stats.events += 1;
                        self.advance(self.t + short, observe)?;
                        g0_current = false;
                        h = step;
                    } else {
                        self.stats.rejected += 1;
                        just_rejected = true;
                        h = short * (0.9 * err_s.powf(-0.2)).clamp(0.2, 1.0);
                        self.check_step(h)?;
                    }
                    self.guard.attempt(self.t, self.stats.steps, true, monitor)?;
                    continue;
                }
            }
            if err > 1.0 || !err.is_finite() {
                self.stats.rejected += 1;
                just_rejected = true;
                h = step * (0.9 * err.powf(-0.2)).clamp(0.2, 1.0);
                if !h.is_finite() || h < 1e-14 * t_end.max(1.0) {
                    return Err(self.step_too_small(h));
                }
                self.check_step(h)?;
                self.guard.attempt(self.t, self.stats.steps, true, monitor)?;
                continue;
            }
            // No growth right after a rejection (avoids accept/reject cycling at kinks).
            let growth = if just_rejected { 1.0 } else { 5.0 };
            just_rejected = false;
            let factor = if err > 0.0 { (0.9 * err.powf(-0.2)).clamp(0.2, growth) } else { growth };
            let t1 = if landing { stops[next_stop] } else { self.t + step };
            // The end's switching values are the next start's if it is the same time.
            let same_time = t1 == self.t + step;
            self.advance(t1, observe)?;
            g0_current = located && same_time;
            if g0_current {
                std::mem::swap(&mut g0, &mut g1);
            }
            self.guard.attempt(self.t, self.stats.steps, !landing, monitor)?;
            h = (step * factor).min(max_step);
        }
        Ok(())
    }

    /// Stops when the error control asks for a step below the minimum of the limits.
    fn check_step(&self, h: f64) -> Result<(), Halt> {
        if h < self.guard.min_step() { Err(self.step_too_small(h)) } else { Ok(()) }
    }

    fn step_too_small(&self, h: f64) -> Halt {
        Halt::StepTooSmall {
            time: self.t,
            step_s: h,
            min_step_s: self.guard.min_step().max(1e-14 * self.guard.t_end.max(1.0)),
            steps: self.stats.steps,
        }
    }

    /// Earliest time in (t, t + step) where a switching function changes sign, located on the
    /// Hermite interpolant by bisection (to 2e-10 of the step) or, with the dense output, by
    /// [`earliest_root`] (to 1.5e-5 of it: the step ends that little after the kink); `None` if
    /// none changes sign.
    fn first_crossing(&self, step: f64, g0: &[f64], g1: &[f64]) -> Option<f64> {
        let changed: Vec<usize> = (0..g0.len().min(g1.len())).filter(|&k| g0[k] * g1[k] < 0.0).collect();
        if changed.is_empty() {
            return None;
        }
        let (t0, t1) = (self.t, self.t + step);
        let mut y = vec![0.0; self.y.len()];
        let mut g = Vec::new();
        let mut at = |t: f64, g: &mut Vec<f64>| {
            hermite(Knot { t: t0, y: &self.y, f: &self.f }, Knot { t: t1, y: &self.y1, f: &self.f1 }, t, &mut y);
            self.sys.switching_some(t, &y, &changed, g);
        };
        let earliest = if self.dense {
            earliest_root(&changed, (t0, t1), (g0, g1), 1.5e-5 * step, &mut at)
        } else {
            // Bisection for the earliest time any of the changed functions has changed sign,
            // to 2e-10 of the step.
            let (mut lo, mut hi) = (t0, t1);
            for _ in 0..32 {
                let mid = 0.5 * (lo + hi);
                at(mid, &mut g);
                if changed.iter().any(|&k| g[k] * g0[k] <= 0.0) {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            hi
        };
        // Do not re-take a step that would be negligibly short: a kink at its end is reached
        // anyway, and one in its first thousandth is integrated across (the error control
        // judges it). Ending steps ever closer to a kink would stall the integration where two
        // switching functions cross nearly together (Zeno-like chattering: 240 000 events at one
        // instant were seen at 40 km/h over the semicircle).
        (earliest - t0 > 1e-3 * step && earliest < t1 - 1e-9 * step).then_some(earliest)
    }

    /// One Dormand–Prince step of size h from the current state: y1 and f(t + h, y1) into
    /// `self.y1` and `self.f1`; returns the error norm.
    fn dopri_step(&mut self, h: f64) -> f64 {
        const A: [[f64; 6]; 6] = [
            [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
            [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
            [19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0, 0.0, 0.0],
            [9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0, 0.0],
            [35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0],
        ];
        const C: [f64; 6] = [1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
        const E: [f64; 7] =
            [71.0 / 57600.0, 0.0, -71.0 / 16695.0, 71.0 / 1920.0, -17253.0 / 339200.0, 22.0 / 525.0, -1.0 / 40.0];
        let n = self.y.len();
        let mut k = std::mem::take(&mut self.stages);
        k.resize_with(7, || vec![0.0; n]);
        k[0].copy_from_slice(&self.f);
        let mut tmp = std::mem::take(&mut self.y1);
        for (s, row) in A.iter().enumerate() {
            for i in 0..n {
                tmp[i] = self.y[i] + h * (0..=s).map(|j| row[j] * k[j][i]).sum::<f64>();
            }
            self.sys.rhs(self.t + C[s] * h, &tmp, &mut k[s + 1]);
        }
        self.stats.rhs_evaluations += 6;
        // The last stage is at y1 (FSAL): tmp holds y1, k[6] = f(t + h, y1).
        let y1 = tmp;
        let err = (0..n)
            .map(|i| {
                let e = h * (0..7).map(|j| E[j] * k[j][i]).sum::<f64>();
                let scale = self.atol + self.rtol * self.y[i].abs().max(y1[i].abs());
                (e / scale).powi(2)
            })
            .sum::<f64>();
        self.f1.copy_from_slice(&k[6]);
        self.f1_time = self.t + C[5] * h;
        self.y1 = y1;
        self.stages = k;
        (err / n as f64).sqrt()
    }
}

/// The earliest time in (t0, t1] by which one of the `changed` switching functions (signs
/// `g0` at t0 and `g1` at t1 differ) has changed sign, to within `tolerance` after it: the
/// Illinois variant of regula falsi on the function whose root the chords put first; where
/// another changed function has changed sign by the root found, the search repeats for it on
/// the shorter interval. `at(t, g)` evaluates (at least) the `changed` functions at t.
fn earliest_root(
    changed: &[usize],
    (t0, t1): (f64, f64),
    (g0, g1): (&[f64], &[f64]),
    tolerance: f64,
    at: &mut dyn FnMut(f64, &mut Vec<f64>),
) -> f64 {
    let chord = |k: usize| t0 + (t1 - t0) * g0[k] / (g0[k] - g1[k]);
    let mut target = changed.iter().copied().min_by(|&a, &b| chord(a).total_cmp(&chord(b))).unwrap_or(changed[0]);
    let (mut end, mut g_end) = (t1, g1[target]);
    let mut g = Vec::new();
    // Each round ends no later than the last; two functions changing sign within the
    // tolerance of each other could hand the search back and forth: a round per function
    // bounds it.
    for _ in 0..=changed.len() {
        // Bracket [a, b] of the target's sign change: g_a of g0's sign, g_b the other.
        let (mut a, mut b, mut ga, mut gb) = (t0, end, g0[target], g_end);
        let mut side = 0;
        for _ in 0..60 {
            if b - a <= tolerance {
                break;
            }
            let guess = b - gb * (b - a) / (gb - ga);
            let t = if guess > a && guess < b { guess } else { 0.5 * (a + b) };
            at(t, &mut g);
            let gt = g[target];
            if gt * g0[target] > 0.0 {
                (a, ga) = (t, gt);
                if side == -1 {
                    gb *= 0.5;
                }
                side = -1;
            } else {
                (b, gb) = (t, gt);
                if side == 1 {
                    ga *= 0.5;
                }
                side = 1;
            }
        }
        // Has another changed function changed sign by then?
        at(b, &mut g);
        match changed.iter().copied().find(|&k| k != target && g[k] * g0[k] <= 0.0) {
            Some(other) => {
                target = other;
                (end, g_end) = (b, g[other]);
            }
            None => return b,
        }
    }
    end
}

/// y ← x + a·d.
fn axpy(x: &[f64], a: f64, d: &[f64], out: &mut [f64]) {
    for ((o, xi), di) in out.iter_mut().zip(x).zip(d) {
        *o = xi + a * di;
    }
}

/// A state and its derivative at a time.
#[derive(Clone, Copy)]
struct Knot<'a> {
    t: f64,
    y: &'a [f64],
    f: &'a [f64],
}

/// Cubic Hermite interpolation between two knots at t.
fn hermite(a: Knot, b: Knot, t: f64, out: &mut [f64]) {
    let (t0, y0, f0, t1, y1, f1) = (a.t, a.y, a.f, b.t, b.y, b.f);
    let h = t1 - t0;
    if h <= 0.0 {
        out.copy_from_slice(y1);
        return;
    }
    let s = (t - t0) / h;
    let (h00, h10, h01, h11) = (
        2.0 * s * s * s - 3.0 * s * s + 1.0,
        s * s * s - 2.0 * s * s + s,
        -2.0 * s * s * s + 3.0 * s * s,
        s * s * s - s * s,
    );
    for i in 0..out.len() {
        out[i] = h00 * y0[i] + h10 * h * f0[i] + h01 * y1[i] + h11 * h * f1[i];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_halt_is_an_error_saying_when_it_stopped() {
        let halt: &dyn std::error::Error = &Halt::WallClock { time: 1.5, steps: 40, elapsed_s: 2.0, limit_s: 2.0 };
        assert_eq!(halt.to_string(), "the wall-clock limit of 2 s was reached at t = 1.5 s after 40 steps");
    }

    /// y' = y grows without bound: both integrators stop with `Diverged` near ln(limit).
    struct Growth;
    impl OdeSystem for Growth {
        fn dim(&self) -> usize {
            1
        }
        fn rhs(&self, _t: f64, y: &[f64], dy: &mut [f64]) {
            dy[0] = y[0];
        }
    }

    #[test]
    fn a_runaway_stops_with_the_time_it_diverged() {
        let schedule = Schedule { outputs: &[0.0, 1.0], stops: &[], limit: 1e3, dense: false };
        for method in
            [Method::Rk4 { dt: 1e-3 }, Method::Adaptive { rtol: 1e-8, atol: 1e-12, max_step: 0.1, events: true }]
        {
            let halt = integrate(&Growth, &[1.0], 100.0, method, &schedule, &mut |_, _, _| {});
            match halt {
                Err(Halt::Diverged { time }) => assert!((time - 1e3_f64.ln()).abs() < 0.11, "{method:?}: {time}"),
                other => panic!("{method:?}: {other:?}"),
            }
        }
    }

    /// A non-finite right-hand side is caught at the first step.
    struct Broken;
    impl OdeSystem for Broken {
        fn dim(&self) -> usize {
            1
        }
        fn rhs(&self, t: f64, _y: &[f64], dy: &mut [f64]) {
            dy[0] = if t > 0.5 { f64::NAN } else { 0.0 };
        }
    }

    /// y' = −1e10 y: explicit steps must stay below about 3e-10 s, a billion a second.
    struct Stiff;
    impl OdeSystem for Stiff {
        fn dim(&self) -> usize {
            1
        }
        fn rhs(&self, _t: f64, y: &[f64], dy: &mut [f64]) {
            dy[0] = -1e10 * y[0];
        }
    }

    #[test]
    fn a_stiff_system_stops_after_one_window_of_steps() {
        let schedule = Schedule { outputs: &[0.0, 1.0], stops: &[], limit: 1e3, dense: false };
        let method = Method::Adaptive { rtol: 1e-6, atol: 1e-9, max_step: 0.1, events: true };
        let (mut reports, limits) = (0, Limits::default());
        let halt = integrate_limited(&Stiff, &[1.0], 1.0, method, &schedule, &limits, &mut |_, _, _| {}, &mut |_| {
            reports += 1;
            ControlFlow::Continue(())
        });
        match halt {
            Err(Halt::TooManySteps(Stall { window_steps, window_s, recent_steps, .. })) => {
                assert_eq!(window_steps, limits.window_steps);
                assert!(window_s < 1e-4 && recent_steps == limits.window_steps / 16, "{window_s}");
            }
            other => panic!("{other:?}"),
        }
        assert!(reports >= limits.window_steps / PROGRESS_EVERY, "{reports}");
        // Without limits the same run would take billions of steps; with the RK4 method only the
        // wall clock applies.
        let wall = Limits { max_wall_s: Some(0.05), ..Limits::default() };
        let halt = integrate_limited(
            &Growth,
            &[0.0],
            1e9,
            Method::Rk4 { dt: 1e-3 },
            &schedule,
            &wall,
            &mut |_, _, _| {},
            &mut unmonitored,
        );
        assert!(matches!(halt, Err(Halt::WallClock { limit_s, .. }) if limit_s == 0.05), "{halt:?}");
    }

    #[test]
    fn nan_is_reported_not_recorded() {
        let schedule = Schedule { outputs: &[0.0], stops: &[], limit: 1e3, dense: false };
        let halt = integrate(&Broken, &[0.0], 2.0, Method::Rk4 { dt: 0.1 }, &schedule, &mut |_, _, _| {});
        assert!(matches!(halt, Err(Halt::Diverged { time }) if time > 0.5 && time < 0.7), "{halt:?}");
    }

    /// y' = 0: the error estimate is zero, so the steps grow by 5 to `max_step` and accumulate
    /// in floating point.
    struct Still;
    impl OdeSystem for Still {
        fn dim(&self) -> usize {
            1
        }
        fn rhs(&self, _t: f64, _y: &[f64], dy: &mut [f64]) {
            dy[0] = 0.0;
        }
    }

    /// A step that would end a hair (under 1e-14 of the run's length) short of the end time, or
    /// of any stop, lands on it instead. It used to end there; the next step then counted the
    /// end as passed and read past the list of stops (a panic, found with a 0.1 m/s friction band
    /// sampled every 10 ms). The end times scanned here put one step's end within that hair for
    /// some of them, whatever the accumulated rounding.
    #[test]
    fn a_step_ending_a_hair_before_the_end_lands_on_it() {
        // Steps 1e-4, 5e-4, 2.5e-3, 1.25e-2, 6.25e-2 (sum 0.0781 s), then 0.1 s.
        let base = 0.0781 + 10.0 * 0.1;
        for dense in [false, true] {
            for j in -300..300 {
                let t_end = base + f64::from(j) * 1e-15;
                let schedule = Schedule { outputs: &[0.0, t_end], stops: &[], limit: 1e3, dense };
                let method = Method::Adaptive { rtol: 1e-6, atol: 1e-9, max_step: 0.1, events: true };
                let mut last = f64::NAN;
                let stats = integrate(&Still, &[1.0], t_end, method, &schedule, &mut |t, _, _| last = t);
                assert!(stats.is_ok(), "t_end {t_end:e}: {stats:?}");
                assert_eq!(last, t_end, "t_end {t_end:e}, dense {dense}: the end sample");
            }
        }
    }

    /// y'' = −ω² y (ω = 2π·3 rad/s) from y = 1: x = cos ωt.
    struct Oscillator;
    impl OdeSystem for Oscillator {
        fn dim(&self) -> usize {
            2
        }
        fn rhs(&self, _t: f64, y: &[f64], dy: &mut [f64]) {
            let w = std::f64::consts::TAU * 3.0;
            dy[0] = y[1];
            dy[1] = -w * w * y[0];
        }
    }

    /// The dense output is the fourth-order interpolant of the steps: sampled every 1 ms it
    /// follows the exact solution closely in far fewer steps than landing on every sample; at a
    /// fixed step its error (position and velocity, between the steps' ends) falls as h⁵ (by
    /// 2⁵ = 32 when the step is halved; the cubic Hermite interpolant's by 2⁴).
    #[test]
    fn the_dense_output_interpolates_to_fourth_order() {
        let outputs: Vec<f64> = (0..=2000).map(|k| k as f64 * 1e-3).collect();
        let w = std::f64::consts::TAU * 3.0;
        let run = |rtol: f64, max_step: f64, dense: bool| {
            let schedule = Schedule { outputs: &outputs, stops: &[], limit: 1e3, dense };
            let method = Method::Adaptive { rtol, atol: rtol * 1e-3, max_step, events: false };
            let mut worst = 0.0_f64;
            let stats = integrate(&Oscillator, &[1.0, 0.0], 2.0, method, &schedule, &mut |t, y, _| {
                let (x, v) = ((w * t).cos(), -w * (w * t).sin());
                worst = worst.max((y[0] - x).abs()).max((y[1] - v).abs() / w);
            })
            .unwrap();
            (worst, stats.steps)
        };
        let (landing, landing_steps) = run(1e-8, 0.1, false);
        let (dense, dense_steps) = run(1e-8, 0.1, true);
        println!("landing {landing:e} in {landing_steps} steps, dense {dense:e} in {dense_steps}");
        assert!(landing < 1e-9 && dense < 1e-7, "dense {dense:e}, landing {landing:e}");
        assert!(dense_steps * 3 < landing_steps, "{dense_steps} dense steps against {landing_steps}");
        // Fixed steps of 20 and 10 ms (a tolerance the error control never meets: max_step
        // decides).
        let coarse = run(1.0, 0.02, true).0;
        let fine = run(1.0, 0.01, true).0;
        println!("h 20 ms: {coarse:e}, h 10 ms: {fine:e}, ratio {}", coarse / fine);
        assert!(coarse / fine > 24.0, "coarse {coarse:e}, fine {fine:e}");
    }
}
