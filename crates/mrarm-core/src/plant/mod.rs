//! The plants: what is simulated, as one enum with a variant per model (docs/contributing.md §11). Each
//! plant owns its state layout, right-hand side, output sample and columns, what its controller
//! senses of each damper, its fastest linear rates and its static contact loads; the pipelines
//! (integrator, run, outputs) and the analyses ask the plant and never branch on the model.

pub mod coupled;
pub mod model;
mod probe;
pub mod quarter_car;
pub mod robot;
mod sample;

pub use probe::{Probe, RoadMemo};
pub use sample::{Column, Sample};

use crate::column_names as col;
use crate::damper::{Damper, DamperModel};
use crate::parts::control::Sensors;
use crate::parts::oscillator::QuarterCarModel;
use crate::plant::model::Model;
use crate::scenario::registry::key;
use crate::scenario::{ModelKind, Scenario};
use crate::state::{Layout, State, MAX_STATES};
use mrarm_control::laws::DamperView;
use nalgebra::Complex;

/// What is simulated.
#[derive(Clone, Debug, PartialEq)]
pub enum Plant {
    /// The tracked robot with its two-link arm (docs/model.md §3-§5); its parts are the
    /// model's chassis, motion, arm and mounts.
    Robot,
    /// The two-mass oscillator of paper Fig. 3 (docs/model.md §8) with damper 1 as its
    /// suspension damper.
    QuarterCar(QuarterCarModel),
}

/// World x of the front contact at t = 0 [m]: the front road-wheel station of the robot, the
/// wheel of the two-mass oscillator (at x = 0).
pub fn front_contact_x(s: &Scenario) -> f64 {
    match s.model {
        ModelKind::Robot => s.chassis.wheel_x.iter().cloned().fold(f64::MIN, f64::max),
        ModelKind::QuarterCar => 0.0,
    }
}

/// Forward speed over the road [m/s].
pub fn speed(s: &Scenario) -> f64 {
    match s.model {
        ModelKind::Robot => s.chassis.speed,
        ModelKind::QuarterCar => s.quarter_car.speed,
    }
}

/// The key of that speed.
pub fn speed_key(s: &Scenario) -> &'static str {
    match s.model {
        ModelKind::Robot => key::CHASSIS_SPEED,
        ModelKind::QuarterCar => key::QUARTER_CAR_SPEED,
    }
}

/// The pad over which a station averages the road [m] and its key (0: a rigid wheel; the
/// two-mass oscillator's wheel is one).
pub fn contact_pad(s: &Scenario) -> (f64, &'static str) {
    match s.model {
        ModelKind::Robot => (s.chassis.track_pad_length, key::CHASSIS_TRACK_PAD_LENGTH),
        ModelKind::QuarterCar => (0.0, key::QUARTER_CAR_WHEEL_RADIUS),
    }
}

/// The road a run needs: the wheel radius whose envelope it follows [m] and its key, and the
/// world x range its contacts cover over the run [m].
pub fn road_span(s: &Scenario) -> ((f64, &'static str), f64, f64) {
    let travel = speed(s) * s.sim.duration;
    match s.model {
        ModelKind::Robot => {
            let c = &s.chassis;
            let lo = c.wheel_x.iter().cloned().fold(f64::MAX, f64::min) - 1.0;
            let hi = c.wheel_x.iter().cloned().fold(f64::MIN, f64::max) + travel + 1.0;
            ((c.wheel_radius, key::CHASSIS_WHEEL_RADIUS), lo, hi)
        }
        ModelKind::QuarterCar => (
            (s.quarter_car.wheel_radius, key::QUARTER_CAR_WHEEL_RADIUS),
            -1.0,
            travel + 1.0,
        ),
    }
}

/// The table of damper `k` in the scenario (for messages that name its keys).
pub fn damper_table(s: &Scenario, k: usize) -> &'static str {
    use crate::scenario::registry::DAMPER_TABLES;
    match s.model {
        ModelKind::Robot => DAMPER_TABLES[k.min(1)],
        ModelKind::QuarterCar => DAMPER_TABLES[2],
    }
}

impl Plant {
    /// The plant a scenario asks for.
    pub fn of(s: &Scenario) -> Plant {
        match s.model {
            ModelKind::Robot => Plant::Robot,
            ModelKind::QuarterCar => {
                Plant::QuarterCar(QuarterCarModel::from_config(&s.quarter_car))
            }
        }
    }

