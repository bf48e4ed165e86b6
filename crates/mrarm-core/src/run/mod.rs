//! The driver every front end shares: steps the model with controller samples and output
//! samples falling exactly on step boundaries, holds a state at rest on level road
//! ([`crate::run::integrator::REST_LEVEL`]), takes the exponential step where the plant moves
//! linearly ([`crate::run::exponential`]), one RK4 step across two where both dampers' sliders
//! slip ([`crate::run::long_step`]) and RK4 elsewhere, and checks that the state stays finite.
//! A constant law whose currents are commanded already is not sampled at all
//! ([`crate::parts::control::Controller::holds`]): its samples would only cut the steps.

pub mod exponential;
pub mod integrator;
pub mod long_step;
pub mod metrics;
pub mod output_docs;
pub mod phi;
pub mod step_limit;
pub mod summary_metrics;
pub mod validity;

use crate::budget;
use crate::damper::{DAMPER_SLOTS, SETTLED_MARGIN};
use crate::error::{SimError, SimResult};
use crate::parts::control::{Memory, Sensors};
use crate::plant::model::{Model, MAX_OMEGA_DT};
use crate::plant::Sample;
use crate::plant::{rhs, Probe};
use crate::run::exponential::Linearisation;
use crate::run::integrator::{exponential_finish, first_stage, rk4_finish, Scratch};
use crate::run::metrics::{Metrics, Summary};
use crate::scenario::registry::key;
use crate::state::State;

/// Joint deviation [rad] beyond which the small-oscillation arm model no longer holds: a run
/// ends there ([`SimError::ArmOutOfRange`], or [`SimError::Diverged`] above
/// [`MAX_SWING_PER_STEP`]).
pub const MAX_JOINT_DEVIATION: f64 = 1.0;

/// Largest swing per step [rad] (the joint's rate at [`MAX_JOINT_DEVIATION`] times the model's
/// step) of an arm that swings out of range; more is an integration blowing up
/// ([`SimError::Diverged`]). A mode the step resolves (`omega dt <= 0.8` at the automatic step)
/// passes the range at about `omega dt <= 0.8` rad per step; an oscillation that RK4 cannot hold
/// grows at `omega dt >= 2.8`.
pub const MAX_SWING_PER_STEP: f64 = 1.5;

/// Largest hull pitch [rad] (about 29 degrees) before a run ends: five times the pitch of the
/// sliders' highest step at its worst speed (0.14 rad), where a robot whose pitch has no restoring
/// moment left is falling over ([`SimError::TippedOver`]).
pub const MAX_PITCH: f64 = 0.5;

/// Fastest pitch rate [rad/s] at [`MAX_PITCH`] that is still a robot falling over (which passes it
/// at about 1 rad/s); faster is an integration blowing up ([`SimError::Diverged`]).
pub const MAX_TIPPING_RATE: f64 = 10.0;

/// Span of time [s] over which the driver checks at once that the plant's input stays level
/// ([`crate::plant::Plant::input_level`]): the steps of a held rest inside it skip the check,
/// which reads every panel under every station. Any part of a level span is level, so the steps
/// held are the same as with a check of each step's own span.
pub const LEVEL_LOOKAHEAD: f64 = 0.1;

/// Least time [s] between two linearisations for the exponential step
/// ([`crate::run::exponential`]): one costs about as much as a few dozen RK4 steps (its
/// central differences and the matrix function), so a state that leaves the anchor's
/// neighbourhood is integrated by RK4 until this much time has passed, and twice as long again
/// each time a linearisation served fewer than [`LINEARISATION_PAYS`] steps.
pub const RELINEARISE_AFTER: f64 = 0.2;

/// Exponential steps [-] after which a linearisation has paid for itself: one costs what 60 to
/// 90 exponential steps save against RK4 (by time and by instructions, docs/accuracy.md).
pub const LINEARISATION_PAYS: u64 = 100;

