//! What the designer asks for: the targets, the space and the electrical limits, with their
//! defaults (sized for the default arm) and range checks. Every numeric input's key, label, unit,
//! range and meaning is an entry of [`FIELDS`]; this file holds the values.

use super::fields::FIELDS;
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

impl DesignMode {
    /// Both modes.
    pub const ALL: [DesignMode; 2] = [DesignMode::Valve, DesignMode::RotaryShear];

    /// The mode's name, as in TOML and JSON and on the command line: `valve`, `rotary-shear`.
    pub fn name(self) -> &'static str {
        match self {
            DesignMode::Valve => "valve",
            DesignMode::RotaryShear => "rotary-shear",
        }
    }

    /// Unit of the forces: N or N m.
    pub fn force_unit(self) -> &'static str {
        match self {
            DesignMode::Valve => "N",
            DesignMode::RotaryShear => "N m",
        }
    }

    /// Unit of the design speed: m/s or rad/s.
    pub fn speed_unit(self) -> &'static str {
        match self {
            DesignMode::Valve => "m/s",
            DesignMode::RotaryShear => "rad/s",
        }
    }
}

/// The designer's inputs. Forces are in N for `valve` and torques in N m for `rotary-shear`;
/// the design speed is the rod speed [m/s] or the joint rate [rad/s]. The numeric fields are
/// described (label, unit, range, meaning) by their entries `design.NAME` in [`FIELDS`].
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct DesignInputs {
    /// Which kind of damper to size.
    pub mode: DesignMode,
    /// Which damper table to write, 1 (joint A) or 2 (joint B); it also sets the
    /// mounting keys of a valve-mode damper to that damper's defaults.
    pub damper: u8,
    /// `design.design_speed` in [`FIELDS`].
    pub design_speed: f64,
    /// `design.off_force` in [`FIELDS`].
    pub off_force: f64,
    /// `design.off_speed` in [`FIELDS`]; `None`: the design speed.
    pub off_speed: Option<f64>,
    /// `design.on_force` in [`FIELDS`].
    pub on_force: f64,
    /// `design.stroke` in [`FIELDS`].
    pub stroke: f64,
    /// `design.outer_diameter` in [`FIELDS`].
    pub outer_diameter: f64,
    /// `design.length` in [`FIELDS`].
    pub length: f64,
    /// MR fluid by name (one of [`Fluid::names`]).
    pub fluid: String,
    /// `design.i_max` in [`FIELDS`].
    pub i_max: f64,
    /// `design.supply_voltage` in [`FIELDS`].
    pub supply_voltage: f64,
    /// `design.temperature` in [`FIELDS`].
    pub temperature: f64,
    /// `design.field_limit` in [`FIELDS`].
    pub field_limit: f64,
    /// `design.steel_flux_max` in [`FIELDS`].
    pub steel_flux_max: f64,
    /// `design.response_max` in [`FIELDS`].
    pub response_max: f64,
    /// `design.gap_min` in [`FIELDS`].
    pub gap_min: f64,
    /// `design.gap_max` in [`FIELDS`].
    pub gap_max: f64,
    /// `design.rod_ratio` in [`FIELDS`].
    pub rod_ratio: f64,
    /// `design.seal_friction` in [`FIELDS`].
    pub seal_friction: f64,
    /// `design.fill_factor` in [`FIELDS`].
    pub fill_factor: f64,
    /// `design.current_density_max` in [`FIELDS`].
    pub current_density_max: f64,
    /// `design.end_length` in [`FIELDS`].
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
            // below the knee of low-carbon steel near 1.5 T, so that the steel takes a moderate
            // share of the ampere-turns
            steel_flux_max: 1.2,
            response_max: 0.040,
            gap_min: 0.5e-3,
            gap_max: 2e-3,
            rod_ratio: 0.4,
            seal_friction: if valve { 5.0 } else { 0.1 },
            fill_factor: 0.6,
            // continuous duty of a small potted coil
            current_density_max: 6e6,
            end_length: if valve { 0.03 } else { 0.02 },
        }
    }

    /// Unit of the forces: N or N m.
    pub fn force_unit(&self) -> &'static str {
        self.mode.force_unit()
    }

    /// Unit of the design speed: m/s or rad/s.
    pub fn speed_unit(&self) -> &'static str {
        self.mode.speed_unit()
    }

    /// Checks every input: the damper, each field of [`FIELDS`] against its range (in the
    /// table's order), the fluid, then the relations between fields. The error names the key
    /// (`design.KEY`), the value and what is allowed.
    pub fn validate(&self) -> SimResult<()> {
        if !(1..=2).contains(&self.damper) {
            return Err(SimError::invalid("design.damper", self.damper, "1 or 2"));
        }
        for f in FIELDS {
            if let Some(v) = (f.get)(self) {
                f.check(v, self.mode)?;
            }
        }
        if Fluid::by_name(&self.fluid).is_none() {
            return Err(SimError::invalid(
                "design.fluid",
                format!("\"{}\"", self.fluid),
                format!("one of {}", Fluid::names().join(", ")),
            ));
        }
        let f = self.force_unit();
        if self.on_force <= self.off_force && self.off_speed.is_none() {
            return Err(SimError::invalid(
                "design.on_force",
                self.on_force,
                format!("above design.off_force = {} {f}", self.off_force),
            ));
        }
        if self.gap_max <= self.gap_min {
            return Err(SimError::invalid(
                "design.gap_max",
                self.gap_max,
                format!("above design.gap_min = {} m", self.gap_min),
            ));
        }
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
        Ok(())
    }
}
