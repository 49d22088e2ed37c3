// The embed (embed.html; options: docs/formats.md, "Embed links"): the canvas with the result
// in one line, and as its query asks the timeline and Explain's Back/Next, for course pages and
// slides. Framed by any origin (the header allows it: README, "Embedding"), it reads nothing
// from the page round it, requests nothing from any other origin and stores nothing (no local
// storage: the scene is the link's, or the default). Read-only (`edit=0`), pointer and wheel
// never reach the app: the page round it scrolls, nothing moves.
import { boot } from './boot.js';
import { $, fmt, linkOf, message } from './dom.js';
import { readOptions } from './embedding.js';
import { attachExplain } from './explain.js';
import { attachIds } from './ids.js';
import { attachKeys } from './keys.js';
import { createPlanner } from './planner.js';
import { attachPlanned } from './planned.js';
import { attachTimeline } from './timeline.js';
import { followLink, keepLabelsInside, observeSize, openLink, panelOf, placeFault, resultOf, setView, showLayers } from './view.js';

/** @typedef {ReturnType<typeof resultOf>} Result */

const result = $('result');

/** The chosen paths of `result` (view.js's `resultOf`) in one line, short enough for 400 CSS
 * px (the reasons and clearances are the line's title); a vehicle without a path: why not.
 * @param {Result} result */
function oneLine({ many, vehicles, errors }) {
  const parts = vehicles.map((v) => {
    const path = v.paths.find((x) => x.chosen);
    if (!path) return null;
    const name = path.name === 'shortest' ? `shortest (${path.side})` : path.name;
    return `${many ? `${v.id} ` : ''}${name}: ${path.word}, ${fmt(path.length)} m`;
  });
  return [...parts.filter(Boolean), ...errors].join(' · ') || 'Nothing to plan.';
}

/** The chosen paths' least clearances, in words.
 * @param {Result} result */
function clearances({ many, vehicles }) {
  return vehicles
    .flatMap((v) => {
      const c = v.paths.find((x) => x.chosen)?.min_clearance;
      return c === undefined || c === null ? [] : [`${many ? `${v.id}: ` : ''}least clearance ${fmt(c)} m.`];
    })
    .join(' ');
}

/** The embed round the running app, as `options` (the link's query) ask.
 * @param {import('./boot.js').App} app
 * @param {import('./embedding.js').EmbedOptions} options */
function attachEmbed(app, options) {
  const canvas = $('view', HTMLCanvasElement);
  /** @type {string | null} shown instead of the result until the next edit: a link that did not open */
  let note = null;
  try {
    openLink(app);
  } catch (e) {
    note = message(e);
  }
  if (options.layers) showLayers(app, options.layers);
  // The view the link asks for (at least that rectangle), at every size of the frame.
  const showView = () => {
    if (options.view) setView(app, options.view);
  };
  showView();
  for (const p of options.problems) console.warn(`veer embed: ignored ${p}`);

  if (!options.editable) {
    // Read-only: no pointer or wheel event reaches the canvas (the app's listeners are on it).
    document.body.classList.add('read-only');
    for (const type of ['pointerdown', 'pointermove', 'pointerup', 'pointercancel', 'pointerleave', 'wheel']) {
      $('stage').addEventListener(type, (e) => e.stopPropagation(), { capture: true });
    }
    // Nothing to do on it with keys: out of the Tab order, described by its label alone.
    canvas.removeAttribute('tabindex');
    canvas.removeAttribute('aria-describedby');
  }

  let status = ''; // the planner's message, if any
  const planner = createPlanner();
  const planned = attachPlanned(app, planner, {
    onStatus: (text) => { status = text; },
    onBusy: () => show(panelOf(app)),
  });
  const timeline = attachTimeline(app, planned, { controls: options.timeline });
  const ids = attachIds(app, $('ids'));
  const explain = attachExplain(app, {
    onClose: () => canvas.focus({ preventScroll: true }),
    explain: (scenario) => planner.call('explain', scenario),
    seek: (t) => timeline.seek(t),
  });
  $('explain-open').hidden = options.explain === null;
  let explainDue = options.explain; // opened once the first plan has landed (its steps are final)
  let autoplayDue = options.autoplay;

  /** @type {import('./view.js').Attempt} */
  function attempt(f) {
    try {
      f();
      note = null;
    } catch (e) {
      note = message(e);
      refresh(false);
    }
  }

  let changes = 0; // committed changes seen (the first: the scene opened)
  /** @param {boolean} committed */
  function refresh(committed) {
    const p = panelOf(app);
    planned.update(p, committed);
    if (committed && changes++ > 0) note = null;
    if (committed) $('open-app', HTMLAnchorElement).href = `./#${linkOf(app.scenarioJson())}`;
    show(p);
  }

  /** The result line, the fault, the timeline and Explain for panel state `p`; Explain opened
   * and the timeline played once planned, where the query asks.
   * @param {import('./json').Panel} p */
  function show(p) {
    const taken = p.whole ? null : planned.of(p.revision);
    const inTime = p.whole ? planned.of(p.whole.planned_revision) : null;
    const r = resultOf(p, taken, inTime);
    const arrival = r.together && inTime?.plan.arrival ? `together at T = ${fmt(inTime.plan.arrival.time, 1)} s` : null;
    const line = note ?? [oneLine(r), arrival, status].filter(Boolean).join(' · ');
    // (Set only when it changes: a live region set anew is read anew, every frame of a timeline.)
    if (result.textContent !== line) result.textContent = line;
    result.title = [...r.reasons, clearances(r)].join(' ');
    placeFault($('fault'), canvas, r.fault);
    timeline.update(p);
    ids.update(p);
    explain.update();
    if (explainDue !== null && planned.idle()) {
      const step = explainDue;
      explainDue = null;
      explain.open(step - 1);
    }
    if (autoplayDue && p.timeline && p.timeline.planned_revision === p.revision) autoplayDue = !timeline.play();
  }

  attachKeys(app, canvas, { explain, timeline, attempt, editable: options.editable });
  followLink(app, attempt);
  observeSize(app, canvas, showView);
  app.onChange(refresh);
  refresh(true);
  // For tests and the console, as the app's page has them.
  window.veerTimeline = timeline;
  window.veerPlanned = planned;
  window.veerExplain = explain;
  window.veerIds = ids;
  // Grid labels cut off at the canvas's edge shifted inside, as in the app.
  keepLabelsInside($('labels'));
  window.veerLinkOf = linkOf;
  window.veerEmbed = options;
}

async function main() {
  const options = readOptions(location.search);
  const { app, build } = await boot();
  window.veer = app;
  window.veerBuild = build;
  attachEmbed(app, options);
}

main().catch((e) => {
  const error = $('error');
  error.textContent = `veer could not start: ${message(e)}`;
  error.hidden = false;
  result.textContent = 'Not running';
  console.error(e);
});
