// The app's page (index.html): starts veer (boot.js) and attaches the panel (ui.js); shows the
// backend or the error.
import { boot } from './boot.js';
import { $, message } from './dom.js';
import { attach } from './ui.js';

const status = $('status');
const error = $('error');

async function main() {
  const { app, build } = await boot();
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
