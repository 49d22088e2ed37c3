// End-to-end editing (issue 6): drag obstacles, edges, poses and headings, add and delete, undo
// and redo, links, files, touch and keyboard, each checked on the app's state and its pixels.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { start, panel, scene, pageXY, open, firstFrame, nextFrame, contentBox, canvasPixels, countColor, pixel, hex, worldAt as at } from './support.mjs';

/** The formats' example with its obstacle moved clear of the direct path (at y = 130). */
const CLEAR = {
  vehicles: [{ id: 'uav1', start: { x: 0, y: 0, heading: 0 }, goal: { x: 400, y: 100, heading: 90 }, turn_radius: 50, speed: 20 }],
  obstacles: [{ id: 'o1', x: 200, y: 130, radius: 30, margin: 10 }],
};



async function load(page, scenario) {
  await page.evaluate((s) => window.veer.loadScenario(JSON.stringify(s)), scenario);
  return nextFrame(page);
}


async function drag(page, from, to, steps = 12) {
  await page.mouse.move(...from);
  await page.mouse.down();
  await page.mouse.move(...to, { steps });
  await page.mouse.up();
  return nextFrame(page);
}

test('dragging an obstacle onto the path detours round it, and across it flips the side', async () => {
  const { page, context, errors } = await start();
  let state = await load(page, CLEAR);
  assert.deepEqual(state.chosen, ['direct']);
  assert.deepEqual(state.candidates, [0]);

  state = await drag(page, await at(page, 200, 130), await at(page, 200, 40));
  assert.equal(state.chosen[0], 'right', 'o1 at (200, 40): the right detour is shorter');
  assert.equal(state.candidates[0], 2, 'both candidates are planned');
  const s1 = await scene(page);
  assert.ok(Math.abs(s1.obstacles[0].y - 40) < 1 && Math.abs(s1.obstacles[0].x - 200) < 1, JSON.stringify(s1.obstacles[0]));
  // Both trajectories are drawn, each in its colour.
  let png = await canvasPixels(page);
  assert.ok(countColor(png, state.colors.left) > 150, 'the left trajectory is drawn');
  assert.ok(countColor(png, state.colors.right) > 150, 'the right trajectory is drawn');
  const chosen = state.probes.find((p) => p.name === 'chosen');
  assert.equal(chosen.color, state.colors.right);

  state = await drag(page, await at(page, 200, 40), await at(page, 200, 5));
  assert.equal(state.chosen[0], 'left', 'o1 at (200, 5): the side flips');
  png = await canvasPixels(page);
  assert.ok(countColor(png, state.colors.left) > 150 && countColor(png, state.colors.right) > 150);
  assert.equal((await panel(page)).vehicles[0].chosen, 'left');
  assert.deepEqual(errors, []);
  await context.close();
});

test('dragging the safety-circle edge resizes the margin; a heading knob rotates the pose', async () => {
  const { page, context } = await start();
  let state = await load(page, CLEAR);
  const o = state.obstacles[0];
  // Grab the ring on its right side and pull it 20 px outwards.
  const from = await pageXY(page, [o.css[0] + o.safety_css, o.css[1]]);
  state = await drag(page, from, [from[0] + 20, from[1]]);
  const margin = (await scene(page)).obstacles[0].margin;
  const mPerPx = 1 / (state.pixels_per_metre / state.pixel_ratio);
  assert.ok(Math.abs(margin - (10 + 20 * mPerPx)) < 2 * mPerPx, `margin ${margin}`);
  assert.equal((await scene(page)).obstacles[0].radius, 30, 'the radius stays');
  assert.equal((await panel(page)).selected.margin, margin, 'the panel shows the selection');

  // The goal's heading knob (heading 90°: above the goal) dragged to its right → heading 0°.
  const v = state.vehicles[0];
  const knob = await pageXY(page, v.goal_handle);
  const goal = await pageXY(page, v.goal);
  await drag(page, knob, [goal[0] + 40, goal[1]]);
  const heading = (await scene(page)).vehicles[0].goal.heading;
  assert.ok(heading < 1 || heading > 359, `heading ${heading}`);
  await context.close();
});

