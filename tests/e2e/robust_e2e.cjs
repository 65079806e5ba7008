// End-to-end test of the page against hostile but realistic input (issues
// "Reliability" I and II): lcl_command called with things that are not
// strings, link queries of 12,500 unknown keys or one key of 1 MB, a
// 2000-centre policy file imported in slices while the page keeps answering,
// three files the CLI refuses refused with the CLI's messages, and a soak of
// learning (40 s and 60 iterations) in which the page's and learning worker
// 0's wasm heaps in use and the JS heap do not grow after warm-up (the
// walker's 64th stride). No check asserts a wall-clock time (a loaded
// machine must not fail them): the import's timings are figures, measured
// by scripts/bench_page.sh --import.
//
//   node tests/e2e/robust_e2e.cjs http://127.0.0.1:PORT/ OUT_DIR
'use strict';

const fs = require('fs');
const { chromium } = require('../../node_modules/playwright-core');
const path = require('path');
const {
  makeChecker, status, waitStatus, clickLayout, newPage, writeFigures,
} = require('./lib.cjs');
const { bigPolicy, importPolicy } = require('./big_policy.cjs');

const [base, outDir] = process.argv.slice(2);
if (!base || !outDir) {
  console.error('usage: node tests/e2e/robust_e2e.cjs BASE_URL OUT_DIR');
  process.exit(2);
}
fs.mkdirSync(outDir, { recursive: true });
const counts = makeChecker();
const { check } = counts;
const figures = {};
const SOAK_MS = Number(process.env.LCL_SOAK_MS || 40000);
// Samples (one each 2 s) a soak needs while learning, for its slopes.
const MIN_SOAK_SAMPLES = 10;
// Iterations a soak lasts at least, unless it reaches SOAK_MAX_MS.
const SOAK_ITERATIONS = 60;
const SOAK_MAX_MS = 180000;
// The most a wasm heap in use may grow over the soak, at its measured slope:
// a leak of 137 bytes an iteration over 60 iterations.
const SOAK_HEAP_GROWTH = 8 * 1024;
/// Strides after which the walker's kept footprints and heel strikes are at their caps.
const WARM_STRIDES = 64;

async function commandsThatAreNotStrings(browser, errors) {
  const { page, context } = await newPage(browser, base + '?mode=lab', errors);
  const answers = await page.evaluate(() => {
    const out = [];
    for (const v of [123, true, { action: 'learn' }, undefined, null, ['x']]) {
      try {
        out.push(String(window.wasmBindings.lcl_command(v)));
      } catch (e) {
        out.push(`threw ${e}`);
      }
    }
    return out;
  });
  check(answers.every((a) => a.startsWith('lcl_command expects a JSON string')),
    'lcl_command with a number, a boolean, an object, undefined, null or an array answers with a message',
    answers.join(' | '));
  const s = await status(page);
  check(s.ready && s.error === null, 'the page keeps running after them', s.error);
  await context.close();
}

async function hugeQueries(browser, errors) {
  const many = '?' + Array.from({ length: 12500 }, (_, i) => `k${i}=1`).join('&');
  const oneKey = '?' + 'x'.repeat(1 << 20) + '=1';
  for (const [what, q] of [['12,500 unknown keys', many], ['a key of 1 MB', oneKey]]) {
    // The test server refuses request lines over 64 KiB: the page itself is
    // fetched from the plain URL, so location.search still holds the long query.
    const context = await browser.newContext({ viewport: { width: 1400, height: 1000 } });
    await context.route((url) => url.href.length > 4096, async (route) => {
      const response = await route.fetch({ url: base });
      await route.fulfill({ response });
    });
    const page = await context.newPage();
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('pageerror', (e) => errors.push(String(e)));
    await page.goto(base + q);
    await page.waitForFunction(() => window.wasmBindings && JSON.parse(window.wasmBindings.lcl_status()).ready,
      null, { timeout: 60000 });
    const s = await status(page);
    check(typeof s.notice === 'string' && s.notice.length < 700,
      `a link with ${what} gives a short notice`, `${s.notice ? s.notice.length : 'no'} characters`);
    figures[`notice_chars_${what.replace(/[^a-z0-9]+/gi, '_')}`] = s.notice ? s.notice.length : null;
    await context.close();
  }
}

