// The service worker that lets a classroom use the page offline after one
// visit (registered from index.html; Trunk copies this file to dist/).
//
// Strategy: the page (index.html) and every file without a content hash in
// its name are fetched network-first, with the cached copy as the fallback;
// the files Trunk names by content hash (`limit_cycle_lab-<hash>.js`,
// `..._bg.wasm`) are cache-first. Why: a new deploy changes index.html and
// the hashed names it links, so the first online load after a deploy gets the
// new index.html from the network and with it the new hashed files: no
// manual cache clear, and no version to bump here. A hashed file never
// changes under its name, so serving it from the cache is always right and
// saves the 4 MB wasm on every visit. When the network is down (or slower
// than NETWORK_TIMEOUT_MS on a school Wi-Fi), the cached copy answers.
//
// The cache holds one whole build: a new page is stored only once the
// hashed files it links are, and then the earlier build's are dropped.
// All URLs are relative to this file's scope, so the site works under any
// path (e.g. a GitHub Pages project site, `--public-url /repo/`).
'use strict';

const CACHE = 'lcl-offline-v1';
/// How long a network-first request waits before the cached copy answers, ms.
const NETWORK_TIMEOUT_MS = 4000;
/// Files cached at install besides the page and the hashed files it links.
const FIXED_FILES = ['learn_worker.js', 'manifest.webmanifest', 'icon.svg', 'icon-192.png',
  'icon-512.png'];
/// A Trunk file name with a content hash: `name-<16 hex digits>`, then the suffix.
const HASHED = /-[0-9a-f]{16}(?:_bg)?\.(?:js|wasm|css)$/;
const QUOTED_HASHED = /['"]([^'"\s]+-[0-9a-f]{16}(?:_bg)?\.(?:js|wasm|css))['"]/g;

const scope = () => self.registration.scope;

/// The hashed files a page's HTML links (preloads and the module script), as absolute URLs.
function linkedFiles(html) {
  return [...new Set([...html.matchAll(QUOTED_HASHED)].map((m) => new URL(m[1], scope()).href))];
}

/// One download per URL at a time: the page's own request and the caching of
/// a new build share it.
const inflight = new Map();
function fetchIntoCache(cache, url) {
  if (!inflight.has(url)) {
    const p = fetch(url).then(async (r) => {
      if (r.ok) await cache.put(url, r.clone());
      return r;
    }).finally(() => inflight.delete(url));
    inflight.set(url, p);
  }
  return inflight.get(url).then((r) => r.clone());
}

/// Caches the hashed files `page` links, then the page itself, then drops the
/// hashed files no longer linked.
async function cacheBuild(cache, page) {
  const files = linkedFiles(await page.clone().text());
  await Promise.all(files.map(async (url) => {
    if (await cache.match(url)) return;
    const r = await fetchIntoCache(cache, url);
    if (!r.ok) throw new Error(`${url} answered ${r.status}`);
  }));
  await cache.put(scope(), page);
  for (const req of await cache.keys()) {
    if (HASHED.test(new URL(req.url).pathname) && !files.includes(req.url)) await cache.delete(req);
  }
}

self.addEventListener('install', (event) => {
  event.waitUntil((async () => {
    const cache = await caches.open(CACHE);
    const page = await fetch(scope(), { cache: 'no-cache' });
    if (!page.ok) throw new Error(`the page answered ${page.status}`);
    await cacheBuild(cache, page);
    await cache.addAll(FIXED_FILES.map((f) => new URL(f, scope()).href));
    await self.skipWaiting();
  })());
});

self.addEventListener('activate', (event) => {
  event.waitUntil((async () => {
    for (const name of await caches.keys()) {
      if (name !== CACHE) await caches.delete(name);
    }
    await self.clients.claim();
  })());
});

/// The network's answer within NETWORK_TIMEOUT_MS (revalidating any HTTP
/// cache, so a deploy shows at once), else null.
function fromNetwork(url) {
  const timeout = new Promise((resolve) => { setTimeout(() => resolve(null), NETWORK_TIMEOUT_MS); });
  const fetched = fetch(url, { cache: 'no-cache' }).then((r) => (r.ok ? r : null), () => null);
  return Promise.race([fetched, timeout]);
}

/// Network first; a fresh page is cached with its build in the background.
async function networkFirst(event, url, isPage) {
  const cache = await caches.open(CACHE);
  const fresh = await fromNetwork(url);
  if (fresh) {
    const stored = isPage ? cacheBuild(cache, fresh.clone()) : cache.put(url, fresh.clone());
    event.waitUntil(stored.catch(() => {}));
    return fresh;
  }
  return (await cache.match(url)) || Response.error();
}

async function cacheFirst(url) {
  const cache = await caches.open(CACHE);
  return (await cache.match(url)) || fetchIntoCache(cache, url);
}

self.addEventListener('fetch', (event) => {
  const request = event.request;
  const url = new URL(request.url);
  url.hash = '';
  if (request.method !== 'GET' || !url.href.startsWith(scope())) return;
  if (request.mode === 'navigate') {
    // Every page of the scope is index.html; a share link's query is read by the page.
    event.respondWith(networkFirst(event, scope(), true));
  } else if (HASHED.test(url.pathname)) {
    event.respondWith(cacheFirst(url.href));
  } else {
    url.search = '';
    event.respondWith(networkFirst(event, url.href, false));
  }
});
