//! Damper models (docs/model.md §6): hand calculation, published loops, passivity, limits.

use mrarm_core::analysis::stroke::{drive, stroke_test, StrokePoint, StrokeTest};
use mrarm_core::damper::bingham::Bingham;
use mrarm_core::damper::fluid::Fluid;
use mrarm_core::damper::{Damper, DamperKind, DamperModel, Viscous};

use proptest::prelude::*;

fn damper(model: DamperModel, extra: impl FnOnce(&mut Damper)) -> Damper {
    let mut d = Damper::of(model);
    extra(&mut d);
    d
}

fn spencer_loop(volts: f64) -> Vec<StrokePoint> {
    let d = damper(DamperModel::BoucWen, |_| {});
    let test = StrokeTest {
        amplitude: 0.015,
        frequency: 2.5,
        cycles: 3,
        current: volts / 1.125,
        points_per_cycle: 400,
    };
    let p = stroke_test(&d, &test);
    p[p.len() - 401..].to_vec()
}

#[test]
fn mrf132dg_yield_stress_follows_carlson_fit() {
    let f = Fluid::by_name("MRF-132DG").unwrap();
    // docs/model.md §6: about 14.7 / 26.8 / 35.4 / 40.8 kPa at 50 / 100 / 150 / 200 kA/m, saturating near 48 kPa
    for (h, kpa) in [(50e3, 14.7), (100e3, 26.8), (150e3, 35.4), (200e3, 40.8)] {
        let tau = f.yield_stress(h) / 1e3;
        assert!(
            (tau - kpa).abs() < 0.1,
            "tau_y({h}) = {tau} kPa, expected {kpa}"
        );
    }
    assert!((f.tau_saturation() / 1e3 - 47.9).abs() < 0.1);
}

#[test]
fn bingham_force_matches_hand_calculation() {
    // Default geometry: r1 = 10 mm, rod 4 mm, gap 1 mm, Lg = 6 mm, 150 turns, MRF-132DG at 40 degC.
    // A_p = pi (0.01^2 - 0.004^2) = 2.63894e-4 m^2; w = pi (0.010 + 0.011) = 6.59734e-2 m
    // I = 1 A: H = 150 * 1 / (2 * 0.001) = 75 kA/m; tau_y = 47.88e3 tanh(0.47475) = 21156.2 Pa
    // v = 0.05 m/s: Q = 1.31947e-5 m^3/s; c = 2.07 + 12 Q eta / (12 Q eta + 0.8 w h^2 tau) = 2.08563
    // dP = 12 eta Q Lg / (w h^3) + c tau Lg / h = 2.66358e5 Pa
    // R = A_p dP tanh(v / 1 mm/s) + 5 N seal = 70.290 + 5.000 = 75.290 N
    let b = Bingham::default();
    assert!((b.area() - 2.63894e-4).abs() < 1e-9);
    assert!((b.field(1.0) - 75e3).abs() < 1e-9);
    let r = b.force(0.05, 1.0, 0.112);
    assert!((r - 75.290).abs() < 0.005, "R = {r} N");
    // the force is odd in v and grows with current
    assert!((b.force(-0.05, 1.0, 0.112) + r).abs() < 1e-12);
    assert!(b.force(0.05, 2.0, 0.112) > r && b.force(0.05, 0.0, 0.112) < r);
    // the Yang coefficient stays between 2.07 and 3.07
    for q in [0.0, 1e-6, 1e-4, 1e-2] {
        let c = b.yang_coefficient(q, 0.112, 2e4);
        assert!((2.07..=3.07).contains(&c));
    }
}

#[test]
fn bingham_inverse_undoes_the_exact_characteristic() {
    let b = Bingham::default();
    for i in [0.0, 0.5, 2.0] {
        for v in [-0.3, -0.01, 1e-4, 0.02, 0.5] {
            let f = b.force_exact(v, i, 0.112);
            let back = b.inverse(f, i, 0.112);
            assert!(
                (back - v).abs() < 1e-9 * (1.0 + v.abs()),
                "i = {i}, v = {v}: {back}"
            );
        }
        // inside the yield band the fluid does not flow
        let fy = b.force_exact(1e-12, i, 0.112);
        assert_eq!(b.inverse(0.9 * fy, i, 0.112), 0.0);
    }
}

