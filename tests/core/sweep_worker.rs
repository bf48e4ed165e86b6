//! The sweep workers' protocol (`mrarm_sweep_worker::message`), which the page's Web Workers run
//! in their own wasm module: a setup is kept, a point is answered with the core's metrics for it
//! (the same numbers as `point_metrics` called directly), an unknown job or a bad message with an
//! error, never a panic.

use crate::support as common;
use mrarm_core::analysis::sweep::point_metrics;
use mrarm_core::presets;
use mrarm_sweep_worker::message;
use serde_json::{json, Value};

fn setup(gen: u64, toml: &str, data: &[(&str, &str)], metrics: &[&str]) -> String {
    json!({"setup": {"gen": gen, "toml": toml, "data": data, "metrics": metrics}}).to_string()
}

fn point(gen: u64, i: usize, overrides: &[&str]) -> Value {
    let m = json!({"point": {"gen": gen, "i": i, "overrides": overrides}}).to_string();
    serde_json::from_str(&message(&m)).unwrap()
}

#[test]
fn a_point_gets_the_cores_metrics() {
    let toml = common::preset_text("default");
    let metrics = ["rms_dC", "F_zef"];
    assert_eq!(message(&setup(7, toml, &[], &metrics)), "");
    let overrides = ["terrain.height=0.04", "sim.duration=3"];
    let got = point(7, 3, &overrides);
    assert_eq!(got["gen"], 7);
    assert_eq!(got["i"], 3);
    let base = common::preset_scenario("default", &[]);
    let o: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let m: Vec<String> = metrics.iter().map(|s| s.to_string()).collect();
    let want = point_metrics(&base, &o, &m, &presets::read_data).unwrap();
    let values: Vec<f64> = got["values"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(values, want);
    assert!(values[0] > 1e-3 && values[1] > 0.0, "{values:?}");
}

#[test]
fn a_loaded_data_file_is_read_before_the_embedded_ones() {
    // a measured-motion preset whose motion file the user replaced: a still base
    let toml = common::preset_text("measured-motion");
    let mut still = String::from("t,z_A,theta\n");
    for k in 0..=100 {
        still.push_str(&format!("{},0,0\n", k as f64 * 0.1));
    }
    message(&setup(
        1,
        toml,
        &[("measured_motion.csv", &still)],
        &["rms_dC"],
    ));
    let quiet = point(1, 0, &["sim.duration=5"]);
    message(&setup(2, toml, &[], &["rms_dC"]));
    let measured = point(2, 0, &["sim.duration=5"]);
    let (q, m) = (
        quiet["values"][0].as_f64().unwrap(),
        measured["values"][0].as_f64().unwrap(),
    );
    assert!(q < 1e-9 && m > 1e-4, "still {q}, measured {m}");
}

#[test]
fn errors_are_answers() {
    let toml = common::preset_text("default");
    message(&setup(3, toml, &[], &["rms_dC"]));
    // a point of another job
    let other = point(4, 0, &[]);
    assert_eq!(other["error"], "the worker has no setup for this sweep");
    // a bad value names the key
    let bad = point(3, 1, &["arm.c1=-1"]);
    assert!(bad["error"].as_str().unwrap().contains("arm.c1"), "{bad}");
    // a bad scenario is reported with each point
    message(&setup(5, "[arm\nc1 = ", &[], &["rms_dC"]));
    let broken = point(5, 0, &[]);
    assert!(broken["error"]
        .as_str()
        .unwrap()
        .starts_with("the sweep's scenario"));
    // not JSON, or not a message
    for text in ["", "{", "{\"point\": 3}", "[1, 2]"] {
        let v: Value = serde_json::from_str(&message(text)).unwrap();
        assert_eq!(v["gen"], -1, "{text}");
        assert!(v["error"].is_string(), "{text}");
    }
}
