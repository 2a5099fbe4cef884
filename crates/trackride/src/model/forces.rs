//! Nonlinear force laws (thesis Chapter 2) evaluated on the model's elements: the right-hand
//! side M q̈ = Q(q, q̇, h) of the time-domain equations of motion (eq 4.1).
//!
//! Every element e acts along its row r_e: its deflection is δ = r_e·q (plus the terrain input
//! for ground contacts), its rate v = r_e·q̇, and it contributes Q −= F_e r_e. Gravity adds F_g;
//! the static preloads (forces at q = 0) balance it exactly, so q = 0, q̇ = 0 is an equilibrium
//! on flat ground. With [`ForceLaws::linear`] the right-hand side is the linear model
//! −K q − C q̇ + K_f y_0 of [`super::RideModel::linear`] with nominal damping (to rounding).
//!
//! The integrators' right-hand side (no record asked for) sums the elements whose laws are
//! linear under the chosen laws as matrix products and evaluates the others on rows padded to
//! a fixed width; with a record, every element is evaluated on its own and its force kept. The
//! two agree to rounding (`tests/physics.rs`), not bit for bit.

use super::RideModel;
use super::element::ElementKind;
use crate::numeric::linalg;
use crate::numeric::simd::{Kernel, Widest};
use crate::vehicle::ShockAbsorber;
use serde::{Deserialize, Serialize};

/// Shock-absorber force law.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum DamperLaw {
    /// Asymmetric piecewise-linear force–velocity curve of eq 2.5 / 2.23 (slopes C1..C4, break
    /// velocities vp1 > 0 > vp2); v is positive in compression (the thesis's eq 2.6 sign).
    Piecewise,
    /// Linear with the nominal slope C̄1 = (C1 + C3)/2 (eq 4.37, low-velocity branch).
    Linear,
    /// No shock absorbers.
    Off,
}

/// Coulomb friction law (shock absorber, eq 2.26, and linkage, eq 2.27).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum FrictionLaw {
    /// No friction.
    Off,
    /// The thesis's ideal law F sgn(v) (sgn(0) = +1 as in §2.3.1). Discontinuous at v = 0:
    /// a fixed-step integrator chatters while the element sticks.
    Ideal,
    /// F clamp(v / band, −1, 1): linear within ± band (m/s), ideal outside. Continuous, so
    /// both integrators step across stick–slip cleanly. The default, with band 0.01 m/s.
    Regularized {
        /// Half-width of the linear band, m/s.
        band_m_per_s: f64,
    },
}

/// Wheel–ground (or wheel–track–ground) contact.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Contact {
    /// The thesis's assumption: the tire spring acts in tension too, every wheel stays in contact.
    Bilateral,
    /// The tire (and pad) can only push: the force is max(0, ·) and a wheel may lift off. The
    /// default, as a real wheel does.
    Unilateral,
}

/// Which nonlinearities the time-domain model includes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ForceLaws {
    /// Shock absorbers.
    pub dampers: DamperLaw,
    /// Coulomb friction of shock absorbers and linkages.
    pub friction: FrictionLaw,
    /// Whether bump stops act beyond their clearance.
    pub bump_stops: bool,
    /// Ground contact.
    pub contact: Contact,
    /// Whether the free leading/trailing track segments engage on raised terrain.
    pub track_segments: bool,
}

impl std::fmt::Display for ForceLaws {
    /// E.g. `dampers piecewise, friction regularized (band 0.01 m/s), bump stops on, contact
    /// unilateral, track segments on`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let dampers = match self.dampers {
            DamperLaw::Piecewise => "piecewise",
            DamperLaw::Linear => "linear (C1bar)",
            DamperLaw::Off => "off",
        };
        let friction = match self.friction {
            FrictionLaw::Off => "off".to_string(),
            FrictionLaw::Ideal => "ideal Coulomb".to_string(),
            FrictionLaw::Regularized { band_m_per_s } => format!("regularized (band {band_m_per_s} m/s)"),
        };
        let on = |b: bool| if b { "on" } else { "off" };
        let contact = match self.contact {
            Contact::Bilateral => "bilateral",
            Contact::Unilateral => "unilateral",
        };
        write!(
            f,
            "dampers {dampers}, friction {friction}, bump stops {}, contact {contact}, track segments {}",
            on(self.bump_stops),
            on(self.track_segments)
        )
    }
}

impl Default for ForceLaws {
    /// Everything on: piecewise dampers, regularized friction (0.01 m/s), bump stops,
    /// unilateral contact, track segments.
    fn default() -> Self {
        ForceLaws {
            dampers: DamperLaw::Piecewise,
            friction: FrictionLaw::Regularized { band_m_per_s: 0.01 },
            bump_stops: true,
            contact: Contact::Unilateral,
            track_segments: true,
        }
    }
}

