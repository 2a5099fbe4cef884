//! Suspension kinematics: how each station's springs, dampers and stops see the coordinates.
//!
//! Every element acts along a *row* r (length N) of the coordinates: its deflection is r·q and
//! its generalized force is r times its force (virtual work), so assembled matrices are
//! symmetric by construction.

use crate::vehicle::{Station, TrailingArm};

use super::ModelKind;

/// How the inclined shock absorber's stroke follows the motions of a trailing arm (Models
/// III/IV). See [`Suspension::damper_row`] and `docs/thesis-reading.md#damper-lever`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LinkageReading {
    /// The physical default: one moment arm κ about the torsion-bar axis, that of the line of
    /// action through the hull mount B at the inclination β0, so the stroke rate is
    /// v = κ (φ̇_h − θ̇_w) and an arm locked to the hull does not stroke the damper.
    #[default]
    Physical,
    /// A reading of the thesis's published numbers, not physics: the row of eqs 2.24–2.25
    /// with the hull-pitch lever's (b_s − b_t) cos β0 term reversed in sign (a suspected sign
    /// or depth-reference slip in the thesis's own program), v = λ (ẏ_h − ẏ_w − a_t φ̇_h) +
    /// [(a_t − a_s) sin β0 − (b_s − b_t) cos β0] φ̇_h, λ = S cos γ0 /(R cos θ0).
    Thesis,
}

impl LinkageReading {
    /// `physical` or `thesis`.
    pub fn as_str(self) -> &'static str {
        match self {
            LinkageReading::Physical => "physical",
            LinkageReading::Thesis => "thesis",
        }
    }
}

impl std::fmt::Display for LinkageReading {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

impl std::str::FromStr for LinkageReading {
    type Err = crate::parse::ParseError;
    /// `physical` or `thesis`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "physical" => Ok(LinkageReading::Physical),
            "thesis" => Ok(LinkageReading::Thesis),
            _ => Err(crate::parse::ParseError::new(
                "linkage reading",
                s,
                format!("unknown linkage reading `{s}`: use `physical` (the default) or `thesis`"),
            )),
        }
    }
}

/// Inclined shock-absorber geometry of a trailing arm (thesis Fig 2.18, Table 4.3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DamperGeometry {
    /// Hull end B ahead of the c.g., m.
    pub a_s: f64,
    /// Hull end B below the c.g., m.
    pub b_s: f64,
    /// Inclination β0, rad.
    pub beta0: f64,
    /// Overhang S from the hinge to end A, m.
    pub overhang: f64,
    /// Overhang angle ζ0, rad.
    pub zeta0: f64,
    /// How the stroke follows the motions.
    pub reading: LinkageReading,
}

/// Kinematics and spring of one station's suspension.
#[derive(Debug, Clone, PartialEq)]
pub enum Suspension {
    /// Vertical spring K_i at the wheel centre a_i (Models I/II), eqs 2.1–2.7.
    Idealized {
        /// Wheel position a_i ahead of the c.g., m.
        a: f64,
        /// Vertical rate K_i, N/m.
        rate: f64,
        /// Translational bump stop (clearance d_c in m, stiffness K_b in N/m).
        bump_stop: Option<(f64, f64)>,
    },
    /// Trailing arm with torsion bar (Models III/IV), eqs 2.16–2.29.
    TrailingArm {
        /// Torsion bar position a_t ahead of the c.g., m.
        a_t: f64,
        /// Torsion bar depth b_t below the c.g., m.
        b_t: f64,
        /// Arm length R, m.
        arm_length: f64,
        /// Static arm inclination θ0, rad.
        theta0: f64,
        /// Torsion-bar rate K_θ, N·m/rad.
        k_theta: f64,
        /// Damper mounting geometry, if given.
        damper: Option<DamperGeometry>,
        /// Torsional bump stop (clearance θ_c in rad, stiffness K_θb in N·m/rad).
        bump_stop: Option<(f64, f64)>,
    },
}

