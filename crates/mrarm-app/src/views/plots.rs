//! Live plots of the rolling window on linked time axes: for the robot dB and dC (x, z,
//! magnitude, hull frame), the chassis inputs, the forces of the dampers that are fitted and the
//! currents of the MR dampers; for the two-mass oscillator its displacements, the body
//! acceleration, the damper force and current. Any output column of the model can be added to
//! any plot ("+ trace"). Each plot's legend is a row of names above it, outside the traces, and
//! can be switched off. The y axis marks values at steps of 1, 2 or 5 times a power of ten, at
//! least [`LABEL_SPACING`] points apart, so a plot of any height shows several tick values.

use crate::live::compare::Compare;
use crate::live::runner::LiveSim;
use crate::live::traces::trace;
use crate::widgets::palette::{REFERENCES, TRACES};
use eframe::egui;
use egui_plot::{AxisHints, GridInput, GridMark, Line, Plot, PlotPoints};
use std::cell::Cell;
use std::rc::Rc;

/// A trace to draw: its index in the envelope (see [`crate::live::traces`]).
type Series = usize;

/// Least distance between two labelled y ticks [points] (egui_plot fades labels in from 20 to
/// 30 points apart and hides closer ones).
pub const LABEL_SPACING: f64 = 32.0;

/// The plots panel's state: the legend switch and the traces the user added.
#[derive(Clone, Debug, PartialEq)]
pub struct Plots {
    /// Show each plot's legend row.
    pub legend: bool,
    /// Output columns the user added: (plot title, column name).
    pub added: Vec<(String, String)>,
    /// Labelled y ticks of each plot in the last frame: (title, count) (test hooks).
    pub y_ticks: Vec<(String, usize)>,
    /// The traces of each plot in the last frame: (title, legend names) (test hooks).
    pub shown: Vec<(String, Vec<String>)>,
}

impl Default for Plots {
    fn default() -> Plots {
        Plots {
            legend: true,
            added: Vec::new(),
            y_ticks: Vec::new(),
            shown: Vec::new(),
        }
    }
}

/// The smallest step of 1, 2 or 5 times a power of ten that is at least `x` (> 0).
pub fn nice_step(x: f64) -> f64 {
    if !(x.is_finite() && x > 0.0) {
        return 1.0;
    }
    let e = 10f64.powf(x.log10().floor());
    let m = x / e;
    let n = if m <= 1.0 + 1e-9 {
        1.0
    } else if m <= 2.0 + 1e-9 {
        2.0
    } else if m <= 5.0 + 1e-9 {
        5.0
    } else {
        10.0
    };
    n * e
}

/// A tick value with as many decimals as its step needs (`0.5`, `20`, `0.002`).
pub fn tick_text(value: f64, step: f64) -> String {
    let decimals = (-step.log10() - 1e-9).ceil().max(0.0) as usize;
    if value.abs() < step * 1e-6 {
        return "0".into();
    }
    format!("{value:.decimals$}")
}

/// The next smaller [`nice_step`] (0.5 before 1, 1 before 2, 2 before 5).
fn smaller_step(s: f64) -> f64 {
    let e = 10f64.powf(s.log10().floor());
    let m = (s / e).round();
    if m <= 1.0 {
        0.5 * e
    } else if m <= 2.0 {
        e
    } else {
        2.0 * e
    }
}

/// Labelled ticks closer than this [points] are not chosen (a label is about 13 points high).
pub const MIN_LABEL_SPACING: f64 = 18.0;

/// The grid marks of one axis: labelled ones at the [`nice_step`] whose ticks are `spacing`
/// points apart, or the next smaller one (down to [`MIN_LABEL_SPACING`] points) where that
/// labels fewer than three values, and four unlabelled ones between each two; sets `step` to
/// the labelled step.
fn nice_marks(input: GridInput, spacing: f64, step: &Cell<f64>) -> Vec<GridMark> {
    // base_step_size is the value span of egui_plot's smallest grid spacing (8 points)
    let per_point = input.base_step_size / 8.0;
    let (lo, hi) = input.bounds;
    let count = |s: f64| ((hi / s).floor() - (lo / s).ceil() + 1.0).max(0.0);
    let mut s = nice_step(per_point * spacing);
    let finer = smaller_step(s);
    if count(s) < 3.0 && finer / per_point >= MIN_LABEL_SPACING.min(spacing) {
        s = finer;
    }
    step.set(s);
    let fine = s / 5.0;
    let first = (lo / fine).ceil() as i64;
    let last = (hi / fine).floor() as i64;
    if last < first || last - first > 10_000 {
        return Vec::new();
    }
    (first..=last)
        .map(|i| GridMark {
            value: i as f64 * fine,
            step_size: if i % 5 == 0 { s } else { fine },
        })
        .collect()
}