impl ForceLaws {
    /// Every nonlinearity off: linear nominal dampers, no friction, no bump stops, bilateral
    /// contact, no track segments — the linear model of the frequency domain.
    pub fn linear() -> Self {
        ForceLaws {
            dampers: DamperLaw::Linear,
            friction: FrictionLaw::Off,
            bump_stops: false,
            contact: Contact::Bilateral,
            track_segments: false,
        }
    }

    /// The thesis's assumptions for its transients: all nonlinearities, ideal-law friction
    /// replaced by the regularized one for integrability, bilateral contact.
    pub fn thesis() -> Self {
        ForceLaws { contact: Contact::Bilateral, ..ForceLaws::default() }
    }
}

/// Piecewise-linear asymmetric damper force, N, at relative velocity v, m/s (eq 2.5).
#[inline(always)]
pub fn damper_force(sa: &ShockAbsorber, v: f64) -> f64 {
    if v > sa.vp1_m_per_s {
        sa.c1_ns_per_m * sa.vp1_m_per_s + sa.c2_ns_per_m * (v - sa.vp1_m_per_s)
    } else if v >= 0.0 {
        sa.c1_ns_per_m * v
    } else if v >= sa.vp2_m_per_s {
        sa.c3_ns_per_m * v
    } else {
        sa.c3_ns_per_m * sa.vp2_m_per_s + sa.c4_ns_per_m * (v - sa.vp2_m_per_s)
    }
}

/// Friction force of magnitude `magnitude` (N) at relative velocity v under `law`.
#[inline(always)]
pub fn friction_force(law: FrictionLaw, magnitude: f64, v: f64) -> f64 {
    match law {
        FrictionLaw::Off => 0.0,
        FrictionLaw::Ideal => {
            if v >= 0.0 {
                magnitude
            } else {
                -magnitude
            }
        }
        FrictionLaw::Regularized { band_m_per_s } => magnitude * (v / band_m_per_s).clamp(-1.0, 1.0),
    }
}

/// Force of a tire (or tire and pad) of preload F₀ (N) and rate k (N/m) at deflection δ (m) over
/// terrain of height h (m): F₀ + k (δ + h), the compression y_w − y_ground with the ground moving
/// down by −h; never a pull under unilateral contact.
#[inline(always)]
pub fn ground_force(preload: f64, rate: f64, deflection: f64, height: f64, contact: Contact) -> f64 {
    let f = preload + rate * (deflection + height);
    if contact == Contact::Unilateral { f.max(0.0) } else { f }
}

/// Force of a bump stop with clearance c and stiffness k at deflection δ (eq 2.4, 2.29).
#[inline(always)]
pub fn bump_stop_force(clearance: f64, rate: f64, deflection: f64) -> f64 {
    if deflection.abs() > clearance { rate * (deflection - clearance * deflection.signum()) } else { 0.0 }
}

/// Largest number of coordinates (hull bounce and pitch + one per station) the time-domain
/// model handles: 2 + [`crate::vehicle::MAX_STATIONS`].
pub const MAX_DOF: usize = 2 + crate::vehicle::MAX_STATIONS;

/// Runs `work` on a zeroed slice of length `n` (≤ [`MAX_DOF`]) on the stack: a short array for
/// the usual orders, so that the right-hand side does not clear a [`MAX_DOF`]-long buffer (half
/// a kilobyte) at every call; the long one for the rest.
pub(crate) fn with_scratch<R>(n: usize, work: impl FnOnce(&mut [f64]) -> R) -> R {
    const SHORT: usize = 16;
    if n <= SHORT { work(&mut [0.0; SHORT][..n]) } else { work(&mut [0.0; MAX_DOF][..n]) }
}

/// One element compiled for fast evaluation: sparse row and its law.
#[derive(Debug, Clone)]
struct Compiled {
    law: Law,
    entries: Vec<(usize, f64)>,
    preload: f64,
    input: Option<usize>,
}

#[derive(Debug, Clone)]
enum Law {
    Spring { rate: f64 },
    Ground { rate: f64 },
    BumpStop { clearance: f64, rate: f64 },
    Damper { absorber: ShockAbsorber, linear: f64 },
    Friction { magnitude: f64 },
    Segment { rate: f64, clearance: f64 },
    Constant,
    Inactive,
}

/// Forces of every element at one instant (whole vehicle: both sides), N.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ElementForces {
    /// Force of each element of `RideModel::elements` (compression positive), N.
    pub force: Vec<f64>,
    /// Coulomb friction of each damper element's shock absorber (0 for other elements), N.
    pub damper_friction: Vec<f64>,
}

