//! What is computed from models and runs: linearisation and modes, frequency responses,
//! identification from a recorded signal, the damper test rig, sweeps and the damper designer.

pub mod decay_fit;
pub mod design;
pub mod frf;
pub mod identify;
pub mod linear;
pub mod stroke;
pub mod sweep;