/// Axes whose labelled ticks are [`nice_step`]s about [`LABEL_SPACING`] points apart on y
/// (twice that on the time axis, whose labels are wider), with a finer unlabelled grid between
/// them; the y axis is titled `unit`, and `labels` counts its labels drawn in the frame.
pub fn nice_axes<'a>(plot: Plot<'a>, unit: &str, labels: Rc<Cell<usize>>) -> Plot<'a> {
    let (ys, xs) = (Rc::new(Cell::new(1.0f64)), Rc::new(Cell::new(1.0f64)));
    let (ys2, xs2) = (ys.clone(), xs.clone());
    let y = AxisHints::new_y()
        .label(unit.to_string())
        .min_thickness(36.0)
        // labels at MIN_LABEL_SPACING points apart are drawn at full strength
        .label_spacing(egui::Rangef::new(
            MIN_LABEL_SPACING as f32 - 4.0,
            MIN_LABEL_SPACING as f32,
        ))
        .formatter(move |mark: GridMark, _range| {
            let s = ys.get();
            if mark.step_size < s * 0.999 {
                return String::new();
            }
            labels.set(labels.get() + 1);
            tick_text(mark.value, s)
        });
    plot.custom_y_axes(vec![y])
        .y_grid_spacer(move |input| nice_marks(input, LABEL_SPACING, &ys2))
        .x_grid_spacer(move |input| nice_marks(input, 2.0 * LABEL_SPACING, &xs2))
        .x_axis_formatter(move |mark: GridMark, _range| {
            let s = xs.get();
            if mark.step_size < s * 0.999 {
                return String::new();
            }
            tick_text(mark.value, s)
        })
}

/// One plot: title, y-axis label, series.
struct Panel {
    title: &'static str,
    unit: &'static str,
    series: Vec<Series>,
}

/// The title of the plot of dB and dC, which the references overlay.
const DEVIATIONS: &str = "deviations of B and C";

/// The pinned references' |dC| and |dB| over `range`, dashed in their colours.
fn overlay(plot: &mut egui_plot::PlotUi<'_>, compare: &Compare, range: (f64, f64), columns: usize) {
    let traces: [fn(&mrarm_core::plant::Sample) -> f64; 2] =
        [|s| s.d_c_abs() * 1e3, |s| s.d_b_abs() * 1e3];
    for (i, r) in compare.references.iter().enumerate() {
        for (k, f) in traces.iter().enumerate() {
            let mut pts = Vec::new();
            r.points(*f, range, columns, &mut pts);
            // |dC| dashed, |dB| dotted, both in the reference's colour
            let style = if k == 0 {
                egui_plot::LineStyle::dashed_loose()
            } else {
                egui_plot::LineStyle::dotted_dense()
            };
            plot.line(
                // one legend entry per reference for both of its traces
                Line::new(crate::live::compare::label(i), PlotPoints::from(pts))
                    .color(REFERENCES[i])
                    .style(style),
            );
        }
    }
}

