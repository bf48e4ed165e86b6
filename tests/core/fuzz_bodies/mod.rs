//! The bodies of the fuzz targets, shared by the cargo-fuzz targets (`fuzz/fuzz_targets/*.rs`
//! include this file) and the stable harness (`tests/core/fuzz_inputs.rs`): each takes raw bytes,
//! drives one input kind through the core, and panics only where the core breaks a promise
//! (a panic inside the core, a loaded scenario that does not read back, a refused value that
//! leaves the scenario changed).

#![allow(dead_code)]

use mrarm_core::numerics::table_csv::parse_numeric_csv;
use mrarm_core::parts::motion::Motion;
use mrarm_core::presets;
use mrarm_core::scenario::query::apply_query;
use mrarm_core::{Model, Scenario, SimError};

/// What separates a scenario's TOML text from its `--set` overrides in one fuzz input: every
/// line after it is one override.
pub const OVERRIDES: &str = "\n%%set\n";

/// The scenario loader: TOML text, then optionally `OVERRIDES` and one `KEY=VALUE` per line.
/// A scenario that loads must read back from its own TOML and build a model or be refused.
pub fn scenario(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    let (toml, overrides) = match text.split_once(OVERRIDES) {
        Some((t, o)) => (t, o.lines().take(16).map(String::from).collect()),
        None => (&*text, Vec::new()),
    };
    if let Ok(s) = Scenario::from_toml_with_overrides(toml, "fuzz.toml", &overrides) {
        let again = Scenario::from_toml_str(&s.to_toml(), "again");
        assert!(
            again.is_ok(),
            "a loaded scenario does not read back: {again:?}"
        );
        let _ = Model::build(&s, &presets::read_data);
    }
}

/// The CSV tables: the same text as a road profile (through the model, as `terrain.path`), as a
/// measured motion, and as an `identify` input (its `t` column and another).
pub fn csv_tables(data: &[u8]) {
    let text = String::from_utf8_lossy(data).into_owned();
    // as a road profile, read by the model build
    let road = Scenario::from_toml_str(
        "[terrain]\nprofile = \"file\"\npath = \"road.csv\"\n[sim]\nduration = 1.0\n",
        "road.toml",
    )
    .expect("the road scenario loads");
    let read = |p: &str| -> Result<String, SimError> {
        if p == "road.csv" {
            Ok(text.clone())
        } else {
            presets::read_data(p)
        }
    };
    let _ = Model::build(&road, &read);
    // as a measured motion
    let _ = Motion::parse(&text, "m.csv", 1.0);
    // as an identify input, as the command line reads it
    if let Ok(table) = parse_numeric_csv(&text, "run.csv") {
        assert_eq!(table.lines.len(), table.rows(), "one line number per row");
        assert!(
            table.columns.iter().all(|c| c.len() == table.rows()),
            "ragged table"
        );
        if let (Ok(t), Some(x)) = (table.increasing("run.csv", "t"), table.columns.last()) {
            let _ = mrarm_core::analysis::identify::identify(t, x);
        }
    }
}

/// URL query parsing: `&`-separated `key=value` pairs (as `URLSearchParams` hands them over,
/// already decoded) applied to the default preset. Every pair is applied or refused, and the
/// result is a valid scenario.
pub fn url_query(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    let pairs: Vec<(String, String)> = text
        .split('&')
        .map(|p| {
            let (k, v) = p.split_once('=').unwrap_or((p, ""));
            (k.to_string(), v.to_string())
        })
        .collect();
    let base = Scenario::from_toml_str(presets::PRESETS[0].text, "default").expect("default");
    let q = apply_query(&base, &pairs);
    assert_eq!(q.applied.len() + q.refused.len(), pairs.len());
    let again = Scenario::from_toml_str(&q.scenario.to_toml(), "again");
    assert!(
        again.is_ok(),
        "the query left an invalid scenario: {again:?}"
    );
    if q.applied.is_empty() {
        assert_eq!(q.scenario, base, "refused pairs changed the scenario");
    }
}
