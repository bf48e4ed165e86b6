//! The damper designer view: the inputs of `mrarm design` (the core's [`DesignInputs`], with
//! the same defaults), and everything the command prints: the outputs, the checks, the
//! infeasibility verdict, the force-velocity curves ([`crate::views::designer_plot`]), the `[damperN]`
//! table to copy, and a button that fits the designed damper to the running setup.
//!
//! The view computes nothing itself: it calls [`mrarm_core::analysis::design::design`], the function the
//! command line calls, whenever an input changes, and shows what it returns.

use crate::live::runner::LiveSim;
use eframe::egui;
use mrarm_core::analysis::design::report::short;
use mrarm_core::analysis::design::{design, DesignInputs, DesignMode, DesignResult, Status};
use mrarm_core::damper::fluid::Fluid;
use mrarm_core::SimError;

/// One numeric input of the designer, as the view shows it.
pub struct Field {
    /// The input's key, `design.KEY` as the core names it in its errors.
    pub key: &'static str,
    /// What the view calls it (without the unit).
    pub label: &'static str,
    /// The unit shown.
    pub unit: fn(&DesignInputs) -> &'static str,
    /// Shown value = SI value times this (1e3 for mm and ms, 1e-3 for kA/m).
    pub scale: f64,
    /// Read the SI value.
    pub get: fn(&DesignInputs) -> f64,
    /// Write the SI value.
    pub set: fn(&mut DesignInputs, f64),
    /// Only for the valve mode.
    pub valve_only: bool,
    /// Tooltip.
    pub help: &'static str,
}

fn force_unit(i: &DesignInputs) -> &'static str {
    i.force_unit()
}
fn speed_unit(i: &DesignInputs) -> &'static str {
    i.speed_unit()
}

macro_rules! field {
    ($key:literal, $label:literal, $unit:expr, $scale:expr, $f:ident, $valve:expr, $help:literal) => {
        Field {
            key: $key,
            label: $label,
            unit: $unit,
            scale: $scale,
            get: |i| i.$f,
            set: |i, v| i.$f = v,
            valve_only: $valve,
            help: $help,
        }
    };
}

/// The targets: what the damper must do (the command line's flags of the same names).
pub const TARGETS: &[Field] = &[
    field!(
        "design.design_speed",
        "design speed",
        speed_unit,
        1.0,
        design_speed,
        false,
        "Rod speed (valve) or joint rate (rotary) at which the forces are given (--speed)"
    ),
    field!(
        "design.on_force",
        "force at full current, at least",
        force_unit,
        1.0,
        on_force,
        false,
        "Smallest force (or torque) at the current limit and the design speed (--on-force)"
    ),
    field!(
        "design.off_force",
        "force at 0 A, at most",
        force_unit,
        1.0,
        off_force,
        false,
        "Largest off-state force (or torque), seal friction included (--off-force)"
    ),
    field!(
        "design.stroke",
        "stroke",
        |_| "mm",
        1e3,
        stroke,
        true,
        "Working stroke of the linear damper (--stroke)"
    ),
];

/// The space and the electrical limits.
pub const LIMITS: &[Field] = &[
    field!(
        "design.outer_diameter",
        "outer diameter, at most",
        |_| "mm",
        1e3,
        outer_diameter,
        false,
        "Largest outer diameter of the damper body (--outer-diameter)"
    ),
    field!(
        "design.length",
        "body length, at most",
        |_| "mm",
        1e3,
        length,
        false,
        "Largest length of the body: poles, coil, stroke and end caps (--length)"
    ),
    field!(
        "design.i_max",
        "current limit",
        |_| "A",
        1.0,
        i_max,
        false,
        "Largest coil current (--i-max)"
    ),
    field!(
        "design.supply_voltage",
        "supply voltage",
        |_| "V",
        1.0,
        supply_voltage,
        false,
        "Supply voltage of the coil driver: it must drive the current limit (--supply-voltage)"
    ),
    field!(
        "design.temperature",
        "design temperature",
        |_| "°C",
        1.0,
        temperature,
        false,
        "The fluid's viscosity and the copper's resistance are taken at it (--temperature)"
    ),
    field!(
        "design.field_limit",
        "gap field, at most",
        |_| "kA/m",
        1e-3,
        field_limit,
        false,
        "Largest gap field at full current: the paper's set-point near the fluid's saturation (--field-limit)"
    ),
    field!(
        "design.steel_flux_max",
        "steel flux density, at most",
        |_| "T",
        1.0,
        steel_flux_max,
        false,
        "Largest flux density in the steel of the magnetic circuit (--steel-flux-max)"
    ),
    field!(
        "design.response_max",
        "coil time constant, at most",
        |_| "ms",
        1e3,
        response_max,
        false,
        "Largest L/R of the coil: the paper's response time is at most 40 ms (--response-max)"
    ),
    field!(
        "design.seal_friction",
        "seal friction",
        force_unit,
        1.0,
        seal_friction,
        false,
        "Friction of the seals (or bearings), part of the off-state force (--seal-friction)"
    ),
];

