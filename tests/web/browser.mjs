// Debian's chromium for the browser tests (playwright-core, never a downloaded browser) on the two
// graphics paths, and the page's animation frames as the first-frame checks read them.
import { chromium } from "playwright-core";

const common = ["--headless", "--no-sandbox", "--disable-quic", "--no-first-run", "--disable-background-networking",
  "--disable-component-update", "--disable-sync", "--window-size=1280,800"];
const flags = {
  webgl2: ["--disable-gpu", "--enable-unsafe-swiftshader"],
  webgpu: ["--enable-unsafe-webgpu", "--enable-features=Vulkan", "--use-vulkan=swiftshader", "--use-angle=swiftshader"],
};

// The graphics paths, by name.
export const modes = Object.keys(flags);

// A headless chromium on the graphics path `mode`.
export function launch(mode) {
  return chromium.launch({ executablePath: "/usr/bin/chromium", headless: true, args: [...common, ...flags[mode]] });
}

// Records the times (performance.now) of the page's first 1000 animation frames from its start.
export async function recordFrames(page) {
  await page.addInitScript(() => {
    window.mrarmFrames = [];
    const tick = () => {
      window.mrarmFrames.push(performance.now());
      if (window.mrarmFrames.length < 1000) requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
}

// The first recorded animation frame after `t` ms: it runs once the frame laid out at `t` was
// painted.
export function frameAfter(page, t) {
  return page.evaluate((t) => (window.mrarmFrames || []).find((x) => x > t), t);
}