impl Suspension {
    /// The suspension `kind` uses at `station`: Models I/II take an idealized station as it is
    /// and the idealized equivalent of a trailing arm; Models III/IV need a trailing arm
    /// (`None` otherwise).
    pub fn for_model(station: &Station, kind: ModelKind, reading: LinkageReading) -> Option<Self> {
        match (&station.idealized, &station.trailing_arm, kind.linkage()) {
            (Some(i), _, false) => Some(Suspension::Idealized {
                a: i.a_m,
                rate: i.stiffness_n_per_m,
                bump_stop: i.bump_stop.as_ref().map(|b| (b.clearance_m, b.stiffness_n_per_m)),
            }),
            (_, Some(arm), false) => Some(idealized_equivalent(arm)),
            (_, Some(arm), true) => Some(trailing_arm(arm, reading)),
            _ => None,
        }
    }

    /// Horizontal position of the wheel centre a_i, m (a_t − R cos θ0 for a trailing arm).
    pub fn wheel_position(&self) -> f64 {
        match *self {
            Suspension::Idealized { a, .. } => a,
            Suspension::TrailingArm { a_t, arm_length, theta0, .. } => a_t - arm_length * theta0.cos(),
        }
    }

    /// Vertical-equivalent spring rate at the wheel, N/m: K_i, or K_θ/(R cos θ0)² for the arm.
    pub fn vertical_rate(&self) -> f64 {
        match *self {
            Suspension::Idealized { rate, .. } => rate,
            Suspension::TrailingArm { k_theta, arm_length, theta0, .. } => {
                k_theta / (arm_length * theta0.cos()).powi(2)
            }
        }
    }

    /// Lever R cos θ0 between a vertical wheel motion and an arm rotation, m (1 for idealized).
    pub fn arm_lever(&self) -> f64 {
        match *self {
            Suspension::Idealized { .. } => 1.0,
            Suspension::TrailingArm { arm_length, theta0, .. } => arm_length * theta0.cos(),
        }
    }

    /// Bump stop as a vertical-equivalent (clearance m, stiffness N/m) on the suspension
    /// deflection. The torsional stop (eqs 2.28–2.29) acts on the arm twist τ = δ/(R cos θ0), so
    /// it is the same element with clearance θ_c R cos θ0 and stiffness K_θb/(R cos θ0)².
    pub fn bump_stop_vertical(&self) -> Option<(f64, f64)> {
        match *self {
            Suspension::Idealized { bump_stop, .. } => bump_stop,
            Suspension::TrailingArm { bump_stop, .. } => {
                let lever = self.arm_lever();
                bump_stop.map(|(clearance, k)| (clearance * lever, k / (lever * lever)))
            }
        }
    }

    /// Suspension deflection row: δ = y_h − a_i φ_h − y_w (compression positive, eq 2.1). For
    /// the arm δ = R cos θ0 (φ_h − θ_w), the torsion-bar twist times the lever (eq 2.19), so
    /// ½ K_θ (φ_h − θ_w)² = ½ K_i δ²: the linkage's stiffness equals Model I's.
    pub fn deflection_row(&self, n: usize, station: usize) -> Vec<f64> {
        let mut r = vec![0.0; n];
        r[0] = 1.0;
        r[1] = -self.wheel_position();
        r[2 + station] = -1.0;
        r
    }

