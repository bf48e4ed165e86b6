//! Share and data: the link that reproduces the running setup (every key that differs from the
//! default preset, built by the core's [`mrarm_core::scenario::link`]), the export of the run as
//! the command line's CSV and summary JSON, and the import of a scenario, motion or road file.
//!
//! The export runs the setup from t = 0 to its duration again with the core's
//! [`mrarm_core::run::run_streaming`], as `mrarm simulate --out --summary` does, so the files
//! hold the whole run whatever the plot window, and equal the command line's byte for byte. In
//! the browser they download (a Blob behind a link); on the desktop they are written to the path
//! typed in the save window (no file-dialog crate: rfd would add a GTK or portal stack).

use crate::live::runner::LiveSim;
use eframe::egui;
use mrarm_core::numerics::table_csv::csv_text;
use mrarm_core::presets;
use mrarm_core::scenario::link::{link, Link};
use mrarm_core::{Scenario, SimResult};

/// Where the desktop's link points: the page that `./scripts/serve` serves.
pub const DESKTOP_PAGE: &str = "http://127.0.0.1:8080/";

/// What the user asked to export.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExportKind {
    /// The time series (docs/model.md §12 columns).
    Csv,
    /// The summary metrics.
    Json,
}

impl ExportKind {
    /// The media type of the file.
    pub fn mime(self) -> &'static str {
        match self {
            ExportKind::Csv => "text/csv",
            ExportKind::Json => "application/json",
        }
    }

    /// The default file name.
    pub fn file_name(self) -> &'static str {
        match self {
            ExportKind::Csv => "mrarm-run.csv",
            ExportKind::Json => "mrarm-summary.json",
        }
    }
}

/// A file made by an export.
#[derive(Clone, Debug, PartialEq)]
pub struct Exported {
    /// Its file name.
    pub name: String,
    /// Its text.
    pub text: String,
    /// Data rows (CSV) or 0 (JSON).
    pub rows: usize,
}

/// The share and data state of the app.
#[derive(Clone, Debug)]
pub struct Share {
    /// The page's address without its query (the browser's location; [`DESKTOP_PAGE`] on the
    /// desktop).
    pub page: String,
    /// The link of the scenario in `for_scenario`.
    pub link: Link,
    for_scenario: Option<Scenario>,
    /// The scenario a link applies to ([`base_scenario`], parsed once).
    base: Scenario,
    /// The last file exported, for the test hooks and the desktop's save window.
    pub last_export: Option<Exported>,
    /// The desktop's save window: the kind to save, if open.
    pub saving: Option<ExportKind>,
    /// The path typed in the desktop's save window.
    pub save_path: String,
    /// Screen rectangles of the top bar's share buttons (test hooks).
    pub rects: Vec<(String, egui::Rect)>,
    /// The last link copied (test hooks).
    pub copied: Option<String>,
}

impl Default for Share {
    fn default() -> Share {
        Share {
            page: DESKTOP_PAGE.into(),
            link: Link {
                pairs: Vec::new(),
                left_out: Vec::new(),
                exact: true,
            },
            for_scenario: None,
            base: base_scenario(),
            last_export: None,
            saving: None,
            save_path: String::new(),
            rects: Vec::new(),
            copied: None,
        }
    }
}

/// The scenario a page starts from before its query applies (the default preset).
pub fn base_scenario() -> Scenario {
    presets::find("default")
        .and_then(|p| Scenario::from_toml_str(p.text, p.name).ok())
        .unwrap_or_default()
}

impl Share {
    /// Rebuilds the link when the scenario changed since the last call (when the link is
    /// needed: a hover or a click on "copy link", the test hooks; not at every frame, since a
    /// dragged slider changes the scenario at each).
    pub fn update(&mut self, live: &LiveSim) {
        if self.for_scenario.as_ref() != Some(&live.scenario) {
            self.link = link(&live.scenario, &self.base);
            self.for_scenario = Some(live.scenario.clone());
        }
    }

    /// The link: the page's address and the query of every key that differs from the preset.
    pub fn url(&self) -> String {
        format!("{}{}", self.page, self.link.query())
    }

    /// What the link cannot carry, in words (empty when it reproduces the run): differences no
    /// key holds, and data files the user loaded (a link names them but cannot carry them).
    pub fn caveats(&self, live: &LiveSim) -> Vec<String> {
        let mut v: Vec<String> = self
            .link
            .left_out
            .iter()
            .map(|k| format!("not in the link: {k}"))
            .collect();
        if !self.link.exact && v.is_empty() {
            v.push("the link does not give this setup back exactly".into());
        }
        for d in &live.data_names {
            v.push(format!("the link names {d} but cannot carry the file"));
        }
        v
    }

