// The static site (`cargo xtask dist`, issue 8): served under a sub-path (/veer/) with its
// Content-Security-Policy, the app starts with zero CSP violations and zero requests to any other
// origin, and its assets carry content hashes. `cargo xtask test` builds dist/ and sets VEER_DIST.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { createServer } from 'node:http';
import { readFile, readdir } from 'node:fs/promises';
import { join, extname, normalize } from 'node:path';
import { open, firstFrame } from './support.mjs';

const dist = process.env.VEER_DIST;
const TYPES = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.wasm': 'application/wasm', '.svg': 'image/svg+xml' };

let server;
let base;
before(async () => {
  assert.ok(dist, 'VEER_DIST must point at a built dist/ (run through `cargo xtask test`)');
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
      res.writeHead(200, { 'content-type': TYPES[extname(rel)] ?? 'application/octet-stream' }).end(body);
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

test('dist/ has hashed asset names and only the pages unhashed', async () => {
  const all = (await files(dist)).sort();
  for (const f of PAGES) assert.ok(all.includes(f), f);
  for (const f of all.filter((f) => !PAGES.includes(f))) {
    assert.match(f, /\.[0-9a-f]{10}\.(js|wasm|css|svg)$/, f);
  }
  // The two app builds, the SVG export and the extras.
  assert.equal(all.filter((f) => f.endsWith('.wasm')).length, 4, all.join(' '));
  for (const page of PAGES) {
    const html = await readFile(join(dist, page), 'utf8');
    assert.match(html, /Content-Security-Policy/);
    assert.doesNotMatch(html, /<script>(?!<\/script>)/, 'no inline script');
    assert.doesNotMatch(html, /(src|href)="(\/|https?:)/, 'only relative references');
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