/// The nonlinear equations of motion of a [`RideModel`] under chosen [`ForceLaws`].
#[derive(Debug, Clone)]
pub struct NonlinearModel {
    laws: ForceLaws,
    dof: usize,
    mass: linalg::Matrix,
    mass_inverse: Vec<f64>,
    gravity: Vec<f64>,
    elements: Vec<Compiled>,
    /// The elements whose laws are linear summed once into matrices, the others grouped by law.
    linear: LinearPart,
    contact_points: Vec<f64>,
    /// The switching functions of [`NonlinearModel::switching`], in its order.
    switches: Vec<Switch>,
    /// The instruction set the summed right-hand side runs in.
    widest: Widest,
}

/// The right-hand side's share of the elements whose laws are linear under the chosen
/// [`ForceLaws`] (springs, bilateral ground contacts, constant pulls, linear dampers without
/// friction), summed once at compilation: their generalized force is −Σ F₀ r − K q − C q̇ − B h,
/// one matrix product each instead of a row gather and scatter per element. The same forces as
/// element by element, summed in another order (equal to rounding, not bit for bit). Matrices
/// are held column by column, each column padded with zeros to `width` (8 or 16) so that the
/// products run over fixed-length columns the compiler vectorizes.
#[derive(Debug, Clone, Default)]
struct LinearPart {
    /// Column length: 8 for up to 8 coordinates, 16 for up to 16; 0 for larger models, which
    /// are evaluated element by element (and for which nothing else here is built).
    width: usize,
    /// Gravity minus the linear elements' preloads Σ F₀ r (N, N·m; padded to `width`).
    constant: Vec<f64>,
    /// Σ k r rᵀ (N/m, N/rad, N·m/rad for the pitch coordinate), column j at
    /// `j·width..(j + 1)·width`.
    stiffness: Vec<f64>,
    /// Σ c r rᵀ of the linear dampers (N·s/m and the pitch coordinate's N·s, N·m·s), columns as
    /// `stiffness`; `None` without any.
    damping: Option<Vec<f64>>,
    /// The bilateral ground contacts' terrain terms k r_j h: (contact point, coordinate j,
    /// k r_j in N/m).
    inputs: Vec<(usize, usize, f64)>,
    /// M⁻¹ (1/kg, 1/(kg·m²)), columns as `stiffness`.
    mass_inverse: Vec<f64>,
    /// The other (nonlinear) elements, grouped by law.
    groups: Groups,
}

/// The nonlinear elements of the summed form grouped by law (element order within a group), so
/// that each group's loop evaluates one law without dispatch; rows padded to the form's width.
#[derive(Debug, Clone, Default)]
struct Groups {
    /// Tires under unilateral contact: (preload N, rate N/m, contact point).
    tires: Group<(f64, f64, Option<usize>)>,
    /// Bump stops: (clearance m, rate N/m).
    bump_stops: Group<(f64, f64)>,
    /// Linkage frictions: magnitude, N.
    frictions: Group<f64>,
    /// The rest (dampers, track segments), by index into the model's elements, through the
    /// general law evaluation.
    others: Group<usize>,
}

/// Elements of one law: their parameters and rows (each `width` long, zero past the order).
#[derive(Debug, Clone)]
struct Group<P> {
    params: Vec<P>,
    rows: Vec<f64>,
}

impl<P> Default for Group<P> {
    fn default() -> Self {
        Group { params: Vec::new(), rows: Vec::new() }
    }
}

impl<P> Group<P> {
    fn push(&mut self, params: P, entries: &[(usize, f64)], width: usize) {
        self.params.push(params);
        let start = self.rows.len();
        self.rows.resize(start + width, 0.0);
        entries.iter().for_each(|&(j, c)| self.rows[start + j] = c);
    }

    /// Adds −F_e r_e of each element to `g`, F_e = `force(parameters, row)`.
    #[inline(always)]
    fn apply<const W: usize>(&self, g: &mut [f64; W], force: impl Fn(&P, &[f64; W]) -> f64) {
        for (p, row) in self.params.iter().zip(self.rows.as_chunks::<W>().0) {
            let f = force(p, row);
            if f != 0.0 {
                for (gi, c) in g.iter_mut().zip(row) {
                    *gi -= f * c;
                }
            }
        }
    }
}

impl LinearPart {
    /// Generalized forces of the linear elements, gravity and `load` at (q, q̇, h):
    /// F_g − F₀ − K q − C q̇ − B h + load (entries past the order zero).
    #[inline(always)]
    fn forces<const W: usize>(&self, q: &[f64], qd: &[f64], heights: &[f64], load: Option<&[f64]>) -> [f64; W] {
        let mut g: [f64; W] = std::array::from_fn(|i| self.constant[i]);
        if let Some(load) = load {
            g.iter_mut().zip(load).for_each(|(g, l)| *g += l);
        }
        subtract_product(&self.stiffness, q, &mut g);
        if let Some(damping) = &self.damping {
            subtract_product(damping, qd, &mut g);
        }
        for &(point, j, kc) in &self.inputs {
            g[j] -= kc * height_at(heights, Some(point));
        }
        g
    }

