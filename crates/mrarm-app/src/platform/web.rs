//! The browser entry: starts the app on the page's canvas, reads scenario keys from the URL
//! query, shows a readable message on the page when the app cannot start or panics, and keeps the
//! small state exchange behind the JavaScript test hooks (exported from the binary's `main.rs`).

use crate::MrArmApp;
use mrarm_core::run::summary_metrics as metric_names;
use std::cell::RefCell;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

#[derive(Default)]
struct Shared {
    state_json: String,
    pending: Vec<String>,
    picked: Option<(String, String)>,
    runner: Option<eframe::WebRunner>,
    /// Simulated seconds queued by the test hook `mrarm_advance`.
    advance: f64,
    /// Simulated seconds run since the page started, by frames and by the hook [s].
    sim_total: f64,
}

thread_local! {
    static SHARED: RefCell<Shared> = RefCell::new(Shared::default());
}

fn document() -> Option<web_sys::Document> {
    web_sys::window()?.document()
}

/// Milliseconds since the page's navigation started (the browser's `performance.now()`).
pub fn since_navigation_ms() -> Option<f64> {
    Some(web_sys::window()?.performance()?.now())
}

/// Tells the page that the first frame is on the screen: it calls the page's
/// `window.mrarmFirstFrame()`, if there is one (web/index.html registers the service worker then,
/// so that filling the offline cache does not compete with the start).
pub fn first_frame_shown() {
    let Some(window) = web_sys::window() else {
        return;
    };
    if let Ok(f) = js_sys::Reflect::get(&window, &JsValue::from_str("mrarmFirstFrame")) {
        if let Some(f) = f.dyn_ref::<js_sys::Function>() {
            let _ = f.call0(&window);
        }
    }
}

/// Shows `text` in the page's message box (and hides the loading indicator).
pub fn show_message(text: &str) {
    if let Some(doc) = document() {
        if let Some(el) = doc.get_element_by_id("mrarm_message") {
            el.set_text_content(Some(text));
            let _ = el.set_attribute("style", "display:block");
        }
        if let Some(el) = doc.get_element_by_id("mrarm_loading") {
            let _ = el.set_attribute("style", "display:none");
        }
    }
}

/// The URL query's `(key, value)` pairs (`?terrain.height=0.08&damper1.current=1.0`), decoded by
/// the browser's `URLSearchParams` (percent escapes, `+` as space), in order.
pub fn url_query() -> Vec<(String, String)> {
    let search = web_sys::window()
        .and_then(|w| w.location().search().ok())
        .unwrap_or_default();
    let Ok(params) = web_sys::UrlSearchParams::new_with_str(&search) else {
        return Vec::new();
    };
    js_sys::Array::from(&params)
        .iter()
        .map(|entry| {
            let pair = js_sys::Array::from(&entry);
            let text = |i: u32| pair.get(i).as_string().unwrap_or_default();
            (text(0), text(1))
        })
        .collect()
}

/// Starts the app on the canvas `mrarm_canvas`.
pub fn start() {
    let query = url_query();
    let Some(canvas) = document()
        .and_then(|d| d.get_element_by_id("mrarm_canvas"))
        .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok())
    else {
        show_message("mrarm: the page has no canvas `mrarm_canvas`.");
        return;
    };
    let runner = eframe::WebRunner::new();
    SHARED.with(|s| s.borrow_mut().runner = Some(runner.clone()));
    wasm_bindgen_futures::spawn_local(async move {
        let result = runner
            .start(
                canvas,
                eframe::WebOptions::default(),
                Box::new(move |cc| {
                    let mut app = MrArmApp::new(cc, &[]);
                    app.share.page = page_address();
                    if let Some(json) = cc
                        .storage
                        .and_then(|s| s.get_string(crate::platform::persist::KEY))
                    {
                        // a link's query wins over the remembered setup
                        app.restore(&cc.egui_ctx, &json, query.is_empty());
                    }
                    app.apply_query(&query);
                    Ok(Box::new(app))
                }),
            )
            .await;
        match result {
            Ok(()) => {
                if let Some(el) = document().and_then(|d| d.get_element_by_id("mrarm_loading")) {
                    let _ = el.set_attribute("style", "display:none");
                }
            }
            Err(e) => show_message(&format!(
                "mrarm could not start: {}. The simulator needs WebGPU or WebGL2; try a current Chrome, Edge or Firefox.",
                e.as_string().unwrap_or_else(|| format!("{e:?}"))
            )),
        }
    });
}

/// A panic message, if the app has panicked (polled by the page).
pub fn panic_message() -> Option<String> {
    SHARED.with(|s| {
        let s = s.borrow();
        let r = s.runner.as_ref()?;
        r.panic_summary().map(|p| p.message())
    })
}

/// The app's state as JSON (test hook), computed when asked for, between frames (a frame does not
/// spend time on it); the last one given if the app is busy.
pub fn state_json() -> String {
    let runner = SHARED.with(|s| s.borrow().runner.clone());
    let fresh = runner.as_ref().and_then(|r| {
        r.app_mut::<MrArmApp>().map(|mut app| {
            let app = &mut *app;
            // the share link as the state reports it: built for the running setup
            app.share.update(&app.live);
            state(app).to_string()
        })
    });
    SHARED.with(|s| {
        let mut s = s.borrow_mut();
        if let Some(json) = fresh {
            s.state_json = json;
        }
        s.state_json.clone()
    })
}

