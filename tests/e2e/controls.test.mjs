// End-to-end live sliders and the legend (issue 14): the turn radius and the margins replan at
// every step of a slide, the slide is one undo step, and the legend draws each symbol in the
// colours the canvas uses.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { start, panel, nextFrame } from './support.mjs';

const rho = async (page) => (await panel(page)).vehicle.turn_radius;
const directLength = async (page) => (await panel(page)).vehicles[0].paths.find((x) => x.name === 'direct').length;

test('the turn radius slider replans at every step, and the slide is one undo step', async () => {
  const { page, context, errors } = await start();
  const before = await rho(page);
  const lengths = [await directLength(page)];
  // Slid by the keyboard's way of events: input at each value, change at the end.
  for (const v of [60, 70, 80]) {
    await page.locator('#turn-radius-slide').evaluate((el, value) => {
      el.value = String(value);
      el.dispatchEvent(new Event('input', { bubbles: true }));
    }, v);
    await nextFrame(page);
    assert.equal(await rho(page), v, 'set at once');
    assert.equal(await page.locator('#turn-radius').inputValue(), String(v), 'the number field follows');
    lengths.push(await directLength(page));
  }
  assert.equal(new Set(lengths).size, lengths.length, `replanned at each step: ${lengths}`);
  await page.locator('#turn-radius-slide').evaluate((el) => el.dispatchEvent(new Event('change', { bubbles: true })));
  await nextFrame(page);
  assert.equal(await rho(page), 80);
  // One undo: back to before the slide; redo: its end.
  await page.click('#undo');
  await nextFrame(page);
  assert.equal(await rho(page), before);
  assert.equal(await directLength(page), lengths[0]);
  await page.click('#redo');
  await nextFrame(page);
  assert.equal(await rho(page), 80);
  assert.ok(!(await panel(page)).can_redo, 'nothing more to redo');

  // With the pointer: a drag along the slider changes the radius while it is held.
  await page.locator('#turn-radius-slide').scrollIntoViewIfNeeded();
  const box = await page.locator('#turn-radius-slide').boundingBox();
  const y = box.y + box.height / 2;
  const at = (f) => box.x + 8 + f * (box.width - 16);
  await page.mouse.move(at(80 / 300), y);
  await page.mouse.down();
  const seen = new Set();
  for (const f of [0.3, 0.4, 0.5]) {
    await page.mouse.move(at(f), y, { steps: 3 });
    await nextFrame(page);
    seen.add(await rho(page));
  }
  await page.mouse.up();
  await nextFrame(page);
  assert.ok(seen.size >= 2, `the radius changed during the drag: ${[...seen]}`);
  await page.click('#undo');
  await nextFrame(page);
  assert.equal(await rho(page), 80, 'one undo undoes the whole drag');
  assert.deepEqual(errors, []);
  await context.close();
});

test('the all-margins slider sets every obstacle\'s margin live', async () => {
  const { page, context, errors } = await start();
  await page.locator('#all-margins-slide').evaluate((el) => {
    el.value = '35';
    el.dispatchEvent(new Event('input', { bubbles: true }));
    el.dispatchEvent(new Event('change', { bubbles: true }));
  });
  await nextFrame(page);
  const s = JSON.parse(await page.evaluate(() => window.veer.scenarioJson()));
  assert.ok(s.obstacles.length > 0 && s.obstacles.every((o) => o.margin === 35), JSON.stringify(s.obstacles));
  assert.equal(await page.locator('#all-margins').inputValue(), '35');
  assert.deepEqual(errors, []);
  await context.close();
});

test('the legend names every symbol, drawn in the canvas\'s colours', async () => {
  const { page, context, errors } = await start();
  await page.click('#legend summary');
  await page.waitForFunction(() => document.querySelectorAll('#legend li').length > 0);
  const items = await page.locator('#legend li').evaluateAll((lis) => lis.map((li) => ({
    text: li.textContent.trim(),
    paint: [...li.querySelectorAll('svg *')].map((e) => [e.getAttribute('stroke'), e.getAttribute('fill')]).flat().filter((c) => c && c !== 'none' && c !== '#fff'),
  })));
  const find = (words) => {
    const item = items.find((i) => i.text.startsWith(words));
    assert.ok(item, `${words}: ${items.map((i) => i.text).join(' | ')}`);
    return item;
  };
  const colors = JSON.parse(await page.evaluate(() => window.veer.debugState())).colors;
  // The page reads the colours it draws with from App.colors(), not from the test hook.
  assert.deepEqual(JSON.parse(await page.evaluate(() => window.veer.colors())), colors);
  assert.ok(find('left path').paint.includes(colors.left));
  assert.ok(find('right path').paint.includes(colors.right));
  assert.ok(find('direct Dubins path').paint.includes(colors.direct));
  assert.ok(find('UAV in flight').paint.includes(colors.uav));
  assert.ok(find('moving obstacle').paint.includes(colors.velocity));
  assert.ok(find('ghost circle').paint.includes(colors.highlight));
  assert.ok(find('arriving together').paint.includes(colors.highlight));
  for (const words of ['start pose', 'goal pose', 'obstacle and its safety circle', 'path flown', 'other UAVs']) find(words);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a parameter or layer that is none of the typed ones is refused, the scene unchanged', async () => {
  const { page, context, errors } = await start();
  const before = await page.evaluate(() => window.veer.scenarioJson());
  const layers = (await panel(page)).layers;
  // (JavaScript is not checked at run time: the string enums' unknown value reaches Rust.)
  const refused = await page.evaluate(() => {
    const why = [];
    for (const f of [() => window.veer.set('turning_radius', 60), () => window.veer.setLayer('candidates', false)]) {
      try {
        f();
        why.push(null);
      } catch (e) {
        why.push(e.message);
      }
    }
    return why;
  });
  assert.deepEqual(refused, ['unknown parameter', 'unknown layer']);
  assert.equal(await page.evaluate(() => window.veer.scenarioJson()), before);
  assert.deepEqual((await panel(page)).layers, layers);
  // The typed ones work.
  await page.evaluate(() => window.veer.setLayer('left', false));
  assert.equal((await panel(page)).layers.left, false);
  assert.deepEqual(errors, []);
  await context.close();
});
