//! The damper lab: either damper of the running setup on the test rig (a sinusoidal stroke at a
//! set of currents, as `mrarm damper --scenario ... --damper N --currents ...`), its
//! force-velocity and force-displacement loops, beside its fluid's yield stress against the field
//! (`mrarm fluid`, paper Fig. 8) with the field of the current the damper runs at marked.
//!
//! The rig is the core's [`checked_stroke_test`], the function the command line calls, with the
//! command's defaults (15 mm at 2.5 Hz, 3 cycles, 400 points per cycle); the view recomputes when
//! the running setup or its own inputs change.

use crate::live::runner::LiveSim;
use crate::widgets::palette::{FIELD_MARK, FLUID_CURVE, LOOPS};
use eframe::egui;
use egui_plot::{Line, MarkerShape, Plot, PlotPoints, Points, VLine};
use mrarm_core::analysis::stroke::{checked_stroke_test, StrokePoint, StrokeTest};
use mrarm_core::damper::fluid::Fluid;
use mrarm_core::damper::fluid::CURVE_H_MAX;
use mrarm_core::damper::{Damper, DamperKind};
use mrarm_core::scenario::Scenario;

/// One loop: the rig's points at one current.
#[derive(Clone, Debug)]
pub struct Loop {
    /// Coil current [A].
    pub current: f64,
    /// Every point of the test (the rig's default cycles times its points per cycle, plus one;
    /// the plots show the last cycle).
    pub points: Vec<StrokePoint>,
}

impl Loop {
    /// The last cycle's points.
    pub fn last_cycle(&self) -> &[StrokePoint] {
        let per = StrokeTest::default().points_per_cycle as usize;
        &self.points[self.points.len().saturating_sub(per + 1)..]
    }

    /// The largest |force| over the test [N or N m] (what `mrarm damper --currents` prints).
    pub fn peak(&self) -> f64 {
        self.points.iter().map(|p| p.f.abs()).fold(0.0, f64::max)
    }
}

/// The rig's result for one setup.
#[derive(Clone, Debug)]
pub struct LabResult {
    /// The damper's model name.
    pub model: String,
    /// Whether the damper acts on its joint (forces in N m, strokes in rad).
    pub on_joint: bool,
    /// One loop per current.
    pub loops: Vec<Loop>,
}

/// The fluid of a damper and its gap field [A/m] at a current [A], if it has one.
pub fn fluid_field(d: &Damper, current: f64) -> Option<(Fluid, f64)> {
    match &d.kind {
        DamperKind::Bingham(b) => Some((b.fluid.clone(), b.field(current))),
        DamperKind::Maxwell(m) => Some((m.inner.fluid.clone(), m.inner.field(current))),
        DamperKind::RotaryShear(r) => Some((r.shear_fluid.clone(), r.field(current))),
        _ => None,
    }
}

#[derive(Clone, Debug, PartialEq)]
struct Inputs {
    damper: Damper,
    damper_index: u8,
    currents: Vec<f64>,
    amplitude: f64,
    frequency: f64,
}

/// The lab's state.
#[derive(Clone, Debug)]
pub struct DamperLab {
    /// Which damper of the running setup: 1 (at A) or 2 (at B).
    pub damper: u8,
    /// The currents of the loops [A], as typed (comma-separated).
    pub currents_text: String,
    /// Stroke amplitude [m, or rad for a damper on the joint].
    pub amplitude: f64,
    /// Stroke frequency [Hz].
    pub frequency: f64,
    /// The rig's loops, or why there are none.
    pub result: Option<Result<LabResult, String>>,
    computed_for: Option<Inputs>,
    /// How many times the loops were computed.
    pub computations: u32,
    /// The point marked on the yield-stress curve in the last frame: the current the damper
    /// runs at [A], its field [A/m] and the yield stress there [Pa].
    pub marked: Option<[f64; 3]>,
}

impl Default for DamperLab {
    fn default() -> Self {
        DamperLab {
            damper: 1,
            currents_text: "0, 1, 2".into(),
            amplitude: StrokeTest::default().amplitude,
            frequency: StrokeTest::default().frequency,
            result: None,
            computed_for: None,
            computations: 0,
            marked: None,
        }
    }
}

/// Parses a comma-separated list of currents [A] (each 0 to 100 A, as the command line's
/// `--currents`); at most [`LOOPS`]`.len()` of them.
pub fn parse_currents(text: &str) -> Result<Vec<f64>, String> {
    let mut out = vec![];
    for part in text.split(',').map(str::trim).filter(|p| !p.is_empty()) {
        let i: f64 = part
            .parse()
            .map_err(|_| format!("currents: `{part}` is not a number (e.g. 0, 1, 2)"))?;
        if !(i.is_finite() && (0.0..=100.0).contains(&i)) {
            return Err(format!(
                "currents: {i} A is not allowed: each must satisfy 0 <= I <= 100 A"
            ));
        }
        out.push(i);
    }
    if out.is_empty() || out.len() > LOOPS.len() {
        return Err(format!(
            "currents: give 1 to {} currents, comma-separated",
            LOOPS.len()
        ));
    }
    Ok(out)
}

