//! The output registries (docs/architecture.md; docs/outputs.md): every output column and
//! summary metric is named in one place. `crates/mrarm-core/src/column_names.rs` spells the
//! columns (the plants' column tables name them through it), `run/summary_metrics.rs` (with the
//! summary's serde names beside it in `run/metrics.rs`) the metrics; everything else names them
//! through those constants or reads the tables. The tests here are independent references and
//! spell the model's names on purpose.

use mrarm_core::run::output_docs;
use std::path::{Path, PathBuf};

/// Where the names are defined.
const DEFINED_IN: &[&str] = &[
    "crates/mrarm-core/src/column_names.rs",
    "crates/mrarm-core/src/run/summary_metrics.rs",
    "crates/mrarm-core/src/run/metrics.rs",
    // the frequency response's table of outputs names each output's column
    "crates/mrarm-core/src/analysis/frf.rs",
];

fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            sources(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The names the check covers: every summary metric, and the columns whose names are the
/// model's own symbols (with an underscore, or `theta`); short labels such as `R1` or `t` are
/// also ordinary words of the code and are left to review.
fn checked_names() -> Vec<String> {
    output_docs::all()
        .into_iter()
        .filter(|o| {
            o.table == "summary" || o.name.contains('_') && o.name != "F_z1" || o.name == "theta"
        })
        .map(|o| o.name)
        .collect()
}

#[test]
fn no_output_name_is_spelled_outside_its_registry() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    for d in ["src", "crates", "python/src"] {
        sources(&root.join(d), &mut files);
    }
    files.sort();
    let names = checked_names();
    assert!(names.len() > 30, "{names:?}");
    let mut found = Vec::new();
    for f in &files {
        let rel = f
            .strip_prefix(root)
            .unwrap()
            .to_string_lossy()
            .replace('\\', "/");
        if DEFINED_IN.iter().any(|d| rel.starts_with(d)) {
            continue;
        }
        let text = std::fs::read_to_string(f).unwrap();
        for (i, line) in text.lines().enumerate() {
            if line.trim_start().starts_with("//") {
                continue;
            }
            for n in &names {
                if line.contains(&format!("\"{n}\"")) {
                    found.push(format!("{rel}:{}: \"{n}\"", i + 1));
                }
            }
        }
    }
    assert!(files.len() > 100, "only {} sources", files.len());
    assert!(
        found.is_empty(),
        "output names spelled outside the registries (use mrarm_core::column_names or \
         mrarm_core::run::summary_metrics):\n{}",
        found.join("\n")
    );
}

#[test]
fn docs_outputs_md_is_what_the_registries_print() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/outputs.md");
    let committed = std::fs::read_to_string(&path).unwrap();
    assert!(
        committed == output_docs::markdown(),
        "docs/outputs.md is stale: run `cargo run --release -- outputs --markdown > docs/outputs.md`"
    );
}

#[test]
fn every_robot_column_of_the_model_reference_is_listed_with_its_unit() {
    // docs/model.md §12's columns, and their SI units
    let expected = [
        ("t", "s"),
        ("x_A", "m"),
        ("z_A", "m"),
        ("theta", "rad"),
        ("q1", "rad"),
        ("q2", "rad"),
        ("dC_z", "m"),
        ("R1", "N"),
        ("I2", "A"),
        ("T1", "degC"),
        ("F_z", "N"),
        ("F_z1", "N"),
    ];
    let all = output_docs::all();
    for (name, unit) in expected {
        let o = all
            .iter()
            .find(|o| o.table == "robot" && o.name == name)
            .unwrap_or_else(|| panic!("{name} is not a robot column"));
        assert_eq!(o.unit, unit, "{name}");
        assert!(!o.meaning.is_empty(), "{name} has no meaning");
    }
    let summary: Vec<&str> = all
        .iter()
        .filter(|o| o.table == "summary")
        .map(|o| o.name.as_str())
        .collect();
    for m in [
        "rms_dB",
        "peak_dB",
        "rms_dC",
        "peak_dC",
        "rms_dC_z",
        "peak_dC_z",
        "settling_time_C",
        "F_zef",
        "F_z_ref",
        "peak_R1",
        "peak_R2",
        "energy_1",
        "energy_2",
        "coil_power",
    ] {
        assert!(summary.contains(&m), "{m} is not a summary metric");
    }
}
