//! Wheel-terrain contact: the rigid-wheel envelope against exact geometry, its limit of a
//! vanishing radius, and its use by the time domain; the track band against the tensioned
//! string's closed forms, its limit of no span contact, and its behaviour over the half-round.
#![cfg(test)]
#![allow(missing_docs)]

use trackride::model::forces::{Contact, DamperLaw, ForceLaws, FrictionLaw};
use trackride::model::{ModelKind, RideModel};
use trackride::speed::Speed;
use trackride::terrain::contact::{
    ContactModel, averaged_height, band_polygon, contact_length_gain, envelope_breakpoints, envelope_height,
    taut_band_slopes,
};
use trackride::terrain::{Profile, Terrain};
use trackride::transient::crossing::cross_obstacle;
use trackride::transient::excitation::Excitation;
use trackride::transient::integrate::Method;
use trackride::transient::{TransientOptions, TransientResult, simulate, simulate_from};
use trackride::vehicle::Vehicle;

/// The thesis's 8-inch half-round and the M113's road-wheel radius (Table 4.3, D_W = 0.610 m).
const H0: f64 = 0.2032;
const R: f64 = 0.305;

/// A semicircle of radius `h` as a polygon of `n` segments (its chords' sagitta h (π/n)²/8).
fn polygon_semicircle(h: f64, n: usize) -> Terrain {
    let mut text = String::from("distance_m,height_m\n");
    text.push_str(&format!("{},0\n", -h - 1.0));
    for k in 0..=n {
        let angle = std::f64::consts::PI * (1.0 - k as f64 / n as f64);
        text.push_str(&format!("{:?},{:?}\n", h * angle.cos(), (h * angle.sin()).max(0.0)));
    }
    text.push_str(&format!("{},0\n", h + 1.0));
    Terrain::Profile(Profile::from_csv_str(&text, "semicircle.csv").unwrap())
}

fn positions(from: f64, to: f64, n: usize) -> impl Iterator<Item = f64> {
    (0..=n).map(move |k| from + (to - from) * k as f64 / n as f64)
}

/// A rigid wheel of radius r over a semicircle of radius h: its centre runs on the circle of
/// radius h + r about the obstacle's centre while it touches the obstacle, and on flat ground
/// (e = 0) beyond |x| = √(h² + 2hr). Checked on the closed form and, independently, on the
/// exact envelope of a 40 000-segment polygon of the semicircle (sagitta 6e-10 m), to 1e-9.
#[test]
fn over_a_semicircle_the_wheel_centre_runs_on_a_circle_of_radius_h_plus_r() {
    let exact = Terrain::Semicircle { height_m: H0 };
    let polygon = polygon_semicircle(H0, 40_000);
    let reach = (H0 * H0 + 2.0 * H0 * R).sqrt();
    for x in positions(-0.9, 0.9, 3601) {
        for terrain in [&exact, &polygon] {
            let e = envelope_height(terrain, R, x);
            if x.abs() < reach - 1e-6 {
                let radius = (x * x + (e + R) * (e + R)).sqrt();
                assert!((radius - (H0 + R)).abs() < 1e-9, "x = {x}: centre at distance {radius}");
            } else if x.abs() > reach + 1e-6 {
                assert!(e.abs() < 1e-12, "x = {x}: {e} beyond the obstacle");
            }
        }
        let (a, b) = (envelope_height(&exact, R, x), envelope_height(&polygon, R, x));
        assert!((a - b).abs() < 1e-9, "x = {x}: closed form {a}, polygon {b}");
    }
    assert_eq!(envelope_breakpoints(&exact, R), vec![-reach, reach]);
}

