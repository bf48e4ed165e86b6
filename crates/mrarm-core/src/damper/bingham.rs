//! MR damper in valve mode with an annular gap: Bingham plastic pressure drop with the Yang
//! coefficient (paper eq. 17-19, docs/model.md §6.1).
//!
//! `dP = 12 eta Q Lg / (w h^3) + c tau_y(H) Lg / h`, `Q = A_p v`, `w = pi (r1 + r2)`,
//! `c = 2.07 + 12 Q eta / (12 Q eta + 0.8 w h^2 tau_y)` (Yang et al. 2002), so that
//! `R = A_p dP sign(v) + F_seal sign(v)`.
//!
//! Near rest the sign needs a model. With `preyield_stiffness = k_p > 0` (the default) the yield
//! and seal force act through an elastic-plastic element (docs/model.md, "Dampers that hold"): a
//! spring `k_p` in series with a rigid-plastic slider, in parallel with the viscous term,
//! `R = c v + F_flow(v) + F_e`, `F_e = k_p e` with `|F_e| <= F_y0(I)`, `e' = v` except while the
//! slider slips (`|F_e| = F_y0` and `v e > 0`), where `e' = 0`; `F_y0` is the yield and seal
//! force at rest and `F_flow` the part of the yield force that grows with the flow (Yang's `c`
//! above 2.07). Below the yield force the damper holds, so
//! the arm keeps a residual deflection. With `k_p = 0` the sign is regularised as
//! `tanh(v / v_s)` instead, which behaves like a very stiff dashpot near rest and lets the arm
//! creep back to nominal.

use super::fluid::Fluid;
use crate::numerics::math::Libm;
use serde::{Deserialize, Serialize};

/// Default pre-yield stiffness [N/m] (docs/model.md, "Dampers that hold").
pub const PREYIELD_STIFFNESS: f64 = 1.0e7;

/// The elastic-plastic force of [`Bingham::elastic_force`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ElasticForce {
    /// Damper force `R` [N].
    pub force: f64,
    /// Rate of the elastic deflection `e'` [m/s].
    pub rate: f64,
    /// The largest elastic deflection `F_y / k_p` [m]: the integrator keeps `|e|` within it.
    pub limit: f64,
    /// Power stored in the pre-yield spring `F_e e'` [W].
    pub stored: f64,
}

/// The quotients of a damper's geometry that every evaluation needs, from
/// [`Bingham::geometry`]: a model computes them once at its build, and each evaluation multiplies
/// by them (the same bits as computing them there).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Geometry {
    /// Effective piston area `A_p` [m^2].
    pub area: f64,
    /// `A_p Lg / h` [m^2]: the yield force per unit of `c tau_y`.
    pub yield_quotient: f64,
    /// `0.8 w h^2` [m^3]: the plastic term of Yang's coefficient per unit of yield stress.
    pub plastic_width: f64,
    /// `12 A_p^2 Lg / (w h^3)` [m^3]: the viscous coefficient per unit of viscosity.
    pub viscous_quotient: f64,
}

/// Geometry, fluid and coil of one MR damper: the `[damperN]` keys of `model = "bingham"` (and
/// of the inner damper of `"maxwell"`), read straight from the scenario table. Ranges are in the
/// parameter registry (`mrarm keys`).
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct Bingham {
    /// Piston radius `r1` [m].
    pub piston_radius: f64,
    /// Rod radius [m].
    pub rod_radius: f64,
    /// Annular gap `h = r2 - r1` [m].
    pub gap: f64,
    /// Active pole length `Lg` [m].
    pub pole_length: f64,
    /// Coil turns `N_coil` [-].
    pub turns: f64,
    /// Upper limit of the gap field [A/m].
    pub field_max: f64,
    /// The MR fluid, by name in scenario files.
    #[serde(with = "super::fluid::by_name")]
    pub fluid: Fluid,
    /// Field response time constant (coil L/R and fluid) [s]; 0 is instantaneous.
    pub response_time: f64,
    /// Seal friction force [N].
    pub seal_friction: f64,
    /// Velocity `v_s` that regularises sign(v) as tanh(v / v_s) [m/s].
    pub smooth_velocity: f64,
    /// Coil resistance [ohm]; sets the coil power `I^2 R`.
    pub coil_resistance: f64,
    /// Pre-yield stiffness `k_p` of the elastic-plastic element [N/m]; 0 regularises
    /// the sign with `smooth_velocity` instead. Not used by the Maxwell model, whose series spring
    /// is its pre-yield element.
    pub preyield_stiffness: f64,
}

