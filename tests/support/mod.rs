//! Helpers shared by the integration tests.
#![allow(dead_code)]

use mrarm_core::presets;
use mrarm_core::{Model, Scenario};
use std::process::Command;

/// The TOML text of the preset `name`.
pub fn preset_text(name: &str) -> &'static str {
    presets::find(name).expect("preset exists").text
}

/// The preset `name` with `overrides` (`"key=value"`), as a scenario.
pub fn preset_scenario(name: &str, overrides: &[&str]) -> Scenario {
    let o: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    Scenario::from_toml_with_overrides(preset_text(name), name, &o).expect("valid scenario")
}

/// The preset `name` with `overrides`, as a model.
pub fn preset_model(name: &str, overrides: &[&str]) -> Model {
    model_of(&preset_scenario(name, overrides))
}

/// `s` as a model, its data files read from the presets' ([`presets::read_data`]).
pub fn model_of(s: &Scenario) -> Model {
    Model::build(s, &presets::read_data).expect("model builds")
}

/// The `mrarm` binary, as a command to give arguments and run.
pub fn mrarm() -> Command {
    Command::new(env!("CARGO_BIN_EXE_mrarm"))
}

/// `model` as the accuracy reference integrates it (docs/accuracy.md, "Convergence on the default
/// preset"): RK4 alone at the fixed step `REFERENCE_DT` (25 us), without the exponential step
/// (and so without the long steps, which need the automatic step).
pub fn reference(model: &Model) -> Model {
    let mut fine = model.clone();
    fine.dt = mrarm_core::run::integrator::REFERENCE_DT;
    fine.adaptive = false;
    fine.exponential = false;
    fine
}

/// A scenario from TOML text, as a model.
pub fn model_from(text: &str) -> Model {
    model_of(&Scenario::from_toml_str(text, "test").expect("valid scenario"))
}

/// One stop of a run ([`stops`]): the state there, the output sample the run gave at it, and the
/// sample a fresh evaluation of that state gives.
pub struct Stop {
    /// The state at the stop.
    pub state: mrarm_core::state::State,
    /// The run's own sample at the stop's instant.
    pub recorded: mrarm_core::plant::Sample,
    /// The sample of a fresh evaluation of the state (an empty probe).
    pub fresh: mrarm_core::plant::Sample,
}

/// A run of `model` that stops at each of `times` [s] (increasing): what the run carried from
/// step to step (the dampers' and the road's memos) against fresh evaluations of its states.
pub fn stops(model: &Model, times: &[f64]) -> Vec<Stop> {
    use mrarm_core::plant::Sample;
    let mut sim = mrarm_core::Simulation::new(model.clone());
    let mut run: Vec<Sample> = Vec::new();
    times
        .iter()
        .map(|&t| {
            sim.advance(t, &mut |s: &Sample| run.push(*s)).unwrap();
            // the last sample of an advance describes the state it stopped at
            let recorded = *run.last().expect("a sample");
            assert!(
                (recorded.t - sim.state.t).abs() < 1e-12,
                "a sample at the stop"
            );
            Stop {
                state: sim.state,
                recorded,
                fresh: Sample::of(&sim.model, &sim.state),
            }
        })
        .collect()
}
