//! The parameter registry: one description of every key, checked against the scenario structs,
//! the validator and docs/scenario.md.

use mrarm_core::damper::DamperModel;
use mrarm_core::scenario::registry::{self, Bound, DefaultValue, Kind, DAMPER_TABLES};
use mrarm_core::scenario::{model_keys, DamperConfig, Scenario};
use mrarm_core::SimError;

/// Flattens a TOML table into dotted keys.
fn flatten(prefix: &str, t: &toml::Table, out: &mut Vec<(String, toml::Value)>) {
    for (k, v) in t {
        let key = if prefix.is_empty() {
            k.clone()
        } else {
            format!("{prefix}.{k}")
        };
        match v {
            toml::Value::Table(sub) => flatten(&key, sub, out),
            _ => out.push((key, v.clone())),
        }
    }
}

/// Every key a scenario can hold, with its default: the default scenario, plus each damper
/// table with every model selected.
fn every_default_key() -> Vec<(String, toml::Value)> {
    let s = Scenario::default();
    let table: toml::Table = toml::from_str(&s.to_toml()).unwrap();
    let mut out = Vec::new();
    flatten("", &table, &mut out);
    for (t, prefix) in DAMPER_TABLES.iter().enumerate() {
        let base = [&s.damper1, &s.damper2, &s.quarter_car.damper][t];
        for m in DamperModel::ALL {
            if m == base.model() {
                continue;
            }
            for (k, v) in model_keys(m) {
                let key = format!("{prefix}.{k}");
                if !out.iter().any(|(o, _)| *o == key) {
                    out.push((key, v));
                }
            }
        }
    }
    out
}

#[test]
fn every_key_of_the_scenario_is_registered_and_no_other() {
    let keys = every_default_key();
    for (k, _) in &keys {
        assert!(registry::find(k).is_some(), "{k} is not in the registry");
    }
    for p in registry::all() {
        let optional = p.info.default == DefaultValue::Absent;
        assert!(
            optional || keys.iter().any(|(k, _)| *k == p.key),
            "registry key {} is not a scenario key",
            p.key
        );
    }
    let mut seen = std::collections::HashSet::new();
    for p in registry::all() {
        assert!(seen.insert(&p.key), "{} is registered twice", p.key);
    }
}

#[test]
fn defaults_of_the_scenario_structs_equal_the_registry() {
    for (key, value) in every_default_key() {
        let p = registry::find(&key).unwrap();
        match (p.info.default, &value) {
            (DefaultValue::Num(d), v) => {
                let v = v.as_float().or(v.as_integer().map(|i| i as f64)).unwrap();
                assert_eq!(d, v, "{key}: registry {d}, Default {v}");
            }
            (DefaultValue::Int(d), toml::Value::Integer(v)) => assert_eq!(d as i64, *v, "{key}"),
            (DefaultValue::Text(d), toml::Value::String(v)) => assert_eq!(d, v, "{key}"),
            (DefaultValue::List(d), toml::Value::Array(v)) => {
                let v: Vec<f64> = v.iter().map(|x| x.as_float().unwrap()).collect();
                assert_eq!(d, v.as_slice(), "{key}");
            }
            (d, v) => panic!("{key}: registry default {d:?} does not match {v:?}"),
        }
    }
}

#[test]
fn defaults_lie_inside_their_bounds_and_slider_ranges_inside_the_valid_range() {
    let s = Scenario::default();
    for p in registry::all() {
        if let Some(v) = p.get(&s) {
            p.check(v)
                .unwrap_or_else(|e| panic!("default of {}: {e}", p.key));
        }
        if let Some(ui) = p.info.ui {
            assert!(ui.lo < ui.hi, "{}", p.key);
            for v in [ui.lo, ui.hi] {
                let lo_ok = match p.info.min {
                    Bound::None => true,
                    Bound::Open(m) => v > m,
                    Bound::Closed(m) => v >= m,
                };
                let hi_ok = match p.info.max {
                    Bound::None => true,
                    Bound::Open(m) => v < m,
                    Bound::Closed(m) => v <= m,
                };
                assert!(
                    lo_ok && hi_ok,
                    "{}: slider end {v} outside its valid range",
                    p.key
                );
            }
        }
        // a choice is either optional (its default depends on other keys, e.g. sim.coupling on
        // chassis.motion) or has a text default
        if let (Kind::Choice(_), false) = (p.info.kind, p.info.default == DefaultValue::Absent) {
            let DefaultValue::Text(d) = p.info.default else {
                panic!("{}: a choice needs a text default", p.key)
            };
            assert!(
                p.choices().iter().any(|c| c == d),
                "{}: default {d} not a choice",
                p.key
            );
        }
    }
}

