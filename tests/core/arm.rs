//! The arm's equations against an independent finite-difference Lagrangian, and energy
//! conservation of the undamped system (arm on a fixed base; hull and arm in two-way coupling).

use crate::support as common;
use mrarm_core::parts::arm::{ArmModel, G};
use mrarm_core::scenario::Arm;
use mrarm_core::Simulation;

/// Base motion used by the Lagrangian check: A(t), theta(t) and their derivatives.
fn base(t: f64) -> ([f64; 2], f64) {
    (
        [0.3 * (2.0 * t).sin(), 0.2 + 0.05 * (3.0 * t).sin()],
        0.1 * (2.5 * t).sin(),
    )
}

fn base_acc(t: f64) -> ([f64; 2], f64, f64, f64) {
    let acc = [-1.2 * (2.0 * t).sin(), -0.45 * (3.0 * t).sin()];
    (
        acc,
        0.1 * (2.5 * t).sin(),
        0.25 * (2.5 * t).cos(),
        -0.625 * (2.5 * t).sin(),
    )
}

/// Positions of B and C written out from the geometry of docs/model.md §4.
fn points(arm: &Arm, q: [f64; 2], t: f64) -> ([f64; 2], [f64; 2]) {
    let (a, th) = base(t);
    let p1 = th + arm.alpha1_deg.to_radians() + q[0];
    let p2 = p1 + arm.alpha2_deg.to_radians() + q[1];
    let b = [a[0] + arm.l1 * p1.cos(), a[1] + arm.l1 * p1.sin()];
    (b, [b[0] + arm.l2 * p2.cos(), b[1] + arm.l2 * p2.sin()])
}

/// L = T - Pi, velocities by central differences of the positions along (qd, 1).
fn lagrangian(arm: &Arm, tau0: [f64; 2], q: [f64; 2], qd: [f64; 2], t: f64) -> f64 {
    let e = 1e-5;
    let (bp, cp) = points(arm, [q[0] + e * qd[0], q[1] + e * qd[1]], t + e);
    let (bm, cm) = points(arm, [q[0] - e * qd[0], q[1] - e * qd[1]], t - e);
    let vb = [(bp[0] - bm[0]) / (2.0 * e), (bp[1] - bm[1]) / (2.0 * e)];
    let vc = [(cp[0] - cm[0]) / (2.0 * e), (cp[1] - cm[1]) / (2.0 * e)];
    let mc = arm.m_c + arm.payload;
    let t_kin = 0.5 * arm.m_b * (vb[0] * vb[0] + vb[1] * vb[1])
        + 0.5 * mc * (vc[0] * vc[0] + vc[1] * vc[1]);
    let (b, c) = points(arm, q, t);
    let pot =
        G * (arm.m_b * b[1] + mc * c[1]) + 0.5 * arm.c1 * q[0] * q[0] + 0.5 * arm.c2 * q[1] * q[1]
            - tau0[0] * q[0]
            - tau0[1] * q[1];
    t_kin - pot
}

#[test]
fn arm_equations_match_finite_difference_lagrangian() {
    let arm_cfg = Arm {
        payload: 2.0,
        ..Arm::default()
    };
    let arm = ArmModel::from_config(&arm_cfg, [0.0, 0.0]);
    let tau0 = [arm.tau10, arm.tau20];
    let tau_d = [3.0, -2.0];
    for &(q, qd, t) in &[
        ([0.02, -0.03], [0.4, -0.7], 0.3),
        ([-0.05, 0.04], [-1.1, 0.9], 1.7),
        ([0.0, 0.0], [0.0, 0.0], 2.2),
    ] {
        let (acc, th, dth, ddth) = base_acc(t);
        let qdd = arm.accelerations(th, dth, ddth, acc, q, qd, tau_d);
        // Euler-Lagrange residual d/dt dL/dqd - dL/dq + b qd - Q along q(s) = q + qd s + qdd s^2/2
        let h = 2e-3;
        let dl_dqd = |q: [f64; 2], qd: [f64; 2], t: f64, i: usize| {
            // L is quadratic in qd, so the central difference is exact for any step
            let e = 1e-2;
            let mut a = qd;
            let mut b = qd;
            a[i] += e;
            b[i] -= e;
            (lagrangian(&arm_cfg, tau0, q, a, t) - lagrangian(&arm_cfg, tau0, q, b, t)) / (2.0 * e)
        };
        for i in 0..2 {
            let at = |s: f64| {
                let qs = [
                    q[0] + qd[0] * s + 0.5 * qdd[0] * s * s,
                    q[1] + qd[1] * s + 0.5 * qdd[1] * s * s,
                ];
                let qds = [qd[0] + qdd[0] * s, qd[1] + qdd[1] * s];
                dl_dqd(qs, qds, t + s, i)
            };
            // Richardson-extrapolated central difference, O(h^4)
            let d = |h: f64| (at(h) - at(-h)) / (2.0 * h);
            let ddt = (4.0 * d(h / 2.0) - d(h)) / 3.0;
            let e = 1e-6;
            let mut qa = q;
            let mut qb = q;
            qa[i] += e;
            qb[i] -= e;
            let dl_dq = (lagrangian(&arm_cfg, tau0, qa, qd, t)
                - lagrangian(&arm_cfg, tau0, qb, qd, t))
                / (2.0 * e);
            let b = [arm_cfg.b1, arm_cfg.b2][i];
            let residual = ddt - dl_dq + b * qd[i] - tau_d[i];
            // generalised forces here are tens of N m; a sign error in any term gives > 1 N m
            assert!(
                residual.abs() < 2e-3,
                "row {i} at t = {t}: residual {residual} N m"
            );
        }
    }
}

