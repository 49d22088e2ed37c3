// The embed (issue 18): embed.html framed by a page of another origin (a server of its own on
// another localhost port), as a course page would frame it. The scene is drawn (pixels against
// the blank canvas), sized by its frame (HiDPI); the editable embed replans on a drag, the
// read-only one ignores drags, the wheel and the editing keys; Explain starts at the step asked
// and steps; the timeline autoplays; no CSP violation, no request to any other origin, nothing
// read from the page round it, nothing in local storage; the app's own page refuses to be
// framed. The app's "Copy embed code", pasted into a page, shows the same scene.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { createServer } from 'node:http';
import { PNG } from 'pngjs';
import { url, open, firstFrame, nextFrame, hex, pixel, assertColor, countColor } from './support.mjs';

/** The formats' example with its obstacle on the path (at y = 40): a detour. */
const BLOCKED = {
  vehicles: [{ id: 'uav1', start: { x: 0, y: 0, heading: 0 }, goal: { x: 400, y: 100, heading: 90 }, turn_radius: 50, speed: 20 }],
  obstacles: [{ id: 'o1', x: 200, y: 40, radius: 30, margin: 10 }],
};
/** The same with the obstacle clear of the direct path (at y = 130). */
const CLEAR = { ...BLOCKED, obstacles: [{ ...BLOCKED.obstacles[0], y: 130 }] };
/** An obstacle crossing the path in time: a scene with a timeline. */
const MOVING = { ...BLOCKED, obstacles: [{ ...BLOCKED.obstacles[0], x: 200, y: 160, velocity: { x: 0, y: -8 } }] };

/** A scene link (docs/formats.md, "Scene links"): any compact scenario JSON will do. */
const linkOf = (scenario) => `v1.${Buffer.from(JSON.stringify(scenario)).toString('base64url')}`;
const STORAGE_KEY = 'veer.scenario.v1';

// The host: another origin (another port) whose pages frame the embed; each test sets its page.
const pages = new Map();
let host;
let server;
before(async () => {
  server = createServer((req, res) => {
    const html = pages.get(new URL(req.url, 'http://x').pathname);
    if (html === undefined) res.writeHead(404).end();
    else res.writeHead(200, { 'content-type': 'text/html; charset=utf-8' }).end(html);
  });
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  host = `http://127.0.0.1:${server.address().port}`;
  assert.notEqual(new URL(host).origin, new URL(url).origin);
});
after(() => server?.close());

/** A course page: `body` (HTML) at a new path of the host; its URL. */
let pageCount = 0;
function hostPage(body) {
  const path = `/course-${(pageCount += 1)}.html`;
  pages.set(path, `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>A course page</title></head><body style="margin: 0">${body}</body></html>`);
  return host + path;
}

/** An iframe of the embed (`query`, `scenario` or none) at `width` × `height` CSS px. */
const iframe = (id, query, scenario, width = 400, height = 300) =>
  `<iframe id="${id}" src="${url}embed.html${query}${scenario ? `#${linkOf(scenario)}` : ''}" title="veer" width="${width}" height="${height}" style="border: 0; display: block"></iframe>`;

// Runs in every frame before its scripts (a self-contained function): CSP violations, and in the
// embed every read of the page round it (the parent window, the referrer, messages), and its
// local storage seeded with another scene where the test asks (`veerSeed` in the query).
const watch = () => {
  window.__csp = [];
  document.addEventListener('securitypolicyviolation', (e) => window.__csp.push(`${e.violatedDirective} ${e.blockedURI}`));
  if (!location.pathname.endsWith('/embed.html')) return;
  window.__reads = [];
  const parent = window.parent;
  Object.defineProperty(window, 'parent', { configurable: true, get: () => (window.__reads.push('window.parent'), parent) });
  const referrer = Object.getOwnPropertyDescriptor(Document.prototype, 'referrer');
  Object.defineProperty(Document.prototype, 'referrer', { configurable: true, get() { window.__reads.push('document.referrer'); return referrer.get.call(this); } });
  const listen = window.addEventListener;
  window.addEventListener = function (type, ...rest) {
    if (type === 'message') window.__reads.push('message listener');
    return listen.call(this, type, ...rest);
  };
  const seed = new URLSearchParams(location.search).get('veerSeed');
  if (seed) localStorage.setItem('veer.scenario.v1', seed);
};

