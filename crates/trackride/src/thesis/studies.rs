//! The thesis's sensitivity studies (§5.5 and the parametric studies of Chapter 4), as study
//! files (`studies/*.toml` of this crate, embedded): `trackride reproduce` runs each as a sweep.

macro_rules! study {
    ($file:literal) => {
        ($file, include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/studies/", $file)))
    };
}

/// (file name, TOML text) of each study.
pub const STUDIES: [(&str, &str); 11] = [
    study!("damping_a1.toml"),
    study!("absorber_location_a1.toml"),
    study!("absorber_location_a2.toml"),
    study!("inclination_a1.toml"),
    study!("inclination_a2.toml"),
    study!("inclination_a1half.toml"),
    study!("torsion_bar_a1.toml"),
    study!("track_tension_a1.toml"),
    study!("ride_damping_a1.toml"),
    study!("ride_damping_a2.toml"),
    study!("ride_torsion_bar_a2.toml"),
];
