//! The scenario keys the page has controls for. What a key is (unit, valid range, slider range
//! and step, doc) comes from the core's parameter registry ([`mrarm_core::scenario::registry`]); this file
//! adds only how the page presents it: its label, its short symbol in messages, and a display
//! scale (the bump height in mm). Values are read and written through the registry and checked
//! by the core's validation, so the core decides what is accepted.
//!
//! The slider range is only the range the slider spans: a typed value outside it but inside the
//! valid range is accepted and the slider extends to it; a value outside the valid range is
//! refused with the registry's range in the message.

use eframe::egui;
use mrarm_core::numerics::format::significant;
use mrarm_core::scenario::registry;
use mrarm_core::scenario::validate::validate;
use mrarm_core::{Scenario, SimError};

/// How the page presents one key.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PageKey {
    /// Dotted scenario key.
    pub key: &'static str,
    /// Short symbol (used in messages: "c1 must satisfy 0 < c1 <= ...").
    pub short: &'static str,
    /// What the page calls it.
    pub name: &'static str,
    /// Shown value = scenario value * `scale`, in `shown_unit` (the registry's unit when `None`).
    pub scale: f64,
    /// The unit shown when it differs from the registry's (with `scale`).
    pub shown_unit: Option<&'static str>,
    /// Key whose value is the slider's upper end instead (e.g. the driver's largest current).
    pub ui_max_from: Option<&'static str>,
}

// the keys are the registry's constants: each key's name is spelled once, in the registry
pub use mrarm_core::scenario::registry::key::{
    ARM_B1 as B1, ARM_B2 as B2, ARM_C1 as C1, ARM_C2 as C2, ARM_M_B as M_B, ARM_M_C as M_C,
    ARM_PAYLOAD as PAYLOAD, CHASSIS_SPEED as SPEED, CONTROL_CURRENT1 as CURRENT1,
    CONTROL_CURRENT2 as CURRENT2, CONTROL_FEEDBACK_KD as KD, CONTROL_FEEDBACK_KP as KP,
    CONTROL_GROUNDHOOK_GAIN as GROUNDHOOK, CONTROL_HYBRID_ALPHA as ALPHA, CONTROL_I_MAX as I_MAX,
    CONTROL_PULSE_CURRENT as PULSE_CURRENT, CONTROL_PULSE_PERIOD as PULSE_PERIOD,
    CONTROL_PULSE_WIDTH as PULSE_WIDTH, CONTROL_SKYHOOK_GAIN as SKYHOOK,
    QUARTER_CAR_DAMPER_DAMPING as QC_DAMPING, SIM_DURATION as DURATION,
    SIM_OUTPUT_RATE as OUTPUT_RATE, TERRAIN_HEIGHT as HEIGHT, TERRAIN_LENGTH as LENGTH,
};
/// `name`
pub const NAME: &str = "name";

const fn p(key: &'static str, short: &'static str, name: &'static str) -> PageKey {
    PageKey {
        key,
        short,
        name,
        scale: 1.0,
        shown_unit: None,
        ui_max_from: None,
    }
}

/// Every control, in the order of the panel.
pub const PARAMS: &[PageKey] = &[
    PageKey {
        scale: 1e3,
        shown_unit: Some("mm"),
        ..p(HEIGHT, "h", "bump height h")
    },
    p(LENGTH, "L", "bump length L"),
    p(SPEED, "v", "speed v"),
    p(DURATION, "duration", "duration"),
    p(C1, "c1", "c1"),
    p(C2, "c2", "c2"),
    p(B1, "b1", "b1"),
    p(B2, "b2", "b2"),
    p(M_B, "m_B", "m_B"),
    p(M_C, "m_C", "m_C"),
    p(PAYLOAD, "payload", "payload"),
    PageKey {
        ui_max_from: Some(I_MAX),
        ..p(CURRENT1, "I1", "current I1")
    },
    PageKey {
        ui_max_from: Some(I_MAX),
        ..p(CURRENT2, "I2", "current I2")
    },
    p(SKYHOOK, "skyhook gain", "skyhook gain"),
    p(GROUNDHOOK, "groundhook gain", "groundhook gain"),
    p(ALPHA, "share", "hybrid share"),
    p(KP, "Kp", "Kp"),
    p(KD, "Kd", "Kd"),
    PageKey {
        ui_max_from: Some(I_MAX),
        ..p(PULSE_CURRENT, "pulse current", "pulse current")
    },
    p(PULSE_PERIOD, "period", "pulse period"),
    PageKey {
        ui_max_from: Some(PULSE_PERIOD),
        ..p(PULSE_WIDTH, "width", "pulse width")
    },
    p(QC_DAMPING, "c", "damping c"),
];

