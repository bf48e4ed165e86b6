//! The parameter registry: every scenario key once, with its unit, default, bounds, one-line doc,
//! UI range and group (docs/contributing.md §10). Validation, `mrarm keys`, docs/scenario.md, the app's
//! sliders, URL parameters and the test hooks all read it.
//!
//! Keys of the scenario's own tables are listed in [`scenario_keys`]; the keys of a damper table
//! are listed once in [`damper_keys`] and expanded for each of [`DAMPER_TABLES`].

mod damper_keys;
mod docs;
pub mod scenario_keys;

pub use docs::markdown;
pub use scenario_keys::key;

use crate::damper::DamperModel;
use crate::error::{SimError, SimResult};
use crate::scenario::{DamperConfig, Scenario};
use std::sync::OnceLock;

/// The damper tables of a scenario, by key prefix.
pub const DAMPER_TABLES: [&str; 3] = ["damper1", "damper2", "quarter_car.damper"];

/// One bound of a key's valid range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Bound {
    /// No bound on this side.
    None,
    /// The value itself is excluded.
    Open(f64),
    /// The value itself is allowed.
    Closed(f64),
}

impl Bound {
    /// The bound's value, if any.
    pub fn value(self) -> Option<f64> {
        match self {
            Bound::None => None,
            Bound::Open(v) | Bound::Closed(v) => Some(v),
        }
    }
}

/// What kind of value a key takes.
#[derive(Clone, Copy, Debug)]
pub enum Kind {
    /// A real number.
    Number,
    /// A whole number.
    Integer,
    /// One of a set of names (the function lists them).
    Choice(fn() -> Vec<String>),
    /// Free text.
    Text,
    /// A file path, relative to the scenario file; empty or absent means none.
    Path,
    /// A list of numbers.
    List,
}

/// A key's default value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum DefaultValue {
    /// A number.
    Num(f64),
    /// A whole number.
    Int(u64),
    /// A name or text.
    Text(&'static str),
    /// A list of numbers.
    List(&'static [f64]),
    /// No value: the key is optional and absent by default.
    Absent,
}

/// The range a slider offers for a key (in the key's own unit), and its step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ui {
    /// Lower end of the slider.
    pub lo: f64,
    /// Upper end of the slider.
    pub hi: f64,
    /// Step of the slider and of typed values (0: continuous).
    pub step: f64,
    /// Logarithmic slider.
    pub log: bool,
}

/// Everything the registry knows of one key, apart from where its value lives.
#[derive(Clone, Copy, Debug)]
pub struct Info {
    /// Key (root tables: `"arm.c1"`) or key inside a damper table (`"gap"`).
    pub name: &'static str,
    /// Unit, SI (`""` for dimensionless and for names).
    pub unit: &'static str,
    /// Kind of value.
    pub kind: Kind,
    /// Default.
    pub default: DefaultValue,
    /// Lower bound.
    pub min: Bound,
    /// Upper bound.
    pub max: Bound,
    /// One-line meaning.
    pub doc: &'static str,
    /// Slider range, for keys the app offers as sliders.
    pub ui: Option<Ui>,
}

type GetRoot = fn(&Scenario) -> Option<f64>;
type SetRoot = fn(&mut Scenario, f64) -> bool;
type GetDamper = fn(&DamperConfig) -> Option<f64>;
type SetDamper = fn(&mut DamperConfig, f64) -> bool;

/// A key of the scenario's own tables.
pub(crate) struct RootEntry {
    info: Info,
    get: Option<GetRoot>,
    set: Option<SetRoot>,
}

/// A key of a damper table; `models` lists the models that have it (empty: every model).
pub(crate) struct DamperEntry {
    info: Info,
    models: &'static [DamperModel],
    get: Option<GetDamper>,
    set: Option<SetDamper>,
}

#[derive(Clone, Copy)]
enum Access {
    None,
    Root(GetRoot, Option<SetRoot>),
    Damper(usize, GetDamper, Option<SetDamper>),
}

