//! Scenario keys from a URL query: the browser decodes the query (`URLSearchParams`) into
//! `(key, value)` pairs, and [`apply_query`] applies them to a scenario one by one through the
//! parameter registry and the scenario's validation. A bad pair is refused with its error and
//! skipped; the others apply. Pure Rust (no browser types), so the native tests and the fuzz
//! targets call it as the page does.

use super::registry;
use super::types::Scenario;
use crate::error::SimError;

/// Longest key [bytes] looked up; longer keys are refused before any lookup (no registry key
/// comes near it).
pub const MAX_KEY_LEN: usize = 128;
/// Longest value [bytes] parsed (a list of wheel stations is far shorter).
pub const MAX_VALUE_LEN: usize = 4096;
/// Most pairs applied from one query; the rest are refused with one message each.
pub const MAX_PAIRS: usize = 256;

/// What a query did to a scenario.
#[derive(Clone, Debug)]
pub struct QueryOutcome {
    /// The scenario with every accepted pair applied, in order (a later pair of the same key
    /// wins).
    pub scenario: Scenario,
    /// The accepted pairs as `key=value` overrides, in order.
    pub applied: Vec<String>,
    /// The refused pairs, each as `key=value` with its error, in order.
    pub refused: Vec<(String, SimError)>,
}

/// Applies decoded URL query pairs to `base`. Every pair ends up in exactly one of
/// [`QueryOutcome::applied`] or [`QueryOutcome::refused`]; the returned scenario is always a
/// valid one (`base` when nothing applies).
pub fn apply_query(base: &Scenario, pairs: &[(String, String)]) -> QueryOutcome {
    let mut out = QueryOutcome {
        scenario: base.clone(),
        applied: Vec::new(),
        refused: Vec::new(),
    };
    for (i, (key, value)) in pairs.iter().enumerate() {
        let key = key.trim();
        let value = value.trim();
        let given = format!("{}={}", clip(key), clip(value));
        if i >= MAX_PAIRS {
            out.refused.push((
                given,
                SimError::Override {
                    given: format!("{}={}", clip(key), clip(value)),
                    reason: format!("a link applies at most {MAX_PAIRS} settings"),
                },
            ));
            continue;
        }
        match check_pair(key, value) {
            Err(reason) => out
                .refused
                .push((given.clone(), SimError::Override { given, reason })),
            // the whole pair applies (a long list stays whole); messages show it clipped
            Ok(()) => match out.scenario.with_overrides(&[format!("{key}={value}")]) {
                Ok(s) => {
                    out.scenario = s;
                    out.applied.push(format!("{key}={value}"));
                }
                Err(e) => out.refused.push((given, e)),
            },
        }
    }
    out
}

/// What is wrong with a pair before it reaches the scenario: an empty or unknown key, an empty
/// or overlong value.
fn check_pair(key: &str, value: &str) -> Result<(), String> {
    if key.is_empty() {
        return Err("the key is empty: expected KEY=VALUE, e.g. terrain.height=0.04".into());
    }
    if key.len() > MAX_KEY_LEN || registry::find(key).is_none() {
        // "unknown field" is how the page recognises a key that is no setting
        return Err(format!(
            "unknown field `{}`: not a scenario key (see mrarm keys)",
            clip(key)
        ));
    }
    if value.is_empty() {
        return Err(format!(
            "no value for `{key}`: expected KEY=VALUE, e.g. terrain.height=0.04"
        ));
    }
    if value.len() > MAX_VALUE_LEN {
        return Err(format!(
            "the value is {} bytes long, at most {MAX_VALUE_LEN} are read",
            value.len()
        ));
    }
    Ok(())
}

/// The text itself, or its first 64 characters and an ellipsis (for messages).
fn clip(s: &str) -> String {
    match s.char_indices().nth(64) {
        Some((i, _)) => format!("{}...", &s[..i]),
        None => s.to_string(),
    }
}
