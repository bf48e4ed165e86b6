//! A link's query for a scenario: every key whose value differs from a base scenario (the preset
//! a page starts from), as `key=value` pairs of registry keys, and the query string that carries
//! them. The inverse is [`super::query::apply_query`]: applying [`Link::pairs`] to the base gives
//! the scenario back, which [`link`] checks before it says the link is exact. Pure Rust: the page,
//! the desktop app and the tests build links with the same function.

use super::query::apply_query;
use super::registry;
use super::types::Scenario;

/// The pairs that turn a base scenario into another one.
#[derive(Clone, Debug, PartialEq)]
pub struct Link {
    /// `(key, value)` in the order they must apply (a damper's model before its parameters;
    /// values in TOML syntax, a plain word bare), every key a registry key.
    pub pairs: Vec<(String, String)>,
    /// The differences no pair can carry, in words (a key present in the base but absent in the
    /// scenario, a value the registry does not know).
    pub left_out: Vec<String>,
    /// Whether applying [`Link::pairs`] to the base gives exactly the scenario.
    pub exact: bool,
}

impl Link {
    /// The query string, `?key=value&...` with percent escapes (empty when nothing differs).
    pub fn query(&self) -> String {
        query_string(&self.pairs)
    }
}

/// The pairs that make `base` into `scenario`, ordered so that each applies on top of the ones
/// before it (a pair that a rule refuses alone, e.g. a damper parameter before its model, is
/// tried again after the others), checked by applying them with [`apply_query`]. An automatic
/// `sim.coupling` (absent) is written as the coupling the run uses, since a query cannot unset
/// a key; "exact" then means the scenario with that coupling made explicit.
pub fn link(scenario: &Scenario, base: &Scenario) -> Link {
    // a query can set a key but not unset one: the automatic coupling (absent) becomes the one
    // the run uses, so the run is the same
    let mut target = scenario.clone();
    target.sim.coupling = Some(scenario.sim.coupling_for(scenario.chassis.motion.is_some()));
    let scenario = &target;
    let (Ok(to), Ok(from)) = (toml::Value::try_from(scenario), toml::Value::try_from(base)) else {
        return Link {
            pairs: Vec::new(),
            left_out: vec!["the setup could not be written as TOML".into()],
            exact: false,
        };
    };
    let mut candidates = Vec::new();
    let mut left_out = Vec::new();
    diff("", &to, Some(&from), &mut candidates, &mut left_out);
    // choices (models, kinds, laws) first: the keys of a model follow it
    candidates.sort_by_key(|(k, _)| {
        !registry::find(k).is_some_and(|p| matches!(p.info.kind, registry::Kind::Choice(_)))
    });
    let mut pairs = Vec::new();
    let mut current = base.clone();
    let mut left = candidates;
    while !left.is_empty() {
        let applied_before = pairs.len();
        let mut refused = Vec::new();
        for pair in left {
            let q = apply_query(&current, std::slice::from_ref(&pair));
            if q.refused.is_empty() {
                current = q.scenario;
                pairs.push(pair);
            } else {
                refused.push(pair);
            }
        }
        if pairs.len() == applied_before {
            // no progress in a whole pass: these cannot apply on top of the others
            left_out.extend(refused.iter().map(|(k, v)| format!("{k}={v} (refused)")));
            break;
        }
        left = refused;
    }
    let exact = apply_query(base, &pairs).scenario == *scenario;
    if exact {
        // the keys that vanished went with a damper model the pairs changed
        left_out.clear();
    }
    Link {
        pairs,
        left_out,
        exact,
    }
}

/// Walks two TOML trees and collects the leaves of `to` that differ from `from`.
fn diff(
    prefix: &str,
    to: &toml::Value,
    from: Option<&toml::Value>,
    out: &mut Vec<(String, String)>,
    left_out: &mut Vec<String>,
) {
    match to {
        toml::Value::Table(t) => {
            let from_table = from.and_then(|f| f.as_table());
            for (k, v) in t {
                let key = join(prefix, k);
                diff(&key, v, from_table.and_then(|f| f.get(k)), out, left_out);
            }
            // keys set in the base and absent here: a query can set a key, never unset one
            if let Some(f) = from_table {
                for k in f.keys().filter(|k| !t.contains_key(*k)) {
                    left_out.push(format!("{} (unset)", join(prefix, k)));
                }
            }
        }
        leaf if from != Some(leaf) => {
            if registry::find(prefix).is_some() {
                out.push((prefix.to_string(), value_text(leaf)));
            } else {
                left_out.push(format!("{prefix} (not a registry key)"));
            }
        }
        _ => {}
    }
}

fn join(prefix: &str, k: &str) -> String {
    if prefix.is_empty() {
        k.to_string()
    } else {
        format!("{prefix}.{k}")
    }
}

/// A value as an override takes it: TOML syntax, a plain word bare (`bingham`, `one-way`), a
/// whole float without its `.0`.
fn value_text(v: &toml::Value) -> String {
    if let toml::Value::String(s) = v {
        let plain = !s.is_empty()
            && s.chars()
                .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.'));
        // a bare word that TOML would read as something else (`true`, `1`, `inf`) is quoted
        if plain && toml::from_str::<toml::Table>(&format!("v = {s}")).is_err() {
            return s.clone();
        }
    }
    // a whole number of a float key as a whole number (`8500`, read back as the same float)
    if let toml::Value::Float(x) = v {
        if x.fract() == 0.0 && x.abs() < 1e15 {
            return format!("{x:.0}");
        }
    }
    v.to_string()
}

/// `?k=v&k=v` with every byte outside `A-Z a-z 0-9 - _ . ~` percent-escaped, as the browser's
/// `URLSearchParams` decodes it; empty for no pairs.
pub fn query_string(pairs: &[(String, String)]) -> String {
    if pairs.is_empty() {
        return String::new();
    }
    let parts: Vec<String> = pairs
        .iter()
        .map(|(k, v)| format!("{}={}", percent_encode(k), percent_encode(v)))
        .collect();
    format!("?{}", parts.join("&"))
}

/// Percent-escapes every byte outside the unreserved set of RFC 3986.
pub fn percent_encode(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for b in s.bytes() {
        if b.is_ascii_alphanumeric() || matches!(b, b'-' | b'_' | b'.' | b'~') {
            out.push(b as char);
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}

/// Decodes a query string (`?a=1&b=%5B1%5D`, `+` as a space) into pairs, as `URLSearchParams`
/// does (for the desktop and the tests; the page uses the browser's).
pub fn parse_query(query: &str) -> Vec<(String, String)> {
    let q = query.strip_prefix('?').unwrap_or(query);
    q.split('&')
        .filter(|p| !p.is_empty())
        .map(|p| {
            let (k, v) = p.split_once('=').unwrap_or((p, ""));
            (percent_decode(k), percent_decode(v))
        })
        .collect()
}

fn percent_decode(s: &str) -> String {
    let b = s.as_bytes();
    let hex = |c: u8| (c as char).to_digit(16).map(|d| d as u8);
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            b'+' => out.push(b' '),
            b'%' if i + 2 < b.len() => match (hex(b[i + 1]), hex(b[i + 2])) {
                (Some(h), Some(l)) => {
                    out.push(h * 16 + l);
                    i += 2;
                }
                _ => out.push(b'%'),
            },
            c => out.push(c),
        }
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}
