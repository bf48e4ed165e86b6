//! Classical fourth-order Runge-Kutta on the used part of the state vector, and the exponential
//! step that replaces it where the plant moves linearly ([`crate::run::exponential`]).
//!
//! Why RK4 with a fixed largest step: the right-hand side has kinks (wheel meeting a step edge,
//! track lift-off, the Bingham yield) where adaptive error control would shrink the step to
//! nothing, and a fixed step keeps the run deterministic and allocation-free. The drivers cut
//! steps at controller and output instants so that both fall exactly on step boundaries. The
//! accuracy at the default step is documented in `docs/accuracy.md`.

use crate::damper::{DAMPER_SLOTS, HOLD_MARGIN};
use crate::numerics::lanes::by_lanes;
use crate::plant::model::Model;
use crate::plant::{rhs, stage_rates, Probe};
use crate::run::exponential::Linearisation;
use crate::state::{State, MAX_STATES};

/// Scratch memory of the integrator (caller-owned, reused every step).
#[derive(Clone, Debug)]
pub struct Scratch {
    k: [[f64; MAX_STATES]; 4],
    tmp: [f64; MAX_STATES],
    /// Probe of the last evaluation at the start of a step.
    pub probe: Probe,
    /// Probe of the later stages (kept, so that the dampers' memos carry from step to step).
    stage_probe: Probe,
}

impl Default for Scratch {
    fn default() -> Self {
        Scratch {
            k: [[0.0; MAX_STATES]; 4],
            tmp: [0.0; MAX_STATES],
            probe: Probe::default(),
            stage_probe: Probe::default(),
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
    // the step before ended at this instant (unless the state held or was set by hand, when
    // the memo's x does not match and the road is looked up again)
    sc.probe.road = sc.stage_probe.road;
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
    let cmd = state.command;
    let probe = &mut sc.stage_probe;
    rk4_finish_with(
        &mut state.y,
        n,
        state.t,
        h,
        &mut sc.k,
        &mut sc.tmp,
        &mut |t, y, dy| stage_rates(model, t, y, cmd, dy, probe),
    );
    // the dampers' plastic correctors, with the limits of the step's last evaluation
    for k in 0..2 {
        let o = model.layout.damper[k];
        model.dampers[k].project(&probe.damper[k], &mut state.y[o..o + DAMPER_SLOTS]);
    }
    state.t += h;
}

/// Completes an exponential step whose first stage [`first_stage`] has evaluated at `state`
/// ([`crate::run::exponential`]), when `lin` serves the step; returns false, with `state` as it
/// was, when a damper's slider would end the step outside its held band
/// ([`crate::damper::HOLD_MARGIN`]): RK4 then takes the step and meets the slip.
pub fn exponential_finish(
    model: &Model,
    state: &mut State,
    h: f64,
    lin: &Linearisation,
    sc: &Scratch,
) -> bool {
    let start = state.y;
    lin.step(model, &mut state.y, &sc.k[0], &sc.probe);
    let held = model.dampers_hold(&state.y, &sc.probe.damper, HOLD_MARGIN);
    if held {
        state.t += h;
    } else {
        state.y = start;
    }
    held
}

/// Largest rate of change of any state component [its unit per second: m/s, m/s^2, A/s, K/s,
/// W, ...] at which a state counts as at rest. A robot standing at its static equilibrium
/// changes at about 1e-14, rounding noise; the smallest motion the outputs resolve has rates near
/// 1e-7. The control laws read joint rates below the same figure as rest
/// ([`mrarm_control::laws::REST_RATE`]).
///
/// A state at rest whose plant's input is level over the next step holds through it
/// ([`crate::run::Simulation::advance`]): RK4 would only carry the noise into motions of
/// about `h * REST_LEVEL`, which no output resolves, for four evaluations. (A forward-Euler step
/// `y + h k1` is no substitute: on the dampers' pre-yield oscillation, at `omega h = 0.77` with
/// the 2 ms step, it grows the noise by a quarter per step until the state leaves the rest.)
pub const REST_LEVEL: f64 = 1e-12;

/// The step [s] of the accuracy reference that the automatic step, the exponential step and the
/// long steps are measured against: RK4 alone at this fixed step (docs/accuracy.md, "Convergence
/// on the default preset"; `mrarm report accuracy`, `mrarm report step` and the accuracy tests).
pub const REFERENCE_DT: f64 = 2.5e-5;

impl Scratch {
    /// Whether the first stage, the rates at the step's start, shows the first `n` components
    /// of the state at rest ([`REST_LEVEL`]).
    pub fn at_rest(&self, n: usize) -> bool {
        self.k[0][..n].iter().all(|r| r.abs() <= REST_LEVEL)
    }

    /// The rates of the first stage, at the step's start ([`first_stage`]).
    pub fn rates(&self) -> &[f64; MAX_STATES] {
        &self.k[0]
    }

    /// A buffer of rates that is free between steps: a later stage's, which the next RK4 step
    /// writes before it reads it.
    pub(crate) fn stage_buffer(&mut self) -> &mut [f64; MAX_STATES] {
        &mut self.k[1]
    }
}

/// A right-hand side `f(t, y, dy)` that writes `y'` into `dy`.
pub type Derivative<'a, const N: usize> = dyn FnMut(f64, &[f64; N], &mut [f64; N]) + 'a;

/// The classical RK4 step of `y' = f(t, y)` on the first `n` components of `y`, from `t` to
/// `t + h`, whose first stage `k[0] = f(t, y)` has already been evaluated; `k` and `tmp` are
/// scratch. Every integration in the core (the simulation, the damper rig) takes this step.
/// The components from `n` up to the next multiple of four (within `N`) are stepped as well,
/// from whatever `y` and `k` hold there (zeros in the simulation's state, which nothing reads).
pub fn rk4_finish_with<const N: usize>(
    y: &mut [f64; N],
    n: usize,
    t: f64,
    h: f64,
    k: &mut [[f64; N]; 4],
    tmp: &mut [f64; N],
    f: &mut Derivative<N>,
) {
    // the sums run over whole vectors of four where the arrays allow (the lanes past `n` on
    // entries nothing reads), and `y` holds the step's start until the last of them: the stages
    // read it in place
    for (stage, frac) in [0.5, 0.5, 1.0].into_iter().enumerate() {
        let c = frac * h;
        by_lanes(n, N, |i| tmp[i] = y[i] + c * k[stage][i]);
        let (_, rest) = k.split_at_mut(stage + 1);
        f(t + frac * h, tmp, &mut rest[0]);
    }
    let c = h / 6.0;
    by_lanes(n, N, |i| {
        y[i] += c * (k[0][i] + 2.0 * k[1][i] + 2.0 * k[2][i] + k[3][i])
    });
}
