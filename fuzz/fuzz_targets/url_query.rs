//! cargo-fuzz target: see `tests/core/fuzz_bodies/mod.rs` (shared with the stable harness).
#![no_main]

#[path = "../../tests/core/fuzz_bodies/mod.rs"]
mod bodies;

libfuzzer_sys::fuzz_target!(|data: &[u8]| bodies::url_query(data));
