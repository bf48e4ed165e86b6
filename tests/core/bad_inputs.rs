//! Bad input is an error that names the culprit, never a panic (docs/contributing.md §5).

use crate::support as common;

use common::preset_model;
use mrarm_core::{Model, Scenario, SimError};

fn err_of(text: &str, overrides: &[&str], files: &[(&str, &str)]) -> String {
    let o: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let read = |p: &str| -> Result<String, SimError> {
        files
            .iter()
            .find(|f| f.0 == p)
            .map(|f| f.1.to_string())
            .ok_or_else(|| SimError::Data {
                file: p.into(),
                line: None,
                message: "cannot read: no such file".into(),
            })
    };
    let result = Scenario::from_toml_with_overrides(text, "bad.toml", &o)
        .and_then(|s| Model::build(&s, &read));
    match result {
        Ok(_) => panic!("accepted: {text} {overrides:?}"),
        Err(e) => e.to_string(),
    }
}

fn default_with(overrides: &[&str]) -> String {
    err_of(common::preset_text("default"), overrides, &[])
}

/// The message names `key` with exactly `value` as the rejected value.
fn assert_rejects(msg: &str, key: &str, value: &str) {
    let expect = format!("`{key}`: {value} (allowed:");
    assert!(
        msg.contains(&expect),
        "message `{msg}` does not reject `{key}` = {value}"
    );
}

fn assert_names(msg: &str, parts: &[&str]) {
    for p in parts {
        assert!(msg.contains(p), "message `{msg}` does not name `{p}`");
    }
}

#[test]
fn unknown_key_in_a_file_names_key_and_line() {
    let msg = err_of("[terrain]\nheigth = 0.08\n", &[], &[]);
    assert_names(&msg, &["bad.toml", "heigth", "line 2"]);
}

#[test]
fn unknown_table_is_refused() {
    assert_names(&err_of("[chasis]\nspeed = 1.0\n", &[], &[]), &["chasis"]);
}

#[test]
fn wrong_type_names_the_key() {
    assert_names(
        &err_of("[chassis]\nmass = \"heavy\"\n", &[], &[]),
        &["mass", "line 2"],
    );
}

#[test]
fn negative_mass() {
    assert_names(
        &default_with(&["chassis.mass=-5"]),
        &["chassis.mass", "-5", "0 < value"],
    );
    assert_rejects(&default_with(&["chassis.mass=-5"]), "chassis.mass", "-5");
}

#[test]
fn zero_gap() {
    let msg = default_with(&["damper1.gap=0"]);
    assert_rejects(&msg, "damper1.gap", "0");
    assert_names(&msg, &["0 < value <= 0.01 m"]);
}

#[test]
fn rod_wider_than_piston() {
    assert_names(
        &default_with(&["damper2.rod_radius=0.02"]),
        &["damper2.rod_radius", "0.02", "piston_radius"],
    );
}

#[test]
fn zero_duration() {
    let msg = default_with(&["sim.duration=0"]);
    assert_rejects(&msg, "sim.duration", "0");
    assert_names(&msg, &["0 < value <= 3600 s"]);
}

#[test]
fn nan_in_a_file() {
    assert_rejects(&err_of("[arm]\nc1 = nan\n", &[], &[]), "arm.c1", "NaN");
}

#[test]
fn infinite_stiffness() {
    assert_rejects(&default_with(&["arm.c2=inf"]), "arm.c2", "inf");
}

#[test]
fn unknown_damper_model() {
    assert_names(
        &default_with(&["damper1.model=magic"]),
        &["magic", "bingham"],
    );
}

#[test]
fn unknown_fluid() {
    assert_names(
        &default_with(&["damper1.fluid=\"honey\""]),
        &["damper1.fluid", "honey", "MRF-132DG"],
    );
}

#[test]
fn current_above_the_driver_limit() {
    assert_names(
        &default_with(&["control.current1=3"]),
        &["control.current1", "3", "i_max"],
    );
}

#[test]
fn unknown_override_key() {
    assert_names(
        &default_with(&["terrain.heigth=0.08"]),
        &["terrain.heigth=0.08", "heigth"],
    );
}

#[test]
fn override_without_equals() {
    assert_names(
        &default_with(&["terrain.height"]),
        &["terrain.height", "KEY=VALUE"],
    );
}

#[test]
fn unknown_iso_class() {
    assert_names(
        &default_with(&["terrain.profile=iso8608", "terrain.class=\"Z\""]),
        &["terrain.class", "Z", "\"A\""],
    );
}

#[test]
fn one_wheel_station() {
    assert_names(
        &default_with(&["chassis.wheel_x=[0.1]"]),
        &["chassis.wheel_x", "2 to 12"],
    );
}

#[test]
fn arm_far_outside_the_wheelbase_has_no_equilibrium() {
    assert_names(
        &default_with(&["chassis.hinge=[3.0, 0.2]", "arm.m_c=200"]),
        &["no static equilibrium", "chassis.wheel_x"],
    );
}

