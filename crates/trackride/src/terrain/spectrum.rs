//! Terrain roughness spectra: the thesis's random terrains (§3.3, eqs 3.1–3.5, Table 3.2),
//! ISO 8608 road classes, and user spectra read from CSV.
//!
//! # Convention
//! Every spectrum here is a **one-sided spatial power spectral density** Φ(Ω) of the terrain
//! elevation, with the spatial frequency Ω in **cycles/m** (not rad/m) and Φ in
//! m²/(cycle/m) = **m³**, defined for Ω ≥ 0 so that the elevation variance is
//! σ² = ∫₀^∞ Φ(Ω) dΩ (m²).
//!
//! The thesis writes Φ as Δ_p(Ω) and gives its units in the nomenclature: Ω "(cycle/m)" and
//! Δ_p(Ω) "(m²/cycle/m)". It does not say "one-sided" in words. The one-sided reading is taken
//! because it is the usual convention for terrain spectra in cycles/m (ISO 8608's Gd is
//! one-sided), eq 3.4 (Δ(f) = Δ(Ω)/V, no factor 2 or 2π) is consistent with it, and it is the
//! reading recorded in docs/thesis-reading.md#terrain-spectra ("the temporal PSD is Δ(Ω)/V,
//! one-sided"). Were Table 3.2 two-sided, the one-sided spectrum would be twice it:
//! [`TerrainSpectrum::scaled`]`(2.0)`.
//!
//! # Thesis spectra
//! Eq 3.1 is the power law Φ(Ω) = Φ(Ω0) (Ω/Ω0)^(−w) with roughness coefficient Φ(Ω0) (m³) and
//! waviness w; eq 3.2 splits the Belgian pavé into three bands. [`PowerLawSpectrum`] is the
//! general multi-band form, each band k being Φ = C_k (Ω/Ω_ref,k)^(−w_k). Table 3.2 gives:
//!
//! | terrain            | w                           | Ω0 (cycles/m)               | Φ(Ω0) (m³)                      |
//! |--------------------|-----------------------------|-----------------------------|---------------------------------|
//! | Belgian pavé       | w1 = 0.0, w2 = 5.664, w3 = 1.290 | Ω01 = 0.0656, Ω02 = 0.207 | Φ(Ω01) = 7.113e-4, Φ(Ω02) = 1.295e-4 |
//! | Pasture            | 1.6                         | 1                           | 3.0e-4                          |
//! | Plowed field       | 1.6                         | 1                           | 6.5e-4                          |
//! | MVEE random course | 2.27                        | 1                           | 3.1622e-4                       |
//!
//! Eq 3.2 as printed does not join up: band 2, referenced to Ω01 with w2 = 5.664, falls to
//! 7.113e-4 · (0.207/0.0656)^(−5.664) = 1.06e-6 m³ at Ω02, while band 3 starts there from
//! Table 3.2's 1.295e-4 m³, a jump of about ×122. [`PaveReading`] selects how to read it.
//!
//! # Temporal spectra
//! At forward speed V (m/s) a spatial frequency Ω is met at the temporal frequency f = Ω V (Hz,
//! eq 3.3), and the one-sided temporal displacement PSD is S(f) = Φ(f/V)/V in m²/Hz (eq 3.4); the
//! acceleration PSD is (2πf)⁴ S(f) in (m/s²)²/Hz (eq 3.5).
//!
//! ```
//! use trackride::terrain::spectrum::TerrainSpectrum;
//! let pasture = TerrainSpectrum::named("pasture").unwrap();
//! assert_eq!(pasture.psd(1.0), 3.0e-4); // Table 3.2, m³ at 1 cycle/m
//! let v = 15.0 / 3.6; // m/s
//! assert!((pasture.temporal_psd(2.0, v) - pasture.psd(2.0 / v) / v).abs() < 1e-18); // eq 3.4
//! let rms = pasture.rms_elevation(0.1, 10.0); // m, wavelengths 0.1–10 m
//! assert!((rms - (3.0e-4 / 0.6 * (0.1f64.powf(-0.6) - 10f64.powf(-0.6))).sqrt()).abs() < 1e-12);
//! ```

use serde::{Deserialize, Serialize};
use thiserror::Error;