/// Longest wait between two linearisations [s] ([`RELINEARISE_AFTER`] doubled at most three
/// times), so that a long run whose first linearisations did not pay still takes later ones.
pub const LONGEST_WAIT: f64 = 8.0 * RELINEARISE_AFTER;

/// Steps in a row [-] through which the plant must have moved linearly before a linearisation
/// is taken: a slider that has just stopped slipping often slips again within a few steps.
pub const SETTLED_STEPS: u64 = 5;

/// The kinds of step [`Simulation::advance`] takes, chosen afresh for each step.
#[derive(Clone, Copy, Debug, PartialEq)]
enum StepKind {
    /// The state holds at rest on level road ([`crate::run::integrator::REST_LEVEL`]): only its
    /// time moves, and the last evaluation stands but for where it is.
    Rest,
    /// The exponential step of the plant's linearisation ([`crate::run::exponential`]); where
    /// a slider would leave its hold through it, a long step or RK4 is taken instead.
    Exponential,
    /// One RK4 step to `end` [s] across two full steps where both dampers' sliders slip
    /// ([`crate::run::long_step`]), sampling the output instant `inside` [s] on the way; where a
    /// slider would stop slipping, a plain RK4 step is taken instead.
    Long {
        /// The long step's end [s].
        end: f64,
        /// The output instant inside it [s], if one falls there.
        inside: Option<f64>,
    },
    /// A plain RK4 step.
    Rk4,
}

/// The instants the next step of [`Simulation::advance`] is chosen by.
#[derive(Clone, Copy, Debug)]
struct Step {
    /// The step's start [s].
    t: f64,
    /// Its end [s]: the next event (an output or controller sample, the end of the call), or a
    /// full step.
    target: f64,
    /// The full step [s] ([`crate::run::step_limit::step_limit`]).
    dt: f64,
    /// The next controller sample [s] (infinite for a law whose samples change nothing).
    next_ctrl: f64,
    /// Where this call of [`Simulation::advance`] ends [s].
    t_end: f64,
    /// The tolerance [s] within which two instants are the same.
    eps: f64,
}

/// A model, its state and the driver's bookkeeping.
#[derive(Clone, Debug)]
pub struct Simulation {
    /// The model (a changed model needs a new simulation: the driver's bookkeeping reads it, and
    /// its scratch keeps what this model's road gave, [`crate::plant::RoadMemo`]).
    pub model: Model,
    /// The state.
    pub state: State,
    scratch: Scratch,
    outputs_done: u64,
    memory: Memory,
    rest_steps: u64,
    /// A span of time [s] over which the plant's input was found level (empty at first).
    level: [f64; 2],
    /// No wider span is looked for before this time [s] once a look ahead found the input not
    /// level (near a protrusion every step then checks its own span only).
    level_retry: f64,
    /// The linearisation the exponential steps take (none yet).
    linear: Option<Linearisation>,
    /// No linearisation is taken before this time [s] ([`RELINEARISE_AFTER`]).
    linear_retry: f64,
    /// The wait after the next linearisation [s] ([`RELINEARISE_AFTER`], doubled while
    /// linearisations do not pay).
    linear_wait: f64,
    /// Steps taken by the exponential step so far.
    exponential_steps: u64,
    /// Exponential steps when the current linearisation was taken.
    linear_since: u64,
    /// Steps in a row through which the plant moved linearly.
    linear_run: u64,
    /// What the model's long steps ask of it, where it takes them ([`crate::run::long_step`]).
    long: Option<long_step::Limits>,
    /// Long steps taken so far ([`crate::run::long_step`]).
    long_steps: u64,
    /// No long step starts before this time [s]: the end of the last one undone, whose span
    /// held what stopped it (a station landing, a slider stopping), and a long step from inside
    /// it meets the same.
    long_after: f64,
    /// The state at the output instant inside a long step (its `y` written in place, not built
    /// and copied anew by each long step).
    mid: State,
    /// The evaluation at the output instant inside a long step.
    inside: Probe,
}

