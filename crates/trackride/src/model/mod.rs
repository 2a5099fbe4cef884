//! The four in-plane ride models of the thesis (Chapter 2) built from a [`Vehicle`].
//!
//! | Model | suspension | track |
//! |---|---|---|
//! | I   | idealized vertical spring/damper (§2.3.1) | none: tires on the ground |
//! | II  | idealized (§2.3.2) | pads in series with tires, μ_W springs between wheels |
//! | III | trailing-arm torsion bar with inclined damper (§2.3.3) | none |
//! | IV  | trailing arm (§2.3.4) | as Model II |
//!
//! **Coordinates** (thesis eq 4.1): q = [y_h, φ_h, y_w1 … y_wn], measured from static
//! equilibrium. The thesis's signs are kept so equations can be checked against it line by line:
//! vertical motions y are positive **downward** (gravity enters as +m g, eq 2.1), the hull pitch
//! φ_h is positive **nose-up**, so the hull moves down by y_h − a φ_h at a point a ahead of the
//! c.g.; horizontal motions x are positive forward (x = b φ_h at a point b below the c.g.).
//!
//! **Whole-vehicle symmetric form**: every per-side element (wheel, spring, tire, damper, track
//! spring) is counted twice and the hull has the whole-vehicle mass and inertia. This has the
//! same eigenvalues and responses as the thesis's per-side wheel equations, with symmetric
//! mass, damping and stiffness matrices.
//!
//! One set of [`element`]s serves every analysis: the linear matrices are assembled from them
//! and the (later) nonlinear right-hand side evaluates the same elements with their force laws.

pub mod element;
pub mod forces;
mod kinematics;
pub mod outputs;
pub mod read_fields;
mod statics;

pub use kinematics::{LinkageReading, Suspension};
pub use outputs::{OutputError, OutputKind, OutputMap};
pub use statics::StaticEquilibrium;

use crate::numeric::linalg::Matrix;
use crate::vehicle::Vehicle;
use element::{Element, ElementKind};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;
use thiserror::Error;

/// Standard gravity, m/s².
pub const GRAVITY: f64 = 9.80665;

/// Which of the thesis's four models.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum ModelKind {
    /// Idealized suspension, wheeled (§2.3.1).
    I,
    /// Idealized suspension, tracked (§2.3.2).
    II,
    /// Trailing-arm suspension, wheeled (§2.3.3).
    III,
    /// Trailing-arm suspension, tracked (§2.3.4).
    IV,
}

impl ModelKind {
    /// All four, in order.
    pub const ALL: [ModelKind; 4] = [ModelKind::I, ModelKind::II, ModelKind::III, ModelKind::IV];

    /// Whether the model includes the track.
    pub fn tracked(self) -> bool {
        matches!(self, ModelKind::II | ModelKind::IV)
    }

    /// Whether the model uses the trailing-arm linkage kinematics.
    pub fn linkage(self) -> bool {
        matches!(self, ModelKind::III | ModelKind::IV)
    }

    /// Roman numeral.
    pub fn as_str(self) -> &'static str {
        match self {
            ModelKind::I => "I",
            ModelKind::II => "II",
            ModelKind::III => "III",
            ModelKind::IV => "IV",
        }
    }
}

impl fmt::Display for ModelKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl FromStr for ModelKind {
    type Err = ModelError;
    /// Accepts `I`..`IV` (any case) and `1`..`4`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.trim().to_ascii_uppercase().as_str() {
            "I" | "1" => Ok(ModelKind::I),
            "II" | "2" => Ok(ModelKind::II),
            "III" | "3" => Ok(ModelKind::III),
            "IV" | "4" => Ok(ModelKind::IV),
            _ => Err(ModelError::UnknownModel { name: s.to_string() }),
        }
    }
}