/// Over a block the wheel rides its top at the block's height and rolls over its corners
/// (arcs of radius r about them), checked against the polygon of the block with 1 µm walls.
#[test]
fn over_a_block_the_wheel_rolls_over_its_corners() {
    let (h, l) = (0.1, 0.6);
    let block = Terrain::Block { height_m: h, length_m: l };
    let walls = "distance_m,height_m\n-2,0\n-0.300001,0\n-0.3,0.1\n0.3,0.1\n0.300001,0\n2,0\n";
    let polygon = Terrain::Profile(Profile::from_csv_str(walls, "block.csv").unwrap());
    for x in positions(-0.8, 0.8, 1601) {
        let (a, b) = (envelope_height(&block, R, x), envelope_height(&polygon, R, x));
        assert!((a - b).abs() < 2e-6, "x = {x}: {a} vs {b}");
        let d = x.abs() - 0.5 * l;
        if d <= 0.0 {
            assert_eq!(a, h);
        } else if d < (R * R - (R - h) * (R - h)).sqrt() {
            let corner = (d * d + (a + R - h) * (a + R - h)).sqrt();
            assert!((corner - R).abs() < 1e-12, "x = {x}: {corner}");
        } else {
            assert_eq!(a, 0.0);
        }
    }
}

/// A wheel of vanishing radius reads the terrain at a point: the envelope equals the height
/// wherever the height is continuous.
#[test]
fn a_vanishing_radius_is_point_contact() {
    let profile = "distance_m,height_m\n0,0\n1,0.05\n1.5,-0.02\n2.2,0.08\n3,0\n";
    let terrains = [
        Terrain::Semicircle { height_m: H0 },
        Terrain::Block { height_m: 0.1, length_m: 0.6 },
        Terrain::Profile(Profile::from_csv_str(profile, "p.csv").unwrap()),
    ];
    for terrain in &terrains {
        for x in positions(-0.5, 3.5, 4001) {
            let edge = terrain.breakpoints().iter().any(|b| (b - x).abs() < 1e-6);
            if !edge {
                let (point, envelope) = (terrain.height(x), envelope_height(terrain, 1e-12, x));
                assert!((point - envelope).abs() < 1e-9, "{terrain:?} at {x}: {point} vs {envelope}");
            }
            assert_eq!(envelope_height(terrain, 0.0, x), terrain.height(x));
        }
    }
}

/// A rigid wheel bridges a dip narrower than itself and never reads below the flat ground
/// around it less the dip's depth; its input is never below the point input where the
/// ground is convex.
#[test]
fn a_wheel_bridges_a_narrow_dip() {
    let dip = "distance_m,height_m\n-2,0\n-0.05,0\n0,-0.1\n0.05,0\n2,0\n";
    let terrain = Terrain::Profile(Profile::from_csv_str(dip, "dip.csv").unwrap());
    // Over the 10 cm wide, 10 cm deep dip a 30.5 cm wheel sinks by r − √(r² − 0.05²) only.
    let sink = R - (R * R - 0.05 * 0.05).sqrt();
    assert!((envelope_height(&terrain, R, 0.0) + sink).abs() < 1e-12);
    assert!(terrain.height(0.0) == -0.1);
}

/// The time domain with the envelope contact: each road wheel's recorded terrain input is the
/// envelope at its path position, the first wheel meets the half-round √(h² + 2hr) ahead of
/// its centre instead of h, and point contact stays the default.
#[test]
fn the_transient_reads_the_envelope() {
    let vehicle = Vehicle::load("m113a1").unwrap();
    let model = RideModel::new(&vehicle, ModelKind::IV).unwrap();
    let terrain = Terrain::Semicircle { height_m: H0 };
    assert_eq!(TransientOptions::default().contact_model, ContactModel::Point);
    let options = TransientOptions { contact_model: ContactModel::Envelope, ..TransientOptions::default() };
    let speed = Speed::from_kmh(15.0);
    let (run, _) = cross_obstacle(&model, &terrain, speed, &options).unwrap();
    let input = &run.channel("terrain_1_m").unwrap().values;
    let first = input.iter().position(|h| *h > 0.0).unwrap();
    let (point_run, _) = cross_obstacle(&model, &terrain, speed, &TransientOptions::default()).unwrap();
    let point_input = &point_run.channel("terrain_1_m").unwrap().values;
    let point_first = point_input.iter().position(|h| *h > 0.0).unwrap();
    // The wheel meets the obstacle earlier by (√(h² + 2hr) − h) / V.
    let lead_s = ((H0 * H0 + 2.0 * H0 * R).sqrt() - H0) / speed.m_per_s();
    let dt = run.time[1] - run.time[0];
    let measured = (point_first - first) as f64 * dt;
    assert!((measured - lead_s).abs() <= 1.5 * dt, "lead {measured} s, expected {lead_s} s");
    assert!(input.iter().all(|h| *h <= H0 + 1e-12));
    // No vertical tangent: the envelope input's largest step between samples is finite and
    // smaller than the point input's, whose slope is unbounded at the obstacle's edges.
    let largest_step = |v: &[f64]| v.windows(2).map(|w| (w[1] - w[0]).abs()).fold(0.0, f64::max);
    assert!(largest_step(input) < largest_step(point_input));
}

