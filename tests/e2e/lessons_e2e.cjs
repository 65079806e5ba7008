// End-to-end test of the lessons, as a student would take them: a fresh page
// opens lesson 1 (index 0); each lesson's question is answered first (by
// command: the buttons are tested natively in tests/app_lessons_ui.rs), its
// task is done with clicks, keys and the basin map, and the page ticks it;
// lesson 3 draws its convergence plot and lesson 6 its work per step;
// progress survives a reload. Then every screen (phone, tablet, laptop, desktop) in both modes:
// the layout inside the viewport with nothing overlapping, no plot under
// 250 px, touch targets of 32 px on the phone, the controls sheet, the keys
// overlay and the teacher notes; screenshots of each in OUT_DIR.
//
//   node tests/e2e/lessons_e2e.cjs http://127.0.0.1:PORT/ OUT_DIR
'use strict';

const fs = require('fs');
const path = require('path');
const {
  SCREENS, makeChecker, launch, status, command, waitStatus, clickLayout, clickData, shot, newPage,
  layoutProblems, writeFigures,
} = require('./lib.cjs');

const [base, outDir] = process.argv.slice(2);
if (!base || !outDir) {
  console.error('usage: node tests/e2e/lessons_e2e.cjs BASE_URL OUT_DIR');
  process.exit(2);
}
fs.mkdirSync(outDir, { recursive: true });
const counts = makeChecker();
const { check } = counts;
const figures = {};

async function press(page, key, times) {
  for (let i = 0; i < times; i += 1) {
    await page.keyboard.press(key);
    await page.waitForTimeout(40);
  }
}

async function clicks(page, name, times) {
  for (let i = 0; i < times; i += 1) {
    await clickLayout(page, check, name);
    await page.waitForTimeout(60);
  }
}

async function taskDone(page, what, limitMs) {
  const w = await waitStatus(page, check, what, limitMs, (x) => x.lesson && x.lesson.task_done);
  if (w.ok) check(true, what, `after ${w.ms} ms`);
  return w;
}

// Scrolls the lesson's text (mouse wheel over it) until control `name` is in
// view: the question and the task come after the text.
async function scrollLessonTo(page, name) {
  for (let i = 0; i < 12; i += 1) {
    const s = await status(page);
    if (s.layout[name]) return true;
    const r = s.layout.lesson;
    if (!r) break;
    await page.mouse.move(r[0] + r[2] / 2, r[1] + r[3] / 2);
    await page.mouse.wheel(0, 250);
    await page.waitForTimeout(150);
  }
  return check((await status(page)).layout[name] !== undefined, `${name} scrolled into view`);
}

// Answers the open lesson's question with choice `i` and checks the status.
async function predict(page, i) {
  await command(page, { action: 'predict', choice: i });
  const w = await waitStatus(page, check, `lesson's question answered with ${i}`, 3000,
    (x) => x.lesson && x.lesson.prediction.chosen === i);
  if (w.ok) check(true, `${w.s.lesson.id}: the prediction is chosen`, JSON.stringify(w.s.lesson.prediction.choices));
}

async function nextLesson(page, id) {
  await clickLayout(page, check, 'lesson_next');
  const w = await waitStatus(page, check, `lesson ${id} opens`, 10000, (x) => x.lesson && x.lesson.id === id);
  return w.s;
}

