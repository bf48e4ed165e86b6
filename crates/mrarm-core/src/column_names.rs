//! The output columns' names (docs/model.md §12): the one place they are spelled. The plants'
//! column tables ([`crate::plant::Plant::columns`], with each column's unit, meaning and value),
//! the measured-motion reader (which reads a run's own `t, z_A, theta, x_A`), the analyses and
//! the front ends name columns through these constants.

/// Simulated time [s].
pub const T: &str = "t";
/// World x of hinge A [m].
pub const X_A: &str = "x_A";
/// Displacement of hinge A from its static height [m].
pub const Z_A: &str = "z_A";
/// Hull pitch [rad].
pub const THETA: &str = "theta";
/// Joint deviation at A [rad].
pub const Q1: &str = "q1";
/// Joint deviation at B [rad].
pub const Q2: &str = "q2";
/// World x of B [m].
pub const B_X: &str = "B_x";
/// World z of B [m].
pub const B_Z: &str = "B_z";
/// World x of C [m].
pub const C_X: &str = "C_x";
/// World z of C [m].
pub const C_Z: &str = "C_z";
/// Deviation of B along the hull [m].
pub const DB_X: &str = "dB_x";
/// Deviation of B normal to the hull [m].
pub const DB_Z: &str = "dB_z";
/// Deviation of C along the hull [m].
pub const DC_X: &str = "dC_x";
/// Deviation of C normal to the hull [m].
pub const DC_Z: &str = "dC_z";
/// Force of damper 1 [N].
pub const R1: &str = "R1";
/// Force of damper 2 [N].
pub const R2: &str = "R2";
/// Damper 1's force along its lever [N].
pub const R1_AXIAL: &str = "R1_axial";
/// Damper 1's force across its lever [N].
pub const R1_NORMAL: &str = "R1_normal";
/// Damper 2's force along its lever [N].
pub const R2_AXIAL: &str = "R2_axial";
/// Damper 2's force across its lever [N].
pub const R2_NORMAL: &str = "R2_normal";
/// Effective coil current of damper 1 [A].
pub const I1: &str = "I1";
/// Effective coil current of damper 2 [A].
pub const I2: &str = "I2";
/// Temperature of damper 1 [degC].
pub const T1: &str = "T1";
/// Temperature of damper 2 [degC].
pub const T2: &str = "T2";
/// Total vertical track (or tyre) load [N].
pub const F_Z: &str = "F_z";
/// Energy absorbed by damper 1 [J].
pub const E1: &str = "E1";
/// Energy absorbed by damper 2 [J].
pub const E2: &str = "E2";
/// Hull heave at its centre of gravity [m].
pub const Z_HULL: &str = "z_hull";
/// Two-mass oscillator: world x of the wheel [m].
pub const X: &str = "x";
/// Two-mass oscillator: road height under the wheel [m].
pub const Z_ROAD: &str = "z_road";
/// Two-mass oscillator: sprung mass's displacement [m].
pub const Z_S: &str = "z_s";
/// Two-mass oscillator: unsprung mass's displacement [m].
pub const Z_U: &str = "z_u";
/// Two-mass oscillator: sprung mass's acceleration [m/s^2].
pub const A_S: &str = "a_s";
/// Two-mass oscillator: damper force [N].
pub const R: &str = "R";
/// Two-mass oscillator: effective coil current [A].
pub const I: &str = "I";
/// Two-mass oscillator: damper temperature [degC].
pub const T_DAMPER: &str = "T";
/// Two-mass oscillator: energy absorbed by the damper [J].
pub const E: &str = "E";

/// The contact load of road-wheel station `i` (0-based): `F_z1`, `F_z2`, ... [N].
pub fn station(i: usize) -> String {
    format!("{F_Z}{}", i + 1)
}
