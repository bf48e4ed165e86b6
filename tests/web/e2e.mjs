// Browser end-to-end test of the mrarm page in Debian's chromium (playwright-core, never a
// downloaded browser), on the WebGL2 and the WebGPU flag sets.
// Usage: node tests/web/e2e.mjs URL SCREENSHOT_DIR
import { PNG } from "pngjs";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { state, waitFor } from "./hooks.mjs";
import { frameAfter, launch, modes, recordFrames } from "./browser.mjs";
import { endurance } from "./endurance.mjs";
import { designerCheck } from "./designer.mjs";
import { sweepCheck } from "./sweep.mjs";
import { analysisCheck } from "./analysis.mjs";
import { offlineCheck, slowMachineCheck } from "./offline.mjs";
import { compareCheck } from "./compare.mjs";
import { lessonsCheck } from "./lessons.mjs";
import { workbenchCheck } from "./workbench.mjs";

const url = process.argv[2] ?? "http://127.0.0.1:8091/";
const shots = process.argv[3] ?? "web-shots";
fs.mkdirSync(shots, { recursive: true });
console.log(`screenshots go to ${path.resolve(shots)}`);

let passed = 0, failed = 0;
function check(cond, what) {
  if (cond) { passed++; console.log(`  ok: ${what}`); } else { failed++; console.log(`  FAILED: ${what}`); }
}

function pixels(buf, pred, region) {
  const png = PNG.sync.read(buf);
  const [x0, y0, x1, y1] = region ?? [0, 0, png.width, png.height];
  let n = 0;
  for (let y = Math.max(0, y0); y < Math.min(png.height, y1); y++) {
    for (let x = Math.max(0, x0); x < Math.min(png.width, x1); x++) {
      const i = 4 * (y * png.width + x);
      if (pred(png.data[i], png.data[i + 1], png.data[i + 2])) n++;
    }
  }
  return n;
}

async function openPage(ctx, query, errors) {
  const page = await ctx.newPage();
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  page.on("pageerror", (e) => errors.push(String(e)));
  // the times of the page's first animation frames (the first frame's check reads them)
  await recordFrames(page);
  const t0 = Date.now();
  await page.goto(url + query);
  const s = await waitFor(page, (s) => s.frames >= 1, 90000, "the first frame");
  return { page, firstFrameMs: Date.now() - t0, s };
}

async function dragCurrent(page, s, fraction) {
  const r = s.widgets["control.current1"]; // [x, y, w, h] in CSS px; the slider's track is the left part
  const x = r[0] + 4 + fraction * (r[2] * 0.45 - 8);
  await page.mouse.click(x, r[1] + r[3] / 2);
}

// The number field of a slider: right of its 100 px track (egui's default slider width).
function valueField(r) { return [r[0] + 100 + 8 + 16, r[1] + r[3] / 2]; }

// The layout at a window size and zoom: the scene keeps its room and shows A, B and C.
async function layoutCheck(browser, mode, name, viewport, scale) {
  const ctx = await browser.newContext({ viewport, deviceScaleFactor: scale });
  try {
    const errors = [];
    const { page } = await openPage(ctx, "", errors);
    const s = await waitFor(page, (x) => x.t > 1.0 && x.layout.hinges, 90000, `${name}: the scene`);
    const shot = await page.screenshot({ path: path.join(shots, `${name}-${mode}.png`) });
    const [x, y, w, h] = s.layout.scene;
    const inside = s.layout.hinges.every(([px, py]) => px > x && px < x + w && py > y && py < y + h);
    // in the app's own points (under Playwright's device-scale emulation the app's window is
    // not always the viewport's CSS size: both are printed)
    const [sw, sh] = s.layout.screen;
    const area = (w * h) / (sw * sh);
    const k = PNG.sync.read(shot).width / sw;
    const region = [x, y, x + w, y + h].map((v) => Math.round(v * k));
    const hull = pixels(shot, (r, g, b) => Math.abs(r - 77) < 20 && Math.abs(g - 102) < 20 && Math.abs(b - 71) < 20, region);
    const arm = pixels(shot, (r, g, b) => r > 200 && Math.abs(g - 160) < 30 && b < 70, region);
    console.log(`  ${name}: ${s.layout.ppp} px/pt, app window ${sw.toFixed(0)}x${sh.toFixed(0)} pt for a ${viewport.width}x${viewport.height} CSS px viewport, scene ${w.toFixed(0)}x${h.toFixed(0)} pt (${(area * 100).toFixed(0)} % of the window), controls ${s.layout.controls}, metrics ${s.layout.metrics}`);
    check(Math.abs(s.layout.ppp - scale) < 0.01, `${name}: the UI scale follows the zoom (${s.layout.ppp})`);
    check(area > 0.25 && inside, `${name}: the scene keeps its room and shows A, B and C`);
    check(hull > 800 && arm > 200, `${name}: the robot is drawn (hull ${hull}, arm ${arm} pixels)`);
    check(errors.length === 0, `${name}: no console errors${errors.length ? ": " + errors.join(" | ").slice(0, 300) : ""}`);
  } finally {
    await ctx.close();
  }
}

