//! The sweep view (the top bar's "sweep" toggle shows it in place of the scene and the plots):
//! one or two scenario keys from the registry with a range and a number of values each, a
//! summary metric, and the grid run without blocking the UI (threads on the desktop, Web Workers
//! in the browser: [`crate::views::sweep_threads`], [`crate::views::sweep_web_workers`]) with a progress bar and a
//! cancel button. The result is a line plot or a heatmap ([`crate::views::sweep_plot`]); clicking a
//! point loads it as the setup; the table exports as the CSV `mrarm sweep --out` writes.
//!
//! The view computes nothing itself: the keys, their ranges and checks come from
//! [`mrarm_core::analysis::sweep::keys`], the grid and the CSV from [`mrarm_core::analysis::sweep::table`], each
//! point from [`mrarm_core::analysis::sweep::point_metrics`], as the command line runs it.

use crate::live::runner::LiveSim;
use crate::views::sweep_plot::{self, MetricShown};
#[cfg(not(target_arch = "wasm32"))]
use crate::views::sweep_threads as backend;
#[cfg(target_arch = "wasm32")]
use crate::views::sweep_web_workers as backend;
use eframe::egui;
use mrarm_core::analysis::sweep::keys::{axis, sweep_keys, sweep_metrics, MAX_AXIS_POINTS};
use mrarm_core::analysis::sweep::table::SweepTable;
use mrarm_core::analysis::sweep::Axis;
use mrarm_core::numerics::format::significant;
use mrarm_core::run::summary_metrics;
use mrarm_core::scenario::registry;
use mrarm_core::{Scenario, SimResult};
use web_time::Instant;

/// What a job needs: the scenario, its data files by name, each point's overrides, the metrics.
pub struct JobSpec {
    /// The scenario every point overrides.
    pub base: Scenario,
    /// Data files the scenario reads (name, text), beside the presets' embedded ones.
    pub data: Vec<(String, String)>,
    /// Each point's `KEY=VALUE` overrides.
    pub points: Vec<Vec<String>>,
    /// The metrics of each point, by summary name.
    pub metrics: Vec<String>,
}

/// One swept key as the view holds it.
#[derive(Clone, Debug, PartialEq)]
pub struct AxisChoice {
    /// The dotted key.
    pub key: String,
    /// First value [the key's unit].
    pub start: f64,
    /// Last value [the key's unit].
    pub stop: f64,
    /// Number of values.
    pub n: usize,
}

/// The sweep view.
pub struct SweepView {
    /// MetricShown in place of the scene and the plots.
    pub open: bool,
    /// The swept keys: one or two.
    pub axes: Vec<AxisChoice>,
    /// The metric shown, by summary name.
    pub metric: String,
    /// The grid and the results that have arrived.
    pub table: Option<SweepTable>,
    job: Option<backend::SweepJob>,
    started: Option<Instant>,
    /// Seconds from the start to the last result of the last sweep.
    pub elapsed: Option<f64>,
    /// Sweeps started since the app started.
    pub sweeps: u64,
    /// The last sweep was cancelled before its end.
    pub cancelled: bool,
    /// How many workers (threads or Web Workers) run the points; 0: the page's own thread.
    pub workers: usize,
    /// Why the sweep was refused, in the view's words.
    pub error: Option<String>,
    /// What the last action did ("loaded ...", "saved ...").
    pub note: Option<String>,
    /// The overrides of the point loaded last.
    pub loaded: Option<Vec<String>>,
    /// Where the CSV goes on the desktop.
    pub save_path: String,
    /// Screen rectangles of the view's buttons, by name (test hooks).
    pub rects: Vec<(String, egui::Rect)>,
    /// Where the heatmap's cells lay in the last frame.
    pub cells: Option<egui::Rect>,
    /// The point under the pointer in the last frame.
    pub hovered: Option<usize>,
}

impl Default for SweepView {
    fn default() -> SweepView {
        SweepView {
            open: false,
            axes: vec![
                AxisChoice {
                    key: registry::key::TERRAIN_HEIGHT.into(),
                    start: 0.02,
                    stop: 0.06,
                    n: 5,
                },
                AxisChoice {
                    key: registry::key::CONTROL_CURRENT1.into(),
                    start: 0.0,
                    stop: 2.0,
                    n: 5,
                },
            ],
            metric: summary_metrics::RMS_D_C.into(),
            table: None,
            job: None,
            started: None,
            elapsed: None,
            sweeps: 0,
            cancelled: false,
            workers: 0,
            error: None,
            note: None,
            loaded: None,
            save_path: "sweep.csv".into(),
            rects: Vec::new(),
            cells: None,
            hovered: None,
        }
    }
}

