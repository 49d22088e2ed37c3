// The app's page round the canvas: the scene it opens with, the result table and planning
// time of the panel, local storage, and the parts each in its module — the controls
// (controls.js), files (files.js), the profile plot (profile.js), the timeline (timeline.js),
// Explain (explain.js), the ids on the canvas (ids.js), the keys (keys.js). Everything that
// edits goes through the wasm `App`, which validates it: a refused value or file shows a
// message here and changes nothing. The extras wasm (presets, planning as `veer plan` does)
// runs in the planning worker (planner.js) once the app runs, and planned.js plans with it.

import { attachControls } from './controls.js';
import { $, fmt, linkOf, message, setRows } from './dom.js';
import { attachExplain } from './explain.js';
import { attachFiles } from './files.js';
import { attachIds } from './ids.js';
import { showLegend } from './legend.js';
import { attachKeys } from './keys.js';
import { createPlanner } from './planner.js';
import { attachPlanned } from './planned.js';
import { attachProfile } from './profile.js';
import { attachTimeline } from './timeline.js';
import { followLink, keepLabelsInside, observeSize, openLink, panelOf, placeFault, resultOf } from './view.js';

/** @typedef {import('./json').Panel} Panel */

const STORAGE_KEY = 'veer.scenario.v1';
// What the clearance column is in a scene in time (crates/picture/src/summary.rs: the direct path measured by
// the app against every safety circle where it is at t = 0; the candidates as planned in time,
// crates/core/src/avoid/dynamic.rs, `Traffic::least_clearance`).
const CLEARANCE_IN_TIME = " In time, the direct path's is to the circles where they start (as if at rest); the left and right paths' is as flown, to each circle where it is at that moment (and to the UAVs planned before, less the separation).";

/** Attaches the page to the running `app`.
 * @param {import('./boot.js').App} app */
