// The wasm side of scripts/bench-wasm: times Bench.run of the core compiled to wasm32 in Node,
// as src/main.rs does natively, and prints the same JSON line.
// Usage: node benches/wasm-core/bench.mjs PKG_DIR SECONDS REPEATS
import { createRequire } from "node:module";
import path from "node:path";

const [pkg, seconds = "8", repeats = "30"] = process.argv.slice(2);
const require = createRequire(import.meta.url);
const { Bench } = require(path.resolve(pkg, "mrarm_bench_wasm.js"));
const bench = new Bench(Number(seconds));
// warm-up: V8 runs a module first as its baseline compiler made it and recompiles the hot
// functions with its optimising one in the background, which takes many runs; the timed runs are
// of the optimised code, as native's are of code compiled ahead (one warm-up run left most of ten
// timed runs in the baseline tier, at a third of the speed)
let checksum = bench.run();
for (const until = performance.now() + 1000; performance.now() < until; ) checksum = bench.run();
const ms = [];
for (let i = 0; i < Number(repeats); i++) {
  const t0 = performance.now();
  checksum = bench.run();
  ms.push(performance.now() - t0);
}
ms.sort((a, b) => a - b);
const median = ms[Math.floor(ms.length / 2)];
console.log(JSON.stringify({
  side: "wasm", seconds: Number(seconds), repeats: Number(repeats), median_ms: Number(median.toFixed(4)),
  min_ms: Number(ms[0].toFixed(4)), realtime: Number((Number(seconds) * 1e3 / median).toFixed(1)),
  rms_dC: checksum.toExponential(),
}));
