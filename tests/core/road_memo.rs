//! The road memo (`RoadMemo`): an evaluation that reads the road under the stations back from
//! an earlier evaluation at the same instant gives the same bits as one that looks it up, one
//! from another instant is not read, and RK4's steps that carry the memo from stage to stage
//! equal steps whose every stage looks the road up.

use crate::support as common;

use common::{preset_model, stops};
use mrarm_core::damper::DAMPER_SLOTS;
use mrarm_core::plant::RoadMemo;
use mrarm_core::plant::{rhs, stage_rates, Probe};
use mrarm_core::run::integrator::{rk4_finish_with, rk4_step, Scratch};
use mrarm_core::state::{State, MAX_STATES};
use mrarm_core::Model;

/// The states of a run at `times` [s].
fn states_at(m: &Model, times: &[f64]) -> Vec<State> {
    stops(m, times).into_iter().map(|s| s.state).collect()
}

/// The rates and the probe of an evaluation of `state` from the probe `p`.
fn evaluate(m: &Model, state: &State, mut p: Probe) -> ([f64; MAX_STATES], Probe) {
    let mut dy = [0.0; MAX_STATES];
    rhs(m, state.t, &state.y, state.command, &mut dy, &mut p);
    (dy, p)
}

/// The table's pad on a step and on a rough road, and the rigid wheel's envelope on both.
fn models() -> Vec<(&'static str, Model)> {
    let rigid = ["chassis.track_pad_length=0"];
    vec![
        ("default", preset_model("default", &[])),
        ("rough-road", preset_model("rough-road", &[])),
        ("rigid wheel", preset_model("default", &rigid)),
        (
            "rigid wheel, rough road",
            preset_model("rough-road", &rigid),
        ),
    ]
}

/// The bits of `v`.
fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn the_road_read_back_at_the_same_instant_is_the_road_looked_up() {
    for (name, m) in models() {
        let states = states_at(&m, &[2.55, 2.6, 2.9, 3.4]);
        for st in &states {
            let (dy0, p0) = evaluate(&m, st, Probe::default());
            assert_eq!(p0.road.x, m.chassis.speed * st.t, "{name}");
            // another state at the same instant (a later stage of a step) leaves the memo
            let mut other = *st;
            for v in other.y.iter_mut() {
                *v *= 1.0 + 1e-6;
            }
            let mut p = p0;
            let mut dy = [0.0; MAX_STATES];
            stage_rates(&m, st.t, &other.y, st.command, &mut dy, &mut p);
            let (dy_other, _) = evaluate(&m, &other, Probe::default());
            assert_eq!(
                bits(&dy),
                bits(&dy_other),
                "{name}: a later stage at {} s",
                st.t
            );
            let (dy1, p1) = evaluate(&m, st, p);
            assert_eq!(bits(&dy1), bits(&dy0), "{name} at {} s", st.t);
            assert_eq!(bits(&p1.contact), bits(&p0.contact), "{name} at {} s", st.t);
        }
        // the stations are on the road's relief at these instants: the memo holds something
        let busy = evaluate(&m, &states[1], Probe::default()).1;
        assert!(busy.road.height.iter().any(|&z| z != 0.0), "{name}");
    }
}

#[test]
fn a_memo_of_another_instant_is_not_read() {
    for (name, m) in models() {
        let states = states_at(&m, &[2.6, 2.8]);
        let (dy_fresh, p_fresh) = evaluate(&m, &states[1], Probe::default());
        let (_, p_before) = evaluate(&m, &states[0], Probe::default());
        assert_ne!(
            (p_before.road.height, p_before.road.slope),
            (p_fresh.road.height, p_fresh.road.slope),
            "{name}: the road moved on"
        );
        let (dy, p) = evaluate(&m, &states[1], p_before);
        assert_eq!(dy, dy_fresh, "{name}");
        assert_eq!(p.contact, p_fresh.contact, "{name}");
        assert_eq!(p.road, p_fresh.road, "{name}");
    }
    // an empty memo matches no instant, and empty memos (so default probes) compare equal
    assert!(RoadMemo::default().x.is_infinite());
    assert_eq!(Probe::default(), Probe::default());
}

/// An RK4 step of `state` by `h` [s] whose every stage looks the road up (an empty memo each
/// time), with the plastic correctors of `rk4_finish`.
fn step_looking_up(m: &Model, state: &mut State, h: f64) {
    let n = m.layout.len;
    let mut k = [[0.0; MAX_STATES]; 4];
    let mut tmp = [0.0; MAX_STATES];
    let mut p = Probe::default();
    rhs(m, state.t, &state.y, state.command, &mut k[0], &mut p);
    let cmd = state.command;
    rk4_finish_with(
        &mut state.y,
        n,
        state.t,
        h,
        &mut k,
        &mut tmp,
        &mut |t, y, dy| {
            p.road = RoadMemo::default();
            stage_rates(m, t, y, cmd, dy, &mut p)
        },
    );
    for d in 0..2 {
        let o = m.layout.damper[d];
        m.dampers[d].project(&p.damper[d], &mut state.y[o..o + DAMPER_SLOTS]);
    }
    state.t += h;
}

#[test]
fn steps_with_the_memo_equal_steps_that_look_the_road_up_at_every_stage() {
    for (name, m) in models() {
        for start in states_at(&m, &[2.5, 2.7, 3.0, 3.5]) {
            // ten steps, so that each step's first stage reads the last stage's road back
            let (mut with, mut without) = (start, start);
            let mut sc = Scratch::default();
            for _ in 0..10 {
                rk4_step(&m, &mut with, m.dt, &mut sc);
                step_looking_up(&m, &mut without, m.dt);
            }
            assert_eq!(with.t, without.t);
            assert_eq!(bits(&with.y), bits(&without.y), "{name} from {} s", start.t);
            assert_ne!(bits(&with.y), bits(&start.y), "{name}: the robot moves");
        }
    }
}

#[test]
fn a_run_with_the_memo_equals_fresh_evaluations_of_its_states() {
    let times: Vec<f64> = (1..=8).map(|k| 2.0 + 0.25 * k as f64).collect();
    for (name, m) in models() {
        for s in stops(&m, &times) {
            let t = s.state.t;
            assert_eq!(s.fresh.f_zi, s.recorded.f_zi, "{name} at t = {t}");
            assert_eq!(s.fresh.d_c, s.recorded.d_c, "{name} at t = {t}");
        }
    }
}