/// One key of the registry.
#[derive(Clone)]
pub struct Param {
    /// The full key, as in `--set KEY=VALUE` and URL parameters (`"damper2.gap"`).
    pub key: String,
    /// The table it belongs to (`"arm"`, `"damper2"`, `""` for the top level).
    pub group: &'static str,
    /// Unit, default, bounds, doc and UI range.
    pub info: Info,
    /// The damper models that have this key (empty: not a model-specific damper key).
    pub models: &'static [DamperModel],
    access: Access,
}

impl Param {
    /// The key's numeric value in `s`; `None` for keys that are not numbers, are absent, or
    /// belong to a damper model that the table does not select.
    pub fn get(&self, s: &Scenario) -> Option<f64> {
        match self.access {
            Access::None => None,
            Access::Root(get, _) => get(s),
            Access::Damper(t, get, _) => get(damper_table(s, t)),
        }
    }

    /// Sets the key's numeric value in `s` (whole numbers are rounded); `false` when the key is
    /// not a number or its damper table has another model. Nothing is validated here.
    pub fn set(&self, s: &mut Scenario, v: f64) -> bool {
        match self.access {
            Access::Root(_, Some(set)) => set(s, v),
            Access::Damper(t, _, Some(set)) => set(damper_table_mut(s, t), v),
            _ => false,
        }
    }

    /// Whether the key holds a number that [`Param::get`] and [`Param::set`] reach.
    pub fn is_numeric(&self) -> bool {
        !matches!(self.access, Access::None)
    }

    /// Checks a value against the key's bounds; the error names the key, the value and the range.
    pub fn check(&self, v: f64) -> SimResult<()> {
        let ok_lo = match self.info.min {
            Bound::None => true,
            Bound::Open(lo) => v > lo,
            Bound::Closed(lo) => v >= lo,
        };
        let ok_hi = match self.info.max {
            Bound::None => true,
            Bound::Open(hi) => v < hi,
            Bound::Closed(hi) => v <= hi,
        };
        if v.is_finite() && ok_lo && ok_hi {
            return Ok(());
        }
        Err(SimError::invalid(&self.key, v, self.range_text()))
    }

    /// The valid range in words: `0 < value <= 0.5 m`.
    pub fn range_text(&self) -> String {
        let mut s = String::new();
        match self.info.min {
            Bound::None => {}
            Bound::Open(lo) => s += &format!("{lo} < "),
            Bound::Closed(lo) => s += &format!("{lo} <= "),
        }
        s += "value";
        match self.info.max {
            Bound::None => {}
            Bound::Open(hi) => s += &format!(" < {hi}"),
            Bound::Closed(hi) => s += &format!(" <= {hi}"),
        }
        if matches!((self.info.min, self.info.max), (Bound::None, Bound::None)) {
            s = "a finite number".into();
        }
        if !self.info.unit.is_empty() {
            s += &format!(" {}", self.info.unit);
        }
        s
    }

    /// The choices of an enumeration (empty for other kinds).
    pub fn choices(&self) -> Vec<String> {
        match self.info.kind {
            Kind::Choice(f) => f(),
            _ => Vec::new(),
        }
    }

    /// The key's entry as JSON: `key, group, unit, kind, default, min, max, min_open,
    /// max_open, choices, models, doc, ui`.
    pub fn to_json(&self) -> serde_json::Value {
        use serde_json::{json, Value};
        let bound = |b: Bound| b.value().map_or(Value::Null, |v| json!(v));
        let open = |b: Bound| matches!(b, Bound::Open(_));
        let default = match self.info.default {
            DefaultValue::Num(v) => json!(v),
            DefaultValue::Int(v) => json!(v),
            DefaultValue::Text(t) => json!(t),
            DefaultValue::List(l) => json!(l),
            DefaultValue::Absent => Value::Null,
        };
        let kind = match self.info.kind {
            Kind::Number => "number",
            Kind::Integer => "integer",
            Kind::Choice(_) => "choice",
            Kind::Text => "text",
            Kind::Path => "path",
            Kind::List => "list",
        };
        let models: Vec<String> = self
            .models
            .iter()
            .map(|m| crate::scenario::model_name(*m))
            .collect();
        json!({
            "key": self.key,
            "group": self.group,
            "unit": self.info.unit,
            "kind": kind,
            "default": default,
            "min": bound(self.info.min),
            "max": bound(self.info.max),
            "min_open": open(self.info.min),
            "max_open": open(self.info.max),
            "choices": self.choices(),
            "models": models,
            "doc": self.info.doc,
            "ui": self.info.ui.map(|u| json!({"lo": u.lo, "hi": u.hi, "step": u.step, "log": u.log})),
        })
    }
}

