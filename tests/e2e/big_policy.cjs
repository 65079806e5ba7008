// A PF policy file of `n` random centres inside the model's reach, for the
// import checks of robust_e2e.cjs and the import benchmark (bench_import.cjs).
'use strict';

function bigPolicy(n) {
  let seed = 12345;
  const rnd = () => { seed = (seed * 1103515245 + 12345) % 2147483648; return seed / 2147483648; };
  const centers = Array.from({ length: n }, () => [-0.6 + 1.2 * rnd(), -1.2 + 2.4 * rnd()]);
  return JSON.stringify({
    format: 'limit-cycle-lab/policy', version: 1, param: 'pf',
    model: { slope: 0.0, foot_mass: 0.001, leg_length: 1.0, hip_mass: 1.0, gravity: 10.0 },
    centers, radius_scale: 5.729577951308232, weights: centers.map(() => 0.0),
    provenance: { case: 'custom' },
  });
}

// Imports `text` as `name` through the lab's "import policy" button (the
// files section must be open), polling lcl_status() every 20 ms until the
// file note names the file (at most `limitMs`, a hang guard). Returns what
// was seen: the frames the import spanned, the polls and how many answered,
// the note, the longest frame's work, and the wall time (a figure only).
async function importPolicy(page, clickLayout, check, name, text, limitMs = 60000) {
  const { status, waitFrames } = require('./lib.cjs');
  // The work window (the last 120 frames) still holds the page's first
  // frames, which lay out every font and panel once: let them leave it, so
  // the longest frame reported is the import's (frames, not a time).
  await waitFrames(page, check, 'the first frames have left the work window', (await status(page)).frames + 121, 120000);
  const [chooser] = await Promise.all([
    page.waitForEvent('filechooser', { timeout: 10000 }),
    clickLayout(page, check, 'import_policy_button'),
  ]);
  const before = await status(page);
  const t0 = Date.now();
  await chooser.setFiles({ name, mimeType: 'application/json', buffer: Buffer.from(text) });
  const seen = { polls: 0, answered: 0, longestPollMs: 0, note: null, frames: null, workMax: null, ms: null };
  while (Date.now() - t0 < limitMs) {
    const t = Date.now();
    seen.polls += 1;
    let s = null;
    try { s = await status(page); seen.answered += 1; } catch (e) { s = null; }
    seen.longestPollMs = Math.max(seen.longestPollMs, Date.now() - t);
    if (s && s.file_note && s.file_note.includes(name)) {
      seen.note = s.file_note;
      seen.frames = s.frames - before.frames;
      seen.workMax = s.work_ms_max;
      seen.ms = Date.now() - t0;
      break;
    }
    await page.waitForTimeout(20);
  }
  return seen;
}

module.exports = { bigPolicy, importPolicy };
