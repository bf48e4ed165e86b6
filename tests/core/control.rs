//! Control laws (docs/model.md §7): each law alone, in closed loop, and passivity.

use crate::support as common;
use mrarm_control::laws::{
    desired_force, is_dissipative, pulse, DamperView, Gains, Law, Switching,
};
use mrarm_core::run::run;

use mrarm_core::Simulation;

const G: Gains = Gains {
    switching: Switching::Continuous,
    skyhook: 40.0,
    groundhook: 30.0,
    alpha: 0.25,
};

fn view(rate: f64, upper: f64, lower: f64) -> DamperView {
    DamperView {
        rate,
        lever: 0.2,
        upper,
        lower,
        feedback: 0.0,
    }
}

#[test]
fn skyhook_damps_only_when_absolute_and_relative_rates_agree() {
    // Karnopp: F = c_sky * upper / lever when upper and the damper's rate agree in sign
    assert!(
        (desired_force(Law::Skyhook, &G, &view(0.1, 0.5, 0.2)) - 40.0 * 0.5 / 0.2).abs() < 1e-12
    );
    assert_eq!(desired_force(Law::Skyhook, &G, &view(-0.1, 0.5, 0.2)), 0.0);
    assert!((desired_force(Law::Skyhook, &G, &view(-0.1, -0.5, 0.2)) + 100.0).abs() < 1e-12);
}

#[test]
fn groundhook_damps_the_body_below() {
    // the damper pushes the lower body with +R lever: R = -c_gnd * lower / lever when that opposes it
    assert!(
        (desired_force(Law::Groundhook, &G, &view(0.1, 0.0, -0.4)) - 30.0 * 0.4 / 0.2).abs()
            < 1e-12
    );
    assert_eq!(
        desired_force(Law::Groundhook, &G, &view(0.1, 0.0, 0.4)),
        0.0
    );
}

#[test]
fn hybrid_blends_skyhook_and_groundhook() {
    let v = view(0.1, 0.5, -0.4);
    let sky = desired_force(Law::Skyhook, &G, &v);
    let gnd = desired_force(Law::Groundhook, &G, &v);
    assert!((desired_force(Law::Hybrid, &G, &v) - (0.25 * sky + 0.75 * gnd)).abs() < 1e-12);
}

#[test]
fn feedback_asks_for_the_force_that_cancels_the_deviation_and_is_clipped_when_not_dissipative() {
    // the law wants -2 N m on the joint; tau = -R lever gives R = 10 N
    let v = DamperView {
        feedback: -2.0,
        ..view(0.05, 0.0, 0.0)
    };
    let f = desired_force(Law::Feedback, &G, &v);
    assert!((f - 10.0).abs() < 1e-12);
    assert!(is_dissipative(f, 0.05));
    assert!(
        !is_dissipative(f, -0.05),
        "a force along the motion would add energy"
    );
}

#[test]
fn pulse_law_makes_pulses_of_the_set_width_and_period() {
    let on: usize = (0..1000)
        .filter(|k| pulse((*k as f64 + 0.5) * 1e-3, 2.0, 0.1, 0.03) > 0.0)
        .count();
    assert_eq!(on, 300);
    assert_eq!(pulse(0.105, 2.0, 0.1, 0.03), 2.0);
    assert_eq!(pulse(0.135, 2.0, 0.1, 0.03), 0.0);
}

#[test]
fn every_law_keeps_currents_in_range_and_dampers_dissipative() {
    for law in [
        "constant",
        "skyhook",
        "groundhook",
        "hybrid",
        "feedback",
        "pulse",
    ] {
        for switching in ["on-off", "continuous"] {
            let l = format!("control.law={law}");
            let s = format!("control.switching={switching}");
            let model = common::preset_model(
                "default",
                &[&l, &s, "control.noise_rate=0.01", "control.delay=0.002"],
            );
            // the most that the pre-yield springs can store and give back [J]
            let stored: Vec<f64> = model
                .dampers
                .iter()
                .map(|d| match d.kind.bingham() {
                    Some(b) if b.preyield_stiffness > 0.0 => {
                        let eta = b.fluid.viscosity_40;
                        let tau = b.fluid.yield_stress(b.field(2.0));
                        let hold = b.yield_force(0.0, eta, tau) + b.seal_friction;
                        hold * hold / (2.0 * b.preyield_stiffness)
                    }
                    _ => 0.0,
                })
                .collect();
            let r = run(model, true, &mut |_| {}).unwrap();
            let mut most = [0.0f64; 2];
            for x in &r.samples {
                for k in 0..2 {
                    assert!(
                        x.i[k] >= -1e-12 && x.i[k] <= 2.0 + 1e-12,
                        "{law}: current {}",
                        x.i[k]
                    );
                    // the damper never gives back more energy than its springs store
                    assert!(
                        x.energy[k] >= most[k] - stored[k] - 1e-12,
                        "{law}/{switching}: damper {} returned energy",
                        k + 1
                    );
                    most[k] = most[k].max(x.energy[k]);
                }
            }
            assert!(r.summary.energy_1 > 0.0);
        }
    }
}

#[test]
fn skyhook_switches_in_closed_loop() {
    let model = common::preset_model("default", &["control.law=skyhook", "sim.duration=4"]);
    let r = run(model, true, &mut |_| {}).unwrap();
    let on = r.samples.iter().filter(|s| s.i[0] > 1.9).count();
    let off = r.samples.iter().filter(|s| s.i[0] < 0.1).count();
    assert!(on > 50 && off > 50, "on {on}, off {off} samples");
}

