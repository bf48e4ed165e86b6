//! How far a run's modelling assumptions hold, reported in its summary.

use crate::parts::chassis::ONE_WAY_SHARE_LIMIT;
use crate::plant::model::Model;
use crate::road::track_pad::MAX_CONTACT_SLOPE;
use crate::scenario::registry::key;
use crate::scenario::Coupling;

/// How far a run's assumptions hold (copied into its summary).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Validity {
    /// One-way coupling with a simulated chassis: the arm's share of the pitch inertia about O [-].
    pub one_way_arm_inertia_share: Option<f64>,
    /// Warnings about the run's validity (empty when there are none).
    pub warnings: Vec<String>,
}

/// The validity report of `model`: for one-way coupling with a simulated chassis the arm's share
/// of the pitch inertia about O, and a warning above [`ONE_WAY_SHARE_LIMIT`].
pub fn validity(model: &Model) -> Validity {
    let mut s = Validity::default();
    let track = &model.track;
    if track.max_slope > MAX_CONTACT_SLOPE {
        let (what, change) = if track.length > 0.0 {
            (
                "track pad",
                format!(
                    "lengthen {} or lower the road's steps",
                    key::CHASSIS_TRACK_PAD_LENGTH
                ),
            )
        } else if model.plant.has_arm() {
            (
                "rigid wheel",
                format!(
                    "set a track pad ({}) or lower the road's steps",
                    key::CHASSIS_TRACK_PAD_LENGTH
                ),
            )
        } else {
            // the two-mass oscillator's wheel has no pad: only a larger wheel rolls over more gently
            (
                "rigid wheel",
                format!(
                    "enlarge {} or lower the road's steps",
                    key::QUARTER_CAR_WHEEL_RADIUS
                ),
            )
        };
        s.warnings.push(format!(
            "the {what} meets the road at a slope of {:.2} (above {MAX_CONTACT_SLOPE}): the horizontal contact \
             force, about F_z times the slope, would exceed the vertical one, and the constant-speed model with \
             vertical contact leaves it out; {change}",
            track.max_slope
        ));
    }
    let simulated_chassis = model.plant.simulates_chassis(model.motion.is_some());
    if simulated_chassis && model.coupling == Coupling::OneWay {
        let share = model.chassis.arm_inertia_share();
        s.one_way_arm_inertia_share = Some(share);
        if share > ONE_WAY_SHARE_LIMIT {
            s.warnings.push(format!(
                "one-way coupling: the arm's masses are {:.0} % of the pitch inertia about the hull's CG (more \
                 than {:.0} %), so leaving out their reaction on the hull misstates |dC| and the dampers' effect; \
                 use sim.coupling = \"two-way\"",
                100.0 * share,
                100.0 * ONE_WAY_SHARE_LIMIT
            ));
        }
    }
    s
}

/// Overrides that scale the default chassis by `k` (hull mass and inertia, wheel masses,
/// suspension and track stiffness and damping): the same hull motion over a step, with the arm a
/// `1/k` smaller part of it. The one-way study (`mrarm report coupling`) and its test use them.
pub fn scaled_chassis(k: f64) -> Vec<String> {
    let c = crate::scenario::Chassis::default();
    [
        ("mass", c.mass),
        ("pitch_inertia", c.pitch_inertia),
        ("wheel_mass", c.wheel_mass),
        ("suspension_stiffness", c.suspension_stiffness),
        ("suspension_damping", c.suspension_damping),
        ("track_stiffness", c.track_stiffness),
        ("track_damping", c.track_damping),
    ]
    .iter()
    .map(|(name, v)| format!("chassis.{name}={}", v * k))
    .collect()
}
