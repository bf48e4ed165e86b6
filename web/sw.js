// The service worker that lets the mrarm page start without a network after one visit.
// Network first: online, every request goes to the server (so a new build is picked up at once)
// and its answer is kept in the cache; offline, the kept answer is served. The page's files are
// cached when the worker installs, so the first visit already leaves everything needed.
const CACHE = "mrarm-v2";
const FILES = ["./", "./index.html", "./mrarm.js", "./mrarm_bg.wasm", "./manifest.json",
  "./icons/icon-192.png", "./icons/icon-512.png", "./sweep_worker.js", "./mrarm_sweep.js",
  "./mrarm_sweep_bg.wasm"];

self.addEventListener("install", (event) => {
  event.waitUntil(caches.open(CACHE).then((cache) => cache.addAll(FILES)).then(() => self.skipWaiting()));
});

self.addEventListener("activate", (event) => {
  event.waitUntil(
    caches.keys()
      .then((keys) => Promise.all(keys.filter((k) => k !== CACHE).map((k) => caches.delete(k))))
      .then(() => self.clients.claim()),
  );
});

self.addEventListener("fetch", (event) => {
  const request = event.request;
  if (request.method !== "GET" || new URL(request.url).origin !== self.location.origin) return;
  event.respondWith(
    fetch(request)
      .then((response) => {
        if (response.ok) {
          const copy = response.clone();
          caches.open(CACHE).then((cache) => cache.put(request, copy));
        }
        return response;
      })
      // offline: the kept answer; a page URL with a query (a shared link) falls back to the page
      .catch(() => caches.match(request, { ignoreSearch: request.mode === "navigate" })),
  );
});