#[test]
fn feedback_beats_passive_off_on_the_default_bump() {
    let rms = |o: &[&str]| {
        run(common::preset_model("default", o), false, &mut |_| {})
            .unwrap()
            .summary
            .rms_d_c
    };
    let off = rms(&["control.current1=0", "control.current2=0"]);
    let fb = rms(&["control.law=feedback"]);
    // two-way coupling (the default): about 30 % better than passive off
    assert!(fb < 0.8 * off, "feedback {fb} m vs passive off {off} m");
}

#[test]
fn sensor_delay_shifts_a_ramp_by_exactly_its_whole_samples() {
    use mrarm_core::parts::control::{Controller, Sensors};
    use mrarm_core::scenario::Control;
    for (delay, samples) in [(0.0, 0usize), (0.005, 5), (0.0054, 5), (0.0126, 13)] {
        let ctrl = Controller::from_config(&Control {
            delay,
            sample_rate: 1000.0,
            ..Control::default()
        });
        let mut mem = ctrl.memory();
        for n in 0usize..40 {
            let ramp = 1e-3 * n as f64;
            let truth = Sensors {
                t: ramp,
                q: [ramp, -ramp],
                pitch_rate: 2.0 * ramp,
                ..Sensors::default()
            };
            let seen = ctrl.measure(&truth, &mut mem);
            // until the delay line is full the first reading stands in
            let expect = 1e-3 * n.saturating_sub(samples) as f64;
            assert_eq!(seen.q, [expect, -expect], "delay {delay} s, sample {n}");
            assert_eq!(seen.pitch_rate, 2.0 * expect);
        }
    }
}

#[test]
fn sensor_delay_shifts_the_command_by_whole_samples() {
    let run_with = |delay: &str| {
        let d = format!("control.delay={delay}");
        let mut sim = Simulation::new(common::preset_model(
            "default",
            &["control.law=skyhook", &d, "sim.output_rate=1000"],
        ));
        let mut i = vec![];
        sim.advance(3.0, &mut |s| i.push(s.i[0])).unwrap();
        i
    };
    let (now, late) = (run_with("0"), run_with("0.01"));
    assert_ne!(now, late);
}

#[test]
fn rates_of_rounding_size_are_rest() {
    use mrarm_control::laws::REST_RATE;
    // a standing robot's joints move by about 1e-19 rad: no law asks for a force then
    let still = view(3e-19, -2e-18, 1e-18);
    for law in [Law::Skyhook, Law::Groundhook, Law::Hybrid] {
        assert_eq!(desired_force(law, &G, &still), 0.0, "{law:?}");
    }
    assert!(!is_dissipative(1.0, 0.5 * REST_RATE));
    assert!(!is_dissipative(-1.0, -0.5 * REST_RATE));
    // just beyond the floor the laws act as before
    let slow = view(10.0 * REST_RATE, 20.0 * REST_RATE, 0.0);
    assert!(desired_force(Law::Skyhook, &G, &slow) > 0.0);
    assert!(is_dissipative(1.0, 2.0 * REST_RATE));
}

/// The summary of a default-preset run with `law` and `extra` overrides.
fn law_summary(law: &str, extra: &[&str]) -> mrarm_core::run::metrics::Summary {
    let mut o = vec![law];
    o.extend_from_slice(extra);
    run(common::preset_model("default", &o), false, &mut |_| {})
        .unwrap()
        .summary
}

#[test]
fn no_law_spends_current_while_the_robot_stands_still() {
    // the first 2 s are the flat approach (the front station meets the step at about 2.5 s);
    // before the rest floor, on-off skyhook spent 31 W there on rounding noise
    for law in [
        "control.law=skyhook",
        "control.law=groundhook",
        "control.law=hybrid",
        "control.law=feedback",
    ] {
        for switching in ["control.switching=on-off", "control.switching=continuous"] {
            let s = law_summary(law, &[switching, "sim.duration=2"]);
            assert_eq!(s.coil_power, 0.0, "{law} {switching}");
        }
    }
}

#[test]
fn on_off_laws_do_not_hang_on_the_last_bit() {
    // one unit in the last place of the hull's mass changes the rounding of the static
    // equilibrium, and so the noise a standing robot moves by; before the rest floor the on-off
    // skyhook's coil power on the flat approach went from 31.2 W to 22.3 W with it
    for law in [
        "control.law=skyhook",
        "control.law=groundhook",
        "control.law=hybrid",
        "control.law=feedback",
    ] {
        let a = law_summary(law, &["chassis.mass=180"]);
        let b = law_summary(law, &["chassis.mass=180.00000000000003"]);
        let close = |x: f64, y: f64| (x - y).abs() <= 1e-9 * x.abs().max(y.abs()).max(1e-12);
        assert!(
            close(a.coil_power, b.coil_power),
            "{law}: {} W vs {} W",
            a.coil_power,
            b.coil_power
        );
        assert!(
            close(a.rms_d_c, b.rms_d_c),
            "{law}: {} vs {}",
            a.rms_d_c,
            b.rms_d_c
        );
        assert!(close(a.residual_d_c, b.residual_d_c), "{law}");
    }
}
