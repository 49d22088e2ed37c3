//! Replan time in time (issue 7): 10 moving obstacles and 4 UAVs, and 100 moving obstacles and
//! 10 UAVs, planned in priority order with a minimum separation (`fleet::plan_fleet`), against
//! the static plan of the same scene (every obstacle frozen at t = 0, the same vehicles without
//! a speed, so each planned on its own) measured in the same run.
//!
//! Scenes: obstacles over a square field of side 400·√n m, safety radii 15–45 m, speeds
//! 5–25 m/s in random directions; vehicles (ρ = 30 m, 20 m/s) cross the field, alternately
//! west→east and east→west, at evenly spaced heights; separation 30 m. 8 scenes per size.
//!
//! Run: `CARGO_BUILD_JOBS=1 cargo bench --bench dynamic`. After criterion's report it prints
//! the time per replan (all vehicles of one scene) and the ratio to the static plan.
//!
//! Figures (dev container, 2 shared cores, release profile): 10 moving / 4 UAVs 0.198 ms per
//! replan in time vs 0.058 ms static (3.4×); 100 moving / 10 UAVs 13.0 ms vs 3.9 ms (3.3×);
//! every UAV planned, no residual conflicts.

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{criterion_group, Criterion};
use glam::DVec2;
use veer::fleet::{plan_fleet, FleetObstacle, FleetVehicle};
use veer::geom::{Circle, Pose};

const SIZES: [(usize, usize); 2] = [(10, 4), (100, 10)];
const SCENES: usize = 8;
const RHO: f64 = 30.0;
const SPEED: f64 = 20.0;
const SEPARATION: f64 = 30.0;

struct Scene {
    obstacles: Vec<FleetObstacle>,
    vehicles: Vec<FleetVehicle>,
}

fn rng(seed: &mut u64) -> f64 {
    *seed = seed.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *seed;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
}

fn scenes(n: usize, uavs: usize) -> Vec<Scene> {
    let mut seed = 0xD1A ^ (n as u64) << 8 ^ uavs as u64;
    (0..SCENES)
        .map(|_| {
            let side = 400.0 * (n as f64).sqrt().max(2.0);
            let vehicles: Vec<FleetVehicle> = (0..uavs)
                .map(|i| {
                    let y = side * (i as f64 + 0.5) / uavs as f64;
                    let (a, b) = (Pose::from_xy(0.0, y, 0.0), Pose::from_xy(side, y, 0.0));
                    let (start, goal) = if i % 2 == 0 {
                        (a, b)
                    } else {
                        (
                            Pose::new(b.position, std::f64::consts::PI),
                            Pose::new(a.position, std::f64::consts::PI),
                        )
                    };
                    FleetVehicle {
                        start,
                        goal,
                        rho: RHO,
                        speed: Some(SPEED),
                    }
                })
                .collect();
            let mut obstacles = Vec::with_capacity(n);
            while obstacles.len() < n {
                let c = Circle::new(
                    DVec2::new(rng(&mut seed) * side, rng(&mut seed) * side),
                    15.0 + 30.0 * rng(&mut seed),
                );
                let dir = std::f64::consts::TAU * rng(&mut seed);
                let v = (5.0 + 20.0 * rng(&mut seed)) * DVec2::new(dir.cos(), dir.sin());
                let clear = |p: DVec2| (p - c.center).length() > c.radius + 2.5 * RHO;
                if vehicles
                    .iter()
                    .all(|u| clear(u.start.position) && clear(u.goal.position))
                {
                    obstacles.push(FleetObstacle {
                        circle: c,
                        velocity: v,
                    });
                }
            }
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
            .map(|v| FleetVehicle { speed: None, ..*v })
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
            u * SCENES
        );
    }
}

criterion_group!(benches, bench);

fn main() {
    benches();
    Criterion::default().configure_from_args().final_summary();
    summary();
}
