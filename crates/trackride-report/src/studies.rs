//! The thesis's sensitivity studies (the workspace's `studies/*.toml`, embedded) run by
//! `reproduce`.

macro_rules! study {
    ($file:literal) => {
        ($file, include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/../trackride/studies/", $file)))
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
