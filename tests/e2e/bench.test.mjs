// Browser benchmarks (printouts, not pass/fail timings: these machines are shared and noisy).
// 1. Replan latency (issue 6): 100 scripted pointer moves dragging an obstacle over a
//    200-obstacle scene, each followed by a replan and a frame: p50/p95 of both.
// 2. Frame time and draw calls (issue 5) at 10, 1,000 and 10,000 obstacles (the scene of
//    benches/scene.rs: the same paths at every size): CPU time per frame
//    (scene build, buffer fill, encoding, submit) while the view zooms. Draw calls must not grow.
// 3. Planning in time (issues 7, 16) in the planning worker (www/planner.js), as the page runs it
//    on every change (scenario JSON in, the app's numbers and the plan JSON out): every preset in
//    time, 10 moving obstacles and 4 UAVs, and 100 and 10, the scenes of benches/dynamic.rs
//    (presets::busy_traffic, seeds 1–8). The time in the worker, and the round trip.
// 4. Cooperative missions (issue 17) in the planning worker: the 10-mover, 4-UAV scenes arriving
//    together (benches/arrival.rs's), and a route through 20 waypoints with free headings
//    (presets::busy_route, seeds 1–8, benches/route.rs's).
// 5. The main thread during a drag (issue 16): 100 pointer moves, one per 16 ms, dragging an
//    obstacle of "four UAVs through one gap" while the timeline plays, planned in the worker and,
//    side by side in the same run, on the main thread (the worker blocked, as where it cannot
//    start): frames drawn per second (and while it plays undragged: the rate headless Chromium
//    draws at in software), the intervals between animation frames (the longest is the longest
//    the page was blocked, a frame's own work included), and long tasks (the longtask API
//    reports those of 50 ms or more).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { open, firstFrame, nextFrame, contentBox, loadPreset, plannedInTime, pageXY } from './support.mjs';

function percentile(values, p) {
  const v = [...values].sort((a, b) => a - b);
  return v[Math.min(v.length - 1, Math.floor((p / 100) * v.length))];
}

const ms = (x) => `${x.toFixed(2)} ms`;