    /// The model kind the plant simulates.
    pub fn kind(&self) -> ModelKind {
        match self {
            Plant::Robot => ModelKind::Robot,
            Plant::QuarterCar(_) => ModelKind::QuarterCar,
        }
    }

    /// Whether the plant integrates the tracked chassis on its road wheels: the robot, unless a
    /// measured base motion is `prescribed` in its place ([`ModelKind::has_chassis`]).
    pub fn simulates_chassis(&self, prescribed: bool) -> bool {
        self.kind().has_chassis() && !prescribed
    }

    /// The two dampers: the arm's at A and B, or the oscillator's suspension damper and none.
    pub fn dampers(&self, s: &Scenario) -> [Damper; 2] {
        match self {
            Plant::Robot => [s.damper1.damper.clone(), s.damper2.damper.clone()],
            Plant::QuarterCar(_) => [
                s.quarter_car.damper.damper.clone(),
                Damper::of(DamperModel::None),
            ],
        }
    }

    /// The state layout: the robot integrates its road-wheel stations unless the base motion is
    /// prescribed; the two-mass oscillator has `z_s, z_u` and their rates, then its damper.
    pub fn layout(&self, stations: usize, prescribed: bool) -> Layout {
        Layout::new(if self.simulates_chassis(prescribed) {
            stations
        } else {
            0
        })
    }

    /// State rates `dy` and the probe at time `t` (see [`crate::plant::rhs`]); with
    /// `OUTPUTS` false a plant may leave out of the probe what only the outputs read.
    pub fn rhs<const OUTPUTS: bool>(
        &self,
        model: &Model,
        t: f64,
        y: &[f64; MAX_STATES],
        cmd: [f64; 2],
        dy: &mut [f64; MAX_STATES],
        p: &mut Probe,
    ) {
        match self {
            Plant::Robot => robot::rhs::<OUTPUTS>(model, t, y, cmd, dy, p),
            Plant::QuarterCar(qc) => quarter_car::rhs(model, qc, t, y, cmd, dy, p),
        }
    }

    /// Whether the plant's input is the same at every instant of `[t0, t1]` [s]: each contact
    /// on exactly level road throughout
    /// ([`crate::road::track_pad::TrackPad::level_between`]); never with a prescribed
    /// base motion.
    pub fn input_level(&self, model: &Model, t0: f64, t1: f64) -> bool {
        let level = |x0: f64, speed: f64| {
            model
                .track
                .level_between(&model.road, x0 + speed * t0, x0 + speed * t1)
        };
        match self {
            Plant::Robot => {
                let speed = model.chassis.speed;
                model.motion.is_none() && model.chassis.stations().iter().all(|&a| level(a, speed))
            }
            Plant::QuarterCar(qc) => level(0.0, qc.speed),
        }
    }

    /// Whether the plant moves linearly near `state`, evaluated in `p`, as the exponential step
    /// needs ([`crate::run::exponential`]): the robot without a prescribed motion, each contact
    /// carrying at least [`robot::CONTACT_MARGIN`] of its static load and each damper holding
    /// within [`crate::damper::HOLD_MARGIN`] of its limit ([`Damper::holds_linearly`]).
    /// The input's levelness is the driver's to check ([`Plant::input_level`]). The two-mass
    /// oscillator does not take the step.
    pub fn moves_linearly(&self, model: &Model, state: &State, p: &Probe) -> bool {
        match self {
            Plant::Robot => robot::moves_linearly(model, state, p),
            Plant::QuarterCar(_) => false,
        }
    }

    /// Moves the evaluation `p` of a state held at rest on level road ([`Plant::input_level`])
    /// to time `t` [s]: what a fresh evaluation there gives, since only where the plant is along
    /// the road has changed (the rates and every force are the same).
    pub fn probe_moved_to(&self, model: &Model, t: f64, p: &mut Probe) {
        match self {
            Plant::Robot => robot::probe_moved_to(model, t, p),
            Plant::QuarterCar(qc) => quarter_car::probe_moved_to(qc, t, p),
        }
    }

    /// Fastest oscillation [rad/s] and decay [1/s] of the plant's own linear parts (the wheels).
    pub fn fastest_rates(&self, model: &Model) -> (f64, f64) {
        match self {
            Plant::Robot => robot::fastest_rates(model),
            Plant::QuarterCar(qc) => quarter_car::fastest_rates(qc),
        }
    }