/// Why a spectrum could not be built or read.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SpectrumError {
    /// No built-in spectrum has this name.
    #[error("unknown terrain spectrum `{name}`; known spectra: {known}")]
    UnknownName {
        /// The name asked for.
        name: String,
        /// The known names, comma separated.
        known: String,
    },
    /// The file could not be read.
    #[error("cannot read spectrum {file}: {message}")]
    Io {
        /// File name.
        file: String,
        /// System message.
        message: String,
    },
    /// A line of a spectrum file is not two positive finite numbers, or frequencies do not increase.
    #[error("{file}:{line}: {reason}")]
    Invalid {
        /// File name.
        file: String,
        /// 1-based line.
        line: usize,
        /// What is wrong.
        reason: String,
    },
    /// Fewer than two points in a tabulated spectrum.
    #[error("{file}: a spectrum needs at least two points (spatial_frequency_cpm,psd_m3), got {count}")]
    TooShort {
        /// File name.
        file: String,
        /// Points found.
        count: usize,
    },
    /// A parameter of a power-law spectrum (or a scale factor) is out of range.
    #[error("invalid spectrum parameter {field} = {}: {reason}", crate::numbers::compact(*.value))]
    Parameter {
        /// Which parameter, e.g. `bands[1].start`.
        field: String,
        /// Its value.
        value: f64,
        /// What is wrong.
        reason: String,
    },
}

/// Largest factor [`TerrainSpectrum::scaled`] takes (on the PSD).
pub const MAX_SCALE: f64 = 1e6;

fn parameter(field: impl Into<String>, value: f64, reason: &str) -> SpectrumError {
    SpectrumError::Parameter { field: field.into(), value, reason: reason.into() }
}

/// ∫_a^b c (Ω/r)^(−w) dΩ for 0 ≤ a ≤ b ≤ ∞, m² (closed form of a power law; +∞ if divergent).
fn power_integral(c: f64, r: f64, w: f64, a: f64, b: f64) -> f64 {
    if b <= a || c == 0.0 {
        return 0.0;
    }
    let e = 1.0 - w;
    if a == 0.0 {
        // ∫_0^b converges only for w < 1.
        return if e > 0.0 && b.is_finite() { c * r * (b / r).powf(e) / e } else { f64::INFINITY };
    }
    if b.is_infinite() {
        // ∫_a^∞ converges only for w > 1.
        return if e < 0.0 { c * r * (a / r).powf(e) / -e } else { f64::INFINITY };
    }
    // c r (a/r)^e ((b/a)^e − 1)/e, written with expm1 so that w → 1 (the log case) stays accurate.
    let l = (b / a).ln();
    let shape = if e == 0.0 { l } else { (e * l).exp_m1() / e };
    let direct = c * r * (a / r).powf(e) * shape;
    if direct.is_finite() || e <= 0.0 {
        return direct;
    }
    // The power overflowed (a segment rising by hundreds of decades from a tiny level): in logs,
    // ln shape = e l + ln(1 − e^(−e l)) − ln e.
    let ln_shape = e * l + (-(-e * l).exp()).ln_1p() - e.ln();
    (c.ln() + r.ln() + e * (a / r).ln() + ln_shape).exp()
}

/// One band of a multi-band power law (eq 3.1): Φ(Ω) = C (Ω/Ω_ref)^(−w) for Ω in the band.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PowerLawBand {
    /// Lower edge of the band, cycles/m (0 for the first band). A band covers
    /// (start, next band's start], the first band [0, next start] (as eq 3.2 assigns the breaks).
    pub start: f64,
    /// Reference spatial frequency Ω_ref (Ω0 of eq 3.1), cycles/m.
    pub reference: f64,
    /// Roughness coefficient C = Φ(Ω_ref), m³.
    pub coefficient: f64,
    /// Waviness w (dimensionless).
    pub waviness: f64,
}

impl PowerLawBand {
    /// The band's power law at Ω (cycles/m), m³, whether or not Ω lies in the band.
    pub fn psd(&self, omega: f64) -> f64 {
        if self.coefficient == 0.0 {
            return 0.0;
        }
        self.coefficient * (omega / self.reference).powf(-self.waviness)
    }
}

/// A jump of a multi-band spectrum at a band break.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Discontinuity {
    /// Break frequency, cycles/m.
    pub at: f64,
    /// Φ at the break from the band below, m³.
    pub below: f64,
    /// Φ just above the break from the band above, m³.
    pub above: f64,
}

