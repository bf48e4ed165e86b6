//! The mechatronic controller (docs/model.md §7): sampled at its own rate, it reads the sensors
//! (with noise, encoder quantisation and delay), applies its law and commands each damper's coil
//! current in `[0, i_max]`; the command is held between samples (zero-order hold) and reaches the
//! fluid through the damper's field lag.

use crate::damper::Damper;
use crate::numerics::random::{gaussian, seeded, Pcg64};
use crate::scenario::{Control, Law, Switching};
use mrarm_control::laws::{self, desired_force, is_dissipative, DamperView, Gains};
use std::collections::VecDeque;

/// What the feedback sensors read at a controller sample. For the quarter car `q` holds the
/// sprung and unsprung heights `z_s, z_u` [m] and `dq` their rates.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sensors {
    /// Time [s].
    pub t: f64,
    /// Joint encoders `q1, q2` [rad].
    pub q: [f64; 2],
    /// Joint rates [rad/s].
    pub dq: [f64; 2],
    /// Hull pitch rate (rate gyro) [rad/s].
    pub pitch_rate: f64,
    /// Accelerometer at C in the hull frame (x along, z normal) [m/s^2].
    pub acc_c: [f64; 2],
    /// Damper force sensors [N].
    pub damper_force: [f64; 2],
}

/// The controller's constant configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct Controller {
    /// The law and its parameters, as in the scenario.
    pub config: Control,
    /// Sample period [s].
    pub period: f64,
    /// Delay in whole samples.
    pub delay_samples: usize,
}

/// What the controller remembers between samples: the delay line and the noise generator.
#[derive(Clone, Debug)]
pub struct Memory {
    delayed: VecDeque<Sensors>,
    rng: Pcg64,
}

impl Controller {
    /// From the `[control]` table.
    pub fn from_config(c: &Control) -> Controller {
        Controller {
            config: c.clone(),
            period: 1.0 / c.sample_rate,
            delay_samples: (c.delay * c.sample_rate).round() as usize,
        }
    }

    /// Fresh memory (empty delay line, seeded noise).
    pub fn memory(&self) -> Memory {
        Memory {
            delayed: VecDeque::with_capacity(self.delay_samples + 1),
            rng: seeded(self.config.seed),
        }
    }

    /// The largest current the law can command on damper `k` [A] (sets the automatic step).
    pub fn max_current(&self, k: usize) -> f64 {
        let c = &self.config;
        match c.law {
            Law::Constant => [c.current1, c.current2][k].clamp(0.0, c.i_max),
            Law::Pulse => c.pulse_current.min(c.i_max),
            _ => c.i_max,
        }
    }

    /// Whether the law reads the sensors (a constant law does not, so the driver skips them).
    pub fn needs_sensors(&self) -> bool {
        !matches!(self.config.law, Law::Constant | Law::Pulse)
    }

    /// Whether a sample would leave `command` as it is whatever the sensors and the time: a
    /// constant law that already commands its currents. The driver then takes no samples (they
    /// would cut the steps at the sample rate and change nothing).
    pub fn holds(&self, command: [f64; 2]) -> bool {
        self.config.law == Law::Constant && command == self.initial_command()
    }

    /// The command at time `t` before any sensor has been read (the initial state's).
    pub fn initial_command(&self) -> [f64; 2] {
        let c = &self.config;
        match c.law {
            Law::Constant => [
                c.current1.clamp(0.0, c.i_max),
                c.current2.clamp(0.0, c.i_max),
            ],
            Law::Pulse => [laws::pulse(0.0, c.pulse_current, c.pulse_period, c.pulse_width); 2],
            _ => [0.0; 2],
        }
    }

    /// What the sensors report for the true values `truth`: noise, encoder steps, then the delay.
    pub fn measure(&self, truth: &Sensors, mem: &mut Memory) -> Sensors {
        let c = &self.config;
        let mut m = *truth;
        let mut noise = |sd: f64| {
            if sd > 0.0 {
                sd * gaussian(&mut mem.rng)
            } else {
                0.0
            }
        };
        for k in 0..2 {
            m.q[k] += noise(c.noise_angle);
            if c.resolution_angle > 0.0 {
                m.q[k] = (m.q[k] / c.resolution_angle).round() * c.resolution_angle;
            }
            m.dq[k] += noise(c.noise_rate);
            m.acc_c[k] += noise(c.noise_accel);
            m.damper_force[k] += noise(c.noise_force);
        }
        m.pitch_rate += noise(c.noise_rate);
        mem.delayed.push_back(m);
        if mem.delayed.len() > self.delay_samples + 1 {
            mem.delayed.pop_front();
        }
        // until the line is full the oldest reading stands in
        *mem.delayed.front().unwrap_or(&m)
    }

    /// Currents to command [A], each within `[0, i_max]`, from the measured sensors, for the
    /// plant's `dampers`; `views` tells what the sensors show of each damper (asked only by the
    /// laws that read them).
    pub fn command(
        &self,
        dampers: &[Damper; 2],
        m: &Sensors,
        views: impl FnOnce() -> [DamperView; 2],
    ) -> [f64; 2] {
        let c = &self.config;
        match c.law {
            Law::Constant | Law::Pulse => {
                let mut i = self.initial_command();
                if c.law == Law::Pulse {
                    i = [laws::pulse(m.t, c.pulse_current, c.pulse_period, c.pulse_width); 2];
                }
                i
            }
            law => {
                let gains = Gains {
                    switching: c.switching.to_control(),
                    skyhook: c.skyhook_gain,
                    groundhook: c.groundhook_gain,
                    alpha: c.hybrid_alpha,
                };
                let views = views();
                let mut out = [0.0; 2];
                for k in 0..2 {
                    let v = &views[k];
                    let force = desired_force(law.to_control(), &gains, v);
                    if !is_dissipative(force, v.rate) {
                        continue;
                    }
                    let damper = &dampers[k];
                    out[k] = if c.switching == Switching::OnOff && law != Law::Feedback {
                        if damper.is_controllable() {
                            c.i_max
                        } else {
                            0.0
                        }
                    } else {
                        damper.current_for_force(v.rate, force, c.i_max, damper.thermal.ambient)
                    };
                }
                out
            }
        }
    }
}
