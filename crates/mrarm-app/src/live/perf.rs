//! Frame CPU time statistics for the debug overlay: eframe's `frame.info().cpu_usage`, the
//! whole CPU time of a frame (ui, tessellation and painting).

use std::collections::VecDeque;

/// The last frames' CPU times [ms].
#[derive(Clone, Debug, Default)]
pub struct FrameTimes {
    times: VecDeque<f64>,
    total_ms: f64,
    count: u64,
}

impl FrameTimes {
    /// Records one frame's CPU time [ms], keeping the last 300.
    pub fn push(&mut self, ms: f64) {
        self.total_ms += ms;
        self.count += 1;
        self.times.push_back(ms);
        if self.times.len() > 300 {
            self.times.pop_front();
        }
    }

    /// Median and 95th percentile [ms].
    pub fn median_p95(&self) -> (f64, f64) {
        if self.times.is_empty() {
            return (0.0, 0.0);
        }
        let mut v: Vec<f64> = self.times.iter().copied().collect();
        v.sort_by(f64::total_cmp);
        let at = |q: f64| v[((v.len() - 1) as f64 * q).round() as usize];
        (at(0.5), at(0.95))
    }

    /// CPU time of every frame since the start [ms] and their number: the mean over any
    /// window is the difference of two readings (the endurance test compares early and late).
    pub fn total(&self) -> (f64, u64) {
        (self.total_ms, self.count)
    }

    /// Frames recorded.
    pub fn len(&self) -> usize {
        self.times.len()
    }

    /// Whether no frame was recorded.
    pub fn is_empty(&self) -> bool {
        self.times.is_empty()
    }
}
