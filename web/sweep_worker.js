// A Web Worker of the sweep view (crates/mrarm-app/src/views/sweep_web_workers.rs). It loads the workers' wasm module
// (mrarm_sweep.js: the core without the app, built for speed, crates/mrarm-sweep-worker/src/main.rs) and runs
// the core through the exported mrarm_sweep_worker (crates/mrarm-sweep-worker/src/lib.rs): a setup (the scenario, data files, metrics) is kept; points arrive in
// batches and wait in a queue here, so that the worker never waits for the page's busy thread;
// it runs one, answers it (its metrics or its error) and yields, so that a cancel, which empties
// the queue, is read between two points.
import init, { mrarm_sweep_worker } from "./mrarm_sweep.js";

const ready = init({ module_or_path: "./mrarm_sweep_bg.wasm" });
const queue = [];
let busy = false;
// a yield without setTimeout's 4 ms clamp
const tick = new MessageChannel();
tick.port1.onmessage = () => {
  const p = queue.shift();
  if (p === undefined) { busy = false; return; }
  postMessage(mrarm_sweep_worker(JSON.stringify({ point: p })));
  tick.port2.postMessage(0);
};

onmessage = async (e) => {
  await ready;
  const m = JSON.parse(e.data);
  if (m.cancel) {
    queue.length = 0;
  } else if (m.points) {
    queue.push(...m.points);
    if (!busy) { busy = true; tick.port2.postMessage(0); }
  } else {
    mrarm_sweep_worker(e.data);
  }
};