/// The rest of the core's inputs (no command-line flags; the defaults suit most designs).
pub const MORE: &[Field] = &[
    field!(
        "design.gap_min",
        "smallest gap",
        |_| "mm",
        1e3,
        gap_min,
        false,
        "Smallest gap the designer may choose"
    ),
    field!(
        "design.gap_max",
        "largest gap",
        |_| "mm",
        1e3,
        gap_max,
        false,
        "Largest gap the designer may choose"
    ),
    field!(
        "design.rod_ratio",
        "rod radius / piston radius",
        |_| "",
        1.0,
        rod_ratio,
        true,
        "Rod radius as a share of the piston radius"
    ),
    field!(
        "design.fill_factor",
        "copper fill factor",
        |_| "",
        1.0,
        fill_factor,
        false,
        "Copper share of the coil's winding window"
    ),
    field!(
        "design.current_density_max",
        "current density, at most",
        |_| "A/mm²",
        1e-6,
        current_density_max,
        false,
        "Largest current density in the copper (continuous duty)"
    ),
    field!(
        "design.end_length",
        "end caps and seals",
        |_| "mm",
        1e3,
        end_length,
        false,
        "Length taken by end caps, seals and bearings"
    ),
];

/// The designer's state (not part of the scenario).
#[derive(Clone, Debug, Default)]
pub struct Designer {
    /// The view is shown.
    pub open: bool,
    /// The inputs, as `mrarm design` takes them.
    pub inputs: DesignInputs,
    /// What [`design`] returned for `inputs` (`None` until first shown).
    pub result: Option<Result<DesignResult, SimError>>,
    /// The inputs `result` belongs to.
    computed_for: Option<DesignInputs>,
    /// What the last "apply" did.
    pub applied: Option<String>,
    /// Screen rectangles of named widgets (for the browser test hooks).
    pub rects: Vec<(String, egui::Rect)>,
}

impl Designer {
    /// Calls the core's designer when the inputs changed since the last call.
    pub fn update(&mut self) {
        if self.computed_for.as_ref() != Some(&self.inputs) {
            self.result = Some(design(&self.inputs));
            self.computed_for = Some(self.inputs.clone());
        }
    }

    /// Draws the view into `ui` (the central panel) and applies the design when asked.
    pub fn ui(&mut self, ui: &mut egui::Ui, live: &mut LiveSim) {
        self.update();
        egui::ScrollArea::vertical()
            .id_salt("designer")
            .auto_shrink([false, false])
            .show(ui, |ui| {
                ui.horizontal_wrapped(|ui| {
                    ui.heading("MR damper designer");
                    ui.label(
                        egui::RichText::new(
                            "sizes an MR damper for the forces the arm needs (the paper's method, \
                             docs/design.md); the same design as `mrarm design` with these inputs",
                        )
                        .small(),
                    );
                });
                ui.separator();
                if ui.available_width() >= 760.0 {
                    ui.columns(2, |cols| {
                        self.inputs_ui(&mut cols[0]);
                        // an input changed this frame: the design follows in the same frame
                        self.update();
                        // wrapped sentences read better ragged than justified
                        cols[1].vertical(|ui| self.summary_ui(ui, live));
                    });
                    ui.separator();
                    ui.columns(2, |cols| self.details_ui(cols));
                } else {
                    self.inputs_ui(ui);
                    self.update();
                    ui.separator();
                    self.summary_ui(ui, live);
                    ui.separator();
                    self.details_ui(std::slice::from_mut(ui));
                }
            });
    }

