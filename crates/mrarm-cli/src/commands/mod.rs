//! One module per subcommand of `mrarm` (the [`crate::Command`] enum lists them): each parses
//! nothing itself, runs the core and writes its tables, CSV or JSON.

pub(crate) mod damper;
pub(crate) mod design;
pub(crate) mod fluid;
pub(crate) mod frf;
pub(crate) mod identify;
pub(crate) mod keys;
pub(crate) mod laws;
pub(crate) mod modes;
pub(crate) mod outputs;
pub(crate) mod presets;
pub mod report;
pub mod report_step;
pub(crate) mod simulate;
pub(crate) mod sweep;
