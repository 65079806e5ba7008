// End-to-end accessibility test over the whole track, beside a11y_e2e.cjs
// (which goes deep into lesson 1 and the lab):
// - axe-core finds no WCAG 2.1 A or AA violation in any lesson or in the
//   lab, on a phone (390 × 844) and a laptop (1280 × 720);
// - the accessibility tree (getByRole) holds, in every lesson, its heading,
//   its text, its task, its Next button and each of its controls by name;
// - the tasks of lessons 1, 4 and 5 are done with the keyboard alone
//   (page.keyboard: Tab to a control, arrows, Home/End, Enter), as the page's
//   own task check (lcl_status().lesson.task_done) sees it.
//
//   node tests/e2e/a11y_lessons_e2e.cjs http://127.0.0.1:PORT/ OUT_DIR
'use strict';

const fs = require('fs');
const path = require('path');
const { AxeBuilder } = require('@axe-core/playwright');
const {
  makeChecker, launch, status, command, waitStatus, newPage, writeFigures, shot, focused,
} = require('./lib.cjs');

const [base, outDir] = process.argv.slice(2);
if (!base || !outDir) {
  console.error('usage: node tests/e2e/a11y_lessons_e2e.cjs BASE_URL OUT_DIR');
  process.exit(2);
}
fs.mkdirSync(outDir, { recursive: true });
const counts = makeChecker();
const { check } = counts;
const figures = { axe: {} };
const SCREENS = [{ name: 'phone', width: 390, height: 844 }, { name: 'laptop', width: 1280, height: 720 }];
const WCAG = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'];
const SPEED = ['slider', 'playback speed (×)'];

// What a student finds in each lesson: the first words of its text, and its
// controls as [role, accessible name] (a RegExp name matches a name that
// says the control's state, as the basin map's does).
const LESSONS = [
  { text: 'This walker has no motors', controls: [['slider', 'slope γ (rad)'], SPEED] },
  { text: "Plot the stance leg's angle θ", controls: [['button', 'push'], ['slider', 'size'], SPEED] },
  { text: 'Look only at the moment of each heel strike', controls: [['slider', 'slope γ (rad)'], SPEED] },
  { text: 'Not every start leads to the cycle', controls: [['application', /^basin map, cursor/], SPEED] },
  { text: 'On flat ground nothing pays for the heel strikes', controls: [['button', 'Fit the controller'], SPEED] },
  {
    text: 'The fitted torques come in two forms',
    controls: [['radio', 'potential field'], ['radio', 'unconstrained'], ['button', 'Fit the controller'], SPEED],
  },
  { text: 'The fitted controller is only a first guess', controls: [['button', 'Learn'], ['slider', 'σ²'], SPEED] },
];

async function one(locator, what) {
  const n = await locator.count();
  check(n === 1, what, `${n} found`);
  return n === 1;
}

async function openLesson(page, i) {
  check((await command(page, { set: { lesson: i } })) === 'ok', `lesson ${i + 1} opened by command`);
  const open = await waitStatus(page, check, `lesson ${i + 1} is shown`, 10000,
    (s) => s.lesson && s.lesson.index === i);
  // The mirror follows on the next frames.
  await page.getByRole('heading', { name: open.s.lesson.title }).waitFor({ timeout: 10000 }).catch(() => {});
  await page.waitForTimeout(500);
  return open.s;
}

// axe-core over the page as it is; every violation is a failed check.
async function axe(page, where) {
  const r = await new AxeBuilder({ page }).withTags(WCAG).analyze();
  figures.axe[where] = { violations: r.violations.length, passes: r.passes.length };
  for (const v of r.violations) {
    const nodes = v.nodes.slice(0, 3).map((n) => n.target.join(' ')).join(', ');
    check(false, `${where}: axe ${v.id} (${v.impact}): ${v.help}`, `${v.nodes.length} node(s): ${nodes}`);
  }
  check(r.passes.length > 10, `${where}: axe ran its rules`, `${r.passes.length} passed`);
}

// The lesson's heading, text, task, Next and controls by role and name.
async function roles(page, i, title, where) {
  const lesson = LESSONS[i];
  await one(page.getByRole('heading', { name: title }), `${where}: the heading "${title}"`);
  await one(page.getByRole('paragraph').filter({ hasText: lesson.text }), `${where}: its text "${lesson.text}…"`);
  await one(page.getByRole('paragraph').filter({ hasText: /^Try this/ }), `${where}: its task`);
  const next = i + 1 < LESSONS.length ? 'Next' : 'Open the Lab';
  await one(page.getByRole('button', { name: next, exact: true }), `${where}: the ${next} button`);
  for (const [role, name] of lesson.controls) {
    await one(page.getByRole(role, { name, exact: typeof name === 'string' }), `${where}: the ${role} "${name}"`);
  }
}

async function track(browser, errors, screen) {
  const viewport = { width: screen.width, height: screen.height };
  const { page, context } = await newPage(browser, base, errors, viewport);
  for (let i = 0; i < LESSONS.length; i += 1) {
    const s = await openLesson(page, i);
    const where = `${screen.name}, lesson ${i + 1}`;
    await roles(page, i, s.lesson.title, where);
    await axe(page, where);
  }
  await context.close();
  const lab = await newPage(browser, `${base}?mode=lab`, errors, viewport);
  await lab.page.getByRole('button', { name: 'Fit', exact: true }).waitFor({ timeout: 10000 }).catch(() => {});
  await axe(lab.page, `${screen.name}, lab`);
  await lab.context.close();
}

