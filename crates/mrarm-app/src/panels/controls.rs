//! The control panel on the left: the run controls, the setup (presets and files) and the
//! parameters. This file holds the panel's state, the run controls, and the one path by which a
//! control changes a scenario key (validated by the core; a refusal becomes a message).

use crate::live::runner::{LiveSim, RunState};
use crate::widgets::param_keys;
use eframe::egui;
use mrarm_core::Scenario;

/// How far "Step" advances.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum StepSize {
    /// One display frame at 60 Hz (1/60 s).
    #[default]
    Frame,
    /// 10 ms.
    Ms10,
    /// 0.1 s.
    Ms100,
}

impl StepSize {
    /// Simulated seconds.
    pub fn seconds(self) -> f64 {
        match self {
            StepSize::Frame => 1.0 / 60.0,
            StepSize::Ms10 => 0.01,
            StepSize::Ms100 => 0.1,
        }
    }

    /// What the page calls it.
    pub fn name(self) -> &'static str {
        match self {
            StepSize::Frame => "one frame",
            StepSize::Ms10 => "10 ms",
            StepSize::Ms100 => "0.1 s",
        }
    }
}

/// UI state of the control panel (not part of the scenario).
#[derive(Clone, Debug, Default)]
pub struct Controls {
    /// One current slider for both dampers.
    pub one_current: bool,
    /// Path typed for "open" on the desktop.
    pub path: String,
    /// Screen rectangles of named widgets (for the browser test hooks).
    pub rects: Vec<(String, egui::Rect)>,
    /// A request to open the browser's file picker.
    pub pick_file: bool,
    /// How far "Step" advances.
    pub step: StepSize,
    /// Values the core refused, by key, shown in red in their sliders until replaced or dismissed.
    pub rejected: Vec<(String, f64)>,
}

impl Controls {
    /// What Reset (and the r key) does: back to t = 0 with the last valid setup, and the refused
    /// values' marks cleared.
    pub fn reset(&mut self, live: &mut LiveSim) {
        live.reset();
        self.rejected.clear();
    }

    /// Draws the panel and applies what the user changed.
    pub fn ui(&mut self, ui: &mut egui::Ui, live: &mut LiveSim) {
        self.rects.clear();
        // a value stays red only while its message is on screen
        self.rejected.retain(|(k, _)| {
            live.messages
                .list
                .iter()
                .any(|m| m.key.as_deref() == Some(k.as_str()))
        });
        ui.heading("mrarm");
        ui.label("Tracked robot with a compliant arm and MR dampers");
        ui.separator();
        self.run_ui(ui, live);
        ui.separator();
        crate::panels::setup::ui(self, ui, live);
        ui.separator();
        crate::panels::parameters::ui(self, ui, live);
    }