for (const mode of modes) {
  console.log(`${mode}:`);
  const browser = await launch(mode);
  const ctx = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  // each page starts from the preset: the app's remembered setup is the workbench test's
  await ctx.addInitScript(() => { try { localStorage.removeItem("mrarm_ui"); } catch (e) { /* none */ } });
  try {
    const errors = [];
    const { page, firstFrameMs, s } = await openPage(ctx, "?terrain.height=0.05&arm.c1=9000", errors);
    console.log(`  first frame seen by the test after ${firstFrameMs} ms (it asks every 200 ms), backend ${s.backend}`);
    check(s.wgpu === true, `the wgpu scene pipeline is installed (${s.backend})`);
    check(mode === "webgpu" ? s.backend === "BrowserWebGpu" : s.backend === "Gl", `${mode} backend in use`);
    check(Math.abs(s.params["terrain.height"] - 0.05) < 1e-12 && Math.abs(s.params["arm.c1"] - 9000) < 1e-9, "URL parameters are applied");
    const later = await waitFor(page, (x) => x.t > 1.0, 60000, "simulated time to advance");
    check(later.t > s.t, `simulated time advances (${s.t.toFixed(2)} s -> ${later.t.toFixed(2)} s)`);
    // the page's own clock since navigation: the app's first frame laid out, and the first
    // animation frame after it, which runs once that frame was painted
    const laid = later.first_frame_ms;
    const drawn = await frameAfter(page, laid);
    const ms = (v) => (typeof v === "number" ? v.toFixed(0) : "?");
    console.log(`  first frame by the page's clock: laid out ${ms(laid)} ms, drawn by ${ms(drawn)} ms after navigation`);
    // the test saw the frame count after the layout, but may have seen it before the painted
    // frame's animation frame ran: only the layout is bounded by when the test saw it
    check(laid > 0 && drawn > laid && laid <= firstFrameMs, `the page timed its first frame (${ms(laid)} / ${ms(drawn)} ms, seen at ${firstFrameMs} ms)`);
    await waitFor(page, (x) => x.t > 2.6, 60000, "the robot to reach the bump");
    const shot = await page.screenshot({ path: path.join(shots, `${mode}.png`) });
    const hull = pixels(shot, (r, g, b) => Math.abs(r - 77) < 20 && Math.abs(g - 102) < 20 && Math.abs(b - 71) < 20);
    const arm = pixels(shot, (r, g, b) => r > 200 && Math.abs(g - 160) < 30 && b < 70);
    const sky = pixels(shot, (r, g, b) => Math.abs(r - 150) < 6 && Math.abs(g - 180) < 6 && Math.abs(b - 205) < 6);
    // the plots fill the bottom of the middle column: their frames (very light or very dark,
    // depending on the theme) with coloured lines in them
    const plots = [330, 580, 1000, 790];
    const frameBg = pixels(shot, (r, g, b) => Math.min(r, g, b) > 244 || Math.max(r, g, b) < 30, plots);
    const lines = pixels(shot, (r, g, b) => Math.max(r, g, b) - Math.min(r, g, b) > 80, plots);
    check(hull > 1500 && arm > 300, `the robot is drawn (hull ${hull}, arm ${arm} pixels)`);
    check(sky > 20000 && frameBg > 40000 && lines > 200, `the scene and the plots are drawn (sky ${sky}, plot frames ${frameBg}, plot lines ${lines} pixels)`);
    // the panels are transparent over the frame's clear, which paints their grey (crates/mrarm-app/src/widgets/visuals.rs)
    const controls = [0, 300, 300, 790];
    const panel = pixels(shot, (r, g, b) => r === 27 && g === 27 && b === 27, controls);
    const area = (controls[2] - controls[0]) * (controls[3] - controls[1]);
    check(panel > 0.5 * area, `the controls panel shows the panels' grey (${panel} of ${area} pixels)`);
    check(errors.length === 0, `no console errors${errors.length ? ": " + errors.join(" | ").slice(0, 500) : ""}`);

    // a typed value commits on Enter, not on each keystroke
    const c1 = later.widgets["arm.c1"];
    const [fx, fy] = valueField(c1);
    await page.mouse.click(fx, fy);
    await page.waitForTimeout(500);
    await page.keyboard.press("Control+A");
    await page.keyboard.type("20000", { delay: 150 });
    await page.waitForTimeout(800);
    const typing = await state(page);
    check(Math.abs(typing.params["arm.c1"] - 9000) < 1e-9, `typing does not apply (arm.c1 = ${typing.params["arm.c1"]} while typing 20000)`);
    await page.keyboard.press("Enter");
    const entered = await waitFor(page, (x) => Math.abs(x.params["arm.c1"] - 20000) < 1e-9, 10000, "arm.c1 = 20000 after Enter");
    // the metrics restart with a note naming the key; unless the 8 s drive ended or looped in
    // the meantime, which starts them afresh without one
    const looped = entered.t < typing.t;
    const noted = entered.metrics_note && entered.metrics_note.includes("arm.c1");
    check(noted || looped, `Enter applies it and the metrics restart: ${entered.metrics_note ?? (looped ? `the drive looped (t ${typing.t.toFixed(2)} -> ${entered.t.toFixed(2)} s) and started afresh` : "no note")}`);
    // a value outside the valid range: the range error in the page's words, the run goes on
    await page.mouse.click(fx, fy);
    await page.waitForTimeout(500);
    await page.keyboard.press("Control+A");
    await page.keyboard.type("0");
    await page.keyboard.press("Enter");
    const refused = await waitFor(page, (x) => x.error, 10000, "the range error");
    check(refused.error.includes("c1 [N m/rad] = 0 N m/rad is not allowed") && refused.run_state === "running" && refused.params["arm.c1"] === 20000,
      `the range error is shown and the run goes on: "${refused.error}"`);
    await page.close();

    // partial URL application: the bad key is reported and skipped, the good one applies
    {
      const e = [];
      const { page: p } = await openPage(ctx, "?terrain.height=0.04&nonsense=1", e);
      const st = await waitFor(p, (x) => x.frames > 2, 10000, "frames");
      check(Math.abs(st.params["terrain.height"] - 0.04) < 1e-12 && st.messages.some((m) => m.includes("`nonsense` is not a setting")),
        `a bad URL key is reported and skipped, the good one applies (${JSON.stringify(st.messages)})`);
      await p.close();
    }
    // ?control.current1=2: the page shows both currents that run
    {
      const e = [];
      const { page: p } = await openPage(ctx, "?control.current1=2", e);
      const st = await waitFor(p, (x) => x.frames > 2, 10000, "frames");
      check(st.running_current[0] === 2 && st.running_current[1] === 1 && st.one_current === false && st.widgets["control.current2"],
        `with control.current1=2 both currents are shown (${st.running_current}, one current for both: ${st.one_current})`);
      await p.close();
    }

    // the damper current through the UI: the slider at 0 A, then at 2 A, over the same bump
    const rms = {};
    for (const [name, fraction, amps] of [["0 A", 0.0, 0.0], ["2 A", 1.0, 2.0]]) {
      const errs = [];
      const { page: p, s: s0 } = await openPage(ctx, "", errs);
      await dragCurrent(p, s0, fraction);
      const set = await waitFor(p, (x) => true, 5000, "state");
      const after = await waitFor(p, (x) => x.t > 5.0, 90000, "the drive over the bump");
      rms[name] = after.rms_dC;
      console.log(`  slider to ${name}: current ${set.params["control.current1"].toFixed(2)} A, rms |dC| ${(after.rms_dC * 1e3).toFixed(2)} mm`);
      check(Math.abs(set.params["control.current1"] - amps) < 0.02 && Math.abs(after.running_current[0] - amps) < 0.02,
        `the slider dragged to ${name} sets and runs damper 1 at ${set.params["control.current1"]} A`);
      await p.close();
    }
    check(rms["2 A"] < 0.85 * rms["0 A"], "moving the current slider changes the response");
    const frame = (await (async () => { const e = []; const { page: p } = await openPage(ctx, "", e); await p.waitForTimeout(4000); const st = await state(p); await p.close(); return st.frame_ms; })());
    console.log(`  app CPU time per frame: median ${frame[0].toFixed(2)} ms, p95 ${frame[1].toFixed(2)} ms`);
    if (mode === "webgl2") await endurance(ctx, url, check);
    await designerCheck({ ctx, openPage, state, waitFor, check, shots, mode });
    await compareCheck({ ctx, openPage, state, waitFor, check, shots, mode });
    await lessonsCheck({ ctx, openPage, state, waitFor, check, shots, mode });
    await sweepCheck({ ctx, openPage, state, waitFor, check, shots, mode });
    await workbenchCheck({ browser, url, check, shots, mode });
    await analysisCheck({ ctx, openPage, state, waitFor, check, shots, mode });
    await ctx.close();

    await offlineCheck({ browser, url, state, waitFor, check });
    await slowMachineCheck({ browser, url, state, waitFor, check });
    await layoutCheck(browser, mode, "1024x700", { width: 1024, height: 700 }, 1);
    // 150 % browser zoom of a 1280x800 window: 853x533 CSS pixels at 1.5 device pixels each
    await layoutCheck(browser, mode, "zoom150", { width: 853, height: 533 }, 1.5);
  } catch (e) {
    failed++;
    console.log(`  FAILED: ${e.message}`);
  } finally {
    await browser.close();
  }
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
