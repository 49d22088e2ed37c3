// The legend (issue 14): what each symbol on the canvas is, drawn in the theme's own colours
// (`themeColors` of the extras wasm, from crates/picture/src/theme.rs: none are written here), so that a
// lecture's audience can read the picture.

const SVG = 'http://www.w3.org/2000/svg';

/** @typedef {import('./json').ThemeColors} ThemeColors */

/** An element of the swatch's SVG.
 * @param {string} name
 * @param {Record<string, string | number>} attrs */
function el(name, attrs) {
  const e = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  return e;
}

/** A small aircraft (arrowhead) pointing right, as the canvas's pose glyphs. */
const AIRCRAFT = 'M 26 9 L 12 3 L 15 9 L 12 15 Z';

/** Each entry: its name in words and how to draw its swatch (a 32 × 18 box) from colours `c`.
 * @type {[string, (c: ThemeColors) => SVGElement[]][]} */
const ENTRIES = [
  ['start pose (drag it; drag its knob to turn it)', (c) => [
    el('line', { x1: 2, y1: 9, x2: 20, y2: 9, stroke: c.start, 'stroke-width': 1.5 }),
    el('circle', { cx: 26, cy: 9, r: 3.5, fill: '#fff', stroke: c.start, 'stroke-width': 1.5 }),
    el('path', { d: 'M 18 9 L 4 3 L 7 9 L 4 15 Z', fill: c.start }),
  ]],
  ['goal pose', (c) => [el('path', { d: AIRCRAFT, fill: 'none', stroke: c.goal, 'stroke-width': 1.5, 'stroke-linejoin': 'round' })]],
  ['obstacle and its safety circle (radius + margin)', (c) => [
    el('circle', { cx: 16, cy: 9, r: 8, fill: 'none', stroke: c.safety, 'stroke-width': 2, 'stroke-dasharray': '3 2' }),
    el('circle', { cx: 16, cy: 9, r: 5, fill: c.obstacle }),
  ]],
  ['direct Dubins path (dashed where it is inside a safety circle)', (c) => [
    el('line', { x1: 2, y1: 9, x2: 16, y2: 9, stroke: c.direct, 'stroke-width': 2 }),
    el('line', { x1: 16, y1: 9, x2: 30, y2: 9, stroke: c.direct, 'stroke-width': 2, 'stroke-dasharray': '3 2' }),
  ]],
  ['left path (solid)', (c) => [el('line', { x1: 2, y1: 9, x2: 30, y2: 9, stroke: c.left, 'stroke-width': 2 })]],
  ['right path (dashed)', (c) => [el('line', { x1: 2, y1: 9, x2: 30, y2: 9, stroke: c.right, 'stroke-width': 2, 'stroke-dasharray': '6 3' })]],
  ['path flown (wide)', (c) => [el('line', { x1: 2, y1: 9, x2: 30, y2: 9, stroke: c.left, 'stroke-width': 5 })]],
  ['UAV in flight, at the time shown', (c) => [el('path', { d: AIRCRAFT, fill: c.uav })]],
  ['moving obstacle\'s velocity (drag its tip)', (c) => [
    el('line', { x1: 4, y1: 9, x2: 24, y2: 9, stroke: c.velocity, 'stroke-width': 1.5 }),
    el('circle', { cx: 26, cy: 9, r: 3.5, fill: '#fff', stroke: c.velocity, 'stroke-width': 1.5 }),
  ]],
  ['ghost circle: where a mover or UAV will be at a closest approach (the one a detour is for in yellow)', (c) => [
    el('circle', { cx: 11, cy: 9, r: 7, fill: 'none', stroke: c.approach, 'stroke-width': 1.5, 'stroke-dasharray': '2 2' }),
    el('circle', { cx: 23, cy: 9, r: 7, fill: 'none', stroke: c.highlight, 'stroke-width': 1.5, 'stroke-dasharray': '2 2' }),
  ]],
  ['arriving together: what lengthens a path to last the common time T (a loiter turn, turns grown wider), with the construction', (c) => [
    el('circle', { cx: 16, cy: 9, r: 7, fill: 'none', stroke: c.highlight, 'stroke-width': 1.5, 'stroke-dasharray': '4 2' }),
  ]],
  ['other UAVs: each its own colour', (c) => c.fleet.map((f, i) => el('rect', { x: 2 + 7 * i, y: 5, width: 6, height: 8, fill: f }))],
];

/** Fills list `ul` with the legend in `colors` (the extras' `themeColors`, parsed).
 * @param {HTMLElement} ul
 * @param {ThemeColors} colors */
export function showLegend(ul, colors) {
  ul.replaceChildren(...ENTRIES.map(([words, draw]) => {
    const li = document.createElement('li');
    const svg = el('svg', { width: 32, height: 18, viewBox: '0 0 32 18', 'aria-hidden': 'true' });
    svg.append(...draw(colors));
    li.append(svg, ` ${words}`);
    return li;
  }));
}
