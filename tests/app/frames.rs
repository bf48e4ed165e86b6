//! The real app, headless with egui_kittest and wgpu (software Vulkan or GL): it starts, draws
//! the robot with the custom pipeline and advances time; and the page tells the truth (issue 13):
//! metrics kept at the end of a run and restarted on a change, typed values committed on Enter,
//! range errors named and recoverable with Reset, URL keys applied one by one, the currents that
//! run, Replay, step sizes, controls that match the model, and a layout that keeps the scene.

use eframe::egui;
use egui::accesskit::Role;
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use mrarm_app::live::runner::RunState;
use mrarm_app::MrArmApp;

use crate::harness;

/// The RGBA pixels of the rendered image's bytes `rgba` (`width` pixels wide) that lie in
/// `region` (points, at `ppp` pixels per point).
fn region_pixels(
    rgba: &[u8],
    width: u32,
    region: egui::Rect,
    ppp: f32,
) -> impl Iterator<Item = &[u8]> + '_ {
    rgba.chunks_exact(4).enumerate().filter_map(move |(i, p)| {
        let (x, y) = (i as u32 % width, i as u32 / width);
        region
            .contains(egui::pos2(x as f32 / ppp, y as f32 / ppp))
            .then_some(p)
    })
}

/// Pixel counts of the hull's green, the arm's orange and the wheels' and track's black.
/// `rgba` is the rendered image's bytes, `width` its width in pixels.
fn robot_pixels(rgba: &[u8], width: u32, region: egui::Rect, ppp: f32) -> (usize, usize, usize) {
    let (mut hull, mut arm, mut dark) = (0, 0, 0);
    for p in region_pixels(rgba, width, region, ppp) {
        let (r, g, b) = (p[0] as i32, p[1] as i32, p[2] as i32);
        if (r - 77).abs() < 20 && (g - 102).abs() < 20 && (b - 71).abs() < 20 {
            hull += 1;
        }
        if r > 200 && (g - 160).abs() < 30 && b < 70 {
            arm += 1;
        }
        if r < 40 && g < 40 && b < 40 {
            dark += 1;
        }
    }
    (hull, arm, dark)
}

/// Pixels in `region` (points) whose colour is within 3 of `rgb`.
fn colour_pixels(rgba: &[u8], width: u32, region: egui::Rect, ppp: f32, rgb: [u8; 3]) -> usize {
    region_pixels(rgba, width, region, ppp)
        .filter(|p| (0..3).all(|k| (p[k] as i32 - rgb[k] as i32).abs() <= 3))
        .count()
}

fn messages(h: &Harness<'_, MrArmApp>) -> String {
    h.state().live.messages.texts().join(" | ")
}

/// Types `text` into the number field of the slider labelled `label`, one keystroke per frame,
/// checking after each that the value has not been applied yet; Enter is not pressed.
fn type_into(
    h: &mut Harness<'_, MrArmApp>,
    label: &str,
    text: &str,
    unchanged: &dyn Fn(&MrArmApp) -> bool,
) {
    h.get_by_role_and_label(Role::SpinButton, label).click();
    h.run_steps(2);
    for ch in text.chars() {
        h.get_by_role(Role::TextInput).type_text(&ch.to_string());
        h.run_steps(1);
        assert!(unchanged(h.state()), "applied while typing, after `{ch}`");
    }
}

#[test]
fn app_starts_draws_the_robot_and_advances_time() {
    let mut h = harness::large(&[]);
    assert!(
        h.state().wgpu_ready,
        "the custom wgpu pipeline must be installed"
    );
    h.run_steps(30);
    let t = h.state().live.sim.time();
    assert!(t > 0.2, "simulated time {t} s after 30 frames");
    let img = h.render().expect("renders");
    let everywhere = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(1e4, 1e4));
    let (hull, arm, dark) = robot_pixels(img.as_raw(), img.width(), everywhere, 1.0);
    assert!(hull > 2000, "hull pixels: {hull}");
    assert!(arm > 500, "arm pixels: {arm}");
    assert!(dark > 1000, "wheel and track pixels: {dark}");
    assert!(!h.state().view.debug, "the debug overlay is off by default");
}

