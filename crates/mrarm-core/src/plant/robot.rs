//! The tracked robot with its arm (docs/model.md §3-§5): the right-hand side in the fixed order
//! road -> chassis -> hinge A kinematics -> arm -> damper geometry -> damper forces ->
//! accelerations (docs/contributing.md §3), and what the robot shows its controller and its outputs.

use super::Probe;
use crate::column_names as col;
use crate::damper::{DAMPER_SLOTS, HOLD_MARGIN, SLOT_ENERGY, SLOT_TEMPERATURE};
use crate::numerics::lanes::by_lanes;
use crate::numerics::math::{at_least, Libm};
use crate::parts::control::Sensors;
use crate::parts::motion::BaseMotion;
use crate::plant::coupled::{coupled_accelerations, Angles};
use crate::plant::model::Model;
use crate::plant::{Column, Sample};
use crate::scenario::Coupling;
use crate::state::{Layout, State, MAX_STATES, MAX_WHEELS};
use mrarm_control::laws::DamperView;
use nalgebra::Complex;

/// Right-hand side of the robot. With `OUTPUTS` false (RK4's later stages) the probe gets only
/// what the next evaluations read: the dampers' outputs (their memos, and the limits of the
/// step's plastic corrector), the hull's world x and the road under the stations there
/// ([`crate::plant::RoadMemo`]); the rates are the same.
pub fn rhs<const OUTPUTS: bool>(
    model: &Model,
    t: f64,
    y: &[f64; MAX_STATES],
    cmd: [f64; 2],
    dy: &mut [f64; MAX_STATES],
    p: &mut Probe,
) {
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
        sc = theta.lsin_cos();
        let (s, c) = sc;
        let x_hull = ch.speed * t;
        let n = lay.wheels;
        // the stations' forces in whole groups of lanes (vector operations), from windows of
        // MAX_WHEELS states (MAX_STATES leaves room for them behind the wheels and their rates);
        // the lanes past `n` compute from the arrays' padding and the states that follow, and
        // are never read
        let zw: &[f64; MAX_WHEELS] = y[lay.wheel..][..MAX_WHEELS].try_into().unwrap();
        let dzw: &[f64; MAX_WHEELS] = y[lay.wheel_rate..][..MAX_WHEELS].try_into().unwrap();
        let a_c = dtheta * c;
        // the road depends on the instant alone: a second evaluation there reads it back
        if p.road.x != x_hull {
            p.road.x = x_hull;
            for i in 0..n {
                (p.road.height[i], p.road.slope[i]) =
                    model.track.at(&model.road, x_hull + ch.lanes.a[i]);
            }
        }
        let (road, l) = (&p.road, &ch.lanes);
        let mut contact = [0.0; MAX_WHEELS];
        let mut ddzw = [0.0; MAX_WHEELS];
        // each station's force on the hull, and that force's moment about O
        let mut f = [0.0; MAX_WHEELS];
        let mut fm = [0.0; MAX_WHEELS];
        by_lanes(n, MAX_WHEELS, |i| {
            let (a, w) = (l.a[i], l.contact_static[i]);
            contact[i] = at_least(
                w + ch.k_t * (road.height[i] - zw[i] - l.gap[i])
                    + ch.c_t * (road.slope[i] * ch.speed - dzw[i]),
                0.0,
            );
            let fs = ch.k_s * (zw[i] - z - a * s) + ch.c_s * (dzw[i] - dz - a * a_c);
            ddzw[i] = (contact[i] - w - fs) * ch.inv_wheel_mass;
            f[i] = l.suspension_static[i] + fs;
            fm[i] = f[i] * a * c;
        });
        // one pass over the stations for the sums (in their order) and the stores (a loop of its
        // own for each store would be a call to memcpy)
        for i in 0..n {
            dy[lay.wheel + i] = dzw[i];
            dy[lay.wheel_rate + i] = ddzw[i];
            if OUTPUTS {
                p.contact[i] = contact[i];
            }
            sum_f += f[i];
            sum_m += fm[i];
        }
        dy[lay.hull] = dz;
        dy[lay.hull + 1] = dtheta;
        p.x_hull = x_hull;
    } else if OUTPUTS {
        p.contact[..ch.stations().len()].copy_from_slice(ch.contact_static());
    }

    // --- arm state, damper geometry and forces (they do not depend on accelerations) ---
    let q = [y[lay.arm], y[lay.arm + 1]];
    let dq = [y[lay.arm + 2], y[lay.arm + 3]];
    let q_sc = [q[0].lsin_cos(), q[1].lsin_cos()];
    let mut tau = [0.0; 2];
    for k in 0..2 {
        let m = if model.dampers[k].acts_on_joint() {
            crate::damper::rotary_shear::joint_state(q[k])
        } else {
            model.mounts[k].at_sin_cos(q_sc[k])
        };
        let rate = m.lever * dq[k];
        let o = lay.damper[k];
        let (s, ds) = (&y[o..o + DAMPER_SLOTS], &mut dy[o..o + DAMPER_SLOTS]);
        let out = model.dampers[k].eval_in(
            &model.damper_geometry[k],
            m.stroke,
            rate,
            cmd[k],
            s,
            ds,
            p.damper[k].memo,
        );
        tau[k] = -out.force * m.lever;
        p.damper[k] = out;
        if OUTPUTS {
            p.mount[k] = m;
            p.damper_rate[k] = rate;
        }
    }
    if OUTPUTS {
        p.q = q;
        p.dq = dq;
        p.q_sc = q_sc;
    }

    // --- hull accelerations, hinge A kinematics and arm accelerations ---
    let ddq = match &model.motion {
        Some(motion) => {
            p.base = motion.at(t, ch.hinge, ch.speed);
            let b = &p.base;
            sc = b.theta.lsin_cos();
            let acc_a = [b.ax, b.az];
            model
                .arm
                .accelerations_sin_cos(sc, q_sc, b.dtheta, b.ddtheta, acc_a, q, dq, tau)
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
                            .accelerations_sin_cos(sc, q_sc, dtheta, ddth, acc_a, q, dq, tau),
                    )
                }
                Coupling::TwoWay => {
                    let angles = Angles { theta: sc, q: q_sc };
                    coupled_accelerations(model, sum_f, sum_m, theta, dtheta, q, dq, tau, angles)
                }
            };
            dy[lay.hull_rate] = ddz;
            dy[lay.hull_rate + 1] = ddtheta;
            if !OUTPUTS {
                return_rates(lay, dq, ddq, dy);
                return;
            }
            let (s, c) = sc;
            let acc = hinge_acceleration(ax, az, sc, dtheta, ddz, ddtheta);
            p.base = BaseMotion {
                x: hinge_x(ch.hinge, p.x_hull, sc),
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
    p.theta_sc = sc;
    p.z_hull = z;
    p.ddq = ddq;
    return_rates(lay, dq, ddq, dy);
}

