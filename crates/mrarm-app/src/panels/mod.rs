//! The panels around the scene: the top bar and which panels it shows, the control panel (run
//! controls, setup, parameters, share), the metrics panel and its compare section.

pub mod compare;
pub mod controls;
pub mod layout;
pub mod metrics;
pub mod parameters;
pub mod setup;
pub mod share;