fn damper_table(s: &Scenario, t: usize) -> &DamperConfig {
    match t {
        0 => &s.damper1,
        1 => &s.damper2,
        _ => &s.quarter_car.damper,
    }
}

fn damper_table_mut(s: &mut Scenario, t: usize) -> &mut DamperConfig {
    match t {
        0 => &mut s.damper1,
        1 => &mut s.damper2,
        _ => &mut s.quarter_car.damper,
    }
}

/// The defaults that differ between damper tables: damper 2 is mounted at the elbow, the two-mass
/// oscillator's damper is a viscous one (docs/model.md §8 and §13).
fn table_default(table: usize, name: &str) -> Option<DefaultValue> {
    match (table, name) {
        (1, "mount_distance") => Some(DefaultValue::Num(0.15)),
        (1, "mount_angle_deg") => Some(DefaultValue::Num(60.0)),
        (1, "length") => Some(DefaultValue::Num(0.20)),
        (2, "model") => Some(DefaultValue::Text("viscous")),
        (2, "damping") => Some(DefaultValue::Num(600.0)),
        _ => None,
    }
}

fn build() -> Vec<Param> {
    let mut all = Vec::new();
    let mut damper_done = false;
    for e in scenario_keys::ENTRIES {
        let group = e.info.name.rsplit_once('.').map_or("", |(g, _)| g);
        // the damper tables come right after [arm], as in a scenario file
        if group.starts_with("control") && !damper_done {
            push_damper_tables(&mut all, &[0, 1]);
            damper_done = true;
        }
        all.push(Param {
            key: e.info.name.to_string(),
            group,
            info: e.info,
            models: &[],
            access: match e.get {
                Some(get) => Access::Root(get, e.set),
                None => Access::None,
            },
        });
    }
    push_damper_tables(&mut all, &[2]);
    all
}

fn push_damper_tables(all: &mut Vec<Param>, tables: &[usize]) {
    for &t in tables {
        let prefix = DAMPER_TABLES[t];
        for e in damper_keys::ENTRIES {
            let mut info = e.info;
            if let Some(d) = table_default(t, info.name) {
                info.default = d;
            }
            all.push(Param {
                key: format!("{prefix}.{}", info.name),
                group: prefix,
                info,
                models: e.models,
                access: match e.get {
                    Some(get) => Access::Damper(t, get, e.set),
                    None => Access::None,
                },
            });
        }
    }
}

/// Every key, in the order of a scenario file.
pub fn all() -> &'static [Param] {
    static ALL: OnceLock<Vec<Param>> = OnceLock::new();
    ALL.get_or_init(build)
}

/// The entry of `key`, if there is one.
pub fn find(key: &str) -> Option<&'static Param> {
    all().iter().find(|p| p.key == key)
}

/// Every key as a JSON array (`mrarm keys --json`).
pub fn to_json() -> serde_json::Value {
    serde_json::Value::Array(all().iter().map(Param::to_json).collect())
}

/// Checks every numeric key of `s` against its bounds (the cross-field rules are in
/// [`crate::scenario::validate`]).
pub fn check_bounds(s: &Scenario) -> SimResult<()> {
    for p in all() {
        if let Some(v) = p.get(s) {
            p.check(v)?;
        }
    }
    Ok(())
}

/// The names of every variant of a serde enumeration, as scenario files spell them.
pub fn names_of<T: serde::Serialize>(variants: &[T]) -> Vec<String> {
    variants
        .iter()
        .map(|v| match toml::Value::try_from(v) {
            Ok(toml::Value::String(s)) => s,
            _ => String::new(),
        })
        .collect()
}