// Presses Tab until the focused element is `role` named `name` (a string
// or a RegExp); false when it never comes within `most` presses.
async function tabTo(page, role, name, most = 80) {
  for (let n = 0; n < most; n += 1) {
    await page.keyboard.press('Tab');
    await page.waitForTimeout(60);
    const f = await focused(page);
    const named = typeof name === 'string' ? f.name === name : name.test(f.name);
    if (f.role === role && named) return true;
  }
  return false;
}

// Lesson 1: on the lesson's slope the walker takes 20 steps; then the
// slope is set to its least value with Home, and there it falls back.
async function keyboardLesson1(page) {
  check(await tabTo(page, 'slider', SPEED[1]), 'keys, lesson 1: Tab reaches the speed slider');
  await page.keyboard.press('End');
  check(await tabTo(page, 'slider', 'slope γ (rad)'), 'keys, lesson 1: Tab reaches the slope slider');
  await waitStatus(page, check, 'keys, lesson 1: the walker takes 20 steps', 120000, (s) => s.walker.steps >= 20);
  await page.keyboard.press('Home');
  await waitStatus(page, check, 'keys, lesson 1: Home sets the least slope', 5000, (s) => s.slope < -0.009);
  const done = await waitStatus(page, check, 'keys, lesson 1: the task is done', 120000, (s) => s.lesson.task_done);
  figures.keys_lesson1 = done.s.walker;
}

// Lesson 4: the arrow keys move the basin's cursor, which says where each
// start goes; Enter starts the walker at a start that falls, then at one
// that converges.
async function keyboardLesson4(page) {
  check(await tabTo(page, 'application', /^basin map, cursor/), 'keys, lesson 4: Tab reaches the basin map');
  const outcomes = [];
  for (const [says, key, most] of [['falls', 'ArrowLeft', 40], ['reaches the cycle', 'ArrowRight', 80]]) {
    let f = await focused(page);
    for (let n = 0; n < most && !f.name.includes(says); n += 1) {
      await page.keyboard.press(key);
      await page.waitForTimeout(60);
      f = await focused(page);
      if (n % 20 === 19 && !f.name.includes(says)) await page.keyboard.press('ArrowUp');
    }
    check(f.name.includes(says), `keys, lesson 4: the cursor finds a start that ${says}`, f.name);
    const before = await status(page);
    await page.keyboard.press('Enter');
    await waitStatus(page, check, `keys, lesson 4: Enter starts the walker there (${says})`, 5000,
      (s) => s.walker.steps === 0 || s.walker.fallen !== before.walker.fallen || s.walker.steps < before.walker.steps);
    outcomes.push(f.name);
    await waitStatus(page, check, `keys, lesson 4: the start that ${says} is played out`, 120000,
      (s) => (says === 'falls' ? s.walker.fallen : s.walker.steps >= 12));
  }
  const done = await waitStatus(page, check, 'keys, lesson 4: the task is done', 60000, (s) => s.lesson.task_done);
  figures.keys_lesson4 = { starts: outcomes, done: done.ok };
}

// Lesson 5: Enter on "Fit the controller"; the fitted walker takes 10 steps on flat ground.
async function keyboardLesson5(page) {
  check(await tabTo(page, 'slider', SPEED[1]), 'keys, lesson 5: Tab reaches the speed slider');
  await page.keyboard.press('End');
  check(await tabTo(page, 'button', 'Fit the controller'), 'keys, lesson 5: Tab reaches Fit');
  await page.keyboard.press('Enter');
  const done = await waitStatus(page, check, 'keys, lesson 5: the task is done', 180000, (s) => s.lesson.task_done);
  figures.keys_lesson5 = done.s.walker;
}

async function keyboard(browser, errors) {
  const { page, context } = await newPage(browser, base, errors, { width: 1280, height: 720 });
  const lessons = [[0, keyboardLesson1], [3, keyboardLesson4], [4, keyboardLesson5]];
  for (const [i, run] of lessons) {
    const s = await openLesson(page, i);
    check(!s.lesson.task_done, `keys, lesson ${i + 1}: the task is not done on opening`);
    // The keyboard starts on the canvas, as after a click on the page or a reload.
    await page.evaluate(() => document.getElementById('the_canvas_id').focus());
    await run(page);
    await shot(browser, page, check, outDir, `a11y-keys-lesson-${i + 1}`);
  }
  await context.close();
}

async function main() {
  const browser = await launch();
  const errors = [];
  for (const screen of SCREENS) await track(browser, errors, screen);
  await keyboard(browser, errors);
  check(errors.length === 0, 'no console errors', errors.slice(0, 5).join(' | '));
  writeFigures(outDir, 'a11y_lessons', figures);
  await browser.close();
  if (counts.failures > 0) {
    console.error(`${counts.failures} a11y lessons e2e check(s) failed; figures in ${path.join(outDir, 'a11y_lessons.json')}`);
    process.exit(1);
  }
  console.log(`all a11y lessons e2e checks passed; figures in ${path.join(outDir, 'a11y_lessons.json')}`);
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
