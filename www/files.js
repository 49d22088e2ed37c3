// The panel's files: the scenario as JSON, the view as an SVG figure (the figure wasm, the same
// code as `veer svg`) or a PNG (the canvas with the page's labels), opening a scenario file
// (the button, or dropped on the page), the link, and the embed code of the view shown.

import { $, download, linkOf, message } from './dom.js';
import { embedCode, embedUrl } from './embedding.js';
import { labelShift, labelSpans, panelOf } from './view.js';

const MAX_FILE_BYTES = 1_000_000;

// The SVG export is a wasm of its own (the same code as `veer svg`), fetched on first use.
const FIGURE = { js: './pkg/figure/veer.js', wasm: './pkg/figure/veer_bg.wasm' };

/** @type {Promise<typeof import('./pkg/figure/veer.js')> | null} */
let figure = null;

/** The figure wasm (fetched and started on the first call). */
function figureModule() {
  if (!figure) {
    figure = import(FIGURE.js).then(async (/** @type {typeof import('./pkg/figure/veer.js')} */ m) => {
      await m.default({ module_or_path: new URL(FIGURE.wasm, import.meta.url) });
      return m;
    });
  }
  return figure;
}

/** The files' buttons of the app's panel; `save()` puts the scene in the link and local
 * storage; `explain`: explain.js's (the embed of the view says its step).
 * @param {import('./boot.js').App} app
 * @param {HTMLCanvasElement} canvas
 * @param {{ save: () => void, explain: ReturnType<typeof import('./explain.js').attachExplain> }} options */
export function attachFiles(app, canvas, { save, explain }) {
  const fileStatus = $('file-status');
  /** @param {string} text */
  const say = (text) => {
    fileStatus.textContent = text;
  };

  $('export').addEventListener('click', () => {
    download(new Blob([app.scenarioJson()], { type: 'application/json' }), 'veer-scenario.json');
  });

  /** The current view's SVG, with the layers shown, as `veer svg --view … --width … --height …`. */
  async function exportSvg() {
    const [x0, y0, x1, y1, width, height] = app.viewBox();
    const { direct, left, right, construction } = panelOf(app).layers;
    const options = { view: [x0, y0, x1, y1], size: [width, height], direct, left, right, construction };
    const m = await figureModule();
    return m.svg(app.scenarioJson(), JSON.stringify(options));
  }

  $('export-svg').addEventListener('click', async () => {
    try {
      download(new Blob([await exportSvg()], { type: 'image/svg+xml' }), 'veer-figure.svg');
    } catch (e) {
      say(`The figure could not be made: ${message(e)}`);
    }
  });

  /** The current view as a PNG at `scale` pixels per CSS pixel, with the page's labels.
   * @param {number} scale
   * @returns {Promise<Blob>} */
  async function exportPng(scale) {
    const [w, h] = app.renderScaled(scale);
    /** @type {Promise<Blob>} */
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
    if (!g) throw new Error('no 2D canvas');
    g.drawImage(image, 0, 0);
    // The grid labels and construction notes are page text over the canvas: draw them too.
    g.scale(scale, scale);
    g.textBaseline = 'top';
    for (const span of labelSpans($('labels'))) {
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
      download(await exportPng(Number($('png-scale', HTMLSelectElement).value)), 'veer-figure.png');
    } catch (e) {
      say(`The image could not be made: ${message(e)}`);
    }
  });

  /** Opens scenario file `file`, or says why not (the scene unchanged).
   * @param {File | undefined} file */
  async function importFile(file) {
    if (!file) return;
    if (file.size > MAX_FILE_BYTES) {
      say(`${file.name} is ${file.size} bytes; the limit is ${MAX_FILE_BYTES}. The scene is unchanged.`);
      return;
    }
    try {
      app.loadScenario(await file.text());
      say(`Opened ${file.name}.`);
    } catch (e) {
      say(`${file.name} could not be opened: ${message(e)}. The scene is unchanged.`);
    }
  }
  const picker = $('import', HTMLInputElement);
  picker.addEventListener('change', async () => {
    await importFile(picker.files?.[0]);
    picker.value = '';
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
      say('Link copied.');
    } catch {
      say('The link is in the address bar.');
    }
  });

  /** The embed of the scene and view shown: its layers (outside Explain), the world
   * rectangle the canvas shows, Explain's step (docs/formats.md, "Embed links"); `{ url, code }`:
   * its link and its `<iframe>`. */
  function embedOfView() {
    const url = embedUrl(location.href, linkOf(app.scenarioJson()), {
      editable: $('embed-editable', HTMLInputElement).checked,
      layers: explain.layersOutside(),
      view: [...app.viewBox().slice(0, 4)],
      explain: explain.active() ? explain.where().index + 1 : null,
    });
    return { url, code: embedCode(url, `veer: ${panelOf(app).description}`) };
  }
  $('copy-embed').addEventListener('click', async () => {
    const { url, code } = embedOfView();
    $('embed-code', HTMLTextAreaElement).value = code;
    $('embed-link', HTMLInputElement).value = url;
    $('embed-out').hidden = false;
    try {
      await navigator.clipboard.writeText(code);
      say('Embed code copied; below it is, with a plain link for places that take no iframe.');
    } catch {
      say('The embed code is below (select and copy it), with a plain link for places that take no iframe.');
    }
  });

  return {
    exportSvg,
    /** A message in the files' status line. */
    say,
  };
}