/// How a metric is shown: lengths in mm, the rest in SI.
pub fn shown(metric: &str) -> MetricShown {
    let unit = summary_metrics::find(metric).map_or("", |m| m.unit);
    let (scale, unit) = if unit == "m" {
        (1e3, "mm")
    } else {
        (1.0, unit)
    };
    MetricShown {
        name: metric.to_string(),
        scale,
        unit,
    }
}

fn unit_of(key: &str) -> &'static str {
    registry::find(key).map_or("", |p| p.info.unit)
}

impl SweepView {
    /// Whether a sweep is running.
    pub fn running(&self) -> bool {
        self.job.is_some()
    }

    /// Starts the sweep of the chosen keys on `live`'s scenario (its data files included).
    /// A refused choice (a key, a range, a size) is kept in [`SweepView::error`].
    pub fn start(&mut self, live: &LiveSim) {
        self.cancel();
        self.error = None;
        self.note = None;
        let axes: SimResult<Vec<Axis>> = self
            .axes
            .iter()
            .map(|a| axis(&live.scenario, &a.key, a.start, a.stop, a.n))
            .collect();
        let axes = match axes.and_then(|a| mrarm_core::analysis::sweep::check_size(&a).map(|_| a)) {
            Ok(a) => a,
            Err(e) => {
                self.error = Some(format!("{e} (the sweep did not start)"));
                return;
            }
        };
        if summary_metrics::find(&self.metric).is_none() {
            self.error = Some(format!("`{}` is not a summary metric", self.metric));
            return;
        }
        let table = SweepTable::new(axes, vec![self.metric.clone()]);
        let spec = JobSpec {
            base: live.scenario.clone(),
            data: live.data().to_vec(),
            points: (0..table.len()).map(|i| table.overrides(i)).collect(),
            metrics: table.metrics.clone(),
        };
        self.table = Some(table);
        self.cancelled = false;
        self.elapsed = None;
        self.started = Some(Instant::now());
        self.sweeps += 1;
        let job = backend::SweepJob::start(spec);
        self.workers = job.workers;
        self.job = Some(job);
    }

    /// Collects the results that arrived (every frame, open or not); ends the job when all are in.
    /// While a sweep runs, the app draws ten frames a second (the progress), no more: the frames
    /// would take the cores from the sweep.
    pub fn poll(&mut self, ctx: &egui::Context) {
        let (Some(job), Some(table)) = (self.job.as_mut(), self.table.as_mut()) else {
            return;
        };
        ctx.request_repaint_after(std::time::Duration::from_millis(100));
        for (i, r) in job.poll() {
            table.set(i, r);
        }
        self.workers = job.workers;
        if table.done() == table.len() {
            let end = job.last_result_at().unwrap_or_else(Instant::now);
            self.elapsed = self.started.map(|t| (end - t).as_secs_f64());
            self.job = None;
        }
    }

    /// Stops a running sweep; the points that ran stay.
    pub fn cancel(&mut self) {
        if let Some(mut job) = self.job.take() {
            job.cancel();
            for (i, r) in job.poll() {
                if let Some(t) = self.table.as_mut() {
                    t.set(i, r);
                }
            }
            self.cancelled = true;
            self.elapsed = self.started.map(|t| t.elapsed().as_secs_f64());
        }
    }

    /// Sets the view's choices from a test hook: `sweep.axes` = `KEY=START:STOP:N[,KEY=...]`,
    /// `sweep.metric` = a summary name. A bad value is kept in [`SweepView::error`].
    pub fn set_hook(&mut self, key: &str, value: &str) {
        match key {
            "sweep.axes" => {
                let parsed: SimResult<Vec<Axis>> = value.split(',').map(Axis::parse).collect();
                match parsed {
                    Ok(axes) if (1..=2).contains(&axes.len()) => {
                        self.axes = axes
                            .into_iter()
                            .map(|a| AxisChoice {
                                start: a.values[0],
                                stop: *a.values.last().unwrap_or(&a.values[0]),
                                n: a.values.len(),
                                key: a.key,
                            })
                            .collect();
                    }
                    Ok(_) => self.error = Some("a sweep has one or two keys".into()),
                    Err(e) => self.error = Some(crate::widgets::messages::describe(&e)),
                }
            }
            "sweep.metric" => self.metric = value.to_string(),
            _ => self.error = Some(format!("`{key}` is not a setting of the sweep view")),
        }
    }

