//! Linear and stepped-sine FRFs from the road (issue 7, item 9): the linear response has no
//! geometric filtering, the stepped sines see the road through the wheel's envelope. Below the
//! bridging amplitude `1 / (r k^2)` they agree; above it the wheel bridges the troughs.

use crate::support as common;
use mrarm_core::analysis::frf::{linear_frf, nonlinear_frf, Input};
use mrarm_core::presets;
use mrarm_core::Scenario;

fn quarter_car(radius: f64) -> Scenario {
    let wheel = format!("quarter_car.wheel_radius={radius}");
    common::preset_scenario(
        "quarter-car",
        &[
            "quarter_car.damper.model=viscous",
            "quarter_car.damper.damping=1000",
            "quarter_car.damper.viscosity_temperature_coefficient=0",
            "control.law=constant",
            "terrain.profile=flat",
            &wheel,
        ],
    )
}

#[test]
fn the_wheel_envelope_explains_the_road_frf_gap() {
    let f = [15.0];
    let s = quarter_car(0.07);
    let lin = linear_frf(&s, Input::Road, "z_s", &f, 0.02, &presets::read_data).unwrap()[0];
    // bridging amplitude at 15 Hz, 0.6 m/s, r = 7 cm: 1 / (r k^2) = 0.58 mm
    let small = nonlinear_frf(&s, Input::Road, "z_s", &f, 1e-4, &presets::read_data).unwrap()[0];
    let large = nonlinear_frf(&s, Input::Road, "z_s", &f, 2e-3, &presets::read_data).unwrap()[0];
    assert!(
        (small.magnitude / lin.magnitude - 1.0).abs() < 0.01,
        "{} vs {}",
        small.magnitude,
        lin.magnitude
    );
    assert!(large.magnitude < 0.6 * lin.magnitude, "{}", large.magnitude);
    // a wheel far smaller than the wavelength follows the road: no bridging at 2 mm either
    let point = quarter_car(0.001);
    let p = nonlinear_frf(&point, Input::Road, "z_s", &f, 2e-3, &presets::read_data).unwrap()[0];
    assert!(
        (p.magnitude / lin.magnitude - 1.0).abs() < 0.03,
        "{}",
        p.magnitude
    );
}
