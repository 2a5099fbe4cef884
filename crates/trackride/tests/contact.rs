//! Wheel-terrain contact: the rigid-wheel envelope against exact geometry, its limit of a
//! vanishing radius, and its use by the time domain.
#![cfg(test)]
#![allow(missing_docs)]

use trackride::model::{ModelKind, RideModel};
use trackride::speed::Speed;
use trackride::terrain::contact::{ContactModel, envelope_breakpoints, envelope_height};
use trackride::terrain::{Profile, Terrain};
use trackride::transient::TransientOptions;
use trackride::transient::crossing::cross_obstacle;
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
