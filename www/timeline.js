// The timeline of a scene in time (moving obstacles or several UAVs), planned by the extras
// wasm whenever the scene changes (planned.js): the play / pause / scrub / speed controls, and
// the panel's "In time" section (the separation now, the closest approaches of `veer plan`).
//
// The app draws; this file only keeps the time. Playing respects prefers-reduced-motion: the
// time then moves in steps of a second, once a second, instead of smoothly.

import { $, fmt, maybe, setRows } from './dom.js';

/** @typedef {import('./json').Panel} Panel */
/** @typedef {import('./json').Plan} Plan */
/** @typedef {import('./json').Scenario} Scenario */

/** `planned`: what the extras wasm planned (planned.js), whose plan JSON the panel lists;
 * `controls`: whether the bar is shown (the embed's `timeline=0` hides it). The panel's "In
 * time" section is the app's only: a page without one (the embed) has the bar alone.
 * @param {import('./boot.js').App} app
 * @param {ReturnType<typeof import('./planned.js').attachPlanned>} planned
 * @param {{ controls?: boolean }} [options] */
export function attachTimeline(app, planned, { controls = true } = {}) {
  const bar = $('timeline');
  const section = maybe('in-time');
  const play = $('play');
  const slider = $('time', HTMLInputElement);
  const clock = $('clock');
  const speed = $('play-speed', HTMLSelectElement);
  const reduced = window.matchMedia?.('(prefers-reduced-motion: reduce)');

  /** @type {Plan | null} the plan JSON (as `veer plan` prints it) of the revision shown */
  let plan = null;
  /** @type {{ revision: number, plan: Plan | null, scenario: Scenario } | null} what the panel's list is of */
  let shown = null;
  let playing = false;
  /** @type {number | null} the previous animation frame's time stamp (ms) */
  let last = null;
  let stepDue = 0; // reduced motion: when the next step is due (ms)
  let duration = 0;
  let time = 0;

  /** @param {number} t */
  function setTime(t) {
    time = Math.min(Math.max(t, 0), duration);
    app.setTime(time);
  }

  /** @param {boolean} on */
  function setPlaying(on) {
    playing = on && duration > 0;
    play.textContent = playing ? 'Pause' : 'Play';
    play.setAttribute('aria-pressed', String(playing));
    last = null;
    if (playing) {
      if (time >= duration) setTime(0);
      requestAnimationFrame(tick);
    }
  }

  /** @param {number} now */
  function tick(now) {
    if (!playing) return;
    const rate = Number(speed.value) || 1;
    if (reduced?.matches) {
      // Steps of a second (× the speed), once a second.
      if (now >= stepDue) {
        if (last !== null) setTime(time + rate);
        stepDue = now + 1000;
      }
      last = now;
    } else {
      if (last !== null) setTime(time + ((now - last) / 1000) * rate);
      last = now;
    }
    if (time >= duration) {
      setPlaying(false);
      return;
    }
    requestAnimationFrame(tick);
  }

  play.addEventListener('click', () => setPlaying(!playing));
  slider.addEventListener('input', () => {
    setPlaying(false);
    setTime(Number(slider.value));
  });

  /** Distances now: each UAV to its nearest moving obstacle and its nearest other UAV.
   * @param {NonNullable<Panel['timeline']>} tl
   * @param {Scenario} scenario */
  function separationRows(tl, scenario) {
    const t = tl.time;
    const uavs = tl.uavs;
    /** @type {HTMLTableRowElement[]} */
    const rows = [];
    scenario.vehicles.forEach((v, i) => {
      const at = uavs[i];
      if (!at) return;
      /** @type {{ with: string, distance: number, keep: number }[]} */
      const candidates = [];
      for (const o of scenario.obstacles) {
        if (!o.velocity || (!o.velocity.x && !o.velocity.y)) continue;
        const c = [o.x + o.velocity.x * t, o.y + o.velocity.y * t];
        candidates.push({ with: o.id, distance: Math.hypot(at[0] - c[0], at[1] - c[1]), keep: o.radius + o.margin });
      }
      const separation = plan?.min_separation ?? 0;
      /** @type {typeof candidates} */
      const others = [];
      scenario.vehicles.forEach((w, j) => {
        const b = uavs[j];
        if (j === i || !b) return;
        others.push({ with: w.id, distance: Math.hypot(at[0] - b[0], at[1] - b[1]), keep: separation });
      });
      for (const list of [candidates, others]) {
        if (!list.length) continue;
        const near = list.reduce((a, b) => (b.distance < a.distance ? b : a));
        const tr = document.createElement('tr');
        const cells = [v.id, near.with, `${fmt(near.distance, 2)} m`, `${fmt(near.distance - near.keep, 2)} m`];
        for (const text of cells) {
          const td = document.createElement('td');
          td.textContent = text;
          tr.append(td);
        }
        tr.dataset.with = near.with;
        tr.dataset.distance = String(near.distance);
        if (near.distance < near.keep) tr.cells[3].className = 'conflict';
        rows.push(tr);
      }
    });
    return rows;
  }

  /** The plan's closest approaches to `moving` obstacles (ids) and to UAVs, as list items.
   * @param {Set<string>} moving */
  function approachItems(moving) {
    /** @type {HTMLLIElement[]} */
    const items = [];
    const order = new Map((plan?.vehicles ?? []).map((v, i) => [v.id, i]));
    for (const v of plan?.vehicles ?? []) {
      if (v.error) {
        const li = document.createElement('li');
        li.textContent = `${v.id}: ${v.error}`;
        items.push(li);
        continue;
      }
      for (const a of v.closest_approaches ?? []) {
        // The moving ones and the UAVs: static obstacles are passed where the path touches.
        const shownHere = a.kind === 'vehicle' || moving.has(a.with);
        // A pair of UAVs once, under the first of them.
        const listed = a.kind === 'vehicle' && (order.get(a.with) ?? 0) < (order.get(v.id) ?? 0);
        if (!shownHere || listed) continue;
        const li = document.createElement('li');
        const go = document.createElement('button');
        go.type = 'button';
        go.textContent = `t = ${fmt(a.time)} s`;
        go.title = 'Show this moment';
        go.dataset.time = String(a.time);
        go.addEventListener('click', () => {
          setPlaying(false);
          setTime(a.time);
        });
        const clear = a.clearance < 0 ? `inside by ${fmt(-a.clearance, 2)} m` : `${fmt(a.clearance, 2)} m clear`;
        li.append(go, ` ${v.id} – ${a.with}: ${fmt(a.distance, 2)} m (${clear})`);
        li.dataset.distance = String(a.distance);
        items.push(li);
      }
      for (const r of v.residual_conflicts ?? []) {
        const li = document.createElement('li');
        li.className = 'conflict';
        li.textContent = `${v.id} and ${r.with} come ${fmt(r.distance, 2)} m apart at t = ${fmt(r.time)} s: closer than the separation, no path found that keeps it`;
        items.push(li);
      }
    }
    return items;
  }

  /** Follows the panel (after every change).
   * @param {Panel} panel */
  function update(panel) {
    const tl = panel.timeline;
    bar.hidden = !tl || !controls;
    if (section) section.hidden = !tl;
    if (!tl) {
      setPlaying(false);
      plan = null;
      return;
    }
    plan = planned.of(tl.planned_revision)?.plan ?? plan;
    duration = tl.duration ?? 0;
    time = tl.time;
    slider.max = String(duration || 1);
    if (document.activeElement !== slider) slider.value = String(time);
    clock.textContent = `t = ${fmt(time)} s of ${fmt(duration)} s`;
    if (!section) return;
    // The scene and the approach list change with the scene or its plan, not with the time:
    // while playing, only the distances now are redone.
    if (shown?.revision !== panel.revision || shown.plan !== plan) {
      /** @type {Scenario} */
      const scenario = JSON.parse(app.scenarioJson());
      const moving = new Set(scenario.obstacles.filter((o) => o.velocity && (o.velocity.x || o.velocity.y)).map((o) => o.id));
      shown = { revision: panel.revision, plan, scenario };
      $('approaches').replaceChildren(...approachItems(moving));
    }
    setRows($('separation', HTMLTableElement).tBodies[0], separationRows(tl, shown.scenario));
  }

  return {
    update,
    /** Space: play or pause, when there is a timeline. */
    toggle() {
      if (bar.hidden) return false;
      setPlaying(!playing);
      return true;
    },
    /** Plays from the time shown (the embed's `autoplay=1`); false without a timeline. */
    play() {
      if (!playing) setPlaying(true);
      return playing;
    },
    /** Shows time `t` (s), paused (Explain's steps about time).
     * @param {number} t */
    seek(t) {
      setPlaying(false);
      setTime(t);
    },
    /** For tests: the plan JSON shown. */
    plan: () => plan,
  };
}
