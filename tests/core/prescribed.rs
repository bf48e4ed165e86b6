//! A run driven by prescribed motion equal to a chassis run's own `z_A, theta` reproduces that
//! run's arm response; and the same inputs give the same bytes.

use crate::support as common;
use mrarm_core::run::run;
use mrarm_core::Model;

#[test]
fn prescribed_motion_reproduces_the_chassis_runs_arm_response() {
    let chassis = run(
        common::preset_model("default", &["sim.output_rate=2000", "sim.coupling=one-way"]),
        true,
        &mut |_| {},
    )
    .unwrap();
    let mut csv = String::from("t,z_A,theta,x_A\n");
    for s in &chassis.samples {
        csv.push_str(&format!("{},{},{},{}\n", s.t, s.z_a, s.theta, s.x_a));
    }
    let s = common::preset_scenario(
        "default",
        &[
            "chassis.motion=\"recorded.csv\"",
            "sim.coupling=one-way",
            "sim.output_rate=2000",
        ],
    );
    let model = Model::build(&s, &|_| Ok(csv.clone())).unwrap();
    let replay = run(model, true, &mut |_| {}).unwrap();
    assert_eq!(chassis.samples.len(), replay.samples.len());
    let peak = chassis
        .samples
        .iter()
        .map(|s| s.d_c_abs())
        .fold(0.0, f64::max);
    assert!(peak > 0.01, "the step must shake the arm");
    let mut worst: f64 = 0.0;
    for (a, b) in chassis.samples.iter().zip(&replay.samples) {
        assert!((a.z_a - b.z_a).abs() < 1e-9 && (a.theta - b.theta).abs() < 1e-9);
        worst = worst.max((a.d_c[0] - b.d_c[0]).hypot(a.d_c[1] - b.d_c[1]));
    }
    // splines through 2 kHz samples of a motion with a kink at the step edge
    assert!(
        worst < 0.02 * peak,
        "worst |dC| difference {worst} m against peak {peak} m"
    );
    let rel = (chassis.summary.rms_d_c - replay.summary.rms_d_c).abs() / chassis.summary.rms_d_c;
    assert!(rel < 0.01, "rms_dC differs by {:.2} %", rel * 100.0);
}

#[test]
fn same_inputs_give_the_same_bytes() {
    let a = run(
        common::preset_model("rough-road", &["sim.duration=3"]),
        true,
        &mut |_| {},
    )
    .unwrap();
    let b = run(
        common::preset_model("rough-road", &["sim.duration=3"]),
        true,
        &mut |_| {},
    )
    .unwrap();
    let columns = mrarm_core::plant::robot::columns(5);
    let bytes = |r: &mrarm_core::RunResult| {
        r.samples
            .iter()
            .flat_map(|s| s.values_of(&columns))
            .flat_map(|v| v.to_bits().to_le_bytes())
            .collect::<Vec<u8>>()
    };
    assert_eq!(bytes(&a), bytes(&b));
    assert!(a.summary.rms_d_c > 0.0);
}
