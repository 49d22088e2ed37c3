// Explain: the construction of the first UAV's path, one step at a time: the direct Dubins path,
// where it meets the first obstacle, the left candidate built segment by segment, the right
// one, the choice, and (once the extras wasm has planned it) the shorter path still that is
// flown. Each step sets what the canvas shows (layers, how many segments of each candidate, the
// obstacle ringed) and says in words what it is, with the formula involved. Leaving Explain
// puts the layers back as they were.

import { $, fmt } from './dom.js';

const TURN = { 1: 'left (counter-clockwise)', '-1': 'right (clockwise)' };

/** "R S L" → "a right turn, a straight and a left turn". */
function inWords(word) {
  const name = { L: 'a left turn', R: 'a right turn', S: 'a straight' };
  const parts = word.replace(/[[\]]/g, '').split(' ').map((t) => name[t] ?? t);
  return parts.length > 1 ? `${parts.slice(0, -1).join(', ')} and ${parts.at(-1)}` : parts[0];
}

/** The caption of segment `k` of a candidate's profile (`[σ, length, radius]` each). */
function segmentCaption(segs, tokens, k, rho, obstacle) {
  const [sigma, length, radius] = segs[k];
  const last = k === segs.length - 1;
  if (sigma === 0) {
    const [a, b] = [segs[k - 1], segs[k + 1]];
    if (!a || !b || a[0] === 0 || b[0] === 0) {
      return { caption: `A straight segment, ${fmt(length)} m.`, formula: '' };
    }
    const same = a[0] === b[0];
    const d = Math.hypot(length, same ? a[2] - b[2] : a[2] + b[2]);
    return {
      caption: `A tangent: the straight line touching the circle before (r₁ = ${fmt(a[2])} m) and the circle after (r₂ = ${fmt(b[2])} m), ${fmt(length)} m long. They turn ${same ? 'the same way, so it is an outer' : 'opposite ways, so it is an inner'} tangent; their centres are d = ${fmt(d)} m apart.`,
      formula: same ? 'L = √(d² − (r₁ − r₂)²)' : 'L = √(d² − (r₁ + r₂)²)',
    };
  }
  const turn = TURN[String(sigma)];
  if (/^\[.\]$/.test(tokens[k] ?? '')) {
    return {
      caption: `Round ${obstacle}: an arc of its avoidance circle (radius ${fmt(radius)} m: at least the safety radius, and no tighter than the UAV turns), turning ${turn} for ${fmt(length)} m.`,
      formula: 'R ≥ max(r + margin, ρ), arc length = R·α',
    };
  }
  if (k === 0) {
    return { caption: `The start arc: turning ${turn} on the start's turn circle (ρ = ${fmt(rho)} m) for ${fmt(length)} m.`, formula: 'arc length = ρ·α' };
  }
  if (last) {
    return { caption: `The final arc: turning ${turn} on the goal's turn circle (ρ = ${fmt(rho)} m) for ${fmt(length)} m, to arrive at the goal's heading.`, formula: 'arc length = ρ·α' };
  }
  return { caption: `An arc turning ${turn} on a circle of radius ${fmt(radius)} m for ${fmt(length)} m.`, formula: 'arc length = r·α' };
}

/** The step after the choice, where the shortest path `s` (planned.js's `shorter` entry) is
 * shorter than the book's construction: what it does instead. */
function shorterStep(s, rho) {
  const touching = s.touches.length
    ? ` Where a safety circle is tighter than the UAV can turn (r < ρ), the book flies a circle of radius ρ round the obstacle's centre; the path may instead turn on any circle of radius ρ that touches the safety circle, its centre ρ − r from the obstacle's (ρ = ${fmt(rho)} m). Of that family, one per contact angle, the shortest path's turn touches ${s.touches.join(', ')}.`
    : '';
  const free = s.free_turns ? ` It also turns ${s.free_turns === 1 ? 'once' : `${s.free_turns} times`} where no obstacle and no pose sets the turn (a free turn).` : '';
  return {
    title: 'Shorter still',
    caption: `${s.sentence}${touching}${free} Drawn wide is this path, the one flown; the book's left and right paths stay drawn thin.`,
    formula: s.touches.length ? '|c_turn − c_obstacle| = ρ − r' : 'L = Σ ρ·αᵢ + Σ dⱼ, shortest over the contacts',
    layers: { direct: true, left: true, right: true, construction: true, chosen: true },
    reveal: [-1, -1],
    emphasis: -1,
  };
}