    /// The key of the plant's own stiffest part (the wheel hop).
    pub fn stiffness_key(&self) -> &'static str {
        match self {
            Plant::Robot => key::CHASSIS_WHEEL_MASS,
            Plant::QuarterCar(_) => key::QUARTER_CAR_UNSPRUNG_MASS,
        }
    }

    /// What damper `k` acts on: its squared lever [m^2/rad^2 or 1] and the inertia it moves
    /// [kg m^2 or kg], for the automatic step.
    pub fn damper_inertia(&self, model: &Model, k: usize) -> (f64, f64) {
        match self {
            Plant::Robot => robot::damper_inertia(model, k),
            Plant::QuarterCar(qc) => quarter_car::damper_inertia(qc),
        }
    }

    /// Static contact load of each station [N] (the tyre's for the two-mass oscillator).
    pub fn static_loads(&self, model: &Model) -> Vec<f64> {
        match self {
            Plant::Robot => model.chassis.contact_static().to_vec(),
            Plant::QuarterCar(qc) => vec![qc.static_load],
        }
    }

    /// What the controller knows of each damper from the measured sensors.
    pub fn damper_views(&self, model: &Model, m: &Sensors) -> [DamperView; 2] {
        let c = &model.controller.config;
        match self {
            Plant::Robot => robot::damper_views(model, m, c.feedback_kp, c.feedback_kd),
            Plant::QuarterCar(_) => quarter_car::damper_views(m, c.feedback_kp, c.feedback_kd),
        }
    }

    /// The output sample of `state` from an evaluation already made at it.
    pub fn sample(&self, model: &Model, state: &State, p: &Probe) -> Sample {
        match self {
            Plant::Robot => robot::sample(model, state, p),
            Plant::QuarterCar(_) => quarter_car::sample(model, state, p),
        }
    }

    /// The output columns: docs/model.md §12 for the robot, the oscillator's own otherwise.
    pub fn columns(&self, model: &Model) -> Vec<Column> {
        match self {
            Plant::Robot => robot::columns(model.chassis.stations().len()),
            Plant::QuarterCar(_) => quarter_car::columns(),
        }
    }

    /// The mechanical degrees of freedom: name, slot of the position and slot of the rate.
    pub fn dofs(&self, lay: &Layout) -> Vec<(String, usize, usize)> {
        match self {
            Plant::Robot => robot::dofs(lay),
            Plant::QuarterCar(_) => [col::Z_S, col::Z_U]
                .iter()
                .enumerate()
                .map(|(i, n)| (n.to_string(), lay.arm + i, lay.arm + 2 + i))
                .collect(),
        }
    }

    /// How a road height `z_r = e^(j w t)` under the front contact enters the linearised
    /// equations: for each degree of freedom it acts on (by name, see [`Plant::dofs`]), the
    /// acceleration it causes [1/s^2], with the delay of the contacts behind the front one.
    pub fn road_input(&self, model: &Model, w: f64) -> Vec<(String, Complex<f64>)> {
        match self {
            Plant::Robot => robot::road_input(model, w),
            Plant::QuarterCar(q) => vec![(col::Z_U.into(), Complex::new(q.k_t / q.m_u, 0.0))],
        }
    }

    /// Whether the summary reports the body's acceleration (`rms_body_acc`).
    pub fn reports_body_acceleration(&self) -> bool {
        self.kind().reports_body_acceleration()
    }

    /// Whether the plant has the arm (and so dB, dC and their metrics).
    pub fn has_arm(&self) -> bool {
        self.kind().has_arm()
    }

    /// The radius [m] of the wheels whose envelope of the road the plant follows: the robot's
    /// road wheels (`chassis.wheel_radius`), the oscillator's wheel (`quarter_car.wheel_radius`).
    pub fn wheel_radius(&self, model: &Model) -> f64 {
        match self {
            Plant::Robot => model.chassis.wheel_radius,
            Plant::QuarterCar(qc) => qc.wheel_radius,
        }
    }
}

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

/// The unit of the output column `name` of either plant (docs/model.md §12), if one has it.
pub fn column_unit(name: &str) -> Option<&'static str> {
    robot::columns(1)
        .into_iter()
        .chain(quarter_car::columns())
        .find(|c| c.name == name)
        .map(|c| c.unit)
}
