//! Running a sweep's points in the browser on Web Workers.
//!
//! The page starts `navigator.hardwareConcurrency` module workers (at least one) from
//! `sweep_worker.js`, once, and keeps them. Each loads the workers' own wasm module
//! (`mrarm_sweep.js`: the core without the app, built for speed, `crates/mrarm-sweep-worker/src/main.rs`) and
//! answers through its exported `mrarm_sweep_worker` ([`mrarm_sweep_worker::message`]): a job
//! first sends every worker its setup (the scenario as TOML, the data files, the metrics), then a batch of points each,
//! which wait in the worker's own queue; answers (each point's metrics or its error) top a
//! worker's batch up when it runs low. The batches keep the workers busy through the page's
//! long frames (a software-rendered frame can take a quarter of a second, and the answers wait
//! for the page's thread); cancelling empties the workers' queues, so that each finishes at most
//! the point it is running. Messages carry the job's number: answers of a cancelled job are
//! dropped. If the workers cannot start, the points run on the page's thread between frames (a
//! stated fallback, within a time share of each frame).

use crate::live::runner::read_data;
use crate::views::sweep::JobSpec;
use mrarm_core::analysis::sweep::point_metrics;
use mrarm_core::analysis::sweep::table::PointResult;
use std::cell::RefCell;
use std::collections::{BTreeSet, VecDeque};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

/// How the points run, in words (the view shows it).
pub const BACKEND: &str = "Web Workers";

/// Points a worker holds at most (running and queued).
const BATCH: usize = 96;
/// A worker's batch is topped up when it holds fewer than this.
const LOW: usize = 48;

#[derive(Default)]
struct Pool {
    workers: Vec<web_sys::Worker>,
    /// Points each worker holds (handed out, not answered).
    held: Vec<usize>,
    /// The job's number; answers of another are dropped.
    gen: u64,
    /// Points not yet handed out: index and message.
    queue: VecDeque<(usize, String)>,
    /// Points handed out and not answered.
    pending: BTreeSet<usize>,
    /// Answers not yet collected by the view.
    inbox: Vec<(usize, PointResult)>,
    /// Why the workers cannot be used, if they cannot.
    error: Option<String>,
    /// When the last answer of the job arrived.
    last_at: Option<web_time::Instant>,
}

thread_local! {
    static POOL: RefCell<Pool> = RefCell::new(Pool::default());
}

/// A sweep running on the page's Web Workers.
pub struct SweepJob {
    spec: JobSpec,
    gen: u64,
    /// How many workers run points (0: the page's thread, the fallback).
    pub workers: usize,
}

impl SweepJob {
    /// Starts the points on the pool's workers (started at the first job).
    pub fn start(spec: JobSpec) -> SweepJob {
        ensure_workers();
        let setup = serde_json::json!({"setup": {
            "toml": spec.base.to_toml(),
            "data": spec.data,
            "metrics": spec.metrics,
        }});
        let gen = POOL.with(|p| {
            let mut p = p.borrow_mut();
            p.gen += 1;
            let gen = p.gen;
            p.queue = spec
                .points
                .iter()
                .enumerate()
                .map(|(i, o)| {
                    let m = serde_json::json!({"gen": gen, "i": i, "overrides": o});
                    (i, m.to_string())
                })
                .collect();
            p.held = vec![0; p.workers.len()];
            p.last_at = None;
            p.pending.clear();
            p.inbox.clear();
            if p.error.is_none() {
                let mut setup = setup.clone();
                setup["setup"]["gen"] = gen.into();
                let setup = JsValue::from_str(&setup.to_string());
                for w in &p.workers {
                    let _ = w.post_message(&setup);
                }
                for w in 0..p.workers.len() {
                    dispatch(&mut p, w);
                }
            }
            gen
        });
        let workers = POOL.with(|p| {
            let p = p.borrow();
            if p.error.is_some() {
                0
            } else {
                p.workers.len()
            }
        });
        SweepJob { spec, gen, workers }
    }

    /// The results that arrived since the last call. Without workers, runs points here for up
    /// to 30 ms first.
    pub fn poll(&mut self) -> Vec<(usize, PointResult)> {
        let fallback = POOL.with(|p| p.borrow().error.is_some());
        if fallback {
            self.workers = 0;
            let t0 = web_time::Instant::now();
            while t0.elapsed().as_secs_f64() < 0.03 {
                let Some((i, _)) = POOL.with(|p| p.borrow_mut().queue.pop_front()) else {
                    break;
                };
                let read = |path: &str| read_data(&self.spec.data, path);
                let r = point_metrics(
                    &self.spec.base,
                    &self.spec.points[i],
                    &self.spec.metrics,
                    &read,
                )
                .map_err(|e| e.to_string());
                POOL.with(|p| p.borrow_mut().inbox.push((i, r)));
            }
        }
        POOL.with(|p| {
            let mut p = p.borrow_mut();
            if p.gen == self.gen {
                std::mem::take(&mut p.inbox)
            } else {
                Vec::new()
            }
        })
    }

