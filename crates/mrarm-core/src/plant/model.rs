//! What is constant during a run: parameters and derived constants, built once from a validated
//! scenario (MuJoCo's `mjModel`).

use crate::budget;
use crate::damper::bingham::Geometry;
use crate::damper::mount::Mount;
use crate::damper::{Damper, DamperKind, DamperOutput, DAMPER_SLOTS};
use crate::error::{SimError, SimResult};
use crate::numerics::math::Libm;
use crate::parts::arm::ArmModel;
use crate::parts::chassis::ChassisModel;
use crate::parts::control::Controller;
use crate::parts::motion::Motion;
use crate::plant::Plant;
use crate::road::track_pad::TrackPad;
use crate::road::Road;
use crate::scenario::registry::{self, key};
use crate::scenario::{Coupling, Scenario};
use crate::state::{Layout, State, MAX_STATES};

/// Default largest time step [s]: one output period at the default 500 Hz (docs/accuracy.md).
pub const DEFAULT_DT: f64 = 2e-3;

/// Largest product of the fastest linear oscillation and the automatic step [-]. RK4 is stable
/// to 2.83; at 0.8 its phase error is about 0.3 % per period and its numerical damping about
/// 1.4 % of the amplitude per period, which is what the default robot's stiffest mode (the elbow
/// damper's pre-yield spring, about 385 rad/s) sees at 2 ms; its peak |dC| then stays within
/// 0.1 % of the reference (docs/accuracy.md).
pub const MAX_OMEGA_DT: f64 = 0.8;

/// Largest product of the fastest linear decay rate and the automatic step [-] (RK4's real-axis
/// stability limit is 2.79).
pub const MAX_LAMBDA_DT: f64 = 1.5;

/// A resolver for files named inside a scenario (relative paths), supplied by the driver: the
/// file system on the command line, embedded assets in the browser.
pub type ReadFile<'a> = &'a dyn Fn(&str) -> SimResult<String>;

/// Everything constant about a simulation.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    /// The scenario the model was built from.
    pub scenario: Scenario,
    /// State layout.
    pub layout: Layout,
    /// The chassis (with prescribed motion only its static loads are used).
    pub chassis: ChassisModel,
    /// Measured base motion that replaces the chassis model, when the scenario names one.
    pub motion: Option<Motion>,
    /// What is simulated: the robot (chassis or motion, arm, mounts) or the two-mass oscillator.
    pub plant: Plant,
    /// The arm.
    pub arm: ArmModel,
    /// Damper mountings at A and at B.
    pub mounts: [Mount; 2],
    /// Dampers at A and at B.
    pub dampers: [Damper; 2],
    /// The quotients of each damper's geometry, computed from `dampers` at the build (a changed
    /// damper needs a new model).
    pub damper_geometry: [Geometry; 2],
    /// The road.
    pub road: Road,
    /// The road as each contact feels it: the wheel's envelope averaged over the track pad.
    pub track: TrackPad,
    /// Coupling between arm and hull.
    pub coupling: Coupling,
    /// Largest integration step [s].
    pub dt: f64,
    /// Whether the step also follows the dampers' local rates (automatic step, `sim.dt` unset).
    pub adaptive: bool,
    /// Whether a state at rest on level road holds through its steps without integrating them
    /// ([`crate::run::integrator::REST_LEVEL`]); on unless switched off by hand, for comparing.
    pub hold_rest: bool,
    /// Whether a step through which the plant moves linearly on level road takes the exponential
    /// step ([`crate::run::exponential`]) instead of RK4; on unless switched off by hand, for
    /// comparing.
    pub exponential: bool,
    /// Whether a step through which both dampers' sliders slip may span two steps where the
    /// model allows it (`sim::long_step`, which decides where); on unless switched off by hand,
    /// for comparing.
    pub long_steps: bool,
    /// Output sample period [s].
    pub output_period: f64,
    /// The controller.
    pub controller: Controller,
    /// Static world height of the hull's CG [m].
    pub cg_height: f64,
}

