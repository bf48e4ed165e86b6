//! Lumped heating of a damper: `C_th T' = P - hA (T - T_amb)` (docs/model.md §6, "Heating").

use crate::numerics::math::Libm;
use serde::{Deserialize, Serialize};

/// Thermal parameters of one damper: the heating keys that every `[damperN]` table has.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct Thermal {
    /// Lumped heat capacity `C_th` [J/K].
    pub heat_capacity: f64,
    /// Heat transfer to ambient `hA` [W/K].
    pub heat_transfer: f64,
    /// Ambient (and initial) temperature [degC].
    #[serde(rename = "ambient_temperature")]
    pub ambient: f64,
    /// Temperature at which the viscosities (and a viscous damper's coefficient) are given
    /// [degC].
    #[serde(rename = "reference_temperature")]
    pub reference: f64,
    /// Exponential viscosity coefficient `k` in `eta(T) = eta_ref exp(-k (T - T_ref))` [1/K]
    ///.
    #[serde(rename = "viscosity_temperature_coefficient")]
    pub viscosity_coefficient: f64,
}

impl Default for Thermal {
    fn default() -> Self {
        Thermal {
            heat_capacity: 150.0,
            heat_transfer: 0.5,
            ambient: 20.0,
            reference: 40.0,
            viscosity_coefficient: 0.025,
        }
    }
}

impl Thermal {
    /// Temperature rate [K/s] for absorbed mechanical power `power` [W] at temperature `t` [degC].
    pub fn rate(&self, power: f64, t: f64) -> f64 {
        (power - self.heat_transfer * (t - self.ambient)) / self.heat_capacity
    }

    /// Viscosity factor `exp(-k (T - T_ref))` [-] at temperature `t` [degC].
    ///
    /// Evaluated as `exp(-k (T_a - T_ref)) exp(-k (T - T_a))` about the nearest anchor `T_a` on a
    /// grid of [`ANCHOR_SPACING`]: the first factor through libm, the second by its series to the
    /// fourth power, whose first omitted term is below 1e-22 of the result. The result is a
    /// function of `t` alone and agrees with the exponential to rounding (1e-15 from -40 to
    /// 200 degC, `tests/core/damper_memo.rs`), and a caller that keeps a
    /// [`ViscosityMemo`] (a damper during a run) calls libm again only when the temperature
    /// moves to another anchor (every 4 mK).
    pub fn viscosity_factor(&self, t: f64) -> f64 {
        self.viscosity_factor_memo(t, &mut ViscosityMemo::default())
    }

    /// [`Thermal::viscosity_factor`] at the ambient temperature, where a damper starts: the
    /// fluid at its most viscous through a run, since the heat only warms it.
    pub fn cold_factor(&self) -> f64 {
        self.viscosity_factor(self.ambient)
    }

    /// [`Thermal::viscosity_factor`], reusing the anchor's exponential that `memo` holds when it
    /// is the one `t` needs.
    pub fn viscosity_factor_memo(&self, t: f64, memo: &mut ViscosityMemo) -> f64 {
        let k = self.viscosity_coefficient;
        let anchor = round_to_integer(t / ANCHOR_SPACING) * ANCHOR_SPACING;
        let d = -k * (t - anchor);
        if d.is_nan() || d.abs() > SERIES_REACH {
            // a steep law (k beyond 0.05 1/K), or a temperature that is not finite
            return (-k * (t - self.reference)).lexp();
        }
        let exponent = -k * (anchor - self.reference);
        if memo.exponent.to_bits() != exponent.to_bits() {
            *memo = ViscosityMemo {
                exponent,
                factor: exponent.lexp(),
            };
        }
        memo.factor * (1.0 + d * (1.0 + d * (0.5 + d * (1.0 / 6.0 + d * (1.0 / 24.0)))))
    }
}

/// `x` rounded to the nearest integer (ties to even) by adding and taking away `1.5 * 2^52`, at
/// which the doubles are the integers: exact for `|x| < 2^51`, two additions where `f64::round`
/// is a call into compiler-builtins on x86-64 without SSE4.1, the same on every target. Beyond
/// `2^51` (no temperature) it is within one of `x`; infinities and NaN come back as they are.
#[inline(always)]
fn round_to_integer(x: f64) -> f64 {
    const SHIFT: f64 = 6_755_399_441_055_744.0;
    (x + SHIFT) - SHIFT
}

/// Spacing of the anchor temperatures of [`Thermal::viscosity_factor`] [K] (a power of two, so
/// that the anchors are exact).
pub const ANCHOR_SPACING: f64 = 1.0 / 256.0;

/// Largest exponent `|k (T - T_a)|` that the series of [`Thermal::viscosity_factor`] covers [-]:
/// its first omitted term, `d^5 / 120`, is then below 1e-22; beyond it (a law steeper than
/// 0.05 1/K) the factor comes from libm directly.
pub const SERIES_REACH: f64 = 1e-4;

/// The exponential at the last anchor of [`Thermal::viscosity_factor_memo`]. Empty, its exponent
/// is infinite, which no anchor's is (an infinite or NaN temperature takes the direct path), and
/// two empty memos compare equal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViscosityMemo {
    /// `-k (T_a - T_ref)` [-].
    pub exponent: f64,
    /// Its exponential [-].
    pub factor: f64,
}

impl Default for ViscosityMemo {
    fn default() -> Self {
        ViscosityMemo {
            exponent: f64::INFINITY,
            factor: 0.0,
        }
    }
}