test('double-click adds an obstacle, Delete removes it, and undo/redo restore the exact scenes', async () => {
  const { page, context } = await start();
  await load(page, CLEAR);
  const before = await page.evaluate(() => window.veer.scenarioJson());
  const p = await at(page, 300, -60);
  await page.mouse.dblclick(...p);
  await nextFrame(page);
  const added = await scene(page);
  assert.equal(added.obstacles.length, 2);
  assert.equal(added.obstacles[1].id, 'o2');
  assert.equal((await panel(page)).selected.id, 'o2', 'the new obstacle is selected');
  const afterAdd = await page.evaluate(() => window.veer.scenarioJson());
  await page.keyboard.press('Delete');
  await nextFrame(page);
  assert.equal((await scene(page)).obstacles.length, 1);
  const afterDelete = await page.evaluate(() => window.veer.scenarioJson());

  await page.keyboard.press('Control+z');
  await nextFrame(page);
  assert.equal(await page.evaluate(() => window.veer.scenarioJson()), afterAdd);
  await page.keyboard.press('Control+z');
  await nextFrame(page);
  assert.equal(await page.evaluate(() => window.veer.scenarioJson()), before);
  await page.keyboard.press('Control+Shift+z');
  await nextFrame(page);
  assert.equal(await page.evaluate(() => window.veer.scenarioJson()), afterAdd);
  await page.keyboard.press('Control+y');
  await nextFrame(page);
  assert.equal(await page.evaluate(() => window.veer.scenarioJson()), afterDelete);
  // The buttons do the same.
  await page.click('#undo');
  await nextFrame(page);
  assert.equal(await page.evaluate(() => window.veer.scenarioJson()), afterAdd);
  await page.click('#redo');
  await nextFrame(page);
  assert.equal(await page.evaluate(() => window.veer.scenarioJson()), afterDelete);
  await context.close();
});

