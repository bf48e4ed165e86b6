//! Reading a scenario from TOML text, applying `KEY=VALUE` overrides, writing it back.

use super::damper_table;
use super::types::{DamperModel, Scenario};
use super::validate::validate;
use crate::sim::error::{SimError, SimResult};
use serde::Deserialize;

impl Scenario {
    /// Parses and validates a scenario. `file` names the source in error messages.
    pub fn from_toml_str(text: &str, file: &str) -> SimResult<Scenario> {
        Self::from_toml_with_overrides(text, file, &[])
    }

    /// Parses a scenario, applies `overrides` (`"terrain.height=0.08"`, value in TOML syntax or a
    /// bare word taken as a string), then validates it.
    pub fn from_toml_with_overrides(
        text: &str,
        file: &str,
        overrides: &[String],
    ) -> SimResult<Scenario> {
        let parse_err = |e: toml::de::Error| SimError::Parse {
            file: file.to_string(),
            message: e.to_string().trim_end().to_string(),
        };
        // Parse straight into the typed struct first: its errors carry line numbers, and its
        // tables are whole (a table the file leaves out, such as [damper2], takes its own
        // defaults), so the overrides change the scenario the file describes.
        let direct: Scenario = toml::from_str(text).map_err(parse_err)?;
        if overrides.is_empty() {
            validate(&direct)?;
            return Ok(direct);
        }
        direct.with_overrides(overrides)
    }

    /// Applies overrides to an already parsed scenario (used by the apps and by sweeps), on its
    /// table of values: what writing it as TOML and reading that back gives, without the text.
    pub fn with_overrides(&self, overrides: &[String]) -> SimResult<Scenario> {
        let err = |reason: String| SimError::Override {
            given: overrides.join(" "),
            reason,
        };
        let mut table = toml::Table::try_from(self)
            .map_err(|e| err(format!("the scenario has no TOML form: {e}")))?;
        for o in overrides {
            apply_override(&mut table, o)?;
        }
        let scenario = Scenario::deserialize(toml::Value::Table(table))
            .map_err(|e| err(e.to_string().trim_end().to_string()))?;
        validate(&scenario)?;
        Ok(scenario)
    }

    /// Writes the scenario as TOML; reading the text back gives an equal scenario.
    pub fn to_toml(&self) -> String {
        toml::to_string(self)
            .unwrap_or_else(|e| format!("# could not serialise the scenario: {e}\n"))
    }
}

/// Parses the value of an override: TOML syntax (`0.08`, `true`, `[1, 2]`, `"text"`), or a bare
/// word taken as a string (`bingham`, `one-way`).
fn parse_value(raw: &str) -> toml::Value {
    let doc = format!("v = {raw}");
    match toml::from_str::<toml::Table>(&doc) {
        Ok(mut t) => t
            .remove("v")
            .unwrap_or_else(|| toml::Value::String(raw.to_string())),
        Err(_) => toml::Value::String(raw.to_string()),
    }
}

/// Most dot-separated parts of a key (the deepest is `quarter_car.damper.gap`).
const MAX_KEY_PARTS: usize = 4;

/// Applies one `a.b.c=value` override to a TOML table, creating tables on the way.
fn apply_override(root: &mut toml::Table, given: &str) -> SimResult<()> {
    let err = |reason: &str| SimError::Override {
        given: given.to_string(),
        reason: reason.to_string(),
    };
    let (key, raw) = given
        .split_once('=')
        .ok_or_else(|| err("expected KEY=VALUE, e.g. terrain.height=0.08"))?;
    let key = key.trim();
    let parts: Vec<&str> = key.split('.').map(str::trim).collect();
    if key.is_empty() || parts.iter().any(|p| p.is_empty()) {
        return Err(err("the key is empty or has an empty part"));
    }
    if parts.len() > MAX_KEY_PARTS {
        return Err(err(&format!(
            "a key has at most {MAX_KEY_PARTS} parts (e.g. quarter_car.damper.gap); see mrarm keys"
        )));
    }
    let mut table = root;
    for part in &parts[..parts.len() - 1] {
        let entry = table
            .entry(part.to_string())
            .or_insert_with(|| toml::Value::Table(toml::Table::new()));
        table = match entry {
            toml::Value::Table(t) => t,
            _ => return Err(err(&format!("`{part}` is a value, not a table"))),
        };
    }
    let last = parts[parts.len() - 1].to_string();
    let value = parse_value(raw.trim());
    let parent = parts[..parts.len() - 1].join(".");
    if last == damper_table::MODEL_KEY
        && crate::sim::scenario::registry::DAMPER_TABLES.contains(&parent.as_str())
    {
        // switching models drops the old model's own keys (the valve-mode MR keys carry over
        // between bingham and maxwell)
        if let Ok(model) = value.clone().try_into::<DamperModel>() {
            let keep = damper_table::model_keys(model);
            let common = damper_table::common_keys();
            table.retain(|k, _| common.contains_key(k) || keep.contains_key(k));
        }
    }
    table.insert(last, value);
    Ok(())
}
