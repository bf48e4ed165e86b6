//! The live run behind the app: the running simulation and its pace against the wall clock, the
//! pinned reference runs, what the scene shows (plain primitives), the plotted traces and the
//! frame-time statistics.

pub mod compare;
pub mod pace;
pub mod perf;
pub mod runner;
pub mod scene;
pub mod traces;
