//! The plotted traces and their min/max envelope.
//!
//! A plot shows the traces of [`TRACES`] (in display units: mm, mrad) and any output column of
//! the model (docs/model.md §12, SI, the CSV's own table [`Column`]): trace `k` is `TRACES[k]`
//! for `k < TRACES.len()`, else column `k - TRACES.len()`. Besides the raw history the runner
//! keeps an [`Envelope`]: the window cut into [`BUCKETS`] buckets of equal duration, each holding
//! every trace's minimum and maximum with their times (the robot's 15 + 33 traces: 1024 buckets
//! of 48 x 4 numbers, 1.6 MB). A plot reads at most one point per sample while that is no
//! more than two per pixel column, and otherwise merges the buckets into one min/max pair per
//! column, so the work of a frame is bounded whatever the window and the output rate.

use mrarm_core::plant::{Column, Sample};
use mrarm_core::Model;
use std::collections::VecDeque;

/// One trace: its legend name and its value in a sample.
pub type Trace = (&'static str, fn(&Sample) -> f64);

/// Every trace that a plot can show.
pub const TRACES: &[Trace] = &[
    ("dC |.|", |s| s.d_c_abs() * 1e3),
    ("dC x", |s| s.d_c[0] * 1e3),
    ("dC z", |s| s.d_c[1] * 1e3),
    ("dB |.|", |s| s.d_b_abs() * 1e3),
    ("dB x", |s| s.d_b[0] * 1e3),
    ("dB z", |s| s.d_b[1] * 1e3),
    ("z_A [mm]", |s| s.z_a * 1e3),
    ("theta [mrad]", |s| s.theta * 1e3),
    ("R1", |s| s.r[0]),
    ("R2", |s| s.r[1]),
    ("I1", |s| s.i[0]),
    ("I2", |s| s.i[1]),
    ("body z_s [mm]", |s| s.q[0] * 1e3),
    ("wheel z_u [mm]", |s| s.q[1] * 1e3),
    ("body acc.", |s| s.body_acc),
];

/// The index of trace `name` in [`TRACES`].
pub fn trace(name: &str) -> usize {
    TRACES
        .iter()
        .position(|t| t.0 == name)
        .unwrap_or_else(|| panic!("no trace {name}"))
}

/// Buckets per window.
pub const BUCKETS: usize = 1024;

const N: usize = TRACES.len();

/// One bucket: per trace its minimum and maximum, each with the time it occurred.
#[derive(Clone, Debug)]
struct Bucket {
    t0: f64,
    t1: f64,
    min: Vec<(f64, f64)>,
    max: Vec<(f64, f64)>,
}

/// Every trace's minimum and maximum over buckets of `window / BUCKETS` seconds.
#[derive(Clone, Debug, Default)]
pub struct Envelope {
    width: f64,
    buckets: VecDeque<Bucket>,
    /// The model's output columns, traces `N..`.
    columns: Vec<Column>,
    /// Buckets that left the window, kept for their vectors.
    spare: Vec<Bucket>,
    values: Vec<(f64, f64)>,
}

impl Envelope {
    /// Starts empty for a window of `window` seconds, with the fixed traces only.
    pub fn new(window: f64) -> Envelope {
        Envelope {
            width: window / BUCKETS as f64,
            buckets: VecDeque::with_capacity(BUCKETS + 2),
            ..Envelope::default()
        }
    }

    /// Starts empty for a window of `window` seconds, with the fixed traces and every output
    /// column of `model`.
    pub fn for_model(window: f64, model: &Model) -> Envelope {
        Envelope {
            columns: model.plant.columns(model),
            ..Envelope::new(window)
        }
    }

    /// Number of traces: [`TRACES`], then the columns.
    pub fn traces(&self) -> usize {
        N + self.columns.len()
    }

    /// The output columns (traces `TRACES.len()..`).
    pub fn columns(&self) -> &[Column] {
        &self.columns
    }

    /// The trace of output column `name`, if the model has it.
    pub fn column_trace(&self, name: &str) -> Option<usize> {
        self.columns
            .iter()
            .position(|c| c.name == name)
            .map(|i| N + i)
    }

    /// The legend name of trace `k` (a column with its unit: `q1 [rad]`).
    pub fn name(&self, k: usize) -> String {
        match k.checked_sub(N) {
            None => TRACES[k].0.to_string(),
            Some(i) => self
                .columns
                .get(i)
                .map_or_else(String::new, |c| format!("{} [{}]", c.name, c.unit)),
        }
    }

    /// The value of trace `k` in sample `s`.
    pub fn value(&self, k: usize, s: &Sample) -> f64 {
        match k.checked_sub(N) {
            None => (TRACES[k].1)(s),
            Some(i) => self.columns.get(i).map_or(0.0, |c| c.value(s)),
        }
    }

    /// Adds a sample and forgets buckets that ended before `s.t - window`.
    pub fn push(&mut self, s: &Sample, window: f64) {
        let n = self.traces();
        let mut values = std::mem::take(&mut self.values);
        values.clear();
        values.extend((0..n).map(|k| (s.t, self.value(k, s))));
        match self.buckets.back_mut() {
            Some(b) if s.t < b.t0 + self.width => {
                b.t1 = s.t;
                for k in 0..n {
                    if values[k].1 < b.min[k].1 {
                        b.min[k] = values[k];
                    }
                    if values[k].1 > b.max[k].1 {
                        b.max[k] = values[k];
                    }
                }
            }
            _ => {
                let mut b = self.spare.pop().unwrap_or(Bucket {
                    t0: 0.0,
                    t1: 0.0,
                    min: Vec::with_capacity(n),
                    max: Vec::with_capacity(n),
                });
                b.t0 = s.t;
                b.t1 = s.t;
                b.min.clear();
                b.min.extend_from_slice(&values);
                b.max.clear();
                b.max.extend_from_slice(&values);
                self.buckets.push_back(b);
            }
        }
        self.values = values;
        while self.buckets.front().is_some_and(|b| b.t1 < s.t - window) {
            if let Some(b) = self.buckets.pop_front() {
                self.spare.push(b);
            }
        }
    }

    /// Rebuilds from `history` for a window of `window` seconds.
    pub fn rebuild(&mut self, history: &VecDeque<Sample>, window: f64) {
        *self = Envelope {
            columns: std::mem::take(&mut self.columns),
            ..Envelope::new(window)
        };
        for s in history {
            self.push(s, window);
        }
    }

    /// The window it was built for [s].
    pub fn window(&self) -> f64 {
        self.width * BUCKETS as f64
    }

    /// Buckets held.
    pub fn len(&self) -> usize {
        self.buckets.len()
    }

    /// Whether no bucket is held.
    pub fn is_empty(&self) -> bool {
        self.buckets.is_empty()
    }

    /// The points of trace `k` over `[t_lo, t_hi]` for `columns` pixel columns, into `out`
    /// (cleared first): the raw samples where they are at most two per column, else one
    /// min/max pair per column from the buckets.
    pub fn points(
        &self,
        history: &VecDeque<Sample>,
        k: usize,
        (t_lo, t_hi): (f64, f64),
        columns: usize,
        out: &mut Vec<[f64; 2]>,
    ) {
        out.clear();
        let columns = columns.max(1);
        let first = history.partition_point(|s| s.t < t_lo);
        let last = history.partition_point(|s| s.t <= t_hi);
        if k >= self.traces() {
            return;
        }
        if last.saturating_sub(first) <= 2 * columns {
            let lo = first.saturating_sub(1);
            let hi = (last + 1).min(history.len());
            out.extend(history.range(lo..hi).map(|s| [s.t, self.value(k, s)]));
            return;
        }
        let span = (t_hi - t_lo).max(1e-12);
        // per column the minimum and the maximum, with their times, drawn in time order
        let mut column = usize::MAX;
        let (mut lo, mut hi) = ((0.0, 0.0), (0.0, 0.0));
        let flush = |out: &mut Vec<[f64; 2]>, lo: (f64, f64), hi: (f64, f64)| {
            let (a, b) = if lo.0 <= hi.0 { (lo, hi) } else { (hi, lo) };
            out.push([a.0, a.1]);
            out.push([b.0, b.1]);
        };
        for b in &self.buckets {
            if b.t1 < t_lo || b.t0 > t_hi {
                continue;
            }
            let c = (((b.t0 - t_lo) / span * columns as f64) as usize).min(columns - 1);
            if c != column {
                if column != usize::MAX {
                    flush(out, lo, hi);
                }
                column = c;
                (lo, hi) = (b.min[k], b.max[k]);
            } else {
                if b.min[k].1 < lo.1 {
                    lo = b.min[k];
                }
                if b.max[k].1 > hi.1 {
                    hi = b.max[k];
                }
            }
        }
        if column != usize::MAX {
            flush(out, lo, hi);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn history(n: usize, dt: f64) -> VecDeque<Sample> {
        (0..n)
            .map(|i| {
                let t = i as f64 * dt;
                let mut s = Sample {
                    t,
                    ..Sample::default()
                };
                // a sine with one spike: the envelope must keep the spike
                s.r[0] = (t * 3.0).sin() + if i == n / 3 { 10.0 } else { 0.0 };
                s
            })
            .collect()
    }

    #[test]
    fn the_envelope_keeps_every_extreme_and_bounds_the_points() {
        let h = history(60_000, 1e-3);
        let mut env = Envelope::new(60.0);
        for s in &h {
            env.push(s, 60.0);
        }
        assert!(env.len() <= BUCKETS + 1, "{}", env.len());
        let mut out = vec![];
        let k = trace("R1");
        env.points(&h, k, (0.0, 60.0), 500, &mut out);
        assert!(out.len() <= 2 * 500, "{}", out.len());
        let max = out.iter().map(|p| p[1]).fold(f64::MIN, f64::max);
        let min = out.iter().map(|p| p[1]).fold(f64::MAX, f64::min);
        let raw_max = h.iter().map(|s| s.r[0]).fold(f64::MIN, f64::max);
        let raw_min = h.iter().map(|s| s.r[0]).fold(f64::MAX, f64::min);
        assert_eq!((min, max), (raw_min, raw_max));
        // time stays in order, and every point is a sample of the trace at its own time (so a
        // smooth trace is followed without zigzags)
        assert!(out.windows(2).all(|w| w[0][0] <= w[1][0]));
        for p in out.iter().filter(|p| p[1] < 2.0) {
            assert!((p[1] - (p[0] * 3.0).sin()).abs() < 1e-12, "{p:?}");
        }
    }

    #[test]
    fn few_samples_are_drawn_as_they_are() {
        let h = history(300, 1e-2);
        let mut env = Envelope::new(10.0);
        for s in &h {
            env.push(s, 10.0);
        }
        let mut out = vec![];
        env.points(&h, trace("R1"), (0.0, 3.0), 800, &mut out);
        assert_eq!(out.len(), 300);
        assert_eq!(out[100], [1.0, h[100].r[0]]);
    }

    #[test]
    fn old_buckets_leave_the_window() {
        let h = history(20_000, 1e-3);
        let mut env = Envelope::new(5.0);
        for s in &h {
            env.push(s, 5.0);
        }
        let t_first = env.buckets.front().unwrap().t1;
        assert!(t_first >= 20.0 - 1e-3 - 5.0 - 1e-9, "{t_first}");
    }

    #[test]
    fn any_output_column_is_a_trace_with_its_extremes_kept() {
        let live = crate::live::runner::LiveSim::default_preset();
        let mut env = Envelope::for_model(60.0, live.model());
        let k = env.column_trace("R1").expect("the robot has a column R1");
        assert_eq!(env.name(k), "R1 [N]");
        assert!(env.column_trace("T2").is_some() && env.column_trace("F_z1").is_some());
        let h = history(60_000, 1e-3);
        for s in &h {
            env.push(s, 60.0);
        }
        // the buckets are recycled: no more than the window's worth are held
        assert!(env.len() <= BUCKETS + 1, "{}", env.len());
        let mut out = vec![];
        env.points(&h, k, (0.0, 60.0), 400, &mut out);
        assert!(out.len() <= 800, "{}", out.len());
        let max = out.iter().map(|p| p[1]).fold(f64::MIN, f64::max);
        let raw_max = h.iter().map(|s| s.r[0]).fold(f64::MIN, f64::max);
        assert_eq!(max, raw_max);
        // an unknown trace draws nothing rather than panicking
        env.points(&h, env.traces() + 3, (0.0, 60.0), 400, &mut out);
        assert!(out.is_empty());
    }
}
