//! The two-mass oscillator of paper Fig. 3 (docs/model.md §8): a sprung mass on a suspension
//! (spring `k` and any damper model) over an unsprung mass on a tyre/track spring `k_t` that can
//! only push, driven by the road profile under a wheel of `quarter_car.wheel_radius` at
//! `quarter_car.speed`. States: `z_s, z_u, z_s', z_u'` (deviations from static equilibrium) in the
//! layout's arm block, the damper in damper slot 1.
//!
//! `m_s z_s'' = -k (z_s - z_u) - R`, `m_u z_u'' = k (z_s - z_u) + R + (F_t - W)`, with the
//! damper's extension `x = z_s - z_u`, `F_t = max(0, W + k_t (z_r - z_u))`, `W = (m_s + m_u) g`.
//! Its linear transmissibility is `Z_s/Z_r = k_t (c s + k) / (m_s m_u s^4 + (m_s+m_u) c s^3 +
//! (m_s (k+k_t) + m_u k) s^2 + c k_t s + k k_t)`.

use crate::numerics::math::Libm;
use crate::parts::arm::G;
use crate::scenario::QuarterCar;

/// Constant parameters of the two-mass oscillator.
#[derive(Clone, Debug, PartialEq)]
pub struct QuarterCarModel {
    /// Sprung mass [kg].
    pub m_s: f64,
    /// Unsprung mass [kg].
    pub m_u: f64,
    /// Suspension stiffness [N/m].
    pub k: f64,
    /// Tyre/track stiffness [N/m].
    pub k_t: f64,
    /// Static tyre load `W` [N].
    pub static_load: f64,
    /// Forward speed [m/s].
    pub speed: f64,
    /// Wheel radius [m].
    pub wheel_radius: f64,
}

impl QuarterCarModel {
    /// From the `[quarter_car]` table.
    pub fn from_config(q: &QuarterCar) -> QuarterCarModel {
        QuarterCarModel {
            m_s: q.sprung_mass,
            m_u: q.unsprung_mass,
            k: q.stiffness,
            k_t: q.tyre_stiffness,
            static_load: (q.sprung_mass + q.unsprung_mass) * G,
            speed: q.speed,
            wheel_radius: q.wheel_radius,
        }
    }

    /// The closed-form transmissibility `|Z_s / Z_r|` and its phase [deg] at `f` [Hz] for a
    /// linear suspension damping `c` [N s/m].
    pub fn transmissibility(&self, c: f64, f: f64) -> (f64, f64) {
        let w = std::f64::consts::TAU * f;
        let (ms, mu, k, kt) = (self.m_s, self.m_u, self.k, self.k_t);
        // s = j w: s^2 = -w^2, s^3 = -j w^3, s^4 = w^4
        let num = (k * kt, c * kt * w);
        let den = (
            ms * mu * w.powi(4) - (ms * (k + kt) + mu * k) * w * w + k * kt,
            -(ms + mu) * c * w.powi(3) + c * kt * w,
        );
        let mag = (num.0.lhypot(num.1)) / den.0.lhypot(den.1);
        let phase = (num.1.latan2(num.0) - den.1.latan2(den.0)).to_degrees();
        (mag, wrap_deg(phase))
    }
}

/// Wraps an angle to (-180, 180] degrees.
pub fn wrap_deg(a: f64) -> f64 {
    let mut a = a % 360.0;
    if a > 180.0 {
        a -= 360.0;
    }
    if a <= -180.0 {
        a += 360.0;
    }
    a
}
