//! The default preset's speed as the fastest of many repetitions: one right-hand side 2.6 s in
//! (on the step) and whole 8 s runs. On a shared machine, where criterion's means move by a third
//! between rounds, the fastest repetition is the steadiest figure to compare two builds by; run
//! them in turns. `REPS` (default 150) sets the number of runs; overrides of the default preset
//! may follow as arguments (`cargo run --release --example speed -- control.law=skyhook`).
//! Under `valgrind --tool=callgrind` with `REPS=10` it also counts instructions.

use mrarm::presets;
use mrarm::sim::rhs::{rhs, Probe};
use mrarm::sim::state::MAX_STATES;
use mrarm::sim::{run, Model, Scenario, Simulation};
use std::hint::black_box;
use std::time::Instant;

fn model(overrides: &[String]) -> Result<Model, String> {
    let text = presets::find("default").ok_or("no default preset")?.text;
    let s = Scenario::from_toml_with_overrides(text, "default", overrides)
        .map_err(|e| e.to_string())?;
    Model::build(&s, &presets::read_data).map_err(|e| e.to_string())
}

/// The fastest and the median of `v`.
fn fastest_and_median(mut v: Vec<f64>) -> (f64, f64) {
    v.sort_by(f64::total_cmp);
    (v[0], v[v.len() / 2])
}

fn main() {
    let overrides: Vec<String> = std::env::args().skip(1).collect();
    let reps: usize = std::env::var("REPS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(150)
        .max(1);
    let m = match model(&overrides) {
        Ok(m) => m,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(2);
        }
    };
    let mut sim = Simulation::new(m.clone());
    sim.advance(2.6, &mut |_| {})
        .unwrap_or_else(|e| panic!("{e}"));
    let state = sim.state;
    let (mut dy, mut p) = ([0.0; MAX_STATES], Probe::default());
    let evaluations = 5000;
    let per_evaluation: Vec<f64> = (0..2 * reps)
        .map(|_| {
            let t0 = Instant::now();
            for _ in 0..evaluations {
                rhs(
                    &m,
                    black_box(state.t),
                    black_box(&state.y),
                    state.command,
                    &mut dy,
                    &mut p,
                );
                black_box(dy[0]);
            }
            t0.elapsed().as_secs_f64() / evaluations as f64
        })
        .collect();
    let mut rms = 0.0;
    let per_run: Vec<f64> = (0..reps)
        .map(|_| {
            let copy = m.clone();
            let t0 = Instant::now();
            rms = run(copy, false, &mut |_| {})
                .unwrap_or_else(|e| panic!("{e}"))
                .summary
                .rms_d_c;
            t0.elapsed().as_secs_f64()
        })
        .collect();
    let (rhs_min, rhs_median) = fastest_and_median(per_evaluation);
    let (run_min, run_median) = fastest_and_median(per_run);
    let duration = m.scenario.sim.duration;
    println!(
        "right-hand side: fastest {:.1} ns, median {:.1} ns",
        rhs_min * 1e9,
        rhs_median * 1e9
    );
    println!(
        "{duration} s run: fastest {:.3} ms ({:.0}x real time), median {:.3} ms, over {reps} runs; rms_dC {rms:.9e} m",
        run_min * 1e3,
        duration / run_min,
        run_median * 1e3
    );
}