#[test]
fn a_frame_shown_for_the_first_time_is_laid_out_once_with_its_metrics() {
    // egui lays a frame out again when a widget asks for it, as an `egui::Grid` does the first
    // time it is shown: on the page's first frame that was a second pass of every panel
    let mut h = harness::large(&[]);
    h.ctx.memory_mut(|m| *m = Default::default());
    h.step();
    let passes = h.output().platform_output.num_completed_passes;
    assert_eq!(passes, 1, "passes of the frame");
    for label in [
        "rms |dC|",
        "peak |dC|",
        "F_zef",
        "coil power",
        "last complete run",
    ] {
        h.get_by_label(label);
    }
}

#[test]
fn the_current_slider_changes_the_response() {
    // drive over the bump with the current slider at 0 and at full current
    let run = |current: f64| {
        let mut h = harness::large(&[]);
        h.get_by_role_and_label(Role::Slider, "current I [A]")
            .set_value_accesskit(current);
        h.run_steps(2);
        let live = &mut h.state_mut().live;
        assert_eq!(
            live.scenario.control.current1, current,
            "the slider sets damper 1"
        );
        assert_eq!(live.scenario.control.current2, current, "and damper 2");
        live.fast = true;
        for _ in 0..30 {
            h.step();
        }
        h.state().live.summary().rms_d_c
    };
    let (off, on) = (run(0.0), run(2.0));
    assert!(off > 1e-3, "rms |dC| at 0 A: {off}");
    assert!(on < 0.8 * off, "0 A: {off} m, 2 A: {on} m");
}

#[test]
fn metrics_are_kept_at_the_end_of_a_run_and_restarted_by_a_change() {
    let mut h = harness::large(&["sim.duration=4"]);
    h.get_by_label("as fast as possible").click();
    // the run reaches 4 s and loops: the complete run's metrics stay beside the new run's
    let mut steps = 0;
    while h.state().live.last_run.is_none() {
        h.step();
        steps += 1;
        assert!(steps < 200, "the run never completed");
    }
    h.run_steps(3);
    let app = h.state();
    let last = app.live.last_run.clone().expect("kept");
    assert!(
        (last.summary.duration - 4.0).abs() < 1e-6,
        "{}",
        last.summary.duration
    );
    assert!(
        last.summary.peak_d_c > 1e-3,
        "the bump is in the completed run"
    );
    assert!(app.live.sim.time() < 4.0, "the drive looped");
    let shown = format!("{:.2} mm", last.summary.peak_d_c * 1e3);
    assert!(
        h.query_by_label(&shown).is_some(),
        "the last run's peak {shown} is on screen"
    );
    h.get_by_label("last complete run");

    // a change of the physics mid-run restarts the live metrics, and the panel says so
    h.get_by_label("as fast as possible").click();
    h.run_steps(20);
    let before = h.state().live.metrics_since;
    h.get_by_role_and_label(Role::Slider, "c1 [N m/rad]")
        .set_value_accesskit(20_000.0);
    h.run_steps(2);
    let live = &h.state().live;
    assert!(
        live.metrics_since > before,
        "metrics restarted at {}",
        live.metrics_since
    );
    let note = live.metrics_note.clone().expect("a note");
    assert!(note.contains("arm.c1"), "{note}");
    h.get_by_label(&note);
}

#[test]
fn settling_reads_not_settled_while_c_is_outside_the_band() {
    use mrarm_app::panels::metrics::settling_text;
    use mrarm_core::run::metrics::Summary;
    let s = Summary {
        samples: 100,
        settling_time_c: 2.0,
        ..Summary::default()
    };
    assert_eq!(settling_text(&s, 0.01, 1e-3, 0.0), "not settled");
    assert_eq!(settling_text(&s, 1e-4, 1e-3, 0.0), "2.00 s");
}

#[test]
fn a_typed_value_is_committed_only_on_enter() {
    let mut h = harness::large(&[]);
    h.run_steps(2);
    let c1 = h.state().live.scenario.arm.c1;
    type_into(&mut h, "c1 [N m/rad]", "20000", &|app| {
        app.live.scenario.arm.c1 == c1
    });
    assert_eq!(
        h.state().live.model().arm.c1,
        c1,
        "the running model kept c1"
    );
    h.key_press(egui::Key::Enter);
    h.run_steps(2);
    assert_eq!(h.state().live.scenario.arm.c1, 20_000.0);
    assert_eq!(h.state().live.model().arm.c1, 20_000.0, "the model runs it");
}

