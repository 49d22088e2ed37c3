// End-to-end ids on the canvas (issue 14): every obstacle's id above its safety circle and every
// UAV's beside its icon, where the app projects them (`worldToCss`), following zoom and the
// time shown, and drawn there (dark text pixels in the screenshot).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { start, panel, scene, nextFrame, canvasPixels, contentBox, loadPreset, pixel } from './support.mjs';

/** The ids' boxes, in the canvas's content box (CSS px), by text. */
async function idBoxes(page) {
  const box = await contentBox(page);
  const list = await page.locator('#ids span:not([hidden])').evaluateAll((spans) =>
    spans.map((s) => {
      const r = s.getBoundingClientRect();
      return { text: s.textContent, kind: s.dataset.kind, x: r.left, y: r.top, width: r.width, height: r.height };
    }));
  return Object.fromEntries(list.map((l) => [l.text, { ...l, x: l.x - box.x, y: l.y - box.y }]));
}

/** Checks each id is at its point: an obstacle's centred above the top of its safety circle
 * (where it is at time `t`), a UAV's just right of `uavs[i]` or its start. */
async function assertPlaced(page, t, uavs) {
  const s = await scene(page);
  const boxes = await idBoxes(page);
  assert.equal(Object.keys(boxes).length, s.obstacles.length + s.vehicles.length, Object.keys(boxes).join(' '));
  for (const o of s.obstacles) {
    const v = o.velocity ?? { x: 0, y: 0 };
    const [x, y] = await page.evaluate(([a, b]) => window.veer.worldToCss(a, b), [o.x + v.x * t, o.y + v.y * t + o.radius + o.margin]);
    const b = boxes[o.id];
    assert.ok(b && b.kind === 'obstacle', o.id);
    assert.ok(Math.abs(b.x + b.width / 2 - x) <= 1.5, `${o.id} centred on ${x}: ${JSON.stringify(b)}`);
    assert.ok(b.y + b.height <= y + 1 && b.y + b.height >= y - b.height, `${o.id} just above ${y}: ${JSON.stringify(b)}`);
  }
  for (const [i, v] of s.vehicles.entries()) {
    // Centred 30 px behind the start pose; in flight, 30 px below the icon.
    const flying = uavs?.[i] && t > 0;
    const at = flying ? uavs[i] : [v.start.x, v.start.y];
    let [x, y] = await page.evaluate(([a, b]) => window.veer.worldToCss(a, b), at);
    const h = (v.start.heading * Math.PI) / 180;
    if (flying) y += 30;
    else [x, y] = [x - 30 * Math.cos(h), y + 30 * Math.sin(h)];
    const b = boxes[v.id];
    assert.ok(b && b.kind === 'uav', v.id);
    assert.ok(Math.abs(b.x + b.width / 2 - x) <= 1.5 && Math.abs(b.y + b.height / 2 - y) <= 1.5, `${v.id} by ${[x, y]}: ${JSON.stringify(b)}`);
  }
  return boxes;
}

/** Dark (text) pixels inside box `b` of the canvas screenshot `png`. */
function darkIn(png, b) {
  let n = 0;
  for (let y = Math.ceil(b.y); y < b.y + b.height; y += 1) {
    for (let x = Math.ceil(b.x); x < b.x + b.width; x += 1) {
      if (x < 0 || y < 0 || x >= png.width || y >= png.height) continue;
      const i = (y * png.width + x) * 4;
      if (png.data[i] + png.data[i + 1] + png.data[i + 2] < 3 * 90) n += 1;
    }
  }
  return n;
}

