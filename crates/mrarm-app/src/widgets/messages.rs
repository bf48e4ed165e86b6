//! Messages for the user in the page's own words: rejected values with what is allowed, skipped
//! URL keys, files that could not be used, and offers (a shorter recording: set the duration to
//! its length?). Shown in a wrapped panel above the scene; each one can be dismissed.

use crate::widgets::{palette, param_keys};
use eframe::egui;
use mrarm_core::scenario::registry::key;
use mrarm_core::{Scenario, SimError};

/// How a message is shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Something was refused or went wrong.
    Error,
    /// Information (e.g. a URL parameter applied with a remark).
    Note,
}

/// Something the user can accept with one click.
#[derive(Clone, Debug, PartialEq)]
pub enum Offer {
    /// Load a measured-motion file with the duration shortened to the recording's length.
    LoadWithDuration {
        /// The button's text.
        button: String,
        /// The scenario with the shorter duration.
        scenario: Box<Scenario>,
        /// The data files it needs.
        data: Vec<(String, String)>,
    },
}

/// One message.
#[derive(Clone, Debug, PartialEq)]
pub struct Message {
    /// Error or note.
    pub kind: Kind,
    /// What the page says.
    pub text: String,
    /// The scenario key it is about, if any (a new value for that key replaces the message).
    pub key: Option<String>,
    /// An offer to act on.
    pub offer: Option<Offer>,
}

/// The messages on screen.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Messages {
    /// Oldest first.
    pub list: Vec<Message>,
}

impl Messages {
    /// Adds an error in the page's words; `outcome` says what happened as a result.
    pub fn error(&mut self, e: &SimError, outcome: &str) {
        let key = error_key(e);
        self.forget(key.as_deref());
        self.list.push(Message {
            kind: Kind::Error,
            text: format!("{} ({outcome}).", describe(e)),
            key,
            offer: None,
        });
    }

    /// Adds an error caused by setting `key` (a later accepted value for `key` removes it).
    pub fn error_about(&mut self, key: &str, e: &SimError, outcome: &str) {
        self.forget(Some(key));
        self.forget(error_key(e).as_deref());
        self.list.push(Message {
            kind: Kind::Error,
            text: format!("{} ({outcome}).", describe(e)),
            key: Some(key.to_string()),
            offer: None,
        });
    }

    /// Adds a message with an offer.
    pub fn offer(&mut self, text: String, offer: Offer) {
        self.list.push(Message {
            kind: Kind::Error,
            text,
            key: None,
            offer: Some(offer),
        });
    }

    /// Adds a note.
    pub fn note(&mut self, text: String) {
        self.list.push(Message {
            kind: Kind::Note,
            text,
            key: None,
            offer: None,
        });
    }

    /// Removes the messages about `key` (a new value for it was accepted).
    pub fn forget(&mut self, key: Option<&str>) {
        if let Some(k) = key {
            self.list.retain(|m| m.key.as_deref() != Some(k));
        }
    }

    /// Removes everything.
    pub fn clear(&mut self) {
        self.list.clear();
    }

    /// Removes the errors (Reset), keeping notes.
    pub fn clear_errors(&mut self) {
        self.list.retain(|m| m.kind != Kind::Error);
    }

    /// The texts, oldest first.
    pub fn texts(&self) -> Vec<String> {
        self.list.iter().map(|m| m.text.clone()).collect()
    }