export function attach(app) {
  const canvas = $('view', HTMLCanvasElement);
  /** @type {import('./json').AppColors} */
  const colors = JSON.parse(app.colors());
  /** @type {Record<string, string>} each path's colour, by name or side */
  const swatch = { direct: colors.direct, left: colors.left, right: colors.right };
  /** @type {string[] | null} the second, third, … UAV's own colours, from the extras wasm */
  let fleet = null;
  // (The chosen path's line in the plot uses the same colours as the canvas.)

  // --- the scene to open with: a link wins, then what was saved, then the default ---
  /** @type {string | null} why the link did not open */
  let opening = null;
  let linked = true;
  try {
    linked = openLink(app);
  } catch (e) {
    opening = message(e);
  }
  if (!linked) {
    const saved = localStorage.getItem(STORAGE_KEY);
    if (saved) {
      try {
        app.loadLink(saved);
      } catch {
        localStorage.removeItem(STORAGE_KEY);
      }
    }
  }

  // The extras wasm (planning as `veer plan` does, the example scenes), fetched now that the
  // app runs, in the planning worker.
  const extras = createPlanner();

  // --- presets ---
  const presetSelect = $('preset', HTMLSelectElement);
  extras.call('presets').then(
    (list) => {
      for (const p of /** @type {import('./json').PresetInfo[]} */ (JSON.parse(list))) {
        const option = document.createElement('option');
        option.value = p.id;
        option.textContent = p.title;
        option.title = p.description;
        presetSelect.append(option);
      }
    },
    (e) => files.say(`The example scenes could not be fetched: ${message(e)}`),
  );
  // For benchmarks and the console: a busy sky of `count` obstacles.
  window.veerLoadBusySky = async (seed, count) => app.loadScenario(await extras.call('busySky', seed, count));

  // The theme's colours for the legend and a fleet's swatches. Several UAVs make a scene in
  // time, shown once the worker has planned it: the colours, asked for first, are here by
  // then (no refresh of their own, which would replan).
  extras.call('themeColors').then((json) => {
    /** @type {import('./json').ThemeColors} */
    const theme = JSON.parse(json);
    fleet = theme.fleet;
    showLegend($('legend-list'), theme);
  }, () => {});
  const planned = attachPlanned(app, extras, {
    onStatus: (text) => setStatus($('timeline-status'), text),
    onBusy: () => showPlanTime(panelOf(app)),
  });
  const timeline = attachTimeline(app, planned);
  const ids = attachIds(app, $('ids'));
  const explain = attachExplain(app, {
    onClose: () => canvas.focus({ preventScroll: true }),
    explain: (scenario) => extras.call('explain', scenario),
    seek: (t) => timeline.seek(t),
  });

  // --- the panel, refreshed after every frame that follows a change ---
  /** @param {HTMLElement} el @param {string | null | undefined} text */
  function setStatus(el, text) {
    el.textContent = text ?? '';
  }

  /** The panel's planning time for panel state `p`, and "replanning…" while a newer plan is on
   * its way (the plan shown stays drawn until it lands).
   * @param {Panel} p */
  function showPlanTime(p) {
    const taken = p.whole ? null : planned.of(p.revision);
    // The app's own plan (a static scene's first answer) runs on the main thread: over a
    // frame's time the page stays responsive (drags plan once per frame) but lags: say so.
    // Plans in time, routes and the shortest paths run in the planning worker.
    const ms = p.whole ? planned.of(p.whole.planned_revision)?.ms ?? null : p.plan_ms;
    const slow = !p.whole && ms !== null && ms > 16 ? ' (slower than a frame: dragging plans once per frame)' : '';
    const refined = taken ? `; the shortest paths in ${fmt(taken.ms, 2)} ms` : '';
    const due = planned.replanning() && ms !== null;
    const again = !due ? '' : p.whole ? ' · replanning…' : '; the shortest paths: planning…';
    setStatus($('plan-time'), ms === null ? 'planning…' : `planned${p.timeline ? ' in time' : ''} in ${fmt(ms, 2)} ms${slow}${refined}${again}`);
  }

  /** The table of each vehicle's paths in `result` (view.js's `resultOf`).
   * @param {ReturnType<typeof resultOf>} result */
  function pathRows({ many, vehicles }) {
    /** @type {HTMLTableRowElement[]} */
    const rows = [];
    for (const v of vehicles) {
      const k = v.index;
      for (const path of v.paths) {
        const tr = document.createElement('tr');
        if (path.chosen) tr.className = 'chosen';
        tr.dataset.path = path.name;
        const name = document.createElement('td');
        const sw = document.createElement('span');
        sw.className = 'swatch';
        // The second, third, … UAV in its own colour, as drawn (its right path dashed there).
        sw.style.background = k > 0 && fleet && path.name !== 'direct' ? fleet[(k - 1) % fleet.length] : swatch[path.side ?? path.name];
        name.append(sw, `${many ? `${v.id} ` : ''}${path.name}${path.chosen ? ' (chosen)' : ''}`);
        const word = document.createElement('td');
        word.textContent = path.word;
        const length = document.createElement('td');
        length.textContent = `${fmt(path.length)} m`;
        const clearance = document.createElement('td');
        clearance.textContent = path.min_clearance === null ? '—' : `${fmt(path.min_clearance)} m`;
        tr.append(name, word, length, clearance);
        rows.push(tr);
      }
    }
    return rows;
  }

  /** The panel after a change (`committed`: an edit completed, not a drag).
   * @param {boolean} committed */
  function refresh(committed) {
    const p = panelOf(app);
    planned.update(p, committed);
    // A static scene's shortest paths, where shorter than the first answer (drawn instead).
    const taken = p.whole ? null : planned.of(p.revision);
    const result = resultOf(p, taken, p.whole ? planned.of(p.whole.planned_revision) : null);
    setStatus($('reason'), result.reasons.join(' '));
    setRows($('paths', HTMLTableElement).tBodies[0], pathRows(result));
    setStatus($('errors'), result.errors.join(' '));
    placeFault($('fault'), canvas, result.fault);
    showPlanTime(p);
    setStatus($('backend'), p.backend);
    controls.update(p, committed);
    // In time the rows mix two clearances: say which is which.
    setStatus($('clearance-time'), p.timeline ? CLEARANCE_IN_TIME : '');
    profile.draw(p, taken?.shorter?.[0]);
    timeline.update(p);
    ids.update(p, committed);
    explain.update();
    if (committed) save();
  }

  const profile = attachProfile(app, $('profile', HTMLCanvasElement), { swatch, marker: colors.highlight, resized: () => refresh(false) });

  /** The scene into the URL (shareable) and local storage (survives a reload). */
  function save() {
    const link = linkOf(app.scenarioJson());
    try {
      history.replaceState(null, '', `#${link}`);
    } catch (e) {
      console.warn(`veer: the link could not be updated: ${message(e)}`);
    }
    try {
      localStorage.setItem(STORAGE_KEY, link);
    } catch (e) {
      console.warn(`veer: the scene could not be saved: ${message(e)}`);
    }
  }

  // --- controls and files ---
  const inputError = $('input-error');
  /** @type {import('./view.js').Attempt} */
  function attempt(f) {
    try {
      f();
      setStatus(inputError, '');
    } catch (e) {
      setStatus(inputError, message(e));
      refresh(false);
    }
  }
  const controls = attachControls(app, {
    attempt,
    showError: (text) => setStatus(inputError, text),
    preset: (id, seed) => extras.call('preset', id, seed),
  });
  const files = attachFiles(app, canvas, { save, explain });
  window.veerExportSvg = files.exportSvg;
  followLink(app, attempt);

  // --- keys ---
  attachKeys(app, canvas, { explain, timeline, attempt, help: () => $('keys', HTMLDialogElement).showModal() });

  // --- touch wording: "double-tap", and no keys to press, on a touch screen ---
  const hint = $('hint');
  const mouseHint = [...hint.childNodes];
  const touch = window.matchMedia?.('(pointer: coarse), (hover: none)');
  function showHint() {
    if (touch?.matches) {
      hint.textContent = 'Drag obstacles, poses, waypoints, heading knobs and velocity arrows; drag empty space to pan, pinch to zoom; double-tap empty space to add an obstacle.';
    } else {
      hint.replaceChildren(...mouseHint);
    }
  }
  touch?.addEventListener?.('change', showHint);
  showHint();

  // --- Explain opened: its box and the canvas in view together ---
  // The button may be far down the panel (scrolled to): bring the canvas back into view, above
  // the box where that is a sheet at the bottom of the screen (a narrow screen, style.css); the
  // box beside it stays in view (sticky).
  $('explain-open').addEventListener('click', () => {
    if (!explain.active()) return;
    const stage = $('stage').getBoundingClientRect();
    const box = $('explain').getBoundingClientRect();
    const bottom = getComputedStyle($('explain')).position === 'fixed' ? box.top : window.innerHeight;
    if (stage.top >= 0 && stage.bottom <= bottom) return;
    // The page's top where the canvas fits below the header, else the canvas at the top.
    const top = stage.top + window.scrollY;
    window.scrollTo({ top: top + stage.height <= bottom ? 0 : Math.max(0, top - 8), behavior: 'instant' });
  });

  // --- the grid labels kept inside the canvas ---
  keepLabelsInside($('labels'));

  // --- the canvas's size ---
  observeSize(app, canvas);

  app.onChange(refresh);
  refresh(true);
  // For tests and the console: the plan in time shown (as `veer plan` prints it), what the
  // extras wasm planned (planned.js), Explain.
  window.veerTimeline = timeline;
  window.veerPlanned = planned;
  window.veerLinkOf = linkOf;
  window.veerExplain = explain;
  window.veerIds = ids;
  if (opening) files.say(opening);
}
