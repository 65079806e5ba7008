// End-to-end test of the offline classroom (issue 29): after one visit the
// page works with the network off, and a new deploy is picked up on the next
// online load without clearing any cache.
//
// The built site is served through a small proxy under a non-root path
// (/classroom/, as a GitHub Pages project site is), which can also go down
// and can play a new deploy: it renames the content-hashed files (as a new
// build does) and marks the page as build B.
//
//   node tests/e2e/offline_e2e.cjs http://127.0.0.1:PORT/ OUT_DIR
'use strict';

const fs = require('fs');
const http = require('http');
const {
  makeChecker, launch, status, waitStatus, shot, writeFigures, attachErrors, waitReady,
  waitServiceWorker, cachedUrls, launchPersistent,
} = require('./lib.cjs');

const [upstream, outDir] = process.argv.slice(2);
if (!upstream || !outDir) {
  console.error('usage: node tests/e2e/offline_e2e.cjs BASE_URL OUT_DIR');
  process.exit(2);
}
fs.mkdirSync(outDir, { recursive: true });
const counts = makeChecker();
const { check } = counts;
const figures = {};
const PREFIX = '/classroom/';
const HASH = /-([0-9a-f]{16})(?:_bg)?\.(?:js|wasm)/;

/// The proxy: `state.down` drops every connection; `state.deploy`
/// ({ from, to } hashes) serves build B.
function startProxy() {
  const state = { down: false, deploy: null, log: [] };
  const server = http.createServer((req, res) => {
    state.log.push({ url: req.url, down: state.down });
    if (state.down) {
      req.socket.destroy();
      return;
    }
    if (!req.url.startsWith(PREFIX)) {
      res.writeHead(404).end();
      return;
    }
    const d = state.deploy;
    let rel = req.url.slice(PREFIX.length);
    if (d) rel = rel.split(d.to).join(d.from);
    const isPage = rel === '' || rel.startsWith('?') || rel.startsWith('index.html');
    http.get(new URL(rel, upstream), (up) => {
      if (!(isPage && d)) {
        res.writeHead(up.statusCode, up.headers);
        up.pipe(res);
        return;
      }
      const chunks = [];
      up.on('data', (c) => chunks.push(c));
      up.on('end', () => {
        const html = Buffer.concat(chunks).toString('utf8').split(d.from).join(d.to)
          .replace('<head>', '<head><meta name="lcl-build" content="B">');
        res.writeHead(up.statusCode, { 'content-type': 'text/html; charset=utf-8' }).end(html);
      });
    }).on('error', (e) => res.writeHead(502).end(String(e)));
  });
  return new Promise((resolve) => {
    server.listen(0, '127.0.0.1', () => resolve({ server, state, base: `http://127.0.0.1:${server.address().port}${PREFIX}` }));
  });
}

/// The hash in the page's glue link, and the build marker.
async function build(page) {
  return page.evaluate(() => ({
    glue: document.querySelector('link[rel=modulepreload]')?.getAttribute('href') || 'none',
    marker: document.querySelector('meta[name=lcl-build]')?.content || 'A',
  })).catch((e) => ({ glue: 'none', marker: String(e).split('\n')[0] }));
}

