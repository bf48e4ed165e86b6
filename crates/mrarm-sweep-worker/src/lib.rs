//! The protocol of the sweep view's Web Workers (`crates/mrarm-app/src/views/sweep_web_workers.rs` is the page's side):
//! a worker keeps one setup (the scenario as TOML, the data files the user loaded, the metrics)
//! and answers each point (`KEY=VALUE` overrides) with its metrics or its error, as JSON text.
//!
//! The workers run their own wasm module, built from this crate without the app
//! (`crates/mrarm-sweep-worker/src/main.rs`, profile `wasm-worker` at `opt-level = 3`): the page's module is
//! built for size, and the core in it runs at under half of native speed (docs/app.md,
//! "Sweeps"). Nothing here needs a browser: the native tests call [`message`] as a worker would.

use mrarm_core::analysis::sweep::point_metrics;
use mrarm_core::presets;
use mrarm_core::Scenario;
use std::cell::RefCell;

/// What a worker keeps between messages: the job's number, scenario, data files and metrics.
struct Setup {
    gen: u64,
    base: Result<Scenario, String>,
    data: Vec<(String, String)>,
    metrics: Vec<String>,
}

thread_local! {
    static SETUP: RefCell<Option<Setup>> = const { RefCell::new(None) };
}

#[derive(serde::Deserialize)]
#[serde(rename_all = "lowercase")]
enum Message {
    Setup {
        gen: u64,
        toml: String,
        data: Vec<(String, String)>,
        metrics: Vec<String>,
    },
    Point {
        gen: u64,
        i: usize,
        overrides: Vec<String>,
    },
}

/// One message to the worker: a setup is kept and answered with nothing (an empty string); a
/// point is run with the core's [`point_metrics`] and answered with
/// `{"gen", "i", "values"}` or `{"gen", "i", "error"}`. Never panics on a bad message: it
/// answers an error with `gen` and `i` of -1.
pub fn message(text: &str) -> String {
    let msg: Message = match serde_json::from_str(text) {
        Ok(m) => m,
        Err(e) => {
            return serde_json::json!({"gen": -1, "i": -1, "error": e.to_string()}).to_string()
        }
    };
    match msg {
        Message::Setup {
            gen,
            toml,
            data,
            metrics,
        } => {
            let base = Scenario::from_toml_str(&toml, "sweep").map_err(|e| e.to_string());
            SETUP.with(|s| {
                *s.borrow_mut() = Some(Setup {
                    gen,
                    base,
                    data,
                    metrics,
                })
            });
            String::new()
        }
        Message::Point { gen, i, overrides } => SETUP.with(|s| {
            let s = s.borrow();
            let r = match s.as_ref() {
                Some(s) if s.gen == gen => match &s.base {
                    Ok(base) => {
                        let read = |path: &str| presets::read_data_from(&s.data, path);
                        point_metrics(base, &overrides, &s.metrics, &read)
                            .map_err(|e| e.to_string())
                    }
                    Err(e) => Err(format!("the sweep's scenario: {e}")),
                },
                _ => Err("the worker has no setup for this sweep".into()),
            };
            match r {
                Ok(values) => serde_json::json!({"gen": gen, "i": i, "values": values}),
                Err(e) => serde_json::json!({"gen": gen, "i": i, "error": e}),
            }
            .to_string()
        }),
    }
}
