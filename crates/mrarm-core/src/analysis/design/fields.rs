//! The designer's numeric inputs, each once (docs/contributing.md §10): its key, the label users
//! see, its unit, the unit and scale the app shows it in, its valid range, its meaning, its
//! command-line flag and where its value lives in [`DesignInputs`]. [`DesignInputs::validate`]
//! checks these ranges, the app's designer view builds its inputs from this table and
//! `mrarm design` its flags and their help. The defaults are [`DesignInputs::for_mode`]'s.

use super::inputs::{DesignInputs, DesignMode};
use crate::error::{SimError, SimResult};
use crate::scenario::registry::Bound;

/// The unit of a field: fixed, or that of the mode's forces or speeds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Unit {
    /// The same in both modes (`""` for a ratio).
    Fixed(&'static str),
    /// N (valve) or N m (rotary shear).
    Force,
    /// m/s (valve) or rad/s (rotary shear).
    Speed,
}

impl Unit {
    /// The unit in a mode.
    pub fn of(self, mode: DesignMode) -> &'static str {
        match self {
            Unit::Fixed(u) => u,
            Unit::Force => mode.force_unit(),
            Unit::Speed => mode.speed_unit(),
        }
    }
}

/// The unit the app shows a field in, where it is not the field's own unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shown {
    /// The unit shown (`"mm"`).
    pub unit: &'static str,
    /// Shown value = value in the field's unit times this (1e3 for mm and ms, 1e-3 for kA/m).
    pub scale: f64,
}

/// What a field is for (the app's sections).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Group {
    /// What the damper must do.
    Target,
    /// The space and the electrical limits.
    Limit,
    /// The rest: the gap range, the rod and the coil window, whose defaults suit most designs.
    Detail,
}

/// One numeric input of the designer.
#[derive(Clone, Copy, Debug)]
pub struct Field {
    /// The key, as the errors name it: `"design.on_force"` (`design.` and the field's name in
    /// [`DesignInputs`] and in its TOML and JSON).
    pub key: &'static str,
    /// What users see it called, without the unit: `"force at full current, at least"`.
    pub label: &'static str,
    /// Its unit (SI; the value is held and taken in it).
    pub unit: Unit,
    /// The unit and scale the app shows it in, where different.
    pub shown: Option<Shown>,
    /// Lower bound of the valid range.
    pub min: Bound,
    /// Upper bound of the valid range.
    pub max: Bound,
    /// One-line meaning.
    pub doc: &'static str,
    /// The flag of `mrarm design` that sets it, without the dashes (`"on-force"`), if any.
    pub flag: Option<&'static str>,
    /// What it is for.
    pub group: Group,
    /// Only a valve-mode damper uses it.
    pub valve_only: bool,
    /// Reads the value (`None`: an optional field that is not given).
    pub get: fn(&DesignInputs) -> Option<f64>,
    /// Writes the value.
    pub set: fn(&mut DesignInputs, f64),
}

impl Field {
    /// The field's name in [`DesignInputs`]: the key without `design.`.
    pub fn name(&self) -> &'static str {
        self.key.trim_start_matches("design.")
    }

    /// The unit shown by the app in a mode.
    pub fn shown_unit(&self, mode: DesignMode) -> &'static str {
        self.shown.map_or_else(|| self.unit.of(mode), |s| s.unit)
    }

    /// Shown value = value times this.
    pub fn scale(&self) -> f64 {
        self.shown.map_or(1.0, |s| s.scale)
    }

    /// Whether a value lies in the valid range (and is finite).
    pub fn allows(&self, v: f64) -> bool {
        let lo = match self.min {
            Bound::None => true,
            Bound::Open(lo) => v > lo,
            Bound::Closed(lo) => v >= lo,
        };
        let hi = match self.max {
            Bound::None => true,
            Bound::Open(hi) => v < hi,
            Bound::Closed(hi) => v <= hi,
        };
        v.is_finite() && lo && hi
    }

    /// The valid range in words, in the mode's unit: `0 < value <= 10 m/s`.
    pub fn range_text(&self, mode: DesignMode) -> String {
        let mut s = String::new();
        match self.min {
            Bound::None => {}
            Bound::Open(lo) => s += &format!("{lo} < "),
            Bound::Closed(lo) => s += &format!("{lo} <= "),
        }
        s += "value";
        match self.max {
            Bound::None => {}
            Bound::Open(hi) => s += &format!(" < {hi}"),
            Bound::Closed(hi) => s += &format!(" <= {hi}"),
        }
        let unit = self.unit.of(mode);
        if !unit.is_empty() {
            s += &format!(" {unit}");
        }
        s
    }

    /// Checks a value; the error names the key, the value and the range.
    pub fn check(&self, v: f64, mode: DesignMode) -> SimResult<()> {
        if self.allows(v) {
            Ok(())
        } else {
            Err(SimError::invalid(self.key, v, self.range_text(mode)))
        }
    }
}