impl Discontinuity {
    /// Ratio above/below (1 where the spectrum is continuous).
    pub fn ratio(&self) -> f64 {
        self.above / self.below
    }
}

/// A multi-band power law (eqs 3.1–3.2): Φ(Ω) = C_k (Ω/Ω_ref,k)^(−w_k) in band k.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PowerLawSpectrum {
    bands: Vec<PowerLawBand>,
}

impl PowerLawSpectrum {
    /// A spectrum from its bands. The first band must start at 0, starts must increase strictly,
    /// reference frequencies be positive, coefficients non-negative, all values finite.
    pub fn new(bands: Vec<PowerLawBand>) -> Result<Self, SpectrumError> {
        let Some(first) = bands.first() else {
            return Err(parameter("bands", 0.0, "a power-law spectrum needs at least one band"));
        };
        if first.start != 0.0 {
            return Err(parameter("bands[0].start", first.start, "the first band must start at 0 cycles/m"));
        }
        for (k, b) in bands.iter().enumerate() {
            if !(b.reference.is_finite() && b.reference > 0.0) {
                return Err(parameter(format!("bands[{k}].reference"), b.reference, "must be positive and finite"));
            }
            if !(b.coefficient.is_finite() && b.coefficient >= 0.0) {
                return Err(parameter(
                    format!("bands[{k}].coefficient"),
                    b.coefficient,
                    "must be non-negative and finite",
                ));
            }
            if !b.waviness.is_finite() {
                return Err(parameter(format!("bands[{k}].waviness"), b.waviness, "must be finite"));
            }
            if k > 0 && !(b.start.is_finite() && b.start > bands[k - 1].start) {
                return Err(parameter(
                    format!("bands[{k}].start"),
                    b.start,
                    "band starts must increase strictly and be finite",
                ));
            }
        }
        Ok(PowerLawSpectrum { bands })
    }

    /// A single power law (eq 3.1) over all Ω: Φ = coefficient (Ω/reference)^(−waviness).
    pub fn single(reference: f64, coefficient: f64, waviness: f64) -> Result<Self, SpectrumError> {
        Self::new(vec![PowerLawBand { start: 0.0, reference, coefficient, waviness }])
    }

    /// A continuous multi-band power law: the first band is coefficient (Ω/reference)^(−waviness);
    /// each later band `(break, w)` starts at `break` (cycles/m) from the value the band below
    /// reaches there, Φ = Φ_below(break) (Ω/break)^(−w).
    pub fn joined(
        reference: f64,
        coefficient: f64,
        waviness: f64,
        breaks: &[(f64, f64)],
    ) -> Result<Self, SpectrumError> {
        let mut bands = vec![PowerLawBand { start: 0.0, reference, coefficient, waviness }];
        for &(at, w) in breaks {
            let below = bands[bands.len() - 1].psd(at);
            bands.push(PowerLawBand { start: at, reference: at, coefficient: below, waviness: w });
        }
        Self::new(bands)
    }

    /// The bands, lowest first.
    pub fn bands(&self) -> &[PowerLawBand] {
        &self.bands
    }

    fn band_index(&self, omega: f64) -> usize {
        self.bands[1..].partition_point(|b| b.start < omega)
    }

    /// Φ(Ω), m³, Ω in cycles/m; 0 for Ω < 0 (one-sided), +∞ at Ω = 0 if the first waviness is
    /// positive.
    pub fn psd(&self, omega: f64) -> f64 {
        if omega < 0.0 {
            return 0.0;
        }
        self.bands[self.band_index(omega)].psd(omega)
    }

    /// The jumps at every band break (one entry per break, continuous breaks included).
    pub fn discontinuities(&self) -> Vec<Discontinuity> {
        self.bands
            .windows(2)
            .map(|w| Discontinuity { at: w[1].start, below: w[0].psd(w[1].start), above: w[1].psd(w[1].start) })
            .collect()
    }

    /// ∫_lo^hi Φ dΩ in closed form, m² (0 if hi ≤ lo, +∞ if divergent); lo, hi in cycles/m.
    pub fn variance(&self, lo: f64, hi: f64) -> f64 {
        let lo = lo.max(0.0);
        let mut total = 0.0;
        for (k, b) in self.bands.iter().enumerate() {
            let end = self.bands.get(k + 1).map_or(f64::INFINITY, |n| n.start);
            total += power_integral(b.coefficient, b.reference, b.waviness, lo.max(b.start), hi.min(end));
        }
        total
    }

