//! Scenario files (MODEL.md section 11): typed tables, loading with overrides, validation.

mod load;
pub mod types;
pub mod validate;

pub use types::*;