    /// q̈ = M⁻¹ Q, written to `acc` (accumulated column by column: each acceleration summed
    /// over the coordinates in order).
    #[inline(always)]
    fn accelerations<const W: usize>(&self, generalized: &[f64; W], acc: &mut [f64]) {
        let mut out = [0.0; W];
        for (column, gj) in self.mass_inverse.as_chunks::<W>().0.iter().zip(generalized) {
            for (o, m) in out.iter_mut().zip(column) {
                *o += m * gj;
            }
        }
        let n = acc.len();
        acc.copy_from_slice(&out[..n]);
    }
}

/// The terrain height (m) at contact point `point` of `heights`: flat (0) for an element
/// without a terrain input or a point past the heights given.
#[inline(always)]
fn height_at(heights: &[f64], point: Option<usize>) -> f64 {
    point.and_then(|i| heights.get(i).copied()).unwrap_or(0.0)
}

/// `x` padded with zeros to length `W` (≥ x.len()).
#[inline(always)]
fn padded<const W: usize>(x: &[f64]) -> [f64; W] {
    let mut out = [0.0; W];
    out[..x.len()].copy_from_slice(x);
    out
}

/// a · b over fixed-length arrays, in two interleaved partial sums (one vector register).
#[inline(always)]
fn dot<const W: usize>(a: &[f64; W], b: &[f64; W]) -> f64 {
    let mut sums = [0.0; 2];
    for (pair_a, pair_b) in a.chunks_exact(2).zip(b.chunks_exact(2)) {
        sums[0] += pair_a[0] * pair_b[0];
        sums[1] += pair_a[1] * pair_b[1];
    }
    sums[0] + sums[1]
}

/// g −= A x for A held column by column, each column `W` long.
fn subtract_product<const W: usize>(columns: &[f64], x: &[f64], g: &mut [f64; W]) {
    for (column, xj) in columns.as_chunks::<W>().0.iter().zip(x) {
        for (gi, a) in g.iter_mut().zip(column) {
            *gi -= a * xj;
        }
    }
}

/// One switching function: an element's deflection δ or rate v (with the terrain height h
/// under it) measured against a kink of its law.
#[derive(Debug, Clone, Copy)]
struct Switch {
    element: usize,
    kind: SwitchKind,
}

#[derive(Debug, Clone, Copy)]
enum SwitchKind {
    /// v − x (a break velocity, a friction band's edge).
    RateMinus(f64),
    /// v + x (a friction band's lower edge).
    RatePlus(f64),
    /// v (a damper's change of slope at rest).
    Rate,
    /// δ − c (a bump stop's clearance in compression).
    DeflectionMinus(f64),
    /// δ + c (in extension).
    DeflectionPlus(f64),
    /// F0 + k (δ + h): a unilateral contact's force.
    Contact { preload: f64, rate: f64 },
    /// h − c + min(δ, 0): a track segment's engagement.
    Segment { clearance: f64 },
}

/// [`NonlinearModel::accelerations_padded`] as a kernel for [`Widest`].
struct Padded<'a, const W: usize> {
    model: &'a NonlinearModel,
    q: &'a [f64],
    qd: &'a [f64],
    heights: &'a [f64],
    load: Option<&'a [f64]>,
    acc: &'a mut [f64],
}

impl<const W: usize> Kernel for Padded<'_, W> {
    type Output = ();
    #[inline(always)]
    fn run(self) {
        self.model.accelerations_padded::<W>(self.q, self.qd, self.heights, self.load, self.acc);
    }
}

impl NonlinearModel {
    /// Compiles `model` with `laws`.
    pub fn new(model: &RideModel, laws: ForceLaws) -> Self {
        let dof = model.dof();
        let mass = model.mass_matrix();
        let inv = mass.clone().try_inverse().unwrap_or_else(|| linalg::Matrix::zeros(dof, dof));
        let mass_inverse: Vec<f64> = (0..dof * dof).map(|k| inv[(k / dof, k % dof)]).collect();
        let elements: Vec<Compiled> = model
            .elements
            .iter()
            .zip(&model.statics.element_forces)
            .map(|(e, preload)| Compiled {
                law: compile_law(model, &laws, &e.kind),
                entries: e.row.iter().enumerate().filter(|(_, c)| **c != 0.0).map(|(j, c)| (j, *c)).collect(),
                preload: *preload,
                input: e.input,
            })
            .collect();
        let switches = compile_switches(&laws, &elements);
        let gravity = model.gravity_force();
        let linear = split_linear(&laws, &elements, &gravity, &mass_inverse);
        NonlinearModel {
            laws,
            dof,
            mass,
            mass_inverse,
            gravity,
            elements,
            linear,
            contact_points: model.contact_points(),
            switches,
            widest: Widest::detect(),
        }
    }

    /// The force laws in use.
    pub fn laws(&self) -> ForceLaws {
        self.laws
    }

