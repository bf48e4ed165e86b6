//! The FRF view: a Bode plot (magnitude in dB, phase in degrees, against frequency on a log
//! axis) from `z_A`, `theta` or the road to an output of the running setup, as `mrarm frf`
//! computes it: from the linearised model ([`linear_frf`], recomputed whenever the setup or the
//! view's inputs change), and on request from stepped sines of the full nonlinear model
//! ([`nonlinear_frf`]), one frequency per frame with a progress bar and a cancel button, so that
//! the page keeps drawing while they run.

use crate::live::runner::LiveSim;
use crate::widgets::palette::{LINEAR, STEPPED};
use eframe::egui;
use egui_plot::{GridMark, Line, MarkerShape, Plot, PlotPoints, Points};
use mrarm_core::analysis::frf::{linear_frf, log_frequencies, nonlinear_frf};
use mrarm_core::analysis::frf::{outputs_for, transfer_unit, FrfOptions, FrfPoint, Input};
use mrarm_core::column_names::DC_Z;
use mrarm_core::scenario::Scenario;

#[derive(Clone, Debug, PartialEq)]
struct Inputs {
    scenario: Scenario,
    input: Input,
    output: String,
    fmin: f64,
    fmax: f64,
    points: usize,
}

/// Stepped sines in progress (or done): the frequencies and the points measured so far.
#[derive(Clone, Debug)]
pub struct Stepped {
    /// The frequencies to run [Hz].
    pub fs: Vec<f64>,
    /// The points measured so far, in the order of `fs`.
    pub points: Vec<FrfPoint>,
    /// Why the runs stopped early, if they did.
    pub error: Option<String>,
    /// Stopped by the user.
    pub cancelled: bool,
    for_inputs: Inputs,
}

impl Stepped {
    /// Whether more frequencies are to run.
    pub fn running(&self) -> bool {
        !self.cancelled && self.error.is_none() && self.points.len() < self.fs.len()
    }
}

/// The view's state.
#[derive(Clone, Debug)]
pub struct FrfView {
    /// Excitation.
    pub input: Input,
    /// Response (a name of [`mrarm_core::analysis::frf::output_names`]).
    pub output: String,
    /// Lowest frequency [Hz].
    pub fmin: f64,
    /// Highest frequency [Hz].
    pub fmax: f64,
    /// Frequencies of the linear response (log-spaced).
    pub points: usize,
    /// Frequencies of the stepped sines (log-spaced over the same range).
    pub stepped_points: usize,
    /// The linear response for `computed_for`, or the core's refusal in words.
    pub result: Option<Result<Vec<FrfPoint>, String>>,
    computed_for: Option<Inputs>,
    /// The stepped sines, if asked for.
    pub stepped: Option<Stepped>,
    /// How many times the linear response was computed.
    pub computations: u32,
    /// Where the "run stepped sines" button was drawn in the last frame (test hooks).
    pub stepped_button: Option<egui::Rect>,
    /// Where the stepped sines' "cancel" button was drawn in the last frame (test hooks).
    pub cancel_button: Option<egui::Rect>,
}

impl Default for FrfView {
    fn default() -> Self {
        FrfView {
            input: Input::ZA,
            output: DC_Z.into(),
            fmin: FrfOptions::default().fmin,
            fmax: FrfOptions::default().fmax,
            points: FrfOptions::default().points,
            stepped_points: 10,
            result: None,
            computed_for: None,
            stepped: None,
            computations: 0,
            stepped_button: None,
            cancel_button: None,
        }
    }
}

/// `20 log10 |H|` [dB].
pub fn db(magnitude: f64) -> f64 {
    20.0 * magnitude.max(1e-300).log10()
}

impl FrfView {
    fn inputs(&self, s: &Scenario) -> Inputs {
        Inputs {
            scenario: s.clone(),
            input: self.input,
            output: self.output.clone(),
            fmin: self.fmin,
            fmax: self.fmax,
            points: self.points,
        }
    }

