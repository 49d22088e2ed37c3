// Small helpers the page's scripts share.

/** The element with id `id`. */
export const $ = (id) => document.getElementById(id);

/** An error's message (or the thrown value as text). */
export function message(e) {
  return e instanceof Error ? e.message : String(e);
}

/** `x` with `digits` decimals; ∞ for a missing value (an infinite clearance is null in JSON). */
export function fmt(x, digits = 1) {
  return x === null || x === undefined ? '∞' : Number(x).toFixed(digits);
}

/** Saves `blob` as a file called `name` (the browser's download). */
export function download(blob, name) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 10_000);
}