#[test]
fn spencer_loops_show_the_published_behaviour() {
    // Spencer et al. (1997), prototype at 2.5 Hz, 1.5 cm: the force grows with voltage from a few
    // hundred newtons at 0 V to about 1500 N at 2.25 V, offset by the accumulator -k1 x0 = -71.5 N,
    // with hysteresis and roll-off around zero velocity.
    let mut last_amp = 0.0;
    for (volts, lo, hi) in [
        (0.0, 450.0, 650.0),
        (0.75, 0.0, f64::MAX),
        (1.5, 0.0, f64::MAX),
        (2.25, 1400.0, 1750.0),
    ] {
        let p = spencer_loop(volts);
        let fmax = p.iter().map(|s| s.f).fold(f64::MIN, f64::max);
        let fmin = p.iter().map(|s| s.f).fold(f64::MAX, f64::min);
        let amp = 0.5 * (fmax - fmin);
        let mid = 0.5 * (fmax + fmin);
        assert!(amp > lo && amp < hi, "{volts} V: half range {amp} N");
        assert!(amp > last_amp, "force must grow with voltage");
        last_amp = amp;
        assert!((mid + 71.5).abs() < 20.0, "{volts} V: loop centre {mid} N");
        // hysteresis: at the same velocity the force differs between accelerating (x < 0) and
        // decelerating (x > 0) halves of the extension stroke
        let at = |sign: f64| {
            p.iter()
                .filter(|s| s.v > 0.0 && s.x * sign > 0.0)
                .min_by(|a, b| (a.v - 0.05).abs().total_cmp(&(b.v - 0.05).abs()))
                .unwrap()
                .f
        };
        let width = (at(1.0) - at(-1.0)).abs();
        assert!(
            width > 80.0 && width > 0.05 * amp,
            "{volts} V: hysteresis width {width} N"
        );
        // roll-off: the force-velocity curve is steep near v = 0 and flatter at high speed
        let near = p
            .iter()
            .filter(|s| s.v > 0.0 && s.v < 0.03 && s.x < 0.0)
            .map(|s| s.f)
            .fold(f64::MIN, f64::max);
        let fast = p
            .iter()
            .filter(|s| s.v > 0.2)
            .map(|s| s.f)
            .fold(f64::MIN, f64::max);
        assert!(fast > near, "{volts} V");
    }
}

#[test]
fn maxwell_tends_to_its_inner_damper_as_series_stiffness_grows() {
    let test = StrokeTest {
        amplitude: 0.01,
        frequency: 2.0,
        cycles: 2,
        current: 1.0,
        points_per_cycle: 400,
    };
    let inner = Bingham::default();
    let mut errors = vec![];
    for cs in [1e4, 1e5, 1e6, 1e7] {
        let d = damper(DamperModel::Maxwell, |c| {
            if let DamperKind::Maxwell(m) = &mut c.kind {
                m.series_stiffness = cs;
            }
            c.thermal.ambient = 40.0;
            c.thermal.heat_capacity = 1e7;
        });
        let p = stroke_test(&d, &test);
        let last = &p[p.len() - 401..];
        let err = last
            .iter()
            .map(|s| (s.f - inner.force_exact(s.v, 1.0, 0.112)).abs())
            .sum::<f64>()
            / 401.0;
        errors.push(err);
    }
    let peak = inner.force_exact(0.126, 1.0, 0.112);
    assert!(errors.windows(2).all(|w| w[1] < w[0]), "{errors:?}");
    assert!(
        errors[3] < 0.03 * peak,
        "mean error {} N against peak {peak} N",
        errors[3]
    );
}

#[test]
fn viscous_damper_thins_as_it_warms() {
    let d = damper(DamperModel::Viscous, |c| {
        c.kind = DamperKind::Viscous(Viscous { damping: 300.0 })
    });
    let mut ds = [0.0; 5];
    let mut s = d.initial_slots(0.0);
    s[0] = 40.0;
    let f40 = d.eval(0.0, 0.1, 0.0, &s, &mut ds).force;
    s[0] = 80.0;
    let f80 = d.eval(0.0, 0.1, 0.0, &s, &mut ds).force;
    assert!((f40 - 30.0).abs() < 1e-12);
    assert!((f80 / f40 - (-0.025f64 * 40.0).exp()).abs() < 1e-12);
}

