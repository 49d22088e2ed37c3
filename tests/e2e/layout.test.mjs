// End-to-end layout (issue 14): Explain's caption, Back/Next and the canvas on screen together
// on a projector (1280 × 720), a wide screen (1400 × 900) and a phone (390 × 844, touch), the
// phone's canvas a landscape frame and its timeline whole, the wording for touch, the panel's
// definitions (the clearance column, mixed margins), labels inside the canvas and table cells
// on one line without moving the canvas.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { PNG } from 'pngjs';
import { open, firstFrame, nextFrame, loadPreset, plannedInTime, contentBox, countColor } from './support.mjs';

const PHONE = { viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true };

/** Two obstacles of margins `a` and `b` beside the formats' example. */
function margins(a, b) {
  return {
    vehicles: [{ id: 'uav1', start: { x: 0, y: 0, heading: 0 }, goal: { x: 400, y: 100, heading: 90 }, turn_radius: 50, speed: 20 }],
    obstacles: [
      { id: 'o1', x: 200, y: 60, radius: 30, margin: a },
      { id: 'o2', x: 300, y: -120, radius: 20, margin: b },
    ],
  };
}

/** Loads static example scene `id` from the panel, with the shortest paths planned. */
async function loadStatic(page, id) {
  await page.selectOption('#preset', id);
  await page.click('#load-preset');
  await page.waitForFunction((want) => window.veerPlanned.idle() && window.veerPlanned.of(window.veer.revision()) && JSON.parse(window.veer.scenarioJson()).obstacles.length === want, 2);
  await page.evaluate(() => window.scrollTo(0, 0));
  return nextFrame(page);
}

async function load(page, scenario) {
  await page.evaluate((s) => window.veer.loadScenario(JSON.stringify(s)), scenario);
  return nextFrame(page);
}

/** The boxes of `selectors` (page CSS pixels relative to the viewport) and the viewport's size. */
function boxes(page, selectors) {
  return page.evaluate((sel) => {
    const out = {};
    for (const s of sel) {
      const r = document.querySelector(s).getBoundingClientRect();
      out[s] = { left: r.left, top: r.top, right: r.right, bottom: r.bottom, width: r.width, height: r.height };
    }
    return { boxes: out, width: window.innerWidth, height: window.innerHeight };
  }, selectors);
}

/** Asserts that every one of `selectors` is inside the viewport (and not empty). */
async function assertOnScreen(page, selectors, what) {
  const { boxes: b, width, height } = await boxes(page, selectors);
  for (const s of selectors) {
    const r = b[s];
    assert.ok(r.width > 0 && r.height > 0, `${what}: ${s} is not shown (${JSON.stringify(r)})`);
    assert.ok(r.left >= -0.5 && r.top >= -0.5 && r.right <= width + 0.5 && r.bottom <= height + 0.5,
      `${what}: ${s} at ${JSON.stringify(r)} is outside the ${width} × ${height} viewport`);
  }
  return b;
}

/** Opens Explain and walks every step, each with its caption, Back/Next and the canvas on
 * screen, the box never over the canvas. */
