// What both pages do round the canvas (the app, ui.js, and the embed, embed.js): the scene the
// link opens, the canvas's backing-store size, the fault note at the canvas, the grid labels
// kept inside it and the result in words.

import { linkOf, message } from './dom.js';
import { LAYERS } from './embedding.js';

/** @typedef {import('./boot.js').App} App */
/** @typedef {import('./json').Panel} Panel */
/** @typedef {import('./json').PathRow} PathRow */
/** @typedef {import('./json').Fault} Fault */
/** @typedef {import('./planned.js').Taken} Taken */

/** Runs an edit of the app, showing its refusal (each page's own).
 * @typedef {(edit: () => unknown) => void} Attempt */

/** The panel state `App.panel()` writes, parsed.
 * @param {App} app
 * @returns {Panel} */
export function panelOf(app) {
  return JSON.parse(app.panel());
}

/** Shows each layer as `layers` says (Explain's steps, a link's, the view put back).
 * @param {App} app
 * @param {import('./json').Layers} layers */
export function showLayers(app, layers) {
  for (const layer of LAYERS) app.setLayer(layer, layers[layer]);
}

/** Shows world rectangle `view` (`[x0, y0, x1, y1]`, metres) at least.
 * @param {App} app
 * @param {ArrayLike<number>} view */
export function setView(app, view) {
  app.setView(view[0], view[1], view[2], view[3]);
}

/** Opens the scene in the page's fragment (`#v1.…`), if there is one: true when it did, false
 * without a link; throws the reason where the link's scene cannot be opened (the app's scene
 * is then unchanged).
 * @param {App} app */
export function openLink(app) {
  if (location.hash.length <= 1) return false;
  try {
    app.loadLink(location.hash);
  } catch (e) {
    throw new Error(`The link's scene could not be opened: ${message(e)}`);
  }
  return true;
}

/** Opens a link's scene when the fragment changes to another scene than the one shown
 * (`attempt(f)`: runs the load, showing its refusal).
 * @param {App} app
 * @param {Attempt} attempt */
export function followLink(app, attempt) {
  window.addEventListener('hashchange', () => {
    if (location.hash.length > 1 && location.hash.slice(1) !== linkOf(app.scenarioJson())) {
      attempt(() => app.loadLink(location.hash));
    }
  });
}

/** The canvas's size from a ResizeObserver, in device pixels where the browser reports them;
 * `resized()` after each new size (the embed shows its view again).
 * @param {App} app
 * @param {HTMLCanvasElement} canvas
 * @param {() => void} [resized] */
export function observeSize(app, canvas, resized = () => {}) {
  if (typeof ResizeObserver !== 'function') return;
  const observer = new ResizeObserver((entries) => {
    const entry = entries[entries.length - 1];
    const css = entry.contentBoxSize?.[0];
    if (!css) return;
    const ratio = window.devicePixelRatio || 1;
    // Exact device pixels where reported; where they disagree with CSS × ratio by more than
    // rounding (Chromium's emulated pixel ratios report CSS pixels there), CSS × ratio.
    const [w, h] = [Math.round(css.inlineSize * ratio), Math.round(css.blockSize * ratio)];
    const device = entry.devicePixelContentBoxSize?.[0];
    const exact = device && Math.abs(device.inlineSize - w) <= 1 && Math.abs(device.blockSize - h) <= 1;
    app.setCanvasSize(css.inlineSize, css.blockSize, exact ? device.inlineSize : w, exact ? device.blockSize : h, ratio);
    resized();
  });
  try {
    observer.observe(canvas, { box: 'device-pixel-content-box' });
  } catch {
    observer.observe(canvas);
  }
}

/** Shows `fault` (`{ message, css }`, where the first path fails) in `el` next to that point of
 * `canvas`, or hides it for none.
 * @param {HTMLElement} el
 * @param {HTMLCanvasElement} canvas
 * @param {Fault | null} fault */
export function placeFault(el, canvas, fault) {
  if (!fault) {
    el.hidden = true;
    return;
  }
  el.textContent = fault.message;
  el.hidden = false;
  const x = canvas.offsetLeft + canvas.clientLeft + fault.css[0];
  const y = canvas.offsetTop + canvas.clientTop + fault.css[1];
  el.style.transform = `translate(${Math.round(x + 12)}px, ${Math.round(y + 12)}px)`;
}

/** The result of panel state `p` in words: each vehicle's reason (`reasons`), the reasons where
 * none has a path (`errors`), the first fault to mark on the canvas, and each vehicle's paths
 * (`vehicles`: `{ id, paths }`, the chosen one marked). `taken`: the extras' plan of `p`'s
 * revision (planned.js), whose shortest paths, where shorter, are chosen instead; `inTime`:
 * the plan in time shown, whose common arrival (a team arriving together) is said.
 * @param {Panel} p
 * @param {Taken | null} taken
 * @param {Taken | null} [inTime] */