    /// Computes the linear response again when the setup or the inputs changed, and runs the
    /// next stepped sine if they are running (stepped sines for an older setup are dropped).
    pub fn update(&mut self, live: &LiveSim) {
        // an input the model lacks (the two-mass oscillator has only the road) falls back
        let has: Vec<Input> = Input::ALL
            .into_iter()
            .filter(|i| !outputs_for(&live.scenario, *i).is_empty())
            .collect();
        if !has.contains(&self.input) {
            self.input = has.first().copied().unwrap_or(Input::Road);
        }
        let outs = outputs_for(&live.scenario, self.input);
        if !outs.contains(&self.output.as_str()) {
            self.output = outs.first().copied().unwrap_or(DC_Z).to_string();
        }
        let inputs = self.inputs(&live.scenario);
        if self.computed_for.as_ref() != Some(&inputs) {
            let read = |p: &str| live.read_data(p);
            self.result = Some(
                log_frequencies(self.fmin, self.fmax, self.points)
                    .and_then(|fs| {
                        linear_frf(
                            &live.scenario,
                            self.input,
                            &self.output,
                            &fs,
                            FrfOptions::default().velocity,
                            &read,
                        )
                    })
                    .map_err(|e| e.to_string()),
            );
            self.computations += 1;
            self.computed_for = Some(inputs.clone());
        }
        if self
            .stepped
            .as_ref()
            .is_some_and(|st| st.for_inputs.scenario != inputs.scenario)
        {
            self.stepped = None;
        }
        if let Some(st) = self.stepped.as_mut().filter(|st| st.running()) {
            let f = st.fs[st.points.len()];
            let i = &st.for_inputs;
            match nonlinear_frf(
                &i.scenario,
                i.input,
                &i.output,
                &[f],
                FrfOptions::default().amplitude,
                &|p| live.read_data(p),
            ) {
                Ok(p) => st.points.extend(p),
                Err(e) => st.error = Some(e.to_string()),
            }
        }
    }

    /// Starts stepped sines over the view's range.
    pub fn start_stepped(&mut self, s: &Scenario) {
        match log_frequencies(self.fmin, self.fmax, self.stepped_points.max(2)) {
            Ok(fs) => {
                self.stepped = Some(Stepped {
                    fs,
                    points: vec![],
                    error: None,
                    cancelled: false,
                    for_inputs: self.inputs(s),
                })
            }
            Err(e) => self.result = Some(Err(e.to_string())),
        }
    }

    /// Draws the view (the central panel).
    pub fn ui(&mut self, ui: &mut egui::Ui, live: &LiveSim) {
        title_row(ui);
        self.inputs_row(ui, live);
        self.update(live);
        self.stepped_row(ui, live);
        let lin = match &self.result {
            Some(Ok(p)) => p,
            Some(Err(e)) => {
                ui.colored_label(ui.visuals().error_fg_color, e);
                return;
            }
            None => return,
        };
        let stepped: &[FrfPoint] = self.stepped.as_ref().map_or(&[], |s| &s.points);
        let unit = transfer_unit(&self.output, self.input).unwrap_or_default();
        legend_row(ui, lin, stepped, &unit);
        bode_plots(ui, lin, stepped, &unit);
    }

    /// The excitation, the response and the frequencies of the linear response.
    fn inputs_row(&mut self, ui: &mut egui::Ui, live: &LiveSim) {
        ui.horizontal_wrapped(|ui| {
            ui.label("from");
            for i in Input::ALL {
                let enabled = !outputs_for(&live.scenario, i).is_empty();
                ui.add_enabled_ui(enabled, |ui| {
                    ui.radio_value(&mut self.input, i, i.name())
                        .on_hover_text(match i {
                            Input::ZA => "vertical motion of hinge A, the hull held still [m]",
                            Input::Theta => "hull pitch about A, the hull otherwise still [rad]",
                            Input::Road => "road height under the front wheel [m]",
                        });
                });
            }
            ui.separator();
            ui.label("to");
            let outs = outputs_for(&live.scenario, self.input);
            egui::ComboBox::from_id_salt("frf output")
                .selected_text(self.output.clone())
                .show_ui(ui, |ui| {
                    for o in outs {
                        ui.selectable_value(&mut self.output, o.to_string(), o);
                    }
                });
            ui.separator();
            ui.add(
                egui::DragValue::new(&mut self.fmin)
                    .range(0.01..=100.0)
                    .speed(0.05)
                    .prefix("f ")
                    .suffix(" Hz"),
            );
            ui.add(
                egui::DragValue::new(&mut self.fmax)
                    .range(0.1..=1000.0)
                    .speed(0.5)
                    .prefix("to ")
                    .suffix(" Hz"),
            );
            ui.add(
                egui::DragValue::new(&mut self.points)
                    .range(2..=2000)
                    .suffix(" points"),
            );
        });
    }

