// The panel's controls: the number fields and live sliders (each edit through `App.set`, which
// validates it), the layers' checkboxes, undo/redo, add and delete, fit, the example scenes;
// and, after every change, the values they show.

import { $, fmt, message } from './dom.js';
import { toggleWaypointHeading } from './view.js';

/** @typedef {import('./json').Panel} Panel */
/** @typedef {import('./pkg/webgpu/veer.js').Param} Param */

/** Each number field and the parameter it sets.
 * @type {[string, Param][]} */
const FIELDS = [
  ['turn-radius', 'turn_radius'],
  ['speed', 'speed'],
  ['all-margins', 'all_margins'],
  ['radius', 'radius'],
  ['margin', 'margin'],
  ['velocity-x', 'velocity_x'],
  ['velocity-y', 'velocity_y'],
];

/** The fields with a live slider beside them (`<id>-slide`).
 * @type {[string, Param][]} */
const SLIDERS = [
  ['turn-radius', 'turn_radius'],
  ['all-margins', 'all_margins'],
  ['margin', 'margin'],
];

/** The layers the panel's checkboxes (`show-<layer>`) show or hide.
 * @type {import('./pkg/webgpu/veer.js').Layer[]} */
const CHECKED = ['direct', 'left', 'right', 'construction'];

/** Shows `value` in `input`, unless the user is typing in it.
 * @param {HTMLInputElement} input
 * @param {string | number | null | undefined} value */
function setInput(input, value) {
  if (document.activeElement !== input) input.value = String(value ?? '');
}

/** A slider at `value`, its range widened to hold it (unless it is being slid).
 * @param {HTMLInputElement} range
 * @param {number | null | undefined} value */
function setSlide(range, value) {
  if (range.dataset.sliding || value === null || value === undefined || !Number.isFinite(value)) return;
  if (value > Number(range.max)) range.max = String(Math.ceil(value * 2));
  range.value = String(value);
}

/** The panel's controls; `attempt(f)` runs an edit and shows its refusal; `showError(text)`
 * says what a slide's step refused ('' clears it); `preset(id, seed)`: the example scene's
 * scenario JSON (the extras').
 * @param {import('./boot.js').App} app
 * @param {{ attempt: import('./view.js').Attempt, showError: (text: string) => void,
 *   preset: (id: string, seed: number) => Promise<string> }} options */
