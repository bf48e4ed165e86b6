// The app's test hooks as the browser tests read them: `state` parses `mrarm_state()` (null until
// the wasm module is up), `waitFor` polls it every 200 ms until `pred` holds, or throws naming
// what it waited for and the last state it saw.

export async function state(page) {
  return page.evaluate(() => {
    const b = window.wasmBindings;
    if (!b || !b.mrarm_state) return null;
    const s = b.mrarm_state();
    return s ? JSON.parse(s) : null;
  });
}

export async function waitFor(page, pred, timeoutMs, what) {
  const t0 = Date.now();
  for (;;) {
    const s = await state(page);
    if (s && pred(s)) return s;
    if (Date.now() - t0 > timeoutMs) throw new Error(`timed out waiting for ${what}; last state ${brief(s)}`);
    await page.waitForTimeout(200);
  }
}

// The state for a failure message, without the bulky parts (the widgets' rectangles, the
// analysis views, every parameter), which would push the part that failed out of view.
function brief(s) {
  if (!s) return String(s);
  const rest = Object.fromEntries(Object.entries(s).filter(([k]) => !["widgets", "analysis", "params"].includes(k)));
  return JSON.stringify(rest).slice(0, 1200);
}
