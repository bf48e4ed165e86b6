//! Simulated seconds per wall-clock second of the default preset (single thread).
//!
//! Criterion reports the time of one 8 s run; the real-time factor is 8 s divided by it. The
//! baseline in the same process is the same run without the dampers, so the ratio shows what
//! the MR models cost.

use criterion::{criterion_group, criterion_main, Criterion};
use mrarm::presets;
use mrarm::sim::{run, Model, Scenario};
use std::hint::black_box;

fn model(overrides: &[&str]) -> Model {
    let o: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let s =
        Scenario::from_toml_with_overrides(presets::find("default").unwrap().text, "default", &o)
            .unwrap();
    Model::build(&s, &presets::read_data).unwrap()
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("default preset, 8 s simulated");
    g.sample_size(20);
    for (name, o) in [
        ("mr dampers (default)", vec![]),
        (
            "no dampers (baseline)",
            vec!["damper1.model=none", "damper2.model=none"],
        ),
        ("two-way coupling", vec!["sim.coupling=two-way"]),
    ] {
        let m = model(&o);
        g.bench_function(name, |b| {
            b.iter(|| black_box(run(m.clone(), false, &mut |_| {}).unwrap().summary.rms_d_c))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