    /// The top bar's share and data buttons.
    pub fn bar_ui(&mut self, ui: &mut egui::Ui, live: &mut LiveSim, pick_file: &mut bool) {
        let mut r = ui.button("copy link");
        if r.hovered() || r.clicked() {
            self.update(live);
        }
        if r.hovered() {
            let mut hover = format!(
                "Copy a link that opens this setup: every key that differs from the default \
                 preset ({} now)",
                self.link.pairs.len()
            );
            for c in self.caveats(live) {
                hover += &format!("\n{c}");
            }
            r = r.on_hover_text(hover);
        }
        if r.clicked() {
            let url = self.url();
            ui.ctx().copy_text(url.clone());
            live.messages.note(format!("link copied: {url}"));
            for c in self.caveats(live) {
                live.messages.note(c);
            }
            self.copied = Some(url);
        }
        self.rects.push(("share.copy_link".into(), r.rect));
        for (kind, label, hover) in [
            (
                ExportKind::Csv,
                "CSV",
                "Export the run as CSV: the columns of `mrarm simulate --out`, from t = 0 to the \
                 run's duration",
            ),
            (
                ExportKind::Json,
                "JSON",
                "Export the run's summary metrics as JSON (as `mrarm simulate --summary`)",
            ),
        ] {
            let r = ui.button(label).on_hover_text(hover);
            if r.clicked() {
                self.export(live, kind);
            }
            self.rects
                .push((format!("share.export_{}", label.to_lowercase()), r.rect));
        }
        let r = ui
            .button("import…")
            .on_hover_text("Open a scenario TOML, a measured-motion CSV (t, z_A, theta) or a road CSV (x, z); dropping a file on the window does the same");
        if r.clicked() {
            if cfg!(target_arch = "wasm32") {
                *pick_file = true;
            } else {
                // the desktop opens files by path: the control panel's field
                live.messages
                    .note("type the file's path in the control panel's Open field, or drop the file on the window".into());
            }
        }
        self.rects.push(("share.import".into(), r.rect));
    }

    /// Runs the export of `kind`: a download in the browser, the save window on the desktop.
    pub fn export(&mut self, live: &mut LiveSim, kind: ExportKind) {
        match export(live, kind) {
            Ok(e) => {
                if cfg!(target_arch = "wasm32") {
                    if let Err(msg) = crate::widgets::save::save_text(&e.name, kind.mime(), &e.text)
                    {
                        live.messages.note(format!("the download failed: {msg}"));
                    }
                } else {
                    self.saving = Some(kind);
                    if self.save_path.is_empty()
                        || !self
                            .save_path
                            .ends_with(kind.file_name().rsplit('.').next().unwrap_or(""))
                    {
                        self.save_path = kind.file_name().into();
                    }
                }
                self.last_export = Some(e);
            }
            Err(e) => live.messages.error(&e, "not exported"),
        }
    }

    /// The desktop's save window: a path and Save (writes `last_export` there).
    pub fn save_window(&mut self, ctx: &egui::Context, live: &mut LiveSim) {
        let Some(kind) = self.saving else { return };
        let mut open = true;
        let mut done = false;
        egui::Window::new("save the export")
            .open(&mut open)
            .collapsible(false)
            .show(ctx, |ui| {
                let what = match kind {
                    ExportKind::Csv => "the run's time series (CSV)",
                    ExportKind::Json => "the run's summary (JSON)",
                };
                ui.label(format!("Save {what} to the file:"));
                ui.add(
                    egui::TextEdit::singleline(&mut self.save_path)
                        .hint_text(kind.file_name())
                        .desired_width(320.0),
                );
                ui.horizontal(|ui| {
                    if ui.button("Save").clicked() {
                        done = true;
                    }
                    if ui.button("Cancel").clicked() {
                        self.saving = None;
                    }
                });
            });
        if !open {
            self.saving = None;
        }
        if done {
            if let Some(e) = &self.last_export {
                match crate::widgets::save::save_text(&self.save_path, kind.mime(), &e.text) {
                    Ok(_) => {
                        live.messages.note(format!(
                            "saved {} ({} bytes) to {}",
                            e.name,
                            e.text.len(),
                            self.save_path
                        ));
                        self.saving = None;
                    }
                    Err(msg) => live.messages.note(msg),
                }
            }
        }
    }
}

/// The export of the running setup: its run from t = 0 to its duration, as the command line
/// writes it (the CSV's header is the model's column table, numbers in shortest round-trip
/// form; the summary is pretty JSON with a final newline).
pub fn export(live: &LiveSim, kind: ExportKind) -> SimResult<Exported> {
    let model = live.model().clone();
    let table = model.plant.columns(&model);
    let header: Vec<String> = table.iter().map(|c| c.name.clone()).collect();
    let mut rows: Vec<Vec<f64>> = Vec::new();
    let want_rows = kind == ExportKind::Csv;
    let summary = mrarm_core::run::run_streaming(
        model,
        &mut |s| {
            if want_rows {
                rows.push(table.iter().map(|c| c.value(s)).collect());
            }
        },
        &mut |_| {},
    )?;
    Ok(match kind {
        ExportKind::Csv => Exported {
            name: kind.file_name().into(),
            rows: rows.len(),
            text: csv_text(&header, rows),
        },
        ExportKind::Json => Exported {
            name: kind.file_name().into(),
            rows: 0,
            text: serde_json::to_string_pretty(&summary).unwrap_or_default() + "\n",
        },
    })
}