    /// Number of coordinates N.
    pub fn dof(&self) -> usize {
        self.dof
    }

    /// Positions of the terrain contact points (see `RideModel::contact_points`), m.
    pub fn contact_points(&self) -> &[f64] {
        &self.contact_points
    }

    /// Accelerations q̈ (written to `acc`) for coordinates `q`, rates `qd` and terrain heights
    /// `heights` (m, up positive) at the contact points. If `record` is given it receives every
    /// element's force.
    pub fn accelerations(
        &self,
        q: &[f64],
        qd: &[f64],
        heights: &[f64],
        acc: &mut [f64],
        record: Option<&mut ElementForces>,
    ) {
        self.accelerations_loaded(q, qd, heights, None, acc, record)
    }

    /// As [`Self::accelerations`], with the generalized forces `load` (N, N·m; coordinates as
    /// q) of a part outside the elements added (the track band of `transient::band`).
    pub fn accelerations_loaded(
        &self,
        q: &[f64],
        qd: &[f64],
        heights: &[f64],
        load: Option<&[f64]>,
        acc: &mut [f64],
        record: Option<&mut ElementForces>,
    ) {
        let n = self.dof;
        // The summed form for the integrators; element by element with a record, for models
        // over 16 coordinates, and for slices of other lengths (treated as before).
        let lengths_fit = q.len() == n && qd.len() == n && acc.len() >= n && load.is_none_or(|l| l.len() == n);
        if record.is_none() && lengths_fit {
            match self.linear.width {
                8 => return self.widest.run(Padded::<8> { model: self, q, qd, heights, load, acc }),
                16 => return self.widest.run(Padded::<16> { model: self, q, qd, heights, load, acc }),
                _ => {}
            }
        }
        with_scratch(n, |generalized| {
            generalized.copy_from_slice(&self.gravity);
            if let Some(load) = load {
                generalized.iter_mut().zip(load).for_each(|(g, l)| *g += l);
            }
            let mut record = record;
            if let Some(r) = record.as_deref_mut() {
                r.force.resize(self.elements.len(), 0.0);
                r.damper_friction.resize(self.elements.len(), 0.0);
            }
            for (k, e) in self.elements.iter().enumerate() {
                let (f, friction) = self.element_force(e, q, qd, heights);
                if let Some(r) = record.as_deref_mut() {
                    r.force[k] = f;
                    r.damper_friction[k] = friction;
                }
                let total = f + friction;
                if total != 0.0 {
                    for &(j, c) in &e.entries {
                        generalized[j] -= total * c;
                    }
                }
            }
            self.solve_mass(generalized, acc);
        })
    }

    /// As [`Self::accelerations_loaded`] without a record, the fast way (the linear elements'
    /// forces from [`LinearPart`], the others by their law's group), over columns and rows `W`
    /// long (W ≥ the order). Inlined into the copy [`Widest`] chooses, with what it calls.
    #[inline(always)]
    fn accelerations_padded<const W: usize>(
        &self,
        q: &[f64],
        qd: &[f64],
        heights: &[f64],
        load: Option<&[f64]>,
        acc: &mut [f64],
    ) {
        let mut g = self.linear.forces::<W>(q, qd, heights, load);
        let (q, qd) = (padded::<W>(q), padded::<W>(qd));
        let groups = &self.linear.groups;
        groups.tires.apply(&mut g, |&(preload, k, point), row| {
            ground_force(preload, k, dot(row, &q), height_at(heights, point), Contact::Unilateral)
        });
        groups.bump_stops.apply(&mut g, |&(clearance, k), row| bump_stop_force(clearance, k, dot(row, &q)));
        groups.frictions.apply(&mut g, |&magnitude, row| friction_force(self.laws.friction, magnitude, dot(row, &qd)));
        groups.others.apply(&mut g, |&k, row| {
            let (f, friction) = self.law_force(&self.elements[k], || dot(row, &q), || dot(row, &qd), heights);
            f + friction
        });
        self.linear.accelerations(&g, &mut acc[..self.dof]);
    }

    /// q̈ = M⁻¹ Q: writes the accelerations of the generalized forces `generalized` to `acc`.
    fn solve_mass(&self, generalized: &[f64], acc: &mut [f64]) {
        let n = self.dof;
        for (i, a) in acc.iter_mut().enumerate().take(n) {
            let row = &self.mass_inverse[i * n..(i + 1) * n];
            *a = row.iter().zip(generalized.iter()).map(|(m, g)| m * g).sum();
        }
    }

    /// (element force, damper friction) of one element, N.
    #[inline(always)]
    fn element_force(&self, e: &Compiled, q: &[f64], qd: &[f64], heights: &[f64]) -> (f64, f64) {
        let deflection = || e.entries.iter().map(|&(j, c)| c * q[j]).sum::<f64>();
        let rate = || e.entries.iter().map(|&(j, c)| c * qd[j]).sum::<f64>();
        self.law_force(e, deflection, rate, heights)
    }

