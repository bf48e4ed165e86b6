//! The compare section of the metrics panel: pin the current run, the pinned references with
//! their colour, name, "back to it" and unpin, and the table of the current setup's complete run
//! against each reference, with the difference in %.

use crate::live::compare::{label, percent, Compare};
use crate::live::runner::LiveSim;
use crate::widgets::palette::REFERENCES;
use eframe::egui;
use mrarm_core::run::metrics::Summary;
use mrarm_core::run::summary_metrics as metric_names;

/// One row of the table: label, tooltip, value [display unit] and its unit.
type Row = (
    &'static str,
    &'static str,
    fn(&Summary) -> f64,
    &'static str,
);

const ARM_ROWS: &[Row] = &[
    (
        "rms |dC|",
        "RMS deviation of the gripper C",
        |s| s.rms_d_c * 1e3,
        "mm",
    ),
    (
        "peak |dC|",
        "Largest deviation of C",
        |s| s.peak_d_c * 1e3,
        "mm",
    ),
    (
        "rms |dB|",
        "RMS deviation of the elbow B",
        |s| s.rms_d_b * 1e3,
        "mm",
    ),
    (
        "peak |dB|",
        "Largest deviation of B",
        |s| s.peak_d_b * 1e3,
        "mm",
    ),
    (
        metric_names::F_ZEF,
        "Effective track load fluctuation (paper eq. 1)",
        |s| s.f_zef.unwrap_or(f64::NAN),
        "N",
    ),
    (
        "damper energy",
        "Energy absorbed by both dampers",
        |s| s.energy_1 + s.energy_2,
        "J",
    ),
    (
        "coil power",
        "Mean electrical power of the coils",
        |s| s.coil_power,
        "W",
    ),
];

const QUARTER_CAR_ROWS: &[Row] = &[
    (
        "rms body acc.",
        "RMS acceleration of the sprung mass",
        |s| s.rms_body_acc.unwrap_or(f64::NAN),
        "m/s²",
    ),
    (
        "damper energy",
        "Energy absorbed by the damper",
        |s| s.energy_1 + s.energy_2,
        "J",
    ),
    (
        "coil power",
        "Mean electrical power of the coil",
        |s| s.coil_power,
        "W",
    ),
];

fn number(v: f64) -> String {
    if v.is_finite() {
        mrarm_core::analysis::design::report::short(v)
    } else {
        "n/a".into()
    }
}

/// Draws the section; `now` is the wall-clock time [s].
pub fn ui(ui: &mut egui::Ui, compare: &mut Compare, live: &mut LiveSim, now: f64) {
    compare.rects.clear();
    ui.heading("compare");
    ui.horizontal(|ui| {
        let full = compare.references.len() >= crate::live::compare::MAX_REFERENCES;
        let pin = ui
            .add_enabled(!full, egui::Button::new("Pin this setup"))
            .on_hover_text(
                "Run the current setup once from t = 0 and keep it as a reference (key p); \
                 its |dB| and |dC| overlay the plots dashed and its arm is drawn as a ghost",
            )
            .on_disabled_hover_text("Three references are pinned: unpin one first");
        compare.rects.push(("compare.pin".into(), pin.rect));
        if pin.clicked() {
            compare.pin(live);
        }
    });
    if let Some(why) = &compare.refused {
        ui.label(
            egui::RichText::new(why)
                .small()
                .color(ui.visuals().warn_fg_color),
        );
    }
    if compare.references.is_empty() {
        ui.label(egui::RichText::new("no reference pinned").small());
        return;
    }
    let mut restore = None;
    let mut unpin = None;
    let mut rects = Vec::new();
    for (i, r) in compare.references.iter().enumerate() {
        ui.horizontal(|ui| {
            let (rect, _) = ui.allocate_exact_size(egui::vec2(14.0, 4.0), egui::Sense::hover());
            ui.painter().rect_filled(rect, 0.0, REFERENCES[i]);
            ui.label(egui::RichText::new(label(i)).strong());
            ui.label(egui::RichText::new(&r.name).small())
                .on_hover_text(format!("pinned setup: {}", r.name));
        });
        ui.horizontal(|ui| {
            ui.add_space(18.0);
            let back = ui
                .small_button("back to it")
                .on_hover_text("Make this reference's setup the running one (the run restarts)");
            rects.push((format!("compare.back{}", i + 1), back.rect));
            if back.clicked() {
                restore = Some(i);
            }
            let remove = ui.small_button("unpin");
            rects.push((format!("compare.unpin{}", i + 1), remove.rect));
            if remove.clicked() {
                unpin = Some(i);
            }
        });
    }
    compare.rects.extend(rects);
    if let Some(i) = restore {
        compare.restore(i, live);
    }
    if let Some(i) = unpin {
        compare.unpin(i);
        if compare.references.is_empty() {
            return;
        }
    }
    let current = compare.current(live, now).cloned();
    let fresh = compare.current_is_fresh(live);
    let rows = if live.model().plant.has_arm() {
        ARM_ROWS
    } else {
        QUARTER_CAR_ROWS
    };
    egui::Grid::new("compare table")
        .num_columns(2 + compare.references.len())
        .striped(true)
        .show(ui, |ui| {
            ui.label("");
            ui.label(egui::RichText::new("now").strong())
                .on_hover_text("The current setup's complete run (t = 0 to its duration)");
            for i in 0..compare.references.len() {
                ui.label(egui::RichText::new(label(i)).strong().color(REFERENCES[i]))
                    .on_hover_text("The reference, and now against it in %");
            }
            ui.end_row();
            for (label, tip, f, unit) in rows {
                ui.label(format!("{label} [{unit}]")).on_hover_text(*tip);
                let value = current.as_ref().map(f);
                ui.label(value.map_or("…".into(), number));
                for r in &compare.references {
                    let reference = f(&r.summary);
                    let diff = value.map_or("".into(), |v| percent(v, reference));
                    ui.label(format!("{} ({diff})", number(reference)));
                }
                ui.end_row();
            }
        });
    if !fresh {
        ui.label(egui::RichText::new("running the changed setup…").small());
        ui.ctx().request_repaint();
    }
}
