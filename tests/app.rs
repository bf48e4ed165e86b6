//! The real app, headless with egui_kittest and wgpu (software Vulkan or GL): it starts, draws
//! the robot with the custom pipeline, advances time, and a slider found by its label changes the
//! simulated response.
#![cfg(feature = "app")]

use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use mrarm::app::MrArmApp;

fn harness(overrides: &[&str]) -> Harness<'static, MrArmApp> {
    let o: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    Harness::builder()
        .with_size(eframe::egui::vec2(1400.0, 900.0))
        .wgpu()
        .build_eframe(move |cc| MrArmApp::new(cc, &o))
}

#[test]
fn app_starts_draws_the_robot_and_advances_time() {
    let mut h = harness(&[]);
    assert!(
        h.state().wgpu_ready,
        "the custom wgpu pipeline must be installed"
    );
    h.run_steps(30);
    let t = h.state().live.sim.time();
    assert!(t > 0.2, "simulated time {t} s after 30 frames");
    let img = h.render().expect("renders");
    // the hull's green, the arm's orange and the track's black must all be on screen
    let count = |pred: &dyn Fn([u8; 4]) -> bool| img.pixels().filter(|p| pred(p.0)).count();
    let hull = count(&|p| {
        (p[0] as i32 - 77).abs() < 20
            && (p[1] as i32 - 102).abs() < 20
            && (p[2] as i32 - 71).abs() < 20
    });
    let arm = count(&|p| p[0] > 200 && (p[1] as i32 - 160).abs() < 30 && p[2] < 70);
    let dark = count(&|p| p[0] < 40 && p[1] < 40 && p[2] < 40);
    assert!(hull > 2000, "hull pixels: {hull}");
    assert!(arm > 500, "arm pixels: {arm}");
    assert!(dark > 1000, "wheel and track pixels: {dark}");
}

#[test]
fn the_current_slider_changes_the_response() {
    // drive over the bump with the current slider at 0 and at full current
    let run = |current: f64| {
        let mut h = harness(&[]);
        h.get_by_role_and_label(eframe::egui::accesskit::Role::Slider, "current I [A]")
            .set_value_accesskit(current);
        h.run_steps(2);
        let live = &mut h.state_mut().live;
        assert_eq!(
            live.scenario.control.current1, current,
            "the slider sets the scenario"
        );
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