/// Queues a scenario override `key=value` (test hook); applied at the next frame.
pub fn set(key: &str, value: &str) {
    SHARED.with(|s| s.borrow_mut().pending.push(format!("{key}={value}")));
}

/// Queues `seconds` (at most an hour) of simulated time, run at the next frame in the steps of
/// the "as fast as possible" mode but without drawing them (test hook: the endurance test loops
/// the drive for an hour of simulated time in less than a minute).
pub fn advance(seconds: f64) {
    if seconds.is_finite() {
        SHARED.with(|s| s.borrow_mut().advance += seconds.clamp(0.0, 3600.0));
    }
}

/// Runs the queued simulated seconds as fast frames would (history, metrics, loop restarts).
fn run_queued(app: &mut MrArmApp) {
    let (mut left, last) = SHARED.with(|s| {
        let mut s = s.borrow_mut();
        (std::mem::take(&mut s.advance), app.live.last_advance)
    });
    let mut done = last;
    while left > 0.0 && app.live.stopped.is_none() {
        let step = left.min(crate::live::runner::FAST_SIM_PER_FRAME);
        app.live.advance(step);
        done += app.live.last_advance;
        left -= step;
    }
    SHARED.with(|s| s.borrow_mut().sim_total += done);
}

/// Once per frame: applies queued overrides (each on its own: a bad one is reported and skipped),
/// picked files, publishes the state, opens the file picker when asked.
pub fn exchange(app: &mut MrArmApp) {
    let (pending, picked) = SHARED.with(|s| {
        let mut s = s.borrow_mut();
        (std::mem::take(&mut s.pending), s.picked.take())
    });
    // `sweep.*` keys set the sweep view's choices (tests); the others are scenario keys
    let (view, pending): (Vec<String>, Vec<String>) =
        pending.into_iter().partition(|o| o.starts_with("sweep."));
    for o in view {
        let (k, v) = o.split_once('=').unwrap_or((o.as_str(), ""));
        app.sweep.set_hook(k, v);
    }
    if !pending.is_empty() {
        app.apply_overrides(&pending, "mrarm_set");
    }
    if let Some((name, text)) = picked {
        crate::panels::setup::open_text(&mut app.live, &name, &text);
    }
    run_queued(app);
    if std::mem::take(&mut app.controls.pick_file) {
        open_picker();
    }
}

/// The app's state for the test hooks.
pub fn state(app: &MrArmApp) -> serde_json::Value {
    use crate::widgets::param_keys;
    let live = &app.live;
    let s = live.latest();
    let sum = live.summary();
    let (med, p95) = app.frame_times.median_p95();
    let rect =
        |r: &eframe::egui::Rect| serde_json::json!([r.min.x, r.min.y, r.width(), r.height()]);
    let widgets: serde_json::Map<String, serde_json::Value> = app
        .controls
        .rects
        .iter()
        .chain(&app.designer.rects)
        .chain(&app.sweep.rects)
        .chain(&app.share.rects)
        .chain(&app.analysis.rects)
        .chain(&app.compare.rects)
        .chain(&app.lessons.rects)
        .map(|(k, r)| (k.clone(), rect(r)))
        .collect();
    let params: serde_json::Map<String, serde_json::Value> = param_keys::PARAMS
        .iter()
        .filter_map(|p| {
            Some((
                p.key.to_string(),
                serde_json::json!(param_keys::get(&live.scenario, p.key)?),
            ))
        })
        .collect();
    let band = live.scenario.sim.settle_band;
    let last = live.last_run.as_ref().map(|r| {
        serde_json::json!({
            metric_names::RMS_D_C: r.summary.rms_d_c,
            metric_names::PEAK_D_C: r.summary.peak_d_c,
            "duration": r.summary.duration,
            "settling_C": r.summary.settling_time_c,
        })
    });
    // where the keyboard goes: the rectangle of the widget with the focus (a test types only
    // once the field it clicked has it)
    let focus = app.egui_ctx.as_ref().and_then(|ctx| {
        let id = ctx.memory(|m| m.focused())?;
        Some(rect(&ctx.read_response(id)?.rect))
    });
    let sl = &app.scene_layout;
    let mut v = serde_json::json!({
        "t": s.t,
        "frames": app.frames,
        "first_frame_ms": app.first_frame_ms,
        "dC": s.d_c,
        metric_names::RMS_D_C: sum.rms_d_c,
        metric_names::PEAK_D_C: sum.peak_d_c,
        "settling_C": crate::panels::metrics::settling_text(&sum, s.d_c_abs(), band, live.metrics_since),
        "last_run": last,
        "metrics_note": live.metrics_note,
        "run_state": live.run_state().word(),
        "messages": live.messages.texts(),
        "error": live.messages.list.iter().find(|m| m.kind == crate::widgets::messages::Kind::Error).map(|m| m.text.clone()),
        "wgpu": app.wgpu_ready,
        "backend": app.backend,
        "frame_ms": [med, p95],
        "frame_ms_total": app.frame_times.total().0,
        "frames_timed": app.frame_times.total().1,
        "memory_bytes": memory_bytes(),
        "fast": live.fast,
        "pace": {
            "ratio": live.pace.ratio(),
            "fps": live.pace.fps(),
            "behind": live.pace.behind(),
        },
        "loop_drive": live.loop_drive,
        "history_len": live.history.len(),
        "sim_total": SHARED.with(|s| s.borrow().sim_total),
        "params": params,
        "running_current": live.model().controller.initial_command(),
        "one_current": app.controls.one_current,
        "plots": crate::views::plots::Plots::titles(live),
        "layout": {
            "controls": app.shown.controls,
            "metrics": app.shown.metrics,
            "ppp": app.pixels_per_point,
            "screen": [app.screen.x, app.screen.y],
            "scene": rect(&sl.rect),
            "hinges": sl.hinges.map(|h| h.map(|p| [p.x, p.y])),
            "plots_maximised": app.layout.plots_maximised,
        },
        "widgets": widgets,
        "focus": focus,
        "designer": app.designer.hook_state(),
        "compare": app.compare.hook_state(),
        "lessons": app.lessons.hook_state(),
        "analysis": app.analysis.hook_state(),
        "sweep": app.sweep.hook_state(),
    });
    // the workbench's keys apart (one json! of every key would pass the macro's recursion limit)
    if let (Some(o), serde_json::Value::Object(w)) = (v.as_object_mut(), workbench_state(app)) {
        o.extend(w);
    }
    v
}

