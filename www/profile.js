// The profile plot under the canvas: curvature and heading against arc length for the first
// UAV's paths (the chosen one on top, in its colour), with the pointer's arc length marked on
// the canvas as it moves over the plot (`App.setMarker`).

/** @typedef {import('./json').Panel} Panel */
/** @typedef {import('./json').Profile} Profile */

/** One segment of a profile, placed: arc lengths, its curvature, its headings at both ends
 * (degrees).
 * @typedef {{ s0: number, s1: number, k: number, h0: number, h1: number }} Piece */

/** The pieces of `profile`, each heading growing by curvature · length.
 * @param {Profile} profile
 * @returns {Piece[]} */
export function pieces({ start_heading, pieces }) {
  let s = 0;
  let h = start_heading;
  return pieces.map(({ length, curvature }) => {
    const piece = { s0: s, s1: s + length, k: curvature, h0: h, h1: h + (curvature * length * 180) / Math.PI };
    s += length;
    h = piece.h1;
    return piece;
  });
}

/** The plot in canvas `plot`, in colours `swatch` (each path's by name or side) and `marker`
 * (the pointer's mark); `resized()` when its size changes (the panel then redraws it).
 * @param {import('./boot.js').App} app
 * @param {HTMLCanvasElement} plot
 * @param {{ swatch: Record<string, string>, marker: string, resized: () => void }} options */
export function attachProfile(app, plot, { swatch, marker, resized }) {
  /** @type {{ length: number, pad: number, w: number } | null} what is drawn, for the pointer */
  let plotted = null;
  /** @type {string | null} what it was drawn from */
  let plottedKey = null;
  // Its CSS size, as last laid out: reading clientWidth here would force a layout of the page
  // (the panel's rows were just replaced) on every refresh.
  let plotSize = [plot.clientWidth, plot.clientHeight];
  new ResizeObserver(() => {
    const size = [plot.clientWidth, plot.clientHeight];
    if (size[0] === plotSize[0] && size[1] === plotSize[1]) return;
    plotSize = size;
    resized();
  }).observe(plot);

  /** The first vehicle's profiles in panel state `p`, and `shorter`'s (planned.js) drawn as
   * the chosen one.
   * @param {Panel} p
   * @param {import('./json').Shorter | null | undefined} shorter */
  function draw(p, shorter) {
    const v = p.vehicles[0];
    const ratio = window.devicePixelRatio || 1;
    const [w, h] = plotSize;
    // Redrawn only when what it shows changed: a playing timeline refreshes the panel every frame.
    const key = JSON.stringify([v?.profiles, v?.chosen, shorter?.profile, shorter?.side, p.marker_s, w, h, ratio]);
    if (key === plottedKey) return;
    plottedKey = key;
    if (plot.width !== Math.round(w * ratio)) plot.width = Math.round(w * ratio);
    if (plot.height !== Math.round(h * ratio)) plot.height = Math.round(h * ratio);
    // Drawn on the CPU (a small plot): in headless Chromium drawing in software, the GPU canvas's
    // round trips made a 40-step drag over the gap preset 21 long tasks instead of 1.
    const g = plot.getContext('2d', { willReadFrequently: true });
    if (!g) return;
    g.setTransform(ratio, 0, 0, ratio, 0, 0);
    g.clearRect(0, 0, w, h);
    if (!v?.profiles) {
      plotted = null;
      return;
    }
    // The shortest path, once the app draws it as the chosen one, in its side's colour.
    /** @type {Record<string, Profile | undefined>} */
    const profiles = shorter ? { ...v.profiles, shortest: shorter.profile } : v.profiles;
    const all = Object.entries(profiles).flatMap(([name, prof]) => (prof ? [{ name, ps: pieces(prof) }] : []));
    const length = Math.max(1e-9, ...all.map(({ ps }) => ps.at(-1)?.s1 ?? 0));
    const kMax = Math.max(1e-9, ...all.flatMap(({ ps }) => ps.map((q) => Math.abs(q.k))));
    const hs = all.flatMap(({ ps }) => ps.flatMap((q) => [q.h0, q.h1]));
    const [hLo, hHi] = [Math.min(...hs), Math.max(...hs)];
    const pad = 28;
    /** @param {number} s */
    const x = (s) => pad + ((w - pad - 6) * s) / length;
    const half = (h - 18) / 2;
    /** @param {number} k */
    const yk = (k) => 4 + half / 2 - ((half / 2 - 4) * k) / kMax;
    /** @param {number} d */
    const yh = (d) => half + 8 + (half - 8) * (1 - (d - hLo) / Math.max(1e-9, hHi - hLo));
    g.font = '10px system-ui, sans-serif';
    g.fillStyle = '#4d5a63';
    g.fillText('κ', 6, yk(0) + 3);
    g.fillText('ψ', 6, yh((hLo + hHi) / 2) + 3);
    g.fillText(`${length.toFixed(0)} m`, w - 44, h - 3);
    g.strokeStyle = '#d5d5cc';
    g.beginPath();
    g.moveTo(pad, yk(0));
    g.lineTo(w - 6, yk(0));
    g.stroke();
    const chosen = shorter ? 'shortest' : v.chosen;
    // Faint paths first, the chosen one on top.
    all.sort((a, b) => Number(a.name === chosen) - Number(b.name === chosen));
    for (const { name, ps } of all) {
      g.globalAlpha = name === chosen ? 1 : 0.35;
      g.strokeStyle = swatch[name === 'shortest' && shorter ? shorter.side : name];
      g.lineWidth = name === chosen ? 2 : 1;
      g.beginPath();
      ps.forEach((q, i) => {
        if (i === 0) g.moveTo(x(q.s0), yk(q.k));
        else g.lineTo(x(q.s0), yk(q.k));
        g.lineTo(x(q.s1), yk(q.k));
      });
      g.stroke();
      g.beginPath();
      ps.forEach((q, i) => {
        if (i === 0) g.moveTo(x(q.s0), yh(q.h0));
        g.lineTo(x(q.s1), yh(q.h1));
      });
      g.stroke();
    }
    g.globalAlpha = 1;
    if (p.marker_s !== null && p.marker_s !== undefined) {
      g.strokeStyle = marker;
      g.lineWidth = 2;
      g.beginPath();
      g.moveTo(x(p.marker_s), 2);
      g.lineTo(x(p.marker_s), h - 14);
      g.stroke();
    }
    plotted = { length, pad, w };
  }

  plot.addEventListener('pointermove', (e) => {
    if (!plotted) return;
    const r = plot.getBoundingClientRect();
    const s = ((e.clientX - r.left - plotted.pad) / (plotted.w - plotted.pad - 6)) * plotted.length;
    app.setMarker(Math.min(Math.max(s, 0), plotted.length));
  });
  plot.addEventListener('pointerleave', () => app.setMarker(undefined));

  return { draw };
}
