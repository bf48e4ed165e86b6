//! The app's tests: the real app (`mrarm-app`) in `egui_kittest` on a software GPU, driven
//! through its accessible labels, with mocked time.

#[path = "../support/mod.rs"]
mod support;

mod analysis_views;
mod compare;
mod designer_view;
mod frames;
mod harness;
mod lessons;
mod scene_recording;
mod sweep_view;
mod wall_clock;
mod workbench_view;
