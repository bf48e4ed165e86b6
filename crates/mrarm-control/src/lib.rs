//! The controller of the MR dampers (docs/model.md §7 and §14), as ordinary `no_std` code with
//! no allocation: the same source runs in the simulator (`mrarm-core` calls it at every
//! controller sample) and on a robot's microcontroller (it builds for `thumbv7em-none-eabihf`).
//!
//! Units and signs are the model's (docs/model.md §1): SI, rates in rad/s or m/s, a damper force
//! `> 0` resists extension.

#![no_std]

pub mod laws;