impl Simulation {
    /// Starts at the model's static equilibrium.
    pub fn new(model: Model) -> Simulation {
        let mut state = model.initial_state();
        state.samples = 1; // the command of t = 0 is part of the initial state
        let memory = model.controller.memory();
        let long = long_step::Limits::of(&model).filter(|_| model.long_steps);
        Simulation {
            model,
            state,
            scratch: Scratch::default(),
            outputs_done: 0,
            memory,
            rest_steps: 0,
            level: [f64::INFINITY, f64::NEG_INFINITY],
            level_retry: f64::NEG_INFINITY,
            linear: None,
            linear_retry: f64::NEG_INFINITY,
            linear_wait: RELINEARISE_AFTER,
            exponential_steps: 0,
            linear_since: 0,
            linear_run: 0,
            long,
            long_steps: 0,
            long_after: f64::NEG_INFINITY,
            mid: state,
            inside: Probe::default(),
        }
    }

    /// Whether the plant's input is level over `[t0, t1]` [s], looking [`LEVEL_LOOKAHEAD`] ahead
    /// where that may spare the next steps their checks.
    fn input_level(&mut self, t0: f64, t1: f64) -> bool {
        if self.level[0] <= t0 && t1 <= self.level[1] {
            return true;
        }
        let (model, plant) = (&self.model, &self.model.plant);
        if t0 >= self.level_retry {
            let ahead = t0 + LEVEL_LOOKAHEAD.max(t1 - t0);
            if plant.input_level(model, t0, ahead) {
                self.level = [t0, ahead];
                return true;
            }
            self.level_retry = t0 + LEVEL_LOOKAHEAD;
        }
        plant.input_level(model, t0, t1)
    }

    /// Whether the step from the state to `target` [s] may be exponential: the model allows it,
    /// the plant moves linearly and its input is level over the step, and a linearisation serves.
    /// A new one is taken here when none does, if the plant has moved linearly for
    /// [`SETTLED_STEPS`] steps in a row with its sliders within [`SETTLED_MARGIN`] of their
    /// limits, the wait since the last one ([`RELINEARISE_AFTER`]) has passed, the step is a
    /// full one (`full_step` [s], the driver's step) that resolves the fastest oscillation as the
    /// automatic step does ([`MAX_OMEGA_DT`]: a slider's swing past its limit then shows at a
    /// step's end), and the run has twice [`LINEARISATION_PAYS`] steps left.
    fn exponential_serves(&mut self, target: f64, full_step: f64) -> bool {
        let (model, t) = (&self.model, self.state.t);
        let h = target - t;
        let (state, probe) = (&self.state, &self.scratch.probe);
        if !(model.exponential
            && model.plant.moves_linearly(model, state, probe)
            && self.input_level(t, target))
        {
            self.linear_run = 0;
            return false;
        }
        self.linear_run += 1;
        let (model, state, probe) = (&self.model, &self.state, &self.scratch.probe);
        if let Some(lin) = &self.linear {
            if lin.serves(model, state, h) {
                return true;
            }
        }
        if t < self.linear_retry
            || self.linear_run < SETTLED_STEPS
            || h < full_step * (1.0 - 1e-6)
            || model.scenario.sim.duration - t < 2.0 * LINEARISATION_PAYS as f64 * h
            || h * model.fastest_rates().0 > MAX_OMEGA_DT
            // the plant moves linearly (above): its sliders must also have settled
            || !model.dampers_hold(&state.y, &probe.damper, SETTLED_MARGIN)
        {
            return false;
        }
        if self.linear.is_some() {
            // the last one paid for itself, or the next waits longer
            let served = self.exponential_steps - self.linear_since;
            self.linear_wait = if served >= LINEARISATION_PAYS {
                RELINEARISE_AFTER
            } else {
                (2.0 * self.linear_wait).min(LONGEST_WAIT)
            };
        }
        self.linear_retry = t + self.linear_wait;
        self.linear_since = self.exponential_steps;
        self.linear = Linearisation::at(model, state, h);
        self.linear.is_some()
    }