/// A scenario whose base stays put: prescribed motion of zeros, speed 0.
const FIXED_BASE: &str = r#"
[sim]
duration = 5.0
output_rate = 100.0
dt = 1e-4
[chassis]
speed = 0.0
motion = "zeros.csv"
[arm]
b1 = 0.0
b2 = 0.0
payload = 1.5
[damper1]
model = "none"
[damper2]
model = "none"
"#;

#[test]
fn undamped_arm_on_fixed_base_conserves_energy() {
    let zeros: String = std::iter::once("t,z_A,theta\n".to_string())
        .chain((0..=60).map(|i| format!("{},0,0\n", i as f64 * 0.1)))
        .collect();
    let s = mrarm_core::Scenario::from_toml_str(FIXED_BASE, "test").unwrap();
    let model = mrarm_core::Model::build(&s, &|_| Ok(zeros.clone())).unwrap();
    let lay = model.layout;
    let cfg = model.scenario.arm.clone();
    let mc = cfg.m_c + cfg.payload;
    let tau0 = [model.arm.tau10, model.arm.tau20];
    let mut sim = Simulation::new(model);
    sim.state.y[lay.arm] = 0.03;
    sim.state.y[lay.arm + 1] = -0.05;
    sim.state.y[lay.arm + 3] = 0.4;
    let energy = |y: &[f64]| {
        let (q1, q2, w1, w2) = (y[lay.arm], y[lay.arm + 1], y[lay.arm + 2], y[lay.arm + 3]);
        let p1 = cfg.alpha1_deg.to_radians() + q1;
        let p2 = p1 + cfg.alpha2_deg.to_radians() + q2;
        let vb = [-cfg.l1 * w1 * p1.sin(), cfg.l1 * w1 * p1.cos()];
        let vc = [
            vb[0] - cfg.l2 * (w1 + w2) * p2.sin(),
            vb[1] + cfg.l2 * (w1 + w2) * p2.cos(),
        ];
        let zb = cfg.l1 * p1.sin();
        let zc = zb + cfg.l2 * p2.sin();
        0.5 * cfg.m_b * (vb[0] * vb[0] + vb[1] * vb[1])
            + 0.5 * mc * (vc[0] * vc[0] + vc[1] * vc[1])
            + G * (cfg.m_b * zb + mc * zc)
            + 0.5 * cfg.c1 * q1 * q1
            + 0.5 * cfg.c2 * q2 * q2
            - tau0[0] * q1
            - tau0[1] * q2
    };
    let e0 = energy(&sim.state.y);
    let kinetic_scale = 0.5 * cfg.c2 * 0.05 * 0.05;
    let mut max_err: f64 = 0.0;
    let mut moved = 0.0f64;
    for k in 1..=50 {
        sim.advance(k as f64 * 0.1, &mut |_| {}).unwrap();
        max_err = max_err.max((energy(&sim.state.y) - e0).abs());
        moved = moved.max((sim.state.y[lay.arm] - 0.03).abs());
    }
    assert!(moved > 0.01, "the arm must oscillate");
    assert!(
        max_err < 1e-6 * kinetic_scale.max(1.0),
        "energy drift {max_err} J"
    );
}

