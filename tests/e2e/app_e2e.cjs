// End-to-end test of the browser app's lab (the full dashboard, `?mode=lab`):
// Node + playwright-core driving Debian's Chromium against the
// `trunk build --release` output served on 127.0.0.1. The lessons, every
// screen size and hostile input are in lessons_e2e.cjs and robust_e2e.cjs.
//
//   node tests/e2e/app_e2e.cjs http://127.0.0.1:PORT/ OUT_DIR
//
// Checks: no console errors; the panels draw (lcl_status().drawn counts > 0
// and screenshot pixels not blank); clicking the Learn button at its layout
// position makes `iteration` grow; keyboard L pauses; a slope change while
// learning pauses it and checks the policy; export/import of the policy
// through the download and the file dialog (a broken file gives a message);
// a bad URL parameter shows the notice; frame_ms_p95 is reported; learning
// runs in web workers by default and gives the same returns as without them.
// Screenshots of every panel go to OUT_DIR; the figures to OUT_DIR/e2e.json.
'use strict';

const fs = require('fs');
const path = require('path');
const lib = require('./lib.cjs');

const [base, outDir] = process.argv.slice(2);
if (!base || !outDir) {
  console.error('usage: node tests/e2e/app_e2e.cjs BASE_URL OUT_DIR');
  process.exit(2);
}
fs.mkdirSync(outDir, { recursive: true });

const figures = {};
const checker = lib.makeChecker();
const { check } = checker;
const { status, command, waitStatus, waitFrames, clickLayout, shot, newPage } = lib.bound(check, outDir);

/// Waits until the last 120 frames (the status' window) were all drawn while
/// learning runs in web workers; that window's status, or null.
async function learningWindow(page, what) {
  const f0 = (await status(page)).frames;
  const w = await waitFrames(page, `120 frames of ${what}`, f0 + 120, 120000);
  const ok = w.ok && w.s.learning && w.s.workers >= 1 && w.s.workers_note === null;
  return check(ok, `${what} all through the status window`, ok ? `work_ms_p95 ${w.s.work_ms_p95}` : JSON.stringify(w.s).slice(0, 300)) ? w.s : null;
}

/// The energy, torque and (θ, φ) plots are repainted from their last shapes
/// while unchanged, their moving parts painted over them; while the pointer is
/// over one, egui_plot draws it whole. With the walker paused, both must give
/// the same pixels. Over the y axis' tick labels a plot is drawn whole but
/// shows no crosshair.
async function cachedPlotsCheck(page, what = '') {
  await clickLayout(page, 'play_button');
  const paused = await waitStatus(page, 'the play button pauses the walker', 5000, (x) => !x.playing);
  if (!paused.ok) return;
  await comparePlotDrawings(page, what);
  await clickLayout(page, 'play_button');
  await waitStatus(page, 'the play button resumes the walker', 5000, (x) => x.playing);
}

/// The first time a plot is shown egui_plot sizes its axes without knowing
/// its tick labels; the cache must not keep that drawing. On a phone the
/// energy plot first appears when its tab is chosen, with the walker paused.
async function firstDrawingCheck(browser, base, errors) {
  const context = await browser.newContext({ viewport: { width: 390, height: 844 } });
  const page = await context.newPage();
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(base + '?mode=lab');
  await page.waitForFunction(() => window.wasmBindings && JSON.parse(window.wasmBindings.lcl_status()).ready === true);
  await clickLayout(page, 'play_button');
  const paused = await waitStatus(page, 'the phone\'s walker pauses', 5000, (x) => !x.playing);
  if (paused.ok && await clickLayout(page, 'tab_energy_plot')) {
    await waitStatus(page, 'the energy tab is shown', 5000, (x) => Array.isArray(x.layout.energy_plot));
    await page.mouse.move(5, 5);
    await page.waitForTimeout(800);
    await comparePlotDrawings(page, ', shown first on a phone');
  }
  await context.close();
}

