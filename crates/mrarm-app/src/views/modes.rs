//! The modes view: the running setup's natural frequencies and damping ratios, as `mrarm modes`
//! computes them ([`mrarm_core::analysis::linear`]: every damper replaced by its equivalent viscous one at a
//! rod-speed amplitude, the right-hand side linearised at the static equilibrium), and the chosen
//! mode's shape animated on the robot in the scene.
//!
//! The view computes nothing itself: it calls the core's `linear_model`, `linearize` and `modes`
//! (the command line's functions) whenever the running setup or the view's inputs change.

use crate::live::runner::LiveSim;
use eframe::egui;
use mrarm_core::analysis::linear::EQUIVALENT_VELOCITY;
use mrarm_core::analysis::linear::{
    linear_model, linearize, modes, scenario_equivalent_damping, Mode,
};
use mrarm_core::column_names as col;
use mrarm_core::plant::Sample;
use mrarm_core::{Model, Scenario, Simulation};
use std::sync::Arc;

/// The animation shows every mode at this period [s], whatever its frequency, so that a 20 Hz
/// wheel-hop mode can be followed as well as a 2 Hz pitch mode.
pub const SHOWN_PERIOD: f64 = 1.5;

/// What the core returned for one setup.
#[derive(Clone, Debug)]
pub struct ModesResult {
    /// The coordinates the shapes are given over (`z`, `theta`, `z_w1`, ..., `q1`, `q2`).
    pub names: Vec<String>,
    /// The oscillatory modes, by frequency.
    pub modes: Vec<Mode>,
    /// The equivalent viscous coefficients of the two dampers [N s/m].
    pub c_eq: [f64; 2],
    /// The linearised model (flat road, viscous dampers): the scene draws the shapes on it.
    pub model: Arc<Model>,
    /// Its static equilibrium: the pose the shapes move about.
    pub rest: Sample,
}

/// The inputs a result was computed for.
#[derive(Clone, Debug, PartialEq)]
struct Inputs {
    scenario: Scenario,
    fixed_hull: bool,
}

/// The view's state.
#[derive(Clone, Debug)]
pub struct ModesView {
    /// The arm alone on a hull held still (`--fixed-hull`); otherwise chassis and arm.
    pub fixed_hull: bool,
    /// The mode animated (index into the result's modes).
    pub selected: usize,
    /// Amplitude of the animation: the largest coordinate's excursion [m or rad].
    pub amplitude: f64,
    /// The core's modes for `computed_for`, or its refusal in words.
    pub result: Option<Result<ModesResult, String>>,
    computed_for: Option<Inputs>,
    /// How many times the modes were computed (a changed setup computes them again).
    pub computations: u32,
    /// Animation clock [s].
    pub clock: f64,
}

impl Default for ModesView {
    fn default() -> Self {
        ModesView {
            fixed_hull: false,
            selected: 0,
            amplitude: 0.05,
            result: None,
            computed_for: None,
            computations: 0,
            clock: 0.0,
        }
    }
}

/// The modes of `s` as `mrarm modes` computes them (`fixed_hull` as its `--fixed-hull`), at the
/// command's rod-speed amplitude.
pub fn compute(
    s: &Scenario,
    fixed_hull: bool,
    read: mrarm_core::plant::model::ReadFile,
) -> Result<ModesResult, mrarm_core::SimError> {
    let model = linear_model(s, EQUIVALENT_VELOCITY, fixed_hull, read)?;
    let lin = linearize(&model)?;
    let ms = modes(&lin)?;
    let rest = Simulation::new(model.clone()).sample();
    Ok(ModesResult {
        names: lin.names,
        modes: ms,
        c_eq: scenario_equivalent_damping(s, EQUIVALENT_VELOCITY),
        model: Arc::new(model),
        rest,
    })
}

