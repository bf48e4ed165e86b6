// Browser test of the damper designer view (called from e2e.mjs on each graphics path): the top
// bar opens it, it shows a design that meets the default targets (the very design `mrarm design`
// prints, when a native binary is at hand to ask), a target typed into its field changes the
// design, the apply button fits it to damper 1, targets beyond the space name the binding
// constraint, and the toggle closes it.
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { centre, press } from "./pointer.mjs";

// The native binary, to compare the page's design with the command line's (optional).
function nativeBinary() {
  const candidates = [process.env.MRARM_BIN, process.env.CARGO_TARGET_DIR && path.join(process.env.CARGO_TARGET_DIR, "release", "mrarm"), "target/release/mrarm"];
  return candidates.find((p) => p && fs.existsSync(p));
}

function cliDesign(bin, args) {
  try {
    return JSON.parse(execFileSync(bin, ["design", ...args, "--json"], { encoding: "utf8" }));
  } catch (e) {
    // exit status 3 (infeasible) still prints the JSON
    return e.stdout ? JSON.parse(e.stdout) : null;
  }
}


// Clicks the field as a user does (tests/web/pointer.mjs), waits until the keyboard goes to it
// (the app's focus rectangle holds the field's centre: at a few software-rendered frames a
// second, keys sent before the frame that opened the field for editing would be lost), then
// selects what it holds and types the value.
async function typeInto(page, waitFor, rect, text) {
  const [x, y] = centre(rect);
  await press(page, rect);
  const inside = (f) => f && x >= f[0] && x <= f[0] + f[2] && y >= f[1] && y <= f[1] + f[3];
  await waitFor(page, (s) => inside(s.focus), 5000, `the keyboard focus on the field at [${rect.map((v) => v.toFixed(0))}]`);
  await page.keyboard.press("Control+A");
  await page.keyboard.type(text, { delay: 60 });
  await page.keyboard.press("Enter");
}

// Types a force target into its field and waits for the designer to hold it. The field's place
// is read afresh from the app's last frame before each try. Should the field not take the value,
// it is typed into once more, and the test says so: what the field held, where it clicked and
// where the field and the focus are now (with a screenshot).
async function typeTarget(page, { state, waitFor }, shot, value) {
  for (let attempt = 1; ; attempt++) {
    const rect = (await state(page)).widgets["design.on_force"];
    try {
      await typeInto(page, waitFor, rect, String(value));
      return await waitFor(page, (x) => x.designer.inputs.on_force === value, 8000, `the on-force target ${value} N`);
    } catch (e) {
      const now = await state(page);
      console.log(`  (the on-force field held ${now?.designer?.inputs?.on_force} N after typing ${value} at [${rect.map((v) => v.toFixed(0))}]; the field is at [${now?.widgets?.["design.on_force"]?.map((v) => v.toFixed(0))}], the focus at [${now?.focus?.map((v) => v.toFixed(0)) ?? "none"}]; screenshot ${shot})`);
      await page.screenshot({ path: shot });
      if (attempt >= 2) throw e;
    }
  }
}

