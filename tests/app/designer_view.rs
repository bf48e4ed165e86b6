//! The damper designer view of the real app (egui_kittest, headless wgpu), driven through its
//! widgets: it opens from the top bar, shows the design `mrarm design` prints for the same inputs
//! (the binary is run beside it and its JSON compared), follows a changed target, names the
//! binding constraint of infeasible targets as the command does, refuses a bad input in the
//! view's words, switches to the rotary shear mode, and fits the designed damper to the running
//! setup.

use eframe::egui;
use egui::accesskit::Role;
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use mrarm_app::MrArmApp;
use mrarm_core::analysis::design::{DesignInputs, DesignMode};
use mrarm_core::damper::DamperKind;

use crate::harness;
use crate::support;

fn open_designer(h: &mut Harness<'_, MrArmApp>) {
    h.run_steps(2);
    h.get_by_label("damper designer").click();
    h.run_steps(3);
    assert!(h.state().designer.open, "the top bar opens the designer");
}

/// `mrarm design ARGS --json`: its exit code and JSON.
fn cli(args: &[&str]) -> (i32, serde_json::Value) {
    let out = support::mrarm()
        .arg("design")
        .args(args)
        .arg("--json")
        .output()
        .expect("runs mrarm");
    let json = serde_json::from_slice(&out.stdout).expect("JSON on stdout");
    (out.status.code().unwrap_or(-1), json)
}

/// The view's design: its table and the values of its outputs.
fn view_design(h: &Harness<'_, MrArmApp>) -> (String, Vec<f64>) {
    let r = h
        .state()
        .designer
        .result
        .clone()
        .expect("computed")
        .expect("valid inputs");
    let d = r.outcome.expect("feasible");
    (d.table, d.outputs.iter().map(|o| o.value).collect())
}

/// The CLI's design for the same inputs equals the view's: the same table, the same outputs.
fn assert_same_as_cli(h: &Harness<'_, MrArmApp>, args: &[&str]) {
    let (code, json) = cli(args);
    assert_eq!(code, 0, "mrarm design {args:?}: {json}");
    let (table, outputs) = view_design(h);
    assert_eq!(json["table"].as_str(), Some(table.as_str()), "{args:?}");
    let cli_outputs: Vec<f64> = json["outputs"]
        .as_array()
        .expect("outputs")
        .iter()
        .map(|o| o["value"].as_f64().expect("a number"))
        .collect();
    // serde_json reads a float back to within one unit in the last place (it is built without
    // `float_roundtrip`), so the values agree to 1e-14; the table above agrees to the byte
    assert_eq!(cli_outputs.len(), outputs.len());
    for (a, b) in cli_outputs.iter().zip(&outputs) {
        assert!(
            (a - b).abs() <= 1e-14 * a.abs().max(1e-300),
            "{args:?}: {a} against {b}"
        );
    }
    // and the inputs the view holds are the ones the command line built from those flags
    let cli_inputs: DesignInputs =
        serde_json::from_value(json["inputs"].clone()).expect("the inputs");
    assert_eq!(cli_inputs, h.state().designer.inputs);
}

fn save_shot(h: &mut Harness<'_, MrArmApp>, name: &str) {
    if let Ok(dir) = std::env::var("MRARM_KITTEST_SHOTS") {
        // for looking at the view: MRARM_KITTEST_SHOTS=/tmp/shots cargo test --test app designer_view::
        let img = h.render().expect("renders");
        let _ = std::fs::create_dir_all(&dir);
        img.save(format!("{dir}/{name}.png"))
            .expect("writes the screenshot");
    }
}