test('a shared link reloads to the identical scene, and a reload keeps the scene', async () => {
  const { page, context } = await start();
  await load(page, CLEAR);
  await drag(page, await at(page, 200, 130), await at(page, 183.3, 47.7));
  const edited = await page.evaluate(() => window.veer.scenarioJson());
  const link = await page.evaluate(() => location.hash);
  assert.match(link, /^#v1\.[A-Za-z0-9_-]+$/);
  assert.equal(link.slice(1), await page.evaluate(() => window.veerLinkOf(window.veer.scenarioJson())));

  // A fresh browser profile (no saved scene) opening the link.
  const other = await open({ path: link });
  await firstFrame(other.page);
  assert.equal(await other.page.evaluate(() => window.veer.scenarioJson()), edited);
  await other.context.close();

  // The same profile reloading without the fragment gets its saved scene back.
  const again = await open({ context, path: '' });
  await firstFrame(again.page);
  assert.equal(await again.page.evaluate(() => window.veer.scenarioJson()), edited);
  // The page's link is byte for byte what `share::encode` writes: the example scenario's link
  // in docs/formats.md.
  const formats = readFileSync(new URL('../../docs/formats.md', import.meta.url), 'utf8');
  const example = formats.match(/```text\n#(v1\.[A-Za-z0-9_-]+)\n```/)[1];
  const defaultScene = readFileSync(new URL('../fixtures/scenario.json', import.meta.url), 'utf8');
  await again.page.evaluate((json) => window.veer.loadScenario(json), defaultScene);
  assert.equal(await again.page.evaluate(() => window.veerLinkOf(window.veer.scenarioJson())), example);
  await context.close();
});

test('export downloads the scene; a tampered link or a broken file shows why and changes nothing', async () => {
  const { page, context } = await start();
  await load(page, CLEAR);
  const before = await page.evaluate(() => window.veer.scenarioJson());
  for (const [name, text, pattern] of [
    ['broken.json', '{"vehicles": [', /could not be opened: .*EOF|could not be opened: .*line/],
    ['field.json', JSON.stringify({ ...CLEAR, extra: 1 }), /unknown field `extra`/],
    ['negative.json', JSON.stringify({ ...CLEAR, vehicles: [{ ...CLEAR.vehicles[0], turn_radius: -5 }] }), /vehicles\[0\]\.turn_radius/],
    ['huge.json', ' '.repeat(1_000_001), /limit is 1000000/],
  ]) {
    await page.setInputFiles('#import', { name, mimeType: 'application/json', buffer: Buffer.from(text) });
    await page.waitForFunction((n) => document.getElementById('file-status').textContent.includes(n), name);
    const status = await page.locator('#file-status').textContent();
    assert.match(status, pattern, status);
    assert.match(status, /unchanged/);
    assert.equal(await page.evaluate(() => window.veer.scenarioJson()), before, `${name} changed the scene`);
  }
  // Export downloads the scene in the CLI's format.
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#export')]);
  assert.equal(download.suggestedFilename(), 'veer-scenario.json');
  const { readFile } = await import('node:fs/promises');
  assert.equal(await readFile(await download.path(), 'utf8'), before);
  // A good file is taken.
  const good = { ...CLEAR, obstacles: [{ ...CLEAR.obstacles[0], x: 123 }] };
  await page.setInputFiles('#import', { name: 'good.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(good)) });
  await page.waitForFunction(() => document.getElementById('file-status').textContent.startsWith('Opened'));
  assert.equal((await scene(page)).obstacles[0].x, 123);
  await context.close();

  // A tampered link: the page opens with its default scene and says why.
  const bad = await open({ path: '#v1.eyJ2ZWhpY2xlcyI6' });
  await firstFrame(bad.page);
  assert.match(await bad.page.locator('#file-status').textContent(), /link's scene could not be opened/);
  assert.equal((await bad.page.evaluate(() => JSON.parse(window.veer.scenarioJson()))).obstacles[0].id, 'o1');
  await bad.context.close();
});

test('a touch drag moves an obstacle', async () => {
  const { page, context } = await start({ hasTouch: true });
  await load(page, CLEAR);
  const cdp = await context.newCDPSession(page);
  const [x0, y0] = await at(page, 200, 130);
  const [x1, y1] = await at(page, 200, 40);
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: x0, y: y0 }] });
  for (let i = 1; i <= 10; i += 1) {
    const t = i / 10;
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: x0 + (x1 - x0) * t, y: y0 + (y1 - y0) * t }] });
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  const state = await nextFrame(page);
  const o = (await scene(page)).obstacles[0];
  assert.ok(Math.abs(o.y - 40) < 2, `o1 at (${o.x}, ${o.y})`);
  assert.notEqual(state.chosen[0], 'direct');
  await context.close();
});

