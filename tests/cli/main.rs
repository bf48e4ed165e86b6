//! The command line's tests: the `mrarm` binary run as users run it, its errors, and the
//! generated tables in the docs.

#[path = "../support/mod.rs"]
mod support;

mod commands;
mod malformed_files;
mod step_error;
mod tables;