    fn scaled(&self, factor: f64) -> Self {
        let bands = self.bands.iter().map(|b| PowerLawBand { coefficient: b.coefficient * factor, ..*b }).collect();
        PowerLawSpectrum { bands }
    }
}

/// A spectrum given as points (Ω_i, Φ_i), log-log interpolated (a power law between neighbouring
/// points) and **zero outside** [Ω_first, Ω_last].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TabulatedSpectrum {
    frequencies: Vec<f64>,
    psd: Vec<f64>,
}

impl TabulatedSpectrum {
    /// A spectrum from points (spatial frequency cycles/m, PSD m³): frequencies positive and
    /// strictly increasing, PSD positive (log-log interpolation), all finite. `file` names the
    /// source in errors; point i is reported as line i + 1.
    pub fn new(points: &[(f64, f64)], file: &str) -> Result<Self, SpectrumError> {
        Self::with_lines(points, &(1..=points.len()).collect::<Vec<_>>(), file)
    }

    fn with_lines(points: &[(f64, f64)], lines: &[usize], file: &str) -> Result<Self, SpectrumError> {
        if points.len() < 2 {
            return Err(SpectrumError::TooShort { file: file.into(), count: points.len() });
        }
        let invalid = |i: usize, reason: String| SpectrumError::Invalid { file: file.into(), line: lines[i], reason };
        for (i, &(f, p)) in points.iter().enumerate() {
            if !(f.is_finite() && f > 0.0) {
                return Err(invalid(
                    i,
                    format!("spatial frequency must be positive and finite, got {}", crate::numbers::compact(f)),
                ));
            }
            if !(p.is_finite() && p > 0.0) {
                return Err(invalid(
                    i,
                    format!(
                        "PSD must be positive and finite for log-log interpolation, got {}",
                        crate::numbers::compact(p)
                    ),
                ));
            }
            if i > 0 && f <= points[i - 1].0 {
                return Err(invalid(
                    i,
                    format!(
                        "spatial frequencies must increase: {} after {}",
                        crate::numbers::compact(f),
                        crate::numbers::compact(points[i - 1].0)
                    ),
                ));
            }
        }
        Ok(TabulatedSpectrum {
            frequencies: points.iter().map(|p| p.0).collect(),
            psd: points.iter().map(|p| p.1).collect(),
        })
    }

    /// The tabulated range [Ω_first, Ω_last], cycles/m: Φ is zero outside it.
    pub fn range(&self) -> (f64, f64) {
        (self.frequencies[0], self.frequencies[self.frequencies.len() - 1])
    }

    /// Number of tabulated points.
    pub fn len(&self) -> usize {
        self.frequencies.len()
    }

    /// Whether the table has no points (never, for a table built by [`TabulatedSpectrum::new`]).
    pub fn is_empty(&self) -> bool {
        self.frequencies.is_empty()
    }

    /// The points (cycles/m, m³).
    pub fn points(&self) -> Vec<(f64, f64)> {
        self.frequencies.iter().copied().zip(self.psd.iter().copied()).collect()
    }

    /// Waviness of segment i (between points i and i + 1).
    fn segment_waviness(&self, i: usize) -> f64 {
        let ratio = self.psd[i + 1] / self.psd[i];
        // A ratio beyond the floating-point range (5e-324 beside 0.1): the logs apart.
        let ln_ratio =
            if ratio.is_finite() && ratio > 0.0 { ratio.ln() } else { self.psd[i + 1].ln() - self.psd[i].ln() };
        -ln_ratio / (self.frequencies[i + 1] / self.frequencies[i]).ln()
    }

    /// Φ(Ω), m³: log-log interpolation inside the table, 0 outside.
    pub fn psd(&self, omega: f64) -> f64 {
        let f = &self.frequencies;
        let n = f.len();
        if !(omega >= f[0] && omega <= f[n - 1]) {
            return 0.0;
        }
        let i = (f.partition_point(|&x| x <= omega) - 1).min(n - 2);
        let w = self.segment_waviness(i);
        let direct = self.psd[i] * (omega / f[i]).powf(-w);
        // A segment spanning hundreds of decades of level (a value of 5e-324 beside 0.1)
        // overflows the power before the tiny factor brings it back: the same law in logs.
        if direct.is_finite() { direct } else { (self.psd[i].ln() - w * (omega / f[i]).ln()).exp() }
    }

