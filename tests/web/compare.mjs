// Browser test of compare (called from e2e.mjs on each graphics path): the pin button pins the
// running setup as a complete run named after its preset; with the dampers off a second pin is
// named by the keys that differ and deviates more; the references' |dC| overlays the plots dashed
// and their arms are drawn as ghosts in the scene (pixels of the references' colours), except the
// running setup's own, whose arm is the live arm; the table
// compares; "back to it" restores the first setup; unpin removes one.
import path from "node:path";
import { press } from "./pointer.mjs";
import { PNG } from "pngjs";

// pixels of colour `rgb` (within `tol`) inside the CSS-pixel rectangle `r`
function count(buf, rgb, tol, r) {
  const png = PNG.sync.read(buf);
  let n = 0;
  for (let y = Math.max(0, Math.floor(r[1])); y < Math.min(png.height, r[1] + r[3]); y++) {
    for (let x = Math.max(0, Math.floor(r[0])); x < Math.min(png.width, r[0] + r[2]); x++) {
      const i = 4 * (y * png.width + x);
      if (Math.abs(png.data[i] - rgb[0]) <= tol && Math.abs(png.data[i + 1] - rgb[1]) <= tol && Math.abs(png.data[i + 2] - rgb[2]) <= tol) n++;
    }
  }
  return n;
}

export async function compareCheck({ ctx, openPage, state, waitFor, check, shots, mode }) {
  const errors = [];
  const { page } = await openPage(ctx, "", errors);
  try {
    // read the button's place from a settled frame
    await page.waitForTimeout(800);
    const s0 = await state(page);
    check(s0.compare && s0.widgets["compare.pin"] && s0.compare.references.length === 0, "the compare section starts empty, with its pin button");
    await press(page, s0.widgets["compare.pin"]);
    const one = await waitFor(page, (x) => x.compare.references.length === 1, 20000, "the first reference");
    const r1 = one.compare.references[0];
    check(r1.name === "default preset" && r1.samples === 4001, `the pinned run is the complete default run (${r1.name}, ${r1.samples} samples)`);

    await page.evaluate(() => { window.wasmBindings.mrarm_set("control.current1", "0"); window.wasmBindings.mrarm_set("control.current2", "0"); });
    const off = await waitFor(page, (x) => x.params["control.current1"] === 0, 10000, "the dampers off");
    await page.waitForTimeout(500);
    await press(page, (await state(page)).widgets["compare.pin"]);
    const two = await waitFor(page, (x) => x.compare.references.length === 2 && x.compare.current_rms_dC !== null, 20000, "the second reference");
    const r2 = two.compare.references[1];
    check(r2.name.includes("control.current1 = 0") && r2.rms_dC > 1.05 * r1.rms_dC,
      `the second reference is named by what differs and deviates more (${r2.name}: rms |dC| ${(r2.rms_dC * 1e3).toFixed(2)} mm against ${(r1.rms_dC * 1e3).toFixed(2)} mm)`);
    check(Math.abs(two.compare.current_rms_dC - r2.rms_dC) < 1e-12, "the table's current column is the current setup's complete run");

    // on the bump the overlays and the ghosts show in the references' colours
    await waitFor(page, (x) => x.t > 2.7 && x.t < 4.0, 60000, "the robot on the bump");
    await page.waitForTimeout(300);
    const shot = await page.screenshot({ path: path.join(shots, `compare-${mode}.png`) });
    const later = await state(page);
    const scene = later.layout.scene;
    const plots = [scene[0], scene[1] + scene[3], scene[2], 800 - (scene[1] + scene[3])];
    // R1 (dampers on) is not the running setup: its arm shows beside the live one; R2 is the
    // running setup, whose arm is the live arm: no ghost of it covers the live arm (nor R1's)
    const teal = [20, 150, 170];
    const ghost = count(shot, teal, 45, scene);
    const dashed = count(shot, teal, 45, plots);
    const own = count(shot, [200, 50, 200], 45, scene);
    check(ghost > 30, `the first reference's arm is drawn as a ghost in the scene (${ghost} pixels)`);
    check(own < 10, `the running setup's own reference draws no ghost over the live arm (${own} pixels of its colour)`);
    check(dashed > 30, `its |dC| overlays the plots (${dashed} pixels)`);

    // back to the first: its setup runs again
    await press(page, later.widgets["compare.back1"]);
    const back = await waitFor(page, (x) => x.params["control.current1"] === 1, 10000, "the first setup back");
    check(back.params["control.current2"] === 1 && back.t < 1.0, `"back to it" restores the first reference's setup (current ${back.params["control.current1"]} A, t ${back.t.toFixed(2)} s)`);
    await page.waitForTimeout(500);
    await press(page, (await state(page)).widgets["compare.unpin2"]);
    const left = await waitFor(page, (x) => x.compare.references.length === 1, 10000, "one reference left");
    check(left.compare.references[0].name === "default preset", "unpin removes that reference");
    check(errors.length === 0, `compare: no console errors${errors.length ? ": " + errors.join(" | ").slice(0, 300) : ""}`);
  } finally {
    await page.close();
  }
}