#[test]
fn missing_profile_file() {
    let msg = default_with(&["terrain.profile=file", "terrain.path=\"nowhere.csv\""]);
    assert_names(&msg, &["nowhere.csv", "cannot read"]);
}

#[test]
fn malformed_profile_csv_names_the_line() {
    let text = "[terrain]\nprofile = \"file\"\npath = \"road.csv\"\n";
    let msg = err_of(text, &[], &[("road.csv", "x,z\n0,0\n1,abc\n")]);
    assert_names(&msg, &["road.csv", "line 3", "abc"]);
}

#[test]
fn profile_x_must_increase() {
    let text = "[terrain]\nprofile = \"file\"\npath = \"road.csv\"\n";
    let msg = err_of(text, &[], &[("road.csv", "x,z\n0,0\n2,0.01\n1,0\n")]);
    assert_names(&msg, &["road.csv", "line 4", "increase"]);
}

#[test]
fn motion_csv_without_theta_column() {
    let text = "[chassis]\nmotion = \"m.csv\"\n[sim]\nduration = 1.0\n";
    let msg = err_of(text, &[], &[("m.csv", "t,z_A\n0,0\n1,0\n2,0\n3,0\n")]);
    assert_names(&msg, &["m.csv", "theta"]);
}

#[test]
fn motion_shorter_than_the_run() {
    let text = "[chassis]\nmotion = \"m.csv\"\n[sim]\nduration = 10.0\n";
    let msg = err_of(
        text,
        &[],
        &[("m.csv", "t,z_A,theta\n0,0,0\n1,0,0\n2,0,0\n3,0,0\n")],
    );
    assert_names(&msg, &["m.csv", "sim.duration"]);
}

#[test]
fn two_way_with_prescribed_motion() {
    let msg = err_of(
        "[sim]\ncoupling = \"two-way\"\n[chassis]\nmotion = \"m.csv\"\n",
        &[],
        &[],
    );
    assert_names(&msg, &["sim.coupling", "one-way"]);
}

#[test]
fn a_step_beyond_the_stability_limit_is_refused() {
    assert_names(
        &default_with(&["sim.dt=0.002", "chassis.track_stiffness=1e9"]),
        &["sim.dt", "0.002", "at most"],
    );
}

#[test]
fn a_diverging_run_stops_with_a_clear_error() {
    // a Bouc-Wen damper with a hundred times the published gamma and beta: in motion its
    // evolutionary variable is far too stiff for a fixed 1 ms step (the automatic step follows it)
    let model = preset_model(
        "default",
        &[
            "sim.dt=0.001",
            "damper1.model=bouc-wen",
            "damper1.gamma=3.63e8",
            "damper1.beta=3.63e8",
        ],
    );
    let e = mrarm_core::run(model, false, &mut |_| {}).unwrap_err();
    assert!(matches!(e, SimError::Diverged { .. }), "{e}");
    assert_names(&e.to_string(), &["diverged at t =", "sim.dt"]);
}

#[test]
fn a_robot_that_tips_over_ends_with_its_own_error() {
    // the sliders' heaviest arm (92 kg at B and C) pitches the hull over after the step; the
    // default arm (the same step) stays within a few degrees
    let heavy = ["arm.m_b=34.6", "arm.m_c=39.4", "arm.payload=18.6"];
    let run = |o: &[&str]| mrarm_core::run(preset_model("default", o), true, &mut |_| {});
    let e = run(&heavy).unwrap_err();
    let SimError::TippedOver { t, pitch, limit } = e else {
        panic!("not a tip-over: {e}");
    };
    assert_eq!(limit, mrarm_core::run::MAX_PITCH);
    assert!(
        pitch.abs() > limit && pitch.abs() < 0.6,
        "pitch {pitch} rad"
    );
    assert!(
        t > 1.5 && t < 8.0,
        "tipped at {t} s, before the step or after the run"
    );
    assert_names(
        &e.to_string(),
        &[
            "tips over at t =",
            "29 degrees",
            "terrain.height",
            "arm.m_b",
        ],
    );
    let fine = run(&[]).unwrap();
    let most = fine
        .samples
        .iter()
        .map(|s| s.theta.abs())
        .fold(0.0, f64::max);
    assert!(
        most > 0.005 && most < 0.2,
        "default arm: largest pitch {most} rad"
    );
}

#[test]
fn a_step_higher_than_the_wheel_radius() {
    assert_names(
        &default_with(&["terrain.height=0.08"]),
        &["terrain.height", "0.08", "wheel_radius"],
    );
}