/// The envelope needs the wheels' diameters, and says which one is missing.
#[test]
fn the_envelope_needs_each_wheel_diameter() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../vehicles/m113a1.toml")).unwrap();
    let without = text.replacen("wheel_diameter_m = 0.610", "", 2);
    let vehicle = Vehicle::from_toml_str(&without, "no_diameters.toml").unwrap();
    let model = RideModel::new(&vehicle, ModelKind::IV).unwrap();
    let options = TransientOptions { contact_model: ContactModel::Envelope, ..TransientOptions::default() };
    let terrain = Terrain::Semicircle { height_m: H0 };
    let err = cross_obstacle(&model, &terrain, Speed::from_kmh(15.0), &options).unwrap_err().to_string();
    assert!(err.contains("stations[1].wheel_diameter_m"), "{err}");
}

/// A string of tension T between (0, z0) and (ℓ, z1) pushed up to δ above its chord at u by a
/// point load: it runs straight from each end to the load point, the ends carry T δ/u and
/// T δ/(ℓ − u) (vertical), and the load is their sum, P = T δ ℓ/(u (ℓ − u)), the closed form
/// δ = P u (ℓ − u)/(T ℓ). Points of the terrain below those two lines change nothing; a second
/// load point above them makes the band a three-edge polygon.
#[test]
fn a_tensioned_string_under_a_point_load() {
    let (t, l, u, delta) = (40_000.0, 0.667, 0.21, 0.05);
    for (z0, z1) in [(0.0, 0.0), (0.02, -0.01)] {
        let on_chord = z0 + (z1 - z0) * u / l;
        let load = (u, on_chord + delta);
        let below = [(0.1, on_chord), (0.4, z1 + 0.001)];
        let mut vertices: Vec<(f64, f64)> = vec![below[0], load, below[1]];
        vertices.sort_by(|a, b| a.0.total_cmp(&b.0));
        let (first, last) = taut_band_slopes(&vertices, (0.0, z0), (l, z1)).unwrap();
        let chord = (z1 - z0) / l;
        let (left, right) = (t * (first - chord), t * (chord - last));
        assert!((left - t * delta / u).abs() < 1e-9 * t, "{left}");
        assert!((right - t * delta / (l - u)).abs() < 1e-9 * t, "{right}");
        let p = left + right;
        assert!((delta - p * u * (l - u) / (t * l)).abs() < 1e-12);
        // The shape: straight from each end to the load point.
        assert!((z0 + first * u - load.1).abs() < 1e-12 && (z1 - last * (l - u) - load.1).abs() < 1e-12);
    }
    // Nothing above the chord: no contact. Two loads: the first edge goes to the first.
    assert_eq!(taut_band_slopes(&[(0.3, -0.01)], (0.0, 0.0), (l, 0.0)), None);
    let two = [(0.2, 0.04), (0.5, 0.03)];
    let (first, last) = taut_band_slopes(&two, (0.0, 0.0), (l, 0.0)).unwrap();
    assert!((first - 0.04 / 0.2).abs() < 1e-12 && (last + 0.03 / (l - 0.5)).abs() < 1e-12);
}

