// End-to-end time (issue 7): scenes with moving obstacles and several UAVs are planned in time
// by the extras wasm and played on a timeline; the page shows the same closest approaches as
// `veer plan`, and dragging a velocity arrow replans.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { start, panel, scene, pageXY, nextFrame, canvasPixels, pixel, hex, cliPlan, plannedInTime as planned, loadPreset as preset } from './support.mjs';




test('the crossing intruder plays out, and at its closest approach the page shows the plan\'s distance', async () => {
  const { page, context, errors } = await start();
  assert.ok(await page.locator('#timeline').isHidden(), 'a static scene has no timeline');
  let state = await preset(page, 'crossing');
  assert.ok(await page.locator('#timeline').isVisible());
  assert.ok(await page.locator('#in-time').isVisible());
  // In time the UAV detours, though at t = 0 the intruder is off its line.
  assert.notEqual(state.chosen[0], 'direct');
  const cli = await cliPlan(page);
  const shown = await page.evaluate(() => window.veerTimeline.plan());
  assert.equal(shown.vehicles[0].chosen, cli.vehicles[0].chosen, 'the page plans what `veer plan` plans');
  assert.equal(state.chosen[0], cli.vehicles[0].chosen);

  // Play: time runs and the UAV is drawn where the app says it is.
  await page.click('#play');
  await page.waitForFunction(() => JSON.parse(window.veer.panel()).timeline.time > 1, null, { timeout: 20_000 });
  await page.click('#play');
  state = await nextFrame(page);
  const t = (await panel(page)).timeline.time;
  assert.ok(t > 1 && t < cli.vehicles[0].arrival_time, `t = ${t}`);
  const png = await canvasPixels(page);
  const [ux, uy] = state.uavs_css[0];
  const [r, g, b] = pixel(png, ux, uy);
  const want = hex(state.colors.uav);
  assert.ok(Math.max(Math.abs(r - want[0]), Math.abs(g - want[1]), Math.abs(b - want[2])) <= 8, `rgb(${r},${g},${b}) at the UAV`);

  // Scrub to the closest approach to the intruder (its button in the list).
  const approach = cli.vehicles[0].closest_approaches.find((a) => a.with === 'o1');
  await page.locator('#approaches button').first().click();
  await nextFrame(page);
  const p = await panel(page);
  assert.ok(Math.abs(p.timeline.time - approach.time) < 1e-9, `${p.timeline.time} vs ${approach.time}`);
  const row = page.locator('#separation tr[data-with="o1"]');
  const distance = Number(await row.getAttribute('data-distance'));
  assert.ok(Math.abs(distance - approach.distance) < 1e-6, `shown ${distance}, planned ${approach.distance}`);
  assert.match(await row.textContent(), new RegExp(`${approach.distance.toFixed(2)} m`));
  assert.match(await page.locator('#approaches').textContent(), new RegExp(`uav1 – o1: ${approach.distance.toFixed(2)} m`));
  // The slider can scrub too.
  await page.locator('#time').fill('0');
  await nextFrame(page);
  assert.equal((await panel(page)).timeline.time, 0);
  assert.deepEqual(errors, []);
  await context.close();
});

test('dragging a velocity arrow changes the velocity and the plan in time', async () => {
  const { page, context } = await start();
  let state = await preset(page, 'crossing');
  const before = await page.evaluate(() => window.veerTimeline.plan());
  const tip = await pageXY(page, state.obstacles[0].velocity_handle);
  const to = [tip[0] + 60, tip[1] + 40];
  await page.mouse.move(...tip);
  await page.mouse.down();
  await page.mouse.move(...to, { steps: 8 });
  await page.mouse.up();
  state = await planned(page);
  const s = await scene(page);
  assert.notDeepEqual(s.obstacles[0].velocity, { x: 0, y: 10 }, 'the velocity changed');
  const after = await page.evaluate(() => window.veerTimeline.plan());
  assert.notDeepEqual(after.vehicles[0].closest_approaches, before.vehicles[0].closest_approaches, 'replanned');
  // The knob is now where the pointer let go.
  const knob = await pageXY(page, state.obstacles[0].velocity_handle);
  assert.ok(Math.hypot(knob[0] - to[0], knob[1] - to[1]) < 2, `knob at ${knob}, pointer at ${to}`);
  assert.deepEqual(await cliPlan(page).then((c) => c.vehicles[0].chosen), after.vehicles[0].chosen);
  // One undo step.
  await page.click('#undo');
  await planned(page);
  assert.deepEqual((await scene(page)).obstacles[0].velocity, { x: 0, y: 10 });
  await context.close();
});

