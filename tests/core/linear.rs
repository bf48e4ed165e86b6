//! Linear analysis: modes against closed-form eigenvalues, transmissibility against the
//! quarter car's closed form, stepped-sine runs against the linear response.

use crate::support::preset_scenario;
use mrarm_core::analysis::linear::{linear_model, linearize, modes};
use mrarm_core::parts::arm::G;
use mrarm_core::presets;
use mrarm_core::Scenario;

#[test]
fn arm_modes_match_the_closed_form_eigenvalues() {
    let s = preset_scenario(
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
    let found = modes(&linearize(&model).unwrap()).unwrap();
    assert_eq!(found.len(), 2);
    // det(K - w^2 M) = 0 with K = diag(c1, c2) + the gravity stiffness at the nominal pose
    let (m, k) = arm_matrices(&s);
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

/// Mass and stiffness matrices `[m11, m12, m22]`, `[k11, k12, k22]` of the arm on a fixed hull at
/// its nominal pose (gravity included).
fn arm_matrices(s: &Scenario) -> ([f64; 3], [f64; 3]) {
    let a = &s.arm;
    let (mb, mc, l1, l2) = (a.m_b, a.m_c + a.payload, a.l1, a.l2);
    let p1 = a.alpha1_deg.to_radians();
    let p2 = p1 + a.alpha2_deg.to_radians();
    let cs = a.alpha2_deg.to_radians().cos();
    (
        [
            (mb + mc) * l1 * l1 + mc * l2 * l2 + 2.0 * mc * l1 * l2 * cs,
            mc * l2 * (l2 + l1 * cs),
            mc * l2 * l2,
        ],
        [
            a.c1 - G * ((mb + mc) * l1 * p1.sin() + mc * l2 * p2.sin()),
            -G * mc * l2 * p2.sin(),
            a.c2 - G * mc * l2 * p2.sin(),
        ],
    )
}

#[test]
fn joint_damping_gives_the_modal_damping_ratio() {
    // light joint damping B = diag(b1, b2): each mode's damping ratio is, to first order,
    // zeta = phi' B phi / (2 w phi' M phi) with phi the undamped mode shape
    let s = preset_scenario("default", &["damper1.model=none", "damper2.model=none"]);
    let model = linear_model(&s, 0.02, true, &presets::read_data).unwrap();
    let found = modes(&linearize(&model).unwrap()).unwrap();
    assert_eq!(found.len(), 2);
    let (m, k) = arm_matrices(&s);
    let qa = m[0] * m[2] - m[1] * m[1];
    let qb = -(k[0] * m[2] + k[2] * m[0] - 2.0 * k[1] * m[1]);
    let qc = k[0] * k[2] - k[1] * k[1];
    let disc = (qb * qb - 4.0 * qa * qc).sqrt();
    for (i, lambda) in [(-qb - disc) / (2.0 * qa), (-qb + disc) / (2.0 * qa)]
        .into_iter()
        .enumerate()
    {
        let w = lambda.sqrt();
        let phi = [-(k[1] - lambda * m[1]), k[0] - lambda * m[0]];
        let modal_mass =
            m[0] * phi[0] * phi[0] + 2.0 * m[1] * phi[0] * phi[1] + m[2] * phi[1] * phi[1];
        let modal_damping = s.arm.b1 * phi[0] * phi[0] + s.arm.b2 * phi[1] * phi[1];
        let zeta = modal_damping / (2.0 * w * modal_mass);
        assert!(
            (found[i].damping_ratio / zeta - 1.0).abs() < 0.01,
            "mode {i}: zeta {} against {zeta}",
            found[i].damping_ratio
        );
    }
    // stiffer MR dampers (more current) damp more
    let on = linear_model(
        &preset_scenario("default", &["control.current1=2", "control.current2=2"]),
        0.05,
        true,
        &presets::read_data,
    )
    .unwrap();
    let off = linear_model(
        &preset_scenario("default", &["control.current1=0", "control.current2=0"]),
        0.05,
        true,
        &presets::read_data,
    )
    .unwrap();
    assert!(
        modes(&linearize(&on).unwrap()).unwrap()[0].damping_ratio
            > modes(&linearize(&off).unwrap()).unwrap()[0].damping_ratio
    );
}

const LINEAR_QC: &[&str] = &[
    "quarter_car.damper.model=viscous",
    "quarter_car.damper.damping=800",
    "quarter_car.damper.viscosity_temperature_coefficient=0",
    "control.law=constant",
    "quarter_car.speed=2",
];

#[test]
fn quarter_car_transmissibility_matches_the_closed_form() {
    use mrarm_core::analysis::frf::{linear_frf, Input};
    use mrarm_core::parts::oscillator::QuarterCarModel;
    let s = preset_scenario("quarter-car", LINEAR_QC);
    let qc = QuarterCarModel::from_config(&s.quarter_car);
    let fs: Vec<f64> = (0..40).map(|k| 0.3 * 1.12f64.powi(k)).collect();
    let got = linear_frf(&s, Input::Road, "z_s", &fs, 0.02, &presets::read_data).unwrap();
    for p in got {
        let (mag, phase) = qc.transmissibility(800.0, p.f);
        assert!(
            (p.magnitude / mag - 1.0).abs() < 1e-4,
            "{} Hz: {} vs {}",
            p.f,
            p.magnitude,
            mag
        );
        assert!(
            (p.phase_deg - phase).abs() < 0.05,
            "{} Hz: {} vs {} deg",
            p.f,
            p.phase_deg,
            phase
        );
    }
}

#[test]
fn stepped_sines_of_linear_scenarios_match_the_linear_response() {
    use mrarm_core::analysis::frf::{linear_frf, nonlinear_frf, Input};
    let fs = [1.5, 4.0, 9.0];
    let cases: Vec<(Scenario, Input, &str)> = vec![
        (
            preset_scenario("quarter-car", LINEAR_QC),
            Input::Road,
            "z_s",
        ),
        (
            preset_scenario(
                "default",
                &[
                    // stiff joints: their modes decay within the stepped sine's settling time
                    "arm.c1=10000",
                    "arm.c2=4500",
                    "damper1.model=viscous",
                    "damper2.model=viscous",
                    "damper1.viscosity_temperature_coefficient=0",
                    "damper2.viscosity_temperature_coefficient=0",
                ],
            ),
            Input::ZA,
            "dC_z",
        ),
        (
            preset_scenario(
                "default",
                &[
                    "arm.c1=10000",
                    "arm.c2=4500",
                    "damper1.model=none",
                    "damper2.model=none",
                ],
            ),
            Input::Theta,
            "q1",
        ),
    ];
    for (s, input, out) in cases {
        let lin = linear_frf(&s, input, out, &fs, 0.02, &presets::read_data).unwrap();
        let amp = if input == Input::Theta { 1e-4 } else { 1e-3 };
        let non = nonlinear_frf(&s, input, out, &fs, amp, &presets::read_data).unwrap();
        for (a, b) in lin.iter().zip(&non) {
            assert!(
                (b.magnitude / a.magnitude - 1.0).abs() < 0.02,
                "{input:?} {} Hz: {} vs {}",
                a.f,
                b.magnitude,
                a.magnitude
            );
            let dp = mrarm_core::parts::oscillator::wrap_deg(b.phase_deg - a.phase_deg);
            assert!(
                dp.abs() < 2.0,
                "{input:?} {} Hz: phase {} vs {}",
                a.f,
                b.phase_deg,
                a.phase_deg
            );
        }
    }
}

#[test]
fn a_degenerate_bouc_wen_damper_is_an_error_not_a_hang() {
    let s = preset_scenario(
        "default",
        &[
            "damper1.model=bouc-wen",
            "damper1.gamma=0",
            "damper1.beta=0",
        ],
    );
    let e = linear_model(&s, 0.02, true, &presets::read_data)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("damper1") && e.contains("bouc-wen") && e.contains("gamma"),
        "{e}"
    );
}

/// The complex mode shape `shape + i shape_imag` is the position part `x` of an eigenvector of
/// `A = [[0, I], [K, C]]`: `(lambda^2 - lambda C - K) x = 0` with
/// `lambda = -zeta w + i w sqrt(1 - zeta^2)`, for every mode of the full robot with its MR dampers
/// (heavily damped modes, whose components lag one another, included).
#[test]
fn complex_mode_shapes_are_eigenvectors() {
    use nalgebra::Complex;
    let s = preset_scenario("default", &[]);
    let model = linear_model(&s, 0.02, false, &presets::read_data).unwrap();
    let lin = linearize(&model).unwrap();
    let n = lin.pos.len();
    let found = modes(&lin).unwrap();
    assert!(found.len() >= 3);
    let mut lagging = 0;
    for m in &found {
        let w = std::f64::consts::TAU * m.frequency_hz;
        let l = Complex::new(
            -m.damping_ratio * w,
            w * (1.0 - m.damping_ratio * m.damping_ratio).sqrt(),
        );
        let x: Vec<Complex<f64>> = m
            .shape
            .iter()
            .zip(&m.shape_imag)
            .map(|(re, im)| Complex::new(*re, *im))
            .collect();
        let scale = l.norm_sqr();
        for i in 0..n {
            let mut r = l * l * x[i];
            for (j, xj) in x.iter().enumerate() {
                r -= (Complex::new(lin.a[(n + i, j)], 0.0) + l * lin.a[(n + i, n + j)]) * xj;
            }
            assert!(r.norm() < 1e-6 * scale, "mode {m:?}, row {i}: residual {r}");
        }
        if m.shape_imag.iter().any(|v| v.abs() > 0.05) {
            lagging += 1;
        }
    }
    assert!(lagging > 0, "a damped mode whose components lag: {found:?}");
}