#[test]
fn every_numeric_bound_is_enforced_by_the_validator() {
    for p in registry::all().iter().filter(|p| p.is_numeric()) {
        let integer = matches!(p.info.kind, Kind::Integer);
        for (bound, dir) in [(p.info.min, -1.0), (p.info.max, 1.0)] {
            let value = match bound {
                Bound::None => continue,
                Bound::Open(b) => b,
                Bound::Closed(b) if integer => b + dir,
                Bound::Closed(b) => b + dir * (b.abs() * 1e-6).max(1e-9),
            };
            if integer && value < 0.0 {
                continue; // an unsigned key cannot even hold it
            }
            let mut s = Scenario::default();
            // select the model that has the key
            for (t, prefix) in DAMPER_TABLES.iter().enumerate() {
                if p.group == *prefix {
                    if let Some(m) = p.models.first() {
                        let d = match t {
                            0 => &mut s.damper1,
                            1 => &mut s.damper2,
                            _ => &mut s.quarter_car.damper,
                        };
                        d.damper.kind = d.damper.kind.switched_to(*m);
                    }
                }
            }
            assert!(p.set(&mut s, value), "{} cannot be set", p.key);
            let e = mrarm_core::scenario::validate::validate(&s)
                .expect_err(&format!("{} = {value} passed", p.key));
            match e {
                SimError::Invalid { key, .. } => assert_eq!(key, p.key, "{value}"),
                other => panic!("{}: {other}", p.key),
            }
        }
    }
}

#[test]
fn docs_scenario_md_is_generated_from_the_registry() {
    let committed = std::fs::read_to_string("docs/scenario.md").unwrap();
    assert!(
        committed == registry::markdown(),
        "docs/scenario.md is stale: run `cargo run --release -- keys --markdown > docs/scenario.md`"
    );
}

#[test]
fn a_key_of_an_unselected_damper_model_is_an_error_naming_its_model() {
    let text = "[damper1]\nmodel = \"viscous\"\ngap = 0.002\n";
    let e = Scenario::from_toml_str(text, "t.toml")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("`gap`") && e.contains("\"bingham\"") && e.contains("\"viscous\""),
        "{e}"
    );
    let text = "[damper2]\nmodel = \"bingham\"\nc0a = 10.0\n";
    let e = Scenario::from_toml_str(text, "t.toml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("`c0a`") && e.contains("\"bouc-wen\""), "{e}");
    let e = Scenario::from_toml_str("[damper1]\nwhatever = 1\n", "t.toml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("unknown key `whatever`"), "{e}");
}

#[test]
fn switching_a_damper_model_with_set_drops_the_old_models_keys() {
    let s = Scenario::default();
    let v = s
        .with_overrides(&["damper1.model=viscous".into(), "damper1.damping=450".into()])
        .unwrap();
    assert_eq!(v.damper1.model(), DamperModel::Viscous);
    let p = registry::find("damper1.damping").unwrap();
    assert_eq!(p.get(&v), Some(450.0));
    assert_eq!(registry::find("damper1.gap").unwrap().get(&v), None);
    // bingham <-> maxwell keeps the valve's geometry
    let g = s
        .with_overrides(&["damper1.gap=0.0015".into(), "damper1.model=maxwell".into()])
        .unwrap();
    assert_eq!(g.damper1.model(), DamperModel::Maxwell);
    assert_eq!(registry::find("damper1.gap").unwrap().get(&g), Some(0.0015));
}

#[test]
fn a_damper_table_round_trips_through_its_flat_form() {
    for m in DamperModel::ALL {
        let mut d = DamperConfig::damper2_default();
        d.damper.kind = d.damper.kind.switched_to(m);
        let back = DamperConfig::from_table(d.to_table()).unwrap();
        assert_eq!(back, d, "{m:?}");
    }
}

