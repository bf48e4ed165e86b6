//! How far a run's modelling assumptions hold, reported in its summary.

use crate::sim::chassis::ONE_WAY_SHARE_LIMIT;
use crate::sim::metrics::Summary;
use crate::sim::model::Model;
use crate::sim::scenario::Coupling;

/// A summary holding only the validity report of `model`: for one-way coupling with a simulated
/// chassis the arm's share of the pitch inertia about O, and a warning above
/// [`ONE_WAY_SHARE_LIMIT`].
pub fn validity(model: &Model) -> Summary {
    let mut s = Summary::default();
    let simulated_chassis =
        model.motion.is_none() && matches!(model.plant, crate::sim::plant::Plant::Robot);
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
