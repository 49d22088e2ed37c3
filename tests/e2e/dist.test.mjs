// The static site (`cargo xtask dist`, issue 8): served under a sub-path (/veer/) with its
// Content-Security-Policy, the app starts with zero CSP violations and zero requests to any other
// origin, and its assets carry content hashes. The test server sends the headers of dist/_headers
// (as Netlify and Cloudflare Pages do): framed by another origin, the embed runs and the app's
// page is refused. `cargo xtask test` builds dist/ and sets VEER_DIST.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { createServer } from 'node:http';
import { readFile, readdir } from 'node:fs/promises';
import { join, extname, normalize } from 'node:path';
import { open, firstFrame } from './support.mjs';

const dist = process.env.VEER_DIST;
const TYPES = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.wasm': 'application/wasm', '.svg': 'image/svg+xml' };

/** dist/_headers: path → { header: value } (Netlify's format: a path, then its headers indented). */
async function headerRules() {
  const rules = new Map();
  let rule = null;
  for (const line of (await readFile(join(dist, '_headers'), 'utf8')).split('\n')) {
    if (!line.trim() || line.startsWith('#')) continue;
    if (!/^\s/.test(line)) {
      rule = {};
      rules.set(line.trim(), rule);
    } else {
      const at = line.indexOf(':');
      rule[line.slice(0, at).trim().toLowerCase()] = line.slice(at + 1).trim();
    }
  }
  return rules;
}

let server;
let base;
let rules;
before(async () => {
  assert.ok(dist, 'VEER_DIST must point at a built dist/ (run through `cargo xtask test`)');
  rules = await headerRules();
  server = createServer(async (req, res) => {
    const path = decodeURIComponent(new URL(req.url, 'http://x').pathname);
    if (!path.startsWith('/veer/')) {
      res.writeHead(404).end();
      return;
    }
    const rel = normalize(path.slice('/veer/'.length) || 'index.html');
    if (rel.startsWith('..')) {
      res.writeHead(403).end();
      return;
    }
    try {
      const body = await readFile(join(dist, rel.endsWith('/') ? `${rel}index.html` : rel));
      // The site is at /veer/: its rules' paths are below it.
      const headers = rules.get(path.slice('/veer'.length)) ?? {};
      res.writeHead(200, { ...headers, 'content-type': TYPES[extname(rel)] ?? 'application/octet-stream' }).end(body);
    } catch {
      res.writeHead(404).end();
    }
  });
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  base = `http://127.0.0.1:${server.address().port}/veer/`;
});
after(() => server?.close());

async function files(dir, prefix = '') {
  const out = [];
  for (const e of await readdir(dir, { withFileTypes: true })) {
    if (e.isDirectory()) out.push(...(await files(join(dir, e.name), `${prefix}${e.name}/`)));
    else out.push(`${prefix}${e.name}`);
  }
  return out;
}

const PAGES = ['index.html', 'embed.html'];

test('dist/ has hashed asset names and only the pages and _headers unhashed', async () => {
  const all = (await files(dist)).sort();
  for (const f of [...PAGES, '_headers']) assert.ok(all.includes(f), f);
  for (const f of all.filter((f) => !PAGES.includes(f) && f !== '_headers')) {
    assert.match(f, /\.[0-9a-f]{10}\.(js|wasm|css|svg)$/, f);
  }
  // The two app builds, the SVG export and the extras.
  assert.equal(all.filter((f) => f.endsWith('.wasm')).length, 4, all.join(' '));
  for (const page of PAGES) {
    const html = await readFile(join(dist, page), 'utf8');
    assert.match(html, /Content-Security-Policy/);
    assert.doesNotMatch(html, /<script>(?!<\/script>)/, 'no inline script');
    assert.doesNotMatch(html, /(src|href)="(\/|https?:)/, 'only relative references');
    // The header: the page's own policy, and who may frame it.
    const policy = /http-equiv="Content-Security-Policy" content="([^"]+)"/.exec(html)[1];
    const ancestors = page === 'embed.html' ? '*' : "'none'";
    for (const path of page === 'index.html' ? ['/', '/index.html'] : ['/embed', '/embed.html']) {
      assert.equal(rules.get(path)?.['content-security-policy'], `${policy}; frame-ancestors ${ancestors}`, path);
    }
  }
});

