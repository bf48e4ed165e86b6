//! The core's tests: physics against analytic solutions, published results and independent
//! computations, invariants, round trips and bad inputs, through the public API of
//! `mrarm-core` (and the `mrarm` binary where a test runs a command).

mod fuzz_bodies;
#[path = "../support/mod.rs"]
mod support;

mod arm;
mod bad_inputs;
mod control;
mod coupling;
mod damper_details;
mod damper_memo;
mod dampers;
mod design;
mod equilibrium;
mod exponential;
mod frf_envelope;
mod frf_io;
mod fuzz_inputs;
mod identify;
mod identify_fit;
mod imu_replay;
mod lift_off;
mod linear;
mod long_step;
mod module_graph;
mod outputs;
mod plant_split;
mod portable_math;
mod prescribed;
mod preyield;
mod random_scenarios;
mod registry;
mod rest;
mod road;
mod road_memo;
mod share_link;
mod station_forces;
mod sweep;
mod sweep_worker;
mod track_pad;
mod url_query;
