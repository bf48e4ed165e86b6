//! `mrarm design`: size an MR damper for force targets in a given space (docs/design.md).

use crate::files::write_file;
use crate::table::format_table;
use clap::Args;
use mrarm_core::analysis::design::report::short;
use mrarm_core::analysis::design::{design, DesignInputs, DesignMode, Status};
use mrarm_core::error::{SimError, SimResult};
use std::path::PathBuf;

/// Arguments of `mrarm design`. Every target has a default sized for the default arm.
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
    /// "valve" (linear damper, default) or "rotary-shear" (drum on the joint).
    #[arg(long, default_value = "valve")]
    pub mode: String,
    /// Which table to write: 1 ([damper1], joint A) or 2 ([damper2], joint B).
    #[arg(long, default_value_t = 1)]
    pub damper: u8,
    /// Speed at which the forces are given [m/s; rad/s for rotary] (default 0.1 m/s, 0.4 rad/s).
    #[arg(long)]
    pub speed: Option<f64>,
    /// Smallest force at full current at --speed [N; N m for rotary] (default 150 N, 8 N m).
    #[arg(long)]
    pub on_force: Option<f64>,
    /// Largest force at 0 A [N; N m for rotary] (default 20 N, 1 N m), at --off-speed.
    #[arg(long)]
    pub off_force: Option<f64>,
    /// Speed at which --off-force is given [m/s; rad/s for rotary] (default: --speed).
    #[arg(long)]
    pub off_speed: Option<f64>,
    /// Working stroke [m] (valve; default 0.03).
    #[arg(long)]
    pub stroke: Option<f64>,
    /// Largest outer diameter of the body [m] (default 0.04 valve, 0.12 rotary).
    #[arg(long)]
    pub outer_diameter: Option<f64>,
    /// Largest body length [m] (default 0.2 valve, 0.08 rotary).
    #[arg(long)]
    pub length: Option<f64>,
    /// MR fluid: MRF-132DG (default), MRF-122EG, MRF-140CG.
    #[arg(long)]
    pub fluid: Option<String>,
    /// Largest coil current [A] (default 2).
    #[arg(long)]
    pub i_max: Option<f64>,
    /// Supply voltage of the coil driver [V] (default 12).
    #[arg(long)]
    pub supply_voltage: Option<f64>,
    /// Design temperature [degC] (default 20).
    #[arg(long)]
    pub temperature: Option<f64>,
    /// Largest gap field at full current [A/m] (default 200e3, the paper's set-point).
    #[arg(long)]
    pub field_limit: Option<f64>,
    /// Largest flux density in the steel [T] (default 1.2).
    #[arg(long)]
    pub steel_flux_max: Option<f64>,
    /// Largest coil time constant L/R [s] (default 0.040, the paper's response time).
    #[arg(long)]
    pub response_max: Option<f64>,
    /// Seal friction [N; N m for rotary] (default 5 N, 0.1 N m).
    #[arg(long)]
    pub seal_friction: Option<f64>,
    /// Write the [damperN] table here (TOML; paste it into a scenario).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print the whole result as JSON instead of tables.
    #[arg(long)]
    pub json: bool,
}

impl DesignArgs {
    /// The designer's inputs: the mode's defaults with the given flags.
    pub fn inputs(&self) -> SimResult<DesignInputs> {
        let mode = match self.mode.as_str() {
            "valve" => DesignMode::Valve,
            "rotary-shear" | "rotary" => DesignMode::RotaryShear,
            other => {
                return Err(SimError::invalid(
                    "--mode",
                    format!("\"{other}\""),
                    "\"valve\" or \"rotary-shear\"",
                ))
            }
        };
        let mut d = DesignInputs::for_mode(mode);
        d.damper = self.damper;
        let set = |slot: &mut f64, v: Option<f64>| {
            if let Some(v) = v {
                *slot = v;
            }
        };
        set(&mut d.design_speed, self.speed);
        set(&mut d.on_force, self.on_force);
        set(&mut d.off_force, self.off_force);
        if self.off_speed.is_some() {
            d.off_speed = self.off_speed;
        }
        set(&mut d.stroke, self.stroke);
        set(&mut d.outer_diameter, self.outer_diameter);
        set(&mut d.length, self.length);
        set(&mut d.i_max, self.i_max);
        set(&mut d.supply_voltage, self.supply_voltage);
        set(&mut d.temperature, self.temperature);
        set(&mut d.field_limit, self.field_limit);
        set(&mut d.steel_flux_max, self.steel_flux_max);
        set(&mut d.response_max, self.response_max);
        set(&mut d.seal_friction, self.seal_friction);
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
            let name = key.trim_start_matches("design.");
            let flag = match name {
                "design_speed" => "speed".to_string(),
                other => other.replace('_', "-"),
            };
            SimError::Invalid {
                key: format!("--{flag}"),
                value,
                allowed: allowed.replace("design.", "--").replace('_', "-"),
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
