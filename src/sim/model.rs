//! What is constant during a run: parameters and derived constants, built once from a validated
//! scenario (MuJoCo's `mjModel`).

use crate::sim::arm::ArmModel;
use crate::sim::chassis::ChassisModel;
use crate::sim::control::Controller;
use crate::sim::damper::{Damper, DamperKind};
use crate::sim::error::{SimError, SimResult};
use crate::sim::motion::Motion;
use crate::sim::mount::Mount;
use crate::sim::quarter_car::QuarterCarModel;
use crate::sim::road::Road;
use crate::sim::scenario::{Coupling, ModelKind, Scenario};
use crate::sim::state::{Layout, State, MAX_STATES};

/// Default largest time step [s].
pub const DEFAULT_DT: f64 = 1e-3;
/// Largest time step with a Bouc-Wen damper [s] (its evolutionary variable is stiff).
pub const BOUC_WEN_DT: f64 = 1e-4;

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
    /// The two-mass oscillator, when `model = "quarter-car"` (then chassis and arm are unused).
    pub quarter_car: Option<QuarterCarModel>,
    /// The arm.
    pub arm: ArmModel,
    /// Damper mountings at A and at B.
    pub mounts: [Mount; 2],
    /// Dampers at A and at B.
    pub dampers: [Damper; 2],
    /// The road.
    pub road: Road,
    /// Coupling between arm and hull.
    pub coupling: Coupling,
    /// Largest integration step [s].
    pub dt: f64,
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
        let quarter = s.model == ModelKind::QuarterCar;
        let dampers = if quarter {
            [
                s.quarter_car.damper.damper.clone(),
                Damper::of(crate::sim::damper::DamperModel::None),
            ]
        } else {
            [s.damper1.damper.clone(), s.damper2.damper.clone()]
        };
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
        let wheels = if motion.is_none() && !quarter {
            c.wheel_x.len()
        } else {
            0
        };
        let lo = c.wheel_x.iter().cloned().fold(f64::MAX, f64::min) - 1.0;
        let hi =
            c.wheel_x.iter().cloned().fold(f64::MIN, f64::max) + c.speed * s.sim.duration + 1.0;
        let road = Road::build(&s.terrain, c.wheel_radius, lo, hi, read)?;
        let mut model = Model {
            scenario: s.clone(),
            layout: Layout::new(wheels),
            chassis,
            motion,
            quarter_car: quarter.then(|| QuarterCarModel::from_config(&s.quarter_car)),
            arm,
            mounts,
            dampers,
            road,
            coupling: s.sim.coupling,
            dt: DEFAULT_DT,
            output_period: 1.0 / s.sim.output_rate,
            controller: Controller::from_config(&s.control),
            cg_height: c.cg_height,
        };
        model.dt = match s.sim.dt {
            Some(dt) => {
                model.check_dt(dt)?;
                dt
            }
            None => model.auto_dt(),
        };
        Ok(model)
    }

    /// The fastest oscillation [rad/s] and the fastest decay rate [1/s] of the model's linear
    /// parts (wheels; each damper in its stiffest regime), estimated at the nominal pose.
    pub fn fastest_rates(&self) -> (f64, f64) {
        let (mut omega, mut lambda): (f64, f64) = (0.0, 0.0);
        if let Some(q) = &self.quarter_car {
            omega = omega.max(((q.k + q.k_t) / q.m_u).sqrt());
        } else if self.motion.is_none() {
            let ch = &self.chassis;
            omega = omega.max(((ch.k_s + ch.k_t) / ch.wheel_mass).sqrt());
            lambda = lambda.max((ch.c_s + ch.c_t) / ch.wheel_mass);
        }
        let m = self.arm.mass_matrix(0.0);
        // effective inertia of each joint with the other joint free
        let inertia = [m[0] - m[1] * m[1] / m[2], m[2] - m[1] * m[1] / m[0]];
        for k in 0..2 {
            let i_max = self.controller.max_current(k);
            let (lever2, inertia_k) = match &self.quarter_car {
                // a straight damper between the two masses: lever 1, the reduced mass
                Some(q) => (1.0, q.m_s * q.m_u / (q.m_s + q.m_u)),
                None => (self.mounts[k].at(0.0).lever.powi(2), inertia[k]),
            };
            let d = &self.dampers[k];
            // viscosity may fall by up to this factor as the damper warms
            let hot = 1.0
                / d.thermal
                    .viscosity_factor(d.thermal.ambient + 60.0)
                    .max(1e-3);
            let (rate, w) = match &d.kind {
                DamperKind::None | DamperKind::BoucWen(_) => (0.0, 0.0),
                DamperKind::Viscous(c) => (c.damping * hot * lever2 / inertia_k, 0.0),
                DamperKind::Bingham(b) => {
                    let eta = b.fluid.viscosity_40 * d.thermal.viscosity_factor(d.thermal.ambient);
                    let tau = b.fluid.yield_stress(b.field(i_max));
                    let plastic = b.yield_force(0.0, eta, tau) + b.seal_friction;
                    (
                        (plastic / b.smooth_velocity + b.viscous_coefficient(eta)) * lever2
                            / inertia[k],
                        0.0,
                    )
                }
                DamperKind::Maxwell(mx) => {
                    let eta = mx.inner.fluid.viscosity_40
                        * d.thermal.viscosity_factor(d.thermal.ambient)
                        / hot;
                    let rate = mx.series_stiffness / mx.inner.viscous_coefficient(eta);
                    (
                        rate,
                        ((mx.series_stiffness + mx.parallel_stiffness) * lever2 / inertia_k).sqrt(),
                    )
                }
            };
            lambda = lambda.max(rate);
            omega = omega.max(w);
        }
        (omega, lambda)
    }

    /// The automatic step: [`DEFAULT_DT`], reduced so that RK4 stays well inside its stability
    /// region (`lambda dt <= 1.5` for the fastest decay, `omega dt <= 0.4` for the fastest
    /// oscillation), and [`BOUC_WEN_DT`] with a Bouc-Wen damper; rounded down to 1, 2 or 5 times a
    /// power of ten so that steps stay aligned with output and controller samples.
    pub fn auto_dt(&self) -> f64 {
        let (omega, lambda) = self.fastest_rates();
        let mut dt = DEFAULT_DT
            .min(0.4 / omega.max(1e-12))
            .min(1.5 / lambda.max(1e-12));
        if self
            .dampers
            .iter()
            .any(|d| matches!(d.kind, DamperKind::BoucWen(_)))
        {
            dt = dt.min(BOUC_WEN_DT);
        }
        let unit = 10f64.powf(dt.log10().floor());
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
                "sim.dt",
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

    /// Static contact load of each station [N] (the tyre's for the quarter car).
    pub fn static_loads(&self) -> Vec<f64> {
        match &self.quarter_car {
            Some(q) => vec![q.static_load],
            None => self.chassis.contact_static.clone(),
        }
    }

    /// Static world height of hinge A [m].
    pub fn hinge_height(&self) -> f64 {
        self.cg_height + self.chassis.hinge[1]
    }
}
