#![cfg(not(target_arch = "wasm32"))]
//! The fast `Dubins::shortest` (bounds without atan2, then only the likely winner computed
//! exactly) against the brute force: every word computed exactly (`Dubins::all`), the least
//! t + p + q taken, ties to the earlier word of `Word::ALL`. On 10⁶ queries: random ones, ones
//! re-planned from a point of their own shortest path (turns of exactly 0 ≡ 2π, coincident
//! circles), and ones built to sit on the boundaries the bounds must get right (circles touching
//! or 4ρ apart, equal or opposite headings, the line along a heading), nudged by up to 1e-9.

mod common;

use std::f64::consts::{PI, TAU};

use common::{random_query, scale, Rng};
use veer::dubins::{Dubins, DubinsPath, Word};
use veer::geom::Pose;

const N: usize = 1_000_000;

/// The brute force: the first word of least t + p + q (in units of ρ, as `shortest` compares).
fn brute_force(d: &Dubins) -> DubinsPath {
    let mut best: Option<DubinsPath> = None;
    for p in d.all().into_iter().flatten() {
        let len: f64 = p.params().iter().sum();
        if best.is_none_or(|b| len < b.params().iter().sum()) {
            best = Some(p);
        }
    }
    best.expect("LSL and RSR always exist")
}

/// A pose whose turn circle `turn` (1: left, −1: right) has its centre at `centre`.
fn pose_on_circle(centre: [f64; 2], heading: f64, rho: f64, turn: f64) -> Pose {
    let left = [-heading.sin(), heading.cos()];
    Pose::from_xy(
        centre[0] - turn * rho * left[0],
        centre[1] - turn * rho * left[1],
        heading,
    )
}

/// A query on a boundary: the goal's circle `dist`·ρ from the start's (for turns σ₀, σ₁), or
/// equal/opposite headings, or the goal straight along the start heading; then nudged.
fn boundary_query(rng: &mut Rng, kind: usize) -> (Pose, Pose, f64) {
    let rho = rng.range(0.5, 60.0);
    let start = Pose::from_xy(
        rng.range(-300.0, 300.0),
        rng.range(-300.0, 300.0),
        rng.range(-TAU, 2.0 * TAU),
    );
    let nudge = |rng: &mut Rng| {
        let e = [0.0, 1e-15, 1e-12, 1e-9][(rng.next_u64() % 4) as usize];
        rng.range(-e, e)
    };
    let sign = |rng: &mut Rng| {
        if rng.next_u64().is_multiple_of(2) {
            1.0
        } else {
            -1.0
        }
    };
    let (s0, s1) = (sign(rng), sign(rng));
    let left0 = [-start.heading.sin(), start.heading.cos()];
    let c0 = [
        start.position.x + s0 * rho * left0[0],
        start.position.y + s0 * rho * left0[1],
    ];
    let goal = match kind % 4 {
        // Circles touching (inner tangent of length 0) or 4ρ apart (CCC just possible).
        0 | 1 => {
            let dist = if kind.is_multiple_of(4) { 2.0 } else { 4.0 } + nudge(rng);
            let a = rng.range(0.0, TAU);
            let c1 = [c0[0] + dist * rho * a.cos(), c0[1] + dist * rho * a.sin()];
            pose_on_circle(c1, rng.range(0.0, TAU), rho, s1)
        }
        // Equal or opposite headings (δ at 0 ≡ 2π or π).
        2 => {
            let turn = if rng.next_u64().is_multiple_of(2) {
                0.0
            } else {
                PI
            };
            Pose::from_xy(
                start.position.x + rng.range(-6.0, 6.0) * rho,
                start.position.y + rng.range(-6.0, 6.0) * rho,
                start.heading + turn + nudge(rng),
            )
        }
        // The goal along the start heading, or its circle's line along it.
        _ => {
            let ahead = rng.range(0.0, 12.0) * rho;
            let side = [0.0, 2.0 * rho, -2.0 * rho][(rng.next_u64() % 3) as usize];
            let (sn, cs) = start.heading.sin_cos();
            Pose::from_xy(
                start.position.x + ahead * cs - side * sn + nudge(rng),
                start.position.y + ahead * sn + side * cs + nudge(rng),
                start.heading
                    + nudge(rng)
                    + if rng.next_u64().is_multiple_of(2) {
                        0.0
                    } else {
                        TAU
                    },
            )
        }
    };
    (start, goal, rho)
}

/// A query re-planned from a point of the shortest path of a random one: a join, the end, or
/// anywhere.
fn replanned_query(rng: &mut Rng) -> (Pose, Pose, f64) {
    let (start, goal, rho) = random_query(rng);
    let path = Dubins::new(start, goal, rho).unwrap().shortest().to_path();
    let segs = path.segments();
    let s = match rng.next_u64() % 4 {
        0 => segs[0].length(),
        1 => segs[0].length() + segs[1].length(),
        2 => path.length(),
        _ => rng.unit() * path.length(),
    };
    (path.pose_at(s), goal, rho)
}

#[test]
fn shortest_is_the_brute_force_minimum() {
    let mut rng = Rng::new(0xFA57);
    let mut kinds = [0usize; 3];
    for i in 0..N {
        let (start, goal, rho) = match i % 4 {
            0 | 1 => {
                kinds[0] += 1;
                random_query(&mut rng)
            }
            2 => {
                kinds[1] += 1;
                replanned_query(&mut rng)
            }
            _ => {
                kinds[2] += 1;
                boundary_query(&mut rng, i / 4)
            }
        };
        let d = Dubins::new(start, goal, rho).unwrap();
        let fast = d.shortest();
        let slow = brute_force(&d);
        let tol = 1e-9 * scale(&start, &goal, rho);
        assert!(
            (fast.length() - slow.length()).abs() <= tol,
            "query {i} {start:?} → {goal:?}, ρ = {rho}: {} {} vs brute force {} {}",
            fast.word(),
            fast.length(),
            slow.word(),
            slow.length()
        );
        // Not just as short: the same word (ties to the earlier one), and exactly that word's
        // path as `Dubins::word` gives it.
        assert_eq!(
            fast.word(),
            slow.word(),
            "query {i} {start:?} → {goal:?}, ρ = {rho}"
        );
        assert_eq!(fast, slow, "query {i} {start:?} → {goal:?}, ρ = {rho}");
    }
    assert!(kinds.iter().all(|&k| k >= N / 4), "{kinds:?}");
}

#[test]
fn the_boundary_queries_reach_every_word() {
    // The boundary cases are not all won by one or two words: each word wins some.
    let mut rng = Rng::new(0xB0DE);
    let mut wins = [0usize; 6];
    for i in 0..20_000 {
        let (start, goal, rho) = boundary_query(&mut rng, i);
        let w = Dubins::new(start, goal, rho).unwrap().shortest().word();
        wins[Word::ALL.iter().position(|&x| x == w).unwrap()] += 1;
    }
    assert!(wins.iter().all(|&n| n > 0), "{wins:?}");
}
