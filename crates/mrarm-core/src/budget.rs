//! Bounds on the work and memory of one command, checked before any of it is done: a model, a
//! run, a road grid, a sweep, a rig test or a frequency response that would exceed them is
//! refused with the estimate and the keys to change (issue: every input finishes or is refused).
//! The limits are documented in docs/scenario.md beside the keys they constrain.

use crate::error::{SimError, SimResult};

/// Smallest integration step [s]: a model that needs less is refused as too stiff.
pub const MIN_DT: f64 = 1e-6;
/// Most integration steps of one run (about a minute of computing on one core).
pub const MAX_STEPS: f64 = 2.0e8;
/// Most output samples of one run that goes to disk or only into metrics.
pub const MAX_SAMPLES: f64 = 5.0e7;
/// Most output samples a run keeps in memory (about 2 GB).
pub const MAX_KEPT_SAMPLES: f64 = 4.0e6;
/// Most nodes of a tabulated road.
pub const MAX_ROAD_NODES: f64 = 2.0e7;
/// Most operations to tabulate a road (nodes times the work per node).
pub const MAX_ROAD_WORK: f64 = 2.0e9;
/// Most points of a sweep.
pub const MAX_SWEEP_POINTS: f64 = 1.0e6;
/// Most integration steps of a damper-rig test, or of all runs of a stepped-sine response.
pub const MAX_RIG_STEPS: f64 = 2.0e8;

/// Refuses `estimate` above `limit`: the error names `key` with its `value`, says what the
/// estimate counts and which keys to change.
pub fn within(
    key: &str,
    value: impl std::fmt::Display,
    what: &str,
    estimate: f64,
    limit: f64,
    change: &str,
) -> SimResult<()> {
    if estimate.is_finite() && estimate <= limit {
        return Ok(());
    }
    Err(SimError::invalid(
        key,
        value,
        format!("at most {limit:.0e} {what}, this needs {estimate:.2e}; {change}"),
    ))
}