fn panels(live: &LiveSim) -> Vec<Panel> {
    let model = live.model();
    if !model.plant.has_arm() {
        let mut v = vec![
            Panel {
                title: "displacements",
                unit: "displacement [mm]",
                series: vec![trace("body z_s [mm]"), trace("wheel z_u [mm]")],
            },
            Panel {
                title: "body acceleration",
                unit: "acceleration [m/s²]",
                series: vec![trace("body acc.")],
            },
            Panel {
                title: "damper force",
                unit: "force [N]",
                series: vec![trace("R1")],
            },
        ];
        if model.dampers[0].is_controllable() {
            v.push(Panel {
                title: "coil current",
                unit: "current [A]",
                series: vec![trace("I1")],
            });
        }
        return v;
    }
    let fitted = [
        !matches!(model.dampers[0].kind, mrarm_core::damper::DamperKind::None),
        !matches!(model.dampers[1].kind, mrarm_core::damper::DamperKind::None),
    ];
    let mr = [
        model.dampers[0].is_controllable(),
        model.dampers[1].is_controllable(),
    ];
    let mut v = vec![
        Panel {
            title: DEVIATIONS,
            unit: "deviation [mm]",
            series: vec![
                trace("dC |.|"),
                trace("dC x"),
                trace("dC z"),
                trace("dB |.|"),
                trace("dB x"),
                trace("dB z"),
            ],
        },
        Panel {
            title: "hinge A motion",
            unit: "z_A [mm], theta [mrad]",
            series: vec![trace("z_A [mm]"), trace("theta [mrad]")],
        },
    ];
    let forces: Vec<Series> = [trace("R1"), trace("R2")]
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
    let currents: Vec<Series> = [trace("I1"), trace("I2")]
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

    /// The traces of the plot titled `title`: its own, then the columns added to it.
    fn series(&self, live: &LiveSim, p: &Panel) -> Vec<Series> {
        let mut v = p.series.clone();
        for (t, name) in &self.added {
            if t == p.title {
                if let Some(k) = live.envelope.column_trace(name) {
                    if !v.contains(&k) {
                        v.push(k);
                    }
                }
            }
        }
        v
    }

    /// Adds output column `name` to the plot titled `title`; false if the model has no such
    /// column or the plot shows it already.
    pub fn add(&mut self, title: &str, name: &str) -> bool {
        let pair = (title.to_string(), name.to_string());
        if self.added.contains(&pair) {
            return false;
        }
        self.added.push(pair);
        true
    }

    /// Draws the plots into the available space, two per row.
    pub fn ui(&mut self, ui: &mut egui::Ui, live: &LiveSim, compare: &Compare) {
        let group = egui::Id::unique("mrarm time axis");
        let panels = panels(live);
        let rows = panels.len().div_ceil(2).max(1);
        // the rows fill the panel exactly: a resizable panel keeps the size its content takes
        let gap = ui.spacing().item_spacing.y;
        // each plot's row above it: the "+ trace" menu is the tallest thing in it
        let header = ui
            .spacing()
            .interact_size
            .y
            .max(ui.text_style_height(&egui::TextStyle::Small))
            + gap;
        let h =
            ((ui.available_height() - gap * (rows - 1) as f32) / rows as f32 - header).max(60.0);
        // pixel columns of one plot: the points per column that the envelope gives
        let columns = (ui.available_width() * 0.5 * ui.ctx().pixels_per_point()) as usize;
        let mut ticks = Vec::new();
        let mut shown = Vec::new();
        let mut add = None;
        let mut remove = None;
        for pair in panels.chunks(2) {
            ui.columns(2, |cols| {
                for (col, p) in cols.iter_mut().zip(pair) {
                    let series = self.series(live, p);
                    let names: Vec<String> =
                        series.iter().map(|&k| live.envelope.name(k)).collect();
                    col.horizontal(|ui| {
                        egui::ComboBox::from_id_salt(("add trace", p.title))
                            .selected_text("+ trace")
                            .width(64.0)
                            .show_ui(ui, |ui| {
                                for c in live.envelope.columns() {
                                    let label = format!("{} [{}]", c.name, c.unit);
                                    let on = self
                                        .added
                                        .iter()
                                        .any(|(t, n)| t == p.title && *n == c.name);
                                    if ui.selectable_label(on, label).clicked() {
                                        let pair = (p.title.to_string(), c.name.clone());
                                        if on {
                                            remove = Some(pair);
                                        } else {
                                            add = Some(pair);
                                        }
                                    }
                                }
                            })
                            .response
                            .on_hover_text(
                                "Add any output column (the CSV's, in SI units) to this plot; \
                                 a ticked one again removes it",
                            );
                        // the title and the legend in one line, cut to the column's width
                        let font = egui::TextStyle::Small.resolve(ui.style());
                        let mut job = egui::text::LayoutJob::default();
                        let strong = ui.visuals().strong_text_color();
                        job.append(p.title, 0.0, egui::TextFormat::simple(font.clone(), strong));
                        if self.legend {
                            for (i, name) in names.iter().enumerate() {
                                let colour = TRACES[i % TRACES.len()];
                                job.append(
                                    &format!("— {name}"),
                                    8.0,
                                    egui::TextFormat::simple(font.clone(), colour),
                                );
                            }
                        }
                        if self.legend && p.title == DEVIATIONS {
                            for i in 0..compare.references.len() {
                                job.append(
                                    &format!("- - {}", crate::live::compare::label(i)),
                                    8.0,
                                    egui::TextFormat::simple(font.clone(), REFERENCES[i]),
                                );
                            }
                        }
                        ui.add(egui::Label::new(job).truncate())
                            .on_hover_text(names.join(", "));
                    });
                    let labels = Rc::new(Cell::new(0));
                    let plot = Plot::new(p.title)
                        .height(h)
                        .link_axis(group, [true, false])
                        .link_cursor(group, [true, false])
                        .x_axis_label("t [s]")
                        .allow_scroll(live.paused)
                        .allow_drag(live.paused)
                        .allow_zoom(live.paused);
                    nice_axes(plot, p.unit, labels.clone()).show(col, |plot| {
                        // the window while running, the user's zoom while paused
                        let range = if live.paused {
                            let b = plot.plot_bounds();
                            (b.min()[0], b.max()[0])
                        } else {
                            let t = live.history.back().map_or(0.0, |s| s.t);
                            (t - live.window, t)
                        };
                        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
                        for (i, (&k, name)) in series.iter().zip(&names).enumerate() {
                            let mut pts = Vec::new();
                            live.envelope
                                .points(&live.history, k, range, columns, &mut pts);
                            for p in &pts {
                                lo = lo.min(p[1]);
                                hi = hi.max(p[1]);
                            }
                            plot.line(
                                Line::new(name.as_str(), PlotPoints::from(pts))
                                    .color(TRACES[i % TRACES.len()]),
                            );
                        }
                        if p.title == DEVIATIONS {
                            overlay(plot, compare, range, columns);
                        }
                        // a flat trace (at rest, rounding noise of 1e-15) keeps a readable span
                        // instead of zooming into the noise
                        let mid = 0.5 * (lo + hi);
                        // flat: half its size around a constant (1 A: 0.75..1.25 A), 0.001 about 0
                        let floor = 1e-3 + 0.5 * mid.abs();
                        if hi - lo < 1e-3 * (1.0 + mid.abs()) && mid.is_finite() {
                            plot.points(
                                egui_plot::Points::new(
                                    "",
                                    vec![
                                        [range.1, mid - floor / 2.0],
                                        [range.1, mid + floor / 2.0],
                                    ],
                                )
                                .radius(0.0)
                                .color(egui::Color32::TRANSPARENT),
                            );
                        }
                    });
                    ticks.push((p.title.to_string(), labels.get()));
                    shown.push((p.title.to_string(), names));
                }
            });
        }
        if let Some((t, name)) = add {
            self.add(&t, &name);
        }
        if let Some(pair) = remove {
            self.added.retain(|x| *x != pair);
        }
        self.y_ticks = ticks;
        self.shown = shown;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_are_one_two_or_five_times_a_power_of_ten_and_labels_have_the_decimals_they_need() {
        for (x, want) in [
            (0.3, 0.5),
            (96.0, 100.0),
            (1.2, 2.0),
            (5.0, 5.0),
            (0.0011, 0.002),
        ] {
            assert!(
                (nice_step(x) - want).abs() < 1e-12 * want,
                "{x}: {}",
                nice_step(x)
            );
        }
        assert_eq!(tick_text(0.5, 0.5), "0.5");
        assert_eq!(tick_text(-20.0, 20.0), "-20");
        assert_eq!(tick_text(0.004, 0.002), "0.004");
        assert_eq!(tick_text(-1e-17, 0.1), "0");
    }

    #[test]
    fn a_plot_100_points_high_gets_three_or_more_labelled_ticks() {
        // the force plot of the issue: about +-150 N over 100 points
        let step = Cell::new(0.0);
        let per_point = 300.0 / 100.0;
        let marks = nice_marks(
            GridInput {
                bounds: (-150.0, 150.0),
                base_step_size: per_point * 8.0,
            },
            LABEL_SPACING,
            &step,
        );
        let labelled: Vec<f64> = marks
            .iter()
            .filter(|m| m.step_size >= step.get())
            .map(|m| m.value)
            .collect();
        assert_eq!(labelled, vec![-100.0, 0.0, 100.0], "{}", step.get());
        // and they are at least LABEL_SPACING apart on screen
        assert!(step.get() / per_point >= LABEL_SPACING);
        // 0..35 mm: 20 mm labels only 0 and 20, so 10 mm is taken where its ticks are 18 or
        // more points apart (70 points high), not where they would crowd (50 points high)
        for (points, want) in [(70.0, 10.0), (50.0, 20.0)] {
            let per_point = 35.0 / points;
            nice_marks(
                GridInput {
                    bounds: (0.0, 35.0),
                    base_step_size: per_point * 8.0,
                },
                LABEL_SPACING,
                &step,
            );
            assert_eq!(step.get(), want, "{points} points");
        }
    }
}
