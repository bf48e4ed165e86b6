//! The scenario keys the page has controls for: each key's label, unit, slider range and help
//! text in one row, read by the sliders, the error messages, the URL parameters and the browser
//! test hook. Values are read and written by key through the scenario's own override path, so
//! the core's validation (its allowed ranges) decides what is accepted.
//!
//! The slider range is only the range the slider spans: a typed value outside it but inside the
//! valid range is accepted and the slider extends to it; a value outside the valid range is
//! refused with the core's range in the message.

use crate::sim::{Scenario, SimError};
use eframe::egui;

/// One control.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Param {
    /// Dotted scenario key.
    pub key: &'static str,
    /// Short symbol (used in messages: "c1 must satisfy 0 < c1 <= ...").
    pub short: &'static str,
    /// What the page calls it.
    pub name: &'static str,
    /// Unit shown on the page.
    pub unit: &'static str,
    /// Shown value = scenario value * `scale` (e.g. 1000 for mm).
    pub scale: f64,
    /// Slider range in shown units.
    pub ui_range: [f64; 2],
    /// Key whose value is the slider's upper end instead (e.g. the driver's largest current).
    pub ui_max_from: Option<&'static str>,
    /// Logarithmic slider.
    pub log: bool,
    /// Help text.
    pub doc: &'static str,
}

