//! The exponential step of a robot whose dampers hold (`sim::exponential`): against RK4 at the
//! reference step, where the default preset's arm swings on its pre-yield springs after the
//! step, and where it may not be taken.

use crate::support as common;
use common::{preset_model, reference};
use mrarm_core::plant::Sample;
use mrarm_core::run::exponential::Linearisation;
use mrarm_core::run::integrator::{rk4_step, Scratch};
use mrarm_core::{Model, Simulation};

/// An output compared with the reference: its name and how a sample gives it.
type Check<'a> = (&'a str, &'a dyn Fn(&Sample) -> f64);

/// The samples and the exponential steps of a run of `model`, with the exponential step on or
/// off.
fn samples(model: &Model, exponential: bool) -> (Vec<Sample>, u64) {
    let mut m = model.clone();
    m.exponential = exponential;
    let mut sim = Simulation::new(m);
    let mut out = Vec::new();
    sim.advance(model.scenario.sim.duration, &mut |s| out.push(*s))
        .expect("runs");
    (out, sim.exponential_steps())
}

/// The largest difference of `value` between `a` and the reference `r` over the samples at or
/// after `from` [s].
fn worst(a: &[Sample], r: &[Sample], from: f64, value: impl Fn(&Sample) -> f64) -> f64 {
    a.iter()
        .zip(r)
        .filter(|(s, _)| s.t >= from - 1e-9)
        .map(|(s, q)| (value(s) - value(q)).abs())
        .fold(0.0, f64::max)
}

/// Asserts that in each of `checks` the worst difference of `exp` from the reference `r` at or
/// after `from` [s] is at most `factor` times that of `rk4`.
fn closer_than_rk4(
    checks: &[Check],
    exp: &[Sample],
    rk4: &[Sample],
    r: &[Sample],
    from: f64,
    factor: f64,
) {
    for (name, value) in checks {
        let (by_exp, by_rk4) = (worst(exp, r, from, value), worst(rk4, r, from, value));
        assert!(
            by_exp <= factor * by_rk4,
            "{name} from {from} s: exponential {by_exp:e}, RK4 {by_rk4:e} (allowed {factor}x)"
        );
    }
}

/// After the step the default robot's dampers hold and the arm swings on their pre-yield
/// springs (elbow 385 rad/s), which RK4 at the automatic 2 ms damps numerically (0.14 % of the
/// swing a step). From the reference's state at 5.5 s, the exponential step follows RK4 at 25 us
/// ten times closer than RK4 at 2 ms does.
#[test]
fn from_a_held_swing_the_exponential_step_follows_the_reference_closer_than_rk4() {
    let model = preset_model("default", &[]);
    let t0 = 5.5;
    let mut fine = Simulation::new(reference(&model));
    fine.advance(t0, &mut |_| {}).expect("runs");
    let start = fine.state;
    let mut reference = Vec::new();
    fine.advance(8.0, &mut |s| reference.push(*s))
        .expect("runs");
    let from_start = |exponential: bool| {
        let mut m = model.clone();
        m.exponential = exponential;
        let mut sim = Simulation::new(m);
        sim.state = start;
        sim.skip_outputs_before(t0);
        let mut out = Vec::new();
        sim.advance(8.0, &mut |s| out.push(*s)).expect("runs");
        // the sample at t0 itself, which the reference gave before
        out.remove(0);
        assert_eq!(out.len(), reference.len());
        (out, sim.exponential_steps())
    };
    let (rk4, none) = from_start(false);
    assert_eq!(none, 0, "switched off, no step is exponential");
    let (exp, steps) = from_start(true);
    // all but the few RK4 steps before the plant counts as settled (1250 steps in all)
    assert!((1200..=1250).contains(&steps), "{steps} exponential steps");
    let checks: [Check; 6] = [
        ("|dC| [m]", &|s| s.d_c[0].hypot(s.d_c[1])),
        ("R1 [N]", &|s| s.r[0]),
        ("R2 [N]", &|s| s.r[1]),
        ("F_z [N]", &|s| s.f_z),
        ("theta [rad]", &|s| s.theta),
        ("absorbed energy 1 [J]", &|s| s.energy[0]),
    ];
    closer_than_rk4(&checks, &exp, &rk4, &reference, t0, 0.1);
}

/// The whole default run: the exponential step takes the held swing after the step (the last
/// 2.8 s, less the steps before each linearisation), meets the same peak and stays at least as
/// close to the reference as RK4 in every checked output.
#[test]
fn the_default_run_takes_its_held_tail_exponentially() {
    let model = preset_model("default", &[]);
    let (reference, _) = samples(&reference(&model), false);
    let (rk4, _) = samples(&model, false);
    let (exp, steps) = samples(&model, true);
    assert!((1300..=1450).contains(&steps), "{steps} exponential steps");
    let dc = |s: &Sample| s.d_c[0].hypot(s.d_c[1]);
    let peak = |v: &[Sample]| v.iter().map(dc).fold(0.0, f64::max);
    assert!((peak(&exp) / peak(&reference) - 1.0).abs() < 1e-3);
    assert_eq!(
        peak(&exp),
        peak(&rk4),
        "the peak is met before any step is exponential"
    );
    let checks: [Check; 7] = [
        ("|dC| [m]", &dc),
        ("R1 [N]", &|s| s.r[0]),
        ("R2 [N]", &|s| s.r[1]),
        ("F_z [N]", &|s| s.f_z),
        ("absorbed energy 1 [J]", &|s| s.energy[0]),
        ("absorbed energy 2 [J]", &|s| s.energy[1]),
        ("temperature 1 [degC]", &|s| s.temperature[0]),
    ];
    closer_than_rk4(&checks, &exp, &rk4, &reference, 0.0, 1.01);
}