/// The joints' rates and accelerations into `dy`.
#[inline(always)]
fn return_rates(lay: &Layout, dq: [f64; 2], ddq: [f64; 2], dy: &mut [f64; MAX_STATES]) {
    dy[lay.arm] = dq[0];
    dy[lay.arm + 1] = dq[1];
    dy[lay.arm + 2] = ddq[0];
    dy[lay.arm + 3] = ddq[1];
}

/// The evaluation `p` of a state held at rest on level road, moved to time `t` [s]: the hull's
/// and hinge A's world x, as [`rhs`] writes them, and where its road memo holds.
pub fn probe_moved_to(model: &Model, t: f64, p: &mut Probe) {
    p.x_hull = model.chassis.speed * t;
    // the road is level under every station from where the evaluation was to here
    // (`Plant::input_level`): its memo holds here as well, and the moved probe is the one a
    // fresh evaluation here gives (the next step's first evaluation starts from the later
    // stages' memo, not this one)
    if p.road.x.is_finite() {
        p.road.x = p.x_hull;
    }
    p.base.x = hinge_x(model.chassis.hinge, p.x_hull, p.theta_sc);
}

/// Smallest share of its static load that each contact must carry for the robot to count as
/// moving linearly [-] ([`moves_linearly`]): far from lifting off over a step.
pub const CONTACT_MARGIN: f64 = 0.5;

