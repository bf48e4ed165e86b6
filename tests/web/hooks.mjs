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
    if (Date.now() - t0 > timeoutMs) throw new Error(`timed out waiting for ${what}; last state ${JSON.stringify(s)?.slice(0, 300)}`);
    await page.waitForTimeout(200);
  }
}
