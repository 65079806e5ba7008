// End-to-end test of the screen-reader mirror: the page's accessibility
// tree as Playwright reads it (getByRole), in lesson 1 and in the lab: the
// lesson's heading and text, Back and Next, sliders by name with their value
// and unit, checkboxes; a mirrored control pressed with the keyboard does
// what a click does (and Space on a focused button presses it, not the play
// shortcut); arrow keys move a focused slider; Tab moves through the
// controls in page order and egui's focus follows; Escape gives the keys back
// to the canvas; the polite live region is there; and the mirror shows
// nothing (a screenshot equals one with the mirror taken out).
//
//   node tests/e2e/a11y_e2e.cjs http://127.0.0.1:PORT/ OUT_DIR
'use strict';

const fs = require('fs');
const {
  makeChecker, launch, status, command, waitStatus, clickLayout, shot, newPage, writeFigures, pixelDiff, focused,
} = require('./lib.cjs');

const [base, outDir] = process.argv.slice(2);
if (!base || !outDir) {
  console.error('usage: node tests/e2e/a11y_e2e.cjs BASE_URL OUT_DIR');
  process.exit(2);
}
fs.mkdirSync(outDir, { recursive: true });
const counts = makeChecker();
const { check } = counts;
const figures = {};
const VIEWPORT = { width: 1280, height: 720 };

async function count(locator, what, want = 1) {
  const n = await locator.count();
  check(n === want, what, `${n} found`);
  return n === want;
}

// The accessible name of the focused element, or its tag outside the mirror.
async function focusedName(page) {
  const f = await focused(page);
  return f.inMirror ? f.name : `(${f.tag})`;
}

async function lesson(browser, errors) {
  const { page, context } = await newPage(browser, base, errors, VIEWPORT);
  let s = await status(page);
  const title = s.lesson && s.lesson.title;
  await count(page.getByRole('heading', { name: title }), `lesson 1: the heading "${title}"`);
  await count(page.getByRole('paragraph').filter({ hasText: 'This walker has no motors' }), 'lesson 1: its text');
  await count(page.getByRole('paragraph').filter({ hasText: 'Try this' }), 'lesson 1: its task');
  await count(page.getByRole('button', { name: 'Next' }), 'lesson 1: the Next button');
  const back = page.getByRole('button', { name: 'Back' });
  check(await back.isDisabled(), 'lesson 1: Back is disabled');
  const slope = page.getByRole('slider', { name: 'slope γ (rad)' });
  if (await count(slope, 'lesson 1: the slope slider by name')) {
    const text = await slope.getAttribute('aria-valuetext');
    check(text === '0.0040 rad', 'lesson 1: the slider says its value with its unit', text);
    figures.lesson_slider_value = { value: await slope.inputValue(), text };
  }
  await count(page.locator('[aria-live="polite"]'), 'the polite live region is there');

  // A mirrored button pressed with Enter does what a click does.
  const step = page.getByRole('button', { name: 'step', exact: true });
  s = await status(page);
  await clickLayout(page, check, 'stride_button');
  const clicked = await waitStatus(page, check, 'a click on step takes one stride', 5000, (x) => x.walker.steps > s.walker.steps);
  await step.focus();
  const before = clicked.s;
  await page.keyboard.press('Enter');
  const entered = await waitStatus(page, check, 'Enter on the focused step button takes one stride', 5000,
    (x) => x.walker.steps > before.walker.steps);
  if (clicked.ok && entered.ok) {
    check(entered.s.walker.steps - before.walker.steps === clicked.s.walker.steps - s.walker.steps,
      'Enter and a click take the same strides', `${entered.s.walker.steps - before.walker.steps}`);
  }
  // Space on the focused button presses it; the play shortcut rests.
  const beforeSpace = await status(page);
  await page.keyboard.press('Space');
  const spaced = await waitStatus(page, check, 'Space on the focused step button takes a stride', 5000,
    (x) => x.walker.steps > beforeSpace.walker.steps);
  check(spaced.ok && spaced.s.playing === beforeSpace.playing, 'Space on a focused button is not the play key',
    `playing ${beforeSpace.playing} → ${spaced.s.playing}`);

  // Arrow keys move the focused slider by its step (the lesson's: 0.0001 rad).
  await slope.focus();
  const s0 = (await status(page)).slope;
  await page.keyboard.press('ArrowRight');
  const up = await waitStatus(page, check, 'ArrowRight raises the slope', 5000, (x) => x.slope > s0 + 1e-9);
  if (up.ok) check(Math.abs(up.s.slope - s0 - 0.0001) < 1e-9, 'ArrowRight: one step of 0.0001 rad', up.s.slope - s0);
  await page.keyboard.press('Home');
  await waitStatus(page, check, 'Home sets the least slope', 5000, (x) => Math.abs(x.slope + 0.01) < 1e-9);
  await page.waitForTimeout(200);
  const said = await slope.getAttribute('aria-valuetext');
  check(said === '-0.0100 rad', 'the slider says its new value', said);

  // Tab moves through the controls in page order.
  await tabOrder(page, 'lesson 1');

  // Back to the lesson's slope (at -0.01 rad the walker falls), reset and paused, so
  // only the key can take the stride.
  check((await command(page, { set: { slope: 0.004 } })) === 'ok', 'the slope set back by command');
  check((await command(page, { action: 'reset' })) === 'ok', 'the walker reset by command');
  if ((await status(page)).playing) await clickLayout(page, check, 'play_button');
  await page.waitForTimeout(300);
  const beforeS = await status(page);
  check(!beforeS.playing && !beforeS.walker.fallen, 'paused, standing', JSON.stringify(beforeS.walker));
  // Escape in the mirror gives the keys back to the canvas, where S takes a stride.
  await step.focus();
  await page.keyboard.press('Escape');
  await page.waitForTimeout(300);
  const onCanvas = await page.evaluate(() => document.activeElement && document.activeElement.id);
  check(onCanvas === 'the_canvas_id', 'Escape in the mirror focuses the canvas', onCanvas);
  await page.keyboard.press('s');
  await waitStatus(page, check, 'then the key S takes a stride', 5000, (x) => x.walker.steps > beforeS.walker.steps);
  // Tab on the canvas moves egui's focus, and the page's follows it into the mirror.
  await page.keyboard.press('Tab');
  await page.waitForTimeout(400);
  const followed = await page.evaluate(() => !!(document.activeElement && document.activeElement.closest('#lcl_a11y')));
  check(followed, 'Tab on the canvas moves the focus into the mirror', await focusedName(page));
  await page.keyboard.press('Escape');

  // Next, pressed with the keyboard, opens lesson 2.
  await page.getByRole('button', { name: 'Next' }).focus();
  await page.keyboard.press('Enter');
  const next = await waitStatus(page, check, 'Enter on Next opens lesson 2', 5000, (x) => x.lesson && x.lesson.index === 1);
  if (next.ok) {
    await page.waitForTimeout(300);
    await count(page.getByRole('heading', { name: next.s.lesson.title }), `lesson 2: the heading "${next.s.lesson.title}"`);
  }
  await invisible(browser, page, 'lesson-2');
  await context.close();
}

