//! mrarm: a tracked ground robot with a compliant two-link manipulator whose rotary joints hold
//! controllable magnetorheological dampers.
//!
//! [`sim`] is the simulation core (no GUI, clock or file system); [`presets`] embeds the preset
//! scenarios and their data files; [`sweep_worker`] answers the page's sweep workers; `cli` is the command line and `app` (feature `app`) the
//! interactive simulator for the desktop and the browser.

#[cfg(feature = "app")]
pub mod app;
#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
pub mod presets;
pub mod sim;
pub mod sweep_worker;
