//! The leaf models, each built from its part of the scenario: the two-link arm, the chassis,
//! the prescribed base motion, the controller and the two-mass oscillator. A plant
//! ([`crate::plant`]) assembles them.

pub mod arm;
pub mod chassis;
pub mod control;
pub mod motion;
pub mod oscillator;
