//! The semi-active control laws (docs/model.md §7), as pure functions of what the controller
//! knows about each damper. A law only chooses a current: the damper's own model sets the sign
//! of its force, which always opposes the damper's motion, so no law can make it do positive work.

/// A semi-active control law (docs/model.md §7).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Law {
    /// Constant per-damper currents (also the passive off and on cases).
    Constant,
    /// Karnopp's skyhook: damp when the absolute rate of the body above the damper and the
    /// damper's relative rate agree in sign.
    Skyhook,
    /// Groundhook: damp the body below the damper.
    Groundhook,
    /// Blend of skyhook and groundhook forces.
    Hybrid,
    /// Clipped feedback on the end-effector deviation `dC`.
    Feedback,
    /// Current pulses of a set width and period.
    Pulse,
}

/// On-off or continuous semi-active laws.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Switching {
    /// Full current when the law asks for damping, none otherwise.
    OnOff,
    /// The current that brings the damper force closest to the law's force.
    Continuous,
}

/// What the controller knows about one damper at a sample (from the measured sensors).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DamperView {
    /// Extension rate of the damper [m/s].
    pub rate: f64,
    /// Lever `dL/dq` from the joint rate to the extension rate [m/rad] (1 for a straight damper).
    pub lever: f64,
    /// Absolute rate of the body the rod acts on [rad/s or m/s] (link AB for joint A).
    pub upper: f64,
    /// Absolute rate of the body the damper sits on [rad/s or m/s] (the hull for joint A).
    pub lower: f64,
    /// Generalised force on the damper's coordinate that the `feedback` law asks for [N m or N].
    pub feedback: f64,
}

/// Gains of the laws.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains {
    /// On-off or continuous.
    pub switching: Switching,
    /// Skyhook damping.
    pub skyhook: f64,
    /// Groundhook damping.
    pub groundhook: f64,
    /// Skyhook share of the hybrid law.
    pub alpha: f64,
}

/// Rates [m/s or rad/s] that the switching decisions take for rest. A robot standing still moves
/// by rounding alone (its joints by about 1e-19 rad on the flat approach of the default preset),
/// and the signs of such rates would switch an on-off law's current on and off at random (about
/// 30 W of coil power on that approach, which moved by 10 % with the order of a product). The
/// smallest motion the outputs resolve, 1 nm at 10 Hz, has rates near 1e-7.
pub const REST_RATE: f64 = 1e-12;

/// The sign of a rate for the switching decisions: 0 at rest (below [`REST_RATE`]).
#[inline]
fn sign_beyond_rest(rate: f64) -> f64 {
    if rate.abs() <= REST_RATE {
        0.0
    } else {
        rate.signum()
    }
}

/// The damper force [N] (> 0 resisting extension) a law asks for; 0 where it asks for none, and
/// wherever the damper or the body the law watches is at rest ([`REST_RATE`]).
#[inline]
pub fn desired_force(law: Law, g: &Gains, d: &DamperView) -> f64 {
    let rate = sign_beyond_rest(d.rate);
    let sky = if sign_beyond_rest(d.upper) * rate > 0.0 {
        g.skyhook * d.upper / d.lever
    } else {
        0.0
    };
    let ground = if sign_beyond_rest(d.lower) * rate < 0.0 {
        -g.groundhook * d.lower / d.lever
    } else {
        0.0
    };
    match law {
        Law::Skyhook => sky,
        Law::Groundhook => ground,
        Law::Hybrid => g.alpha * sky + (1.0 - g.alpha) * ground,
        // tau = -R lever, so the requested generalised force needs R = -tau / lever
        Law::Feedback => -d.feedback / d.lever,
        Law::Constant | Law::Pulse => 0.0,
    }
}

/// Whether a force is one the damper can deliver: it must oppose the damper's motion, and a
/// damper at rest ([`REST_RATE`]) is asked for none.
#[inline]
pub fn is_dissipative(force: f64, rate: f64) -> bool {
    force * sign_beyond_rest(rate) > 0.0
}

/// Current of the `pulse` law at time `t` [s].
#[inline]
pub fn pulse(t: f64, current: f64, period: f64, width: f64) -> f64 {
    // `t.rem_euclid(period)` as the standard library defines it (which `no_std` lacks)
    let r = t % period;
    let phase = if r < 0.0 { r + period.abs() } else { r };
    if phase < width {
        current
    } else {
        0.0
    }
}