// (Init scripts run in the page: each is a self-contained function.)
const watchCsp = () => {
  window.__csp = [];
  document.addEventListener('securitypolicyviolation', (e) => window.__csp.push(`${e.violatedDirective} ${e.blockedURI}`));
};
const withoutWebGpu = () => {
  delete Navigator.prototype.gpu;
  window.__csp = [];
  document.addEventListener('securitypolicyviolation', (e) => window.__csp.push(`${e.violatedDirective} ${e.blockedURI}`));
};

for (const [name, init] of [
  ['WebGPU', watchCsp],
  ['WebGL2', withoutWebGpu],
]) {
  test(`served under /veer/ with its CSP, the app starts on ${name} with no violation and no other origin`, async () => {
    const violations = [];
    const foreign = [];
    const { page, context, errors } = await open({
      url: base,
      init,
    });
    page.on('console', (m) => /Content Security Policy/i.test(m.text()) && violations.push(m.text()));
    page.on('request', (r) => new URL(r.url()).origin !== new URL(base).origin && !r.url().startsWith('data:') && !r.url().startsWith('blob:') && foreign.push(r.url()));
    const state = await firstFrame(page);
    assert.equal(state.backend, name);
    assert.deepEqual(await page.evaluate(() => window.__csp), []);
    assert.deepEqual(violations, []);
    assert.deepEqual(foreign, []);
    assert.deepEqual(errors, []);
    // Everything came from under /veer/.
    assert.equal(new URL(page.url()).pathname, '/veer/');
    // The extras run in the planning worker (hashed name, under the CSP's worker-src), and
    // their answers arrived: the example scenes are listed and the first scene's plan landed.
    assert.equal(await page.evaluate(() => window.veerPlanned.onMainThread()), null);
    assert.ok(await page.evaluate(() => window.veerPlanned.of(window.veer.revision())), 'planned in the worker');
    assert.ok((await page.locator('#preset option').count()) > 1);
    await context.close();
  });
}

test('with its headers, the embed runs framed by another origin and the app refuses to be framed', async () => {
  const host = createServer((req, res) => {
    res.writeHead(200, { 'content-type': 'text/html' }).end(`<!doctype html><title>course</title>
      <iframe id="embed" src="${base}embed.html?edit=0" width="400" height="300"></iframe>
      <iframe id="app" src="${base}" width="400" height="300"></iframe>`);
  });
  await new Promise((r) => host.listen(0, '127.0.0.1', r));
  try {
    const foreign = [];
    const refused = [];
    const blank = `http://127.0.0.1:${host.address().port}/blank`;
    const { page, context, errors } = await open({ url: blank, init: watchCsp });
    page.on('console', (m) => /frame-ancestors/.test(m.text()) && refused.push(m.text()));
    const page1 = `http://127.0.0.1:${host.address().port}/course`;
    page.on('request', (r) => ![new URL(base).origin, new URL(page1).origin].includes(new URL(r.url()).origin) && foreign.push(r.url()));
    await page.goto(page1);
    const embed = await (await page.$('#embed')).contentFrame();
    const state = await firstFrame(embed);
    assert.equal(state.backend, 'WebGPU');
    assert.deepEqual(await embed.evaluate(() => window.__csp), []);
    assert.equal(await embed.evaluate(() => window.veerPlanned.onMainThread()), null, 'the worker runs');
    const app = await (await page.$('#app')).contentFrame();
    const shown = await app.evaluate(() => Boolean(document.getElementById('view'))).catch(() => false);
    assert.equal(shown, false, 'the app is not shown framed');
    assert.ok(refused.length > 0, 'refused by frame-ancestors');
    assert.deepEqual(foreign, []);
    assert.deepEqual(errors, []);
    await context.close();
  } finally {
    host.close();
  }
});