    /// The stepped sines: their progress and a cancel button while they run, else the number
    /// of frequencies, the button that starts them and how the last ones ended.
    fn stepped_row(&mut self, ui: &mut egui::Ui, live: &LiveSim) {
        ui.horizontal_wrapped(|ui| match self.stepped.as_ref().filter(|s| s.running()) {
            Some(st) => {
                let (done, n) = (st.points.len(), st.fs.len());
                ui.add(
                    egui::ProgressBar::new(done as f32 / n as f32)
                        .desired_width(220.0)
                        .text(format!(
                            "stepped sines: {done} of {n} (now {:.2} Hz)",
                            st.fs[done]
                        )),
                );
                // its own id: the run button sits at the same place in the row
                let c = ui.push_id("stepped cancel", |ui| ui.button("cancel")).inner;
                self.cancel_button = Some(c.rect);
                if c.clicked() {
                    if let Some(st) = self.stepped.as_mut() {
                        st.cancelled = true;
                    }
                }
                ui.ctx().request_repaint();
            }
            None => {
                ui.add(
                    egui::DragValue::new(&mut self.stepped_points)
                        .range(2..=60)
                        .suffix(" frequencies"),
                );
                let b = ui.push_id("stepped run", |ui| ui.button("run stepped sines"));
                let b = b.inner.on_hover_text(format!(
                    "Runs the full nonlinear model at each frequency: 20 periods (at least \
                     3 s) to settle, 10 to measure, {} m (or rad) of excitation; \
                     one frequency per frame",
                    FrfOptions::default().amplitude
                ));
                self.stepped_button = Some(b.rect);
                if b.clicked() {
                    self.start_stepped(&live.scenario);
                }
                if let Some(st) = &self.stepped {
                    let why = match (&st.error, st.cancelled) {
                        (Some(e), _) => format!("stopped: {e}"),
                        (None, true) => "cancelled".into(),
                        _ => "done".into(),
                    };
                    ui.label(format!(
                        "stepped sines: {} of {} frequencies, {why}",
                        st.points.len(),
                        st.fs.len()
                    ));
                }
            }
        });
    }

    /// The view's state for the test hooks.
    pub fn hook_state(&self) -> serde_json::Value {
        let lin = self.result.as_ref().and_then(|r| r.as_ref().ok());
        let err = self.result.as_ref().and_then(|r| r.as_ref().err());
        serde_json::json!({
            "input": self.input.name(),
            "output": self.output,
            "points": lin.map(|p| p.len()),
            "peak": lin.and_then(|p| peak(p)).map(|p| serde_json::json!({"f": p.f, "magnitude": p.magnitude, "db": db(p.magnitude)})),
            "error": err,
            "computations": self.computations,
            "stepped": self.stepped.as_ref().map(|s| serde_json::json!({
                "done": s.points.len(),
                "total": s.fs.len(),
                "running": s.running(),
                "cancelled": s.cancelled,
                "error": s.error,
                "points": s.points.iter().map(|p| [p.f, p.magnitude, p.phase_deg]).collect::<Vec<_>>(),
            })),
        })
    }
}

/// The view's title and what it computes.
fn title_row(ui: &mut egui::Ui) {
    ui.horizontal_wrapped(|ui| {
        ui.heading("frequency response");
        ui.label(
            egui::RichText::new(format!(
                "from the linearised model (dampers as equivalent viscous ones at {} m/s), \
                 or from stepped sines of the full model (as `mrarm frf [--nonlinear]`)",
                FrfOptions::default().velocity
            ))
            .small(),
        );
    });
}

/// The legend, outside the plots: the linear response, the stepped sines measured so far, and
/// the linear response's peak in `unit`.
fn legend_row(ui: &mut egui::Ui, lin: &[FrfPoint], stepped: &[FrfPoint], unit: &str) {
    ui.horizontal_wrapped(|ui| {
        crate::views::analysis::legend_item(
            ui,
            LINEAR,
            format!("linear ({} points)", lin.len()),
            false,
        );
        if !stepped.is_empty() {
            crate::views::analysis::legend_item(
                ui,
                STEPPED,
                format!("stepped sines ({})", stepped.len()),
                true,
            );
        }
        if let Some(p) = peak(lin) {
            ui.label(format!(
                "peak {:.1} dB ({:.3} {unit}) at {:.2} Hz",
                db(p.magnitude),
                p.magnitude,
                p.f
            ));
        }
    });
}

