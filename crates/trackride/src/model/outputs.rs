//! Derived outputs: linear maps of the coordinates, defined once for every analysis
//! (eqs 2.19–2.21, 4.9–4.10, 4.33–4.34, 4.49, 4.52, 4.54).

use super::RideModel;
use crate::parse::ParseError;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;
use thiserror::Error;

/// A response quantity. Stations are 1-based, as in the thesis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum OutputKind {
    /// Hull c.g. bounce y_h, m (downward positive).
    HullBounce,
    /// Hull pitch φ_h, rad (nose-up positive).
    HullPitch,
    /// Pitch expressed as the vertical motion a_1 φ_h at the first station (a_t1 for the
    /// trailing arm), m: the thesis's pitch transmissibility numerator (§4.6.2).
    PitchAtFirstStation,
    /// Driver's vertical motion y_h − a_dr φ_h (eq 4.33), m.
    DriverVertical,
    /// Driver's fore-aft motion b_dr φ_h (eq 4.34), m.
    DriverLongitudinal,
    /// Road-wheel bounce y_wk, m.
    WheelBounce(usize),
    /// Suspension (linkage) deflection y_h − a_k φ_h − y_wk, compression positive (eq 4.52), m.
    SuspensionDeflection(usize),
    /// Relative displacement across the shock absorber (eq 4.49), m; damped stations only.
    DamperStroke(usize),
    /// Road-arm rotation θ_wk (eq 2.19), rad; trailing arm only.
    ArmRotation(usize),
    /// Road-arm rotation relative to the hull φ_h − θ_wk (torsion-bar twist, eq 4.54), rad.
    ArmTwist(usize),
    /// Wheel fore-aft motion x_wk (eq 2.20), m; trailing arm only.
    WheelForeAft(usize),
    /// Fore-aft motion of the hull floor at the torsion bars x_f = b_t φ_h (eq 2.21), m.
    HullFloorForeAft,
}

impl OutputKind {
    /// Unit of the output's displacement.
    pub fn unit(self) -> &'static str {
        match self {
            OutputKind::HullPitch | OutputKind::ArmRotation(_) | OutputKind::ArmTwist(_) => "rad",
            _ => "m",
        }
    }
}

impl fmt::Display for OutputKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            OutputKind::HullBounce => write!(f, "hull-bounce"),
            OutputKind::HullPitch => write!(f, "hull-pitch"),
            OutputKind::PitchAtFirstStation => write!(f, "pitch-at-first-station"),
            OutputKind::DriverVertical => write!(f, "driver-vertical"),
            OutputKind::DriverLongitudinal => write!(f, "driver-longitudinal"),
            OutputKind::WheelBounce(k) => write!(f, "wheel-{k}"),
            OutputKind::SuspensionDeflection(k) => write!(f, "suspension-{k}"),
            OutputKind::DamperStroke(k) => write!(f, "damper-{k}"),
            OutputKind::ArmRotation(k) => write!(f, "arm-rotation-{k}"),
            OutputKind::ArmTwist(k) => write!(f, "arm-twist-{k}"),
            OutputKind::WheelForeAft(k) => write!(f, "wheel-fore-aft-{k}"),
            OutputKind::HullFloorForeAft => write!(f, "hull-floor-fore-aft"),
        }
    }
}

/// Constructor of a per-station output from its 1-based station number.
type StationOutput = fn(usize) -> OutputKind;

impl FromStr for OutputKind {
    type Err = ParseError;
    /// Parses the names printed by `Display`, e.g. `hull-bounce`, `damper-1`, `arm-rotation-3`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let fixed = [
            OutputKind::HullBounce,
            OutputKind::HullPitch,
            OutputKind::PitchAtFirstStation,
            OutputKind::DriverVertical,
            OutputKind::DriverLongitudinal,
            OutputKind::HullFloorForeAft,
        ];
        if let Some(k) = fixed.iter().find(|k| k.to_string() == s) {
            return Ok(*k);
        }
        let per_station: [(&str, StationOutput); 6] = [
            ("wheel-fore-aft-", OutputKind::WheelForeAft),
            ("arm-rotation-", OutputKind::ArmRotation),
            ("arm-twist-", OutputKind::ArmTwist),
            ("suspension-", OutputKind::SuspensionDeflection),
            ("damper-", OutputKind::DamperStroke),
            ("wheel-", OutputKind::WheelBounce),
        ];
        for (prefix, make) in per_station {
            if let Some(rest) = s.strip_prefix(prefix)
                && let Ok(k) = rest.parse::<usize>()
            {
                return Ok(make(k));
            }
        }
        Err(ParseError::new(
            "output",
            s,
            format!(
                "unknown output `{s}`: use hull-bounce, hull-pitch, pitch-at-first-station, driver-vertical, driver-longitudinal, hull-floor-fore-aft, or wheel-K, suspension-K, damper-K, arm-rotation-K, arm-twist-K, wheel-fore-aft-K (K = station 1..n)"
            ),
        ))
    }
}

/// An output and its row: output = row · q.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OutputMap {
    /// Which output.
    pub kind: OutputKind,
    /// Row of length N.
    pub row: Vec<f64>,
}