/** Opens host page `pageUrl` and waits for each embed frame (by iframe id) to draw and plan;
 * collects requests to any origin but the host's own page and the embed's, and console CSP
 * reports. */
async function openHost(pageUrl, ids, { scale = 1, context } = {}) {
  const foreign = [];
  const cspConsole = [];
  const opened = await open({ url: pageUrl, init: watch, scale, context });
  const { page } = opened;
  page.on('console', (m) => /Content Security Policy/i.test(m.text()) && cspConsole.push(m.text()));
  // Requests made before `open` returned are in the request list of the frames' documents; the
  // ones that matter (the embed's scripts, wasm, worker) follow.
  page.on('request', (r) => {
    const origin = new URL(r.url()).origin;
    if (origin !== new URL(url).origin && r.url() !== pageUrl && !/^(data|blob):/.test(r.url())) foreign.push(r.url());
  });
  const frames = {};
  for (const id of ids) {
    frames[id] = await (await page.$(`#${id}`)).contentFrame();
    await firstFrame(frames[id]);
  }
  return { ...opened, frames, foreign, cspConsole };
}

/** The iframe's canvas content box in page CSS px. */
async function canvasBox(page, frame, id) {
  const outer = await page.locator(`#${id}`).evaluate((el) => {
    const r = el.getBoundingClientRect();
    return [r.left + el.clientLeft, r.top + el.clientTop];
  });
  const inner = await frame.locator('#view').evaluate((el) => {
    const r = el.getBoundingClientRect();
    return { x: r.left + el.clientLeft, y: r.top + el.clientTop, width: el.clientWidth, height: el.clientHeight };
  });
  return { x: outer[0] + inner.x, y: outer[1] + inner.y, width: inner.width, height: inner.height };
}

/** What the embed's canvas shows, as the user sees it. */
async function pixels(page, frame, id) {
  return PNG.sync.read(await page.screenshot({ clip: await canvasBox(page, frame, id) }));
}

/** Pixels of `png` that are not the background `color` (a blank canvas has none). */
function drawn(png, color) {
  const bg = hex(color);
  let n = 0;
  for (let i = 0; i < png.data.length; i += 4) {
    if (Math.max(...bg.map((c, k) => Math.abs(png.data[i + k] - c))) > 3) n += 1;
  }
  return n;
}

/** Page CSS position of world point (x, y) m in the embed. */
async function at(page, frame, id, x, y) {
  const box = await canvasBox(page, frame, id);
  const [cx, cy] = await frame.evaluate(([a, b]) => window.veer.worldToCss(a, b), [x, y]);
  return [box.x + cx, box.y + cy];
}

async function drag(page, from, to) {
  await page.mouse.move(...from);
  await page.mouse.down();
  await page.mouse.move(...to, { steps: 12 });
  await page.mouse.up();
}

const scenarioOf = (frame) => frame.evaluate(() => window.veer.scenarioJson());

/** Nothing seen that the embed must not do, in `opened` (openHost's) and each of its frames. */
async function assertWellBehaved(opened) {
  assert.deepEqual(opened.errors, []);
  assert.deepEqual(opened.foreign, [], 'no request to any other origin');
  assert.deepEqual(opened.cspConsole, []);
  assert.deepEqual(await opened.page.evaluate(() => window.__csp), []);
  for (const frame of Object.values(opened.frames)) {
    assert.deepEqual(await frame.evaluate(() => window.__csp), [], 'no CSP violation');
    assert.deepEqual(await frame.evaluate(() => window.__reads), [], 'nothing read from the page round it');
    assert.equal(await frame.evaluate(() => window.veerPlanned.onMainThread()), null, 'the planning worker runs');
    // (The watch is live: a read of the parent is seen.)
    assert.deepEqual(await frame.evaluate(() => (window.parent, window.__reads.splice(0))), ['window.parent']);
  }
}