#[test]
fn a_working_damper_heats_up() {
    let d = damper(DamperModel::Bingham, |_| {});
    let test = StrokeTest {
        amplitude: 0.02,
        frequency: 5.0,
        cycles: 50,
        current: 2.0,
        points_per_cycle: 100,
    };
    let p = stroke_test(&d, &test);
    let end = p.last().unwrap();
    assert!(end.work > 100.0, "{} J", end.work);
    // 10 s into 150 J/K with 0.5 W/K to ambient: the rise lies just below work / C_th
    let rise = end.temperature - 20.0;
    let adiabatic = end.work / 150.0;
    assert!(
        rise < adiabatic && rise > 0.9 * adiabatic,
        "rise {rise} K, adiabatic {adiabatic} K"
    );
}

/// A random closed stroke: sum of sines that vanish at both ends, followed by rest.
fn closed_stroke(amps: &[f64], duration: f64) -> impl Fn(f64) -> (f64, f64) + '_ {
    move |t: f64| {
        if t >= duration {
            return (0.0, 0.0);
        }
        let mut x = 0.0;
        let mut v = 0.0;
        for (k, a) in amps.iter().enumerate() {
            let w = std::f64::consts::PI * (k + 1) as f64 / duration;
            x += a * (w * t).sin() * (w * t).sin();
            v += a * w * (2.0 * w * t).sin();
        }
        (x, v)
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]
    #[test]
    fn no_damper_model_does_positive_work_over_a_closed_stroke(
        amps in proptest::collection::vec(-0.01f64..0.01, 1..5),
        model in 0usize..5,
        current in 0.0f64..2.0,
        duration in 0.2f64..1.0,
    ) {
        let m = [DamperModel::None, DamperModel::Viscous, DamperModel::Bingham, DamperModel::BoucWen, DamperModel::Maxwell][model];
        let d = damper(m, |_| {});
        let stroke = closed_stroke(&amps, duration);
        let path = |t: f64| { let (x, v) = stroke(t); (x, v, current) };
        let p = drive(&d, &path, 60, (duration + 0.5) / 60.0, 2000);
        let work = p.last().unwrap().work;
        // the work done on the damper (energy it absorbed) is never negative
        prop_assert!(work >= -1e-9, "{m:?}: work {work} J");
        match &d.kind {
            DamperKind::None => {}
            // the series spring against a rigid-plastic inner damper: inside the yield band the
            // inner damper stands still and the spring gives back all it stored
            DamperKind::Maxwell(mx) => {
                let band = mx.inner.force_exact(1e-12, current, mx.inner.fluid.viscosity_40);
                let peak = (0..=1000)
                    .map(|j| stroke(duration * j as f64 / 1000.0).0.abs())
                    .fold(0.0, f64::max)
                    * mx.series_stiffness;
                if peak < band {
                    prop_assert!(work.abs() < 1e-9, "Maxwell inside its band ({peak} < {band} N) absorbed {work} J");
                } else if peak > 1.1 * band {
                    prop_assert!(work > 0.0, "Maxwell past its band ({peak} > {band} N) absorbed nothing");
                }
            }
            _ => prop_assert!(work > 0.0, "{m:?} absorbed nothing"),
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]
    #[test]
    fn the_checked_rig_never_reports_a_negative_energy_per_cycle(
        model in 0usize..4,
        amplitude in 1e-3f64..1.0,
        frequency in 1.0f64..1000.0,
        current in 0.0f64..2.0,
    ) {
        let m = [DamperModel::Viscous, DamperModel::Bingham, DamperModel::BoucWen, DamperModel::Maxwell][model];
        let test = StrokeTest { amplitude, frequency, cycles: 2, current, points_per_cycle: 100 };
        match mrarm_core::analysis::stroke::checked_stroke_test(&damper(m, |_| {}), &test) {
            Ok(p) => {
                for c in p.chunks(100).zip(p.iter().skip(100).step_by(100)) {
                    prop_assert!(c.1.work - c.0[0].work >= -1e-9 * (1.0 + c.0[0].work.abs()), "{m:?}");
                }
            }
            Err(e) => prop_assert!(e.to_string().contains("unstable") || e.to_string().contains("rig steps"), "{e}"),
        }
    }
}
