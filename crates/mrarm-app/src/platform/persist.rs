//! What the app remembers between visits: the layout, the UI scale, the plots' legend and added
//! traces, the last setup as its scenario TOML and the pinned references (run again on restore). One `#[serde(default)]` struct, written as
//! JSON: in the browser to eframe's storage (the page's localStorage, key [`KEY`]), on the
//! desktop to a file ([`native_path`]). eframe's `persistence` feature is not used: it would
//! compile serde and RON into egui for the whole of egui's memory (window positions we do not
//! need) and add them to the page's wasm.
//!
//! A URL with a query starts from the preset and the query, not from the remembered setup, so a
//! shared link opens what it says. A setup that reads a file the user loaded is not remembered.

use crate::panels::layout::PanelChoices;
use crate::MrArmApp;
use mrarm_core::Scenario;
use serde::{Deserialize, Serialize};

/// The storage key (browser) and file stem (desktop).
pub const KEY: &str = "mrarm_ui";

/// The remembered state.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct UiState {
    /// Control panel shown (`None`: follows the window's width).
    pub controls: Option<bool>,
    /// Metrics panel shown (`None`: follows the window's width).
    pub metrics: Option<bool>,
    /// Plots fill the window.
    pub plots_maximised: bool,
    /// egui's zoom factor, the UI scale over the browser's zoom (1 = 100 %).
    pub zoom: Option<f32>,
    /// The plots' legend rows shown.
    pub legend: Option<bool>,
    /// Output columns added to plots: (plot title, column name).
    pub added_traces: Vec<(String, String)>,
    /// The last setup, as scenario TOML.
    pub scenario_toml: Option<String>,
    /// The pinned references (name, scenario TOML), oldest first; not those that read a file the
    /// user loaded.
    pub references: Vec<(String, String)>,
}

impl UiState {
    /// The state of `app` now.
    pub fn of(app: &MrArmApp, zoom: f32) -> UiState {
        UiState {
            controls: app.layout.controls,
            metrics: app.layout.metrics,
            plots_maximised: app.layout.plots_maximised,
            zoom: Some(zoom),
            legend: Some(app.plots.legend),
            added_traces: app.plots.added.clone(),
            scenario_toml: app
                .live
                .data_names
                .is_empty()
                .then(|| app.live.scenario.to_toml()),
            references: app
                .compare
                .references
                .iter()
                .filter(|r| r.data.is_empty())
                .map(|r| (r.name.clone(), r.scenario.to_toml()))
                .collect(),
        }
    }

    /// Reads the JSON; unreadable text gives the defaults.
    pub fn from_json(text: &str) -> UiState {
        serde_json::from_str(text).unwrap_or_default()
    }

    /// The JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).unwrap_or_default()
    }
}

impl MrArmApp {
    /// The state to remember, as JSON.
    pub fn ui_state_json(&self, ctx: &eframe::egui::Context) -> String {
        UiState::of(self, ctx.zoom_factor()).to_json()
    }

    /// Restores remembered state; the setup only when `with_setup` (no URL query). A setup that
    /// no longer loads is reported and the preset stays.
    pub fn restore(&mut self, ctx: &eframe::egui::Context, json: &str, with_setup: bool) {
        let s = UiState::from_json(json);
        self.layout = PanelChoices {
            controls: s.controls,
            metrics: s.metrics,
            plots_maximised: s.plots_maximised,
        };
        if let Some(z) = s.zoom.filter(|z| z.is_finite() && (0.2..=5.0).contains(z)) {
            ctx.set_zoom_factor(z);
        }
        if let Some(l) = s.legend {
            self.plots.legend = l;
        }
        self.plots.added = s.added_traces;
        // the references are run again (each a complete run of its setup)
        if self.compare.references.is_empty() {
            for (name, text) in s.references {
                match Scenario::from_toml_str(&text, "a remembered reference") {
                    Ok(sc) => {
                        self.compare.pin_scenario(sc, name);
                    }
                    Err(e) => self
                        .live
                        .messages
                        .error(&e, "a remembered reference was not pinned"),
                }
            }
        }
        if let (true, Some(text)) = (with_setup, s.scenario_toml) {
            match Scenario::from_toml_str(&text, "the last setup") {
                Ok(sc) if sc == self.live.scenario => {}
                Ok(sc) => {
                    if self.live.load(sc, vec![]) {
                        self.live.messages.note(
                            "the last setup is back (load a preset to start from one)".to_string(),
                        );
                    }
                }
                Err(e) => self
                    .live
                    .messages
                    .error(&e, "the last setup was not restored; the preset runs"),
            }
        }
        self.saved_state = Some(json.to_string());
    }
}

/// The desktop's file: `$MRARM_UI_STATE`, else `$XDG_CONFIG_HOME/mrarm/ui.json`, else
/// `~/.config/mrarm/ui.json`; `None` without a home.
#[cfg(not(target_arch = "wasm32"))]
pub fn native_path() -> Option<std::path::PathBuf> {
    use std::path::PathBuf;
    if let Some(p) = std::env::var_os("MRARM_UI_STATE") {
        return Some(PathBuf::from(p));
    }
    let dir = std::env::var_os("XDG_CONFIG_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".config")))?;
    Some(dir.join("mrarm").join("ui.json"))
}

/// Writes the desktop's file when the state changed since it was read or last written (the
/// app calls it every couple of seconds and on exit).
#[cfg(not(target_arch = "wasm32"))]
pub fn save_native(app: &mut MrArmApp, ctx: &eframe::egui::Context) {
    let Some(path) = app.persist_file.clone() else {
        return;
    };
    let json = app.ui_state_json(ctx);
    if app.saved_state.as_deref() == Some(json.as_str()) {
        return;
    }
    if let Some(dir) = path.parent() {
        let _ = std::fs::create_dir_all(dir);
    }
    if std::fs::write(&path, &json).is_ok() {
        app.saved_state = Some(json);
    }
}