    fn run_ui(&mut self, ui: &mut egui::Ui, live: &mut LiveSim) {
        let state = live.run_state();
        ui.horizontal_wrapped(|ui| {
            let (label, tip) = match state {
                RunState::Running => ("Pause", "Pause the run (plots can be zoomed while paused)"),
                RunState::Paused => ("Play", "Go on from here"),
                RunState::Ended => ("Replay", "Run again from t = 0"),
                RunState::Stopped => ("Play", "The run stopped with an error: Reset starts it again"),
            };
            let enabled = state != RunState::Stopped;
            if ui
                .add_enabled(enabled, egui::Button::new(label))
                .on_hover_text(tip)
                .on_disabled_hover_text(tip)
                .clicked()
            {
                live.play_pause();
            }
            let can_step = matches!(state, RunState::Running | RunState::Paused);
            if ui
                .add_enabled(can_step, egui::Button::new("Step"))
                .on_hover_text(format!(
                    "Pause and advance {} of simulated time",
                    self.step.name()
                ))
                .clicked()
            {
                live.step(self.step.seconds());
            }
            egui::ComboBox::from_id_salt("step size")
                .selected_text(self.step.name())
                .width(80.0)
                .show_ui(ui, |ui| {
                    for s in [StepSize::Frame, StepSize::Ms10, StepSize::Ms100] {
                        ui.selectable_value(&mut self.step, s, s.name());
                    }
                })
                .response
                .on_hover_text("How far Step advances");
            if ui
                .button("Reset")
                .on_hover_text(
                    "Back to t = 0 at the static equilibrium of the last valid setup; clears errors",
                )
                .clicked()
            {
                self.reset(live);
            }
        });
        let t = live.sim.time();
        let word = match state {
            RunState::Ended => format!("ended at t = {t:.2} s"),
            other => format!(
                "{} · t = {t:.2} s of {:.1} s",
                other.word(),
                live.scenario.sim.duration
            ),
        };
        // one row whether or not the run keeps up, so that nothing below it moves when it falls
        // behind; the reason is in the tooltip
        ui.horizontal(|ui| {
            ui.label(egui::RichText::new(word).strong());
            if let Some(note) = live.pace.behind() {
                ui.label(
                    egui::RichText::new(format!(
                        "· {:.2}× real time",
                        live.pace.ratio() * live.speed
                    ))
                    .color(ui.visuals().warn_fg_color),
                )
                .on_hover_text(note);
            }
        });
        ui.horizontal(|ui| {
            ui.add_enabled(
                !live.fast,
                egui::Slider::new(&mut live.speed, 0.1..=4.0)
                    .logarithmic(true)
                    .text("speed ×"),
            )
            .on_hover_text("Simulated seconds per wall-clock second");
        });
        let fast = ui.checkbox(&mut live.fast, "as fast as possible");
        // the browser tests click it (the endurance run)
        self.rects.push(("fast".to_string(), fast.rect));
        ui.checkbox(&mut live.loop_drive, "loop the drive")
            .on_hover_text("Start over when the run's duration is reached");
        self.param(ui, live, param_keys::DURATION, None);
    }

    /// A slider for one key; a change goes through [`Controls::set`].
    pub fn param(&mut self, ui: &mut egui::Ui, live: &mut LiveSim, key: &str, label: Option<&str>) {
        let Some(p) = param_keys::find(key) else {
            return;
        };
        let rejected = self.rejected.iter().find(|(k, _)| k == key).map(|r| r.1);
        let label = label.map_or_else(|| p.label(), str::to_string);
        if let Some(v) =
            param_keys::slider(ui, p, &label, &live.scenario, rejected, &mut self.rects)
        {
            self.set(live, &[(key, v)]);
        }
    }

    /// Sets keys of the running scenario; the core validates. A refusal is reported in the
    /// page's words, the refused value stays visible in its slider, and the run goes on with the
    /// last valid setup.
    pub fn set(&mut self, live: &mut LiveSim, changes: &[(&str, f64)]) {
        let result = param_keys::set(&live.scenario, changes).and_then(|s| live.apply(s));
        let key = changes[0].0;
        match result {
            Ok(()) => {
                for (k, _) in changes {
                    live.messages.forget(Some(k));
                    self.rejected.retain(|(r, _)| r != k);
                }
            }
            Err(e) => {
                let running = param_keys::get(&live.scenario, key)
                    .map(|v| param_keys::show_value(key, &format!("{v}")))
                    .unwrap_or_default();
                let outcome = format!(
                    "not applied; the run goes on with {} = {running}",
                    param_keys::short_of(key)
                );
                live.messages.error_about(key, &e, &outcome);
                for (k, v) in changes {
                    self.rejected.retain(|(r, _)| r != k);
                    self.rejected.push((k.to_string(), *v));
                }
            }
        }
    }

    /// Applies a scenario edited in place (a choice such as a damper model or a control law).
    pub fn apply(&mut self, live: &mut LiveSim, s: Scenario) {
        live.apply_or_keep(s);
    }
}
