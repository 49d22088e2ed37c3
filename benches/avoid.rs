//! Replan time of the obstacle-avoiding planner on random scenes of 1, 10, 100 and 1000
//! obstacles, and of the no-obstacle plan (the direct Dubins path through the same planner) in
//! the same run. One replan = rebuild the obstacle index + plan one vehicle, what the page does
//! on every pointer move.
//!
//! Scenes: obstacles at constant density, one per 400 m × 400 m on average (the field's side
//! grows as 400·√n m), safety radii 15–45 m, turn radius 30 m; the vehicle flies from the
//! middle of the left edge to the middle of the right edge, so the direct path crosses about
//! 0.2·√n obstacles. 16 scenes per size; each measurement plans all 16.
//!
//! Run: `CARGO_BUILD_JOBS=1 cargo bench --bench avoid` (the job limit avoids a link failure of
//! the cdylib + rlib on some machines). After criterion's report it prints a summary: time per
//! replan per size, the ratio to the no-obstacle plan, and the shortest planner
//! ([`Planner::plan`]: touching and free turns) against its first answer
//! ([`Planner::plan_first`]: the book's constructions and the tangent graph) in time and length,
//! measured side by side.

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{criterion_group, Criterion};
use glam::DVec2;
use veer::avoid::{Obstacles, Planner};
use veer::geom::{Circle, Pose};
use veer::random::SplitMix64;

const SIZES: [usize; 4] = [1, 10, 100, 1000];
const SCENES: usize = 16;
const RHO: f64 = 30.0;

struct Scene {
    start: Pose,
    goal: Pose,
    circles: Vec<Circle>,
}

/// Uniform in [0, 1).
fn rng(g: &mut SplitMix64) -> f64 {
    g.unit()
}

fn scenes(n: usize) -> Vec<Scene> {
    let mut seed = SplitMix64::new(0xA401D ^ n as u64);
    (0..SCENES)
        .map(|_| {
            let side = 400.0 * (n as f64).sqrt().max(2.0);
            let start = Pose::from_xy(0.0, side / 2.0, 0.0);
            let goal = Pose::from_xy(side, side / 2.0, 0.0);
            let mut circles = Vec::with_capacity(n);
            while circles.len() < n {
                let c = Circle::new(
                    DVec2::new(rng(&mut seed) * side, rng(&mut seed) * side),
                    15.0 + 30.0 * rng(&mut seed),
                );
                // Keep the start and goal (and their turn circles) clear.
                let clear = |p: DVec2| (p - c.center).length() > c.radius + 2.5 * RHO;
                if n == 1 {
                    // The one obstacle sits on the direct path.
                    circles.push(Circle::new(
                        DVec2::new(side * (0.3 + 0.4 * rng(&mut seed)), side / 2.0),
                        c.radius,
                    ));
                } else if clear(start.position) && clear(goal.position) {
                    circles.push(c);
                }
            }
            Scene {
                start,
                goal,
                circles,
            }
        })
        .collect()
}

/// Which planner a measurement runs.
#[derive(Clone, Copy, PartialEq)]
enum Which {
    /// [`Planner::plan`].
    Shortest,
    /// [`Planner::plan_first`].
    First,
}

fn replan_all(planner: &mut Planner, obstacles: &mut Obstacles, scenes: &[Scene]) -> f64 {
    replan_with(planner, obstacles, scenes, Which::Shortest)
}

/// Replans every scene; the sum of the chosen paths' lengths.
fn replan_with(
    planner: &mut Planner,
    obstacles: &mut Obstacles,
    scenes: &[Scene],
    which: Which,
) -> f64 {
    let mut total = 0.0;
    for s in scenes {
        obstacles.set(&s.circles).unwrap();
        let a = match which {
            Which::Shortest => planner.plan(obstacles, s.start, s.goal, RHO),
            Which::First => planner.plan_first(obstacles, s.start, s.goal, RHO),
        }
        .unwrap();
        total += a.chosen_path().map_or(0.0, |p| p.length());
    }
    total
}

fn no_obstacles(scenes: &[Scene]) -> Vec<Scene> {
    scenes
        .iter()
        .map(|s| Scene {
            start: s.start,
            goal: s.goal,
            circles: Vec::new(),
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("avoid_replan_16_scenes");
    let mut planner = Planner::new();
    let mut obstacles = Obstacles::default();
    let base = no_obstacles(&scenes(1));
    group.bench_function("no_obstacles", |b| {
        b.iter(|| replan_all(&mut planner, &mut obstacles, black_box(&base)))
    });
    for n in SIZES {
        let set = scenes(n);
        group.bench_function(format!("{n}_obstacles"), |b| {
            b.iter(|| replan_all(&mut planner, &mut obstacles, black_box(&set)))
        });
    }
    group.finish();
}

/// Mean time per replan over repeated passes of the scene set, for at least `budget`.
fn per_replan(scenes: &[Scene], budget: Duration) -> Duration {
    per_replan_with(scenes, budget, Which::Shortest)
}

/// [`per_replan`] of one planner.
fn per_replan_with(scenes: &[Scene], budget: Duration, which: Which) -> Duration {
    let mut planner = Planner::new();
    let mut obstacles = Obstacles::default();
    replan_with(&mut planner, &mut obstacles, scenes, which);
    let t = Instant::now();
    let mut passes = 0u32;
    while t.elapsed() < budget || passes < 3 {
        black_box(replan_with(&mut planner, &mut obstacles, scenes, which));
        passes += 1;
    }
    t.elapsed() / (passes * scenes.len() as u32)
}

fn summary() {
    let budget = Duration::from_millis(1500);
    let base = per_replan(&no_obstacles(&scenes(1)), budget);
    println!("\navoid summary (time per replan, ratio to the no-obstacle plan of {base:?}):");
    let mut prev = None;
    for n in SIZES {
        let set = scenes(n);
        let conflicts: usize = {
            let mut p = Planner::new();
            set.iter()
                .map(|s| {
                    let o = Obstacles::new(&s.circles).unwrap();
                    p.plan(&o, s.start, s.goal, RHO).unwrap().conflicts.len()
                })
                .sum()
        };
        let t = per_replan(&set, budget);
        let first = per_replan_with(&set, budget, Which::First);
        let mut p = Planner::new();
        let mut o = Obstacles::default();
        let (len, len_first) = (
            replan_with(&mut p, &mut o, &set, Which::Shortest),
            replan_with(&mut p, &mut o, &set, Which::First),
        );
        let growth = prev.map_or(String::new(), |p: Duration| {
            format!(
                ", x{:.1} from the previous size",
                t.as_secs_f64() / p.as_secs_f64()
            )
        });
        println!(
            "  {n:>5} obstacles: {:>9.3} ms per replan, {:>8.0}x the no-obstacle plan ({:.1} conflicts per scene){growth}",
            t.as_secs_f64() * 1e3,
            t.as_secs_f64() / base.as_secs_f64(),
            conflicts as f64 / SCENES as f64
        );
        println!(
            "         shortest vs first answer: {:.3} ms vs {:.3} ms per replan (x{:.2}), total length x{:.4}",
            t.as_secs_f64() * 1e3,
            first.as_secs_f64() * 1e3,
            t.as_secs_f64() / first.as_secs_f64(),
            len / len_first
        );
        prev = Some(t);
    }
}

criterion_group!(benches, bench);

fn main() {
    benches();
    Criterion::default().configure_from_args().final_summary();
    summary();
}
