//! A stable fuzz harness: random bytes and structure-aware mutations of the presets through the
//! scenario loader (TOML and overrides) and the CSV readers (road, motion, identify input). Each
//! input must give a value or an error, never a panic; a scenario that loads must build a model
//! or be refused with an error.

use mrarm::presets;
use mrarm::sim::motion::Motion;
use mrarm::sim::table_csv::parse_numeric_csv;
use mrarm::sim::{Model, Scenario};
use proptest::prelude::*;

/// Loads and builds, as the command line does; panics only if the core panics.
fn load_and_build(text: &str, overrides: &[String]) {
    if let Ok(s) = Scenario::from_toml_with_overrides(text, "fuzz.toml", overrides) {
        let _ = Model::build(&s, &|p| presets::read_data(p));
    }
}

/// A preset with one line replaced, removed or duplicated, or one number changed.
fn mutate(text: &str, line: usize, how: u8, value: f64) -> String {
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    let i = line % lines.len().max(1);
    match how % 4 {
        0 => {
            lines.remove(i);
        }
        1 => {
            let l = lines[i].clone();
            lines.insert(i, l);
        }
        2 => {
            if let Some((k, _)) = lines[i].split_once('=') {
                lines[i] = format!("{k}= {value:e}");
            }
        }
        _ => {
            if let Some((k, _)) = lines[i].split_once('=') {
                lines[i] = format!("{k}= \"{value}\"");
            }
        }
    }
    lines.join("\n")
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1000))]

    #[test]
    fn random_bytes_never_panic_the_scenario_loader(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        load_and_build(&String::from_utf8_lossy(&bytes), &[]);
    }

    #[test]
    fn mutated_presets_load_or_are_refused(
        preset in 0usize..8, line in 0usize..200, how in any::<u8>(),
        value in prop_oneof![Just(0.0), Just(-1.0), Just(f64::NAN), Just(1e300), -1e6f64..1e6],
    ) {
        let p = &presets::PRESETS[preset % presets::PRESETS.len()];
        load_and_build(&mutate(p.text, line, how, value), &[]);
    }

    #[test]
    fn random_overrides_never_panic(key in "[a-z_.\\[\\]0-9]{0,40}", value in "[ -~]{0,20}") {
        load_and_build(presets::find("default").unwrap().text, &[format!("{key}={value}")]);
    }

    #[test]
    fn random_csv_never_panics_the_readers(text in "[0-9a-zA-Z_,.\\-+e \\n\\r\"]{0,300}") {
        if let Ok(t) = parse_numeric_csv(&text, "fuzz.csv") {
            for c in ["x", "z", "t"] {
                let _ = t.column("fuzz.csv", c);
            }
        }
        let _ = Motion::parse(&text, "fuzz.csv", 1.0);
        let _ = mrarm::sim::identify::identify(&[0.0, 1e-3, 2e-3], &[text.len() as f64, 0.0, 1.0]);
    }
}

#[test]
fn a_csv_malformed_halfway_names_the_line_and_gives_no_data() {
    let text = "t,z_A,theta\n0,0,0\n0.5,0.001,0\n1.0,abc,0\n";
    let e = Motion::parse(text, "m.csv", 1.0).unwrap_err().to_string();
    assert!(
        e.contains("m.csv") && e.contains("line 4") && e.contains("abc"),
        "{e}"
    );
}
