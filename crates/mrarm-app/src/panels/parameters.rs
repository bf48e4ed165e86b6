//! The parameter section of the control panel: only the controls that act on the model that runs
//! (no bump or speed with measured motion, no current without an MR damper, no arm for the
//! two-mass oscillator).

use crate::live::runner::LiveSim;
use crate::panels::controls::Controls;
use crate::widgets::param_keys;
use eframe::egui;
use mrarm_core::damper::DamperModel;
use mrarm_core::scenario::{DamperConfig, Law, ProfileKind, Switching};

/// Draws the parameter section.
pub fn ui(c: &mut Controls, ui: &mut egui::Ui, live: &mut LiveSim) {
    if live.scenario.model.has_arm() {
        egui::CollapsingHeader::new("road and drive")
            .default_open(true)
            .show(ui, |ui| road(c, ui, live));
        egui::CollapsingHeader::new("arm")
            .default_open(true)
            .show(ui, |ui| {
                for k in [
                    param_keys::C1,
                    param_keys::C2,
                    param_keys::B1,
                    param_keys::B2,
                    param_keys::M_B,
                    param_keys::M_C,
                    param_keys::PAYLOAD,
                ] {
                    c.param(ui, live, k, None);
                }
            });
        egui::CollapsingHeader::new("dampers and control")
            .default_open(true)
            .show(ui, |ui| {
                let mut s = live.scenario.clone();
                for (k, d) in [&mut s.damper1, &mut s.damper2].into_iter().enumerate() {
                    let at = if k == 0 { "A, shoulder" } else { "B, elbow" };
                    damper_model_combo(ui, &format!("damper {} ({at})", k + 1), d);
                }
                if s != live.scenario {
                    c.apply(live, s);
                }
                let mr = [
                    live.scenario.damper1.model().is_controllable(),
                    live.scenario.damper2.model().is_controllable(),
                ];
                control(c, ui, live, mr);
            });
    } else {
        ui.label("Two-mass oscillator (paper Fig. 3)");
        let mut s = live.scenario.clone();
        damper_model_combo(ui, "damper", &mut s.quarter_car.damper);
        if s != live.scenario {
            c.apply(live, s);
        }
        let m = live.scenario.quarter_car.damper.model();
        if m == DamperModel::Viscous {
            c.param(ui, live, param_keys::QC_DAMPING, None);
        }
        control(c, ui, live, [m.is_controllable(), false]);
    }
}

fn road(c: &mut Controls, ui: &mut egui::Ui, live: &mut LiveSim) {
    if live.scenario.chassis.motion.is_some() {
        ui.label(
            egui::RichText::new(
                "The measured base motion drives the arm: the road's bump and the speed do not \
                 act on it, so their controls are hidden.",
            )
            .small(),
        );
        return;
    }
    if matches!(
        live.scenario.terrain.profile,
        ProfileKind::Step | ProfileKind::Steps
    ) {
        c.param(ui, live, param_keys::HEIGHT, None);
        c.param(ui, live, param_keys::LENGTH, None);
    }
    c.param(ui, live, param_keys::SPEED, None);
}

fn damper_model_combo(ui: &mut egui::Ui, label: &str, d: &mut DamperConfig) {
    let mut m = d.model();
    egui::ComboBox::from_label(label)
        .selected_text(model_name(m))
        .show_ui(ui, |ui| {
            for x in DamperModel::ALL {
                ui.selectable_value(&mut m, x, model_name(x));
            }
        });
    if m != d.model() {
        d.damper.kind = d.damper.kind.switched_to(m);
    }
}

