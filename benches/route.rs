//! Routes through waypoints (issue 17): a 20-waypoint route with free headings
//! (`route::plan`: dynamic programming over 36 headings per waypoint, then Brent per heading),
//! against the same route with every heading pointing at the next waypoint (20 + 1 Dubins legs,
//! no search) in the same run; and the same routes round obstacles (`route::plan_round`: a
//! safety circle of radius 40 m beside the middle of every third leg of the free route).
//!
//! Scenes: 8 seeded routes (`presets::busy_route`, as the browser's benchmark plans them), ρ =
//! 30 m, waypoints 150–400 m apart along a wandering line.
//!
//! Run: `CARGO_BUILD_JOBS=1 cargo bench --bench route`. After criterion's report it prints the
//! time per route and the length saved against pointing at the next waypoint.
//!
//! Figures (dev container, 2 shared cores, 2026-12-18, the `busy_route` scenes): 2.9 ms per
//! 20-waypoint route (target ≤ 5 ms native); 1.16 % shorter than pointing at the next
//! waypoint (547.2 m over the 8 routes). Round obstacles (7 circles per route): 58 ms per
//! route, 20× the free route in the same run, 257.5 m longer over the 8 routes; the search
//! prices each blocked leg by the planner's first answer, which dominates. (On the earlier
//! scenes, 2026-12-17: 2.8 ms; with 72 headings (5°) the same lengths in 9.5 ms; without the
//! lower-bound cut of the dynamic programme 37 ms.)

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{criterion_group, Criterion};
use glam::DVec2;
use veer::avoid::{Obstacles, Planner};
use veer::dubins;
use veer::geom::{Circle, Pose};
use veer::presets::{busy_route, ROUTE_RHO};
use veer::route::{self, Waypoint};

const WAYPOINTS: usize = 20;
const ROUTES: u64 = 8;
const RHO: f64 = ROUTE_RHO;

struct Scene {
    start: Pose,
    waypoints: Vec<Waypoint>,
    goal: Pose,
}

/// The scenes of the browser's benchmark too (`presets::busy_route`, seeds 1–8).
fn scenes() -> Vec<Scene> {
    (1..=ROUTES)
        .map(|seed| {
            let s = busy_route(seed, WAYPOINTS);
            let v = &s.vehicles[0];
            Scene {
                start: v.start.to_pose(),
                waypoints: v.route(),
                goal: v.goal.to_pose(),
            }
        })
        .collect()
}

fn plan_all(set: &[Scene]) -> f64 {
    set.iter()
        .map(|s| {
            route::plan(s.start, &s.waypoints, s.goal, RHO)
                .unwrap()
                .length()
        })
        .sum()
}

/// For each route, a safety circle of radius 40 m 20 m beside the middle of every third leg of
/// its free route: most of those legs must be flown round it.
fn obstacles(set: &[Scene]) -> Vec<Obstacles> {
    set.iter()
        .map(|s| {
            let free = route::plan(s.start, &s.waypoints, s.goal, RHO).unwrap();
            let circles: Vec<Circle> = free
                .legs
                .iter()
                .step_by(3)
                .map(|leg| {
                    let mid = leg.to_path().pose_at(0.5 * leg.length());
                    Circle {
                        center: mid.position + 20.0 * DVec2::from_angle(mid.heading).perp(),
                        radius: 40.0,
                    }
                })
                .collect();
            Obstacles::new(&circles).unwrap()
        })
        .collect()
}

/// The routes round `obstacles` (+∞ for one without a path).
fn round_all(set: &[Scene], obstacles: &[Obstacles]) -> f64 {
    let mut planner = Planner::new();
    set.iter()
        .zip(obstacles)
        .map(|(s, o)| {
            let r = route::plan_round(
                &mut planner,
                o,
                s.start,
                &s.waypoints,
                s.goal,
                RHO,
                Planner::plan,
            )
            .unwrap();
            r.avoidance
                .chosen_path()
                .map_or(f64::INFINITY, |p| p.length())
        })
        .sum()
}

/// The same routes with each heading pointing at the next stop.
fn pointing_all(set: &[Scene]) -> f64 {
    set.iter()
        .map(|s| {
            let mut poses = vec![s.start];
            for (k, w) in s.waypoints.iter().enumerate() {
                let next = s
                    .waypoints
                    .get(k + 1)
                    .map_or(s.goal.position, |n| n.position);
                let d = next - w.position;
                poses.push(Pose::new(w.position, d.y.atan2(d.x)));
            }
            poses.push(s.goal);
            poses
                .windows(2)
                .map(|w| dubins::shortest(w[0], w[1], RHO).unwrap().length())
                .sum::<f64>()
        })
        .sum()
}

fn bench(c: &mut Criterion) {
    let set = scenes();
    let mut group = c.benchmark_group("route_20_waypoints_8_routes");
    group.sample_size(10);
    group.bench_function("free_headings", |b| b.iter(|| plan_all(black_box(&set))));
    group.bench_function("pointing_at_the_next", |b| {
        b.iter(|| pointing_all(black_box(&set)))
    });
    let obs = obstacles(&set);
    group.bench_function("round_obstacles", |b| {
        b.iter(|| round_all(black_box(&set), &obs))
    });
    group.finish();
}

fn per_route(f: impl Fn() -> f64, budget: Duration) -> Duration {
    f();
    let t = Instant::now();
    let mut passes = 0u32;
    while t.elapsed() < budget || passes < 3 {
        black_box(f());
        passes += 1;
    }
    t.elapsed() / (passes * ROUTES as u32)
}

criterion_group!(benches, bench);

fn main() {
    benches();
    Criterion::default().configure_from_args().final_summary();
    let set = scenes();
    let budget = Duration::from_millis(2000);
    let (ours, naive) = (plan_all(&set), pointing_all(&set));
    let (t, base) = (
        per_route(|| plan_all(&set), budget),
        per_route(|| pointing_all(&set), budget),
    );
    let obs = obstacles(&set);
    let round = per_route(|| round_all(&set, &obs), budget);
    println!(
        "\nround obstacles (a circle beside every third leg): {:.3} ms per route ({:.1}x the free route), {:.1} m longer in total",
        round.as_secs_f64() * 1e3,
        round.as_secs_f64() / t.as_secs_f64(),
        round_all(&set, &obs) - ours
    );
    println!(
        "\nroute summary: {WAYPOINTS} free waypoints, {:.3} ms per route (pointing at the next: {:.4} ms, ratio {:.0}x); {:.1} m shorter in total over {ROUTES} routes ({:.2} %)",
        t.as_secs_f64() * 1e3,
        base.as_secs_f64() * 1e3,
        t.as_secs_f64() / base.as_secs_f64(),
        naive - ours,
        100.0 * (naive - ours) / naive
    );
}
