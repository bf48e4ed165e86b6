//! The result of a sweep as it comes in: the grid's points in order, each point's metrics or
//! its error once it has run, the range of a metric over the points that ran, and the CSV that
//! `mrarm sweep --out` writes (the keys, the metrics, then `error`).

use super::{grid, point_overrides, Axis};

/// One point's outcome: its metrics in the table's order, or why it has none.
pub type PointResult = Result<Vec<f64>, String>;

/// A sweep's grid and the results that have arrived.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepTable {
    /// The swept keys with their values.
    pub axes: Vec<Axis>,
    /// The metrics of each point, by summary name (`rms_dC`).
    pub metrics: Vec<String>,
    /// The grid's points (the last axis varies fastest).
    pub points: Vec<Vec<(String, f64)>>,
    /// Each point's outcome; `None` until it has run.
    pub results: Vec<Option<PointResult>>,
}

impl SweepTable {
    /// An empty table of the grid of `axes`.
    pub fn new(axes: Vec<Axis>, metrics: Vec<String>) -> SweepTable {
        let points = grid(&axes);
        let results = vec![None; points.len()];
        SweepTable {
            axes,
            metrics,
            points,
            results,
        }
    }

    /// Number of grid points.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Whether the grid has no points.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// The `KEY=VALUE` overrides of point `i`.
    pub fn overrides(&self, i: usize) -> Vec<String> {
        self.points.get(i).map_or(vec![], |p| point_overrides(p))
    }

    /// Records point `i`'s outcome; a metric that is not a finite number (a metric the run does
    /// not define, e.g. `F_zef` with measured motion) makes it an error naming the metric.
    pub fn set(&mut self, i: usize, r: PointResult) {
        let r = r.and_then(|v| match v.iter().position(|x| !x.is_finite()) {
            Some(m) => Err(format!(
                "{} is not defined for this run",
                self.metrics.get(m).map_or("the metric", String::as_str)
            )),
            None => Ok(v),
        });
        if let Some(slot) = self.results.get_mut(i) {
            *slot = Some(r);
        }
    }

    /// Points that have run (with a value or an error).
    pub fn done(&self) -> usize {
        self.results.iter().filter(|r| r.is_some()).count()
    }

    /// Points that have run and failed.
    pub fn failed(&self) -> usize {
        self.results
            .iter()
            .filter(|r| matches!(r, Some(Err(_))))
            .count()
    }

    /// Metric `m` of point `i`, if it has run and has it.
    pub fn value(&self, i: usize, m: usize) -> Option<f64> {
        match self.results.get(i)? {
            Some(Ok(v)) => v.get(m).copied(),
            _ => None,
        }
    }

    /// The error of point `i`, if it failed.
    pub fn error(&self, i: usize) -> Option<&str> {
        match self.results.get(i)? {
            Some(Err(e)) => Some(e),
            _ => None,
        }
    }

    /// The smallest and largest value of metric `m` over the points that have it.
    pub fn range(&self, m: usize) -> Option<(f64, f64)> {
        (0..self.len())
            .filter_map(|i| self.value(i, m))
            .fold(None, |acc, v| match acc {
                None => Some((v, v)),
                Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
            })
    }

    /// The table as CSV, as `mrarm sweep --out` writes it: a header of the keys, the metrics and
    /// `error`; one row per point with its values; a failed point has empty metrics and its
    /// error, a point that has not run (a cancelled sweep) the error `not run`.
    pub fn csv(&self) -> String {
        let mut w = csv::Writer::from_writer(Vec::new());
        let header = self
            .axes
            .iter()
            .map(|a| a.key.clone())
            .chain(self.metrics.iter().cloned())
            .chain(["error".to_string()]);
        let _ = w.write_record(header);
        for (p, r) in self.points.iter().zip(&self.results) {
            let mut row: Vec<String> = p.iter().map(|(_, v)| format!("{v}")).collect();
            match r {
                Some(Ok(values)) => {
                    row.extend(values.iter().map(|v| format!("{v}")));
                    row.push(String::new());
                }
                Some(Err(e)) => {
                    row.extend(self.metrics.iter().map(|_| String::new()));
                    row.push(e.clone());
                }
                None => {
                    row.extend(self.metrics.iter().map(|_| String::new()));
                    row.push("not run".into());
                }
            }
            let _ = w.write_record(row);
        }
        String::from_utf8(w.into_inner().unwrap_or_default()).unwrap_or_default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table() -> SweepTable {
        SweepTable::new(
            vec![
                Axis::parse("terrain.height=0.02:0.04:2").unwrap(),
                Axis::parse("control.current1=0:2:3").unwrap(),
            ],
            vec![crate::run::summary_metrics::RMS_D_C.into()],
        )
    }

    #[test]
    fn grid_order_last_axis_fastest_and_overrides_per_point() {
        let t = table();
        assert_eq!(t.len(), 6);
        assert_eq!(
            t.overrides(4),
            vec!["terrain.height=0.04", "control.current1=1.0"]
        );
        assert!(t.overrides(6).is_empty());
    }

    #[test]
    fn range_counts_only_points_with_values_and_non_finite_is_an_error() {
        let mut t = table();
        assert_eq!(t.range(0), None);
        t.set(0, Ok(vec![0.5]));
        t.set(3, Ok(vec![-1.5]));
        t.set(1, Err("diverged at t = 1 s".into()));
        t.set(2, Ok(vec![f64::NAN]));
        assert_eq!(t.range(0), Some((-1.5, 0.5)));
        assert_eq!((t.done(), t.failed()), (4, 2));
        assert_eq!(t.error(2), Some("rms_dC is not defined for this run"));
        assert_eq!(t.value(3, 0), Some(-1.5));
        assert_eq!(t.value(5, 0), None);
    }

    #[test]
    fn csv_has_the_command_lines_columns_with_errors_quoted() {
        let mut t = table();
        t.set(0, Ok(vec![0.012_5]));
        t.set(1, Err("bad, very bad".into()));
        let csv = t.csv();
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines[0], "terrain.height,control.current1,rms_dC,error");
        assert_eq!(lines[1], "0.02,0,0.0125,");
        assert_eq!(lines[2], "0.02,1,,\"bad, very bad\"");
        assert_eq!(lines[3], "0.02,2,,not run");
        assert_eq!(lines.len(), 7);
    }
}
