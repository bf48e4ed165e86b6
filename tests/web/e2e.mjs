// Browser end-to-end test of the mrarm page in Debian's chromium (playwright-core, never a
// downloaded browser), on the WebGL2 and the WebGPU flag sets.
// Usage: node tests/web/e2e.mjs URL SCREENSHOT_DIR
import { chromium } from "playwright-core";
import { PNG } from "pngjs";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";

const url = process.argv[2] ?? "http://127.0.0.1:8091/";
const shots = process.argv[3] ?? "web-shots";
fs.mkdirSync(shots, { recursive: true });
console.log(`screenshots go to ${path.resolve(shots)}`);

const common = ["--headless", "--no-sandbox", "--disable-quic", "--no-first-run", "--disable-background-networking",
  "--disable-component-update", "--disable-sync", "--window-size=1280,800"];
const modes = {
  webgl2: ["--disable-gpu", "--enable-unsafe-swiftshader"],
  webgpu: ["--enable-unsafe-webgpu", "--enable-features=Vulkan", "--use-vulkan=swiftshader", "--use-angle=swiftshader"],
};

let passed = 0, failed = 0;
function check(cond, what) {
  if (cond) { passed++; console.log(`  ok: ${what}`); } else { failed++; console.log(`  FAILED: ${what}`); }
}

async function state(page) {
  return page.evaluate(() => {
    const b = window.wasmBindings;
    if (!b || !b.mrarm_state) return null;
    const s = b.mrarm_state();
    return s ? JSON.parse(s) : null;
  });
}

async function waitFor(page, pred, timeoutMs, what) {
  const t0 = Date.now();
  for (;;) {
    const s = await state(page);
    if (s && pred(s)) return s;
    if (Date.now() - t0 > timeoutMs) throw new Error(`timed out waiting for ${what}; last state ${JSON.stringify(s)?.slice(0, 300)}`);
    await page.waitForTimeout(200);
  }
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
  const t0 = Date.now();
  await page.goto(url + query);
  const s = await waitFor(page, (s) => s.frames >= 1, 90000, "the first frame");
  return { page, firstFrameMs: Date.now() - t0, s };
}

async function dragCurrent(page, s, fraction) {
  const r = s.widgets.current; // [x, y, w, h] in CSS px; the slider's track is the left part
  const x = r[0] + 4 + fraction * (r[2] * 0.45 - 8);
  await page.mouse.click(x, r[1] + r[3] / 2);
}

for (const [mode, flags] of Object.entries(modes)) {
  console.log(`${mode}:`);
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), `mrarm-${mode}-`));
  const ctx = await chromium.launchPersistentContext(dir, { executablePath: "/usr/bin/chromium", headless: true, args: [...common, ...flags], viewport: { width: 1280, height: 800 } });
  try {
    const errors = [];
    const { page, firstFrameMs, s } = await openPage(ctx, "?terrain.height=0.05&arm.c1=9000", errors);
    console.log(`  first frame after ${firstFrameMs} ms, backend ${s.backend}`);
    check(s.wgpu === true, `the wgpu scene pipeline is installed (${s.backend})`);
    check(mode === "webgpu" ? s.backend === "BrowserWebGpu" : s.backend === "Gl", `${mode} backend in use`);
    check(Math.abs(s.params["terrain.height"] - 0.05) < 1e-12 && Math.abs(s.params["arm.c1"] - 9000) < 1e-9, "URL parameters are applied");
    const later = await waitFor(page, (x) => x.t > 1.0, 60000, "simulated time to advance");
    check(later.t > s.t, `simulated time advances (${s.t.toFixed(2)} s -> ${later.t.toFixed(2)} s)`);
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
    check(errors.length === 0, `no console errors${errors.length ? ": " + errors.join(" | ").slice(0, 500) : ""}`);
    await page.close();

    // the damper current through the UI: the slider at 0 A, then at 2 A, over the same bump
    const rms = {};
    for (const [name, fraction] of [["0 A", 0.0], ["2 A", 1.0]]) {
      const errs = [];
      const { page: p, s: s0 } = await openPage(ctx, "", errs);
      await dragCurrent(p, s0, fraction);
      const set = await waitFor(p, (x) => true, 5000, "state");
      const after = await waitFor(p, (x) => x.t > 5.0, 90000, "the drive over the bump");
      rms[name] = after.rms_dC;
      console.log(`  slider to ${name}: current ${set.params["control.current1"].toFixed(2)} A, rms |dC| ${(after.rms_dC * 1e3).toFixed(2)} mm`);
      await p.close();
    }
    check(rms["2 A"] < 0.85 * rms["0 A"], "moving the current slider changes the response");
    const frame = (await (async () => { const e = []; const { page: p } = await openPage(ctx, "", e); await p.waitForTimeout(4000); const st = await state(p); await p.close(); return st.frame_ms; })());
    console.log(`  app CPU time per frame: median ${frame[0].toFixed(2)} ms, p95 ${frame[1].toFixed(2)} ms`);
  } catch (e) {
    failed++;
    console.log(`  FAILED: ${e.message}`);
  } finally {
    await ctx.close();
  }
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
