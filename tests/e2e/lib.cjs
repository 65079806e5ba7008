// Helpers shared by the end-to-end tests (Node + playwright-core driving
// Debian's Chromium against the built site): the app's hooks, waiting on its
// status, clicking where it drew something, screenshots that must not be blank.
'use strict';

const fs = require('fs');
const path = require('path');
const { chromium } = require(path.join(__dirname, '..', '..', 'node_modules', 'playwright-core'));

const ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync'];

/// The screens the page must work on.
const SCREENS = [
  { name: 'phone', width: 390, height: 844 },
  { name: 'tablet', width: 1024, height: 768 },
  { name: 'laptop', width: 1280, height: 720 },
  { name: 'desktop', width: 1400, height: 1000 },
];

function makeChecker() {
  const state = { failures: 0 };
  state.check = (ok, what, detail) => {
    console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}${detail === undefined ? '' : ': ' + detail}`);
    if (!ok) state.failures += 1;
    return ok;
  };
  return state;
}

async function launch() {
  return chromium.launch({ executablePath: '/usr/bin/chromium', args: ARGS });
}

async function status(page) {
  return JSON.parse(await page.evaluate(() => window.wasmBindings.lcl_status()));
}

async function command(page, json) {
  return page.evaluate((j) => window.wasmBindings.lcl_command(j), JSON.stringify(json));
}

// Polls lcl_status() until `done(s)`, every `pollMs(s, t)` ms (100 unless
// given; `t` is Date.now() of that status); returns { ok, s, ms }.
async function waitStatus(page, check, what, limitMs, done, pollMs = () => 100) {
  const t0 = Date.now();
  let s = await status(page);
  while (!done(s)) {
    if (Date.now() - t0 > limitMs) {
      check(false, what, `not within ${limitMs} ms; status ${JSON.stringify(s).slice(0, 600)}`);
      return { ok: false, s };
    }
    await page.waitForTimeout(pollMs(s, Date.now()));
    s = await status(page);
  }
  return { ok: true, s, ms: Date.now() - t0 };
}

/// Waits until frame `target` is drawn (at most `limitMs`). Each status call
/// is a task on the page's main thread, so it polls once a second while the
/// target is far and every 100 ms near it (the same window, read within a
/// frame or two, with a fifth of the calls).
async function waitFrames(page, check, what, target, limitMs) {
  let last = null;
  let perMs = null;
  const pollMs = (s, t) => {
    if (last && s.frames > last.frames) perMs = (s.frames - last.frames) / (t - last.t);
    last = { frames: s.frames, t };
    const left = target - s.frames;
    return perMs ? Math.min(1000, Math.max(100, 0.8 * left / perMs - 100)) : 100;
  };
  return waitStatus(page, check, what, limitMs, (s) => s.frames >= target, pollMs);
}

function center(rect) {
  return { x: rect[0] + rect[2] / 2, y: rect[1] + rect[3] / 2 };
}

async function clickLayout(page, check, name) {
  const s = await status(page);
  const r = s.layout[name];
  if (!check(Array.isArray(r), `layout has ${name}`, Object.keys(s.layout).join(','))) return false;
  const c = center(r);
  await page.mouse.click(c.x, c.y);
  return true;
}

// Clicks the data point (x, y) of plot `name` (its bounds and plot area in the status).
async function clickData(page, check, name, x, y) {
  const s = await status(page);
  const b = s.plot_bounds[name];
  const a = s.layout[`${name}_area`];
  if (!check(b && a, `plot ${name} reports its bounds`, JSON.stringify(Object.keys(s.plot_bounds)))) return false;
  const px = a[0] + ((x - b[0]) / (b[1] - b[0])) * a[2];
  const py = a[1] + (1 - (y - b[2]) / (b[3] - b[2])) * a[3];
  await page.mouse.click(px, py);
  return true;
}

// Pixel statistics of a PNG, decoded by the browser in a blank page: the
// WebGL canvas' own toDataURL is blank (the drawing buffer is not preserved).
async function pixelStats(browser, png) {
  const p = await browser.newPage();
  const stats = await p.evaluate(async (b64) => {
    const img = new Image();
    img.src = 'data:image/png;base64,' + b64;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const g = c.getContext('2d');
    g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    const n = d.length / 4;
    let sum = 0, sum2 = 0;
    const colours = new Set();
    for (let i = 0; i < d.length; i += 4) {
      const v = (d[i] + d[i + 1] + d[i + 2]) / 3;
      sum += v;
      sum2 += v * v;
      if (colours.size < 5000) colours.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
    }
    const mean = sum / n;
    return { width: c.width, height: c.height, mean, std: Math.sqrt(sum2 / n - mean * mean), colours: colours.size };
  }, png.toString('base64'));
  await p.close();
  return stats;
}

// How many pixels differ between two PNGs of the same size (decoded by the
// browser in a blank page); -1 when the sizes differ.
async function pixelDiff(browser, pngA, pngB) {
  const p = await browser.newPage();
  const n = await p.evaluate(async ([a64, b64]) => {
    const decode = async (b) => {
      const img = new Image();
      img.src = 'data:image/png;base64,' + b;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.width;
      c.height = img.height;
      const g = c.getContext('2d');
      g.drawImage(img, 0, 0);
      return g.getImageData(0, 0, c.width, c.height);
    };
    const [a, b] = [await decode(a64), await decode(b64)];
    if (a.width !== b.width || a.height !== b.height) return -1;
    let differ = 0;
    for (let i = 0; i < a.data.length; i += 4) {
      if (a.data[i] !== b.data[i] || a.data[i + 1] !== b.data[i + 1] || a.data[i + 2] !== b.data[i + 2]) differ += 1;
    }
    return differ;
  }, [pngA.toString('base64'), pngB.toString('base64')]);
  await p.close();
  return n;
}

async function shot(browser, page, check, outDir, name, rect) {
  const clip = rect ? { x: rect[0], y: rect[1], width: Math.max(1, rect[2]), height: Math.max(1, rect[3]) } : undefined;
  const file = path.join(outDir, `${name}.png`);
  const png = await page.screenshot({ path: file, clip });
  const st = await pixelStats(browser, png);
  check(st.std > 4 && st.colours > 16, `screenshot ${name} is not blank`, `std ${st.std.toFixed(1)}, ${st.colours} colours`);
  return st;
}

async function newPage(browser, url, errors, viewport) {
  const context = await browser.newContext({ viewport: viewport || { width: 1400, height: 1000 }, acceptDownloads: true });
  const page = await context.newPage();
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  const t0 = Date.now();
  await page.goto(url);
  await page.waitForFunction(
    () => window.wasmBindings && JSON.parse(window.wasmBindings.lcl_status()).ready,
    null,
    { timeout: 60000 },
  );
  return { page, context, readyMs: Date.now() - t0 };
}

// The regions of the layout that must lie inside the viewport and not overlap.
const REGIONS = ['top_bar', 'playback_bar', 'lesson', 'controls', 'walker', 'plot_tabs',
  'portrait_plot', 'return_map_plot', 'bifurcation_plot', 'basin_plot', 'phase_plot',
  'energy_plot', 'torque_plot', 'learning_plot'];
const PLOTS = REGIONS.filter((r) => r.endsWith('_plot'));

// Checks the layout of a status against the viewport; returns the problems.
function layoutProblems(s, width, height) {
  const out = [];
  const rects = REGIONS.filter((n) => s.layout[n]).map((n) => [n, s.layout[n]]);
  for (const [n, r] of Object.entries(s.layout)) {
    if (r[0] < -0.5 || r[1] < -0.5 || r[0] + r[2] > width + 0.5 || r[1] + r[3] > height + 0.5) {
      out.push(`${n} ${JSON.stringify(r)} leaves the ${width}×${height} viewport`);
    }
  }
  for (let i = 0; i < rects.length; i += 1) {
    for (let j = i + 1; j < rects.length; j += 1) {
      const [a, ra] = rects[i];
      const [b, rb] = rects[j];
      const overlap = ra[0] < rb[0] + rb[2] - 0.5 && rb[0] < ra[0] + ra[2] - 0.5
        && ra[1] < rb[1] + rb[3] - 0.5 && rb[1] < ra[1] + ra[3] - 0.5;
      if (overlap) out.push(`${a} ${JSON.stringify(ra)} overlaps ${b} ${JSON.stringify(rb)}`);
    }
  }
  for (const n of PLOTS) {
    if (s.layout[n] && s.layout[n][2] < 250) out.push(`${n} is ${s.layout[n][2].toFixed(0)} px wide`);
  }
  return out;
}

function writeFigures(outDir, name, figures) {
  fs.writeFileSync(path.join(outDir, `${name}.json`), JSON.stringify(figures, null, 2) + '\n');
}

// The helpers with a test's `check` (and its screenshot folder) bound in,
// for tests that pass them everywhere.
function bound(check, outDir) {
  return {
    status,
    command,
    pixelStats,
    newPage,
    waitStatus: (page, what, limitMs, done, pollMs) => waitStatus(page, check, what, limitMs, done, pollMs),
    waitFrames: (page, what, target, limitMs) => waitFrames(page, check, what, target, limitMs),
    clickLayout: (page, name) => clickLayout(page, check, name),
    clickData: (page, name, x, y) => clickData(page, check, name, x, y),
    shot: (browser, page, name, rect) => shot(browser, page, check, outDir, name, rect),
  };
}

/// A browser launched with extra Chromium flags (e.g. a device scale factor).
async function launchWithArgs(extra) {
  return chromium.launch({ executablePath: '/usr/bin/chromium', args: [...ARGS, ...extra] });
}

/// A browser context with a profile on disk (a temporary one), unlike
/// launch()'s contexts, which Chromium treats as incognito (no install).
async function launchPersistent(options) {
  const dir = fs.mkdtempSync(path.join(require('os').tmpdir(), 'lcl-profile-'));
  const context = await chromium.launchPersistentContext(dir, {
    executablePath: '/usr/bin/chromium', args: ARGS, ...options,
  });
  return { context, close: async () => { await context.close(); fs.rmSync(dir, { recursive: true, force: true }); } };
}

/// Collects the page's console errors and uncaught exceptions into `errors`.
function attachErrors(page, errors) {
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
}

/// Waits until the app reports it is ready (after a goto or a reload).
async function waitReady(page, limitMs) {
  await page.waitForFunction(
    () => window.wasmBindings && JSON.parse(window.wasmBindings.lcl_status()).ready,
    null,
    { timeout: limitMs },
  );
}

/// Waits until a service worker controls the page; its scope.
async function waitServiceWorker(page, limitMs) {
  await page.waitForFunction(() => navigator.serviceWorker && navigator.serviceWorker.controller !== null,
    null, { timeout: limitMs }).catch(() => {});
  return page.evaluate(async () => ({
    controlled: !!(navigator.serviceWorker && navigator.serviceWorker.controller),
    scope: navigator.serviceWorker ? (await navigator.serviceWorker.getRegistration())?.scope : undefined,
  }));
}

/// Every URL in the page's Cache Storage.
async function cachedUrls(page) {
  return page.evaluate(async () => {
    const out = [];
    for (const name of await caches.keys()) {
      for (const req of await (await caches.open(name)).keys()) out.push(req.url);
    }
    return out;
  });
}

/// A page in a new context with `options` (e.g. `colorScheme`,
/// `reducedMotion`, `hasTouch`; 1280 × 720 unless a viewport is given),
/// opened at `url` and ready; its context and page.
async function newPageWith(browser, url, errors, options) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 }, acceptDownloads: true,
    ...options });
  const page = await context.newPage();
  attachErrors(page, errors);
  await page.goto(url);
  await waitReady(page, 60000);
  return { page, context };
}

/// The focused element: its accessible name (aria-labelledby, else
/// aria-label, else its text), its role, its tag, and whether it is in the
/// accessibility mirror.
async function focused(page) {
  return page.evaluate(() => {
    const el = document.activeElement;
    if (!el) return { name: '', role: null, tag: null, inMirror: false };
    const by = el.getAttribute('aria-labelledby');
    const name = by ? by.split(' ').map((i) => document.getElementById(i)?.textContent || '').join(' ')
      : el.getAttribute('aria-label') || el.textContent;
    const role = el.getAttribute('role') || (el.type === 'range' ? 'slider' : el.tagName.toLowerCase());
    return { name: (name || '').trim(), role, tag: el.tagName.toLowerCase(), inMirror: !!el.closest('#lcl_a11y') };
  });
}

module.exports = {
  SCREENS, makeChecker, launch, status, command, waitStatus, waitFrames, clickLayout, clickData, shot,
  newPage, layoutProblems, writeFigures, pixelStats, bound, attachErrors, waitReady, waitServiceWorker, pixelDiff,
  cachedUrls, launchPersistent, launchWithArgs, newPageWith, focused,
};
