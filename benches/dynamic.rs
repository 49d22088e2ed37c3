//! Replan time in time (issue 7): 10 moving obstacles and 4 UAVs, and 100 moving obstacles and
//! 10 UAVs, planned in priority order with a minimum separation (`fleet::plan_fleet`), against
//! the static plan of the same scene (every obstacle frozen at t = 0, the same vehicles without
//! a speed, so each planned on its own) measured in the same run.
//!
//! Scenes: `presets::busy_traffic` (obstacles over a square field of side 400·√n m, safety
//! radii 15–45 m, speeds 5–25 m/s in random directions; vehicles with ρ = 30 m at 20 m/s
//! crossing the field, alternately west→east and east→west; separation 30 m), seeds 1–8. The
//! browser runs the same scenes through the extras wasm (`tests/e2e/bench.test.mjs`).
//!
//! Run: `CARGO_BUILD_JOBS=1 cargo bench --bench dynamic`. After criterion's report it prints
//! the time per replan (all vehicles of one scene) and the ratio to the static plan.
//!
//! Figures (dev container, 2 shared cores, release profile, busy_traffic seeds 1–8; 2026-12-17,
//! with the shortest paths — touching and free turns — in both plans): 10 moving / 4 UAVs
//! 1.9 ms per replan in time vs 0.89 ms static (2.2×); 100 moving / 10 UAVs 33 ms vs 14 ms
//! (2.4×); every UAV planned, no residual conflicts. In the browser's planning worker (extras
//! wasm, veer at opt-level 3, scenario JSON in and out; `tests/e2e/bench.test.mjs`): p50 1.1 ms
//! and 30 ms, p95 14–16 ms and 54 ms.
//!
//! 2026-12-18, side by side in one run (this bench built at 53a4fe9 and at fc802b3, run in
//! turn, twice): the shortest search's exact savings (contacts inside other circles left out,
//! what is learnt of a pose's arcs kept for all its legs) take 10 moving / 4 UAVs to 0.50–0.51×
//! the time and 100 moving / 10 UAVs to 0.73–0.75× (static plans 0.83×), the plans bit for bit
//! the same; in Node, `benches/wasm_plan.mjs`: presets in time 0.46×, (10, 4) 0.61×,
//! (100, 10) 0.80× in total.
//!
//! 2026-12-18, issue 16's ratio: this bench built at 383767e (the code when the issue was filed;
//! the 6.7 ms it quotes is this doc's figure of 2026-12-13, before the shortest paths), at
//! b374f53 and at 8e77b64, run in turn five times, `--bench 100_moving_10_uavs_timed`: 100
//! moving / 10 UAVs per replan (the summary's figure) 32.5–36.8, 28.5–32.5 and 13.4–19.8 ms, so
//! 0.41× the code of the issue (0.406–0.418 in four runs, 0.54 in one) and 0.47× b374f53;
//! criterion's means gave 0.32–0.50×. The plans are not 383767e's where the shortest paths in
//! time (b374f53's step) found shorter ones; since f408d5c they are pinned bit for bit
//! (`tests/plan_identity.rs`).

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{criterion_group, Criterion};
use glam::DVec2;
use veer::fleet::{plan_fleet, FleetObstacle, FleetVehicle};
use veer::presets::{busy_traffic, TRAFFIC_UAV};

const SIZES: [(usize, usize); 2] = [(10, 4), (100, 10)];
const SCENES: u64 = 8;
const SEPARATION: f64 = TRAFFIC_UAV.2;

struct Scene {
    obstacles: Vec<FleetObstacle>,
    vehicles: Vec<FleetVehicle>,
}

fn scenes(n: usize, uavs: usize) -> Vec<Scene> {
    (1..=SCENES)
        .map(|seed| {
            let (obstacles, vehicles) = busy_traffic(seed, n, uavs).fleet_inputs();
            Scene {
                obstacles,
                vehicles,
            }
        })
        .collect()
}

/// The same scene planned statically: obstacles frozen at t = 0, vehicles untimed.
fn frozen(s: &Scene) -> Scene {
    Scene {
        obstacles: s
            .obstacles
            .iter()
            .map(|o| FleetObstacle {
                circle: o.circle,
                velocity: DVec2::ZERO,
            })
            .collect(),
        vehicles: s
            .vehicles
            .iter()
            .map(|v| FleetVehicle {
                speed: None,
                ..v.clone()
            })
            .collect(),
    }
}

fn replan_all(scenes: &[Scene]) -> usize {
    scenes
        .iter()
        .map(|s| {
            let f = plan_fleet(&s.obstacles, &s.vehicles, SEPARATION).unwrap();
            f.vehicles.iter().filter(|e| e.path().is_some()).count()
        })
        .sum()
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("dynamic_replan_8_scenes");
    group.sample_size(10);
    for (n, u) in SIZES {
        let set = scenes(n, u);
        let fixed: Vec<Scene> = set.iter().map(frozen).collect();
        group.bench_function(format!("{n}_moving_{u}_uavs_timed"), |b| {
            b.iter(|| replan_all(black_box(&set)))
        });
        group.bench_function(format!("{n}_moving_{u}_uavs_static"), |b| {
            b.iter(|| replan_all(black_box(&fixed)))
        });
    }
    group.finish();
}

fn per_replan(scenes: &[Scene], budget: Duration) -> Duration {
    replan_all(scenes);
    let t = Instant::now();
    let mut passes = 0u32;
    while t.elapsed() < budget || passes < 3 {
        black_box(replan_all(scenes));
        passes += 1;
    }
    t.elapsed() / (passes * scenes.len() as u32)
}

fn summary() {
    let budget = Duration::from_millis(2000);
    println!("\ndynamic summary (time per replan of one scene, all its UAVs):");
    for (n, u) in SIZES {
        let set = scenes(n, u);
        let fixed: Vec<Scene> = set.iter().map(frozen).collect();
        let planned = replan_all(&set);
        let (t, base) = (per_replan(&set, budget), per_replan(&fixed, budget));
        let residual: usize = set
            .iter()
            .map(|s| {
                plan_fleet(&s.obstacles, &s.vehicles, SEPARATION)
                    .unwrap()
                    .vehicles
                    .iter()
                    .map(|e| e.residual.len())
                    .sum::<usize>()
            })
            .sum();
        println!(
            "  {n:>4} moving obstacles, {u:>2} UAVs: {:>9.3} ms per replan in time, static plan {:>8.3} ms, ratio {:>6.1}x ({planned}/{} UAVs with a path, {residual} residual pair entries)",
            t.as_secs_f64() * 1e3,
            base.as_secs_f64() * 1e3,
            t.as_secs_f64() / base.as_secs_f64(),
            u * SCENES as usize
        );
    }
}

criterion_group!(benches, bench);

fn main() {
    benches();
    Criterion::default().configure_from_args().final_summary();
    summary();
}