test('two UAVs swapping places fly apart; Space plays, and reduced motion plays in steps', async () => {
  const { page, context } = await start();
  await page.emulateMedia({ reducedMotion: 'reduce' });
  let state = await preset(page, 'swap');
  assert.equal(state.uavs_css.length, 2);
  const plan = await page.evaluate(() => window.veerTimeline.plan());
  assert.ok(plan.vehicles.every((v) => v.residual_conflicts.length === 0));
  await page.locator('#view').focus();
  await page.keyboard.press('Space');
  await page.waitForFunction(() => JSON.parse(window.veer.panel()).timeline.time >= 2, null, { timeout: 20_000 });
  await page.keyboard.press('Space');
  const t = (await panel(page)).timeline.time;
  // Whole seconds only: steps, not smooth motion.
  assert.equal(t, Math.round(t), `t = ${t}`);
  state = await nextFrame(page);
  const [a, b] = state.uavs_css;
  assert.ok(Math.hypot(a[0] - b[0], a[1] - b[1]) > 0, 'two UAVs in flight');
  await context.close();
});

test('a team asked to arrive together is planned together: every UAV reaches its goal at the same shown time', async () => {
  const together = readFileSync(new URL('../fixtures/arrival/speed.json', import.meta.url), 'utf8');
  const goals = JSON.parse(together).vehicles.map((v) => [v.goal.x, v.goal.y]);
  const { page, context, errors } = await start();
  await page.evaluate((json) => window.veer.loadScenario(json), together);
  await planned(page);
  const p = await panel(page);
  assert.equal(p.arrive_together, true);
  // The plan shown is veer plan's: a common T, each vehicle's stretch.
  const shown = await page.evaluate(() => window.veerTimeline.plan());
  const cli = await cliPlan(page);
  assert.deepEqual(shown, cli, 'the page shows what veer plan prints');
  const T = shown.arrival.time;
  for (const v of shown.vehicles) assert.ok(Math.abs(v.arrival_time - T) < 1e-6, `${v.id} arrives at ${v.arrival_time}, T = ${T}`);
  assert.ok(Math.abs(p.timeline.duration - T) < 1e-9, `the timeline runs to T: ${p.timeline.duration}`);
  const reason = await page.locator('#reason').textContent();
  assert.match(reason, new RegExp(`Arriving together at T = ${T.toFixed(2)} s`));
  for (const v of shown.vehicles) assert.match(reason, new RegExp(`${v.id}: .* at ${v.stretch.speed.toFixed(2)} m/s`));
  // Just before T no UAV is at its goal; at T every one is.
  const at = async (t) => {
    await page.evaluate((time) => window.veer.setTime(time), t);
    await nextFrame(page);
    return (await panel(page)).timeline.uavs;
  };
  const before = await at(0.98 * T);
  before.forEach((u, i) => assert.ok(Math.hypot(u[0] - goals[i][0], u[1] - goals[i][1]) > 1, `uav ${i} is not there yet at 0.98 T: ${u}`));
  const end = await at(T);
  end.forEach((u, i) => assert.ok(Math.hypot(u[0] - goals[i][0], u[1] - goals[i][1]) < 1e-6, `uav ${i} at its goal at T: ${u}`));
  // Explain ends with how the first UAV's path lasts T, shown at T.
  await page.evaluate(() => window.veerExplain.open(99));
  await page.waitForFunction(() => window.veerExplain.ready());
  const last = await page.evaluate(() => window.veerExplain.where());
  assert.equal(last.index, last.count - 1);
  assert.equal(last.step.title, `Arriving together: ${shown.vehicles.at(-1).id}`);
  assert.match(await page.locator('#explain-caption').textContent(), new RegExp(`T = ${T.toFixed(1)} s`));
  assert.ok(Math.abs((await panel(page)).timeline.time - T) < 1e-9, 'the step shows the time T');
  await page.evaluate(() => window.veerExplain.close());
  // The same scene without the request: each on its own clock, no common arrival said.
  await page.evaluate((json) => window.veer.loadScenario(JSON.stringify({ ...JSON.parse(json), arrive_together: false })), together);
  await planned(page);
  assert.doesNotMatch(await page.locator('#reason').textContent(), /Arriving together/);
  const own = await page.evaluate(() => window.veerTimeline.plan());
  assert.equal(own.arrival, undefined);
  assert.notEqual(own.vehicles[0].arrival_time, own.vehicles[1].arrival_time);
  // The embed's one line says the common time.
  const link = await page.evaluate((json) => window.veerLinkOf(json), together);
  const embed = await start({ path: `embed.html#${link}` });
  await embed.page.waitForFunction(() => /together at T = /.test(document.getElementById('result').textContent), null, { timeout: 20_000 });
  assert.match(await embed.page.locator('#result').textContent(), new RegExp(`together at T = ${T.toFixed(1)} s`));
  assert.deepEqual(errors, []);
  assert.deepEqual(embed.errors, []);
  await embed.context.close();
  await context.close();
});

