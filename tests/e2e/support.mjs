// Shared by the end-to-end tests: one headless Chromium per test file, opening the served app,
// waiting for frames, reading the canvas's pixels and the app's exposed state.
import { before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from 'playwright-core';
import { PNG } from 'pngjs';

export const url = process.env.VEER_URL;
const webdriver = JSON.parse(readFileSync(process.env.VEER_WEBDRIVER_JSON ?? 'webdriver.json', 'utf8'));
const chromeOptions = webdriver['goog:chromeOptions'];

let browser;
before(async () => {
  assert.ok(url, 'VEER_URL must point at the served www/ (run through `cargo xtask test`)');
  browser = await chromium.launch({
    executablePath: chromeOptions.binary,
    // Playwright adds its own headless flag; the rest are the flags the wasm tests use.
    args: chromeOptions.args.filter((a) => !a.startsWith('--headless')),
    headless: true,
  });
});
after(async () => browser?.close());

/** Opens the app (at `url` + `path`, or another base `url`); `init` runs in the page before any
 * of its scripts; `routes`: `[pattern, handler]` pairs for `context.route` (set before it loads);
 * `viewport`, `isMobile` (a phone: the page's viewport meta applies) for a new context. */
export async function open({ init, scale = 1, path = '', hasTouch = false, isMobile = false, viewport = { width: 900, height: 600 }, context: given, url: base = url, routes = [] } = {}) {
  const context = given ?? (await browser.newContext({ viewport, deviceScaleFactor: scale, hasTouch, isMobile }));
  if (init) await context.addInitScript(init);
  for (const [pattern, handler] of routes) await context.route(pattern, handler);
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  const wasm = [];
  page.on('request', (r) => r.url().endsWith('.wasm') && wasm.push(new URL(r.url()).pathname));
  await page.goto(base + path, { timeout: 30_000 });
  return { page, context, errors, wasm };
}

/** Opens the app and waits for its first frame. */
export async function start(options) {
  const opened = await open(options);
  await firstFrame(opened.page);
  return opened;
}

/** `veer plan` (the CLI the native tests built, `VEER_CLI`) of the page's scene, parsed. */
export async function cliPlan(page) {
  const cli = process.env.VEER_CLI;
  assert.ok(cli, 'VEER_CLI must name the built `veer` binary (cargo xtask test sets it)');
  const file = join(mkdtempSync(join(tmpdir(), 'veer-plan-')), 'scene.json');
  writeFileSync(file, await page.evaluate(() => window.veer.scenarioJson()));
  return JSON.parse(execFileSync(cli, ['plan', file], { encoding: 'utf8' }));
}

/** The app's panel state and its scenario, parsed. */
export const panel = (page) => page.evaluate(() => JSON.parse(window.veer.panel()));
export const scene = (page) => page.evaluate(() => JSON.parse(window.veer.scenarioJson()));

/** Waits for the app's first frame and for what the extras wasm plans after it (the shortest
 * path, or the plan in time), drawn; returns the debug state. */
export async function firstFrame(page) {
  await page.waitForFunction(() => window.veer && window.veer.frames() >= 1 && window.veerPlanned?.idle(), null, { timeout: 90_000 });
  return nextFrame(page);
}

/** Waits until the scene shown is planned in time for its current revision, shown in the
 * panel, with no newer plan due; returns the debug state. */
export async function plannedInTime(page) {
  await page.waitForFunction(() => {
    const p = JSON.parse(window.veer.panel());
    return p.timeline && p.timeline.planned_revision === p.revision && window.veerTimeline.plan() && window.veerPlanned.idle();
  }, null, { timeout: 60_000 });
  return nextFrame(page);
}

/** Loads example scene `id` from the panel, planned in time (`plannedInTime`). */
export async function loadPreset(page, id) {
  await page.selectOption('#preset', id);
  await page.click('#load-preset');
  // The panel's button scrolled the page: bring the canvas back into view.
  await page.evaluate(() => window.scrollTo(0, 0));
  return plannedInTime(page);
}

/** Waits until the app has had a frame since now (it draws only after a change) and returns
 * its debug state. */
export async function nextFrame(page) {
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  return JSON.parse(await page.evaluate(() => window.veer.debugState()));
}

export function hex(color) {
  const n = parseInt(color.slice(1, 7), 16);
  return [(n >> 16) & 255, (n >> 8) & 255, n & 255];
}

/** The canvas's content box (inside its border) in page CSS pixels. */
export async function contentBox(page) {
  return page.locator('#view').evaluate((el) => {
    const r = el.getBoundingClientRect();
    return { x: r.left + el.clientLeft, y: r.top + el.clientTop, width: el.clientWidth, height: el.clientHeight };
  });
}

/** Page CSS position of a CSS position in the canvas's content box. */
export async function pageXY(page, css) {
  const box = await contentBox(page);
  return [box.x + css[0], box.y + css[1]];
}

/** Page CSS position of world point (x, y) (where the app draws it, in the canvas's box). */
export async function worldAt(page, x, y) {
  const box = await contentBox(page);
  const [cx, cy] = await page.evaluate(([a, b]) => window.veer.worldToCss(a, b), [x, y]);
  return [box.x + cx, box.y + cy];
}

/** Screenshot of the canvas's content box (no border), decoded: what the user sees. */
export async function canvasPixels(page) {
  const clip = await contentBox(page);
  return PNG.sync.read(await page.screenshot({ clip }));
}

export function pixel(png, x, y) {
  const i = (Math.round(y) * png.width + Math.round(x)) * 4;
  return [png.data[i], png.data[i + 1], png.data[i + 2]];
}

export function assertColor(actual, expected, what) {
  const off = Math.max(...actual.map((c, i) => Math.abs(c - expected[i])));
  assert.ok(off <= 3, `${what}: drew rgb(${actual}) where rgb(${expected}) was expected`);
}

/** How many pixels of `png` are within 3 levels of `color`. */
export function countColor(png, color) {
  const [r, g, b] = hex(color);
  let n = 0;
  for (let i = 0; i < png.data.length; i += 4) {
    if (Math.abs(png.data[i] - r) <= 3 && Math.abs(png.data[i + 1] - g) <= 3 && Math.abs(png.data[i + 2] - b) <= 3) n += 1;
  }
  return n;
}
