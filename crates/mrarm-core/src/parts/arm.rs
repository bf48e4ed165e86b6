//! The two-mass manipulator (docs/model.md §4, paper eq. 13).
//!
//! Lagrange's equations with Rayleigh dissipation for point masses reduce to d'Alembert's form
//! `sum_k m_k (dr_k/dq_i) . (r_k'' + g z) + dPi_el/dq_i + dPhi/dq_i' = Q_i`. With
//! `p1 = theta + alpha1 + q1`, `p2 = p1 + alpha2 + q2`, `e(p) = (cos p, sin p)`,
//! `n(p) = (-sin p, cos p)`:
//! `B'' = A'' + l1 (theta'' + q1'') n1 - l1 p1'^2 e1`,
//! `C'' = B'' + l2 (theta'' + q1'' + q2'') n2 - l2 p2'^2 e2`,
//! `dB/dq1 = l1 n1`, `dC/dq1 = l1 n1 + l2 n2`, `dC/dq2 = l2 n2`, which gives the mass matrix of
//! docs/model.md §4 (`M11 = (m_B+m_C) l1^2 + m_C l2^2 + 2 m_C l1 l2 cos s`, ...) and the right-hand side
//! below. A test checks these equations against a finite-difference Lagrangian.

use crate::numerics::math::Libm;
use crate::scenario::Arm;

/// Gravitational acceleration [m/s^2].
pub const G: f64 = 9.80665;

/// Constant parameters of the arm.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmModel {
    /// Length AB [m].
    pub l1: f64,
    /// Length BC [m].
    pub l2: f64,
    /// Nominal angle of AB relative to the hull [rad].
    pub alpha1: f64,
    /// Nominal angle of BC relative to AB [rad].
    pub alpha2: f64,
    /// Mass at B [kg].
    pub m_b: f64,
    /// Mass at C including the payload [kg].
    pub m_c: f64,
    /// Joint stiffness at A [N m/rad].
    pub c1: f64,
    /// Joint stiffness at B [N m/rad].
    pub c2: f64,
    /// Joint resistance at A [N m s/rad].
    pub b1: f64,
    /// Joint resistance at B [N m s/rad].
    pub b2: f64,
    /// Drive holding torque at A [N m]: makes q = 0 the static equilibrium.
    pub tau10: f64,
    /// Drive holding torque at B [N m].
    pub tau20: f64,
    /// `(sin, cos)` of `alpha1` and of `alpha2`.
    alpha_sc: [(f64, f64); 2],
}

/// `(sin, cos)` of the sum of two angles given by their sines and cosines.
fn add((sa, ca): (f64, f64), (sb, cb): (f64, f64)) -> (f64, f64) {
    (sa * cb + ca * sb, ca * cb - sa * sb)
}

/// Positions and angles of the arm at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ArmPose {
    /// Absolute angle of AB [rad].
    pub p1: f64,
    /// Absolute angle of BC [rad].
    pub p2: f64,
    /// World position of B [m].
    pub b: [f64; 2],
    /// World position of C [m].
    pub c: [f64; 2],
}

impl ArmModel {
    /// From the scenario table; `static_torque` [N m] are the damper torques at rest that the
    /// drives also hold (see [`crate::damper::Damper::rest_force`]).
    pub fn from_config(a: &Arm, static_torque: [f64; 2]) -> ArmModel {
        let mut m = ArmModel {
            l1: a.l1,
            l2: a.l2,
            alpha1: a.alpha1_deg.to_radians(),
            alpha2: a.alpha2_deg.to_radians(),
            m_b: a.m_b,
            m_c: a.m_c + a.payload,
            c1: a.c1,
            c2: a.c2,
            b1: a.b1,
            b2: a.b2,
            tau10: 0.0,
            tau20: 0.0,
            alpha_sc: [
                a.alpha1_deg.to_radians().lsin_cos(),
                a.alpha2_deg.to_radians().lsin_cos(),
            ],
        };
        let p1 = m.alpha1;
        let p2 = p1 + m.alpha2;
        m.tau10 =
            G * ((m.m_b + m.m_c) * m.l1 * p1.lcos() + m.m_c * m.l2 * p2.lcos()) - static_torque[0];
        m.tau20 = G * m.m_c * m.l2 * p2.lcos() - static_torque[1];
        m
    }

    /// Pose for hinge A at world `a` [m], hull pitch `theta` [rad] and joint deviations `q` [rad].
    pub fn pose(&self, a: [f64; 2], theta: f64, q: [f64; 2]) -> ArmPose {
        let p1 = theta + self.alpha1 + q[0];
        let p2 = p1 + self.alpha2 + q[1];
        let (s1, c1) = p1.lsin_cos();
        let (s2, c2) = p2.lsin_cos();
        let b = [a[0] + self.l1 * c1, a[1] + self.l1 * s1];
        let c = [b[0] + self.l2 * c2, b[1] + self.l2 * s2];
        ArmPose { p1, p2, b, c }
    }