/// Whether the robot moves linearly near `state`, evaluated in `p` (see
/// [`crate::plant::Plant::moves_linearly`]).
pub fn moves_linearly(model: &Model, state: &State, p: &Probe) -> bool {
    let n = model.layout.wheels;
    // the dampers first: while one slips (most of a moving run) nothing else is read
    model.dampers_hold(&state.y, &p.damper, HOLD_MARGIN)
        && model.motion.is_none()
        && p.contact[..n]
            .iter()
            .zip(&model.chassis.contact_static()[..n])
            .all(|(f, w)| *f >= CONTACT_MARGIN * w)
}

/// World x [m] of hinge A at hull-frame offset `(ax, az)` for the hull's CG at world x
/// `x_hull` and `(sin, cos)` of its pitch.
fn hinge_x([ax, az]: [f64; 2], x_hull: f64, (s, c): (f64, f64)) -> f64 {
    x_hull + ax * c - az * s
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

/// Fastest oscillation [rad/s] and decay [1/s] of the road wheels (none with prescribed motion).
pub fn fastest_rates(model: &Model) -> (f64, f64) {
    if model.motion.is_some() {
        return (0.0, 0.0);
    }
    let ch = &model.chassis;
    (
        ((ch.k_s + ch.k_t) / ch.wheel_mass).sqrt(),
        (ch.c_s + ch.c_t) / ch.wheel_mass,
    )
}

/// Squared lever [m^2/rad^2] of damper `k` at the nominal pose and the effective inertia of its
/// joint with the other joint free [kg m^2].
pub fn damper_inertia(model: &Model, k: usize) -> (f64, f64) {
    let m = model.arm.mass_matrix(0.0);
    let inertia = [m[0] - m[1] * m[1] / m[2], m[2] - m[1] * m[1] / m[0]];
    if model.dampers[k].acts_on_joint() {
        return (1.0, inertia[k]);
    }
    (model.mounts[k].at(0.0).lever.powi(2), inertia[k])
}

/// What the controller knows about each damper, from the measured sensors.
pub fn damper_views(model: &Model, m: &Sensors, kp: f64, kd: f64) -> [DamperView; 2] {
    let arm = &model.arm;
    // end-effector deviation and its Jacobian in the hull frame, from the measured joints
    let pose = arm.pose([0.0, 0.0], 0.0, m.q);
    let nominal = arm.pose([0.0, 0.0], 0.0, [0.0, 0.0]);
    let dc = [pose.c[0] - nominal.c[0], pose.c[1] - nominal.c[1]];
    let j1 = [-pose.c[1], pose.c[0]];
    let j2 = [-(pose.c[1] - pose.b[1]), pose.c[0] - pose.b[0]];
    let dc_rate = [
        j1[0] * m.dq[0] + j2[0] * m.dq[1],
        j1[1] * m.dq[0] + j2[1] * m.dq[1],
    ];
    let f = [kp * dc[0] + kd * dc_rate[0], kp * dc[1] + kd * dc_rate[1]];
    let tau = [
        -(j1[0] * f[0] + j1[1] * f[1]),
        -(j2[0] * f[0] + j2[1] * f[1]),
    ];
    let upper = [m.pitch_rate + m.dq[0], m.pitch_rate + m.dq[0] + m.dq[1]];
    let lower = [m.pitch_rate, m.pitch_rate + m.dq[0]];
    let mut views = [DamperView::default(); 2];
    for k in 0..2 {
        let lever = if model.dampers[k].acts_on_joint() {
            1.0
        } else {
            model.mounts[k].at(m.q[k]).lever
        };
        views[k] = DamperView {
            rate: lever * m.dq[k],
            lever,
            upper: upper[k],
            lower: lower[k],
            feedback: tau[k],
        };
    }
    views
}

/// The robot's output sample of `state` from an evaluation already made at it.
pub fn sample(model: &Model, state: &State, p: &Probe) -> Sample {
    let b = &p.base;
    let a = [b.x, model.hinge_height() + b.z];
    // the evaluation's sines and cosines serve both poses and the accelerations
    let (theta_sc, q_sc) = (p.theta_sc, p.q_sc);
    let (pose, [(s1, c1), (s2, c2)]) = model.arm.pose_sin_cos(a, b.theta, p.q, theta_sc, q_sc);
    let (nominal, _) = model
        .arm
        .pose_sin_cos(a, b.theta, [0.0, 0.0], theta_sc, [(0.0, 1.0); 2]);
    let (s, c) = theta_sc;
    let to_hull = |w: [f64; 2], n: [f64; 2]| {
        let (dx, dz) = (w[0] - n[0], w[1] - n[1]);
        [c * dx + s * dz, -s * dx + c * dz]
    };
    let n = model.chassis.stations().len();
    let lay = &model.layout;
    // C'' = A'' + l1 (p1'' n1 - p1'^2 e1) + l2 (p2'' n2 - p2'^2 e2)
    let (w1, w2) = (b.dtheta + p.dq[0], b.dtheta + p.dq[0] + p.dq[1]);
    let (a1, a2) = (b.ddtheta + p.ddq[0], b.ddtheta + p.ddq[0] + p.ddq[1]);
    let (l1, l2) = (model.arm.l1, model.arm.l2);
    let acc = [
        b.ax + l1 * (-a1 * s1 - w1 * w1 * c1) + l2 * (-a2 * s2 - w2 * w2 * c2),
        b.az + l1 * (a1 * c1 - w1 * w1 * s1) + l2 * (a2 * c2 - w2 * w2 * s2),
    ];
    let mut out = Sample {
        t: state.t,
        x_a: b.x,
        z_a: b.z,
        theta: b.theta,
        q: p.q,
        b: pose.b,
        c: pose.c,
        d_b: to_hull(pose.b, nominal.b),
        d_c: to_hull(pose.c, nominal.c),
        stations: n,
        f_zi: p.contact,
        f_z: p.contact[..n].iter().sum(),
        z_hull: p.z_hull,
        pitch_rate: b.dtheta,
        dq: p.dq,
        damper_rate: p.damper_rate,
        acc_c: [c * acc[0] + s * acc[1], -s * acc[0] + c * acc[1]],
        body_acc: p.ddq[0],
        ..Sample::default()
    };
    for i in 0..lay.wheels {
        out.z_w[i] = state.y[lay.wheel + i];
    }
    for k in 0..2 {
        let r = p.damper[k].force;
        out.r[k] = r;
        out.r_axial[k] = r * p.mount[k].cos_angle;
        out.r_normal[k] = r * p.mount[k].sin_angle;
        out.i[k] = p.damper[k].current;
        out.temperature[k] = state.y[lay.damper[k] + SLOT_TEMPERATURE];
        out.energy[k] = state.y[lay.damper[k] + SLOT_ENERGY];
    }
    out
}

/// The robot's output columns (docs/model.md §12, then `E1, E2, z_hull`) for `stations`
/// road-wheel stations.
pub fn columns(stations: usize) -> Vec<Column> {
    let mut c = vec![
        Column::time(),
        Column::new(col::X_A, "m", "world x of hinge A", |s| s.x_a),
        Column::new(
            col::Z_A,
            "m",
            "displacement of hinge A from its static height",
            |s| s.z_a,
        ),
        Column::new(col::THETA, "rad", "hull pitch, > 0 nose-up", |s| s.theta),
        Column::new(
            col::Q1,
            "rad",
            "deviation of link AB from its nominal angle to the hull",
            |s| s.q[0],
        ),
        Column::new(
            col::Q2,
            "rad",
            "deviation of link BC from its nominal angle to AB",
            |s| s.q[1],
        ),
        Column::new(col::B_X, "m", "world x of the elbow B", |s| s.b[0]),
        Column::new(col::B_Z, "m", "world z of the elbow B", |s| s.b[1]),
        Column::new(col::C_X, "m", "world x of the gripper C", |s| s.c[0]),
        Column::new(col::C_Z, "m", "world z of the gripper C", |s| s.c[1]),
        Column::new(
            col::DB_X,
            "m",
            "deviation of B from its nominal place, along the hull",
            |s| s.d_b[0],
        ),
        Column::new(
            col::DB_Z,
            "m",
            "deviation of B from its nominal place, normal to the hull",
            |s| s.d_b[1],
        ),
        Column::new(
            col::DC_X,
            "m",
            "deviation of C from its nominal place, along the hull",
            |s| s.d_c[0],
        ),
        Column::new(
            col::DC_Z,
            "m",
            "deviation of C from its nominal place, normal to the hull",
            |s| s.d_c[1],
        ),
        Column::new(
            col::R1,
            "N",
            "force of damper 1, > 0 resisting extension",
            |s| s.r[0],
        ),
        Column::new(
            col::R2,
            "N",
            "force of damper 2, > 0 resisting extension",
            |s| s.r[1],
        ),
        Column::new(
            col::R1_AXIAL,
            "N",
            "damper 1's force along its lever, R1 cos phi1",
            |s| s.r_axial[0],
        ),
        Column::new(
            col::R1_NORMAL,
            "N",
            "damper 1's force across its lever, R1 sin phi1",
            |s| s.r_normal[0],
        ),
        Column::new(
            col::R2_AXIAL,
            "N",
            "damper 2's force along its lever, R2 cos phi2",
            |s| s.r_axial[1],
        ),
        Column::new(
            col::R2_NORMAL,
            "N",
            "damper 2's force across its lever, R2 sin phi2",
            |s| s.r_normal[1],
        ),
        Column::new(
            col::I1,
            "A",
            "effective coil current of damper 1 (after the field's lag)",
            |s| s.i[0],
        ),
        Column::new(col::I2, "A", "effective coil current of damper 2", |s| {
            s.i[1]
        }),
        Column::new(col::T1, "degC", "temperature of damper 1", |s| {
            s.temperature[0]
        }),
        Column::new(col::T2, "degC", "temperature of damper 2", |s| {
            s.temperature[1]
        }),
        Column::new(col::F_Z, "N", "total vertical track load", |s| s.f_z),
    ];
    c.extend((0..stations).map(Column::station));
    c.extend([
        Column::new(
            col::E1,
            "J",
            "energy absorbed by damper 1 since t = 0",
            |s| s.energy[0],
        ),
        Column::new(
            col::E2,
            "J",
            "energy absorbed by damper 2 since t = 0",
            |s| s.energy[1],
        ),
        Column::new(
            col::Z_HULL,
            "m",
            "hull heave at its centre of gravity (0 with prescribed motion)",
            |s| s.z_hull,
        ),
    ]);
    c
}

/// The robot's degrees of freedom: heave, pitch and the wheels (unless the base motion is
/// prescribed), then the joints; name, slot of the position, slot of the rate.
pub fn dofs(lay: &Layout) -> Vec<(String, usize, usize)> {
    let mut d = Vec::new();
    if lay.wheels > 0 {
        d.push(("z".to_string(), lay.hull, lay.hull_rate));
        d.push((col::THETA.to_string(), lay.hull + 1, lay.hull_rate + 1));
        for i in 0..lay.wheels {
            d.push((format!("z_w{}", i + 1), lay.wheel + i, lay.wheel_rate + i));
        }
    }
    d.push((col::Q1.to_string(), lay.arm, lay.arm + 2));
    d.push((col::Q2.to_string(), lay.arm + 1, lay.arm + 3));
    d
}

/// The road's input to the linearised robot at angular frequency `w` [rad/s]: each wheel's
/// contact `(k_t + j w c_t) / m_w`, delayed by its distance behind the front station and averaged
/// over the track pad: a road of wavenumber `k = w / v` reaches the station multiplied by
/// `sin(k l_p / 2) / (k l_p / 2)` (docs/analysis.md). The wheel's envelope, which is not linear,
/// is left out.
pub fn road_input(model: &Model, w: f64) -> Vec<(String, Complex<f64>)> {
    let ch = &model.chassis;
    let speed = ch.speed;
    let half_pad = if speed > 0.0 {
        0.5 * model.track.length * w / speed
    } else {
        0.0
    };
    let pad = if half_pad > 1e-12 {
        half_pad.lsin() / half_pad
    } else {
        1.0
    };
    let front = ch.stations().iter().cloned().fold(f64::MIN, f64::max);
    (0..model.layout.wheels)
        .map(|i| {
            let delay = if speed > 0.0 {
                (front - ch.stations()[i]) / speed
            } else {
                0.0
            };
            let gain = Complex::new(ch.k_t, w * ch.c_t) * pad / ch.wheel_mass;
            (
                format!("z_w{}", i + 1),
                gain * Complex::from_polar(1.0, -w * delay),
            )
        })
        .collect()
}
