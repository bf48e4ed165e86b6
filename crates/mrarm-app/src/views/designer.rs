//! The damper designer view: the inputs of `mrarm design` (the core's [`DesignInputs`], with
//! the same defaults), and everything the command prints: the outputs, the checks, the
//! infeasibility verdict, the force-velocity curves ([`crate::views::designer_plot`]), the `[damperN]`
//! table to copy, and a button that fits the designed damper to the running setup.
//!
//! The view computes nothing itself: it calls [`mrarm_core::analysis::design::design`], the function the
//! command line calls, whenever an input changes, and shows what it returns.

use crate::live::runner::LiveSim;
use eframe::egui;
use mrarm_core::analysis::design::fields::{self, Group};
use mrarm_core::analysis::design::report::short;
use mrarm_core::analysis::design::{
    design, DesignInputs, DesignMode, DesignResult, Field, Status, FIELDS,
};
use mrarm_core::damper::fluid::Fluid;
use mrarm_core::SimError;

/// The tooltip of a field: its meaning and the flag of `mrarm design` that sets it.
pub fn help(f: &Field) -> String {
    match f.flag {
        Some(flag) => format!("{} (--{flag})", f.doc),
        None => f.doc.to_string(),
    }
}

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
        // the off-state speed is optional: its own row, with a checkbox
        let off_speed = fields::field("design.off_speed").expect("listed");
        let shown = move |f: &&Field| {
            (!f.valve_only || mode == DesignMode::Valve) && f.key != off_speed.key
        };
        egui::Grid::new("design targets")
            .num_columns(3)
            .striped(true)
            .show(ui, |ui| {
                section(ui, "targets");
                for f in fields::group(Group::Target).filter(shown) {
                    self.field(ui, f);
                }
                self.off_speed(ui, off_speed);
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
                for f in fields::group(Group::Limit).filter(shown) {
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
                        for f in fields::group(Group::Detail).filter(shown) {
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
        // an optional field that is not given has no row here (the off-state speed has its own)
        let Some(si) = (f.get)(&self.inputs) else {
            return;
        };
        let help = help(f);
        let label = ui.label(f.label).on_hover_text(&help);
        let mut v = si * f.scale();
        let speed = (v.abs() * 0.005).max(1e-4);
        let r = ui
            .add(
                egui::DragValue::new(&mut v)
                    .speed(speed)
                    .max_decimals(6)
                    .update_while_editing(false),
            )
            .labelled_by(label.id)
            .on_hover_text(&help);
        if r.changed() {
            (f.set)(&mut self.inputs, v / f.scale());
        }
        self.rects.push((f.key.to_string(), r.rect));
        ui.label(f.shown_unit(self.inputs.mode));
        ui.end_row();
    }

    /// The off-state force's own speed (absent: the design speed), behind a checkbox.
    fn off_speed(&mut self, ui: &mut egui::Ui, f: &Field) {
        let mut own = (f.get)(&self.inputs).is_some();
        let r = ui
            .checkbox(&mut own, "at its own speed")
            .on_hover_text(help(f));
        self.rects.push(("designer.off_speed".into(), r.rect));
        if own != (f.get)(&self.inputs).is_some() {
            self.inputs.off_speed = own.then_some(self.inputs.design_speed);
        }
        if let Some(mut v) = (f.get)(&self.inputs) {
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
                (f.set)(&mut self.inputs, v);
            }
            self.rects.push((f.key.into(), d.rect));
            ui.label(f.shown_unit(self.inputs.mode));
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
    let mut s = match e {
        SimError::Invalid {
            key,
            value,
            allowed,
        } => match fields::field(key) {
            Some(f) => format!(
                "{} = {} {} is not allowed: the core needs {allowed} (in SI units)",
                f.label,
                match (f.get)(inputs) {
                    Some(v) => short(v * f.scale()),
                    None => value.clone(),
                },
                f.shown_unit(inputs.mode)
            ),
            None => format!("{key} = {value} is not allowed: {allowed}"),
        },
        other => other.to_string(),
    };
    for f in FIELDS {
        s = s.replace(f.key, f.label);
    }
    s.replace("design.", "")
}
