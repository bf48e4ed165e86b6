//! Two-way coupling (docs/model.md §3): hull heave and pitch and the two joints as one system.
//!
//! Generalised coordinates `g = (z, theta, q1, q2)`. The hull is a rigid body of mass `M_h` with
//! its CG at O and inertia `J_h`; the arm's masses sit at B and C. d'Alembert's form gives
//! `M(g) g'' = Q - sum_k m_k J_k^T (bias_k + g z) - M_h g z_z`, with the point Jacobians
//! `J_B = [z, perp(B-O), perp(B-A), 0]`, `J_C = [z, perp(C-O), perp(C-A), perp(C-B)]`
//! (`perp(x, z) = (-z, x)`) and the velocity-product accelerations
//! `bias_B = -theta'^2 (A-O) - p1'^2 (B-A)`, `bias_C = bias_B - p2'^2 (C-B)`.

use crate::parts::arm::G;
use crate::plant::model::Model;
use nalgebra::{Matrix4, Vector4};

/// `perp(a) . b` for `perp(x, z) = (-z, x)`: the z component of `a x b`.
fn cross(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

fn sub(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

fn dot(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

/// The sines and cosines one evaluation of the robot's right-hand side shares between its stages:
/// `(sin, cos)` of the pitch `theta` and of the joint deviations `q1`, `q2`.
#[derive(Clone, Copy, Debug)]
pub struct Angles {
    /// `(sin, cos)` of `theta`.
    pub theta: (f64, f64),
    /// `(sin, cos)` of `q1` and of `q2`.
    pub q: [(f64, f64); 2],
}

/// Accelerations `(z'', theta'', [q1'', q2''])` of the coupled system for the total suspension
/// force `sum_f` [N] and its moment about O `sum_m` [N m], and damper torques `tau_d` [N m];
/// `sc` holds the sines and cosines of `theta` and `q`.
#[allow(clippy::too_many_arguments)]
pub fn coupled_accelerations(
    model: &Model,
    sum_f: f64,
    sum_m: f64,
    theta: f64,
    dtheta: f64,
    q: [f64; 2],
    dq: [f64; 2],
    tau_d: [f64; 2],
    sc: Angles,
) -> (f64, f64, [f64; 2]) {
    let arm = &model.arm;
    let ch = &model.chassis;
    let (s, c) = sc.theta;
    let [ax, az] = ch.hinge;
    let a = [ax * c - az * s, ax * s + az * c]; // A - O
    let (pose, _) = arm.pose_sin_cos(a, theta, q, sc.theta, sc.q);
    let (b, cc) = (pose.b, pose.c);
    let (ba, ca, cb) = (sub(b, a), sub(cc, a), sub(cc, b));
    let w1 = dtheta + dq[0];
    let w2 = w1 + dq[1];
    let w0 = dtheta * dtheta;
    let bias_b = [
        -w0 * a[0] - w1 * w1 * ba[0],
        -w0 * a[1] - w1 * w1 * ba[1] + G,
    ];
    let bias_c = [bias_b[0] - w2 * w2 * cb[0], bias_b[1] - w2 * w2 * cb[1]];
    let (mb, mc) = (arm.m_b, arm.m_c);
    // M = diag(M_h, J_h, 0, 0) + m_B J_B^T J_B + m_C J_C^T J_C, entry by entry: the columns of
    // the Jacobians are `z = (0, 1)` and perpendiculars, and `perp(u) . perp(v) = u . v`,
    // `z . perp(v) = v_x`, `perp(u) . v = cross(u, v)`; the lower triangle only, which is all
    // the solve reads
    let mut m = [[0.0; 4]; 4];
    m[0][0] = ch.hull_mass + mb + mc;
    m[1][0] = mb * b[0] + mc * cc[0];
    m[1][1] = ch.hull_inertia + mb * dot(b, b) + mc * dot(cc, cc);
    m[2][0] = mb * ba[0] + mc * ca[0];
    m[2][1] = mb * dot(b, ba) + mc * dot(cc, ca);
    m[2][2] = mb * dot(ba, ba) + mc * dot(ca, ca);
    m[3][0] = mc * cb[0];
    m[3][1] = mc * dot(cc, cb);
    m[3][2] = mc * dot(ca, cb);
    m[3][3] = mc * dot(cb, cb);
    let r = [
        sum_f - ch.hull_mass * G - (mb * bias_b[1] + mc * bias_c[1]),
        sum_m - (mb * cross(b, bias_b) + mc * cross(cc, bias_c)),
        tau_d[0] + arm.tau10
            - arm.c1 * q[0]
            - arm.b1 * dq[0]
            - (mb * cross(ba, bias_b) + mc * cross(ca, bias_c)),
        tau_d[1] + arm.tau20 - arm.c2 * q[1] - arm.b2 * dq[1] - mc * cross(cb, bias_c),
    ];
    let x = solve4(&m, r);
    (x[0], x[1], [x[2], x[3]])
}

/// Solves `m x = r` for the symmetric positive-definite 4x4 mass matrix `m`, of which only the
/// lower triangle is read, by blocks: with the hull block `A` (rows and columns `z`, `theta`), the
/// arm block `C` (`q1`, `q2`) and their coupling `B` (rows `q`, columns `z`, `theta`), the Schur
/// complement `S = C - B A^-1 B^T` gives `x_arm = S^-1 (r_arm - B A^-1 r_hull)` and
/// `x_hull = A^-1 (r_hull - B^T x_arm)`. Each 2x2 inverse is an adjugate over a determinant, and
/// the arm's part is solved as `(det(A) S) x_arm = det(A) (r_arm - B A^-1 r_hull)`, both sides
/// through `A`'s adjugate: `x_arm` waits for one division, `1 / det(det(A) S)`, while
/// `1 / det(A)` is taken alongside for `x_hull` (through `A^-1` the two divisions come one
/// after the other, a factorisation of the whole matrix has four). No allocation, no square
/// roots, no pivoting: the mass matrix of point masses on a rigid hull is positive definite.
/// Should rounding ever make a block's pivot or determinant non-positive, nalgebra's LU of the
/// full matrix takes over.
fn solve4(m: &[[f64; 4]; 4], r: [f64; 4]) -> [f64; 4] {
    let (a00, a10, a11) = (m[0][0], m[1][0], m[1][1]);
    let det_a = a00 * a11 - a10 * a10;
    if !(a00 > 0.0 && det_a > 0.0) {
        return solve4_lu(m, r);
    }
    let inv_det_a = 1.0 / det_a;
    // adj(A) u = det(A) A^-1 u, with adj(A) = [[a11, -a10], [-a10, a00]]
    let adj_a = |u: [f64; 2]| [a11 * u[0] - a10 * u[1], a00 * u[1] - a10 * u[0]];
    let b = [[m[2][0], m[2][1]], [m[3][0], m[3][1]]];
    // W = adj(A) B^T, column k for row k of B
    let w = [adj_a(b[0]), adj_a(b[1])];
    // det(A) S = det(A) C - B W
    let s00 = det_a * m[2][2] - (b[0][0] * w[0][0] + b[0][1] * w[0][1]);
    let s10 = det_a * m[3][2] - (b[1][0] * w[0][0] + b[1][1] * w[0][1]);
    let s11 = det_a * m[3][3] - (b[1][0] * w[1][0] + b[1][1] * w[1][1]);
    let det_s = s00 * s11 - s10 * s10;
    if !(s00 > 0.0 && det_s > 0.0) {
        return solve4_lu(m, r);
    }
    // det(A) A^-1 r_hull, and det(A) (r_arm - B A^-1 r_hull)
    let y = adj_a([r[0], r[1]]);
    let g = [
        det_a * r[2] - (b[0][0] * y[0] + b[0][1] * y[1]),
        det_a * r[3] - (b[1][0] * y[0] + b[1][1] * y[1]),
    ];
    let inv_det_s = 1.0 / det_s;
    let x2 = (s11 * g[0] - s10 * g[1]) * inv_det_s;
    let x3 = (s00 * g[1] - s10 * g[0]) * inv_det_s;
    [
        (y[0] - (w[0][0] * x2 + w[1][0] * x3)) * inv_det_a,
        (y[1] - (w[0][1] * x2 + w[1][1] * x3)) * inv_det_a,
        x2,
        x3,
    ]
}

/// The fallback of [`solve4`]: nalgebra's LU of the symmetric matrix given by its lower
/// triangle (NaN when it is singular, which the driver reports as divergence).
fn solve4_lu(m: &[[f64; 4]; 4], r: [f64; 4]) -> [f64; 4] {
    let mat = Matrix4::from_fn(|i, j| if j <= i { m[i][j] } else { m[j][i] });
    let x = mat
        .lu()
        .solve(&Vector4::from(r))
        .unwrap_or_else(|| Vector4::repeat(f64::NAN));
    [x[0], x[1], x[2], x[3]]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The block solve agrees with nalgebra's LU on a well-conditioned SPD
    /// matrix of the mass matrix's scale, and the LU fallback takes an indefinite one.
    #[test]
    fn solve4_matches_nalgebra() {
        let full = [
            [193.0, 4.1, -2.3, -1.2],
            [4.1, 31.0, 5.5, 1.7],
            [-2.3, 5.5, 6.2, 1.9],
            [-1.2, 1.7, 1.9, 1.8],
        ];
        let r = [120.0, -3.0, 7.5, -0.25];
        let mat = Matrix4::from_fn(|i, j| full[i][j]);
        let want = mat.lu().solve(&Vector4::from(r)).unwrap();
        let mut lower = full;
        for i in 0..4 {
            for j in i + 1..4 {
                lower[i][j] = f64::NAN; // the upper triangle is never read
            }
        }
        let got = solve4(&lower, r);
        for i in 0..4 {
            assert!(
                (got[i] - want[i]).abs() <= 1e-12 * want[i].abs().max(1.0),
                "{i}"
            );
        }
        // indefinite: the Schur complement's determinant is negative, LU solves it
        let mut ind = full;
        ind[3][3] = -5.0;
        let want = Matrix4::from_fn(|i, j| ind[i][j])
            .lu()
            .solve(&Vector4::from(r))
            .unwrap();
        let got = solve4(&ind, r);
        for i in 0..4 {
            assert!(
                (got[i] - want[i]).abs() <= 1e-12 * want[i].abs().max(1.0),
                "{i}"
            );
        }
    }
}