/// The field of a key (`"design.on_force"`).
pub fn field(key: &str) -> Option<&'static Field> {
    FIELDS.iter().find(|f| f.key == key)
}

/// The fields of a group, in the table's order.
pub fn group(g: Group) -> impl Iterator<Item = &'static Field> {
    FIELDS.iter().filter(move |f| f.group == g)
}

const MM: Option<Shown> = Some(Shown {
    unit: "mm",
    scale: 1e3,
});

macro_rules! field {
    ($name:ident, $label:literal, $unit:expr, $shown:expr, $min:expr, $max:expr, $flag:expr,
     $group:ident, $valve:expr, $doc:literal) => {
        Field {
            key: concat!("design.", stringify!($name)),
            label: $label,
            unit: $unit,
            shown: $shown,
            min: $min,
            max: $max,
            doc: $doc,
            flag: $flag,
            group: Group::$group,
            valve_only: $valve,
            get: |i| Some(i.$name),
            set: |i, v| i.$name = v,
        }
    };
}

use Bound::{Closed, Open};
use Unit::{Fixed, Force, Speed};

/// Every numeric input of the designer, in the order the app and `mrarm design --help` show them
/// and [`DesignInputs::validate`] checks them.
pub const FIELDS: &[Field] = &[
    field!(
        design_speed,
        "design speed",
        Speed,
        None,
        Open(0.0),
        Closed(10.0),
        Some("speed"),
        Target,
        false,
        "Rod speed (valve) or joint rate (rotary) at which the forces are given"
    ),
    field!(
        on_force,
        "force at full current, at least",
        Force,
        None,
        Open(0.0),
        Closed(1e6),
        Some("on-force"),
        Target,
        false,
        "Smallest force (or torque) at the current limit and the design speed"
    ),
    field!(
        off_force,
        "force at 0 A, at most",
        Force,
        None,
        Open(0.0),
        Closed(1e6),
        Some("off-force"),
        Target,
        false,
        "Largest off-state force (or torque) at the off-state speed, seal friction included"
    ),
    Field {
        key: "design.off_speed",
        label: "off-state speed",
        unit: Speed,
        shown: None,
        min: Open(0.0),
        max: Closed(10.0),
        doc: "Speed at which the off-state force is given, if not at the design speed",
        flag: Some("off-speed"),
        group: Group::Target,
        valve_only: false,
        get: |i| i.off_speed,
        set: |i, v| i.off_speed = Some(v),
    },
    field!(
        stroke,
        "stroke",
        Fixed("m"),
        MM,
        Open(0.0),
        Closed(2.0),
        Some("stroke"),
        Target,
        true,
        "Working stroke of the linear damper"
    ),
    field!(
        outer_diameter,
        "outer diameter, at most",
        Fixed("m"),
        MM,
        Open(0.0),
        Closed(2.0),
        Some("outer-diameter"),
        Limit,
        false,
        "Largest outer diameter of the damper body"
    ),
    field!(
        length,
        "body length, at most",
        Fixed("m"),
        MM,
        Open(0.0),
        Closed(5.0),
        Some("length"),
        Limit,
        false,
        "Largest length of the body: poles, coil, stroke and end caps"
    ),
    field!(
        i_max,
        "current limit",
        Fixed("A"),
        None,
        Open(0.0),
        Closed(100.0),
        Some("i-max"),
        Limit,
        false,
        "Largest coil current"
    ),
    field!(
        supply_voltage,
        "supply voltage",
        Fixed("V"),
        None,
        Open(0.0),
        Closed(1000.0),
        Some("supply-voltage"),
        Limit,
        false,
        "Supply voltage of the coil driver: it must drive the current limit"
    ),
    field!(
        temperature,
        "design temperature",
        Fixed("degC"),
        Some(Shown {
            unit: "°C",
            scale: 1.0
        }),
        Closed(-40.0),
        Closed(150.0),
        Some("temperature"),
        Limit,
        false,
        "Ambient temperature: the fluid's viscosity and the copper's resistance are taken at it"
    ),
    field!(
        field_limit,
        "gap field, at most",
        Fixed("A/m"),
        Some(Shown {
            unit: "kA/m",
            scale: 1e-3
        }),
        Closed(10e3),
        Closed(1e6),
        Some("field-limit"),
        Limit,
        false,
        "Largest gap field at full current; the default is the paper's set-point near the fluid's saturation"
    ),
    field!(
        steel_flux_max,
        "steel flux density, at most",
        Fixed("T"),
        None,
        Closed(0.2),
        Closed(2.0),
        Some("steel-flux-max"),
        Limit,
        false,
        "Largest flux density in the steel of the magnetic circuit"
    ),
    field!(
        response_max,
        "coil time constant, at most",
        Fixed("s"),
        Some(Shown {
            unit: "ms",
            scale: 1e3
        }),
        Open(0.0),
        Closed(0.040),
        Some("response-max"),
        Limit,
        false,
        "Largest time constant L/R of the coil, at most the paper's response time"
    ),
    field!(
        seal_friction,
        "seal friction",
        Force,
        None,
        Closed(0.0),
        Closed(1e4),
        Some("seal-friction"),
        Limit,
        false,
        "Friction of the seals (or bearings), part of the off-state force"
    ),
    field!(
        gap_min,
        "smallest gap",
        Fixed("m"),
        MM,
        Closed(0.05e-3),
        Closed(0.01),
        None,
        Detail,
        false,
        "Smallest gap the designer may choose"
    ),
    field!(
        gap_max,
        "largest gap",
        Fixed("m"),
        MM,
        Closed(0.05e-3),
        Closed(0.01),
        None,
        Detail,
        false,
        "Largest gap the designer may choose"
    ),
    field!(
        rod_ratio,
        "rod radius / piston radius",
        Fixed(""),
        None,
        Closed(0.0),
        Closed(0.8),
        None,
        Detail,
        true,
        "Rod radius as a share of the piston radius"
    ),
    field!(
        fill_factor,
        "copper fill factor",
        Fixed(""),
        None,
        Open(0.0),
        Closed(0.9),
        None,
        Detail,
        false,
        "Copper share of the coil's winding window"
    ),
    field!(
        current_density_max,
        "current density, at most",
        Fixed("A/m^2"),
        Some(Shown {
            unit: "A/mm²",
            scale: 1e-6
        }),
        Open(0.0),
        Closed(5e7),
        None,
        Detail,
        false,
        "Largest current density in the copper (continuous duty)"
    ),
    field!(
        end_length,
        "end caps and seals",
        Fixed("m"),
        MM,
        Closed(0.0),
        Closed(1.0),
        None,
        Detail,
        false,
        "Length taken by end caps, seals and bearings"
    ),
];