    /// Steps taken by the exponential step so far ([`crate::run::exponential`]).
    pub fn exponential_steps(&self) -> u64 {
        self.exponential_steps
    }

    /// Long steps taken so far ([`crate::run::long_step`]).
    pub fn long_steps(&self) -> u64 {
        self.long_steps
    }

    /// Takes one RK4 step to `end` [s] when both dampers' sliders slip through it and the
    /// wheels stay calm ([`crate::run::long_step`]), sampling the output instant `inside` [s] on
    /// the way from the step's interpolant; returns false, with the state and its first stage as
    /// they were, where a slider would stop slipping or a wheel ring.
    fn long_step(
        &mut self,
        end: f64,
        inside: Option<f64>,
        on_sample: &mut dyn FnMut(&Sample),
    ) -> SimResult<bool> {
        let (model, t, h) = (&self.model, self.state.t, end - self.state.t);
        let Some(limits) = &self.long else {
            return Ok(false);
        };
        let slipping = long_step::slipping(model, &self.state.y, &self.scratch.probe, h);
        let Some(signs) = slipping.filter(|_| limits.wheels_calm(model, self.scratch.rates()))
        else {
            return Ok(false);
        };
        let (start, k0) = (self.state, *self.scratch.rates());
        rk4_finish(model, &mut self.state, h, &mut self.scratch);
        self.state.t = end;
        first_stage(model, &self.state, &mut self.scratch);
        let probe = &self.scratch.probe;
        let mut slips = long_step::slipping(model, &self.state.y, probe, 0.0) == Some(signs)
            && limits.wheels_calm(model, self.scratch.rates());
        let between = slips && inside.is_some();
        if let (true, Some(ti)) = (between, inside) {
            let ends = ((&start.y, &k0), (&self.state.y, self.scratch.rates()));
            let mid = &mut self.mid;
            (mid.t, mid.command, mid.samples) = (ti, start.command, start.samples);
            let n = model.layout.len;
            long_step::interpolate(&mut mid.y, n, h, (ti - t) / h, ends.0, ends.1);
            for (k, &o) in model.layout.damper.iter().enumerate() {
                model.dampers[k].project(&probe.damper[k], &mut mid.y[o..o + DAMPER_SLOTS]);
            }
            self.inside = *probe;
            // the later stages' buffer is free until the next step
            let rates = self.scratch.stage_buffer();
            rhs(model, ti, &mid.y, mid.command, rates, &mut self.inside);
            slips = long_step::slipping(model, &mid.y, &self.inside, 0.0) == Some(signs);
        }
        if !slips {
            self.long_after = end;
            self.state = start;
            first_stage(&self.model, &self.state, &mut self.scratch);
            return Ok(false);
        }
        check_state(model, &self.state)?;
        if between {
            on_sample(&Sample::from_probe(model, &self.mid, &self.inside));
            self.outputs_done += 1;
        }
        self.long_steps += 1;
        Ok(true)
    }

    /// Makes the next output sample the first at or after `t` [s] (after the state was set by hand).
    pub fn skip_outputs_before(&mut self, t: f64) {
        self.outputs_done = (t / self.model.output_period - 1e-9).ceil().max(0.0) as u64;
        self.state.samples = (t / self.model.controller.period - 1e-9).ceil().max(0.0) as u64;
    }

    /// Simulated time [s].
    pub fn time(&self) -> f64 {
        self.state.t
    }

    /// Steps through which the state held at rest so far
    /// ([`crate::run::integrator::REST_LEVEL`]).
    pub fn rest_steps(&self) -> u64 {
        self.rest_steps
    }

    /// Output sample of the current state.
    pub fn sample(&self) -> Sample {
        Sample::of(&self.model, &self.state)
    }

