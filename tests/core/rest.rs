//! A state at rest on level road holds through its steps (`integrator::REST_LEVEL`): the road's
//! and the track pad's level stretches, which steps hold, and that holding changes no output.

use crate::support as common;
use common::preset_model;
use mrarm_core::road::track_pad::TrackPad;
use mrarm_core::road::{Rect, Road};
use mrarm_core::run::run;
use mrarm_core::{Model, Simulation};

/// Every output sample and every metric of `model` run with its rest held and integrated, and
/// the number of steps held.
fn held_and_integrated(model: &Model) -> u64 {
    // RK4 alone in both: an integrated rest would take exponential steps (the dampers hold),
    // whose linearisations then fall at other instants than the held run's, moving the outputs
    // by 1e-8 of their range (tests/core/exponential.rs checks those against the reference)
    let mut model = model.clone();
    model.exponential = false;
    let model = &model;
    let mut integrated = model.clone();
    integrated.hold_rest = false;
    let a = run(model.clone(), true, &mut |_| {}).expect("runs");
    let b = run(integrated, true, &mut |_| {}).expect("runs");
    let columns = model.plant.columns(model);
    assert_eq!(a.samples.len(), b.samples.len());
    for c in &columns {
        let scale = b
            .samples
            .iter()
            .map(|s| c.value(s).abs())
            .fold(0.0, f64::max);
        let worst = a
            .samples
            .iter()
            .zip(&b.samples)
            .map(|(x, y)| (c.value(x) - c.value(y)).abs())
            .fold(0.0, f64::max);
        assert!(
            worst <= 1e-9 * scale + 1e-15,
            "{}: held and integrated differ by {worst:e} (range {scale:e})",
            c.name
        );
    }
    let (sa, sb) = (
        serde_json::to_value(&a.summary).unwrap(),
        serde_json::to_value(&b.summary).unwrap(),
    );
    for (k, vb) in sb.as_object().unwrap() {
        if let (Some(x), Some(y)) = (sa[k].as_f64(), vb.as_f64()) {
            assert!(
                (x - y).abs() <= 1e-9 * y.abs() + 1e-15,
                "{k}: held {x} integrated {y}"
            );
        }
    }
    let mut sim = Simulation::new(model.clone());
    sim.advance(model.scenario.sim.duration, &mut |_| {})
        .expect("runs");
    sim.rest_steps()
}

#[test]
fn the_default_robot_holds_its_approach_and_nothing_it_outputs_changes() {
    let m = preset_model("default", &[]);
    let held = held_and_integrated(&m);
    // the front pad's edge reaches the wheel's envelope of the step at
    // start - r - l_p / 2; until then every 2 ms step holds
    let s = &m.scenario;
    let front = s.chassis.wheel_x.iter().cloned().fold(f64::MIN, f64::max);
    let reach = s.terrain.start - s.chassis.wheel_radius - s.chassis.track_pad_length / 2.0;
    let steps = (reach - front) / s.chassis.speed / m.dt;
    assert!(
        (held as f64 - steps).abs() <= 3.0,
        "{held} steps held, about {steps:.0} expected"
    );
}

#[test]
fn switching_laws_and_the_two_mass_oscillator_hold_their_approach_alike() {
    for law in ["skyhook", "groundhook", "feedback"] {
        let m = preset_model(
            "default",
            &[&format!("control.law={law}"), "sim.duration=4"],
        );
        assert!(held_and_integrated(&m) > 1000, "{law}");
    }
    // the rigid wheel's envelope: level until the wheel's reach meets the step, or, tabulated,
    // until the envelope leaves zero (within a node, r / 20)
    for profile in ["step", "sine"] {
        let m = preset_model("quarter-car", &[&format!("terrain.profile={profile}")]);
        let held = held_and_integrated(&m);
        let (s, r) = (&m.scenario, m.scenario.quarter_car.wheel_radius);
        let (level_until, node) = if profile == "step" {
            (s.terrain.start - r, 0.0)
        } else {
            let rises = (0..)
                .map(|i| i as f64 * 1e-5)
                .find(|&x| m.road.envelope(x, r) != (0.0, 0.0))
                .unwrap();
            (rises, r / 20.0)
        };
        let per_step = s.quarter_car.speed * m.dt;
        let steps = level_until / per_step;
        assert!(
            (held as f64 - steps).abs() <= 2.0 + node / per_step,
            "{profile}: {held} steps held, about {steps:.0} expected"
        );
    }
}

