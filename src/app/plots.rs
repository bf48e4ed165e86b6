//! Live plots of the rolling window on linked time axes: for the robot dB and dC (x, z,
//! magnitude, hull frame), the chassis inputs, the forces of the dampers that are fitted and the
//! currents of the MR dampers; for the two-mass oscillator its displacements, the body
//! acceleration, the damper force and current.

use super::runner::LiveSim;
use crate::sim::outputs::Sample;
use eframe::egui;
use egui_plot::{Legend, Line, Plot, PlotPoints};

type Series = (&'static str, fn(&Sample) -> f64);

/// One plot: title, y-axis label, series.
struct Panel {
    title: &'static str,
    unit: &'static str,
    series: Vec<Series>,
}

/// The plots panel.
pub struct Plots;

fn panels(live: &LiveSim) -> Vec<Panel> {
    let model = live.model();
    if !model.plant.has_arm() {
        let mut v = vec![
            Panel {
                title: "displacements",
                unit: "displacement [mm]",
                series: vec![
                    ("body z_s [mm]", |s| s.q[0] * 1e3),
                    ("wheel z_u [mm]", |s| s.q[1] * 1e3),
                ],
            },
            Panel {
                title: "body acceleration",
                unit: "acceleration [m/s²]",
                series: vec![("body acc.", |s| s.body_acc)],
            },
            Panel {
                title: "damper force",
                unit: "force [N]",
                series: vec![("R", |s| s.r[0])],
            },
        ];
        if model.dampers[0].is_controllable() {
            v.push(Panel {
                title: "coil current",
                unit: "current [A]",
                series: vec![("I", |s| s.i[0])],
            });
        }
        return v;
    }
    let fitted = [
        !matches!(model.dampers[0].kind, crate::sim::damper::DamperKind::None),
        !matches!(model.dampers[1].kind, crate::sim::damper::DamperKind::None),
    ];
    let mr = [
        model.dampers[0].is_controllable(),
        model.dampers[1].is_controllable(),
    ];
    let mut v = vec![
        Panel {
            title: "deviations of B and C",
            unit: "deviation [mm]",
            series: vec![
                ("dC |.|", |s| s.d_c_abs() * 1e3),
                ("dC x", |s| s.d_c[0] * 1e3),
                ("dC z", |s| s.d_c[1] * 1e3),
                ("dB |.|", |s| s.d_b_abs() * 1e3),
                ("dB x", |s| s.d_b[0] * 1e3),
                ("dB z", |s| s.d_b[1] * 1e3),
            ],
        },
        Panel {
            title: "hinge A motion",
            unit: "z_A [mm], theta [mrad]",
            series: vec![
                ("z_A [mm]", |s| s.z_a * 1e3),
                ("theta [mrad]", |s| s.theta * 1e3),
            ],
        },
    ];
    let forces: Vec<Series> = [
        ("R1", (|s| s.r[0]) as fn(&Sample) -> f64),
        ("R2", |s| s.r[1]),
    ]
    .into_iter()
    .zip(fitted)
    .filter_map(|(x, f)| f.then_some(x))
    .collect();
    if !forces.is_empty() {
        v.push(Panel {
            title: "damper forces",
            unit: "force [N]",
            series: forces,
        });
    }
    let currents: Vec<Series> = [
        ("I1", (|s| s.i[0]) as fn(&Sample) -> f64),
        ("I2", |s| s.i[1]),
    ]
    .into_iter()
    .zip(mr)
    .filter_map(|(x, f)| f.then_some(x))
    .collect();
    if !currents.is_empty() {
        v.push(Panel {
            title: "coil currents",
            unit: "current [A]",
            series: currents,
        });
    }
    v
}

impl Plots {
    /// The plots' titles for the model that runs (tests, hooks).
    pub fn titles(live: &LiveSim) -> Vec<&'static str> {
        panels(live).iter().map(|p| p.title).collect()
    }

    /// Draws the plots into the available space, two per row.
    pub fn ui(ui: &mut egui::Ui, live: &LiveSim) {
        let group = egui::Id::unique("mrarm time axis");
        let panels = panels(live);
        let rows = panels.len().div_ceil(2).max(1);
        // the rows fill the panel exactly: a resizable panel keeps the size its content takes
        let gap = ui.spacing().item_spacing.y;
        let h = ((ui.available_height() - gap * (rows - 1) as f32) / rows as f32).max(60.0);
        for pair in panels.chunks(2) {
            ui.columns(2, |cols| {
                for (col, p) in cols.iter_mut().zip(pair) {
                    Plot::new(p.title)
                        .height(h)
                        .legend(
                            Legend::default()
                                .position(egui_plot::Corner::LeftTop)
                                .background_alpha(0.6),
                        )
                        .link_axis(group, [true, false])
                        .link_cursor(group, [true, false])
                        .x_axis_label("t [s]")
                        .y_axis_label(p.unit)
                        .allow_scroll(live.paused)
                        .allow_drag(live.paused)
                        .allow_zoom(live.paused)
                        .show(col, |plot| {
                            for (name, f) in &p.series {
                                let pts: PlotPoints =
                                    live.history.iter().map(|s| [s.t, f(s)]).collect();
                                plot.line(Line::new(name.to_string(), pts));
                            }
                        });
                }
            });
        }
    }
}
