//! The designer's force-velocity plot: the designed damper's steady force (or torque) against
//! speed at 0, 25, 50, 75 and 100 % of the current limit, as the core computes them, with the two
//! targets marked.

use eframe::egui;
use egui_plot::{Legend, Line, MarkerShape, Plot, PlotPoints, Points};
use mrarm_core::analysis::design::DesignResult;

/// Draws the curves of a feasible design (nothing for an infeasible one).
pub fn ui(ui: &mut egui::Ui, r: &DesignResult) {
    let Ok(d) = &r.outcome else { return };
    let inp = &r.inputs;
    let (fu, su) = (inp.force_unit(), inp.speed_unit());
    let what = if fu == "N" { "force" } else { "torque" };
    let inp_speed = inp.design_speed;
    ui.label(egui::RichText::new(format!("steady {what} against speed")).strong());
    Plot::new("design force-velocity")
        .height(280.0)
        .legend(
            Legend::default()
                .text_style(egui::TextStyle::Small)
                .position(egui_plot::Corner::LeftTop)
                .background_alpha(0.7),
        )
        .x_axis_label(format!(
            "{} [{su}]",
            if su == "m/s" {
                "rod speed"
            } else {
                "joint rate"
            }
        ))
        .y_axis_label(format!("{what} [{fu}]"))
        .x_grid_spacer(egui_plot::uniform_grid_spacer(move |_| {
            // ticks at round steps of the plotted speed range (0 to twice the design speed)
            let major = nice_step(0.5 * inp_speed);
            [major / 10.0, major / 2.0, major]
        }))
        .allow_scroll(false)
        .include_y(0.0)
        .show(ui, |plot| {
            for c in &d.curves {
                let pts: PlotPoints = c.points.iter().copied().collect();
                plot.line(Line::new(format!("{:.2} A", c.current), pts));
            }
            let off_speed = inp.off_speed.unwrap_or(inp.design_speed);
            plot.points(
                Points::new(
                    format!("target at {} A", inp.i_max),
                    vec![[inp.design_speed, inp.on_force]],
                )
                .shape(MarkerShape::Up)
                .radius(6.0)
                .filled(true),
            );
            plot.points(
                Points::new("target at 0 A", vec![[off_speed, inp.off_force]])
                    .shape(MarkerShape::Down)
                    .radius(6.0)
                    .filled(true),
            );
        });
}

/// The largest of 1, 2 or 5 times a power of ten that is at most `x` (`x` > 0).
fn nice_step(x: f64) -> f64 {
    let p = 10f64.powf(x.log10().floor());
    [5.0, 2.0, 1.0]
        .into_iter()
        .map(|k| k * p)
        .find(|s| *s <= x * (1.0 + 1e-9))
        .unwrap_or(p)
}