#[test]
fn a_typed_value_beyond_the_slider_but_valid_is_accepted() {
    let mut h = harness::large(&[]);
    h.run_steps(2);
    let c1 = h.state().live.scenario.arm.c1;
    type_into(&mut h, "c1 [N m/rad]", "100000", &|app| {
        app.live.scenario.arm.c1 == c1
    });
    h.key_press(egui::Key::Enter);
    h.run_steps(2);
    assert_eq!(
        h.state().live.scenario.arm.c1,
        100_000.0,
        "not clamped to the slider's 50000"
    );
    assert!(messages(&h).is_empty(), "{}", messages(&h));
}

#[test]
fn an_out_of_range_value_shows_the_range_error_and_reset_clears_it() {
    let mut h = harness::large(&[]);
    h.run_steps(5);
    let c1 = h.state().live.scenario.arm.c1;
    type_into(&mut h, "c1 [N m/rad]", "0", &|app| {
        app.live.scenario.arm.c1 == c1
    });
    h.key_press(egui::Key::Enter);
    h.run_steps(2);
    let text = messages(&h);
    assert!(
        text.contains("c1 [N m/rad] = 0 N m/rad is not allowed")
            && text.contains("0 < c1 <= 100000000 N m/rad"),
        "{text}"
    );
    assert!(!text.contains("--set"), "no command-line wording: {text}");
    h.get_by_label_contains("is not allowed");
    assert_eq!(
        h.state().live.scenario.arm.c1,
        c1,
        "the last valid value runs"
    );
    assert_eq!(
        h.state().live.run_state(),
        RunState::Running,
        "the run goes on"
    );
    h.get_by_label("Reset").click();
    h.run_steps(2);
    assert!(
        messages(&h).is_empty(),
        "Reset clears the error: {}",
        messages(&h)
    );
    assert!(h.query_by_label_contains("is not allowed").is_none());
    let live = &h.state().live;
    assert_eq!(live.scenario.arm.c1, c1, "back to the last valid setup");
    // at most the frame after the reset has run (the harness's frames are 0.25 s apart)
    assert!(
        live.sim.time() <= 0.25 + 1e-9,
        "back to t = 0: {}",
        live.sim.time()
    );
}

#[test]
fn a_payload_that_tips_the_robot_is_refused_in_the_page_words() {
    let mut h = harness::large(&[]);
    h.run_steps(2);
    type_into(&mut h, "payload [kg]", "500", &|app| {
        app.live.scenario.arm.payload == 0.0
    });
    h.key_press(egui::Key::Enter);
    h.run_steps(2);
    let text = messages(&h);
    assert!(text.contains("this setup cannot stand"), "{text}");
    assert!(
        !text.contains("chassis.wheel_x") && !text.contains("chassis.hinge"),
        "{text}"
    );
    assert_eq!(h.state().live.scenario.arm.payload, 0.0);
}

#[test]
fn a_robot_that_tips_over_stops_the_run_in_the_page_words() {
    // the sliders' heaviest arm: the hull pitches over about 2 s after meeting the step
    let mut h = harness::large(&["arm.m_b=34.6", "arm.m_c=39.4", "arm.payload=18.6"]);
    for _ in 0..40 {
        h.run_steps(1);
        if h.state().live.stopped.is_some() {
            break;
        }
    }
    assert!(h.state().live.stopped.is_some(), "the run did not stop");
    let text = messages(&h);
    assert!(text.contains("the robot tips over at t = "), "{text}");
    assert!(text.contains("bump height"), "{text}");
    assert!(
        !text.contains("terrain.height") && !text.contains("sim.dt"),
        "{text}"
    );
}

#[test]
fn an_arm_that_swings_out_of_range_stops_the_run_in_the_page_words() {
    // the elbow set past the model's 1 rad at the rate of a swing: the run ends, and the page
    // names its own controls, not the scenario file's keys or the step
    let mut h = harness::large(&[]);
    h.run_steps(2);
    let arm = h.state().live.sim.model.layout.arm;
    let y = &mut h.state_mut().live.sim.state.y;
    y[arm + 1] = 1.05;
    y[arm + 3] = 6.0;
    h.run_steps(3);
    assert!(h.state().live.stopped.is_some(), "the run did not stop");
    let text = messages(&h);
    assert!(
        text.contains("the arm swings out of range at t = ") && text.contains("B (elbow)"),
        "{text}"
    );
    assert!(text.contains("c2") && text.contains("b2"), "{text}");
    assert!(
        !text.contains("arm.c2") && !text.contains("sim.dt") && !text.contains("diverged"),
        "{text}"
    );
}

