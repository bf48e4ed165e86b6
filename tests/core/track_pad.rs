//! Track contact (issue 7, item 3; docs/model.md, "Track contact"): each station feels the
//! wheel's envelope averaged over its track pad, so a station meets a step without a jump in its
//! contact force.

use crate::support as common;

use common::preset_model;
use mrarm_core::analysis::frf::{linear_frf, nonlinear_frf, Input};
use mrarm_core::presets;
use mrarm_core::road::track_pad::{TrackPad, MAX_CONTACT_SLOPE};
use mrarm_core::road::Road;
use mrarm_core::scenario::{ProfileKind, Terrain};
use mrarm_core::{run, Scenario};

const R: f64 = 0.07;

fn step(h: f64, len: f64, x0: f64) -> Road {
    let t = Terrain {
        profile: ProfileKind::Step,
        height: h,
        length: len,
        start: x0,
        ..Terrain::default()
    };
    Road::build(
        &t,
        (R, "chassis.wheel_radius"),
        -1.0,
        6.0,
        &|_| unreachable!(),
    )
    .unwrap()
}

fn pad(road: &Road, l: f64) -> TrackPad {
    TrackPad::build(road, R, (l, "chassis.track_pad_length"), -1.0, 6.0).unwrap()
}

/// The average of the exact envelope over the pad, by composite Simpson's rule on 20 000 panels.
fn simpson_average(road: &Road, x: f64, l: f64) -> f64 {
    let n = 20_000;
    let h = l / n as f64;
    let f = |k: usize| road.envelope(x - 0.5 * l + k as f64 * h, R).0;
    let mut sum = f(0) + f(n);
    for k in 1..n {
        sum += if k % 2 == 1 { 4.0 } else { 2.0 } * f(k);
    }
    sum * h / 3.0 / l
}

#[test]
fn the_pad_profile_is_the_envelope_averaged_over_the_pad() {
    let road = step(0.06, 0.25, 2.0);
    let l = 0.10;
    let p = pad(&road, l);
    for x in [
        1.9, 1.93, 1.95, 1.98, 2.0, 2.04, 2.1, 2.2, 2.26, 2.3, 2.33, 2.4,
    ] {
        let (z, slope) = p.at(&road, x);
        let want = simpson_average(&road, x, l);
        assert!((z - want).abs() < 2e-6, "x = {x}: {z} against {want}");
        // the slope is the difference of the envelope across the pad over its length
        let want_slope = (road.envelope(x + 0.5 * l, R).0 - road.envelope(x - 0.5 * l, R).0) / l;
        assert!(
            (slope - want_slope).abs() < 0.02,
            "x = {x}: slope {slope} against {want_slope}"
        );
    }
    // far from the step the pad sits on the flat road or on the plateau
    assert_eq!(p.at(&road, 1.0).0, 0.0);
    assert!((p.at(&road, 2.125).0 - 0.06).abs() < 1e-9);
}

#[test]
fn the_steepest_contact_is_the_step_height_over_the_pad_length() {
    // with the pad longer than the wheel's reach, the steepest slope is h / l_p, where the pad's
    // front half is on the plateau and its rear half on the road
    let (h, l) = (0.06, 0.10);
    let road = step(h, 0.25, 2.0);
    let p = pad(&road, l);
    assert!(
        (p.max_slope - h / l).abs() < 0.005 * h / l,
        "{}",
        p.max_slope
    );
    // the rigid wheel meets the corner at sqrt(r^2 - (r - h)^2) / (r - h) = 6.9 (sampled at 1 mm)
    let rigid = pad(&road, 0.0);
    assert!(
        rigid.max_slope > 4.0 && rigid.max_slope < 7.0,
        "{}",
        rigid.max_slope
    );
    assert!(rigid.max_slope > MAX_CONTACT_SLOPE && p.max_slope < MAX_CONTACT_SLOPE);
    // and l_p = 0 is the rigid wheel exactly
    for x in [1.95, 1.99, 2.3] {
        assert_eq!(rigid.at(&road, x), road.envelope(x, R));
    }
}

/// The largest change of any station's contact force from one integration step to the next, as a
/// fraction of its static load, on the default preset.
fn worst_jump(pad_length: &str) -> f64 {
    let model = preset_model(
        "default",
        &[
            &format!("chassis.track_pad_length={pad_length}"),
            "sim.output_rate=1000",
        ],
    );
    // outputs at 1 kHz end every step of at least 1 ms: one output sample per step
    assert!(model.dt >= 1e-3, "{} s", model.dt);
    let result = run(model, true, &mut |_| {}).unwrap();
    let s = &result.samples;
    let mut worst: f64 = 0.0;
    for i in 0..s[0].stations {
        let w = s[0].f_zi[i];
        assert!(w > 100.0, "station {i} carries its static load");
        for k in 1..s.len() {
            worst = worst.max((s[k].f_zi[i] - s[k - 1].f_zi[i]).abs() / w);
        }
    }
    worst
}

