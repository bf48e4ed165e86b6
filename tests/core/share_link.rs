//! The share link (docs/app.md, "Share and data"): the query built from a changed scenario,
//! decoded and applied to the preset with the core's `apply_query` (what the page does when the
//! link is opened), gives the identical scenario back.

use crate::support as common;
use mrarm_core::presets;
use mrarm_core::scenario::link::{link, parse_query, percent_encode, query_string};
use mrarm_core::scenario::query::apply_query;
use mrarm_core::Scenario;

fn default() -> Scenario {
    common::preset_scenario("default", &[])
}

/// Builds the link, decodes its query string as a browser would and applies it to the preset.
fn opened(s: &Scenario) -> (Scenario, String) {
    let l = link(s, &default());
    assert!(l.exact, "link not exact: left out {:?}", l.left_out);
    let q = l.query();
    let back = apply_query(&default(), &parse_query(&q));
    assert!(back.refused.is_empty(), "{q}: refused {:?}", back.refused);
    (back.scenario, q)
}

#[test]
fn a_changed_scenario_round_trips_through_its_link() {
    let s = common::preset_scenario(
        "default",
        &[
            "terrain.height=0.043",
            "arm.c1=8123.5",
            "control.current1=1.7",
            "control.current2=0.3",
            "sim.duration=6.5",
            "arm.m_c=5.25",
        ],
    );
    let (back, q) = opened(&s);
    assert_eq!(back, s, "{q}");
    for k in ["terrain.height=0.043", "arm.c1=8123.5", "sim.duration=6.5"] {
        assert!(q.contains(k), "{q} lacks {k}");
    }
    // only the keys that differ travel
    assert!(!q.contains("arm.c2"), "{q}");
}

#[test]
fn a_changed_damper_model_comes_before_its_parameters() {
    // the bouc-wen table's keys are refused while the table is still bingham: the link must put
    // the model first whatever the TOML order
    let mut s = common::preset_scenario("default", &["damper1.model=bouc-wen"]);
    s = s
        .with_overrides(&["damper1.alpha_a=12345.0".into()])
        .unwrap();
    let (back, q) = opened(&s);
    assert_eq!(back, s, "{q}");
    let model = q.find("damper1.model").unwrap();
    let alpha = q.find("damper1.alpha_a").unwrap();
    assert!(model < alpha, "{q}");
}

#[test]
fn every_preset_is_reachable_from_the_default_by_a_link_that_runs_the_same() {
    for p in presets::PRESETS {
        let s = Scenario::from_toml_str(p.text, p.name).unwrap();
        let l = link(&s, &default());
        // every preset differs from the default only in keys a query carries
        assert!(l.exact, "preset {}: left out {:?}", p.name, l.left_out);
        {
            let back = apply_query(&default(), &parse_query(&l.query()));
            // the automatic coupling becomes explicit (the run is the same); all else is equal
            let mut want = s.clone();
            want.sim.coupling = Some(s.sim.coupling_for(s.chassis.motion.is_some()));
            assert_eq!(back.scenario, want, "preset {}: {}", p.name, l.query());
            let a =
                mrarm_core::run::run(common::model_of(&back.scenario), false, &mut |_| {}).unwrap();
            let b = mrarm_core::run::run(common::model_of(&s), false, &mut |_| {}).unwrap();
            assert_eq!(
                a.summary, b.summary,
                "preset {}: the link's run differs",
                p.name
            );
        }
    }
}

#[test]
fn an_unchanged_scenario_has_an_empty_query() {
    let l = link(&default(), &default());
    assert!(
        l.exact && l.pairs.is_empty() && l.query().is_empty(),
        "{l:?}"
    );
}

#[test]
fn escapes_decode_to_the_same_text() {
    let pairs = vec![
        ("a.b".to_string(), "[1.5, 2, 3]".to_string()),
        ("name".to_string(), "\"x & y = z/ü\"".to_string()),
    ];
    let q = query_string(&pairs);
    assert!(!q[1..].contains(' ') && !q.contains('['), "{q}");
    assert_eq!(parse_query(&q), pairs);
    assert_eq!(percent_encode("a b+c"), "a%20b%2Bc");
}
