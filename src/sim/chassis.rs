//! The tracked chassis in the pitch plane (MODEL.md section 3): hull heave `z` and pitch `theta`
//! at the hull's centre of gravity O, one unsprung mass per road-wheel station, suspension springs
//! and dampers, and unilateral track/ground contact.
//!
//! All coordinates are deviations from the static equilibrium, which is solved at model build.
//! In one-way coupling the arm's masses sit rigidly at their nominal places, so the hull is a
//! rigid body with mass `M`, CG offset `c` from O and inertia `J_O` about O:
//! `M z'' + M (Rc)_x theta'' = sum F_i - M g + M theta'^2 (Rc)_z`,
//! `M (Rc)_x z'' + J_O theta'' = sum a_i cos(theta) F_i - M g (Rc)_x`,
//! where `F_i = S_i + F_si` is the total suspension force of station i (static part `S_i`).

use crate::sim::arm::{ArmModel, G};
use crate::sim::error::{SimError, SimResult};
use crate::sim::scenario::Chassis;

/// Constant parameters of the chassis and its static equilibrium.
#[derive(Clone, Debug, PartialEq)]
pub struct ChassisModel {
    /// Station offsets `a_i` from O along the hull [m].
    pub stations: Vec<f64>,
    /// Road-wheel radius [m].
    pub wheel_radius: f64,
    /// Unsprung mass per station [kg].
    pub wheel_mass: f64,
    /// Suspension stiffness [N/m].
    pub k_s: f64,
    /// Suspension damping [N s/m].
    pub c_s: f64,
    /// Contact stiffness [N/m].
    pub k_t: f64,
    /// Contact damping [N s/m].
    pub c_t: f64,
    /// Static suspension force per station `S_i` [N].
    pub suspension_static: Vec<f64>,
    /// Static contact load per station `W_i = S_i + m_w g` [N].
    pub contact_static: Vec<f64>,
    /// Hull mass without the arm [kg].
    pub hull_mass: f64,
    /// Hull pitch inertia about O without the arm [kg m^2].
    pub hull_inertia: f64,
    /// Mass of hull and arm together [kg].
    pub total_mass: f64,
    /// CG of hull and (nominal) arm in the hull frame, from O [m].
    pub cg_offset: [f64; 2],
    /// Pitch inertia of hull and nominal arm about O [kg m^2].
    pub inertia_o: f64,
    /// Hinge A in the hull frame [m].
    pub hinge: [f64; 2],
    /// Forward speed [m/s].
    pub speed: f64,
}

impl ChassisModel {
    /// Builds the chassis and solves its static equilibrium with the arm at its nominal pose.
    pub fn from_config(c: &Chassis, arm: &ArmModel) -> SimResult<ChassisModel> {
        let a = c.hinge;
        let nominal = arm.pose(a, 0.0, [0.0, 0.0]);
        let masses = [
            (c.mass, [0.0, 0.0]),
            (arm.m_b, nominal.b),
            (arm.m_c, nominal.c),
        ];
        let total_mass: f64 = masses.iter().map(|m| m.0).sum();
        let mx: f64 = masses.iter().map(|m| m.0 * m.1[0]).sum();
        let mz: f64 = masses.iter().map(|m| m.0 * m.1[1]).sum();
        let inertia_o = c.pitch_inertia
            + masses
                .iter()
                .map(|m| m.0 * (m.1[0].powi(2) + m.1[1].powi(2)))
                .sum::<f64>();

        // Static loads S_i = alpha + beta a_i (rigid hull on equal series springs):
        // sum S_i = M g, sum a_i S_i = g sum m_k x_k.
        let n = c.wheel_x.len() as f64;
        let sa: f64 = c.wheel_x.iter().sum();
        let saa: f64 = c.wheel_x.iter().map(|x| x * x).sum();
        let det = n * saa - sa * sa;
        let f = total_mass * G;
        let m = G * mx;
        let alpha = (f * saa - sa * m) / det;
        let beta = (n * m - sa * f) / det;
        let suspension_static: Vec<f64> = c.wheel_x.iter().map(|x| alpha + beta * x).collect();
        for (i, s) in suspension_static.iter().enumerate() {
            if *s <= 0.0 {
                return Err(SimError::Physics {
                    message: format!(
                        "no static equilibrium: road-wheel station {} (chassis.wheel_x[{i}] = {} m) would have to \
                         pull the hull down ({s:.1} N); the centre of gravity of hull and arm lies at x = {:.3} m, \
                         move the stations (chassis.wheel_x) or the arm (chassis.hinge, arm.*) so that it lies \
                         between them",
                        i + 1,
                        c.wheel_x[i],
                        mx / total_mass
                    ),
                });
            }
        }
        let contact_static = suspension_static
            .iter()
            .map(|s| s + c.wheel_mass * G)
            .collect();
        Ok(ChassisModel {
            stations: c.wheel_x.clone(),
            wheel_radius: c.wheel_radius,
            wheel_mass: c.wheel_mass,
            k_s: c.suspension_stiffness,
            c_s: c.suspension_damping,
            k_t: c.track_stiffness,
            c_t: c.track_damping,
            suspension_static,
            contact_static,
            hull_mass: c.mass,
            hull_inertia: c.pitch_inertia,
            total_mass,
            cg_offset: [mx / total_mass, mz / total_mass],
            inertia_o,
            hinge: a,
            speed: c.speed,
        })
    }

    /// Total static track load `F_z,ref` [N].
    pub fn static_load(&self) -> f64 {
        self.contact_static.iter().sum()
    }

    /// One-way hull accelerations `(z'', theta'')` from the total suspension force `sum_f` [N],
    /// its moment about O `sum_m` [N m], `(sin, cos)` of the pitch and the pitch rate `dtheta`.
    pub fn hull_accelerations(
        &self,
        sum_f: f64,
        sum_m: f64,
        (s, c): (f64, f64),
        dtheta: f64,
    ) -> (f64, f64) {
        let rcx = self.cg_offset[0] * c - self.cg_offset[1] * s;
        let rcz = self.cg_offset[0] * s + self.cg_offset[1] * c;
        let m = self.total_mass;
        let r1 = sum_f - m * G + m * dtheta * dtheta * rcz;
        let r2 = sum_m - m * G * rcx;
        let (a11, a12, a22) = (m, m * rcx, self.inertia_o);
        let det = a11 * a22 - a12 * a12;
        ((a22 * r1 - a12 * r2) / det, (a11 * r2 - a12 * r1) / det)
    }
}