    /// Advances to `t_end` [s], calling `on_sample` at every output instant `k / output_rate`
    /// reached on the way (including t = 0 on the first call).
    pub fn advance(&mut self, t_end: f64, on_sample: &mut dyn FnMut(&Sample)) -> SimResult<()> {
        let t_out = self.model.output_period;
        let t_ctrl = self.model.controller.period;
        let eps = 1e-9 * t_out.min(t_ctrl).min(self.model.dt);
        // the state may have been set by hand since the last call: the first step evaluates it
        let mut last = StepKind::Rk4;
        loop {
            let t = self.state.t;
            self.evaluate_start(last);
            let next_out = self.emit_outputs(t, eps, on_sample);
            if t >= t_end - eps {
                return Ok(());
            }
            let (next_ctrl, commanded) = self.sample_controller(t, eps);
            // the next event, or a full step; an event a hair beyond a full step is taken at once
            let event = next_out.min(next_ctrl).min(t_end);
            let dt = crate::run::step_limit::step_limit(&self.model, &self.scratch.probe);
            let target = if event <= t + dt * (1.0 + 1e-6) {
                event
            } else {
                t + dt
            };
            let step = Step {
                t,
                target,
                dt,
                next_ctrl,
                t_end,
                eps,
            };
            // a state held through the last step has the rates it had then, unless a new command
            // changed them
            let held = last == StepKind::Rest && !commanded;
            let kind = self.choose_step(held, &step);
            last = self.take_step(kind, &step, on_sample)?;
        }
    }

    /// Evaluates the state at the step's start, after a step of kind `last`: one evaluation
    /// serves the outputs, the sensors and RK4's first stage.
    #[inline]
    fn evaluate_start(&mut self, last: StepKind) {
        let model = &self.model;
        match last {
            // held at rest on level road: the last evaluation stands, but for where it is
            StepKind::Rest => {
                let t = self.state.t;
                model
                    .plant
                    .probe_moved_to(model, t, &mut self.scratch.probe);
            }
            // a long step has evaluated the state's first stage already
            StepKind::Long { .. } => {}
            StepKind::Exponential | StepKind::Rk4 => {
                first_stage(model, &self.state, &mut self.scratch);
            }
        }
    }

    /// Hands `on_sample` the output samples due at the state's time `t` [s] (within `eps` [s]);
    /// returns the instant of the next one [s].
    #[inline]
    fn emit_outputs(&mut self, t: f64, eps: f64, on_sample: &mut dyn FnMut(&Sample)) -> f64 {
        let (model, t_out) = (&self.model, self.model.output_period);
        let mut next_out = self.outputs_done as f64 * t_out;
        while next_out <= t + eps {
            on_sample(&Sample::from_probe(model, &self.state, &self.scratch.probe));
            self.outputs_done += 1;
            next_out = self.outputs_done as f64 * t_out;
        }
        next_out
    }

    /// Takes the controller samples due at the state's time `t` [s] (within `eps` [s]),
    /// evaluating the state anew where a command changed; returns the instant of the next sample
    /// [s] (infinite for a law whose samples change nothing) and whether a command changed.
    #[inline]
    fn sample_controller(&mut self, t: f64, eps: f64) -> (f64, bool) {
        let (model, t_ctrl) = (&self.model, self.model.controller.period);
        let mut commanded = false;
        let mut next_ctrl = self.state.samples as f64 * t_ctrl;
        if model.controller.holds(self.state.command) {
            // its samples change nothing: they cut no steps, and the count moves on with t
            // (t >= 0: the conversion's truncation is the floor, without a call for it)
            self.state.samples = self.state.samples.max(((t + eps) / t_ctrl) as u64 + 1);
            next_ctrl = f64::INFINITY;
        }
        while next_ctrl <= t + eps {
            let ctrl = &model.controller;
            let measured = if ctrl.needs_sensors() {
                let truth =
                    sensors_of(&Sample::from_probe(model, &self.state, &self.scratch.probe));
                ctrl.measure(&truth, &mut self.memory)
            } else {
                Sensors {
                    t,
                    ..Sensors::default()
                }
            };
            let command = ctrl.command(&model.dampers, &measured, || {
                model.plant.damper_views(model, &measured)
            });
            if command != self.state.command {
                self.state.command = command;
                first_stage(model, &self.state, &mut self.scratch);
                commanded = true;
            }
            self.state.samples += 1;
            next_ctrl = self.state.samples as f64 * t_ctrl;
        }
        (next_ctrl, commanded)
    }