    /// (element force, damper friction) of element `e` of deflection δ = `deflection()` and
    /// rate v = `rate()` (each read only by the laws that use it), N.
    #[inline(always)]
    fn law_force(
        &self,
        e: &Compiled,
        deflection: impl Fn() -> f64,
        rate: impl Fn() -> f64,
        heights: &[f64],
    ) -> (f64, f64) {
        let height = || height_at(heights, e.input);
        match &e.law {
            Law::Spring { rate: k } => (e.preload + k * deflection(), 0.0),
            Law::Ground { rate: k } => (ground_force(e.preload, *k, deflection(), height(), self.laws.contact), 0.0),
            Law::BumpStop { clearance, rate: k } => (bump_stop_force(*clearance, *k, deflection()), 0.0),
            Law::Damper { absorber, linear } => {
                let v = rate();
                let damping = match self.laws.dampers {
                    DamperLaw::Piecewise => 2.0 * damper_force(absorber, v),
                    DamperLaw::Linear => linear * v,
                    DamperLaw::Off => 0.0,
                };
                (damping, friction_force(self.laws.friction, 2.0 * absorber.friction_n, v))
            }
            Law::Friction { magnitude } => (friction_force(self.laws.friction, *magnitude, rate()), 0.0),
            Law::Segment { rate: k, clearance } => {
                let height = height();
                if height > *clearance { (k * (height - clearance + deflection()).max(0.0), 0.0) } else { (0.0, 0.0) }
            }
            Law::Constant => (e.preload, 0.0),
            Law::Inactive => (0.0, 0.0),
        }
    }

    /// Kinetic energy ½ q̇ᵀ M q̇, J.
    pub fn kinetic_energy(&self, qd: &[f64]) -> f64 {
        let n = self.dof;
        let mut e = 0.0;
        for i in 0..n {
            for j in 0..n {
                e += 0.5 * qd[i] * self.mass[(i, j)] * qd[j];
            }
        }
        e
    }

    /// Potential energy of the linear springs (with their preloads) and gravity relative to
    /// static equilibrium, J: Σ (F0 δ + ½ k δ²) − F_g·q, constant forces F0 δ. Bump stops,
    /// segments and unilateral lift-off are not included (use it where they are inactive).
    pub fn potential_energy(&self, q: &[f64]) -> f64 {
        let mut e = -linalg::dot(&self.gravity, q);
        for el in &self.elements {
            if let Law::Spring { rate } | Law::Ground { rate } = el.law {
                let d: f64 = el.entries.iter().map(|&(j, c)| c * q[j]).sum();
                e += el.preload * d + 0.5 * rate * d * d;
            } else if let Law::Constant = el.law {
                e += el.preload * el.entries.iter().map(|&(j, c)| c * q[j]).sum::<f64>();
            }
        }
        e
    }
}

/// The switching functions of `elements` under `laws`, element by element (see
/// [`NonlinearModel::switching`]).
fn compile_switches(laws: &ForceLaws, elements: &[Compiled]) -> Vec<Switch> {
    let band = match laws.friction {
        FrictionLaw::Regularized { band_m_per_s } => Some(band_m_per_s),
        _ => None,
    };
    let mut out = Vec::new();
    for (element, e) in elements.iter().enumerate() {
        let mut push = |kind| out.push(Switch { element, kind });
        match &e.law {
            Law::Damper { absorber, .. } => {
                if laws.dampers == DamperLaw::Piecewise {
                    push(SwitchKind::RateMinus(absorber.vp1_m_per_s));
                    push(SwitchKind::RateMinus(absorber.vp2_m_per_s));
                    push(SwitchKind::Rate);
                }
                if let Some(b) = band {
                    push(SwitchKind::RateMinus(b));
                    push(SwitchKind::RatePlus(b));
                }
            }
            Law::Friction { .. } => {
                if let Some(b) = band {
                    push(SwitchKind::RateMinus(b));
                    push(SwitchKind::RatePlus(b));
                }
            }
            Law::BumpStop { clearance, .. } => {
                push(SwitchKind::DeflectionMinus(*clearance));
                push(SwitchKind::DeflectionPlus(*clearance));
            }
            Law::Ground { rate } if laws.contact == Contact::Unilateral => {
                push(SwitchKind::Contact { preload: e.preload, rate: *rate })
            }
            Law::Segment { clearance, .. } => push(SwitchKind::Segment { clearance: *clearance }),
            _ => {}
        }
    }
    out
}

