//! The road memo (`RoadMemo`): an evaluation that reads the road under the stations back from
//! an earlier evaluation at the same instant gives the same bits as one that looks it up, one
//! from another instant is not read, and a run that carries the memo from stage to stage equals
//! fresh evaluations of its states.

mod common;

use common::preset_model;
use mrarm::sim::outputs::Sample;
use mrarm::sim::plant::RoadMemo;
use mrarm::sim::rhs::{rhs, stage_rates, Probe};
use mrarm::sim::state::{State, MAX_STATES};
use mrarm::sim::{Model, Simulation};

/// The states of a run at `times` [s].
fn states_at(m: &Model, times: &[f64]) -> Vec<State> {
    let mut sim = Simulation::new(m.clone());
    times
        .iter()
        .map(|&t| {
            sim.advance(t, &mut |_| {}).unwrap();
            sim.state
        })
        .collect()
}

/// The rates and the probe of an evaluation of `state` from the probe `p`.
fn evaluate(m: &Model, state: &State, mut p: Probe) -> ([f64; MAX_STATES], Probe) {
    let mut dy = [0.0; MAX_STATES];
    rhs(m, state.t, &state.y, state.command, &mut dy, &mut p);
    (dy, p)
}

/// The table's pad on a step and on a rough road, and the rigid wheel's envelope.
fn models() -> Vec<(&'static str, Model)> {
    vec![
        ("default", preset_model("default", &[])),
        ("rough-road", preset_model("rough-road", &[])),
        (
            "rigid wheel",
            preset_model("default", &["chassis.track_pad_length=0"]),
        ),
    ]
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
            assert_eq!(p.road, p0.road, "{name}: the memo at the same instant");
            let (dy1, p1) = evaluate(&m, st, p);
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&dy1), bits(&dy0), "{name} at {} s", st.t);
            assert_eq!(bits(&p1.contact), bits(&p0.contact), "{name} at {} s", st.t);
        }
        // the stations are on the road's relief at these instants: the memo holds something
        let busy = evaluate(&m, &states[1], Probe::default()).1;
        assert!(busy.road.at.iter().any(|&(z, _)| z != 0.0), "{name}");
    }
}

#[test]
fn a_memo_of_another_instant_is_not_read() {
    for (name, m) in models() {
        let states = states_at(&m, &[2.6, 2.8]);
        let (dy_fresh, p_fresh) = evaluate(&m, &states[1], Probe::default());
        let (_, p_before) = evaluate(&m, &states[0], Probe::default());
        assert_ne!(p_before.road, p_fresh.road, "{name}: the road moved on");
        let (dy, p) = evaluate(&m, &states[1], p_before);
        assert_eq!(dy, dy_fresh, "{name}");
        assert_eq!(p.contact, p_fresh.contact, "{name}");
        assert_eq!(p.road, p_fresh.road, "{name}");
    }
    // an empty memo matches no instant, and empty memos (so default probes) compare equal
    assert!(RoadMemo::default().x.is_infinite());
    assert_eq!(Probe::default(), Probe::default());
}

#[test]
fn a_run_with_the_memo_equals_fresh_evaluations_of_its_states() {
    for (name, m) in models() {
        let mut sim = Simulation::new(m.clone());
        let mut run = Vec::new();
        let mut states = Vec::new();
        let mut t = 2.0;
        while t < 4.0 {
            t += 0.25;
            sim.advance(t, &mut |s: &Sample| run.push(*s)).unwrap();
            states.push(sim.state);
        }
        let mut k = 0;
        for st in &states {
            while run[k].t < st.t - 1e-12 {
                k += 1;
            }
            let fresh = Sample::of(&sim.model, st);
            assert_eq!(fresh.f_zi, run[k].f_zi, "{name} at t = {}", st.t);
            assert_eq!(fresh.d_c, run[k].d_c, "{name} at t = {}", st.t);
        }
    }
}