    /// The kind of the next step: a rest where the state is at rest (or `held` through the last
    /// step with its rates standing) on level road, the exponential step where a linearisation
    /// serves, else a long step or RK4 ([`Simulation::long_or_rk4`]).
    #[inline]
    fn choose_step(&mut self, held: bool, step: &Step) -> StepKind {
        let model = &self.model;
        if model.hold_rest
            && (held || self.scratch.at_rest(model.layout.len))
            && self.input_level(step.t, step.target)
        {
            StepKind::Rest
        } else if self.exponential_serves(step.target, step.dt) {
            StepKind::Exponential
        } else {
            self.long_or_rk4(step)
        }
    }

    /// A long step where both sliders may slip through a full step and the one after (the model
    /// takes long steps, none was undone in the span, the law's samples cut no step and the step
    /// is a full one), else RK4.
    #[inline]
    fn long_or_rk4(&self, step: &Step) -> StepKind {
        if self.long.is_some()
            && step.t + step.eps >= self.long_after
            && step.next_ctrl == f64::INFINITY
            && step.target >= step.t + step.dt * (1.0 - 1e-6)
        {
            let (t_out, done) = (self.model.output_period, self.outputs_done);
            if let Some((end, inside)) = long_step::span(step.t, step.dt, done, t_out, step.t_end) {
                return StepKind::Long { end, inside };
            }
        }
        StepKind::Rk4
    }

    /// Takes a step of `kind`, or of the kind it falls back to where it cannot (an exponential
    /// step through which a slider would leave its hold, a long step through which a slider
    /// would stop slipping), and checks the state it reaches; returns the kind taken.
    #[inline]
    fn take_step(
        &mut self,
        mut kind: StepKind,
        step: &Step,
        on_sample: &mut dyn FnMut(&Sample),
    ) -> SimResult<StepKind> {
        let h = step.target - step.t;
        loop {
            match kind {
                StepKind::Rest => {
                    // at rest on level road the state holds (integrator::REST_LEVEL), checked
                    // already
                    self.rest_steps += 1;
                    self.state.t = step.target;
                    return Ok(kind);
                }
                StepKind::Exponential => {
                    let taken = self.linear.as_ref().is_some_and(|lin| {
                        exponential_finish(&self.model, &mut self.state, h, lin, &self.scratch)
                    });
                    if !taken {
                        kind = self.long_or_rk4(step);
                        continue;
                    }
                    self.exponential_steps += 1;
                }
                StepKind::Long { end, inside } => {
                    if self.long_step(end, inside, on_sample)? {
                        return Ok(kind);
                    }
                    kind = StepKind::Rk4;
                    continue;
                }
                StepKind::Rk4 => rk4_finish(&self.model, &mut self.state, h, &mut self.scratch),
            }
            self.state.t = step.target;
            check_state(&self.model, &self.state)?;
            return Ok(kind);
        }
    }
}

/// The true values the sensors see, from an output sample.
pub fn sensors_of(s: &Sample) -> Sensors {
    Sensors {
        t: s.t,
        q: s.q,
        dq: s.dq,
        pitch_rate: s.pitch_rate,
        acc_c: s.acc_c,
        damper_force: s.r,
    }
}

/// Fails with [`SimError::Diverged`] when the state is not finite, with
/// [`SimError::ArmOutOfRange`] when a joint left its range (or `Diverged`, if at the rate of an
/// integration blowing up), and with [`SimError::TippedOver`] when the hull pitched past
/// [`MAX_PITCH`] (or `Diverged`, likewise).
fn check_state(model: &Model, state: &State) -> SimResult<()> {
    let lay = &model.layout;
    // every step passes here: one pass without early exits, the reasons only on failure
    let finite = !state.y[..lay.len]
        .iter()
        .fold(false, |bad, v| bad | !v.is_finite());
    let upright = !(model.motion.is_none()
        && model.plant.has_arm()
        && state.y[lay.hull + 1].abs() > MAX_PITCH);
    let joints = state.y[lay.arm].abs() <= MAX_JOINT_DEVIATION
        && state.y[lay.arm + 1].abs() <= MAX_JOINT_DEVIATION;
    if finite && upright && joints {
        Ok(())
    } else {
        Err(state_error(model, state, finite, upright))
    }
}

