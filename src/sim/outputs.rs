//! Output samples (MODEL.md section 12), computed from the state, never stored twice.

use crate::sim::damper::{SLOT_ENERGY, SLOT_TEMPERATURE};
use crate::sim::model::Model;
use crate::sim::rhs::{rhs, Probe};
use crate::sim::state::{State, MAX_STATES, MAX_WHEELS};

/// One row of the output time series. All SI; temperatures in degC.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sample {
    /// Time [s].
    pub t: f64,
    /// World x of hinge A [m].
    pub x_a: f64,
    /// Displacement of A from its static height [m].
    pub z_a: f64,
    /// Hull pitch [rad], > 0 nose-up.
    pub theta: f64,
    /// Joint deviations `q1, q2` [rad].
    pub q: [f64; 2],
    /// World position of B [m].
    pub b: [f64; 2],
    /// World position of C [m].
    pub c: [f64; 2],
    /// Deviation of B from its nominal position, hull frame (x along, z normal) [m].
    pub d_b: [f64; 2],
    /// Deviation of C from its nominal position, hull frame [m].
    pub d_c: [f64; 2],
    /// Damper forces `R1, R2` [N], > 0 resisting extension.
    pub r: [f64; 2],
    /// Force components along the lever `R_i cos phi_i` [N].
    pub r_axial: [f64; 2],
    /// Force components across the lever `R_i sin phi_i` [N].
    pub r_normal: [f64; 2],
    /// Effective coil currents [A].
    pub i: [f64; 2],
    /// Damper temperatures [degC].
    pub temperature: [f64; 2],
    /// Total vertical track load [N].
    pub f_z: f64,
    /// Contact load per station [N].
    pub f_zi: [f64; MAX_WHEELS],
    /// Number of stations.
    pub stations: usize,
    /// Energy absorbed by each damper since t = 0 [J].
    pub energy: [f64; 2],
    /// Hull heave [m] (0 with prescribed motion).
    pub z_hull: f64,
    /// Damper extension rates [m/s].
    pub damper_rate: [f64; 2],
    /// Hull pitch rate [rad/s].
    pub pitch_rate: f64,
    /// Joint rates [rad/s].
    pub dq: [f64; 2],
    /// Acceleration of C in the hull frame (x along, z normal) [m/s^2].
    pub acc_c: [f64; 2],
    /// Quarter car: acceleration of the sprung mass [m/s^2].
    pub body_acc: f64,
    /// Road-wheel displacements from their static heights [m] (0 with prescribed motion).
    pub z_w: [f64; MAX_WHEELS],
}

/// CSV columns of the quarter car: time, road x and height under the wheel centre, sprung and
/// unsprung displacement, sprung acceleration, damper force, current, temperature, tyre load,
/// absorbed energy.
pub const QUARTER_CAR_COLUMNS: &[&str] = &[
    "t", "x", "z_road", "z_s", "z_u", "a_s", "R", "I", "T", "F_z", "E",
];

impl Sample {
    /// Evaluates the outputs of `state` (one right-hand-side evaluation).
    pub fn of(model: &Model, state: &State) -> Sample {
        let mut dy = [0.0; MAX_STATES];
        let mut p = Probe::default();
        rhs(model, state.t, &state.y, state.command, &mut dy, &mut p);
        Sample::from_probe(model, state, &p)
    }

