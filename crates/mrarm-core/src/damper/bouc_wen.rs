//! Modified Bouc-Wen model of Spencer, Dyke, Sain & Carlson (1997), "Phenomenological model for
//! magnetorheological dampers", J. Eng. Mech. 123(3), eq. 10-15, in SI units.
//!
//! `F = c1 y' + k1 (x - x0)`, `y' = (alpha z + c0 x' + k0 (x - y)) / (c0 + c1)`,
//! `z' = -gamma |x' - y'| z |z|^(n-1) - beta (x' - y') |z|^n + A (x' - y')`,
//! `alpha = alpha_a + alpha_b u`, `c1 = c1a + c1b u`, `c0 = c0a + c0b u`, `u' = -eta (u - v_cmd)`.

use crate::numerics::math::Libm;
use serde::{Deserialize, Serialize};

/// Parameters of the modified Bouc-Wen model, SI: the `[damperN]` keys of `model = "bouc-wen"`,
/// read straight from the scenario table. Defaults are Spencer's published prototype.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct BoucWen {
    /// `c0a` [N s/m].
    pub c0a: f64,
    /// `c0b` [N s/(m V)].
    pub c0b: f64,
    /// `k0` [N/m].
    pub k0: f64,
    /// `c1a` [N s/m].
    pub c1a: f64,
    /// `c1b` [N s/(m V)].
    pub c1b: f64,
    /// `k1` [N/m].
    pub k1: f64,
    /// `x0` [m].
    pub x0: f64,
    /// `alpha_a` [N/m].
    pub alpha_a: f64,
    /// `alpha_b` [N/(m V)].
    pub alpha_b: f64,
    /// `gamma` [1/m^2].
    pub gamma: f64,
    /// `beta` [1/m^2].
    pub beta: f64,
    /// `A` [-].
    pub a: f64,
    /// `n` [-].
    pub n: f64,
    /// Voltage filter rate [1/s].
    pub eta: f64,
    /// Scale of all forces, for dampers of other sizes [-].
    pub force_scale: f64,
    /// Current driver: volts per ampere of commanded current [V/A] (default 1.125, so 2 A gives
    /// 2.25 V).
    pub driver_gain: f64,
    /// Coil resistance [ohm]; sets the coil power `I^2 R`.
    pub coil_resistance: f64,
}

impl Default for BoucWen {
    /// Spencer et al. (1997), Table 1, converted to SI.
    fn default() -> Self {
        BoucWen {
            c0a: 2100.0,
            c0b: 350.0,
            k0: 4690.0,
            c1a: 28300.0,
            c1b: 295.0,
            k1: 500.0,
            x0: 0.143,
            alpha_a: 14000.0,
            alpha_b: 69500.0,
            gamma: 3.63e6,
            beta: 3.63e6,
            a: 301.0,
            n: 2.0,
            eta: 190.0,
            force_scale: 1.0,
            driver_gain: 1.125,
            coil_resistance: 5.0,
        }
    }
}

/// Rates of the Bouc-Wen internal states.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoucWenRates {
    /// Force [N] (> 0 resists extension).
    pub force: f64,
    /// `u'` [V/s].
    pub du: f64,
    /// `z'` [m/s].
    pub dz: f64,
    /// `y'` [m/s].
    pub dy: f64,
    /// Power dissipated in the dashpots and the hysteretic element [W] (never negative for
    /// `gamma >= |beta|`): the absorbed power `F x'` less the rates of the energies stored in the
    /// springs `k0`, `k1` and in the evolutionary variable, `alpha z^2 / (2 A)`.
    pub dissipated: f64,
    /// Local decay rate of the internal states [1/s], the largest eigenvalue magnitude of the
    /// Jacobian of `(z', y')`: `n (gamma + |beta|) |z|^(n-1) |x' - y'| + A alpha / (c0 + c1)
    /// + k0 / (c0 + c1)`; near `|z| = z_max` the first term is `2 sqrt(A (gamma + beta)) |x' - y'|`
    /// for `n = 2`. The step limit of the integrator follows it.
    pub stiffness_rate: f64,
}

