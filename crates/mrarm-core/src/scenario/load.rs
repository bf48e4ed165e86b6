//! Reading a scenario from TOML text, applying `KEY=VALUE` overrides, writing it back.

use super::damper_table;
use super::registry::{self, Kind};
use super::types::{DamperModel, Scenario};
use super::validate::validate;
use crate::error::{SimError, SimResult};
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
    /// Overrides that each set a real-valued key to a number (a sweep's points) take the
    /// parameter registry's setters instead, which give the same scenario without the table.
    pub fn with_overrides(&self, overrides: &[String]) -> SimResult<Scenario> {
        let scenario = match self.with_numbers(overrides) {
            Some(s) => s,
            None => self.with_overrides_by_table(overrides)?,
        };
        validate(&scenario)?;
        Ok(scenario)
    }

    /// The overrides applied on the scenario's table of values, not validated.
    fn with_overrides_by_table(&self, overrides: &[String]) -> SimResult<Scenario> {
        let err = |reason: String| SimError::Override {
            given: overrides.join(" "),
            reason,
        };
        let mut table = toml::Table::try_from(self)
            .map_err(|e| err(format!("the scenario has no TOML form: {e}")))?;
        for o in overrides {
            apply_override(&mut table, o)?;
        }
        Scenario::deserialize(toml::Value::Table(table))
            .map_err(|e| err(e.to_string().trim_end().to_string()))
    }

    /// The overrides applied by the registry's setters, not validated, when every one sets a
    /// real-valued key that the scenario has (a damper key of the table's model) to a finite
    /// number in TOML syntax; `None` otherwise, and the table takes them (and names what is
    /// wrong with them).
    fn with_numbers(&self, overrides: &[String]) -> Option<Scenario> {
        let mut s = self.clone();
        for o in overrides {
            let (key, raw) = o.split_once('=')?;
            let param = registry::find(key.trim())?;
            if !matches!(param.info.kind, Kind::Number) {
                return None;
            }
            // an integer reads as the real number it is, as serde reads it into a real field
            let v = match parse_value(raw.trim()) {
                toml::Value::Float(v) => v,
                toml::Value::Integer(i) => i as f64,
                _ => return None,
            };
            if !v.is_finite() || !param.set(&mut s, v) {
                return None;
            }
        }
        Some(s)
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
        && crate::scenario::registry::DAMPER_TABLES.contains(&parent.as_str())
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::damper::DamperModel as Model;

    /// Every real-valued key of every damper model, set through the registry, gives the scenario
    /// that the table's round trip gives.
    #[test]
    fn numbers_set_by_the_registry_give_the_tables_scenario() {
        let text = crate::presets::find("default").unwrap().text;
        let mut checked = 0;
        for model in Model::ALL {
            let name = crate::scenario::model_name(model);
            let base = Scenario::from_toml_str(text, "default")
                .unwrap()
                .with_overrides_by_table(&[
                    format!("damper1.model={name}"),
                    format!("damper2.model={name}"),
                ])
                .unwrap();
            for p in registry::all() {
                if !matches!(p.info.kind, Kind::Number) {
                    continue;
                }
                // a value of the key's scale that no default has (a key left unset, such as
                // sim.dt, gets one of a step's scale), as TOML writes it and as an integer
                let v = p.get(&base).map_or(1e-3, |v| v * 1.25 + 0.0625);
                for given in [format!("{}={v:?}", p.key), format!("{}=3", p.key)] {
                    let o = [given.clone()];
                    let by_registry = base.with_numbers(&o);
                    match base.with_overrides_by_table(&o) {
                        Ok(by_table) if by_registry.is_some() => {
                            assert_eq!(by_registry, Some(by_table), "{given} ({name})");
                            checked += 1;
                        }
                        // the registry may leave a key to the table, never take one it refuses
                        Ok(_) => {}
                        Err(e) => assert!(by_registry.is_none(), "{given} ({name}): {e}"),
                    }
                }
            }
        }
        assert!(checked > 1000, "only {checked} overrides checked");
    }

    /// What the registry does not set takes the table: words, whole-number keys, keys of
    /// another damper model, values that are not TOML numbers, and malformed overrides.
    #[test]
    fn other_overrides_take_the_table() {
        let base =
            Scenario::from_toml_str(crate::presets::find("default").unwrap().text, "d").unwrap();
        let height = registry::key::TERRAIN_HEIGHT;
        for given in [
            "damper1.model=viscous".to_string(),
            format!("{}=3", registry::key::TERRAIN_SEED),
            "damper1.damping=300".to_string(),
            format!("{height}=.05"),
            format!("{height}=inf"),
            height.to_string(),
            "no.such.key=1".to_string(),
        ] {
            assert!(
                base.with_numbers(std::slice::from_ref(&given)).is_none(),
                "{given}"
            );
        }
        // and a number out of range is refused by the validation, naming the key
        let e = base
            .with_overrides(&[format!("{height}=-1")])
            .unwrap_err()
            .to_string();
        assert!(e.contains(height), "{e}");
    }
}