#[test]
fn two_way_coupling_conserves_energy_without_damping() {
    let model = common::preset_model(
        "default",
        &[
            "terrain.profile=flat",
            "chassis.speed=0.0",
            "chassis.suspension_damping=0.0",
            "chassis.track_damping=0.0",
            "arm.b1=0.0",
            "arm.b2=0.0",
            "damper1.model=none",
            "damper2.model=none",
            "sim.coupling=two-way",
            "sim.dt=1e-4",
            // the stiff joints this bound was set with (the default is now docs/model.md §13's 4000 / 1800)
            "arm.c1=10000",
            "arm.c2=4500",
        ],
    );
    let lay = model.layout;
    let ch = model.chassis.clone();
    let arm = model.arm.clone();
    let a = ch.hinge;
    let mut sim = Simulation::new(model);
    sim.state.y[lay.hull] = 0.01;
    sim.state.y[lay.hull_rate + 1] = 0.2;
    sim.state.y[lay.arm] = 0.02;
    let energy = |y: &[f64]| {
        let (z, th, dz, dth) = (
            y[lay.hull],
            y[lay.hull + 1],
            y[lay.hull_rate],
            y[lay.hull_rate + 1],
        );
        let q = [y[lay.arm], y[lay.arm + 1]];
        let dq = [y[lay.arm + 2], y[lay.arm + 3]];
        let (s, c) = th.sin_cos();
        let ao = [a[0] * c - a[1] * s, a[0] * s + a[1] * c];
        let p1 = th + arm.alpha1 + q[0];
        let p2 = p1 + arm.alpha2 + q[1];
        let b = [ao[0] + arm.l1 * p1.cos(), ao[1] + arm.l1 * p1.sin()];
        let cc = [b[0] + arm.l2 * p2.cos(), b[1] + arm.l2 * p2.sin()];
        let va = [-dth * ao[1], dz + dth * ao[0]];
        let w1 = dth + dq[0];
        let w2 = w1 + dq[1];
        let vb = [
            va[0] - arm.l1 * w1 * p1.sin(),
            va[1] + arm.l1 * w1 * p1.cos(),
        ];
        let vc = [
            vb[0] - arm.l2 * w2 * p2.sin(),
            vb[1] + arm.l2 * w2 * p2.cos(),
        ];
        let mut e = 0.5 * ch.hull_mass * dz * dz + 0.5 * ch.hull_inertia * dth * dth;
        e += 0.5 * arm.m_b * (vb[0] * vb[0] + vb[1] * vb[1])
            + 0.5 * arm.m_c * (vc[0] * vc[0] + vc[1] * vc[1]);
        e += G * (ch.hull_mass * z + arm.m_b * (z + b[1]) + arm.m_c * (z + cc[1]));
        e += 0.5 * arm.c1 * q[0] * q[0] + 0.5 * arm.c2 * q[1] * q[1]
            - arm.tau10 * q[0]
            - arm.tau20 * q[1];
        for i in 0..lay.wheels {
            let zw = y[lay.wheel + i];
            let dzw = y[lay.wheel_rate + i];
            let es = zw - z - ch.stations()[i] * s;
            let et = -zw;
            e += 0.5 * ch.wheel_mass * dzw * dzw + G * ch.wheel_mass * zw;
            e += ch.suspension_static()[i] * es + 0.5 * ch.k_s * es * es;
            // the contact only pushes: beyond lift-off its potential stays constant
            let w = ch.contact_static()[i];
            e += if w + ch.k_t * et >= 0.0 {
                w * et + 0.5 * ch.k_t * et * et
            } else {
                -w * w / (2.0 * ch.k_t)
            };
        }
        e
    };
    let e0 = energy(&sim.state.y);
    let mut max_err: f64 = 0.0;
    for k in 1..=20 {
        sim.advance(k as f64 * 0.1, &mut |_| {}).unwrap();
        max_err = max_err.max((energy(&sim.state.y) - e0).abs());
    }
    // the initial perturbation stores about 4 J; a missing coupling term breaks this by far more
    assert!(max_err < 1e-4, "energy drift {max_err} J");
}

#[test]
fn two_way_tends_to_one_way_for_a_heavy_hull() {
    // an arm 1000 times lighter and softer (same frequencies) barely pushes back on the hull
    let heavy = [
        "arm.m_b=0.008",
        "arm.m_c=0.005",
        "arm.c1=10",
        "arm.c2=4.5",
        "arm.b1=0.006",
        "arm.b2=0.003",
        "damper1.model=none",
        "damper2.model=none",
        "sim.duration=4.0",
    ];
    let run = |coupling: &str| {
        let mut o = heavy.to_vec();
        let c = format!("sim.coupling={coupling}");
        o.push(&c);
        mrarm_core::run(common::preset_model("default", &o), false, &mut |_| {})
            .unwrap()
            .summary
    };
    let (a, b) = (run("one-way"), run("two-way"));
    let rel = (a.rms_d_c - b.rms_d_c).abs() / a.rms_d_c;
    assert!(a.rms_d_c > 1e-4, "the step must excite the arm");
    assert!(
        rel < 0.005,
        "one-way {} vs two-way {}",
        a.rms_d_c,
        b.rms_d_c
    );
}
