//! What the designer asks for: the targets, the space and the electrical limits, with their
//! defaults (sized for the default arm) and range checks.

use crate::damper::fluid::Fluid;
use crate::error::{SimError, SimResult};
use serde::{Deserialize, Serialize};

/// Which kind of damper to size.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq, Eq, Default)]
#[serde(rename_all = "kebab-case")]
pub enum DesignMode {
    /// Linear MR damper in valve mode (annular gap in the piston, paper eq. 17-19): a `bingham`
    /// damper table.
    #[default]
    Valve,
    /// Rotary shear-mode MR damper (drum) on the joint itself: a `rotary-shear` damper table.
    RotaryShear,
}

/// The designer's inputs. Forces are in N for `valve` and torques in N m for `rotary-shear`;
/// the design speed is the rod speed [m/s] or the joint rate [rad/s].
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct DesignInputs {
    /// `"valve"` (default) or `"rotary-shear"`.
    pub mode: DesignMode,
    /// Which damper table to write, 1 (joint A) or 2 (joint B); it also sets the
    /// mounting keys of a valve-mode damper to that damper's defaults.
    pub damper: u8,
    /// Speed at which the forces are specified [m/s or rad/s].
    pub design_speed: f64,
    /// Largest off-state (0 A) force at `off_speed` [N or N m].
    pub off_force: f64,
    /// Speed at which the off-state force is given [m/s or rad/s] (default: the design speed;
    /// range (0, 10]).
    pub off_speed: Option<f64>,
    /// Smallest force at full current at the design speed [N or N m].
    pub on_force: f64,
    /// Working stroke of a valve-mode damper [m] (default 0.03, range (0, 2]; unused for rotary).
    pub stroke: f64,
    /// Largest outer diameter of the damper body [m].
    pub outer_diameter: f64,
    /// Largest length of the body (poles, coil, stroke and end allowance) [m] (default 0.2 valve,
    /// 0.08 rotary; range (0, 5]).
    pub length: f64,
    /// MR fluid by name.
    pub fluid: String,
    /// Largest coil current [A].
    pub i_max: f64,
    /// Supply voltage of the coil driver [V].
    pub supply_voltage: f64,
    /// Design (ambient) temperature [degC]; the fluid's viscosity
    /// and the copper's resistivity are taken at it.
    pub temperature: f64,
    /// Largest gap field at full current [A/m] (default 200e3, the paper's set-point near the
    /// fluid's saturation; range [10e3, 1e6]).
    pub field_limit: f64,
    /// Largest flux density allowed in the steel [T] (default 1.2, below the knee of low-carbon
    /// steel near 1.5 T, so that the steel takes a moderate share of the ampere-turns; range
    /// [0.2, 2.0]).
    pub steel_flux_max: f64,
    /// Largest coil time constant L/R [s].
    pub response_max: f64,
    /// Smallest gap [m].
    pub gap_min: f64,
    /// Largest gap [m].
    pub gap_max: f64,
    /// Rod radius as a share of the piston radius [-].
    pub rod_ratio: f64,
    /// Seal friction [N or N m].
    pub seal_friction: f64,
    /// Copper share of the coil's winding window [-].
    pub fill_factor: f64,
    /// Largest current density in the copper [A/m^2] (default 6e6, continuous duty of a small
    /// potted coil; range (0, 5e7]).
    pub current_density_max: f64,
    /// Length taken by end caps, seals and bearings [m].
    pub end_length: f64,
}

impl Default for DesignInputs {
    fn default() -> Self {
        DesignInputs::for_mode(DesignMode::Valve)
    }
}

impl DesignInputs {
    /// The defaults of a mode, sized for the default arm: the default scenario's damper at A
    /// moves at about 0.1 m/s after the bump (a lever of 0.24 m/rad, so about 0.4 rad/s at the
    /// joint), and 150 N at full current is somewhat more than its default damper gives. The
    /// rotary default, 8 N m, is about what the default damper at B gives at 1 A on its 0.13 m
    /// lever (a single-coil drum of 120 mm cannot give the 36 N m of 150 N on joint A's lever
    /// within the 40 ms time constant).
    pub fn for_mode(mode: DesignMode) -> DesignInputs {
        let valve = mode == DesignMode::Valve;
        DesignInputs {
            mode,
            damper: 1,
            design_speed: if valve { 0.1 } else { 0.4 },
            off_force: if valve { 20.0 } else { 1.0 },
            off_speed: None,
            on_force: if valve { 150.0 } else { 8.0 },
            stroke: 0.03,
            outer_diameter: if valve { 0.04 } else { 0.12 },
            length: if valve { 0.2 } else { 0.08 },
            fluid: "MRF-132DG".into(),
            i_max: 2.0,
            supply_voltage: 12.0,
            temperature: 20.0,
            field_limit: 200e3,
            steel_flux_max: 1.2,
            response_max: 0.040,
            gap_min: 0.5e-3,
            gap_max: 2e-3,
            rod_ratio: 0.4,
            seal_friction: if valve { 5.0 } else { 0.1 },
            fill_factor: 0.6,
            current_density_max: 6e6,
            end_length: if valve { 0.03 } else { 0.02 },
        }
    }

