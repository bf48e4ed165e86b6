//! The default preset's speed as the fastest of many repetitions: one right-hand side 2.6 s in
//! (on the step) and whole 8 s runs, each run as it runs by default and, in turns, with the
//! robot's rest integrated (`Model::hold_rest` off), with RK4 alone (`Model::exponential`
//! off) and without the long steps where both sliders slip (`Model::long_steps` off). On a
//! shared machine, where criterion's means move
//! by a third between rounds, the fastest repetition is the steadiest figure to compare two
//! builds by; run them in turns. `REPS` (default 150) sets the number of runs; overrides of the
//! default preset may follow as arguments (`cargo run --release --example speed --
//! control.law=skyhook`). Under `valgrind --tool=callgrind` with `REPS=10` it also counts
//! instructions.

#[path = "../benches/support/mod.rs"]
mod support;

use mrarm_core::plant::Probe;
use mrarm_core::run;
use mrarm_core::state::MAX_STATES;
use std::time::Instant;
use support::{busy_state, default_model, evaluate};

/// The fastest and the median of `v`.
fn fastest_and_median(mut v: Vec<f64>) -> (f64, f64) {
    v.sort_by(f64::total_cmp);
    (v[0], v[v.len() / 2])
}

fn main() {
    if let Err(e) = measure() {
        eprintln!("error: {e}");
        std::process::exit(2);
    }
}

fn measure() -> Result<(), String> {
    let overrides: Vec<String> = std::env::args().skip(1).collect();
    let reps: usize = std::env::var("REPS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(150)
        .max(1);
    let m = default_model(&overrides)?;
    let state = busy_state(&m)?;
    let (mut dy, mut p) = ([0.0; MAX_STATES], Probe::default());
    let evaluations = 5000;
    let per_evaluation: Vec<f64> = (0..2 * reps)
        .map(|_| {
            let t0 = Instant::now();
            for _ in 0..evaluations {
                evaluate(&m, &state, &mut dy, &mut p);
            }
            t0.elapsed().as_secs_f64() / evaluations as f64
        })
        .collect();
    // in turns as it runs, with the rest integrated, with RK4 alone (no exponential step) and
    // without long steps, so that the machine's noise meets all four alike
    let variants = [
        (true, true, true),
        (false, true, true),
        (true, false, true),
        (true, true, false),
    ];
    let mut rms = [0.0; 4];
    let mut per_run = [(); 4].map(|_| Vec::with_capacity(reps));
    for _ in 0..reps {
        for (k, &(hold, exponential, long)) in variants.iter().enumerate() {
            let mut copy = m.clone();
            copy.hold_rest = hold;
            copy.exponential = exponential;
            copy.long_steps = long;
            let t0 = Instant::now();
            rms[k] = run(copy, false, &mut |_| {})
                .map_err(|e| e.to_string())?
                .summary
                .rms_d_c;
            per_run[k].push(t0.elapsed().as_secs_f64());
        }
    }
    let (rhs_min, rhs_median) = fastest_and_median(per_evaluation);
    let duration = m.scenario.sim.duration;
    println!(
        "right-hand side: fastest {:.1} ns, median {:.1} ns",
        rhs_min * 1e9,
        rhs_median * 1e9
    );
    let [held, integrated, rk4, short] = per_run;
    for (label, times, rms) in [
        ("", held, rms[0]),
        (", the rest integrated", integrated, rms[1]),
        (", RK4 alone (no exponential step)", rk4, rms[2]),
        (", without long steps", short, rms[3]),
    ] {
        let (run_min, run_median) = fastest_and_median(times);
        println!(
            "{duration} s run{label}: fastest {:.3} ms ({:.0}x real time), median {:.3} ms, over {reps} runs; rms_dC {rms:.9e} m",
            run_min * 1e3,
            duration / run_min,
            run_median * 1e3
        );
    }
    Ok(())
}
