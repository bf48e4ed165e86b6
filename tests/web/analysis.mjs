// Browser test of the analysis views (called from e2e.mjs on each graphics path): the top bar
// opens the modes view, the FRF view and the damper lab; each draws (a result in the state hook,
// its traces in a screenshot) and shows the core's numbers (those `mrarm modes`, `mrarm frf` and
// `mrarm damper` print, when a native binary is at hand to ask); a parameter set through
// `mrarm_set` recomputes it; stepped sines run with progress while the page keeps drawing.
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { centre } from "./pointer.mjs";
import { PNG } from "pngjs";

function nativeBinary() {
  const candidates = [process.env.MRARM_BIN, process.env.CARGO_TARGET_DIR && path.join(process.env.CARGO_TARGET_DIR, "release", "mrarm"), "target/release/mrarm"];
  return candidates.find((p) => p && fs.existsSync(p));
}


// Pixels of a colour (within 25 per channel) inside a region given in the app's points.
function count(buf, [cr, cg, cb], region, k) {
  const png = PNG.sync.read(buf);
  const [x0, y0, x1, y1] = region.map((v) => Math.round(v * k));
  let n = 0;
  for (let y = Math.max(0, y0); y < Math.min(png.height, y1); y++) {
    for (let x = Math.max(0, x0); x < Math.min(png.width, x1); x++) {
      const i = 4 * (y * png.width + x);
      if (Math.abs(png.data[i] - cr) < 25 && Math.abs(png.data[i + 1] - cg) < 25 && Math.abs(png.data[i + 2] - cb) < 25) n++;
    }
  }
  return n;
}

// a click as a user makes it, slow enough for software-rendered frames (about 5 a second): the
// pointer rests on the widget for a couple of frames, presses and releases
async function click(page, rect) {
  const [x, y] = centre(rect);
  await page.mouse.move(x, y, { steps: 4 });
  await page.waitForTimeout(450);
  await page.mouse.down();
  await page.waitForTimeout(250);
  await page.mouse.up();
}

async function set(page, key, value) {
  await page.evaluate(([k, v]) => window.wasmBindings.mrarm_set(k, v), [key, value]);
}

