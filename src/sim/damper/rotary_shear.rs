//! Rotary MR damper in shear mode (paper Fig. 7, "shear mode"): a drum or a disc turns against a
//! housing across a gap of MR fluid, so that the damper acts on the joint directly as a torque,
//! without a linear damper and its mounting.
//!
//! Bingham plastic in simple shear, `tau = tau_y(H) sign(gamma') + eta gamma'`, integrated over the
//! sheared faces (Couette flow: the shear rate at radius `r` is `omega r / h`):
//! - drum of radius `R` and active length `L`: yield torque `T_y = 2 pi R^2 L tau_y` and viscous
//!   coefficient `b = 2 pi R^3 L eta / h` per face;
//! - disc sheared between `r_i` and `r_o`: `T_y = (2 pi / 3) (r_o^3 - r_i^3) tau_y` and
//!   `b = (pi / 2) (r_o^4 - r_i^4) eta / h` per face;
//!
//! so that `T = b omega + (T_y + T_friction) tanh(omega / omega_s)`, with `faces` sheared faces.
//! The field follows `H = N I / (2 h)` (the flux crosses the fluid twice, as in the valve-mode
//! damper). The damper heats like every other one (the absorbed power is `T omega`).

use super::fluid::Fluid;
use crate::sim::mount::MountState;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Shape of the sheared faces.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq, Eq, Default)]
#[serde(rename_all = "kebab-case")]
pub enum RotaryGeometry {
    /// A cylinder (drum) of radius `radius` and active length `length` turning in a bore.
    #[default]
    Drum,
    /// A flat disc sheared between `inner_radius` and `radius` on each face.
    Disc,
}

/// `[damperN.rotary]`: the parameters of a `rotary-shear` damper (used when
/// `model = "rotary-shear"`). Heating and the coil resistance are the damper table's shared keys.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct RotaryShearParams {
    /// `"drum"` (default) or `"disc"`.
    pub geometry: RotaryGeometry,
    /// Drum radius, or the disc's outer sheared radius [m] (default 0.035, range (0, 1]).
    pub radius: f64,
    /// Inner sheared radius of a disc [m] (default 0.015, range [0, radius); unused for a drum).
    pub inner_radius: f64,
    /// Active (field-carrying) axial length of a drum [m] (default 0.020, range (0, 1]; unused for a disc).
    pub length: f64,
    /// Fluid gap `h` [m] (default 0.001, range (0, 0.01]).
    pub gap: f64,
    /// Number of sheared faces [-] (default 1, range [1, 100]; a disc sheared on both sides has 2).
    pub faces: f64,
    /// Coil turns `N` in `H = N I / (2 h)` [-] (default 150, range [1, 1e5]).
    pub turns: f64,
    /// Upper limit of the gap field [A/m] (default 3e5, range (0, 1e7]).
    pub field_max: f64,
    /// MR fluid by name (default `"MRF-132DG"`).
    pub fluid: String,
    /// Field response time constant (coil L/R and fluid) [s] (default 0.010, range [0, 0.040]).
    pub response_time: f64,
    /// Seal and bearing friction torque [N m] (default 0.1, range [0, 1e4]).
    pub friction_torque: f64,
    /// Rate that regularises sign(omega) as tanh(omega / smooth_rate) [rad/s] (default 0.005,
    /// range (0, 1]).
    pub smooth_rate: f64,
}

impl Default for RotaryShearParams {
    fn default() -> Self {
        RotaryShearParams {
            geometry: RotaryGeometry::Drum,
            radius: 0.035,
            inner_radius: 0.015,
            length: 0.020,
            gap: 0.001,
            faces: 1.0,
            turns: 150.0,
            field_max: 3.0e5,
            fluid: "MRF-132DG".into(),
            response_time: 0.010,
            friction_torque: 0.1,
            smooth_rate: 0.005,
        }
    }
}

/// A rotary shear-mode MR damper, built from validated parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct RotaryShear {
    /// Yield torque per pascal of yield stress, all faces [m^3].
    pub yield_arm: f64,
    /// Viscous torque coefficient per unit viscosity, all faces [m^3] (`b = eta * this`).
    pub viscous_arm: f64,
    /// Gap `h` [m].
    pub gap: f64,
    /// Coil turns [-].
    pub turns: f64,
    /// Field cap [A/m].
    pub field_max: f64,
    /// The fluid.
    pub fluid: Fluid,
    /// Friction torque [N m].
    pub friction_torque: f64,
    /// Regularisation rate [rad/s].
    pub smooth_rate: f64,
    /// Field response time constant [s].
    pub response_time: f64,
}