/// Why [`check_state`] refused `state`: not `finite`, not `upright`, or else a joint out of range.
#[cold]
#[inline(never)]
fn state_error(model: &Model, state: &State, finite: bool, upright: bool) -> SimError {
    let lay = &model.layout;
    if !finite {
        let i = state.y[..lay.len]
            .iter()
            .position(|v| !v.is_finite())
            .unwrap_or(0);
        return SimError::Diverged {
            t: state.t,
            quantity: format!("{} is not finite", lay.name(i)),
        };
    }
    if !upright {
        let (pitch, rate) = (state.y[lay.hull + 1], state.y[lay.hull_rate + 1]);
        return if rate.abs() <= MAX_TIPPING_RATE {
            SimError::TippedOver {
                t: state.t,
                pitch,
                limit: MAX_PITCH,
            }
        } else {
            SimError::Diverged {
                t: state.t,
                quantity: format!("theta beyond {MAX_PITCH} rad at {:.0} rad/s", rate.abs()),
            }
        };
    }
    // the first joint beyond its range
    let k = usize::from(state.y[lay.arm].abs() <= MAX_JOINT_DEVIATION);
    let rate = state.y[lay.arm + 2 + k];
    if rate.abs() * model.dt <= MAX_SWING_PER_STEP {
        SimError::ArmOutOfRange {
            t: state.t,
            joint: k + 1,
            deviation: state.y[lay.arm + k],
            limit: MAX_JOINT_DEVIATION,
            keys: if k == 0 {
                [key::ARM_C1, key::ARM_B1]
            } else {
                [key::ARM_C2, key::ARM_B2]
            },
        }
    } else {
        SimError::Diverged {
            t: state.t,
            quantity: format!(
                "q{} beyond {MAX_JOINT_DEVIATION} rad at {:.0} rad/s",
                k + 1,
                rate.abs()
            ),
        }
    }
}

/// The result of a whole run.
#[derive(Clone, Debug)]
pub struct RunResult {
    /// Output samples (empty when not kept).
    pub samples: Vec<Sample>,
    /// Metrics.
    pub summary: Summary,
}

/// Runs a model for its scenario's duration. `keep` keeps the samples (at most
/// [`budget::MAX_KEPT_SAMPLES`]); `progress` gets the fraction done now and then.
pub fn run(model: Model, keep: bool, progress: &mut dyn FnMut(f64)) -> SimResult<RunResult> {
    let mut samples = Vec::new();
    if keep {
        let sim = &model.scenario.sim;
        let n = sim.duration * sim.output_rate + 1.0;
        budget::within(
            key::SIM_OUTPUT_RATE,
            sim.output_rate,
            "output samples kept in memory",
            n,
            budget::MAX_KEPT_SAMPLES,
            "lower it, shorten the run, or stream the samples to a file (mrarm simulate --out)",
        )?;
        samples.reserve(n as usize);
    }
    let summary = run_streaming(
        model,
        &mut |s| {
            if keep {
                samples.push(*s);
            }
        },
        progress,
    )?;
    Ok(RunResult { samples, summary })
}

