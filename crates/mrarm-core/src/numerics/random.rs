//! The core's random numbers: a seeded PCG generator and the few distributions the core draws
//! (the ISO 8608 road's phases, sensor noise). The same seed gives the same numbers everywhere,
//! native and wasm.

use crate::numerics::math::Libm;
use rand_core::{Rng, SeedableRng};
pub use rand_pcg::Pcg64;

/// A generator seeded with `seed`.
pub fn seeded(seed: u64) -> Pcg64 {
    Pcg64::seed_from_u64(seed)
}

/// Uniform number in [0, 1) from 53 random bits.
pub fn unit(rng: &mut Pcg64) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// Uniform number in (0, 1): the centre of one of 2^53 equal cells (never 0, so its logarithm
/// is finite).
pub fn open_unit(rng: &mut Pcg64) -> f64 {
    ((rng.next_u64() >> 11) as f64 + 0.5) * (1.0 / (1u64 << 53) as f64)
}

/// A standard normal number (Box-Muller).
pub fn gaussian(rng: &mut Pcg64) -> f64 {
    let (a, b) = (open_unit(rng), open_unit(rng));
    (-2.0 * a.lln()).sqrt() * (std::f64::consts::TAU * b).lcos()
}
