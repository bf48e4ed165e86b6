//! The right-hand side: one evaluation of the model's plant (see [`crate::sim::plant`]), which
//! writes the state rates into `dy` and everything the outputs and the controller read into a
//! caller-owned [`Probe`].

use crate::sim::plant::model::Model;
use crate::sim::state::MAX_STATES;

pub use crate::sim::plant::robot::hinge_acceleration;
pub use crate::sim::plant::Probe;

/// Evaluates the state rates `dy` at time `t` for state vector `y` and commanded currents `cmd`.
pub fn rhs(
    model: &Model,
    t: f64,
    y: &[f64; MAX_STATES],
    cmd: [f64; 2],
    dy: &mut [f64; MAX_STATES],
    p: &mut Probe,
) {
    model.plant.rhs::<true>(model, t, y, cmd, dy, p)
}

/// [`rhs`] for a later stage of a step: the same rates, and in the probe only what the next
/// evaluation and the step's end read (the dampers' outputs), not the outputs' quantities.
pub fn stage_rates(
    model: &Model,
    t: f64,
    y: &[f64; MAX_STATES],
    cmd: [f64; 2],
    dy: &mut [f64; MAX_STATES],
    p: &mut Probe,
) {
    model.plant.rhs::<false>(model, t, y, cmd, dy, p)
}
