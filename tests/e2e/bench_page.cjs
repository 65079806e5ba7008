// Benchmark of the page's own work per frame (`work_ms_p95`) while a web
// worker learns, read as app_e2e reads it, but on a fresh browser each run
// (nothing cached, as on a first visit) and over several windows:
//
//   node tests/e2e/bench_page.cjs BASE_URL [--runs N] [--windows W] [--cpu-slowdown R] [--query Q] [--own-core] [--refit]
//
// Each run opens the lab default learning (1400 × 1000, `batch=1000`), waits
// for iteration 5, then reads W consecutive 120-frame windows of
// lcl_status(). `--cpu-slowdown` has Chromium slow the page's CPU by R
// (DevTools' CPU throttling), a stand-in for a slower machine. `--own-core`
// (Linux, 2 or more cores) gives the page's main thread core 0 to itself and
// every other browser thread (the learning worker, the software GPU, the
// rest) the others, as on a machine whose worker and GPU do not take the main
// thread's core: it separates the page's own work from the machine's
// contention. `--refit` instead opens the lab idle, asks for a fit (which
// runs in a worker) and reads the 120-frame window that ends 30 frames after
// the fit is done: it holds the fit, the page taking its result, and the
// frames before. Prints one line a run and, last, a JSON summary line.
//
// DevTools' throttling slows the main thread by a signal every 200 µs whose
// handler busy-waits (Chromium's `ThreadCPUThrottler`), so a throttled main
// thread takes most of a core even when the page is idle; on a 2-core
// machine it then shares the cores with the worker and the software GPU,
// which stretches its frames. `--own-core` separates the two.
'use strict';

const fs = require('fs');
const lib = require('./lib.cjs');

const USAGE = 'usage: node tests/e2e/bench_page.cjs BASE_URL [--runs N] [--windows W] [--cpu-slowdown R] [--query Q] '
  + '[--own-core] [--refit]';
const DEFAULT_QUERY = '?mode=lab&autostart=learn&batch=1000&iterations=500';

/// The options, or a message saying what is wrong with them.
function parseArgs(argv) {
  const opts = { base: null, runs: 5, windows: 3, slowdown: 1, query: DEFAULT_QUERY, ownCore: false, refit: false };
  const numeric = { '--runs': ['runs', 1, 100], '--windows': ['windows', 1, 20], '--cpu-slowdown': ['slowdown', 1, 20] };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (numeric[a]) {
      const [key, lo, hi] = numeric[a];
      const v = Number(argv[++i]);
      if (!Number.isFinite(v) || v < lo || v > hi || (key !== 'slowdown' && !Number.isInteger(v))) {
        return { error: `${a} takes ${key === 'slowdown' ? 'a number' : 'a whole number'} from ${lo} to ${hi}, not ${argv[i]}` };
      }
      opts[key] = v;
    } else if (a === '--own-core') {
      opts.ownCore = true;
    } else if (a === '--refit') {
      opts.refit = true;
    } else if (a === '--query') {
      opts.query = argv[++i] || '';
    } else if (!a.startsWith('--') && opts.base === null) {
      opts.base = a;
    } else {
      return { error: `unknown argument ${a}` };
    }
  }
  return opts.base ? opts : { error: 'BASE_URL is missing' };
}

/// Pins every thread of every Chromium process: a renderer's main thread
/// (its thread id is the process id) to core 0, every other thread to the
/// rest. Threads started later are pinned at the next call.
function pinMainThread() {
  const cores = require('os').cpus().length;
  if (process.platform !== 'linux' || cores < 2) throw new Error('--own-core needs Linux and 2 or more cores');
  const { execFileSync } = require('child_process');
  const pids = execFileSync('pgrep', ['-f', 'chromium'], { encoding: 'utf8' }).trim().split('\n').filter(Boolean);
  let mains = 0;
  for (const pid of pids) {
    const renderer = fs.existsSync(`/proc/${pid}/cmdline`)
      && fs.readFileSync(`/proc/${pid}/cmdline`, 'utf8').includes('--type=renderer');
    let tids = [];
    try { tids = fs.readdirSync(`/proc/${pid}/task`); } catch (e) { continue; }
    for (const tid of tids) {
      const main = renderer && tid === pid;
      mains += main ? 1 : 0;
      try {
        execFileSync('taskset', ['-p', '-c', main ? '0' : `1-${cores - 1}`, tid], { stdio: 'ignore' });
      } catch (e) { /* the thread ended */ }
    }
  }
  if (mains === 0) throw new Error('--own-core found no renderer');
}