    /// Draws the panel; returns an offer the user accepted.
    pub fn ui(&mut self, ui: &mut egui::Ui) -> Option<Offer> {
        let mut dismiss = None;
        let mut accepted = None;
        for (i, m) in self.list.iter().enumerate() {
            let (fill, stroke) = match m.kind {
                Kind::Error => (palette::ERROR_FILL, palette::ERROR_STROKE),
                Kind::Note => (palette::NOTE_FILL, palette::NOTE_STROKE),
            };
            egui::Frame::new()
                .fill(fill)
                .stroke(egui::Stroke::new(1.0, stroke))
                .inner_margin(6.0)
                .corner_radius(4.0)
                .show(ui, |ui| {
                    ui.set_width(ui.available_width());
                    ui.horizontal(|ui| {
                        if ui
                            .button("dismiss")
                            .on_hover_text("Hide this message")
                            .clicked()
                        {
                            dismiss = Some(i);
                        }
                        if let Some(Offer::LoadWithDuration { button, .. }) = &m.offer {
                            if ui.button(button).clicked() {
                                accepted = m.offer.clone();
                                dismiss = Some(i);
                            }
                        }
                        ui.add(egui::Label::new(egui::RichText::new(&m.text).color(stroke)).wrap());
                    });
                });
        }
        if let Some(i) = dismiss {
            self.list.remove(i);
        }
        accepted
    }
}

/// The scenario key an error is about.
pub fn error_key(e: &SimError) -> Option<String> {
    match e {
        SimError::Invalid { key, .. } => Some(key.clone()),
        SimError::Override { given, .. } | SimError::Axis { given, .. } => {
            given.split_once('=').map(|(k, _)| k.trim().to_string())
        }
        _ => None,
    }
}

/// The error in the page's words: the control's name where the page has one, the rejected value
/// in the control's unit, and what is allowed.
pub fn describe(e: &SimError) -> String {
    match e {
        SimError::Invalid {
            key,
            value,
            allowed,
        } => {
            let name = param_keys::name_of(key);
            let shown = param_keys::show_value(key, value);
            let short = param_keys::short_of(key);
            format!(
                "{name} = {shown} is not allowed: it must satisfy {}",
                allowed.replace("value", &short)
            )
        }
        SimError::Override { given, reason } => {
            let (key, value) = given.split_once('=').unwrap_or((given.as_str(), ""));
            let key = key.trim();
            if reason.contains("unknown field") || reason.contains("is a value, not a table") {
                format!("`{key}` is not a setting of the simulator")
            } else if reason.contains("invalid type") || reason.contains("expected") {
                format!(
                    "{} needs a number (or a word from its list), not `{}`",
                    param_keys::name_of(key),
                    value.trim()
                )
            } else if reason.contains("KEY=VALUE") {
                format!("`{given}` is not of the form setting=value")
            } else {
                format!("`{given}`: {reason}")
            }
        }
        // the core's text advises keys of the scenario file (wheel stations, hinge position)
        // that have no control on this page: say it with the controls the page has
        SimError::Physics { message } if message.starts_with("no static equilibrium") => {
            "this setup cannot stand: the centre of gravity of hull and arm lies outside the road \
             wheels, so the robot would tip over; lower the payload or the arm's masses"
                .to_string()
        }
        SimError::Axis { given, reason } => format!("sweep axis `{given}`: {reason}"),
        SimError::TippedOver { t, limit, .. } => format!(
            "the robot tips over at t = {t:.2} s: its hull pitched past {:.0} degrees, more than the \
             model covers; lower the {}, the {} or the arm's masses",
            limit.to_degrees(),
            param_keys::name_of(key::TERRAIN_HEIGHT),
            param_keys::name_of(key::CHASSIS_SPEED)
        ),
        SimError::ArmOutOfRange {
            t,
            joint,
            limit,
            keys: [c, b],
            ..
        } => {
            let name = param_keys::name_of;
            format!(
                "the arm swings out of range at t = {t:.2} s: joint {} deviated more than {limit} \
                 rad, more than the model covers; raise {} or {}, raise the damper current, or \
                 lower {}, {} or {}",
                if *joint == 1 { "A (shoulder)" } else { "B (elbow)" },
                name(c),
                name(b),
                name(key::ARM_M_B),
                name(key::ARM_M_C),
                name(key::ARM_PAYLOAD)
            )
        }
        other => other.to_string(),
    }
}
