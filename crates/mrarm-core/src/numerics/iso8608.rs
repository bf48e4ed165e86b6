//! ISO 8608 random road profiles: displacement PSD `G_d(n) = G_d(n0) (n / n0)^-2`,
//! `n0 = 0.1` cycles/m, synthesised as a sum of cosines with seeded random phases.

use crate::numerics::math::Libm;
use crate::numerics::random::{seeded, unit};

/// Reference spatial frequency `n0` [cycles/m].
pub const N0: f64 = 0.1;
/// Lowest synthesised spatial frequency [cycles/m] (ISO 8608 range starts at 0.011).
pub const N_MIN: f64 = 0.011;
/// Highest synthesised spatial frequency [cycles/m] (wavelength 0.1 m; the wheel filters shorter).
pub const N_MAX: f64 = 10.0;
/// Number of cosine components.
pub const COMPONENTS: usize = 600;

/// The ISO 8608 road classes, best first.
pub const CLASSES: [&str; 8] = ["A", "B", "C", "D", "E", "F", "G", "H"];

/// Geometric-mean `G_d(n0)` [m^3] of ISO 8608 class `A`..`H` (16e-6 m^3 for A, x4 per class).
pub fn class_roughness(class: &str) -> Option<f64> {
    let c = class.trim().to_ascii_uppercase();
    let k = CLASSES.iter().position(|&n| n == c)?;
    Some(16e-6 * 4f64.powi(k as i32))
}

/// Samples the profile at `x_lo + i dx`, `i = 0..count`, relative to the road's start `x_start`
/// (0 before it, faded in over the first metre). Same seed, same road.
pub fn synthesize(gd0: f64, seed: u64, x_start: f64, x_lo: f64, dx: f64, count: usize) -> Vec<f64> {
    let mut rng = seeded(seed);
    let mut z = vec![0.0; count];
    let dn = (N_MAX - N_MIN) / COMPONENTS as f64;
    for k in 0..COMPONENTS {
        let n = N_MIN + (k as f64 + 0.5) * dn;
        let amp = (2.0 * gd0 * (n / N0).powi(-2) * dn).sqrt();
        let phase = unit(&mut rng) * std::f64::consts::TAU;
        let w = std::f64::consts::TAU * n;
        // rotate a phasor instead of calling cos for every sample
        let (mut s, mut c) = (w * (x_lo - x_start) + phase).lsin_cos();
        let (sd, cd) = (w * dx).lsin_cos();
        for zi in z.iter_mut() {
            *zi += amp * c;
            let c2 = c * cd - s * sd;
            s = s * cd + c * sd;
            c = c2;
        }
    }
    for (i, zi) in z.iter_mut().enumerate() {
        let u = x_lo + i as f64 * dx - x_start;
        *zi *= if u <= 0.0 {
            0.0
        } else if u < 1.0 {
            0.5 - 0.5 * (std::f64::consts::PI * u).lcos()
        } else {
            1.0
        };
    }
    z
}
