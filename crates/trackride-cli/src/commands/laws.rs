//! Options choosing the nonlinearities of the time-domain model, shared by the commands.

use trackride::model::forces::{Contact, DamperLaw, ForceLaws, FrictionLaw};

/// `--dampers`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum DamperChoice {
    /// Asymmetric piecewise-linear curve (eq 2.5).
    Piecewise,
    /// Linear, nominal slope (C1 + C3)/2.
    Linear,
    /// No shock absorbers.
    Off,
}

/// `--friction`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum FrictionChoice {
    /// Linear within ± --friction-band, Coulomb outside (default; integrates robustly).
    Regularized,
    /// Ideal Coulomb sgn law of the thesis.
    Ideal,
    /// No friction.
    Off,
}

/// `--contact`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ContactChoice {
    /// Tires only push: a wheel may lift off (default).
    Unilateral,
    /// Tires also pull: every wheel stays in contact (the thesis's assumption).
    Bilateral,
}

/// Nonlinearity options.
#[derive(Debug, Clone, clap::Args)]
pub struct LawArgs {
    /// Shock-absorber law.
    #[arg(long, value_enum, default_value = "piecewise")]
    pub dampers: DamperChoice,
    /// Coulomb friction law (shock absorbers and linkages).
    #[arg(long, value_enum, default_value = "regularized")]
    pub friction: FrictionChoice,
    /// Half-width of the regularized friction band, m/s.
    #[arg(long, default_value_t = 0.01, allow_hyphen_values = true, value_parser = crate::commands::Number::positive("m/s"))]
    pub friction_band: f64,
    /// Wheel-ground contact [default: unilateral for `transient` (a wheel may lift off),
    /// bilateral for `harmonic` (steady state about the static position, as the thesis)].
    #[arg(long, value_enum)]
    pub contact: Option<ContactChoice>,
    /// Switch the bump stops off.
    #[arg(long)]
    pub no_bump_stops: bool,
    /// Switch the free leading/trailing track segments off.
    #[arg(long)]
    pub no_track_segments: bool,
    /// Every nonlinearity off: linear nominal dampers, no friction, bump stops or segments,
    /// bilateral contact (the linear model).
    #[arg(long)]
    pub linear: bool,
}

impl LawArgs {
    /// The force laws; `default_contact` applies when --contact is not given.
    pub fn laws(&self, default_contact: Contact) -> Result<ForceLaws, String> {
        if self.linear {
            return Ok(ForceLaws::linear());
        }
        if !(self.friction_band.is_finite() && self.friction_band > 0.0) {
            return Err(format!(
                "--friction-band must be positive, got {} m/s",
                trackride::numbers::compact(self.friction_band)
            ));
        }
        Ok(ForceLaws {
            dampers: match self.dampers {
                DamperChoice::Piecewise => DamperLaw::Piecewise,
                DamperChoice::Linear => DamperLaw::Linear,
                DamperChoice::Off => DamperLaw::Off,
            },
            friction: match self.friction {
                FrictionChoice::Regularized => FrictionLaw::Regularized { band_m_per_s: self.friction_band },
                FrictionChoice::Ideal => FrictionLaw::Ideal,
                FrictionChoice::Off => FrictionLaw::Off,
            },
            bump_stops: !self.no_bump_stops,
            contact: match self.contact {
                Some(ContactChoice::Unilateral) => Contact::Unilateral,
                Some(ContactChoice::Bilateral) => Contact::Bilateral,
                None => default_contact,
            },
            track_segments: !self.no_track_segments,
        })
    }
}
