//! Damper details (issue 7, item 6): Bouc-Wen heating from the dissipated power only, the
//! Bouc-Wen post-yield asymptote that controllers invert, a Bouc-Wen step that follows the relative
//! velocity, and the two-mass oscillator's automatic step for a Bingham damper.

use crate::support as common;
use mrarm_core::analysis::stroke::{drive, StrokeTest};
use mrarm_core::damper::bouc_wen::BoucWen;
use mrarm_core::damper::{Damper, DamperKind};
use mrarm_core::run::run;
use mrarm_core::scenario::DamperModel;

fn bouc_wen(extra: impl FnOnce(&mut BoucWen)) -> Damper {
    let mut d = Damper::of(DamperModel::BoucWen);
    d.thermal.heat_transfer = 0.0; // adiabatic: the temperature rise is the heat
    if let DamperKind::BoucWen(bw) = &mut d.kind {
        extra(bw);
    }
    d
}

#[test]
fn bouc_wen_heat_is_the_work_lost_over_a_cycle() {
    // Spencer's test: 1.5 cm at 2.5 Hz, at 0, 0.75 and 2.25 V
    for volts in [0.0, 0.75, 2.25] {
        let d = bouc_wen(|_| {});
        let test = StrokeTest {
            amplitude: 0.015,
            frequency: 2.5,
            cycles: 3,
            current: volts / 1.125,
            points_per_cycle: 400,
        };
        let w = std::f64::consts::TAU * test.frequency;
        let (a, i) = (test.amplitude, test.current);
        let p = drive(
            &d,
            &|t| (a * (w * t).sin(), a * w * (w * t).cos(), i),
            1200,
            1.0 / 1000.0,
            100,
        );
        let c = d.thermal.heat_capacity;
        // the last cycle closes: heat equals the work done on the damper
        let (p0, p1) = (&p[800], &p[1200]);
        let work = p1.work - p0.work;
        let heat = c * (p1.temperature - p0.temperature);
        assert!(work > 0.5, "{volts} V: work {work} J");
        assert!(
            (heat / work - 1.0).abs() < 2e-3,
            "{volts} V: heat {heat} J, work {work} J"
        );
        // within a cycle the springs and the accumulator return energy (R v < 0 at times), but the
        // dissipated power never changes sign: adiabatic, the temperature never falls
        let returns = p.windows(2).any(|q| q[1].work < q[0].work - 1e-9);
        assert!(returns, "{volts} V: the stored energy should show");
        for q in p.windows(2) {
            assert!(
                q[1].temperature >= q[0].temperature - 1e-12,
                "{volts} V: temperature fell at t = {}",
                q[1].t
            );
        }
    }
}

#[test]
fn bouc_wen_asymptote_is_the_sliding_force() {
    // without k0 and k1 the model slides at constant speed with z = z_max and y' =
    // (alpha z_max + c0 v) / (c0 + c1): F = c1 / (c0 + c1) (c0 v + alpha z_max)
    for volts in [0.0, 1.0, 2.25] {
        let d = bouc_wen(|c| {
            c.k0 = 0.0;
            c.k1 = 0.0;
        });
        let v = 0.2;
        let i = volts / 1.125;
        let p = drive(&d, &|t| (v * t, v, i), 200, 1e-3, 100);
        let f = p.last().unwrap().f;
        let steady = d.steady_force(v, i, 40.0);
        assert!(
            (steady / f - 1.0).abs() < 1e-6,
            "{volts} V: sliding force {f} N, asymptote {steady} N"
        );
        // and it is odd in v
        assert!((d.steady_force(-v, i, 40.0) + steady).abs() < 1e-9);
    }
}

#[test]
fn bouc_wen_asymptote_on_spencers_loop() {
    // the published prototype (k0, k1 present) at its loop's peak speed: the asymptote plus the
    // accumulator force k1 (x - x0) is the loop's force within 3 % (the asymptote without the
    // c1 / (c0 + c1) factor is off by 7 %)
    for volts in [0.0, 2.25] {
        let d = bouc_wen(|_| {});
        let (a, f) = (0.015, 2.5);
        let w = std::f64::consts::TAU * f;
        let i = volts / 1.125;
        let n = 1200;
        let p = drive(
            &d,
            &|t| (a * (w * t).sin(), a * w * (w * t).cos(), i),
            n,
            1e-3,
            100,
        );
        // the last upward zero crossing of x: peak speed
        let q = p[800..].iter().max_by(|x, y| x.v.total_cmp(&y.v)).unwrap();
        let DamperKind::BoucWen(bw) = &d.kind else {
            unreachable!()
        };
        let accumulator = bw.force_scale * bw.k1 * (q.x - bw.x0);
        let predicted = d.steady_force(q.v, i, 40.0) + accumulator;
        assert!(
            (predicted / q.f - 1.0).abs() < 0.03,
            "{volts} V: loop force {} N at {} m/s, predicted {predicted} N",
            q.f,
            q.v
        );
    }
}

#[test]
fn bouc_wen_robot_at_the_automatic_step_matches_a_fine_step() {
    let o = [
        "damper1.model=bouc-wen",
        "damper2.model=bouc-wen",
        "sim.duration=5",
    ];
    let auto = run(common::preset_model("default", &o), false, &mut |_| {}).unwrap();
    let mut fine = o.to_vec();
    fine.push("sim.dt=1e-5");
    let fine = run(common::preset_model("default", &fine), false, &mut |_| {}).unwrap();
    let (a, f) = (&auto.summary, &fine.summary);
    eprintln!(
        "automatic largest step {} s: rms dC {} vs {} m, peak {} vs {} m",
        a.dt, a.rms_d_c, f.rms_d_c, a.peak_d_c, f.peak_d_c
    );
    assert!(
        a.dt > 1e-4,
        "the step at rest should exceed the old fixed 1e-4 s"
    );
    assert!((a.rms_d_c / f.rms_d_c - 1.0).abs() < 5e-3);
    assert!((a.peak_d_c / f.peak_d_c - 1.0).abs() < 5e-3);
    assert!((a.energy_1 / f.energy_1 - 1.0).abs() < 5e-3);
}

#[test]
fn light_unsprung_mass_bingham_converges_at_the_automatic_step() {
    // a 1 kg unsprung mass: the damper's near-rest stiffness acts on the reduced mass (about
    // 0.98 kg), not on the arm's joint inertia
    for law in ["constant", "skyhook"] {
        let o = [
            "quarter_car.unsprung_mass=1.0",
            "control.current1=2.0",
            &format!("control.law={law}"),
        ];
        let model = common::preset_model("quarter-car", &o);
        let dt = model.dt;
        let auto = run(model, false, &mut |_| {}).unwrap();
        let fine_dt = format!("sim.dt={}", dt / 10.0);
        let mut fine = o.to_vec();
        fine.push(&fine_dt);
        let fine = run(
            common::preset_model("quarter-car", &fine),
            false,
            &mut |_| {},
        )
        .unwrap();
        let (a, f) = (&auto.summary, &fine.summary);
        let (aa, fa) = (a.rms_body_acc.unwrap(), f.rms_body_acc.unwrap());
        eprintln!("{law}: automatic dt {dt} s, rms body acc {aa} vs {fa} m/s^2");
        assert!((aa / fa - 1.0).abs() < 0.01, "{law}: {aa} vs {fa}");
        assert!((a.f_zef.unwrap() / f.f_zef.unwrap() - 1.0).abs() < 0.01);
    }
}