/// Why a model cannot be built for a vehicle.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ModelError {
    /// Not one of I..IV.
    #[error("unknown model `{name}`: use I, II, III or IV (or 1..4)")]
    UnknownModel {
        /// What was given.
        name: String,
    },
    /// The vehicle lacks something the model needs.
    #[error("vehicle `{vehicle}` cannot be run as Model {model}: {reason}")]
    Unsupported {
        /// Vehicle name.
        vehicle: String,
        /// Requested model.
        model: ModelKind,
        /// What is missing.
        reason: String,
    },
    /// Static equilibrium does not exist or is not physical.
    #[error("vehicle `{vehicle}`, Model {model}: no physical static equilibrium: {reason}")]
    Statics {
        /// Vehicle name.
        vehicle: String,
        /// Model.
        model: ModelKind,
        /// Why.
        reason: String,
    },
}

/// How the shock absorbers enter the linear(ized) damping matrix.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum LinearDamping {
    /// The symmetric low-velocity slope C̄1 = (C1 + C3)/2 of each shock absorber (eq 4.37), the
    /// thesis's "nominal" damping.
    Nominal,
    /// The same constant coefficient c (N·s/m) at every damped station (the thesis's
    /// constant-damping studies, Tables 4.5b–4.9).
    Constant(f64),
    /// No damping.
    Undamped,
}

impl FromStr for LinearDamping {
    type Err = crate::ParseError;
    /// Reads `nominal` (C̄1 of each shock absorber, eq 4.37), `none` (or `0`), or a constant
    /// coefficient in N·s/m at every damped station (finite, not negative).
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let refuse = |message: String| Err(crate::ParseError::new("damping", s, message));
        match s {
            "nominal" => Ok(LinearDamping::Nominal),
            "none" | "0" => Ok(LinearDamping::Undamped),
            _ => match s.parse::<f64>() {
                Ok(c) if c.is_finite() && c >= 0.0 => Ok(LinearDamping::Constant(c)),
                Ok(c) if c.is_finite() => refuse(format!(
                    "a damping coefficient must not be negative, got {} N·s/m",
                    crate::numbers::compact(c)
                )),
                Ok(_) => refuse(format!(
                    "`{s}` is not a finite number: give `nominal`, `none` or a damping coefficient in N·s/m"
                )),
                Err(_) => {
                    refuse(format!("`{s}` is not `nominal`, `none` or a non-negative damping coefficient in N·s/m"))
                }
            },
        }
    }
}

impl LinearDamping {
    /// Describes the damping for an output's header.
    pub fn label(self) -> String {
        match self {
            LinearDamping::Nominal => "nominal (C1bar = (C1+C3)/2 of each shock absorber)".into(),
            LinearDamping::Constant(c) => format!("constant {c} N s/m at the damped stations"),
            LinearDamping::Undamped => "none".into(),
        }
    }
}

/// One road-wheel station as the model sees it (per side).
#[derive(Debug, Clone, PartialEq)]
pub struct StationModel {
    /// Unsprung mass of one wheel unit, kg.
    pub wheel_mass: f64,
    /// Vertical stiffness between wheel and ground, N/m: the tire (Models I/III) or tire and
    /// track pad in series K_tr = K_p K_w /(K_p + K_w) (eq 2.12, Models II/IV).
    pub ground_stiffness: f64,
    /// Suspension kinematics and spring.
    pub suspension: Suspension,
    /// Shock absorber fitted here (index into the vehicle's `shock_absorbers`), if any.
    pub shock_absorber: Option<usize>,
}

/// A vehicle assembled as one of the four models, about its static equilibrium. Its parts are
/// read through accessors: built together, they cannot be changed one without the others (a
/// changed vehicle is a new model, [`RideModel::new`]).
#[derive(Debug, Clone)]
pub struct RideModel {
    /// Which model.
    pub(crate) kind: ModelKind,
    /// How the trailing arms' shock absorbers stroke (Models III/IV; see [`LinkageReading`]).
    pub(crate) linkage_reading: LinkageReading,
    /// The vehicle description it was built from.
    pub(crate) vehicle: Vehicle,
    /// Hull mass used, kg (untracked for I/III, tracked for II/IV).
    pub(crate) hull_mass: f64,
    /// Hull pitch inertia used, kg·m².
    pub(crate) pitch_inertia: f64,
    /// Stations, front to rear.
    pub(crate) stations: Vec<StationModel>,
    /// The elastic and dissipative elements (whole vehicle, both sides).
    pub(crate) elements: Vec<Element>,
    /// Static equilibrium under gravity on flat ground.
    pub(crate) statics: StaticEquilibrium,
}

