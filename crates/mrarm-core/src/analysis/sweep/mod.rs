//! Parameter grids for sweeps (docs/model.md §10): any scenario keys over a grid, any metric
//! out. The grid and one point's evaluation live here; the command line runs points in parallel,
//! the app on threads (desktop) or Web Workers (browser). [`keys`] says which keys a sweep
//! offers, [`table`] holds the results as they come in.

pub mod keys;
pub mod table;

use crate::error::{SimError, SimResult};
use crate::numerics::math::round_sig;
use crate::plant::model::{Model, ReadFile};
use crate::run::metrics::Summary;
use crate::run::run;
use crate::run::summary_metrics::{self, METRICS};
use crate::scenario::Scenario;

/// One swept key: `KEY=START:STOP:N`.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// The dotted scenario key.
    pub key: String,
    /// The values, `N` evenly spaced from START to STOP.
    pub values: Vec<f64>,
}

impl Axis {
    /// Parses `KEY=START:STOP:N` (N >= 1; N = 1 takes START).
    pub fn parse(spec: &str) -> SimResult<Axis> {
        let bad = |reason: &str| SimError::Axis {
            given: spec.to_string(),
            reason: format!("{reason}; expected KEY=START:STOP:N, e.g. terrain.height=0.02:0.06:5"),
        };
        let (key, range) = spec.split_once('=').ok_or_else(|| bad("no `=`"))?;
        let parts: Vec<&str> = range.split(':').collect();
        if parts.len() != 3 {
            return Err(bad("the range needs three parts"));
        }
        let start: f64 = parts[0]
            .trim()
            .parse()
            .map_err(|_| bad("START is not a number"))?;
        let stop: f64 = parts[1]
            .trim()
            .parse()
            .map_err(|_| bad("STOP is not a number"))?;
        let n: usize = parts[2]
            .trim()
            .parse()
            .map_err(|_| bad("N is not a whole number"))?;
        if !(1..=10_000).contains(&n) || !start.is_finite() || !stop.is_finite() {
            return Err(bad("N must be 1 to 10000 and the bounds finite"));
        }
        Axis::new(key.trim(), start, stop, n)
    }

    /// `n` values evenly spaced from `start` to `stop` (n = 1 takes `start`), as
    /// `KEY=START:STOP:N` gives them: the ends as given, the values between them to
    /// [`GRID_DIGITS`] significant digits, so that a grid between decimal bounds runs (and
    /// prints) the decimals, 0.03 and not 0.030000000000000002.
    pub fn new(key: &str, start: f64, stop: f64, n: usize) -> SimResult<Axis> {
        if !(1..=10_000).contains(&n) || !start.is_finite() || !stop.is_finite() {
            return Err(SimError::invalid(
                key,
                format!("{start}:{stop}:{n}"),
                "1 to 10000 values between finite bounds",
            ));
        }
        let values = (0..n)
            .map(|i| match i {
                0 => start,
                _ if i + 1 == n => stop,
                _ => {
                    let f = i as f64 / (n - 1) as f64;
                    round_sig(start * (1.0 - f) + stop * f, GRID_DIGITS)
                }
            })
            .collect();
        Ok(Axis {
            key: key.to_string(),
            values,
        })
    }
}

/// Significant digits [-] of a grid's values between its ends ([`Axis::new`]): far finer than
/// any of its 10,000 steps, far coarser than the rounding of the spacing's arithmetic.
pub const GRID_DIGITS: usize = 12;

/// Refuses a grid of more than [`crate::budget::MAX_SWEEP_POINTS`] points before any is
/// built.
pub fn check_size(axes: &[Axis]) -> SimResult<()> {
    let points: f64 = axes.iter().map(|a| a.values.len() as f64).product();
    let spec: Vec<String> = axes
        .iter()
        .map(|a| format!("{} x {}", a.key, a.values.len()))
        .collect();
    crate::budget::within(
        "--param",
        spec.join(", "),
        "sweep points",
        points,
        crate::budget::MAX_SWEEP_POINTS,
        "use fewer values per axis",
    )
}

/// All grid points, the last axis varying fastest: the overrides of each point.
pub fn grid(axes: &[Axis]) -> Vec<Vec<(String, f64)>> {
    let mut points = vec![vec![]];
    for axis in axes {
        let mut next = Vec::with_capacity(points.len() * axis.values.len());
        for p in &points {
            for &v in &axis.values {
                let mut q = p.clone();
                q.push((axis.key.clone(), v));
                next.push(q);
            }
        }
        points = next;
    }
    points
}

/// The `KEY=VALUE` overrides of one grid point.
pub fn point_overrides(point: &[(String, f64)]) -> Vec<String> {
    point.iter().map(|(k, v)| format!("{k}={v:?}")).collect()
}

/// Runs one grid point of `base` and returns its summary.
pub fn run_point(base: &Scenario, point: &[(String, f64)], read: ReadFile) -> SimResult<Summary> {
    run_overrides(base, &point_overrides(point), read)
}

