//! Prescribed base motion from a measured CSV `t,z_A,theta[,x_A]` (docs/model.md §3), the way
//! the paper measured it from video: interpolated by cubic splines and differentiated analytically.
//!
//! A recording often holds only `t, z_A, theta` (an IMU on the hull and a height). The hinge's
//! horizontal motion then follows from the hull's rigid-body kinematics at constant forward speed
//! `v`: the CG moves as `x_O = v t - a_x`, and A sits at hull-frame offset `(a_x, a_z)`, so
//! `x_A = v t + a_x (cos(theta) - 1) - a_z sin(theta)` (docs/model.md §3: world x = 0 where
//! the level hinge starts; a chassis run has it at the CG, so its `x_A` is `a_x` more),
//! `x_A' = v - theta' (a_x sin(theta) + a_z cos(theta))`,
//! `x_A'' = -theta'' (a_x sin(theta) + a_z cos(theta)) - theta'^2 (a_x cos(theta) - a_z sin(theta))`.

use crate::column_names as col;
use crate::error::{SimError, SimResult};
use crate::numerics::math::Libm;
use crate::numerics::spline::Spline;
use crate::numerics::table_csv::parse_numeric_csv;

/// Measured motion of hinge A and of the hull pitch.
#[derive(Clone, Debug, PartialEq)]
pub struct Motion {
    /// `z_A(t)`: displacement of A from its static height [m].
    pub z_a: Spline,
    /// `theta(t)`: hull pitch [rad], > 0 nose-up.
    pub theta: Spline,
    /// `x_A(t)` [m] when the file has it; otherwise reconstructed from the pitch (module docs).
    pub x_a: Option<Spline>,
}

/// Base kinematics at one instant: position, velocity and acceleration of A, pitch and its rates.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BaseMotion {
    /// World x of A [m].
    pub x: f64,
    /// Displacement of A from its static height [m].
    pub z: f64,
    /// `x_A'` [m/s].
    pub vx: f64,
    /// `z_A'` [m/s].
    pub vz: f64,
    /// `x_A''` [m/s^2].
    pub ax: f64,
    /// `z_A''` [m/s^2].
    pub az: f64,
    /// Pitch [rad].
    pub theta: f64,
    /// Pitch rate [rad/s].
    pub dtheta: f64,
    /// Pitch acceleration [rad/s^2].
    pub ddtheta: f64,
}

impl Motion {
    /// Parses the CSV text; `duration` [s] must lie within the file's time span.
    pub fn parse(text: &str, file: &str, duration: f64) -> SimResult<Motion> {
        let table = parse_numeric_csv(text, file)?;
        let t = table.increasing(file, col::T)?;
        let z = table.column(file, col::Z_A)?;
        let th = table.column(file, col::THETA)?;
        if t.len() < 4 {
            return Err(SimError::Data {
                file: file.into(),
                line: None,
                message: format!("measured motion needs at least 4 rows, found {}", t.len()),
            });
        }
        if t[0] > 1e-9 || t[t.len() - 1] < duration - 1e-9 {
            return Err(SimError::Data {
                file: file.into(),
                line: None,
                message: format!(
                    "the motion covers t = {} .. {} s but must cover 0 .. sim.duration = {duration} s",
                    t[0],
                    t[t.len() - 1]
                ),
            });
        }
        let x_a = match table.index(col::X_A) {
            Some(j) => Some(Spline::new(t, &table.columns[j])),
            None => None,
        };
        Ok(Motion {
            z_a: Spline::new(t, z),
            theta: Spline::new(t, th),
            x_a,
        })
    }

    /// Where this recording's world x = 0 lies in a chassis run's world frame [m], whose x = 0
    /// is where the CG starts: `a_x` of the hull-frame hinge offset `hinge` [m] when `x_A` is
    /// reconstructed (it counts from where the level hinge starts, module docs), 0 when the
    /// file gives `x_A`.
    pub fn chassis_x_origin(&self, hinge: [f64; 2]) -> f64 {
        if self.x_a.is_some() {
            0.0
        } else {
            hinge[0]
        }
    }

    /// Base kinematics at time `t` [s]; the hinge's hull-frame offset `hinge` [m] and `speed`
    /// [m/s] give `x_A` when the file has none.
    pub fn at(&self, t: f64, hinge: [f64; 2], speed: f64) -> BaseMotion {
        let (z, vz, az) = self.z_a.eval(t);
        let (theta, dtheta, ddtheta) = self.theta.eval(t);
        let (x, vx, ax) = match &self.x_a {
            Some(s) => s.eval(t),
            None => hinge_x(t, hinge, speed, theta, dtheta, ddtheta),
        };
        BaseMotion {
            x,
            z,
            vx,
            vz,
            ax,
            az,
            theta,
            dtheta,
            ddtheta,
        }
    }
}

/// `(x_A, x_A', x_A'')` [m, m/s, m/s^2] of a hinge at hull-frame offset `hinge` [m] on a hull that
/// moves forward at `speed` [m/s] with pitch `theta` [rad] and its rates (module docs).
pub fn hinge_x(
    t: f64,
    [ax, az]: [f64; 2],
    speed: f64,
    theta: f64,
    dtheta: f64,
    ddtheta: f64,
) -> (f64, f64, f64) {
    let (s, c) = theta.lsin_cos();
    let along = ax * s + az * c;
    let across = ax * c - az * s;
    (
        speed * t + ax * (c - 1.0) - az * s,
        speed - dtheta * along,
        -ddtheta * along - dtheta * dtheta * across,
    )
}