#[cfg(test)]
mod tests {
    use super::*;

    /// A value inside the field's range other than `old`.
    fn inside(f: &Field, old: Option<f64>) -> f64 {
        let lo = f.min.value().expect("a lower bound");
        let hi = f.max.value().expect("an upper bound");
        let v = lo + 0.37 * (hi - lo);
        let v = if Some(v) == old {
            lo + 0.61 * (hi - lo)
        } else {
            v
        };
        assert!(f.allows(v), "{}: {v}", f.key);
        v
    }

    #[test]
    fn every_field_round_trips_through_get_and_set_and_touches_no_other() {
        for mode in DesignMode::ALL {
            for f in FIELDS {
                let before = DesignInputs::for_mode(mode);
                let v = inside(f, (f.get)(&before));
                let mut after = before.clone();
                (f.set)(&mut after, v);
                assert_eq!((f.get)(&after), Some(v), "{}", f.key);
                for g in FIELDS.iter().filter(|g| g.key != f.key) {
                    assert_eq!(
                        (g.get)(&after),
                        (g.get)(&before),
                        "{} moved {}",
                        f.key,
                        g.key
                    );
                }
                assert_ne!(after, before, "{}", f.key);
            }
        }
    }

    #[test]
    fn every_default_lies_in_its_range() {
        for mode in DesignMode::ALL {
            let d = DesignInputs::for_mode(mode);
            d.validate().expect("the defaults are valid");
            for f in FIELDS {
                match (f.get)(&d) {
                    Some(v) => assert!(f.check(v, mode).is_ok(), "{} = {v}", f.key),
                    // an optional field left out stands for the design speed
                    None => {
                        assert_eq!(f.key, "design.off_speed");
                        assert!(f.allows(d.design_speed));
                    }
                }
            }
        }
    }

    #[test]
    fn the_table_lists_every_numeric_input_once_under_its_own_name() {
        let i = DesignInputs {
            off_speed: Some(0.2),
            ..DesignInputs::default()
        };
        let json = serde_json::to_value(&i).expect("serialises");
        let numbers: Vec<&String> = json
            .as_object()
            .expect("an object")
            .iter()
            .filter(|(k, v)| v.is_f64() && *k != "damper")
            .map(|(k, _)| k)
            .collect();
        assert_eq!(numbers.len(), FIELDS.len());
        for k in numbers {
            let f = field(&format!("design.{k}")).unwrap_or_else(|| panic!("{k} is listed"));
            assert_eq!(f.name(), k);
        }
        let mut keys: Vec<_> = FIELDS.iter().map(|f| f.key).collect();
        keys.sort_unstable();
        keys.dedup();
        assert_eq!(keys.len(), FIELDS.len());
    }

    #[test]
    fn a_value_out_of_range_is_refused_in_the_modes_unit() {
        let f = field("design.design_speed").expect("listed");
        let e = f.check(0.0, DesignMode::RotaryShear).unwrap_err();
        assert_eq!(
            e.to_string(),
            SimError::invalid("design.design_speed", 0.0, "0 < value <= 10 rad/s").to_string()
        );
        let f = field("design.rod_ratio").expect("listed");
        assert_eq!(f.range_text(DesignMode::Valve), "0 <= value <= 0.8");
        assert!(!f.allows(f64::NAN));
    }
}