/// The control of a key.
pub fn find(key: &str) -> Option<&'static PageKey> {
    PARAMS.iter().find(|p| p.key == key)
}

impl PageKey {
    /// The registry's entry of the key.
    pub fn entry(&self) -> Option<&'static registry::Param> {
        registry::find(self.key)
    }

    /// The unit the page shows.
    pub fn unit(&self) -> &'static str {
        self.shown_unit
            .or_else(|| self.entry().map(|e| e.info.unit))
            .unwrap_or("")
    }

    /// The slider's label, e.g. `c1 [N m/rad]` (also its accessible name).
    pub fn label(&self) -> String {
        match self.unit() {
            "" => self.name.to_string(),
            u => format!("{} [{u}]", self.name),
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

/// Significant digits of a value written in an error: all of a typed value's, none of the
/// rounding noise of the change of unit (0.3 mm, not 0.30000000000000004 mm).
const DIGITS: usize = 9;

/// A value as written in an error, in the control's unit.
pub fn show_value(key: &str, value: &str) -> String {
    let unit = find(key)
        .map(PageKey::unit)
        .or_else(|| registry::find(key).map(|e| e.info.unit));
    let scale = find(key).map_or(1.0, |p| p.scale);
    match (unit, value.trim().parse::<f64>()) {
        (Some(""), Ok(v)) => significant(v * scale, DIGITS),
        (Some(u), Ok(v)) => format!("{} {u}", significant(v * scale, DIGITS)),
        _ => value.to_string(),
    }
}

/// The number at `key` in `s` (through the registry), if there is one.
pub fn get(s: &Scenario, key: &str) -> Option<f64> {
    registry::find(key)?.get(s)
}

/// The scenario with the keys set (scenario units), validated by the core.
pub fn set(s: &Scenario, changes: &[(&str, f64)]) -> Result<Scenario, SimError> {
    let mut out = s.clone();
    for (key, v) in changes {
        let done = registry::find(key).is_some_and(|e| e.set(&mut out, *v));
        if !done {
            return Err(SimError::invalid(
                key,
                v,
                "a key with a number in this setup",
            ));
        }
    }
    validate(&out)?;
    Ok(out)
}

/// A slider for `p` showing its value in `s` (`None` when the key has no number). Range and step
/// come from the registry. Dragging is live; a typed value is taken on Enter or when the field
/// loses focus. Returns the new value (scenario units) when the user changed it. `rejected` is a
/// value the core refused, shown in red instead.
pub fn slider(
    ui: &mut egui::Ui,
    p: &PageKey,
    label: &str,
    s: &Scenario,
    rejected: Option<f64>,
    rects: &mut Vec<(String, egui::Rect)>,
) -> Option<f64> {
    let entry = p.entry()?;
    let accepted = entry.get(s)?;
    let range = entry.info.ui.unwrap_or(registry::Ui {
        lo: entry.info.min.value().unwrap_or(0.0).max(0.0),
        hi: 10.0 * accepted.abs().max(1.0),
        step: 0.0,
        log: false,
    });
    let mut shown = rejected.unwrap_or(accepted) * p.scale;
    let before = shown;
    let hi = p.ui_max_from.and_then(|k| get(s, k)).unwrap_or(range.hi) * p.scale;
    let (lo, hi) = ((range.lo * p.scale).min(shown), hi.max(shown));
    let mut text = egui::RichText::new(label);
    if rejected.is_some() {
        text = text.color(ui.visuals().error_fg_color);
    }
    let doc = entry.info.doc;
    let r = ui
        .add(
            egui::Slider::new(&mut shown, lo..=hi)
                .text(text)
                .logarithmic(range.log)
                .step_by(range.step * p.scale)
                .clamping(egui::SliderClamping::Never)
                .update_while_editing(false),
        )
        .on_hover_text(if rejected.is_some() {
            format!(
                "{doc} (allowed: {})\nNot applied: the run uses {}",
                entry.range_text(),
                show_value(p.key, &format!("{accepted}"))
            )
        } else {
            format!("{doc} (allowed: {})", entry.range_text())
        });
    rects.push((p.key.to_string(), r.rect));
    (shown != before).then_some(shown / p.scale)
}