impl Model {
    /// Builds the model of a validated scenario; `read` resolves the files it names.
    pub fn build(s: &Scenario, read: ReadFile) -> SimResult<Model> {
        let plant = Plant::of(s);
        let dampers = plant.dampers(s);
        let mounts = [
            Mount::from_config(&s.damper1.mount),
            Mount::from_config(&s.damper2.mount),
        ];
        // the drives also hold the dampers' forces at rest (Bouc-Wen accumulator, Maxwell preload)
        let static_torque = [
            -dampers[0].rest_force() * mounts[0].at(0.0).lever,
            -dampers[1].rest_force() * mounts[1].at(0.0).lever,
        ];
        let arm = ArmModel::from_config(&s.arm, static_torque);
        let c = &s.chassis;
        let chassis = ChassisModel::from_config(c, &arm)?;
        let motion = match &c.motion {
            Some(path) => Some(Motion::parse(&read(path)?, path, s.sim.duration)?),
            None => None,
        };
        let layout = plant.layout(c.wheel_x.len(), motion.is_some());
        let (wheel, lo, hi) = crate::plant::road_span(s);
        let road = Road::build(&s.terrain, wheel, lo, hi, read)?;
        let track = TrackPad::build(&road, wheel.0, crate::plant::contact_pad(s), lo, hi)?;
        let mut model = Model {
            scenario: s.clone(),
            layout,
            chassis,
            motion,
            plant,
            arm,
            mounts,
            damper_geometry: [dampers[0].geometry(), dampers[1].geometry()],
            dampers,
            road,
            track,
            coupling: s.sim.coupling_for(c.motion.is_some()),
            dt: DEFAULT_DT,
            adaptive: s.sim.dt.is_none(),
            hold_rest: true,
            exponential: true,
            long_steps: true,
            output_period: 1.0 / s.sim.output_rate,
            controller: Controller::from_config(&s.control),
            cg_height: c.cg_height,
        };
        model.dt = match s.sim.dt {
            Some(dt) => {
                model.check_dt(dt)?;
                dt
            }
            None => {
                let dt = model.auto_dt();
                if dt < budget::MIN_DT {
                    let stiff = model.stiffest_key();
                    return Err(SimError::invalid(
                        &stiff,
                        registry::find(&stiff)
                            .and_then(|p| p.get(s))
                            .map_or_else(|| "this value".to_string(), |v| v.to_string()),
                        format!(
                            "a model whose automatic step stays at least {:.0e} s: this part needs \
                             {dt:.1e} s (too stiff); make it softer",
                            budget::MIN_DT
                        ),
                    ));
                }
                dt
            }
        };
        budget::within(
            key::SIM_DURATION,
            s.sim.duration,
            "integration steps",
            s.sim.duration / model.dt,
            budget::MAX_STEPS,
            &format!("the step is {:.1e} s: shorten the run", model.dt),
        )?;
        Ok(model)
    }

    /// Whether both dampers hold linearly in the state `y`, evaluated in `out`, with their
    /// deflections within `margin` of their limits ([`Damper::holds_linearly`]): what the
    /// exponential step needs of them at a step's start and end ([`crate::run::exponential`]).
    pub fn dampers_hold(
        &self,
        y: &[f64; MAX_STATES],
        out: &[DamperOutput; 2],
        margin: f64,
    ) -> bool {
        (0..2).all(|k| {
            let o = self.layout.damper[k];
            self.dampers[k].holds_linearly(&out[k], &y[o..o + DAMPER_SLOTS], margin)
        })
    }

    /// The fastest oscillation [rad/s] and the fastest decay rate [1/s] of the model's linear
    /// parts (wheels; each damper in its stiffest regime), estimated at the nominal pose.
    pub fn fastest_rates(&self) -> (f64, f64) {
        (0..2).fold(self.plant.fastest_rates(self), |(w, l), k| {
            let (dw, dl) = self.damper_rates(k);
            (w.max(dw), l.max(dl))
        })
    }

    /// The fastest oscillation [rad/s] and decay [1/s] that damper `k` adds.
    fn damper_rates(&self, k: usize) -> (f64, f64) {
        let i_max = self.controller.max_current(k);
        let (lever2, inertia_k) = self.plant.damper_inertia(self, k);
        let d = &self.dampers[k];
        // viscosity may fall by up to this factor as the damper warms
        let hot = 1.0
            / d.thermal
                .viscosity_factor(d.thermal.ambient + 60.0)
                .max(1e-3);
        let (rate, w) = match &d.kind {
            DamperKind::None => (0.0, 0.0),
            DamperKind::BoucWen(bw) => (bw.constant_rate(bw.driver_gain * i_max), 0.0),
            DamperKind::Viscous(c) => (c.damping * hot * lever2 / inertia_k, 0.0),
            DamperKind::Bingham(b) if b.is_elastic_plastic() => {
                // the pre-yield spring on the joint, and the viscous term when it yields
                let eta = b.fluid.viscosity_40 * d.thermal.cold_factor();
                (
                    b.viscous_coefficient(eta) * hot * lever2 / inertia_k,
                    (b.preyield_stiffness * lever2 / inertia_k).sqrt(),
                )
            }
            DamperKind::Bingham(b) => {
                let eta = b.fluid.viscosity_40 * d.thermal.cold_factor();
                let tau = b.fluid.yield_stress(b.field(i_max));
                let plastic = b.yield_force(0.0, eta, tau) + b.seal_friction;
                (
                    (plastic / b.smooth_velocity + b.viscous_coefficient(eta)) * lever2 / inertia_k,
                    0.0,
                )
            }
            DamperKind::RotaryShear(r) => {
                let eta = r.shear_fluid.viscosity_40 * d.thermal.cold_factor();
                let plastic = r.yield_torque(i_max) + r.friction_torque;
                (
                    (plastic / r.smooth_rate + r.viscous_coefficient(eta)) * lever2 / inertia_k,
                    0.0,
                )
            }
            DamperKind::Maxwell(mx) => {
                let eta = mx.inner.fluid.viscosity_40 * d.thermal.cold_factor() / hot;
                let rate = mx.series_stiffness / mx.inner.viscous_coefficient(eta);
                (
                    rate,
                    ((mx.series_stiffness + mx.parallel_stiffness) * lever2 / inertia_k).sqrt(),
                )
            }
        };
        (w, rate)
    }

