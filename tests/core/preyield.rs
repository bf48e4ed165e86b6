//! MR dampers that hold (issue 7, item 5; docs/model.md, "Dampers that hold"): the Bingham
//! damper's elastic-plastic pre-yield element stops the arm and holds a residual deflection, which
//! converges to the rigid-plastic limit as the pre-yield stiffness grows, at the automatic step of
//! the regularised model or a larger one.

use crate::support as common;

use common::preset_model;
use mrarm_core::analysis::stroke::drive;
use mrarm_core::damper::bingham::Bingham;
use mrarm_core::damper::{Damper, DamperKind};
use mrarm_core::run;

fn bingham_damper(k: f64) -> (Damper, Bingham) {
    let b = Bingham {
        preyield_stiffness: k,
        response_time: 0.0,
        ..Bingham::default()
    };
    let mut d = Damper::of(mrarm_core::damper::DamperModel::Bingham);
    d.kind = DamperKind::Bingham(b.clone());
    (d, b)
}

/// The part of the yield force that grows with the flow at rod speed `v`, signed [N].
fn flow(b: &Bingham, v: f64, i: f64) -> f64 {
    let (eta, tau) = (b.fluid.viscosity_40, b.fluid.yield_stress(b.field(i)));
    (b.yield_force(v, eta, tau) - b.yield_force(0.0, eta, tau)) * v.signum()
}

/// The yield and seal force at rest [N].
fn yield_force(b: &Bingham, i: f64) -> f64 {
    let eta = b.fluid.viscosity_40;
    b.yield_force(0.0, eta, b.fluid.yield_stress(b.field(i))) + b.seal_friction
}

#[test]
fn below_its_yield_force_the_damper_is_a_spring_and_above_it_slips_at_the_yield_force() {
    let k = 1e7;
    let (d, b) = bingham_damper(k);
    let eta = b.fluid.viscosity_40;
    let fy = yield_force(&b, 1.0);
    // elastic: the force is the spring's, the deflection follows the stroke
    let e = 0.5 * fy / k;
    let el = b.elastic_force(1e-4, e, 1.0, eta);
    let want = b.viscous_coefficient(eta) * 1e-4 + flow(&b, 1e-4, 1.0) + k * e;
    assert!((el.force - want).abs() < 1e-9 * fy);
    assert_eq!(el.rate, 1e-4);
    // at the yield force and loading, the slider slips: no elastic rate, the force is F_y + c v
    let v = 0.05;
    let el = b.elastic_force(v, 1.01 * yield_force(&b, 1.0) / k, 1.0, eta);
    assert_eq!(el.rate, 0.0);
    let fy_v = b.yield_force(v, eta, b.fluid.yield_stress(b.field(1.0))) + b.seal_friction;
    assert!((el.force - (b.viscous_coefficient(eta) * v + fy_v)).abs() < 1e-9 * fy);
    // and unloading from the yield force is elastic again
    let el = b.elastic_force(-v, 1.01 * fy / k, 1.0, eta);
    assert_eq!(el.rate, -v);
    // a stroke far below the yield deflection is a pure spring on the rig: F = k x
    let a = 0.1 * fy / k;
    let w = std::f64::consts::TAU;
    let points = drive(
        &d,
        &|t| (a * (w * t).sin(), a * w * (w * t).cos(), 1.0),
        400,
        1.0 / 400.0,
        25,
    );
    for p in &points {
        let want = k * p.x + b.viscous_coefficient(eta) * p.v + flow(&b, p.v, 1.0);
        assert!((p.f - want).abs() < 1e-6 * fy, "{} against {want}", p.f);
    }
}

