//! Speed of the core on one thread: one right-hand-side evaluation, one RK4 step, one
//! exponential step and one linearisation for it, and whole runs of the default preset (with
//! RK4 alone as well).
//!
//! Criterion reports the time of one 8 s run; the real-time factor is 8 s divided by it. The
//! baseline in the same process is the same run without the dampers, so the ratio shows what
//! the MR models cost; the one-way run shows what the coupled 4x4 solve costs.

mod support;

use criterion::{criterion_group, criterion_main, Criterion};
use mrarm_core::plant::Probe;
use mrarm_core::run::exponential::Linearisation;
use mrarm_core::run::integrator::{rk4_step, Scratch};
use mrarm_core::state::MAX_STATES;
use mrarm_core::{run, Model};
use std::hint::black_box;
use support::{busy_state, evaluate, held_state};

fn model(overrides: &[&str]) -> Model {
    let o: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    support::default_model(&o).unwrap()
}

fn parts(c: &mut Criterion) {
    let m = model(&[]);
    let state = busy_state(&m).unwrap();
    let mut g = c.benchmark_group("default preset, parts");
    g.bench_function("right-hand side", |b| {
        let mut dy = [0.0; MAX_STATES];
        let mut p = Probe::default();
        b.iter(|| evaluate(&m, &state, &mut dy, &mut p))
    });
    g.bench_function("one RK4 step at the automatic dt", |b| {
        let mut sc = Scratch::default();
        b.iter(|| {
            let mut s = black_box(state);
            rk4_step(&m, &mut s, m.dt, &mut sc);
            black_box(s.y[0])
        })
    });
    // the held swing after the step, where the exponential step takes over
    let held = held_state(&m).unwrap();
    let lin = Linearisation::at(&m, &held, m.dt).unwrap();
    g.bench_function("one exponential step (the held arm, 6 s in)", |b| {
        let mut dy = [0.0; MAX_STATES];
        let mut p = Probe::default();
        b.iter(|| {
            let mut s = black_box(held);
            evaluate(&m, &s, &mut dy, &mut p);
            lin.step(&m, &mut s.y, &dy, &p);
            black_box(s.y[0])
        })
    });
    g.bench_function("one linearisation for the exponential step", |b| {
        b.iter(|| {
            black_box(
                Linearisation::at(&m, black_box(&held), m.dt)
                    .unwrap()
                    .size(),
            )
        })
    });
    g.finish();
}

fn runs(c: &mut Criterion) {
    let mut g = c.benchmark_group("default preset, 8 s simulated");
    g.sample_size(20);
    for (name, o) in [
        ("mr dampers (default)", vec![]),
        (
            "no dampers (baseline)",
            vec!["damper1.model=none", "damper2.model=none"],
        ),
        ("one-way coupling", vec!["sim.coupling=one-way"]),
        ("mr dampers, RK4 alone (no exponential step)", vec![]),
    ] {
        let mut m = model(&o);
        m.exponential = !name.contains("RK4 alone");
        g.bench_function(name, |b| {
            b.iter(|| black_box(run(m.clone(), false, &mut |_| {}).unwrap().summary.rms_d_c))
        });
    }
    g.finish();
}

criterion_group!(benches, parts, runs);
criterion_main!(benches);
