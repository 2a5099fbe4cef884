//! How a road wheel meets the terrain: at a point under its centre (the thesis's models), or
//! as a rigid disc rolling on the profile (its centre on the upper envelope of circles of its
//! radius drawn over the profile), so that it meets an obstacle before its centre reaches it
//! and bridges narrow dips.
//!
//! The envelope input of a wheel of radius r at path position x is
//! e(x) = max over |s − x| ≤ r of [h(s) + √(r² − (s − x)²)] − r,
//! the height of its centre above its height on flat ground: e = h for r → 0 wherever h is
//! continuous. For the semicircle of radius h0 the centre runs on the circle of radius h0 + r
//! about the obstacle's centre, e(x) = √((h0 + r)² − x²) − r, until the wheel rests on the flat
//! ground again at |x| = √(h0² + 2 h0 r); over a block of height H and length L the wheel rolls
//! over its corners, e(x) = H + √(r² − (|x| − L/2)²) − r for L/2 < |x| < L/2 + r. A profile's
//! envelope is computed exactly over its straight segments (on each, the touching point is
//! where the circle's slope equals the segment's).

use super::{Profile, Terrain};
use crate::parse::ParseError;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// How the road wheels read the terrain.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ContactModel {
    /// The height under the wheel's centre (the thesis's point contact; the default).
    #[default]
    Point,
    /// A rigid wheel of its `wheel_diameter_m` rolling on the profile (the upper envelope of
    /// circles of its radius), the tyre or pad compliance in series as before.
    Envelope,
}

impl ContactModel {
    /// Name in options and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            ContactModel::Point => "point",
            ContactModel::Envelope => "envelope",
        }
    }
}

impl fmt::Display for ContactModel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for ContactModel {
    type Err = ParseError;
    fn from_str(s: &str) -> Result<Self, ParseError> {
        [ContactModel::Point, ContactModel::Envelope]
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| ParseError::new("contact model", s, format!("contact model `{s}`: use point or envelope")))
    }
}

/// The envelope input e(x) (m) of a rigid wheel of radius `radius_m` at path position `x` (m)
/// on `terrain` (module docs); the terrain's height for a radius of zero.
pub fn envelope_height(terrain: &Terrain, radius_m: f64, x: f64) -> f64 {
    let r = radius_m;
    if r <= 0.0 {
        return terrain.height(x);
    }
    match terrain {
        Terrain::Flat => 0.0,
        Terrain::Semicircle { height_m: h0 } => {
            let reach = (h0 + r) * (h0 + r) - x * x;
            if reach > 0.0 { (reach.sqrt() - r).max(0.0) } else { 0.0 }
        }
        Terrain::Block { height_m, length_m } => {
            let d = x.abs() - 0.5 * length_m;
            if d <= 0.0 {
                *height_m
            } else if d < r {
                (height_m + (r * r - d * d).sqrt() - r).max(0.0)
            } else {
                0.0
            }
        }
        Terrain::Profile(p) => profile_envelope(p, r, x),
    }
}

/// The highest point of h(s) + √(r² − (s − x)²) over the segment from (s0, h0) to (s1, h1)
/// clipped to |s − x| ≤ r, or `None` when the segment lies outside that window.
fn segment_top(((s0, h0), (s1, h1)): ((f64, f64), (f64, f64)), r: f64, x: f64) -> Option<f64> {
    let (lo, hi) = (s0.max(x - r), s1.min(x + r));
    if lo > hi {
        return None;
    }
    let slope = if s1 > s0 { (h1 - h0) / (s1 - s0) } else { 0.0 };
    // The sum of a line and a concave circle is concave: its maximum is where the circle's
    // slope −(s − x)/√(r² − (s − x)²) equals −slope, clipped to the window.
    let best = (x + slope * r / (1.0 + slope * slope).sqrt()).clamp(lo, hi);
    let line = h0 + slope * (best - s0);
    Some(line + (r * r - (best - x) * (best - x)).max(0.0).sqrt())
}

/// A profile's envelope at `x`: over its segments, and the flat ground beyond its ends at the
/// end heights (as [`Profile::height`] reads it).
fn profile_envelope(p: &Profile, r: f64, x: f64) -> f64 {
    let d = p.distances();
    let h = |k: usize| p.height(d[k]);
    let n = d.len();
    let first = d.partition_point(|&s| s < x - r).saturating_sub(1);
    let last = d.partition_point(|&s| s <= x + r).min(n - 1);
    let mut top = f64::NEG_INFINITY;
    let mut consider = |segment| {
        if let Some(t) = segment_top(segment, r, x) {
            top = top.max(t);
        }
    };
    consider(((f64::NEG_INFINITY.max(x - 2.0 * r), h(0)), (d[0], h(0))));
    for k in first..last {
        consider(((d[k], h(k)), (d[k + 1], h(k + 1))));
    }
    consider(((d[n - 1], h(n - 1)), ((x + 2.0 * r).max(d[n - 1]), h(n - 1))));
    top - r
}

/// The path positions (m) where a wheel of radius `radius_m` meets or leaves a feature of
/// `terrain` (the envelope's kinks): an adaptive integrator lands on the times a wheel passes
/// them.
pub fn envelope_breakpoints(terrain: &Terrain, radius_m: f64) -> Vec<f64> {
    let r = radius_m.max(0.0);
    let mut points = match terrain {
        Terrain::Flat => Vec::new(),
        Terrain::Semicircle { height_m: h0 } => {
            let reach = (h0 * h0 + 2.0 * h0 * r).sqrt();
            vec![-reach, reach]
        }
        Terrain::Block { height_m, length_m } => {
            let half = 0.5 * length_m;
            let off = if *height_m < r { (r * r - (r - height_m) * (r - height_m)).sqrt() } else { r };
            vec![-half - off, -half, half, half + off]
        }
        Terrain::Profile(p) => p.distances().iter().flat_map(|s| [s - r, *s, s + r]).collect(),
    };
    points.sort_by(f64::total_cmp);
    points.dedup();
    points
}
