//! `mrarm design`: size an MR damper for force targets in a given space (docs/design.md).

use crate::files::write_file;
use crate::table::format_table;
use clap::Args;
use mrarm_core::analysis::design::fields::{field, Field, Unit};
use mrarm_core::analysis::design::report::short;
use mrarm_core::analysis::design::{design, DesignInputs, DesignMode, Status, FIELDS};
use mrarm_core::damper::fluid::Fluid;
use mrarm_core::error::{SimError, SimResult};
use std::path::PathBuf;

/// Arguments of `mrarm design`. Every target has a default sized for the default arm
/// ([`DesignInputs::for_mode`]); the numeric flags are those of the core's [`FIELDS`].
#[derive(Args, Debug)]
#[command(
    allow_negative_numbers = true,
    after_help = "Valve mode (a linear `bingham` damper, paper eq. 17-19): the force at the design \
                  rod speed must reach --on-force at --i-max and stay below --off-force at 0 A. \
                  Rotary shear mode (--mode rotary-shear, a drum on the joint): the same in N m \
                  at a joint rate in rad/s. The designer chooses the piston (or drum) radius, \
                  gap, pole length and coil so that the damper fits --outer-diameter and \
                  --length, the gap field stays below --field-limit, the steel below \
                  --steel-flux-max and the coil's L/R below --response-max; it prints the \
                  outputs and the checks (pass or WARN) and the [damperN] table (or writes it \
                  with --out). Where no damper fits, it names the binding constraint and by how \
                  much, and exits with status 3. Method: docs/design.md.\n\n\
                  Examples:\n  mrarm design\n  mrarm design --on-force 200 --off-force 25 --out damper1.toml\n  \
                  mrarm design --mode rotary-shear --damper 2 --on-force 8 --json"
)]
pub struct DesignArgs {
    /// The kind of damper to size (help: [`mode_help`]).
    #[arg(long, help = mode_help())]
    pub mode: Option<String>,
    /// Which table to write (help: [`damper_help`]).
    #[arg(long, help = damper_help())]
    pub damper: Option<u8>,
    /// The numeric inputs given, one flag per field of the core's [`FIELDS`] that has one.
    #[command(flatten)]
    pub values: FieldArgs,
    /// MR fluid (help: [`fluid_help`]).
    #[arg(long, help = fluid_help())]
    pub fluid: Option<String>,
    /// Write the [damperN] table here (TOML; paste it into a scenario).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print the whole result as JSON instead of tables.
    #[arg(long)]
    pub json: bool,
}

/// Help of `--mode`.
fn mode_help() -> String {
    format!(
        "\"valve\" (linear damper) or \"rotary-shear\" (drum on the joint) [default: {}]",
        DesignMode::default().name()
    )
}

/// Help of `--damper`.
fn damper_help() -> String {
    format!(
        "Which table to write: 1 ([damper1], joint A) or 2 ([damper2], joint B) [default: {}]",
        DesignInputs::default().damper
    )
}

/// Help of `--fluid`.
fn fluid_help() -> String {
    format!(
        "MR fluid: {} [default: {}]",
        Fluid::names().join(", "),
        DesignInputs::default().fluid
    )
}

/// The help of a field's flag: its meaning, unit and defaults, from the core's table and
/// [`DesignInputs::for_mode`].
fn field_help(f: &Field) -> String {
    let (valve, rotary) = (DesignMode::Valve, DesignMode::RotaryShear);
    let mut s = f.doc.to_string();
    if f.valve_only {
        s.push_str(" (valve only)");
    }
    let (uv, ur) = (f.unit.of(valve), f.unit.of(rotary));
    match f.unit {
        Unit::Fixed("") => {}
        Unit::Fixed(u) => s.push_str(&format!(" [{u}]")),
        Unit::Force | Unit::Speed => s.push_str(&format!(" [{uv}; {ur} for rotary]")),
    }
    let with_unit = |v: f64, u: &str| {
        if u.is_empty() {
            format!("{v}")
        } else {
            format!("{v} {u}")
        }
    };
    let dv = (f.get)(&DesignInputs::for_mode(valve));
    let dr = (f.get)(&DesignInputs::for_mode(rotary));
    if let (Some(v), Some(r)) = (dv, dr) {
        if v == r && uv == ur {
            s.push_str(&format!(" [default: {}]", with_unit(v, uv)));
        } else {
            s.push_str(&format!(
                " [default: {}; rotary {}]",
                with_unit(v, uv),
                with_unit(r, ur)
            ));
        }
    }
    s
}

/// The numeric inputs given on the command line: a `--FLAG VALUE` for every field of the core's
/// [`FIELDS`] that has a flag.
#[derive(Clone, Debug, Default)]
pub struct FieldArgs {
    /// The fields given and their values (SI), in the table's order.
    pub given: Vec<(&'static Field, f64)>,
}

/// The fields that have a flag, with it.
fn flagged() -> impl Iterator<Item = (&'static Field, &'static str)> {
    FIELDS.iter().filter_map(|f| f.flag.map(|flag| (f, flag)))
}

impl clap::FromArgMatches for FieldArgs {
    fn from_arg_matches(m: &clap::ArgMatches) -> Result<Self, clap::Error> {
        let mut a = FieldArgs::default();
        a.update_from_arg_matches(m)?;
        Ok(a)
    }

