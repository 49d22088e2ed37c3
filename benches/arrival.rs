//! Simultaneous arrival (issue 17): 4 UAVs among 10 moving obstacles arriving together
//! (`arrival::plan_together`: the fleet plan at top speed, then every path stretched and
//! checked in time), against the plan in time of the same scene on each UAV's own clock
//! (`fleet::plan_fleet`) measured in the same run. Target: ≤ 3 ms per scene natively.
//!
//! Scenes: `presets::busy_traffic(seed, 10, 4)` (see `benches/dynamic.rs`), seeds 1–8, with
//! `"arrival": {"together": true}` (speeds fixed at 20 m/s: no speed range, so every UAV but
//! the latest is stretched by its path).
//!
//! Run: `CARGO_BUILD_JOBS=1 cargo bench --bench arrival`. After criterion's report it prints
//! the time per plan of one scene, the ratio to the plan on own clocks, and the methods used.
//!
//! Figures (dev container, 2 shared cores, release profile, seeds 1–8; 2026-12-18): 1.69 ms
//! per scene arriving together against 0.97 ms on own clocks (1.7×; 2026-12-17: 2.33 against
//! 1.51 ms); 7 of 8 scenes planned (one refused: no stretch safe), stretches by speed 13,
//! waypoint 15. In the browser's planning worker (`tests/e2e/bench.test.mjs`) p95 2.1 ms.

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{criterion_group, Criterion};
use veer::arrival::{plan_together, Method, TeamVehicle};
use veer::fleet::{plan_fleet, FleetObstacle, FleetVehicle};
use veer::presets::{busy_traffic, TRAFFIC_UAV};

const SCENES: u64 = 8;
const SEPARATION: f64 = TRAFFIC_UAV.2;

struct Scene {
    obstacles: Vec<FleetObstacle>,
    vehicles: Vec<FleetVehicle>,
    team: Vec<TeamVehicle>,
}

fn scenes() -> Vec<Scene> {
    (1..=SCENES)
        .map(|seed| {
            let (obstacles, vehicles) = busy_traffic(seed, 10, 4).fleet_inputs();
            let team = vehicles
                .iter()
                .map(|vehicle| {
                    let speed = vehicle.speed.unwrap_or(TRAFFIC_UAV.1);
                    TeamVehicle {
                        vehicle: vehicle.clone(),
                        min_speed: speed,
                        max_speed: speed,
                    }
                })
                .collect();
            Scene {
                obstacles,
                vehicles,
                team,
            }
        })
        .collect()
}

/// Plans every scene to arrive together; how many did.
fn together_all(scenes: &[Scene]) -> usize {
    scenes
        .iter()
        .filter(|s| plan_together(&s.obstacles, &s.team, SEPARATION, None).is_ok())
        .count()
}

fn apart_all(scenes: &[Scene]) -> usize {
    scenes
        .iter()
        .map(|s| {
            plan_fleet(&s.obstacles, &s.vehicles, SEPARATION)
                .unwrap()
                .vehicles
                .len()
        })
        .sum()
}

fn bench(c: &mut Criterion) {
    let set = scenes();
    let mut group = c.benchmark_group("arrival_8_scenes");
    group.sample_size(10);
    group.bench_function("10_moving_4_uavs_together", |b| {
        b.iter(|| together_all(black_box(&set)))
    });
    group.bench_function("10_moving_4_uavs_own_clocks", |b| {
        b.iter(|| apart_all(black_box(&set)))
    });
    group.finish();
}

fn per_scene(scenes: &[Scene], f: fn(&[Scene]) -> usize, budget: Duration) -> Duration {
    f(scenes);
    let t = Instant::now();
    let mut passes = 0u32;
    while t.elapsed() < budget || passes < 3 {
        black_box(f(scenes));
        passes += 1;
    }
    t.elapsed() / (passes * scenes.len() as u32)
}

fn summary() {
    let budget = Duration::from_millis(2000);
    let set = scenes();
    let planned = together_all(&set);
    let (t, base) = (
        per_scene(&set, together_all, budget),
        per_scene(&set, apart_all, budget),
    );
    let mut methods = [0usize; 4];
    for s in &set {
        if let Ok(out) = plan_together(&s.obstacles, &s.team, SEPARATION, None) {
            for st in &out.stretches {
                methods[match st.method {
                    Method::Speed => 0,
                    Method::Radius => 1,
                    Method::Loiter => 2,
                    Method::Waypoint => 3,
                }] += 1;
            }
        }
    }
    println!(
        "\narrival summary: 10 moving obstacles, 4 UAVs: {:.3} ms per scene arriving together, \
         {:.3} ms on own clocks, ratio {:.1}x ({planned}/{SCENES} scenes planned; methods: \
         speed {}, radius {}, loiter {}, waypoint {})",
        t.as_secs_f64() * 1e3,
        base.as_secs_f64() * 1e3,
        t.as_secs_f64() / base.as_secs_f64(),
        methods[0],
        methods[1],
        methods[2],
        methods[3]
    );
}

criterion_group!(benches, bench);

fn main() {
    benches();
    Criterion::default().configure_from_args().final_summary();
    summary();
}