export function attachControls(app, { attempt, showError, preset }) {
  /** @param {string} id */
  const input = (id) => $(id, HTMLInputElement);
  for (const [id, param] of FIELDS) {
    const field = input(id);
    field.addEventListener('change', () => {
      const text = field.value.trim();
      const value = text === '' ? NaN : Number(text);
      attempt(() => app.set(param, value));
    });
  }
  // Live sliders (issue 14): the scene replans at every step of the drag; the whole slide is
  // one undo step (its steps undone at its end, then its last value set once).
  for (const [id, param] of SLIDERS) {
    const range = input(`${id}-slide`);
    let steps = 0; // edits made since the slide began
    range.addEventListener('input', () => {
      range.dataset.sliding = 'true';
      try {
        if (app.set(param, Number(range.value))) steps += 1;
        showError('');
      } catch (e) {
        showError(message(e));
      }
    });
    range.addEventListener('change', () => {
      delete range.dataset.sliding;
      if (steps > 1) {
        for (let i = 0; i < steps; i += 1) app.undo();
        attempt(() => app.set(param, Number(range.value)));
      }
      steps = 0;
    });
  }
  for (const layer of CHECKED) {
    const box = input(`show-${layer}`);
    box.addEventListener('change', () => app.setLayer(layer, box.checked));
  }
  // Arrive together (issue 17), at the time typed or as early as all can.
  const together = input('arrive-together');
  const arrival = input('arrival-time');
  const typedTime = () => (arrival.value.trim() === '' ? undefined : Number(arrival.value));
  together.addEventListener('change', () => attempt(() => app.setArrival(together.checked, typedTime())));
  arrival.addEventListener('change', () => attempt(() => app.setArrival(true, typedTime())));
  $('undo').addEventListener('click', () => attempt(() => app.undo()));
  $('redo').addEventListener('click', () => attempt(() => app.redo()));
  $('add').addEventListener('click', () => attempt(() => app.addObstacle()));
  $('delete').addEventListener('click', () => attempt(() => app.deleteSelected()));
  $('add-waypoint').addEventListener('click', () => attempt(() => app.addWaypoint()));
  $('waypoint-heading').addEventListener('click', () => attempt(() => toggleWaypointHeading(app)));
  $('fit').addEventListener('click', () => app.fit());
  const presetSelect = $('preset', HTMLSelectElement);
  $('load-preset').addEventListener('click', async () => {
    const seed = Math.max(0, Math.floor(Number(input('seed').value) || 0));
    try {
      const json = await preset(presetSelect.value, seed);
      attempt(() => app.loadScenario(json));
    } catch (e) {
      showError(`The example scene could not be fetched: ${message(e)}`);
    }
  });

  /** "Safety margin, all obstacles": the obstacles' margin where they all have the same one,
   * else empty with "mixed" as placeholder (setting it still sets all); with no obstacle, the
   * margin new ones get. Read from the scenario after a completed edit only (`committed`):
   * parsing it takes about 0.6 ms at 200 obstacles, too much for every frame of a drag, which
   * moves an obstacle (a drag of a safety circle's edge shows its margin at its end). */
  /** @type {{ count: number, value: number | null } | null} the obstacles' margin (null: mixed) when there were `count` */
  let margins = null;
  /** @param {Panel} p @param {boolean} committed */
  function showMargins(p, committed) {
    if (p.obstacles === 0) {
      margins = { count: 0, value: p.default_margin };
    } else if (committed || margins?.count !== p.obstacles) {
      /** @type {import('./json').Scenario} */
      const scenario = JSON.parse(app.scenarioJson());
      const values = new Set(scenario.obstacles.map((o) => o.margin));
      margins = { count: p.obstacles, value: values.size > 1 ? null : [...values][0] };
    }
    const margin = margins?.value ?? null;
    const field = input('all-margins');
    field.placeholder = margin === null ? 'mixed' : '';
    setInput(field, margin);
    if (margin !== null) setSlide(input('all-margins-slide'), margin);
  }

  /** The selection's legend: an obstacle's id, a pose's or waypoint's place and heading.
   * @param {NonNullable<Panel['selected']>} sel */
  function selectionName(sel) {
    if (sel.kind === 'obstacle') return `Obstacle ${sel.id}`;
    const at = `(${fmt(sel.x)}, ${fmt(sel.y)})`;
    if (sel.kind !== 'waypoint') return `${sel.id} ${sel.kind} ${at} heading ${fmt(sel.heading)}°`;
    const heading = sel.heading === undefined ? 'free (not planned yet)'
      : sel.heading_free ? `${fmt(sel.heading)}°, chosen by veer` : `${fmt(sel.heading)}°, fixed`;
    return `${sel.id} waypoint ${(sel.waypoint ?? 0) + 1} ${at} heading ${heading}`;
  }

  /** The values the controls show for panel state `p` (after every change; `committed`: an
   * edit completed, not a drag).
   * @param {Panel} p
   * @param {boolean} committed */
  function update(p, committed) {
    $('undo', HTMLButtonElement).disabled = !p.can_undo;
    $('redo', HTMLButtonElement).disabled = !p.can_redo;
    if (p.vehicle) {
      setInput(input('turn-radius'), p.vehicle.turn_radius);
      setSlide(input('turn-radius-slide'), p.vehicle.turn_radius);
      setInput(input('speed'), p.vehicle.speed);
    }
    showMargins(p, committed);
    const sel = p.selected;
    const obstacle = sel?.kind === 'obstacle' ? sel : null;
    const waypoint = sel?.kind === 'waypoint' ? sel : null;
    $('selection', HTMLFieldSetElement).disabled = !obstacle;
    $('delete', HTMLButtonElement).disabled = !obstacle && !waypoint;
    const fix = $('waypoint-heading', HTMLButtonElement);
    fix.disabled = !waypoint || waypoint.heading === undefined;
    fix.textContent = waypoint && !waypoint.heading_free ? 'Free heading' : 'Fix heading';
    $('selection-legend').textContent = sel ? selectionName(sel) : 'Nothing selected';
    setInput(input('radius'), obstacle?.radius);
    setInput(input('margin'), obstacle?.margin);
    if (obstacle) setSlide(input('margin-slide'), obstacle.margin);
    setInput(input('velocity-x'), obstacle?.velocity?.[0]);
    setInput(input('velocity-y'), obstacle?.velocity?.[1]);
    for (const layer of CHECKED) input(`show-${layer}`).checked = p.layers[layer];
    const together = input('arrive-together');
    together.checked = p.arrive_together;
    const arrival = input('arrival-time');
    arrival.disabled = !p.arrive_together;
    setInput(arrival, p.arrival_time);
  }

  return { update };
}
