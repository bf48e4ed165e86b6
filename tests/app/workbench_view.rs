//! The workbench habits of the real app on the desktop (egui_kittest, headless wgpu): the
//! keyboard shortcuts, the share link (its query applied to the preset gives the running setup
//! back), the export (the file written equals `mrarm simulate --out/--summary` byte for byte),
//! the import of a road CSV, plots with several y tick values and any output column as a trace,
//! and the UI state remembered between visits.

use eframe::egui;
use egui_kittest::kittest::Queryable;
use mrarm_app::live::runner::RunState;
use mrarm_core::scenario::link::parse_query;
use mrarm_core::scenario::query::apply_query;

use crate::harness;
use crate::support;

fn tmp(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("mrarm-workbench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn space_pauses_and_plays_arrow_steps_r_resets_question_mark_shows_the_help_and_p_pins() {
    let mut h = harness::page(&[]);
    h.run_steps(3);
    assert_eq!(h.state().live.run_state(), RunState::Running);
    h.key_press(egui::Key::Space);
    h.run_steps(1);
    assert_eq!(h.state().live.run_state(), RunState::Paused, "space pauses");
    let t0 = h.state().live.sim.time();
    h.state_mut().controls.step = mrarm_app::panels::controls::StepSize::Ms100;
    h.key_press(egui::Key::ArrowRight);
    h.run_steps(1);
    let t1 = h.state().live.sim.time();
    assert!((t1 - t0 - 0.1).abs() < 2e-3, "→ steps 0.1 s: {t0} -> {t1}");
    assert_eq!(h.state().live.run_state(), RunState::Paused);
    h.key_press(egui::Key::Space);
    h.run_steps(2);
    assert_eq!(h.state().live.run_state(), RunState::Running, "space plays");
    h.state_mut().live.advance(2.0);
    assert!(h.state().live.sim.time() > 2.0);
    // paused, so that no frame runs after the reset
    h.key_press(egui::Key::Space);
    h.run_steps(1);
    h.key_press(egui::Key::R);
    h.run_steps(1);
    assert_eq!(h.state().live.sim.time(), 0.0, "r resets");
    assert!(!h.state().help_open);
    h.key_press(egui::Key::Questionmark);
    h.run_steps(2);
    assert!(h.state().help_open, "? opens the help");
    h.get_by_label("keyboard shortcuts");
    h.get_by_label("play / pause (replay once the run has ended)");
    h.key_press(egui::Key::Questionmark);
    h.run_steps(2);
    assert!(!h.state().help_open, "? closes it");
    assert!(h.state().compare.references.is_empty());
    h.key_press(egui::Key::P);
    h.run_steps(2);
    assert_eq!(h.state().compare.references.len(), 1, "p pins a reference");
}

#[test]
fn a_shortcut_key_typed_into_a_field_stays_in_the_field() {
    let mut h = harness::page(&[]);
    h.run_steps(3);
    // focus the desktop's path field and type a space and an r
    h.get_by_role(egui::accesskit::Role::TextInput).click();
    h.run_steps(1);
    h.get_by_role(egui::accesskit::Role::TextInput)
        .type_text(" r");
    h.run_steps(2);
    assert_eq!(
        h.state().live.run_state(),
        RunState::Running,
        "space did not pause"
    );
    assert_eq!(h.state().controls.path, " r");
}

#[test]
fn the_copied_link_applied_to_the_preset_gives_the_running_setup() {
    let mut h = harness::page(&[]);
    h.run_steps(2);
    h.state_mut().apply_overrides(
        &[
            "terrain.height=0.047".into(),
            "arm.c2=2345.5".into(),
            "damper2.model=viscous".into(),
            "damper2.damping=42".into(),
        ],
        "test",
    );
    h.run_steps(2);
    h.get_by_label("copy link").click();
    h.run_steps(2);
    let url = h.state().share.copied.clone().expect("a link was copied");
    assert!(url.starts_with("http://127.0.0.1:8080/?"), "{url}");
    let query = &url[url.find('?').unwrap()..];
    let back = apply_query(
        &mrarm_app::panels::share::base_scenario(),
        &parse_query(query),
    );
    assert!(back.refused.is_empty(), "{url}: {:?}", back.refused);
    let mut want = h.state().live.scenario.clone();
    want.sim.coupling = Some(want.sim.coupling_for(want.chassis.motion.is_some()));
    assert_eq!(back.scenario, want, "{url}");
    assert!(h.state().share.link.exact);
}

/// `mrarm simulate default --out CSV --summary JSON`'s two files.
fn cli_files() -> (String, String) {
    let (csv, json) = (tmp("cli.csv"), tmp("cli.json"));
    let ok = support::mrarm()
        .args(["simulate", "default", "--out"])
        .arg(&csv)
        .arg("--summary")
        .arg(&json)
        .status()
        .expect("runs mrarm")
        .success();
    assert!(ok);
    (
        std::fs::read_to_string(csv).unwrap(),
        std::fs::read_to_string(json).unwrap(),
    )
}

#[test]
fn export_writes_the_command_lines_csv_and_summary() {
    let (cli_csv, cli_json) = cli_files();
    let mut h = harness::page(&[]);
    h.run_steps(2);
    // the run in progress is half way: the export still holds the whole run from t = 0
    h.state_mut().live.advance(3.0);
    for (button, file, want) in [
        ("CSV", "app.csv", &cli_csv),
        ("JSON", "app.json", &cli_json),
    ] {
        h.get_by_label(button).click();
        h.run_steps(2);
        h.get_by_label("save the export");
        let path = tmp(file);
        h.state_mut().share.save_path = path.display().to_string();
        h.run_steps(1);
        h.get_by_label("Save").click();
        h.run_steps(2);
        assert!(h.state().share.saving.is_none(), "the save window closes");
        let got = std::fs::read_to_string(&path).expect("the export was written");
        assert!(
            got == *want,
            "{button}: the app's file differs from the command line's"
        );
    }
    let header = cli_csv.lines().next().unwrap();
    assert!(
        header.starts_with("t,x_A,z_A,theta,q1,q2,B_x,B_z,C_x,C_z,dB_x,dB_z,dC_x,dC_z,R1,R2"),
        "{header}"
    );
}

#[test]
fn a_road_csv_is_imported_and_driven_over() {
    let mut h = harness::page(&[]);
    h.run_steps(2);
    // a 4 cm ramp up and down between x = 1 m and x = 2 m
    let mut road = String::from("x,z\n");
    for i in 0..=60 {
        let x = i as f64 * 0.1;
        let z = if (1.0..=2.0).contains(&x) {
            0.04 * (1.0 - (2.0 * x - 3.0).abs())
        } else {
            0.0
        };
        road += &format!("{x},{z}\n");
    }
    mrarm_app::panels::setup::open_text(&mut h.state_mut().live, "ramp.csv", &road);
    h.run_steps(2);
    let live = &h.state().live;
    assert_eq!(
        live.scenario.terrain.profile,
        mrarm_core::scenario::ProfileKind::File
    );
    assert_eq!(live.data_names, vec!["ramp.csv".to_string()]);
    assert!(
        live.messages
            .texts()
            .iter()
            .any(|m| m.contains("road profile ramp.csv")),
        "{:?}",
        live.messages.texts()
    );
    h.state_mut().live.advance(4.0);
    let peak = h
        .state()
        .live
        .history
        .iter()
        .map(|s| s.z_a.abs())
        .fold(0.0, f64::max);
    assert!(peak > 0.005, "the ramp lifts hinge A: {peak} m");
    // the link says it cannot carry the file
    let c = h.state().share.caveats(&h.state().live);
    assert!(c.iter().any(|m| m.contains("ramp.csv")), "{c:?}");
}

#[test]
fn every_plot_shows_several_y_tick_values_and_any_column_can_be_added() {
    let mut h = harness::page(&[]);
    h.run_steps(2);
    h.state_mut().live.advance(3.5);
    h.run_steps(3);
    let ticks = h.state().plots.y_ticks.clone();
    if let Ok(dir) = std::env::var("MRARM_KITTEST_SHOTS") {
        h.render()
            .unwrap()
            .save(format!("{dir}/plots.png"))
            .unwrap();
    }
    assert_eq!(ticks.len(), 4, "{ticks:?}");
    for (title, n) in &ticks {
        assert!(*n >= 3, "{title}: {n} y tick values");
    }
    // what the "+ trace" menu does with its choice (the menu itself is not driven here)
    assert!(h.state_mut().plots.add("deviations of B and C", "q1"));
    h.run_steps(2);
    let shown = h.state().plots.shown.clone();
    assert!(shown[0].1.iter().any(|n| n == "q1 [rad]"), "{shown:?}");
    // drawn from the whole window at once: the envelope held the column all along
    let k = h.state().live.envelope.column_trace("q1").unwrap();
    let live = &h.state().live;
    let mut pts = vec![];
    let t_end = live.history.back().unwrap().t;
    live.envelope
        .points(&live.history, k, (0.0, t_end), 600, &mut pts);
    let peak = pts.iter().map(|p| p[1].abs()).fold(0.0, f64::max);
    let raw = live
        .history
        .iter()
        .map(|s| s.q[0].abs())
        .fold(0.0, f64::max);
    assert!(
        peak > 0.0 && (peak - raw).abs() <= 1e-12 * raw.max(1e-30),
        "{peak} vs {raw}"
    );
    // the legends can be switched off
    h.get_by_label("legends").click();
    h.run_steps(2);
    assert!(!h.state().plots.legend);
}

#[test]
fn the_ui_state_is_remembered_between_visits() {
    let mut h = harness::page(&[]);
    h.run_steps(2);
    h.get_by_label("A+").click();
    h.run_steps(2);
    h.state_mut()
        .apply_overrides(&["arm.c1=7777".into()], "test");
    h.state_mut().plots.add("damper forces", "T1");
    h.get_by_label("legends").click();
    h.state_mut().layout.metrics = Some(false);
    assert!(h.state_mut().pin_reference());
    h.run_steps(2);
    let pinned = h.state().compare.references[0].summary.rms_d_c;
    let ctx = h.ctx.clone();
    let json = h.state().ui_state_json(&ctx);
    let zoom = ctx.zoom_factor();
    assert!(zoom > 1.0, "A+ scales up: {zoom}");

    let mut again = harness::page(&[]);
    again.run_steps(1);
    let ctx2 = again.ctx.clone();
    again.state_mut().restore(&ctx2, &json, true);
    again.run_steps(2);
    let app = again.state();
    assert_eq!(app.live.scenario.arm.c1, 7777.0, "the last setup is back");
    assert!(!app.plots.legend);
    assert_eq!(
        app.plots.added,
        vec![("damper forces".to_string(), "T1".to_string())]
    );
    assert_eq!(app.layout.metrics, Some(false));
    assert!((again.ctx.zoom_factor() - zoom).abs() < 1e-6);
    // the reference is back, run again: the same complete run under the same name
    assert_eq!(app.compare.references.len(), 1);
    assert_eq!(app.compare.references[0].name, "arm.c1 = 7777.0");
    assert_eq!(app.compare.references[0].summary.rms_d_c, pinned);

    // with a link's query the setup is not restored (the link wins)
    let mut linked = harness::page(&[]);
    linked.run_steps(1);
    let ctx3 = linked.ctx.clone();
    linked.state_mut().restore(&ctx3, &json, false);
    assert_eq!(
        linked.state().live.scenario.arm.c1,
        mrarm_app::panels::share::base_scenario().arm.c1
    );
}
