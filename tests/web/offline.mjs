// Browser tests (called from e2e.mjs on each graphics path) of the page as an installable
// app and on a slow machine:
// - offline: the manifest and its icons load, the service worker (web/sw.js) installs and caches
//   the page, and after that one visit the page starts and runs with the network off;
// - wall-clock time at a low frame rate: with the CPU throttled the run still keeps to real time
//   while the frame rate is at least 4 per second, and says so on screen when it is not.

export async function offlineCheck({ browser, url, state, waitFor, check }) {
  const ctx = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  try {
    const page = await ctx.newPage();
    const errors = [];
    page.on("pageerror", (e) => errors.push(String(e)));
    await page.goto(url);
    await waitFor(page, (s) => s.frames >= 1, 90000, "the first frame");
    const manifest = await page.evaluate(async () => {
      const link = document.querySelector('link[rel="manifest"]');
      if (!link) return null;
      const m = await (await fetch(link.href)).json();
      const icons = await Promise.all(m.icons.map(async (i) => {
        const r = await fetch(new URL(i.src, link.href));
        const b = await createImageBitmap(await r.blob());
        return { sizes: i.sizes, ok: r.ok, width: b.width, height: b.height };
      }));
      return { name: m.name, display: m.display, start_url: m.start_url, icons };
    });
    check(manifest && manifest.display === "standalone" && manifest.start_url
      && manifest.icons.some((i) => i.ok && i.width === 192 && i.sizes === "192x192")
      && manifest.icons.some((i) => i.ok && i.width === 512 && i.sizes === "512x512"),
      `the page links a manifest with 192 and 512 px icons that load (${JSON.stringify(manifest)})`);
    // the worker installs (it caches the page's files before it activates) and takes the page
    const cached = await page.evaluate(async () => {
      const reg = await navigator.serviceWorker.ready;
      const names = await caches.keys();
      const files = [];
      for (const n of names) for (const r of await (await caches.open(n)).keys()) files.push(new URL(r.url).pathname);
      return { active: !!reg.active, files };
    });
    check(cached.active && ["/", "/mrarm.js", "/mrarm_bg.wasm"].every((f) => cached.files.includes(f)),
      `the service worker is active and has cached the page, the JS and the wasm (${cached.files.join(", ")})`);
    await page.close();

    // the network off: a fresh page (and a shared link's query) starts from the cache and runs
    await ctx.setOffline(true);
    const off = await ctx.newPage();
    off.on("pageerror", (e) => errors.push(String(e)));
    await off.goto(url + "?terrain.height=0.04");
    const s = await waitFor(off, (x) => x.frames >= 1, 60000, "the first frame offline");
    const later = await waitFor(off, (x) => x.t > s.t + 0.5, 60000, "simulated time to advance offline");
    check(Math.abs(later.params["terrain.height"] - 0.04) < 1e-12 && later.t > s.t,
      `with the network off the page starts from the cache, applies its link and runs (t ${s.t.toFixed(2)} -> ${later.t.toFixed(2)} s)`);
    check(errors.length === 0, `no page errors offline${errors.length ? ": " + errors.join(" | ").slice(0, 300) : ""}`);
    await off.close();
  } finally {
    await ctx.close();
  }
}

export async function slowMachineCheck({ browser, url, state, waitFor, check }) {
  const ctx = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  try {
    const page = await ctx.newPage();
    await page.goto(url);
    await waitFor(page, (s) => s.frames >= 1, 90000, "the first frame");
    const cdp = await ctx.newCDPSession(page);
    const sample = async () => {
      const s = await state(page);
      return { wall: await page.evaluate(() => performance.now() / 1000), sim: s.sim_total, frames: s.frames, pace: s.pace };
    };
    for (const rate of [1, 6]) {
      await cdp.send("Emulation.setCPUThrottlingRate", { rate });
      await page.waitForTimeout(3000);
      const a = await sample();
      await page.waitForTimeout(6000);
      const b = await sample();
      const fps = (b.frames - a.frames) / (b.wall - a.wall);
      const ratio = (b.sim - a.sim) / (b.wall - a.wall);
      console.log(`  CPU throttled ${rate}x: ${fps.toFixed(1)} frames per second, ${ratio.toFixed(2)}x real time, pace ${JSON.stringify(b.pace)}`);
      if (fps >= 4.5) {
        // a note may name one long pause between frames (software rendering stalls now and
        // then), never the frame rate
        const note = b.pace.behind;
        check(ratio > 0.9 && ratio < 1.1 && (!note || note.includes("a pause of")),
          `at ${fps.toFixed(1)} frames per second (CPU ${rate}x slower) the run keeps to real time (${ratio.toFixed(2)}x) and shows no note on the frame rate${note ? ` (${note})` : ""}`);
      } else if (fps < 3.5) {
        check(b.pace.behind && b.pace.behind.includes("frames per second"),
          `at ${fps.toFixed(1)} frames per second (CPU ${rate}x slower) the page says it cannot keep up: ${b.pace.behind}`);
      } else {
        console.log("  (near 4 frames per second: not judged)");
      }
    }
    await cdp.send("Emulation.setCPUThrottlingRate", { rate: 1 });
  } finally {
    await ctx.close();
  }
}
