//! Shared widgets and helpers, the lowest layer of the app: the scenario keys the page has
//! controls for (units, ranges, sliders), the one-pass table, the message banners, the keyboard
//! shortcuts and their help, saving a file or a download, the visuals and the colours by role.

pub mod messages;
pub mod palette;
pub mod param_keys;
pub mod save;
pub mod shortcuts;
pub mod table;
pub mod visuals;
