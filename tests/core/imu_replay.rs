//! Prescribed motion from an IMU log (issue 7, item 7): a recording with only `t, z_A, theta`
//! replays a chassis run; the hinge's horizontal motion is reconstructed from the pitch
//! (`x_A = v t + a_x (cos(theta) - 1) - a_z sin(theta)`, docs/model.md §3), so the replay's
//! rms and peak |dC| match the chassis run's within 0.5 %.

use crate::support as common;
use mrarm_core::run::run;
use mrarm_core::Model;

fn replay_error(coupling: &str, rate: &str) -> (f64, f64) {
    let o = [
        format!("sim.coupling=\"{coupling}\""),
        format!("sim.output_rate={rate}"),
    ];
    let refs: Vec<&str> = o.iter().map(|s| s.as_str()).collect();
    let chassis = run(common::preset_model("default", &refs), true, &mut |_| {}).unwrap();
    let mut csv = String::from("t,z_A,theta\n");
    for s in &chassis.samples {
        csv.push_str(&format!("{},{},{}\n", s.t, s.z_a, s.theta));
    }
    // the recorded motion drives the arm; the arm cannot push back on a recording
    let s = common::preset_scenario(
        "default",
        &[
            "sim.coupling=\"one-way\"",
            &format!("sim.output_rate={rate}"),
            "chassis.motion=\"imu.csv\"",
        ],
    );
    let model = Model::build(&s, &|_| Ok(csv.clone())).unwrap();
    let replay = run(model, true, &mut |_| {}).unwrap();
    // the reconstructed x_A is the chassis run's, measured from where the level hinge starts
    // (the chassis run's world x = 0 is at the CG, a_x behind it)
    let a_x = s.chassis.hinge[0];
    for (a, b) in chassis.samples.iter().zip(&replay.samples) {
        assert!(
            (a.x_a - a_x - b.x_a).abs() < 1e-6,
            "x_A {} vs {}",
            a.x_a,
            b.x_a
        );
    }
    assert!(
        replay.samples[0].x_a.abs() < 1e-12,
        "the level hinge starts at x = 0"
    );
    // the card's formula, from the replay's own pitch
    let ([ax, az], v) = (s.chassis.hinge, s.chassis.speed);
    for b in &replay.samples {
        let card = v * b.t + ax * (b.theta.cos() - 1.0) - az * b.theta.sin();
        assert!((b.x_a - card).abs() < 1e-12, "x_A {} vs {card}", b.x_a);
    }
    let (c, r) = (&chassis.summary, &replay.summary);
    assert!(c.peak_d_c > 0.005, "the step must shake the arm");
    (
        (r.rms_d_c / c.rms_d_c - 1.0).abs(),
        (r.peak_d_c / c.peak_d_c - 1.0).abs(),
    )
}

#[test]
fn replaying_t_z_theta_reproduces_the_chassis_run() {
    for coupling in ["one-way", "two-way"] {
        let (rms, peak) = replay_error(coupling, "500");
        eprintln!(
            "{coupling}: rms |dC| differs by {:.3} %, peak by {:.3} %",
            100.0 * rms,
            100.0 * peak
        );
        assert!(rms < 0.005 && peak < 0.005, "{coupling}: {rms} {peak}");
    }
}