#[test]
fn a_model_too_stiff_for_the_smallest_step_names_the_stiff_key() {
    let msg = default_with(&["chassis.wheel_mass=1e-5"]);
    assert_rejects(&msg, "chassis.wheel_mass", "0.00001");
    assert_names(&msg, &["too stiff", "1e-6 s"]);
    // the regularised sign near rest (without the elastic-plastic element) is a stiff dashpot
    let msg = default_with(&[
        "damper2.preyield_stiffness=0",
        "damper2.smooth_velocity=1e-9",
    ]);
    assert_rejects(&msg, "damper2.smooth_velocity", "0.000000001");
}

#[test]
fn a_road_grid_too_large_is_refused_with_its_estimate() {
    let msg = default_with(&["chassis.wheel_radius=1e-6", "terrain.profile=iso8608"]);
    assert_rejects(&msg, "chassis.wheel_radius", "0.000001");
    assert_names(&msg, &["road nodes", "this needs 1.54e8"]);
}

#[test]
fn too_many_steps_are_refused_before_running() {
    let msg = default_with(&["sim.duration=3600", "chassis.wheel_mass=0.01"]);
    assert_rejects(&msg, "sim.duration", "3600");
    assert_names(&msg, &["integration steps", "shorten the run"]);
}

#[test]
fn a_run_that_would_keep_too_many_samples_is_refused() {
    let model = preset_model("default", &["sim.duration=600", "sim.output_rate=10000"]);
    let e = mrarm_core::run(model, true, &mut |_| {})
        .unwrap_err()
        .to_string();
    assert_rejects(&e, "sim.output_rate", "10000");
    assert_names(&e, &["kept in memory", "--out"]);
}

#[test]
fn a_very_deep_key_is_refused_without_overflowing() {
    let deep = format!("{}=1", vec!["a"; 100_000].join("."));
    assert_names(&default_with(&[&deep]), &["at most 4 parts"]);
}

#[test]
fn a_state_that_leaves_its_range_is_named_in_the_error() {
    // the driver checks every step's state in one pass and names the first reason it finds (a
    // NaN set by hand has reached every slot after one step: the first slot is named)
    let model = preset_model("default", &[]);
    let lay = model.layout;
    let cases: [(usize, f64, &str); 5] = [
        (lay.wheel + 2, f64::NAN, "(hull heave z is not finite)"),
        (lay.hull_rate, f64::INFINITY, "is not finite"),
        (lay.arm, 1.2, "q1 beyond 1 rad at "),
        // the elbow thrown this fast throws the shoulder out of range in the same step
        (lay.arm + 1, -1.2, " beyond 1 rad at "),
        (lay.hull + 1, 0.6, "theta beyond 0.5 rad"),
    ];
    // the arm's cases on a hull that the arm does not move, so that the joint is the first
    // reason the step finds
    let model_one_way = preset_model("default", &["sim.coupling=one-way"]);
    for (slot, value, expected) in cases {
        let arm = slot == lay.arm || slot == lay.arm + 1;
        let m = if arm { &model_one_way } else { &model };
        let mut sim = mrarm_core::Simulation::new(m.clone());
        sim.state.y[slot] = value;
        // past the limit at a rate no falling robot or swinging arm reaches: an integration
        // blowing up
        if slot == lay.hull + 1 {
            sim.state.y[lay.hull_rate + 1] = 50.0;
        } else if arm {
            sim.state.y[slot + 2] = 2000.0 * value.signum();
        }
        let e = sim.advance(0.01, &mut |_| {}).unwrap_err();
        assert!(matches!(e, SimError::Diverged { .. }), "{expected}: {e}");
        assert_names(&e.to_string(), &[expected]);
    }
}

#[test]
fn an_arm_that_swings_out_of_range_ends_with_its_own_error() {
    // a joint past the small-oscillation model's 1 rad at the rate of a swinging arm is the
    // physics leaving the model, said as such with the keys that keep it in range
    let model = preset_model("default", &[]);
    let lay = model.layout;
    for (joint, keys) in [(1, ["arm.c1", "arm.b1"]), (2, ["arm.c2", "arm.b2"])] {
        let mut sim = mrarm_core::Simulation::new(model.clone());
        let slot = lay.arm + joint - 1;
        sim.state.y[slot] = 1.05;
        sim.state.y[slot + 2] = 6.0;
        let e = sim.advance(0.01, &mut |_| {}).unwrap_err();
        let SimError::ArmOutOfRange {
            t,
            joint: j,
            deviation,
            limit,
            keys: named,
        } = e
        else {
            panic!("joint {joint}: not an arm out of range: {e}");
        };
        assert_eq!(j, joint);
        assert_eq!(named, keys);
        assert!(
            deviation > limit && limit == 1.0,
            "{deviation} rad, limit {limit}"
        );
        assert!(t < 0.01, "ended at t = {t} s");
        let text = e.to_string();
        assert_names(
            &text,
            &[&format!("joint q{joint}"), keys[0], keys[1], "arm.payload"],
        );
        assert!(!text.contains("sim.dt"), "no numerical advice: {text}");
    }
}
