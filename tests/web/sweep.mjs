// Browser test of the sweep view (called from e2e.mjs on each graphics path): the top bar opens
// it; a 5x5 sweep (terrain.height x control.current1, rms_dC) runs on Web Workers and ends in a
// heatmap (the state and the heatmap's pixels in a screenshot); its values are those of the native
// `mrarm sweep` for the same grid, and its CSV download is the very file `mrarm sweep --out`
// writes (when a native binary is at hand); clicking a cell loads that point as the setup; cancel
// stops a bigger sweep early; and 400 five-second runs are timed (issue 11's figure).
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { centre } from "./pointer.mjs";
import { PNG } from "pngjs";

function nativeBinary() {
  const candidates = [process.env.MRARM_BIN, process.env.CARGO_TARGET_DIR && path.join(process.env.CARGO_TARGET_DIR, "release", "mrarm"), "target/release/mrarm"];
  return candidates.find((p) => p && fs.existsSync(p));
}

const GRID = ["terrain.height=0.02:0.06:5", "control.current1=0:2:5"];

async function set(page, key, value) {
  await page.evaluate(([k, v]) => window.wasmBindings.mrarm_set(k, v), [key, value]);
}

// Clicks the run button and waits for the sweep to end; returns the last state.
async function runSweep(page, state, waitFor, total, timeoutMs, what) {
  const s = await waitFor(page, (x) => x.widgets["sweep.run"] && !x.sweep.running, 10000, "the run button");
  await page.mouse.click(...centre(s.widgets["sweep.run"]));
  const n = s.sweep.sweeps + 1;
  return waitFor(page, (x) => x.sweep.sweeps === n && x.sweep.total === total && !x.sweep.running && x.sweep.done === total, timeoutMs, what);
}

