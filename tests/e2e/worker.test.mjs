// Planning off the main thread (issue 16): the extras wasm plans in a module worker
// (www/planner.js, www/plan-worker.js). Dragging while the timeline plays, results land in order
// and never on a newer scene, and the final picture is the final scene's; a plan slower than a
// frame never blocks the page.
// Where the worker cannot start the page plans on its main thread and says so; a trap in the
// worker is shown with the scene kept, and the worker starts afresh.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { start, scene, nextFrame, pageXY, canvasPixels, plannedInTime, loadPreset as preset } from './support.mjs';


// (Init script, run in the page before its scripts: long tasks on the main thread.)
const watchLongTasks = () => {
  window.__long = [];
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) window.__long.push(Math.round(e.duration));
  }).observe({ type: 'longtask', buffered: true });
};

/** Records every `setPlanned` call: the revision it is for, the app's at the time, and whether
 * the app took it. */
const recordPlans = () => {
  window.__plans = [];
  const app = window.veer;
  const setPlanned = app.setPlanned.bind(app);
  app.setPlanned = (wire, revision) => {
    const now = app.revision();
    const taken = setPlanned(wire, revision);
    window.__plans.push({ revision, now, taken });
    return taken;
  };
};

/** The canvas, paused at time `t`, fitted, nothing selected or hovered. */
async function still(page, t) {
  await page.mouse.move(0, 0);
  await page.evaluate((time) => {
    window.veer.clearSelection();
    window.veer.setTime(time);
    window.veer.fit();
  }, t);
  await nextFrame(page);
  return canvasPixels(page);
}

test('dragging an obstacle while the timeline plays: plans land in order, never on a newer scene', async () => {
  const { page, context, errors } = await start();
  assert.equal(await page.evaluate(() => window.veerPlanned.onMainThread()), null, 'the worker plans');
  let state = await preset(page, 'gap');
  await page.evaluate(recordPlans);
  await page.click('#play');
  assert.equal(await page.getAttribute('#play', 'aria-pressed'), 'true');
  await page.evaluate(() => {
    // Every text the planning time shows.
    const el = document.getElementById('plan-time');
    window.__texts = [];
    new MutationObserver(() => window.__texts.push(el.textContent)).observe(el, { childList: true, characterData: true, subtree: true });
  });

  const [x, y] = await pageXY(page, state.obstacles[0].css);
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let i = 1; i <= 40; i += 1) {
    await page.mouse.move(x, y + i);
    await nextFrame(page);
    // The panel says "replanning…" exactly while a newer plan is on its way.
    const [busy, text] = await page.evaluate(() => [window.veerPlanned.replanning(), document.getElementById('plan-time').textContent]);
    assert.equal(/replanning…/.test(text), busy, `"${text}" while ${busy ? '' : 'not '}replanning`);
    // Halfway, rest until the plan lands: a result arrives mid-drag and is drawn.
    if (i === 20) await plannedInTime(page);
  }
  await page.mouse.up();
  state = await plannedInTime(page);
  const texts = await page.evaluate(() => window.__texts);
  assert.ok(texts.some((t) => /replanning…/.test(t)), `"replanning…" shown while a plan was on its way: ${texts.join(' | ')}`);
  assert.doesNotMatch(await page.locator('#plan-time').textContent(), /replanning/);

  const plans = await page.evaluate(() => window.__plans);
  const taken = plans.filter((p) => p.taken);
  assert.ok(taken.length >= 2, `plans taken: ${JSON.stringify(plans)}`);
  for (const p of plans) assert.equal(p.taken, p.revision === p.now, `a plan is taken exactly when it is for the scene shown: ${JSON.stringify(p)}`);
  for (let i = 1; i < taken.length; i += 1) assert.ok(taken[i].revision > taken[i - 1].revision, `in order: ${JSON.stringify(taken)}`);

  // The final picture is the final scene's: a fresh page opening its link draws the same.
  await page.click('#play');
  const link = await page.evaluate(() => window.veerLinkOf(window.veer.scenarioJson()));
  const here = await still(page, 3);
  const plan = await page.evaluate(() => window.veerTimeline.plan());
  const other = await start({ path: `#${link}` });
  await plannedInTime(other.page);
  assert.deepEqual(await scene(other.page), await scene(page));
  const there = await still(other.page, 3);
  assert.deepEqual(await other.page.evaluate(() => window.veerTimeline.plan()), plan);
  assert.equal(here.width, there.width);
  let differ = 0;
  for (let i = 0; i < here.data.length; i += 1) if (here.data[i] !== there.data[i]) differ += 1;
  assert.equal(differ, 0, `${differ} channel values differ from a fresh load of the link`);
  assert.deepEqual(errors, []);
  assert.deepEqual(other.errors, []);
  await other.context.close();
  await context.close();
});

