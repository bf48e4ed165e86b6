//! Static equilibrium: on a flat road nothing moves, with either coupling and every damper model.

use crate::support as common;
use mrarm_core::run::run;

fn assert_still(overrides: &[&str]) {
    let mut o = vec!["terrain.profile=flat", "sim.duration=2.0"];
    o.extend_from_slice(overrides);
    let model = common::preset_model("default", &o);
    let f_ref = model.chassis.static_load();
    let r = run(model, true, &mut |_| {}).unwrap();
    for s in &r.samples {
        assert!(
            s.d_c_abs() < 1e-9,
            "{overrides:?}: C moved {} m at t = {}",
            s.d_c_abs(),
            s.t
        );
        assert!(
            s.z_a.abs() < 1e-9 && s.theta.abs() < 1e-9,
            "{overrides:?}: hull moved at t = {}",
            s.t
        );
        assert!(
            (s.f_z - f_ref).abs() < 1e-6 * f_ref,
            "{overrides:?}: load changed at t = {}",
            s.t
        );
    }
    assert!(r.summary.rms_d_c < 1e-9);
}

#[test]
fn flat_road_one_way_nothing_moves() {
    assert_still(&[]);
}

#[test]
fn flat_road_two_way_nothing_moves() {
    assert_still(&["sim.coupling=two-way"]);
}

#[test]
fn flat_road_every_damper_model_nothing_moves() {
    for m in ["none", "viscous", "bingham", "maxwell", "bouc-wen"] {
        let a = format!("damper1.model={m}");
        let b = format!("damper2.model={m}");
        assert_still(&[&a, &b]);
    }
}

#[test]
fn static_loads_balance_weight_and_moment() {
    let model = common::preset_model("default", &[]);
    let ch = &model.chassis;
    let g = mrarm_core::parts::arm::G;
    let weight = (ch.total_mass + ch.stations().len() as f64 * ch.wheel_mass) * g;
    assert!((ch.static_load() - weight).abs() < 1e-9 * weight);
    // moment of the suspension loads about the hull CG equals that of the arm's weight
    let m_s: f64 = ch
        .stations()
        .iter()
        .zip(ch.suspension_static())
        .map(|(a, s)| a * s)
        .sum();
    let m_w = g * ch.total_mass * ch.cg_offset[0];
    assert!((m_s - m_w).abs() < 1e-9 * weight, "{m_s} vs {m_w}");
    // the arm sits forward, so the front station carries more than the rear one
    assert!(ch.contact_static()[4] > ch.contact_static()[0]);
}
