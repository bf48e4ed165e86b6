// Browser endurance: an hour of simulated looping at the fastest speed keeps the wasm memory
// bounded and the app's CPU time per frame flat. The page is switched to "as fast as possible"
// with its checkbox; the hour runs through the test hook `mrarm_advance` (the fast mode's steps,
// history, metrics and a restart of the run at each loop, without drawing them: at the
// software rasteriser's few frames per second the drawn frames alone would take twenty
// minutes), in chunks, with drawn fast frames between them. Memory: the wasm linear memory (it
// only grows) must stop growing after the first ten simulated minutes. Frame time: the mean CPU
// time per drawn frame late against early, with a generous factor (no absolute threshold: the
// figures are the machine's). Called from e2e.mjs: `await endurance(ctx, url, check)`.

import { state, waitFor } from "./hooks.mjs";

/** Mean CPU time per frame [ms] between two readings of the hook. */
function meanFrameMs(a, b) {
  const n = b.frames_timed - a.frames_timed;
  return n > 0 ? (b.frame_ms_total - a.frame_ms_total) / n : NaN;
}

export async function endurance(ctx, url, check) {
  const hourS = Number(process.env.MRARM_ENDURANCE_SIM_S ?? 3600);
  const chunkS = 300;
  const windowMs = 6000;
  const errors = [];
  const page = await ctx.newPage();
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  page.on("pageerror", (e) => errors.push(String(e)));
  try {
    await page.goto(url);
    const s0 = await waitFor(page, (s) => s.frames >= 2 && s.widgets && s.widgets.fast, 90000, "the first frames");
    const [x, y, , h] = s0.widgets.fast;
    await page.mouse.click(x + 8, y + h / 2);
    const on = await waitFor(page, (s) => s.fast, 10000, "the fast mode");
    check(on.fast && on.loop_drive, `endurance: the fast mode is on and the drive loops (duration ${on.params["sim.duration"]} s)`);
    const t0 = Date.now();
    // the early window: drawn fast frames
    const e0 = await state(page);
    await page.waitForTimeout(windowMs);
    const e1 = await state(page);
    const marks = [];
    while ((await state(page)).sim_total < hourS) {
      const before = await state(page);
      await page.evaluate((s) => window.wasmBindings.mrarm_advance(s), chunkS);
      const after = await waitFor(page, (s) => s.sim_total >= before.sim_total + chunkS - 1, 120000, "a chunk of simulated time");
      marks.push({ sim: after.sim_total, memory: after.memory_bytes, history: after.history_len, wall: (Date.now() - t0) / 1000 });
      await page.waitForTimeout(500); // drawn frames between the chunks
      if (after.run_state !== "running") throw new Error(`the run stopped: ${after.run_state} ${after.error}`);
    }
    // the late window
    const l0 = await state(page);
    await page.waitForTimeout(windowMs);
    const l1 = await state(page);
    const earlyMs = meanFrameMs(e0, e1);
    const lateMs = meanFrameMs(l0, l1);
    const mib = (b) => (b / 1048576).toFixed(1);
    const tenMin = marks.find((m) => m.sim >= 600) ?? marks[0];
    const memEnd = l1.memory_bytes;
    const loops = Math.floor(l1.sim_total / on.params["sim.duration"]);
    console.log(`  endurance: ${(l1.sim_total / 60).toFixed(0)} simulated minutes (about ${loops} loops of the ${on.params["sim.duration"]} s drive) ` +
      `in ${((Date.now() - t0) / 1000).toFixed(0)} s wall; wasm memory ${mib(on.memory_bytes)} MiB at the start, ${mib(tenMin.memory)} MiB after ` +
      `${(tenMin.sim / 60).toFixed(0)} min, ${mib(memEnd)} MiB at the end; CPU time per drawn frame ${earlyMs.toFixed(2)} ms early ` +
      `(${e1.frames_timed - e0.frames_timed} frames), ${lateMs.toFixed(2)} ms late (${l1.frames_timed - l0.frames_timed} frames); ` +
      `plot history at most ${Math.max(...marks.map((m) => m.history))} samples`);
    console.log(`  endurance: memory by simulated minute: ${marks.map((m) => `${(m.sim / 60).toFixed(0)}:${mib(m.memory)}`).join(" ")}`);
    check(l1.sim_total >= hourS, `endurance: ${(l1.sim_total / 60).toFixed(0)} simulated minutes of looping`);
    check(memEnd > 0 && memEnd <= tenMin.memory * 1.1 + 2 * 1048576,
      `endurance: the wasm memory stops growing (${mib(tenMin.memory)} MiB after ${(tenMin.sim / 60).toFixed(0)} min, ${mib(memEnd)} MiB after ${(l1.sim_total / 60).toFixed(0)} min)`);
    check(Number.isFinite(earlyMs) && Number.isFinite(lateMs) && lateMs < 2 * earlyMs + 1,
      `endurance: the CPU time per frame stays flat (${earlyMs.toFixed(2)} ms early, ${lateMs.toFixed(2)} ms late)`);
    check(errors.length === 0, `endurance: no console errors${errors.length ? ": " + errors.join(" | ").slice(0, 300) : ""}`);
  } finally {
    await page.close();
  }
}