impl BoucWen {
    /// Force and state rates at stroke `x` [m], rod speed `v` [m/s], filtered voltage `u` [V],
    /// evolutionary variable `z` [m], internal displacement `y` [m], commanded voltage `v_cmd` [V].
    pub fn rates(&self, x: f64, v: f64, u: f64, z: f64, y: f64, v_cmd: f64) -> BoucWenRates {
        let u_eff = u.max(0.0);
        let alpha = self.alpha_a + self.alpha_b * u_eff;
        let c1 = self.c1a + self.c1b * u_eff;
        let c0 = self.c0a + self.c0b * u_eff;
        let dy = (alpha * z + c0 * v + self.k0 * (x - y)) / (c0 + c1);
        let rel = v - dy;
        let az = z.abs();
        // |z|^(n-1) and |z|^n without powf for the common n = 2.
        let (zn1, zn) = if self.n == 2.0 {
            (az, az * az)
        } else {
            (az.lpowf(self.n - 1.0), az.lpowf(self.n))
        };
        let dz = -self.gamma * rel.abs() * z * zn1 - self.beta * rel * zn + self.a * rel;
        let force = self.force_scale * (c1 * dy + self.k1 * (x - self.x0));
        // F x' = d/dt [k1 (x - x0)^2 / 2 + k0 (x - y)^2 / 2 + alpha z^2 / (2 A)] + P_d, with
        // P_d = c1 y'^2 + c0 rel^2 + (alpha / A) (gamma |rel| |z|^(n+1) + beta rel z |z|^n)
        let hysteretic = if self.a > 0.0 {
            alpha / self.a * (self.gamma * rel.abs() * az * zn + self.beta * rel * z * zn)
        } else {
            0.0
        };
        let dissipated = self.force_scale * (c1 * dy * dy + c0 * rel * rel + hysteretic);
        let stiffness_rate = self.n * (self.gamma + self.beta.abs()) * zn1 * rel.abs()
            + (self.a * alpha + self.k0) / (c0 + c1);
        BoucWenRates {
            force,
            du: -self.eta * (u - v_cmd),
            dz,
            dy,
            dissipated,
            stiffness_rate,
        }
    }

    /// Post-yield asymptote of the force [N] at rod speed `v` [m/s] and voltage `u` [V]: with `z`
    /// saturated at `z_max = (A / (gamma + beta))^(1/n)` and the spring `k0` relaxed, `y'` tends to
    /// `(alpha z_max sign(v) + c0 v) / (c0 + c1)`, so `F = c1 y' = c1 / (c0 + c1) (c0 v + alpha
    /// z_max sign(v))` (about 0.93 times the bracket for Spencer's prototype). This is the
    /// characteristic that controllers invert; the accumulator `k1 (x - x0)` is left out.
    pub fn asymptote(&self, v: f64, u: f64) -> f64 {
        let u = u.max(0.0);
        let z_max = (self.a / (self.gamma + self.beta)).lpowf(1.0 / self.n);
        let c0 = self.c0a + self.c0b * u;
        let c1 = self.c1a + self.c1b * u;
        let alpha = self.alpha_a + self.alpha_b * u;
        self.force_scale * c1 / (c0 + c1) * (c0 * v + alpha * z_max * v.signum())
    }

    /// The slowest-varying rate bound of the model [1/s], independent of the motion: the voltage
    /// filter `eta` and the linear part of [`BoucWenRates::stiffness_rate`] at voltage `u_max` [V].
    pub fn constant_rate(&self, u_max: f64) -> f64 {
        let u = u_max.max(0.0);
        let alpha = self.alpha_a + self.alpha_b * u;
        let c = self.c0a + self.c0b * u + self.c1a + self.c1b * u;
        self.eta.max((self.a * alpha + self.k0) / c)
    }

    /// Force at rest at `x = 0` with settled internal states: `-k1 x0` scaled [N].
    pub fn rest_force(&self) -> f64 {
        -self.force_scale * self.k1 * self.x0
    }
}
