//! Helpers shared by the integration tests.
#![allow(dead_code)]

use mrarm::presets;
use mrarm::sim::{Model, Scenario};

/// The default preset with overrides, as a model.
pub fn preset_model(name: &str, overrides: &[&str]) -> Model {
    let p = presets::find(name).expect("preset exists");
    let o: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let s = Scenario::from_toml_with_overrides(p.text, name, &o).expect("valid scenario");
    Model::build(&s, &presets::read_data).expect("model builds")
}

/// A scenario from TOML text, as a model.
pub fn model_from(text: &str) -> Model {
    let s = Scenario::from_toml_str(text, "test").expect("valid scenario");
    Model::build(&s, &presets::read_data).expect("model builds")
}