async function lessonsAsAStudent(browser, errors) {
  const { page, context } = await newPage(browser, base, errors);
  let s = await status(page);
  check(s.mode === 'lessons' && s.lesson && s.lesson.index === 0 && s.lesson.count === 7,
    'a fresh page opens lesson 1 (index 0) of 7', JSON.stringify(s.lesson));
  check(s.param === 'passive' && s.case === 'reference', 'lesson 1: the passive walker on the reference slope', `${s.param} ${s.case}`);
  // Lesson 1: 20 steps on one slope, then a slope on which it stops.
  await predict(page, 1);
  await clicks(page, 'stride_button', 21);
  check(!(await status(page)).lesson.task_done, 'walking alone is half of lesson 1');
  await page.mouse.click(700, 300);
  await press(page, 'BracketLeft', 18);
  s = await status(page);
  check(s.slope < 0, 'keys [ lower the slope', s.slope);
  await clicks(page, 'stride_button', 6);
  await taskDone(page, 'lesson 1: walks 20 steps, then stops uphill', 10000);
  await shot(browser, page, check, outDir, 'lesson-1-done');

  // Lesson 2: push, and back on the cycle.
  await nextLesson(page, 'limit-cycle');
  await predict(page, 1);
  // Paused, too: the portrait draws its cycle and the current state.
  await clickLayout(page, check, 'play_button');
  let drawnW = await waitStatus(page, check, 'lesson 2 draws the phase portrait (paused)', 3000,
    (x) => !x.playing && x.drawn.portrait_points > 0);
  if (drawnW.ok) check(true, 'lesson 2 draws the phase portrait (paused)', drawnW.s.drawn.portrait_points);
  await clickLayout(page, check, 'play_button');
  await scrollLessonTo(page, 'push_button');
  await clickLayout(page, check, 'push_button');
  await clicks(page, 'stride_button', 10);
  const l2 = await taskDone(page, 'lesson 2: pushed, it returns to the cycle', 20000);
  if (l2.ok) check(l2.s.lesson.prediction.revealed, 'lesson 2: the run revealed the answer', JSON.stringify(l2.s.lesson.prediction));

  // Lesson 3: the slope where period one is lost.
  await nextLesson(page, 'stability');
  await predict(page, 1);
  drawnW = await waitStatus(page, check, 'lesson 3 draws the return map', 3000, (x) => x.drawn.return_map_points > 0);
  if (drawnW.ok) check(true, 'lesson 3 draws the return map', drawnW.s.drawn.return_map_points);
  await clicks(page, 'stride_button', 6);
  drawnW = await waitStatus(page, check, 'lesson 3 draws the convergence plot', 10000, (x) => x.drawn.convergence_points > 0);
  if (drawnW.ok) {
    check(true, 'lesson 3 draws the convergence plot', drawnW.s.drawn.convergence_points);
    figures.lesson3_convergence_points = drawnW.s.drawn.convergence_points;
  }
  await page.mouse.click(700, 300);
  await press(page, 'BracketRight', 22);
  await taskDone(page, 'lesson 3: a period-two gait near γ ≈ 0.015', 20000);
  await shot(browser, page, check, outDir, 'lesson-3-period-two');

  // Lesson 4: starts from the basin map, one that falls and one that converges.
  await nextLesson(page, 'basin');
  await predict(page, 1);
  await waitStatus(page, check, 'the basin is scanned', 60000, (x) => x.plot_bounds && x.plot_bounds.basin_plot
    && x.basin_scan === null);
  for (const [x, y] of [[0.1, -0.68], [0.2, -0.38], [0.1, -0.38], [0.2, -0.68]]) {
    await clickData(page, check, 'basin_plot', x, y);
    await clicks(page, 'stride_button', 10);
    if ((await status(page)).walker.fallen) break;
  }
  await clickData(page, check, 'basin_plot', 0.1534, -0.4942);
  await clicks(page, 'stride_button', 12);
  await taskDone(page, 'lesson 4: a start that falls and one that converges', 20000);
  await shot(browser, page, check, outDir, 'lesson-4-basin');

  // Lesson 5: fit on flat ground, and walk.
  await nextLesson(page, 'controller');
  await predict(page, 1);
  await scrollLessonTo(page, 'fit_button');
  await clickLayout(page, check, 'fit_button');
  await waitStatus(page, check, 'lesson 5: the fit finishes', 90000, (x) => x.fitting === null && x.param !== 'passive');
  await clicks(page, 'stride_button', 11);
  await taskDone(page, 'lesson 5: the fitted walker walks on flat ground', 10000);
  await shot(browser, page, check, outDir, 'lesson-5-fitted');

  // Lesson 6: the field from lesson 5, four strides, each under its bound.
  await nextLesson(page, 'potential-field');
  check((await status(page)).param === 'pf', 'lesson 6 keeps the potential field of lesson 5');
  await predict(page, 2);
  await clicks(page, 'stride_button', 4);
  const l6 = await taskDone(page, 'lesson 6: each step under its bound, the total past max ψ − min ψ', 20000);
  if (l6.ok) {
    check(l6.s.lesson.prediction.revealed, 'lesson 6: the run revealed the answer', JSON.stringify(l6.s.lesson.prediction));
    check(l6.s.drawn.work_steps > 0, 'lesson 6 draws the work per step', l6.s.drawn.work_steps);
    figures.lesson6_work_steps = l6.s.drawn.work_steps;
  }
  await shot(browser, page, check, outDir, 'lesson-6-work');

  // Lesson 7: learning raises the return.
  await nextLesson(page, 'learning');
  await predict(page, 2);
  await scrollLessonTo(page, 'learn_button');
  await clickLayout(page, check, 'learn_button');
  const w = await taskDone(page, 'lesson 7: learning raised the return', 180000);
  if (w.ok) figures.lesson7_iterations = w.s.iteration;
  await shot(browser, page, check, outDir, 'lesson-7-learned');

  // Progress is kept across reloads.
  await page.reload();
  await page.waitForFunction(() => window.wasmBindings && JSON.parse(window.wasmBindings.lcl_status()).ready);
  s = await status(page);
  check(s.mode === 'lessons' && s.lesson.index === 6 && s.lesson.task_done, 'after a reload: lesson 7, ticked', JSON.stringify(s.lesson));
  check(s.lesson.prediction.chosen === 2, 'after a reload: the answer to lesson 7 is kept', JSON.stringify(s.lesson.prediction));
  // The last lesson's "Open the Lab ▶" works on screen.
  await clickLayout(page, check, 'lesson_next');
  const lab = await waitStatus(page, check, 'lesson 7: "Open the Lab" opens the lab', 5000, (x) => x.mode === 'lab');
  if (lab.ok) check(true, 'lesson 7: "Open the Lab" opens the lab');
  await context.close();
}

