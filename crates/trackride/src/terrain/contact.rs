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
    /// The envelope wheels and the track as a tensioned band between the road wheels and the
    /// sprocket and idler, which the terrain can lift (`transient::band`; Models II and IV).
    Track,
}

impl ContactModel {
    /// Every contact model, in order of refinement.
    pub const ALL: [ContactModel; 3] = [ContactModel::Point, ContactModel::Envelope, ContactModel::Track];

    /// Whether the road wheels read the terrain by their envelope (envelope and track).
    pub fn envelopes_wheels(self) -> bool {
        self != ContactModel::Point
    }

    /// Describes the model for an output's header.
    pub fn label(self) -> &'static str {
        match self {
            ContactModel::Point => "point (under each wheel centre)",
            ContactModel::Envelope => "envelope (rigid wheels of wheel_diameter_m)",
            ContactModel::Track => {
                "track (envelope wheels and a tensioned band; its end spans replace the free segments' springs)"
            }
        }
    }

    /// Name in options and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            ContactModel::Point => "point",
            ContactModel::Envelope => "envelope",
            ContactModel::Track => "track",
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
        ContactModel::ALL.into_iter().find(|m| m.name() == s).ok_or_else(|| {
            ParseError::new("contact model", s, format!("contact model `{s}`: use point, envelope or track"))
        })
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
pub(crate) fn segment_top(segment: ((f64, f64), (f64, f64)), r: f64, x: f64) -> Option<f64> {
    Segment::new(segment, r).top(r, x)
}

/// A straight segment of ground prepared for [`segment_top`] at many wheel positions: the
/// parts that do not depend on the wheel's position computed once.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Segment {
    /// Its ends' distances s0 ≤ s1, m.
    pub s0: f64,
    /// See `s0`.
    pub s1: f64,
    /// Its height at s0, m.
    pub h0: f64,
    /// Its slope, m/m (0 for a segment of no length).
    pub slope: f64,
    /// Where along it, relative to the wheel's centre, the wheel touches it if the window
    /// does not clip: slope · r / √(1 + slope²), m.
    pub lean: f64,
}

impl Segment {
    /// The segment from (s0, h0) to (s1, h1) for a wheel of radius `r` (m).
    pub fn new(((s0, h0), (s1, h1)): ((f64, f64), (f64, f64)), r: f64) -> Self {
        let slope = if s1 > s0 { (h1 - h0) / (s1 - s0) } else { 0.0 };
        Segment { s0, s1, h0, slope, lean: slope * r / (1.0 + slope * slope).sqrt() }
    }

    /// [`segment_top`] of this segment for a wheel of radius `r` (m) with its centre above `x`
    /// (m): the height of the centre of the wheel resting on it, m.
    #[inline]
    pub fn top(&self, r: f64, x: f64) -> Option<f64> {
        let (lo, hi) = (self.s0.max(x - r), self.s1.min(x + r));
        if lo > hi {
            return None;
        }
        // The sum of a line and a concave circle is concave: its maximum is where the circle's
        // slope −(s − x)/√(r² − (s − x)²) equals −slope, clipped to the window.
        Some(self.resting_height(r, x, (x + self.lean).clamp(lo, hi)))
    }

    /// h(s) + √(r² − (s − x)²) at the point s = `best` of the segment, m.
    #[inline]
    fn resting_height(&self, r: f64, x: f64, best: f64) -> f64 {
        let line = self.h0 + self.slope * (best - self.s0);
        line + (r * r - (best - x) * (best - x)).max(0.0).sqrt()
    }

    /// [`Segment::top`], −∞ for `None`, computed without branching on the window (for the
    /// envelope's inner loop, where which segments reach the wheel is not predictable): the
    /// clamp as a max and a min, the same numbers where the window is not empty and the slope
    /// and radius are finite.
    #[inline]
    pub fn top_or_below(&self, r: f64, x: f64) -> f64 {
        let (lo, hi) = (self.s0.max(x - r), self.s1.min(x + r));
        let top = self.resting_height(r, x, (x + self.lean).max(lo).min(hi));
        if lo > hi { f64::NEG_INFINITY } else { top }
    }
}

/// A profile's envelope at `x`: over its segments, and the flat ground beyond its ends at the
/// end heights (as [`Profile::height`] reads it).
fn profile_envelope(p: &Profile, r: f64, x: f64) -> f64 {
    profile_envelope_feature(p, r, x).0
}

