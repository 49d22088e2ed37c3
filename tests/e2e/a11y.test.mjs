// Accessibility (issue 8): every control has a name and is reachable by keyboard, page text
// meets WCAG's 4.5:1 contrast against what is behind it, and the result is stated in text.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { open, firstFrame } from './support.mjs';

/** A scene in time with Explain open: the timeline, "In time" and Explain controls show. */
async function everythingShown(page) {
  await page.selectOption('#preset', 'crossing');
  await page.click('#load-preset');
  await page.locator('#approaches button').first().waitFor({ state: 'visible', timeout: 30_000 });
  await page.click('#explain-open');
  await page.locator('#explain').waitFor({ state: 'visible' });
  await page.evaluate(() => window.scrollTo(0, 0));
}

async function assertControlsReachable(page, least) {
  const controls = await page.evaluate(() =>
    [...document.querySelectorAll('button, input, select, summary, canvas#view')].map((el) => {
      const label = el.labels?.[0]?.textContent?.trim() || el.getAttribute('aria-label') || el.textContent.trim() || el.title;
      return { id: el.id || el.tagName, name: label, hidden: el.offsetParent === null && el.type !== 'file', disabled: el.disabled || Boolean(el.closest('fieldset:disabled')) };
    }),
  );
  assert.ok(controls.length >= least, `${controls.length} controls`);
  for (const c of controls) assert.ok(c.name, `${c.id} has no accessible name`);
  // Tab from the top reaches every visible, enabled control.
  const wanted = new Set(controls.filter((c) => !c.hidden && !c.disabled).map((c) => c.id));
  const reached = new Set();
  await page.evaluate(() => document.activeElement?.blur());
  for (let i = 0; i < 150 && [...wanted].some((id) => !reached.has(id)); i += 1) {
    await page.keyboard.press('Tab');
    const id = await page.evaluate(() => document.activeElement?.id || document.activeElement?.tagName);
    reached.add(id);
    // On the canvas Tab walks the scene's objects first; Escape lets it move on.
    if (id === 'view') await page.keyboard.press('Escape');
  }
  const missed = [...wanted].filter((id) => !reached.has(id));
  assert.deepEqual(missed, [], `not reached by Tab: ${missed}`);
}

test('every control is labelled and reachable with Tab', async () => {
  const { page, context } = await open();
  await firstFrame(page);
  await assertControlsReachable(page, 15);
  await context.close();
});

test('with a timeline and Explain open too, every control is labelled and reachable', async () => {
  const { page, context } = await open();
  await firstFrame(page);
  await everythingShown(page);
  await assertControlsReachable(page, 25);
  await context.close();
});

/** The page's three texts of least contrast against what is behind them. */
function lowestContrast(page) {
  return page.evaluate(() => {
    const rgb = (c) => c.match(/[\d.]+/g).map(Number);
    const lum = ([r, g, b]) => {
      const f = (v) => {
        const s = v / 255;
        return s <= 0.03928 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4;
      };
      return 0.2126 * f(r) + 0.7152 * f(g) + 0.0722 * f(b);
    };
    const background = (el) => {
      for (let e = el; e; e = e.parentElement) {
        const c = getComputedStyle(e).backgroundColor;
        const v = rgb(c);
        if (v.length < 4 || v[3] > 0) return v.slice(0, 3);
      }
      return [255, 255, 255];
    };
    const results = [];
    const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      const el = n.parentElement;
      if (!n.textContent.trim() || !el || el.closest('[hidden], dialog:not([open]), noscript, option')) continue;
      const style = getComputedStyle(el);
      if (style.visibility === 'hidden' || style.display === 'none' || el.offsetParent === null) continue;
      // Disabled controls are exempt (WCAG 1.4.3).
      if (el.closest('button:disabled, fieldset:disabled')) continue;
      const [a, b] = [lum(rgb(style.color)), lum(background(el))];
      const ratio = (Math.max(a, b) + 0.05) / (Math.min(a, b) + 0.05);
      results.push({ text: n.textContent.trim().slice(0, 30), ratio, color: style.color });
    }
    results.sort((x, y) => x.ratio - y.ratio);
    return results.slice(0, 3);
  });
}

for (const [what, prepare] of [['', async () => {}], [' (timeline and Explain shown)', everythingShown]]) test(`page text has at least 4.5:1 contrast${what}`, async () => {
  const { page, context } = await open();
  await firstFrame(page);
  await prepare(page);
  const worst = await lowestContrast(page);
  assert.ok(worst.length > 0);
  assert.ok(worst[0].ratio >= 4.5, `lowest contrast ${worst[0].ratio.toFixed(2)}:1 for ${JSON.stringify(worst[0])}`);
  await context.close();
});

test('on a phone, Explain as a sheet: its text at 4.5:1, its buttons big enough for a finger', async () => {
  const { page, context } = await open({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  await firstFrame(page);
  await page.tap('#explain-open');
  await page.locator('#explain').waitFor({ state: 'visible' });
  await page.waitForFunction(() => window.veerExplain.ready());
  const worst = await lowestContrast(page);
  assert.ok(worst[0].ratio >= 4.5, `lowest contrast ${worst[0].ratio.toFixed(2)}:1 for ${JSON.stringify(worst[0])}`);
  // WCAG 2.5.8: targets of at least 24 × 24 CSS px (these are larger on a touch screen).
  for (const id of ['explain-back', 'explain-next', 'explain-close']) {
    const box = await page.locator(`#${id}`).boundingBox();
    assert.ok(box.width >= 24 && box.height >= 24, `#${id} is ${box.width} × ${box.height}`);
  }
  await context.close();
});

test('the result is stated in text: the canvas label and the panel', async () => {
  const { page, context } = await open();
  const state = await firstFrame(page);
  assert.equal(await page.locator('#view').getAttribute('role'), 'img');
  assert.match(await page.locator('#view').getAttribute('aria-label'), /uav1 flies/);
  assert.equal(await page.locator('#view').getAttribute('aria-label'), state.description);
  assert.match(await page.locator('#reason').textContent(), /safety circle|clears/);
  assert.equal(await page.locator('#reason').getAttribute('aria-live'), 'polite');
  await context.close();
});

test('the embed: its controls labelled and reachable, its text at 4.5:1, its result a live region', async () => {
  // A scene in time, Explain open: the timeline and Explain's buttons show.
  const scene = {
    vehicles: [{ id: 'uav1', start: { x: 0, y: 0, heading: 0 }, goal: { x: 400, y: 100, heading: 90 }, turn_radius: 50, speed: 20 }],
    obstacles: [{ id: 'o1', x: 200, y: 160, radius: 30, margin: 10, velocity: { x: 0, y: -8 } }],
  };
  const { page, context } = await open({ path: `embed.html?explain=1#v1.${Buffer.from(JSON.stringify(scene)).toString('base64url')}` });
  await firstFrame(page);
  await page.locator('#explain').waitFor({ state: 'visible' });
  await page.locator('#timeline').waitFor({ state: 'visible' });
  await assertControlsReachable(page, 7);
  const worst = await lowestContrast(page);
  assert.ok(worst[0].ratio >= 4.5, `lowest contrast ${worst[0].ratio.toFixed(2)}:1 for ${JSON.stringify(worst[0])}`);
  assert.equal(await page.locator('#result').getAttribute('role'), 'status');
  assert.match(await page.locator('#result').textContent(), /^(shortest \()?(left|right|direct)/);
  assert.equal(await page.locator('#view').getAttribute('aria-label'), JSON.parse(await page.evaluate(() => window.veer.debugState())).description);
  await context.close();
});