/// Runs a model for its scenario's duration, handing every output sample to `on_sample` as it
/// is made (nothing is kept); returns the metrics.
pub fn run_streaming(
    model: Model,
    on_sample: &mut dyn FnMut(&Sample),
    progress: &mut dyn FnMut(f64),
) -> SimResult<Summary> {
    let duration = model.scenario.sim.duration;
    let mut metrics = Metrics::new(&model);
    let mut sim = Simulation::new(model);
    let chunks = 50;
    for c in 1..=chunks {
        let t_end = duration * c as f64 / chunks as f64;
        sim.advance(t_end, &mut |s| {
            metrics.add(s);
            on_sample(s);
        })?;
        progress(c as f64 / chunks as f64);
    }
    Ok(metrics.summary())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numerics::math::Libm;
    use crate::presets;
    use crate::Scenario;

    /// A long step tried from each output instant of a run that takes none: where one is
    /// taken, it lands near the two steps it replaces and samples the instant between them near
    /// the first step's end; where a slider would stop slipping, the simulation is left exactly
    /// as it was.
    #[test]
    fn a_long_step_lands_near_two_steps_or_leaves_the_simulation_as_it_was() {
        // a slider without current slips and stops often: long steps tried there are undone
        let overrides = ["control.current1=0".to_string(), "sim.duration=4.6".into()];
        let text = presets::find("default").unwrap().text;
        let s = Scenario::from_toml_with_overrides(text, "default", &overrides).unwrap();
        let mut sim = Simulation::new(Model::build(&s, &presets::read_data).unwrap());
        let limits = sim.long.take().expect("the default robot takes long steps");
        let t_out = sim.model.output_period;
        let (mut taken, mut undone, mut rolled_back) = (0, 0, 0);
        // the largest differences in |dC| [m], the joints [rad], F_z [N], R1 and R2 [N]
        let mut worst = [0.0f64; 4];
        for k in 1160..2300 {
            sim.advance(k as f64 * t_out, &mut |_| {}).unwrap();
            let (model, probe) = (&sim.model, &sim.scratch.probe);
            if long_step::slipping(model, &sim.state.y, probe, 2.0 * t_out).is_none() {
                continue;
            }
            let mut tried = sim.clone();
            tried.long = Some(limits.clone());
            let mut between = Vec::new();
            let end = (k + 2) as f64 * t_out;
            let inside = Some((k + 1) as f64 * t_out);
            if tried
                .long_step(end, inside, &mut |s| between.push(*s))
                .unwrap()
            {
                taken += 1;
                let mut two = sim.clone();
                let mut plain = Vec::new();
                two.advance(end, &mut |s| plain.push(*s)).unwrap();
                assert_eq!(tried.state.t.to_bits(), two.state.t.to_bits());
                assert_eq!(between[0].t.to_bits(), plain[0].t.to_bits());
                for (x, y) in [(between[0], plain[0]), (tried.sample(), two.sample())] {
                    let off =
                        |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).abs().max((a[1] - b[1]).abs());
                    worst[0] = worst[0].max((x.d_c[0] - y.d_c[0]).lhypot(x.d_c[1] - y.d_c[1]));
                    worst[1] = worst[1].max(off(x.q, y.q));
                    worst[2] = worst[2].max((x.f_z - y.f_z).abs());
                    worst[3] = worst[3].max(off(x.r, y.r));
                }
            } else {
                undone += 1;
                assert!(between.is_empty());
                // one tried and undone puts off the next to its end, where what undid it lies;
                // one refused at its start (no RK4 step taken) puts off nothing
                if tried.long_after == end {
                    rolled_back += 1;
                } else {
                    assert_eq!(tried.long_after, f64::NEG_INFINITY);
                }
                assert_eq!(tried.state, sim.state);
                assert_eq!(tried.scratch.rates(), sim.scratch.rates());
                assert_eq!(tried.scratch.probe, sim.scratch.probe);
            }
        }
        assert!(
            taken > 50 && undone > 0 && rolled_back > 0,
            "{taken} taken, {undone} not, {rolled_back} of them undone after their step"
        );
        // measured: 0.16 um, 0.17 urad, 0.51 N (of F_z's 2100 N range), 0.09 mN over 690 long
        // steps (without the wheels' check: 0.55 um, 9.7 N, at a station's landing)
        let bounds = [5e-7, 5e-7, 1.0, 5e-4];
        assert!(worst.iter().zip(bounds).all(|(w, b)| *w < b), "{worst:?}");
    }
}