#[test]
fn the_view_shows_the_cli_design_and_follows_a_changed_target() {
    let mut h = harness::page(&[]);
    open_designer(&mut h);
    // the defaults are those of `mrarm design` without flags
    assert_eq!(h.state().designer.inputs, DesignInputs::default());
    assert_same_as_cli(&h, &[]);
    h.get_by_label("r1 = 7.2 mm · h = 0.50 mm · Lg = 11.4 mm · 56 turns");
    h.get_by_label_contains("meets the targets: 150.0 N at 2 A");
    save_shot(&mut h, "designer-1280x800");
    let before = view_design(&h).0;
    // "copy" puts the [damper1] table on the clipboard
    h.get_by_label("copy").scroll_to_me();
    h.run_steps(5);
    h.get_by_label("copy").click();
    let mut copied = false;
    for _ in 0..3 {
        h.step();
        copied |= h
            .output()
            .platform_output
            .commands
            .iter()
            .any(|c| matches!(c, egui::OutputCommand::CopyText(t) if *t == before));
    }
    assert!(copied, "the table is copied");

    // a larger force at full current: a larger damper, the same one the command line sizes
    h.get_by_role_and_label(Role::SpinButton, "force at full current, at least")
        .set_value_accesskit(300.0);
    h.run_steps(3);
    assert_eq!(h.state().designer.inputs.on_force, 300.0);
    let after = view_design(&h).0;
    assert_ne!(after, before, "the design follows the target");
    assert_same_as_cli(&h, &["--on-force", "300"]);
    let d = h
        .state()
        .designer
        .result
        .clone()
        .unwrap()
        .unwrap()
        .outcome
        .unwrap();
    assert!(d.on_force >= 300.0 && d.off_force <= 20.0, "{d:?}");
    let shown = format!(
        "r1 = {:.1} mm · h = {:.2} mm · Lg = {:.1} mm · {:.0} turns",
        d.candidate.radius * 1e3,
        d.candidate.gap * 1e3,
        d.candidate.pole_length * 1e3,
        d.candidate.coil_turns
    );
    h.get_by_label(&shown);
    // a length typed in the view's millimetres reaches the core in metres
    h.get_by_role_and_label(Role::SpinButton, "stroke")
        .set_value_accesskit(50.0);
    h.run_steps(3);
    assert_eq!(h.state().designer.inputs.stroke, 0.05);
    assert_same_as_cli(&h, &["--on-force", "300", "--stroke", "0.05"]);
}

#[test]
fn infeasible_targets_name_the_binding_constraint_as_the_cli_does() {
    let mut h = harness::page(&[]);
    open_designer(&mut h);
    // 40 mm across cannot give 1500 N at 0.1 m/s within 40 ms and 20 N off
    h.get_by_role_and_label(Role::SpinButton, "force at full current, at least")
        .set_value_accesskit(1500.0);
    h.run_steps(3);
    h.get_by_label("no damper meets these targets");
    let (code, json) = cli(&["--on-force", "1500"]);
    assert_eq!(code, 3, "the command exits with status 3: {json}");
    let message = json["message"].as_str().expect("a message");
    assert!(message.contains("binds"), "{message}");
    h.get_by_label(message);
    let state = h.state().designer.hook_state();
    assert_eq!(state["infeasible"]["message"].as_str(), Some(message));
    assert!(state["design"].is_null());
    // back to a feasible target: a design again
    h.get_by_role_and_label(Role::SpinButton, "force at full current, at least")
        .set_value_accesskit(150.0);
    h.run_steps(3);
    assert!(h.query_by_label("no damper meets these targets").is_none());
    assert_same_as_cli(&h, &[]);
}

#[test]
fn a_bad_input_is_refused_in_the_views_words() {
    let mut h = harness::page(&[]);
    open_designer(&mut h);
    h.get_by_role_and_label(Role::SpinButton, "force at 0 A, at most")
        .set_value_accesskit(200.0);
    h.run_steps(3);
    h.get_by_label_contains(
        "input not accepted: force at full current, at least = 150 N is not allowed",
    );
    h.get_by_label_contains("above force at 0 A, at most = 200 N");
    let text = h.state().designer.hook_state()["error"]
        .as_str()
        .unwrap_or_default()
        .to_string();
    assert!(!text.contains("design."), "{text}");
    let state = h.state().designer.hook_state();
    assert!(state["error"].is_string() && state["design"].is_null());
}