export async function designerCheck({ ctx, openPage, state, waitFor, check, shots, mode }) {
  const errors = [];
  const { page, s } = await openPage(ctx, "", errors);
  try {
    check(s.designer && s.designer.open === false && s.widgets["designer.open"], "the designer is closed at start and has its toggle in the top bar");
    const [tx, ty] = centre(s.widgets["designer.open"]);
    await page.mouse.click(tx, ty);
    // the frame after the click lays the designer out without the metrics panel: read the
    // widgets' places from a later frame
    await waitFor(page, (x) => x.designer.open && !x.layout.metrics && x.designer.design, 20000, "the designer to open");
    await page.waitForTimeout(500);
    const open = await state(page);
    const d0 = open.designer.design;
    console.log(`  designer: r1 ${d0.radius_mm.toFixed(1)} mm, h ${d0.gap_mm.toFixed(2)} mm, Lg ${d0.pole_length_mm.toFixed(2)} mm, ${d0.turns} turns, ${d0.on_force.toFixed(1)} N on, ${d0.off_force.toFixed(1)} N off`);
    check(d0.on_force >= open.designer.inputs.on_force && d0.off_force <= open.designer.inputs.off_force,
      `the designer opens with a design that meets the default targets (${d0.on_force.toFixed(1)} N >= ${open.designer.inputs.on_force} N, ${d0.off_force.toFixed(1)} N <= ${open.designer.inputs.off_force} N)`);
    const bin = nativeBinary();
    if (bin) {
      const cli = cliDesign(bin, []);
      check(cli && cli.table === d0.table, `the page's [damper1] table is the one \`mrarm design\` prints (${bin})`);
    } else {
      console.log("  (no native mrarm binary found: the comparison with `mrarm design` is left to tests/app/designer_view.rs)");
    }
    await page.waitForTimeout(500);
    await page.screenshot({ path: path.join(shots, `designer-${mode}.png`) });

    // a larger force at full current, typed into its field: a larger damper
    await typeTarget(page, { state, waitFor }, path.join(shots, `designer-typing-${mode}.png`), 300);
    const bigger = await waitFor(page, (x) => x.designer.inputs.on_force === 300 && x.designer.design, 20000, "the design for 300 N");
    await page.waitForTimeout(300);
    await page.screenshot({ path: path.join(shots, `designer-300N-${mode}.png`) });
    const d1 = bigger.designer.design;
    console.log(`  300 N: r1 ${d1.radius_mm.toFixed(1)} mm, h ${d1.gap_mm.toFixed(2)} mm, Lg ${d1.pole_length_mm.toFixed(2)} mm, ${d1.turns} turns, ${d1.on_force.toFixed(1)} N`);
    check(d1.table !== d0.table && d1.on_force >= 300 && d1.radius_mm * d1.radius_mm * d1.pole_length_mm > d0.radius_mm * d0.radius_mm * d0.pole_length_mm,
      `a changed target changes the design (r1 ${d0.radius_mm.toFixed(1)} -> ${d1.radius_mm.toFixed(1)} mm, Lg ${d0.pole_length_mm.toFixed(2)} -> ${d1.pole_length_mm.toFixed(2)} mm)`);
    if (bin) {
      const cli = cliDesign(bin, ["--on-force", "300"]);
      check(cli && cli.table === d1.table, "and it is the design `mrarm design --on-force 300` prints");
    }
    // the apply button, clicked with the mouse, fits the design to damper 1 of the running setup
    const [ax, ay] = centre((await state(page)).widgets["designer.apply"]);
    await page.mouse.click(ax, ay);
    const applied = await waitFor(page, (x) => x.designer.applied, 10000, "the design to be applied");
    check(applied.designer.applied === "applied to damper 1: the run restarted with it" && applied.messages.length === 0,
      `the apply button fits the designed damper to damper 1 ("${applied.designer.applied}")`);
    // beyond what fits: the binding constraint, by how much
    await typeTarget(page, { state, waitFor }, path.join(shots, `designer-typing-${mode}.png`), 1500);
    const none = await waitFor(page, (x) => x.designer.inputs.on_force === 1500 && (x.designer.infeasible || x.designer.design), 20000, "the verdict for 1500 N");
    check(none.designer.infeasible && none.designer.design === null && /binds, .* needed against .* allowed/.test(none.designer.infeasible.message),
      `infeasible targets name the binding constraint: "${none.designer.infeasible?.message}"`);
    await page.screenshot({ path: path.join(shots, `designer-infeasible-${mode}.png`) });
    const [cx, cy] = centre(none.widgets["designer.open"]);
    await page.mouse.click(cx, cy);
    const closed = await waitFor(page, (x) => !x.designer.open && x.layout.metrics, 10000, "the designer to close and the metrics panel to return");
    check(!closed.designer.open && closed.layout.metrics, "the toggle closes the designer and the metrics panel is back");
    check(errors.length === 0, `designer: no console errors${errors.length ? ": " + errors.join(" | ").slice(0, 300) : ""}`);
  } finally {
    await page.close();
  }
}
