//! The dampers' memos (`DamperMemo`): the viscosity's exponential taken about anchor
//! temperatures, and the yield stress's hyperbolic tangent kept while the field stays, give the
//! results of a direct evaluation, and a run that carries them from step to step equals the
//! state-by-state evaluation that starts each time from an empty memo.

use crate::support as common;

use common::stops;
use mrarm_core::damper::fluid::{Fluid, YieldMemo};
use mrarm_core::damper::thermal::{Thermal, ViscosityMemo, ANCHOR_SPACING};
use mrarm_core::damper::{Damper, DamperMemo, DAMPER_SLOTS};
use mrarm_core::numerics::math::Libm;

/// Temperatures from -40 to 200 degC, on and between the anchors.
fn temperatures() -> impl Iterator<Item = f64> {
    (0..24_000).map(|i| -40.0 + i as f64 * 0.01 + 1e-4 * (i % 7) as f64)
}

#[test]
fn the_viscosity_factor_is_the_exponential_to_rounding() {
    for k in [0.0, 0.02, 0.025, 0.05] {
        let th = Thermal {
            viscosity_coefficient: k,
            ..Thermal::default()
        };
        // the exponent -k (T - T_ref) itself is rounded (to 4e-16 at 200 degC, k = 0.05): the
        // two ways of splitting it differ by that much, a few ulps of the factor
        let mut worst: f64 = 0.0;
        for t in temperatures() {
            let exact = (-k * (t - th.reference)).lexp();
            worst = worst.max((th.viscosity_factor(t) / exact - 1.0).abs());
        }
        assert!(worst <= 1e-15, "k = {k}: relative {worst:e}");
    }
    // a steep law and a temperature that is not finite take the exponential directly
    let steep = Thermal {
        viscosity_coefficient: 0.3,
        ..Thermal::default()
    };
    let t = 63.1234;
    assert_eq!(
        steep.viscosity_factor(t),
        (-0.3 * (t - steep.reference)).lexp()
    );
    assert!(Thermal::default().viscosity_factor(f64::NAN).is_nan());
    // empty memos (and so default probes) compare equal
    assert_eq!(DamperMemo::default(), DamperMemo::default());
    assert_eq!(Thermal::default().viscosity_factor(f64::INFINITY), 0.0);
}

#[test]
fn a_memo_changes_no_bit_and_saves_the_exponential() {
    let th = Thermal::default();
    let mut memo = ViscosityMemo::default();
    let mut anchors = 0;
    let mut last = f64::NAN;
    // a slow heating, as in a run: 20 to 20.1 degC in 10 000 evaluations
    for i in 0..10_000 {
        let t = 20.0 + 1e-5 * i as f64;
        let with = th.viscosity_factor_memo(t, &mut memo);
        assert_eq!(with.to_bits(), th.viscosity_factor(t).to_bits(), "t = {t}");
        if memo.exponent.to_bits() != last.to_bits() {
            anchors += 1;
            last = memo.exponent;
        }
    }
    // 0.1 K spans about 26 anchors of 1/256 K
    let expected = (0.1 / ANCHOR_SPACING) as i32;
    assert!((anchors - expected).abs() <= 2, "{anchors} anchors");

    // the yield stress: the same bits, and a memo that follows a change of field (an infinite
    // field, NaN and 0 included: none is taken for the empty memo)
    let fluid = Fluid::default();
    let mut y = YieldMemo::default();
    for h in [
        0.0,
        5e4,
        5e4,
        1.2e5,
        -1.2e5,
        3e5,
        f64::INFINITY,
        5e4,
        f64::NAN,
        0.0,
    ] {
        assert_eq!(
            fluid.yield_stress_memo(h, &mut y).to_bits(),
            fluid.yield_stress(h).to_bits(),
            "H = {h}"
        );
    }
}

#[test]
fn a_memo_of_another_damper_or_state_gives_the_direct_result() {
    let a = Damper::default();
    let mut b = Damper::default();
    b.thermal.viscosity_coefficient = 0.02;
    b.thermal.reference = 25.0;
    let mut s = [0.0; DAMPER_SLOTS];
    s[0] = 47.3;
    s[2] = 1.5;
    let mut ds = [0.0; DAMPER_SLOTS];
    // a memo left by damper `a` at another temperature and current
    let mut s_other = s;
    s_other[0] = 20.0;
    s_other[2] = 0.25;
    let stale = a
        .eval_memo(0.001, 0.02, 0.25, &s_other, &mut ds, DamperMemo::default())
        .memo;
    for d in [&a, &b] {
        let direct = d.eval(0.001, -0.03, 1.5, &s, &mut ds);
        let reused = d.eval_memo(0.001, -0.03, 1.5, &s, &mut ds, stale);
        assert_eq!(direct.force.to_bits(), reused.force.to_bits());
        assert_eq!(direct.dissipated.to_bits(), reused.dissipated.to_bits());
    }
}

#[test]
fn a_run_with_memos_equals_fresh_evaluations_of_its_states() {
    // the heating-fade lesson's setting: hot dampers at full current, so that the anchors move
    for overrides in [
        vec![],
        vec![
            "control.current1=2",
            "control.current2=2",
            "damper1.heat_capacity=5",
        ],
    ] {
        let mut model = common::preset_model("default", &overrides);
        model.scenario.sim.duration = 4.0;
        let times: Vec<f64> = (1..=8).map(|k| 0.5 * k as f64).collect();
        let run = stops(&model, &times);
        for s in &run {
            let (fresh, recorded) = (&s.fresh, &s.recorded);
            assert_eq!(fresh.r, recorded.r, "{overrides:?} at t = {}", s.state.t);
            assert_eq!(fresh.temperature, recorded.temperature);
            assert_eq!(fresh.d_c, recorded.d_c);
        }
        assert!(run.last().unwrap().recorded.temperature[0] > 20.0);
    }
}