/// A band stretched at ground level from −d to d over the half-round of radius h wraps it
/// along the tangents from its ends: first slope h/√(d² − h²), to the polygon's accuracy.
#[test]
fn the_band_over_a_half_round_runs_on_its_tangents() {
    let vertices = band_polygon(&Terrain::Semicircle { height_m: H0 });
    for d in [0.25, 0.333, 0.6] {
        let (first, last) = taut_band_slopes(&vertices, (-d, 0.0), (d, 0.0)).unwrap();
        let tangent = H0 / (d * d - H0 * H0).sqrt();
        assert!((first - tangent).abs() < 5e-4 * tangent, "d = {d}: {first} vs {tangent}");
        assert!((last + first).abs() < 1e-12);
    }
}

fn free_laws() -> ForceLaws {
    ForceLaws {
        dampers: DamperLaw::Off,
        friction: FrictionLaw::Off,
        bump_stops: false,
        contact: Contact::Unilateral,
        track_segments: true,
    }
}

/// With no span touching the terrain, the track model is the envelope model (and so the
/// thesis's Model II or IV): on a flat profile, from a state with some wheels pressed into
/// the ground and some lifted off it, the runs agree to rounding.
#[test]
fn without_span_contact_the_track_model_is_the_thesis_model() {
    let vehicle = Vehicle::load("m113a1").unwrap();
    let flat = "distance_m,height_m
-20,0
-10,0
0,0
10,0
20,0
";
    let terrain = Terrain::Profile(Profile::from_csv_str(flat, "flat.csv").unwrap());
    for kind in [ModelKind::II, ModelKind::IV] {
        let model = RideModel::new(&vehicle, kind).unwrap();
        let excitation = Excitation::drive(terrain.clone(), 4.0, &model.contact_points(), 1.0);
        let mut initial = vec![0.0; 2 * model.dof()];
        initial[..7].copy_from_slice(&[0.02, 0.01, -0.04, 0.03, -0.01, 0.05, -0.06]);
        let run = |contact_model| {
            let options = TransientOptions { duration_s: 1.5, laws: free_laws(), contact_model, ..Default::default() };
            simulate_from(&model, &excitation, &options, &initial).unwrap()
        };
        let (envelope, track) = (run(ContactModel::Envelope), run(ContactModel::Track));
        for name in ["y_h_m", "phi_h_rad", "y_w1_m", "y_w3_m", "y_w5_m", "y_h_acc_m_s2"] {
            let (a, b) = (&envelope.channel(name).unwrap().values, &track.channel(name).unwrap().values);
            let scale = a.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            let worst = a.iter().zip(b).fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()));
            assert!(worst <= 1e-12 * scale, "Model {kind} {name}: {worst} of {scale}");
        }
    }
}

/// The band carries the hull up while an obstacle is between the wheels. A 10 cm half-round
/// fits between two road wheels (a wheel touches it within √(h² + 2hr) = 0.27 m of its crest,
/// the wheels are 0.667 m apart): with its crest midway between road wheels 2 and 3, the
/// envelope model has neither wheel touching it, the track model has both lifted over 2 cm
/// above it (measured 6.8 and 2.8 cm against 0.8 and −0.04 cm: the band spans the crest). Over the 8-inch half-round (which a wheel touches
/// within 0.41 m, so always) the hull rises higher and pitches further nose-up.
#[test]
fn the_band_lifts_the_wheels_over_an_obstacle_between_them() {
    let vehicle = Vehicle::load("m113a1").unwrap();
    let model = RideModel::new(&vehicle, ModelKind::IV).unwrap();
    let speed = Speed::from_kmh(15.0);
    let run = |contact_model, h| {
        let options = TransientOptions { contact_model, ..TransientOptions::default() };
        cross_obstacle(&model, &Terrain::Semicircle { height_m: h }, speed, &options).unwrap().0
    };
    let (envelope, track) = (run(ContactModel::Envelope, 0.1), run(ContactModel::Track, 0.1));
    let a = model.contact_points();
    let midway = 0.5 * (a[1] + a[2]);
    // The crest reaches the midpoint when the terrain input of a wheel at `midway` would peak:
    // find the time from wheel 2's input (it peaks when the crest is under wheel 2).
    let peak_time = |run: &trackride::transient::TransientResult, name: &str| {
        let v = &run.channel(name).unwrap().values;
        let k = (0..v.len()).max_by(|&i, &j| v[i].total_cmp(&v[j])).unwrap();
        run.time[k]
    };
    let t_mid = peak_time(&envelope, "terrain_2_m") + (a[1] - midway) / speed.m_per_s();
    let at = |run: &trackride::transient::TransientResult, name: &str| {
        let k = run.time.iter().position(|t| *t >= t_mid).unwrap();
        run.channel(name).unwrap().values[k]
    };
    for name in ["terrain_2_m", "terrain_3_m"] {
        assert_eq!(at(&envelope, name), 0.0, "{name}: the obstacle is clear of both wheels");
    }
    for name in ["y_w2_m", "y_w3_m"] {
        // y positive down: the band holds the wheel centre up.
        eprintln!("{name}: track {:.4} m, envelope {:.4} m", at(&track, name), at(&envelope, name));
        assert!(
            at(&track, name) < at(&envelope, name) - 0.02,
            "{name}: {} vs {}",
            at(&track, name),
            at(&envelope, name)
        );
    }
    let extreme = |run: &trackride::transient::TransientResult, name: &str, f: fn(f64, f64) -> f64| {
        run.channel(name).unwrap().values.iter().copied().fold(0.0, f)
    };
    let (envelope, track) = (run(ContactModel::Envelope, H0), run(ContactModel::Track, H0));
    assert!(extreme(&track, "y_h_m", f64::min) < extreme(&envelope, "y_h_m", f64::min) - 0.02);
    assert!(extreme(&track, "phi_h_rad", f64::max) > extreme(&envelope, "phi_h_rad", f64::max) + 0.01);
}