/// One fresh browser: the p95 of each window, or null if a window was not all learning.
async function oneRun(opts, check) {
  const browser = await lib.launch();
  try {
    const context = await browser.newContext({ viewport: { width: 1400, height: 1000 } });
    const page = await context.newPage();
    if (opts.slowdown > 1) {
      const cdp = await context.newCDPSession(page);
      await cdp.send('Emulation.setCPUThrottlingRate', { rate: opts.slowdown });
    }
    await page.goto(opts.base + opts.query);
    await page.waitForFunction(() => window.wasmBindings && JSON.parse(window.wasmBindings.lcl_status()).ready === true,
      null, { timeout: 60000 });
    if (opts.refit) return [await refitWindow(page, opts, check)].filter((x) => x !== null);
    let w = await lib.waitStatus(page, check, 'iteration 5', 120000, (s) => s.iteration >= 5);
    const p95s = [];
    for (let i = 0; w.ok && i < opts.windows; i++) {
      if (opts.ownCore) pinMainThread();
      w = await lib.waitFrames(page, check, `window ${i + 1}`, w.s.frames + 120, 120000);
      const learning = w.ok && w.s.learning && w.s.workers >= 1 && w.s.workers_note === null;
      if (!check(learning, `window ${i + 1} all learning in a worker`, JSON.stringify(w.s).slice(0, 200))) break;
      p95s.push(w.s.work_ms_p95);
    }
    return p95s.length === opts.windows ? p95s : null;
  } finally {
    await browser.close();
  }
}

/// `--refit`: the p95 of the 120 frames that end 30 frames after a fit in a worker is done.
async function refitWindow(page, opts, check) {
  let w = await lib.waitFrames(page, check, 'idle frames', 120, 120000);
  if (opts.ownCore) pinMainThread();
  const start = w.ok ? await lib.status(page) : null;
  // A new slope: the fit scans the new model's basin, then fits.
  const asked = start && (await lib.command(page, { set: { slope: 0.02 } })) === 'ok'
    && (await lib.command(page, { action: 'fit' })) === 'ok';
  if (!check(asked, 'slope and fit commands accepted')) return null;
  w = await lib.waitStatus(page, check, 'fit started', 30000, (s) => s.fitting !== null, () => 20);
  if (w.ok) w = await lib.waitStatus(page, check, 'fit done', 120000, (s) => s.fitting === null);
  if (!w.ok) return null;
  const done = w.s;
  w = await lib.waitFrames(page, check, 'after the fit', done.frames + 30, 120000);
  if (!check(w.ok && done.workers_note === null && done.error === null, 'the fit ran without a worker note or error',
    JSON.stringify(done).slice(0, 200))) return null;
  // The status is polled, so the count is a few frames long.
  const spans = done.frames - start.frames;
  if (!check(spans <= 90, 'the fit lies inside the window read', `${spans} frames`)) return null;
  console.log(`  fit: at most ${spans} frames, work_ms_max ${w.s.work_ms_max.toFixed(1)}`);
  return w.s.work_ms_p95;
}

function summary(values) {
  const v = [...values].sort((a, b) => a - b);
  const round = (x) => Math.round(x * 100) / 100;
  return {
    n: v.length,
    median: v.length ? round(v[Math.floor(v.length / 2)]) : null,
    max: v.length ? round(v[v.length - 1]) : null,
    over_4_ms: v.filter((x) => x > 4).length,
    over_8_ms: v.filter((x) => x > 8).length,
  };
}

async function main() {
  const opts = parseArgs(process.argv.slice(2));
  if (opts.error) {
    console.error(`${opts.error}\n${USAGE}`);
    process.exit(2);
  }
  const checker = lib.makeChecker();
  const quiet = (ok, what, detail) => (ok ? true : checker.check(ok, what, detail));
  if (opts.slowdown > 1 && !opts.ownCore && require('os').cpus().length <= 2) {
    console.error('bench_page: note: on 2 cores the throttled main thread shares them with the worker and GPU; '
      + 'see --own-core');
  }
  const first = [], later = [];
  for (let r = 0; r < opts.runs; r++) {
    const p95s = await oneRun(opts, quiet);
    if (!p95s) continue;
    console.log(`run ${r + 1}: work_ms_p95 ${p95s.map((x) => x.toFixed(1)).join(' ')}`);
    first.push(p95s[0]);
    later.push(...p95s.slice(1));
  }
  console.log(JSON.stringify({
    cpu_slowdown: opts.slowdown,
    runs_read: first.length,
    first_window_work_ms_p95: summary(first),
    later_windows_work_ms_p95: summary(later),
  }));
  process.exit(checker.failures === 0 && first.length === opts.runs ? 0 : 1);
}

main().catch((e) => {
  console.error(`bench_page: ${e.message || e}`);
  process.exit(1);
});
