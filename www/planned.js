// What the extras wasm plans after a change, as `veer plan` plans it (planner.js: in a worker),
// handed to the app with the scenario revision it is for (`App.setPlanned`; a result for an
// older revision is dropped):
// - a scene planned whole (in time: moving obstacles, several UAVs; or a route through
//   waypoints): the app draws that plan (and the timeline plays one in time); planned at every
//   change, the last plan staying drawn ("replanning…" in the panel) until the new one lands;
// - a static scene with a detour: the app has drawn its first answer (the book's construction
//   and the tangent graph) at once; this plan's chosen path, where shorter, is drawn in its
//   place and the panel says why (`shorter`). Planned at once after a completed edit, and
//   during a drag once the pointer rests (`REST_MS`), so that dragging stays at frame rate.

import { message } from './dom.js';

/** @typedef {import('./boot.js').App} App */
/** @typedef {import('./json').Panel} Panel */

/** A plan the app took: its scenario revision, the plan JSON, the shorter paths per vehicle
 * (a static scene's), the sentence of a team arriving together, and its planning time (ms).
 * @typedef {{ revision: number, plan: import('./json').Plan, shorter: (import('./json').Shorter | null)[], arrival: string | null, ms: number }} Taken */

/** How long a drag must rest before a static scene's shortest path is planned (ms). */
const REST_MS = 150;

/** `planner`: where the extras run (planner.js); `onStatus(text)`: a message for the panel
 * ('' clears it); `onBusy()`: planning started or ended (the panel's "replanning…").
 * @param {App} app
 * @param {ReturnType<typeof import('./planner.js').createPlanner>} planner
 * @param {{ onStatus?: (text: string) => void, onBusy?: () => void }} [events] */
export function attachPlanned(app, planner, { onStatus, onBusy } = {}) {
  /** @type {Taken | null} the last plan the app took */
  let latest = null;
  /** @type {ReturnType<typeof setTimeout> | undefined} */
  let timer;
  let resting = false; // waiting for the pointer to rest

  /** Whether the panel state `p` shows a plan the extras wasm has not planned yet.
   * @param {Panel} p */
  function needs(p) {
    if (latest?.revision === p.revision) return false;
    if (p.whole) return p.whole.planned_revision !== p.revision;
    return p.vehicles.some((v) => v && v.chosen !== 'direct');
  }

  /** @param {import('./calls.js').Planned} planned @param {number} revision */
  function take(planned, revision) {
    const taken = { revision, plan: JSON.parse(planned.json), shorter: JSON.parse(planned.shorter), arrival: planned.arrival, ms: planned.ms };
    // Kept before the app is told: it redraws and refreshes the panel, which reads it.
    const before = latest;
    latest = taken;
    if (!app.setPlanned(planned.wire, revision)) latest = before;
  }

  /** @type {number | null} the revision of the plan last asked for */
  let asked = null;

  function plan() {
    resting = false;
    const revision = app.revision();
    // Taken, or on its way (a frame of the timeline playing refreshes the panel, same scene).
    if (latest?.revision === revision || (asked === revision && planner.busy())) return;
    asked = revision;
    planner.plan(app.scenarioJson()).then(
      (planned) => {
        // null: a newer request took its place; a result for another revision: dropped.
        if (planned && revision === app.revision()) {
          take(planned, revision);
          const why = planner.onMainThread();
          onStatus?.(why ? `Planning on the page's main thread: ${why}.` : '');
        }
        onBusy?.();
      },
      (e) => {
        onStatus?.(e.trap
          ? `The planner stopped on this scene (${message(e)}); the scene is kept and the planner restarted.`
          : `The scene could not be planned: ${message(e)}`);
        onBusy?.();
      },
    );
  }

  return {
    /** After every change (panel state `p`; `committed`: an edit completed, not a drag).
     * @param {Panel} p
     * @param {boolean} committed */
    update(p, committed) {
      clearTimeout(timer);
      resting = false;
      if (!needs(p)) {
        planner.cancel();
        return;
      }
      if (p.whole || committed) plan();
      else {
        resting = true;
        timer = setTimeout(() => {
          plan();
          onBusy?.();
        }, REST_MS);
      }
    },
    /** Whether no plan is due (for tests: the picture is final). */
    idle: () => !resting && !planner.busy(),
    /** Whether a newer plan than the one shown is on its way. */
    replanning: () => resting || planner.busy(),
    /** Why planning runs on the main thread, or null while the worker plans. */
    onMainThread: () => planner.onMainThread(),
    /** The last plan taken, if it is of revision `revision`.
     * @param {number | null | undefined} revision
     * @returns {Taken | null} */
    of(revision) {
      return latest?.revision === revision ? latest : null;
    },
  };
}