/// The share link, the exports, the plots' ticks and traces, the shortcuts' state (test hooks).
fn workbench_state(app: &MrArmApp) -> serde_json::Value {
    let live = &app.live;
    serde_json::json!({
        "share_url": app.share.url(),
        "share": {
            "exact": app.share.link.exact,
            "pairs": app.share.link.pairs.len(),
            "caveats": app.share.caveats(live),
            "copied": app.share.copied,
        },
        "export": app.share.last_export.as_ref().map(|e| serde_json::json!({
            "name": e.name, "bytes": e.text.len(), "rows": e.rows,
        })),
        "plot_y_ticks": app.plots.y_ticks.iter().map(|(t, n)| (t.clone(), serde_json::json!(n))).collect::<serde_json::Map<_, _>>(),
        "plot_traces": app.plots.shown.iter().map(|(t, n)| (t.clone(), serde_json::json!(n))).collect::<serde_json::Map<_, _>>(),
        "legend": app.plots.legend,
        "help_open": app.help_open,
        "paused": live.paused,
        "zoom": app.egui_ctx.as_ref().map_or(1.0, |c| c.zoom_factor()),
        "data_files": live.data_names,
        "terrain_profile": format!("{:?}", live.scenario.terrain.profile),
    })
}

/// The size of the wasm module's linear memory [bytes] (it only grows; the endurance test checks
/// that it stops growing).
fn memory_bytes() -> f64 {
    wasm_bindgen::memory()
        .dyn_into::<js_sys::WebAssembly::Memory>()
        .map(|m| js_sys::ArrayBuffer::from(m.buffer()).byte_length() as f64)
        .unwrap_or(0.0)
}

/// The page's address without its query (the share link's base).
fn page_address() -> String {
    let Some(loc) = web_sys::window().map(|w| w.location()) else {
        return crate::panels::share::DESKTOP_PAGE.into();
    };
    format!(
        "{}{}",
        loc.origin().unwrap_or_default(),
        loc.pathname().unwrap_or_else(|_| "/".into())
    )
}

/// Reads a file dropped on the page and opens it at a later frame (as a picked file).
pub fn read_dropped(f: eframe::egui::DroppedFileHandle, name: String) {
    wasm_bindgen_futures::spawn_local(async move {
        let text = match f.bytes_async().await {
            Ok(b) => String::from_utf8_lossy(&b).into_owned(),
            Err(_) => return,
        };
        SHARED.with(|s| s.borrow_mut().picked = Some((name, text)));
    });
}

fn open_picker() {
    let Some(doc) = document() else { return };
    let Ok(el) = doc.create_element("input") else {
        return;
    };
    let Ok(input) = el.dyn_into::<web_sys::HtmlInputElement>() else {
        return;
    };
    input.set_type("file");
    input.set_accept(".toml,.csv");
    let handle = input.clone();
    let on_change = Closure::<dyn FnMut()>::new(move || {
        if let Some(file) = handle.files().and_then(|f| f.get(0)) {
            let name = file.name();
            let promise = file.text();
            wasm_bindgen_futures::spawn_local(async move {
                if let Ok(text) = wasm_bindgen_futures::JsFuture::from(promise).await {
                    let text = text.as_string().unwrap_or_default();
                    SHARED.with(|s| s.borrow_mut().picked = Some((name, text)));
                }
            });
        }
    });
    input.set_onchange(Some(on_change.as_ref().unchecked_ref()));
    on_change.forget();
    input.click();
}