/** The steps for the panel state `p`; `shorter`: planned.js's entries for its vehicles, if any. */
export function explainSteps(p, shorter = null) {
  const v = p.vehicles.find(Boolean);
  const base = { direct: true, left: false, right: false, construction: true, chosen: false };
  if (!v) return [{ title: 'Nothing to explain', caption: 'There is no UAV to plan.', formula: '', layers: base, reveal: [0, 0], emphasis: -1 }];
  const direct = v.paths.find((x) => x.name === 'direct');
  const rho = p.vehicle?.turn_radius ?? 0;
  const steps = [];
  if (direct) {
    steps.push({
      title: 'The direct Dubins path',
      caption: `The shortest path for a UAV that turns no tighter than ρ = ${fmt(rho)} m is a Dubins path: an arc on one of the start's two turn circles, a tangent (or a third arc), and an arc on one of the goal's. Here it is ${inWords(direct.word)} (${direct.word}), ${fmt(direct.length)} m. The turn circles are drawn thin; the ones it flies, thicker.`,
      formula: 'L = ρ·α₁ + d + ρ·α₂',
      layers: base,
      reveal: [0, 0],
      emphasis: -1,
    });
  }
  const s = shorter?.[p.vehicles.indexOf(v)];
  if (!v.conflict || !v.profiles) {
    steps.push({ title: v.chosen ? 'No detour needed' : 'No path', caption: v.reason, formula: '', layers: { ...base, chosen: true }, reveal: [-1, -1], emphasis: -1 });
    if (s) steps.push(shorterStep(s, rho));
    return steps;
  }
  const obstacle = v.conflict.id;
  steps.push({
    title: `Where it meets ${obstacle}`,
    caption: `The direct path enters ${obstacle}'s safety circle (its radius plus the safety margin), dashed where it is inside. The UAV must go round ${obstacle}: on its left, or on its right.`,
    formula: 'unsafe where |p(s) − c| < r + margin',
    layers: base,
    reveal: [0, 0],
    emphasis: v.conflict.index,
  });
  for (const side of ['left', 'right']) {
    const path = v.paths.find((x) => x.name === side);
    const profile = v.profiles[side];
    const layers = { ...base, left: true, right: side === 'right' };
    const revealOf = (k) => (side === 'left' ? [k, 0] : [-1, k]);
    if (!path || !profile) {
      steps.push({ title: `No ${side} path`, caption: `No safe path passes ${obstacle} on its ${side}.`, formula: '', layers, reveal: revealOf(-1), emphasis: v.conflict.index });
      continue;
    }
    const tokens = path.word.split(' ');
    const segs = profile[1];
    segs.forEach((_, k) => {
      const { caption, formula } = segmentCaption(segs, tokens, k, rho, obstacle);
      steps.push({
        title: `The ${side} path, segment ${k + 1} of ${segs.length}`,
        caption: `${k === 0 ? `Passing ${obstacle} on its ${side} (${path.word}, ${fmt(path.length)} m in all). ` : ''}${caption}`,
        formula,
        layers,
        reveal: revealOf(k + 1),
        emphasis: v.conflict.index,
      });
    });
  }
  steps.push({
    title: 'The choice',
    caption: s ? `${v.reason} A shorter path still is flown, drawn wide: the next step.` : v.reason,
    formula: 'the shorter safe candidate is flown',
    layers: { direct: true, left: true, right: true, construction: true, chosen: true },
    reveal: [-1, -1],
    emphasis: -1,
  });
  if (s) steps.push(shorterStep(s, rho));
  return steps;
}

/** `shorter(p)`: the shortest paths planned for panel state `p` (planned.js), or null. */
export function attachExplain(app, { onClose, shorter = () => null } = {}) {
  const box = $('explain');
  const open = $('explain-open');
  let steps = [];
  let index = 0;
  let saved = null; // the layers before Explain
  let revision = null; // the scenario revision the steps are of, and whether with `shorter`

  function show() {
    const s = steps[index];
    for (const [layer, on] of Object.entries(s.layers)) app.setLayer(layer, on);
    app.setReveal(s.reveal[0], s.reveal[1]);
    app.setEmphasis(s.emphasis);
    $('explain-step').textContent = `Step ${index + 1} of ${steps.length}`;
    $('explain-title').textContent = s.title;
    $('explain-caption').textContent = s.caption;
    $('explain-formula').textContent = s.formula;
    $('explain-back').disabled = index === 0;
    $('explain-next').disabled = index === steps.length - 1;
  }

  /** Opens Explain at step `at` (from 0; past the last: the last). */
  function start(at = 0) {
    const p = JSON.parse(app.panel());
    saved = p.layers;
    revision = `${p.revision}:${Boolean(shorter(p))}`;
    steps = explainSteps(p, shorter(p));
    index = Math.min(Math.max(at, 0), steps.length - 1);
    box.hidden = false;
    open.setAttribute('aria-pressed', 'true');
    show();
  }

  function close() {
    if (box.hidden) return false;
    box.hidden = true;
    open.setAttribute('aria-pressed', 'false');
    app.setReveal(-1, -1);
    app.setEmphasis(-1);
    for (const [layer, on] of Object.entries(saved ?? {})) app.setLayer(layer, on);
    onClose?.();
    return true;
  }

  function go(delta) {
    if (box.hidden) return false;
    index = Math.min(Math.max(index + delta, 0), steps.length - 1);
    show();
    return true;
  }

  open.addEventListener('click', () => (box.hidden ? start() : close()));
  $('explain-back').addEventListener('click', () => go(-1));
  $('explain-next').addEventListener('click', () => go(1));
  $('explain-close').addEventListener('click', close);

  return {
    /** After a change while explaining (panel state `p`): if the scene changed, the steps of
     * the new scene, at the same step where there is one. */
    update(p) {
      const now = `${p.revision}:${Boolean(shorter(p))}`;
      if (box.hidden || now === revision) return;
      revision = now;
      steps = explainSteps(p, shorter(p));
      index = Math.min(index, steps.length - 1);
      show();
    },
    active: () => !box.hidden,
    /** Opens Explain at step `at` (from 0), as the embed's `explain=N` does. */
    open: (at) => start(at),
    go,
    close,
    /** The layers shown outside Explain (those it puts back when it closes). */
    layersOutside: () => (box.hidden ? JSON.parse(app.panel()).layers : saved),
    /** For tests: the current step's index and the number of steps. */
    where: () => ({ index, count: steps.length, step: steps[index] }),
  };
}
