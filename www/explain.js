// Explain: the construction of the first UAV's path, one step at a time: the direct Dubins path,
// where (or, in time, when) it meets the first obstacle, the left candidate built segment by
// segment, the right one, the choice, and the shorter path still that is flown. The steps are
// written in Rust from the plan's own structure (`crates/picture/src/explain.rs`, in the extras wasm: each
// arc knows what it is, each number is the plan's); here each step sets what the canvas shows
// (layers, how many segments of each candidate, the obstacle ringed, the view of the step's
// geometry, the time shown) and its caption and formula. Leaving Explain puts the layers and
// the view back as they were.

import { $, fmt, message } from './dom.js';
import { panelOf, setView, showLayers } from './view.js';

/** @typedef {import('./json').ExplainStep} Step */
/** @typedef {import('./json').Layers} Layers */

/** `explain(scenarioJson)`: a promise of the steps' JSON (the extras wasm's `explain`, in the
 * planning worker); `seek(t)`: shows time t on the timeline; `onClose()`: Explain was left.
 * @param {import('./boot.js').App} app
 * @param {{ explain: (scenario: string) => Promise<string>, onClose?: () => void, seek?: (t: number) => void }} options */
export function attachExplain(app, { onClose, explain, seek = () => {} }) {
  const box = $('explain');
  // The direct step's table of all six Dubins words (each length, or none), after the formula.
  const words = document.createElement('table');
  words.id = 'explain-words';
  words.hidden = true;
  words.createCaption().textContent = 'All six Dubins words between the poses';
  words.createTHead().insertRow().append(...['word', 'length'].map((t) => Object.assign(document.createElement('th'), { scope: 'col', textContent: t })));
  words.createTBody();
  $('explain-formula').after(words);
  const back = $('explain-back', HTMLButtonElement);
  const next = $('explain-next', HTMLButtonElement);
  // Over the canvas: the step's labelled points (c₁, T₁, …) and the word clicked in the table.
  const SVG = 'http://www.w3.org/2000/svg';
  const overlay = document.createElementNS(SVG, 'svg');
  overlay.id = 'explain-marks';
  overlay.setAttribute('aria-hidden', 'true');
  $('labels').after(overlay);
  /** @type {string | null} the word whose path is drawn over the canvas, if any */
  let drawnWord = null;

  /** Draws the current step's marks and the chosen word's path, where the view puts them. */
  function drawOverlay() {
    const s = !box.hidden && steps[index];
    const items = [];
    const word = s && s.words?.find((w) => w.word === drawnWord);
    if (word) {
      const d = word.points.map(([x, y], i) => {
        const [cx, cy] = app.worldToCss(x, y);
        return `${i ? 'L' : 'M'} ${cx.toFixed(1)} ${cy.toFixed(1)}`;
      }).join(' ');
      const path = document.createElementNS(SVG, 'path');
      path.setAttribute('d', d);
      path.setAttribute('class', 'word');
      path.dataset.word = word.word;
      items.push(path);
    }
    for (const [cx, cy, r] of (s && s.circles) || []) {
      const [x, y] = app.worldToCss(cx, cy);
      const [ex] = app.worldToCss(cx + r, cy);
      const ring = document.createElementNS(SVG, 'circle');
      Object.entries({ cx: x, cy: y, r: Math.abs(ex - x) }).forEach(([k, v]) => ring.setAttribute(k, String(v)));
      ring.setAttribute('class', 'circle');
      items.push(ring);
    }
    for (const m of (s && s.marks) || []) {
      const [x, y] = app.worldToCss(m.x, m.y);
      const dot = document.createElementNS(SVG, 'circle');
      dot.setAttribute('class', 'mark');
      Object.entries({ cx: x, cy: y, r: 3 }).forEach(([k, v]) => dot.setAttribute(k, String(v)));
      const text = document.createElementNS(SVG, 'text');
      Object.entries({ x: x + 5, y: y - 5 }).forEach(([k, v]) => text.setAttribute(k, String(v)));
      text.textContent = m.label;
      items.push(dot, text);
    }
    overlay.replaceChildren(...items);
  }
  const open = $('explain-open');
  /** @type {Step[]} */
  let steps = [];
  let index = 0;
  /** @type {{ layers: Layers, view: number[] } | null} the layers and the view before Explain */
  let saved = null;
  /** @type {number | null} the scenario revision `steps` are of */
  let revision = null;
  /** @type {number | null} the revision of the steps asked for and not yet answered */
  let asked = null;
  let waiting = 0; // steps asked for and not yet answered

  /** Shows the current step; `moved`: stepped to with Back/Next, so the view goes to its
   * geometry (or back to the view Explain opened on). */
  function show(moved = false) {
    const s = steps[index];
    const current = revision === app.revision();
    box.setAttribute('aria-busy', String(!current));
    if (!s) {
      $('explain-step').textContent = 'Explain';
      $('explain-title').textContent = current ? 'Nothing to explain' : 'Explaining…';
      $('explain-caption').textContent = '';
      $('explain-formula').textContent = '';
      showWords([]);
      back.disabled = true;
      next.disabled = true;
      return;
    }
    showLayers(app, s.layers);
    app.setReveal(s.reveal[0], s.reveal[1]);
    app.setEmphasis(s.emphasis);
    if (s.time !== null) seek(s.time);
    const view = s.focus ?? saved?.view;
    if (moved && view) setView(app, view);
    $('explain-step').textContent = `Step ${index + 1} of ${steps.length}`;
    $('explain-title').textContent = s.title;
    // Steps of an older scene while the new ones are on their way: said, not passed off as
    // this scene's.
    $('explain-caption').textContent = current ? s.caption : `Updating for the changed scene… ${s.caption}`;
    $('explain-formula').textContent = s.formula;
    showWords(s.words);
    back.disabled = index === 0;
    next.disabled = index === steps.length - 1;
    drawOverlay();
  }

  /** The six words' table, or none.
   * @param {Step['words']} list */
  function showWords(list) {
    words.hidden = list.length === 0;
    words.tBodies[0].replaceChildren(...list.map((w) => {
      const tr = document.createElement('tr');
      if (w.shortest) tr.className = 'shortest';
      const name = document.createElement('td');
      // Each word with a path is a button that draws it over the canvas (again: hides it).
      if (w.length === null) name.textContent = w.word;
      else {
        const b = document.createElement('button');
        b.type = 'button';
        b.className = 'word';
        b.textContent = w.word;
        b.title = `Draw the ${w.word} path over the picture`;
        b.setAttribute('aria-pressed', String(drawnWord === w.word));
        b.addEventListener('click', () => {
          drawnWord = drawnWord === w.word ? null : w.word;
          showWords(list);
          drawOverlay();
        });
        name.append(b);
      }
      if (w.shortest) name.append(' (shortest)');
      const length = document.createElement('td');
      length.textContent = w.length === null ? 'no such path' : `${fmt(w.length)} m`;
      tr.append(name, length);
      return tr;
    }));
  }

  /** Asks for the steps of the scene shown, unless they are here or on their way; latest
   * wins: one request at a time, the newest scene asked once it is answered.
   * @param {number | null} [at] the step to show once they land (none: the one shown) */
  function fetchSteps(at = null) {
    const now = app.revision();
    if (revision === now || asked === now || waiting > 0) return;
    asked = now;
    waiting += 1;
    explain(app.scenarioJson()).then(
      (json) => {
        waiting -= 1;
        asked = null;
        if (box.hidden) return;
        if (now === app.revision()) {
          steps = JSON.parse(json);
          revision = now;
          index = Math.min(Math.max(at ?? index, 0), Math.max(steps.length - 1, 0));
          show();
        } else fetchSteps(at);
      },
      (e) => {
        waiting -= 1;
        asked = null;
        if (box.hidden) return;
        const layers = saved?.layers ?? panelOf(app).layers;
        steps = [{ title: 'Nothing to explain', caption: `The scene could not be planned: ${message(e)}`, formula: '', layers, reveal: [-1, -1], emphasis: -1, time: null, focus: null, words: [], marks: [], circles: [] }];
        revision = now;
        index = 0;
        show();
      },
    );
  }

  /** Opens Explain at step `at` (from 0; past the last: the last). */
  function start(at = 0) {
    const p = panelOf(app);
    // The view to come back to, as the app writes it (so that coming back draws the same).
    saved = { layers: p.layers, view: [...app.viewBox().slice(0, 4)] };
    setView(app, saved.view);
    steps = [];
    revision = null;
    index = 0;
    box.hidden = false;
    open.setAttribute('aria-pressed', 'true');
    show();
    fetchSteps(at);
  }

  function close() {
    if (box.hidden) return false;
    box.hidden = true;
    drawnWord = null;
    drawOverlay();
    open.setAttribute('aria-pressed', 'false');
    app.setReveal(-1, -1);
    app.setEmphasis(-1);
    if (saved) {
      showLayers(app, saved.layers);
      setView(app, saved.view);
    }
    onClose?.();
    return true;
  }

  /** Steps by `delta`; false outside Explain.
   * @param {number} delta */
  function go(delta) {
    if (box.hidden) return false;
    if (steps.length) {
      index = Math.min(Math.max(index + delta, 0), steps.length - 1);
      show(true);
    }
    return true;
  }

  open.addEventListener('click', () => (box.hidden ? start() : close()));
  back.addEventListener('click', () => go(-1));
  next.addEventListener('click', () => go(1));
  $('explain-close').addEventListener('click', close);

  return {
    /** After a change while explaining: the steps of the new scene, at the same step where
     * there is one (the old ones marked as updating until they land). */
    update() {
      if (box.hidden) return;
      // The marks follow pan and zoom.
      drawOverlay();
      if (revision === app.revision()) return;
      show();
      fetchSteps();
    },
    active: () => !box.hidden,
    /** Opens Explain at step `at` (from 0), as the embed's `explain=N` does.
     * @param {number} at */
    open: (at) => start(at),
    go,
    close,
    /** The layers shown outside Explain (those it puts back when it closes). */
    layersOutside: () => (box.hidden || !saved ? panelOf(app).layers : saved.layers),
    /** For tests: whether the steps shown are the scene's; the current step's index and the
     * number of steps. */
    ready: () => !box.hidden && revision === app.revision() && steps.length > 0,
    where: () => ({ index, count: steps.length, step: steps[index] }),
  };
}
