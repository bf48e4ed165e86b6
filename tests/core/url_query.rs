//! URL query pairs through the core's pure function (the page decodes the query with
//! `URLSearchParams` and hands the pairs over): good pairs apply in order, bad keys and values
//! are refused with a message naming them, and no input panics or leaves an invalid scenario.

use crate::support as common;
use mrarm_core::presets;
use mrarm_core::scenario::query::{apply_query, MAX_PAIRS};
use mrarm_core::scenario::registry;
use mrarm_core::{Model, Scenario};
use proptest::prelude::*;

fn default() -> Scenario {
    common::preset_scenario("default", &[])
}

fn pairs(p: &[(&str, &str)]) -> Vec<(String, String)> {
    p.iter()
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect()
}

#[test]
fn good_pairs_apply_in_order_and_bad_ones_are_named_and_skipped() {
    let q = apply_query(
        &default(),
        &pairs(&[
            ("terrain.height", "0.04"),
            ("nonsense", "1"),
            ("arm.c1", "-5"),
            ("arm.c1", "9000"),
            ("damper1.model", "viscous"),
            ("", "3"),
            ("arm.c2", ""),
            ("control.current1", "two"),
        ]),
    );
    let s = &q.scenario;
    assert_eq!(s.terrain.height, 0.04);
    assert_eq!(s.arm.c1, 9000.0);
    assert_eq!(
        s.damper1.damper.kind.model(),
        mrarm_core::damper::DamperModel::Viscous
    );
    assert_eq!(
        q.applied,
        [
            "terrain.height=0.04",
            "arm.c1=9000",
            "damper1.model=viscous"
        ]
    );
    let refused: Vec<(String, String)> = q
        .refused
        .iter()
        .map(|(g, e)| (g.clone(), e.to_string()))
        .collect();
    assert_eq!(refused.len(), 5, "{refused:?}");
    let msg = |given: &str| {
        refused
            .iter()
            .find(|(g, _)| g == given)
            .unwrap_or_else(|| panic!("{given} not refused: {refused:?}"))
            .1
            .clone()
    };
    assert!(msg("nonsense=1").contains("unknown field `nonsense`"));
    let c1 = msg("arm.c1=-5");
    assert!(
        c1.contains("arm.c1") && c1.contains("-5") && c1.contains("0 < value"),
        "{c1}"
    );
    assert!(msg("=3").contains("the key is empty"));
    assert!(msg("arm.c2=").contains("no value for `arm.c2`"));
    let cur = msg("control.current1=two");
    assert!(cur.contains("control.current1=two"), "{cur}");
    // the unchanged keys keep the base's values
    assert_eq!(s.arm.c2, default().arm.c2);
}

#[test]
fn a_value_cannot_smuggle_in_other_keys_and_long_input_is_bounded() {
    // a decoded value with a newline and a table header: only the value is read
    let q = apply_query(
        &default(),
        &pairs(&[("terrain.height", "0.03\n[arm]\nc1 = 5")]),
    );
    assert_eq!(q.scenario.arm.c1, default().arm.c1);
    assert!(q.applied.is_empty() || q.scenario.terrain.height == 0.03);
    let long_key = "a".repeat(10_000);
    let long_value = "1".repeat(10_000);
    let many: Vec<(String, String)> = (0..MAX_PAIRS + 3)
        .map(|_| ("terrain.height".to_string(), "0.05".to_string()))
        .chain([
            (long_key.clone(), "1".to_string()),
            ("arm.c1".to_string(), long_value),
        ])
        .collect();
    let q = apply_query(&default(), &many);
    assert_eq!(q.applied.len(), MAX_PAIRS);
    assert_eq!(q.refused.len(), 5);
    // messages quote at most 64 characters of a key or value
    assert!(q.refused.iter().all(|(g, _)| g.len() < 200));
    assert!(q.refused[0].1.to_string().contains("at most 256 settings"));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(600))]

    /// Arbitrary decoded pairs (any Unicode, keys near real ones): no panic, every pair is
    /// applied or refused, and the result validates and builds like any scenario.
    #[test]
    fn any_pairs_give_a_valid_scenario_and_one_verdict_each(
        raw in proptest::collection::vec(
            (prop_oneof![
                proptest::sample::select(registry::all().iter().map(|p| p.key.clone()).collect::<Vec<_>>()),
                "\\PC{0,12}",
                "[a-z_.0-9]{0,30}",
            ],
            prop_oneof![
                "-?[0-9]{1,4}(\\.[0-9]{0,4})?(e-?[0-9])?",
                "\\PC{0,16}",
                Just("nan".to_string()),
                Just("inf".to_string()),
                Just("[1, 2]".to_string()),
            ]),
            0..6,
        )
    ) {
        let base = default();
        let q = apply_query(&base, &raw);
        prop_assert_eq!(q.applied.len() + q.refused.len(), raw.len());
        // the result is a scenario the loader accepts as it is
        let again = Scenario::from_toml_str(&q.scenario.to_toml(), "again");
        prop_assert!(again.is_ok(), "{:?}", again.err());
        let _ = Model::build(&q.scenario, &presets::read_data);
    }
}
