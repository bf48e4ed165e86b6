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
//! # Structure
//! [`scenario`] parses and validates a TOML scenario; [`model::Model::build`] turns it into the
//! constant [`model::Model`]; [`state::State`] holds what is integrated; [`rhs::rhs`] evaluates
//! the right-hand side in a fixed order; [`integrator`] steps it; [`run::Simulation`] is the
//! driver that the command line, the apps and the tests share.

pub mod arm;
pub mod budget;
pub mod chassis;
pub mod control;
pub mod damper;
pub mod decay_fit;
pub mod design;
pub mod error;
pub mod exponential;
pub mod frf;
pub mod identify;
pub mod integrator;
pub mod iso8608;
pub mod lanes;
pub mod linear;
pub mod long_step;
pub mod math;
pub mod metrics;
pub mod motion;
pub mod mount;
pub mod outputs;
pub mod phi;
pub mod plant;
pub mod quarter_car;
pub mod random;
pub mod rhs;
pub mod road;
pub mod run;
pub mod scenario;
pub mod spline;
pub mod state;
pub mod step_limit;
pub mod stroke;
pub mod sweep;
pub mod table_csv;
pub mod validity;

pub use error::{SimError, SimResult};
pub use plant::model::Model;
pub use run::{run, RunResult, Simulation};
pub use scenario::Scenario;