/// The damper `n` (1 or 2) of a scenario.
pub fn damper_of(s: &Scenario, n: u8) -> &Damper {
    if n == 2 {
        &s.damper2.damper
    } else {
        &s.damper1.damper
    }
}

/// Runs the rig on `damper` at each current, as `mrarm damper --currents` does.
pub fn compute(
    damper: &Damper,
    currents: &[f64],
    amplitude: f64,
    frequency: f64,
) -> Result<LabResult, mrarm_core::SimError> {
    let model = mrarm_core::scenario::model_name(damper.kind.model());
    if matches!(damper.kind, DamperKind::None) {
        return Err(mrarm_core::SimError::invalid(
            "damper model",
            model,
            "a damper to test (this one is `none`)",
        ));
    }
    let test = StrokeTest {
        amplitude,
        frequency,
        ..StrokeTest::default()
    };
    test.check()?;
    let loops = currents
        .iter()
        .map(|&i| {
            checked_stroke_test(damper, &StrokeTest { current: i, ..test })
                .map(|points| Loop { current: i, points })
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(LabResult {
        model,
        on_joint: damper.acts_on_joint(),
        loops,
    })
}

impl DamperLab {
    /// Runs the rig again when the running setup's damper or the lab's inputs changed.
    pub fn update(&mut self, live: &LiveSim) {
        let currents = match parse_currents(&self.currents_text) {
            Ok(c) => c,
            Err(e) => {
                self.result = Some(Err(e));
                self.computed_for = None;
                return;
            }
        };
        let inputs = Inputs {
            damper: damper_of(&live.scenario, self.damper).clone(),
            damper_index: self.damper,
            currents,
            amplitude: self.amplitude,
            frequency: self.frequency,
        };
        if self.computed_for.as_ref() == Some(&inputs) {
            return;
        }
        self.result = Some(
            compute(
                &inputs.damper,
                &inputs.currents,
                inputs.amplitude,
                inputs.frequency,
            )
            .map_err(|e| e.to_string()),
        );
        self.computed_for = Some(inputs);
        self.computations += 1;
    }

    /// Draws the lab (the central panel).
    pub fn ui(&mut self, ui: &mut egui::Ui, live: &LiveSim) {
        ui.horizontal_wrapped(|ui| {
            ui.heading("damper lab");
            ui.label(
                egui::RichText::new(
                    "a sinusoidal stroke on the test rig at each current (as `mrarm damper \
                     --scenario ... --currents ...`), beside the fluid's yield stress (Fig. 8)",
                )
                .small(),
            );
        });
        ui.horizontal_wrapped(|ui| {
            ui.label("damper");
            ui.radio_value(&mut self.damper, 1, "1 (at A)");
            ui.radio_value(&mut self.damper, 2, "2 (at B)");
            ui.separator();
            ui.label("currents [A]");
            ui.add(egui::TextEdit::singleline(&mut self.currents_text).desired_width(90.0))
                .on_hover_text("Comma-separated, 0 to 100 A each; one loop per current");
            ui.separator();
            let on_joint = damper_of(&live.scenario, self.damper).acts_on_joint();
            // milliradians or millimetres: a thousandth either way
            let su = if on_joint { "mrad" } else { "mm" };
            let mut a = self.amplitude * 1e3;
            ui.add(
                egui::DragValue::new(&mut a)
                    .range(0.1..=200.0)
                    .speed(0.1)
                    .prefix("stroke ±")
                    .suffix(format!(" {su}")),
            );
            self.amplitude = a / 1e3;
            ui.add(
                egui::DragValue::new(&mut self.frequency)
                    .range(0.1..=20.0)
                    .speed(0.05)
                    .prefix("at ")
                    .suffix(" Hz"),
            );
        });
        self.update(live);
        let r = match &self.result {
            Some(Ok(r)) => r,
            Some(Err(e)) => {
                ui.colored_label(ui.visuals().error_fg_color, e);
                return;
            }
            None => return,
        };
        let d = damper_of(&live.scenario, self.damper);
        let running = live.latest().i[(self.damper - 1) as usize];
        // the legend, outside the plots
        ui.horizontal_wrapped(|ui| {
            ui.label(format!("damper {} ({}):", self.damper, r.model));
            for (k, l) in r.loops.iter().enumerate() {
                crate::views::analysis::legend_item(
                    ui,
                    LOOPS[k % LOOPS.len()],
                    format!("{} A (peak {:.1} {})", l.current, l.peak(), force_unit(r)),
                    false,
                );
            }
            ui.label(egui::RichText::new("last of 3 cycles").small());
        });
        let h = (ui.available_height() * 0.5 - 20.0).max(160.0);
        ui.columns(2, |cols| {
            loop_plot(&mut cols[0], r, h, true);
            loop_plot(&mut cols[1], r, h, false);
        });
        let fluid = fluid_field(d, running);
        self.marked = fluid
            .as_ref()
            .map(|(f, h)| [running, *h, f.yield_stress(*h)]);
        fluid_plot(ui, d, fluid, running, self.damper);
    }

    /// The lab's state for the test hooks.
    pub fn hook_state(&self) -> serde_json::Value {
        let (loops, error) = match &self.result {
            Some(Ok(r)) => (
                Some(
                    r.loops
                        .iter()
                        .map(|l| {
                            serde_json::json!({
                                "current": l.current,
                                "points": l.points.len(),
                                "peak": l.peak(),
                            })
                        })
                        .collect::<Vec<_>>(),
                ),
                None,
            ),
            Some(Err(e)) => (None, Some(e.clone())),
            None => (None, None),
        };
        serde_json::json!({
            "damper": self.damper,
            "currents": self.currents_text,
            "loops": loops,
            "error": error,
            "computations": self.computations,
            "marked": self.marked,
        })
    }
}

fn force_unit(r: &LabResult) -> &'static str {
    if r.on_joint {
        "N m"
    } else {
        "N"
    }
}

/// Force against velocity (`velocity`) or against displacement.
fn loop_plot(ui: &mut egui::Ui, r: &LabResult, height: f32, velocity: bool) {
    let fu = force_unit(r);
    let (xl, xs) = match (velocity, r.on_joint) {
        (true, false) => ("rod speed [m/s]", 1.0),
        (true, true) => ("joint rate [rad/s]", 1.0),
        (false, false) => ("stroke [mm]", 1e3),
        (false, true) => ("rotation [mrad]", 1e3),
    };
    ui.label(
        egui::RichText::new(if velocity {
            "force against velocity"
        } else {
            "force against displacement"
        })
        .strong(),
    );
    Plot::new(if velocity { "lab F-v" } else { "lab F-x" })
        .height(height)
        .x_axis_label(xl)
        .y_axis_label(format!("force [{fu}]"))
        .allow_scroll(false)
        .show(ui, |plot| {
            for (k, l) in r.loops.iter().enumerate() {
                let pts: PlotPoints = l
                    .last_cycle()
                    .iter()
                    .map(|p| [if velocity { p.v } else { p.x } * xs, p.f])
                    .collect();
                plot.line(Line::new(format!("{} A", l.current), pts).color(LOOPS[k % LOOPS.len()]));
            }
        });
}

/// The fluid's yield stress against the field, the running current's field marked (`fluid`: the
/// damper's fluid and that field, from [`fluid_field`]).
fn fluid_plot(ui: &mut egui::Ui, d: &Damper, fluid: Option<(Fluid, f64)>, running: f64, n: u8) {
    let (fluid, field) = match fluid {
        Some((f, h)) => (f, Some(h)),
        None => (Fluid::default(), None),
    };
    let curve: PlotPoints = (0..=300)
        .map(|k| {
            let h = CURVE_H_MAX * k as f64 / 300.0;
            [h / 1e3, fluid.yield_stress(h) / 1e3]
        })
        .collect();
    ui.horizontal_wrapped(|ui| {
        ui.label(
            egui::RichText::new(format!("{}: yield stress against field", fluid.name)).strong(),
        );
        crate::views::analysis::legend_item(ui, FLUID_CURVE, "τ_y(H) (Carlson's fit)", false);
        match field {
            Some(h) => crate::views::analysis::legend_item(
                ui,
                FIELD_MARK,
                format!(
                    "damper {n} now: I = {running:.2} A, H = {:.1} kA/m, τ_y = {:.1} kPa",
                    h / 1e3,
                    fluid.yield_stress(h) / 1e3
                ),
                true,
            ),
            None => {
                ui.label(format!(
                    "damper {n} has no MR fluid model ({}): {} shown, no field marked",
                    mrarm_core::scenario::model_name(d.kind.model()),
                    fluid.name
                ));
            }
        }
    });
    Plot::new("lab tau_y")
        .height((ui.available_height() - 8.0).max(140.0))
        .x_axis_label("field H [kA/m]")
        .y_axis_label("yield stress τ_y [kPa]")
        .include_y(0.0)
        .include_x(0.0)
        .allow_scroll(false)
        .show(ui, |plot| {
            plot.line(Line::new("tau_y", curve).color(FLUID_CURVE));
            if let Some(h) = field {
                plot.vline(VLine::new("field", h / 1e3).color(FIELD_MARK));
                plot.points(
                    Points::new("now", vec![[h / 1e3, fluid.yield_stress(h) / 1e3]])
                        .shape(MarkerShape::Circle)
                        .radius(5.0)
                        .filled(true)
                        .color(FIELD_MARK),
                );
            }
        });
}
