// Small helpers the page's scripts share.

/**
 * The element with id `id`, of class `type` (HTMLElement where not named); throws where the
 * page has none, which is a mistake in the page, not the user's.
 * @template {Element} [T=HTMLElement]
 * @param {string} id
 * @param {{ new (): T, prototype: T }} [type]
 * @returns {T}
 */
export function $(id, type) {
  const el = maybe(id, type);
  if (!el) throw new Error(`the page has no #${id} (${(type ?? HTMLElement).name})`);
  return el;
}

/**
 * The element with id `id` of class `type`, or null where the page has none (the embed lacks
 * the app's panel).
 * @template {Element} [T=HTMLElement]
 * @param {string} id
 * @param {{ new (): T, prototype: T }} [type]
 * @returns {T | null}
 */
export function maybe(id, type) {
  const el = document.getElementById(id);
  const want = type ?? HTMLElement;
  return el instanceof want ? /** @type {T} */ (/** @type {unknown} */ (el)) : null;
}

/** @type {WeakMap<Element, string>} */
const shownRows = new WeakMap();

/** Puts `rows` (elements) in `parent` in place of its children, unless they are the same
 * markup: a panel refreshed every frame then leaves the page's layout alone.
 * @param {Element} parent
 * @param {Element[]} rows */
export function setRows(parent, rows) {
  const markup = rows.map((r) => r.outerHTML).join('');
  if (shownRows.get(parent) === markup) return;
  shownRows.set(parent, markup);
  parent.replaceChildren(...rows);
}

/** An error's message (or the thrown value as text).
 * @param {unknown} e */
export function message(e) {
  return e instanceof Error ? e.message : String(e);
}

/** `x` with `digits` decimals; ∞ for a missing value (an infinite clearance is null in JSON).
 * @param {number | null | undefined} x
 * @param {number} [digits] */
export function fmt(x, digits = 1) {
  return x === null || x === undefined ? '∞' : Number(x).toFixed(digits);
}

/** Saves `blob` as a file called `name` (the browser's download).
 * @param {Blob} blob
 * @param {string} name */
export function download(blob, name) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 10_000);
}

/** The scene link of `json`, the scenario as `App.scenarioJson()` writes it: `v1.` and the
 * compact JSON in base64url without padding, byte for byte what `share::encode` writes
 * (docs/formats.md, "Scene links"): serde_json's pretty JSON differs from its compact JSON only
 * by whitespace outside strings, which is left out here.
 * @param {string} json
 * @returns {string} */
export function linkOf(json) {
  const parts = [];
  let from = 0;
  let inString = false;
  for (let i = 0; i < json.length; i += 1) {
    const c = json.charCodeAt(i);
    if (inString) {
      if (c === 0x5c) i += 1; // a backslash escapes the next character
      else if (c === 0x22) inString = false;
    } else if (c === 0x22) {
      inString = true;
    } else if (c === 0x20 || c === 0x0a || c === 0x0d || c === 0x09) {
      parts.push(json.slice(from, i));
      from = i + 1;
    }
  }
  parts.push(json.slice(from));
  const bytes = new TextEncoder().encode(parts.join(''));
  let binary = '';
  for (let i = 0; i < bytes.length; i += 0x8000) {
    binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  }
  return `v1.${btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '')}`;
}