/// The track contact model needs a track: Model III is refused, naming the models that have one.
#[test]
fn the_track_contact_needs_a_tracked_model() {
    let vehicle = Vehicle::load("m113a1").unwrap();
    let model = RideModel::new(&vehicle, ModelKind::III).unwrap();
    let options = TransientOptions { contact_model: ContactModel::Track, ..TransientOptions::default() };
    let terrain = Terrain::Semicircle { height_m: H0 };
    let err = cross_obstacle(&model, &terrain, Speed::from_kmh(15.0), &options).unwrap_err().to_string();
    assert!(err.contains("II or IV"), "{err}");
}

/// Mechanical energy of a run without dampers, friction and bump stops (bilateral contact, no
/// free segments) at each sample, J, and the work the moving terrain has done on the road
/// wheels by then, J. E = ½ q̇ᵀMq̇ + ½ qᵀKq + Σ_i (k_i q_wi e_i + ½ k_i e_i² + P_i e_i) about
/// static equilibrium (the preloads P balance gravity), so dE = Σ_i F_i de_i with
/// F_i = P_i + k_i (q_wi + e_i) the ground force: the work is summed as ½ (F_k + F_k−1) Δe, which
/// stays second-order accurate across the kinks of e (where ė jumps and F does not).
fn energy_and_work(model: &RideModel, run: &TransientResult) -> (Vec<f64>, Vec<f64>) {
    let linear = model.linear(trackride::model::LinearDamping::Undamped);
    let n = model.dof();
    let names: Vec<String> =
        ["y_h", "phi_h"].iter().map(|s| s.to_string()).chain((1..n - 1).map(|k| format!("y_w{k}"))).collect();
    let unit = |j: usize| if j == 1 { "rad" } else { "m" };
    let values = |name: String| &run.channel(&name).unwrap().values[..];
    let q: Vec<&[f64]> = (0..n).map(|j| values(format!("{}_{}", names[j], unit(j)))).collect();
    let qd: Vec<&[f64]> = (0..n).map(|j| values(format!("{}_vel_{}_s", names[j], unit(j)))).collect();
    let inputs: Vec<&[f64]> = (1..n - 1).map(|k| values(format!("terrain_{k}_m"))).collect();
    let preload: Vec<f64> = model
        .static_force_of(|k| matches!(k, trackride::model::element::ElementKind::Ground { .. }))
        .into_iter()
        .map(|(_, f)| f)
        .collect();
    let quadratic = |m: &trackride::numeric::linalg::Matrix, y: &[f64]| {
        0.5 * (0..n).map(|a| (0..n).map(|b| y[a] * m[(a, b)] * y[b]).sum::<f64>()).sum::<f64>()
    };
    let ground = |i: usize, k: usize| 2.0 * model.stations()[i].ground_stiffness * (q[2 + i][k] + inputs[i][k]);
    let (mut energy, mut work) = (Vec::new(), vec![0.0]);
    for k in 0..run.time.len() {
        let (x, v): (Vec<f64>, Vec<f64>) = (0..n).map(|j| (q[j][k], qd[j][k])).unzip();
        let mut e = quadratic(&linear.mass, &v) + quadratic(&linear.stiffness, &x);
        let mut step = 0.0;
        for (i, st) in model.stations().iter().enumerate() {
            let (k_i, h) = (2.0 * st.ground_stiffness, inputs[i][k]);
            e += k_i * x[2 + i] * h + 0.5 * k_i * h * h + preload[i] * h;
            if k > 0 {
                let force = preload[i] + 0.5 * (ground(i, k) + ground(i, k - 1));
                step += force * (h - inputs[i][k - 1]);
            }
        }
        if k > 0 {
            work.push(work[k - 1] + step);
        }
        energy.push(e);
    }
    (energy, work)
}

