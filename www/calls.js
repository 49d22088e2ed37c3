// The extras wasm's calls, as the planning worker (plan-worker.js) answers them and as the page
// answers them itself where the worker cannot start (planner.js): each gives its answer and
// what it transfers.

export const CALLS = {
  /** As `veer plan` plans: the app's numbers (a Float64Array), the plan JSON, the shorter
   * paths and the planning time (ms). */
  plan(m, scenario) {
    const t0 = performance.now();
    const planned = m.plan(scenario);
    const ms = performance.now() - t0;
    const value = { wire: planned.wire, json: planned.json, shorter: planned.shorter, ms };
    planned.free();
    return [value, [value.wire.buffer]];
  },
  explain: (m, scenario) => [m.explain(scenario), []],
  themeColors: (m) => [m.themeColors(), []],
  presets: (m) => [m.presets(), []],
  preset: (m, id, seed) => [m.preset(id, seed), []],
  busySky: (m, seed, count) => [m.busySky(seed, count), []],
  busyTraffic: (m, seed, movers, uavs) => [m.busyTraffic(seed, movers, uavs), []],
};