/// The summed form of `elements` under `laws`: the elements whose laws are linear summed into
/// matrices, the others in their law's group. Elements that exert no force under `laws`
/// (inactive laws, friction switched off, dampers off without friction) are in neither.
fn split_linear(laws: &ForceLaws, elements: &[Compiled], gravity: &[f64], mass_inverse: &[f64]) -> LinearPart {
    let n = gravity.len();
    let width = match n {
        0..=8 => 8,
        9..=16 => 16,
        _ => 0,
    };
    if width == 0 {
        return LinearPart::default();
    }
    let mut constant = gravity.to_vec();
    constant.resize(width, 0.0);
    let mut part = LinearPart {
        width,
        constant,
        stiffness: vec![0.0; width * n],
        damping: None,
        inputs: Vec::new(),
        groups: Groups::default(),
        // mass_inverse is row-major n × n; the columns of M⁻¹ are its rows' transposes.
        mass_inverse: (0..width * n)
            .map(|k| if k % width < n { mass_inverse[(k % width) * n + k / width] } else { 0.0 })
            .collect(),
    };
    let friction_off = laws.friction == FrictionLaw::Off;
    for (index, e) in elements.iter().enumerate() {
        // (preload, stiffness, damping) of the law F = F₀ + k δ + c v.
        let (preload, stiffness, damping) = match &e.law {
            Law::Spring { rate } => (e.preload, *rate, 0.0),
            Law::Ground { rate } if laws.contact == Contact::Bilateral => {
                if let Some(point) = e.input {
                    part.inputs.extend(e.entries.iter().map(|&(j, c)| (point, j, rate * c)));
                }
                (e.preload, *rate, 0.0)
            }
            Law::Constant => (e.preload, 0.0, 0.0),
            Law::Damper { linear, .. } if friction_off && laws.dampers == DamperLaw::Linear => (0.0, 0.0, *linear),
            Law::Damper { .. } if friction_off && laws.dampers == DamperLaw::Off => continue,
            Law::Friction { .. } if friction_off => continue,
            Law::Inactive => continue,
            // The nonlinear laws, each to its group. Bilateral tires are linear: these are unilateral.
            Law::Ground { rate } => {
                part.groups.tires.push((e.preload, *rate, e.input), &e.entries, width);
                continue;
            }
            Law::BumpStop { clearance, rate } => {
                part.groups.bump_stops.push((*clearance, *rate), &e.entries, width);
                continue;
            }
            Law::Friction { magnitude } => {
                part.groups.frictions.push(*magnitude, &e.entries, width);
                continue;
            }
            Law::Damper { .. } | Law::Segment { .. } => {
                part.groups.others.push(index, &e.entries, width);
                continue;
            }
        };
        for &(a, ca) in &e.entries {
            part.constant[a] -= preload * ca;
            for &(b, cb) in &e.entries {
                part.stiffness[b * width + a] += stiffness * ca * cb;
                if damping != 0.0 {
                    part.damping.get_or_insert_with(|| vec![0.0; width * n])[b * width + a] += damping * ca * cb;
                }
            }
        }
    }
    part
}

fn compile_law(model: &RideModel, laws: &ForceLaws, kind: &ElementKind) -> Law {
    match *kind {
        ElementKind::Suspension { rate } | ElementKind::TrackSpan { rate } => Law::Spring { rate },
        ElementKind::Ground { rate } => Law::Ground { rate },
        ElementKind::BumpStop { clearance, rate } if laws.bump_stops => Law::BumpStop { clearance, rate },
        ElementKind::Damper { shock_absorber } => {
            let absorber = model.vehicle.shock_absorbers[shock_absorber].clone();
            let linear = 2.0 * absorber.c1_bar();
            Law::Damper { absorber, linear }
        }
        ElementKind::LinkageFriction { force } => Law::Friction { magnitude: force },
        ElementKind::TrackSegment { rate, clearance } if laws.track_segments => Law::Segment { rate, clearance },
        ElementKind::TrackPull { .. } => Law::Constant,
        _ => Law::Inactive,
    }
}

impl NonlinearModel {
    /// Switching functions of the force laws at (q, q̇, h): each changes sign where a law has a
    /// kink — damper break velocities and zero, friction band edges, bump-stop clearances,
    /// lift-off of a unilateral contact, engagement of a track segment.
    pub fn switching(&self, q: &[f64], qd: &[f64], heights: &[f64], out: &mut Vec<f64>) {
        out.extend(self.switches.iter().map(|s| self.switch_value(s, q, qd, heights)));
    }

    /// The switching functions `which` (indices into [`Self::switching`]'s values) at
    /// (q, q̇, h), each written at its index of `out` (resized to hold them all; the others
    /// are left as they were).
    pub fn switching_some(&self, q: &[f64], qd: &[f64], heights: &[f64], which: &[usize], out: &mut Vec<f64>) {
        out.resize(self.switches.len(), 0.0);
        for &k in which {
            out[k] = self.switch_value(&self.switches[k], q, qd, heights);
        }
    }