async function bigImportStaysResponsive(browser, errors) {
  const { page, context } = await newPage(browser, base + '?mode=lab&workers=0', errors);
  await clickLayout(page, check, 'files_header');
  await waitStatus(page, check, 'files section opens', 5000, (x) => x.layout.import_policy_button !== undefined);
  const seen = await importPolicy(page, clickLayout, check, 'big.json', bigPolicy(2000));
  check(seen.note !== null && seen.note.startsWith('loaded big.json'), 'a 2000-centre policy file is imported', JSON.stringify(seen));
  // The page drew frames while the file was read, parsed and taken in: it
  // was not held for the whole import.
  check(seen.frames !== null && seen.frames >= 2, 'the import spans frames (it runs in slices)', `${seen.frames} frames`);
  check(seen.answered === seen.polls, 'lcl_status() answered every poll during the import', `${seen.answered} of ${seen.polls}`);
  const before = (await status(page)).frames;
  await page.waitForTimeout(1000);
  const after = await status(page);
  check(after.frames > before && after.error === null, 'the page keeps drawing after the import', `${before} → ${after.frames} frames, error ${after.error}`);
  figures.import_2000_centres_ms = seen.ms;
  figures.import_2000_centres_frames = seen.frames;
  figures.import_2000_centres_longest_frame_work_ms = seen.workMax;
  figures.import_2000_centres_longest_status_poll_ms = seen.longestPollMs;
  await context.close();
}

// Files the CLI refuses (tests/e2e/refused; tests/cli_files.rs checks the
// CLI's messages against messages.json) are refused by the page with the
// same message, and the page goes on.
async function refusedFilesAsTheCli(browser, errors) {
  const dir = path.join(__dirname, 'refused');
  const messages = JSON.parse(fs.readFileSync(path.join(dir, 'messages.json'), 'utf8'));
  const { page, context } = await newPage(browser, base + '?mode=lab&workers=0', errors);
  await clickLayout(page, check, 'files_header');
  await waitStatus(page, check, 'files section opens', 5000, (x) => x.layout.import_policy_button !== undefined);
  for (const [name, message] of Object.entries(messages)) {
    const text = fs.readFileSync(path.join(dir, name), 'utf8');
    const seen = await importPolicy(page, clickLayout, check, name, text);
    const expected = `could not load ${name}: ${message}`;
    check(seen.note === expected, `the page refuses ${name} with the CLI's message`, `${seen.note} | expected ${expected}`);
  }
  const s = await status(page);
  check(s.ready && s.error === null, 'the page keeps running after the refused files', s.error);
  await context.close();
}

// A wasm heap's growth in bytes an iteration: the floor of each three
// samples in a row, then the median slope of the floors' pairs at least half
// the soak apart (Theil–Sen). A page's sample, taken at a frame's end, may
// also hold that frame's drawing: 25–70 KB more in 11 of 75 samples, never
// less; the floors drop them unless three come in a row.
function heapGrowth(xs, key) {
  const floors = [];
  for (let i = 0; i + 3 <= xs.length; i++) {
    const w = xs.slice(i, i + 3).filter((x) => x[key] > 0);
    if (w.length === 3) floors.push(w.reduce((m, x) => (x[key] < m[key] ? x : m)));
  }
  const slopes = [];
  const gap = Math.floor(floors.length / 2);
  for (let i = 0; i + gap < floors.length; i++) {
    for (let j = i + gap; j < floors.length; j++) {
      const di = floors[j].iteration - floors[i].iteration;
      if (gap > 0 && di > 0) slopes.push((floors[j][key] - floors[i][key]) / di);
    }
  }
  slopes.sort((p, q) => p - q);
  return {
    perIteration: slopes.length ? slopes[slopes.length >> 1] : null,
    from: xs[0][key], to: xs[xs.length - 1][key],
  };
}

