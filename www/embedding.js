// Embed links (docs/formats.md, "Embed links"): `embed.html?edit=0&layers=…&view=x0,y0,x1,y1
// &explain=N&timeline=0&autoplay=1#v1.…`. The embed (embed.js) reads them; the app's "Copy embed code"
// (ui.js) writes them, with the `<iframe>` snippet round one.

/** @typedef {import('./pkg/webgpu/veer.js').Layer} Layer */
/** @typedef {import('./json').Layers} Layers */

/** What an embed link asks for (readOptions).
 * @typedef {{ editable: boolean, layers: Layers | null, view: number[] | null, explain: number | null,
 *   timeline: boolean, autoplay: boolean, problems: string[] }} EmbedOptions */

/** The layers a link may name, as `App.setLayer` takes them.
 * @type {readonly Layer[]} */
export const LAYERS = ['direct', 'left', 'right', 'construction', 'chosen'];

/** The options of an embed link's query (`location.search`): `editable` (true unless
 * `edit=0`), `layers` (each of LAYERS shown or not, or null: the app's own), `view` (the world
 * rectangle `[x0, y0, x1, y1]` to show at least, or null: the whole scene), `explain` (the
 * step to open Explain at, from 1, or null), `timeline` (whether its bar is shown), `autoplay`;
 * `problems`: what was not understood (and left at its default).
 * @param {string} search
 * @returns {EmbedOptions} */
export function readOptions(search) {
  const q = new URLSearchParams(search);
  /** @type {string[]} */
  const problems = [];
  /** @param {string} name @param {boolean} fallback */
  const flag = (name, fallback) => {
    const v = q.get(name);
    if (v === null) return fallback;
    if (v === '0' || v === '1') return v === '1';
    problems.push(`${name}=${v} (expected 0 or 1)`);
    return fallback;
  };
  /** @type {Layers | null} */
  let layers = null;
  const layersAsked = q.get('layers');
  if (layersAsked !== null) {
    const named = layersAsked.split(',').filter(Boolean);
    for (const n of named) if (!(/** @type {readonly string[]} */ (LAYERS)).includes(n)) problems.push(`layers: no layer "${n}"`);
    layers = { direct: false, left: false, right: false, construction: false, chosen: false };
    for (const n of LAYERS) layers[n] = named.includes(n);
  }
  /** @type {number[] | null} */
  let view = null;
  const viewAsked = q.get('view');
  if (viewAsked !== null) {
    const v = viewAsked.split(',').map((x) => (x.trim() === '' ? NaN : Number(x)));
    if (v.length === 4 && v.every(Number.isFinite) && v[2] > v[0] && v[3] > v[1]) view = v;
    else problems.push(`view=${viewAsked} (expected x0,y0,x1,y1 in metres, x1 > x0, y1 > y0)`);
  }
  /** @type {number | null} */
  let explain = null;
  if (q.has('explain')) {
    const n = Number(q.get('explain'));
    if (Number.isInteger(n) && n >= 1) explain = n;
    else problems.push(`explain=${q.get('explain')} (expected a step number from 1)`);
  }
  return { editable: flag('edit', true), layers, view, explain, timeline: flag('timeline', true), autoplay: flag('autoplay', false), problems };
}

/** The embed link of scene link `link` (`v1.…`) next to the app at `appUrl`, with options as
 * readOptions gives them (those at their default are left out; `layers` always written).
 * @param {string} appUrl
 * @param {string} link
 * @param {Partial<Omit<EmbedOptions, 'problems'>>} [options]
 * @returns {string} */
export function embedUrl(appUrl, link, { editable = true, layers = null, view = null, explain = null, timeline = true, autoplay = false } = {}) {
  const url = new URL('embed.html', appUrl);
  const q = [];
  if (!editable) q.push('edit=0');
  if (layers) q.push(`layers=${LAYERS.filter((n) => layers[n]).join(',')}`);
  if (view) q.push(`view=${view.join(',')}`);
  if (explain) q.push(`explain=${explain}`);
  if (!timeline) q.push('timeline=0');
  if (autoplay) q.push('autoplay=1');
  url.search = q.join('&');
  url.hash = link;
  return url.href;
}

/** @param {string} text */
const escapeHtml = (text) => text.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;');

/** The `<iframe>` of embed link `url`, titled `title`: 640 × 400 CSS px, narrower where its
 * container is.
 * @param {string} url
 * @param {string} title */
export function embedCode(url, title) {
  return `<iframe src="${escapeHtml(url)}" title="${escapeHtml(title)}" width="640" height="400" style="border: 0; max-width: 100%" loading="lazy"></iframe>`;
}
