// Starting veer on a canvas, for both pages (the app, index.html, and the embed, embed.html):
// picks the wasm build for this browser and starts it.
//
// Two builds keep WebGPU users' download small: pkg/webgpu/ has only the WebGPU backend,
// pkg/webgl/ has only the WebGL2 fallback (~650 KB gzipped more). WebGPU is chosen only where the
// browser really hands out an adapter (navigator.gpu alone is not enough). If the WebGPU build
// still fails to start, the canvas is replaced (a canvas keeps its first context type) and the
// WebGL2 build tries. A trap is shown in the page's #error.
import { $, message } from './dom.js';

/** The running app; both builds' `App` has the same methods.
 * @typedef {import('./pkg/webgpu/veer.js').App} App */
/** @typedef {'webgpu' | 'webgl'} Build */

async function hasWebGpuAdapter() {
  try {
    return Boolean(navigator.gpu && (await navigator.gpu.requestAdapter()));
  } catch {
    return false;
  }
}

// The two builds' files, named in full so that `cargo xtask dist` can give them hashed names.
const BUILDS = {
  webgpu: { js: './pkg/webgpu/veer.js', wasm: './pkg/webgpu/veer_bg.wasm' },
  webgl: { js: './pkg/webgl/veer.js', wasm: './pkg/webgl/veer_bg.wasm' },
};

/** Starts build `build` on the canvas (`backend`: the backend it is asked for, or its own).
 * @param {Build} build
 * @param {string} [backend]
 * @returns {Promise<App>} */
async function startBuild(build, backend) {
  const files = BUILDS[build];
  /** @type {typeof import('./pkg/webgpu/veer.js')} */
  const veer = await import(files.js);
  await veer.default({ module_or_path: new URL(files.wasm, import.meta.url) });
  return veer.start($('view', HTMLCanvasElement), backend);
}

function freshCanvas() {
  const old = $('view', HTMLCanvasElement);
  old.replaceWith(old.cloneNode(false));
}

/** Starts veer on the page's canvas (#view): `{ app, build }`, the running `App` and which
 * build it is ('webgpu' or 'webgl'). Rejects where neither starts.
 * @returns {Promise<{ app: App, build: Build }>} */
export async function boot() {
  // The release wasm traps on a panic without a message (see .cargo/wasm-release.toml): a trap
  // in an event handler or a frame reaches the page as an uncaught WebAssembly.RuntimeError.
  window.addEventListener('error', (event) => {
    if (event.error instanceof WebAssembly.RuntimeError) {
      const error = $('error');
      error.textContent = `veer stopped because of an internal error (${event.error.message}); reload the page`;
      error.hidden = false;
    }
  });
  /** @type {Build} */
  let build = (await hasWebGpuAdapter()) ? 'webgpu' : 'webgl';
  let app;
  try {
    app = await startBuild(build);
  } catch (e) {
    if (build !== 'webgpu') throw e;
    console.warn(`veer: the WebGPU build did not start (${message(e)}); trying WebGL2`);
    freshCanvas();
    build = 'webgl';
    app = await startBuild(build, 'webgl2');
  }
  return { app, build };
}
