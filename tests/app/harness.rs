//! The app in `egui_kittest`: the real `MrArmApp`, built as the desktop builds it, in a window of
//! a given size, rendered by wgpu (a software GPU on CI).

use eframe::egui;
use egui_kittest::{Harness, HarnessBuilder};
use mrarm_app::MrArmApp;

/// The app with `overrides` (`"key=value"`) in the page's size, 1280x800, at one pixel a point.
pub fn page(overrides: &[&str]) -> Harness<'static, MrArmApp> {
    sized(overrides, egui::vec2(1280.0, 800.0), 1.0)
}

/// The app with `overrides` in a 1400x900 window, at one pixel a point.
pub fn large(overrides: &[&str]) -> Harness<'static, MrArmApp> {
    sized(overrides, egui::vec2(1400.0, 900.0), 1.0)
}

/// The app with `overrides` in a window of `size` points, at `ppp` pixels per point.
pub fn sized(overrides: &[&str], size: egui::Vec2, ppp: f32) -> Harness<'static, MrArmApp> {
    build(
        Harness::builder()
            .with_size(size)
            .with_pixels_per_point(ppp),
        overrides,
    )
}

/// The app with `overrides` from `builder` (its size and whatever else a test sets), on wgpu.
pub fn build(builder: HarnessBuilder<MrArmApp>, overrides: &[&str]) -> Harness<'static, MrArmApp> {
    let o: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    builder.wgpu().build_eframe(move |cc| MrArmApp::new(cc, &o))
}