#[test]
fn a_message_can_be_dismissed() {
    let mut h = harness::large(&["nonsense=1"]);
    h.run_steps(2);
    assert!(!messages(&h).is_empty());
    h.get_by_label("dismiss").click();
    h.run_steps(2);
    assert!(messages(&h).is_empty(), "{}", messages(&h));
}

#[test]
fn a_bad_url_key_is_reported_and_skipped_while_the_good_ones_apply() {
    let mut h = harness::large(&[
        "terrain.height=0.04",
        "nonsense=1",
        "arm.c1=abc",
        "arm.c2=6000",
    ]);
    h.run_steps(2);
    let s = &h.state().live.scenario;
    assert_eq!(
        s.terrain.height, 0.04,
        "the good key before the bad ones applies"
    );
    assert_eq!(s.arm.c2, 6000.0, "the good key after the bad ones applies");
    let default_c1 = mrarm_app::live::runner::LiveSim::default_preset()
        .scenario
        .arm
        .c1;
    assert_eq!(s.arm.c1, default_c1, "the bad value is skipped");
    let text = messages(&h);
    assert!(
        text.contains("`nonsense` is not a setting of the simulator")
            && text.contains("URL parameter `nonsense=1` skipped"),
        "{text}"
    );
    assert!(text.contains("c1 [N m/rad] needs a number"), "{text}");
    assert!(!text.contains("--set") && !text.contains("f64"), "{text}");
}

/// A link's keys apply together: a current above the default limit with the limit that allows
/// it, the limit second, which one key at a time would refuse.
#[test]
fn url_keys_that_are_valid_only_together_apply_together() {
    let mut h = harness::large(&[
        "control.current1=3",
        "control.i_max=4",
        "terrain.height=0.05",
    ]);
    h.run_steps(2);
    let s = &h.state().live.scenario;
    assert_eq!(s.control.current1, 3.0);
    assert_eq!(s.control.i_max, 4.0);
    assert_eq!(s.terrain.height, 0.05);
    assert!(messages(&h).is_empty(), "{}", messages(&h));
    // alone, the current is refused with the limit it exceeds
    let mut h = harness::large(&["control.current1=3"]);
    h.run_steps(2);
    assert_eq!(h.state().live.scenario.control.current1, 1.0);
    assert!(
        messages(&h).contains("control.current1=3"),
        "{}",
        messages(&h)
    );
}

#[test]
fn current1_from_the_url_shows_both_currents_and_one_current_sets_both() {
    let mut h = harness::large(&["control.current1=2"]);
    h.run_steps(2);
    assert_eq!(
        h.state().live.model().controller.initial_command(),
        [2.0, 1.0]
    );
    // the page does not claim one current for both: it shows the two that run
    assert!(!h.state().controls.one_current);
    assert!(h
        .query_by_role_and_label(Role::Slider, "current I [A]")
        .is_none());
    h.get_by_role_and_label(Role::Slider, "current I1 [A]");
    h.get_by_role_and_label(Role::Slider, "current I2 [A]");
    h.get_by_label("running: I1 = 2.00 A, I2 = 1.00 A");
    // ticking "one current for both" gives damper 2 the current of damper 1
    h.get_by_label("one current for both").click();
    h.run_steps(2);
    assert_eq!(
        h.state().live.model().controller.initial_command(),
        [2.0, 2.0]
    );
    h.get_by_role_and_label(Role::Slider, "current I [A]");
    h.get_by_label("running: I1 = 2.00 A, I2 = 2.00 A");
}

#[test]
fn the_end_of_a_run_offers_replay() {
    let mut h = harness::large(&["sim.duration=1"]);
    h.get_by_label("loop the drive").click();
    h.get_by_label("as fast as possible").click();
    h.run_steps(12);
    assert_eq!(h.state().live.run_state(), RunState::Ended);
    assert!(h.query_by_label("Pause").is_none(), "no Pause at the end");
    h.get_by_label("ended at t = 1.00 s");
    h.get_by_label("Replay").click();
    h.run_steps(2);
    let live = &h.state().live;
    assert_eq!(live.run_state(), RunState::Running);
    assert!(live.sim.time() < 1.0, "{}", live.sim.time());
    h.get_by_label("Pause");
}