#[test]
fn the_rotary_mode_takes_its_own_defaults_and_matches_the_cli() {
    let mut h = harness::page(&[]);
    open_designer(&mut h);
    h.get_by_label("rotary shear (drum on the joint)").click();
    h.run_steps(3);
    assert_eq!(
        h.state().designer.inputs,
        DesignInputs::for_mode(DesignMode::RotaryShear)
    );
    assert!(
        h.query_by_role_and_label(Role::SpinButton, "stroke")
            .is_none(),
        "no stroke for a drum"
    );
    assert_same_as_cli(&h, &["--mode", "rotary-shear"]);
    assert!(view_design(&h).0.contains("model = \"rotary-shear\""));
    h.get_by_label_contains("R = 56.6 mm · h = 0.50 mm");
    h.get_by_role_and_label(Role::RadioButton, "damper 2 (B, elbow)")
        .click();
    h.run_steps(3);
    assert!(view_design(&h).0.contains("[damper2]"));
    assert_same_as_cli(&h, &["--mode", "rotary-shear", "--damper", "2"]);
    save_shot(&mut h, "designer-rotary-1280x800");
}

#[test]
fn apply_fits_the_designed_damper_to_the_running_setup() {
    let mut h = harness::page(&[]);
    open_designer(&mut h);
    h.get_by_role_and_label(Role::SpinButton, "force at full current, at least")
        .set_value_accesskit(200.0);
    h.run_steps(3);
    let designed = h
        .state()
        .designer
        .result
        .clone()
        .unwrap()
        .unwrap()
        .outcome
        .unwrap()
        .config;
    let mount = h.state().live.scenario.damper1.mount.clone();
    h.get_by_label("apply to damper 1 (A, shoulder) of the running setup")
        .click();
    h.run_steps(3);
    let app = h.state();
    assert_eq!(
        app.live.scenario.damper1.damper,
        designed.damper,
        "{:?} {:?}",
        app.designer.applied,
        app.live.messages.texts()
    );
    assert_eq!(app.live.scenario.damper1.mount, mount, "the mounting stays");
    match &app.live.model().dampers[0].kind {
        DamperKind::Bingham(b) => {
            let want = designed.damper.kind.bingham().expect("a bingham damper");
            assert_eq!(b.piston_radius, want.piston_radius);
            assert_eq!(b.pole_length, want.pole_length);
        }
        other => panic!("damper 1 runs {other:?}"),
    }
    h.get_by_label("applied to damper 1: the run restarted with it");
    // closing the designer shows the scene again, with the run going on
    h.get_by_label("damper designer").click();
    h.run_steps(10);
    assert!(!h.state().designer.open);
    assert!(h.state().scene_layout.rect.area() > 0.0);
}

#[test]
fn on_a_narrower_window_the_designer_is_one_column() {
    // 1024x700: the control panel stays, the designer's middle is too narrow for two columns
    let mut h = harness::sized(&[], egui::vec2(1024.0, 700.0), 1.0);
    open_designer(&mut h);
    h.get_by_label("r1 = 7.2 mm · h = 0.50 mm · Lg = 11.4 mm · 56 turns");
    let field = h
        .get_by_role_and_label(Role::SpinButton, "force at full current, at least")
        .rect();
    let figures = h
        .get_by_label("r1 = 7.2 mm · h = 0.50 mm · Lg = 11.4 mm · 56 turns")
        .rect();
    assert!(
        figures.top() > field.bottom(),
        "the design below the inputs: {figures:?}, {field:?}"
    );
    assert_same_as_cli(&h, &[]);
    save_shot(&mut h, "designer-1024x700");
}