#[test]
fn no_station_meets_the_default_step_with_a_jump_in_its_contact_force() {
    let padded = worst_jump("0.10");
    assert!(
        padded < 1.0,
        "largest change in one step: {padded:.2} of the static load"
    );
    // the rigid wheel's damping term jumps at first touch by more than the static load
    let rigid = worst_jump("0");
    assert!(rigid > 1.0, "rigid wheel: {rigid:.2} of the static load");
}

#[test]
fn the_rigid_wheel_on_the_default_step_is_warned_about() {
    let model = preset_model("default", &["chassis.track_pad_length=0"]);
    let s = run(model, false, &mut |_| {}).unwrap().summary;
    assert!(
        s.warnings
            .iter()
            .any(|w| w.contains("rigid wheel meets the road at a slope of")),
        "{:?}",
        s.warnings
    );
    let model = preset_model("default", &[]);
    let s = run(model, false, &mut |_| {}).unwrap().summary;
    assert!(
        s.warnings.iter().all(|w| !w.contains("slope")),
        "{:?}",
        s.warnings
    );
}

fn robot(pad_length: f64) -> Scenario {
    let pad = format!("chassis.track_pad_length={pad_length}");
    common::preset_scenario(
        "default",
        &[
            &pad,
            "control.law=constant",
            // linear dampers: the stepped sine then differs from the linear response only by the pad
            "damper1.model=viscous",
            "damper2.model=viscous",
            "terrain.profile=flat",
        ],
    )
}

#[test]
fn the_road_frf_sees_the_pad_as_a_moving_average() {
    // a road of wavelength 0.3 m (2 Hz at 0.6 m/s) through a 0.1 m pad: sin(pi/3) / (pi/3) = 0.827
    let f = [2.0];
    let (padded, rigid) = (robot(0.10), robot(0.0));
    let read = &presets::read_data;
    let lin_pad = linear_frf(&padded, Input::Road, "z", &f, 0.02, read).unwrap()[0];
    let lin_rigid = linear_frf(&rigid, Input::Road, "z", &f, 0.02, read).unwrap()[0];
    let k = std::f64::consts::PI / 3.0;
    assert!((lin_pad.magnitude / lin_rigid.magnitude - k.sin() / k).abs() < 1e-9);
    // the simulated stepped sine, small enough for the wheel's envelope to follow the road,
    // goes through the tabulated pad average and agrees with the linear response
    let sim = nonlinear_frf(&padded, Input::Road, "z", &f, 5e-4, read).unwrap()[0];
    let err = (sim.magnitude / lin_pad.magnitude - 1.0).abs();
    assert!(
        err < 0.03,
        "stepped sine {} against linear {}",
        sim.magnitude,
        lin_pad.magnitude
    );
    assert!((sim.magnitude / lin_rigid.magnitude - 1.0).abs() > 0.1);
}

#[test]
fn the_pad_profile_holds_along_the_whole_road_and_is_exactly_flat_out_of_reach() {
    // three steps a metre apart: the table holds the stretches within the pads' reach of each
    let t = Terrain {
        profile: ProfileKind::Steps,
        height: 0.05,
        length: 0.2,
        start: 1.0,
        count: 3,
        spacing: 1.0,
        ..Terrain::default()
    };
    let road = Road::build(
        &t,
        (R, "chassis.wheel_radius"),
        -1.0,
        6.0,
        &|_| unreachable!(),
    )
    .unwrap();
    let l = 0.10;
    let p = pad(&road, l);
    let reach = R + 0.5 * l;
    let near = |x: f64| {
        (0..3).any(|k| {
            let x0 = 1.0 + k as f64;
            x > x0 - reach && x < x0 + 0.2 + reach
        })
    };
    for i in 0..=1600 {
        let x = -2.0 + i as f64 * 0.005;
        let (z, slope) = p.at(&road, x);
        if near(x) || (i % 10 == 0 && (-1.0..=6.0).contains(&x)) {
            let want = simpson_average(&road, x, l);
            assert!((z - want).abs() < 2e-6, "x = {x}: {z} against {want}");
        } else if !near(x) {
            assert_eq!((z, slope), (0.0, 0.0), "x = {x}");
        }
    }
}

#[test]
fn the_two_mass_oscillators_steep_wheel_is_warned_about_with_its_own_key() {
    // its wheel has no track pad: the hint names the wheel's radius, not the chassis's pad
    let model = preset_model("quarter-car", &[]);
    let s = run(model, false, &mut |_| {}).unwrap().summary;
    let w = s
        .warnings
        .iter()
        .find(|w| w.contains("rigid wheel meets the road at a slope of"))
        .unwrap_or_else(|| panic!("no warning in {:?}", s.warnings));
    assert!(w.contains("quarter_car.wheel_radius"), "{w}");
    assert!(!w.contains("track_pad_length"), "{w}");
}