/// Why a model has no such output.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Error)]
#[non_exhaustive]
pub enum OutputError {
    /// The output names a station the vehicle does not have.
    #[error("output `{output}`: station {station} does not exist (1..{count})")]
    NoSuchStation {
        /// The output.
        output: OutputKind,
        /// The station asked for (1-based).
        station: usize,
        /// The vehicle's number of stations.
        count: usize,
    },
    /// A damper stroke at a station without a shock absorber.
    #[error("output `{output}`: station {station} has no shock absorber")]
    NoShockAbsorber {
        /// The output.
        output: OutputKind,
        /// The station (1-based).
        station: usize,
    },
    /// A damper stroke without a damper geometry.
    #[error("output `{output}`: no damper geometry")]
    NoDamperGeometry {
        /// The output.
        output: OutputKind,
    },
    /// An output of the trailing arm asked of an idealized model (I or II).
    #[error("output `{output}` exists only for the trailing-arm Models III and IV")]
    LinkageOnly {
        /// The output.
        output: OutputKind,
    },
}

impl RideModel {
    /// The row of `kind`, or an error saying why this model has no such output.
    pub fn output_row(&self, kind: OutputKind) -> Result<Vec<f64>, OutputError> {
        let n = self.dof();
        let unit = |j: usize| {
            let mut r = vec![0.0; n];
            r[j] = 1.0;
            r
        };
        let count = self.station_count();
        let station = |k: usize| -> Result<usize, OutputError> {
            if (1..=count).contains(&k) {
                Ok(k - 1)
            } else {
                Err(OutputError::NoSuchStation { output: kind, station: k, count })
            }
        };
        let linkage_only = || OutputError::LinkageOnly { output: kind };
        let driver = &self.vehicle.driver;
        Ok(match kind {
            OutputKind::HullBounce => unit(0),
            OutputKind::HullPitch => unit(1),
            OutputKind::PitchAtFirstStation => {
                let mut r = vec![0.0; n];
                r[1] = self.first_station_lever();
                r
            }
            OutputKind::DriverVertical => {
                let mut r = unit(0);
                r[1] = -driver.a_m;
                r
            }
            OutputKind::DriverLongitudinal => {
                let mut r = vec![0.0; n];
                r[1] = driver.b_m;
                r
            }
            OutputKind::WheelBounce(k) => unit(2 + station(k)?),
            OutputKind::SuspensionDeflection(k) => {
                let i = station(k)?;
                self.stations[i].suspension.deflection_row(n, i)
            }
            OutputKind::DamperStroke(k) => {
                let i = station(k)?;
                if self.stations[i].shock_absorber.is_none() {
                    return Err(OutputError::NoShockAbsorber { output: kind, station: k });
                }
                self.stations[i].suspension.damper_row(n, i).ok_or(OutputError::NoDamperGeometry { output: kind })?
            }
            OutputKind::ArmRotation(k) => {
                let i = station(k)?;
                self.stations[i].suspension.arm_rotation_row(n, i).ok_or_else(linkage_only)?
            }
            OutputKind::ArmTwist(k) => {
                let i = station(k)?;
                let lever = self.stations[i].suspension.arm_lever();
                if !self.kind.linkage() {
                    return Err(linkage_only());
                }
                self.stations[i].suspension.deflection_row(n, i).iter().map(|x| x / lever).collect()
            }
            OutputKind::WheelForeAft(k) => {
                let i = station(k)?;
                self.stations[i].suspension.fore_aft_row(n, i).ok_or_else(linkage_only)?
            }
            OutputKind::HullFloorForeAft => {
                let b_t = match self.stations[0].suspension {
                    super::Suspension::TrailingArm { b_t, .. } => b_t,
                    _ => return Err(linkage_only()),
                };
                let mut r = vec![0.0; n];
                r[1] = b_t;
                r
            }
        })
    }

    /// Lever of the thesis's pitch transmissibility: a_1 (Models I/II) or a_t1 (III/IV), m.
    pub fn first_station_lever(&self) -> f64 {
        match self.stations[0].suspension {
            super::Suspension::TrailingArm { a_t, .. } => a_t,
            ref s => s.wheel_position(),
        }
    }

    /// Every output this model has, in a fixed order.
    pub fn output_maps(&self) -> Vec<OutputMap> {
        let mut kinds = vec![
            OutputKind::HullBounce,
            OutputKind::HullPitch,
            OutputKind::PitchAtFirstStation,
            OutputKind::DriverVertical,
            OutputKind::DriverLongitudinal,
            OutputKind::HullFloorForeAft,
        ];
        for k in 1..=self.station_count() {
            kinds.extend([
                OutputKind::WheelBounce(k),
                OutputKind::SuspensionDeflection(k),
                OutputKind::DamperStroke(k),
                OutputKind::ArmRotation(k),
                OutputKind::ArmTwist(k),
                OutputKind::WheelForeAft(k),
            ]);
        }
        kinds.into_iter().filter_map(|kind| self.output_row(kind).ok().map(|row| OutputMap { kind, row })).collect()
    }
}
