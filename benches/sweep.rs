//! A 20 x 20 sweep of five-second runs of the default preset (terrain.height x control.current1),
//! in parallel on all cores, as `mrarm sweep` runs it, and on the desktop sweep view's threads
//! (`std::thread` workers and a channel, `crates/mrarm-app/src/views/sweep_threads.rs`). The baseline in the same
//! process is the same grid on one thread.

mod support;

use criterion::{criterion_group, criterion_main, Criterion};
use mrarm_core::analysis::sweep::run_point;
use mrarm_core::presets;
use rayon::prelude::*;

fn bench(c: &mut Criterion) {
    let (base, points) = support::sweep_grid();
    let mut g = c.benchmark_group("sweep 20x20 of 5 s runs");
    g.sample_size(10);
    g.bench_function("parallel (all cores)", |b| {
        b.iter(|| {
            points
                .par_iter()
                .map(|p| run_point(&base, p, &presets::read_data).unwrap().rms_d_c)
                .sum::<f64>()
        })
    });
    #[cfg(feature = "app")]
    g.bench_function("app view's threads", |b| {
        use mrarm_app::views::sweep::JobSpec;
        use mrarm_app::views::sweep_threads::SweepJob;
        let overrides: Vec<Vec<String>> = points
            .iter()
            .map(|p| mrarm_core::analysis::sweep::point_overrides(p))
            .collect();
        b.iter(|| {
            let mut job = SweepJob::start(JobSpec {
                base: base.clone(),
                data: vec![],
                points: overrides.clone(),
                metrics: vec!["rms_dC".into()],
            });
            let mut got = 0;
            while got < overrides.len() {
                got += job.poll().len();
                std::thread::sleep(std::time::Duration::from_micros(200));
            }
            got
        })
    });
    g.bench_function("one thread (baseline)", |b| {
        b.iter(|| {
            points
                .iter()
                .map(|p| run_point(&base, p, &presets::read_data).unwrap().rms_d_c)
                .sum::<f64>()
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