/// Energy balance of a crossing with the dampers and friction off: the change of the
/// mechanical energy equals the work of the terrain's inputs on the wheels, to 1e-5 of the
/// largest energy reached — for the envelope over the 8-inch half-round and for point
/// contact over a triangular bump (Model IV, 15 km/h).
#[test]
fn the_energy_balance_of_a_crossing_closes() {
    let vehicle = Vehicle::load("m113a1").unwrap();
    let model = RideModel::new(&vehicle, ModelKind::IV).unwrap();
    let bump = "distance_m,height_m\n-0.3,0\n0,0.12\n0.4,0\n";
    let cases = [
        (Terrain::Semicircle { height_m: H0 }, ContactModel::Envelope),
        (Terrain::Profile(Profile::from_csv_str(bump, "bump.csv").unwrap()), ContactModel::Point),
    ];
    let laws = ForceLaws { contact: Contact::Bilateral, track_segments: false, ..free_laws() };
    for (terrain, contact_model) in cases {
        let speed = Speed::from_kmh(15.0).m_per_s();
        let excitation = Excitation::drive(terrain.clone(), speed, &model.contact_points(), 0.5);
        let options = TransientOptions {
            duration_s: 3.0,
            output_interval_s: 1e-4,
            method: Method::Adaptive { rtol: 1e-10, atol: 1e-12, max_step: 1e-3, events: true },
            laws,
            contact_model,
            ..Default::default()
        };
        let run = simulate(&model, &excitation, &options).unwrap();
        let (energy, work) = energy_and_work(&model, &run);
        let largest = energy.iter().fold(0.0_f64, |m, e| m.max(e.abs()));
        let worst = energy.iter().zip(&work).fold(0.0_f64, |m, (e, w)| m.max((e - energy[0] - w).abs()));
        println!("{contact_model}: balance off by {worst} J of {largest} J");
        assert!(largest > 100.0, "{contact_model}: the crossing stores {largest} J");
        assert!(worst < 1e-5 * largest, "{contact_model}: balance off by {worst} J of {largest} J");
    }
}