    /// Draws the view; returns the overrides of a point the user clicked, to load as the setup.
    pub fn ui(&mut self, ui: &mut egui::Ui, live: &LiveSim) -> Option<Vec<String>> {
        self.rects.clear();
        self.cells = None;
        ui.heading("Sweep");
        ui.label(
            "Runs the setup over a grid of one or two keys and shows a summary metric of each \
             run (as `mrarm sweep`). Hover a point for its value; click it to load it as the setup.",
        );
        ui.add_space(4.0);
        self.choices_ui(ui, live);
        ui.add_space(4.0);
        self.run_ui(ui, live);
        if let Some(e) = &self.error {
            ui.colored_label(ui.visuals().error_fg_color, e);
        }
        if let Some(n) = &self.note {
            ui.label(n);
        }
        let mut load = None;
        if self.table.is_some() {
            ui.separator();
            self.export_ui(ui);
        }
        if let Some(t) = &self.table {
            let m = shown(&self.metric);
            let units: Vec<&'static str> = t.axes.iter().map(|a| unit_of(&a.key)).collect();
            let picked = if t.axes.len() == 2 {
                sweep_plot::heatmap(ui, t, &m, &units)
            } else {
                sweep_plot::line(ui, t, &m, &units)
            };
            self.cells = picked.cells;
            self.hovered = picked.hovered;
            if let Some(i) = picked.clicked {
                let o = t.overrides(i);
                self.note = Some(format!("loaded the point {}", o.join(", ")));
                self.loaded = Some(o.clone());
                load = Some(o);
            }
        }
        load
    }

    fn choices_ui(&mut self, ui: &mut egui::Ui, live: &LiveSim) {
        let keys = sweep_keys(&live.scenario);
        let busy = self.running();
        let mut two = self.axes.len() == 2;
        egui::Grid::new("sweep axes")
            .num_columns(5)
            .spacing([8.0, 4.0])
            .show(ui, |ui| {
                for (k, a) in self.axes.iter_mut().enumerate() {
                    let unit = unit_of(&a.key);
                    ui.label(format!("key {}", k + 1));
                    let combo = egui::ComboBox::from_id_salt(("sweep key", k))
                        .width(190.0)
                        .selected_text(a.key.as_str())
                        .show_ui(ui, |ui| {
                            for sk in &keys {
                                let label = if sk.unit.is_empty() {
                                    sk.key.clone()
                                } else {
                                    format!("{} [{}]", sk.key, sk.unit)
                                };
                                let r = ui
                                    .selectable_label(a.key == sk.key, label)
                                    .on_hover_text(format!("{} ({})", sk.doc, sk.range));
                                if r.clicked() {
                                    a.key = sk.key.clone();
                                    a.start = sk.lo;
                                    a.stop = sk.hi;
                                }
                            }
                        });
                    combo
                        .response
                        .on_hover_text(keys.iter().find(|s| s.key == a.key).map_or_else(
                            || "not a key this setup can sweep".to_string(),
                            |s| format!("{}; valid: {}", s.doc, s.range),
                        ));
                    ui.add_enabled(
                        !busy,
                        egui::DragValue::new(&mut a.start)
                            .speed(0.0)
                            .custom_formatter(|v, _| significant(v, sweep_plot::DIGITS))
                            .prefix("from "),
                    );
                    ui.add_enabled(
                        !busy,
                        egui::DragValue::new(&mut a.stop)
                            .speed(0.0)
                            .custom_formatter(|v, _| significant(v, sweep_plot::DIGITS))
                            .prefix("to ")
                            .suffix(format!(" {unit}")),
                    );
                    ui.add_enabled(
                        !busy,
                        egui::DragValue::new(&mut a.n)
                            .range(1..=MAX_AXIS_POINTS)
                            .suffix(" values"),
                    );
                    ui.end_row();
                }
            });
        ui.horizontal(|ui| {
            if ui
                .add_enabled(!busy, egui::Checkbox::new(&mut two, "second key (heatmap)"))
                .changed()
            {
                if two && self.axes.len() == 1 {
                    let other =
                        keys.iter()
                            .find(|k| k.key != self.axes[0].key)
                            .map(|k| AxisChoice {
                                key: k.key.clone(),
                                start: k.lo,
                                stop: k.hi,
                                n: 5,
                            });
                    self.axes.extend(other);
                } else if !two {
                    self.axes.truncate(1);
                }
            }
            ui.separator();
            ui.label("metric");
            egui::ComboBox::from_id_salt("sweep metric")
                .selected_text(self.metric.as_str())
                .show_ui(ui, |ui| {
                    for (name, _) in sweep_metrics(&live.scenario) {
                        let shown_unit = shown(name).unit;
                        ui.selectable_value(
                            &mut self.metric,
                            name.to_string(),
                            format!("{name} [{shown_unit}]"),
                        );
                    }
                });
        });
    }

