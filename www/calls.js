// The extras wasm's calls, as the planning worker (plan-worker.js) answers them and as the page
// answers them itself where the worker cannot start (planner.js): each gives its answer and
// what it transfers.

/** @typedef {typeof import('./pkg/extras/veer.js')} Extras */

/** A plan as the worker answers it (`arrival`: the sentence of a team arriving together).
 * @typedef {{ wire: Float64Array, json: string, shorter: string, arrival: string | null, ms: number }} Planned */

export const CALLS = {
  /** As `veer plan` plans: the app's numbers (a Float64Array), the plan JSON, the shorter
   * paths and the planning time (ms).
   * @param {Extras} m
   * @param {string} scenario
   * @returns {[Planned, Transferable[]]} */
  plan(m, scenario) {
    const t0 = performance.now();
    const planned = m.plan(scenario);
    const ms = performance.now() - t0;
    const value = { wire: planned.wire, json: planned.json, shorter: planned.shorter, arrival: planned.arrival ?? null, ms };
    planned.free();
    return [value, [value.wire.buffer]];
  },
  /** @param {Extras} m @param {string} scenario @returns {[string, Transferable[]]} */
  explain: (m, scenario) => [m.explain(scenario), []],
  /** @param {Extras} m @returns {[string, Transferable[]]} */
  themeColors: (m) => [m.themeColors(), []],
  /** @param {Extras} m @returns {[string, Transferable[]]} */
  presets: (m) => [m.presets(), []],
  /** @param {Extras} m @param {string} id @param {number} seed @returns {[string, Transferable[]]} */
  preset: (m, id, seed) => [m.preset(id, seed), []],
  /** @param {Extras} m @param {number} seed @param {number} count @returns {[string, Transferable[]]} */
  busySky: (m, seed, count) => [m.busySky(seed, count), []],
  /** @param {Extras} m @param {number} seed @param {number} movers @param {number} uavs @returns {[string, Transferable[]]} */
  busyTraffic: (m, seed, movers, uavs) => [m.busyTraffic(seed, movers, uavs), []],
  /** @param {Extras} m @param {number} seed @param {number} waypoints @returns {[string, Transferable[]]} */
  busyRoute: (m, seed, waypoints) => [m.busyRoute(seed, waypoints), []],
};

/** The name of one of the calls.
 * @typedef {keyof typeof CALLS} Call */

/** Answers call `call` with `args` on the extras module `m`: its answer and what it transfers.
 * Throws for a name that is none of them (a message from elsewhere).
 * @param {Extras} m
 * @param {string} call
 * @param {unknown[]} args
 * @returns {[unknown, Transferable[]]} */
export function answer(m, call, args) {
  if (!Object.hasOwn(CALLS, call)) throw new Error(`no call ${JSON.stringify(call)}`);
  const f = /** @type {(m: Extras, ...args: unknown[]) => [unknown, Transferable[]]} */ (CALLS[/** @type {Call} */ (call)]);
  return f(m, ...args);
}