export function resultOf(p, taken, inTime = null) {
  const many = p.vehicles.length > 1;
  /** @type {string[]} */
  const reasons = [];
  /** @type {string[]} */
  const errors = [];
  /** @type {{ id: string, index: number, paths: PathRow[] }[]} */
  const vehicles = [];
  /** @type {Fault | null} */
  let fault = null;
  for (const [i, v] of p.vehicles.entries()) {
    if (!v) continue;
    const shorter = taken?.shorter?.[i];
    // Where the first answer has no path, `veer plan`'s reason once planned: a ring of
    // obstacles that proves there is none, or what the wider search did not find.
    const failure = !v.chosen && !shorter ? taken?.plan?.vehicles?.[i]?.error : null;
    const reason = failure ? `${v.id}: ${failure}` : v.reason;
    reasons.push(many ? `${v.id}: ${reason}` : reason);
    if (shorter) reasons.push(shorter.sentence);
    else if (!v.chosen) errors.push(reason);
    if (v.fault && !fault && !shorter) fault = failure ? { ...v.fault, message: reason } : v.fault;
    const paths = shorter
      ? [
          ...v.paths.map((x) => ({ ...x, chosen: false })),
          { name: 'shortest', side: shorter.side, word: shorter.word, length: shorter.length, min_clearance: shorter.min_clearance, chosen: true },
        ]
      : v.paths;
    vehicles.push({ id: v.id, index: i, paths });
  }
  const together = p.arrive_together ? inTime?.arrival ?? null : null;
  if (together) reasons.push(together);
  return { many, reasons, errors, fault, vehicles, together };
}

/** Keeps the labels the app writes into `overlay` (crates/app/src/labels.rs: each span placed by an
 * inline `transform: translate(x, y)`, a grid label starting 3 px right of its line, above it
 * on the left edge) inside it: a label that would be cut off at an edge (the right-most line's
 * at the right, the top line's at the top) is shifted in by the CSS `translate` property, which
 * adds to the app's transform without touching it. Run after the app writes them (a mutation
 * observer); widths measured once per text.
 * @param {HTMLElement} overlay */
export function keepLabelsInside(overlay) {
  if (typeof ResizeObserver !== 'function' || typeof MutationObserver !== 'function') return;
  /** @type {Map<string, number[]>} text → [width, height] */
  const widths = new Map();
  let size = [overlay.clientWidth, overlay.clientHeight];
  new ResizeObserver(() => {
    size = [overlay.clientWidth, overlay.clientHeight];
    clamp();
  }).observe(overlay);
  function clamp() {
    const [w, h] = size;
    for (const span of labelSpans(overlay)) {
      const m = /translate\(([-\d.]+)px, ([-\d.]+)px\)/.exec(span.style.transform);
      if (!m || span.style.display === 'none' || span.classList.contains('note')) {
        if (span.dataset.clamp) setClamp(span, 0, 0);
        continue;
      }
      const text = span.textContent ?? '';
      let box = widths.get(text);
      if (!box) {
        // (Measured without the shift: translate does not change offsetWidth.)
        box = [span.offsetWidth, span.offsetHeight];
        if (box[0] > 0) widths.set(text, box);
      }
      // In by as much as it sticks out, right or left, bottom or top (left and top win).
      const [x, y] = [Number(m[1]), Number(m[2])];
      const dx = Math.min(Math.max(0, -x), Math.max(w - box[0] - x, -x));
      const dy = Math.min(Math.max(0, -y), Math.max(h - box[1] - y, -y));
      setClamp(span, Math.round(dx * 10) / 10, Math.round(dy * 10) / 10);
    }
  }
  /** @param {HTMLElement} span @param {number} dx @param {number} dy */
  function setClamp(span, dx, dy) {
    const value = dx || dy ? `${dx} ${dy}` : '';
    if ((span.dataset.clamp ?? '') === value) return;
    if (value) span.dataset.clamp = value;
    else delete span.dataset.clamp;
    span.style.translate = value ? `${dx}px ${dy}px` : '';
  }
  new MutationObserver(clamp).observe(overlay, { childList: true, subtree: true, attributes: true, attributeFilter: ['style'], characterData: true });
}

/** The shift `keepLabelsInside` gave label `span`, `[dx, dy]` CSS pixels (the PNG export draws
 * the labels where they are shown).
 * @param {HTMLElement} span
 * @returns {number[]} */
export function labelShift(span) {
  return span.dataset.clamp?.split(' ').map(Number) ?? [0, 0];
}

/** The labels (spans) the app writes into `overlay`.
 * @param {HTMLElement} overlay
 * @returns {HTMLElement[]} */
export function labelSpans(overlay) {
  return [...overlay.children].filter((c) => c instanceof HTMLElement);
}

/** Fixes the selected waypoint's heading where its route is flown (as the panel reports it),
 * or frees a fixed one: the keyboard's and the button's way to what dragging its knob does.
 * Whether it changed (not without a selected waypoint, nor for a free one not planned yet).
 * @param {import('./boot.js').App} app */
export function toggleWaypointHeading(app) {
  const sel = panelOf(app).selected;
  if (sel?.kind !== 'waypoint' || sel.heading === undefined) return false;
  return app.setWaypointHeading(sel.heading_free ? sel.heading : undefined);
}
