#![cfg(not(target_arch = "wasm32"))]
//! Properties of every avoidance plan on random scenes: each returned path starts at the start
//! pose and ends at the goal pose, is G1-continuous, has no arc tighter than ρ, stays outside
//! every safety circle, has a length equal to the sum of its segments; `chosen` is the shortest
//! safe candidate; left and right candidates pass the first conflicting obstacle on their named
//! side. Safety and side are checked by sampling the path (independently of the analytic code),
//! as well as analytically.
//!
//! 10⁴ cases by default; `VEER_AVOID_CASES=1000000 cargo test --release --test avoid_props`
//! runs 10⁶.

use std::f64::consts::{PI, TAU};

use glam::DVec2;
use proptest::prelude::*;
use veer::avoid::{AvoidError, Chosen, Obstacles, Planner, Side, VehicleAvoidance};
use veer::geom::{Circle, Pose};
use veer::path::{Path, Segment};

fn cases() -> u32 {
    std::env::var("VEER_AVOID_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(10_000)
}

/// A scene: ρ, start, goal, and obstacles scattered near the start–goal line (most scenes have
/// conflicts; some overlap, some enclose, some contain the start or goal).
fn scene() -> impl Strategy<Value = (f64, Pose, Pose, Vec<Circle>)> {
    let obstacle = (0.0..1.0f64, -1.0..1.0f64, 2.0..90.0f64);
    (
        5.0..60.0f64,
        (-300.0..300.0f64, -300.0..300.0f64, 0.0..TAU),
        (100.0..900.0f64, 0.0..TAU, 0.0..TAU),
        prop::collection::vec(obstacle, 1..9),
    )
        .prop_map(|(rho, (x, y, h), (dist, dir, gh), obs)| {
            let start = Pose::from_xy(x, y, h);
            let goal = Pose::from_xy(x + dist * dir.cos(), y + dist * dir.sin(), gh);
            let along = goal.position - start.position;
            let circles = obs
                .into_iter()
                .map(|(t, off, r)| {
                    let c = start.position + along * t + along.perp().normalize() * off * 150.0;
                    Circle::new(c, r)
                })
                .collect();
            (rho, start, goal, circles)
        })
}

fn scale(start: &Pose, goal: &Pose, rho: f64, obs: &[Circle]) -> f64 {
    obs.iter()
        .map(|c| c.center.abs().max_element() + c.radius)
        .fold(rho, f64::max)
        .max(start.position.abs().max_element())
        .max(goal.position.abs().max_element())
}

fn angle_err(a: f64, b: f64) -> f64 {
    (a - b).rem_euclid(TAU).min((b - a).rem_euclid(TAU))
}

/// Points every `step` along the path (and its end), by walking the segments directly.
fn samples(path: &Path, step: f64) -> Vec<DVec2> {
    let mut out = vec![path.start().position];
    for seg in path.segments() {
        let len = seg.length();
        let n = (len / step).ceil().max(1.0) as usize;
        for i in 1..=n {
            let u = len * i as f64 / n as f64;
            out.push(match seg {
                Segment::Line(l) => l.start + (l.end - l.start) * (u / len.max(1e-300)),
                Segment::Arc(a) => {
                    let t = a.start_angle + a.turn.sign() * u / a.radius;
                    a.center + a.radius * DVec2::new(t.cos(), t.sin())
                }
            });
        }
    }
    out
}

/// The winding angle about `c` of a polyline: the sum of the turns between consecutive
/// points as seen from `c` (each below π when the points are close together).
fn sampled_winding(points: &[DVec2], c: DVec2) -> f64 {
    points
        .windows(2)
        .map(|w| {
            let (u, v) = (w[0] - c, w[1] - c);
            (v.y.atan2(v.x) - u.y.atan2(u.x) + PI).rem_euclid(TAU) - PI
        })
        .sum()
}

fn check_path(
    path: &Path,
    start: &Pose,
    goal: &Pose,
    rho: f64,
    obs: &[Circle],
    tol: f64,
) -> Result<(), TestCaseError> {
    // Ends.
    let first = path
        .segments()
        .first()
        .map_or(start.position, Segment::start);
    prop_assert!((first - start.position).length() <= tol, "start point");
    prop_assert!(angle_err(path.pose_at(0.0).heading, start.heading) <= 1e-8);
    let end = path.end_pose();
    prop_assert!(
        (end.position - goal.position).length() <= tol,
        "misses the goal by {}",
        (end.position - goal.position).length()
    );
    prop_assert!(angle_err(end.heading, goal.heading) <= 1e-8, "goal heading");
    // G1 joins, radii, and the length as the sum of the segments' own lengths.
    let mut heading = start.heading;
    let mut at = start.position;
    let mut sum = 0.0;
    for seg in path.segments() {
        prop_assert!((seg.start() - at).length() <= tol, "gap at a join");
        let h0 = seg.pose_at(0.0, heading).heading;
        prop_assert!(angle_err(h0, heading) <= 1e-8, "heading jumps at a join");
        sum += match seg {
            Segment::Arc(a) => {
                prop_assert!(a.radius >= rho * (1.0 - 1e-12), "arc tighter than ρ");
                prop_assert!(a.sweep >= 0.0 && a.sweep < TAU);
                a.radius * a.sweep
            }
            Segment::Line(l) => (l.end - l.start).length(),
        };
        heading = seg.pose_at(seg.length(), heading).heading;
        at = seg.end();
    }
    prop_assert!((path.length() - sum).abs() <= 1e-9 * sum.max(1.0));
    // Safety, sampled: no sample strictly inside any safety circle.
    for p in samples(path, (rho / 8.0).max(1.0)) {
        for c in obs {
            prop_assert!(
                (p - c.center).length() >= c.radius - tol,
                "sample {p} inside {c:?}"
            );
        }
    }
    Ok(())
}

fn check(
    a: &VehicleAvoidance,
    start: Pose,
    goal: Pose,
    rho: f64,
    obs: &[Circle],
) -> Result<(), TestCaseError> {
    let tol = 1e-9 * scale(&start, &goal, rho, obs);
    let o = Obstacles::new(obs).unwrap();
    prop_assert_eq!(a.conflicts.is_empty(), a.hits.is_empty());
    match &a.chosen {
        Err(AvoidError::StartInside { obstacle, .. }) => {
            let c = obs[*obstacle];
            prop_assert!((start.position - c.center).length() < c.radius);
            return Ok(());
        }
        Err(AvoidError::GoalInside { obstacle, .. }) => {
            let c = obs[*obstacle];
            prop_assert!((goal.position - c.center).length() < c.radius);
            return Ok(());
        }
        Err(AvoidError::NoSafePath { obstacle }) => {
            prop_assert_eq!(Some(obstacle), a.conflicts.first());
            prop_assert!(a.candidates.is_empty());
            return Ok(());
        }
        // Proven (tests/avoid_enclosure.rs checks the proofs): no candidate, and a chain of
        // overlapping circles; closed by the end's tightest turn circles, where it says so.
        Err(AvoidError::Enclosed { end, ring, turns }) => {
            prop_assert!(a.candidates.is_empty());
            let overlap = |a: Circle, b: Circle| a.center.distance(b.center) < a.radius + b.radius;
            for w in ring.windows(2) {
                prop_assert!(overlap(obs[w[0]], obs[w[1]]), "{:?}", ring);
            }
            if *turns {
                let pose = match *end {
                    "start" => start,
                    _ => Pose::new(goal.position, goal.heading + std::f64::consts::PI),
                };
                let turn = |k: usize| {
                    let c = pose.position + rho * pose.left();
                    let d = pose.position - rho * pose.left();
                    overlap(obs[k], Circle::new(c, rho)) || overlap(obs[k], Circle::new(d, rho))
                };
                prop_assert!(turn(ring[0]) && turn(ring[ring.len() - 1]), "{:?}", ring);
            } else {
                prop_assert!(ring.len() >= 3, "{:?}", ring);
            }
            return Ok(());
        }
        Err(e) => return Err(TestCaseError::fail(format!("unexpected error {e}"))),
        Ok(Chosen::Direct) => {
            prop_assert!(a.conflicts.is_empty() && a.candidates.is_empty());
            check_path(&a.direct, &start, &goal, rho, obs, tol)?;
            return Ok(());
        }
        Ok(_) => {}
    }
    prop_assert!(!a.conflicts.is_empty() && !a.candidates.is_empty());
    // chosen is the shortest candidate.
    let best = a
        .candidates
        .iter()
        .map(|c| c.path.length())
        .fold(f64::INFINITY, f64::min);
    prop_assert_eq!(a.chosen_path().unwrap().length(), best);
    // The side of the first conflict, by sampled winding against the direct path outside it.
    let first = a.conflicts[0];
    let pivot = obs[first].center;
    let hits: Vec<_> = a.hits.iter().filter(|h| h.obstacle == first).collect();
    let enter = hits.iter().map(|h| h.s_enter).fold(f64::INFINITY, f64::min);
    let exit = hits.iter().map(|h| h.s_exit).fold(0.0, f64::max);
    let direct_pts = |s0: f64, s1: f64| -> Vec<DVec2> {
        let n = (((s1 - s0) / 0.5).ceil() as usize).max(1);
        (0..=n)
            .map(|i| {
                a.direct
                    .pose_at(s0 + (s1 - s0) * i as f64 / n as f64)
                    .position
            })
            .collect()
    };
    let t_ref = sampled_winding(&direct_pts(0.0, enter), pivot)
        + sampled_winding(&direct_pts(exit, a.direct.length()), pivot);
    let mut sides = Vec::new();
    for c in &a.candidates {
        check_path(&c.path, &start, &goal, rho, obs, tol)?;
        prop_assert!(o.is_safe(&c.path, tol));
        prop_assert!(c.min_clearance >= -tol, "clearance {}", c.min_clearance);
        prop_assert_eq!(c.rotation, c.side.rotation());
        let w = sampled_winding(&samples(&c.path, 0.5), pivot) - t_ref;
        // Left: clockwise round the obstacle, w in (−2π, 0); right: w in (0, 2π).
        let side = if w < 0.0 { Side::Left } else { Side::Right };
        prop_assert_eq!(side, c.side, "winding {} of {:?}", w, c.path.word());
        sides.push(c.side);
    }
    prop_assert!(sides
        .windows(2)
        .all(|w| w[0] == Side::Left && w[1] == Side::Right));
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: cases(),
        max_shrink_iters: 2000,
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn every_plan_is_safe_flyable_and_on_its_named_side((rho, start, goal, obs) in scene()) {
        let o = Obstacles::new(&obs).unwrap();
        let a = Planner::new().plan(&o, start, goal, rho).unwrap();
        check(&a, start, goal, rho, &obs)?;
    }
}

/// The scenes above really exercise avoidance: most have conflicts and get both candidates,
/// and every kind of outcome occurs (so the property test above is not vacuous).
#[test]
fn the_random_scenes_cover_every_outcome() {
    use proptest::strategy::ValueTree;
    use proptest::test_runner::TestRunner;
    let mut runner = TestRunner::deterministic();
    let mut planner = Planner::new();
    let (mut direct, mut both, mut one, mut inside, mut none) = (0, 0, 0, 0, 0);
    let n = 2000;
    for _ in 0..n {
        let (rho, start, goal, obs) = scene().new_tree(&mut runner).unwrap().current();
        let a = planner
            .plan(&Obstacles::new(&obs).unwrap(), start, goal, rho)
            .unwrap();
        match (&a.chosen, a.candidates.len()) {
            (Ok(Chosen::Direct), _) => direct += 1,
            (Ok(_), 2) => both += 1,
            (Ok(_), _) => one += 1,
            (Err(AvoidError::StartInside { .. } | AvoidError::GoalInside { .. }), _) => inside += 1,
            (Err(_), _) => none += 1,
        }
    }
    eprintln!("direct {direct}, both sides {both}, one side {one}, inside {inside}, none {none}");
    assert!(both > n / 3, "both sides in {both} of {n}");
    assert!(direct > 0 && inside > 0 && none > 0,);
}

/// Found by a million-case run: refinement drove two contacts onto one touching circle, and
/// the Dubins word between them had a tangent 3·10⁻⁸ m long whose heading, read back from its
/// ends, was off by 2·10⁻⁷ rad. Such a line is left out (the gap is within the tolerance).
#[test]
fn a_tangent_shorter_than_the_tolerance_is_left_out() {
    let rho = 54.39680275084451;
    let start = Pose::new(DVec2::ZERO, 3.989891375293542);
    let goal = Pose::new(
        DVec2::new(90.1624813396865, -181.58294650661344),
        1.5170983671931062,
    );
    let obs = [
        Circle::new(
            DVec2::new(172.82719985139886, -78.42031636416337),
            59.56079043222827,
        ),
        Circle::new(
            DVec2::new(46.075686531474034, -71.88938468802239),
            24.779502996795507,
        ),
        Circle::new(
            DVec2::new(19.89958333132693, -81.07300817156474),
            47.1447755044661,
        ),
    ];
    let a = Planner::new()
        .plan(&Obstacles::new(&obs).unwrap(), start, goal, rho)
        .unwrap();
    assert_eq!(a.candidates.len(), 2);
    check(&a, start, goal, rho, &obs).unwrap();
}

/// An arc's winding about a point (the planner's side of an obstacle) equals that of the arc
/// sampled finely: sweeps up to three turns, half turns exactly (the chord through the
/// centre), points at the centre, inside, on the chord and outside.
#[test]
fn arc_winding_is_the_sampled_winding() {
    use veer::avoid::collide::segment_winding;
    use veer::geom::Turn;
    use veer::path::Arc;
    let mut seed = veer::random::SplitMix64::new(0x5EED);
    let mut unit = || seed.unit();
    for k in 0..4000 {
        let center = DVec2::new(unit() * 200.0 - 100.0, unit() * 200.0 - 100.0);
        let radius = 1.0 + unit() * 80.0;
        let turn = if unit() < 0.5 {
            Turn::Left
        } else {
            Turn::Right
        };
        let sweep = match k % 4 {
            0 => PI,
            1 => TAU * (1.0 + (unit() * 2.0).floor()),
            _ => unit() * 3.0 * TAU,
        };
        let arc = Arc {
            center,
            radius,
            turn,
            start_angle: unit() * TAU - PI,
            sweep,
        };
        let seg = Segment::Arc(arc);
        let (s, e) = (arc.start(), arc.end());
        let c = match k % 5 {
            0 => center,
            // On the chord (off the arc).
            1 => s.lerp(e, 0.3 + 0.4 * unit()),
            _ => center + DVec2::from_angle(unit() * TAU) * radius * (unit() * 2.0),
        };
        let gap = (c.distance(center) - radius).abs();
        if gap < 1e-6 * radius {
            continue;
        }
        let n = (sweep / TAU * 20_000.0).ceil().max(2.0) as usize;
        let pts: Vec<DVec2> = (0..=n)
            .map(|i| {
                let t = arc.start_angle + turn.sign() * sweep * i as f64 / n as f64;
                center + radius * DVec2::new(t.cos(), t.sin())
            })
            .collect();
        let want = sampled_winding(&pts, c);
        let got = segment_winding(&seg, c);
        assert!(
            (got - want).abs() < 1e-6,
            "{got} vs {want} for {arc:?} about {c}"
        );
    }
}