    /// Row of the relative velocity across the shock absorber (extension positive).
    ///
    /// Idealized: v = ẏ_h − a_i φ̇_h − ẏ_w (eq 2.6). Trailing arm, physical reading: the damper
    /// acts along the line through its hull mount B (a_s, b_s) at the inclination β0; the arm
    /// rotates relative to the hull by φ_h − θ_w about the torsion bar (a_t, b_t), so the
    /// stroke rate is v = κ (φ̇_h − θ̇_w) with the line's moment arm about the bar
    /// κ = (a_t − a_s) sin β0 + (b_s − b_t) cos β0 and θ_w = (y_w − y_h + a_t φ_h)/(R cos θ0)
    /// (eq 2.19). The arm mount A (S, ζ0) lies on that line for a consistent description
    /// (checked by `vehicle check`); then κ = S cos γ0, γ0 = β0 + θ0 + ζ0 − π/2, and this is
    /// exactly eqs 2.24–2.25 with the first term of v_A read as the hull's y_h (only then do the
    /// damper forces match the generalized forces of eqs 2.16–2.18). B with β0 is used, not A,
    /// because the thesis's inclination study (§4.6) varies β0 with the hull mount fixed and
    /// the hull mounts are tabulated directly (Table 4.3), while A is given through S_L, S_P
    /// and ζ0. For the thesis reading see [`LinkageReading::Thesis`]. `None` for an arm
    /// without geometry.
    pub fn damper_row(&self, n: usize, station: usize) -> Option<Vec<f64>> {
        match *self {
            Suspension::Idealized { .. } => Some(self.deflection_row(n, station)),
            Suspension::TrailingArm { a_t, b_t, arm_length, theta0, damper, .. } => {
                let g = damper?;
                let lever = arm_length * theta0.cos();
                let from_b =
                    |depth_sign: f64| (a_t - g.a_s) * g.beta0.sin() + depth_sign * (g.b_s - b_t) * g.beta0.cos();
                let (pitch_lever, arm_lever) = match g.reading {
                    LinkageReading::Physical => (from_b(1.0), from_b(1.0)),
                    LinkageReading::Thesis => {
                        let gamma0 = g.beta0 + theta0 + g.zeta0 - std::f64::consts::FRAC_PI_2;
                        (from_b(-1.0), g.overhang * gamma0.cos())
                    }
                };
                // v = pitch_lever φ̇_h − arm_lever θ̇_w, θ̇_w = (ẏ_w − ẏ_h + a_t φ̇_h)/(R cos θ0).
                let lambda = arm_lever / lever;
                let mut r = vec![0.0; n];
                r[0] = lambda;
                r[1] = pitch_lever - lambda * a_t;
                r[2 + station] = -lambda;
                Some(r)
            }
        }
    }

    /// Row of the wheel's fore-aft motion x_w = b_t φ_h + (y_w − y_h + a_t φ_h) tan θ0
    /// (eq 2.20); `None` for an idealized suspension (the wheel moves vertically only).
    pub fn fore_aft_row(&self, n: usize, station: usize) -> Option<Vec<f64>> {
        match *self {
            Suspension::Idealized { .. } => None,
            Suspension::TrailingArm { a_t, b_t, theta0, .. } => {
                let t = theta0.tan();
                let mut r = vec![0.0; n];
                r[0] = -t;
                r[1] = b_t + a_t * t;
                r[2 + station] = t;
                Some(r)
            }
        }
    }

    /// Row of the road-arm rotation θ_w = (y_w − y_h + a_t φ_h)/(R cos θ0) (eq 2.19), rad;
    /// `None` for an idealized suspension.
    pub fn arm_rotation_row(&self, n: usize, station: usize) -> Option<Vec<f64>> {
        match *self {
            Suspension::Idealized { .. } => None,
            Suspension::TrailingArm { a_t, .. } => {
                let lever = self.arm_lever();
                let mut r = vec![0.0; n];
                r[0] = -1.0 / lever;
                r[1] = a_t / lever;
                r[2 + station] = 1.0 / lever;
                Some(r)
            }
        }
    }
}

fn trailing_arm(arm: &TrailingArm, reading: LinkageReading) -> Suspension {
    Suspension::TrailingArm {
        a_t: arm.a_t_m,
        b_t: arm.b_t_m,
        arm_length: arm.arm_length_m,
        theta0: arm.theta0_rad,
        k_theta: arm.k_theta_nm_per_rad,
        damper: arm.damper_mount.as_ref().map(|m| DamperGeometry {
            a_s: m.a_s_m,
            b_s: m.b_s_m,
            beta0: m.beta0_rad.unwrap_or_else(|| crate::vehicle::geometry::implied_beta0(arm, m)),
            overhang: m.overhang_m(),
            zeta0: m.zeta0(),
            reading,
        }),
        bump_stop: arm.bump_stop.as_ref().map(|b| (b.clearance_rad, b.stiffness_nm_per_rad)),
    }
}

/// The idealized suspension equivalent to a trailing arm: wheel at a_t − R cos θ0, rate
/// K_θ/(R cos θ0)², bump stop as given for Models I/II or the vertical equivalent of the
/// torsional one.
fn idealized_equivalent(arm: &TrailingArm) -> Suspension {
    let linkage = trailing_arm(arm, LinkageReading::Physical);
    let bump_stop = match &arm.idealized_bump_stop {
        Some(b) => Some((b.clearance_m, b.stiffness_n_per_m)),
        None => linkage.bump_stop_vertical(),
    };
    Suspension::Idealized { a: linkage.wheel_position(), rate: linkage.vertical_rate(), bump_stop }
}
