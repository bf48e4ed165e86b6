//! The metrics panel: the run in progress beside the last complete run, "not settled" where the
//! gripper never settled, a note when a change restarted the metrics, and the view options.

use crate::live::runner::LiveSim;
use crate::widgets::table::{self, Cell};
use crate::ViewState;
use eframe::egui;
use mrarm_core::run::metrics::Summary;
use mrarm_core::run::summary_metrics as metric_names;

/// The settling time of C as the page shows it: the time |dC| last left the band, or "not
/// settled" when it is outside the band at the end of the samples.
pub fn settling_text(s: &Summary, last_d_c: f64, band: f64, since: f64) -> String {
    if s.samples == 0 {
        "-".into()
    } else if last_d_c > band {
        "not settled".into()
    } else if s.settling_time_c <= since {
        "within the band throughout".into()
    } else {
        format!("{:.2} s", s.settling_time_c)
    }
}

/// F_zef as the page shows it.
pub fn f_zef_text(s: &Summary) -> String {
    s.f_zef
        .map_or("n/a (measured motion)".into(), |f| format!("{f:.1} N"))
}

struct Column {
    summary: Summary,
    settling: String,
}

/// Draws the panel.
pub fn ui(ui: &mut egui::Ui, live: &mut LiveSim, view: &mut ViewState) {
    ui.heading("metrics");
    let band = live.scenario.sim.settle_band;
    let now = Column {
        settling: settling_text(
            &live.summary(),
            live.latest().d_c_abs(),
            band,
            live.metrics_since,
        ),
        summary: live.summary(),
    };
    let last = live.last_run.as_ref().map(|r| {
        // the last sample of a complete run: outside the band iff it left the band at the end
        let end_out = r.summary.settling_time_c >= r.summary.duration - 1e-9
            && r.summary.settling_time_c > r.since;
        Column {
            settling: settling_text(
                &r.summary,
                if end_out { f64::MAX } else { 0.0 },
                band,
                r.since,
            ),
            summary: r.summary.clone(),
        }
    });
    let since = if live.metrics_since > 0.0 {
        format!("from t = {:.2} s", live.metrics_since)
    } else {
        "this run".into()
    };
    if let Some(note) = &live.metrics_note {
        ui.label(
            egui::RichText::new(note)
                .small()
                .color(ui.visuals().warn_fg_color),
        );
    }
    let mut rows = vec![vec![
        Cell::new(""),
        Cell::new(egui::RichText::new(since).strong()),
        Cell::tip(
            egui::RichText::new("last complete run").strong(),
            "Metrics of the last run that reached its duration",
        ),
    ]];
    let mut row = |k: &str, tip: &'static str, f: &dyn Fn(&Column) -> String| {
        rows.push(vec![
            Cell::tip(k, tip),
            Cell::new(f(&now)),
            Cell::new(last.as_ref().map_or("-".into(), f)),
        ]);
    };
    if !live.model().plant.has_arm() {
        row(
            "rms body acc.",
            "RMS acceleration of the sprung mass",
            &|c| format!("{:.3} m/s²", c.summary.rms_body_acc.unwrap_or(0.0)),
        );
    } else {
        row(
            "rms |dC|",
            "RMS deviation of the gripper C from its nominal position (hull frame)",
            &|c| format!("{:.2} mm", c.summary.rms_d_c * 1e3),
        );
        row("peak |dC|", "Largest deviation of C", &|c| {
            format!("{:.2} mm", c.summary.peak_d_c * 1e3)
        });
        row(
            "settling C",
            "Last time |dC| left the settling band (sim.settle_band); \"not settled\" \
             while |dC| is outside it at the end",
            &|c| c.settling.clone(),
        );
        row(
            metric_names::F_ZEF,
            "Effective track load fluctuation, paper eq. 1. With measured base motion \
             there is no chassis model and so no track loads: F_zef is not computed.",
            &|c| f_zef_text(&c.summary),
        );
    }
    row("damper energy", "Energy absorbed by both dampers", &|c| {
        format!("{:.2} J", c.summary.energy_1 + c.summary.energy_2)
    });
    row("coil power", "Mean electrical power of the coils", &|c| {
        format!("{:.1} W", c.summary.coil_power)
    });
    table::show(ui, rows);
    if let Some(r) = &live.last_run {
        if r.scenario != live.scenario {
            ui.label(
                egui::RichText::new("the last complete run had another setup")
                    .small()
                    .color(ui.visuals().warn_fg_color),
            );
        }
    }
    ui.separator();
    ui.heading("view");
    if live.model().plant.has_arm() {
        ui.add(
            egui::Slider::new(&mut view.magnification, 1.0..=50.0)
                .logarithmic(true)
                .text("deflection ×"),
        )
        .on_hover_text("Magnification of the arm's joint deviations (millimetres at true scale)");
        ui.checkbox(&mut view.ghost, "ghost of the nominal arm");
    }
    ui.checkbox(&mut view.debug, "frame-time overlay")
        .on_hover_text("CPU time per frame and the real-time factor (for developers)");
    ui.add(egui::Slider::new(&mut live.window, 2.0..=60.0).text("plot window [s]"));
    ui.label(
        egui::RichText::new(
            "drag: pan · wheel: zoom at the cursor · double-click or Fit: frame the robot",
        )
        .small(),
    );
}
