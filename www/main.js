// Loads the wasm build from pkg/ (written by `cargo xtask build`/`serve`) and starts veer on the
// canvas. Failures, including a missing build, are shown in the page.
const status = document.getElementById('status');
const error = document.getElementById('error');

function fail(message) {
  error.textContent = message;
  error.hidden = false;
  status.textContent = 'Not running';
}

try {
  const veer = await import('./pkg/veer.js');
  await veer.default();
  const app = await veer.start(document.getElementById('view'));
  status.textContent = `Backend: ${app.backend()}`;
  // For tests and the console: the running app.
  window.veer = app;
} catch (e) {
  const message = e instanceof Error ? e.message : String(e);
  fail(`veer could not start: ${message}`);
  console.error(e);
}