macro_rules! keys {
    ($($name:ident = $key:literal),* $(,)?) => { $(#[doc = concat!("`", $key, "`")] pub const $name: &str = $key;)* };
}
keys! {
    HEIGHT = "terrain.height", LENGTH = "terrain.length", SPEED = "chassis.speed",
    DURATION = "sim.duration", OUTPUT_RATE = "sim.output_rate", NAME = "name",
    C1 = "arm.c1", C2 = "arm.c2", B1 = "arm.b1", B2 = "arm.b2", M_B = "arm.m_b", M_C = "arm.m_c",
    PAYLOAD = "arm.payload", CURRENT1 = "control.current1", CURRENT2 = "control.current2",
    I_MAX = "control.i_max", SKYHOOK = "control.skyhook_gain", GROUNDHOOK = "control.groundhook_gain",
    ALPHA = "control.hybrid_alpha", KP = "control.feedback_kp", KD = "control.feedback_kd",
    PULSE_CURRENT = "control.pulse_current", PULSE_PERIOD = "control.pulse_period",
    PULSE_WIDTH = "control.pulse_width", QC_DAMPING = "quarter_car.damper.damping",
}

const fn p(
    key: &'static str,
    short: &'static str,
    name: &'static str,
    unit: &'static str,
    scale: f64,
    ui_range: [f64; 2],
    doc: &'static str,
) -> Param {
    Param {
        key,
        short,
        name,
        unit,
        scale,
        ui_range,
        ui_max_from: None,
        log: false,
        doc,
    }
}

/// Every control, in the order of the panel.
pub const PARAMS: &[Param] = &[
    p(
        HEIGHT,
        "h",
        "bump height h",
        "mm",
        1e3,
        [5.0, 65.0],
        "Height of the rectangular protrusion (it must stay below 0.95 of the road-wheel radius)",
    ),
    p(
        LENGTH,
        "L",
        "bump length L",
        "m",
        1.0,
        [0.02, 2.0],
        "Length of the protrusion along the road",
    ),
    p(
        SPEED,
        "v",
        "speed v",
        "m/s",
        1.0,
        [0.1, 3.0],
        "Forward speed of the robot",
    ),
    p(
        DURATION,
        "duration",
        "duration",
        "s",
        1.0,
        [1.0, 60.0],
        "Simulated time of one run",
    ),
    p(
        C1,
        "c1",
        "c1",
        "N m/rad",
        1.0,
        [500.0, 50_000.0],
        "Torsional stiffness of the rotary assembly at A (paper: c1)",
    ),
    p(
        C2,
        "c2",
        "c2",
        "N m/rad",
        1.0,
        [200.0, 20_000.0],
        "Torsional stiffness of the rotary assembly at B (paper: c2)",
    ),
    p(
        B1,
        "b1",
        "b1",
        "N m s/rad",
        1.0,
        [0.0, 100.0],
        "Viscous resistance of the assembly at A (paper: b1)",
    ),
    p(
        B2,
        "b2",
        "b2",
        "N m s/rad",
        1.0,
        [0.0, 100.0],
        "Viscous resistance of the assembly at B (paper: b2)",
    ),
    p(
        M_B,
        "m_B",
        "m_B",
        "kg",
        1.0,
        [0.5, 40.0],
        "Mass concentrated at hinge B, the elbow (paper: m_B)",
    ),
    p(
        M_C,
        "m_C",
        "m_C",
        "kg",
        1.0,
        [0.5, 40.0],
        "Mass of the gripper at C (paper: m_C)",
    ),
    p(
        PAYLOAD,
        "payload",
        "payload",
        "kg",
        1.0,
        [0.0, 20.0],
        "Load held by the gripper at C",
    ),
    Param {
        ui_max_from: Some(I_MAX),
        ..p(
            CURRENT1,
            "I1",
            "current I1",
            "A",
            1.0,
            [0.0, 2.0],
            "Coil current of damper 1 at A, the shoulder",
        )
    },
    Param {
        ui_max_from: Some(I_MAX),
        ..p(
            CURRENT2,
            "I2",
            "current I2",
            "A",
            1.0,
            [0.0, 2.0],
            "Coil current of damper 2 at B, the elbow",
        )
    },
    p(
        SKYHOOK,
        "skyhook gain",
        "skyhook gain",
        "N m s/rad",
        1.0,
        [0.0, 5000.0],
        "Skyhook damping [N m s/rad; N s/m for the two-mass oscillator]",
    ),
    p(
        GROUNDHOOK,
        "groundhook gain",
        "groundhook gain",
        "N m s/rad",
        1.0,
        [0.0, 5000.0],
        "Groundhook damping [N m s/rad; N s/m for the two-mass oscillator]",
    ),
    p(
        ALPHA,
        "share",
        "hybrid share",
        "-",
        1.0,
        [0.0, 1.0],
        "Skyhook share of the hybrid law",
    ),
    p(
        KP,
        "Kp",
        "Kp",
        "N/m",
        1.0,
        [0.0, 20_000.0],
        "Stiffness of the feedback on dC",
    ),
    p(
        KD,
        "Kd",
        "Kd",
        "N s/m",
        1.0,
        [0.0, 5000.0],
        "Damping of the feedback on dC'",
    ),
    Param {
        ui_max_from: Some(I_MAX),
        ..p(
            PULSE_CURRENT,
            "pulse current",
            "pulse current",
            "A",
            1.0,
            [0.0, 2.0],
            "Current during a pulse",
        )
    },
    p(
        PULSE_PERIOD,
        "period",
        "pulse period",
        "s",
        1.0,
        [0.01, 1.0],
        "Pulse period",
    ),
    Param {
        ui_max_from: Some(PULSE_PERIOD),
        ..p(
            PULSE_WIDTH,
            "width",
            "pulse width",
            "s",
            1.0,
            [0.0, 0.1],
            "Pulse width",
        )
    },
    p(
        QC_DAMPING,
        "c",
        "damping c",
        "N s/m",
        1.0,
        [0.0, 5000.0],
        "Damping coefficient of the two-mass oscillator's viscous damper",
    ),
];

/// The control of a key.
pub fn find(key: &str) -> Option<&'static Param> {
    PARAMS.iter().find(|p| p.key == key)
}

impl Param {
    /// The slider's label, e.g. `c1 [N m/rad]` (also its accessible name).
    pub fn label(&self) -> String {
        if self.unit == "-" {
            self.name.to_string()
        } else {
            format!("{} [{}]", self.name, self.unit)
        }
    }
}

/// What the page calls a key: its control's label, or the key itself for keys without one.
pub fn name_of(key: &str) -> String {
    match find(key) {
        Some(p) => p.label(),
        None => format!("the scenario setting `{key}` (no control on this page)"),
    }
}

/// The short symbol of a key (its last part when it has no control).
pub fn short_of(key: &str) -> String {
    match find(key) {
        Some(p) => p.short.to_string(),
        None => key.rsplit('.').next().unwrap_or(key).to_string(),
    }
}

/// A value as written in an error, in the control's unit.
pub fn show_value(key: &str, value: &str) -> String {
    match (find(key), value.trim().parse::<f64>()) {
        (Some(p), Ok(v)) if p.scale != 1.0 => format!("{} {}", fmt(v * p.scale), p.unit),
        (Some(p), Ok(v)) if p.unit != "-" => format!("{} {}", fmt(v), p.unit),
        _ => value.to_string(),
    }
}

fn fmt(v: f64) -> String {
    let s = format!("{v:.6}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// The scenario as a TOML tree, to read values by key.
pub struct Values(toml::Value);

impl Values {
    /// Reads all values of a scenario.
    pub fn of(s: &Scenario) -> Values {
        Values(toml::Value::try_from(s).unwrap_or(toml::Value::Table(Default::default())))
    }

    /// The number at `key`, if there is one.
    pub fn get(&self, key: &str) -> Option<f64> {
        let mut v = &self.0;
        for part in key.split('.') {
            v = v.get(part)?;
        }
        v.as_float().or_else(|| v.as_integer().map(|i| i as f64))
    }
}

/// The scenario with `key` set to `value` (scenario units), validated by the core.
pub fn set(s: &Scenario, key: &str, value: f64) -> Result<Scenario, SimError> {
    s.with_overrides(&[format!("{key}={value:?}")])
}

/// A slider for `p` showing `value` (scenario units; `None` when the key has no number). Dragging
/// is live; a typed value is taken on Enter or when the field loses focus. Returns the new value
/// when the user changed it. `rejected` is a value the core refused, shown in red instead.
pub fn slider(
    ui: &mut egui::Ui,
    p: &Param,
    label: &str,
    values: &Values,
    rejected: Option<f64>,
    rects: &mut Vec<(String, egui::Rect)>,
) -> Option<f64> {
    let accepted = values.get(p.key)?;
    let mut shown = rejected.unwrap_or(accepted) * p.scale;
    let before = shown;
    let hi = p
        .ui_max_from
        .and_then(|k| values.get(k))
        .map_or(p.ui_range[1], |v| v * p.scale);
    let (lo, hi) = (p.ui_range[0].min(shown), hi.max(shown));
    let mut text = egui::RichText::new(label);
    if rejected.is_some() {
        text = text.color(ui.visuals().error_fg_color);
    }
    let r = ui
        .add(
            egui::Slider::new(&mut shown, lo..=hi)
                .text(text)
                .logarithmic(p.log)
                .clamping(egui::SliderClamping::Never)
                .update_while_editing(false),
        )
        .on_hover_text(if rejected.is_some() {
            format!(
                "{}\nNot applied: the run uses {} {}",
                p.doc,
                accepted * p.scale,
                p.unit
            )
        } else {
            p.doc.to_string()
        });
    rects.push((p.key.to_string(), r.rect));
    (shown != before).then_some(shown / p.scale)
}