/// The manifest parses and Chromium finds the page installable (in a
/// profile on disk: Chromium installs nothing from an incognito context).
async function installable(base) {
  const { context, close } = await launchPersistent({ viewport: { width: 1280, height: 720 } });
  const page = await context.newPage();
  await page.goto(base);
  await waitReady(page, 60000);
  await waitServiceWorker(page, 60000);
  const manifest = await page.evaluate(async () => {
    const link = document.querySelector('link[rel=manifest]').href;
    const m = await (await fetch(link)).json();
    const icons = await Promise.all(m.icons.map(async (i) => {
      const r = await fetch(new URL(i.src, link));
      return `${i.sizes} ${r.status} ${r.headers.get('content-type')}`;
    }));
    return { start: new URL(m.start_url, link).href, display: m.display, name: m.name, icons };
  });
  check(manifest.start === base && manifest.display === 'standalone' && manifest.name === 'Limit Cycle Lab',
    'the manifest starts the app at its own (non-root) path, standalone', JSON.stringify(manifest));
  check(manifest.icons.every((i) => / 200 image\//.test(i)), 'the manifest icons load', manifest.icons.join(', '));
  const cdp = await context.newCDPSession(page);
  const parsed = await cdp.send('Page.getAppManifest');
  check(parsed.errors.length === 0, 'Chromium parses the manifest without errors', JSON.stringify(parsed.errors));
  const inst = await cdp.send('Page.getInstallabilityErrors').catch((e) => ({ failed: String(e) }));
  check(Array.isArray(inst.installabilityErrors) && inst.installabilityErrors.length === 0,
    'Chromium finds the page installable', JSON.stringify(inst).slice(0, 300));
  await close();
}

/// Waits until the cache holds exactly the hashed files of build `hash`.
async function cacheHolds(page, hash, what) {
  const t0 = Date.now();
  let urls = [];
  while (Date.now() - t0 < 30000) {
    urls = (await cachedUrls(page)).filter((u) => HASH.test(u));
    const hashes = new Set(urls.map((u) => u.match(HASH)[1]));
    if (urls.length === 2 && hashes.size === 1 && hashes.has(hash)) break;
    await page.waitForTimeout(200);
  }
  return check(urls.length === 2 && urls.every((u) => u.includes(hash)), what, urls.join(', '));
}

async function reloadReady(page, what, errors) {
  const t0 = Date.now();
  let why = '';
  const ok = await page.reload().then(() => waitReady(page, 60000)).then(() => true, (e) => {
    why = String(e).split('\n')[0];
    return false;
  });
  check(ok, what, ok ? `${Date.now() - t0} ms` : why);
  return ok ? Date.now() - t0 : null;
}

/// Offline: the page reloads from the cache, and learning in web workers
/// (learn_worker.js and the glue it imports) starts.
async function offlineVisit(proxy, context, page, errors, name) {
  await context.setOffline(true);
  proxy.state.down = true;
  const n0 = proxy.state.log.length;
  const ms = await reloadReady(page, `${name}: the page reloads with the network off`, errors);
  figures[`${name}_reload_ms`] = ms;
  if (ms !== null) {
    const s = await status(page);
    check(s.ready && typeof s.mode === 'string', `${name}: lcl_status() answers offline`, `mode ${s.mode}`);
    await shot(page.context().browser(), page, check, outDir, `${name}`);
  }
  figures[`${name}_requests_reaching_the_server`] = proxy.state.log.length - n0;
}

async function main() {
  const proxy = await startProxy();
  const browser = await launch();
  const errors = [];
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  const page = await context.newPage();
  attachErrors(page, errors);
  await page.goto(proxy.base);
  await waitReady(page, 60000);
  const sw = await waitServiceWorker(page, 60000);
  check(sw.controlled && sw.scope === proxy.base, 'the service worker controls the page at the non-root path', JSON.stringify(sw));
  await installable(proxy.base);
  const a = await build(page);
  const hashA = a.glue.match(HASH)[1];
  await cacheHolds(page, hashA, 'the cache holds the glue and the wasm of build A');

  await offlineVisit(proxy, context, page, errors, 'offline_a');
  const learned = await page.goto(proxy.base + '?mode=lab&autostart=learn')
    .then(() => waitReady(page, 60000))
    .then(() => waitStatus(page, check, 'offline learning', 120000, (x) => x.iteration >= 1))
    .catch((e) => ({ ok: false, s: { why: String(e).split('\n')[0] } }));
  check(learned.ok && learned.s.workers >= 1 && learned.s.workers_note === null,
    'offline, a share link opens and learning runs in web workers', JSON.stringify(learned.s).slice(0, 200));

  // A new deploy: new hashed names, a changed page. One online reload shows it.
  const hashB = [...hashA].reverse().join('') === hashA ? 'f'.repeat(16) : [...hashA].reverse().join('');
  proxy.state.deploy = { from: hashA, to: hashB };
  await context.setOffline(false);
  proxy.state.down = false;
  const n0 = proxy.state.log.length;
  const t0 = Date.now();
  await page.goto(proxy.base).then(() => waitReady(page, 60000)).catch((e) => errors.push(String(e)));
  figures.deploy_load_ms = Date.now() - t0;
  const b = await build(page);
  const fetched = proxy.state.log.slice(n0).map((r) => r.url).filter((u) => u.includes(hashB));
  check(b.marker === 'B' && b.glue.includes(hashB), 'the next online load shows the new deploy', JSON.stringify(b));
  check(fetched.length >= 2, 'the new build\'s glue and wasm came from the network', fetched.join(', '));
  await cacheHolds(page, hashB, 'the cache then holds build B only (build A dropped)');
  await offlineVisit(proxy, context, page, errors, 'offline_b');
  const b2 = await build(page);
  check(b2.marker === 'B' && b2.glue.includes(hashB), 'offline after the deploy, the page is build B', JSON.stringify(b2));

  check(errors.length === 0, 'no console errors', errors.slice(0, 5).join(' | '));
  writeFigures(outDir, 'offline_e2e', figures);
  console.log(`figures: ${JSON.stringify(figures)}`);
  await browser.close();
  proxy.server.close();
  if (counts.failures > 0) {
    console.error(`${counts.failures} offline e2e check(s) failed; screenshots in ${outDir}`);
    process.exit(1);
  }
  console.log(`all offline e2e checks passed; screenshots in ${outDir}`);
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