/// Screenshots the energy plot repainted from the cache (pointer away) and
/// drawn whole (pointer over its y axis); the two must be the same pixels.
async function comparePlotDrawings(page, what) {
  const s = await status(page);
  const { energy_plot: energy, walker } = s.layout;
  if (!check(Array.isArray(energy) && Array.isArray(walker), 'layout has the energy plot and the walker',
    JSON.stringify(Object.keys(s.layout)))) return;
  const clip = { x: energy[0], y: energy[1], width: energy[2], height: energy[3] };
  await page.mouse.move(walker[0] + 10, walker[1] + 10);
  await page.waitForTimeout(400);
  const cached = await page.screenshot({ clip });
  await page.mouse.move(energy[0] + 12, energy[1] + 0.45 * energy[3]);
  await page.waitForTimeout(400);
  const whole = await page.screenshot({ clip });
  await page.mouse.move(walker[0] + 10, walker[1] + 10);
  check(whole.equals(cached), `a cached plot repaints the pixels egui_plot draws${what}`,
    `${whole.length} and ${cached.length} bytes of PNG`);
  if (!whole.equals(cached)) {
    fs.writeFileSync(path.join(outDir, `plot-whole${what ? '-first' : ''}.png`), whole);
    fs.writeFileSync(path.join(outDir, `plot-cached${what ? '-first' : ''}.png`), cached);
  }
}