    fn inputs_ui(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            let mut mode = self.inputs.mode;
            for (m, name, tip) in [
                (
                    DesignMode::Valve,
                    "valve (linear damper)",
                    "A linear MR damper in valve mode, paper eq. 17-19: a `bingham` damper table",
                ),
                (
                    DesignMode::RotaryShear,
                    "rotary shear (drum on the joint)",
                    "A rotary shear-mode MR damper on the joint itself: a `rotary-shear` table, forces in N m",
                ),
            ] {
                let r = ui.radio_value(&mut mode, m, name).on_hover_text(tip);
                let key = match m {
                    DesignMode::Valve => "designer.mode.valve",
                    DesignMode::RotaryShear => "designer.mode.rotary-shear",
                };
                self.rects.push((key.into(), r.rect));
            }
            if mode != self.inputs.mode {
                // the mode's own defaults, as `mrarm design --mode ...` takes them
                let damper = self.inputs.damper;
                self.inputs = DesignInputs::for_mode(mode);
                self.inputs.damper = damper;
            }
        });
        ui.horizontal(|ui| {
            ui.label("table for");
            for (n, name) in [(1u8, "damper 1 (A, shoulder)"), (2, "damper 2 (B, elbow)")] {
                let r = ui
                    .radio_value(&mut self.inputs.damper, n, name)
                    .on_hover_text(
                        "Which [damperN] table to write; a valve-mode table takes that damper's \
                         default mounting",
                    );
                self.rects.push((format!("designer.damper{n}"), r.rect));
            }
        });
        let mode = self.inputs.mode;
        let shown = |f: &&Field| !f.valve_only || mode == DesignMode::Valve;
        egui::Grid::new("design targets")
            .num_columns(3)
            .striped(true)
            .show(ui, |ui| {
                section(ui, "targets");
                for f in TARGETS.iter().filter(shown) {
                    self.field(ui, f);
                }
                self.off_speed(ui);
                section(ui, "space, fluid and coil");
                let fluid = ui.label("fluid");
                egui::ComboBox::from_id_salt("design fluid")
                    .selected_text(self.inputs.fluid.clone())
                    .show_ui(ui, |ui| {
                        for name in Fluid::names() {
                            ui.selectable_value(&mut self.inputs.fluid, name.to_string(), name);
                        }
                    })
                    .response
                    .labelled_by(fluid.id)
                    .on_hover_text("The MR fluid (--fluid)");
                ui.label("");
                ui.end_row();
                for f in LIMITS.iter().filter(shown) {
                    self.field(ui, f);
                }
            });
        egui::CollapsingHeader::new("more inputs (gap range, rod, coil window)")
            .id_salt("design more")
            .show(ui, |ui| {
                egui::Grid::new("design more grid")
                    .num_columns(3)
                    .striped(true)
                    .show(ui, |ui| {
                        for f in MORE.iter().filter(shown) {
                            self.field(ui, f);
                        }
                    });
            });
        ui.horizontal(|ui| {
            if ui
                .button("defaults")
                .on_hover_text("The inputs of `mrarm design` without flags, for this mode")
                .clicked()
            {
                let damper = self.inputs.damper;
                self.inputs = DesignInputs::for_mode(mode);
                self.inputs.damper = damper;
            }
        });
    }

    /// One numeric input: label, value (typed values apply on Enter), unit.
    fn field(&mut self, ui: &mut egui::Ui, f: &Field) {
        let label = ui.label(f.label).on_hover_text(f.help);
        let mut v = (f.get)(&self.inputs) * f.scale;
        let speed = (v.abs() * 0.005).max(1e-4);
        let r = ui
            .add(
                egui::DragValue::new(&mut v)
                    .speed(speed)
                    .max_decimals(6)
                    .update_while_editing(false),
            )
            .labelled_by(label.id)
            .on_hover_text(f.help);
        if r.changed() {
            (f.set)(&mut self.inputs, v / f.scale);
        }
        self.rects.push((f.key.to_string(), r.rect));
        ui.label((f.unit)(&self.inputs));
        ui.end_row();
    }

    /// The off-state force's own speed (default: the design speed).
    fn off_speed(&mut self, ui: &mut egui::Ui) {
        let mut own = self.inputs.off_speed.is_some();
        let r = ui.checkbox(&mut own, "at its own speed").on_hover_text(
            "Give the off-state force at another speed than the design speed (--off-speed)",
        );
        self.rects.push(("designer.off_speed".into(), r.rect));
        if own != self.inputs.off_speed.is_some() {
            self.inputs.off_speed = own.then_some(self.inputs.design_speed);
        }
        if let Some(mut v) = self.inputs.off_speed {
            let speed = (v * 0.005).max(1e-4);
            let d = ui
                .add(
                    egui::DragValue::new(&mut v)
                        .speed(speed)
                        .max_decimals(6)
                        .update_while_editing(false),
                )
                .labelled_by(r.id);
            if d.changed() {
                self.inputs.off_speed = Some(v);
            }
            self.rects.push(("design.off_speed".into(), d.rect));
            ui.label(self.inputs.speed_unit());
        } else {
            ui.label("");
            ui.label("");
        }
        ui.end_row();
    }

    /// The verdict, the key figures, the curves and the apply button.
    fn summary_ui(&mut self, ui: &mut egui::Ui, live: &mut LiveSim) {
        let Some(result) = self.result.clone() else {
            return;
        };
        let r = match &result {
            Err(e) => {
                ui.label(
                    egui::RichText::new(format!(
                        "input not accepted: {}",
                        input_error(e, &self.inputs)
                    ))
                    .color(ui.visuals().error_fg_color),
                );
                return;
            }
            Ok(r) => r,
        };
        let inp = &r.inputs;
        let (fu, su) = (inp.force_unit(), inp.speed_unit());
        let d = match &r.outcome {
            Err(inf) => {
                ui.label(
                    egui::RichText::new("no damper meets these targets")
                        .strong()
                        .color(ui.visuals().error_fg_color),
                );
                ui.label(egui::RichText::new(inf.message()).color(ui.visuals().error_fg_color));
                ui.label(format!(
                    "binding: {} ({:+.1} % over its limit). Relax that limit, lower the force at \
                     full current or allow more space.",
                    inf.binding.name(),
                    100.0 * inf.excess
                ));
                return;
            }
            Ok(d) => d,
        };
        let c = &d.candidate;
        let (radius, length) = if inp.mode == DesignMode::Valve {
            ("r1", "Lg")
        } else {
            ("R", "L")
        };
        ui.label(
            egui::RichText::new(format!(
                "{radius} = {:.1} mm · h = {:.2} mm · {length} = {:.1} mm · {:.0} turns",
                c.radius * 1e3,
                c.gap * 1e3,
                c.pole_length * 1e3,
                c.coil_turns
            ))
            .heading(),
        );
        ui.label(format!(
            "meets the targets: {:.1} {fu} at {} A and {:.1} {fu} at 0 A, at {} {su}; \
             {:.1} mm across, {:.0} mm long; L/R {:.1} ms",
            d.on_force,
            inp.i_max,
            d.off_force,
            inp.design_speed,
            c.outer_diameter * 1e3,
            c.body_length * 1e3,
            c.time_constant() * 1e3
        ));
        let warnings: Vec<&str> = d
            .checks
            .iter()
            .filter(|k| k.status == Status::Warn)
            .map(|k| k.name)
            .collect();
        if !warnings.is_empty() {
            ui.label(
                egui::RichText::new(format!("worth a look (checks): {}", warnings.join("; ")))
                    .color(ui.visuals().warn_fg_color),
            );
        }
        ui.add_space(4.0);
        crate::views::designer_plot::ui(ui, r);
        ui.add_space(4.0);
        let n = inp.damper;
        let at = if n == 1 { "A, shoulder" } else { "B, elbow" };
        let has_arm = live.scenario.model.has_arm();
        ui.horizontal_wrapped(|ui| {
            let b = ui
                .add_enabled(
                    has_arm,
                    egui::Button::new(format!("apply to damper {n} ({at}) of the running setup")),
                )
                .on_hover_text(
                    "The designed damper replaces damper N's model and parameters; its mounting \
                     stays as in the running setup. The run restarts.",
                )
                .on_disabled_hover_text("Only the robot has dampers 1 and 2");
            self.rects.push(("designer.apply".into(), b.rect));
            if b.clicked() {
                let mut s = live.scenario.clone();
                let slot = if n == 1 {
                    &mut s.damper1
                } else {
                    &mut s.damper2
                };
                slot.damper = d.config.damper.clone();
                live.apply_or_keep(s);
                let now = if n == 1 {
                    &live.scenario.damper1
                } else {
                    &live.scenario.damper2
                };
                self.applied = Some(if now.damper == d.config.damper {
                    format!("applied to damper {n}: the run restarted with it")
                } else {
                    format!("not applied to damper {n}: see the messages")
                });
            }
            if let Some(a) = &self.applied {
                ui.label(a);
            }
        });
    }

    /// Every output, the checks and the `[damperN]` table.
    fn details_ui(&self, cols: &mut [egui::Ui]) {
        let Some(Ok(r)) = &self.result else { return };
        let Ok(d) = &r.outcome else { return };
        let ui = &mut cols[0];
        ui.label(egui::RichText::new("outputs").strong());
        egui::Grid::new("design outputs grid")
            .num_columns(3)
            .striped(true)
            .show(ui, |ui| {
                for o in &d.outputs {
                    ui.label(o.name);
                    ui.label(short(o.value));
                    ui.label(o.unit);
                    ui.end_row();
                }
            });
        let ui = cols.last_mut().expect("a column");
        // wrapped sentences read better ragged than justified
        ui.vertical(|ui| {
            ui.label(egui::RichText::new("checks").strong());
            for k in &d.checks {
                ui.horizontal_wrapped(|ui| {
                    let (word, colour) = match k.status {
                        Status::Pass => ("pass", ui.visuals().text_color()),
                        Status::Warn => ("WARN", ui.visuals().warn_fg_color),
                    };
                    ui.label(egui::RichText::new(word).strong().color(colour));
                    ui.label(k.name);
                    ui.label(egui::RichText::new(&k.detail).weak());
                });
            }
            ui.add_space(6.0);
            ui.horizontal(|ui| {
                ui.label(
                    egui::RichText::new(format!("[damper{}] table", r.inputs.damper)).strong(),
                );
                if ui
                    .button("copy")
                    .on_hover_text("Copy the table; paste it into a scenario file")
                    .clicked()
                {
                    ui.ctx().copy_text(d.table.clone());
                }
            });
            let mut text = d.table.as_str();
            ui.add(
                egui::TextEdit::multiline(&mut text)
                    .code_editor()
                    .desired_rows(8)
                    .desired_width(f32::INFINITY),
            );
        });
    }

    /// The designer's state for the test hooks: open or not, the inputs, and the design's key
    /// figures or why there is none.
    pub fn hook_state(&self) -> serde_json::Value {
        let (design, infeasible, error) = match &self.result {
            None => (None, None, None),
            Some(Err(e)) => (None, None, Some(input_error(e, &self.inputs))),
            Some(Ok(r)) => match &r.outcome {
                Ok(d) => {
                    let c = &d.candidate;
                    (
                        Some(serde_json::json!({
                            "radius_mm": c.radius * 1e3,
                            "gap_mm": c.gap * 1e3,
                            "pole_length_mm": c.pole_length * 1e3,
                            "turns": c.coil_turns,
                            "on_force": d.on_force,
                            "off_force": d.off_force,
                            "time_constant_ms": c.time_constant() * 1e3,
                            "table": d.table,
                        })),
                        None,
                        None,
                    )
                }
                Err(inf) => (
                    None,
                    Some(serde_json::json!({
                        "binding": inf.binding.name(),
                        "excess": inf.excess,
                        "message": inf.message(),
                    })),
                    None,
                ),
            },
        };
        serde_json::json!({
            "open": self.open,
            "inputs": self.inputs,
            "design": design,
            "infeasible": infeasible,
            "error": error,
            "applied": self.applied,
        })
    }
}

fn section(ui: &mut egui::Ui, name: &str) {
    ui.label(egui::RichText::new(name).strong());
    ui.label("");
    ui.label("");
    ui.end_row();
}

/// The core's complaint about an input, in the view's names and units.
pub fn input_error(e: &SimError, inputs: &DesignInputs) -> String {
    let name = |key: &str| {
        TARGETS
            .iter()
            .chain(LIMITS)
            .chain(MORE)
            .find(|f| f.key == key)
    };
    let mut s = match e {
        SimError::Invalid {
            key,
            value,
            allowed,
        } => match name(key) {
            Some(f) => format!(
                "{} = {} {} is not allowed: the core needs {allowed} (in SI units)",
                f.label,
                short((f.get)(inputs) * f.scale),
                (f.unit)(inputs)
            ),
            None => format!("{key} = {value} is not allowed: {allowed}"),
        },
        other => other.to_string(),
    };
    for f in TARGETS.iter().chain(LIMITS).chain(MORE) {
        s = s.replace(f.key, f.label);
    }
    s.replace("design.", "")
}