// A frame alone takes up to ~70 ms here (headless Chromium drawing WebGPU in software), and up
// to ~180 ms while the worker plans beside it on two cores, so a fixed 50 ms bound on long tasks
// measures the renderer. Instead the scene is one whose plan takes longer than any frame:
// planned on the main thread, some task would last as long.
test('a plan slower than a frame never blocks the page: no long task lasts as long as a plan', async () => {
  const { page, context, errors } = await start({ init: watchLongTasks });
  await page.evaluate(async () => {
    // A busy sky of 400 obstacles, three of them moving, crossed both ways by three pairs of
    // UAVs 40 m apart: a plan several times as long as the slowest frame.
    const { createPlanner } = await import('./planner.js');
    const s = JSON.parse(await createPlanner().call('busySky', 1, 400));
    const v = { ...s.vehicles[0], speed: 20 };
    const at = (p, dy) => ({ ...p, y: p.y + dy });
    s.vehicles = [0, 1, 2].flatMap((k) => [
      { ...v, id: `uav${2 * k + 1}`, start: at(v.start, 40 * k), goal: at(v.goal, 40 * k) },
      { ...v, id: `uav${2 * k + 2}`, start: at(v.goal, 40 * k), goal: at(v.start, 40 * k) },
    ]);
    for (const o of s.obstacles.slice(0, 3)) o.velocity = { x: 5, y: 3 };
    window.veer.loadScenario(JSON.stringify(s));
  });
  await plannedInTime(page);
  const state = await nextFrame(page);
  await page.click('#play');
  await page.evaluate(() => {
    window.__long.length = 0;
    window.__ms = [];
    const app = window.veer;
    const setPlanned = app.setPlanned.bind(app);
    app.setPlanned = (wire, revision) => {
      window.__ms.push(window.veerPlanned.of(revision)?.ms);
      return setPlanned(wire, revision);
    };
  });
  const [x, y] = await pageXY(page, state.obstacles[0].css);
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let i = 1; i <= 30; i += 1) {
    await page.mouse.move(x + i, y);
    await nextFrame(page);
    if (i % 10 === 0) await plannedInTime(page);
  }
  await page.mouse.up();
  await plannedInTime(page);
  const [long, planMs] = await page.evaluate(() => [window.__long, window.__ms]);
  const fastest = Math.min(...planMs.filter((ms) => ms !== undefined));
  console.log(`dragging over a plan in time of ${fastest.toFixed(0)} ms or more: ${long.length} long tasks, the longest ${Math.max(0, ...long)} ms`);
  assert.ok(planMs.length >= 3 && fastest > 100, `plans of ${planMs.join(', ')} ms: slower than a frame`);
  assert.ok(long.every((ms) => ms < fastest), `long tasks of ${long.join(', ')} ms, plans of ${fastest} ms or more`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('where the worker cannot start, the page plans on its main thread and says so', async () => {
  const { page, context, errors } = await start({ routes: [['**/plan-worker*.js', (r) => r.abort()]] });
  await preset(page, 'crossing');
  const why = await page.evaluate(() => window.veerPlanned.onMainThread());
  assert.match(why ?? '', /the planning worker could not start/);
  assert.match(await page.locator('#timeline-status').textContent(), /Planning on the page's main thread: the planning worker could not start/);
  assert.notEqual((await nextFrame(page)).chosen[0], 'direct', 'planned in time all the same');
  assert.deepEqual(errors, []);
  await context.close();
});

// A worker whose wasm traps on every plan, as a panic in the release wasm does (`unreachable`);
// other calls it leaves unanswered (the fresh worker answers them).
const TRAPPING_WORKER = `
const trap = new WebAssembly.Module(new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0, 1, 4, 1, 96, 0, 0, 3, 2, 1, 0, 7, 5, 1, 1, 102, 0, 0, 10, 5, 1, 3, 0, 0, 11]));
self.postMessage({ ready: true });
self.onmessage = ({ data }) => {
  if (data.call !== 'plan') return;
  try {
    new WebAssembly.Instance(trap).exports.f();
  } catch (e) {
    self.postMessage({ id: data.id, error: e.message, trap: e instanceof WebAssembly.RuntimeError });
  }
};`;

// A worker that crashes (an uncaught error, outside any call's answer) on every plan.
const CRASHING_WORKER = `
self.postMessage({ ready: true });
self.onmessage = ({ data }) => {
  if (data.call === 'plan') throw new Error('the test worker crashed');
};`;

for (const [what, body, said] of [
  ['a trap in the worker', TRAPPING_WORKER, /unreachable.*the scene is kept and the planner restarted/],
  ['a worker that crashes', CRASHING_WORKER, /the planning worker stopped .*the test worker crashed.*the scene is kept and the planner restarted/],
]) {
  test(`${what} is shown with the scene kept, and a fresh worker plans the next change`, async () => {
    let loads = 0;
    const route = (r) => {
      loads += 1;
      if (loads === 1) r.fulfill({ contentType: 'text/javascript', body });
      else r.continue();
    };
    const { page, context, errors } = await start({ routes: [['**/plan-worker*.js', route]] });
    // The first scene (a detour) was sent to the trapping worker.
    await page.waitForFunction(() => /The planner stopped on this scene/.test(document.getElementById('timeline-status').textContent));
    assert.match(await page.locator('#timeline-status').textContent(), said);
    // The scene is kept: the one a page whose worker did not trap starts with, still drawn.
    const fresh = await start();
    assert.deepEqual(await scene(page), await scene(fresh.page));
    assert.notEqual((await nextFrame(page)).chosen[0], null, 'the first answer is drawn');
    await fresh.context.close();
    assert.equal(await page.evaluate(() => window.veerPlanned.onMainThread()), null, 'still planning in a worker');
    // The example scenes the trapping worker left unanswered came from the fresh one.
    await page.locator('#preset option[value="crossing"]').waitFor({ state: 'attached' });
    // A fresh worker (the real one) plans the next scene.
    await preset(page, 'crossing');
    assert.equal(loads, 2, 'the worker was started afresh');
    assert.equal(await page.locator('#timeline-status').textContent(), '');
    assert.notEqual((await nextFrame(page)).chosen[0], 'direct');
    assert.deepEqual(errors, []);
    await context.close();
  });
}