    fn update_from_arg_matches(&mut self, m: &clap::ArgMatches) -> Result<(), clap::Error> {
        for (f, flag) in flagged() {
            if let Some(v) = m.get_one::<f64>(flag) {
                self.given.retain(|(g, _)| g.key != f.key);
                self.given.push((f, *v));
            }
        }
        Ok(())
    }
}

impl clap::Args for FieldArgs {
    fn augment_args(cmd: clap::Command) -> clap::Command {
        flagged().fold(cmd, |cmd, (f, flag)| {
            cmd.arg(
                clap::Arg::new(flag)
                    .long(flag)
                    .value_name("VALUE")
                    .value_parser(clap::value_parser!(f64))
                    .allow_negative_numbers(true)
                    .help(field_help(f)),
            )
        })
    }

    fn augment_args_for_update(cmd: clap::Command) -> clap::Command {
        Self::augment_args(cmd)
    }
}

impl DesignArgs {
    /// The designer's inputs: the mode's defaults with the given flags.
    pub fn inputs(&self) -> SimResult<DesignInputs> {
        let mode = match self.mode.as_deref() {
            None => DesignMode::default(),
            Some("rotary") => DesignMode::RotaryShear,
            Some(name) => DesignMode::ALL
                .into_iter()
                .find(|m| m.name() == name)
                .ok_or_else(|| {
                    let names: Vec<String> = DesignMode::ALL
                        .iter()
                        .map(|m| format!("\"{}\"", m.name()))
                        .collect();
                    SimError::invalid("--mode", format!("\"{name}\""), names.join(" or "))
                })?,
        };
        let mut d = DesignInputs::for_mode(mode);
        if let Some(n) = self.damper {
            d.damper = n;
        }
        for (f, v) in &self.values.given {
            (f.set)(&mut d, *v);
        }
        if let Some(f) = &self.fluid {
            d.fluid = f.clone();
        }
        Ok(d)
    }
}

/// The core names its keys `design.KEY`; on the command line they are flags.
fn as_flag(e: SimError) -> SimError {
    match e {
        SimError::Invalid {
            key,
            value,
            allowed,
        } if key.starts_with("design.") => {
            let flag = match field(&key) {
                Some(f) => f.flag.map(|flag| format!("--{flag}")),
                // the inputs outside the table (damper, fluid) have flags of their names
                None => Some(format!("--{}", key.trim_start_matches("design."))),
            };
            let mut allowed = allowed;
            for (f, flag) in flagged() {
                allowed = allowed.replace(f.key, &format!("--{flag}"));
            }
            SimError::Invalid {
                key: flag.unwrap_or(key),
                value,
                allowed,
            }
        }
        other => other,
    }
}

/// Runs the designer. Returns `Ok(false)` when the targets are infeasible.
pub fn run(a: &DesignArgs) -> SimResult<bool> {
    let inputs = a.inputs().map_err(as_flag)?;
    let result = design(&inputs).map_err(as_flag)?;
    if a.json {
        println!("{}", to_json(&result));
    }
    match &result.outcome {
        Ok(d) => {
            if let Some(path) = &a.out {
                write_file(path, &d.table)?;
            }
            if a.json {
                return Ok(true);
            }
            let (f, s) = (inputs.force_unit(), inputs.speed_unit());
            let title = format!(
                "{} damper for at least {} {f} at {} A, at most {} {f} at 0 A, at {} {s}",
                match inputs.mode {
                    DesignMode::Valve => "valve-mode",
                    DesignMode::RotaryShear => "rotary shear-mode",
                },
                inputs.on_force,
                inputs.i_max,
                inputs.off_force,
                inputs.design_speed
            );
            let rows: Vec<_> = d
                .outputs
                .iter()
                .map(|o| (o.name.to_string(), short(o.value), o.unit.to_string()))
                .collect();
            print!("{}", format_table(&title, &rows));
            let checks: Vec<_> = d
                .checks
                .iter()
                .map(|c| {
                    let s = match c.status {
                        Status::Pass => "pass",
                        Status::Warn => "WARN",
                    };
                    (c.name.to_string(), s.to_string(), c.detail.clone())
                })
                .collect();
            print!("\n{}", format_table("checks", &checks));
            match &a.out {
                Some(p) => println!(
                    "\nwrote the [damper{}] table to {}",
                    inputs.damper,
                    p.display()
                ),
                None => print!("\n{}", d.table),
            }
            Ok(true)
        }
        Err(inf) => {
            if !a.json {
                eprintln!("infeasible: {}", inf.message());
            }
            Ok(false)
        }
    }
}

/// The result as JSON: inputs, feasibility, outputs, checks, curves and the table, or the
/// binding constraint.
pub fn to_json(r: &mrarm_core::analysis::design::DesignResult) -> String {
    let v = match &r.outcome {
        Ok(d) => serde_json::json!({
            "inputs": r.inputs,
            "feasible": true,
            "outputs": d.outputs,
            "checks": d.checks,
            "on_force": d.on_force,
            "off_force": d.off_force,
            "curves": d.curves,
            "table": d.table,
        }),
        Err(inf) => serde_json::json!({
            "inputs": r.inputs,
            "feasible": false,
            "binding": inf.binding,
            "excess": inf.excess,
            "needed": inf.needed,
            "allowed": inf.allowed,
            "unit": inf.unit,
            "exceeded": inf.exceeded.iter().map(|(c, e)| serde_json::json!({"constraint": c, "excess": e})).collect::<Vec<_>>(),
            "message": inf.message(),
        }),
    };
    serde_json::to_string_pretty(&v).unwrap_or_default()
}
