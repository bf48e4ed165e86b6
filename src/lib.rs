//! mrarm: a tracked ground robot with a compliant two-link manipulator whose rotary joints hold
//! controllable magnetorheological dampers.
//!
//! [`sim`] is the simulation core (no GUI, clock or file system); [`presets`] embeds the preset
//! scenarios and their data files; [`cli`] is the command line.

pub mod cli;
pub mod presets;
pub mod sim;