#[test]
fn step_sizes_one_frame_10_ms_and_100_ms() {
    let mut h = harness::large(&[]);
    h.run_steps(3);
    h.get_by_label("Pause").click();
    h.run_steps(1);
    for (name, dt) in [("one frame", 1.0 / 60.0), ("10 ms", 0.01), ("0.1 s", 0.1)] {
        h.state_mut().controls.step = match name {
            "one frame" => mrarm_app::panels::controls::StepSize::Frame,
            "10 ms" => mrarm_app::panels::controls::StepSize::Ms10,
            _ => mrarm_app::panels::controls::StepSize::Ms100,
        };
        h.run_steps(1);
        let t0 = h.state().live.sim.time();
        h.get_by_label("Step").click();
        h.run_steps(1);
        let t1 = h.state().live.sim.time();
        assert!((t1 - t0 - dt).abs() < 2e-3, "{name}: {t0} -> {t1}");
    }
    assert_eq!(h.state().live.run_state(), RunState::Paused);
}

#[test]
fn a_shorter_recording_offers_to_shorten_the_duration() {
    let mut h = harness::large(&[]);
    h.run_steps(1);
    let csv: String = std::iter::once("t,z_A,theta\n".to_string())
        .chain((0..=200).map(|i| {
            format!(
                "{},{},0\n",
                i as f64 * 0.01,
                0.001 * (i as f64 * 0.05).sin()
            )
        }))
        .collect();
    mrarm_app::panels::setup::open_text(&mut h.state_mut().live, "short.csv", &csv);
    h.run_steps(2);
    assert!(
        h.state().live.scenario.chassis.motion.is_none(),
        "not loaded yet"
    );
    h.get_by_label("set the duration to 2.00 s and load it")
        .click();
    h.run_steps(2);
    let live = &h.state().live;
    assert_eq!(live.scenario.sim.duration, 2.0);
    assert!(
        live.model().motion.is_some(),
        "the recording drives the arm"
    );
    h.get_by_label("base motion: short.csv (measured)");
    assert!(h
        .query_by_role_and_label(Role::Slider, "bump height h [mm]")
        .is_none());
    assert!(h
        .query_by_role_and_label(Role::Slider, "speed v [m/s]")
        .is_none());
    h.get_by_label("n/a (measured motion)");
}

#[test]
fn controls_match_the_model_that_runs() {
    let mut h = harness::large(&["damper1.model=none", "damper2.model=viscous"]);
    h.run_steps(2);
    assert!(h
        .query_by_role_and_label(Role::Slider, "current I [A]")
        .is_none());
    assert!(h.query_by_label("control law").is_none());
    h.get_by_label_contains("No MR damper in this setup");
    let plots = mrarm_app::views::plots::Plots::titles(&h.state().live);
    assert!(!plots.contains(&"coil currents"), "{plots:?}");

    let mut q = harness::large(&["model=quarter-car"]);
    q.run_steps(2);
    let plots = mrarm_app::views::plots::Plots::titles(&q.state().live);
    assert!(!plots.contains(&"deviations of B and C"), "{plots:?}");
    assert!(q.query_by_label("ghost of the nominal arm").is_none());
    assert!(q
        .query_by_role_and_label(Role::Slider, "deflection ×")
        .is_none());
    assert!(q
        .query_by_role_and_label(Role::Slider, "c1 [N m/rad]")
        .is_none());
}

/// The scene keeps its room and shows the whole robot, gripper C included, over the sky.
fn assert_scene_shows_the_robot(h: &mut Harness<'_, MrArmApp>, ppp: f32, what: &str) {
    h.run_steps(10);
    let app = h.state();
    let scene = app.scene_layout.rect;
    let screen = h.ctx.content_rect();
    assert!(
        scene.area() > 0.25 * screen.area(),
        "{what}: scene {scene:?} of screen {screen:?}"
    );
    let hinges = app.scene_layout.hinges.expect("robot");
    for (p, name) in hinges.iter().zip(["A", "B", "C"]) {
        assert!(
            scene.shrink(5.0).contains(*p),
            "{what}: {name} at {p:?} outside {scene:?}"
        );
    }
    let img = h.render().expect("renders");
    if let Ok(dir) = std::env::var("MRARM_KITTEST_SHOTS") {
        // for looking at the layout: MRARM_KITTEST_SHOTS=/tmp/shots cargo test --test app
        let _ = std::fs::create_dir_all(&dir);
        let name = what.replace(['%', ' '], "");
        img.save(format!("{dir}/{name}.png"))
            .expect("writes the screenshot");
    }
    let (hull, arm, _) = robot_pixels(img.as_raw(), img.width(), scene, ppp);
    assert!(
        hull > 800 && arm > 200,
        "{what}: hull {hull}, arm {arm} pixels"
    );
    // the sky is the scene's first shape: it fills the view above the ground, corners included
    let sky = mrarm_app::live::scene::SKY_RGB;
    let scene_px = (scene.area() * ppp * ppp) as usize;
    let sky_px = colour_pixels(img.as_raw(), img.width(), scene, ppp, sky);
    assert!(
        sky_px * 4 > scene_px,
        "{what}: {sky_px} sky pixels of {scene_px}"
    );
    let corner = egui::Rect::from_min_size(
        scene.left_top() + egui::vec2(1.0, 1.0),
        egui::vec2(4.0, 4.0),
    );
    assert!(
        colour_pixels(img.as_raw(), img.width(), corner, ppp, sky) > 0,
        "{what}: the sky reaches the scene's corner"
    );
}

