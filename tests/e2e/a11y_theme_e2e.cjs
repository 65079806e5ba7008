// End-to-end test of issue 29's page preferences and zoom: the page opens
// light for a browser that prefers light (and dark otherwise), keeps a theme
// set by command across a reload, and is screenshotted light in the lab and
// every lesson; with prefers-reduced-motion the walker waits for Play; the
// browser zooms for Ctrl+wheel (eframe no longer cancels it) while a plain
// wheel stays the page's; a two-finger pinch zooms the page through egui's
// zoom factor; a plot's "data (CSV)" button downloads its table.
//
//   node tests/e2e/a11y_theme_e2e.cjs http://127.0.0.1:PORT/ OUT_DIR
'use strict';

const fs = require('fs');
const lib = require('./lib.cjs');

const [base, outDir] = process.argv.slice(2);
if (!base || !outDir) {
  console.error('usage: node tests/e2e/a11y_theme_e2e.cjs BASE_URL OUT_DIR');
  process.exit(2);
}
fs.mkdirSync(outDir, { recursive: true });
const counts = lib.makeChecker();
const { check } = counts;
const { launch, writeFigures, newPageWith } = lib;
const { status, command, waitStatus, waitFrames, clickLayout, shot } = lib.bound(check, outDir);
const figures = {};
const LESSONS = 7;

/// A light page's mean grey is high, a dark one's low (0–255).
const LIGHT_MEAN = 170;
const DARK_MEAN = 100;

async function themes(browser, errors) {
  const { page, context } = await newPageWith(browser, `${base}?mode=lab`, errors, { colorScheme: 'light' });
  let s = await status(page);
  check(s.theme === 'light', 'a browser that prefers light opens the page light', s.theme);
  await waitFrames(page, 'frames drawn', s.frames + 10, 30000);
  const light = await shot(browser, page, 'theme-light-lab');
  figures.light_lab_mean_grey = Math.round(light.mean);
  check(light.mean > LIGHT_MEAN, 'the light page is light', light.mean.toFixed(0));
  for (let i = 0; i < LESSONS; i += 1) {
    check(await command(page, { set: { lesson: i } }) === 'ok', `lesson ${i + 1} opens`);
    await waitStatus(page, `lesson ${i + 1} shown`, 20000, (t) => t.lesson && t.lesson.index === i);
    s = await status(page);
    await waitFrames(page, `lesson ${i + 1} drawn`, s.frames + 20, 30000);
    await shot(browser, page, `theme-light-lesson-${i}`);
  }
  check(await command(page, { set: { theme: 'dark' } }) === 'ok', '{"set":{"theme":"dark"}} is accepted');
  await waitStatus(page, 'the theme is dark', 10000, (t) => t.theme === 'dark');
  s = await status(page);
  await waitFrames(page, 'dark frames drawn', s.frames + 10, 30000);
  const dark = await shot(browser, page, 'theme-dark-lesson-6');
  figures.dark_lesson_mean_grey = Math.round(dark.mean);
  check(dark.mean < DARK_MEAN, 'the dark page is dark', dark.mean.toFixed(0));
  check(await command(page, { set: { theme: 'blue' } }) !== 'ok', 'an unknown theme is refused');
  // eframe stores the settings when the page unloads.
  await page.reload();
  await page.waitForFunction(() => window.wasmBindings && JSON.parse(window.wasmBindings.lcl_status()).ready,
    null, { timeout: 60000 });
  s = await status(page);
  check(s.theme === 'dark', 'the chosen theme is kept across a reload (over the browser\'s light)', s.theme);
  await context.close();
  const second = await newPageWith(browser, base, errors, { colorScheme: 'dark' });
  s = await status(second.page);
  check(s.theme === 'dark', 'a browser that prefers dark opens the page dark', s.theme);
  await second.context.close();
}

async function reducedMotion(browser, errors) {
  const { page, context } = await newPageWith(browser, `${base}?lesson=0`, errors, { reducedMotion: 'reduce' });
  // A paused page draws only on demand, so this waits on time, not frames.
  await page.waitForTimeout(2000);
  let s = await status(page);
  figures.reduced_motion_walker_time = s.walker.time;
  check(s.reduced_motion && !s.playing && s.walker.time === 0,
    'with prefers-reduced-motion the walker does not start on its own',
    `playing ${s.playing}, t = ${s.walker.time} s`);
  await clickLayout(page, 'play_button');
  const played = await waitStatus(page, 'Play starts the walker', 10000, (t) => t.playing && t.walker.time > 0);
  check(played.ok, 'after Play the walker walks', played.s && `t = ${played.s.walker.time} s`);
  await context.close();
  const normal = await newPageWith(browser, `${base}?lesson=0`, errors, {});
  s = await status(normal.page);
  check(s.playing && !s.reduced_motion, 'without the preference the lesson opens playing');
  await normal.context.close();
}