async function walkExplain(page, what, tap = false) {
  await (tap ? page.tap('#explain-open') : page.click('#explain-open'));
  await page.locator('#explain').waitFor({ state: 'visible' });
  // (The steps come from the extras wasm, in the planning worker.)
  await page.waitForFunction(() => window.veerExplain.ready());
  await nextFrame(page);
  const { count } = await page.evaluate(() => window.veerExplain.where());
  assert.ok(count >= 3, `${what}: ${count} steps`);
  let next = null;
  for (let i = 0; i < count; i += 1) {
    const at = `${what}, step ${i + 1} of ${count}`;
    const b = await assertOnScreen(page, ['#explain-caption', '#explain-back', '#explain-next', '#view'], at);
    // Next stays where it was, however long the title and caption: a lecturer clicks on
    // without looking.
    next ??= b['#explain-next'];
    assert.ok(Math.abs(b['#explain-next'].left - next.left) < 0.5 && Math.abs(b['#explain-next'].top - next.top) < 0.5,
      `${at}: Next moved from ${JSON.stringify(next)} to ${JSON.stringify(b['#explain-next'])}`);
    // The step's geometry (its focus rectangle) on screen too, and drawn there: the segment
    // revealed, in its side's colour.
    const { step } = await page.evaluate(() => window.veerExplain.where());
    if (step.focus) {
      const [x0, y0, x1, y1] = step.focus;
      const canvas = await contentBox(page);
      const [l, t] = await page.evaluate(([x, y]) => window.veer.worldToCss(x, y), [x0, y1]);
      const [r, bot] = await page.evaluate(([x, y]) => window.veer.worldToCss(x, y), [x1, y0]);
      const rect = { left: canvas.x + l, top: canvas.y + t, right: canvas.x + r, bottom: canvas.y + bot };
      const { width, height } = page.viewportSize();
      assert.ok(rect.left >= -1 && rect.top >= -1 && rect.right <= width + 1 && rect.bottom <= height + 1,
        `${at}: the step's geometry ${JSON.stringify(rect)} is off the ${width} × ${height} screen`);
      const clip = { x: Math.max(rect.left, canvas.x), y: Math.max(rect.top, canvas.y) };
      clip.width = Math.min(rect.right, canvas.x + canvas.width) - clip.x;
      clip.height = Math.min(rect.bottom, canvas.y + canvas.height) - clip.y;
      // (A segment shorter on screen than a pose glyph may lie under it.)
      const p = await page.evaluate(() => JSON.parse(window.veer.panel()));
      const seg = p.vehicles[0]?.profiles?.[step.about.side]?.pieces?.[step.about.index];
      const onScreen = seg ? (seg.length * (r - l)) / (x1 - x0) : 0;
      if (step.about.kind === 'segment' && onScreen > 40) {
        const png = PNG.sync.read(await page.screenshot({ clip }));
        const colors = JSON.parse(await page.evaluate(() => window.veer.debugState())).colors;
        const side = step.about.side === 'right' ? colors.right : colors.left;
        assert.ok(countColor(png, side) > 0, `${at}: the ${step.about.side} segment is drawn in the step's geometry (${JSON.stringify(clip)}, ${onScreen} px)`);
      }
    }
    const [box, view] = [(await boxes(page, ['#explain'])).boxes['#explain'], b['#view']];
    const overlaps = box.left < view.right && view.left < box.right && box.top < view.bottom && view.top < box.bottom;
    assert.ok(!overlaps, `${at}: the box ${JSON.stringify(box)} covers the canvas ${JSON.stringify(view)}`);
    if (i + 1 < count) {
      await (tap ? page.tap('#explain-next') : page.click('#explain-next'));
      await nextFrame(page);
    }
  }
  await (tap ? page.tap('#explain-close') : page.click('#explain-close'));
  assert.ok(await page.locator('#explain').isHidden());
}

for (const [width, height] of [[1280, 720], [1400, 900]]) {
  test(`at ${width} × ${height} Explain's caption, Back/Next and the canvas are on screen together at every step`, async () => {
    const { page, context, errors } = await open({ viewport: { width, height } });
    await firstFrame(page);
    await page.waitForFunction(() => window.veerPlanned.of(window.veer.revision()));
    await nextFrame(page);
    // The path table fits the panel here, its shortest row too (a fleet's scrolls sideways).
    const [shown, whole] = await page.evaluate(() => [document.querySelector('.table-scroll').clientWidth, document.getElementById('paths').scrollWidth]);
    assert.ok(whole <= shown, `the table is ${whole} px wide in ${shown} px`);
    await walkExplain(page, `${width} × ${height}, the default scene`);
    // A preset of two obstacles: more steps, longer captions.
    await loadStatic(page, 'two');
    await walkExplain(page, `${width} × ${height}, two`);
    // A scene in time too.
    await loadPreset(page, 'crossing');
    await walkExplain(page, `${width} × ${height}, crossing`);
    assert.deepEqual(errors, []);
    await context.close();
  });
}

