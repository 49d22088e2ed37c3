// End-to-end: serve the built www/ (cargo xtask test does), open it in headless Chromium and check
// what the page drew, pixel by pixel, on WebGPU, on the WebGL2 fallback, and with no GPU API.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { open, firstFrame, hex, canvasPixels, pixel, assertColor } from './support.mjs';

async function assertDrawsTheScene(page, state, scale) {
  const png = await canvasPixels(page);
  assert.deepEqual(state.canvas_px, [png.width, png.height], 'canvas backing store = CSS size × pixel ratio');
  const names = state.probes.map((p) => p.name).sort();
  assert.deepEqual(names, ['background', 'chosen', 'obstacle', 'start']);
  let checked = 0;
  for (const probe of state.probes) {
    const [x, y] = probe.css.map((c) => c * scale);
    // After a zoom or pan some probes lie off the canvas.
    if (x < 0 || y < 0 || x > png.width - 1 || y > png.height - 1) continue;
    assertColor(pixel(png, x, y), hex(probe.color), `${probe.name} at (${x.toFixed(1)}, ${y.toFixed(1)})`);
    checked += 1;
  }
  assert.ok(checked >= 2, `only ${checked} probes were on the canvas`);
}

/** The extras wasm (presets, planning in time), fetched after the app starts. */
const EXTRAS = '/pkg/extras/veer_bg.wasm';
/** The app builds requested, without the extras. */
const appBuilds = (wasm) => wasm.filter((w) => w !== EXTRAS);

test('draws the scene with WebGPU where the browser offers an adapter', async () => {
  const { page, context, errors, wasm } = await open();
  const state = await firstFrame(page);
  assert.equal(state.backend, 'WebGPU');
  // WebGPU users download only the small build, then (once it runs) the extras.
  assert.deepEqual(appBuilds(wasm), ['/pkg/webgpu/veer_bg.wasm']);
  await page.locator('#preset option').first().waitFor({ state: 'attached' });
  assert.deepEqual(wasm, ['/pkg/webgpu/veer_bg.wasm', EXTRAS]);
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
  assert.deepEqual(appBuilds(wasm), ['/pkg/webgl/veer_bg.wasm']);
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
  assert.deepEqual(appBuilds(wasm), ['/pkg/webgpu/veer_bg.wasm', '/pkg/webgl/veer_bg.wasm']);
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

test('follows a resize of the page with a new backing store and frame', async () => {
  const { page, context } = await open();
  const before = await firstFrame(page);
  await page.setViewportSize({ width: 640, height: 480 });
  await page.waitForFunction(
    ([w, f]) => JSON.parse(window.veer.debugState()).canvas_px[0] !== w && window.veer.frames() > f,
    [before.canvas_px[0], before.frames],
  );
  const after = JSON.parse(await page.evaluate(() => window.veer.debugState()));
  // (At 640 px the panel wraps below the canvas, which then gets wider and less tall.)
  const css = await page.locator('#view').evaluate((el) => [el.clientWidth, el.clientHeight]);
  assert.deepEqual(after.canvas_px, css, `${before.canvas_px} → ${after.canvas_px}: the backing store follows the CSS size`);
  assert.notDeepEqual(after.canvas_px, before.canvas_px);
  assert.equal(after.size_from, 'resize-observer', 'the size comes from the ResizeObserver');
  await assertDrawsTheScene(page, after, 1);
  await context.close();
});

test('labels the grid lines in metres', async () => {
  const { page, context } = await open();
  await firstFrame(page);
  const texts = await page.locator('#labels span:visible').allTextContents();
  assert.ok(texts.length >= 4, `labels: ${texts}`);
  assert.ok(texts.includes('0 m'), `labels: ${texts}`);
  assert.ok(texts.every((t) => /^-?\d+(\.\d+)? m$/.test(t)), `labels: ${texts}`);
  await context.close();
});

test('states the planned result for screen readers', async () => {
  const { page, context } = await open();
  const state = await firstFrame(page);
  const label = await page.locator('#view').getAttribute('aria-label');
  assert.equal(label, state.description);
  assert.match(label, /^uav1 flies round the obstacle on its (left|right), \d+ m$/);
  await context.close();
});

test('the wheel zooms about the cursor and a drag pans the picture', async () => {
  const { page, context } = await open();
  let state = await firstFrame(page);
  // The canvas's content box (probe positions are relative to it, inside the border).
  const box = await page.locator('#view').evaluate((el) => {
    const r = el.getBoundingClientRect();
    return { x: r.left + el.clientLeft, y: r.top + el.clientTop };
  });
  const obstacle = () => state.probes.find((p) => p.name === 'obstacle').css;
  const [ox, oy] = obstacle();
  const zoom = state.pixels_per_metre;

  // Zoom in with the cursor on the obstacle (mouse events carry whole CSS pixels): the point
  // under the cursor stays put, so the obstacle moves away from it by the zoom factor.
  const [cx, cy] = [Math.round(ox), Math.round(oy)];
  await page.mouse.move(box.x + cx, box.y + cy);
  await page.mouse.wheel(0, -300);
  await page.waitForFunction((f) => window.veer.frames() > f, state.frames);
  state = JSON.parse(await page.evaluate(() => window.veer.debugState()));
  const k = state.pixels_per_metre / zoom;
  assert.ok(k > 1.5, `zoomed in: ${zoom} → ${state.pixels_per_metre}`);
  const [zx, zy] = obstacle();
  const [ex, ey] = [cx + k * (ox - cx), cy + k * (oy - cy)];
  assert.ok(Math.hypot(zx - ex, zy - ey) < 0.01, `obstacle at (${zx}, ${zy}), expected (${ex}, ${ey})`);

  // Drag empty space 60 px right and 30 px down: the obstacle follows.
  await page.mouse.move(box.x + 20, box.y + 20);
  await page.mouse.down();
  await page.mouse.move(box.x + 50, box.y + 35, { steps: 3 });
  await page.mouse.move(box.x + 80, box.y + 50, { steps: 3 });
  await page.mouse.up();
  await page.waitForFunction((f) => window.veer.frames() > f, state.frames);
  state = JSON.parse(await page.evaluate(() => window.veer.debugState()));
  const [px, py] = obstacle();
  assert.ok(Math.abs(px - zx - 60) < 0.5 && Math.abs(py - zy - 30) < 0.5, `pan moved it by (${px - zx}, ${py - zy})`);
  // And the pixels follow the state.
  await assertDrawsTheScene(page, state, 1);
  await context.close();
});