#[test]
fn the_oscillator_refuses_the_chassis_keys_it_no_longer_reads() {
    let text = "model = \"quarter-car\"\n[chassis]\nspeed = 1.2\n";
    let e = Scenario::from_toml_str(text, "t.toml")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("chassis.speed") && e.contains("quarter_car.speed") && e.contains("1.2"),
        "{e}"
    );
    let text = "model = \"quarter-car\"\n[quarter_car]\nspeed = 1.2\nwheel_radius = 0.1\n";
    let s = Scenario::from_toml_str(text, "t.toml").unwrap();
    let model = mrarm_core::Model::build(&s, &|_| Ok(String::new())).unwrap();
    match &model.plant {
        mrarm_core::plant::Plant::QuarterCar(q) => {
            assert_eq!((q.speed, q.wheel_radius), (1.2, 0.1))
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn no_key_is_spelled_outside_the_registry() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files: Vec<std::path::PathBuf> = ["src", "crates", "python/src"]
        .iter()
        .map(|d| root.join(d))
        .collect();
    let mut scanned = 0;
    let mut found = Vec::new();
    while let Some(p) = files.pop() {
        if p.is_dir() {
            if p.ends_with("registry") {
                continue;
            }
            for e in std::fs::read_dir(&p).unwrap() {
                files.push(e.unwrap().path());
            }
        } else if p.extension().is_some_and(|x| x == "rs") {
            let text = std::fs::read_to_string(&p).unwrap();
            scanned += 1;
            for k in registry::all().iter().filter(|k| k.key.contains('.')) {
                if text.contains(&format!("\"{}\"", k.key)) {
                    found.push(format!("{} in {}", k.key, p.display()));
                }
            }
        }
    }
    assert!(
        found.is_empty(),
        "keys spelled outside the registry: {found:?}"
    );
    assert!(scanned > 100, "only {scanned} sources found");
}

#[test]
fn an_override_of_a_parsed_scenario_changes_its_key_and_no_other() {
    use mrarm_core::presets;
    let sets: [&[(&str, &str)]; 3] = [
        &[("terrain.height", "0.04"), ("control.current1", "1.5")],
        &[
            ("arm.c2", "2500.0"),
            ("sim.duration", "3.0"),
            ("name", "\"renamed\""),
        ],
        &[
            ("chassis.wheel_x", "[-0.4, 0.0, 0.4]"),
            ("control.law", "\"skyhook\""),
        ],
    ];
    let flat = |s: &Scenario| {
        let mut out = Vec::new();
        flatten("", &toml::from_str(&s.to_toml()).unwrap(), &mut out);
        out.into_iter()
            .collect::<std::collections::BTreeMap<_, _>>()
    };
    for p in presets::PRESETS {
        let parsed = Scenario::from_toml_str(p.text, p.name).unwrap();
        let before = flat(&parsed);
        for set in sets {
            let o: Vec<String> = set.iter().map(|(k, v)| format!("{k}={v}")).collect();
            let after = flat(&parsed.with_overrides(&o).unwrap());
            assert_eq!(after.len(), before.len(), "{} {o:?}", p.name);
            for (key, value) in &after {
                match set.iter().find(|(k, _)| k == key) {
                    Some((_, v)) => {
                        let want: toml::Table = toml::from_str(&format!("v = {v}")).unwrap();
                        assert_eq!(value, &want["v"], "{} {key}", p.name);
                    }
                    None => assert_eq!(Some(value), before.get(key), "{} {key}", p.name),
                }
            }
        }
    }
    // a table the file leaves out keeps its own defaults under an override of one of its keys
    // (the damper at B stays at B's mount, not at the damper at A's)
    let text = presets::find("full-current").unwrap().text;
    assert!(!text.contains("[damper2]"));
    let o = vec!["damper2.model=viscous".to_string()];
    let s = Scenario::from_toml_with_overrides(text, "full-current", &o).unwrap();
    assert_eq!(s.damper2.mount, DamperConfig::damper2_default().mount);
    assert_eq!(s.damper2.model(), DamperModel::Viscous);
    // and the two-mass oscillator's damper table, left out of a robot's file, keeps its viscous
    // default under an override of its damping
    let o = vec![
        "model=quarter-car".to_string(),
        "quarter_car.damper.damping=900".to_string(),
    ];
    let s = Scenario::from_toml_with_overrides(text, "full-current", &o).unwrap();
    assert_eq!(s.quarter_car.damper.model(), DamperModel::Viscous);
    assert_eq!(
        registry::find("quarter_car.damper.damping")
            .unwrap()
            .get(&s),
        Some(900.0)
    );
    // a wrong override is refused alike
    let bad = ["arm.c1=-1".to_string()];
    let e = Scenario::default()
        .with_overrides(&bad)
        .unwrap_err()
        .to_string();
    assert!(e.contains("arm.c1") && e.contains("-1"), "{e}");
}