test('framed by another origin at 400 × 300 and at 2×, the embed draws the scene, follows its frame and behaves', async () => {
  const opened = await openHost(hostPage(iframe('a', '', BLOCKED)), ['a'], { scale: 2 });
  const { page, context, frames: { a } } = opened;
  let state = await nextFrame(a);
  assert.equal(state.backend, 'WebGPU');
  assert.deepEqual(JSON.parse(await scenarioOf(a)).obstacles[0].y, 40, 'the link\'s scene');
  // Sized by the frame: the canvas is what the bar above it leaves of 400 × 300, in device pixels.
  const cssSize = () => a.locator('#view').evaluate((el) => [el.getBoundingClientRect().width, el.getBoundingClientRect().height]);
  const css = await cssSize();
  assert.equal(css[0], 400);
  assert.ok(css[1] > 230 && css[1] < 300, `canvas ${css}`);
  const device = (size) => size.map((c) => c * 2);
  const near = (px, want) => px.every((p, i) => Math.abs(p - want[i]) <= 1);
  assert.ok(near(state.canvas_px, device(css)), `backing store ${state.canvas_px} for ${css} CSS px`);
  // Drawn, as the app says it drew it.
  const png = await pixels(page, a, 'a');
  assert.ok(near([png.width, png.height], state.canvas_px), `screenshot ${png.width} × ${png.height}`);
  const background = state.probes.find((p) => p.name === 'background').color;
  assert.ok(drawn(png, background) > 2000, `only ${drawn(png, background)} pixels drawn`);
  for (const probe of state.probes) {
    assertColor(pixel(png, probe.css[0] * 2, probe.css[1] * 2), hex(probe.color), probe.name);
  }
  // The result in one line, a live region; the canvas labelled as in the app.
  const result = a.locator('#result');
  assert.equal(await result.getAttribute('role'), 'status');
  const line = await result.textContent();
  assert.match(line, /^shortest \((left|right)\): [LRS [\]]+, \d+\.\d m$/);
  assert.match(await result.getAttribute('title'), /least clearance \d+\.\d m\.$/);
  const fits = await result.evaluate((el) => el.scrollWidth <= el.clientWidth);
  assert.ok(fits, `the line fits 400 px: ${line}`);
  assert.equal(await a.locator('#view').getAttribute('aria-label'), state.description);
  assert.equal(await a.locator('#view').getAttribute('tabindex'), '0');
  // "Open in veer": the same scene in the full app, in a new tab.
  const openApp = a.locator('#open-app');
  assert.equal(await openApp.getAttribute('target'), '_blank');
  const linkNow = () => a.evaluate(() => window.veerLinkOf(window.veer.scenarioJson()));
  assert.equal(await openApp.evaluate((el) => el.href), `${url}#${await linkNow()}`);
  // (Before the app opens: it saves its scene in the storage of this origin, which the embed
  // shares here, the host being of the same site.)
  assert.equal(await a.evaluate(() => localStorage.length), 0, 'nothing stored');
  const appPage = await context.newPage();
  await appPage.goto(await openApp.evaluate((el) => el.href));
  await firstFrame(appPage);
  assert.equal(await appPage.evaluate(() => window.veer.scenarioJson()), await scenarioOf(a));
  await appPage.close();
  // The frame grows: so does the backing store.
  await page.locator('#a').evaluate((el) => { el.width = '640'; el.height = '400'; });
  await a.waitForFunction((w) => JSON.parse(window.veer.debugState()).canvas_px[0] !== w, state.canvas_px[0]);
  state = await nextFrame(a);
  assert.equal(state.canvas_px[0], 1280);
  assert.ok(near(state.canvas_px, device(await cssSize())), `backing store ${state.canvas_px}`);
  await assertWellBehaved(opened);
  await context.close();
});