impl RideModel {
    /// Which model.
    pub fn kind(&self) -> ModelKind {
        self.kind
    }

    /// How the trailing arms' shock absorbers stroke (Models III/IV).
    pub fn linkage_reading(&self) -> LinkageReading {
        self.linkage_reading
    }

    /// The vehicle description it was built from.
    pub fn vehicle(&self) -> &Vehicle {
        &self.vehicle
    }

    /// Hull mass used, kg (untracked for I/III, tracked for II/IV).
    pub fn hull_mass_kg(&self) -> f64 {
        self.hull_mass
    }

    /// Hull pitch inertia used, kg·m².
    pub fn pitch_inertia_kg_m2(&self) -> f64 {
        self.pitch_inertia
    }

    /// Stations, front to rear.
    pub fn stations(&self) -> &[StationModel] {
        &self.stations
    }

    /// The elastic and dissipative elements (whole vehicle, both sides).
    pub fn elements(&self) -> &[Element] {
        &self.elements
    }

    /// Static equilibrium under gravity on flat ground.
    pub fn statics(&self) -> &StaticEquilibrium {
        &self.statics
    }
}

/// Linear(ized) equations of motion M q̈ + C q̇ + K q = K_f y_0 (eq 4.6) about static equilibrium.
#[derive(Debug, Clone)]
pub struct LinearModel {
    /// Mass matrix M (N×N), kg and kg·m.
    pub mass: Matrix,
    /// Damping matrix C (N×N), N·s/m.
    pub damping: Matrix,
    /// Stiffness matrix K (N×N), N/m.
    pub stiffness: Matrix,
    /// Input matrix K_f (N×n): generalized force per metre of ground input under each wheel.
    pub input: Matrix,
}

