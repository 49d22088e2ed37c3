// What the extras wasm plans after a change, as `veer plan` plans it, handed to the app with
// the scenario revision it is for (`App.setPlanned`; a stale one is dropped):
// - a scene in time (moving obstacles, several UAVs): the app draws that plan and the timeline
//   plays it; planned at every change;
// - a static scene with a detour: the app has drawn its first answer (the book's construction
//   and the tangent graph) at once; this plan's chosen path, where shorter, is drawn in its
//   place and the panel says why (`shorter`). Planned at once after a completed edit, and
//   during a drag once the pointer rests (`REST_MS`), so that dragging stays at frame rate.

import { message } from './dom.js';
import { extras, extrasNow } from './extras.js';

/** How long a drag must rest before a static scene's shortest path is planned (ms). */
const REST_MS = 150;

export function attachPlanned(app, { onStatus } = {}) {
  let latest = null; // { revision, plan, shorter, ms } of the last plan the app took
  let timer = 0;
  let busy = false; // a plan is due: waiting for the pointer to rest or for the extras

  /** Whether the panel state `p` shows a plan the extras wasm has not planned yet. */
  function needs(p) {
    if (latest?.revision === p.revision) return false;
    if (p.timeline) return p.timeline.planned_revision !== p.revision;
    return p.vehicles.some((v) => v && v.chosen !== 'direct');
  }

  function planNow(m) {
    busy = false;
    const revision = app.revision();
    if (latest?.revision === revision) return;
    try {
      const t0 = performance.now();
      const planned = m.plan(app.scenarioJson());
      const ms = performance.now() - t0;
      const taken = { revision, plan: JSON.parse(planned.json), shorter: JSON.parse(planned.shorter), ms };
      // Kept before the app is told: it redraws and refreshes the panel, which reads it.
      const before = latest;
      latest = taken;
      if (!app.setPlanned(planned.wire, revision)) latest = before;
      onStatus?.('');
    } catch (e) {
      onStatus?.(`The scene could not be planned: ${message(e)}`);
    }
  }

  function plan() {
    const m = extrasNow();
    if (m) {
      planNow(m);
      return;
    }
    busy = true;
    onStatus?.('Planning…');
    extras().then(planNow, (e) => {
      busy = false;
      onStatus?.(`Planning is not available: ${message(e)}`);
    });
  }

  return {
    /** After every change (panel state `p`; `committed`: an edit completed, not a drag). */
    update(p, committed) {
      clearTimeout(timer);
      busy = false;
      if (!needs(p)) return;
      if (p.timeline || committed) plan();
      else {
        busy = true;
        timer = setTimeout(plan, REST_MS);
      }
    },
    /** Whether no plan is due (for tests: the picture is final). */
    idle: () => !busy,
    /** The last plan taken, if it is of revision `revision`. */
    of(revision) {
      return latest?.revision === revision ? latest : null;
    },
  };
}