test('the editable embed replans on a drag; the read-only one ignores drags, the wheel and the keys', async () => {
  const opened = await openHost(hostPage(iframe('edit', '', CLEAR) + iframe('view', '?edit=0', CLEAR)), ['edit', 'view']);
  const { page, context, frames } = opened;
  const { edit, view } = frames;
  // Editable: the obstacle dragged onto the path, the path detours (pixels too).
  let state = await nextFrame(edit);
  assert.deepEqual(state.chosen, ['direct']);
  await drag(page, await at(page, edit, 'edit', 200, 130), await at(page, edit, 'edit', 200, 40));
  await edit.waitForFunction(() => window.veerPlanned.idle());
  state = await nextFrame(edit);
  assert.notEqual(state.chosen[0], 'direct', 'it detours');
  const moved = JSON.parse(await scenarioOf(edit)).obstacles[0];
  // (Rounded to the pointer's resolution: about a metre and a half per CSS px here.)
  assert.ok(Math.abs(moved.y - 40) <= 2, JSON.stringify(moved));
  const png = await pixels(page, edit, 'edit');
  assert.ok(countColor(png, state.colors.left) > 100 && countColor(png, state.colors.right) > 100, 'both detours drawn');
  assert.match(await edit.locator('#result').textContent(), /^(shortest \()?(left|right)/);
  // "Open in veer" follows the edit.
  assert.equal(await edit.locator('#open-app').evaluate((el) => el.href), `${url}#${await edit.evaluate(() => window.veerLinkOf(window.veer.scenarioJson()))}`);
  // The keys edit too: Tab selects on the canvas, an arrow moves the selection.
  // (A click on empty space gives the canvas the keys; focus() from a test would not cross into
  // a frame of another origin.)
  await page.mouse.click(...(await at(page, edit, 'edit', 400, -40)));
  await page.keyboard.press('Tab');
  assert.ok((await edit.evaluate(() => JSON.parse(window.veer.panel()).selected)) !== null, 'Tab selects');
  const beforeKeys = await scenarioOf(edit);
  await page.keyboard.press('ArrowUp');
  await nextFrame(edit);
  assert.notEqual(await scenarioOf(edit), beforeKeys, 'an arrow moves it');

  // Read-only: the same drag, the wheel and the keys change nothing.
  const before = await scenarioOf(view);
  const revision = await view.evaluate(() => window.veer.revision());
  state = await nextFrame(view);
  const zoom = state.pixels_per_metre;
  await drag(page, await at(page, view, 'view', 200, 130), await at(page, view, 'view', 200, 40));
  await page.mouse.dblclick(...(await at(page, view, 'view', 300, -60)));
  await page.mouse.move(...(await at(page, view, 'view', 200, 0)));
  await page.mouse.wheel(0, -300);
  // (The keys go to the read-only frame, clicked last.)
  assert.ok(await view.evaluate(() => document.hasFocus()));
  for (const key of ['ArrowUp', 'Delete', '+', '[', 'Control+z', 'Tab', 'ArrowUp']) await page.keyboard.press(key);
  state = await nextFrame(view);
  assert.equal(await scenarioOf(view), before, 'the scene is unchanged');
  assert.deepEqual(state.chosen, ['direct']);
  assert.equal(state.pixels_per_metre, zoom, 'no zoom');
  assert.equal(await view.evaluate(() => window.veer.revision()), revision, 'no edit at all');
  assert.equal(await view.evaluate(() => window.veer.hasSelection()), false, 'nothing selected');
  assert.equal(await view.locator('#view').getAttribute('tabindex'), null, 'out of the Tab order');
  assert.equal(await view.evaluate(() => document.body.classList.contains('read-only')), true);
  assert.ok(drawn(await pixels(page, view, 'view'), state.probes.find((p) => p.name === 'background').color) > 1000);

  await assertWellBehaved(opened);
  for (const frame of [edit, view]) assert.equal(await frame.evaluate(() => localStorage.length), 0, 'nothing stored');
  await context.close();
});

test('Explain starts at the step asked and steps; the saved scene of the app is not read', async () => {
  // The embed's local storage holds another scene (as the app would have saved it): not read.
  const seed = linkOf(CLEAR);
  const opened = await openHost(hostPage(iframe('a', `?explain=2&layers=direct,left,right,chosen&veerSeed=${seed}`)), ['a']);
  const { page, context, frames: { a } } = opened;
  assert.equal(JSON.parse(await scenarioOf(a)).obstacles[0].y !== 130, true, 'the default scene, not the saved one');
  await a.waitForFunction(() => window.veerExplain.ready());
  const where = () => a.evaluate(() => window.veerExplain.where());
  let w = await where();
  assert.equal(w.index, 1, 'step 2');
  assert.match(await a.locator('#explain-title').textContent(), /Where it meets o1/);
  assert.match(await a.locator('#explain-step').textContent(), new RegExp(`^Step 2 of ${w.count}$`));
  assert.equal(await a.locator('#explain-back').isDisabled(), false);
  // Readable at 400 × 300 with Explain's box: the result in its line, a canvas still to see.
  assert.ok(await a.locator('#result').evaluate((el) => el.scrollWidth <= el.clientWidth), 'the result line fits');
  const height = await a.locator('#view').evaluate((el) => el.clientHeight);
  assert.ok(height >= 140, `the canvas is ${height} px tall`);
  let state = await nextFrame(a);
  const layer = (s, i) => s.layers.filter(([k]) => k === i).reduce((n, [, d, st, g]) => n + d + st + g, 0);
  assert.equal(layer(state, 5), 0, 'no candidate drawn yet');
  let png = await pixels(page, a, 'a');
  assert.equal(countColor(png, state.colors.left), 0);
  // Next: the left path's first segment, drawn in its colour.
  await a.click('#explain-next');
  state = await nextFrame(a);
  w = await where();
  assert.equal(w.index, 2);
  assert.match(w.step.title, /left path, segment 1/);
  const segments = layer(state, 5);
  assert.ok(segments > 0);
  // The keys step too (→, the frame clicked), the left path growing to its end.
  const box = await canvasBox(page, a, 'a');
  await page.mouse.click(box.x + 4, box.y + 4);
  assert.equal(await a.evaluate(() => window.veer.hasSelection()), false);
  while (!/right path/.test((await where()).step.title)) {
    const before = (await where()).index;
    await page.keyboard.press('ArrowRight');
    assert.equal((await where()).index, before + 1);
  }
  await a.click('#explain-back');
  state = await nextFrame(a);
  assert.ok(layer(state, 5) > segments);
  png = await pixels(page, a, 'a');
  assert.ok(countColor(png, state.colors.left) > 100, 'the whole left path is drawn');
  assert.equal(countColor(png, state.colors.right), 0, 'the right one not yet');
  // Back to step 2.
  while ((await where()).index > 1) await a.click('#explain-back');
  assert.equal(await a.locator('#explain-back').isDisabled(), false);
  // Close puts the query's layers back (construction off).
  await a.click('#explain-close');
  const layers = await a.evaluate(() => JSON.parse(window.veer.panel()).layers);
  assert.deepEqual(layers, { direct: true, left: true, right: true, construction: false, chosen: true });
  await assertWellBehaved(opened);
  assert.deepEqual(await a.evaluate(() => ({ ...localStorage })), { [STORAGE_KEY]: seed }, 'storage untouched');
  await context.close();
});

test('a scene in time autoplays; timeline=0 hides the bar; layers= hides the layers', async () => {
  const opened = await openHost(hostPage(iframe('a', '?autoplay=1', MOVING) + iframe('b', '?timeline=0&layers=', MOVING)), ['a', 'b']);
  const { context, frames: { a, b } } = opened;
  await a.waitForFunction(() => JSON.parse(window.veer.panel()).timeline?.time > 0.5, null, { timeout: 30_000 });
  assert.equal(await a.locator('#timeline').isVisible(), true);
  assert.equal(await a.locator('#play').textContent(), 'Pause');
  await b.waitForFunction(() => JSON.parse(window.veer.panel()).timeline?.planned_revision !== undefined);
  assert.equal(await b.locator('#timeline').isHidden(), true);
  assert.equal(await b.evaluate(() => JSON.parse(window.veer.panel()).timeline.time), 0, 'not played');
  assert.deepEqual(await b.evaluate(() => JSON.parse(window.veer.panel()).layers), { direct: false, left: false, right: false, construction: false, chosen: false });
  await assertWellBehaved(opened);
  await context.close();
});

test("the app's own page refuses to be framed", async () => {
  const blank = hostPage('');
  const { page, context } = await open({ url: blank });
  const refused = [];
  page.on('console', (m) => /frame-ancestors/.test(m.text()) && refused.push(m.text()));
  await page.goto(hostPage(`<iframe id="app" src="${url}" width="600" height="400"></iframe>`));
  await page.waitForFunction(() => true);
  const frame = await (await page.$('#app')).contentFrame();
  await frame.waitForLoadState('load').catch(() => {});
  await page.waitForTimeout(500);
  const shown = await frame.evaluate(() => Boolean(document.getElementById('view'))).catch(() => false);
  assert.equal(shown, false, 'the app is not shown in the frame');
  assert.ok(refused.length > 0, 'the browser says why: frame-ancestors');
  await context.close();
});

test('the embed code copied from the panel, pasted into a page, shows the same scene and view', async () => {
  const { page, context } = await open({});
  await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(url).origin });
  await firstFrame(page);
  await page.evaluate((s) => window.veer.loadScenario(JSON.stringify(s)), BLOCKED);
  await page.check('#show-construction');
  await page.waitForFunction(() => window.veerPlanned.idle() && window.veerPlanned.of(window.veer.revision()));
  // In Explain at step 3.
  await page.click('#explain-open');
  await page.waitForFunction(() => window.veerExplain.ready());
  await page.click('#explain-next');
  await page.click('#explain-next');
  const step = await page.evaluate(() => window.veerExplain.where());
  // A view of its own: zoomed in about a point off the centre (not the whole scene).
  const box = await page.locator('#view').boundingBox();
  await page.mouse.move(box.x + box.width * 0.6, box.y + box.height * 0.4);
  await page.mouse.wheel(0, -300);
  await nextFrame(page);
  const view = await page.evaluate(() => window.veer.viewBox().slice(0, 4));
  await page.uncheck('#embed-editable');
  await page.click('#copy-embed');
  await page.locator('#embed-out').waitFor({ state: 'visible' });
  const code = await page.locator('#embed-code').inputValue();
  assert.equal(await page.evaluate(() => navigator.clipboard.readText()), code, 'copied');
  const m = /^<iframe src="([^"]+)" title="([^"]+)" width="640" height="400" style="border: 0; max-width: 100%" loading="lazy"><\/iframe>$/.exec(code);
  assert.ok(m, code);
  const src = m[1].replace(/&amp;/g, '&');
  assert.equal(await page.locator('#embed-link').inputValue(), src, 'the plain link is the embed\'s');
  const link = await page.evaluate(() => window.veerLinkOf(window.veer.scenarioJson()));
  assert.equal(src, `${url}embed.html?edit=0&layers=direct,left,right,construction,chosen&view=${view.join(',')}&explain=3#${link}`);
  const panelOf = (p) => p.evaluate(() => JSON.parse(window.veer.panel()));
  const appState = await nextFrame(page);
  const app = await panelOf(page);
  assert.equal(m[2], `veer: ${app.description}`);

  // Pasted into a course page on another origin.
  const opened = await openHost(hostPage(code.replace('<iframe ', '<iframe id="pasted" ')), ['pasted'], { context });
  const frame = opened.frames.pasted;
  await frame.waitForFunction(() => window.veerExplain.ready());
  assert.equal(await scenarioOf(frame), await page.evaluate(() => window.veer.scenarioJson()), 'the same scene');
  const embedded = await panelOf(frame);
  assert.deepEqual(embedded.layers, app.layers, 'the same layers (Explain\'s step 3)');
  assert.equal(embedded.description, app.description);
  const w = await frame.evaluate(() => window.veerExplain.where());
  assert.deepEqual([w.index, w.count, w.step.title], [step.index, step.count, step.step.title]);
  const state = await nextFrame(frame);
  assert.deepEqual(state.chosen, appState.chosen);
  // The same view: the app's rectangle, whole, fitted to the frame (tight in one direction).
  const [x0, y0, x1, y1] = await frame.evaluate(() => window.veer.viewBox().slice(0, 4));
  const q = Math.max(view[2] - view[0], view[3] - view[1]) * 0.01;
  assert.ok(x0 <= view[0] + q && y0 <= view[1] + q && x1 >= view[2] - q && y1 >= view[3] - q, `${[x0, y0, x1, y1]} holds ${view}`);
  const slack = Math.min(x1 - x0 - (view[2] - view[0]), y1 - y0 - (view[3] - view[1]));
  assert.ok(Math.abs(slack) <= 2 * q, `fitted: ${[x0, y0, x1, y1]} to ${view}`);
  // (The grid, layer 0, has as many lines as the canvas's size takes.)
  const drawnLayers = (s) => s.layers.filter(([k]) => k !== 0).map(([k, d, st, g]) => [k, d + st + g]);
  assert.deepEqual(drawnLayers(state), drawnLayers(appState), 'the same instances drawn');
  assert.ok(drawn(await pixels(opened.page, frame, 'pasted'), state.probes.find((p) => p.name === 'background').color) > 2000);
  assert.equal(await frame.evaluate(() => window.veerEmbed.editable), false);
  await assertWellBehaved(opened);
  await context.close();
});
