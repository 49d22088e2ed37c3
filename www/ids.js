// Ids on the canvas (issue 14): each obstacle's id above its safety circle, where it is at the
// time shown, and each UAV's by its icon (behind its start, where no path goes; in flight,
// below it), so
// that the words of the panel and of Explain ("o7", "uav2") can be found in the picture.
// Page text over the canvas, placed with the app's own projection (`App.worldToCss`).

/** How far a UAV's id is centred from its icon's centre (CSS px): clear of its glyph. */
export const UAV_OFFSET_PX = 30;

/** @typedef {import('./json').Scenario} Scenario */

/** `overlay`: the element over the canvas that holds the ids (`#ids`).
 * @param {import('./boot.js').App} app
 * @param {HTMLElement} overlay */
export function attachIds(app, overlay) {
  /** @type {{ revision: number, obstacles: Scenario['obstacles'], vehicles: Scenario['vehicles'] } | null} the scenario shown */
  let scene = null;
  /** @type {HTMLSpanElement[]} */
  const spans = [];

  /** @param {number} i */
  function span(i) {
    while (spans.length <= i) {
      const s = document.createElement('span');
      s.className = 'id';
      overlay.append(s);
      spans.push(s);
    }
    return spans[i];
  }

  /** The scene's objects, read again only where needed: the whole scenario after a completed
   * edit or a change of count; during a drag the one object moving, from the panel's selection
   * (reading a 200-obstacle scenario takes about 0.6 ms, too much for every frame).
   * @param {import('./json').Panel} p
   * @param {boolean} committed
   * @returns {NonNullable<typeof scene>} */
  function follow(p, committed) {
    if (scene?.revision === p.revision) return scene;
    const sel = p.selected;
    const counts = scene && scene.obstacles.length === p.obstacles && scene.vehicles.length === p.vehicles.length;
    if (scene && !committed && counts && sel) {
      if (sel.kind === 'obstacle') {
        const o = scene.obstacles[sel.index];
        const [vx, vy] = sel.velocity ?? [0, 0];
        Object.assign(o, { x: sel.x, y: sel.y, radius: sel.radius, margin: sel.margin, velocity: { x: vx, y: vy } });
      } else if (sel.kind === 'start') {
        const start = scene.vehicles[sel.index].start;
        scene.vehicles[sel.index].start = { ...start, x: sel.x, y: sel.y, heading: sel.heading ?? start.heading };
      }
      scene.revision = p.revision;
      return scene;
    }
    /** @type {Scenario} */
    const s = JSON.parse(app.scenarioJson());
    scene = { revision: p.revision, obstacles: s.obstacles, vehicles: s.vehicles };
    return scene;
  }

  /** Places the ids for panel state `p` (after every change, pan and zoom included;
   * `committed`: an edit completed, not a drag).
   * @param {import('./json').Panel} p
   * @param {boolean} [committed] */
  function update(p, committed = true) {
    const scene = follow(p, committed);
    const t = p.timeline?.time ?? 0;
    const placed = [];
    for (const o of scene.obstacles) {
      const v = o.velocity ?? { x: 0, y: 0 };
      // The top of the safety circle, where the obstacle is at time t.
      const [x, y] = app.worldToCss(o.x + v.x * t, o.y + v.y * t + o.radius + o.margin);
      placed.push({ text: o.id, x, y, kind: 'obstacle' });
    }
    scene.vehicles.forEach((v, i) => {
      const flying = p.timeline?.uavs?.[i];
      if (flying && t > 0) {
        // In flight: below the icon.
        const [x, y] = app.worldToCss(flying[0], flying[1]);
        placed.push({ text: v.id, x, y: y + UAV_OFFSET_PX, kind: 'uav' });
        return;
      }
      // At the start: behind the pose, where no path goes (every path leaves it forwards).
      const [x, y] = app.worldToCss(v.start.x, v.start.y);
      const h = (v.start.heading * Math.PI) / 180;
      placed.push({ text: v.id, x: x - UAV_OFFSET_PX * Math.cos(h), y: y + UAV_OFFSET_PX * Math.sin(h), kind: 'uav' });
    });
    placed.forEach((l, i) => {
      const s = span(i);
      s.textContent = l.text;
      s.dataset.kind = l.kind;
      s.style.transform = `translate(${l.x.toFixed(1)}px, ${l.y.toFixed(1)}px)`;
      s.hidden = false;
    });
    for (const s of spans.slice(placed.length)) s.hidden = true;
  }

  return {
    update,
    /** For tests: each id shown and its point (CSS px from the canvas's corner). */
    shown: () => spans.filter((s) => !s.hidden).map((s) => ({ text: s.textContent, kind: s.dataset.kind, transform: s.style.transform })),
  };
}