test('replan latency: 100 pointer moves over a 200-obstacle scene', async () => {
  const { page, context, errors } = await open();
  await firstFrame(page);
  await page.evaluate(() => window.veerLoadBusySky(1, 200));
  let state = await nextFrame(page);
  const box = await contentBox(page);
  // Grab the obstacle nearest the canvas centre and drag it round a circle.
  const centre = [box.width / 2, box.height / 2];
  const o = state.obstacles.reduce((a, b) =>
    Math.hypot(a.css[0] - centre[0], a.css[1] - centre[1]) < Math.hypot(b.css[0] - centre[0], b.css[1] - centre[1]) ? a : b);
  const [x0, y0] = [box.x + o.css[0], box.y + o.css[1]];
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  await page.evaluate(() => window.veer.clearTimings());
  const frames0 = state.frames;
  for (let i = 1; i <= 100; i += 1) {
    const a = (i / 100) * 2 * Math.PI;
    await page.mouse.move(x0 + 40 * Math.sin(a), y0 + 40 * (1 - Math.cos(a)));
    await nextFrame(page);
  }
  await page.mouse.up();
  state = await nextFrame(page);
  const t = JSON.parse(await page.evaluate(() => window.veer.timings()));
  const combined = t.replan_ms.map((r, i) => r + (t.frame_ms[i] ?? 0));
  console.log(
    `replan latency, 200 obstacles, ${t.replan_ms.length} replans / ${t.frame_ms.length} frames (${state.backend}): ` +
      `replan p50 ${ms(percentile(t.replan_ms, 50))} p95 ${ms(percentile(t.replan_ms, 95))}; ` +
      `frame p50 ${ms(percentile(t.frame_ms, 50))} p95 ${ms(percentile(t.frame_ms, 95))}; ` +
      `replan + frame p95 ${ms(percentile(combined, 95))} (target < 16 ms)`,
  );
  // What the printout rests on: every move replanned and was drawn.
  assert.ok(t.replan_ms.length >= 95, `${t.replan_ms.length} replans for 100 moves`);
  assert.ok(state.frames - frames0 >= 95, `${state.frames - frames0} frames for 100 moves`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('frame time and draw calls at 10, 1,000 and 10,000 obstacles', async () => {
  const { page, context } = await open();
  await firstFrame(page);
  const box = await contentBox(page);
  const rows = [];
  for (const n of [10, 1000, 10000]) {
    // As benches/scene.rs: the formats' example (one obstacle on the path) with n − 1 small
    // obstacles in rows beside it, so that every n plans the same paths and the same layers
    // are drawn; only the number of instances grows.
    await page.evaluate((count) => window.veer.loadScenario(JSON.stringify({
      vehicles: [{ id: 'uav1', start: { x: 0, y: 0, heading: 0 }, goal: { x: 400, y: 100, heading: 90 }, turn_radius: 50 }],
      obstacles: [{ id: 'on-path', x: 200, y: 40, radius: 30, margin: 10 }].concat(
        Array.from({ length: count - 1 }, (_, i) => ({ id: `o${i}`, x: -1000 + (i % 100) * 12, y: 300 + Math.floor(i / 100) * 12, radius: 2, margin: 1 })),
      ),
    })), n);
    let state = await nextFrame(page);
    await page.evaluate(() => window.veer.clearTimings());
    // Zoom in and out about the centre: a redraw each time, no replan. Wheel events alone (no
    // pointer over the canvas), so no hover highlight or path marker changes what is drawn.
    for (let i = 0; i < 40; i += 1) {
      await page.evaluate(([x, y, dy]) => {
        const wheel = new WheelEvent('wheel', { clientX: x, clientY: y, deltaY: dy, bubbles: true, cancelable: true });
        document.getElementById('view').dispatchEvent(wheel);
      }, [box.x + box.width / 2, box.y + box.height / 2, i % 2 ? 60 : -60]);
      state = await nextFrame(page);
    }
    const t = JSON.parse(await page.evaluate(() => window.veer.timings()));
    rows.push({ n, frames: t.frame_ms.length, p50: percentile(t.frame_ms, 50), p95: percentile(t.frame_ms, 95), draws: state.draw_calls });
  }
  for (const r of rows) {
    console.log(`frame CPU time, ${String(r.n).padStart(5)} obstacles: p50 ${ms(r.p50)} p95 ${ms(r.p95)} over ${r.frames} frames; ${r.draws} draw calls`);
  }
  assert.ok(rows.every((r) => r.frames >= 30), JSON.stringify(rows));
  // Draw calls do not grow with the number of obstacles.
  assert.ok(rows.every((r) => r.draws === rows[0].draws), `draw calls ${rows.map((r) => r.draws)}`);
  await context.close();
});

test('planning in the planning worker: every preset in time, 10 moving obstacles and 4 UAVs, 100 and 10, arriving together, a 20-waypoint route', async () => {
  const { page, context, errors } = await open();
  await firstFrame(page);
  const rows = await page.evaluate(async () => {
    // A planner of its own (a worker, as the page's), so that the page's plans do not interleave.
    const { createPlanner } = await import('./planner.js');
    const planner = createPlanner();
    const timed = (json) => {
      const s = JSON.parse(json);
      return s.vehicles.length > 1 || s.obstacles.some((o) => o.velocity && (o.velocity.x || o.velocity.y));
    };
    const all = await Promise.all(JSON.parse(await planner.call('presets')).map((p) => planner.call('preset', p.id, 1)));
    const presets = all.filter(timed);
    const traffic = (movers, uavs) => Promise.all(Array.from({ length: 8 }, (_, k) => planner.call('busyTraffic', k + 1, movers, uavs)));
    const together = (await traffic(10, 4)).map((json) => JSON.stringify({ ...JSON.parse(json), arrive_together: true }));
    const routes = await Promise.all(Array.from({ length: 8 }, (_, k) => planner.call('busyRoute', k + 1, 20)));
    const out = [];
    for (const [name, scenes, rounds, target] of [
      [`${presets.length} presets in time`, presets, 8, 8],
      ['10 moving obstacles, 4 UAVs', await traffic(10, 4), 8, 4],
      ['100 moving obstacles, 10 UAVs', await traffic(100, 10), 2, 16],
      ['10 moving obstacles, 4 UAVs arriving together', together, 8, 16],
      ['a route through 20 waypoints, free headings', routes, 8, 16],
    ]) {
      // Warmed up on the last scene: the worker reuses the plans of a scene planned just before
      // (fleet::FleetMemo), and no scene follows itself here.
      await planner.plan(scenes.at(-1)).catch(() => null);
      const worker = [];
      const trip = [];
      let planned = 0;
      let uavs = 0;
      let refused = 0;
      for (let r = 0; r < rounds; r += 1) {
        for (const json of scenes) {
          const t0 = performance.now();
          // A team refused as a whole (no stretch safe: 1 of the 8, as benches/arrival.rs
          // reports natively) comes back as an error, timed by its round trip only.
          const p = await planner.plan(json).catch(() => null);
          trip.push(performance.now() - t0);
          if (!p) {
            refused += r === 0 ? 1 : 0;
            continue;
          }
          worker.push(p.ms);
          if (r === 0) {
            const vehicles = JSON.parse(p.json).vehicles;
            planned += vehicles.filter((v) => v.chosen).length;
            uavs += vehicles.length;
          }
        }
      }
      out.push({ name, target, worker, trip, planned, uavs, refused, scenes: scenes.length, onMain: planner.onMainThread() });
    }
    return out;
  });
  for (const r of rows) {
    console.log(`planning, ${r.name}: in the worker p50 ${ms(percentile(r.worker, 50))} p95 ${ms(percentile(r.worker, 95))} (target p95 ≤ ${r.target} ms); round trip p50 ${ms(percentile(r.trip, 50))} p95 ${ms(percentile(r.trip, 95))}; over ${r.worker.length} plans; ${r.planned}/${r.uavs} UAVs planned${r.refused ? `; ${r.refused} of ${r.scenes} scenes refused whole` : ''}`);
  }
  assert.ok(rows.every((r) => r.onMain === null), 'planned in the worker');
  assert.ok(rows.every((r) => r.planned > 0), JSON.stringify(rows.map((r) => r.planned)));
  assert.deepEqual(errors, []);
  await context.close();
});

// (Init script, run in the page before its scripts: long tasks, and every animation frame's
// time while `window.__watch` is set.)
const watchMainThread = () => {
  window.__long = [];
  window.__raf = [];
  window.__watch = false;
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) if (window.__watch) window.__long.push(e.duration);
  }).observe({ type: 'longtask' });
  const tick = (t) => {
    if (window.__watch) window.__raf.push(t);
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
};

test('the main thread during a 100-move drag over the gap preset while it plays: planning in the worker, and on the main thread', async () => {
  const rows = [];
  for (const [where, routes] of [
    ['in the worker', []],
    ["on the page's main thread (worker blocked)", [['**/plan-worker*.js', (r) => r.abort()]]],
  ]) {
    const { page, context, errors } = await open({ init: watchMainThread, routes });
    await firstFrame(page);
    const onMain = await page.evaluate(() => window.veerPlanned.onMainThread());
    assert.equal(onMain === null, routes.length === 0, `${where}: ${onMain}`);
    const state = await loadPreset(page, 'gap');
    await page.click('#play');
    // The same page playing for 1.6 s without a drag: the rate headless Chromium draws at.
    const playing = await page.evaluate(async () => {
      const [f0, t0] = [window.veer.frames(), performance.now()];
      await new Promise((r) => setTimeout(r, 1600));
      return (1000 * (window.veer.frames() - f0)) / (performance.now() - t0);
    });
    const [x, y] = await pageXY(page, state.obstacles[0].css);
    await page.mouse.move(x, y);
    await page.mouse.down();
    const [frames0, t0] = await page.evaluate(() => {
      window.__watch = true;
      return [window.veer.frames(), performance.now()];
    });
    for (let i = 1; i <= 100; i += 1) {
      await page.mouse.move(x + 0.5 * i, y + i);
      await page.waitForTimeout(16);
    }
    const [frames1, t1, raf, long] = await page.evaluate(() => {
      window.__watch = false;
      return [window.veer.frames(), performance.now(), window.__raf, window.__long];
    });
    await page.mouse.up();
    await plannedInTime(page);
    const gaps = raf.slice(1).map((t, i) => t - raf[i]);
    rows.push({ where, playing, fps: (1000 * (frames1 - frames0)) / (t1 - t0), frames: frames1 - frames0, gaps, long });
    assert.ok(frames1 - frames0 >= 10, `${where}: ${frames1 - frames0} frames during the drag`);
    assert.deepEqual(errors, []);
    await context.close();
  }
  for (const r of rows) {
    console.log(
      `main thread, 100-move drag over "four UAVs through one gap" while playing, planned ${r.where}: ` +
        `${r.fps.toFixed(1)} frames/s (${r.frames} frames; target ≥ 50; ${r.playing.toFixed(1)} while playing undragged); ` +
        `between animation frames p50 ${ms(percentile(r.gaps, 50))} ` +
        `p95 ${ms(percentile(r.gaps, 95))} longest ${ms(Math.max(0, ...r.gaps))} (target: no task over 16 ms); ` +
        `${r.long.length} long tasks (≥ 50 ms), the longest ${ms(Math.max(0, ...r.long))}`,
    );
  }
});
