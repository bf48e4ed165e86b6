//! The analysis views (modes, frequency response, damper lab): the top bar's toggles open one
//! of them in place of the plots (the modes view keeps the scene, where it animates the chosen
//! mode shape), as the damper designer is shown. Each view calls the core's analysis, the one the
//! command line calls, for the running setup, and recomputes when a parameter of it changes.

use crate::views::damper_lab::DamperLab;
use crate::views::frf::FrfView;
use crate::views::modes::ModesView;
use crate::MrArmApp;
use eframe::egui;

/// Which analysis view is open.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum View {
    /// Natural frequencies, damping ratios, mode shapes animated in the scene.
    Modes,
    /// Bode plot of a transmissibility.
    Frf,
    /// The dampers on the test rig and the fluid's yield stress.
    DamperLab,
}

impl View {
    /// Every view, in the top bar's order.
    pub const ALL: [View; 3] = [View::Modes, View::Frf, View::DamperLab];

    /// The toggle's label (also the name in the test hooks).
    pub fn label(self) -> &'static str {
        match self {
            View::Modes => "modes",
            View::Frf => "FRF",
            View::DamperLab => "damper lab",
        }
    }

    fn help(self) -> &'static str {
        match self {
            View::Modes => {
                "Natural frequencies and damping ratios of the running setup (as `mrarm modes`); \
                 the chosen mode shape moves the robot in the scene"
            }
            View::Frf => {
                "Bode plot from z_A, theta or the road to an output (as `mrarm frf`): linear, or \
                 stepped sines of the full model on request"
            }
            View::DamperLab => {
                "Force-velocity and force-displacement loops of either damper at chosen currents \
                 (as `mrarm damper`), beside the fluid's yield stress against the field (Fig. 8)"
            }
        }
    }
}

/// The analysis views' state (not part of the scenario).
#[derive(Clone, Debug, Default)]
pub struct Analysis {
    /// The view shown, if any.
    pub open: Option<View>,
    /// The modes view.
    pub modes: ModesView,
    /// The FRF view.
    pub frf: FrfView,
    /// The damper lab.
    pub lab: DamperLab,
    /// Screen rectangles of the toggles (for the browser test hooks), as `analysis.NAME`.
    pub rects: Vec<(String, egui::Rect)>,
}

impl Analysis {
    /// The view's state for the test hooks: which view is open and each view's key figures.
    pub fn hook_state(&self) -> serde_json::Value {
        serde_json::json!({
            "open": self.open.map(View::label),
            "modes": self.modes.hook_state(),
            "frf": self.frf.hook_state(),
            "damper_lab": self.lab.hook_state(),
        })
    }
}

/// The toggles in the top bar: at most one view is open, and opening one closes the designer and
/// the sweep view.
pub fn toggles(app: &mut MrArmApp, ui: &mut egui::Ui) {
    app.analysis.rects.clear();
    for v in View::ALL {
        let mut on = app.analysis.open == Some(v);
        let r = ui.toggle_value(&mut on, v.label()).on_hover_text(v.help());
        if r.changed() {
            app.analysis.open = on.then_some(v);
            if on {
                app.designer.open = false;
                app.sweep.open = false;
            }
        }
        app.analysis
            .rects
            .push((format!("analysis.{}", v.label()), r.rect));
    }
    if app.designer.open || app.sweep.open {
        app.analysis.open = None;
    }
}

impl MrArmApp {
    /// Draws the open analysis view into the central panel.
    pub fn analysis_ui(&mut self, ui: &mut egui::Ui) {
        match self.analysis.open {
            Some(View::Modes) => {
                egui::Panel::left("modes table")
                    .resizable(true)
                    .default_size(340.0)
                    .show(ui, |ui| {
                        egui::ScrollArea::vertical()
                            .id_salt("modes")
                            .show(ui, |ui| self.analysis.modes.ui(ui, &self.live));
                    });
                self.analysis.modes.clock += ui.input(|i| i.stable_dt).min(0.1) as f64;
                match self.analysis.modes.animated() {
                    Some((model, sample)) => {
                        // at true scale: scene_of magnifies only the live run's deviations
                        self.scene_of(ui, Some(&model), sample);
                        let m = &self.analysis.modes;
                        if let Some(Ok(r)) = &m.result {
                            let f = r.modes.get(m.selected).map_or(0.0, |x| x.frequency_hz);
                            let rect = self.scene_layout.rect;
                            ui.painter_at(rect).text(
                                egui::pos2(rect.right() - 10.0, rect.top() + 36.0),
                                egui::Align2::RIGHT_TOP,
                                format!(
                                    "mode {} ({f:.3} Hz) on a flat road, one cycle per {} s",
                                    m.selected + 1,
                                    crate::views::modes::SHOWN_PERIOD
                                ),
                                egui::FontId::proportional(14.0),
                                crate::widgets::palette::ON_SKY,
                            );
                        }
                    }
                    None => self.scene_view(ui),
                }
                ui.ctx().request_repaint();
            }
            Some(View::Frf) => {
                self.analysis.frf.ui(ui, &self.live);
                let f = &self.analysis.frf;
                for (name, r) in [("stepped", f.stepped_button), ("cancel", f.cancel_button)] {
                    if let Some(r) = r {
                        self.analysis
                            .rects
                            .push((format!("analysis.frf.{name}"), r));
                    }
                }
            }
            Some(View::DamperLab) => self.analysis.lab.ui(ui, &self.live),
            None => {}
        }
    }
}

/// One legend entry, drawn beside the plots rather than over them: a short line (or a dot, for
/// points) in the trace's colour, then the text in that colour.
pub fn legend_item(ui: &mut egui::Ui, color: egui::Color32, text: impl Into<String>, dot: bool) {
    let (r, _) = ui.allocate_exact_size(egui::vec2(16.0, 12.0), egui::Sense::hover());
    if dot {
        ui.painter().circle_filled(r.center(), 4.0, color);
    } else {
        ui.painter().line_segment(
            [r.left_center(), r.right_center()],
            egui::Stroke::new(2.0, color),
        );
    }
    ui.colored_label(color, text.into());
}