    /// ∫_lo^hi Φ dΩ in closed form (each segment is a power law), m².
    pub fn variance(&self, lo: f64, hi: f64) -> f64 {
        let f = &self.frequencies;
        (0..f.len() - 1)
            .map(|i| power_integral(self.psd[i], f[i], self.segment_waviness(i), lo.max(f[i]), hi.min(f[i + 1])))
            .sum()
    }
}

/// Which reading of eq 3.2 (Belgian pavé) to use; see the module docs for the printed mismatch.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum PaveReading {
    /// Eq 3.2 exactly as printed with Table 3.2: band 2 = Φ(Ω01)(Ω/Ω01)^(−w2), band 3 =
    /// Φ(Ω02)(Ω/Ω02)^(−w3). Jumps from 1.06e-6 to 1.295e-4 m³ (×122) at Ω02.
    AsPrinted,
    /// Each band joined to the one below at its break, keeping w1, w2, w3 and Φ(Ω01): band 3
    /// starts from band 2's 1.06e-6 m³ at Ω02, so Table 3.2's Φ(Ω02) = 1.295e-4 is not used.
    Continuous,
    /// Continuous through both of Table 3.2's coefficients: band 2 runs from Φ(Ω01) at Ω01 to
    /// Φ(Ω02) at Ω02, which needs w2 = ln(Φ(Ω01)/Φ(Ω02))/ln(Ω02/Ω01) ≈ 1.482 instead of 5.664.
    TableAnchored,
}

/// ISO 8608 road roughness class A (smoothest) to H.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum IsoClass {
    /// Gd(n0) = 1e-6 m³.
    A,
    /// Gd(n0) = 4e-6 m³.
    B,
    /// Gd(n0) = 16e-6 m³.
    C,
    /// Gd(n0) = 64e-6 m³.
    D,
    /// Gd(n0) = 256e-6 m³.
    E,
    /// Gd(n0) = 1024e-6 m³.
    F,
    /// Gd(n0) = 4096e-6 m³.
    G,
    /// Gd(n0) = 16384e-6 m³.
    H,
}

impl IsoClass {
    /// All classes, smoothest first.
    pub const ALL: [IsoClass; 8] =
        [IsoClass::A, IsoClass::B, IsoClass::C, IsoClass::D, IsoClass::E, IsoClass::F, IsoClass::G, IsoClass::H];

    /// ISO 8608 reference spatial frequency n0, cycles/m.
    pub const REFERENCE: f64 = 0.1;

    /// ISO 8608 waviness w.
    pub const WAVINESS: f64 = 2.0;

    /// Geometric mean of the class's Gd(n0), m³ (one-sided, n0 = 0.1 cycles/m): 4^i × 1e-6 for
    /// class index i = 0 (A) … 7 (H). The class limits are half and twice this value.
    pub fn coefficient(self) -> f64 {
        4f64.powi(self as i32) * 1e-6
    }

    /// Lower-case letter, as used in the spectrum names (`iso-8608-a` …).
    pub fn letter(self) -> char {
        (b'a' + self as u8) as char
    }
}

/// Table 3.2, Belgian pavé: Ω01 = 0.0656 cycles/m.
pub const PAVE_OMEGA01: f64 = 0.0656;
/// Table 3.2, Belgian pavé: Ω02 = 0.207 cycles/m.
pub const PAVE_OMEGA02: f64 = 0.207;
/// Table 3.2, Belgian pavé: Φ(Ω01) = 7.113e-4 m³.
pub const PAVE_PHI01: f64 = 7.113e-4;
/// Table 3.2, Belgian pavé: Φ(Ω02) = 1.295e-4 m³.
pub const PAVE_PHI02: f64 = 1.295e-4;
/// Table 3.2, Belgian pavé wavinesses w1 = 0.0, w2 = 5.664, w3 = 1.290.
pub const PAVE_WAVINESS: [f64; 3] = [0.0, 5.664, 1.290];

