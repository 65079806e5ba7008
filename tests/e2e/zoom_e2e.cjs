// End-to-end test of browser zoom (issue 29, WCAG 1.4.4 and 1.4.10): a
// 1280 × 720 window at 200 % zoom is 640 × 360 CSS px at a device pixel
// ratio of 2, and a 320 CSS px wide screen must reflow to one column. eframe
// draws at the device pixel ratio (its pixels_per_point follows it), so the
// page must fit its layout into the CSS size: every region inside the
// viewport, none overlapping, no plot narrower than 250 px, plots tall
// enough to read. Screenshots go to OUT_DIR.
//
// Emulation: Playwright's deviceScaleFactor alone changes devicePixelRatio
// but not the canvas' devicePixelContentBoxSize, from which eframe sizes its
// drawing buffer; so Chromium also runs at that scale factor
// (--force-device-scale-factor), which gives both, as a real zoom does.
//
// A part of scripts/e2e.sh. Before the layout had its two-column form for
// short screens, 640 × 360 left the plots 54 px (lessons) and 72 px (lab).
//
//   node tests/e2e/zoom_e2e.cjs http://127.0.0.1:PORT/ OUT_DIR
'use strict';

const fs = require('fs');
const {
  makeChecker, launchWithArgs, status, waitFrames, shot, layoutProblems, writeFigures, attachErrors, waitReady,
} = require('./lib.cjs');

const [base, outDir] = process.argv.slice(2);
if (!base || !outDir) {
  console.error('usage: node tests/e2e/zoom_e2e.cjs BASE_URL OUT_DIR');
  process.exit(2);
}
fs.mkdirSync(outDir, { recursive: true });
const counts = makeChecker();
const { check } = counts;
const figures = {};

/// The zoomed screens: CSS size and device pixel ratio (one ratio, that of the browser).
const DPR = 2;
const ZOOMS = [
  { name: 'laptop_200pct', width: 640, height: 360, dpr: DPR },
  { name: 'narrow_320', width: 320, height: 568, dpr: DPR },
];
const MODES = [['lessons', ''], ['lab', '?mode=lab']];
/// The least height of a plot's region, CSS px: its title and key row (about
/// 24), the x axis and its label (about 36) and some 60 px of data.
const MIN_PLOT_HEIGHT = 120;
/// The least height of the lesson's region, CSS px: its heading and a few lines of text.
const MIN_LESSON_HEIGHT = 150;

/// What the page reports about its drawing buffer and the size egui works in.
async function canvasFacts(page) {
  return page.evaluate(() => {
    const c = document.getElementById('the_canvas_id');
    return { dpr: window.devicePixelRatio, cssWidth: window.innerWidth, cssHeight: window.innerHeight,
      bufferWidth: c.width, bufferHeight: c.height };
  });
}

/// The page drawn at `dpr` fills the CSS viewport, and its layout fits it.
async function fits(browser, page, name, z) {
  const s0 = await status(page);
  await waitFrames(page, check, `${name}: frames drawn`, s0.frames + 10, 30000);
  const f = await canvasFacts(page);
  check(f.dpr === z.dpr && f.cssWidth === z.width && f.cssHeight === z.height,
    `${name}: the page sees ${z.width} × ${z.height} CSS px at DPR ${z.dpr}`, JSON.stringify(f));
  check(Math.abs(f.bufferWidth - z.width * z.dpr) <= 1 && Math.abs(f.bufferHeight - z.height * z.dpr) <= 1,
    `${name}: eframe draws in device pixels (sharp when zoomed)`, `${f.bufferWidth} × ${f.bufferHeight}`);
  const s = await status(page);
  const problems = layoutProblems(s, z.width, z.height);
  figures[`${name}_layout_problems`] = problems;
  check(problems.length === 0, `${name}: the layout fits ${z.width} × ${z.height} CSS px`, problems.join('; '));
  const plots = Object.entries(s.layout).filter(([k]) => k.endsWith('_plot') && !k.startsWith('tab_') && !k.startsWith('csv_'));
  const low = plots.filter(([, r]) => r[3] < MIN_PLOT_HEIGHT).map(([k, r]) => `${k} ${r[3].toFixed(0)} px`);
  figures[`${name}_plot_heights`] = Object.fromEntries(plots.map(([k, r]) => [k, Math.round(r[3])]));
  figures[`${name}_lesson_height`] = s.layout.lesson ? Math.round(s.layout.lesson[3]) : null;
  check(plots.length > 0 && low.length === 0, `${name}: every plot shown is at least ${MIN_PLOT_HEIGHT} px tall`,
    plots.length ? low.join(', ') : 'no plot shown');
  if (s.mode === 'lessons') {
    const h = s.layout.lesson ? s.layout.lesson[3] : 0;
    check(h >= MIN_LESSON_HEIGHT, `${name}: the lesson has at least ${MIN_LESSON_HEIGHT} px for its text`, `${h} px`);
  }
  await shot(browser, page, check, outDir, name);
}

async function zoomedAtLoad(browser, errors) {
  for (const z of ZOOMS) {
    for (const [mode, query] of MODES) {
      const context = await browser.newContext({
        viewport: { width: z.width, height: z.height }, deviceScaleFactor: z.dpr,
      });
      const page = await context.newPage();
      attachErrors(page, errors);
      await page.goto(base + query);
      await waitReady(page, 60000);
      await fits(browser, page, `zoom_${z.name}_${mode}`, z);
      await context.close();
    }
  }
}

async function main() {
  const browser = await launchWithArgs([`--force-device-scale-factor=${DPR}`]);
  const errors = [];
  await zoomedAtLoad(browser, errors);
  check(errors.length === 0, 'no console errors', errors.slice(0, 5).join(' | '));
  writeFigures(outDir, 'zoom_e2e', figures);
  await browser.close();
  if (counts.failures > 0) {
    console.error(`${counts.failures} zoom e2e check(s) failed; screenshots in ${outDir}`);
    process.exit(1);
  }
  console.log(`all zoom e2e checks passed; screenshots in ${outDir}`);
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