/// Runs `base` with `KEY=VALUE` overrides and returns its summary.
pub fn run_overrides(base: &Scenario, overrides: &[String], read: ReadFile) -> SimResult<Summary> {
    let s = base.with_overrides(overrides)?;
    Ok(run(Model::build(&s, read)?, false, &mut |_| {})?.summary)
}

/// Runs many points (each a list of `KEY=VALUE` overrides of `base`) in parallel on all cores
/// and returns each point's `metrics`, in the points' order; `on_done` is called after each run.
#[cfg(feature = "parallel")]
pub fn run_points(
    base: &Scenario,
    points: &[Vec<String>],
    metrics: &[String],
    read: &(dyn Fn(&str) -> SimResult<String> + Sync),
    on_done: &(dyn Fn() + Sync),
) -> Vec<SimResult<Vec<f64>>> {
    use rayon::prelude::*;
    points
        .par_iter()
        .map(|p| {
            let r = point_metrics(base, p, metrics, read);
            on_done();
            r
        })
        .collect()
}

/// Runs one point (`KEY=VALUE` overrides of `base`) and returns its `metrics` in order: what
/// every front end runs per point (the command line, the app's threads and its Web Workers).
pub fn point_metrics(
    base: &Scenario,
    overrides: &[String],
    metrics: &[String],
    read: ReadFile,
) -> SimResult<Vec<f64>> {
    let s = run_overrides(base, overrides, read)?;
    metrics.iter().map(|m| metric(&s, m)).collect()
}

/// The summary metric `name` of `summary` (NaN where the run does not define it); the error
/// lists the metrics ([`crate::run::summary_metrics::METRICS`]).
pub fn metric(summary: &Summary, name: &str) -> SimResult<f64> {
    match summary_metrics::find(name) {
        Some(m) => Ok((m.get)(summary).unwrap_or(f64::NAN)),
        None => Err(SimError::invalid(
            "--metric",
            name,
            format!(
                "a summary name: {}",
                METRICS
                    .iter()
                    .map(|m| m.name)
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_listed_metric_is_a_summary_name() {
        let s = Summary {
            rms_body_acc: Some(1.0),
            f_zef: Some(2.0),
            ..Default::default()
        };
        for m in METRICS {
            assert!(metric(&s, m.name).is_ok(), "{}", m.name);
        }
        assert!(metric(&s, "rms_nothing").is_err());
    }

    #[test]
    fn axis_new_spaces_values_evenly_and_refuses_bad_counts() {
        use crate::scenario::registry::key::ARM_C1;
        let a = Axis::new(ARM_C1, 1000.0, 3000.0, 3).unwrap();
        assert_eq!(a.values, vec![1000.0, 2000.0, 3000.0]);
        assert_eq!(Axis::new(ARM_C1, 5.0, 9.0, 1).unwrap().values, vec![5.0]);
        assert!(Axis::new(ARM_C1, 0.0, f64::NAN, 3).is_err());
        assert!(Axis::new(ARM_C1, 0.0, 1.0, 0).is_err());
        assert_eq!(Axis::parse(&format!("{ARM_C1} = 1000:3000:3")).unwrap(), a);
    }

    /// Between decimal bounds the values are the decimals (their arithmetic alone gives
    /// 0.030000000000000002 for the middle of 0.01 and 0.05), and the ends are as given.
    #[test]
    fn a_grid_between_decimals_runs_the_decimals() {
        use crate::scenario::registry::key::TERRAIN_HEIGHT;
        let a = Axis::parse(&format!("{TERRAIN_HEIGHT}=0.01:0.05:3")).unwrap();
        assert_eq!(a.values, vec![0.01, 0.03, 0.05]);
        let b = Axis::new(TERRAIN_HEIGHT, 0.02, 0.06, 5).unwrap();
        assert_eq!(b.values, vec![0.02, 0.03, 0.04, 0.05, 0.06]);
        assert_eq!(
            point_overrides(&[(TERRAIN_HEIGHT.to_string(), a.values[1])]),
            vec![format!("{TERRAIN_HEIGHT}=0.03")]
        );
        // ends with more digits than the grid's stay as given; the values between them are
        // within the grid's digits of the even spacing
        let (start, stop) = (0.123456789012345, 0.923456789012345);
        let c = Axis::new(TERRAIN_HEIGHT, start, stop, 4).unwrap();
        assert_eq!((c.values[0], c.values[3]), (start, stop));
        for (i, v) in c.values.iter().enumerate() {
            let even = start + (stop - start) * i as f64 / 3.0;
            assert!((v - even).abs() <= 1e-12 * even, "{i}: {v} {even}");
        }
    }

    /// A malformed axis names the option it came with.
    #[test]
    fn a_bad_axis_says_param() {
        let e = Axis::parse("terrain.height=0:0.1:0").unwrap_err();
        assert!(matches!(e, SimError::Axis { .. }), "{e:?}");
        let text = e.to_string();
        assert!(
            text.starts_with("--param terrain.height=0:0.1:0: N must be"),
            "{text}"
        );
    }
}
