//! The setup section of the control panel: presets, opening a scenario or a measured-motion file,
//! and which data file is active.

use crate::live::runner::LiveSim;
use crate::panels::controls::Controls;
use crate::widgets::messages::Offer;
use eframe::egui;
use mrarm_core::column_names as col;
use mrarm_core::numerics::table_csv::parse_numeric_csv;
use mrarm_core::presets;
use mrarm_core::scenario::{Coupling, ProfileKind};
use mrarm_core::Scenario;

/// Draws the setup section.
pub fn ui(c: &mut Controls, ui: &mut egui::Ui, live: &mut LiveSim) {
    egui::ComboBox::from_label("preset")
        .selected_text("load a preset…")
        .show_ui(ui, |ui| {
            for p in presets::PRESETS {
                if ui
                    .selectable_label(false, p.name)
                    .on_hover_text(presets::description(p))
                    .clicked()
                {
                    match Scenario::from_toml_str(p.text, p.name) {
                        Ok(sc) => {
                            live.load(sc, vec![]);
                        }
                        Err(e) => live.messages.error(&e, "preset not loaded"),
                    }
                }
            }
        });
    ui.horizontal(|ui| {
        if cfg!(target_arch = "wasm32") {
            if ui
                .button("Open scenario or motion file…")
                .on_hover_text("A scenario TOML, a t,z_A,theta CSV of measured motion or an x,z CSV of a road profile")
                .clicked()
            {
                c.pick_file = true;
            }
        } else {
            ui.add(
                egui::TextEdit::singleline(&mut c.path)
                    .hint_text("path to .toml or .csv")
                    .desired_width(150.0),
            );
            if ui.button("Open").clicked() {
                match std::fs::read_to_string(&c.path) {
                    Ok(text) => {
                        let name = c.path.clone();
                        open_text(live, &name, &text);
                    }
                    Err(e) => live.messages.note(format!("cannot read {}: {e}", c.path)),
                }
            }
        }
    });
    ui.label(egui::RichText::new("or drop a file on the window").small());
    active_files(ui, live);
}

/// The data files the running model reads, named on the page.
fn active_files(ui: &mut egui::Ui, live: &mut LiveSim) {
    let s = &live.scenario;
    if !s.model.has_chassis() {
        return;
    }
    if let Some(m) = &s.chassis.motion {
        let name = file_name(m).to_string();
        let measured_x = live
            .model()
            .motion
            .as_ref()
            .is_some_and(|m| m.x_a.is_some());
        ui.label(
            egui::RichText::new(format!("base motion: {name} (measured)"))
                .strong()
                .color(ui.visuals().warn_fg_color),
        )
        .on_hover_text(format!(
            "The recording drives hinge A (z_A, theta{}); the chassis model, the road's bump \
             and the speed do not act on the arm",
            if measured_x { ", x_A" } else { "" }
        ));
        if ui
            .button("use the chassis model instead")
            .on_hover_text("Drive over the road with the tracked chassis model again")
            .clicked()
        {
            let mut sc = live.scenario.clone();
            sc.chassis.motion = None;
            live.load(sc, vec![]);
        }
    }
    if live.scenario.terrain.profile == ProfileKind::File {
        ui.label(format!(
            "road profile: {}",
            file_name(&live.scenario.terrain.path)
        ));
    }
}

fn file_name(path: &str) -> &str {
    path.rsplit(['/', '\\']).next().unwrap_or(path)
}

/// Opens a dropped or picked file: a scenario TOML, a road profile (a CSV with columns `x, z`)
/// or measured motion (a CSV with `t, z_A, theta`) for the current scenario. A recording shorter than the run's duration is refused with an offer to shorten the duration.
pub fn open_text(live: &mut LiveSim, name: &str, text: &str) {
    let file = file_name(name).to_string();
    let csv = file.to_ascii_lowercase().ends_with(".csv");
    let table = csv.then(|| parse_numeric_csv(text, &file).ok()).flatten();
    let has = |c: &str| table.as_ref().is_some_and(|t| t.index(c).is_some());
    if csv && has("x") && has("z") && !has(col::Z_A) {
        // a road profile: the chassis model drives over it
        let mut s = live.scenario.clone();
        s.terrain.profile = ProfileKind::File;
        s.terrain.path = file.clone();
        s.chassis.motion = None;
        if live.load(s, vec![(file.clone(), text.to_string())]) {
            live.messages.note(format!(
                "road profile {file} loaded: the robot drives over it"
            ));
        }
    } else if csv {
        let mut s = live.scenario.clone();
        s.chassis.motion = Some(file.clone());
        s.sim.coupling = Some(Coupling::OneWay);
        let data = vec![(file.clone(), text.to_string())];
        let end = parse_numeric_csv(text, &file)
            .ok()
            .and_then(|t| t.column(&file, "t").ok().and_then(|c| c.last().copied()));
        match end {
            Some(end) if end > 0.0 && end < s.sim.duration - 1e-9 => {
                let mut shorter = s.clone();
                shorter.sim.duration = end;
                live.messages.offer(
                    format!(
                        "{file} records {end:.2} s of motion, shorter than the run's duration of \
                         {:.2} s (not loaded).",
                        s.sim.duration
                    ),
                    Offer::LoadWithDuration {
                        button: format!("set the duration to {end:.2} s and load it"),
                        scenario: Box::new(shorter),
                        data,
                    },
                );
            }
            _ => {
                live.load(s, data);
            }
        }
    } else {
        match Scenario::from_toml_str(text, &file) {
            Ok(s) => {
                live.load(s, vec![]);
            }
            Err(e) => live
                .messages
                .error(&e, "not loaded; the current setup keeps running"),
        }
    }
}
