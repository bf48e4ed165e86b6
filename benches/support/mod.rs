//! What the speed measurements share (`benches/realtime.rs`, `benches/sweep.rs`, and
//! `examples/speed.rs` and `examples/sweep_speed.rs`, which take this file by its path): the
//! default preset with overrides, its busy and its held states and one evaluation of the right-hand side there,
//! and the sweeps' grid.

// each bench and example takes what it needs of these
#![allow(dead_code)]

use mrarm_core::plant::RoadMemo;
use mrarm_core::plant::{rhs, Probe};
use mrarm_core::presets;
use mrarm_core::state::{State, MAX_STATES};
use mrarm_core::{Model, Scenario, Simulation};
use std::hint::black_box;

/// The default preset with `KEY=VALUE` overrides, built; the error's message otherwise.
pub fn default_model(overrides: &[String]) -> Result<Model, String> {
    let text = presets::find("default").ok_or("no default preset")?.text;
    let s = Scenario::from_toml_with_overrides(text, "default", overrides)
        .map_err(|e| e.to_string())?;
    Model::build(&s, &presets::read_data).map_err(|e| e.to_string())
}

/// The state 2.6 s in, while the default preset's front stations are on the step and the
/// dampers work.
pub fn busy_state(m: &Model) -> Result<State, String> {
    let mut sim = Simulation::new(m.clone());
    sim.advance(2.6, &mut |_| {}).map_err(|e| e.to_string())?;
    Ok(sim.state)
}

/// The state 6 s in, while the default preset's arm swings on its held dampers' pre-yield
/// springs (the exponential step's, [`mrarm_core::run::exponential`]).
pub fn held_state(m: &Model) -> Result<State, String> {
    let mut sim = Simulation::new(m.clone());
    sim.advance(6.0, &mut |_| {}).map_err(|e| e.to_string())?;
    Ok(sim.state)
}

/// One evaluation of the right-hand side at `state`, which the optimiser may not skip, with the
/// road under the stations looked up as at the first evaluation of an instant (the probe's
/// memo of it emptied).
pub fn evaluate(m: &Model, state: &State, dy: &mut [f64; MAX_STATES], p: &mut Probe) -> f64 {
    p.road = RoadMemo::default();
    rhs(
        m,
        black_box(state.t),
        black_box(&state.y),
        state.command,
        dy,
        p,
    );
    black_box(dy[0])
}

/// The sweeps' benchmark: the default preset cut to 5 s and its 20 x 20 grid of
/// `terrain.height` x `control.current1`, each point as the sweep runs it.
pub fn sweep_grid() -> (Scenario, Vec<Vec<(String, f64)>>) {
    use mrarm_core::analysis::sweep::{grid, Axis};
    let text = presets::find("default").expect("the default preset").text;
    let base = Scenario::from_toml_with_overrides(text, "default", &["sim.duration=5".to_string()])
        .expect("the default preset for 5 s");
    let axes = [
        Axis::parse("terrain.height=0.02:0.06:20").expect("an axis"),
        Axis::parse("control.current1=0:2:20").expect("an axis"),
    ];
    (base, grid(&axes))
}
