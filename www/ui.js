// The page around the canvas: the panel (results and controls), keys, undo/redo, presets,
// links, files and local storage. Everything that edits goes through the wasm `App`, which
// validates it: a refused value or file shows a message here and changes nothing. The
// timeline of scenes in time is in timeline.js; the extras wasm (presets, planning as
// `veer plan` does) runs in the planning worker (planner.js) once the app runs, and planned.js
// plans with it.

import { $, download, fmt, linkOf, message, setRows } from './dom.js';
import { embedCode, embedUrl } from './embedding.js';
import { attachExplain } from './explain.js';
import { attachIds } from './ids.js';
import { showLegend } from './legend.js';
import { attachKeys } from './keys.js';
import { createPlanner } from './planner.js';
import { attachPlanned } from './planned.js';
import { attachTimeline } from './timeline.js';
import { followLink, keepLabelsInside, labelShift, observeSize, openLink, placeFault, resultOf } from './view.js';

const STORAGE_KEY = 'veer.scenario.v1';
// What the clearance column is in a scene in time (crates/picture/src/summary.rs: the direct path measured by
// the app against every safety circle where it is at t = 0; the candidates as planned in time,
// crates/core/src/avoid/dynamic.rs, `Traffic::least_clearance`).
const CLEARANCE_IN_TIME = " In time, the direct path's is to the circles where they start (as if at rest); the left and right paths' is as flown, to each circle where it is at that moment (and to the UAVs planned before, less the separation).";
const MAX_FILE_BYTES = 1_000_000;