// Tab from the first control: each press moves to the next focusable element in page order.
async function tabOrder(page, where) {
  const order = await page.evaluate(() => [...document.querySelectorAll('#lcl_a11y button:not([disabled]), #lcl_a11y input:not([disabled]), #lcl_a11y a[href], #lcl_a11y [tabindex="0"]')]
    .filter((e) => !e.closest('[hidden]')).map((e) => e.id));
  check(order.length > 5, `${where}: the mirror has focusable controls`, order.length);
  // A slider shows its value in a number field, which is no second Tab stop.
  const doubled = await page.evaluate(() => [...document.querySelectorAll('#lcl_a11y input[type="range"]')]
    .filter((r) => {
      const n = r.nextElementSibling;
      return n && n.getAttribute('role') === 'spinbutton' && n.getAttribute('tabindex') === '0';
    }).map((r) => r.id));
  const sliders = await page.evaluate(() => document.querySelectorAll('#lcl_a11y input[type="range"]').length);
  check(sliders > 0 && doubled.length === 0, `${where}: each slider is one Tab stop (its number field is not another)`,
    `${sliders} sliders; doubled: ${doubled.join(',')}`);
  await page.evaluate((id) => document.getElementById(id).focus(), order[0]);
  const seen = [];
  for (let i = 0; i < Math.min(8, order.length - 1); i += 1) {
    await page.keyboard.press('Tab');
    await page.waitForTimeout(80);
    seen.push(await page.evaluate(() => document.activeElement && document.activeElement.id));
  }
  const want = order.slice(1, 1 + seen.length);
  check(JSON.stringify(seen) === JSON.stringify(want), `${where}: Tab moves through the controls in page order`,
    `${seen.join(',')} vs ${want.join(',')}`);
  figures[`${where} tab names`] = [];
  for (const id of want) {
    figures[`${where} tab names`].push(await page.evaluate((i) => {
      const e = document.getElementById(i);
      const by = (e.getAttribute('aria-labelledby') || '').split(/\s+/).map((x) => document.getElementById(x));
      const label = by.filter(Boolean).map((x) => x.textContent).join(' ');
      return e.getAttribute('aria-label') || label || e.textContent;
    }, id));
  }
}

