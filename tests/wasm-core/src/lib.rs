//! The mrarm core as a wasm module for Node (`wasm-bindgen --target nodejs`): `simulate` runs a
//! scenario given as TOML text, with the data files it names passed in as text, and returns
//! what `mrarm simulate --out run.csv --summary run.json` writes, so that `compare.mjs` can
//! compare the two byte for byte.

use mrarm_core::plant::Sample;
use mrarm_core::{run::run_streaming, Model, Scenario, SimError};
use wasm_bindgen::prelude::*;

/// Runs `toml`; `names[i]` is a data file as the scenario names it and `texts[i]` its text.
/// Returns `[csv, summary_json]`, or the error's message.
#[wasm_bindgen]
pub fn simulate(toml: &str, names: Vec<String>, texts: Vec<String>) -> Result<Vec<String>, String> {
    run(toml, &names, &texts).map_err(|e| e.to_string())
}

fn run(toml: &str, names: &[String], texts: &[String]) -> Result<Vec<String>, SimError> {
    let scenario = Scenario::from_toml_str(toml, "scenario")?;
    let read = |p: &str| -> Result<String, SimError> {
        names
            .iter()
            .position(|n| n == p)
            .and_then(|i| texts.get(i).cloned())
            .ok_or_else(|| SimError::Data {
                file: p.to_string(),
                line: None,
                message: "not passed in".into(),
            })
    };
    let model = Model::build(&scenario, &read)?;
    let header = Sample::columns_of(&model);
    let table = model.plant.columns(&model);
    // as the command line's CSV file: the csv crate, numbers in Rust's shortest round-trip form
    let mut w = csv::Writer::from_writer(Vec::new());
    let _ = w.write_record(&header);
    let mut field = String::new();
    let summary = run_streaming(
        model,
        &mut |x| {
            for c in &table {
                use std::fmt::Write as _;
                field.clear();
                let _ = write!(field, "{}", c.value(x));
                let _ = w.write_field(&field);
            }
            let _ = w.write_record(None::<&[u8]>);
        },
        &mut |_| {},
    )?;
    let csv = String::from_utf8(w.into_inner().unwrap_or_default()).unwrap_or_default();
    let json = serde_json::to_string_pretty(&summary).unwrap_or_default() + "\n";
    Ok(vec![csv, json])
}