export async function analysisCheck({ ctx, openPage, state, waitFor, check, shots, mode }) {
  const errors = [];
  const { page, s } = await openPage(ctx, "", errors);
  const bin = nativeBinary();
  try {
    check(s.analysis && s.analysis.open === null && s.widgets["analysis.modes"] && s.widgets["analysis.FRF"] && s.widgets["analysis.damper lab"],
      "the analysis views are closed at start and have their toggles in the top bar");

    // modes
    await click(page, s.widgets["analysis.modes"]);
    const m = await waitFor(page, (x) => x.analysis.open === "modes" && x.analysis.modes.count > 0 && !x.layout.metrics, 20000, "the modes view");
    await page.waitForTimeout(700);
    const m1 = await state(page);
    const modes = m1.analysis.modes;
    console.log(`  modes: ${modes.count} modes, first ${modes.first_hz.toFixed(3)} Hz (zeta ${modes.modes[0][1].toFixed(4)})`);
    if (bin) {
      const cli = JSON.parse(execFileSync(bin, ["modes", "default", "--json"], { encoding: "utf8" })).modes;
      check(cli.length === modes.count && cli.every((c, i) => Math.abs(c.frequency_hz - modes.modes[i][0]) < 1e-9 * c.frequency_hz && Math.abs(c.damping_ratio - modes.modes[i][1]) < 1e-9),
        `the page's modes are those \`mrarm modes default\` prints (${cli.map((c) => c.frequency_hz.toFixed(3)).join(", ")} Hz)`);
    } else {
      check(modes.first_hz > 1.5 && modes.first_hz < 3.0, `the first mode of the default robot is near 2.2 Hz (${modes.first_hz})`);
    }
    const shot = await page.screenshot({ path: path.join(shots, `modes-${mode}.png`) });
    const k = PNG.sync.read(shot).width / m1.layout.screen[0];
    const [sx, sy, sw, sh] = m1.layout.scene;
    const hull = count(shot, [77, 102, 71], [sx, sy, sx + sw, sy + sh], k);
    const arm = count(shot, [237, 161, 34], [sx, sy, sx + sw, sy + sh], k);
    check(hull > 800 && arm > 150, `the modes view draws the robot in the scene (hull ${hull}, arm ${arm} pixels)`);
    // the mode moves the arm: C on screen differs over a part of the animation's period
    let moved = 0;
    for (let i = 0; i < 6; i++) {
      await page.waitForTimeout(150);
      const x = await state(page);
      const [c0, c1] = [m1.layout.hinges[2], x.layout.hinges[2]];
      moved = Math.max(moved, Math.hypot(c1[0] - c0[0], c1[1] - c0[1]));
    }
    check(moved > 3, `the chosen mode shape is animated (C moves ${moved.toFixed(1)} points)`);
    await set(page, "arm.c1", "8000");
    const m2 = await waitFor(page, (x) => x.analysis.modes.computations > modes.computations && x.params["arm.c1"] === 8000, 10000, "the modes for c1 = 8000");
    check(m2.analysis.modes.first_hz > modes.first_hz * 1.02, `a stiffer shoulder (mrarm_set arm.c1 8000) recomputes the modes: first ${modes.first_hz.toFixed(3)} -> ${m2.analysis.modes.first_hz.toFixed(3)} Hz`);

    // FRF
    await click(page, m2.widgets["analysis.FRF"]);
    const f = await waitFor(page, (x) => x.analysis.open === "FRF" && x.analysis.frf.points > 0, 20000, "the FRF view");
    await page.waitForTimeout(700);
    const f1 = await state(page);
    const frf = f1.analysis.frf;
    console.log(`  FRF ${frf.input} -> ${frf.output}: ${frf.points} points, peak ${frf.peak.db.toFixed(2)} dB at ${frf.peak.f.toFixed(2)} Hz`);
    if (bin) {
      const rows = execFileSync(bin, ["frf", "default", "--set", "arm.c1=8000"], { encoding: "utf8" }).trim().split("\n").slice(1).map((l) => l.split(",").map(Number));
      const best = rows.reduce((a, b) => (b[1] > a[1] ? b : a));
      check(rows.length === frf.points && Math.abs(best[0] - frf.peak.f) < 1e-9 && Math.abs(best[1] - frf.peak.magnitude) < 1e-9 * best[1],
        `the page's response is the one \`mrarm frf default --set arm.c1=8000\` writes (peak ${best[1].toFixed(4)} m/m at ${best[0].toFixed(2)} Hz)`);
    }
    const fshot = await page.screenshot({ path: path.join(shots, `frf-${mode}.png`) });
    const [w, h] = f1.layout.screen;
    const lineBlue = count(fshot, [90, 160, 255], [0, 60, w, h], k);
    check(frf.points === 60 && lineBlue > 400, `the Bode plot is drawn (${frf.points} points, ${lineBlue} trace pixels)`);
    await set(page, "arm.c1", "6000");
    const f2 = await waitFor(page, (x) => x.analysis.frf.computations > frf.computations && x.params["arm.c1"] === 6000, 10000, "the response for c1 = 6000");
    check(Math.abs(f2.analysis.frf.peak.magnitude - frf.peak.magnitude) > 1e-6 * frf.peak.magnitude,
      `a changed parameter recomputes the response (peak ${frf.peak.magnitude.toFixed(4)} -> ${f2.analysis.frf.peak.magnitude.toFixed(4)} m/m)`);
    // stepped sines: the cancel button stops them. Ten frequencies take ten frames, two seconds
    // at the five frames a second of software rendering, so a cancel can come too late: then
    // the run is started and cancelled again, up to three times
    let cancelled;
    for (let attempt = 0; attempt < 3; attempt++) {
      await click(page, (await state(page)).widgets["analysis.frf.stepped"]);
      const started = await waitFor(page, (x) => x.analysis.frf.stepped && x.analysis.frf.stepped.running && x.widgets["analysis.frf.cancel"], 60000, "the stepped sines to start");
      const [cx, cy] = centre(started.widgets["analysis.frf.cancel"]);
      await page.mouse.click(cx, cy);
      cancelled = await waitFor(page, (x) => x.analysis.frf.stepped && !x.analysis.frf.stepped.running, 20000, "the stepped sines to stop");
      if (cancelled.analysis.frf.stepped.cancelled) break;
      console.log(`  (the cancel came after the last frequency, attempt ${attempt + 1})`);
      await page.waitForTimeout(300);
    }
    check(cancelled.analysis.frf.stepped.cancelled && cancelled.analysis.frf.stepped.done < cancelled.analysis.frf.stepped.total,
      `the cancel button stops the stepped sines (${cancelled.analysis.frf.stepped.done} of ${cancelled.analysis.frf.stepped.total} done)`);
    // and run again to the end: progress while the page keeps drawing
    await page.waitForTimeout(300);
    await click(page, (await state(page)).widgets["analysis.frf.stepped"]);
    const run = await waitFor(page, (x) => x.analysis.frf.stepped && !x.analysis.frf.stepped.cancelled && x.analysis.frf.stepped.done > 0, 60000, "the first stepped sine");
    const framesBefore = run.frames;
    const done = await waitFor(page, (x) => x.analysis.frf.stepped && !x.analysis.frf.stepped.cancelled && !x.analysis.frf.stepped.running, 120000, "the stepped sines to finish");
    const st = done.analysis.frf.stepped;
    // at most one frequency per frame: the frequencies left when first seen took as many frames
    const left = st.total - run.analysis.frf.stepped.done;
    check(st.done === st.total && st.total === 10 && !st.error && done.frames - framesBefore >= left,
      `stepped sines ran one frequency per frame (${st.done} of ${st.total}; ${left} left when first seen, ${done.frames - framesBefore} frames to finish them)`);
    await page.screenshot({ path: path.join(shots, `frf-stepped-${mode}.png`) });

    // damper lab
    await click(page, done.widgets["analysis.damper lab"]);
    const l = await waitFor(page, (x) => x.analysis.open === "damper lab" && x.analysis.damper_lab.loops && x.analysis.damper_lab.marked, 20000, "the damper lab");
    await page.waitForTimeout(700);
    const l1 = await state(page);
    const lab = l1.analysis.damper_lab;
    console.log(`  damper lab: ${lab.loops.map((x) => `${x.current} A: ${x.points} points, peak ${x.peak.toFixed(1)} N`).join("; ")}; marked I = ${lab.marked[0].toFixed(2)} A, H = ${(lab.marked[1] / 1e3).toFixed(1)} kA/m, tau_y = ${(lab.marked[2] / 1e3).toFixed(2)} kPa`);
    if (bin) {
      const out = execFileSync(bin, ["damper", "--scenario", "default", "--damper", "1", "--currents", "0,1,2"], { encoding: "utf8" });
      const peaks = [...out.matchAll(/([\d.]+) A\s+([\d.]+)\s+N peak/g)].map((x) => Number(x[2]));
      check(peaks.length === 3 && peaks.every((p, i) => Math.abs(p - lab.loops[i].peak) < 1e-3 * p),
        `the page's loops peak where \`mrarm damper --scenario default --damper 1 --currents 0,1,2\` says (${peaks.join(", ")} N)`);
    }
    const tau = 271700 * Math.pow(0.32, 1.5239) * Math.tanh(6.33e-6 * 75e3);
    check(lab.loops.length === 3 && lab.loops.every((x) => x.points === 1201) && Math.abs(lab.marked[1] - 75e3) < 1 && Math.abs(lab.marked[2] - tau) < 1e-6 * tau,
      `three loops of 1201 points; the running 1 A marked at 75 kA/m and ${(tau / 1e3).toFixed(2)} kPa on the fluid's curve`);
    const lshot = await page.screenshot({ path: path.join(shots, `damper-lab-${mode}.png`) });
    const loops = [[90, 160, 255], [250, 170, 60], [230, 80, 80]].map((c) => count(lshot, c, [0, 60, w, h], k));
    check(loops.every((n) => n > 150), `the loops and the curve are drawn (${loops.join(", ")} pixels of the three colours)`);
    await set(page, "damper1.pole_length", "0.012");
    const l2 = await waitFor(page, (x) => x.analysis.damper_lab.computations > lab.computations, 10000, "the loops for a longer pole");
    check(l2.analysis.damper_lab.loops[2].peak > 1.5 * lab.loops[2].peak,
      `a longer pole (mrarm_set damper1.pole_length 0.012) recomputes the loops: peak at 2 A ${lab.loops[2].peak.toFixed(1)} -> ${l2.analysis.damper_lab.loops[2].peak.toFixed(1)} N`);

    await click(page, l2.widgets["analysis.damper lab"]);
    const closed = await waitFor(page, (x) => x.analysis.open === null && x.layout.metrics, 10000, "the lab to close");
    check(closed.analysis.open === null, "the toggle closes the view and the metrics panel is back");
    check(errors.length === 0, `analysis: no console errors${errors.length ? ": " + errors.join(" | ").slice(0, 300) : ""}`);
  } finally {
    await page.close();
  }
}