    /// The key of the stiffest part of the model: the one that sets the automatic step.
    pub fn stiffest_key(&self) -> String {
        let need = |(w, l): (f64, f64)| (w / MAX_OMEGA_DT).max(l / MAX_LAMBDA_DT);
        let mut best = (
            need(self.plant.fastest_rates(self)),
            self.plant.stiffness_key().to_string(),
        );
        for k in 0..2 {
            let n = need(self.damper_rates(k));
            if n > best.0 {
                let key = match &self.dampers[k].kind {
                    DamperKind::Bingham(b) if b.is_elastic_plastic() => "preyield_stiffness",
                    DamperKind::Bingham(_) => "smooth_velocity",
                    DamperKind::RotaryShear(_) => "shear_smooth_rate",
                    DamperKind::Maxwell(_) => "series_stiffness",
                    DamperKind::Viscous(_) => "damping",
                    _ => "model",
                };
                let table = crate::plant::damper_table(&self.scenario, k);
                best = (n, format!("{table}.{key}"));
            }
        }
        best.1
    }

    /// The automatic step: [`DEFAULT_DT`], reduced so that RK4 stays well inside its stability
    /// region ([`MAX_LAMBDA_DT`] for the fastest decay, [`MAX_OMEGA_DT`] for the fastest
    /// oscillation); rounded down to 1, 2 or 5 times a power of ten so that steps stay aligned with
    /// output and controller samples. A Bouc-Wen damper's motion-dependent rate shortens single
    /// steps further during the run (see [`crate::run::step_limit`]).
    pub fn auto_dt(&self) -> f64 {
        let (omega, lambda) = self.fastest_rates();
        let dt = DEFAULT_DT
            .min(MAX_OMEGA_DT / omega.max(1e-12))
            .min(MAX_LAMBDA_DT / lambda.max(1e-12));
        let unit = 10f64.lpowf(dt.llog10().floor());
        let mantissa = [5.0, 2.0, 1.0]
            .into_iter()
            .find(|m| m * unit <= dt * (1.0 + 1e-12))
            .unwrap_or(1.0);
        mantissa * unit
    }

    /// Refuses an explicit step beyond RK4's stability limit (`omega dt < 2.8`, `lambda dt < 2.7`).
    fn check_dt(&self, dt: f64) -> SimResult<()> {
        let (omega, lambda) = self.fastest_rates();
        let limit = (2.5 / omega.max(1e-12)).min(2.5 / lambda.max(1e-12));
        if dt > limit {
            return Err(SimError::invalid(
                key::SIM_DT,
                dt,
                format!(
                    "at most {limit:.3e} s for this model (fastest oscillation {omega:.0} rad/s, fastest decay \
                     {lambda:.0} 1/s); leave sim.dt out for the automatic step"
                ),
            ));
        }
        Ok(())
    }

    /// The static equilibrium: every deviation zero, dampers at ambient temperature with their
    /// fields settled at the controller's first command.
    pub fn initial_state(&self) -> State {
        let mut y = [0.0; MAX_STATES];
        let command = self.controller.initial_command();
        for k in 0..2 {
            let slots = self.dampers[k].initial_slots(command[k]);
            let o = self.layout.damper[k];
            y[o..o + slots.len()].copy_from_slice(&slots);
        }
        State {
            t: 0.0,
            y,
            command,
            samples: 0,
        }
    }

    /// Static contact load of each station [N] (the tyre's for the two-mass oscillator).
    pub fn static_loads(&self) -> Vec<f64> {
        self.plant.static_loads(self)
    }

    /// Static world height of hinge A [m].
    pub fn hinge_height(&self) -> f64 {
        self.cg_height + self.chassis.hinge[1]
    }
}