async function main() {
  const browser = await lib.launch();
  const errors = [];
  const { page, context, readyMs } = await newPage(browser, base + '?mode=lab', errors);
  figures.ready_seen_by_playwright_ms = readyMs;
  check(readyMs <= 15000, 'first frame', `${readyMs} ms`);
  await page.waitForTimeout(1500);

  let s = await status(page);
  // The app's own record: performance.now() at the end of its first frame.
  check(typeof s.first_frame_ms === 'number', 'first_frame_ms reported', s.first_frame_ms);
  figures.first_frame_ms = s.first_frame_ms;
  check(s.error === null, 'no error at start', s.error);
  check(s.notice === null, 'no notice without URL parameters', s.notice);
  check(s.drawn.trail_points > 0, 'the phase plot draws the walker trail', s.drawn.trail_points);
  check(s.walker.steps > 0 || s.walker.time > 0, 'the walker moves', JSON.stringify(s.walker));
  await shot(browser, page, 'page-passive');
  await cachedPlotsCheck(page);
  await firstDrawingCheck(browser, base, errors);

  // Learn: click the button where the app drew it. Without a policy it fits first.
  await clickLayout(page, 'learn_button');
  let w = await waitStatus(page, 'clicking Learn starts learning', 60000, (x) => x.learning);
  if (w.ok) check(true, 'clicking Learn starts learning', `after ${w.ms} ms (fit included)`);
  w = await waitStatus(page, 'iteration grows', 120000, (x) => x.iteration >= 2);
  s = w.s;
  if (w.ok) check(true, 'iteration grows', `${s.iteration} iterations`);
  check(s.param === 'pf', 'the default form is PF', s.param);
  // The overlay of a new basis is built in slices of the frames (1 ms each),
  // so it may appear a little after learning has started.
  const drawnOverlay = await waitStatus(page, 'τ(q) arrows and ψ contours drawn', 20000,
    (x) => x.drawn.phase_arrows > 0 && x.drawn.contour_lines > 0);
  if (drawnOverlay.ok) {
    check(true, 'τ(q) arrows drawn', drawnOverlay.s.drawn.phase_arrows);
    check(true, 'ψ contours drawn', `${drawnOverlay.s.drawn.contour_lines} after ${drawnOverlay.ms} ms`);
    figures.overlay_after_learning_started_ms = drawnOverlay.ms;
  }
  check(s.drawn.curve_points > 0, 'learning curve drawn', s.drawn.curve_points);
  check(typeof s.frame_ms_p95 === 'number', 'frame_ms_p95 reported', s.frame_ms_p95);
  check(typeof s.power_iteration_ms === 'number', 'power_iteration_ms reported', s.power_iteration_ms);
  figures.frame_ms_p95_learning_headless = s.frame_ms_p95;
  figures.work_ms_p95_learning = s.work_ms_p95;
  figures.power_iteration_ms_in_page = s.power_iteration_ms;
  figures.iterations_after_start = s.iteration;

  // Keyboard L pauses learning (the canvas has the focus after the click).
  await page.keyboard.press('l');
  w = await waitStatus(page, 'key L pauses learning', 5000, (x) => !x.learning);
  if (w.ok) check(true, 'key L pauses learning');
  await page.keyboard.press('l');
  w = await waitStatus(page, 'key L resumes learning', 5000, (x) => x.learning);
  if (w.ok) check(true, 'key L resumes learning');


  // The ψ heatmap layer.
  await clickLayout(page, 'heatmap_checkbox');
  w = await waitStatus(page, 'ψ heatmap drawn', 5000, (x) => x.drawn.heatmap_tiles > 0);
  if (w.ok) check(true, 'ψ heatmap drawn', `${w.s.drawn.heatmap_tiles} tiles`);

  // Screenshots of every panel.
  s = await status(page);
  for (const name of ['walker', 'controls', 'plots', 'phase_plot', 'energy_plot', 'torque_plot', 'learning_plot']) {
    if (check(s.layout[name] !== undefined, `layout has ${name}`)) await shot(browser, page, `panel-${name}`, s.layout[name]);
  }
  await shot(browser, page, 'page-learning');
  for (const section of ['basin', 'gait', 'table', 'files', 'diagnostics']) {
    await clickLayout(page, `${section}_header`);
    const o = await waitStatus(page, `${section} section opens`, 5000, (x) => x.layout[section] !== undefined);
    // Let the opening animation finish, then take the section where it is now.
    await page.waitForTimeout(800);
    const r = (await status(page)).layout[section];
    if (o.ok && check(r !== undefined, `${section} section stays open`)) await shot(browser, page, `section-${section}`, r);
    await clickLayout(page, `${section}_header`);
    await page.waitForTimeout(300);
  }

  // Export the policy via the browser download.
  await clickLayout(page, 'files_header');
  await waitStatus(page, 'files section opens', 5000, (x) => x.layout.export_policy_button !== undefined);
  const [download] = await Promise.all([
    page.waitForEvent('download', { timeout: 10000 }),
    clickLayout(page, 'export_policy_button'),
  ]);
  const policyPath = path.join(outDir, download.suggestedFilename());
  await download.saveAs(policyPath);
  const policy = JSON.parse(fs.readFileSync(policyPath, 'utf8'));
  check(policy.format === 'limit-cycle-lab/policy', 'exported policy file', download.suggestedFilename());
  check(policy.provenance && policy.provenance.crate_version && policy.provenance.learning
    && policy.provenance.learning.seed !== undefined && policy.provenance.rbf,
    'the export carries provenance (seed, settings, RBF, crate version)', JSON.stringify(policy.provenance).slice(0, 120));

  // Import: a broken file gives a message, the exported one loads.
  const importFile = async (name, text) => {
    const [chooser] = await Promise.all([
      page.waitForEvent('filechooser', { timeout: 10000 }),
      clickLayout(page, 'import_policy_button'),
    ]);
    await chooser.setFiles({ name, mimeType: 'application/json', buffer: Buffer.from(text) });
    return waitStatus(page, `import ${name} answered`, 10000, (x) => x.file_note && x.file_note.includes(name));
  };
  w = await importFile('broken.json', '{"format":"limit-cycle-lab/policy","version":1,');
  if (w.ok) check(w.s.file_note.startsWith('could not load broken.json'), 'a broken file gives a clear message', w.s.file_note);
  const wrongField = JSON.stringify({ ...policy, radius_scale: -1 });
  w = await importFile('wrong.json', wrongField);
  if (w.ok) check(w.s.file_note.includes('radius_scale'), 'the message names the wrong field', w.s.file_note);
  w = await importFile('good.json', fs.readFileSync(policyPath, 'utf8'));
  if (w.ok) check(w.s.file_note.startsWith('loaded good.json'), 'the exported policy loads back', w.s.file_note);
  check(w.s.earlier_runs >= 1, 'the replaced learning run is kept', w.s.earlier_runs);

  // A slope change while learning pauses it and checks the policy.
  check((await command(page, { action: 'learn' })) === 'ok', 'learn command accepted');
  await waitStatus(page, 'learning again', 20000, (x) => x.learning);
  check((await command(page, { set: { slope: 0.002 } })) === 'ok', 'slope command accepted');
  w = await waitStatus(page, 'model change checked', 10000, (x) => x.model_change && x.model_change !== 'pending');
  if (w.ok) {
    check(!w.s.learning, 'changing the slope paused learning', w.s.learning);
    check(['walks', 'falls'].includes(w.s.model_change), 'the app says whether the policy still walks', w.s.model_change);
  }
  check((await command(page, { set: { slope: 5 } })).includes('slope'), 'an out-of-range command is refused with a message');
  await shot(browser, page, 'page-model-change');
  figures.frame_ms_p95_end_headless = (await status(page)).frame_ms_p95;
  // One page at a time from here: background pages would share the 2 cores.
  await context.close();

  // A bad URL parameter shows the notice, and the page still runs.
  const bad = await newPage(browser, base + '?slope=banana&case=nope&param=pf&seed=99999999999&r_step=1e9', errors);
  await bad.page.waitForTimeout(1000);
  s = await status(bad.page);
  check(typeof s.notice === 'string' && s.notice.includes('slope') && s.notice.includes('case'),
    'a bad URL parameter shows the notice', s.notice);
  // Values the panel's fields could not hold are refused too, not clamped later.
  check(typeof s.notice === 'string' && s.notice.includes('seed') && s.notice.includes('r_step'),
    'a seed or weight beyond the panel range is in the notice', s.notice);
  check(s.error === null, 'the page runs on defaults', s.error);
  await shot(browser, bad.page, 'page-bad-url');
  await bad.context.close();

  // A share link carries the whole state: opening it gives the same settings.
  const link = base + '?case=mass-modified&param=unconstrained&seed=3&variance=1e-9&variance_end=2e-14'
    + '&reward=paper&r_step=2&batch=20&elite=5&iterations=4&horizon=6&trials=2&autostart=learn';
  const shared = await newPage(browser, link, errors);
  w = await waitStatus(shared.page, 'share link with autostart learns', 90000, (x) => x.iteration >= 1);
  s = w.s;
  check(s.notice === null, 'a full share link gives no notice', s.notice);
  check(s.case === 'mass-modified' && s.param === 'unconstrained' && s.variance === 1e-9 && s.trials === 2,
    'the share link sets case, form, variance and trials', `${s.case} ${s.param} ${s.variance} ${s.trials}`);
  for (const kv of ['seed=3', 'variance_end=2e-14', 'reward=paper', 'r_step=2', 'batch=20', 'elite=5', 'iterations=4', 'horizon=6', 'trials=2']) {
    check(s.share_link.includes(kv), `the app's share link keeps ${kv}`, s.share_link);
  }
  await shot(browser, shared.page, 'page-share-link-trials');

  // The learning curve of both trials as CSV, through the download, once the
  // 4-iteration run has finished, so the sections above the button no longer change.
  const finished = await waitStatus(shared.page, 'the 4-iteration run finishes', 120000, (x) => x.iteration >= 4 && !x.learning);
  await clickLayout(shared.page, 'files_header');
  await waitStatus(shared.page, 'files section opens', 5000, (x) => x.layout.export_curve_csv_button !== undefined);
  const csvButton = (await status(shared.page)).layout.export_curve_csv_button;
  const [csvDownload] = await Promise.all([
    shared.page.waitForEvent('download', { timeout: 10000 }).catch(async (e) => {
      const x = await status(shared.page);
      throw new Error(`no CSV download: ${e.message}; button at ${JSON.stringify(csvButton)}, now ` +
        `${JSON.stringify(x.layout.export_curve_csv_button)}; file_note ${x.file_note}; ` +
        `error ${x.error}; learning ${x.learning}; frames ${x.frames}; layout ${Object.keys(x.layout).join(',')}`);
    }),
    clickLayout(shared.page, 'export_curve_csv_button'),
  ]);
  const csvPath = path.join(outDir, csvDownload.suggestedFilename());
  await csvDownload.saveAs(csvPath);
  const csvLines = fs.readFileSync(csvPath, 'utf8').split('\n').filter((l) => l && !l.startsWith('#'));
  const it = (await status(shared.page)).iteration;
  check(csvLines[0] === 'iteration,trial,seed,noise_free_return,batch_mean,best_return,mean,std', 'curve CSV header', csvLines[0]);
  check(csvLines.some((l) => l.split(',')[1] === '1' && l.split(',')[2] === '4'), 'the CSV has trial 1 with seed 3 + 1', csvLines.slice(0, 3).join(' | '));
  check(csvLines.length - 1 >= 2 * 2, 'the CSV has rows for both trials', `${csvLines.length - 1} rows at iteration ${it}`);

  // A finished run: L starts a new one from the learned policy and keeps the old one.
  if (finished.ok) {
    await shared.page.mouse.click(800, 300);
    await shared.page.keyboard.press('l');
    const again = await waitStatus(shared.page, 'L after a finished run learns more', 10000, (x) => x.learning && x.earlier_runs >= 1);
    if (again.ok) {
      check(again.s.iteration === 0, 'the new run starts at iteration 0 and the finished one is kept', `${again.s.iteration}, ${again.s.earlier_runs} kept`);
      check(again.s.share_link.includes('autostart=learn'), 'while learning, the share link starts learning too', again.s.share_link);
    }
  }
  // Reset policy: back to the fitted policy, the run so far kept; reset all: a fresh page.
  const kept = (await status(shared.page)).earlier_runs;
  check((await command(shared.page, { action: 'reset_policy' })) === 'ok', 'reset_policy accepted');
  w = await waitStatus(shared.page, 'reset policy', 10000, (x) => !x.learning && x.iteration === 0);
  if (w.ok) check(w.s.earlier_runs >= kept && w.s.case === 'mass-modified', 'reset policy keeps the runs and the model', `${w.s.earlier_runs} runs, ${w.s.case}`);
  check((await command(shared.page, { action: 'reset_all' })) === 'ok', 'reset_all accepted');
  w = await waitStatus(shared.page, 'reset all', 10000, (x) => x.case === 'slope-modified' && x.earlier_runs === 0);
  if (w.ok) check(!w.s.learning && w.s.param === 'passive' && w.s.share_link.includes('param=pf') && w.s.share_link.includes('variance_end=1e-13') && !w.s.share_link.includes('autostart'), 'reset all gives a fresh lab: the passive walker on flat ground, default settings', `${w.s.param} ${w.s.share_link}`);
  await shared.context.close();

  // In-page PoWER timing on the benchmark's case (slope-modified, unconstrained,
  // 100 × 10 strides), learning in slices of the page's own frames (workers=0).
  const timed = await newPage(browser, base + '?case=slope-modified&param=unconstrained&autostart=learn&workers=0', errors);
  w = await waitStatus(timed.page, 'benchmark-case learning', 120000, (x) => x.iteration >= 4);
  if (check(w.ok && typeof w.s.power_iteration_ms === 'number', 'in-page PoWER iteration timed', w.s.power_iteration_ms)) {
    figures.power_iteration_ms_in_page_slope_unconstrained = w.s.power_iteration_ms;
    figures.frame_ms_p95_slope_unconstrained_headless = w.s.frame_ms_p95;
    figures.work_ms_p95_slope_unconstrained = w.s.work_ms_p95;
  }
  // "Learn fast, draw less": fewer frames, so less SwiftShader painting competes for the CPU.
  check((await command(timed.page, { set: { fast: true } })) === 'ok', 'fast mode command accepted');
  const it0 = (await status(timed.page)).iteration;
  // The fast budget (45–200 ms) holds more than one iteration here (about 13 ms
  // each), so the app must carry a frame's slice across iteration ends.
  let mostEpisodes = 0;
  w = await waitStatus(timed.page, 'fast-mode learning', 120000, (x) => {
    mostEpisodes = Math.max(mostEpisodes, x.episodes_last_frame || 0);
    return x.iteration >= it0 + 20 || x.iteration >= 30;
  });
  if (check(w.ok, 'learn fast mode runs', `${w.s.iteration} iterations`)) {
    figures.power_iteration_ms_in_page_fast_mode = w.s.power_iteration_ms;
    figures.fast_mode_iterations_per_s = (w.s.iteration - it0) / (w.ms / 1000);
    figures.fast_mode_most_episodes_in_a_frame = mostEpisodes;
    check(mostEpisodes > 101, 'a fast-mode frame spans more than one iteration (batch 100 + 1)',
      `${mostEpisodes} episodes per frame`);
  }
  await timed.context.close();

  // The same learning in web workers (the default), normal and fast mode; a
  // batch of 1000 so that 500 iterations (about 50 s) outlast the status'
  // 120-frame windows (7–10 s each here) with room to spare on a slower machine.
  const worked = await newPage(browser, base + '?case=slope-modified&param=unconstrained&batch=1000&iterations=500&autostart=learn', errors);
  w = await waitStatus(worked.page, 'learning in web workers', 120000, (x) => x.iteration >= 10);
  if (check(w.ok && w.s.workers >= 1 && w.s.workers_note === null, 'learning runs in web workers',
    `${w.s.workers} workers, note ${w.s.workers_note}`)) {
    figures.workers = w.s.workers;
    // This window still holds the page's start and the fit (8 ms slices).
    figures.work_ms_p95_workers_with_fit = w.s.work_ms_p95;
    const steady = await learningWindow(worked.page, 'learning in web workers');
    if (steady) {
      figures.power_iteration_ms_workers = steady.power_iteration_ms;
      figures.frame_ms_p95_workers_headless = steady.frame_ms_p95;
      figures.work_ms_p95_workers = steady.work_ms_p95;
      figures.work_ms_max_workers = steady.work_ms_max;
    }
  }
  check((await command(worked.page, { set: { fast: true } })) === 'ok', 'fast mode command accepted (workers)');
  const wit0 = (await status(worked.page)).iteration;
  w = await waitStatus(worked.page, 'fast-mode learning in web workers', 120000,
    (x) => x.iteration >= wit0 + 40);
  if (check(w.ok, 'fast mode with web workers runs', `${w.s.iteration} iterations`)) {
    figures.power_iteration_ms_workers_fast_mode = w.s.power_iteration_ms;
    figures.workers_fast_mode_iterations_per_s = (w.s.iteration - wit0) / (w.ms / 1000);
    figures.frame_ms_p95_workers_fast_mode_headless = w.s.frame_ms_p95;
  }
  await worked.context.close();

  // The lab's own default (PF on flat ground, slope-modified), learning in a
  // worker: the overlay (ψ contours, τ arrows) is rebuilt as the policy changes.
  const labDefault = await newPage(browser, base + '?mode=lab&autostart=learn&batch=1000&iterations=500', errors);
  w = await waitStatus(labDefault.page, 'the lab default learns in web workers', 120000, (x) => x.iteration >= 5);
  if (w.ok) {
    const steady = await learningWindow(labDefault.page, 'the lab default learning');
    if (steady) {
      figures.work_ms_p95_workers_lab_default = steady.work_ms_p95;
      figures.work_ms_max_workers_lab_default = steady.work_ms_max;
      figures.frame_ms_p95_workers_lab_default_headless = steady.frame_ms_p95;
    }
    // With the ψ heatmap on: one texture made per overlay, not a tile per node each frame.
    await clickLayout(labDefault.page, 'heatmap_checkbox');
    const heat = await waitStatus(labDefault.page, 'ψ heatmap drawn while learning', 5000, (x) => x.drawn.heatmap_tiles > 0);
    const withHeat = heat.ok ? await learningWindow(labDefault.page, 'the lab default learning with the ψ heatmap') : null;
    if (withHeat) figures.work_ms_p95_workers_lab_heatmap = withHeat.work_ms_p95;
  }
  await labDefault.context.close();

  // Web workers learn exactly what the page learns by itself: two trials, five
  // iterations, with two workers and with none; the returns must agree to the bit.
  const finals = [];
  for (const workers of [0, 2]) {
    const q = `?case=slope-modified&param=pf&seed=9&trials=2&iterations=5&autostart=learn&workers=${workers}`;
    const run = await newPage(browser, base + q, errors);
    w = await waitStatus(run.page, `5 iterations with workers=${workers}`, 120000,
      (x) => x.iteration >= 5 && !x.learning);
    finals.push(w.ok ? [w.s.workers, w.s.last_return, w.s.best_return, w.s.workers_note] : null);
    await run.context.close();
  }
  check(finals[0] && finals[1] && finals[0][0] === 0 && finals[1][0] === 2 && finals[1][3] === null,
    'the determinism runs used 0 and 2 workers', JSON.stringify(finals));
  check(finals[0] && finals[1] && finals[0][1] === finals[1][1] && finals[0][2] === finals[1][2],
    'web workers give the same returns as the page alone', JSON.stringify(finals));

  // A worker that fails on its fifth call for a share (after three or four
  // shares of the two trials): the page keeps the iterations it adopted, goes
  // on by itself from there, says so, and ends with the same returns.
  const failing = {};
  // Service workers blocked: page.route does not see what web/sw.js answers.
  failing.context = await browser.newContext({ viewport: { width: 1400, height: 1000 }, serviceWorkers: 'block' });
  failing.page = await failing.context.newPage();
  failing.page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  failing.page.on('pageerror', (e) => errors.push(String(e)));
  const script = fs.readFileSync(path.join(__dirname, '..', '..', 'web', 'learn_worker.js'), 'utf8')
    .replace('const msg = wasm.lcl_worker_compute();',
      "if (--sharesLeft < 0) throw new Error('e2e: the worker stops'); const msg = wasm.lcl_worker_compute();");
  await failing.page.route('**/learn_worker.js', (route) => route.fulfill({
    contentType: 'text/javascript', body: 'let sharesLeft = 4;\n' + script }));
  await failing.page.goto(base + '?case=slope-modified&param=pf&seed=9&trials=2&iterations=5&autostart=learn&workers=1');
  await failing.page.waitForFunction(
    () => window.wasmBindings && JSON.parse(window.wasmBindings.lcl_status()).ready, null, { timeout: 30000 });
  const noted = await waitStatus(failing.page, 'the worker failure noted', 60000, (x) => x.workers_note !== null);
  if (noted.ok) {
    check(noted.s.iteration >= 1, 'iterations the worker completed are kept when it fails',
      `iteration ${noted.s.iteration} when the failure was noted`);
    figures.fallback_from_iteration = noted.s.iteration;
  }
  w = await waitStatus(failing.page, 'learning after a worker failure', 120000,
    (x) => x.iteration >= 5 && !x.learning);
  if (check(w.ok && typeof w.s.workers_note === 'string' && w.s.workers_note.includes('the worker stops') && w.s.workers === 0,
    'a failed worker is reported and the page learns on', `${w.s.workers} workers, note ${w.s.workers_note}`)) {
    check(finals[0] && w.s.last_return === finals[0][1] && w.s.best_return === finals[0][2],
      'after the fallback the returns are the same as without workers', `${w.s.last_return} ${w.s.best_return}`);
  }
  await failing.context.close();

  check(errors.length === 0, 'no console errors', errors.slice(0, 5).join(' | '));
  fs.writeFileSync(path.join(outDir, 'e2e.json'), JSON.stringify(figures, null, 2) + '\n');
  console.log(`figures: ${JSON.stringify(figures)}`);
  await browser.close();
  if (checker.failures > 0) {
    console.error(`${checker.failures} e2e check(s) failed; screenshots in ${outDir}`);
    process.exit(1);
  }
  console.log(`all e2e checks passed; screenshots in ${outDir}`);
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