impl ModesView {
    /// Computes the modes again when the running setup or the view's inputs changed.
    pub fn update(&mut self, live: &LiveSim) {
        let fixed_hull = self.fixed_hull && live.model().plant.has_arm();
        let inputs = Inputs {
            scenario: live.scenario.clone(),
            fixed_hull,
        };
        if self.computed_for.as_ref() == Some(&inputs) {
            return;
        }
        self.result = Some(
            compute(&live.scenario, fixed_hull, &|p| live.read_data(p)).map_err(|e| e.to_string()),
        );
        if let Some(Ok(r)) = &self.result {
            self.selected = self.selected.min(r.modes.len().saturating_sub(1));
        }
        self.computed_for = Some(inputs);
        self.computations += 1;
    }

    /// The pose of the selected mode at the animation's clock: the rest pose plus
    /// `amplitude Re(shape e^(i phase))`, `phase = 2 pi t / SHOWN_PERIOD` (the core's complex
    /// shape, its largest component 1).
    pub fn animated(&self) -> Option<(Arc<Model>, Sample)> {
        let r = self.result.as_ref()?.as_ref().ok()?;
        let m = r.modes.get(self.selected)?;
        let phase = std::f64::consts::TAU * self.clock / SHOWN_PERIOD;
        let disp = displacement(m, self.amplitude, phase);
        Some((r.model.clone(), pose(&r.model, &r.rest, &r.names, &disp)))
    }

    /// The table, the choice of mode and of the hull's freedom (the left column of the view).
    pub fn ui(&mut self, ui: &mut egui::Ui, live: &LiveSim) {
        ui.heading("natural modes");
        ui.label(
            egui::RichText::new(format!(
                "linearised at the static equilibrium, each damper as its equivalent viscous \
                 damper at {EQUIVALENT_VELOCITY} m/s rod speed (as `mrarm modes`)"
            ))
            .small(),
        );
        // the two-mass oscillator has no arm to hold on a still hull
        let has_arm = live.model().plant.has_arm();
        let mut fixed = self.fixed_hull && has_arm;
        if has_arm {
            ui.checkbox(&mut fixed, "arm on a fixed hull")
                .on_hover_text(
                    "The arm alone on a hull held still (mrarm modes --fixed-hull); otherwise \
                 chassis and arm",
                );
        }
        self.fixed_hull = fixed;
        self.update(live);
        let Some(result) = &self.result else { return };
        let r = match result {
            Ok(r) => r,
            Err(e) => {
                ui.colored_label(ui.visuals().error_fg_color, e);
                return;
            }
        };
        ui.label(format!(
            "{} modes; dampers as viscous {:.1} / {:.1} N s/m at I1 = {} A, I2 = {} A",
            r.modes.len(),
            r.c_eq[0],
            r.c_eq[1],
            live.scenario.control.current1,
            live.scenario.control.current2
        ));
        let mut selected = self.selected;
        egui::ScrollArea::vertical()
            .id_salt("modes table")
            .max_height(ui.available_height() * 0.6)
            .show(ui, |ui| {
                egui::Grid::new("modes grid")
                    .striped(true)
                    .num_columns(4)
                    .show(ui, |ui| {
                        ui.strong("mode");
                        ui.strong("f [Hz]");
                        ui.strong("ζ [-]");
                        ui.strong("largest");
                        ui.end_row();
                        for (k, m) in r.modes.iter().enumerate() {
                            ui.radio_value(&mut selected, k, format!("{}", k + 1));
                            ui.label(format!("{:.3}", m.frequency_hz));
                            ui.label(format!("{:.4}", m.damping_ratio));
                            ui.label(dominant(&r.names, &m.shape));
                            ui.end_row();
                        }
                    });
            });
        self.selected = selected;
        if let Some(m) = r.modes.get(self.selected) {
            ui.separator();
            ui.label(
                egui::RichText::new(format!(
                    "mode {}: {:.3} Hz, ζ = {:.4}",
                    self.selected + 1,
                    m.frequency_hz,
                    m.damping_ratio
                ))
                .strong(),
            );
            egui::Grid::new("mode shape").num_columns(3).show(ui, |ui| {
                ui.strong("shape");
                ui.strong("|s|");
                ui.strong("phase [deg]");
                ui.end_row();
                for (n, (re, im)) in r.names.iter().zip(m.shape.iter().zip(&m.shape_imag)) {
                    ui.label(n);
                    ui.label(format!("{:.3}", re.hypot(*im)));
                    ui.label(format!("{:+.0}", im.atan2(*re).to_degrees()));
                    ui.end_row();
                }
            });
            ui.add(
                egui::Slider::new(&mut self.amplitude, 0.005..=0.2)
                    .logarithmic(true)
                    .text("amplitude [m or rad]"),
            )
            .on_hover_text("Excursion of the mode's largest coordinate in the animation");
            ui.label(
                egui::RichText::new(format!(
                    "shown at one cycle per {SHOWN_PERIOD} s, true scale (no magnification)"
                ))
                .small(),
            );
        }
    }

