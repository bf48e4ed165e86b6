//! Two-way coupling is the default (issue 7, item 1); one-way agrees with it in the limit of a
//! heavy hull, and a one-way run reports how valid it is.

use crate::support as common;
use mrarm_core::run::run;
use mrarm_core::scenario::Coupling;

/// The default robot with the chassis (hull mass and inertia, wheel masses, suspension and
/// track stiffness and damping) scaled by `k`: the same hull motion over the step, with the arm a
/// `1/k` smaller part of it.
fn scaled(k: f64, coupling: &str) -> mrarm_core::run::metrics::Summary {
    let mut o = mrarm_core::run::validity::scaled_chassis(k);
    o.push(format!("sim.coupling={coupling}"));
    let refs: Vec<&str> = o.iter().map(|s| s.as_str()).collect();
    run(common::preset_model("default", &refs), false, &mut |_| {})
        .unwrap()
        .summary
}

#[test]
fn two_way_is_the_default() {
    let model = common::preset_model("default", &[]);
    assert_eq!(model.coupling, Coupling::TwoWay);
    let s = mrarm_core::Scenario::from_toml_str("name = \"bare\"\n", "bare").unwrap();
    assert_eq!(s.sim.coupling_for(false), Coupling::TwoWay);
    // a recording can only drive the arm
    assert_eq!(s.sim.coupling_for(true), Coupling::OneWay);
    assert_eq!(
        common::preset_model("measured-motion", &[]).coupling,
        Coupling::OneWay
    );
}

#[test]
fn one_way_tends_to_two_way_for_a_heavy_hull() {
    let mut last = f64::INFINITY;
    // (the scenario's ranges allow k up to 250: 1000 kg per wheel station)
    for k in [1.0, 10.0, 250.0] {
        let (one, two) = (scaled(k, "one-way"), scaled(k, "two-way"));
        let rms = (one.rms_d_c / two.rms_d_c - 1.0).abs();
        let peak = (one.peak_d_c / two.peak_d_c - 1.0).abs();
        let share = one.one_way_arm_inertia_share.unwrap();
        eprintln!(
            "hull x{k}: arm share {:.4}; rms |dC| one-way {:.3} mm, two-way {:.3} mm ({:.2} %), peak {:.2} %",
            share,
            one.rms_d_c * 1e3,
            two.rms_d_c * 1e3,
            100.0 * rms,
            100.0 * peak
        );
        assert!(two.one_way_arm_inertia_share.is_none());
        assert!(rms < last, "the difference must shrink as the hull grows");
        last = rms;
        if k == 1.0 {
            assert!(rms > 0.2, "on the default robot the arm's reaction matters");
            assert!(!one.warnings.is_empty() && two.warnings.is_empty());
        }
        // the error vanishes with the arm's share
        if k > 1.0 {
            assert!(
                rms < 15.0 * share,
                "k {k}: error {rms} against share {share}"
            );
        }
        if k == 250.0 {
            assert!(
                share < 3e-3 && rms < 0.04 && peak < 0.04,
                "{share} {rms} {peak}"
            );
            assert!(one.warnings.is_empty(), "{:?}", one.warnings);
        }
    }
}

#[test]
fn one_way_reports_the_arms_share_of_the_pitch_inertia() {
    let model = common::preset_model("default", &["sim.coupling=one-way"]);
    let ch = model.chassis.clone();
    // by hand: J_O = J_hull + m_B |B|^2 + m_C |C|^2 with B, C at their nominal places from O
    let (a, l1, l2) = ([0.30, 0.20], 0.70, 0.60);
    let (p1, p2) = (40f64.to_radians(), (40f64 - 70.0).to_radians());
    let b = [a[0] + l1 * p1.cos(), a[1] + l1 * p1.sin()];
    let c = [b[0] + l2 * p2.cos(), b[1] + l2 * p2.sin()];
    let arm = 8.0 * (b[0] * b[0] + b[1] * b[1]) + 5.0 * (c[0] * c[0] + c[1] * c[1]);
    let share = arm / (ch.hull_inertia + arm);
    assert!((ch.arm_inertia_share() - share).abs() < 1e-12);
    let r = run(model, false, &mut |_| {}).unwrap();
    assert_eq!(
        r.summary.one_way_arm_inertia_share,
        Some(ch.arm_inertia_share())
    );
    assert!(r.summary.warnings[0].contains("two-way"));
}