/// A contact length L averages the profile: over a sinusoid of n cycles/m its input is the
/// sinusoid times sinc(π n L), the filter whose square the frequency domain applies to the
/// spectrum (`contact_length_gain`); checked on a profile of 2 500 points per wavelength, to
/// 1e-5 of the amplitude, and the closed forms of the half-round and the block.
#[test]
fn a_contact_length_is_a_sinc_filter() {
    let (n, amplitude, l) = (1.3, 0.02, 0.3);
    let points: Vec<(f64, f64)> = (0..=20_000)
        .map(|k| {
            // Whole wavelengths from a zero (profile heights are relative to the first point).
            let s = (-2.0 + 8.0 * k as f64 / 20_000.0) / n;
            (s, amplitude * (std::f64::consts::TAU * n * s).sin())
        })
        .collect();
    let terrain = Terrain::Profile(Profile::new(&points, "sine").unwrap());
    let gain = contact_length_gain(n * 4.0, 4.0, l).sqrt();
    let x_ = std::f64::consts::PI * n * l;
    assert!((gain - (x_.sin() / x_).abs()).abs() < 1e-12);
    for x in positions(0.0, 3.0, 301) {
        let expected = gain * amplitude * (std::f64::consts::TAU * n * x).sin();
        assert!((averaged_height(&terrain, l, x) - expected).abs() < 1e-5 * amplitude, "x = {x}");
    }
    // The half-round's mean over its whole base is its area over the length, π h/4.
    let half_round = Terrain::Semicircle { height_m: H0 };
    assert!((averaged_height(&half_round, 2.0 * H0, 0.0) - std::f64::consts::FRAC_PI_4 * H0).abs() < 1e-12);
    let block = Terrain::Block { height_m: 0.1, length_m: 0.6 };
    // The window 0.2..0.6 m overlaps the block (to 0.3 m) by 0.1 m of its 0.4 m.
    assert!((averaged_height(&block, 0.4, 0.4) - 0.1 * 0.1 / 0.4).abs() < 1e-12);
    assert_eq!(averaged_height(&block, 0.0, 0.2), 0.1);
    // A semicircle of no positive height reads as flat ground here as in `Terrain::height`
    // (the mean's primitive used to panic on a clamp with reversed bounds).
    for h in [-0.2, 0.0, f64::NAN] {
        let bump = Terrain::Semicircle { height_m: h };
        assert_eq!((averaged_height(&bump, 0.3, 0.05), bump.height(0.05)), (0.0, 0.0), "h = {h}");
    }
}

/// The time domain reads a wheel's envelope over a profile from a table prepared once per
/// radius: against the exact envelope over a rough 2 cm-spaced profile (a sum of sinusoids
/// down to 5 cm wavelengths) it agrees to rounding (1e-12 m) at 200 001 positions, beyond the
/// ends too, and is not built for the obstacles' closed forms.
#[test]
fn the_tabulated_envelope_is_the_envelope() {
    use trackride::terrain::contact::EnvelopeTable;
    let points: Vec<(f64, f64)> = (0..=2_500)
        .map(|k| {
            let s = 0.02 * k as f64;
            let h: f64 = [(0.7, 0.03), (3.1, 0.012), (9.0, 0.004), (20.0, 0.002)]
                .iter()
                .map(|(n, a)| a * (std::f64::consts::TAU * n * s + n).sin())
                .sum();
            (s, h)
        })
        .collect();
    let terrain = Terrain::Profile(Profile::new(&points, "rough").unwrap());
    let table = EnvelopeTable::new(&terrain, R).unwrap();
    let mut worst = 0.0_f64;
    for x in positions(-1.0, 51.0, 200_001) {
        worst = worst.max((table.height(x) - envelope_height(&terrain, R, x)).abs());
    }
    eprintln!("tabulated envelope: largest difference {worst:.2e} m");
    assert!(worst < 1e-12, "{worst}");
    assert_eq!(table.height(-5.0), envelope_height(&terrain, R, -5.0));
    assert!(EnvelopeTable::new(&Terrain::Semicircle { height_m: H0 }, R).is_none());
}

