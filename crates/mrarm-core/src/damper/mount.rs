//! Damper mounting geometry (docs/model.md §5, the paper's Subsystem R_1, R_2).
//!
//! In the frame of the preceding body with the joint at the origin and the lever's nominal
//! direction along +x, the rod end is `P(q) = d (cos q, sin q)`; the body end is fixed at
//! `O = P(0) - L0 (cos phi, sin phi)`, so the axis (from body end to rod end) makes the angle `phi`
//! with the lever and has length `L0` at `q = 0`. Then `L(q) = |P(q) - O|`, and
//! `dL/dq = d sin(phi_q)` with `phi_q` the current angle between lever and axis; a force `R`
//! (> 0 resisting extension) gives the joint torque `-R dL/dq`.

use crate::numerics::math::Libm;
use serde::{Deserialize, Serialize};

/// The mounting keys of a `[damperN]` table (docs/model.md §5).
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct MountConfig {
    /// Rod end: distance from the joint along the lever `d_i` [m].
    pub mount_distance: f64,
    /// Angle between lever and damper axis at q = 0, `phi_i` [deg].
    pub mount_angle_deg: f64,
    /// Damper length at q = 0, `L_i` [m].
    pub length: f64,
}

impl Default for MountConfig {
    fn default() -> Self {
        MountConfig {
            mount_distance: 0.25,
            mount_angle_deg: 75.0,
            length: 0.30,
        }
    }
}

/// Where a damper sits.
#[derive(Clone, Debug, PartialEq)]
pub struct Mount {
    /// Rod-end distance from the joint `d` [m].
    pub distance: f64,
    /// Nominal angle between lever and damper axis `phi` [rad].
    pub angle: f64,
    /// Nominal length `L0` [m].
    pub length: f64,
    /// Body end in the joint frame [m].
    body: [f64; 2],
}

/// The damper's geometry at one joint angle.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MountState {
    /// Stroke `L - L0` [m], > 0 extended.
    pub stroke: f64,
    /// Current length `L` [m].
    pub length: f64,
    /// Lever arm `dL/dq` [m/rad].
    pub lever: f64,
    /// Sine of the current angle between lever and damper axis [-].
    pub sin_angle: f64,
    /// Cosine of the current angle between lever and damper axis [-].
    pub cos_angle: f64,
}

impl Mount {
    /// From the mounting keys of a damper table.
    pub fn from_config(d: &MountConfig) -> Mount {
        let phi = d.mount_angle_deg.to_radians();
        Mount {
            distance: d.mount_distance,
            angle: phi,
            length: d.length,
            body: [
                d.mount_distance - d.length * phi.lcos(),
                -d.length * phi.lsin(),
            ],
        }
    }

    /// Geometry at joint deviation `q` [rad].
    pub fn at(&self, q: f64) -> MountState {
        self.at_sin_cos(q.lsin_cos())
    }

    /// Geometry at the joint deviation whose sine and cosine are given.
    pub fn at_sin_cos(&self, (s, c): (f64, f64)) -> MountState {
        let dx = self.distance * c - self.body[0];
        let dz = self.distance * s - self.body[1];
        let len = (dx * dx + dz * dz).sqrt();
        let (ux, uz) = (dx / len, dz / len);
        // sin and cos of the angle from the lever direction (c, s) to the axis (ux, uz)
        let sin_phi = c * uz - s * ux;
        let cos_phi = c * ux + s * uz;
        MountState {
            stroke: len - self.length,
            length: len,
            lever: self.distance * sin_phi,
            sin_angle: sin_phi,
            cos_angle: cos_phi,
        }
    }

    /// Body end of the damper in the joint frame [m] (for drawing).
    pub fn body_end(&self) -> [f64; 2] {
        self.body
    }
}