/// The control law and its settings, for the MR dampers `mr` (at A, at B) that run.
fn control(c: &mut Controls, ui: &mut egui::Ui, live: &mut LiveSim, mr: [bool; 2]) {
    if !mr[0] && !mr[1] {
        ui.label(
            egui::RichText::new(
                "No MR damper in this setup: there is no coil current to set or control.",
            )
            .small(),
        );
        return;
    }
    let mut s = live.scenario.clone();
    egui::ComboBox::from_label("control law")
        .selected_text(law_name(s.control.law))
        .show_ui(ui, |ui| {
            for l in Law::ALL {
                ui.selectable_value(&mut s.control.law, l, law_name(l));
            }
        });
    if matches!(s.control.law, Law::Skyhook | Law::Groundhook | Law::Hybrid) {
        ui.horizontal(|ui| {
            ui.selectable_value(&mut s.control.switching, Switching::OnOff, "on-off");
            ui.selectable_value(
                &mut s.control.switching,
                Switching::Continuous,
                "continuous",
            );
        });
    }
    if s != live.scenario {
        c.apply(live, s);
    }
    match live.scenario.control.law {
        Law::Constant => currents(c, ui, live, mr),
        Law::Skyhook | Law::Groundhook | Law::Hybrid => {
            c.param(ui, live, param_keys::SKYHOOK, None);
            c.param(ui, live, param_keys::GROUNDHOOK, None);
            if live.scenario.control.law == Law::Hybrid {
                c.param(ui, live, param_keys::ALPHA, None);
            }
        }
        Law::Feedback => {
            c.param(ui, live, param_keys::KP, None);
            c.param(ui, live, param_keys::KD, None);
        }
        Law::Pulse => {
            c.param(ui, live, param_keys::PULSE_CURRENT, None);
            c.param(ui, live, param_keys::PULSE_PERIOD, None);
            c.param(ui, live, param_keys::PULSE_WIDTH, None);
        }
    }
}

/// The constant currents: one slider per MR damper, or one for both. "One current for both" is
/// only on while both run at the same current; ticking it gives damper 2 the current of damper 1.
fn currents(c: &mut Controls, ui: &mut egui::Ui, live: &mut LiveSim, mr: [bool; 2]) {
    let (i1, i2) = (
        param_keys::get(&live.scenario, param_keys::CURRENT1).unwrap_or(0.0),
        param_keys::get(&live.scenario, param_keys::CURRENT2).unwrap_or(0.0),
    );
    if !(mr[0] && mr[1]) {
        let key = if mr[0] {
            param_keys::CURRENT1
        } else {
            param_keys::CURRENT2
        };
        c.param(ui, live, key, None);
        return;
    }
    if c.one_current && i1 != i2 {
        c.one_current = false;
    }
    let mut one = c.one_current;
    if ui
        .checkbox(&mut one, "one current for both")
        .on_hover_text("Both dampers run at the same coil current")
        .changed()
    {
        c.one_current = one;
        if one && i1 != i2 {
            c.set(live, &[(param_keys::CURRENT2, i1)]);
        }
    }
    if c.one_current {
        let Some(p) = param_keys::find(param_keys::CURRENT1) else {
            return;
        };
        let label = format!("current I [{}]", p.unit());
        let rejected = c
            .rejected
            .iter()
            .find(|(k, _)| k == param_keys::CURRENT1)
            .map(|r| r.1);
        if let Some(v) = param_keys::slider(ui, p, &label, &live.scenario, rejected, &mut c.rects) {
            c.set(
                live,
                &[(param_keys::CURRENT1, v), (param_keys::CURRENT2, v)],
            );
        }
    } else {
        c.param(ui, live, param_keys::CURRENT1, None);
        c.param(ui, live, param_keys::CURRENT2, None);
    }
    let running = live.sim.model.controller.initial_command();
    ui.label(
        egui::RichText::new(format!(
            "running: I1 = {:.2} A, I2 = {:.2} A",
            running[0], running[1]
        ))
        .small(),
    );
}

fn model_name(m: DamperModel) -> &'static str {
    match m {
        DamperModel::Bingham => "bingham (MR)",
        DamperModel::BoucWen => "bouc-wen (MR)",
        DamperModel::Maxwell => "maxwell (MR)",
        DamperModel::Viscous => "viscous",
        DamperModel::None => "none",
        DamperModel::RotaryShear => "rotary-shear (MR)",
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