impl Default for Bingham {
    fn default() -> Self {
        Bingham {
            piston_radius: 0.010,
            rod_radius: 0.004,
            gap: 0.001,
            pole_length: 0.006,
            turns: 150.0,
            field_max: 3.0e5,
            fluid: Fluid::default(),
            response_time: 0.010,
            seal_friction: 5.0,
            smooth_velocity: 0.001,
            coil_resistance: 5.0,
            preyield_stiffness: PREYIELD_STIFFNESS,
        }
    }
}

impl Bingham {
    /// Effective piston area `A_p = pi (r1^2 - r_rod^2)` [m^2].
    pub fn area(&self) -> f64 {
        let (r1, rr) = (self.piston_radius, self.rod_radius);
        std::f64::consts::PI * (r1 * r1 - rr * rr)
    }

    /// Mean gap circumference `w = pi (r1 + r2)`, `r2 = r1 + h` [m].
    pub fn width(&self) -> f64 {
        let r1 = self.piston_radius;
        std::f64::consts::PI * (r1 + (r1 + self.gap))
    }

    /// The geometry's quotients that [`Bingham::elastic_force_in`] and [`Bingham::force_in`]
    /// read.
    pub fn geometry(&self) -> Geometry {
        let (area, h) = (self.area(), self.gap);
        Geometry {
            area,
            yield_quotient: area * self.pole_length / h,
            plastic_width: 0.8 * self.width() * h * h,
            viscous_quotient: self.viscous_quotient(area),
        }
    }

    /// `12 A_p^2 Lg / (w h^3)` [m^3] for the piston area `area` [m^2]: the viscous coefficient per
    /// unit of viscosity.
    fn viscous_quotient(&self, area: f64) -> f64 {
        12.0 * area * area * self.pole_length / (self.width() * self.gap.powi(3))
    }

    /// Gap field `H = N I / (2 h)`, capped at `field_max` [A/m], for coil current `i` [A].
    pub fn field(&self, i: f64) -> f64 {
        (self.turns * i.abs() / (2.0 * self.gap)).min(self.field_max)
    }

    /// Off-state viscous coefficient `12 eta A_p^2 Lg / (w h^3)` [N s/m] at viscosity `eta` [Pa s].
    pub fn viscous_coefficient(&self, eta: f64) -> f64 {
        // the geometry's quotient alone: the Maxwell model's inverse asks for it every evaluation
        eta * self.viscous_quotient(self.area())
    }

    /// Yang's coefficient `c` [-] for flow `q` [m^3/s], viscosity `eta` [Pa s], yield stress `tau` [Pa].
    pub fn yang_coefficient(&self, q: f64, eta: f64, tau: f64) -> f64 {
        2.07 + yang_growth(&self.geometry(), q, eta, tau)
    }

    /// Yield (plastic) force `A_p c tau Lg / h` [N] at piston speed `v` [m/s].
    pub fn yield_force(&self, v: f64, eta: f64, tau: f64) -> f64 {
        yield_force_in(&self.geometry(), v, eta, tau)
    }

    /// Damper force `R` [N] (> 0 resists extension) at rod speed `v` [m/s], coil current `i` [A]
    /// and viscosity `eta` [Pa s], with the regularised sign.
    pub fn force(&self, v: f64, i: f64, eta: f64) -> f64 {
        self.force_at(v, self.fluid.yield_stress(self.field(i)), eta)
    }

    /// [`Bingham::force`] at the yield stress `tau` [Pa] the current gives.
    pub fn force_at(&self, v: f64, tau: f64, eta: f64) -> f64 {
        self.force_in(&self.geometry(), v, tau, eta)
    }

    /// Whether the damper has the elastic-plastic pre-yield element (`preyield_stiffness > 0`):
    /// a slider that holds below yield instead of the regularised sign.
    pub fn is_elastic_plastic(&self) -> bool {
        self.preyield_stiffness > 0.0
    }

    /// [`Bingham::force_at`] with the damper's [`Geometry`] computed already.
    pub fn force_in(&self, g: &Geometry, v: f64, tau: f64, eta: f64) -> f64 {
        let plastic = yield_force_in(g, v, eta, tau) + self.seal_friction;
        eta * g.viscous_quotient * v + plastic * (v / self.smooth_velocity).ltanh()
    }

    /// The force with the elastic-plastic pre-yield element (`preyield_stiffness > 0`) at rod
    /// speed `v` [m/s], elastic deflection `e` [m], current `i` [A] and viscosity `eta` [Pa s].
    ///
    /// The slider holds the yield and seal force at rest, `F_y0 = A_p 2.07 tau_y Lg / h + F_seal`;
    /// the part of Yang's coefficient that grows with the flow, `(c - 2.07) A_p tau_y Lg / h`,
    /// vanishes at rest and acts with the viscous term, so the slider's limit changes only with
    /// the current and the temperature.
    pub fn elastic_force(&self, v: f64, e: f64, i: f64, eta: f64) -> ElasticForce {
        self.elastic_force_at(v, e, self.fluid.yield_stress(self.field(i)), eta)
    }

