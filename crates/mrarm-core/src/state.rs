//! What changes during a run: the integrated state, copyable and comparable.

use crate::damper::DAMPER_SLOTS;

/// Most road-wheel stations a chassis may have.
pub const MAX_WHEELS: usize = 12;
/// Length of the state vector: hull (2), wheels, their rates, arm (4), two dampers.
pub const MAX_STATES: usize = 2 * (2 + MAX_WHEELS) + 4 + 2 * DAMPER_SLOTS;

/// Where each quantity lives in the state vector of a model.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Layout {
    /// Number of road-wheel stations integrated (0 with prescribed motion).
    pub wheels: usize,
    /// Hull heave `z` [m]; hull pitch at `hull + 1` [rad].
    pub hull: usize,
    /// First wheel deviation `z_w1` [m].
    pub wheel: usize,
    /// Hull heave rate [m/s]; pitch rate at `hull_rate + 1` [rad/s].
    pub hull_rate: usize,
    /// First wheel rate [m/s].
    pub wheel_rate: usize,
    /// `q1, q2` [rad], then `q1', q2'` [rad/s].
    pub arm: usize,
    /// First slot of damper 1 and of damper 2.
    pub damper: [usize; 2],
    /// Used length of the state vector.
    pub len: usize,
}

impl Layout {
    /// Layout for `wheels` stations (0: no chassis states).
    pub fn new(wheels: usize) -> Layout {
        let chassis = if wheels > 0 { 2 + wheels } else { 0 };
        let arm = 2 * chassis;
        Layout {
            wheels,
            hull: 0,
            wheel: 2,
            hull_rate: chassis,
            wheel_rate: chassis + 2,
            arm,
            damper: [arm + 4, arm + 4 + DAMPER_SLOTS],
            len: arm + 4 + 2 * DAMPER_SLOTS,
        }
    }

    /// Human name of state component `i` (for divergence messages).
    pub fn name(&self, i: usize) -> String {
        let has_chassis = self.wheels > 0;
        match i {
            _ if has_chassis && i == self.hull => "hull heave z".into(),
            _ if has_chassis && i == self.hull + 1 => "hull pitch theta".into(),
            _ if has_chassis && i >= self.wheel && i < self.wheel + self.wheels => {
                format!("wheel {} z_w", i - self.wheel + 1)
            }
            _ if has_chassis && i == self.hull_rate => "hull heave rate".into(),
            _ if has_chassis && i == self.hull_rate + 1 => "hull pitch rate".into(),
            _ if has_chassis && i >= self.wheel_rate && i < self.wheel_rate + self.wheels => {
                format!("wheel {} rate", i - self.wheel_rate + 1)
            }
            _ if i >= self.arm && i < self.arm + 4 => {
                ["q1", "q2", "q1'", "q2'"][i - self.arm].into()
            }
            _ if i >= self.damper[0] && i < self.damper[0] + DAMPER_SLOTS => {
                format!("damper 1 state {}", i - self.damper[0])
            }
            _ if i >= self.damper[1] && i < self.len => {
                format!("damper 2 state {}", i - self.damper[1])
            }
            _ => format!("state {i}"),
        }
    }
}

/// The integrated state of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State {
    /// Simulated time [s].
    pub t: f64,
    /// State vector; see [`Layout`]. Entries past `layout.len` stay zero.
    pub y: [f64; MAX_STATES],
    /// Currents commanded by the controller, held between its samples [A].
    pub command: [f64; 2],
    /// Number of controller samples taken so far.
    pub samples: u64,
}