test('keyboard only: Tab selects, arrows move, +/- resize, [ ] rotate, Delete and undo', async () => {
  const { page, context } = await start();
  await load(page, CLEAR);
  await page.focus('#view');
  await page.keyboard.press('Tab');
  assert.equal((await panel(page)).selected.kind, 'start');
  await page.keyboard.press('[');
  assert.equal((await scene(page)).vehicles[0].start.heading, 5);
  await page.keyboard.press('Shift+]');
  assert.equal((await scene(page)).vehicles[0].start.heading, 350);
  await page.keyboard.press('Tab');
  await page.keyboard.press('Tab');
  assert.equal((await panel(page)).selected.id, 'o1');
  const y0 = (await scene(page)).obstacles[0].y;
  for (let i = 0; i < 3; i += 1) await page.keyboard.press('ArrowDown');
  await page.keyboard.press('Shift+ArrowDown');
  const moved = (await scene(page)).obstacles[0];
  assert.ok(moved.y < y0, `y ${y0} → ${moved.y}`);
  assert.equal(moved.x, 200);
  await page.keyboard.press('+');
  assert.ok(Math.abs((await scene(page)).obstacles[0].radius - 33) < 1e-9);
  await page.keyboard.press('-');
  assert.ok(Math.abs((await scene(page)).obstacles[0].radius - 30) < 1e-9);
  await page.keyboard.press('Delete');
  assert.equal((await scene(page)).obstacles.length, 0);
  await page.keyboard.press('Control+z');
  assert.equal((await scene(page)).obstacles.length, 1);
  // Past the last object Tab leaves the canvas.
  await page.focus('#view');
  await page.evaluate(() => window.veer.clearSelection());
  for (let i = 0; i < 3; i += 1) await page.keyboard.press('Tab');
  await page.keyboard.press('Tab');
  assert.notEqual(await page.evaluate(() => document.activeElement.id), 'view');
  // '?' lists the keys; while they are shown the keys do not reach the scene behind, and
  // Escape closes them.
  await page.focus('#view');
  await page.keyboard.press('Tab');
  const selected = (await panel(page)).selected;
  const before = await page.evaluate(() => window.veer.scenarioJson());
  await page.keyboard.press('?');
  assert.equal(await page.locator('#keys').isVisible(), true);
  for (const key of ['ArrowDown', '+', '[', 'Delete', 'Control+z']) await page.keyboard.press(key);
  assert.equal(await page.evaluate(() => window.veer.scenarioJson()), before);
  await page.keyboard.press('Escape');
  assert.equal(await page.locator('#keys').isVisible(), false);
  assert.deepEqual((await panel(page)).selected, selected, 'the selection stays');
  await context.close();
});

test('the panel sets parameters, refuses bad values and names the fault in the page', async () => {
  const { page, context } = await start();
  await load(page, CLEAR);
  await page.fill('#turn-radius', '80');
  await page.press('#turn-radius', 'Enter');
  await nextFrame(page);
  assert.equal((await scene(page)).vehicles[0].turn_radius, 80);
  const before = await page.evaluate(() => window.veer.scenarioJson());
  await page.fill('#turn-radius', '-3');
  await page.press('#turn-radius', 'Enter');
  assert.match(await page.locator('#input-error').textContent(), /turn_radius: must be greater than 0/);
  assert.equal(await page.evaluate(() => window.veer.scenarioJson()), before);
  await page.uncheck('#show-left');
  assert.equal((await panel(page)).layers.left, false);
  // An obstacle over the goal: the fault is said next to the goal.
  await load(page, { ...CLEAR, obstacles: [{ ...CLEAR.obstacles[0], x: 400, y: 90 }] });
  const fault = page.locator('#fault');
  await fault.waitFor({ state: 'visible' });
  assert.match(await fault.textContent(), /goal is inside the safety circle of obstacle o1/);
  assert.match(await page.locator('#errors').textContent(), /goal is inside/);
  const box = await fault.boundingBox();
  const goal = await at(page, 400, 100);
  assert.ok(Math.hypot(box.x - goal[0], box.y - goal[1]) < 40, `fault label at ${box.x},${box.y}; goal at ${goal}`);
  // A moving obstacle: the scene is planned in time and gets a timeline (timeline.test.mjs).
  assert.ok(await page.locator('#timeline').isHidden());
  await load(page, { ...CLEAR, obstacles: [{ ...CLEAR.obstacles[0], velocity: { x: -5, y: 0 } }] });
  await page.locator('#timeline').waitFor({ state: 'visible' });
  // Presets load.
  await page.selectOption('#preset', 'ring');
  await page.click('#load-preset');
  await nextFrame(page);
  assert.equal((await panel(page)).vehicles[0].chosen, null);
  await context.close();
});

