// The loader: picks the wasm build for this browser and starts veer on the canvas.
//
// Two builds keep WebGPU users' download small: pkg/webgpu/ has only the WebGPU backend,
// pkg/webgl/ has only the WebGL2 fallback (~650 KB gzipped more). WebGPU is chosen only where the
// browser really hands out an adapter (navigator.gpu alone is not enough). If the WebGPU build
// still fails to start, the canvas is replaced (a canvas keeps its first context type) and the
// WebGL2 build tries. Failures are shown in the page.
import { message } from './dom.js';
import { attach } from './ui.js';

const status = document.getElementById('status');
const error = document.getElementById('error');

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

async function startBuild(build, backend) {
  const files = BUILDS[build];
  const veer = await import(files.js);
  await veer.default({ module_or_path: new URL(files.wasm, import.meta.url) });
  return veer.start(document.getElementById('view'), backend);
}

function freshCanvas() {
  const old = document.getElementById('view');
  const canvas = old.cloneNode(false);
  old.replaceWith(canvas);
}

// The release wasm traps on a panic without a message (see .cargo/wasm-release.toml): a trap in
// an event handler or a frame reaches the page as an uncaught WebAssembly.RuntimeError.
window.addEventListener('error', (event) => {
  if (event.error instanceof WebAssembly.RuntimeError) {
    error.textContent = `veer stopped because of an internal error (${event.error.message}); reload the page`;
    error.hidden = false;
  }
});


async function main() {
  let app;
  let build = (await hasWebGpuAdapter()) ? 'webgpu' : 'webgl';
  try {
    app = await startBuild(build);
  } catch (e) {
    if (build !== 'webgpu') throw e;
    console.warn(`veer: the WebGPU build did not start (${message(e)}); trying WebGL2`);
    freshCanvas();
    build = 'webgl';
    app = await startBuild(build, 'webgl2');
  }
  status.textContent = `Backend: ${app.backend()}`;
  // For tests and the console: the running app and which build it is.
  window.veer = app;
  window.veerBuild = build;
  attach(app);
}

main().catch((e) => {
  error.textContent = `veer could not start: ${message(e)}`;
  error.hidden = false;
  status.textContent = 'Not running';
  console.error(e);
});