    /// [`Bingham::elastic_force`] at the yield stress `tau` [Pa] the current gives.
    pub fn elastic_force_at(&self, v: f64, e: f64, tau: f64, eta: f64) -> ElasticForce {
        self.elastic_force_in(&self.geometry(), v, e, tau, eta)
    }

    /// [`Bingham::elastic_force_at`] with the damper's [`Geometry`] computed already.
    #[inline(always)]
    pub fn elastic_force_in(
        &self,
        g: &Geometry,
        v: f64,
        e: f64,
        tau: f64,
        eta: f64,
    ) -> ElasticForce {
        // the yield force A_p c tau Lg / h in its part at rest (c = 2.07) and the part that grows
        // with the flow
        let (rest, flow) = if tau > 0.0 {
            let y = tau * g.yield_quotient;
            (
                2.07 * y,
                yang_growth(g, g.area * v, eta, tau) * y * v.signum(),
            )
        } else {
            (0.0, 0.0)
        };
        let hold = rest + self.seal_friction;
        let k = self.preyield_stiffness;
        let spring = (k * e).clamp(-hold, hold);
        let slipping = (k * e).abs() >= hold && v * e > 0.0;
        let rate = if slipping { 0.0 } else { v };
        ElasticForce {
            force: eta * g.viscous_quotient * v + flow + spring,
            rate,
            limit: hold / k,
            stored: spring * rate,
        }
    }

    /// The same characteristic with the exact sign: the inner damper of the Maxwell model.
    pub fn force_exact(&self, v: f64, i: f64, eta: f64) -> f64 {
        if v == 0.0 {
            return 0.0;
        }
        let (g, tau) = (self.geometry(), self.fluid.yield_stress(self.field(i)));
        let plastic = yield_force_in(&g, v, eta, tau) + self.seal_friction;
        eta * g.viscous_quotient * v + plastic * v.signum()
    }

    /// Inverse of [`Bingham::force_exact`]: the rod speed [m/s] at which the damper carries force
    /// `f` [N]; zero inside the yield band (paper eq. 8, `Phi`).
    ///
    /// For `f > F_yield(0)` the characteristic `a v + Y (2.07 + k v / (k v + m)) + F_seal = f`
    /// (`a` viscous coefficient, `Y = A_p Lg tau / h`, `k = 12 A_p eta`, `m = 0.8 w h^2 tau`) is the
    /// quadratic `a k v^2 + (a m + Y k - F' k) v - F' m = 0` with `F' = f - F_seal - 2.07 Y`.
    pub fn inverse(&self, f: f64, i: f64, eta: f64) -> f64 {
        let tau = self.fluid.yield_stress(self.field(i));
        let a = self.viscous_coefficient(eta);
        let y = self.area() * self.pole_length * tau / self.gap;
        let fp = f.abs() - self.seal_friction - 2.07 * y;
        if fp <= 0.0 {
            return 0.0;
        }
        let k = 12.0 * self.area() * eta;
        let m = 0.8 * self.width() * self.gap * self.gap * tau;
        let qa = a * k;
        let qb = a * m + y * k - fp * k;
        let qc = -fp * m;
        let disc = (qb * qb - 4.0 * qa * qc).max(0.0).sqrt();
        let v = if qb > 0.0 {
            -2.0 * qc / (qb + disc)
        } else {
            (-qb + disc) / (2.0 * qa)
        };
        v * f.signum()
    }
}

/// The part of Yang's coefficient that grows with the flow, `c - 2.07 = 12 |Q| eta / (12 |Q| eta
/// + 0.8 w h^2 tau)` [-] (0 without flow), for flow `q` [m^3/s], viscosity `eta` [Pa s] and yield
/// stress `tau` [Pa].
#[inline(always)]
fn yang_growth(g: &Geometry, q: f64, eta: f64, tau: f64) -> f64 {
    let viscous = 12.0 * q.abs() * eta;
    let plastic = g.plastic_width * tau;
    if viscous == 0.0 || viscous + plastic <= 0.0 {
        return 0.0;
    }
    viscous / (viscous + plastic)
}

/// Yield (plastic) force `A_p c tau Lg / h` [N] at piston speed `v` [m/s].
fn yield_force_in(g: &Geometry, v: f64, eta: f64, tau: f64) -> f64 {
    if tau <= 0.0 {
        return 0.0;
    }
    (2.07 + yang_growth(g, g.area * v, eta, tau)) * tau * g.yield_quotient
}
