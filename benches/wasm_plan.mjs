// Planning time of extras wasm builds in Node (V8, as the page's planning worker runs them),
// side by side: `node benches/wasm_plan.mjs DIR [DIR ...]`, each DIR an extras build's
// wasm-bindgen output (`www/pkg/extras` after `cargo xtask build`, or a copy of an earlier
// one). The scenes are bench.test.mjs's: every preset in time, busy_traffic(10, 4) and
// (100, 10), seeds 1–8. Every build plans every scene in turn, round after round, so that the
// machine's noise falls on all of them alike; the builds' modules are warmed up first (V8
// compiles wasm in tiers). Prints whether every build plans every scene as the first does (the
// plan JSON and the app's numbers, bit for bit), then p50 and p95 per build and scene set, and
// each build's ratio to the first. What it measures is `plan()` in the extras (scenario JSON
// in, the app's numbers and the plan JSON out), without the worker's messages.
import { readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const dirs = process.argv.slice(2);
if (dirs.length === 0) {
  console.error('usage: node benches/wasm_plan.mjs DIR [DIR ...]');
  process.exit(2);
}
const ROUNDS = Number(process.env.ROUNDS ?? 8);

const builds = [];
for (const dir of dirs) {
  const m = await import(pathToFileURL(resolve(dir, 'veer.js')).href + `?${builds.length}`);
  m.initSync({ module: readFileSync(join(dir, 'veer_bg.wasm')) });
  builds.push({ dir, m });
}

const first = builds[0].m;
const timed = (json) => {
  const s = JSON.parse(json);
  return s.vehicles.length > 1 || s.obstacles.some((o) => o.velocity && (o.velocity.x || o.velocity.y));
};
const presets = JSON.parse(first.presets())
  .map((p) => first.preset(p.id, 1))
  .filter(timed);
const traffic = (movers, uavs) => Array.from({ length: 8 }, (_, k) => first.busyTraffic(k + 1, movers, uavs));
const sets = [
  [`${presets.length} presets in time`, presets],
  ['busy_traffic(10, 4)', traffic(10, 4)],
  ['busy_traffic(100, 10)', traffic(100, 10)],
];

const plan = (m, json) => {
  const t0 = performance.now();
  try {
    m.plan(json).free();
  } catch {
    // A scene refused whole is timed all the same.
  }
  return performance.now() - t0;
};

// What each build plans, the plan JSON and the app's numbers (or the refusal), compared with the
// first build's: a build meant to be faster only must plan the same, bit for bit.
const answer = (m, json) => {
  try {
    const p = m.plan(json);
    // Parsed and written again: the same numbers read the same, however the build spaced them.
    const out = `${JSON.stringify(JSON.parse(p.json))}\n${p.wire.join(',')}`;
    p.free();
    return out;
  } catch (e) {
    return `refused: ${e}`;
  }
};
const firstAnswers = sets.map(([, scenes]) => scenes.map((s) => answer(first, s)));
for (const b of builds.slice(1)) {
  const differ = sets.flatMap(([name, scenes], k) =>
    scenes.flatMap((s, j) => (answer(b.m, s) === firstAnswers[k][j] ? [] : [`${name} #${j + 1}`])));
  const total = sets.reduce((n, [, scenes]) => n + scenes.length, 0);
  console.log(differ.length === 0
    ? `${b.dir}: the same plans as the first build in all ${total} scenes`
    : `${b.dir}: plans differ from the first build's in ${differ.length} of ${total} scenes: ${differ.join(', ')}`);
}

// Warm-up: every build plans every scene twice.
for (const b of builds) for (const [, scenes] of sets) for (let r = 0; r < 2; r += 1) for (const s of scenes) plan(b.m, s);

const times = builds.map(() => sets.map(() => []));
for (let r = 0; r < ROUNDS; r += 1) {
  sets.forEach(([, scenes], k) => {
    for (const s of scenes) {
      builds.forEach((b, i) => times[i][k].push(plan(b.m, s)));
    }
  });
}

const pct = (v, p) => {
  const s = [...v].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor((p / 100) * s.length))];
};
const sum = (v) => v.reduce((a, b) => a + b, 0);
sets.forEach(([name], k) => {
  console.log(`${name} (${times[0][k].length} plans per build):`);
  builds.forEach((b, i) => {
    const t = times[i][k];
    const ratio = sum(t) / sum(times[0][k]);
    console.log(`  ${b.dir}: p50 ${pct(t, 50).toFixed(2)} ms, p95 ${pct(t, 95).toFixed(2)} ms, total ${ratio.toFixed(3)}× the first`);
  });
});
