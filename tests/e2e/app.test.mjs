// End-to-end: serve the built www/ (cargo xtask test does), open it in headless Chromium and check
// what the page drew, pixel by pixel, on WebGPU, on the WebGL2 fallback, and with no GPU API.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { chromium } from 'playwright-core';
import { PNG } from 'pngjs';

const url = process.env.VEER_URL;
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

/** Opens the app; `init` runs in the page before any of its scripts. */
async function open({ init, scale = 1 } = {}) {
  const context = await browser.newContext({ viewport: { width: 900, height: 600 }, deviceScaleFactor: scale });
  if (init) await context.addInitScript(init);
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  const wasm = [];
  page.on('request', (r) => r.url().endsWith('.wasm') && wasm.push(new URL(r.url()).pathname));
  await page.goto(url);
  return { page, context, errors, wasm };
}

async function firstFrame(page) {
  await page.waitForFunction(() => window.veer && window.veer.frames() >= 1, null, { timeout: 90_000 });
  return JSON.parse(await page.evaluate(() => window.veer.debugState()));
}

function hex(color) {
  const n = parseInt(color.slice(1, 7), 16);
  return [(n >> 16) & 255, (n >> 8) & 255, n & 255];
}

/** Screenshot of the canvas's content box (no border), decoded: what the user sees. */
async function canvasPixels(page) {
  const clip = await page.locator('#view').evaluate((el) => {
    const r = el.getBoundingClientRect();
    return { x: r.left + el.clientLeft, y: r.top + el.clientTop, width: el.clientWidth, height: el.clientHeight };
  });
  return PNG.sync.read(await page.screenshot({ clip }));
}

function pixel(png, x, y) {
  const i = (Math.round(y) * png.width + Math.round(x)) * 4;
  return [png.data[i], png.data[i + 1], png.data[i + 2]];
}

function assertColor(actual, expected, what) {
  const off = Math.max(...actual.map((c, i) => Math.abs(c - expected[i])));
  assert.ok(off <= 3, `${what}: drew rgb(${actual}) where rgb(${expected}) was expected`);
}

async function assertDrawsTheScene(page, state, scale) {
  const png = await canvasPixels(page);
  assert.deepEqual(state.canvas_px, [png.width, png.height], 'canvas backing store = CSS size × pixel ratio');
  assertColor(pixel(png, 3, 3), hex(state.background), 'background corner');
  assert.ok(state.probes.length >= 4);
  for (const probe of state.probes) {
    const [x, y] = probe.css.map((c) => c * scale);
    assertColor(pixel(png, x, y), hex(probe.color), `${probe.name} at (${x.toFixed(1)}, ${y.toFixed(1)})`);
  }
}

test('draws the scene with WebGPU where the browser offers an adapter', async () => {
  const { page, context, errors, wasm } = await open();
  const state = await firstFrame(page);
  assert.equal(state.backend, 'WebGPU');
  // WebGPU users download only the small build.
  assert.deepEqual(wasm, ['/pkg/webgpu/veer_bg.wasm']);
  assert.equal(await page.locator('#status').textContent(), 'Backend: WebGPU');
  await assertDrawsTheScene(page, state, 1);
  assert.deepEqual(errors, []);
  assert.equal(await page.locator('#error').isHidden(), true);
  await context.close();
});

test('falls back to WebGL2 without WebGPU and draws the same picture', async () => {
  const { page, context, errors, wasm } = await open({ init: () => delete Navigator.prototype.gpu });
  const state = await firstFrame(page);
  assert.equal(state.backend, 'WebGL2');
  assert.deepEqual(wasm, ['/pkg/webgl/veer_bg.wasm']);
  assert.equal(await page.locator('#status').textContent(), 'Backend: WebGL2');
  await assertDrawsTheScene(page, state, 1);
  assert.deepEqual(errors, []);
  await context.close();
});

test('falls back to the WebGL2 build when the WebGPU build cannot open a device', async () => {
  const { page, context, errors, wasm } = await open({
    init: () => {
      // An adapter that refuses to open a device: the WebGPU build fails after detection.
      GPUAdapter.prototype.requestDevice = () => Promise.reject(new Error('test: no device'));
    },
  });
  const state = await firstFrame(page);
  assert.equal(state.backend, 'WebGL2');
  assert.equal(await page.evaluate(() => window.veerBuild), 'webgl');
  assert.deepEqual(wasm, ['/pkg/webgpu/veer_bg.wasm', '/pkg/webgl/veer_bg.wasm']);
  await assertDrawsTheScene(page, state, 1);
  assert.deepEqual(errors, []);
  await context.close();
});

test('renders at the device pixel ratio', async () => {
  const { page, context } = await open({ scale: 2 });
  const state = await firstFrame(page);
  assert.equal(state.pixel_ratio, 2);
  await assertDrawsTheScene(page, state, 2);
  await context.close();
});

test('says in the page why it cannot start when neither WebGPU nor WebGL2 exists', async () => {
  const { page, context } = await open({
    init: () => {
      delete Navigator.prototype.gpu;
      HTMLCanvasElement.prototype.getContext = () => null;
    },
  });
  const error = page.locator('#error');
  await error.waitFor({ state: 'visible', timeout: 60_000 });
  const text = await error.textContent();
  assert.match(text, /veer could not start: .*WebGL2/);
  assert.equal(await page.locator('#status').textContent(), 'Not running');
  assert.equal(await page.evaluate(() => window.veer), undefined);
  await context.close();
});
