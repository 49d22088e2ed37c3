// The extras wasm, fetched and started: planning as `veer plan` plans and the example scenes.
// The planning worker (plan-worker.js) runs it, and the page itself only where that worker
// cannot start (planner.js). The app's first frame does not need it; its size does not count
// against the app's download budget (see ARCHITECTURE.md, "The download budget").

const FILES = { js: './pkg/extras/veer.js', wasm: './pkg/extras/veer_bg.wasm' };

/** @typedef {import('./calls.js').Extras} Extras */

/** @type {Promise<Extras> | null} */
let loading = null;

/** The extras module (fetched and started on the first call).
 * @returns {Promise<Extras>} */
export function extras() {
  if (!loading) {
    loading = import(FILES.js).then(async (/** @type {Extras} */ m) => {
      await m.default({ module_or_path: new URL(FILES.wasm, import.meta.url) });
      return m;
    });
  }
  return loading;
}
