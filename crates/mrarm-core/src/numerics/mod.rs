//! Numerics that every layer shares: elementary functions with the same bits on every target,
//! four-lane arithmetic, cubic splines, seeded random numbers, CSV tables of numbers, the
//! ISO 8608 road spectra and numbers formatted for people.

pub mod format;
pub mod iso8608;
pub mod lanes;
pub mod math;
pub mod random;
pub mod spline;
pub mod table_csv;
