//! The automatic step's motion-dependent part. A Bouc-Wen damper's evolutionary variable decays at
//! a rate that grows with the relative velocity across its hysteretic element (about
//! `2 sqrt(A (gamma + beta)) |x' - y'|` near saturation, 93 500 1/m times the speed for Spencer's
//! prototype), so a fixed step is either far too small at rest or too large in a fast stroke. The
//! driver shortens each automatic step so that `rate * dt <= STIFF_RATE_DT` for every damper.

use crate::numerics::math::at_least;
use crate::plant::model::Model;
use crate::plant::Probe;

/// Largest product of a damper's local decay rate and the step [-] (RK4's real-axis stability
/// limit is 2.79; 0.5 keeps rms and peak |dC| of the default robot with Bouc-Wen dampers within
/// 0.5 % of a 1e-5 s reference, `tests/core/damper_details.rs`).
pub const STIFF_RATE_DT: f64 = 0.5;

/// Smallest step the limit may impose [s]: below it a run is better refused by divergence than
/// slowed to a crawl.
pub const MIN_STEP: f64 = 1e-7;

/// The step [s] to take from the state whose evaluation is `p`: the model's `dt`, shortened by the
/// dampers' local rates when the step is automatic.
pub fn step_limit(model: &Model, p: &Probe) -> f64 {
    if !model.adaptive {
        return model.dt;
    }
    let rate = p
        .damper
        .iter()
        .map(|d| d.stiffness_rate)
        .fold(0.0, |m, r| at_least(r, m));
    if rate > 0.0 {
        model.dt.min(at_least(STIFF_RATE_DT / rate, MIN_STEP))
    } else {
        model.dt
    }
}
