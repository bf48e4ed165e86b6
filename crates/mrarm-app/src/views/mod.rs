//! What the middle of the window shows: the robot's scene (its
//! primitives, [`crate::live::scene`], drawn by a custom wgpu pipeline), the
//! live plots, and the views the top bar opens in their place (the damper designer, the sweep,
//! the analyses: modes, frequency response, damper lab) or beside them (about the model).

pub mod about;
pub mod analysis;
pub mod damper_lab;
pub mod designer;
pub mod designer_plot;
pub mod frf;
pub mod modes;
pub mod plots;
pub mod render;
pub mod scene_view;
pub mod sweep;
pub mod sweep_plot;
#[cfg(not(target_arch = "wasm32"))]
pub mod sweep_threads;
#[cfg(target_arch = "wasm32")]
pub mod sweep_web_workers;
