// End-to-end routes through waypoints (issue 17): the page plans a route as `veer plan` does
// (in its planning worker), and its waypoints are added, dragged, given or freed a heading and
// deleted with the pointer and with the keyboard; undo restores the exact scene, and links
// carry the route.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { start, open, firstFrame, panel, scene, cliPlan, contentBox, nextFrame, canvasPixels, worldAt as at } from './support.mjs';

/** tests/fixtures/route/static.json: a free waypoint, one with a heading, an obstacle between. */
const ROUTE = JSON.parse(readFileSync(new URL('../fixtures/route/static.json', import.meta.url), 'utf8'));

/** Loads `scenario` and waits until its route is planned and drawn. */
async function load(page, scenario) {
  await page.evaluate((s) => window.veer.loadScenario(JSON.stringify(s)), scenario);
  return planned(page);
}

/** Waits until the scene shown is planned whole for its current revision, with no newer plan
 * due; returns the debug state. */
async function planned(page) {
  await page.waitForFunction(() => {
    const p = JSON.parse(window.veer.panel());
    return p.whole && p.whole.planned_revision === p.revision && window.veerPlanned.idle();
  }, null, { timeout: 60_000 });
  return nextFrame(page);
}

/** Page CSS position of waypoint `k`'s heading knob: 34 CSS px from it along `heading` (°). */
async function knobOf(page, w, heading) {
  const [x, y] = await at(page, w.x, w.y);
  const a = (heading * Math.PI) / 180;
  return [x + 34 * Math.cos(a), y - 34 * Math.sin(a)];
}

/** Waits until the page's element `selector` says `re` (the panel refreshes after the frame). */
async function shows(page, selector, re) {
  try {
    await page.waitForFunction(([s, src]) => new RegExp(src).test(document.querySelector(s)?.textContent ?? ''), [selector, re.source], { timeout: 10_000 });
  } catch (e) {
    assert.fail(`${selector} says ${JSON.stringify(await page.textContent(selector))}, not ${re}`);
  }
}

async function drag(page, from, to) {
  await page.mouse.move(...from);
  await page.mouse.down();
  await page.mouse.move(...to, { steps: 10 });
  await page.mouse.up();
  return planned(page);
}

/** The plan the page took for its current revision (the extras' plan JSON). */
const pagePlan = (page) => page.evaluate(() => window.veerPlanned.of(window.veer.revision())?.plan);

/** Asserts `a` and `b` are the same JSON, numbers to 10⁻⁵ + 10⁻⁷ of their size (metres,
 * degrees): a route's free headings are refined to ~10⁻⁸ rad, and the page's wasm (libm's sine
 * and cosine) and the native CLI (the core's inlined ones) can differ in a last bit, which
 * that refinement carries to ~10⁻⁷ rad, some 10⁻⁶ m on an arc.
 * @param {unknown} a @param {unknown} b @param {string} at */
function assertNear(a, b, at = 'plan') {
  if (typeof a === 'number' && typeof b === 'number') {
    assert.ok(Math.abs(a - b) <= 1e-5 + 1e-7 * Math.max(Math.abs(a), Math.abs(b)), `${at}: ${a} against ${b}`);
  } else if (a && b && typeof a === 'object' && typeof b === 'object') {
    assert.deepEqual(Object.keys(a), Object.keys(b), `${at}: the same fields`);
    for (const k of Object.keys(a)) assertNear(a[k], b[k], `${at}.${k}`);
  } else {
    assert.deepEqual(a, b, at);
  }
}