test('each obstacle and UAV has its id on the canvas, where the app projects it, and drawn there', async () => {
  const { page, context, errors } = await start();
  await nextFrame(page);
  let boxes = await assertPlaced(page, 0, null);
  const png = await canvasPixels(page);
  for (const b of Object.values(boxes)) {
    assert.ok(darkIn(png, b) >= 4, `the id ${b.text} is drawn (${darkIn(png, b)} dark pixels in ${JSON.stringify(b)})`);
  }
  // Dragged, an obstacle's id follows it at every step of the drag (read from the selection),
  // and the whole scene again once it is dropped.
  const state = await nextFrame(page);
  const [ox, oy] = state.obstacles[0].css;
  const canvas = await contentBox(page);
  await page.mouse.move(canvas.x + ox, canvas.y + oy);
  await page.mouse.down();
  for (let i = 1; i <= 3; i += 1) {
    await page.mouse.move(canvas.x + ox + 15 * i, canvas.y + oy + 10 * i);
    await nextFrame(page);
    await assertPlaced(page, 0, null);
  }
  await page.mouse.up();
  await nextFrame(page);
  await assertPlaced(page, 0, null);
  // Zoomed, they follow.
  const box = await contentBox(page);
  await page.mouse.move(box.x + box.width * 0.3, box.y + box.height * 0.6);
  await page.mouse.wheel(0, -400);
  await nextFrame(page);
  boxes = await assertPlaced(page, 0, null);
  assert.deepEqual(errors, []);
  await context.close();
});

test('in time, a moving obstacle\'s id and a UAV\'s follow them along the timeline', async () => {
  const { page, context, errors } = await start();
  await loadPreset(page, 'crossing');
  await assertPlaced(page, 0, (await panel(page)).timeline.uavs);
  // (The panel says the conflict is in time: at rest the direct path clears o1.)
  assert.match(await page.locator('#reason').textContent(), /would meet o1 in flight \(it moves\)/);
  // Scrub to 20 s: o1 has moved 200 m; its id with it, the UAV's with the UAV.
  await page.locator('#time').fill('20');
  await nextFrame(page);
  const p = await panel(page);
  assert.ok(Math.abs(p.timeline.time - 20) < 1e-9, `t = ${p.timeline.time}`);
  await assertPlaced(page, p.timeline.time, p.timeline.uavs);
  assert.deepEqual(errors, []);
  await context.close();
});

test('each UAV of a fleet is drawn in its own colour', async () => {
  const { page, context, errors } = await start();
  await loadPreset(page, 'gap');
  // Nothing hovered or selected: no highlight ring over a pose.
  await page.mouse.move(0, 0);
  await page.evaluate(() => window.veer.clearSelection());
  const state = await nextFrame(page);
  assert.equal(state.hover ?? null, null);
  const s = await scene(page);
  const png = await canvasPixels(page);
  const colours = [];
  for (const v of s.vehicles) {
    // On the icon's body, 5 px behind its centre (a mark may sit on the centre itself).
    const [x, y] = await page.evaluate(([a, b]) => window.veer.worldToCss(a, b), [v.start.x, v.start.y]);
    const h = (v.start.heading * Math.PI) / 180;
    colours.push(pixel(png, x - 5 * Math.cos(h), y + 5 * Math.sin(h)));
  }
  // The panel's swatches of the second, third, … UAV's paths are its colour too.
  await page.waitForFunction(() => document.querySelectorAll('#paths tbody tr').length > 0);
  const swatches = await page.locator('#paths tbody tr').evaluateAll((rows) => rows.map((tr) => [tr.cells[0].textContent, getComputedStyle(tr.querySelector('.swatch')).backgroundColor]));
  let checked = 0;
  for (const [i, v] of s.vehicles.entries()) {
    if (i === 0) continue;
    // (A UAV flying its direct path has only the direct path's row.)
    const rows = swatches.filter(([name]) => name.startsWith(`${v.id} `) && !name.includes('direct'));
    for (const [name, bg] of rows) {
      checked += 1;
      const rgb = bg.match(/\d+/g).slice(0, 3).map(Number);
      const d = Math.max(...rgb.map((c, n) => Math.abs(c - colours[i][n])));
      assert.ok(d <= 8, `${name}: swatch ${bg} is the drawn rgb(${colours[i]})`);
    }
  }
  assert.ok(checked >= 2, JSON.stringify(swatches));
  for (let i = 0; i < colours.length; i += 1) {
    for (let j = 0; j < i; j += 1) {
      const d = Math.max(...colours[i].map((c, n) => Math.abs(c - colours[j][n])));
      assert.ok(d > 40, `${s.vehicles[i].id} rgb(${colours[i]}) and ${s.vehicles[j].id} rgb(${colours[j]}) differ`);
    }
  }
  assert.deepEqual(errors, []);
  await context.close();
});