/// Names of the built-in spectra, accepted by [`TerrainSpectrum::named`] (case-insensitive).
pub const NAMES: [&str; 14] = [
    "belgian-pave",
    "belgian-pave-continuous",
    "belgian-pave-anchored",
    "pasture",
    "plowed-field",
    "mvee-random",
    "iso-8608-a",
    "iso-8608-b",
    "iso-8608-c",
    "iso-8608-d",
    "iso-8608-e",
    "iso-8608-f",
    "iso-8608-g",
    "iso-8608-h",
];

/// A one-sided spatial terrain roughness PSD Φ(Ω) (Ω in cycles/m, Φ in m³; see module docs).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum TerrainSpectrum {
    /// Multi-band power law (eqs 3.1–3.2).
    PowerLaw(PowerLawSpectrum),
    /// Tabulated, log-log interpolated, zero outside the table.
    Tabulated(TabulatedSpectrum),
}

impl TerrainSpectrum {
    /// A built-in spectrum by name (see [`NAMES`]): `belgian-pave` (eq 3.2 as printed),
    /// `belgian-pave-continuous`, `belgian-pave-anchored` (see [`PaveReading`]), `pasture`,
    /// `plowed-field`, `mvee-random` (Table 3.2), `iso-8608-a` … `iso-8608-h`.
    pub fn named(name: &str) -> Result<Self, SpectrumError> {
        let key = name.trim().to_ascii_lowercase();
        let built = match key.as_str() {
            "belgian-pave" => Self::belgian_pave(PaveReading::AsPrinted),
            "belgian-pave-continuous" => Self::belgian_pave(PaveReading::Continuous),
            "belgian-pave-anchored" => Self::belgian_pave(PaveReading::TableAnchored),
            // Table 3.2: pasture w = 1.6, Ω0 = 1 cycle/m, Φ(Ω0) = 3.0e-4 m³.
            "pasture" => Self::power_law(1.0, 3.0e-4, 1.6),
            // Table 3.2: plowed field w = 1.6, Ω0 = 1 cycle/m, Φ(Ω0) = 6.5e-4 m³.
            "plowed-field" => Self::power_law(1.0, 6.5e-4, 1.6),
            // Table 3.2: MVEE random course w = 2.27, Ω0 = 1 cycle/m, Φ(Ω0) = 3.1622e-4 m³.
            "mvee-random" => Self::power_law(1.0, 3.1622e-4, 2.27),
            _ => match key
                .strip_prefix("iso-8608-")
                .and_then(|l| IsoClass::ALL.iter().find(|c| c.letter().to_string() == l))
            {
                Some(&class) => Self::iso_8608(class),
                None => {
                    return Err(SpectrumError::UnknownName { name: name.into(), known: NAMES.join(", ") });
                }
            },
        };
        Ok(built)
    }

    fn power_law(reference: f64, coefficient: f64, waviness: f64) -> Self {
        TerrainSpectrum::PowerLaw(PowerLawSpectrum {
            bands: vec![PowerLawBand { start: 0.0, reference, coefficient, waviness }],
        })
    }

    /// The Belgian pavé of eq 3.2 and Table 3.2 (Ω01 = 0.0656, Ω02 = 0.207 cycles/m; Φ(Ω01) =
    /// 7.113e-4, Φ(Ω02) = 1.295e-4 m³; w1 = 0.0, w2 = 5.664, w3 = 1.290) in the chosen reading.
    pub fn belgian_pave(reading: PaveReading) -> Self {
        let [w1, w2, w3] = PAVE_WAVINESS;
        let band = |start, reference, coefficient, waviness| PowerLawBand { start, reference, coefficient, waviness };
        let bands = match reading {
            PaveReading::AsPrinted => vec![
                band(0.0, PAVE_OMEGA01, PAVE_PHI01, w1),
                band(PAVE_OMEGA01, PAVE_OMEGA01, PAVE_PHI01, w2),
                band(PAVE_OMEGA02, PAVE_OMEGA02, PAVE_PHI02, w3),
            ],
            PaveReading::Continuous => {
                let phi2 = PAVE_PHI01 * (PAVE_OMEGA02 / PAVE_OMEGA01).powf(-w2);
                vec![
                    band(0.0, PAVE_OMEGA01, PAVE_PHI01, w1),
                    band(PAVE_OMEGA01, PAVE_OMEGA01, PAVE_PHI01, w2),
                    band(PAVE_OMEGA02, PAVE_OMEGA02, phi2, w3),
                ]
            }
            PaveReading::TableAnchored => {
                let w2 = (PAVE_PHI01 / PAVE_PHI02).ln() / (PAVE_OMEGA02 / PAVE_OMEGA01).ln();
                vec![
                    band(0.0, PAVE_OMEGA01, PAVE_PHI01, w1),
                    band(PAVE_OMEGA01, PAVE_OMEGA01, PAVE_PHI01, w2),
                    band(PAVE_OMEGA02, PAVE_OMEGA02, PAVE_PHI02, w3),
                ]
            }
        };
        TerrainSpectrum::PowerLaw(PowerLawSpectrum { bands })
    }

