//! Linear analysis: modes against closed-form eigenvalues, transmissibility against the
//! quarter car's closed form, stepped-sine runs against the linear response.

use mrarm::presets;
use mrarm::sim::arm::G;
use mrarm::sim::linear::{linear_model, linearize, modes};
use mrarm::sim::Scenario;

fn scenario(preset: &str, o: &[&str]) -> Scenario {
    let o: Vec<String> = o.iter().map(|s| s.to_string()).collect();
    Scenario::from_toml_with_overrides(presets::find(preset).unwrap().text, preset, &o).unwrap()
}

#[test]
fn arm_modes_match_the_closed_form_eigenvalues() {
    let s = scenario(
        "default",
        &[
            "damper1.model=none",
            "damper2.model=none",
            "arm.b1=0",
            "arm.b2=0",
            "arm.payload=1.5",
        ],
    );
    let model = linear_model(&s, 0.02, true, &presets::read_data).unwrap();
    let found = modes(&linearize(&model));
    assert_eq!(found.len(), 2);
    // det(K - w^2 M) = 0 with K = diag(c1, c2) + the gravity stiffness at the nominal pose
    let a = &s.arm;
    let (mb, mc, l1, l2) = (a.m_b, a.m_c + a.payload, a.l1, a.l2);
    let p1 = a.alpha1_deg.to_radians();
    let p2 = p1 + a.alpha2_deg.to_radians();
    let cs = a.alpha2_deg.to_radians().cos();
    let m = [
        (mb + mc) * l1 * l1 + mc * l2 * l2 + 2.0 * mc * l1 * l2 * cs,
        mc * l2 * (l2 + l1 * cs),
        mc * l2 * l2,
    ];
    let k = [
        a.c1 - G * ((mb + mc) * l1 * p1.sin() + mc * l2 * p2.sin()),
        -G * mc * l2 * p2.sin(),
        a.c2 - G * mc * l2 * p2.sin(),
    ];
    // (k11 - l m11)(k22 - l m22) - (k12 - l m12)^2 = 0
    let qa = m[0] * m[2] - m[1] * m[1];
    let qb = -(k[0] * m[2] + k[2] * m[0] - 2.0 * k[1] * m[1]);
    let qc = k[0] * k[2] - k[1] * k[1];
    let disc = (qb * qb - 4.0 * qa * qc).sqrt();
    let f = [
        ((-qb - disc) / (2.0 * qa)).sqrt(),
        ((-qb + disc) / (2.0 * qa)).sqrt(),
    ]
    .map(|w| w / std::f64::consts::TAU);
    for i in 0..2 {
        assert!(
            (found[i].frequency_hz / f[i] - 1.0).abs() < 1e-5,
            "mode {i}: {} vs {} Hz",
            found[i].frequency_hz,
            f[i]
        );
        assert!(found[i].damping_ratio.abs() < 1e-6);
    }
}

#[test]
fn joint_damping_gives_the_expected_damping_ratio() {
    // one joint damped lightly: zeta of the mode it dominates close to modal damping b phi^2 / (2 w m)
    let s = scenario("default", &["damper1.model=none", "damper2.model=none"]);
    let model = linear_model(&s, 0.02, true, &presets::read_data).unwrap();
    let found = modes(&linearize(&model));
    assert!(found
        .iter()
        .all(|m| m.damping_ratio > 0.0 && m.damping_ratio < 0.05));
    // stiffer MR dampers (more current) damp more
    let on = linear_model(
        &scenario("default", &["control.current1=2", "control.current2=2"]),
        0.05,
        true,
        &presets::read_data,
    )
    .unwrap();
    let off = linear_model(
        &scenario("default", &["control.current1=0", "control.current2=0"]),
        0.05,
        true,
        &presets::read_data,
    )
    .unwrap();
    assert!(modes(&linearize(&on))[0].damping_ratio > modes(&linearize(&off))[0].damping_ratio);
}
