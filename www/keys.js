// The keys, for both pages (the app, ui.js, and the embed, embed.js): on the canvas Tab walks
// the objects, arrows move the selection, `[`/`]` turn a pose, `+`/`-` resize, Delete removes,
// W adds a waypoint to the selected UAV's route, H fixes or frees a waypoint's heading,
// Ctrl+Z / Ctrl+Shift+Z / Ctrl+Y undo and redo (editing keys only where the page edits);
// ←/→ step Explain, Space plays the timeline, `?` the list of keys where the page has one.
// preventDefault only for the keys handled.

import { toggleWaypointHeading } from './view.js';

/** Each arrow key's step, in world directions (y up). */
const ARROWS = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };

/** Is the key going to a form control (which keeps its own keys)?
 * @param {EventTarget | null} target */
function typing(target) {
  return target instanceof HTMLElement &&
    (target.isContentEditable || ['INPUT', 'SELECT', 'TEXTAREA'].includes(target.tagName));
}

/** `explain`, `timeline`: explain.js's and timeline.js's; `attempt(f)`: runs an edit, showing
 * its refusal; `editable`: whether the keys edit; `help()`: shows the keys (none: `?` is not
 * taken).
 * @param {import('./boot.js').App} app
 * @param {HTMLCanvasElement} canvas
 * @param {{ explain: ReturnType<typeof import('./explain.js').attachExplain>,
 *   timeline: ReturnType<typeof import('./timeline.js').attachTimeline>,
 *   attempt: import('./view.js').Attempt, editable?: boolean, help?: (() => void) | null }} options */
export function attachKeys(app, canvas, { explain, timeline, attempt, editable = true, help = null }) {
  // A press on the canvas gives it the keys; scrolling it into view would move what is under
  // the pointer, so it does not scroll.
  canvas.addEventListener('pointerdown', () => canvas.focus({ preventScroll: true }));
  let tabLeaves = false;
  canvas.addEventListener('focus', () => { tabLeaves = false; });
  window.addEventListener('keydown', (e) => {
    // A modal dialog (the keys) keeps its keys: Escape closes it, nothing reaches the scene.
    if (typing(e.target) || e.altKey || document.querySelector('dialog[open]')) return;
    const mod = e.ctrlKey || e.metaKey;
    const key = e.key;
    const edits = editable && app.hasSelection();
    let handled = true;
    if (editable && mod && (key === 'z' || key === 'Z')) {
      attempt(() => (e.shiftKey ? app.redo() : app.undo()));
    } else if (editable && mod && (key === 'y' || key === 'Y')) {
      attempt(() => app.redo());
    } else if (mod) {
      handled = false;
    } else if (key === 'Tab') {
      // On the canvas Tab walks the objects; past the last one, or right after Escape, focus
      // moves on (no keyboard trap, however many obstacles there are).
      handled = editable && e.target === canvas && !tabLeaves && app.selectNext(e.shiftKey);
      tabLeaves = false;
    } else if ((key === 'ArrowLeft' || key === 'ArrowRight') && explain.active() && !edits) {
      explain.go(key === 'ArrowLeft' ? -1 : 1);
    } else if (Object.hasOwn(ARROWS, key) && edits) {
      const [dx, dy] = ARROWS[/** @type {keyof typeof ARROWS} */ (key)];
      attempt(() => app.nudge(dx, dy, e.shiftKey));
    } else if ('[]{}'.includes(key) && edits) {
      const steps = (key === '[' || key === '{' ? 1 : -1) * (e.shiftKey ? 3 : 1);
      attempt(() => app.rotateSelected(steps));
    } else if ('+=-_'.includes(key) && edits) {
      attempt(() => app.resizeSelected(key === '+' || key === '='));
    } else if ((key === 'Delete' || key === 'Backspace') && edits) {
      attempt(() => app.deleteSelected());
    } else if ((key === 'w' || key === 'W') && edits) {
      attempt(() => app.addWaypoint());
    } else if ((key === 'h' || key === 'H') && edits) {
      attempt(() => toggleWaypointHeading(app));
    } else if (key === 'Escape') {
      // In Explain's box, Escape leaves Explain; on the canvas it lets Tab move on.
      if (e.target instanceof Element && e.target.closest('#explain') && explain.close()) return e.preventDefault();
      app.clearSelection();
      tabLeaves = true;
    } else if (key === ' ' && !(e.target instanceof HTMLButtonElement)) {
      // (A focused button keeps Space for its own click.)
      handled = timeline.toggle();
    } else if (key === '?' && help) {
      help();
    } else {
      handled = false;
    }
    if (handled) e.preventDefault();
  });
}