test('"Arrive together" on the three-UAV preset: toggled, timed and undone, each UAV lands at the T shown', async () => {
  const { page, context, errors } = await start();
  await preset(page, 'together');
  const goals = (await scene(page)).vehicles.map((v) => [v.goal.x, v.goal.y]);
  const box = page.locator('#arrive-together');
  const time = page.locator('#arrival-time');
  assert.ok(await box.isChecked(), 'the preset asks for it');
  const home = async (t) => {
    await page.evaluate((x) => window.veer.setTime(x), t);
    await nextFrame(page);
    const uavs = (await panel(page)).timeline.uavs;
    return uavs.map((u, i) => Math.hypot(u[0] - goals[i][0], u[1] - goals[i][1]) < 1e-6);
  };
  const arrival = async () => (await page.evaluate(() => window.veerTimeline.plan())).arrival;
  const T = (await arrival()).time;
  assert.equal((await panel(page)).timeline.duration.toFixed(6), T.toFixed(6));
  // Pixels: each UAV's glyph (filled, in its ink: the first's the theme's UAV colour, the
  // others' their own) covers more of the disc of 11 CSS px round its goal at T than at 0.95 T,
  // when only the goal's outline, its path and the closest-approach marks are there. The ids
  // the page writes beside each UAV are hidden for the screenshot.
  const at = await Promise.all(goals.map(([x, y]) => page.evaluate(([a, b]) => window.veer.worldToCss(a, b), [x, y])));
  const theme = await page.evaluate(async () => {
    const { createPlanner } = await import('./planner.js');
    return JSON.parse(await createPlanner().call('themeColors'));
  });
  const inks = goals.map((_, k) => hex(k === 0 ? theme.uav : theme.fleet[(k - 1) % theme.fleet.length]));
  const inked = async () => {
    await page.evaluate(() => { document.getElementById('ids').style.visibility = 'hidden'; });
    const png = await canvasPixels(page);
    await page.evaluate(() => { document.getElementById('ids').style.visibility = ''; });
    return at.map(([x, y], k) => {
      let n = 0;
      for (let dy = -11; dy <= 11; dy += 1) {
        for (let dx = -11; dx <= 11; dx += 1) {
          if (dx * dx + dy * dy <= 121 && pixel(png, x + dx, y + dy).every((c, i) => Math.abs(c - inks[k][i]) <= 3)) n += 1;
        }
      }
      return n;
    });
  };
  assert.deepEqual(await home(0.95 * T), [false, false, false]);
  const before = await inked();
  assert.deepEqual(await home(T), [true, true, true], 'every UAV at its goal at T');
  const after = await inked();
  assert.ok(after.every((n, k) => n >= before[k] + 10), `each UAV drawn at its goal at T: ${before} → ${after} pixels of its ink`);
  assert.match(await page.locator('#clock').textContent(), new RegExp(`of ${T.toFixed(1)} s`));
  // Off: each on its own clock, no common arrival.
  await box.uncheck();
  await planned(page);
  assert.equal((await panel(page)).arrive_together, false);
  assert.equal(await arrival(), undefined);
  assert.ok(await time.isDisabled());
  // On again, at a later time typed: every UAV lands then.
  await box.check();
  await planned(page);
  await time.fill(String(Math.ceil(T) + 10));
  await time.press('Enter');
  await planned(page);
  const later = await arrival();
  assert.equal(later.time, Math.ceil(T) + 10);
  assert.equal(later.requested, Math.ceil(T) + 10);
  assert.deepEqual(await home(later.time), [true, true, true]);
  // An earlier time than possible: the format takes it, the planner refuses it, naming the
  // vehicle and its earliest arrival.
  await time.fill('1');
  await time.press('Enter');
  await page.waitForFunction(() => /cannot arrive by 1 s/.test(document.getElementById('timeline-status').textContent), null, { timeout: 20_000 });
  assert.match(await page.locator('#timeline-status').textContent(), /uav\d cannot arrive by 1 s.*at the earliest/);
  // Undo twice: back to the later time, then to the preset's earliest T.
  await page.click('#undo');
  await planned(page);
  assert.equal((await arrival()).time, Math.ceil(T) + 10);
  await page.click('#undo');
  await planned(page);
  assert.equal((await panel(page)).arrival_time, null);
  assert.ok(Math.abs((await arrival()).time - T) < 1e-9);
  assert.deepEqual(errors, []);
  await context.close();
});