test('the profile plot marks the point on the path, and hovering the path marks the plot', async () => {
  const { page, context } = await start();
  let state = await firstFrame(page);
  await page.setViewportSize({ width: 900, height: 900 });
  state = await nextFrame(page);
  const plot = await page.locator('#profile').boundingBox();
  // Half-way along the plot's axis (28 px of labels on the left, 6 on the right).
  await page.mouse.move(plot.x + 28 + (plot.width - 34) / 2, plot.y + plot.height / 2);
  state = await nextFrame(page);
  let p = await panel(page);
  const chosen = p.vehicles[0].paths.find((q) => q.chosen);
  const longest = Math.max(...p.vehicles[0].paths.map((q) => q.length));
  assert.ok(Math.abs(p.marker_s - longest / 2) < longest / 100, `marker at ${p.marker_s} of ${longest}`);
  assert.ok(state.marker_css, 'the canvas marks the point');
  const png = await canvasPixels(page);
  const [mx, my] = state.marker_css;
  let ring = 0;
  for (let dy = -8; dy <= 8; dy += 1) {
    for (let dx = -8; dx <= 8; dx += 1) {
      const c = pixel(png, mx + dx, my + dy);
      const h = hex(state.colors.highlight);
      if (c.every((v, i) => Math.abs(v - h[i]) <= 3)) ring += 1;
    }
  }
  assert.ok(ring >= 10, `${ring} highlight pixels round the marker`);
  // Leaving the plot clears it; hovering the chosen path on the canvas sets it again.
  await page.mouse.move(plot.x + plot.width / 2, plot.y - 40);
  await nextFrame(page);
  const probe = state.probes.find((q) => q.name === 'chosen');
  const box = await contentBox(page);
  await page.mouse.move(box.x + probe.css[0], box.y + probe.css[1]);
  await nextFrame(page);
  p = await panel(page);
  assert.ok(p.marker_s > 0 && p.marker_s < chosen.length, `hovering the path marks s = ${p.marker_s}`);
  await context.close();
});

test('Export SVG writes the figure `veer svg` writes for the same scene and view', async () => {
  const cli = process.env.VEER_CLI;
  assert.ok(cli, 'VEER_CLI must name the built `veer` binary (cargo xtask test sets it)');
  const { execFileSync } = await import('node:child_process');
  const { writeFileSync, readFileSync, mkdtempSync } = await import('node:fs');
  const { join } = await import('node:path');
  const { tmpdir } = await import('node:os');
  const { page, context } = await start();
  await load(page, CLEAR);
  await drag(page, await at(page, 200, 130), await at(page, 200, 40));
  await page.uncheck('#show-left');
  await nextFrame(page);
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#export-svg')]);
  assert.equal(download.suggestedFilename(), 'veer-figure.svg');
  const fromPage = readFileSync(await download.path(), 'utf8');
  const [x0, y0, x1, y1, w, h] = await page.evaluate(() => window.veer.viewBox());
  const dir = mkdtempSync(join(tmpdir(), 'veer-svg-'));
  const file = join(dir, 'scene.json');
  writeFileSync(file, await page.evaluate(() => window.veer.scenarioJson()));
  const fromCli = execFileSync(cli, ['svg', '--view', `${x0},${y0},${x1},${y1}`, '--width', String(w), '--height', String(h), '--no-left', file], { encoding: 'utf8' });
  assert.ok(fromPage.startsWith('<svg') || fromPage.startsWith('<?xml'), fromPage.slice(0, 40));
  assert.ok(fromPage.includes('data-path="right"') && !fromPage.includes('data-path="left"'));
  // The same text but for floating-point rounding: the page's wasm and the native CLI use
  // different libm's (sin, cos, atan2 differ in the last bit), so numbers agree to 1e-9.
  const number = /-?\d+(?:\.\d+)?(?:e[-+]?\d+)?/g;
  assert.equal(fromPage.replace(number, '#'), fromCli.replace(number, '#'), 'the same elements and attributes');
  const [a, b] = [fromPage.match(number).map(Number), fromCli.match(number).map(Number)];
  assert.equal(a.length, b.length);
  const worst = Math.max(...a.map((x, i) => Math.abs(x - b[i]) / Math.max(1, Math.abs(x))));
  assert.ok(worst <= 1e-9, `numbers differ by up to ${worst} (relative)`);
  await context.close();
});