    /// [`ArmModel::pose`] with the sines and cosines of `theta`, `q1`, `q2` given (the
    /// right-hand side shares them with the chassis and the damper mounts); also returns the
    /// `(sin, cos)` of the absolute angles `p1` and `p2`, by the angle-sum formulas.
    pub fn pose_sin_cos(
        &self,
        a: [f64; 2],
        theta: f64,
        q: [f64; 2],
        theta_sc: (f64, f64),
        q_sc: [(f64, f64); 2],
    ) -> (ArmPose, [(f64, f64); 2]) {
        let p1 = theta + self.alpha1 + q[0];
        let p2 = p1 + self.alpha2 + q[1];
        let (s1, c1) = add(add(theta_sc, q_sc[0]), self.alpha_sc[0]);
        let (s2, c2) = add((s1, c1), add(self.alpha_sc[1], q_sc[1]));
        let b = [a[0] + self.l1 * c1, a[1] + self.l1 * s1];
        let c = [b[0] + self.l2 * c2, b[1] + self.l2 * s2];
        (ArmPose { p1, p2, b, c }, [(s1, c1), (s2, c2)])
    }

    /// Mass matrix `[M11, M12, M22]` [kg m^2] at elbow deviation `q2` [rad].
    pub fn mass_matrix(&self, q2: f64) -> [f64; 3] {
        self.mass_matrix_cos((self.alpha2 + q2).lcos())
    }

    /// Mass matrix `[M11, M12, M22]` [kg m^2] for `cs = cos(alpha2 + q2)`.
    fn mass_matrix_cos(&self, cs: f64) -> [f64; 3] {
        let (l1, l2, mb, mc) = (self.l1, self.l2, self.m_b, self.m_c);
        [
            (mb + mc) * l1 * l1 + mc * l2 * l2 + 2.0 * mc * l1 * l2 * cs,
            mc * l2 * (l2 + l1 * cs),
            mc * l2 * l2,
        ]
    }

    /// Joint accelerations `q''` [rad/s^2] for the base acceleration `acc_a` of A [m/s^2] (world,
    /// without gravity), pitch `theta` and its rates, joint state `q`, `dq`, and damper torques
    /// `tau_d` [N m] on the joints.
    #[allow(clippy::too_many_arguments)]
    pub fn accelerations(
        &self,
        theta: f64,
        dtheta: f64,
        ddtheta: f64,
        acc_a: [f64; 2],
        q: [f64; 2],
        dq: [f64; 2],
        tau_d: [f64; 2],
    ) -> [f64; 2] {
        let q_sc = [q[0].lsin_cos(), q[1].lsin_cos()];
        self.accelerations_sin_cos(theta.lsin_cos(), q_sc, dtheta, ddtheta, acc_a, q, dq, tau_d)
    }

    /// [`ArmModel::accelerations`] with the sines and cosines of `theta`, `q1`, `q2` given (the
    /// right-hand side shares them with the chassis and the damper mounts).
    #[allow(clippy::too_many_arguments)]
    pub fn accelerations_sin_cos(
        &self,
        theta_sc: (f64, f64),
        q_sc: [(f64, f64); 2],
        dtheta: f64,
        ddtheta: f64,
        acc_a: [f64; 2],
        q: [f64; 2],
        dq: [f64; 2],
        tau_d: [f64; 2],
    ) -> [f64; 2] {
        let (s1, c1) = add(add(theta_sc, q_sc[0]), self.alpha_sc[0]);
        let elbow = add(self.alpha_sc[1], q_sc[1]);
        let (s2, c2) = add((s1, c1), elbow);
        let w1 = dtheta + dq[0];
        let w2 = w1 + dq[1];
        let (l1, l2, mb, mc) = (self.l1, self.l2, self.m_b, self.m_c);
        // accelerations of B and C without the q'' terms, gravity added: r'' + g z
        let bx = acc_a[0] + l1 * (-ddtheta * s1 - w1 * w1 * c1);
        let bz = acc_a[1] + G + l1 * (ddtheta * c1 - w1 * w1 * s1);
        let cx = bx + l2 * (-ddtheta * s2 - w2 * w2 * c2);
        let cz = bz + l2 * (ddtheta * c2 - w2 * w2 * s2);
        // n1 = (-s1, c1), n2 = (-s2, c2)
        let n1_b = -s1 * bx + c1 * bz;
        let n1_c = -s1 * cx + c1 * cz;
        let n2_c = -s2 * cx + c2 * cz;
        let f1 = tau_d[0] + self.tau10
            - self.c1 * q[0]
            - self.b1 * dq[0]
            - mb * l1 * n1_b
            - mc * (l1 * n1_c + l2 * n2_c);
        let f2 = tau_d[1] + self.tau20 - self.c2 * q[1] - self.b2 * dq[1] - mc * l2 * n2_c;
        let [m11, m12, m22] = self.mass_matrix_cos(elbow.1);
        let det = m11 * m22 - m12 * m12;
        [(m22 * f1 - m12 * f2) / det, (m11 * f2 - m12 * f1) / det]
    }
}
