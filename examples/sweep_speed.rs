//! The 20 x 20 sweep of five-second runs of `cargo bench --bench sweep` (terrain.height x
//! control.current1), timed as the fastest of `REPS` (default 10) sweeps on all cores (rayon, as
//! `mrarm sweep` runs it) and on one thread, in turns: on a shared machine, where criterion's
//! means move by a third between rounds, the fastest sweep is the steadiest figure to compare
//! two builds by (`cargo run --release --example sweep_speed`).

#[path = "../benches/support/mod.rs"]
mod support;

use mrarm_core::analysis::sweep::run_point;
use mrarm_core::presets;
use mrarm_core::Scenario;
use rayon::prelude::*;
use std::time::Instant;

/// The sum of every point's `rms_dC` [m] (the same on any number of threads) and the seconds taken.
fn sweep(
    base: &Scenario,
    points: &[Vec<(String, f64)>],
    parallel: bool,
) -> Result<(f64, f64), String> {
    let one = |p: &Vec<(String, f64)>| {
        run_point(base, p, &presets::read_data)
            .map(|s| s.rms_d_c)
            .map_err(|e| e.to_string())
    };
    let t0 = Instant::now();
    let rms: Result<Vec<f64>, String> = if parallel {
        points.par_iter().map(one).collect()
    } else {
        points.iter().map(one).collect()
    };
    Ok((rms?.iter().sum(), t0.elapsed().as_secs_f64()))
}

fn main() {
    let reps: usize = std::env::var("REPS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(10)
        .max(1);
    let (base, points) = support::sweep_grid();
    let mut fastest = [f64::INFINITY; 2];
    let mut sums = [0.0; 2];
    for _ in 0..reps {
        for (k, parallel) in [true, false].into_iter().enumerate() {
            match sweep(&base, &points, parallel) {
                Ok((sum, secs)) => {
                    sums[k] = sum;
                    fastest[k] = fastest[k].min(secs);
                }
                Err(e) => {
                    eprintln!("error: {e}");
                    std::process::exit(2);
                }
            }
        }
    }
    let cores = rayon::current_num_threads();
    println!(
        "{} runs of 5 s: fastest {:.3} s on {cores} threads, {:.3} s on one, over {reps} sweeps; sum of rms_dC {:.9e} m ({:.9e} m on one)",
        points.len(),
        fastest[0],
        fastest[1],
        sums[0],
        sums[1]
    );
}
