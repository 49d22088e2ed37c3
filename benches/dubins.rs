//! Shortest-path query time, veer against the `dubins_paths` crate, on the same 10⁴ random
//! queries (tests/common: ρ in [5, 50], goal within 10ρ of the start, headings uniform), side
//! by side in one group. Run: `cargo bench --bench dubins`; each measurement is one pass over
//! all 10⁴ queries, so time / 10⁴ is the time per query. Both timed loops only set up the query
//! and take the shortest path's length: neither allocates (`to_path` is not timed).
//!
//! Measured on the shared 2-core VM (noisy; pairs from one run, the quietest of several):
//! veer/crate 1.14/2.54 ms (0.45×) at opt-level "z" (the wasm's), 1.16/2.57 ms (0.45×) at
//! opt-level 3 (the native release profile since; both crates get the same profile). Before the inlined atan2 and the shorter bound
//! chains, 1.35/2.56 ms (0.53×) and 1.32/2.57 ms (0.51×); before the bounds-first `shortest`,
//! 0.98× and 0.82×. Instruction counts under callgrind, which do not depend on the noise: 1132
//! against 2522 per query (0.45×; 1388 before).

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use dubins_paths::f64::{DubinsPath, PosRot};
use veer::dubins::Dubins;
use veer::geom::Pose;

#[path = "../tests/common/mod.rs"]
mod common;

const N: usize = 10_000;

fn queries() -> Vec<(Pose, Pose, f64)> {
    let mut rng = common::Rng::new(0xBE7C);
    (0..N).map(|_| common::random_query(&mut rng)).collect()
}

fn shortest(c: &mut Criterion) {
    let ours = queries();
    let theirs: Vec<(PosRot, PosRot, f64)> = ours
        .iter()
        .map(|(a, b, rho)| {
            (
                PosRot::from_floats(a.position.x, a.position.y, a.heading),
                PosRot::from_floats(b.position.x, b.position.y, b.heading),
                *rho,
            )
        })
        .collect();
    let mut group = c.benchmark_group("shortest_10k");
    group.throughput(Throughput::Elements(N as u64));
    group.bench_function("veer", |b| {
        b.iter(|| {
            let mut total = 0.0;
            for (start, goal, rho) in black_box(&ours) {
                if let Ok(d) = Dubins::new(*start, *goal, *rho) {
                    total += d.shortest().length();
                }
            }
            total
        })
    });
    group.bench_function("dubins_paths", |b| {
        b.iter(|| {
            let mut total = 0.0;
            for (start, goal, rho) in black_box(&theirs) {
                if let Ok(p) = DubinsPath::shortest_from(*start, *goal, *rho) {
                    total += p.length();
                }
            }
            total
        })
    });
    group.finish();
}

criterion_group!(benches, shortest);
criterion_main!(benches);
