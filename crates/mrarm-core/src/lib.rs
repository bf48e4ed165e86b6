//! The simulation core of mrarm: pure Rust, no GUI, clock or file system.
//!
//! # Frames, signs and units
//! - SI units throughout (m, kg, s, N, rad, A, A/m, Pa); temperatures in degC. Scenario keys
//!   ending in `_deg` are degrees, `_mm` millimetres.
//! - World frame: x forward (direction of travel), z up; side view with x to the right. Angles
//!   are measured from +x towards +z (counter-clockwise). Hull pitch `theta > 0` is nose-up.
//! - World x = 0 is the hull's centre of gravity at t = 0; the hull moves at constant speed.
//! - All chassis and arm coordinates are deviations from the static equilibrium on flat ground,
//!   which is solved when the model is built; the hull frame is the hull's attitude at rest.
//! - A damper force `R > 0` resists extension; the power it absorbs is `R v`.
//!
//! # Structure (lowest layer first; docs/architecture.md)
//! - [`error`], [`budget`], [`column_names`], [`numerics`]: typed errors, the bounds on one
//!   command's work, the output columns' names, and the numerics every layer shares (portable elementary functions, splines, random numbers).
//! - [`damper`] (every damper model and its mount) and [`state`] (what is integrated).
//! - [`scenario`]: the TOML scenario, its key registry and validation; [`presets`] embeds the
//!   preset scenarios and their data files.
//! - [`road`] and [`parts`] (arm, chassis, base motion, controller, two-mass oscillator): the
//!   leaf models, each reading its part of the scenario.
//! - [`plant`]: what is simulated, one variant per model, with its right-hand side and outputs;
//!   [`Model::build`] turns a scenario into the constant [`Model`].
//! - [`run`]: the step kinds and integrators, validity checks, metrics and the driver
//!   [`Simulation`] that the command line, the apps and the tests share.
//! - [`analysis`]: linearisation and modes, frequency responses, identification, the damper
//!   rig, sweeps and the damper designer.

pub mod analysis;
pub mod budget;
pub mod column_names;
pub mod damper;
pub mod error;
pub mod numerics;
pub mod parts;
pub mod plant;
pub mod presets;
pub mod road;
pub mod run;
pub mod scenario;
pub mod state;

pub use error::{SimError, SimResult};
pub use plant::model::Model;
pub use run::{run, RunResult, Simulation};
pub use scenario::Scenario;
