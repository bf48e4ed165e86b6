// Browser test of the workbench habits (called from e2e.mjs on each graphics path, or alone:
// `node tests/web/workbench.mjs URL SHOTS`): every plot labels several y ticks; the share link
// names the keys that differ and, opened in a fresh page, gives the same setup and the same run;
// the exported CSV is the command line's for that setup (header and rows; byte for byte when a
// native mrarm binary is at hand) and the summary JSON parses; a scenario TOML comes in by the
// file picker and a road CSV by drag-and-drop; space, →, r and ? act; the UI scale and the last
// setup come back on the next visit.
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { centre } from "./pointer.mjs";
import { state, waitFor } from "./hooks.mjs";
import { launch, modes } from "./browser.mjs";

function nativeBinary() {
  const candidates = [process.env.MRARM_BIN, process.env.CARGO_TARGET_DIR && path.join(process.env.CARGO_TARGET_DIR, "release", "mrarm"), "target/release/mrarm"];
  return candidates.find((p) => p && fs.existsSync(p));
}

async function open(ctx, url, errors) {
  const page = await ctx.newPage();
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(url);
  const s = await waitFor(page, (x) => x.frames >= 2, 90000, "the first frames");
  return { page, s };
}


async function clickWidget(page, s, key) {
  const r = s.widgets[key];
  if (!r) throw new Error(`no widget ${key} in ${Object.keys(s.widgets).join(",")}`);
  const [x, y] = centre(r);
  await page.mouse.click(x, y);
}

async function download(page, s, key) {
  const [dl] = await Promise.all([page.waitForEvent("download", { timeout: 30000 }), clickWidget(page, s, key)]);
  const file = path.join(os.tmpdir(), `mrarm-${process.pid}-${dl.suggestedFilename()}`);
  await dl.saveAs(file);
  return { name: dl.suggestedFilename(), text: fs.readFileSync(file, "utf8") };
}