/** `veer plan` passes every waypoint of the page's scene, exactly, and the page shows that plan. */
async function assertPlannedAsTheCli(page) {
  const s = await scene(page);
  const cli = await cliPlan(page);
  // Where along a touching turn the UAV is closest to the obstacle it touches is a flat
  // minimum (the clearance is 0 all along it): the distances must agree, not the instant.
  const steady = (/** @type {any} */ plan) => ({
    ...plan,
    vehicles: plan.vehicles.map((/** @type {any} */ v) => ({
      ...v,
      closest_approaches: v.closest_approaches?.map((/** @type {any} */ a) => ({ with: a.with, distance: a.distance, clearance: a.clearance })),
    })),
  });
  assertNear(steady(await pagePlan(page)), steady(cli));
  const passed = cli.vehicles[0].waypoints;
  assert.equal(passed.length, s.vehicles[0].waypoints.length);
  for (const [k, w] of s.vehicles[0].waypoints.entries()) {
    assert.ok(Math.hypot(passed[k].x - w.x, passed[k].y - w.y) < 1e-9, `waypoint ${k} passed at (${passed[k].x}, ${passed[k].y})`);
    if (w.heading !== undefined) assert.equal(passed[k].given, true);
  }
  const p = await panel(page);
  assert.ok(p.vehicles[0]?.chosen, `a path is chosen: ${p.vehicles[0]?.reason}`);
  assert.equal(p.timeline, null, 'a route without a speed has no timeline');
  return cli;
}