/// The frequency response with the contact models (`frf`, `peaks`): under the moving input a
/// contact length multiplies the linear response per metre of profile by sinc(π f L/V) (to
/// 1e-12); the envelope is the identity for the linear model (its small-amplitude limit) and,
/// linearized at an amplitude, leaves the long waves alone and takes off the short ones; the
/// in-phase input reads every contact model alike; the track is refused under the moving input.
#[test]
fn the_frequency_response_reads_the_contact_models() {
    use trackride::frequency::linearize::LinearizationOptions;
    use trackride::frequency::request::{FrequencyGrid, FrequencyRequest, FrequencyRequestError, Input, Treatment};
    use trackride::model::{LinearDamping, OutputKind};
    let model = RideModel::new(&Vehicle::load("m113a1").unwrap(), ModelKind::IV).unwrap();
    let speed = Speed::from_kmh(15.0);
    let grid = vec![0.5, 2.0, 8.0, 13.0, 19.0];
    let base = FrequencyRequest {
        outputs: vec![OutputKind::HullBounce, OutputKind::DriverVertical],
        grid: FrequencyGrid::Frequencies(grid.clone()),
        input: Input::Moving,
        speed: Some(speed),
        ..FrequencyRequest::default()
    };
    let run = |r: &FrequencyRequest| r.run(&model).unwrap();
    let point = run(&base);
    let length = 0.3;
    let averaged = run(&FrequencyRequest { contact_length_m: length, ..base.clone() });
    for (o, p) in averaged.outputs.iter().zip(&point.outputs) {
        for (k, f) in grid.iter().enumerate() {
            let x = std::f64::consts::PI * f / speed.m_per_s() * length;
            let expected = p.response[k] * (x.sin() / x);
            assert!((o.response[k] - expected).norm() <= 1e-12 * expected.norm(), "{f} Hz");
        }
    }
    let enveloped = run(&FrequencyRequest { contact_model: ContactModel::Envelope, ..base.clone() });
    assert_eq!(enveloped.outputs, point.outputs);
    // Linearized at 2 cm: the 0.5 Hz wave (8.3 m) is followed, the 19 Hz one (0.22 m) is not.
    let linearized =
        Treatment::Linearized(LinearizationOptions { amplitude_m: 0.02, ..LinearizationOptions::default() });
    let lin_point = run(&FrequencyRequest { treatment: linearized, ..base.clone() });
    let lin_envelope =
        run(&FrequencyRequest { treatment: linearized, contact_model: ContactModel::Envelope, ..base.clone() });
    let ratio = |k: usize| lin_envelope.outputs[0].magnitude[k] / lin_point.outputs[0].magnitude[k];
    assert!((ratio(0) - 1.0).abs() < 1e-3, "{}", ratio(0));
    assert!(ratio(4) < 0.8, "{}", ratio(4));
    let in_phase = FrequencyRequest { input: Input::InPhase, ..base.clone() };
    let track = FrequencyRequest { contact_model: ContactModel::Track, contact_length_m: 0.2, ..in_phase.clone() };
    assert_eq!(run(&track).outputs, run(&in_phase).outputs);
    let moving_track = FrequencyRequest { contact_model: ContactModel::Track, ..base.clone() };
    assert!(matches!(moving_track.run(&model), Err(FrequencyRequestError::TrackContact)));
    let long = FrequencyRequest { contact_length_m: 9.0, treatment: Treatment::Linear(LinearDamping::Nominal), ..base };
    assert!(matches!(long.run(&model), Err(FrequencyRequestError::ContactLength { .. })));
}

/// `harmonic`: the in-phase input moves the ground as a whole, which the envelope, the band
/// and a contact length read exactly as point contact does (identical steady states); the
/// contact model is checked against the vehicle (the track needs a tracked model).
#[test]
fn the_harmonic_input_reads_every_contact_model_alike() {
    use trackride::model::OutputKind;
    use trackride::transient::harmonic::{HarmonicOptions, steady_state};
    let model = RideModel::new(&Vehicle::load("m113a1").unwrap(), ModelKind::II).unwrap();
    let rows = vec![model.output_row(OutputKind::HullBounce).unwrap()];
    let freqs = [1.5, 6.0];
    let options = HarmonicOptions { max_duration_s: 10.0, ..HarmonicOptions::default() };
    let point = steady_state(&model, &rows, &freqs, &options).unwrap();
    for contact in [ContactModel::Envelope, ContactModel::Track] {
        let o = HarmonicOptions { contact_model: contact, contact_length_m: 0.2, ..options };
        assert_eq!(steady_state(&model, &rows, &freqs, &o).unwrap(), point, "{contact}");
    }
    let wheeled = RideModel::new(&Vehicle::load("m113a1").unwrap(), ModelKind::I).unwrap();
    let track = HarmonicOptions { contact_model: ContactModel::Track, ..options };
    let e = steady_state(&wheeled, &rows, &freqs, &track).unwrap_err().to_string();
    assert!(e.contains("needs a tracked model"), "{e}");
}