#[test]
fn a_moving_arm_a_tabulated_road_or_a_prescribed_motion_is_never_held() {
    // 1e-9 rad/s on the shoulder, a thousand times the rest level, on flat road: the arm's
    // damping (a decay of about 0.3 1/s) does not bring it to rest within the second
    let m = preset_model("default", &["terrain.profile=flat", "sim.duration=1"]);
    let mut sim = Simulation::new(m.clone());
    sim.state.y[m.layout.arm + 2] = 1e-9;
    sim.advance(1.0, &mut |_| {}).expect("runs");
    assert_eq!(sim.rest_steps(), 0);
    // the same robot left alone holds every step
    let mut sim = Simulation::new(m.clone());
    sim.advance(1.0, &mut |_| {}).expect("runs");
    assert_eq!(sim.rest_steps() as f64, (1.0 / m.dt).round());
    for (preset, overrides) in [
        ("default", ["terrain.profile=sine", "terrain.start=-5"]),
        (
            "measured-motion",
            ["sim.duration=1", "control.law=constant"],
        ),
    ] {
        let m = preset_model(preset, &overrides);
        let mut sim = Simulation::new(m.clone());
        sim.advance(1.0, &mut |_| {}).expect("runs");
        assert_eq!(sim.rest_steps(), 0, "{preset} {overrides:?}");
    }
}

#[test]
fn the_track_pad_is_level_only_where_the_step_is_out_of_its_reach() {
    let (r, pad) = (0.07, 0.1);
    let road = Road::Rects(vec![Rect {
        x0: 2.0,
        x1: 2.25,
        h: 0.06,
    }]);
    let track = TrackPad::build(&road, r, (pad, "pad"), -1.0, 6.0).unwrap();
    let reach = 2.0 - r - pad / 2.0;
    let dx = 1e-3;
    assert!(track.level_between(&road, -5.0, reach - dx));
    assert!(!track.level_between(&road, reach - dx, reach + dx));
    assert!(!track.level_between(&road, 0.0, 3.0));
    let beyond = 2.25 + r + pad / 2.0;
    assert!(track.level_between(&road, beyond + dx, 9.0));
    assert!(!track.level_between(&road, beyond - 2.0 * dx, beyond));
    // wherever a stretch is claimed level, the station feels one height and no slope
    for i in 0..=4000 {
        let x = -0.5 + i as f64 * 1e-3;
        if track.level_between(&road, x, x + 1e-3) {
            let here = track.at(&road, x);
            assert_eq!(here.1, 0.0, "x = {x}");
            for f in [0.25e-3, 0.5e-3, 1e-3] {
                assert_eq!(track.at(&road, x + f), here, "x = {x} + {f}");
            }
        }
    }
    // the rigid wheel: exactly up to its reach
    let rigid = TrackPad::build(&road, r, (0.0, "pad"), -1.0, 6.0).unwrap();
    assert!(rigid.level_between(&road, 0.0, 2.0 - r - 1e-9));
    assert!(!rigid.level_between(&road, 0.0, 2.0 - r + 1e-9));
    assert!(rigid.level_between(&road, 2.25 + r + 1e-9, 4.0));
    assert!(!rigid.level_between(&road, 1.0, 0.5));
    assert!(!rigid.level_between(&road, f64::NAN, 0.5));
}

#[test]
fn a_held_evaluation_moved_along_the_road_is_a_fresh_one() {
    use mrarm_core::plant::{rhs, Probe};
    use mrarm_core::state::MAX_STATES;
    for preset in ["default", "quarter-car", "full-current"] {
        let m = preset_model(preset, &[]);
        let y = m.initial_state();
        let eval = |t: f64| {
            let (mut dy, mut p) = ([0.0; MAX_STATES], Probe::default());
            rhs(&m, t, &y.y, y.command, &mut dy, &mut p);
            (dy, p)
        };
        let (dy0, mut p0) = eval(0.25);
        for t in [0.5, 1.0, 1.5] {
            assert!(m.plant.input_level(&m, 0.25, t), "{preset}");
            let (dy, p) = eval(t);
            assert_eq!(dy, dy0, "{preset} at {t} s");
            m.plant.probe_moved_to(&m, t, &mut p0);
            assert_eq!(p0, p, "{preset} at {t} s");
        }
    }
}

#[test]
fn a_held_sample_moved_along_the_road_is_a_fresh_one() {
    // a held state's samples come from its first evaluation moved along the road
    // (`Plant::probe_moved_to`): each must be, to the bit, the sample of a fresh evaluation there
    for preset in ["default", "quarter-car", "full-current"] {
        let m = preset_model(preset, &[]);
        let mut sim = Simulation::new(m.clone());
        let mut last = None;
        for t in [0.1, 0.5, 1.0, 1.5] {
            sim.advance(t, &mut |s| last = Some(*s)).expect("runs");
            let streamed = last.expect("a sample");
            assert_eq!(streamed.t, sim.time(), "{preset} at {t} s");
            assert!(sim.rest_steps() > 0, "{preset} at {t} s: nothing held");
            assert_eq!(
                format!("{streamed:?}"),
                format!("{:?}", sim.sample()),
                "{preset} at {t} s"
            );
        }
    }
}
