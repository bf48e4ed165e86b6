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
use crate::damper::mount::MountState;
use crate::numerics::math::Libm;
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

/// The parameters of a `rotary-shear` damper: the `[damperN]` keys of `model = "rotary-shear"`,
/// read straight from the scenario table (ranges in the parameter registry, `mrarm keys`).
/// Their names start with `shear_` where a valve-mode key of the same meaning exists.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct RotaryShear {
    /// `"drum"` (default) or `"disc"`.
    pub shear_geometry: RotaryGeometry,
    /// Drum radius, or the disc's outer sheared radius [m].
    pub shear_radius: f64,
    /// Inner sheared radius of a disc [m].
    pub shear_inner_radius: f64,
    /// Active (field-carrying) axial length of a drum [m].
    pub shear_length: f64,
    /// Fluid gap `h` [m].
    pub shear_gap: f64,
    /// Number of sheared faces [-].
    pub shear_faces: f64,
    /// Coil turns `N` in `H = N I / (2 h)` [-].
    pub shear_turns: f64,
    /// Upper limit of the gap field [A/m].
    pub shear_field_max: f64,
    /// The MR fluid, by name in scenario files.
    #[serde(with = "super::fluid::by_name")]
    pub shear_fluid: Fluid,
    /// Field response time constant (coil L/R and fluid) [s].
    pub shear_response_time: f64,
    /// Seal and bearing friction torque [N m].
    pub friction_torque: f64,
    /// Rate that regularises sign(omega) as tanh(omega / smooth_rate) [rad/s].
    pub smooth_rate: f64,
    /// Coil resistance [ohm]; sets the coil power `I^2 R`.
    pub coil_resistance: f64,
}

impl Default for RotaryShear {
    fn default() -> Self {
        RotaryShear {
            shear_geometry: RotaryGeometry::Drum,
            shear_radius: 0.035,
            shear_inner_radius: 0.015,
            shear_length: 0.020,
            shear_gap: 0.001,
            shear_faces: 1.0,
            shear_turns: 150.0,
            shear_field_max: 3.0e5,
            shear_fluid: Fluid::default(),
            shear_response_time: 0.010,
            friction_torque: 0.1,
            smooth_rate: 0.005,
            coil_resistance: 5.0,
        }
    }
}

impl RotaryShear {
    /// Yield torque per pascal of yield stress, all faces [m^3].
    pub fn yield_arm(&self) -> f64 {
        let (r, ri) = (self.shear_radius, self.shear_inner_radius);
        self.shear_faces
            * match self.shear_geometry {
                RotaryGeometry::Drum => 2.0 * PI * r * r * self.shear_length,
                RotaryGeometry::Disc => 2.0 * PI / 3.0 * (r.powi(3) - ri.powi(3)),
            }
    }

    /// Viscous torque coefficient per unit viscosity, all faces [m^3].
    pub fn viscous_arm(&self) -> f64 {
        let (r, ri, h) = (self.shear_radius, self.shear_inner_radius, self.shear_gap);
        self.shear_faces
            * match self.shear_geometry {
                RotaryGeometry::Drum => 2.0 * PI * r.powi(3) * self.shear_length / h,
                RotaryGeometry::Disc => PI / 2.0 * (r.powi(4) - ri.powi(4)) / h,
            }
    }

    /// Gap field `H = N I / (2 h)`, capped at `shear_field_max` [A/m], for coil current `i` [A].
    pub fn field(&self, i: f64) -> f64 {
        (self.shear_turns * i.abs() / (2.0 * self.shear_gap)).min(self.shear_field_max)
    }

    /// Yield torque `T_y` [N m] at coil current `i` [A] (without friction).
    pub fn yield_torque(&self, i: f64) -> f64 {
        self.yield_arm() * self.shear_fluid.yield_stress(self.field(i))
    }

    /// Viscous coefficient `b` [N m s/rad] at viscosity `eta` [Pa s].
    pub fn viscous_coefficient(&self, eta: f64) -> f64 {
        self.viscous_arm() * eta
    }

    /// Torque [N m] (> 0 resisting positive rotation) at joint rate `omega` [rad/s], coil current
    /// `i` [A] and viscosity `eta` [Pa s], with the regularised sign.
    pub fn torque(&self, omega: f64, i: f64, eta: f64) -> f64 {
        self.viscous_coefficient(eta) * omega
            + (self.yield_torque(i) + self.friction_torque) * (omega / self.smooth_rate).ltanh()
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
