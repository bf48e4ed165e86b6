//! The long step (`sim::long_step`): where both dampers' sliders slip, one RK4 step spans two of
//! the driver's. On the default preset against RK4 at the reference step, the output instants it
//! keeps, and where it is not taken.

use crate::support as common;
use common::{preset_model, reference};
use mrarm_core::plant::Sample;
use mrarm_core::run::long_step;
use mrarm_core::{Model, Simulation};

/// The samples of a run of `model`, with long steps on or off, and the long steps taken.
fn samples(model: &Model, long: bool) -> (Vec<Sample>, u64) {
    let mut m = model.clone();
    m.long_steps = long;
    let mut sim = Simulation::new(m);
    let mut out = Vec::new();
    sim.advance(model.scenario.sim.duration, &mut |s| out.push(*s))
        .expect("runs");
    (out, sim.long_steps())
}

/// The largest difference of `value` between `a` and `b`, sample by sample.
fn worst(a: &[Sample], b: &[Sample], value: impl Fn(&Sample) -> f64) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (value(x) - value(y)).abs())
        .fold(0.0, f64::max)
}

fn d_c(s: &Sample) -> f64 {
    s.d_c[0].hypot(s.d_c[1])
}

fn peak(v: &[Sample], value: impl Fn(&Sample) -> f64) -> f64 {
    v.iter().map(value).fold(0.0, f64::max)
}

#[test]
fn the_default_preset_takes_long_steps_within_the_step_s_accuracy() {
    let model = preset_model("default", &[]);
    assert!(long_step::eligible(&model));
    let (long, taken) = samples(&model, true);
    let (plain, none) = samples(&model, false);
    assert_eq!(none, 0);
    // 433 on 2026-12-24: about 60 % of the robot's 2.9 s crossing of the step
    assert!(taken >= 380, "{taken} long steps");
    // the outputs keep their instants to the bit
    assert!(long
        .iter()
        .zip(&plain)
        .all(|(a, b)| a.t.to_bits() == b.t.to_bits()));
    let (reference, _) = samples(&reference(&model), false);
    // the bound on the peak |dC|: measured -0.029 % (-0.024 % without long steps)
    let ratio = peak(&long, d_c) / peak(&reference, d_c);
    assert!((ratio - 1.0).abs() < 1e-3, "peak |dC| {ratio}");
    // sample by sample: |dC| within 70 micrometres of the reference (68 without long steps)
    let (by_long, by_plain) = (
        worst(&long, &reference, d_c),
        worst(&plain, &reference, d_c),
    );
    assert!(
        by_long < 1e-4 && by_long < 1.1 * by_plain,
        "{by_long:e} {by_plain:e}"
    );
    // the contact forces, which the wheel hop's transients would move most at 4 ms: each column
    // at its worst sample as close to the reference as without long steps (measured: F_z
    // 0.090 % of its range against 0.085 %, the worst station 0.12 % against 0.14 %)
    within_contacts_of(&long, &plain, &reference, 1.2);
    // the long and the plain run agree as closely as each agrees with the reference
    assert!(worst(&long, &plain, d_c) < 2e-5);
}

/// Contact force column `k` of a sample [N]: the total for 0, station `k - 1`'s after.
fn contact(s: &Sample, k: usize) -> f64 {
    if k == 0 {
        s.f_z
    } else {
        s.f_zi[k - 1]
    }
}

/// Asserts that each contact force column of `long` (the total, every station) is at its worst
/// sample at most `factor` times as far from `reference` as `plain`'s worst sample of any, and
/// the total at most `factor` times as far as `plain`'s total.
fn within_contacts_of(long: &[Sample], plain: &[Sample], reference: &[Sample], factor: f64) {
    let columns = 0..=reference[0].stations;
    let relative = |run: &[Sample], k: usize| {
        let f = |s: &Sample| contact(s, k);
        let range = peak(reference, f) - reference.iter().map(f).fold(f64::MAX, f64::min);
        worst(run, reference, f) / range
    };
    let plain_worst = columns
        .clone()
        .map(|k| relative(plain, k))
        .fold(0.0, f64::max);
    for k in columns {
        let by_long = relative(long, k);
        assert!(
            by_long <= factor * plain_worst,
            "contact column {k}: {by_long:e} of its range, the plain run's worst {plain_worst:e}"
        );
    }
    let (total_long, total_plain) = (relative(long, 0), relative(plain, 0));
    assert!(
        total_long <= factor * total_plain,
        "F_z {total_long:e} {total_plain:e}"
    );
}

#[test]
fn sliders_without_current_keep_the_contact_loads_as_short_steps_do() {
    // both dampers at 0 A slip through most of the crossing: about 900 long steps, where 4 ms
    // steps without the wheels' check put F_z1 5 times further from the reference (0.75 %
    // of its range against 0.14 %)
    let model = preset_model("default", &["control.current1=0", "control.current2=0"]);
    let (long, taken) = samples(&model, true);
    let (plain, _) = samples(&model, false);
    assert!(taken >= 800, "{taken} long steps");
    let (reference, _) = samples(&reference(&model), false);
    within_contacts_of(&long, &plain, &reference, 1.2);
    let ratio = peak(&long, d_c) / peak(&reference, d_c);
    assert!((ratio - 1.0).abs() < 1e-3, "peak |dC| {ratio}");
}

#[test]
fn no_long_steps_where_the_model_does_not_allow_them() {
    let cases: [(&str, &[&str]); 7] = [
        // an explicit step is the largest step
        ("default", &["sim.dt=2e-3"]),
        // no slider to slip
        ("default", &["damper1.preyield_stiffness=0"]),
        ("default", &["damper2.model=\"bouc-wen\""]),
        ("viscous-baseline", &[]),
        // a recorded motion's interpolation has kinks; the two-mass oscillator has no joints
        ("measured-motion", &[]),
        ("quarter-car", &[]),
        // a wheel hop at 326 rad/s: RK4 over 4 ms 1.9 % off its decay
        ("default", &["chassis.track_stiffness=4e5"]),
    ];
    for (preset, set) in cases {
        let model = preset_model(preset, set);
        assert!(!long_step::eligible(&model), "{preset} {set:?}");
        let mut sim = Simulation::new(model.clone());
        sim.advance(model.scenario.sim.duration.min(5.0), &mut |_| {})
            .expect("runs");
        assert_eq!(sim.long_steps(), 0, "{preset} {set:?}");
    }
    // a law that samples its sensors cuts the steps at its rate: the model allows long steps,
    // the controller's samples leave none
    let model = preset_model("default", &["control.law=skyhook"]);
    assert!(long_step::eligible(&model));
    assert_eq!(samples(&model, true).1, 0);
    assert!(samples(&preset_model("default", &[]), true).1 > 0);
}

#[test]
fn a_held_arm_takes_no_long_step() {
    // the rough road's arm is mostly held below yield: its sliders never both slip
    let model = preset_model("rough-road", &[]);
    assert!(long_step::eligible(&model));
    let (long, taken) = samples(&model, true);
    let (plain, _) = samples(&model, false);
    assert_eq!(taken, 0);
    assert!(long.iter().zip(&plain).all(|(a, b)| a == b));
}
