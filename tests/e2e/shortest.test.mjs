// End-to-end shortest paths (issue 13): a static scene is drawn at once with its first answer
// (the book's construction and the tangent graph), then with the shortest path the extras wasm
// plans as `veer plan` does; the panel and the canvas's label say what is drawn and why, with
// `veer plan`'s numbers, and the book's candidates stay on show.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { start, nextFrame, canvasPixels, countColor, pixel, hex, panel, cliPlan } from './support.mjs';

const TOUCHING = readFileSync(new URL('../fixtures/shortest/touching_goal.json', import.meta.url), 'utf8');


/** Waits for the extras wasm's plan of the scene shown, then for the frame that draws it. */
async function planned(page) {
  await page.waitForFunction(() => window.veerPlanned.of(window.veer.revision()), null, { timeout: 60_000 });
  return nextFrame(page);
}

test('a static scene shows the shortest path once planned, with veer plan\'s numbers and why', async () => {
  const { page, context, errors } = await start();
  await page.evaluate((json) => window.veer.loadScenario(json), TOUCHING);
  const state = await planned(page);
  const taken = await page.evaluate(() => window.veerPlanned.of(window.veer.revision()));
  const shorter = taken.shorter[0];
  const cli = (await cliPlan(page)).vehicles[0];
  const flown = cli.candidates.find((c) => c.side === cli.chosen);
  assert.equal(shorter.side, cli.chosen);
  assert.equal(shorter.length, flown.length, 'the length veer plan reports');
  assert.deepEqual(shorter.touches, ['o0']);

  // The panel: the book's rows, none chosen, and the shortest row chosen; the reason says why.
  const rows = await page.locator('#paths tbody tr').evaluateAll((trs) => trs.map((tr) => ({ path: tr.dataset.path, chosen: tr.classList.contains('chosen'), cells: [...tr.cells].map((c) => c.textContent) })));
  assert.deepEqual(rows.map((r) => r.path), ['direct', 'left', 'right', 'shortest']);
  assert.deepEqual(rows.map((r) => r.chosen), [false, false, false, true]);
  assert.equal(rows[3].cells[2], `${flown.length.toFixed(1)} m`);
  // Each cell on one line ("1302.1 m", not "1302.1 / m"; layout.test.mjs: the canvas stays put).
  const wrapped = await page.locator('#paths tbody td').evaluateAll((tds) => tds.filter((td) => [...td.childNodes].some((n) => {
    // Each text on one line (the swatch beside the name is a box of its own).
    if (n.nodeType !== Node.TEXT_NODE) return false;
    const range = document.createRange();
    range.selectNodeContents(n);
    return range.getClientRects().length > 1;
  })).map((td) => td.textContent));
  assert.deepEqual(wrapped, [], 'cells that wrap');
  const book = (await panel(page)).vehicles[0].paths.find((q) => q.chosen);
  assert.ok(flown.length < book.length - 400, `${flown.length} vs the book's ${book.length}`);
  const reason = await page.locator('#reason').textContent();
  assert.ok(reason.includes(shorter.sentence), reason);
  assert.match(reason, new RegExp(`Shorter still: .*${flown.length.toFixed(1)} m, ${(book.length - flown.length).toFixed(1)} m .* touches o0's safety circle instead of circling its centre`));
  assert.match(await page.locator('#plan-time').textContent(), /the shortest paths in \d+\.\d\d ms/);

  // The canvas: the chosen path drawn is the shortest one, in its side's colour, and its label
  // says so; the book's candidates are still drawn.
  const profiled = shorter.profile.pieces.reduce((a, { length }) => a + length, 0);
  assert.ok(Math.abs(profiled - flown.length) < 1e-6, `the plot's shortest path is ${profiled} m`);
  const probe = state.probes.find((p) => p.name === 'chosen');
  const png = await canvasPixels(page);
  const [r, g, b] = pixel(png, ...probe.css);
  const want = hex(state.colors[shorter.side]);
  assert.ok(Math.max(Math.abs(r - want[0]), Math.abs(g - want[1]), Math.abs(b - want[2])) <= 3, `rgb(${r},${g},${b}) at the shortest path`);
  assert.ok(countColor(png, state.colors.left) > 150 && countColor(png, state.colors.right) > 150, 'the book\'s left and right paths are drawn too');
  const label = await page.locator('#view').getAttribute('aria-label');
  assert.match(label, new RegExp(`on its ${shorter.side}, ${Math.round(flown.length)} m`));

  // An edit plans again: the page shows the first answer at once, then the new shortest path.
  await page.evaluate(() => window.veer.set('turn_radius', 60));
  const again = await planned(page);
  const next = await page.evaluate(() => window.veerPlanned.of(window.veer.revision()));
  assert.ok(next.revision > taken.revision);
  const cli2 = (await cliPlan(page)).vehicles[0];
  assert.equal(next.shorter[0]?.length ?? null, cli2.candidates.find((c) => c.side === cli2.chosen).length);
  assert.ok(again.probes.some((p) => p.name === 'chosen'));
  assert.deepEqual(errors, []);
  await context.close();
});

test('where there is no path, the panel says why once planned: the ring of obstacles that proves it', async () => {
  const { page, context, errors } = await start();
  const ring = JSON.parse(readFileSync(new URL('../fixtures/avoid/ring.json', import.meta.url), 'utf8'));
  ring.vehicles = ring.vehicles.slice(0, 1); // one UAV: a static scene
  await page.evaluate((json) => window.veer.loadScenario(json), JSON.stringify(ring));
  await planned(page);
  const cli = (await cliPlan(page)).vehicles[0];
  assert.match(cli.error, /^no path exists: the goal is enclosed by a ring of 12 safety circles, each overlapping the next \(/);
  const reason = await page.locator('#reason').textContent();
  assert.equal(reason, `${ring.vehicles[0].id}: ${cli.error}`);
  assert.equal(await page.locator('#errors').textContent(), reason);
  assert.equal(await page.locator('#fault').textContent(), reason);
  assert.deepEqual(errors, []);
  await context.close();
});
