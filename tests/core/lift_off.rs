//! Static equilibrium with unilateral contact (issue 7, item 4): a robot whose centre of gravity
//! lies forward of where every station can carry load stands with its rear stations lifted (an
//! active set) and stays still; one whose centre of gravity lies outside the support is refused
//! with a tip-over error.

use crate::support as common;
use mrarm_core::parts::arm::G;
use mrarm_core::run::run;
use mrarm_core::Model;

/// A heavy payload on a long arm: the CG of hull and arm ends up at about x = 0.3 m, forward of
/// the 0.22 m up to which all five stations (at -0.44 .. 0.44 m) stay loaded.
const FORWARD: &[&str] = &[
    "arm.payload=30",
    "arm.l1=1.0",
    "chassis.hinge=[0.40, 0.20]",
    "arm.c1=20000",
    "arm.c2=9000",
];

#[test]
fn a_forward_centre_of_gravity_lifts_the_rear_stations() {
    let model = common::preset_model("default", FORWARD);
    let ch = &model.chassis;
    let x_cg = ch.cg_offset[0];
    assert!(x_cg > 0.25 && x_cg < 0.44, "x_cg = {x_cg}");
    // complementarity: a station carries load or has clearance, never both, never pulls
    for i in 0..ch.stations().len() {
        assert!(ch.contact_static()[i] >= 0.0);
        assert!(ch.gap()[i] >= 0.0);
        assert!(ch.contact_static()[i] == 0.0 || ch.gap()[i] == 0.0);
    }
    assert_eq!(ch.contact_static()[0], 0.0, "{:?}", ch.contact_static());
    assert!(ch.gap()[0] > 0.0);
    assert!(ch.contact_static()[4] > ch.contact_static()[3]);
    // balance: total contact load is the weight, the loads' moment about O the weight's moment
    let weight = (ch.total_mass + ch.stations().len() as f64 * ch.wheel_mass) * G;
    assert!((ch.static_load() - weight).abs() < 1e-9 * weight);
    let m: f64 = ch
        .stations()
        .iter()
        .zip(ch.contact_static())
        .map(|(a, w)| a * w)
        .sum();
    let m_weight = G * (ch.total_mass * x_cg + ch.wheel_mass * ch.stations().iter().sum::<f64>());
    assert!((m - m_weight).abs() < 1e-9 * weight, "{m} vs {m_weight}");
    // the touching stations lie on one line of the rigid hull: their wheel deflections
    // W_i / k_t and spring deflections S_i / k_s add up to a linear function of a_i
    let d: Vec<(f64, f64)> = (0..5)
        .filter(|&i| ch.contact_static()[i] > 0.0)
        .map(|i| {
            let s = ch.contact_static()[i] - ch.wheel_mass * G;
            (
                ch.stations()[i],
                ch.contact_static()[i] / ch.k_t + s / ch.k_s,
            )
        })
        .collect();
    assert!(d.len() >= 3);
    let slope = (d[1].1 - d[0].1) / (d[1].0 - d[0].0);
    for p in &d[2..] {
        let pred = d[0].1 + slope * (p.0 - d[0].0);
        assert!((p.1 - pred).abs() < 1e-12, "{d:?}");
    }
    // a lifted wheel's clearance continues that line: it would touch exactly at that sinkage
    let s0 = -ch.wheel_mass * G;
    let d0 = -ch.gap()[0] + s0 / ch.k_s; // hull point's push at station 1: w_1 + S_1 / k_s
    let pred = d[0].1 + slope * (ch.stations()[0] - d[0].0);
    assert!((d0 - pred).abs() < 1e-12, "{d0} vs {pred}");
}

#[test]
fn a_robot_on_lifted_stations_stands_still_and_then_rides_the_step() {
    for coupling in ["one-way", "two-way"] {
        let c = format!("sim.coupling={coupling}");
        let mut o = FORWARD.to_vec();
        o.extend_from_slice(&["terrain.profile=flat", "sim.duration=2.0", &c]);
        let r = run(common::preset_model("default", &o), true, &mut |_| {}).unwrap();
        for s in &r.samples {
            assert!(
                s.d_c_abs() < 1e-9 && s.theta.abs() < 1e-9,
                "{coupling}: moved at {}",
                s.t
            );
            assert_eq!(s.f_zi[0], 0.0);
        }
        let mut o = FORWARD.to_vec();
        o.push(&c);
        let r = run(common::preset_model("default", &o), true, &mut |_| {}).unwrap();
        assert!(r.summary.peak_d_c > 1e-3 && r.summary.peak_d_c < 0.5);
    }
}

#[test]
fn a_centre_of_gravity_beyond_the_front_station_is_a_tip_over() {
    let s = common::preset_scenario(
        "default",
        &[
            "arm.payload=60",
            "arm.l1=1.2",
            "chassis.hinge=[0.44, 0.20]",
            "arm.alpha1_deg=10",
        ],
    );
    let e = Model::build(&s, &mrarm_core::presets::read_data)
        .unwrap_err()
        .to_string();
    for part in [
        "tip over",
        "centre of gravity",
        "outside its support",
        "0.44",
        "chassis.wheel_x",
    ] {
        assert!(e.contains(part), "`{e}` lacks `{part}`");
    }
}