impl RideModel {
    /// Builds `kind` for `vehicle` (physical linkage reading) and solves its static
    /// equilibrium.
    ///
    /// ```
    /// use trackride::model::{ModelKind, RideModel};
    /// use trackride::vehicle::Vehicle;
    /// let vehicle = Vehicle::load("m113a1")?;
    /// let model = RideModel::new(&vehicle, ModelKind::IV)?;
    /// // Hull bounce and pitch, and one coordinate per road-wheel station.
    /// assert_eq!((model.station_count(), model.dof()), (5, 7));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn new(vehicle: &Vehicle, kind: ModelKind) -> Result<Self, ModelError> {
        Self::with_linkage_reading(vehicle, kind, LinkageReading::Physical)
    }

    /// Builds `kind` for `vehicle` with the given reading of the shock-absorber linkage
    /// (it matters for Models III/IV only) and solves its static equilibrium.
    pub fn with_linkage_reading(
        vehicle: &Vehicle,
        kind: ModelKind,
        reading: LinkageReading,
    ) -> Result<Self, ModelError> {
        vehicle.validate().map_err(|e| unsupported(vehicle, kind, e.to_string()))?;
        let (hull_mass, pitch_inertia) = hull_properties(vehicle, kind)?;
        let stations = station_models(vehicle, kind, reading)?;
        let elements = element::assemble(vehicle, kind, &stations);
        let mut model = RideModel {
            kind,
            linkage_reading: reading,
            vehicle: vehicle.clone(),
            hull_mass,
            pitch_inertia,
            stations,
            elements,
            statics: StaticEquilibrium::default(),
        };
        model.statics = statics::solve(&model)?;
        Ok(model)
    }

    /// Number of generalized coordinates N = 2 + n.
    pub fn dof(&self) -> usize {
        2 + self.stations.len()
    }

    /// Number of road-wheel stations n.
    pub fn station_count(&self) -> usize {
        self.stations.len()
    }

    /// Name of each generalized coordinate: `hull bounce`, `hull pitch`, `wheel 1`, ...
    pub fn coordinate_names(&self) -> Vec<String> {
        let mut names = vec!["hull bounce".to_string(), "hull pitch".to_string()];
        names.extend((1..=self.stations.len()).map(|i| format!("wheel {i}")));
        names
    }

    /// Mass matrix M from the kinetic energy (eqs 2.16–2.18, 2.30–2.32 for the trailing arm).
    ///
    /// For the trailing arm the wheel also moves fore and aft,
    /// x_w = b_t φ_h + (y_w − y_h + a_t φ_h) tan θ0 (eq 2.20), so the kinetic energy
    /// T = ½ m_h ẏ_h² + ½ I_h φ̇_h² + Σ ½ (2 m_w)(ẏ_w² + ẋ_w²) gives, with the row
    /// ∂ẋ_w/∂q̇ = [−tan θ0, b_t + a_t tan θ0, …, tan θ0 (wheel), …], the terms
    /// M += 2 m_w (∂ẋ_w/∂q̇)ᵀ(∂ẋ_w/∂q̇): hull bounce 2 m_w tan²θ0, pitch
    /// 2 m_w (b_t + a_t tan θ0)², wheel 2 m_w (1 + tan²θ0) and the couplings of eq 2.16–2.18.
    /// (Eq 2.17 as printed drops the pitch–wheel coupling that eq 2.31 has: a typo, the
    /// energy gives it.)
    pub fn mass_matrix(&self) -> Matrix {
        let n = self.dof();
        let mut m = Matrix::zeros(n, n);
        m[(0, 0)] = self.hull_mass;
        m[(1, 1)] = self.pitch_inertia;
        for (i, st) in self.stations.iter().enumerate() {
            let w = 2 + i;
            m[(w, w)] += 2.0 * st.wheel_mass;
            if let Some(row) = st.suspension.fore_aft_row(n, i) {
                add_outer(&mut m, &row, 2.0 * st.wheel_mass);
            }
        }
        m
    }

    /// Stiffness matrix K: the linear springs (suspension, ground, inter-wheel track), whole
    /// vehicle. Bump stops and free track segments are inactive about static equilibrium.
    pub fn stiffness_matrix(&self) -> Matrix {
        let n = self.dof();
        let mut k = Matrix::zeros(n, n);
        for e in self.elements.iter().filter(|e| e.kind.is_linear_spring()) {
            add_outer(&mut k, &e.row, e.stiffness());
        }
        k
    }

    /// Damping matrix C for the chosen linear damping of the shock absorbers.
    pub fn damping_matrix(&self, damping: LinearDamping) -> Matrix {
        let n = self.dof();
        let mut c = Matrix::zeros(n, n);
        for e in &self.elements {
            if let ElementKind::Damper { shock_absorber, .. } = e.kind {
                let coefficient = match damping {
                    LinearDamping::Nominal => self.vehicle.shock_absorbers[shock_absorber].c1_bar(),
                    LinearDamping::Constant(value) => value,
                    LinearDamping::Undamped => 0.0,
                };
                add_outer(&mut c, &e.row, 2.0 * coefficient);
            }
        }
        c
    }

    /// Input matrix K_f (N×n): a ground displacement y_0i under wheel i (positive downward, as
    /// every y) pushes wheel i through its ground stiffness, both sides.
    pub fn input_matrix(&self) -> Matrix {
        let mut kf = Matrix::zeros(self.dof(), self.stations.len());
        for (i, st) in self.stations.iter().enumerate() {
            kf[(2 + i, i)] = 2.0 * st.ground_stiffness;
        }
        kf
    }

    /// The linear(ized) model about static equilibrium.
    pub fn linear(&self, damping: LinearDamping) -> LinearModel {
        LinearModel {
            mass: self.mass_matrix(),
            damping: self.damping_matrix(damping),
            stiffness: self.stiffness_matrix(),
            input: self.input_matrix(),
        }
    }

    /// Gravity's generalized force F_g = g [m_h, 0, 2 m_w1, …] (y positive downward).
    pub fn gravity_force(&self) -> Vec<f64> {
        let mut f = vec![0.0; self.dof()];
        f[0] = self.hull_mass * GRAVITY;
        for (i, st) in self.stations.iter().enumerate() {
            f[2 + i] = 2.0 * st.wheel_mass * GRAVITY;
        }
        f
    }

    /// Total weight of the vehicle as modelled, N.
    pub fn weight(&self) -> f64 {
        self.gravity_force().iter().sum()
    }
}