export async function sweepCheck({ ctx, openPage, state, waitFor, check, shots, mode }) {
  const errors = [];
  const { page, s } = await openPage(ctx, "", errors);
  try {
    check(s.sweep && s.sweep.open === false && s.widgets["sweep.open"], "the sweep view is closed at start and has its toggle in the top bar");
    await page.mouse.click(...centre(s.widgets["sweep.open"]));
    await waitFor(page, (x) => x.sweep.open && !x.layout.metrics && x.widgets["sweep.run"], 20000, "the sweep view to open");
    await set(page, "sweep.axes", GRID.join(","));
    await set(page, "sweep.metric", "rms_dC");
    await page.waitForTimeout(500);

    // a 5x5 sweep on Web Workers ends in a heatmap
    const done = await runSweep(page, state, waitFor, 25, 180000, "the 5x5 sweep");
    const sw = done.sweep;
    console.log(`  5x5 sweep: ${sw.done} runs in ${sw.elapsed_s.toFixed(2)} s on ${sw.workers} ${sw.backend} (workers started by it), rms |dC| ${(sw.min * 1e3).toFixed(2)}-${(sw.max * 1e3).toFixed(2)} mm`);
    check(sw.result_size === 25 && sw.failed === 0 && sw.min > 0 && sw.max > sw.min && sw.grid.join("x") === "5x5",
      `the 5x5 sweep has 25 values (${(sw.min * 1e3).toFixed(3)} to ${(sw.max * 1e3).toFixed(3)} mm)`);
    check(sw.workers >= 1 && sw.backend === "Web Workers", `it ran on ${sw.workers} Web Workers`);
    await page.waitForTimeout(500);
    const shot = await page.screenshot({ path: path.join(shots, `sweep-${mode}.png`) });
    const png = PNG.sync.read(shot);
    const [cx, cy, cw, ch] = done.sweep.cells;
    let colourful = 0, all = 0;
    const hues = new Set();
    for (let y = Math.ceil(cy + 2); y < cy + ch - 2; y++) {
      for (let x = Math.ceil(cx + 2); x < cx + cw - 2; x++) {
        const i = 4 * (y * png.width + x);
        const [r, g, b] = [png.data[i], png.data[i + 1], png.data[i + 2]];
        all++;
        if (Math.max(r, g, b) - Math.min(r, g, b) > 40) colourful++;
        hues.add(`${r >> 4},${g >> 4},${b >> 4}`);
      }
    }
    check(all > 10000 && colourful > 0.9 * all && hues.size >= 5,
      `the heatmap is drawn (${colourful} of ${all} pixels in its cells coloured, ${hues.size} colours)`);

    // the native `mrarm sweep` for the same grid: the same values, and the download is its CSV
    const bin = nativeBinary();
    const dl = page.waitForEvent("download", { timeout: 15000 });
    await page.mouse.click(...centre((await state(page)).widgets["sweep.export"]));
    const download = await dl;
    const csvPath = path.join(shots, `sweep-${mode}.csv`);
    await download.saveAs(csvPath);
    const pageCsv = fs.readFileSync(csvPath, "utf8");
    check(download.suggestedFilename() === "sweep.csv" && pageCsv.split("\n")[0] === "terrain.height,control.current1,rms_dC,error" && pageCsv.trim().split("\n").length === 26,
      `the CSV downloads (${download.suggestedFilename()}, ${pageCsv.trim().split("\n").length} lines)`);
    if (bin) {
      const cli = execFileSync(bin, ["sweep", "default", ...GRID.flatMap((g) => ["--param", g]), "--metric", "rms_dC"], { encoding: "utf8" });
      const rows = cli.trim().split("\n").slice(1).map((l) => l.split(","));
      let worst = 0;
      rows.forEach((r, i) => {
        const a = Number(r[2]), b = sw.values[i];
        worst = Math.max(worst, Math.abs(a - b) / Math.abs(a));
      });
      check(rows.length === 25 && worst === 0, `the page's 25 values are the native \`mrarm sweep\`'s (largest relative difference ${worst})`);
      check(pageCsv === cli, "the downloaded CSV is the file `mrarm sweep` writes, byte for byte");
    } else {
      console.log("  (no native mrarm binary found: the comparison with `mrarm sweep` is left to tests/app/sweep_view.rs)");
    }

    // clicking a cell loads its point: the highest bump (last column) at 0 A (bottom row)
    await set(page, "terrain.height", "0.04");
    await waitFor(page, (x) => Math.abs(x.params["terrain.height"] - 0.04) < 1e-12, 10000, "terrain.height = 0.04");
    await page.mouse.click(cx + cw * (4.5 / 5), cy + ch * (4.5 / 5));
    const loaded = await waitFor(page, (x) => x.sweep.loaded, 10000, "a point to load");
    check(loaded.params["terrain.height"] === 0.06 && loaded.params["control.current1"] === 0 && loaded.sweep.loaded.join(" ") === "terrain.height=0.06 control.current1=0.0" && loaded.messages.length === 0,
      `clicking a cell loads its point (${loaded.sweep.loaded.join(", ")}; the setup now has terrain.height = ${loaded.params["terrain.height"]}, control.current1 = ${loaded.params["control.current1"]})`);

    // cancel stops a bigger sweep early, and nothing arrives after it
    await set(page, "sweep.axes", "terrain.height=0.02:0.06:40,control.current1=0:2:40");
    await page.waitForTimeout(400);
    const s1 = await waitFor(page, (x) => x.widgets["sweep.run"] && !x.sweep.running, 10000, "the run button");
    await page.mouse.click(...centre(s1.widgets["sweep.run"]));
    const running = await waitFor(page, (x) => x.sweep.running && x.sweep.total === 1600 && x.sweep.done >= 4 && x.widgets["sweep.cancel"], 60000, "the big sweep to run");
    await page.mouse.click(...centre(running.widgets["sweep.cancel"]));
    const cancelled = await waitFor(page, (x) => !x.sweep.running && x.sweep.cancelled, 10000, "cancel");
    await page.waitForTimeout(1500);
    const after = await state(page);
    check(cancelled.sweep.done < 1600 && after.sweep.done === cancelled.sweep.done && !after.sweep.running,
      `cancel stops the 1600-run sweep early (${cancelled.sweep.done} ran; ${after.sweep.done} 1.5 s later)`);

    // 400 five-second runs of the default preset (issue 11: at most 2 s in the page)
    await set(page, "sim.duration", "5");
    await set(page, "sweep.axes", "terrain.height=0.02:0.06:20,control.current1=0:2:20");
    await page.waitForTimeout(500);
    const timed = [];
    for (let k = 0; k < 2; k++) {
      const t = await runSweep(page, state, waitFor, 400, 300000, "the 20x20 sweep");
      timed.push(t.sweep.elapsed_s);
      check(t.sweep.result_size === 400 && t.sweep.failed === 0, `the 20x20 sweep of 5 s runs completes (${t.sweep.result_size} values)`);
    }
    console.log(`  400 five-second runs of the default preset in the page: ${timed.map((x) => x.toFixed(2)).join(" s, ")} s on ${after.sweep.workers} Web Workers (${mode})`);
    check(errors.length === 0, `sweep: no console errors${errors.length ? ": " + errors.join(" | ").slice(0, 300) : ""}`);
  } finally {
    await page.close();
  }
}
