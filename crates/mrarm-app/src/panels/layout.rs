//! Which panels are shown and the top bar that toggles them. On a narrow or zoomed window the
//! side panels collapse (the top bar then carries the run button and the key metrics) so that
//! the scene and the plots keep their room; the plots can be maximised (a presentation mode);
//! the UI scale follows the browser's zoom and Ctrl+= / Ctrl+- (also the A−/A+ buttons).

use crate::live::runner::RunState;
use crate::panels::metrics;
use crate::MrArmApp;
use eframe::egui;

/// Narrower than this [points], the metrics panel collapses.
pub const METRICS_MIN_WIDTH: f32 = 1250.0;
/// Narrower than this [points], the control panel collapses too.
pub const CONTROLS_MIN_WIDTH: f32 = 900.0;

/// The user's choices; `None` follows the window's width.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PanelChoices {
    /// Show the control panel.
    pub controls: Option<bool>,
    /// Show the metrics panel.
    pub metrics: Option<bool>,
    /// Plots fill the window (presentation mode).
    pub plots_maximised: bool,
}

/// The panels shown this frame.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PanelsShown {
    /// The control panel.
    pub controls: bool,
    /// The metrics panel.
    pub metrics: bool,
}

impl PanelChoices {
    /// What to show on a window of `size` points.
    pub fn shown(&self, size: egui::Vec2) -> PanelsShown {
        if self.plots_maximised {
            return PanelsShown {
                controls: false,
                metrics: false,
            };
        }
        PanelsShown {
            controls: self.controls.unwrap_or(size.x >= CONTROLS_MIN_WIDTH),
            metrics: self.metrics.unwrap_or(size.x >= METRICS_MIN_WIDTH),
        }
    }
}

/// The top bar.
pub fn top_bar(app: &mut MrArmApp, ui: &mut egui::Ui, shown: PanelsShown) {
    ui.horizontal_wrapped(|ui| {
        let mut c = shown.controls;
        if ui
            .toggle_value(&mut c, "controls")
            .on_hover_text("Show or hide the control panel")
            .changed()
        {
            app.layout.controls = Some(c);
            app.layout.plots_maximised = false;
        }
        let mut m = shown.metrics;
        if ui
            .toggle_value(&mut m, "metrics")
            .on_hover_text("Show or hide the metrics panel")
            .changed()
        {
            app.layout.metrics = Some(m);
            app.layout.plots_maximised = false;
        }
        let mut p = app.layout.plots_maximised;
        if ui
            .toggle_value(&mut p, "full-window plots")
            .on_hover_text("Plots fill the window (presentation mode); again to return")
            .changed()
        {
            app.layout.plots_maximised = p;
        }
        let d = ui
            .toggle_value(&mut app.designer.open, "damper designer")
            .on_hover_text(
                "Size an MR damper for the forces the arm needs (as `mrarm design`); it takes the \
                 place of the scene and the plots while open",
            );
        // the designer's rectangles are collected anew each frame, starting here
        app.designer.rects.clear();
        app.designer.rects.push(("designer.open".into(), d.rect));
        if d.changed() && app.designer.open {
            app.sweep.open = false;
        }
        let w = ui.toggle_value(&mut app.sweep.open, "sweep").on_hover_text(
            "Run the setup over a grid of one or two keys and plot a metric (as `mrarm \
                 sweep`); it takes the place of the scene and the plots while open",
        );
        if w.changed() && app.sweep.open {
            app.designer.open = false;
        }
        app.designer.rects.push(("sweep.open".into(), w.rect));
        let l = ui
            .toggle_value(&mut app.lessons.open, "lessons")
            .on_hover_text(
                "Guided experiments from the paper: each loads a setup and says what to watch",
            );
        app.lessons.rects.clear();
        app.lessons.rects.push(("lessons.open".into(), l.rect));
        ui.toggle_value(&mut app.lessons.about_open, "about the model")
            .on_hover_text("The equations the simulator solves");
        crate::views::analysis::toggles(app, ui);
        ui.separator();
        let ctx = ui.ctx().clone();
        if ui
            .small_button("A-")
            .on_hover_text("Smaller UI (Ctrl+-)")
            .clicked()
        {
            egui::gui_zoom::zoom_out(&ctx);
        }
        ui.label(format!("{:.0} %", ctx.pixels_per_point() * 100.0))
            .on_hover_text("UI scale: follows the browser's zoom, Ctrl+= and Ctrl+-");
        let plus = ui.small_button("A+").on_hover_text("Larger UI (Ctrl+=)");
        if plus.clicked() {
            egui::gui_zoom::zoom_in(&ctx);
        }
        ui.separator();
        app.share.rects.clear();
        if app.screen.x < CONTROLS_MIN_WIDTH {
            // a narrow window: the share and view buttons in one menu, so the bar stays one row
            ui.menu_button("share · view", |ui| {
                app.share
                    .bar_ui(ui, &mut app.live, &mut app.controls.pick_file);
                ui.toggle_value(&mut app.plots.legend, "legends");
                ui.toggle_value(&mut app.help_open, "keyboard shortcuts (?)");
            });
        } else {
            app.share
                .bar_ui(ui, &mut app.live, &mut app.controls.pick_file);
            ui.separator();
            ui.toggle_value(&mut app.plots.legend, "legends")
                .on_hover_text("Show the names of the plotted traces above each plot");
            ui.toggle_value(&mut app.help_open, "?")
                .on_hover_text("Keyboard shortcuts (?)");
        }
        app.share.rects.push(("ui.scale_up".into(), plus.rect));
        if !shown.controls {
            // the panel with the run controls is hidden: keep the essentials here
            ui.separator();
            let state = app.live.run_state();
            let label = match state {
                RunState::Running => "Pause",
                RunState::Paused => "Play",
                RunState::Ended => "Replay",
                RunState::Stopped => "Play",
            };
            if ui
                .add_enabled(state != RunState::Stopped, egui::Button::new(label))
                .clicked()
            {
                app.live.play_pause();
            }
            if ui.button("Reset").clicked() {
                app.controls.reset(&mut app.live);
            }
            ui.label(format!("t = {:.2} s", app.live.sim.time()));
        }
        if !shown.metrics && app.live.model().plant.has_arm() {
            ui.separator();
            let s = app.live.summary();
            let text = format!(
                "rms |dC| {:.2} mm · peak {:.2} mm · settling {}",
                s.rms_d_c * 1e3,
                s.peak_d_c * 1e3,
                metrics::settling_text(
                    &s,
                    app.live.latest().d_c_abs(),
                    app.live.scenario.sim.settle_band,
                    app.live.metrics_since
                )
            );
            // elided to the room left on the bar's row (full text on hover) rather than wrapped:
            // a figure that grows by a digit must not move the whole window down by a row
            let room = ui.available_size_before_wrap().x;
            let size = egui::vec2(room.max(120.0), ui.spacing().interact_size.y);
            ui.allocate_ui_with_layout(
                size,
                egui::Layout::left_to_right(egui::Align::Center),
                |ui| ui.add(egui::Label::new(text).truncate()),
            );
        }
    });
}