/// The Bode plots, magnitude over phase, sharing the frequency axis and half the height left
/// each: the linear response as a line, the stepped sines as points.
fn bode_plots(ui: &mut egui::Ui, lin: &[FrfPoint], stepped: &[FrfPoint], unit: &str) {
    let h = ((ui.available_height() - 30.0) * 0.5).max(120.0);
    let group = egui::Id::unique("frf x");
    bode(
        ui,
        "frf magnitude",
        &format!("magnitude [dB re 1 {unit}]"),
        h,
        group,
        lin,
        stepped,
        |p| db(p.magnitude),
        None,
    );
    bode(
        ui,
        "frf phase",
        "phase [deg]",
        h,
        group,
        lin,
        stepped,
        |p| p.phase_deg,
        // ticks every 45 degrees, minor lines every 15
        Some([5.0, 15.0, 45.0]),
    );
}

/// The point of largest magnitude.
pub fn peak(points: &[FrfPoint]) -> Option<FrfPoint> {
    points
        .iter()
        .copied()
        .max_by(|a, b| a.magnitude.total_cmp(&b.magnitude))
}

/// Grid marks at 1, 2 and 5 times the powers of ten within the visible range of `log10 f`.
fn log_marks(input: egui_plot::GridInput) -> Vec<GridMark> {
    let (lo, hi) = input.bounds;
    let mut out = vec![];
    let (k0, k1) = (lo.floor() as i32 - 1, hi.ceil() as i32 + 1);
    for k in k0..=k1 {
        // labelled when their step is over 80 points wide: the decades, then 2 and 5 between
        for (m, step) in [(1.0, 1.0), (2.0, 0.35), (5.0, 0.35)] {
            let v = (m * 10f64.powi(k)).log10();
            if v >= lo && v <= hi {
                out.push(GridMark {
                    value: v,
                    step_size: step,
                });
            }
        }
    }
    out
}

/// Frequency [Hz] written for an axis tick at `log10 f`.
fn hz(v: f64) -> String {
    let f = 10f64.powf(v);
    if f >= 1.0 {
        format!("{f:.0}")
    } else {
        format!("{f:.2}")
    }
}

#[allow(clippy::too_many_arguments)]
fn bode(
    ui: &mut egui::Ui,
    id: &str,
    ylabel: &str,
    height: f32,
    group: egui::Id,
    lin: &[FrfPoint],
    stepped: &[FrfPoint],
    y: fn(&FrfPoint) -> f64,
    y_steps: Option<[f64; 3]>,
) {
    let mut plot = Plot::new(id);
    if let Some(steps) = y_steps {
        plot = plot.y_grid_spacer(egui_plot::uniform_grid_spacer(move |_| steps));
    }
    plot.height(height)
        .link_axis(group, [true, false])
        // the same width of tick labels on both plots keeps their frequency axes aligned
        .y_axis_min_width(36.0)
        .x_axis_label("frequency [Hz]")
        .y_axis_label(ylabel)
        .x_grid_spacer(log_marks)
        .x_axis_formatter(|m, _| hz(m.value))
        .label_formatter(|h| {
            let p = match h {
                egui_plot::HoverPosition::NearDataPoint { position, .. } => position,
                egui_plot::HoverPosition::Elsewhere { position } => position,
            };
            Some(format!("{:.2} Hz\n{:.1}", 10f64.powf(p.x), p.y))
        })
        .allow_scroll(false)
        .show(ui, |plot| {
            let pts: PlotPoints = lin.iter().map(|p| [p.f.log10(), y(p)]).collect();
            plot.line(Line::new("linear", pts).color(LINEAR));
            if !stepped.is_empty() {
                let pts: PlotPoints = stepped.iter().map(|p| [p.f.log10(), y(p)]).collect();
                plot.points(
                    Points::new("stepped sines", pts)
                        .shape(MarkerShape::Circle)
                        .radius(4.0)
                        .filled(true)
                        .color(STEPPED),
                );
            }
        });
}
