//! What differs between the browser and the desktop: the browser entry and its test hooks, what
//! the app remembers between visits and the fonts it installs.

pub mod fonts;
pub mod persist;
#[cfg(target_arch = "wasm32")]
pub mod web;