#[test]
fn a_large_stroke_reverses_its_force_over_twice_the_yield_deflection() {
    // on a 5 mm stroke at 0.5 Hz the force is a Bingham plateau; after each reversal it swings
    // from +F_y to -F_y elastically, over a stroke of 2 F_y / k
    let k = 1e7;
    let (d, b) = bingham_damper(k);
    let fy = yield_force(&b, 2.0);
    let (a, w) = (5e-3, std::f64::consts::PI);
    let points = drive(
        &d,
        &|t| (a * (w * t).sin(), a * w * (w * t).cos(), 2.0),
        20_000,
        2.0 / 20_000.0,
        4,
    );
    // after the top of the stroke (t = 0.5 s): from the last point at +0.9 F_y to the first at
    // -0.9 F_y, the stroke falls by 1.8 F_y / k (the viscous term is negligible at these speeds)
    let top = points.iter().position(|p| p.t >= 0.5).unwrap();
    let first = points[top..].iter().position(|p| p.f < 0.9 * fy).unwrap() + top;
    let last = points[first..]
        .iter()
        .position(|p| p.f < -0.9 * fy)
        .unwrap()
        + first;
    let travel = points[first].x - points[last].x;
    let want = 1.8 * fy / k;
    assert!(
        (travel / want - 1.0).abs() < 0.05,
        "reversal over {travel:.3e} m, want {want:.3e} m"
    );
    // between reversals the force holds at the yield plateau
    let mid = points.iter().position(|p| p.t >= 0.75).unwrap();
    assert!(
        (points[mid].f + fy).abs() < 0.05 * fy,
        "{} against -{fy}",
        points[mid].f
    );
    // and a cycle absorbs energy
    assert!(points.last().unwrap().work > 0.0);
}

fn residual(overrides: &[&str]) -> (f64, f64) {
    let model = preset_model("default", overrides);
    let dt = model.dt;
    (
        run(model, false, &mut |_| {}).unwrap().summary.residual_d_c,
        dt,
    )
}

fn both(key: &str, v: &str) -> [String; 2] {
    [format!("damper1.{key}={v}"), format!("damper2.{key}={v}")]
}

#[test]
fn the_residual_deflection_converges_to_the_rigid_plastic_limit() {
    // the limit: the regularised sign refined to v_s = 1e-5 m/s, which needs 10 µs steps
    let [a, b] = both("preyield_stiffness", "0");
    let [c, d] = both("smooth_velocity", "1e-5");
    let (limit, dt_limit) = residual(&[&a, &b, &c, &d]);
    assert!(dt_limit <= 1e-5, "{dt_limit}");
    assert!(limit > 1.5e-3, "the rigid-plastic arm holds {limit:.2e} m");
    // the regularised default creeps back most of the way
    let (tanh, dt_tanh) = residual(&[&a, &b]);
    assert!(tanh < 0.2 * limit, "{tanh:.2e} against {limit:.2e}");
    // the elastic-plastic element approaches the limit as its stiffness grows ...
    let mut errors = vec![];
    for k in ["2.5e6", "1e7", "4e7"] {
        let [e, f] = both("preyield_stiffness", k);
        let (r, dt) = residual(&[&e, &f]);
        errors.push((r / limit - 1.0).abs());
        // ... at steps no smaller than half of the regularised default's
        assert!(dt >= 0.5 * dt_tanh, "k = {k}: {dt} against {dt_tanh}");
    }
    assert!(errors[0] > errors[1] && errors[1] > errors[2], "{errors:?}");
    assert!(errors[2] < 0.01, "{errors:?}");
    // the default (1e7 N/m) holds within 10 % of the limit, at the regularised default's step
    let (r, dt) = residual(&[]);
    assert!(
        (r / limit - 1.0).abs() < 0.10,
        "{r:.3e} against {limit:.3e}"
    );
    assert!(dt >= dt_tanh, "{dt} against {dt_tanh}");
}

#[test]
fn the_residual_deflection_is_converged_at_the_automatic_step() {
    let (auto, dt) = residual(&[]);
    assert_eq!(dt, mrarm_core::plant::model::DEFAULT_DT);
    let (fine, _) = residual(&["sim.dt=1e-4"]);
    assert!(
        (auto / fine - 1.0).abs() < 0.005,
        "{auto:.4e} against {fine:.4e}"
    );
}
