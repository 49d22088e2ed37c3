// End-to-end teaching mode (issue 8): Explain walks the construction step by step, each step
// drawing what it says (the app's layer counts and the pixels), and back returns exactly; the
// PNG export writes the view at 2× with the page's labels.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { PNG } from 'pngjs';
import { open, firstFrame, nextFrame, canvasPixels, countColor, pixel, hex } from './support.mjs';

/** Instances per layer, by name, from the debug state. */
const LAYERS = ['grid', 'obstacles', 'safety', 'construction', 'direct', 'candidates', 'chosen', 'poses', 'highlights'];
function layers(state) {
  return Object.fromEntries(state.layers.map(([i, discs, strokes, glyphs]) => [LAYERS[i], discs + strokes + glyphs]));
}

async function step(page, button) {
  await page.click(button);
  // The steps come from the planning worker (the extras wasm's `explain`).
  await page.waitForFunction(() => window.veerExplain.ready());
  // The buttons are below the canvas: bring it back into view for the screenshots.
  await page.evaluate(() => window.scrollTo(0, 0));
  return nextFrame(page);
}

test('Explain steps through the construction, each step drawing what it says, and back returns exactly', async () => {
  const { page, context, errors } = await open({});
  await firstFrame(page);
  // The extras wasm's plan: the default scene has a shorter path than the book's, drawn wide.
  await page.waitForFunction(() => window.veerPlanned.of(window.veer.revision()));
  const start = await nextFrame(page);
  const before = layers(start);
  assert.ok(before.candidates > 0 && before.chosen > 0, 'the default scene detours');
  let state = await step(page, '#explain-open');
  const where = () => page.evaluate(() => window.veerExplain.where());
  let w = await where();
  assert.equal(w.index, 0);
  assert.match(await page.locator('#explain-title').textContent(), /direct Dubins path/);
  assert.match(await page.locator('#explain-formula').textContent(), /L = ρ·α₁ \+ d \+ ρ·α₂/);
  // Step 1: the direct path and the turn circles; no candidate, no emphasis of a choice.
  let l = layers(state);
  assert.ok(l.direct > 0 && l.construction > 0, JSON.stringify(l));
  assert.equal(l.candidates, 0);
  assert.equal(l.chosen, 0);
  const first = await canvasPixels(page);
  assert.equal(countColor(first, state.colors.left), 0, 'no left path drawn');
  assert.equal(countColor(first, state.colors.right), 0, 'no right path drawn');
  const firstLayers = l;
  // With the table of all six Dubins words, the shortest marked: the direct path's word.
  const rows = await page.locator('#explain-words tbody tr').evaluateAll((trs) => trs.map((tr) => [...tr.cells].map((c) => c.textContent)));
  assert.deepEqual(rows.map((r) => r[0].slice(0, 3)), ['LSL', 'LSR', 'RSL', 'RSR', 'RLR', 'LRL']);
  const direct = (await page.evaluate(() => JSON.parse(window.veer.panel()))).vehicles[0].paths.find((x) => x.name === 'direct');
  const marked = rows.filter((r) => r[0].endsWith('(shortest)'));
  assert.equal(marked.length, 1);
  assert.equal(marked[0][0], `${direct.word.replaceAll(' ', '')} (shortest)`);
  assert.equal(marked[0][1], `${direct.length.toFixed(1)} m`);
  // A word clicked is drawn over the picture, along its points; clicked again, hidden.
  const other = (await where()).step.words.find((x) => !x.shortest && x.length !== null);
  await page.locator('#explain-words button', { hasText: other.word }).click();
  const d = await page.locator(`#explain-marks path[data-word="${other.word}"]`).getAttribute('d');
  const from = d.match(/-?[\d.]+/g).slice(0, 2).map(Number);
  const want = await page.evaluate(([x, y]) => window.veer.worldToCss(x, y), other.points[0]);
  assert.ok(Math.abs(from[0] - want[0]) < 0.1 && Math.abs(from[1] - want[1]) < 0.1, `${from} at ${want}`);
  await page.locator('#explain-words button', { hasText: other.word }).click();
  assert.equal(await page.locator('#explain-marks path').count(), 0);

  // Step 2: the obstacle hit is ringed.
  state = await step(page, '#explain-next');
  assert.match(await page.locator('#explain-title').textContent(), /Where it meets o1/);
  assert.ok(await page.locator('#explain-words').isHidden(), 'the table is the direct step\'s');
  assert.equal(layers(state).highlights, firstLayers.highlights + 1);

  // The left path, segment by segment: each step draws one segment more, in the left colour.
  let drawn = 0;
  let leftPixels = 0;
  for (;;) {
    state = await step(page, '#explain-next');
    w = await where();
    if (!/left path/.test(w.step.title)) break;
    l = layers(state);
    assert.ok(l.candidates > drawn, `step ${w.index}: ${l.candidates} candidate strokes after ${drawn}`);
    drawn = l.candidates;
    assert.equal(l.chosen, 0);
    const png = await canvasPixels(page);
    const n = countColor(png, state.colors.left);
    // The view goes to the step's geometry (so pixel counts differ from step to step).
    assert.ok(n > 0, `step ${w.index}: the left path is drawn`);
    leftPixels = Math.max(leftPixels, n);
    const [x0, y0, x1, y1] = await page.evaluate(() => window.veer.viewBox());
    const [f0, g0, f1, g1] = w.step.focus;
    const q = 0.01 * Math.max(f1 - f0, g1 - g0);
    assert.ok(x0 <= f0 + q && y0 <= g0 + q && x1 >= f1 - q && y1 >= g1 - q, `step ${w.index}: the view ${[x0, y0, x1, y1]} shows the step's geometry ${w.step.focus}`);
    assert.equal(countColor(png, state.colors.right), 0);
    // Each step's notes name what is drawn so far.
    assert.ok(state.notes.length <= w.step.reveal[0]);
    // Its marks (c, c₁, T₁, …) labelled where the app projects them.
    const marks = await page.locator('#explain-marks text').evaluateAll((ts) => ts.map((t) => [t.textContent, Number(t.getAttribute('x')), Number(t.getAttribute('y'))]));
    assert.equal(marks.length, w.step.marks.length);
    for (const [i, m] of w.step.marks.entries()) {
      const [x, y] = await page.evaluate(([a, b]) => window.veer.worldToCss(a, b), [m.x, m.y]);
      assert.deepEqual([marks[i][0], Math.round(marks[i][1] - 5 - x), Math.round(marks[i][2] + 5 - y)], [m.label, 0, 0]);
    }
    if (/A tangent/.test(w.step.caption)) assert.deepEqual(marks.map((m) => m[0]).sort(), ['T₁', 'T₂', 'c₁', 'c₂'].sort());
    // An arc's own circle drawn with it (a grown turn circle too), at the projected radius.
    const rings = await page.locator('#explain-marks circle.circle').evaluateAll((cs) => cs.map((c) => ['cx', 'cy', 'r'].map((k) => Number(c.getAttribute(k)))));
    assert.equal(rings.length, w.step.circles.length);
    for (const [i, [x, y, r]] of w.step.circles.entries()) {
      const [cx, cy] = await page.evaluate(([a, b]) => window.veer.worldToCss(a, b), [x, y]);
      const [ex] = await page.evaluate(([a, b]) => window.veer.worldToCss(a, b), [x + r, y]);
      assert.ok(Math.abs(rings[i][0] - cx) < 0.01 && Math.abs(rings[i][1] - cy) < 0.01 && Math.abs(rings[i][2] - (ex - cx)) < 0.01, `${rings[i]}`);
    }
  }
  assert.ok(leftPixels > 100, 'the whole left path is drawn');
  assert.match(w.step.title, /right path, segment 1/);
  // Then the right one, then the choice with its reason.
  while (!/The choice/.test(w.step.title)) {
    state = await step(page, '#explain-next');
    w = await where();
  }
  assert.equal(w.index, w.count - 2);
  l = layers(state);
  assert.ok(l.chosen > 0 && l.candidates === before.candidates, JSON.stringify(l));
  assert.match(await page.locator('#explain-caption').textContent(), /shorter than the (left|right) \(.*A shorter path still is flown/);
  // Last, what the path flown does instead of the book's construction, as the panel says it.
  state = await step(page, '#explain-next');
  w = await where();
  assert.equal(w.index, w.count - 1);
  assert.ok(await page.locator('#explain-next').isDisabled());
  assert.equal(w.step.title, 'Shorter still');
  const caption = await page.locator('#explain-caption').textContent();
  const shorter = await page.evaluate(() => window.veerPlanned.of(window.veer.revision()).shorter[0]);
  assert.ok(caption.startsWith(shorter.sentence), caption);
  assert.match(caption, /touches o1/);
  assert.deepEqual(layers(state), l, 'the choice drawn as it was');

  // Back with the arrow keys to the first step: the same state and the same pixels.
  await page.locator('#view').focus();
  for (let i = w.count - 1; i > 0; i -= 1) await page.keyboard.press('ArrowLeft');
  state = await nextFrame(page);
  assert.equal((await where()).index, 0);
  assert.deepEqual(layers(state), firstLayers);
  const again = await canvasPixels(page);
  assert.ok(Buffer.compare(first.data, again.data) === 0, 'the first step looks exactly as before');

  // Escape in Explain's box leaves it: the layers as they were.
  await page.locator('#explain-next').focus();
  await page.keyboard.press('Escape');
  state = await nextFrame(page);
  assert.ok(await page.locator('#explain').isHidden());
  assert.deepEqual(layers(state), before);
  assert.deepEqual(errors, []);
  await context.close();
});

for (const [backend, init] of [['WebGPU', undefined], ['WebGL2', () => delete Navigator.prototype.gpu]]) test(`Export PNG writes the view at 2×, with the labels (${backend})`, async () => {
  const { page, context } = await open({ init });
  let state = await firstFrame(page);
  assert.equal(state.backend, backend);
  await page.check('#show-construction');
  state = await nextFrame(page);
  assert.ok(state.notes.length > 0, 'construction notes are shown');
  await page.selectOption('#png-scale', '2');
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#export-png')]);
  assert.equal(download.suggestedFilename(), 'veer-figure.png');
  const png = PNG.sync.read(readFileSync(await download.path()));
  const [cw, ch] = state.canvas_px.map((px) => px / state.pixel_ratio);
  assert.deepEqual([png.width, png.height], [cw * 2, ch * 2]);
  // What the app drew, at twice the coordinates.
  let checked = 0;
  for (const probe of state.probes) {
    const [x, y] = probe.css.map((c) => c * 2);
    if (x < 0 || y < 0 || x >= png.width || y >= png.height) continue;
    const [r, g, b] = pixel(png, x, y);
    const want = hex(probe.color);
    assert.ok(Math.max(Math.abs(r - want[0]), Math.abs(g - want[1]), Math.abs(b - want[2])) <= 3, `${probe.name}: rgb(${r},${g},${b})`);
    checked += 1;
  }
  assert.ok(checked >= 3);
  // The labels are in the image: dark text pixels at a note's place (the canvas has none there).
  const note = state.notes[0];
  let dark = 0;
  for (let dy = -8; dy <= 8; dy += 1) {
    for (let dx = -30; dx <= 30; dx += 1) {
      const [r, g, b] = pixel(png, note.css[0] * 2 + dx, note.css[1] * 2 + dy);
      if (r + g + b < 200) dark += 1;
    }
  }
  assert.ok(dark > 10, `${dark} dark pixels at the note "${note.text}"`);
  // The canvas is back to its own size and view.
  const after = await nextFrame(page);
  assert.deepEqual(after.canvas_px, state.canvas_px);
  assert.equal(after.pixels_per_metre, state.pixels_per_metre);
  await context.close();
});