    /// The view's state for the test hooks.
    pub fn hook_state(&self) -> serde_json::Value {
        let (modes, error) = match &self.result {
            Some(Ok(r)) => (
                Some(
                    r.modes
                        .iter()
                        .map(|m| serde_json::json!([m.frequency_hz, m.damping_ratio]))
                        .collect::<Vec<_>>(),
                ),
                None,
            ),
            Some(Err(e)) => (None, Some(e.clone())),
            None => (None, None),
        };
        serde_json::json!({
            "fixed_hull": self.fixed_hull,
            "selected": self.selected,
            "count": modes.as_ref().map(|m| m.len()),
            "first_hz": self.result.as_ref().and_then(|r| r.as_ref().ok()).and_then(|r| r.modes.first()).map(|m| m.frequency_hz),
            "modes": modes,
            "error": error,
            "computations": self.computations,
        })
    }
}

/// The coordinate with the largest component of a shape.
fn dominant(names: &[String], shape: &[f64]) -> String {
    names
        .iter()
        .zip(shape)
        .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
        .map(|(n, _)| n.clone())
        .unwrap_or_default()
}

/// The coordinates' displacements of a mode at `phase` [rad] with `amplitude` for its largest
/// component: `amplitude Re((shape + i shape_imag) e^(i phase))`.
pub fn displacement(m: &Mode, amplitude: f64, phase: f64) -> Vec<f64> {
    let (c, s) = (phase.cos(), phase.sin());
    m.shape
        .iter()
        .zip(&m.shape_imag)
        .map(|(re, im)| amplitude * (re * c - im * s))
        .collect()
}

/// The rest pose moved by displacements `disp` of the coordinates `names`: hull heave and pitch
/// move hinge A with the hull (`x_A`, `z_A` from the hinge offset, docs/model.md §3), the
/// wheels and the joints follow their own coordinates.
pub fn pose(model: &Model, rest: &Sample, names: &[String], disp: &[f64]) -> Sample {
    let mut s = *rest;
    let of = |n: &str| {
        names
            .iter()
            .position(|x| x == n)
            .map(|i| disp[i])
            .unwrap_or(0.0)
    };
    let (z, theta) = (of("z"), of(col::THETA));
    let [ax, az] = model.chassis.hinge;
    s.z_hull = rest.z_hull + z;
    s.theta = rest.theta + theta;
    s.z_a = rest.z_a + z + ax * theta.sin() + az * (theta.cos() - 1.0);
    s.x_a = rest.x_a + ax * (theta.cos() - 1.0) - az * theta.sin();
    for i in 0..model.layout.wheels {
        s.z_w[i] = rest.z_w[i] + of(&format!("z_w{}", i + 1));
    }
    let (q1, q2) = if model.plant.has_arm() {
        (of(col::Q1), of(col::Q2))
    } else {
        (of(col::Z_S), of(col::Z_U))
    };
    s.q = [rest.q[0] + q1, rest.q[1] + q2];
    s.r = [0.0, 0.0];
    s
}
