// The page's first frame, measured: loads the page N times on each graphics path (a fresh
// browser context each time, so no cache and no service worker) and prints when the first frame
// was laid out and when it was on the screen (the first animation frame after it), by the page's
// own clock since navigation, with the median and the range.
// Usage: node tests/web/first_frame.mjs URL [N] [QUERY]   (scripts/first-frame runs it)
import { waitFor } from "./hooks.mjs";
import { frameAfter, launch, modes, recordFrames } from "./browser.mjs";

const url = process.argv[2] ?? "http://127.0.0.1:8091/";
const n = Number(process.argv[3] ?? 7);
const query = process.argv[4] ?? "";
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const ms = (v) => v.toFixed(0);

for (const mode of modes) {
  const browser = await launch(mode);
  const laid = [];
  const drawn = [];
  try {
    for (let k = 0; k < n; k++) {
      const ctx = await browser.newContext({ viewport: { width: 1280, height: 800 } });
      const page = await ctx.newPage();
      await recordFrames(page);
      await page.goto(url + query);
      const s = await waitFor(page, (x) => x.frames >= 3, 90000, "the first frames");
      const shown = await frameAfter(page, s.first_frame_ms);
      laid.push(s.first_frame_ms);
      drawn.push(shown);
      await ctx.close();
    }
  } finally {
    await browser.close();
  }
  console.log(`${mode}: first frame on the screen ${ms(median(drawn))} ms median (${ms(Math.min(...drawn))}-${ms(Math.max(...drawn))}), laid out ${ms(median(laid))} ms (${ms(Math.min(...laid))}-${ms(Math.max(...laid))}), ${n} loads`);
  console.log(`  on the screen: ${drawn.map(ms).join(" ")}`);
}
