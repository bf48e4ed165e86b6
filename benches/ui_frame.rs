//! The CPU time of one full UI frame of the app (issue 11, item 4): egui's layout of every panel
//! with 60 s of plots and the scene's paint callback, then the tessellation of what it drew, at
//! 1280x800 on the default preset, while the run goes on. The GPU's work is not included; the
//! app's overlay and the browser tests report eframe's `frame.info().cpu_usage`, which is.

use criterion::{criterion_group, criterion_main, Criterion};
use eframe::egui;
use egui_kittest::Harness;
use mrarm_app::MrArmApp;
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let overrides = vec!["sim.duration=600".to_string()];
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .build_eframe(move |cc| MrArmApp::new(cc, &overrides));
    // 65 s of run into a 60 s plot window
    h.state_mut().live.window = 60.0;
    for _ in 0..65 {
        h.state_mut().live.advance(1.0);
    }
    h.step();
    let history = h.state().live.history.len();
    assert!(history > 25_000, "{history} samples in the plots");
    let mut g = c.benchmark_group("ui frame, 1280x800, 60 s of plots");
    g.sample_size(30);
    g.bench_function("layout and tessellation", |b| {
        b.iter(|| {
            h.step();
            let out = h.output();
            let ppp = out.pixels_per_point;
            black_box(h.ctx.tessellate(out.shapes.clone(), ppp).len())
        })
    });
    g.bench_function("layout only", |b| b.iter(|| h.step()));
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
