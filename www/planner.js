// Where the extras wasm runs (planning as `veer plan` plans, the example scenes): in a module
// worker (plan-worker.js), so that the page's main thread — the pointer, the timeline, the
// frames — never waits for it, and the page fetches it once. On the main thread only where the
// worker cannot start (blocked, or no module workers); `onMainThread()` says why.
//
// Plans: latest wins. One plan runs at a time, and a newer request replaces one that waits
// (whose promise then resolves to null). Other calls are answered in the order sent. A trap in
// the worker's wasm fails the call it was answering (the error has `trap` set); a fresh worker
// then takes the calls still unanswered and those that follow.

import { answer } from './calls.js';
import { message } from './dom.js';
import { extras } from './extras.js';

/** @typedef {import('./calls.js').Call} Call */
/** @typedef {import('./calls.js').Planned} Planned */

/** An error of a call; `trap`: a trap in the wasm (the worker was restarted).
 * @typedef {Error & { trap?: boolean }} CallError */

/** A call sent and not yet answered.
 * @typedef {{ call: Call, args: unknown[], resolve: (value: any) => void, reject: (e: CallError) => void }} Sent */

/** What the worker says (plan-worker.js).
 * @typedef {{ ready?: true, fatal?: string, id?: number, value?: unknown, error?: string, trap?: boolean }} Reply */

const WORKER = './plan-worker.js';

/** Where the extras run, and the calls to them. */
export function createPlanner() {
  /** @type {Worker | null} */
  let worker = null;
  let ready = false;
  /** @type {string | null} why the extras run on the main thread, once they do */
  let onMain = null;
  let nextId = 1;
  /** @type {Map<number, Sent>} sent and not yet answered */
  const sent = new Map();
  /** @type {number | null} the id of the plan sent, if its answer is due */
  let planSent = null;
  /** @type {{ args: unknown[], resolve: (p: Planned | null) => void, reject: (e: CallError) => void } | null} the newest plan, not sent yet */
  let planWaiting = null;

  function startWorker() {
    ready = false;
    try {
      worker = new Worker(new URL(WORKER, import.meta.url), { type: 'module' });
    } catch (e) {
      toMain(`the planning worker could not start (${message(e)})`);
      return;
    }
    worker.onmessage = ({ data }) => received(data);
    // Before it is ready, an error is a worker that cannot load; after, one that crashed.
    worker.onerror = (event) => {
      event.preventDefault();
      const why = event.message || 'it failed to load';
      if (!ready) {
        toMain(`the planning worker could not start (${why})`);
        return;
      }
      // It crashed: the plan it was answering fails (sent again, it might crash it again).
      const c = planSent === null ? undefined : sent.get(planSent);
      restart(c);
      c?.reject(Object.assign(new Error(`the planning worker stopped (${why})`), { trap: true }));
    };
  }

  /** @param {Call} call @param {unknown[]} args @param {Sent['resolve']} resolve @param {Sent['reject']} reject */
  function send(call, args, resolve, reject) {
    const id = nextId++;
    sent.set(id, { call, args, resolve, reject });
    if (call === 'plan') planSent = id;
    if (onMain !== null) {
      // On the main thread, asynchronously as from the worker.
      extras()
        .then((m) => answer(m, call, args)[0])
        .then((value) => received({ id, value }), (e) => received({ id, error: message(e), trap: e instanceof WebAssembly.RuntimeError }));
    } else {
      worker?.postMessage({ id, call, args });
    }
  }

  /** The calls sent and not answered, in order, forgotten (to be sent again). */
  function unanswered() {
    const calls = [...sent.values()];
    sent.clear();
    planSent = null;
    return calls;
  }

  /** The extras move to the main thread for good; what was sent is sent there.
   * @param {string} why */
  function toMain(why) {
    worker?.terminate();
    worker = null;
    onMain = why;
    for (const c of unanswered()) send(c.call, c.args, c.resolve, c.reject);
    pump();
  }

  /** The worker failed: a fresh worker takes the calls not answered but `failed` (the caller
   * fails that one).
   * @param {Sent | undefined} failed */
  function restart(failed) {
    worker?.terminate();
    const calls = unanswered();
    startWorker();
    for (const c of calls) if (c !== failed) send(c.call, c.args, c.resolve, c.reject);
    pump();
  }

  /** @param {Reply} data */
  function received(data) {
    if (data.ready) {
      ready = true;
      return;
    }
    if (data.fatal !== undefined) {
      toMain(`the planning worker could not start (${data.fatal})`);
      return;
    }
    if (data.id === undefined) return;
    const c = sent.get(data.id);
    if (!c) return;
    if (data.error !== undefined) {
      /** @type {CallError} */
      const error = new Error(data.error);
      error.trap = Boolean(data.trap);
      if (error.trap && onMain === null) restart(c);
      else forget(data.id);
      c.reject(error);
    } else {
      forget(data.id);
      c.resolve(data.value);
    }
    pump();
  }

  /** @param {number} id */
  function forget(id) {
    sent.delete(id);
    if (planSent === id) planSent = null;
  }

  /** Sends the waiting plan, if no plan is due. */
  function pump() {
    if (planSent !== null || !planWaiting) return;
    const w = planWaiting;
    planWaiting = null;
    send('plan', w.args, w.resolve, w.reject);
  }

  startWorker();

  return {
    /** Plans `scenario` (JSON) as `veer plan` does: a promise of `{ wire, json, shorter, ms }`
     * (`ms`: the planning time itself), or of null if a newer plan took its place first.
     * @param {string} scenario
     * @returns {Promise<Planned | null>} */
    plan(scenario) {
      return new Promise((resolve, reject) => {
        planWaiting?.resolve(null);
        planWaiting = { args: [scenario], resolve, reject };
        pump();
      });
    },
    /** Another of the extras' calls (`presets`, `preset`, `busySky`, `busyTraffic`, `busyRoute`): a promise
     * of its answer (each of them a string).
     * @param {Exclude<Call, 'plan'>} name
     * @param {...(string | number)} args
     * @returns {Promise<string>} */
    call(name, ...args) {
      return new Promise((resolve, reject) => send(name, args, resolve, reject));
    },
    /** Drops the plan that waits, if any (the scene no longer needs it). */
    cancel() {
      planWaiting?.resolve(null);
      planWaiting = null;
    },
    /** Whether a plan runs or waits. */
    busy: () => planSent !== null || planWaiting !== null,
    /** Why the extras run on the main thread, or null while the worker runs them. */
    onMainThread: () => onMain,
  };
}
