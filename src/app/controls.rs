//! The control panel: run controls, presets and files, and the sliders that edit the scenario.
//! A change takes effect at once; a change of structure resets the run.

use super::runner::LiveSim;
use crate::presets;
use crate::sim::scenario::{DamperModel, Law, ModelKind, ProfileKind, Scenario, Switching};
use crate::sim::Scenario as Sc;
use eframe::egui;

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
}

fn slider(
    ui: &mut egui::Ui,
    rects: &mut Vec<(String, egui::Rect)>,
    id: &str,
    value: &mut f64,
    range: std::ops::RangeInclusive<f64>,
    label: &str,
    tip: &str,
) -> bool {
    let r = ui
        .add(egui::Slider::new(value, range).text(label))
        .on_hover_text(tip);
    rects.push((id.to_string(), r.rect));
    r.changed()
}

impl Controls {
    /// Draws the panel and applies what the user changed.
    pub fn ui(&mut self, ui: &mut egui::Ui, live: &mut LiveSim) {
        self.rects.clear();
        ui.heading("mrarm");
        ui.label("Tracked robot with a compliant arm and MR dampers");
        ui.separator();
        ui.horizontal_wrapped(|ui| {
            let label = if live.paused { "Play" } else { "Pause" };
            if ui
                .button(label)
                .on_hover_text("Run or pause the simulation (plots can be zoomed while paused)")
                .clicked()
            {
                live.paused = !live.paused;
            }
            if ui
                .button("Step")
                .on_hover_text("Advance one output sample")
                .clicked()
            {
                live.paused = true;
                let dt = live.model().output_period;
                live.advance(dt);
            }
            if ui
                .button("Reset")
                .on_hover_text("Back to t = 0 at the static equilibrium")
                .clicked()
            {
                live.reset();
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
        ui.checkbox(&mut live.fast, "as fast as possible");
        ui.checkbox(&mut live.loop_drive, "loop the drive")
            .on_hover_text("Start over when the run's duration is reached");
        ui.separator();

        let mut s = live.scenario.clone();
        let before = s.clone();
        egui::ComboBox::from_label("preset")
            .selected_text("load a preset…")
            .show_ui(ui, |ui| {
                for p in presets::PRESETS {
                    if ui
                        .selectable_label(false, p.name)
                        .on_hover_text(presets::description(p))
                        .clicked()
                    {
                        if let Ok(sc) = Sc::from_toml_str(p.text, p.name) {
                            live.load(sc, vec![]);
                        }
                    }
                }
            });
        ui.horizontal(|ui| {
            if cfg!(target_arch = "wasm32") {
                if ui
                    .button("Open scenario or motion file…")
                    .on_hover_text("A scenario TOML, or a t,z_A,theta CSV of measured motion")
                    .clicked()
                {
                    self.pick_file = true;
                }
            } else {
                ui.add(
                    egui::TextEdit::singleline(&mut self.path)
                        .hint_text("path to .toml or .csv")
                        .desired_width(150.0),
                );
                if ui.button("Open").clicked() {
                    match std::fs::read_to_string(&self.path) {
                        Ok(text) => {
                            let name = self.path.clone();
                            open_text(live, &name, &text);
                        }
                        Err(e) => live.error = Some(format!("{}: {e}", self.path)),
                    }
                }
            }
        });
        ui.label(egui::RichText::new("or drop a file on the window").small());
        ui.separator();

        if s.model == ModelKind::Robot {
            egui::CollapsingHeader::new("road and drive")
                .default_open(true)
                .show(ui, |ui| {
                    let r = s.chassis.wheel_radius;
                    let mut h = s.terrain.height * 1e3;
                    if matches!(s.terrain.profile, ProfileKind::Step | ProfileKind::Steps) {
                        if slider(
                            ui,
                            &mut self.rects,
                            "height",
                            &mut h,
                            5.0..=(0.94 * r * 1e3).floor(),
                            "bump height h [mm]",
                            "Height of the rectangular protrusion (below the road-wheel radius)",
                        ) {
                            s.terrain.height = h / 1e3;
                        }
                        let mut l = s.terrain.length;
                        if slider(
                            ui,
                            &mut self.rects,
                            "length",
                            &mut l,
                            0.02..=2.0,
                            "bump length L [m]",
                            "Length of the protrusion along the road",
                        ) {
                            s.terrain.length = l;
                        }
                    }
                    let mut v = s.chassis.speed;
                    if slider(
                        ui,
                        &mut self.rects,
                        "speed",
                        &mut v,
                        0.1..=3.0,
                        "speed v [m/s]",
                        "Forward speed of the robot",
                    ) {
                        s.chassis.speed = v;
                    }
                });
            egui::CollapsingHeader::new("arm")
                .default_open(true)
                .show(ui, |ui| {
                    let a = &mut s.arm;
                    let rects = &mut self.rects;
                    slider(
                        ui,
                        rects,
                        "c1",
                        &mut a.c1,
                        500.0..=50_000.0,
                        "c1 [N m/rad]",
                        "Torsional stiffness of the rotary assembly at A (paper: c1)",
                    );
                    slider(
                        ui,
                        rects,
                        "c2",
                        &mut a.c2,
                        200.0..=20_000.0,
                        "c2 [N m/rad]",
                        "Torsional stiffness of the rotary assembly at B (paper: c2)",
                    );
                    slider(
                        ui,
                        rects,
                        "b1",
                        &mut a.b1,
                        0.0..=100.0,
                        "b1 [N m s/rad]",
                        "Viscous resistance of the assembly at A (paper: b1)",
                    );
                    slider(
                        ui,
                        rects,
                        "b2",
                        &mut a.b2,
                        0.0..=100.0,
                        "b2 [N m s/rad]",
                        "Viscous resistance of the assembly at B (paper: b2)",
                    );
                    slider(
                        ui,
                        rects,
                        "m_b",
                        &mut a.m_b,
                        0.5..=40.0,
                        "m_B [kg]",
                        "Mass concentrated at hinge B (paper: m_B)",
                    );
                    slider(
                        ui,
                        rects,
                        "m_c",
                        &mut a.m_c,
                        0.5..=40.0,
                        "m_C [kg]",
                        "Mass of the gripper at C (paper: m_C)",
                    );
                    slider(
                        ui,
                        rects,
                        "payload",
                        &mut a.payload,
                        0.0..=20.0,
                        "payload [kg]",
                        "Load held by the gripper at C",
                    );
                });
            egui::CollapsingHeader::new("dampers and control")
                .default_open(true)
                .show(ui, |ui| {
                    for (k, d) in [&mut s.damper1, &mut s.damper2].into_iter().enumerate() {
                        let mut model = d.model();
                        egui::ComboBox::from_label(format!("damper {} model", k + 1))
                            .selected_text(model_name(model))
                            .show_ui(ui, |ui| {
                                for m in DamperModel::ALL {
                                    ui.selectable_value(&mut model, m, model_name(m));
                                }
                            });
                        if model != d.model() {
                            d.damper.kind = d.damper.kind.switched_to(model);
                        }
                    }
                    damper_controls(ui, &mut s, self);
                });
        } else {
            ui.label("Two-mass oscillator (paper Fig. 3)");
            damper_controls(ui, &mut s, self);
        }
        if s != before {
            live.apply(s);
        }
    }
}

fn damper_controls(ui: &mut egui::Ui, s: &mut Scenario, c: &mut Controls) {
    egui::ComboBox::from_label("control law")
        .selected_text(law_name(s.control.law))
        .show_ui(ui, |ui| {
            for l in [
                Law::Constant,
                Law::Skyhook,
                Law::Groundhook,
                Law::Hybrid,
                Law::Feedback,
                Law::Pulse,
            ] {
                ui.selectable_value(&mut s.control.law, l, law_name(l));
            }
        });
    let i_max = s.control.i_max;
    match s.control.law {
        Law::Constant => {
            ui.checkbox(&mut c.one_current, "one current for both");
            if c.one_current {
                let mut i = s.control.current1;
                if slider(
                    ui,
                    &mut c.rects,
                    "current",
                    &mut i,
                    0.0..=i_max,
                    "current I [A]",
                    "Coil current of both MR dampers (field H = N I / 2h)",
                ) {
                    s.control.current1 = i;
                    s.control.current2 = i;
                }
            } else {
                slider(
                    ui,
                    &mut c.rects,
                    "current1",
                    &mut s.control.current1,
                    0.0..=i_max,
                    "current I1 [A]",
                    "Coil current of damper 1 at A",
                );
                slider(
                    ui,
                    &mut c.rects,
                    "current2",
                    &mut s.control.current2,
                    0.0..=i_max,
                    "current I2 [A]",
                    "Coil current of damper 2 at B",
                );
            }
        }
        Law::Skyhook | Law::Groundhook | Law::Hybrid => {
            ui.horizontal(|ui| {
                ui.selectable_value(&mut s.control.switching, Switching::OnOff, "on-off");
                ui.selectable_value(
                    &mut s.control.switching,
                    Switching::Continuous,
                    "continuous",
                );
            });
            slider(
                ui,
                &mut c.rects,
                "skyhook",
                &mut s.control.skyhook_gain,
                0.0..=5000.0,
                "skyhook gain",
                "Skyhook damping [N m s/rad; N s/m for the quarter car]",
            );
            slider(
                ui,
                &mut c.rects,
                "groundhook",
                &mut s.control.groundhook_gain,
                0.0..=5000.0,
                "groundhook gain",
                "Groundhook damping",
            );
            if s.control.law == Law::Hybrid {
                slider(
                    ui,
                    &mut c.rects,
                    "alpha",
                    &mut s.control.hybrid_alpha,
                    0.0..=1.0,
                    "hybrid share",
                    "Skyhook share of the hybrid law",
                );
            }
        }
        Law::Feedback => {
            slider(
                ui,
                &mut c.rects,
                "kp",
                &mut s.control.feedback_kp,
                0.0..=20_000.0,
                "Kp [N/m]",
                "Stiffness of the feedback on dC",
            );
            slider(
                ui,
                &mut c.rects,
                "kd",
                &mut s.control.feedback_kd,
                0.0..=5000.0,
                "Kd [N s/m]",
                "Damping of the feedback on dC'",
            );
        }
        Law::Pulse => {
            slider(
                ui,
                &mut c.rects,
                "pulse_current",
                &mut s.control.pulse_current,
                0.0..=i_max,
                "pulse current [A]",
                "Current during a pulse",
            );
            slider(
                ui,
                &mut c.rects,
                "pulse_period",
                &mut s.control.pulse_period,
                0.01..=1.0,
                "period [s]",
                "Pulse period",
            );
            let p = s.control.pulse_period;
            slider(
                ui,
                &mut c.rects,
                "pulse_width",
                &mut s.control.pulse_width,
                0.0..=p,
                "width [s]",
                "Pulse width",
            );
        }
    }
}

/// Opens a dropped or picked file: a scenario TOML, or measured motion for the current scenario.
pub fn open_text(live: &mut LiveSim, name: &str, text: &str) {
    let file = name.rsplit(['/', '\\']).next().unwrap_or(name).to_string();
    if file.to_ascii_lowercase().ends_with(".csv") {
        let mut s = live.scenario.clone();
        s.chassis.motion = Some(file.clone());
        s.sim.coupling = crate::sim::scenario::Coupling::OneWay;
        live.load(s, vec![(file, text.to_string())]);
    } else {
        match Sc::from_toml_str(text, &file) {
            Ok(s) => live.load(s, vec![]),
            Err(e) => live.error = Some(e.to_string()),
        }
    }
}

fn model_name(m: DamperModel) -> &'static str {
    match m {
        DamperModel::Bingham => "bingham (MR)",
        DamperModel::BoucWen => "bouc-wen (MR)",
        DamperModel::Maxwell => "maxwell (MR)",
        DamperModel::Viscous => "viscous",
        DamperModel::None => "none",
    }
}

fn law_name(l: Law) -> &'static str {
    match l {
        Law::Constant => "constant",
        Law::Skyhook => "skyhook",
        Law::Groundhook => "groundhook",
        Law::Hybrid => "hybrid",
        Law::Feedback => "feedback on dC",
        Law::Pulse => "pulse",
    }
}