    fn run_ui(&mut self, ui: &mut egui::Ui, live: &LiveSim) {
        let points: usize = self.axes.iter().map(|a| a.n).product();
        ui.horizontal(|ui| {
            if self.running() {
                let c = ui.button("cancel");
                self.rects.push(("sweep.cancel".into(), c.rect));
                if c.clicked() {
                    self.cancel();
                }
            } else {
                let r = ui
                    .button(format!("run sweep ({points} runs)"))
                    .on_hover_text("Runs every point of the grid on the current setup");
                self.rects.push(("sweep.run".into(), r.rect));
                if r.clicked() {
                    self.start(live);
                }
            }
            if let Some(t) = &self.table {
                let (done, total) = (t.done(), t.len());
                let text = match (self.running(), self.cancelled, self.elapsed) {
                    (true, _, _) => format!("{done} of {total} runs"),
                    (false, true, _) => format!("cancelled after {done} of {total} runs"),
                    (false, false, Some(s)) => format!("{total} runs in {s:.2} s"),
                    _ => format!("{done} of {total} runs"),
                };
                ui.add(
                    egui::ProgressBar::new(done as f32 / total.max(1) as f32)
                        .desired_width(260.0)
                        .text(text),
                );
                let on = if self.workers == 0 {
                    "on the page's thread (no Web Workers)".to_string()
                } else {
                    format!("on {} {}", self.workers, backend::BACKEND)
                };
                ui.label(on);
                if t.failed() > 0 {
                    ui.label(format!("{} failed (hover them)", t.failed()));
                }
            }
        });
    }

    fn export_ui(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            #[cfg(not(target_arch = "wasm32"))]
            ui.add(
                egui::TextEdit::singleline(&mut self.save_path)
                    .desired_width(220.0)
                    .hint_text("file to save"),
            );
            let b = ui
                .button("export CSV")
                .on_hover_text("The table as `mrarm sweep --out` writes it: keys, metric, error");
            self.rects.push(("sweep.export".into(), b.rect));
            if b.clicked() {
                if let Some(t) = &self.table {
                    #[cfg(target_arch = "wasm32")]
                    let name = "sweep.csv";
                    #[cfg(not(target_arch = "wasm32"))]
                    let name = self.save_path.as_str();
                    self.note = Some(
                        crate::widgets::save::save_text(name, "text/csv", &t.csv())
                            .unwrap_or_else(|e| e),
                    );
                }
            }
        });
    }

    /// The view's state for the test hooks.
    pub fn hook_state(&self) -> serde_json::Value {
        let rect = |r: &egui::Rect| serde_json::json!([r.min.x, r.min.y, r.width(), r.height()]);
        let t = self.table.as_ref();
        let range = t.and_then(|t| t.range(0));
        serde_json::json!({
            "open": self.open,
            "running": self.running(),
            "done": t.map_or(0, |t| t.done()),
            "total": t.map_or(0, |t| t.len()),
            "result_size": t.map_or(0, |t| (0..t.len()).filter(|i| t.value(*i, 0).is_some()).count()),
            "failed": t.map_or(0, |t| t.failed()),
            "min": range.map(|r| r.0),
            "max": range.map(|r| r.1),
            "keys": t.map(|t| t.axes.iter().map(|a| a.key.clone()).collect::<Vec<_>>()),
            "grid": t.map(|t| t.axes.iter().map(|a| a.values.len()).collect::<Vec<_>>()),
            "metric": self.metric,
            "values": t.map(|t| (0..t.len()).map(|i| t.value(i, 0)).collect::<Vec<_>>()),
            "elapsed_s": self.elapsed,
            "sweeps": self.sweeps,
            "cancelled": self.cancelled,
            "workers": self.workers,
            "backend": backend::BACKEND,
            "cells": self.cells.as_ref().map(rect),
            "hovered": self.hovered,
            "loaded": self.loaded,
            "note": self.note,
            "error": self.error,
        })
    }
}