export function attach(app) {
  const canvas = $('view');
  const colors = JSON.parse(app.colors());
  const swatch = { direct: colors.direct, left: colors.left, right: colors.right };
  let fleet = null; // the second, third, … UAV's own colours, from the extras wasm
  // (The chosen path's line in the plot uses the same colours as the canvas.)

  // --- the scene to open with: a link wins, then what was saved, then the default ---
  let opening = null;
  let linked = true;
  try {
    linked = openLink(app);
  } catch (e) {
    opening = message(e);
  }
  if (!linked) {
    const saved = localStorage.getItem(STORAGE_KEY);
    if (saved) {
      try {
        app.loadLink(saved);
      } catch {
        localStorage.removeItem(STORAGE_KEY);
      }
    }
  }

  // The extras wasm (planning as `veer plan` does, the example scenes), fetched now that the
  // app runs, in the planning worker.
  const extras = createPlanner();

  // --- presets ---
  const presetSelect = $('preset');
  extras.call('presets').then(
    (list) => {
      for (const p of JSON.parse(list)) {
        const option = document.createElement('option');
        option.value = p.id;
        option.textContent = p.title;
        option.title = p.description;
        presetSelect.append(option);
      }
    },
    (e) => setStatus(fileStatus, `The example scenes could not be fetched: ${message(e)}`),
  );
  // For benchmarks and the console: a busy sky of `count` obstacles.
  window.veerLoadBusySky = async (seed, count) => app.loadScenario(await extras.call('busySky', seed, count));

  // The theme's colours for the legend and a fleet's swatches. Several UAVs make a scene in
  // time, shown once the worker has planned it: the colours, asked for first, are here by
  // then (no refresh of their own, which would replan).
  extras.call('themeColors').then((json) => {
    const theme = JSON.parse(json);
    fleet = theme.fleet;
    showLegend($('legend-list'), theme);
  }, () => {});
  const planned = attachPlanned(app, extras, {
    onStatus: (text) => setStatus($('timeline-status'), text),
    onBusy: () => showPlanTime(JSON.parse(app.panel())),
  });
  const timeline = attachTimeline(app, planned);
  const ids = attachIds(app, $('ids'));
  const explain = attachExplain(app, {
    onClose: () => canvas.focus({ preventScroll: true }),
    explain: (scenario) => extras.call('explain', scenario),
    seek: (t) => timeline.seek(t),
  });

  // --- the panel, refreshed after every frame that follows a change ---
  function setStatus(el, text) {
    el.textContent = text ?? '';
  }

  function setInput(input, value) {
    // Leave a field alone while the user is typing in it.
    if (document.activeElement !== input) input.value = value ?? '';
  }

  /** The panel's planning time for panel state `p`, and "replanning…" while a newer plan is on
   * its way (the plan shown stays drawn until it lands). */
  function showPlanTime(p) {
    const taken = p.timeline ? null : planned.of(p.revision);
    // The app's own plan (a static scene's first answer) runs on the main thread: over a
    // frame's time the page stays responsive (drags plan once per frame) but lags: say so.
    // Plans in time and the shortest paths run in the planning worker.
    const ms = p.timeline ? planned.of(p.timeline.planned_revision)?.ms ?? null : p.plan_ms;
    const slow = !p.timeline && ms > 16 ? ' (slower than a frame: dragging plans once per frame)' : '';
    const refined = taken ? `; the shortest paths in ${fmt(taken.ms, 2)} ms` : '';
    const due = planned.replanning() && ms !== null;
    const again = !due ? '' : p.timeline ? ' · replanning…' : '; the shortest paths: planning…';
    setStatus($('plan-time'), ms === null ? 'planning…' : `planned${p.timeline ? ' in time' : ''} in ${fmt(ms, 2)} ms${slow}${refined}${again}`);
  }

  function refresh(committed) {
    const p = JSON.parse(app.panel());
    planned.update(p, committed);
    // A static scene's shortest paths, where shorter than the first answer (drawn instead).
    const taken = p.timeline ? null : planned.of(p.revision);
    const { many, reasons, errors, fault, vehicles } = resultOf(p, taken);
    const rows = [];
    for (const v of vehicles) {
      const k = v.index;
      for (const path of v.paths) {
        const tr = document.createElement('tr');
        if (path.chosen) tr.className = 'chosen';
        tr.dataset.path = path.name;
        const name = document.createElement('td');
        const sw = document.createElement('span');
        sw.className = 'swatch';
        // The second, third, … UAV in its own colour, as drawn (its right path dashed there).
        sw.style.background = k > 0 && fleet && path.name !== 'direct' ? fleet[(k - 1) % fleet.length] : swatch[path.side ?? path.name];
        name.append(sw, `${many ? `${v.id} ` : ''}${path.name}${path.chosen ? ' (chosen)' : ''}`);
        const word = document.createElement('td');
        word.textContent = path.word;
        const length = document.createElement('td');
        length.textContent = `${fmt(path.length)} m`;
        const clearance = document.createElement('td');
        clearance.textContent = path.min_clearance === null ? '—' : `${fmt(path.min_clearance)} m`;
        tr.append(name, word, length, clearance);
        rows.push(tr);
      }
    }
    setStatus($('reason'), reasons.join(' '));
    setRows($('paths').tBodies[0], rows);
    setStatus($('errors'), errors.join(' '));
    placeFault($('fault'), canvas, fault);
    showPlanTime(p);
    setStatus($('backend'), p.backend);
    $('undo').disabled = !p.can_undo;
    $('redo').disabled = !p.can_redo;
    if (p.vehicle) {
      setInput($('turn-radius'), p.vehicle.turn_radius);
      setSlide($('turn-radius-slide'), p.vehicle.turn_radius);
      setInput($('speed'), p.vehicle.speed ?? '');
    }
    showMargins(p, committed);
    // In time the rows mix two clearances: say which is which.
    setStatus($('clearance-time'), p.timeline ? CLEARANCE_IN_TIME : '');
    const sel = p.selected;
    const isObstacle = sel?.kind === 'obstacle';
    $('selection').disabled = !isObstacle;
    $('delete').disabled = !isObstacle;
    $('selection-legend').textContent = sel
      ? sel.kind === 'obstacle'
        ? `Obstacle ${sel.id}`
        : `${sel.id} ${sel.kind} (${fmt(sel.x)}, ${fmt(sel.y)}) heading ${fmt(sel.heading)}°`
      : 'Nothing selected';
    setInput($('radius'), isObstacle ? sel.radius : '');
    setInput($('margin'), isObstacle ? sel.margin : '');
    if (isObstacle) setSlide($('margin-slide'), sel.margin);
    setInput($('velocity-x'), isObstacle ? sel.velocity[0] : '');
    setInput($('velocity-y'), isObstacle ? sel.velocity[1] : '');
    for (const layer of ['direct', 'left', 'right', 'construction']) {
      $(`show-${layer}`).checked = p.layers[layer];
    }
    drawProfiles(p, taken?.shorter?.[0]);
    timeline.update(p);
    ids.update(p, committed);
    explain.update();
    if (committed) save();
  }

  /** "Safety margin, all obstacles": the obstacles' margin where they all have the same one,
   * else empty with "mixed" as placeholder (setting it still sets all); with no obstacle, the
   * margin new ones get. Read from the scenario after a completed edit only (`committed`):
   * parsing it takes about 0.6 ms at 200 obstacles, too much for every frame of a drag, which
   * moves an obstacle (a drag of a safety circle's edge shows its margin at its end). */
  let margins = null; // { count, value }: the obstacles' margin (null: mixed) when there were `count`
  function showMargins(p, committed) {
    if (p.obstacles === 0) {
      margins = { count: 0, value: p.default_margin };
    } else if (committed || margins?.count !== p.obstacles) {
      const values = new Set(JSON.parse(app.scenarioJson()).obstacles.map((o) => o.margin));
      margins = { count: p.obstacles, value: values.size > 1 ? null : [...values][0] };
    }
    const margin = margins.value;
    const input = $('all-margins');
    input.placeholder = margin === null ? 'mixed' : '';
    setInput(input, margin ?? '');
    if (margin !== null) setSlide($('all-margins-slide'), margin);
  }

  /** A slider at `value`, its range widened to hold it (unless it is being slid). */
  function setSlide(range, value) {
    if (range.dataset.sliding || !Number.isFinite(value)) return;
    if (value > Number(range.max)) range.max = String(Math.ceil(value * 2));
    range.value = String(value);
  }

  // --- the profile plot: curvature and heading against arc length ---
  const plot = $('profile');
  let plotted = null; // { length, chosen } of what is drawn, for the pointer
  let plottedKey = null; // what it was drawn from
  // Its CSS size, as last laid out: reading clientWidth here would force a layout of the page
  // (the panel's rows were just replaced) on every refresh.
  let plotSize = [plot.clientWidth, plot.clientHeight];
  new ResizeObserver(() => {
    const size = [plot.clientWidth, plot.clientHeight];
    if (size[0] === plotSize[0] && size[1] === plotSize[1]) return;
    plotSize = size;
    refresh(false);
  }).observe(plot);

  /** Piecewise curvature and heading of a profile `[h0, [[σ, length, radius], …]]`. */
  function pieces([h0, segs]) {
    let s = 0;
    let h = h0;
    return segs.map(([sigma, length, radius]) => {
      const k = radius > 0 ? sigma / radius : 0;
      const piece = { s0: s, s1: s + length, k, h0: h, h1: h + (k * length * 180) / Math.PI };
      s += length;
      h = piece.h1;
      return piece;
    });
  }

  /** The first vehicle's profiles, and `shorter`'s (planned.js) drawn as the chosen one. */
  function drawProfiles(p, shorter) {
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
    g.setTransform(ratio, 0, 0, ratio, 0, 0);
    g.clearRect(0, 0, w, h);
    if (!v?.profiles) {
      plotted = null;
      return;
    }
    // The shortest path, once the app draws it as the chosen one, in its side's colour.
    const profiles = shorter ? { ...v.profiles, shortest: shorter.profile } : v.profiles;
    const all = Object.entries(profiles).map(([name, prof]) => [name, pieces(prof)]);
    const length = Math.max(1e-9, ...all.map(([, ps]) => ps.at(-1)?.s1 ?? 0));
    const kMax = Math.max(1e-9, ...all.flatMap(([, ps]) => ps.map((q) => Math.abs(q.k))));
    const hs = all.flatMap(([, ps]) => ps.flatMap((q) => [q.h0, q.h1]));
    const [hLo, hHi] = [Math.min(...hs), Math.max(...hs)];
    const pad = 28;
    const x = (s) => pad + ((w - pad - 6) * s) / length;
    const half = (h - 18) / 2;
    const yk = (k) => 4 + half / 2 - ((half / 2 - 4) * k) / kMax;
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
    all.sort(([a], [b]) => (a === chosen) - (b === chosen));
    for (const [name, ps] of all) {
      g.globalAlpha = name === chosen ? 1 : 0.35;
      g.strokeStyle = swatch[name === 'shortest' ? shorter.side : name];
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
      g.strokeStyle = colors.highlight;
      g.lineWidth = 2;
      g.beginPath();
      g.moveTo(x(p.marker_s), 2);
      g.lineTo(x(p.marker_s), h - 14);
      g.stroke();
    }
    plotted = { length, pad, w, chosen };
  }

  plot.addEventListener('pointermove', (e) => {
    if (!plotted) return;
    const r = plot.getBoundingClientRect();
    const s = ((e.clientX - r.left - plotted.pad) / (plotted.w - plotted.pad - 6)) * plotted.length;
    app.setMarker(Math.min(Math.max(s, 0), plotted.length));
  });
  plot.addEventListener('pointerleave', () => app.setMarker(undefined));

  /** The scene into the URL (shareable) and local storage (survives a reload). */
  function save() {
    const link = linkOf(app.scenarioJson());
    try {
      history.replaceState(null, '', `#${link}`);
    } catch (e) {
      console.warn(`veer: the link could not be updated: ${message(e)}`);
    }
    try {
      localStorage.setItem(STORAGE_KEY, link);
    } catch (e) {
      console.warn(`veer: the scene could not be saved: ${message(e)}`);
    }
  }

  // --- controls ---
  const inputError = $('input-error');
  function attempt(f) {
    try {
      f();
      setStatus(inputError, '');
    } catch (e) {
      setStatus(inputError, message(e));
      refresh(false);
    }
  }

  for (const [id, param] of [
    ['turn-radius', 'turn_radius'],
    ['speed', 'speed'],
    ['all-margins', 'all_margins'],
    ['radius', 'radius'],
    ['margin', 'margin'],
    ['velocity-x', 'velocity_x'],
    ['velocity-y', 'velocity_y'],
  ]) {
    $(id).addEventListener('change', (e) => {
      const text = e.target.value.trim();
      const value = text === '' ? NaN : Number(text);
      attempt(() => app.set(param, value));
    });
  }
  // Live sliders (issue 14): the scene replans at every step of the drag; the whole slide is
  // one undo step (its steps undone at its end, then its last value set once).
  for (const [id, param] of [
    ['turn-radius', 'turn_radius'],
    ['all-margins', 'all_margins'],
    ['margin', 'margin'],
  ]) {
    const range = $(`${id}-slide`);
    let steps = 0; // edits made since the slide began
    range.addEventListener('input', () => {
      range.dataset.sliding = 'true';
      try {
        if (app.set(param, Number(range.value))) steps += 1;
        setStatus(inputError, '');
      } catch (e) {
        setStatus(inputError, message(e));
      }
    });
    range.addEventListener('change', () => {
      delete range.dataset.sliding;
      if (steps > 1) {
        for (let i = 0; i < steps; i += 1) app.undo();
        attempt(() => app.set(param, Number(range.value)));
      }
      steps = 0;
    });
  }
  for (const layer of ['direct', 'left', 'right', 'construction']) {
    $(`show-${layer}`).addEventListener('change', (e) => app.setLayer(layer, e.target.checked));
  }
  $('undo').addEventListener('click', () => attempt(() => app.undo()));
  $('redo').addEventListener('click', () => attempt(() => app.redo()));
  $('add').addEventListener('click', () => attempt(() => app.addObstacle()));
  $('delete').addEventListener('click', () => attempt(() => app.deleteSelected()));
  $('fit').addEventListener('click', () => app.fit());
  $('load-preset').addEventListener('click', async () => {
    const seed = Math.max(0, Math.floor(Number($('seed').value) || 0));
    try {
      const json = await extras.call('preset', presetSelect.value, seed);
      attempt(() => app.loadScenario(json));
    } catch (e) {
      setStatus(inputError, `The example scene could not be fetched: ${message(e)}`);
    }
  });

  // --- files ---
  const fileStatus = $('file-status');
  $('export').addEventListener('click', () => {
    download(new Blob([app.scenarioJson()], { type: 'application/json' }), 'veer-scenario.json');
  });

  // The SVG export is a wasm of its own (the same code as `veer svg`), fetched on first use.
  const FIGURE = { js: './pkg/figure/veer.js', wasm: './pkg/figure/veer_bg.wasm' };
  let figure = null;
  async function figureModule() {
    if (!figure) {
      figure = import(FIGURE.js).then(async (m) => {
        await m.default({ module_or_path: new URL(FIGURE.wasm, import.meta.url) });
        return m;
      });
    }
    return figure;
  }

  /** The current view's SVG, with the layers shown, as `veer svg --view … --width … --height …`. */
  async function exportSvg() {
    const [x0, y0, x1, y1, width, height] = app.viewBox();
    const p = JSON.parse(app.panel());
    const { direct, left, right, construction } = p.layers;
    const options = { view: [x0, y0, x1, y1], size: [width, height], direct, left, right, construction };
    const m = await figureModule();
    return m.svg(app.scenarioJson(), JSON.stringify(options));
  }
  window.veerExportSvg = exportSvg;

  $('export-svg').addEventListener('click', async () => {
    try {
      download(new Blob([await exportSvg()], { type: 'image/svg+xml' }), 'veer-figure.svg');
    } catch (e) {
      setStatus(fileStatus, `The figure could not be made: ${message(e)}`);
    }
  });

  /** The current view as a PNG at `scale` pixels per CSS pixel, with the page's labels. */
  async function exportPng(scale) {
    const [w, h] = app.renderScaled(scale);
    let frame;
    try {
      // The canvas holds the scaled frame until this task ends: toBlob copies it at the call.
      frame = new Promise((resolve, reject) => canvas.toBlob((b) => (b ? resolve(b) : reject(new Error('the canvas gave no image'))), 'image/png'));
    } finally {
      app.endScaled();
    }
    const image = await createImageBitmap(await frame);
    const out = document.createElement('canvas');
    [out.width, out.height] = [w, h];
    const g = out.getContext('2d');
    g.drawImage(image, 0, 0);
    // The grid labels and construction notes are page text over the canvas: draw them too.
    g.scale(scale, scale);
    g.textBaseline = 'top';
    for (const span of $('labels').children) {
      if (span.style.display === 'none' || !span.textContent) continue;
      const m = /translate\(([-\d.]+)px, ([-\d.]+)px\)/.exec(span.style.transform);
      if (!m) continue;
      const style = getComputedStyle(span);
      g.font = `${style.fontSize} ${style.fontFamily}`;
      // (Shifted into the canvas where it would be cut off: keepLabelsInside.)
      const [cx, cy] = labelShift(span);
      let [x, y] = [Number(m[1]) + cx, Number(m[2]) + cy];
      if (span.classList.contains('note')) {
        const width = g.measureText(span.textContent).width;
        [x, y] = [x - width / 2, y - parseFloat(style.fontSize) / 2];
        g.fillStyle = 'rgb(255 255 255 / 0.8)';
        g.fillRect(x - 2, y - 1, width + 4, parseFloat(style.fontSize) + 2);
      }
      g.fillStyle = style.color;
      g.fillText(span.textContent, x, y);
    }
    return new Promise((resolve, reject) => out.toBlob((b) => (b ? resolve(b) : reject(new Error('no PNG'))), 'image/png'));
  }

  $('export-png').addEventListener('click', async () => {
    try {
      download(await exportPng(Number($('png-scale').value)), 'veer-figure.png');
    } catch (e) {
      setStatus(fileStatus, `The image could not be made: ${message(e)}`);
    }
  });

  async function importFile(file) {
    if (!file) return;
    if (file.size > MAX_FILE_BYTES) {
      setStatus(fileStatus, `${file.name} is ${file.size} bytes; the limit is ${MAX_FILE_BYTES}. The scene is unchanged.`);
      return;
    }
    try {
      app.loadScenario(await file.text());
      setStatus(fileStatus, `Opened ${file.name}.`);
    } catch (e) {
      setStatus(fileStatus, `${file.name} could not be opened: ${message(e)}. The scene is unchanged.`);
    }
  }
  $('import').addEventListener('change', async (e) => {
    await importFile(e.target.files[0]);
    e.target.value = '';
  });
  document.addEventListener('dragover', (e) => {
    if (!e.dataTransfer?.types.includes('Files')) return;
    e.preventDefault();
    document.body.classList.add('dragover');
  });
  document.addEventListener('dragleave', (e) => {
    if (e.target === document.documentElement || e.relatedTarget === null) document.body.classList.remove('dragover');
  });
  document.addEventListener('drop', (e) => {
    if (!e.dataTransfer?.files.length) return;
    e.preventDefault();
    document.body.classList.remove('dragover');
    importFile(e.dataTransfer.files[0]);
  });
  $('copy-link').addEventListener('click', async () => {
    save();
    try {
      await navigator.clipboard.writeText(location.href);
      setStatus(fileStatus, 'Link copied.');
    } catch {
      setStatus(fileStatus, 'The link is in the address bar.');
    }
  });
  followLink(app, attempt);

  /** The embed of the scene and view shown: its layers (outside Explain), the world
   * rectangle the canvas shows, Explain's step (docs/formats.md, "Embed links"); `{ url, code }`:
   * its link and its `<iframe>`. */
  function embedOfView() {
    const url = embedUrl(location.href, linkOf(app.scenarioJson()), {
      editable: $('embed-editable').checked,
      layers: explain.layersOutside(),
      view: app.viewBox().slice(0, 4),
      explain: explain.active() ? explain.where().index + 1 : null,
    });
    return { url, code: embedCode(url, `veer: ${JSON.parse(app.panel()).description}`) };
  }
  $('copy-embed').addEventListener('click', async () => {
    const { url, code } = embedOfView();
    $('embed-code').value = code;
    $('embed-link').value = url;
    $('embed-out').hidden = false;
    try {
      await navigator.clipboard.writeText(code);
      setStatus(fileStatus, 'Embed code copied; below it is, with a plain link for places that take no iframe.');
    } catch {
      setStatus(fileStatus, 'The embed code is below (select and copy it), with a plain link for places that take no iframe.');
    }
  });

  // --- keys ---
  attachKeys(app, canvas, { explain, timeline, attempt, help: () => $('keys').showModal() });

  // --- touch wording: "double-tap", and no keys to press, on a touch screen ---
  const hint = $('hint');
  const mouseHint = [...hint.childNodes];
  const touch = window.matchMedia?.('(pointer: coarse), (hover: none)');
  function showHint() {
    if (touch?.matches) {
      hint.textContent = 'Drag obstacles, poses, heading knobs and velocity arrows; drag empty space to pan, pinch to zoom; double-tap empty space to add an obstacle.';
    } else {
      hint.replaceChildren(...mouseHint);
    }
  }
  touch?.addEventListener?.('change', showHint);
  showHint();

  // --- Explain opened: its box and the canvas in view together ---
  // The button may be far down the panel (scrolled to): bring the canvas back into view, above
  // the box where that is a sheet at the bottom of the screen (a narrow screen, style.css); the
  // box beside it stays in view (sticky).
  $('explain-open').addEventListener('click', () => {
    if (!explain.active()) return;
    const stage = $('stage').getBoundingClientRect();
    const box = $('explain').getBoundingClientRect();
    const bottom = getComputedStyle($('explain')).position === 'fixed' ? box.top : window.innerHeight;
    if (stage.top >= 0 && stage.bottom <= bottom) return;
    // The page's top where the canvas fits below the header, else the canvas at the top.
    const top = stage.top + window.scrollY;
    window.scrollTo({ top: top + stage.height <= bottom ? 0 : Math.max(0, top - 8), behavior: 'instant' });
  });

  // --- the grid labels kept inside the canvas ---
  keepLabelsInside($('labels'));

  // --- the canvas's size ---
  observeSize(app, canvas);

  app.onChange(refresh);
  refresh(true);
  // For tests and the console: the plan in time shown (as `veer plan` prints it), what the
  // extras wasm planned (planned.js), Explain.
  window.veerTimeline = timeline;
  window.veerPlanned = planned;
  window.veerLinkOf = linkOf;
  window.veerExplain = explain;
  window.veerIds = ids;
  if (opening) setStatus(fileStatus, opening);
}
