//! What one evaluation of the right-hand side leaves for the outputs and the controller
//! (scratch, recomputed from the state on demand).

use crate::damper::mount::MountState;
use crate::damper::DamperOutput;
use crate::parts::motion::BaseMotion;
use crate::state::MAX_WHEELS;

/// Intermediate quantities of one evaluation (scratch; recomputed from the state on demand).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Probe {
    /// Base motion of hinge A and pitch (z_A as displacement from its static height).
    pub base: BaseMotion,
    /// World x of the hull's CG [m].
    pub x_hull: f64,
    /// Hull heave [m].
    pub z_hull: f64,
    /// Total contact force per station `F_zi` [N] (static loads with prescribed motion).
    pub contact: [f64; MAX_WHEELS],
    /// `(sin, cos)` of the hull pitch (simulated or prescribed).
    pub theta_sc: (f64, f64),
    /// `(sin, cos)` of the joint deviations.
    pub q_sc: [(f64, f64); 2],
    /// Joint deviations [rad].
    pub q: [f64; 2],
    /// Joint rates [rad/s].
    pub dq: [f64; 2],
    /// Joint accelerations [rad/s^2].
    pub ddq: [f64; 2],
    /// Damper geometry.
    pub mount: [MountState; 2],
    /// Damper extension rates [m/s].
    pub damper_rate: [f64; 2],
    /// Damper forces and currents.
    pub damper: [DamperOutput; 2],
    /// The road under each station where the hull was (see [`RoadMemo`]).
    pub road: RoadMemo,
}

/// The contact height [m] and slope [-] under each station for the hull's CG at world x `x`
/// [m]: the road depends on the instant alone, and RK4 evaluates twice at each of two instants
/// of a step (its middle stages, then its last stage and the next step's first), so every other
/// evaluation reads the road from here. A memo serves one model (the road it was looked up on).
/// An empty memo (`x` infinite, the default) matches no hull's x of a run, which stays finite.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RoadMemo {
    /// The hull's world x [m] the memo holds the road for (infinite: none).
    pub x: f64,
    /// Contact height under each station [m].
    pub height: [f64; MAX_WHEELS],
    /// Slope of the contact height under each station [-].
    pub slope: [f64; MAX_WHEELS],
}

impl Default for RoadMemo {
    fn default() -> Self {
        RoadMemo {
            x: f64::INFINITY,
            height: [0.0; MAX_WHEELS],
            slope: [0.0; MAX_WHEELS],
        }
    }
}