    /// When the last result arrived (the page's frames collect them later).
    pub fn last_result_at(&self) -> Option<web_time::Instant> {
        POOL.with(|p| p.borrow().last_at)
    }

    /// Stops the job: no worker gets another point, and answers still on their way are dropped.
    pub fn cancel(&mut self) {
        POOL.with(|p| {
            let mut p = p.borrow_mut();
            if p.gen == self.gen {
                p.gen += 1;
                p.queue.clear();
                p.pending.clear();
                p.inbox.clear();
                p.held.iter_mut().for_each(|h| *h = 0);
                let stop = JsValue::from_str(r#"{"cancel":true}"#);
                for w in &p.workers {
                    let _ = w.post_message(&stop);
                }
            }
        });
    }
}

/// Tops worker `w`'s batch up to [`BATCH`] points, if it holds fewer than [`LOW`].
fn dispatch(p: &mut Pool, w: usize) {
    let held = p.held.get(w).copied().unwrap_or(BATCH);
    if p.error.is_some() || held >= LOW || p.queue.is_empty() {
        return;
    }
    let take = (BATCH - held).min(p.queue.len());
    let batch: Vec<(usize, String)> = p.queue.drain(..take).collect();
    let msg = format!(
        r#"{{"points":[{}]}}"#,
        batch
            .iter()
            .map(|(_, m)| m.as_str())
            .collect::<Vec<_>>()
            .join(",")
    );
    let sent = p
        .workers
        .get(w)
        .is_some_and(|worker| worker.post_message(&JsValue::from_str(&msg)).is_ok());
    if sent {
        p.pending.extend(batch.iter().map(|(i, _)| *i));
        p.held[w] += batch.len();
    } else {
        for b in batch.into_iter().rev() {
            p.queue.push_front(b);
        }
    }
}

/// The workers cannot be used: the points they hold go back to the queue, which the page's
/// thread then runs.
fn fail(p: &mut Pool, why: String) {
    if p.error.is_none() {
        log::warn!("sweep: Web Workers unavailable ({why}); the points run on the page's thread");
        p.error = Some(why);
    }
    let pending = std::mem::take(&mut p.pending);
    let gen = p.gen;
    for i in pending.into_iter().rev() {
        let m = serde_json::json!({"gen": gen, "i": i});
        p.queue.push_front((i, m.to_string()));
    }
}

fn ensure_workers() {
    let started = POOL.with(|p| {
        let p = p.borrow();
        !p.workers.is_empty() || p.error.is_some()
    });
    if started {
        return;
    }
    let n = web_sys::window()
        .map(|w| w.navigator().hardware_concurrency())
        .unwrap_or(1.0);
    let n = if n.is_finite() { n as usize } else { 1 }.clamp(1, 16);
    let options = web_sys::WorkerOptions::new();
    options.set_type(web_sys::WorkerType::Module);
    for w in 0..n {
        let worker = match web_sys::Worker::new_with_options("./sweep_worker.js", &options) {
            Ok(worker) => worker,
            Err(e) => {
                POOL.with(|p| fail(&mut p.borrow_mut(), format!("{e:?}")));
                return;
            }
        };
        let on_message =
            Closure::<dyn FnMut(web_sys::MessageEvent)>::new(move |e: web_sys::MessageEvent| {
                POOL.with(|p| answer(&mut p.borrow_mut(), w, &e.data()));
            });
        worker.set_onmessage(Some(on_message.as_ref().unchecked_ref()));
        on_message.forget();
        let on_error =
            Closure::<dyn FnMut(web_sys::ErrorEvent)>::new(move |e: web_sys::ErrorEvent| {
                POOL.with(|p| fail(&mut p.borrow_mut(), e.message()));
            });
        worker.set_onerror(Some(on_error.as_ref().unchecked_ref()));
        on_error.forget();
        POOL.with(|p| p.borrow_mut().workers.push(worker));
    }
}

/// A worker's answer (`{"gen", "i", "values"}` or `{"gen", "i", "error"}`, as JSON text): parsed
/// by the browser's JSON, which reads numbers exactly.
fn answer(p: &mut Pool, w: usize, data: &JsValue) {
    let text = data.as_string().unwrap_or_default();
    let Ok(v) = js_sys::JSON::parse(&text) else {
        return;
    };
    let get = |k: &str| js_sys::Reflect::get(&v, &JsValue::from_str(k)).unwrap_or(JsValue::NULL);
    let gen = get("gen").as_f64().unwrap_or(-1.0);
    let i = get("i").as_f64().unwrap_or(-1.0);
    if let Some(h) = p.held.get_mut(w) {
        *h = h.saturating_sub(1);
    }
    if gen == p.gen as f64 && i >= 0.0 {
        let i = i as usize;
        let r = match get("error").as_string() {
            Some(e) => Err(e),
            None => Ok(js_sys::Array::from(&get("values"))
                .iter()
                .map(|x| x.as_f64().unwrap_or(f64::NAN))
                .collect()),
        };
        if p.pending.remove(&i) {
            p.inbox.push((i, r));
            p.last_at = Some(web_time::Instant::now());
        }
    }
    dispatch(p, w);
}