    /// Builds the sample from an evaluation already made at `state`.
    pub fn from_probe(model: &Model, state: &State, p: &Probe) -> Sample {
        let b = &p.base;
        let a = [b.x, model.hinge_height() + b.z];
        let pose = model.arm.pose(a, b.theta, p.q);
        let nominal = model.arm.pose(a, b.theta, [0.0, 0.0]);
        let (s, c) = b.theta.sin_cos();
        let to_hull = |w: [f64; 2], n: [f64; 2]| {
            let (dx, dz) = (w[0] - n[0], w[1] - n[1]);
            [c * dx + s * dz, -s * dx + c * dz]
        };
        let n = if model.quarter_car.is_some() {
            1
        } else {
            model.chassis.stations.len()
        };
        let lay = &model.layout;
        // C'' = A'' + l1 (p1'' n1 - p1'^2 e1) + l2 (p2'' n2 - p2'^2 e2)
        let (w1, w2) = (b.dtheta + p.dq[0], b.dtheta + p.dq[0] + p.dq[1]);
        let (a1, a2) = (b.ddtheta + p.ddq[0], b.ddtheta + p.ddq[0] + p.ddq[1]);
        let (s1, c1) = pose.p1.sin_cos();
        let (s2, c2) = pose.p2.sin_cos();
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
        if model.quarter_car.is_some() {
            out.b = [0.0; 2];
            out.c = [0.0; 2];
            out.d_b = [0.0; 2];
            out.d_c = [0.0; 2];
            out.acc_c = [0.0; 2];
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

    /// Magnitude of `dB` [m].
    pub fn d_b_abs(&self) -> f64 {
        self.d_b[0].hypot(self.d_b[1])
    }

    /// Magnitude of `dC` [m].
    pub fn d_c_abs(&self) -> f64 {
        self.d_c[0].hypot(self.d_c[1])
    }

    /// The CSV column names of a model: MODEL.md section 12 for the robot, the two-mass
    /// oscillator's own for the quarter car.
    pub fn columns_of(model: &Model) -> Vec<String> {
        if model.quarter_car.is_some() {
            return QUARTER_CAR_COLUMNS.iter().map(|s| s.to_string()).collect();
        }
        Sample::columns(model.chassis.stations.len())
    }

    /// The values in the order of [`Sample::columns_of`] (`quarter_car`: the model is the two-mass
    /// oscillator).
    pub fn values_of(&self, quarter_car: bool) -> Vec<f64> {
        if quarter_car {
            return vec![
                self.t,
                self.x_a,
                self.z_a,
                self.q[0],
                self.q[1],
                self.body_acc,
                self.r[0],
                self.i[0],
                self.temperature[0],
                self.f_z,
                self.energy[0],
            ];
        }
        self.values()
    }

    /// The CSV column names for `stations` road-wheel stations (MODEL.md section 12, then extras).
    pub fn columns(stations: usize) -> Vec<String> {
        let mut c: Vec<String> = [
            "t",
            "x_A",
            "z_A",
            "theta",
            "q1",
            "q2",
            "B_x",
            "B_z",
            "C_x",
            "C_z",
            "dB_x",
            "dB_z",
            "dC_x",
            "dC_z",
            "R1",
            "R2",
            "R1_axial",
            "R1_normal",
            "R2_axial",
            "R2_normal",
            "I1",
            "I2",
            "T1",
            "T2",
            "F_z",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        c.extend((1..=stations).map(|i| format!("F_z{i}")));
        c.extend(["E1", "E2", "z_hull"].iter().map(|s| s.to_string()));
        c
    }

    /// The values in the order of [`Sample::columns`].
    pub fn values(&self) -> Vec<f64> {
        let mut v = vec![
            self.t,
            self.x_a,
            self.z_a,
            self.theta,
            self.q[0],
            self.q[1],
            self.b[0],
            self.b[1],
            self.c[0],
            self.c[1],
            self.d_b[0],
            self.d_b[1],
            self.d_c[0],
            self.d_c[1],
            self.r[0],
            self.r[1],
            self.r_axial[0],
            self.r_normal[0],
            self.r_axial[1],
            self.r_normal[1],
            self.i[0],
            self.i[1],
            self.temperature[0],
            self.temperature[1],
            self.f_z,
        ];
        v.extend_from_slice(&self.f_zi[..self.stations]);
        v.extend_from_slice(&[self.energy[0], self.energy[1], self.z_hull]);
        v
    }
}