/// One exponential step from a state of the held swing against RK4 at 2 ms and RK4 at 25 us
/// over the same 2 ms: the exponential step's error is a small part of RK4's.
#[test]
fn one_exponential_step_beats_rk4_at_the_same_step() {
    let model = preset_model("default", &[]);
    let mut sim = Simulation::new(model.clone());
    sim.advance(6.0, &mut |_| {}).expect("runs");
    let start = sim.state;
    let h = 2e-3;
    let lin = Linearisation::at(&model, &start, h).expect("linearises");
    let mut sc = Scratch::default();
    let mut fine = start;
    for _ in 0..80 {
        rk4_step(&model, &mut fine, h / 80.0, &mut sc);
    }
    let mut coarse = start;
    rk4_step(&model, &mut coarse, h, &mut sc);
    let mut exp = start;
    let mut dy = [0.0; mrarm_core::state::MAX_STATES];
    let mut probe = mrarm_core::plant::Probe::default();
    mrarm_core::plant::rhs(
        &model,
        start.t,
        &start.y,
        start.command,
        &mut dy,
        &mut probe,
    );
    lin.step(&model, &mut exp.y, &dy, &probe);
    let lay = &model.layout;
    // the joints' rates and the elbow damper's deflection: the pre-yield swing
    for (name, i) in [
        ("q1'", lay.arm + 2),
        ("q2'", lay.arm + 3),
        ("e2", lay.damper[1] + 3),
        ("wheel 1 rate", lay.wheel_rate),
    ] {
        let (by_exp, by_rk4) = (
            (exp.y[i] - fine.y[i]).abs(),
            (coarse.y[i] - fine.y[i]).abs(),
        );
        let change = (fine.y[i] - start.y[i]).abs();
        assert!(
            by_exp < 0.2 * by_rk4 && by_exp < 1e-4 * change,
            "{name}: exponential {by_exp:e}, RK4 {by_rk4:e}, change {change:e}"
        );
    }
}

/// No step is exponential where a damper does not hold or the arm swings freely: without
/// dampers, with dashpots, with the regularised sign, or with a prescribed base motion.
#[test]
fn free_or_yielding_arms_take_rk4_steps() {
    for (preset, set) in [
        ("no-dampers", &[][..]),
        ("viscous-baseline", &[]),
        (
            "default",
            &[
                "damper1.preyield_stiffness=0",
                "damper2.preyield_stiffness=0",
            ],
        ),
        ("measured-motion", &[]),
        ("quarter-car", &[]),
    ] {
        let model = preset_model(preset, set);
        let (_, steps) = samples(&model, true);
        assert_eq!(steps, 0, "{preset} {set:?}");
    }
}

/// A linearisation serves only its own command and step, and states near its anchor: not after
/// the controller changed the current, at another step, or once the joints, the pitch or a
/// damper's temperature moved past its bound.
#[test]
fn a_linearisation_serves_only_near_its_anchor() {
    use mrarm_core::run::exponential::{NEAR_ANGLE, NEAR_PITCH, NEAR_TEMPERATURE};
    let model = preset_model("default", &[]);
    let mut sim = Simulation::new(model.clone());
    sim.advance(6.0, &mut |_| {}).expect("runs");
    let (anchor, h) = (sim.state, model.dt);
    let lin = Linearisation::at(&model, &anchor, h).expect("linearises");
    let lay = &model.layout;
    assert!(lin.serves(&model, &anchor, h));
    let moved = |i: usize, by: f64| {
        let mut s = anchor;
        s.y[i] += by;
        s
    };
    assert!(lin.serves(&model, &moved(lay.arm, 0.5 * NEAR_ANGLE), h));
    let mut other = anchor;
    other.command[0] += 0.01;
    for (what, state, step) in [
        ("another command", other, h),
        ("another step", anchor, 0.5 * h),
        ("q1 moved", moved(lay.arm, 2.0 * NEAR_ANGLE), h),
        ("q2 moved", moved(lay.arm + 1, 2.0 * NEAR_ANGLE), h),
        ("the pitch moved", moved(lay.hull + 1, 2.0 * NEAR_PITCH), h),
        (
            "damper 2 warmer",
            moved(lay.damper[1], 2.0 * NEAR_TEMPERATURE),
            h,
        ),
    ] {
        assert!(!lin.serves(&model, &state, step), "{what}");
    }
}

/// Only steps that resolve the fastest oscillation as the automatic step does are exponential:
/// at 4 ms (the elbow's pre-yield spring at `omega dt = 1.54`, where a slider's swing could
/// pass its limit inside a step and end back within it) the run is RK4's alone. Outputs that cut
/// every other step short leave the linearisation of the full steps in place.
#[test]
fn long_or_cut_steps_keep_to_rk4_or_to_the_full_steps_linearisation() {
    let mut long = preset_model("default", &["sim.output_rate=250"]);
    long.dt = 4e-3;
    long.adaptive = false;
    let (_, steps) = samples(&long, true);
    assert_eq!(steps, 0);
    // at 300 Hz the steps alternate between 2 ms and 1.33 ms; the tail's 840 full steps stay
    // exponential
    let cut = preset_model("default", &["sim.output_rate=300"]);
    let (_, steps) = samples(&cut, true);
    assert!((700..=900).contains(&steps), "{steps} exponential steps");
}
