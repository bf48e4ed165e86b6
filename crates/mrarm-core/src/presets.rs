//! The preset scenarios of `assets/presets/`, embedded so that the binary and the web app carry
//! them, with the data files they name.

use crate::error::{SimError, SimResult};

/// A preset: its name (file stem) and TOML text.
#[derive(Clone, Copy, Debug)]
pub struct Preset {
    /// File stem, e.g. `default`.
    pub name: &'static str,
    /// TOML text.
    pub text: &'static str,
}

/// All presets, the default first.
pub const PRESETS: &[Preset] = &[
    Preset {
        name: "default",
        text: include_str!("../../../assets/presets/default.toml"),
    },
    Preset {
        name: "no-dampers",
        text: include_str!("../../../assets/presets/no-dampers.toml"),
    },
    Preset {
        name: "full-current",
        text: include_str!("../../../assets/presets/full-current.toml"),
    },
    Preset {
        name: "measured-motion",
        text: include_str!("../../../assets/presets/measured-motion.toml"),
    },
    Preset {
        name: "viscous-baseline",
        text: include_str!("../../../assets/presets/viscous-baseline.toml"),
    },
    Preset {
        name: "quarter-car",
        text: include_str!("../../../assets/presets/quarter-car.toml"),
    },
    Preset {
        name: "rough-road",
        text: include_str!("../../../assets/presets/rough-road.toml"),
    },
    Preset {
        name: "designed-dampers",
        text: include_str!("../../../assets/presets/designed-dampers.toml"),
    },
];

/// Data files that presets name, by file name.
const DATA: &[(&str, &str)] = &[(
    "measured_motion.csv",
    include_str!("../../../assets/measured_motion.csv"),
)];

/// Finds a preset by name (`default` or `default.toml`).
pub fn find(name: &str) -> Option<&'static Preset> {
    let stem = name.strip_suffix(".toml").unwrap_or(name);
    PRESETS.iter().find(|p| p.name == stem)
}

/// Reads a data file named in a preset (the path's last component selects it).
pub fn read_data(path: &str) -> SimResult<String> {
    let file = path.rsplit(['/', '\\']).next().unwrap_or(path);
    DATA.iter()
        .find(|(n, _)| *n == file)
        .map(|(_, t)| t.to_string())
        .ok_or_else(|| SimError::Data {
            file: path.to_string(),
            line: None,
            message: format!(
                "no such embedded data file (known: {})",
                DATA.iter().map(|d| d.0).collect::<Vec<_>>().join(", ")
            ),
        })
}

/// Reads a data file named in a scenario from `files` (name, text), the files a user loaded,
/// and otherwise from the embedded ones ([`read_data`]); the path's last component selects it.
pub fn read_data_from(files: &[(String, String)], path: &str) -> SimResult<String> {
    let name = path.rsplit(['/', '\\']).next().unwrap_or(path);
    match files.iter().find(|(n, _)| n == name) {
        Some((_, text)) => Ok(text.clone()),
        None => read_data(path),
    }
}

/// The first comment line of a preset: its one-line description.
pub fn description(p: &Preset) -> &'static str {
    p.text
        .lines()
        .find_map(|l| l.strip_prefix('#').map(str::trim))
        .unwrap_or("")
}
