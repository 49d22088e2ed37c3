// The planning worker: the extras wasm (planning as `veer plan` plans, and the example scenes)
// off the page's main thread, so that the pointer, the timeline and the frames never wait for
// it (planner.js sends the calls).
//
// In:  { id, call, args }   `call` one of calls.js's names; a scenario as App.scenarioJson() writes
//                           it (validated there).
// Out: { ready: true }      once the wasm has started;
//      { fatal }            if it cannot start (the page then runs the extras itself);
//      { id, value }        the answer: for `plan`, { wire, json, shorter, ms } (the app's numbers
//                           as a transferred Float64Array, the plan JSON, the shorter paths and
//                           the planning time in this worker, ms); else the extras' string;
//      { id, error, trap }  no answer: the extras' message; `trap` for a trap in the wasm (the
//                           page then starts a fresh worker).

import { answer } from './calls.js';
import { extras } from './extras.js';

/** This worker's own scope. */
const scope = /** @type {DedicatedWorkerGlobalScope} */ (/** @type {unknown} */ (self));

const started = extras();

started.then(
  () => scope.postMessage({ ready: true }),
  (e) => scope.postMessage({ fatal: e instanceof Error ? e.message : String(e) }),
);

scope.onmessage = async (/** @type {MessageEvent<{ id: number, call: string, args: unknown[] }>} */ { data: { id, call, args } }) => {
  let m;
  try {
    m = await started;
  } catch {
    return; // already said ({ fatal })
  }
  try {
    const [value, transfer] = answer(m, call, args);
    scope.postMessage({ id, value }, transfer);
  } catch (e) {
    scope.postMessage({ id, error: e instanceof Error ? e.message : String(e), trap: e instanceof WebAssembly.RuntimeError });
  }
};