    /// ISO 8608 class spectrum Gd(n) = Gd(n0) (n/n0)^(−2), n0 = 0.1 cycles/m, Gd(n0) the class's
    /// geometric mean (one-sided, m³). ISO 8608 states it for 0.011 ≤ n ≤ 2.83 cycles/m; here the
    /// law holds for all n.
    pub fn iso_8608(class: IsoClass) -> Self {
        Self::power_law(IsoClass::REFERENCE, class.coefficient(), IsoClass::WAVINESS)
    }

    /// Parses CSV text: two columns `spatial_frequency_cpm,psd_m3` (cycles/m, m³), separated by
    /// a comma, plain or quoted numbers (`"0.5"`) without units. `#` comment lines and blank
    /// lines are skipped, and so is a header line, which must be the first and non-numeric in
    /// both cells; a leading UTF-8 byte-order mark and CRLF line ends are accepted. Any other
    /// line that is not two numbers is an error naming its line and the cell. Log-log
    /// interpolated, zero outside.
    pub fn from_csv_str(text: &str, file: &str) -> Result<Self, SpectrumError> {
        let columns = super::CsvColumns {
            names: ["spatial_frequency_cpm", "psd_m3"],
            expected: "expected two numbers `spatial_frequency_cpm,psd_m3`",
            units: "cycles/m and m³",
        };
        let rows = super::two_columns(text, &columns, |f, p| f.is_finite() && p.is_finite())
            .map_err(|(line, reason)| SpectrumError::Invalid { file: file.into(), line, reason })?;
        let (points, lines): (Vec<(f64, f64)>, Vec<usize>) = rows.into_iter().unzip();
        Ok(TerrainSpectrum::Tabulated(TabulatedSpectrum::with_lines(&points, &lines, file)?))
    }

    /// Reads a CSV spectrum file (see [`TerrainSpectrum::from_csv_str`]), at most
    /// [`crate::io::SPECTRUM_CSV_CAP_BYTES`] (64 MiB) of a regular file.
    pub fn from_file(path: &std::path::Path) -> Result<Self, SpectrumError> {
        let file = path.display().to_string();
        let text = crate::io::read_capped_text(path, crate::io::SPECTRUM_CSV_CAP_BYTES, "a spectrum CSV")
            .map_err(|e| SpectrumError::Io { file: file.clone(), message: e.to_string() })?;
        Self::from_csv_str(&text, &file)
    }

    /// A spectrum by built-in name ([`TerrainSpectrum::named`]) or, when `name_or_path` looks
    /// like a path (ends in `.csv` or holds a `/`), a CSV file ([`TerrainSpectrum::from_file`]).
    ///
    /// ```
    /// use trackride::terrain::spectrum::TerrainSpectrum;
    /// assert_eq!(TerrainSpectrum::load("pasture").unwrap(), TerrainSpectrum::named("pasture").unwrap());
    /// let missing = TerrainSpectrum::load("no/such/spectrum.csv").unwrap_err();
    /// assert!(missing.to_string().starts_with("cannot read spectrum no/such/spectrum.csv"));
    /// ```
    pub fn load(name_or_path: &str) -> Result<Self, SpectrumError> {
        if Self::names_a_file(name_or_path) {
            Self::from_file(std::path::Path::new(name_or_path))
        } else {
            Self::named(name_or_path)
        }
    }

    /// Whether [`TerrainSpectrum::load`] reads `name_or_path` as a file path.
    pub fn names_a_file(name_or_path: &str) -> bool {
        name_or_path.ends_with(".csv") || name_or_path.contains('/')
    }

