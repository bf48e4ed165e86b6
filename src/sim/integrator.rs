//! Classical fourth-order Runge-Kutta on the used part of the state vector.
//!
//! Why RK4 with a fixed largest step: the right-hand side has kinks (wheel meeting a step edge,
//! track lift-off, the Bingham yield) where adaptive error control would shrink the step to
//! nothing, and a fixed step keeps the run deterministic and allocation-free. The drivers cut
//! steps at controller and output instants so that both fall exactly on step boundaries. The
//! accuracy at the default step is documented in `docs/accuracy.md`.

use crate::sim::model::Model;
use crate::sim::rhs::{rhs, Probe};
use crate::sim::state::{State, MAX_STATES};

/// Scratch memory of the integrator (caller-owned, reused every step).
#[derive(Clone, Debug)]
pub struct Scratch {
    k: [[f64; MAX_STATES]; 4],
    tmp: [f64; MAX_STATES],
    /// Probe of the last evaluation at the start of a step.
    pub probe: Probe,
}

impl Default for Scratch {
    fn default() -> Self {
        Scratch {
            k: [[0.0; MAX_STATES]; 4],
            tmp: [0.0; MAX_STATES],
            probe: Probe::default(),
        }
    }
}

/// Advances `state` by `h` seconds with the currents held at `state.command`.
pub fn rk4_step(model: &Model, state: &mut State, h: f64, sc: &mut Scratch) {
    first_stage(model, state, sc);
    rk4_finish(model, state, h, sc);
}

/// Evaluates the first RK4 stage at `state` into the scratch (its probe then describes `state`).
pub fn first_stage(model: &Model, state: &State, sc: &mut Scratch) {
    rhs(
        model,
        state.t,
        &state.y,
        state.command,
        &mut sc.k[0],
        &mut sc.probe,
    );
}

/// Completes an RK4 step whose first stage [`first_stage`] has evaluated at `state`.
pub fn rk4_finish(model: &Model, state: &mut State, h: f64, sc: &mut Scratch) {
    let n = model.layout.len;
    let t = state.t;
    let cmd = state.command;
    let y = state.y;
    let mut probe = Probe::default();
    for (stage, frac) in [0.5, 0.5, 1.0].into_iter().enumerate() {
        for i in 0..n {
            sc.tmp[i] = y[i] + frac * h * sc.k[stage][i];
        }
        let (_, rest) = sc.k.split_at_mut(stage + 1);
        rhs(model, t + frac * h, &sc.tmp, cmd, &mut rest[0], &mut probe);
    }
    for i in 0..n {
        state.y[i] =
            y[i] + h / 6.0 * (sc.k[0][i] + 2.0 * sc.k[1][i] + 2.0 * sc.k[2][i] + sc.k[3][i]);
    }
    state.t = t + h;
}