// Nothing of the mirror shows: once the page is still (paused, settled),
// it looks the same without the mirror.
async function invisible(browser, page, name) {
  await page.evaluate(() => document.getElementById('the_canvas_id').focus());
  await page.keyboard.press('Escape');
  if ((await status(page)).playing) await clickLayout(page, check, 'play_button');
  await page.mouse.move(2, 2);
  let diff = null;
  for (let attempt = 0; attempt < 4 && diff === null; attempt += 1) {
    await page.waitForTimeout(1500);
    const a = await page.screenshot();
    await page.evaluate(() => { document.getElementById('lcl_a11y').style.display = 'none'; });
    await page.waitForTimeout(300);
    const b = await page.screenshot();
    await page.evaluate(() => { document.getElementById('lcl_a11y').style.display = ''; });
    await page.waitForTimeout(300);
    const c = await page.screenshot();
    // Only a still page tells: the same picture before and after.
    if (await pixelDiff(browser, a, c) === 0) diff = await pixelDiff(browser, a, b);
  }
  check(diff === 0, `${name}: the mirror shows nothing (pixels that differ without it)`, diff === null ? 'the page never stood still' : diff);
  await shot(browser, page, check, outDir, `a11y-${name}`);
}

async function lab(browser, errors) {
  const { page, context } = await newPage(browser, `${base}?mode=lab`, errors, VIEWPORT);
  const fast = page.getByRole('checkbox', { name: 'learn fast, draw less' });
  if (await count(fast, 'lab: the "learn fast" checkbox')) {
    check(await fast.getAttribute('aria-checked') === 'false', 'lab: it is not checked');
    await fast.focus();
    await page.keyboard.press('Space');
    await page.waitForTimeout(400);
    check(await fast.getAttribute('aria-checked') === 'true', 'lab: Space on it checks it');
  }
  const mass = page.getByRole('slider', { name: 'foot mass m_f (kg)' });
  if (await count(mass, 'lab: the foot mass slider by name')) {
    const text = await mass.getAttribute('aria-valuetext');
    check(text === '0.00100 kg', 'lab: it says its value in kg', text);
    const m0 = (await status(page)).foot_mass;
    await mass.focus();
    await page.keyboard.press('ArrowRight');
    await waitStatus(page, check, 'lab: ArrowRight raises the foot mass', 5000, (x) => x.foot_mass > m0);
  }
  await count(page.getByRole('radio', { name: 'potential field' }), 'lab: the potential-field radio button');
  await count(page.getByRole('button', { name: 'Lab', exact: true }), 'lab: the mode button');
  await invisible(browser, page, 'lab');
  const fit = page.getByRole('button', { name: 'Fit', exact: true });
  if (await count(fit, 'lab: the Fit button')) {
    await fit.focus();
    await page.keyboard.press('Enter');
    await waitStatus(page, check, 'lab: Enter on Fit starts the fit', 10000, (x) => x.fitting !== null || x.param !== 'passive');
  }
  await count(page.locator('[aria-live="polite"]'), 'lab: the polite live region is there');
  await tabOrder(page, 'lab');
  const s = await status(page);
  figures.lab_work_parts_ms = s.work_parts_ms;
  check(typeof s.work_parts_ms.a11y === 'number', 'lab: the mirror reports its work a frame', JSON.stringify(s.work_parts_ms));
  await context.close();
}

async function main() {
  const browser = await launch();
  const errors = [];
  await lesson(browser, errors);
  await lab(browser, errors);
  check(errors.length === 0, 'no console errors', errors.slice(0, 5).join(' | '));
  writeFigures(outDir, 'a11y', figures);
  await browser.close();
  if (counts.failures > 0) {
    console.error(`${counts.failures} a11y e2e check(s) failed; screenshots in ${outDir}`);
    process.exit(1);
  }
  console.log(`all a11y e2e checks passed; screenshots in ${outDir}`);
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
