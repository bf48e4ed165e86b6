//! MR fluids: yield stress versus field, viscosity (paper Fig. 8; docs/model.md §6.1).

use crate::numerics::math::Libm;

/// Highest field [A/m] of a yield-stress curve as `mrarm fluid` and the damper lab plot it
/// (past the saturation near 200 kA/m, paper Fig. 8).
pub const CURVE_H_MAX: f64 = 300e3;

/// A named magnetorheological fluid.
#[derive(Clone, Debug, PartialEq)]
pub struct Fluid {
    /// Name as used in scenario files.
    pub name: &'static str,
    /// Iron volume fraction `phi` [-].
    pub volume_fraction: f64,
    /// Carrier-plus-particles plastic viscosity at 40 degC [Pa s].
    pub viscosity_40: f64,
    /// Density [kg/m^3].
    pub density: f64,
    /// Saturation yield stress `271700 phi^1.5239` [Pa], filled in by [`Fluid::by_name`].
    tau_sat: f64,
}

/// Carlson's fit `tau_y = 271700 phi^1.5239 tanh(6.33e-6 H)` (Carlson, "MR fluid design", LORD),
/// coefficient [Pa].
const CARLSON_COEFF: f64 = 271_700.0;
/// Exponent of the volume fraction in Carlson's fit [-].
const CARLSON_EXP: f64 = 1.5239;
/// Field scale of the tanh saturation [m/A].
const CARLSON_FIELD: f64 = 6.33e-6;

/// The fluids known by name. MRF-132DG is the default; the others are LORD's sister fluids
/// (volume fractions and 40 degC viscosities from their data sheets).
const FLUIDS: [Fluid; 3] = [
    Fluid {
        name: "MRF-132DG",
        volume_fraction: 0.32,
        viscosity_40: 0.112,
        density: 3050.0,
        tau_sat: 0.0,
    },
    Fluid {
        name: "MRF-122EG",
        volume_fraction: 0.22,
        viscosity_40: 0.042,
        density: 2380.0,
        tau_sat: 0.0,
    },
    Fluid {
        name: "MRF-140CG",
        volume_fraction: 0.40,
        viscosity_40: 0.280,
        density: 3640.0,
        tau_sat: 0.0,
    },
];

impl Fluid {
    /// Looks a fluid up by name (case-insensitive).
    pub fn by_name(name: &str) -> Option<Fluid> {
        FLUIDS
            .iter()
            .find(|f| f.name.eq_ignore_ascii_case(name))
            .map(|f| Fluid {
                tau_sat: CARLSON_COEFF * f.volume_fraction.lpowf(CARLSON_EXP),
                ..f.clone()
            })
    }

    /// Names of all known fluids.
    pub fn names() -> Vec<&'static str> {
        FLUIDS.iter().map(|f| f.name).collect()
    }

    /// Saturation yield stress, the limit of `tau_y` for large fields [Pa].
    pub fn tau_saturation(&self) -> f64 {
        self.tau_sat
    }

    /// Yield stress `tau_y(H)` [Pa] at field `h` [A/m] (negative fields act like positive ones).
    pub fn yield_stress(&self, h: f64) -> f64 {
        self.tau_saturation() * (CARLSON_FIELD * h.abs()).ltanh()
    }

    /// [`Fluid::yield_stress`], reusing the hyperbolic tangent that `memo` holds when the field is
    /// the one it was computed for (the same bits as without it).
    pub fn yield_stress_memo(&self, h: f64, memo: &mut YieldMemo) -> f64 {
        let a = CARLSON_FIELD * h.abs();
        if memo.argument.to_bits() != a.to_bits() {
            *memo = YieldMemo {
                argument: a,
                tanh: a.ltanh(),
            };
        }
        self.tau_saturation() * memo.tanh
    }
}

/// The last field of [`Fluid::yield_stress_memo`] and its saturation curve. Empty, its argument
/// is -1, which no field gives (the argument is `|H|` scaled, or NaN), and two empty memos
/// compare equal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct YieldMemo {
    /// `CARLSON_FIELD |H|` [-].
    pub argument: f64,
    /// Its hyperbolic tangent [-].
    pub tanh: f64,
}

impl Default for YieldMemo {
    fn default() -> Self {
        YieldMemo {
            argument: -1.0,
            tanh: 0.0,
        }
    }
}

impl Default for Fluid {
    /// MRF-132DG, the model card's default fluid.
    fn default() -> Self {
        Fluid::by_name(FLUIDS[0].name).unwrap_or_else(|| FLUIDS[0].clone())
    }
}

/// Serde adapter: a fluid is written and read by its name; an unknown name is an error listing
/// the known ones.
pub mod by_name {
    use super::Fluid;
    use serde::{Deserialize, Deserializer, Serializer};

    /// Writes the fluid's name.
    pub fn serialize<S: Serializer>(f: &Fluid, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(f.name)
    }

    /// Reads a fluid by name (case-insensitive).
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Fluid, D::Error> {
        let name = String::deserialize(d)?;
        Fluid::by_name(&name).ok_or_else(|| {
            serde::de::Error::custom(format!(
                "unknown fluid \"{name}\": expected one of {}",
                Fluid::names().join(", ")
            ))
        })
    }
}
