//! `frf` refuses an input or an output that the scenario's model does not have, naming it, the
//! model and what the model has, instead of printing a meaningless table.

use crate::support as common;
use mrarm_core::analysis::frf::{linear_frf, nonlinear_frf, Input};
use mrarm_core::presets;

#[test]
fn the_two_mass_oscillator_has_no_hinge_inputs() {
    let s = common::preset_scenario("quarter-car", &[]);
    for input in [Input::ZA, Input::Theta] {
        for e in [
            linear_frf(&s, input, "z_s", &[1.0, 2.0], 0.02, &presets::read_data).unwrap_err(),
            nonlinear_frf(&s, input, "z_s", &[1.0, 2.0], 1e-3, &presets::read_data).unwrap_err(),
        ] {
            let m = e.to_string();
            assert!(
                m.contains("--input")
                    && m.contains(input.name())
                    && m.contains("quarter-car model")
                    && m.contains("only: road"),
                "{m}"
            );
        }
    }
    // its road input and its own outputs still work
    assert!(linear_frf(
        &s,
        Input::Road,
        "z_u",
        &[1.0, 2.0],
        0.02,
        &presets::read_data
    )
    .is_ok());
}

#[test]
fn outputs_of_another_model_or_of_the_still_hull_are_refused() {
    let qc = common::preset_scenario("quarter-car", &[]);
    let m = linear_frf(
        &qc,
        Input::Road,
        "dC_z",
        &[1.0, 2.0],
        0.02,
        &presets::read_data,
    )
    .unwrap_err()
    .to_string();
    assert!(
        m.contains("dC_z") && m.contains("quarter-car model") && m.contains("z_s, z_u"),
        "{m}"
    );
    let robot = common::preset_scenario("default", &[]);
    let m = linear_frf(
        &robot,
        Input::Road,
        "z_s",
        &[1.0, 2.0],
        0.02,
        &presets::read_data,
    )
    .unwrap_err()
    .to_string();
    assert!(m.contains("z_s") && m.contains("robot model"), "{m}");
    // with the hull held still (z_A, theta inputs) its coordinates are no response: the stepped
    // sines used to print a table of zeros for them
    for out in ["z", "theta"] {
        let m = nonlinear_frf(
            &robot,
            Input::Theta,
            out,
            &[1.0, 2.0],
            1e-3,
            &presets::read_data,
        )
        .unwrap_err()
        .to_string();
        assert!(
            m.contains(&format!("`--output`: {out} ")) && m.contains("held still"),
            "{m}"
        );
    }
    // the road input moves the hull: z and theta are outputs then
    assert!(linear_frf(
        &robot,
        Input::Road,
        "theta",
        &[1.0, 2.0],
        0.02,
        &presets::read_data
    )
    .is_ok());
}

#[test]
fn the_command_prints_no_table_for_a_missing_input() {
    let out = common::mrarm()
        .args(["frf", "quarter-car", "--input", "z_A", "--output", "z_s"])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        out.stdout.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
    assert!(
        stderr.contains("z_A") && stderr.contains("quarter-car") && stderr.contains("road"),
        "{stderr}"
    );
}