#[test]
fn the_layout_at_150_percent_zoom_keeps_the_scene() {
    // 1280x800 CSS pixels at 150 % browser zoom: 853x533 points at 1.5 pixels per point
    let mut h = harness::sized(&[], egui::vec2(853.0, 533.0), 1.5);
    assert_scene_shows_the_robot(&mut h, 1.5, "150 %");
    assert!(
        !h.state().shown.controls && !h.state().shown.metrics,
        "side panels collapse"
    );
    // the run controls stay reachable in the top bar
    h.get_by_label("Pause");
    h.get_by_label("controls").click();
    h.run_steps(2);
    assert!(
        h.state().shown.controls,
        "the control panel opens on demand"
    );
}

#[test]
fn the_layout_at_1024x700_shows_the_whole_robot() {
    let mut h = harness::sized(&[], egui::vec2(1024.0, 700.0), 1.0);
    assert_scene_shows_the_robot(&mut h, 1.0, "1024x700");
    assert!(h.state().shown.controls);
}

#[test]
fn ctrl_plus_scales_the_ui() {
    let mut h = harness::large(&[]);
    h.run_steps(2);
    let before = h.ctx.zoom_factor();
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Plus);
    h.run_steps(2);
    assert!(
        h.ctx.zoom_factor() > before,
        "{} -> {}",
        before,
        h.ctx.zoom_factor()
    );
    h.get_by_label("A-").click();
    h.run_steps(2);
    assert!((h.ctx.zoom_factor() - before).abs() < 1e-6);
}

#[test]
fn the_wheel_zooms_about_the_cursor_and_fit_frames_the_robot() {
    let mut h = harness::large(&[]);
    h.run_steps(3);
    h.get_by_label("Pause").click();
    h.run_steps(2);
    let c = h.state().scene_layout.hinges.expect("robot")[2];
    let zoom0 = h.state().scene_layout.zoom;
    h.hover_at(c);
    h.run_steps(1);
    h.event(egui::Event::MouseWheel {
        unit: egui::MouseWheelUnit::Point,
        delta: egui::vec2(0.0, 120.0),
        phase: egui::TouchPhase::Move,
        source: egui::MouseWheelSource::Unknown,
        modifiers: egui::Modifiers::NONE,
    });
    h.run_steps(20);
    let app = h.state();
    assert!(
        app.scene_layout.zoom > 1.1 * zoom0,
        "{} -> {}",
        zoom0,
        app.scene_layout.zoom
    );
    let c2 = app.scene_layout.hinges.expect("robot")[2];
    assert!(
        (c2 - c).length() < 3.0,
        "C moved from {c:?} to {c2:?} under the cursor"
    );
    h.get_by_label("Fit").click();
    h.run_steps(2);
    assert!(h.state().view.zoom.is_none());
    assert!((h.state().scene_layout.zoom - zoom0).abs() < 1e-3);
}

#[test]
fn the_plots_can_be_maximised() {
    let mut h = harness::large(&[]);
    h.run_steps(2);
    h.get_by_label("full-window plots").click();
    h.run_steps(2);
    assert!(h.state().layout.plots_maximised);
    assert!(!h.state().shown.controls && !h.state().shown.metrics);
    h.get_by_label("full-window plots").click();
    h.run_steps(2);
    assert!(!h.state().layout.plots_maximised);
}
