//! Live plots of the rolling window: dB and dC (x, z, magnitude, hull frame), the chassis inputs,
//! damper forces and currents, on linked time axes.

use super::runner::LiveSim;
use eframe::egui;
use egui_plot::{Legend, Line, Plot, PlotPoints};

/// The plots panel.
pub struct Plots;

fn line<'a>(
    name: &str,
    live: &'a LiveSim,
    f: impl Fn(&crate::sim::outputs::Sample) -> f64,
) -> Line<'a> {
    let pts: PlotPoints = live.history.iter().map(|s| [s.t, f(s)]).collect();
    Line::new(name.to_string(), pts)
}

impl Plots {
    /// Draws the plots into the available space.
    pub fn ui(ui: &mut egui::Ui, live: &LiveSim) {
        let group = egui::Id::unique("mrarm time axis");
        let h = ((ui.available_height() - 12.0) / 2.0).max(80.0);
        let plot = |id: &str, unit: &str| {
            Plot::new(id.to_string())
                .height(h)
                .legend(
                    Legend::default()
                        .position(egui_plot::Corner::LeftTop)
                        .background_alpha(0.6),
                )
                .link_axis(group, [true, false])
                .link_cursor(group, [true, false])
                .x_axis_label("t [s]")
                .y_axis_label(unit.to_string())
                .allow_scroll(live.paused)
                .allow_drag(live.paused)
                .allow_zoom(live.paused)
        };
        ui.columns(2, |cols| {
            plot("deviations of B and C", "deviation [mm]").show(&mut cols[0], |p| {
                p.line(line("dC |.|", live, |s| s.d_c_abs() * 1e3));
                p.line(line("dC x", live, |s| s.d_c[0] * 1e3));
                p.line(line("dC z", live, |s| s.d_c[1] * 1e3));
                p.line(line("dB |.|", live, |s| s.d_b_abs() * 1e3));
                p.line(line("dB x", live, |s| s.d_b[0] * 1e3));
                p.line(line("dB z", live, |s| s.d_b[1] * 1e3));
            });
            plot("chassis inputs", "z_A [mm], theta [mrad]").show(&mut cols[1], |p| {
                p.line(line("z_A [mm]", live, |s| s.z_a * 1e3));
                p.line(line("theta [mrad]", live, |s| s.theta * 1e3));
            });
        });
        ui.columns(2, |cols| {
            plot("damper forces", "force [N]").show(&mut cols[0], |p| {
                p.line(line("R1", live, |s| s.r[0]));
                p.line(line("R2", live, |s| s.r[1]));
            });
            plot("coil currents", "current [A]").show(&mut cols[1], |p| {
                p.line(line("I1", live, |s| s.i[0]));
                p.line(line("I2", live, |s| s.i[1]));
            });
        });
    }
}