// Every screen in both modes.
// Each plot, paused, looks the same from its cache as drawn whole (the
// pointer over its axis labels draws it whole): a cached drawing with stale
// axes (egui_plot sizes them from the drawing before) would differ.
async function cachedPlots(page, where) {
  if ((await status(page)).playing) await clickLayout(page, check, 'play_button');
  await page.waitForTimeout(600);
  const s = await status(page);
  for (const name of Object.keys(s.layout).filter((n) => n.endsWith('_plot') && !/^(csv|tab)_/.test(n))) {
    const r = s.layout[name];
    const clip = { x: r[0], y: r[1], width: r[2], height: r[3] };
    await page.mouse.move(2, 2);
    await page.waitForTimeout(400);
    const cached = await page.screenshot({ clip });
    await page.mouse.move(r[0] + 3, r[1] + 0.5 * r[3]);
    await page.waitForTimeout(400);
    const whole = await page.screenshot({ clip });
    await page.mouse.move(2, 2);
    const same = whole.equals(cached);
    check(same, `${where}: the ${name} from its cache is the one drawn whole`);
    if (!same) {
      const file = `cached-${where.replace(/[^a-z0-9]+/gi, '-')}-${name}`;
      fs.writeFileSync(path.join(outDir, `${file}.png`), cached);
      fs.writeFileSync(path.join(outDir, `${file}-whole.png`), whole);
    }
  }
}

async function screens(browser, errors) {
  for (const sc of SCREENS) {
    const viewport = { width: sc.width, height: sc.height };
    for (const q of ['?lesson=0', '?lesson=1', '?lesson=2', '?lesson=3', '?lesson=4', '?lesson=5', '?lesson=6', '?mode=lab']) {
      const { page, context } = await newPage(browser, base + q, errors, viewport);
      await page.waitForTimeout(1500);
      const s = await status(page);
      const problems = layoutProblems(s, sc.width, sc.height);
      check(problems.length === 0, `${sc.name} ${q}: layout inside the viewport, no overlap, plots ≥ 250 px`, problems.join('; '));
      await shot(browser, page, check, outDir, `screen-${sc.name}-${q.slice(1).replace('=', '-')}`);
      if (sc.width < 900) {
        const small = ['play_button', 'stride_button', 'reset_button', 'help_button', 'mode_lab', 'mode_lessons',
          'lesson_next', 'lesson_back'].filter((n) => s.layout[n] && s.layout[n][3] < 31.5);
        check(small.length === 0, `${sc.name} ${q}: touch targets at least 32 px`, small.join(', '));
      }
      if (sc.width >= 900 && q.startsWith('?lesson')) await cachedPlots(page, `${sc.name} ${q}`);
      if (q === '?mode=lab' && sc.width < 900) {
        check(s.layout.controls === undefined, `${sc.name}: the controls sheet starts closed`);
        await clickLayout(page, check, 'controls_toggle');
        const w = await waitStatus(page, check, `${sc.name}: the controls sheet opens`, 5000, (x) => x.layout.controls !== undefined);
        const open = layoutProblems(w.s, sc.width, sc.height);
        check(open.length === 0, `${sc.name}: the open sheet overlaps nothing`, open.join('; '));
        await shot(browser, page, check, outDir, `screen-${sc.name}-lab-controls`);
      }
      if (sc.name === 'desktop' && q === '?lesson=1') {
        await clickLayout(page, check, 'help_button');
        await page.waitForTimeout(500);
        await shot(browser, page, check, outDir, 'keys-overlay');
        await page.keyboard.press('Escape');
      }
      await context.close();
    }
  }
}

async function main() {
  const browser = await launch();
  const errors = [];
  await lessonsAsAStudent(browser, errors);
  await screens(browser, errors);
  // A lesson index out of range is refused with a notice, not clamped.
  const bad = await newPage(browser, base + '?lesson=9', errors);
  const s = await status(bad.page);
  check(typeof s.notice === 'string' && s.notice.includes('lesson 9') && s.lesson.index === 0,
    '?lesson=9 is refused with a notice', s.notice);
  await bad.context.close();
  check(errors.length === 0, 'no console errors', errors.slice(0, 5).join(' | '));
  writeFigures(outDir, 'lessons', figures);
  await browser.close();
  if (counts.failures > 0) {
    console.error(`${counts.failures} lessons e2e check(s) failed; screenshots in ${outDir}`);
    process.exit(1);
  }
  console.log(`all lessons e2e checks passed; screenshots in ${outDir}`);
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