test('on a phone the canvas is a landscape frame, the timeline whole, the hint for touch, and Explain a sheet on screen', async () => {
  const { page, context, errors } = await open(PHONE);
  await firstFrame(page);
  assert.equal(await page.evaluate(() => window.innerWidth), 390, 'the page is laid out at the phone\'s width');
  const view = (await assertOnScreen(page, ['#view'], 'the phone'))['#view'];
  assert.ok(view.height / view.width <= 1, `the canvas is ${view.width} × ${view.height}`);
  assert.ok(view.width >= 300, `the canvas fills the width: ${view.width}`);
  const hint = await page.locator('#hint').innerText();
  assert.match(hint, /double-tap/);
  assert.doesNotMatch(hint, /double-click|press \?/);
  // Nothing is wider than the screen (no sideways scrolling).
  assert.ok(await page.evaluate(() => document.documentElement.scrollWidth <= window.innerWidth), 'the page scrolls sideways');

  // A scene in time: the readout of the timeline is whole, inside the screen.
  await loadPreset(page, 'crossing');
  await assertOnScreen(page, ['#clock', '#play', '#time', '#play-speed'], 'the timeline');
  assert.match(await page.locator('#clock').innerText(), /^t = [\d.]+ s of [\d.]+ s$/);

  // Explain: the panel's button is far below the canvas; tapping it shows the box at the bottom
  // of the screen, with the canvas above it, at every step.
  await page.locator('#explain-open').scrollIntoViewIfNeeded();
  await walkExplain(page, 'the phone, crossing', true);
  await page.evaluate(() => window.scrollTo(0, 0));
  await loadStatic(page, 'two');
  await page.locator('#explain-open').scrollIntoViewIfNeeded();
  await walkExplain(page, 'the phone, two', true);
  assert.deepEqual(errors, []);
  await context.close();
});

test('on a desktop the hint says double-click and offers the keys', async () => {
  const { page, context } = await open();
  await firstFrame(page);
  const hint = await page.locator('#hint').innerText();
  assert.match(hint, /double-click/);
  assert.match(hint, /press \? for the keys/);
  assert.doesNotMatch(hint, /double-tap/);
  await context.close();
});

