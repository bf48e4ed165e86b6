//! The right-hand side, evaluated in one fixed order (STYLE.md point 3):
//! road -> chassis -> hinge A kinematics -> arm -> damper geometry -> damper forces ->
//! accelerations. It writes the state rates into `dy` and everything the outputs and the
//! controller read into a caller-owned [`Probe`].

use crate::sim::coupled::coupled_accelerations;
use crate::sim::damper::{DamperOutput, DAMPER_SLOTS};
use crate::sim::model::Model;
use crate::sim::motion::BaseMotion;
use crate::sim::mount::MountState;
use crate::sim::scenario::Coupling;
use crate::sim::state::{MAX_STATES, MAX_WHEELS};

/// Intermediate quantities of one evaluation (scratch; recomputed from the state on demand).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Probe {
    /// Base motion of hinge A and pitch (z_A as displacement from its static height).
    pub base: BaseMotion,
    /// World x of the hull's CG [m].
    pub x_hull: f64,
    /// Hull heave [m].
    pub z_hull: f64,
    /// Total contact force per station `F_zi` [N] (static loads with prescribed motion).
    pub contact: [f64; MAX_WHEELS],
    /// Joint deviations [rad].
    pub q: [f64; 2],
    /// Joint rates [rad/s].
    pub dq: [f64; 2],
    /// Joint accelerations [rad/s^2].
    pub ddq: [f64; 2],
    /// Damper geometry.
    pub mount: [MountState; 2],
    /// Damper extension rates [m/s].
    pub damper_rate: [f64; 2],
    /// Damper forces and currents.
    pub damper: [DamperOutput; 2],
}

/// Evaluates the state rates `dy` at time `t` for state vector `y` and commanded currents `cmd`.
pub fn rhs(
    model: &Model,
    t: f64,
    y: &[f64; MAX_STATES],
    cmd: [f64; 2],
    dy: &mut [f64; MAX_STATES],
    p: &mut Probe,
) {
    if let Some(qc) = &model.quarter_car {
        return crate::sim::quarter_car::rhs(model, qc, t, y, cmd, dy, p);
    }
    let lay = &model.layout;
    let ch = &model.chassis;
    let [ax, az] = ch.hinge;

    // --- road and chassis ---
    let mut sum_f = 0.0;
    let mut sum_m = 0.0;
    let (mut z, mut dz, mut theta, mut dtheta) = (0.0, 0.0, 0.0, 0.0);
    let mut sc = (0.0, 1.0);
    if model.motion.is_none() {
        z = y[lay.hull];
        theta = y[lay.hull + 1];
        dz = y[lay.hull_rate];
        dtheta = y[lay.hull_rate + 1];
        sc = theta.sin_cos();
        let (s, c) = sc;
        let x_hull = ch.speed * t;
        for i in 0..lay.wheels {
            let a = ch.stations[i];
            let zw = y[lay.wheel + i];
            let dzw = y[lay.wheel_rate + i];
            let (ze, slope) = model.road.envelope(x_hull + a, ch.wheel_radius);
            let dze = slope * ch.speed;
            let w = ch.contact_static[i];
            let contact = (w + ch.k_t * (ze - zw - ch.gap[i]) + ch.c_t * (dze - dzw)).max(0.0);
            let fs = ch.k_s * (zw - z - a * s) + ch.c_s * (dzw - dz - a * dtheta * c);
            dy[lay.wheel + i] = dzw;
            dy[lay.wheel_rate + i] = (contact - w - fs) / ch.wheel_mass;
            p.contact[i] = contact;
            let f = ch.suspension_static[i] + fs;
            sum_f += f;
            sum_m += f * a * c;
        }
        dy[lay.hull] = dz;
        dy[lay.hull + 1] = dtheta;
        p.x_hull = x_hull;
    } else {
        p.contact[..ch.stations.len()].copy_from_slice(&ch.contact_static);
    }

    // --- arm state, damper geometry and forces (they do not depend on accelerations) ---
    let q = [y[lay.arm], y[lay.arm + 1]];
    let dq = [y[lay.arm + 2], y[lay.arm + 3]];
    let q_sc = [q[0].sin_cos(), q[1].sin_cos()];
    let mut tau = [0.0; 2];
    for k in 0..2 {
        let m = model.mounts[k].at_sin_cos(q_sc[k]);
        let rate = m.lever * dq[k];
        let o = lay.damper[k];
        let (s, ds) = (&y[o..o + DAMPER_SLOTS], &mut dy[o..o + DAMPER_SLOTS]);
        let out = model.dampers[k].eval(m.stroke, rate, cmd[k], s, ds);
        tau[k] = -out.force * m.lever;
        p.mount[k] = m;
        p.damper_rate[k] = rate;
        p.damper[k] = out;
    }
    p.q = q;
    p.dq = dq;

    // --- hull accelerations, hinge A kinematics and arm accelerations ---
    let ddq = match &model.motion {
        Some(motion) => {
            p.base = motion.at(t, ch.hinge, ch.speed);
            let b = &p.base;
            model
                .arm
                .accelerations(b.theta, b.dtheta, b.ddtheta, [b.ax, b.az], q, dq, tau)
        }
        None => {
            let (ddz, ddtheta, ddq) = match model.coupling {
                Coupling::OneWay => {
                    let (ddz, ddth) = ch.hull_accelerations(sum_f, sum_m, sc, dtheta);
                    let acc_a = hinge_acceleration(ax, az, sc, dtheta, ddz, ddth);
                    (
                        ddz,
                        ddth,
                        model
                            .arm
                            .accelerations(theta, dtheta, ddth, acc_a, q, dq, tau),
                    )
                }
                Coupling::TwoWay => {
                    coupled_accelerations(model, sum_f, sum_m, theta, dtheta, q, dq, tau)
                }
            };
            dy[lay.hull_rate] = ddz;
            dy[lay.hull_rate + 1] = ddtheta;
            let (s, c) = sc;
            let acc = hinge_acceleration(ax, az, sc, dtheta, ddz, ddtheta);
            p.base = BaseMotion {
                x: p.x_hull + ax * c - az * s,
                z: z + ax * s + az * (c - 1.0),
                vx: ch.speed - dtheta * (ax * s + az * c),
                vz: dz + dtheta * (ax * c - az * s),
                ax: acc[0],
                az: acc[1],
                theta,
                dtheta,
                ddtheta,
            };
            ddq
        }
    };
    p.z_hull = z;
    p.ddq = ddq;
    dy[lay.arm] = dq[0];
    dy[lay.arm + 1] = dq[1];
    dy[lay.arm + 2] = ddq[0];
    dy[lay.arm + 3] = ddq[1];
}

/// World acceleration of hinge A at hull-frame offset `(ax, az)` for hull heave acceleration
/// `ddz`, `(sin, cos)` of the pitch and its rates (the hull moves forward at constant speed).
pub fn hinge_acceleration(
    ax: f64,
    az: f64,
    (s, c): (f64, f64),
    dtheta: f64,
    ddz: f64,
    ddtheta: f64,
) -> [f64; 2] {
    let w2 = dtheta * dtheta;
    [
        -ax * (ddtheta * s + w2 * c) - az * (ddtheta * c - w2 * s),
        ddz + ax * (ddtheta * c - w2 * s) - az * (ddtheta * s + w2 * c),
    ]
}
