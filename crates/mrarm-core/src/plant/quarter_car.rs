//! The two-mass oscillator as a plant (paper Fig. 3, docs/model.md §8): its state layout
//! (`z_s, z_u, z_s', z_u'`, then the damper), right-hand side, what its controller senses, its
//! output columns and its fastest rates. The constants live in [`crate::parts::oscillator`].

use super::Probe;
use crate::column_names as col;
use crate::damper::{DAMPER_SLOTS, SLOT_ENERGY, SLOT_TEMPERATURE};
use crate::parts::control::Sensors;
use crate::parts::oscillator::QuarterCarModel;
use crate::plant::model::Model;
use crate::plant::{Column, Sample};
use crate::state::{State, MAX_STATES};
use mrarm_control::laws::DamperView;

/// Right-hand side of the two-mass oscillator.
pub fn rhs(
    model: &Model,
    qc: &QuarterCarModel,
    t: f64,
    y: &[f64; MAX_STATES],
    cmd: [f64; 2],
    dy: &mut [f64; MAX_STATES],
    p: &mut Probe,
) {
    let lay = &model.layout;
    let o = lay.arm;
    let (zs, zu, dzs, dzu) = (y[o], y[o + 1], y[o + 2], y[o + 3]);
    let speed = qc.speed;
    let x = speed * t;
    let (zr, slope) = model.track.at(&model.road, x);
    let tyre = (qc.static_load + qc.k_t * (zr - zu)).max(0.0);
    let d = lay.damper[0];
    let (s, ds) = (&y[d..d + DAMPER_SLOTS], &mut dy[d..d + DAMPER_SLOTS]);
    let damper = &model.dampers[0];
    let out = damper.eval_in(
        &model.damper_geometry[0],
        zs - zu,
        dzs - dzu,
        cmd[0],
        s,
        ds,
        p.damper[0].memo,
    );
    let r = out.force - damper.rest_force();
    let spring = qc.k * (zs - zu);
    let ddzs = (-spring - r) / qc.m_s;
    let ddzu = (spring + r + tyre - qc.static_load) / qc.m_u;
    dy[o] = dzs;
    dy[o + 1] = dzu;
    dy[o + 2] = ddzs;
    dy[o + 3] = ddzu;
    let d2 = lay.damper[1];
    dy[d2..d2 + DAMPER_SLOTS].fill(0.0);
    p.q = [zs, zu];
    p.dq = [dzs, dzu];
    p.ddq = [ddzs, ddzu];
    p.contact[0] = tyre;
    p.damper[0] = out;
    p.damper[1] = Default::default();
    p.damper_rate = [dzs - dzu, 0.0];
    p.x_hull = x;
    p.z_hull = zs;
    p.base = crate::parts::motion::BaseMotion {
        x,
        z: zr,
        vz: slope * speed,
        vx: speed,
        ..Default::default()
    };
}

/// The evaluation `p` of a state held at rest on level road, moved to time `t` [s]: the wheel's
/// world x, as [`rhs`] writes it.
pub fn probe_moved_to(qc: &QuarterCarModel, t: f64, p: &mut Probe) {
    let x = qc.speed * t;
    p.x_hull = x;
    p.base.x = x;
}

/// Fastest oscillation [rad/s] of the wheel hop `sqrt((k + k_t) / m_u)`; no decay of its own.
pub fn fastest_rates(qc: &QuarterCarModel) -> (f64, f64) {
    (((qc.k + qc.k_t) / qc.m_u).sqrt(), 0.0)
}

/// A straight damper between the two masses: lever 1, the reduced mass [kg].
pub fn damper_inertia(qc: &QuarterCarModel) -> (f64, f64) {
    (1.0, qc.m_s * qc.m_u / (qc.m_s + qc.m_u))
}

/// What the controller knows of the suspension damper: `q` holds `z_s, z_u` [m], `dq` their
/// rates; skyhook damps the sprung mass, groundhook the unsprung one, and the feedback law
/// acts on the sprung mass's displacement.
pub fn damper_views(m: &Sensors, kp: f64, kd: f64) -> [DamperView; 2] {
    let view = DamperView {
        rate: m.dq[0] - m.dq[1],
        lever: 1.0,
        upper: m.dq[0],
        lower: m.dq[1],
        feedback: -(kp * m.q[0] + kd * m.dq[0]),
    };
    [view, DamperView::default()]
}

/// The output sample: `q` holds `z_s, z_u`, `body_acc` the sprung acceleration, `x_a, z_a` the
/// wheel centre's road position and height; the arm's outputs stay zero.
pub fn sample(model: &Model, state: &State, p: &Probe) -> Sample {
    let lay = &model.layout;
    let mut out = Sample {
        t: state.t,
        x_a: p.base.x,
        z_a: p.base.z,
        q: p.q,
        dq: p.dq,
        stations: 1,
        f_zi: p.contact,
        f_z: p.contact[0],
        z_hull: p.z_hull,
        damper_rate: p.damper_rate,
        body_acc: p.ddq[0],
        ..Sample::default()
    };
    let r = p.damper[0].force;
    out.r[0] = r;
    out.i[0] = p.damper[0].current;
    for k in 0..2 {
        out.temperature[k] = state.y[lay.damper[k] + SLOT_TEMPERATURE];
        out.energy[k] = state.y[lay.damper[k] + SLOT_ENERGY];
    }
    out
}

/// The oscillator's output columns: time, road x and height under the wheel centre, sprung and
/// unsprung displacement, sprung acceleration, damper force, current, temperature, tyre load,
/// absorbed energy.
pub fn columns() -> Vec<Column> {
    vec![
        Column::time(),
        Column::new(col::X, "m", "world x of the wheel", |s| s.x_a),
        Column::new(
            col::Z_ROAD,
            "m",
            "road height under the wheel (its envelope)",
            |s| s.z_a,
        ),
        Column::new(
            col::Z_S,
            "m",
            "sprung mass's displacement from static equilibrium",
            |s| s.q[0],
        ),
        Column::new(
            col::Z_U,
            "m",
            "unsprung mass's displacement from static equilibrium",
            |s| s.q[1],
        ),
        Column::new(col::A_S, "m/s^2", "acceleration of the sprung mass", |s| {
            s.body_acc
        }),
        Column::new(
            col::R,
            "N",
            "suspension damper force, > 0 resisting extension",
            |s| s.r[0],
        ),
        Column::new(col::I, "A", "effective coil current of the damper", |s| {
            s.i[0]
        }),
        Column::new(col::T_DAMPER, "degC", "temperature of the damper", |s| {
            s.temperature[0]
        }),
        Column::new(col::F_Z, "N", "tyre/track contact load", |s| s.f_z),
        Column::new(
            col::E,
            "J",
            "energy absorbed by the damper since t = 0",
            |s| s.energy[0],
        ),
    ]
}
