//! The mechatronic controller (MODEL.md section 7): sampled at its own rate, it reads the sensors
//! and commands each damper's coil current in `[0, i_max]`; the command is held between samples
//! (zero-order hold) and reaches the fluid through the damper's field lag.

use crate::sim::scenario::{Control, Law};

/// What the feedback sensors read at a controller sample.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sensors {
    /// Time [s].
    pub t: f64,
    /// Joint deviations `q1, q2` [rad].
    pub q: [f64; 2],
    /// Joint rates [rad/s].
    pub dq: [f64; 2],
    /// Hull pitch rate (rate gyro) [rad/s].
    pub pitch_rate: f64,
    /// Damper extension rates [m/s].
    pub damper_rate: [f64; 2],
    /// Damper forces [N].
    pub damper_force: [f64; 2],
    /// End-effector deviation `dC` in the hull frame (x, z) [m].
    pub d_c: [f64; 2],
}

/// The controller's constant configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct Controller {
    /// The law.
    pub law: Law,
    /// Constant currents [A].
    pub current: [f64; 2],
    /// Driver limit [A].
    pub i_max: f64,
    /// Sample period [s].
    pub period: f64,
}

impl Controller {
    /// From the `[control]` table.
    pub fn from_config(c: &Control) -> Controller {
        Controller {
            law: c.law,
            current: [c.current1, c.current2],
            i_max: c.i_max,
            period: 1.0 / c.sample_rate,
        }
    }

    /// The largest current the law can command on damper `k` [A] (sets the automatic step).
    pub fn max_current(&self, k: usize) -> f64 {
        match self.law {
            Law::Constant => self.current[k].clamp(0.0, self.i_max),
        }
    }

    /// Whether the law reads the sensors (a constant law does not, so the driver skips them).
    pub fn needs_sensors(&self) -> bool {
        !matches!(self.law, Law::Constant)
    }

    /// Currents to command after reading `sensors` [A], each within `[0, i_max]`.
    pub fn command(&self, _sensors: &Sensors) -> [f64; 2] {
        let raw = match self.law {
            Law::Constant => self.current,
        };
        [raw[0].clamp(0.0, self.i_max), raw[1].clamp(0.0, self.i_max)]
    }
}