impl RotaryShear {
    /// Builds the damper from its parameters (validated beforehand).
    pub fn from_params(p: &RotaryShearParams) -> RotaryShear {
        let (yield_arm, viscous_arm) = match p.geometry {
            RotaryGeometry::Drum => (
                2.0 * PI * p.radius.powi(2) * p.length,
                2.0 * PI * p.radius.powi(3) * p.length / p.gap,
            ),
            RotaryGeometry::Disc => (
                2.0 * PI / 3.0 * (p.radius.powi(3) - p.inner_radius.powi(3)),
                PI / 2.0 * (p.radius.powi(4) - p.inner_radius.powi(4)) / p.gap,
            ),
        };
        RotaryShear {
            yield_arm: yield_arm * p.faces,
            viscous_arm: viscous_arm * p.faces,
            gap: p.gap,
            turns: p.turns,
            field_max: p.field_max,
            fluid: Fluid::by_name(&p.fluid)
                .unwrap_or_else(|| Fluid::by_name("MRF-132DG").expect("default fluid")),
            friction_torque: p.friction_torque,
            smooth_rate: p.smooth_rate,
            response_time: p.response_time,
        }
    }

    /// Gap field `H = N I / (2 h)`, capped at `field_max` [A/m], for coil current `i` [A].
    pub fn field(&self, i: f64) -> f64 {
        (self.turns * i.abs() / (2.0 * self.gap)).min(self.field_max)
    }

    /// Yield torque `T_y` [N m] at coil current `i` [A] (without friction).
    pub fn yield_torque(&self, i: f64) -> f64 {
        self.yield_arm * self.fluid.yield_stress(self.field(i))
    }

    /// Viscous coefficient `b` [N m s/rad] at viscosity `eta` [Pa s].
    pub fn viscous_coefficient(&self, eta: f64) -> f64 {
        self.viscous_arm * eta
    }

    /// Torque [N m] (> 0 resisting positive rotation) at joint rate `omega` [rad/s], coil current
    /// `i` [A] and viscosity `eta` [Pa s], with the regularised sign.
    pub fn torque(&self, omega: f64, i: f64, eta: f64) -> f64 {
        self.viscous_coefficient(eta) * omega
            + (self.yield_torque(i) + self.friction_torque) * (omega / self.smooth_rate).tanh()
    }
}

/// The damper's "mounting" on a rotary joint: stroke = joint angle [rad], lever 1, so that the
/// damper's force is the joint torque and its rate the joint rate.
pub fn joint_state(q: f64) -> MountState {
    MountState {
        stroke: q,
        length: 0.0,
        lever: 1.0,
        sin_angle: 1.0,
        cos_angle: 0.0,
    }
}

/// Range checks of `[damperN.rotary]`; `p` is the table's dotted name (`damper1.rotary`).
pub fn validate(p: &str, r: &RotaryShearParams) -> crate::sim::error::SimResult<()> {
    use crate::sim::error::SimError;
    let k = |name: &str| format!("{p}.{name}");
    let bad = |name: &str, v: f64, allowed: &str| Err(SimError::invalid(&k(name), v, allowed));
    let within = |v: f64, lo: f64, hi: f64, lo_open: bool| {
        v.is_finite() && (if lo_open { v > lo } else { v >= lo }) && v <= hi
    };
    if !within(r.radius, 0.0, 1.0, true) {
        return bad("radius", r.radius, "0 < value <= 1 m");
    }
    if r.geometry == RotaryGeometry::Disc
        && !(within(r.inner_radius, 0.0, 1.0, false) && r.inner_radius < r.radius)
    {
        return bad("inner_radius", r.inner_radius, "0 <= value < radius m");
    }
    if r.geometry == RotaryGeometry::Drum && !within(r.length, 0.0, 1.0, true) {
        return bad("length", r.length, "0 < value <= 1 m");
    }
    if !within(r.gap, 0.0, 0.01, true) {
        return bad("gap", r.gap, "0 < value <= 0.01 m");
    }
    if !within(r.faces, 1.0, 100.0, false) {
        return bad("faces", r.faces, "1 <= value <= 100");
    }
    if !within(r.turns, 1.0, 1e5, false) {
        return bad("turns", r.turns, "1 <= value <= 1e5");
    }
    if !within(r.field_max, 0.0, 1e7, true) {
        return bad("field_max", r.field_max, "0 < value <= 1e7 A/m");
    }
    if Fluid::by_name(&r.fluid).is_none() {
        return Err(SimError::invalid(
            &k("fluid"),
            format!("\"{}\"", r.fluid),
            format!("one of {}", Fluid::names().join(", ")),
        ));
    }
    if !within(r.response_time, 0.0, 0.040, false) {
        return bad(
            "response_time",
            r.response_time,
            "0 <= value <= 0.04 s (the paper bounds the response by 40 ms)",
        );
    }
    if !within(r.friction_torque, 0.0, 1e4, false) {
        return bad(
            "friction_torque",
            r.friction_torque,
            "0 <= value <= 1e4 N m",
        );
    }
    if !within(r.smooth_rate, 0.0, 1.0, true) {
        return bad("smooth_rate", r.smooth_rate, "0 < value <= 1 rad/s");
    }
    Ok(())
}