/// Whether the browser's default was cancelled for a wheel event, without
/// and with Ctrl (a listener on the canvas after eframe's sees it).
async function wheels(browser, errors) {
  const { page, context } = await newPageWith(browser, `${base}?mode=lab`, errors, {});
  await page.evaluate(() => {
    window.lclWheels = [];
    document.getElementById('the_canvas_id').addEventListener('wheel',
      (e) => window.lclWheels.push({ ctrl: e.ctrlKey, prevented: e.defaultPrevented }));
  });
  const s = await status(page);
  const r = s.layout.walker;
  await page.mouse.move(r[0] + r[2] / 2, r[1] + r[3] / 2);
  await page.mouse.wheel(0, 120);
  await page.keyboard.down('Control');
  await page.mouse.wheel(0, -120);
  await page.keyboard.up('Control');
  await page.waitForTimeout(300);
  const seen = await page.evaluate(() => window.lclWheels);
  figures.wheels = seen;
  const plain = seen.find((w) => !w.ctrl);
  const ctrl = seen.find((w) => w.ctrl);
  check(plain && plain.prevented, 'a plain wheel stays the page\'s (default cancelled)', JSON.stringify(seen));
  check(ctrl && !ctrl.prevented, 'Ctrl+wheel reaches the browser, which zooms the page', JSON.stringify(seen));
  const after = await status(page);
  check(after.zoom_factor === 1, 'egui does not zoom as well', after.zoom_factor);
  // The energy plot's table.
  const download = page.waitForEvent('download', { timeout: 15000 }).catch(() => null);
  await clickLayout(page, 'csv_energy_plot');
  const d = await download;
  check(d && d.suggestedFilename() === 'energy.csv', 'the energy plot\'s CSV button downloads energy.csv',
    d && d.suggestedFilename());
  if (d) {
    const text = fs.readFileSync(await d.path(), 'utf8');
    check(text.startsWith('t_s,V_J,T_J,E_J\n') && text.split('\n').length > 10, 'its table has a header and rows',
      text.slice(0, 60));
  }
  await context.close();
}

/// Two fingers spread over the walker, `from` to `to` px from their centre.
async function spread(page, cdp, from, to) {
  const s = await status(page);
  const r = s.layout.walker;
  const [cx, cy] = [r[0] + r[2] / 2, r[1] + r[3] / 2];
  const points = (d) => [{ x: cx - d, y: cy, id: 1 }, { x: cx + d, y: cy, id: 2 }];
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: points(from) });
  const step = (to - from) / 10;
  for (let k = 1; k <= 10; k += 1) {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: points(from + k * step) });
    await page.waitForTimeout(40);
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
}

/// Two fingers spreading over the walker zoom the page as far as they
/// spread (up to a 320 px page); pinching in zooms back out.
async function pinch(browser, errors) {
  const { page, context } = await newPageWith(browser, `${base}?lesson=0`, errors,
    { hasTouch: true, viewport: { width: 1024, height: 768 } });
  const cdp = await context.newCDPSession(page);
  const cap = 1024 / 320;
  await spread(page, cdp, 40, 140);
  const zoomed = await waitStatus(page, 'the pinch zooms', 10000, (t) => t.zoom_factor > 1.2);
  await page.waitForTimeout(500);
  const out = await status(page);
  figures.pinch_zoom_factor = out.zoom_factor;
  check(zoomed.ok && Math.abs(out.zoom_factor - cap) < 0.01,
    'fingers spread 3.5× zoom the page to its cap, a 320 px page', out.zoom_factor);
  await shot(browser, page, 'pinch-zoomed-lesson-0');
  await spread(page, cdp, 140, 70);
  await page.waitForTimeout(500);
  const back = await status(page);
  figures.pinch_back_zoom_factor = back.zoom_factor;
  check(Math.abs(back.zoom_factor - cap / 2) < 0.01, 'fingers brought to half their spread halve the zoom',
    back.zoom_factor);
  await context.close();
}

(async () => {
  const browser = await launch();
  const errors = [];
  try {
    await themes(browser, errors);
    await reducedMotion(browser, errors);
    await wheels(browser, errors);
    await pinch(browser, errors);
  } catch (e) {
    check(false, 'a11y_theme_e2e ran to the end', String(e && e.stack || e));
  } finally {
    await browser.close();
  }
  check(errors.length === 0, 'no console errors', errors.slice(0, 5).join(' | '));
  writeFigures(outDir, 'a11y_theme_e2e', figures);
  console.log(`${counts.failures} failure(s)`);
  process.exit(counts.failures ? 1 : 0);
})();