async function soak(errors) {
  const browser = await chromium.launch({
    executablePath: '/usr/bin/chromium',
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync',
      '--enable-precise-memory-info', '--js-flags=--expose-gc'],
  });
  // The page's largest batch and four trials, so its most iterations (500)
  // outlast the soak (one trial of batches of 1000 ran 8 iterations a second
  // on an idle machine and finished within the soak). A trial reserves its
  // returns when it starts (and in the page its learning curve), so after
  // warm-up any growth of a wasm heap in use is something kept per
  // iteration; only samples taken while the run still learns are compared
  // (a run's end keeps its curve). On the phone's screen one plot shows, not the learning curve:
  // drawing a curve that grows by a point an iteration needs more memory as
  // it grows (seen: +1.2 MB over 450 iterations at 1400 × 1000, flat from
  // iteration 46 to 308 at 390 × 844), which is not state kept.
  const { page, context } = await newPage(browser, base + '?case=slope-modified&param=pf&batch=1000&iterations=500&trials=4&autostart=learn', errors,
    { width: 390, height: 844 });
  // Warm-up: the walker's footprints and heel strikes grow by one a stride
  // up to 64 each (`MAX_FOOTPRINTS`, `MAX_HEEL_STRIKES`), so the soak
  // measures from the 64th stride since the walker's last start.
  await waitStatus(page, check, 'soak: learning starts', 90000, (x) => x.learning && x.iteration >= 2);
  await waitStatus(page, check, 'soak: the walker\'s histories are full', 180000,
    (x) => x.learning && x.walker.steps >= WARM_STRIDES, () => 1000);
  const sample = async () => {
    const s = await status(page);
    const heap = await page.evaluate(() => { if (window.gc) window.gc(); return performance.memory.usedJSHeapSize; });
    return {
      t: Date.now(), wasm: s.wasm_memory_bytes, page: s.wasm_heap_bytes, worker: s.learn_worker_heap_bytes,
      heap, iteration: s.iteration, learning: s.learning, workers: s.workers, note: s.workers_note,
    };
  };
  const samples = [];
  const t0 = Date.now();
  // 40 s, and on a slow machine until 60 iterations (at most 180 s), so a
  // leak's bytes an iteration are caught the same.
  const enough = () => samples.length > 0 && samples[samples.length - 1].iteration - samples[0].iteration >= SOAK_ITERATIONS;
  while (Date.now() - t0 < SOAK_MS || (!enough() && Date.now() - t0 < SOAK_MAX_MS)) {
    await page.waitForTimeout(2000);
    samples.push(await sample());
    if (!samples[samples.length - 1].learning) break;
  }
  const warm = samples.filter((x) => x.learning);
  check(warm.length >= MIN_SOAK_SAMPLES && samples[samples.length - 1].learning, 'soak: the run outlasts the soak',
    `${warm.length} samples while learning, of ${samples.length} (at least ${MIN_SOAK_SAMPLES} needed)`);
  if (warm.length < MIN_SOAK_SAMPLES) {
    await context.close();
    await browser.close();
    return;
  }
  const first = warm[0];
  const last = warm[warm.length - 1];
  const iterations = last.iteration - first.iteration;
  const minHeap = (xs) => Math.min(...xs.map((x) => x.heap));
  const early = minHeap(warm.slice(0, 3));
  const late = minHeap(warm.slice(-3));
  const pageGrowth = heapGrowth(warm, 'page');
  const workerGrowth = heapGrowth(warm, 'worker');
  figures.soak = {
    seconds: Math.round((last.t - t0) / 1000), iterations,
    page_heap_in_use_bytes: [first.page, last.page], page_heap_bytes_per_iteration: pageGrowth.perIteration,
    worker_heap_in_use_bytes: [first.worker, last.worker], worker_heap_bytes_per_iteration: workerGrowth.perIteration,
    wasm_bytes: [first.wasm, last.wasm], js_heap_bytes: [early, late],
  };
  check(iterations > 0, 'soak: learning ran all along', `${first.iteration} → ${last.iteration}`);
  const floor = iterations > 0 ? Math.ceil(SOAK_HEAP_GROWTH / iterations) : null;
  for (const [who, g] of [['page', pageGrowth], ['learning worker 0', workerGrowth]]) {
    const slope = g.perIteration === null
      ? `no slope (${last.workers} workers${last.note ? `: ${last.note}` : ''})`
      : `${g.perIteration.toFixed(1)} bytes an iteration`;
    check(g.perIteration !== null && g.perIteration * iterations <= SOAK_HEAP_GROWTH, `soak: ${who}'s wasm heap in use does not grow after warm-up`,
      `${slope} over iterations ${first.iteration} → ${last.iteration} (${g.from} → ${g.to} bytes; a leak of ${floor} bytes an iteration fails)`);
  }
  // Linear memory never shrinks and also grows with fragmentation: at most
  // one step of 256 KiB seen in a soak (a mesh's buffer). Two are allowed;
  // runaway growth is caught.
  check(last.wasm - first.wasm <= 2 * 256 * 1024, 'soak: wasm linear memory does not run away', `${first.wasm} → ${last.wasm} bytes`);
  // After a forced GC the heap's floor may wander by a little; a leak per iteration would not.
  check(late <= early * 1.05 + 512 * 1024, 'soak: the JS heap does not grow after warm-up', `${early} → ${late} bytes`);
  await context.close();
  await browser.close();
}

async function main() {
  const browser = await chromium.launch({
    executablePath: '/usr/bin/chromium',
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
  const errors = [];
  await commandsThatAreNotStrings(browser, errors);
  await hugeQueries(browser, errors);
  await bigImportStaysResponsive(browser, errors);
  await refusedFilesAsTheCli(browser, errors);
  await browser.close();
  await soak(errors);
  check(errors.length === 0, 'no console errors', errors.slice(0, 5).join(' | '));
  writeFigures(outDir, 'robust', figures);
  console.log(`figures: ${JSON.stringify(figures)}`);
  if (counts.failures > 0) {
    console.error(`${counts.failures} robustness e2e check(s) failed`);
    process.exit(1);
  }
  console.log('all robustness e2e checks passed');
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