    /// One switching function's value.
    fn switch_value(&self, s: &Switch, q: &[f64], qd: &[f64], heights: &[f64]) -> f64 {
        let e = &self.elements[s.element];
        let d = || e.entries.iter().map(|&(j, c)| c * q[j]).sum::<f64>();
        let v = || e.entries.iter().map(|&(j, c)| c * qd[j]).sum::<f64>();
        let h = || height_at(heights, e.input);
        match s.kind {
            SwitchKind::RateMinus(x) => v() - x,
            SwitchKind::RatePlus(x) => v() + x,
            SwitchKind::Rate => v(),
            SwitchKind::DeflectionMinus(c) => d() - c,
            SwitchKind::DeflectionPlus(c) => d() + c,
            SwitchKind::Contact { preload, rate } => preload + rate * (d() + h()),
            SwitchKind::Segment { clearance } => h() - clearance + d().min(0.0),
        }
    }

    /// Worst-case linear stiffness and damping for the RK4 stability limit: every bump stop
    /// and track segment engaged, every damper on its steepest slope, regularized friction as
    /// its band's viscous slope.
    pub(crate) fn stiffest(&self) -> (linalg::Matrix, linalg::Matrix) {
        let n = self.dof;
        let mut k = linalg::Matrix::zeros(n, n);
        let mut c = linalg::Matrix::zeros(n, n);
        let band = match self.laws.friction {
            FrictionLaw::Regularized { band_m_per_s } => Some(band_m_per_s),
            _ => None,
        };
        for e in &self.elements {
            let (stiffness, damping) = match &e.law {
                Law::Spring { rate }
                | Law::Ground { rate }
                | Law::BumpStop { rate, .. }
                | Law::Segment { rate, .. } => (*rate, 0.0),
                Law::Damper { absorber, linear } => {
                    let steepest =
                        [absorber.c1_ns_per_m, absorber.c2_ns_per_m, absorber.c3_ns_per_m, absorber.c4_ns_per_m]
                            .into_iter()
                            .fold(0.0, f64::max);
                    let viscous = match self.laws.dampers {
                        DamperLaw::Piecewise => 2.0 * steepest,
                        DamperLaw::Linear => *linear,
                        DamperLaw::Off => 0.0,
                    };
                    (0.0, viscous + band.map_or(0.0, |b| 2.0 * absorber.friction_n / b))
                }
                Law::Friction { magnitude } => (0.0, band.map_or(0.0, |b| magnitude / b)),
                Law::Constant | Law::Inactive => (0.0, 0.0),
            };
            for &(a, ca) in &e.entries {
                for &(b, cb) in &e.entries {
                    k[(a, b)] += stiffness * ca * cb;
                    c[(a, b)] += damping * ca * cb;
                }
            }
        }
        (k, c)
    }

    /// The mass matrix M.
    pub fn mass(&self) -> &linalg::Matrix {
        &self.mass
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::ModelKind;
    use crate::numeric::rng::SplitMix64;

    /// The summed right-hand side's copy compiled for AVX2 (chosen at run time where the
    /// processor has it) gives the baseline copy's bits: the baseline here is the same code
    /// inlined into this test, compiled without AVX2. The three presets in Models I–IV, 200
    /// seeded states each, with and without an external load. (On a processor without AVX2 both
    /// are the baseline.)
    #[test]
    fn the_vector_copy_of_the_right_hand_side_gives_the_baseline_bits() {
        let mut rng = SplitMix64::new(2026);
        for preset in ["m113a1", "m113a2", "m113a1half"] {
            let vehicle = crate::vehicle::Vehicle::load(preset).unwrap();
            for kind in [ModelKind::I, ModelKind::II, ModelKind::III, ModelKind::IV] {
                let model = RideModel::new(&vehicle, kind).unwrap();
                let nonlinear = NonlinearModel::new(&model, ForceLaws::default());
                let n = nonlinear.dof();
                assert_eq!(nonlinear.linear.width, 8, "{preset} {kind:?}");
                for case in 0..200 {
                    let mut draw = |scale: f64| (0..n).map(|_| scale * (rng.next_f64() - 0.5)).collect::<Vec<f64>>();
                    let (q, qd) = (draw(0.2), draw(2.0));
                    let heights = draw(0.3).into_iter().map(f64::abs).collect::<Vec<f64>>();
                    let load = (case % 2 == 1).then(|| draw(1e4));
                    let (mut dispatched, mut baseline) = (vec![0.0; n], vec![0.0; n]);
                    nonlinear.accelerations_loaded(&q, &qd, &heights, load.as_deref(), &mut dispatched, None);
                    nonlinear.accelerations_padded::<8>(&q, &qd, &heights, load.as_deref(), &mut baseline);
                    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                    assert_eq!(bits(&dispatched), bits(&baseline), "{preset} {kind:?} case {case}");
                    assert!(baseline.iter().all(|a| a.is_finite()));
                }
            }
        }
    }
}
