// Benchmark of the page's import of a 2000-centre policy file, the figures
// that robust_e2e.cjs only reports (a test asserts no wall-clock time): on a
// fresh browser each run, the time from handing the file to the page to its
// note, the frames it spans, the longest frame's own work in the window that
// holds it, and the longest lcl_status() poll.
//
//   node tests/e2e/bench_import.cjs BASE_URL [--runs N]
//
// Prints one line a run and, last, a JSON summary line (median and max).
'use strict';

const lib = require('./lib.cjs');
const { bigPolicy, importPolicy } = require('./big_policy.cjs');

const USAGE = 'usage: node tests/e2e/bench_import.cjs BASE_URL [--runs N]';

function parseArgs(argv) {
  const opts = { base: null, runs: 5 };
  for (let i = 0; i < argv.length; i++) {
    if (argv[i] === '--runs') {
      const v = Number(argv[++i]);
      if (!Number.isInteger(v) || v < 1 || v > 100) return { error: `--runs takes a whole number from 1 to 100, not ${argv[i]}` };
      opts.runs = v;
    } else if (!argv[i].startsWith('--') && opts.base === null) {
      opts.base = argv[i];
    } else {
      return { error: `unknown argument ${argv[i]}` };
    }
  }
  return opts.base ? opts : { error: 'BASE_URL is missing' };
}

async function oneRun(opts, check) {
  const browser = await lib.launch();
  try {
    const errors = [];
    const { page } = await lib.newPage(browser, opts.base + '?mode=lab&workers=0', errors);
    await lib.clickLayout(page, check, 'files_header');
    await lib.waitStatus(page, check, 'files section opens', 5000, (x) => x.layout.import_policy_button !== undefined);
    const seen = await importPolicy(page, lib.clickLayout, check, 'big.json', bigPolicy(2000));
    return check(seen.note !== null && seen.note.startsWith('loaded'), 'imported', JSON.stringify(seen)) ? seen : null;
  } finally {
    await browser.close();
  }
}

function summary(values) {
  const v = values.filter((x) => typeof x === 'number').sort((a, b) => a - b);
  return { n: v.length, median: v.length ? v[Math.floor(v.length / 2)] : null, max: v.length ? v[v.length - 1] : null };
}

async function main() {
  const opts = parseArgs(process.argv.slice(2));
  if (opts.error) {
    console.error(`${opts.error}\n${USAGE}`);
    process.exit(2);
  }
  const checker = lib.makeChecker();
  const runs = [];
  for (let r = 0; r < opts.runs; r++) {
    const seen = await oneRun(opts, checker.check);
    if (!seen) continue;
    console.log(`run ${r + 1}: ${seen.ms} ms, ${seen.frames} frames, longest frame work ${seen.workMax} ms, longest poll ${seen.longestPollMs} ms`);
    runs.push(seen);
  }
  console.log(JSON.stringify({
    runs_read: runs.length,
    import_ms: summary(runs.map((s) => s.ms)),
    frames_spanned: summary(runs.map((s) => s.frames)),
    longest_frame_work_ms: summary(runs.map((s) => s.workMax)),
    longest_status_poll_ms: summary(runs.map((s) => s.longestPollMs)),
  }));
  process.exit(checker.failures === 0 && runs.length === opts.runs ? 0 : 1);
}

main().catch((e) => {
  console.error(`bench_import: ${e.message || e}`);
  process.exit(1);
});
