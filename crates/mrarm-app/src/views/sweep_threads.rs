//! Running a sweep's points on the desktop: one `std::thread` worker per core takes the next
//! point from a shared counter, runs it with the core's [`point_metrics`] and sends its result
//! over a channel; the view collects them each frame. Cancelling sets an atomic flag that every
//! worker reads before it takes a point, so at most one point per worker still runs.

use crate::live::runner::read_data;
use crate::views::sweep::JobSpec;
use mrarm_core::analysis::sweep::point_metrics;
use mrarm_core::analysis::sweep::table::PointResult;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc::{channel, Receiver};
use std::sync::Arc;
use std::thread::JoinHandle;

/// A sweep running on threads.
pub struct SweepJob {
    rx: Receiver<(usize, PointResult)>,
    cancel: Arc<AtomicBool>,
    handles: Vec<JoinHandle<()>>,
    /// How many threads run points.
    pub workers: usize,
}

/// How the points run, in words (the view shows it).
pub const BACKEND: &str = "threads";

impl SweepJob {
    /// Starts the points on one thread per core (at most one per point).
    pub fn start(spec: JobSpec) -> SweepJob {
        let total = spec.points.len();
        let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
        let workers = cores.min(total).max(1);
        let spec = Arc::new(spec);
        let next = Arc::new(AtomicUsize::new(0));
        let cancel = Arc::new(AtomicBool::new(false));
        let (tx, rx) = channel();
        let handles = (0..workers)
            .map(|_| {
                let (spec, next, cancel, tx) =
                    (spec.clone(), next.clone(), cancel.clone(), tx.clone());
                std::thread::spawn(move || {
                    let read = |path: &str| read_data(&spec.data, path);
                    while !cancel.load(Ordering::Relaxed) {
                        let i = next.fetch_add(1, Ordering::Relaxed);
                        let Some(p) = spec.points.get(i) else { break };
                        let r = point_metrics(&spec.base, p, &spec.metrics, &read)
                            .map_err(|e| e.to_string());
                        if tx.send((i, r)).is_err() {
                            break;
                        }
                    }
                })
            })
            .collect();
        SweepJob {
            rx,
            cancel,
            handles,
            workers,
        }
    }

    /// The results that arrived since the last call.
    pub fn poll(&mut self) -> Vec<(usize, PointResult)> {
        self.rx.try_iter().collect()
    }

    /// When the last result arrived, where it is not the moment it is collected (threads: `None`,
    /// the frame that collects it is at most a frame later).
    pub fn last_result_at(&self) -> Option<web_time::Instant> {
        None
    }

    /// Stops the job: no worker takes another point; waits for the points in progress (a few
    /// milliseconds each) so that no thread outlives the job.
    pub fn cancel(&mut self) {
        self.cancel.store(true, Ordering::Relaxed);
        for h in self.handles.drain(..) {
            let _ = h.join();
        }
    }
}

impl Drop for SweepJob {
    fn drop(&mut self) {
        self.cancel.store(true, Ordering::Relaxed);
    }
}