/// Feature `i` of a profile as a segment for [`segment_top`] at `x`: 0 the flat ground before
/// its first point, k + 1 its segment k, n (its point count) the flat ground after its last.
fn profile_feature(p: &Profile, i: usize, r: f64, x: f64) -> ((f64, f64), (f64, f64)) {
    let (d, h) = (p.distances(), p.heights());
    let n = d.len();
    let h = |k: usize| h[k];
    match i {
        0 => ((f64::NEG_INFINITY.max(x - 2.0 * r), h(0)), (d[0], h(0))),
        i if i >= n => ((d[n - 1], h(n - 1)), ((x + 2.0 * r).max(d[n - 1]), h(n - 1))),
        i => ((d[i - 1], h(i - 1)), (d[i], h(i))),
    }
}

/// A profile's envelope at `x` and the feature ([`profile_feature`]) that gives it.
fn profile_envelope_feature(p: &Profile, r: f64, x: f64) -> (f64, usize) {
    let d = p.distances();
    let n = d.len();
    let first = d.partition_point(|&s| s < x - r).saturating_sub(1);
    let last = d.partition_point(|&s| s <= x + r).min(n - 1);
    let candidates = std::iter::once(0).chain(first + 1..last + 1).chain(std::iter::once(n));
    let mut best = (f64::NEG_INFINITY, 0);
    for i in candidates {
        if let Some(t) = segment_top(profile_feature(p, i, r, x), r, x)
            && t > best.0
        {
            best = (t, i);
        }
    }
    (best.0 - r, best.1)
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

/// Chords of the inscribed polygon that stands for a semicircle obstacle under the track band
/// ([`band_polygon`]; sagitta h (1 − cos(π/2N)), 15 µm for the 8-inch half-round).
pub const SEMICIRCLE_SEGMENTS: usize = 128;

/// The terrain as a polygon of (path distance, height) vertices, m, sorted by distance, for
/// the track band (`transient::band`): a profile's vertices and a block's corners exactly, a
/// semicircle as the inscribed polygon of [`SEMICIRCLE_SEGMENTS`] chords; empty for flat
/// ground. Between and beyond the vertices the terrain is the straight lines through them
/// (flat beyond the ends).
pub fn band_polygon(terrain: &Terrain) -> Vec<(f64, f64)> {
    match terrain {
        Terrain::Flat => Vec::new(),
        Terrain::Semicircle { height_m: h } => (0..=SEMICIRCLE_SEGMENTS)
            .map(|k| {
                let angle = std::f64::consts::PI * (1.0 - k as f64 / SEMICIRCLE_SEGMENTS as f64);
                (h * angle.cos(), (h * angle.sin()).max(0.0))
            })
            .collect(),
        Terrain::Block { height_m, length_m } => {
            let half = 0.5 * length_m;
            vec![(-half, 0.0), (-half, *height_m), (half, *height_m), (half, 0.0)]
        }
        Terrain::Profile(p) => p.distances().iter().copied().zip(p.heights().iter().copied()).collect(),
    }
}

/// A band (string) under tension stretched from `left` to `right` ((distance, height), m,
/// left before right) over the terrain polygon `vertices` (sorted by distance, the terrain
/// no higher than the ends at their distances): where the terrain rises above the straight
/// band, the band's slopes at its left and right ends; `None` where it does not touch.
///
/// The taut band is the shortest path above the terrain, the upper convex hull of the ends and
/// the vertices between them: its first edge goes from `left` to the vertex of steepest slope
/// seen from it, its last edge to `right` from the vertex of least slope seen from it. Under
/// tension T its vertical pull on the left end is T times the first slope (up), on the right
/// end −T times the last slope, and the terrain carries T (first − last).
pub fn taut_band_slopes(vertices: &[(f64, f64)], left: (f64, f64), right: (f64, f64)) -> Option<(f64, f64)> {
    taut_band_slopes_faded(vertices, left, right, (0.0, 0.0))
}

/// The vertices strictly between the distances `left` and `right` (m) of a sorted polygon.
fn vertices_between(vertices: &[(f64, f64)], left: f64, right: f64) -> &[(f64, f64)] {
    let from = vertices.partition_point(|v| v.0 <= left);
    let to = vertices.partition_point(|v| v.0 < right);
    &vertices[from.min(to)..to]
}

/// The terrain a band reads between ends with fade widths `fades` (m): a vertex within w of an
/// end is lowered by w − u at a distance u from it (1 m per m), so that the terrain right at
/// an end, which that end's road wheel rests on, carries nothing of the band, and a vertex's
/// pull fades in continuously as it leaves the wheel.
fn faded(vertex: (f64, f64), left: f64, right: f64, (w_left, w_right): (f64, f64)) -> f64 {
    vertex.1 - (w_left - (vertex.0 - left)).max(0.0) - (w_right - (right - vertex.0)).max(0.0)
}

/// As [`taut_band_slopes`] over the terrain faded near the ends by `fades` (m): a vertex
/// within w of an end is lowered by w − u at a distance u from it (1 m per m), so that the
/// terrain right at an end, which that end's wheel rests on, carries nothing of the band, and
/// the band's end slopes stay continuous as vertices pass under the ends.
pub fn taut_band_slopes_faded(
    vertices: &[(f64, f64)],
    left: (f64, f64),
    right: (f64, f64),
    fades: (f64, f64),
) -> Option<(f64, f64)> {
    let between = vertices_between(vertices, left.0, right.0);
    if between.is_empty() {
        return None;
    }
    let chord = (right.1 - left.1) / (right.0 - left.0);
    let (mut first, mut last) = (chord, chord);
    for &v in between {
        let z = faded(v, left.0, right.0, fades);
        first = first.max((z - left.1) / (v.0 - left.0));
        last = last.min((right.1 - z) / (right.0 - v.0));
    }
    (first > chord).then_some((first, last))
}

/// The work (per newton of tension, m) a band from `left` to `right` over the terrain polygon
/// `vertices` (faded near the ends by `fades`, m, as [`taut_band_slopes_faded`] reads it)
/// stores when the terrain pushes it off its straight line: the length of the wrapped band
/// (its upper convex hull) less the straight band's. Its derivatives by the ends' heights are
/// the vertical components sin θ of the end slopes of [`taut_band_slopes_faded`] (less the
/// straight band's): the band's forces are conservative.
pub fn taut_band_energy(vertices: &[(f64, f64)], left: (f64, f64), right: (f64, f64), fades: (f64, f64)) -> f64 {
    let between = vertices_between(vertices, left.0, right.0);
    let mut hull: Vec<(f64, f64)> = Vec::with_capacity(between.len() + 2);
    // Monotone chain: drop the last point while it does not turn clockwise.
    let turns_up = |o: (f64, f64), a: (f64, f64), b: (f64, f64)| (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0);
    let inner = between.iter().map(|&v| (v.0, faded(v, left.0, right.0, fades)));
    for p in std::iter::once(left).chain(inner).chain(std::iter::once(right)) {
        while hull.len() >= 2 && turns_up(hull[hull.len() - 2], hull[hull.len() - 1], p) >= 0.0 {
            hull.pop();
        }
        hull.push(p);
    }
    let length = |a: (f64, f64), b: (f64, f64)| (b.0 - a.0).hypot(b.1 - a.1);
    hull.windows(2).map(|w| length(w[0], w[1])).sum::<f64>() - length(left, right)
}

/// ∫ h(s) ds of `terrain` from `a` to `b` (m², a ≤ b), exactly: closed forms for the
/// semicircle and the block, the trapezoids of a profile's straight segments (flat beyond its
/// ends at the end heights).
fn height_integral(terrain: &Terrain, a: f64, b: f64) -> f64 {
    match terrain {
        Terrain::Flat => 0.0,
        // A semicircle of no positive height is flat ground, as `Terrain::height` reads it
        // (and `clamp` below would panic on its reversed bounds).
        Terrain::Semicircle { height_m: h } if h.is_nan() || *h <= 0.0 => 0.0,
        Terrain::Semicircle { height_m: h } => {
            // ∫ √(h² − s²) ds = ½ (s √(h² − s²) + h² asin(s/h)) over the part within |s| ≤ h.
            let primitive = |s: f64| {
                let s = s.clamp(-h, *h);
                0.5 * (s * (h * h - s * s).max(0.0).sqrt() + h * h * (s / h).clamp(-1.0, 1.0).asin())
            };
            primitive(b) - primitive(a)
        }
        Terrain::Block { height_m, length_m } => {
            let half = 0.5 * length_m;
            height_m * (b.min(half) - a.max(-half)).max(0.0)
        }
        Terrain::Profile(p) => p.integral(a, b),
    }
}

/// The mean height (m) of `terrain` over the contact length `length_m` (m) centred on `x`
/// (m): the input of a contact patch that averages the profile (a track shoe or pad of that
/// length); the height at `x` for a length of zero.
pub fn averaged_height(terrain: &Terrain, length_m: f64, x: f64) -> f64 {
    if length_m <= 0.0 {
        return terrain.height(x);
    }
    height_integral(terrain, x - 0.5 * length_m, x + 0.5 * length_m) / length_m
}

/// Gauss–Legendre nodes and weights on [−1, 1] (5 points) for the mean of the envelope over a
/// contact length.
const GAUSS_5: [(f64, f64); 5] = [
    (0.0, 0.568_888_888_888_888_9),
    (-0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (-0.906_179_845_938_664, 0.236_926_885_056_189_08),
    (0.906_179_845_938_664, 0.236_926_885_056_189_08),
];

/// The input (m) of a road wheel of radius `radius_m` (0: point contact) with the contact
/// length `length_m` (0: none) at path position `x`: the terrain's height, its envelope, its
/// mean over the length (exact), or the mean of the envelope over the length (5-point
/// Gauss–Legendre).
pub fn wheel_input(terrain: &Terrain, radius_m: f64, length_m: f64, x: f64) -> f64 {
    match (radius_m > 0.0, length_m > 0.0) {
        (_, false) => envelope_height(terrain, radius_m, x),
        (false, true) => averaged_height(terrain, length_m, x),
        (true, true) => GAUSS_5
            .iter()
            .map(|(node, weight)| 0.5 * weight * envelope_height(terrain, radius_m, x + 0.5 * length_m * node))
            .sum(),
    }
}

/// The power gain |H|² of averaging over the contact length `length_m` (m) at temporal
/// frequency `f_hz` (Hz) and speed `speed_m_per_s` (m/s): sinc²(π n L) at the spatial
/// frequency n = f/V (cycles/m). A moving average is linear with zero phase, so it filters
/// every wheel's input spectrum alike and keeps the wheelbase delays; the envelope, exact for
/// a terrain whose curvature stays below 1/r, is the identity at small amplitude.
pub fn contact_length_gain(f_hz: f64, speed_m_per_s: f64, length_m: f64) -> f64 {
    contact_length_amplitude(f_hz, speed_m_per_s, length_m).powi(2)
}

/// The amplitude gain of averaging over the contact length `length_m` (m) at temporal
/// frequency `f_hz` (Hz) and speed `speed_m_per_s` (m/s): sinc(π n L) at n = f/V, negative
/// between its first and second zeros, and so on (a phase of π).
pub fn contact_length_amplitude(f_hz: f64, speed_m_per_s: f64, length_m: f64) -> f64 {
    let x = std::f64::consts::PI * f_hz / speed_m_per_s * length_m;
    if x.abs() < 1e-8 { 1.0 } else { x.sin() / x }
}

/// Most samples an [`EnvelopeTable`] holds (16 MB); a longer profile is read directly.
pub const ENVELOPE_TABLE_MAX_SAMPLES: usize = 4_000_000;

/// A rigid wheel's envelope over a profile, prepared once per wheel radius: on a grid, the
/// profile feature (segment, or the flat ground beyond an end) that the wheel touches. At a
/// path position the envelope is the highest of the features from the one found at one end of
/// its grid cell to the one found at the other, in order (mostly one or two evaluations instead
/// of a search over every segment within reach), so it is exact wherever the wheel touches no
/// feature outside that range inside one cell (the grid step is an eighth of the profile's mean
/// vertex spacing and at most r/128).
#[derive(Debug, Clone, PartialEq)]
pub struct EnvelopeTable {
    profile: Profile,
    radius_m: f64,
    start_m: f64,
    step_m: f64,
    features: Vec<u32>,
}

impl EnvelopeTable {
    /// The table of a wheel of radius `radius_m` (m) over `terrain`: `None` for a terrain that
    /// is not a profile (the half-round and the block have closed forms), a radius of zero, or
    /// a profile that would need more than [`ENVELOPE_TABLE_MAX_SAMPLES`].
    pub fn new(terrain: &Terrain, radius_m: f64) -> Option<Self> {
        let Terrain::Profile(p) = terrain else { return None };
        let d = p.distances();
        if radius_m <= 0.0 || d.len() < 2 || d.len() > u32::MAX as usize {
            return None;
        }
        let mean_spacing = (d[d.len() - 1] - d[0]) / (d.len() - 1) as f64;
        let step_m = (mean_spacing / 8.0).min(radius_m / 128.0);
        let (start_m, end_m) = (d[0] - radius_m, d[d.len() - 1] + radius_m);
        let count = ((end_m - start_m) / step_m).ceil() as usize + 1;
        if step_m.is_nan() || step_m <= 0.0 || count > ENVELOPE_TABLE_MAX_SAMPLES {
            return None;
        }
        let features =
            (0..count).map(|k| profile_envelope_feature(p, radius_m, start_m + k as f64 * step_m).1 as u32).collect();
        Some(EnvelopeTable { profile: p.clone(), radius_m, start_m, step_m, features })
    }

    /// The envelope input at path position `x` (m), m.
    pub fn height(&self, x: f64) -> f64 {
        let last = self.features.len() - 1;
        let u = ((x - self.start_m) / self.step_m).max(0.0);
        let k = (u.floor() as usize).min(last);
        let (r, p) = (self.radius_m, &self.profile);
        let top = |i: u32| segment_top(profile_feature(p, i as usize, r, x), r, x).unwrap_or(f64::NEG_INFINITY);
        let (a, b) = (self.features[k], self.features[k.saturating_add(1).min(last)]);
        // The features between those at the cell's ends (neighbouring segments in order).
        (a.min(b)..=a.max(b)).map(top).fold(f64::NEG_INFINITY, f64::max) - r
    }
}