fn add_outer(m: &mut Matrix, row: &[f64], scale: f64) {
    for (a, ra) in row.iter().enumerate().filter(|(_, r)| **r != 0.0) {
        for (b, rb) in row.iter().enumerate().filter(|(_, r)| **r != 0.0) {
            m[(a, b)] += scale * ra * rb;
        }
    }
}

fn unsupported(vehicle: &Vehicle, model: ModelKind, reason: impl Into<String>) -> ModelError {
    ModelError::Unsupported { vehicle: vehicle.name.clone(), model, reason: reason.into() }
}

fn hull_properties(vehicle: &Vehicle, kind: ModelKind) -> Result<(f64, f64), ModelError> {
    if kind.tracked() && vehicle.track.is_none() {
        return Err(unsupported(vehicle, kind, "it has no [track] table"));
    }
    vehicle.hull.for_model(kind.tracked()).ok_or_else(|| {
        unsupported(vehicle, kind, "hull.track_share_kg and hull.track_share_pitch_inertia_kg_m2 are required")
    })
}

fn station_models(
    vehicle: &Vehicle,
    kind: ModelKind,
    reading: LinkageReading,
) -> Result<Vec<StationModel>, ModelError> {
    let pad = vehicle.track.as_ref().map(|t| t.pad_stiffness_n_per_m);
    vehicle
        .stations
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let suspension = Suspension::for_model(s, kind, reading).ok_or_else(|| {
                unsupported(vehicle, kind, format!("station {} has an idealized suspension; Models III and IV need a trailing arm at every station", i + 1))
            })?;
            let ground_stiffness = match (kind.tracked(), pad) {
                (true, Some(kp)) => kp * s.tire_stiffness_n_per_m / (kp + s.tire_stiffness_n_per_m),
                _ => s.tire_stiffness_n_per_m,
            };
            let shock_absorber = vehicle.shock_absorbers.iter().position(|sa| sa.stations.contains(&(i + 1)));
            Ok(StationModel { wheel_mass: s.wheel_mass_kg, ground_stiffness, suspension, shock_absorber })
        })
        .collect()
}

impl RideModel {
    /// Horizontal positions (m, + ahead of the c.g.) of the points where the model reads the
    /// terrain: each road wheel's contact point (under its centre, point contact), then, for the
    /// tracked models, the midpoints of the leading and trailing free track segments.
    pub fn contact_points(&self) -> Vec<f64> {
        let mut points: Vec<f64> = self.stations.iter().map(|s| s.suspension.wheel_position()).collect();
        if let (true, Some(track)) = (self.kind.tracked(), &self.vehicle.track) {
            // The leading segment spans the front guide wheel and the first road wheel, the
            // trailing one the last road wheel and the rear guide wheel (eqs 4.23–4.24: the
            // trailing contact follows the last wheel by τ_I).
            let (first, last) = (points[0], points[points.len() - 1]);
            points.push(0.5 * (track.front_wheel.a_m + first));
            points.push(0.5 * (last + track.rear_wheel.a_m));
        }
        points
    }
}
