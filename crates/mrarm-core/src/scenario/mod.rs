//! Scenario files (docs/model.md §11): typed tables, loading with overrides, validation.

pub(crate) mod damper_table;
pub mod link;
mod load;
pub mod query;
pub mod registry;
pub mod types;
pub mod validate;

pub use damper_table::{common_keys, model_keys, model_name};
pub use types::*;