export async function workbenchCheck({ browser, url, check, shots, mode }) {
  const errors = [];
  const ctx = await browser.newContext({ viewport: { width: 1280, height: 800 }, acceptDownloads: true });
  try {
    const { page } = await open(ctx, url + "?terrain.height=0.045&arm.c1=8500", errors);
    // plots: several labelled y ticks in each, once the robot is over the bump
    const s = await waitFor(page, (x) => x.t > 3.2, 60000, "the robot on the bump");
    await page.screenshot({ path: path.join(shots, `workbench-${mode}.png`) });
    const ticks = Object.entries(s.plot_y_ticks);
    check(ticks.length >= 4 && ticks.every(([, n]) => n >= 3), `every plot labels at least 3 y ticks (${JSON.stringify(s.plot_y_ticks)})`);
    check(s.legend === true && Object.values(s.plot_traces).every((t) => t.length >= 1), "each plot has its legend row");

    // the share link: the keys that differ from the preset, nothing else
    await page.evaluate(() => window.wasmBindings.mrarm_set("damper2.model", "viscous"));
    const linked = await waitFor(page, (x) => x.share_url.includes("damper2.model=viscous"), 10000, "the link to follow a change");
    const link = linked.share_url;
    console.log(`  share link: ${link}`);
    const q = new URL(link).searchParams;
    check(Number(q.get("terrain.height")) === 0.045 && Number(q.get("arm.c1")) === 8500 && q.get("damper2.model") === "viscous" && linked.share.exact,
      `the share link carries the changed keys (${[...q.keys()].join(", ")})`);
    check(!q.has("arm.c2") && link.startsWith(url), "only the keys that differ, on the page's own address");
    await clickWidget(page, linked, "share.copy_link");
    const copied = await waitFor(page, (x) => x.share.copied, 5000, "the copy");
    check(copied.share.copied === link && copied.messages.some((m) => m.includes("link copied")), "copy link copies it and says so");

    // the exports: the command line's CSV for this setup, and the summary
    const csv = await download(page, copied, "share.export_csv");
    const lines = csv.text.trimEnd().split("\n");
    const header = lines[0].split(",");
    const rowsOk = lines.slice(1).every((l) => l.split(",").length === header.length && l.split(",").every((v) => Number.isFinite(Number(v))));
    const duration = copied.params["sim.duration"] ?? 8;
    const tLast = Number(lines[lines.length - 1].split(",")[0]);
    check(csv.name === "mrarm-run.csv" && header.slice(0, 6).join(",") === "t,x_A,z_A,theta,q1,q2" && rowsOk && Math.abs(tLast - duration) < 0.01,
      `the exported CSV has the model's columns (${header.length}) and ${lines.length - 1} numeric rows up to t = ${tLast} s`);
    const bin = nativeBinary();
    if (bin) {
      const sets = [...q.entries()].flatMap(([k, v]) => ["--set", `${k}=${v}`]);
      const out = path.join(os.tmpdir(), `mrarm-${process.pid}-cli.csv`);
      execFileSync(bin, ["simulate", "default", ...sets, "--out", out]);
      const cli = fs.readFileSync(out, "utf8");
      check(cli.split("\n")[0] === lines[0], "the CSV's header is the command line's");
      check(cli === csv.text, `the exported CSV equals \`mrarm simulate default ${sets.join(" ")} --out\` byte for byte`);
    } else {
      console.log("  (no native mrarm binary: the CSV is compared with the command line's in tests/app/workbench_view.rs)");
    }
    const json = await download(page, copied, "share.export_json");
    const summary = JSON.parse(json.text);
    check(json.name === "mrarm-summary.json" && Number.isFinite(summary.rms_dC) && summary.rms_dC > 0, `the summary JSON parses (rms_dC ${summary.rms_dC})`);

    // the link opened in a fresh page (no remembered state): the same setup and the same run
    {
      const ctx2 = await browser.newContext({ viewport: { width: 1280, height: 800 }, acceptDownloads: true });
      const e2 = [];
      const { page: p2 } = await open(ctx2, link, e2);
      const s2 = await waitFor(p2, (x) => x.frames > 3, 10000, "frames");
      check(s2.share_url === link && JSON.stringify(s2.params) === JSON.stringify(copied.params) && s2.messages.every((m) => !m.includes("skipped")),
        "the link opened in a fresh page gives the same setup (its own link is the same)");
      const json2 = await download(p2, s2, "share.export_json");
      check(json2.text === json.text, "and the same run (the summaries are identical)");
      check(e2.length === 0, `no console errors in the linked page${e2.length ? ": " + e2.join(" | ").slice(0, 300) : ""}`);
      await ctx2.close();
    }

    // keyboard shortcuts (the canvas has the focus after a click on the scene)
    const sc = copied.layout.scene;
    await page.mouse.click(sc[0] + sc[2] - 30, sc[1] + sc[3] - 30);
    await page.keyboard.press("Space");
    const paused = await waitFor(page, (x) => x.paused, 5000, "space to pause");
    await page.waitForTimeout(300);
    const t0 = (await state(page)).t;
    await page.keyboard.press("ArrowRight");
    const stepped = await waitFor(page, (x) => x.t > t0 + 1e-6, 5000, "→ to step");
    check(paused.run_state === "paused" && Math.abs(stepped.t - t0 - 1 / 60) < 2e-3 && stepped.paused, `space pauses, → steps one frame (${t0.toFixed(4)} -> ${stepped.t.toFixed(4)} s)`);
    await page.keyboard.press("Space");
    const playing = await waitFor(page, (x) => !x.paused && x.t > stepped.t + 0.2, 10000, "space to play");
    await page.keyboard.press("r");
    // back to t = 0: the time falls (the run goes on at once, a frame interval a frame, so the
    // time the next poll sees is small but not 0; within 2.5 s the drive does not loop at 8 s)
    const reset = await waitFor(page, (x) => x.t < playing.t - 0.15 && x.t < 1.5, 2500, "r to reset");
    await page.keyboard.press("?");
    const help = await waitFor(page, (x) => x.help_open, 5000, "? to open the help");
    await page.screenshot({ path: path.join(shots, `shortcuts-${mode}.png`) });
    await page.keyboard.press("?");
    const closed = await waitFor(page, (x) => !x.help_open, 5000, "? to close the help");
    check(reset.t < playing.t && help.help_open && !closed.help_open, `r resets (${playing.t.toFixed(2)} -> ${reset.t.toFixed(2)} s), ? opens and closes the help`);

    // import: a scenario TOML by the file picker, a road CSV by drag-and-drop
    const toml = "[terrain]\nheight = 0.031\n";
    const [chooser] = await Promise.all([page.waitForEvent("filechooser", { timeout: 10000 }), clickWidget(page, closed, "share.import")]);
    await chooser.setFiles({ name: "low-bump.toml", mimeType: "text/plain", buffer: Buffer.from(toml) });
    const picked = await waitFor(page, (x) => Math.abs(x.params["terrain.height"] - 0.031) < 1e-12, 10000, "the picked TOML");
    check(picked.params["arm.c1"] !== 8500, `a scenario TOML opens by the file picker (terrain.height = ${picked.params["terrain.height"]})`);
    let road = "x,z\n";
    for (let i = 0; i <= 60; i++) { const x = i / 10; road += `${x},${x >= 1 && x <= 2 ? 0.04 * (1 - Math.abs(2 * x - 3)) : 0}\n`; }
    await page.evaluate((text) => {
      const dt = new DataTransfer();
      dt.items.add(new File([text], "ramp.csv", { type: "text/csv" }));
      const c = document.getElementById("mrarm_canvas");
      for (const type of ["dragenter", "dragover", "drop"]) c.dispatchEvent(new DragEvent(type, { dataTransfer: dt, bubbles: true, cancelable: true }));
    }, road);
    const dropped = await waitFor(page, (x) => x.data_files.includes("ramp.csv"), 10000, "the dropped road");
    check(dropped.terrain_profile === "File" && dropped.share.caveats.some((c) => c.includes("ramp.csv")),
      `a road CSV dropped on the page is driven over, and the link says it cannot carry it (${dropped.share.caveats.join("; ")})`);

    // remembered on the next visit: the UI scale and the last setup (one that reads no file:
    // the ramp's setup is not remembered, so the reload starts from the preset)
    await page.reload();
    const before = await waitFor(page, (x) => x.frames >= 2, 60000, "the reloaded page");
    check(before.data_files.length === 0 && before.terrain_profile !== "File",
      `a setup that reads a dropped file is not remembered (files ${JSON.stringify(before.data_files)}, profile ${before.terrain_profile}, arm.c1 ${before.params["arm.c1"]})`);
    await page.evaluate(() => window.wasmBindings.mrarm_set("arm.c1", "8321"));
    await waitFor(page, (x) => x.params["arm.c1"] === 8321, 5000, "arm.c1 = 8321");
    await clickWidget(page, before, "ui.scale_up");
    await waitFor(page, (x) => x.zoom > 1.05, 5000, "A+ to scale the UI up");
    await page.waitForTimeout(4000); // eframe saves every 3 s
    await page.goto(url);
    const back = await waitFor(page, (x) => x.frames >= 3, 60000, "the next visit");
    check(back.params["arm.c1"] === 8321 && back.zoom > 1.05 && back.messages.some((m) => m.includes("last setup is back")),
      `the next visit restores the last setup (arm.c1 = ${back.params["arm.c1"]}) and the UI scale (${back.zoom.toFixed(2)})`);
    check(errors.length === 0, `no console errors${errors.length ? ": " + errors.join(" | ").slice(0, 500) : ""}`);
  } finally {
    await ctx.close();
  }
}

// alone: both flag sets, as e2e.mjs runs them
if (import.meta.url === `file://${process.argv[1]}`) {
  const url = process.argv[2] ?? "http://127.0.0.1:8091/";
  const shots = process.argv[3] ?? "web-shots";
  fs.mkdirSync(shots, { recursive: true });
  let passed = 0, failed = 0;
  const check = (c, what) => { if (c) { passed++; console.log(`  ok: ${what}`); } else { failed++; console.log(`  FAILED: ${what}`); } };
  for (const mode of modes) {
    console.log(`${mode}:`);
    const browser = await launch(mode);
    try {
      await workbenchCheck({ browser, url, check, shots, mode });
    } catch (e) {
      failed++;
      console.log(`  FAILED: ${e.message}`);
    } finally {
      await browser.close();
    }
  }
  console.log(`${passed} passed, ${failed} failed`);
  process.exit(failed ? 1 : 0);
}
