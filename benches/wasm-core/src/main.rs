//! The native side of scripts/bench-wasm: times [`Bench::run`] like `bench.mjs` does in Node
//! and prints the same JSON line. Usage: `mrarm-bench-native SECONDS REPEATS`.

use mrarm_bench_wasm::Bench;
use std::time::Instant;

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().collect();
    let arg = |i: usize, default: f64| args.get(i).and_then(|a| a.parse().ok()).unwrap_or(default);
    let (seconds, repeats) = (arg(1, 8.0), arg(2, 30.0) as usize);
    let bench = Bench::new(seconds)?;
    // warm-up, one second as in bench.mjs (where V8 needs it to optimise the module)
    let mut checksum = bench.run()?;
    let warm = Instant::now();
    while warm.elapsed().as_secs_f64() < 1.0 {
        checksum = bench.run()?;
    }
    let mut ms = Vec::with_capacity(repeats);
    for _ in 0..repeats {
        let t0 = Instant::now();
        checksum = bench.run()?;
        ms.push(t0.elapsed().as_secs_f64() * 1e3);
    }
    ms.sort_by(f64::total_cmp);
    let median = ms[ms.len() / 2];
    println!(
        "{{\"side\":\"native\",\"seconds\":{seconds},\"repeats\":{repeats},\"median_ms\":{median:.4},\
         \"min_ms\":{:.4},\"realtime\":{:.1},\"rms_dC\":\"{checksum:e}\"}}",
        ms[0],
        seconds * 1e3 / median
    );
    Ok(())
}