test('the clearance column is defined, and in time says which clearance each row is', async () => {
  const { page, context } = await open();
  await firstFrame(page);
  const abbr = page.locator('#paths thead th:nth-child(4) abbr');
  assert.equal(await abbr.textContent(), 'clearance');
  const title = await abbr.getAttribute('title');
  assert.match(title, /least distance from the path to any safety circle \(obstacle radius \+ margin\)/i);
  assert.match(title, /negative: the path enters one/);
  const note = page.locator('#clearance-note');
  assert.ok(await note.isVisible());
  assert.match(await note.innerText(), /least distance from the path to any safety circle/);
  assert.doesNotMatch(await note.innerText(), /In time/);
  // The header is described by the note too (for a screen reader, and a touch screen has no tooltip).
  assert.equal(await page.locator('#paths thead th:nth-child(4)').getAttribute('aria-describedby'), 'clearance-note');
  await loadPreset(page, 'crossing');
  assert.match(await note.innerText(), /In time, the direct path's is to the circles where they start/);
  await context.close();
});

test('"Safety margin, all obstacles" shows "mixed" where the margins differ, and sets them all', async () => {
  const { page, context } = await open();
  await firstFrame(page);
  const field = page.locator('#all-margins');
  await load(page, margins(2, 20));
  assert.equal(await field.inputValue(), '');
  assert.equal(await field.getAttribute('placeholder'), 'mixed');
  await load(page, margins(5, 5));
  assert.equal(await field.inputValue(), '5');
  assert.equal(await field.getAttribute('placeholder'), '');
  await load(page, margins(2, 20));
  await field.fill('7');
  await field.press('Enter');
  await field.blur();
  await nextFrame(page);
  const s = JSON.parse(await page.evaluate(() => window.veer.scenarioJson()));
  assert.deepEqual(s.obstacles.map((o) => o.margin), [7, 7]);
  assert.equal(await field.inputValue(), '7');
  // Undo brings the mixed margins back, and the field says so.
  await page.click('#undo');
  await nextFrame(page);
  assert.equal(await field.inputValue(), '');
  assert.equal(await field.getAttribute('placeholder'), 'mixed');
  // Without obstacles, the margin a new one gets (and setting it sets that).
  await load(page, { ...margins(2, 20), obstacles: [] });
  assert.equal(await field.inputValue(), String((await page.evaluate(() => JSON.parse(window.veer.panel()))).default_margin));
  await field.fill('12');
  await field.press('Enter');
  await field.blur();
  await page.click('#add');
  await nextFrame(page);
  assert.deepEqual(JSON.parse(await page.evaluate(() => window.veer.scenarioJson())).obstacles.map((o) => o.margin), [12]);
  assert.equal(await field.inputValue(), '12');
  await context.close();
});

/** Each text in the path table on one line, every row as tall as the header. */
async function assertOneLine(page, what) {
  const cells = await page.evaluate(() => {
    const out = [];
    for (const cell of document.querySelectorAll('#paths th, #paths td')) {
      const walker = document.createTreeWalker(cell, NodeFilter.SHOW_TEXT);
      for (let n = walker.nextNode(); n; n = walker.nextNode()) {
        if (!n.textContent.trim()) continue;
        const range = document.createRange();
        range.selectNodeContents(n);
        out.push({ text: n.textContent, lines: range.getClientRects().length, height: cell.getBoundingClientRect().height });
      }
    }
    return out;
  });
  assert.ok(cells.length >= 8, `${what}: ${cells.length} cells`);
  for (const c of cells) assert.equal(c.lines, 1, `${what}: "${c.text}" wraps`);
  const heights = cells.map((c) => c.height);
  assert.ok(Math.max(...heights) - Math.min(...heights) < 1, `${what}: rows of heights ${heights}`);
}

test('table cells stay on one line and the canvas does not move for a wide table', async () => {
  const { page, context } = await open();
  await firstFrame(page);
  await page.waitForFunction(() => window.veerPlanned.of(window.veer.revision()));
  await nextFrame(page);
  const before = await contentBox(page);
  await assertOneLine(page, 'the default scene');
  // Four UAVs: each row named by its UAV too, the widest table.
  await loadPreset(page, 'gap');
  await assertOneLine(page, 'gap');
  assert.deepEqual(await contentBox(page), before, 'the canvas stays where it was');
  // The panel's width comes from the page's, not the table's: it scrolls sideways instead.
  const [panel, table] = await page.evaluate(() => [document.getElementById('panel').getBoundingClientRect().width, document.getElementById('paths').getBoundingClientRect().width]);
  assert.ok(panel <= 26 * 16 + 0.5, `panel ${panel} px for a table of ${table} px`);
  // On a phone too.
  const phone = await open(PHONE);
  await firstFrame(phone.page);
  await assertOneLine(phone.page, 'the phone');
  await phone.context.close();
  await context.close();
});

test('grid labels stay inside the canvas as the view pans', async () => {
  const { page, context } = await open();
  await firstFrame(page);
  const box = await contentBox(page);
  // Pan by 23 px steps: every label line passes every edge.
  let cut = [];
  let seen = 0;
  for (const [dx, dy] of [[23, 0], [0, 23], [-23, 0], [0, -23]]) {
    for (let i = 0; i < 6; i += 1) {
      const [x, y] = [box.x + box.width / 2, box.y + box.height / 2];
      await page.mouse.move(x, y);
      await page.mouse.down();
      await page.mouse.move(x + dx, y + dy, { steps: 2 });
      await page.mouse.up();
      await nextFrame(page);
      const out = await page.evaluate(() => {
        const frame = document.getElementById('labels').getBoundingClientRect();
        return [...document.querySelectorAll('#labels span:not(.note)')]
          .filter((s) => s.style.display !== 'none' && s.textContent)
          .map((s) => ({ text: s.textContent, r: s.getBoundingClientRect().toJSON(), frame: frame.toJSON() }));
      });
      seen += out.length;
      cut.push(...out.filter(({ r, frame }) => r.left < frame.left - 0.5 || r.right > frame.right + 0.5 || r.top < frame.top - 0.5 || r.bottom > frame.bottom + 0.5));
    }
  }
  assert.ok(seen > 50, `${seen} labels`);
  assert.deepEqual(cut.map((c) => `${c.text} at ${JSON.stringify(c.r)} in ${JSON.stringify(c.frame)}`), []);
  await context.close();
});