    /// Unit of the forces: N or N m.
    pub fn force_unit(&self) -> &'static str {
        match self.mode {
            DesignMode::Valve => "N",
            DesignMode::RotaryShear => "N m",
        }
    }

    /// Unit of the design speed: m/s or rad/s.
    pub fn speed_unit(&self) -> &'static str {
        match self.mode {
            DesignMode::Valve => "m/s",
            DesignMode::RotaryShear => "rad/s",
        }
    }

    /// Checks every input; the error names the key (`design.KEY`), the value and what is allowed.
    pub fn validate(&self) -> SimResult<()> {
        let f = self.force_unit();
        if !(1..=2).contains(&self.damper) {
            return Err(SimError::invalid("design.damper", self.damper, "1 or 2"));
        }
        range(
            "design.design_speed",
            self.design_speed,
            0.0,
            10.0,
            true,
            self.speed_unit(),
        )?;
        range("design.off_force", self.off_force, 0.0, 1e6, true, f)?;
        if let Some(v) = self.off_speed {
            range("design.off_speed", v, 0.0, 10.0, true, self.speed_unit())?;
        }
        range("design.on_force", self.on_force, 0.0, 1e6, true, f)?;
        if self.on_force <= self.off_force && self.off_speed.is_none() {
            return Err(SimError::invalid(
                "design.on_force",
                self.on_force,
                format!("above design.off_force = {} {f}", self.off_force),
            ));
        }
        range("design.stroke", self.stroke, 0.0, 2.0, true, "m")?;
        range(
            "design.outer_diameter",
            self.outer_diameter,
            0.0,
            2.0,
            true,
            "m",
        )?;
        range("design.length", self.length, 0.0, 5.0, true, "m")?;
        if Fluid::by_name(&self.fluid).is_none() {
            return Err(SimError::invalid(
                "design.fluid",
                format!("\"{}\"", self.fluid),
                format!("one of {}", Fluid::names().join(", ")),
            ));
        }
        range("design.i_max", self.i_max, 0.0, 100.0, true, "A")?;
        range(
            "design.supply_voltage",
            self.supply_voltage,
            0.0,
            1000.0,
            true,
            "V",
        )?;
        range(
            "design.temperature",
            self.temperature,
            -40.0,
            150.0,
            false,
            "degC",
        )?;
        range(
            "design.field_limit",
            self.field_limit,
            10e3,
            1e6,
            false,
            "A/m",
        )?;
        range(
            "design.steel_flux_max",
            self.steel_flux_max,
            0.2,
            2.0,
            false,
            "T",
        )?;
        range(
            "design.response_max",
            self.response_max,
            0.0,
            0.040,
            true,
            "s",
        )?;
        range("design.gap_min", self.gap_min, 0.05e-3, 0.01, false, "m")?;
        range("design.gap_max", self.gap_max, 0.05e-3, 0.01, false, "m")?;
        if self.gap_max <= self.gap_min {
            return Err(SimError::invalid(
                "design.gap_max",
                self.gap_max,
                format!("above design.gap_min = {} m", self.gap_min),
            ));
        }
        range("design.rod_ratio", self.rod_ratio, 0.0, 0.8, false, "")?;
        range(
            "design.seal_friction",
            self.seal_friction,
            0.0,
            1e4,
            false,
            f,
        )?;
        if self.seal_friction >= self.off_force {
            return Err(SimError::invalid(
                "design.seal_friction",
                self.seal_friction,
                format!(
                    "below design.off_force = {} {f} (the off-state force includes the friction)",
                    self.off_force
                ),
            ));
        }
        range("design.fill_factor", self.fill_factor, 0.0, 0.9, true, "")?;
        range(
            "design.current_density_max",
            self.current_density_max,
            0.0,
            5e7,
            true,
            "A/m^2",
        )?;
        range("design.end_length", self.end_length, 0.0, 1.0, false, "m")?;
        Ok(())
    }
}

/// `lo < v <= hi` (`lo_open`) or `lo <= v <= hi`, finite.
fn range(key: &str, v: f64, lo: f64, hi: f64, lo_open: bool, unit: &str) -> SimResult<()> {
    let ok = v.is_finite() && (if lo_open { v > lo } else { v >= lo }) && v <= hi;
    if ok {
        return Ok(());
    }
    let op = if lo_open { "<" } else { "<=" };
    let unit = if unit.is_empty() {
        String::new()
    } else {
        format!(" {unit}")
    };
    Err(SimError::invalid(
        key,
        v,
        format!("{lo} {op} value <= {hi}{unit}"),
    ))
}