    /// The spatial frequencies over which the spectrum is given, cycles/m: a table's range
    /// (Φ is zero outside it), `None` for a power law (given for every Ω > 0).
    pub fn tabulated_range(&self) -> Option<(f64, f64)> {
        match self {
            TerrainSpectrum::PowerLaw(_) => None,
            TerrainSpectrum::Tabulated(t) => Some(t.range()),
        }
    }

    /// Spatial PSD Φ(Ω), m³ (Ω in cycles/m; 0 for Ω < 0).
    pub fn psd(&self, omega: f64) -> f64 {
        match self {
            TerrainSpectrum::PowerLaw(p) => p.psd(omega),
            TerrainSpectrum::Tabulated(t) => t.psd(omega),
        }
    }

    /// One-sided temporal displacement PSD at f (Hz) for speed V (m/s), eqs 3.3–3.4:
    /// S(f) = Φ(f/V)/V, m²/Hz. V must be positive (NaN otherwise).
    pub fn temporal_psd(&self, f: f64, speed: f64) -> f64 {
        if !(speed > 0.0 && speed.is_finite()) {
            return f64::NAN;
        }
        self.psd(f / speed) / speed
    }

    /// One-sided temporal acceleration PSD at f (Hz) for speed V (m/s), eq 3.5:
    /// (2πf)⁴ Φ(f/V)/V, (m/s²)²/Hz.
    pub fn temporal_acceleration_psd(&self, f: f64, speed: f64) -> f64 {
        if f == 0.0 && speed > 0.0 && speed.is_finite() {
            return 0.0; // (2πf)⁴ Φ(f/V) → 0 as f → 0 for any waviness below 4
        }
        (2.0 * std::f64::consts::PI * f).powi(4) * self.temporal_psd(f, speed)
    }

    /// Elevation variance over the spatial band [lo, hi] (cycles/m): ∫_lo^hi Φ dΩ in closed form,
    /// m² (0 for an empty band, +∞ if the integral diverges, e.g. lo = 0 with w ≥ 1).
    pub fn variance(&self, lo: f64, hi: f64) -> f64 {
        match self {
            TerrainSpectrum::PowerLaw(p) => p.variance(lo, hi),
            TerrainSpectrum::Tabulated(t) => t.variance(lo, hi),
        }
    }

    /// Rms elevation over the spatial band [lo, hi] (cycles/m), m: √(∫_lo^hi Φ dΩ).
    pub fn rms_elevation(&self, lo: f64, hi: f64) -> f64 {
        self.variance(lo, hi).sqrt()
    }

    /// The same spectrum with every roughness coefficient (every PSD value) multiplied by
    /// `factor` ≥ 0; elevations then scale by √factor.
    /// (A factor above [`MAX_SCALE`] is refused: it leaves any terrain and, far above, the
    /// floating-point range of the input spectrum.)
    pub fn scaled(&self, factor: f64) -> Result<Self, SpectrumError> {
        if !(factor.is_finite() && factor >= 0.0) {
            return Err(parameter("scale factor", factor, "must be non-negative and finite"));
        }
        if factor > MAX_SCALE {
            return Err(parameter(
                "scale factor",
                factor,
                "must be at most 1e6 (a PSD a million times the terrain's, elevations a thousand times): beyond any terrain",
            ));
        }
        Ok(match self {
            TerrainSpectrum::PowerLaw(p) => TerrainSpectrum::PowerLaw(p.scaled(factor)),
            TerrainSpectrum::Tabulated(t) => {
                if factor == 0.0 {
                    // Log-log interpolation needs positive values: a zero spectrum is a zero power law.
                    Self::power_law(1.0, 0.0, 0.0)
                } else {
                    TerrainSpectrum::Tabulated(TabulatedSpectrum {
                        frequencies: t.frequencies.clone(),
                        psd: t.psd.iter().map(|p| p * factor).collect(),
                    })
                }
            }
        })
    }

    /// The jumps at band breaks (empty for tabulated spectra, which are continuous).
    pub fn discontinuities(&self) -> Vec<Discontinuity> {
        match self {
            TerrainSpectrum::PowerLaw(p) => p.discontinuities(),
            TerrainSpectrum::Tabulated(_) => Vec::new(),
        }
    }
}
