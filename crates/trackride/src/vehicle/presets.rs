//! Built-in vehicle descriptions (the files in the workspace's `vehicles/` folder, embedded).

/// A built-in vehicle description.
#[derive(Debug, Clone, Copy)]
pub struct Preset {
    /// Name used on the command line.
    pub name: &'static str,
    /// File name used in messages.
    pub file: &'static str,
    /// The TOML text, with comments citing the thesis's tables.
    pub toml: &'static str,
}

/// The presets: the thesis's M113 A1, A2 and A1½.
pub const PRESETS: [Preset; 3] = [
    Preset {
        name: "m113a1",
        file: "vehicles/m113a1.toml",
        toml: include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/vehicles/m113a1.toml")),
    },
    Preset {
        name: "m113a2",
        file: "vehicles/m113a2.toml",
        toml: include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/vehicles/m113a2.toml")),
    },
    Preset {
        name: "m113a1half",
        file: "vehicles/m113a1half.toml",
        toml: include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/vehicles/m113a1half.toml")),
    },
];

/// The preset called `name` (case-insensitive), if any.
pub fn preset(name: &str) -> Option<&'static Preset> {
    PRESETS.iter().find(|p| p.name.eq_ignore_ascii_case(name))
}

/// Names of all presets.
pub fn preset_names() -> Vec<&'static str> {
    PRESETS.iter().map(|p| p.name).collect()
}
