// The extras wasm on the page's main thread: planning as `veer plan` plans and the example
// scenes, only where the planning worker (planner.js, plan-worker.js) cannot start. The app's
// first frame does not need it; its size does not count against the app's download budget
// (see ARCHITECTURE.md, "The download budget").

const FILES = { js: './pkg/extras/veer.js', wasm: './pkg/extras/veer_bg.wasm' };

let loading = null;
let loaded = null;

/** The extras module (fetched and started on the first call). */
export function extras() {
  if (!loading) {
    loading = import(FILES.js).then(async (m) => {
      await m.default({ module_or_path: new URL(FILES.wasm, import.meta.url) });
      loaded = m;
      return m;
    });
  }
  return loading;
}

/** The module if it has arrived, else null (for work that must not wait, e.g. during a drag). */
export function extrasNow() {
  return loaded;
}