test('a route is planned as `veer plan` plans it, and its waypoints are drawn with their knobs', async () => {
  const { page, context, errors } = await start();
  await load(page, ROUTE);
  const cli = await assertPlannedAsTheCli(page);
  // The free waypoint's knob lies along the heading `veer plan` chose there: grabbing it
  // selects that waypoint's knob.
  const free = cli.vehicles[0].waypoints[0];
  const knob = await knobOf(page, free, free.heading);
  await page.mouse.move(...knob);
  await nextFrame(page);
  assert.deepEqual((await panel(page)).hover, { kind: 'waypoint-heading', index: 0 });
  const w = await at(page, free.x, free.y);
  await page.mouse.move(...w);
  await nextFrame(page);
  assert.deepEqual((await panel(page)).hover, { kind: 'waypoint', index: 0 });
  // Drawn: the pixels round the waypoint change when it is deleted (ring, stem and knob).
  const png = await canvasPixels(page);
  await page.mouse.click(...w);
  const sel = (await panel(page)).selected;
  assert.equal(sel.kind, 'waypoint');
  assert.equal(sel.waypoint, 0);
  assert.equal(sel.heading_free, true);
  assert.ok(Math.abs(sel.heading - free.heading) <= 0.05 + 1e-9, `${sel.heading} against ${free.heading}`);
  await shows(page, '#selection-legend', /waypoint 1 .* chosen by veer/);
  await shows(page, '#waypoint-heading', /^Fix heading$/);
  await page.click('#delete');
  await planned(page);
  assert.equal((await scene(page)).vehicles[0].waypoints.length, 1);
  const after = await canvasPixels(page);
  const box = await contentBox(page);
  const [cx, cy] = [w[0] - box.x, w[1] - box.y];
  let changed = 0;
  for (let dy = -8; dy <= 8; dy += 1) {
    for (let dx = -8; dx <= 8; dx += 1) {
      const i = (Math.round(cy + dy) * png.width + Math.round(cx + dx)) * 4;
      if ([0, 1, 2].some((c) => Math.abs(png.data[i + c] - after.data[i + c]) > 24)) changed += 1;
    }
  }
  assert.ok(changed > 20, `the waypoint's ring was drawn where it was: ${changed} pixels changed`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('with the pointer: Shift + double-click adds a waypoint, dragging moves it, its knob gives it a heading; undo restores each scene exactly', async () => {
  const { page, context, errors } = await start();
  await load(page, ROUTE);
  const scenes = [await page.evaluate(() => window.veer.scenarioJson())];
  const pixels = [await canvasPixels(page)];
  // Select the UAV (its start), then Shift + double-click near its line to the goal.
  await page.mouse.click(...(await at(page, 0, 0)));
  const where = await at(page, 1000, -150);
  await page.keyboard.down('Shift');
  await page.mouse.dblclick(...where);
  await page.keyboard.up('Shift');
  await planned(page);
  let s = await scene(page);
  assert.equal(s.vehicles[0].waypoints.length, 3, 'a third waypoint');
  const added = s.vehicles[0].waypoints[2];
  // Where the pointer was, to the pixel (about 1.5 m here).
  assert.ok(Math.hypot(added.x - 1000, added.y + 150) < 4, `added at (${added.x}, ${added.y})`);
  assert.equal(added.heading, undefined, 'with a free heading');
  assert.equal(s.obstacles.length, ROUTE.obstacles.length, 'no obstacle added');
  let p = await panel(page);
  assert.equal(p.selected.kind, 'waypoint');
  assert.equal(p.selected.waypoint, 2, 'between the last waypoint and the goal, where it lengthens the route least');
  await assertPlannedAsTheCli(page);
  scenes.push(await page.evaluate(() => window.veer.scenarioJson()));

  // Dragged 60 px to the right: the route follows.
  const from = await at(page, added.x, added.y);
  await drag(page, from, [from[0] + 60, from[1]]);
  s = await scene(page);
  const moved = s.vehicles[0].waypoints[2];
  assert.ok(moved.x > added.x + 20 && Math.abs(moved.y - added.y) < 2, `dragged to (${moved.x}, ${moved.y})`);
  await assertPlannedAsTheCli(page);
  scenes.push(await page.evaluate(() => window.veer.scenarioJson()));

  // Its knob (along the heading chosen there) dragged to straight below it: heading 270°, to
  // the pointer's whole CSS pixels.
  p = await panel(page);
  const knob = await knobOf(page, moved, p.selected.heading);
  const centre = await at(page, moved.x, moved.y);
  await drag(page, knob, [centre[0], centre[1] + 120]);
  s = await scene(page);
  const given = s.vehicles[0].waypoints[2].heading;
  assert.ok(Math.abs(given - 270) <= 0.6, `heading ${given}`);
  p = await panel(page);
  assert.equal(p.selected.heading_free, false);
  assert.equal(p.selected.heading, given);
  await shows(page, '#waypoint-heading', /^Free heading$/);
  const cli = await assertPlannedAsTheCli(page);
  assert.ok(Math.abs(cli.vehicles[0].waypoints[2].heading - given) < 1e-9);
  scenes.push(await page.evaluate(() => window.veer.scenarioJson()));

  // The link carries the route.
  const link = await page.evaluate(() => location.hash);
  const other = await open({ path: link, context });
  await firstFrame(other.page);
  await planned(other.page);
  assert.equal(await other.page.evaluate(() => window.veer.scenarioJson()), scenes.at(-1));
  await other.page.close();

  // Undo, step by step: each scene exactly as it was, and the first picture again.
  for (let i = scenes.length - 2; i >= 0; i -= 1) {
    await page.click('#undo');
    await planned(page);
    assert.equal(await page.evaluate(() => window.veer.scenarioJson()), scenes[i], `undo to step ${i}`);
  }
  // Nothing selected, as at the start (the UAV's start was, to add the waypoint to it).
  await page.evaluate(() => window.veer.clearSelection());
  await nextFrame(page);
  const back = await canvasPixels(page);
  const off = [];
  for (let i = 0; i < back.data.length; i += 4) {
    if ([0, 1, 2].some((c) => back.data[i + c] !== pixels[0].data[i + c])) off.push([(i / 4) % back.width, Math.floor(i / 4 / back.width)]);
  }
  assert.deepEqual(off.slice(0, 10), [], `the picture is the first one again (${off.length} pixels differ)`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('with the keyboard: Tab reaches waypoints, W adds one, arrows move it, H fixes and frees its heading, Delete removes it', async () => {
  const { page, context, errors } = await start();
  await load(page, ROUTE);
  const first = await page.evaluate(() => window.veer.scenarioJson());
  await page.focus('#view');
  await page.keyboard.press('Tab');
  await page.keyboard.press('Tab');
  let p = await panel(page);
  assert.deepEqual([p.selected.kind, p.selected.waypoint], ['waypoint', 0], 'Tab: the start, then the first waypoint');
  const w0 = (await scene(page)).vehicles[0].waypoints[0];
  await page.keyboard.press('ArrowUp');
  await planned(page);
  const up = (await scene(page)).vehicles[0].waypoints[0];
  assert.ok(up.y > w0.y && up.x === w0.x, `moved up to (${up.x}, ${up.y})`);

  // H: fixed at the heading its route passes it at; H again: free.
  p = await panel(page);
  const chosen = p.selected.heading;
  await page.keyboard.press('h');
  await planned(page);
  assert.equal((await scene(page)).vehicles[0].waypoints[0].heading, chosen);
  const cli = await assertPlannedAsTheCli(page);
  assert.ok(Math.abs(cli.vehicles[0].waypoints[0].heading - chosen) < 1e-9 || Math.abs(Math.abs(cli.vehicles[0].waypoints[0].heading - chosen) - 360) < 1e-9);
  // `[` turns a fixed heading.
  await page.keyboard.press('[');
  await planned(page);
  assert.ok(Math.abs((await scene(page)).vehicles[0].waypoints[0].heading - ((chosen + 5) % 360)) < 1e-9);
  await page.keyboard.press('h');
  await planned(page);
  assert.equal((await scene(page)).vehicles[0].waypoints[0].heading, undefined);

  // W: a new waypoint on the selected UAV's route, selected; Delete removes it.
  await page.keyboard.press('w');
  await planned(page);
  p = await panel(page);
  const s = await scene(page);
  assert.equal(s.vehicles[0].waypoints.length, 3);
  assert.equal(p.selected.kind, 'waypoint');
  await assertPlannedAsTheCli(page);
  await page.keyboard.press('Delete');
  await planned(page);
  assert.equal((await scene(page)).vehicles[0].waypoints.length, 2);
  assert.equal((await panel(page)).selected, null);

  // Undo all the way: the first scene exactly.
  for (let i = 0; i < 6; i += 1) await page.keyboard.press('Control+z');
  await planned(page);
  assert.equal(await page.evaluate(() => window.veer.scenarioJson()), first);
  assert.equal((await panel(page)).can_undo, true, 'the load is an undo step too');
  assert.deepEqual(errors, []);
  await context.close();
});

test('the survey preset: six free waypoints planned round o1, each with its knob, and Explain starts from the route', async () => {
  const { page, context, errors } = await start();
  await page.selectOption('#preset', 'survey');
  await page.click('#load-preset');
  await page.evaluate(() => window.scrollTo(0, 0));
  await planned(page);
  const s = await scene(page);
  assert.equal(s.vehicles[0].waypoints.length, 6);
  assert.ok(s.vehicles[0].waypoints.every((w) => w.heading === undefined), 'every heading free');
  const cli = await assertPlannedAsTheCli(page);
  assert.equal(cli.vehicles[0].chosen, 'right');
  assert.deepEqual(cli.vehicles[0].candidates[0].around, ['o1']);
  // Each waypoint's knob where `veer plan` says it is passed.
  for (const [k, w] of cli.vehicles[0].waypoints.entries()) {
    await page.mouse.move(...(await knobOf(page, w, w.heading)));
    await nextFrame(page);
    assert.deepEqual((await panel(page)).hover, { kind: 'waypoint-heading', index: 0 }, `waypoint ${k}'s knob`);
  }
  // Explain's first step is the direct route through the six waypoints.
  await page.click('#explain-open');
  await page.waitForFunction(() => window.veerExplain.ready());
  await shows(page, '#explain-caption', /direct route through 6 waypoints/);
  assert.deepEqual(errors, []);
  await context.close();
});
