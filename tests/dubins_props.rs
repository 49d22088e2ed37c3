#![cfg(not(target_arch = "wasm32"))]
//! Properties every Dubins path must have, on random poses and radii. The last one,
//! re-planning from a point of a path, is what the C code and the `dubins_paths` crate fail
//! (a spurious full loop, Dubins-Curves#15).

mod common;

use std::f64::consts::{PI, TAU};

use common::{pose_err, scale};
use proptest::prelude::*;
use veer::dubins::{Dubins, DubinsPath, Word};
use veer::geom::Pose;
use veer::path::{Path, Segment};

/// A query: a start anywhere in a 1 km box and a goal either near it (within 5ρ, where CCC
/// words live) or anywhere; any heading, even outside [0, 2π).
fn query() -> impl Strategy<Value = (Pose, Pose, f64)> {
    let rho = 0.5..200.0f64;
    let start = (-500.0..500.0f64, -500.0..500.0f64, -TAU..2.0 * TAU);
    let near = (-5.0..5.0f64, -5.0..5.0f64, -TAU..2.0 * TAU);
    let far = (-1000.0..1000.0f64, -1000.0..1000.0f64, 0.0..TAU);
    (
        rho,
        start,
        prop_oneof![near.prop_map(|n| (n, true)), far.prop_map(|f| (f, false))],
    )
        .prop_map(|(rho, (x, y, h), ((gx, gy, gh), near))| {
            let start = Pose::from_xy(x, y, h);
            let goal = if near {
                Pose::from_xy(x + gx * rho, y + gy * rho, gh)
            } else {
                Pose::from_xy(gx, gy, gh)
            };
            (start, goal, rho)
        })
}

/// Arc lengths of the joins between segments.
fn joins(path: &Path) -> Vec<f64> {
    let mut s = 0.0;
    let segs = path.segments();
    segs[..segs.len() - 1]
        .iter()
        .map(|seg| {
            s += seg.length();
            s
        })
        .collect()
}

fn check_path(d: &Dubins, p: &DubinsPath) -> Result<(), TestCaseError> {
    let tol = 1e-9 * scale(&d.start(), &d.goal(), d.radius());
    let path = p.to_path();
    // Ends exactly at the goal.
    let (dp, dh) = pose_err(&path.end_pose(), &d.goal());
    prop_assert!(
        dp <= tol && dh <= 1e-9,
        "{} misses the goal by {dp} m, {dh} rad: {:?}",
        p.word(),
        p.params()
    );
    // Three segments spelling the word; arcs of radius ρ, lengths that add up.
    prop_assert_eq!(path.word(), p.word().as_str());
    prop_assert!((path.length() - p.length()).abs() <= tol);
    for seg in path.segments() {
        prop_assert!(seg.length() >= 0.0);
        if let Segment::Arc(a) = seg {
            prop_assert_eq!(a.radius, d.radius());
            prop_assert!(
                a.sweep < TAU,
                "an arc of a full turn or more: {:?}",
                p.params()
            );
        }
    }
    // G1: each segment starts where and as the previous one ends; pose_at agrees from both
    // sides of every join and is continuous there.
    prop_assert!(path.join_error() <= tol, "join error {}", path.join_error());
    let segs = path.segments();
    let mut heading = d.start().heading;
    for (i, s_join) in joins(&path).into_iter().enumerate() {
        let before = segs[i].pose_at(segs[i].length(), heading);
        let after = segs[i + 1].pose_at(0.0, before.heading);
        let (jp, jh) = pose_err(&before, &after);
        prop_assert!(jp <= tol && jh <= 1e-9, "join {i}: {before:?} vs {after:?}");
        let at = path.pose_at(s_join);
        let (ap, ah) = pose_err(&at, &after);
        prop_assert!(ap <= tol && ah <= 1e-9);
        let h = 1e-6 * d.radius();
        for side in [s_join - h, s_join + h] {
            let (cp, ch) = pose_err(&path.pose_at(side), &at);
            prop_assert!(
                cp <= h + tol && ch <= 1e-6 + 1e-9,
                "pose_at jumps at join {i}"
            );
        }
        heading = before.heading;
    }
    // Curvature is σ/ρ on arcs and 0 on the line.
    let rho = d.radius();
    let mut s = 0.0;
    for seg in segs {
        if seg.length() > 0.0 {
            let k = path.curvature_at(s + 0.5 * seg.length());
            prop_assert_eq!(k, seg.curvature());
            prop_assert!(k == 0.0 || (k.abs() - 1.0 / rho).abs() <= 1e-15 / rho);
        }
        s += seg.length();
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn every_existing_word_ends_at_the_goal_and_is_g1((start, goal, rho) in query()) {
        let d = Dubins::new(start, goal, rho).unwrap();
        let mut n = 0;
        for p in d.all().iter().flatten() {
            check_path(&d, p)?;
            n += 1;
        }
        // LSL and RSR always exist (outer tangents of equal circles).
        prop_assert!(n >= 2);
        prop_assert!(d.word(Word::Lsl).is_some() && d.word(Word::Rsr).is_some());
    }

    #[test]
    fn shortest_is_no_longer_than_any_word((start, goal, rho) in query()) {
        let d = Dubins::new(start, goal, rho).unwrap();
        let best = d.shortest();
        for p in d.all().iter().flatten() {
            prop_assert!(best.length() <= p.length(), "{} {} > {} {}", best.word(), best.length(), p.word(), p.length());
        }
        // It is one of them, computed the same way, not merely a lower value: the first of
        // the least long in Word::ALL order, exactly as computing all six and comparing gives
        // (shortest() skips words by lower bounds; this checks the skipping loses nothing).
        prop_assert_eq!(Some(best), d.word(best.word()));
        let mut first_least: Option<DubinsPath> = None;
        for p in d.all().into_iter().flatten() {
            if first_least.is_none_or(|f| p.length() < f.length()) {
                first_least = Some(p);
            }
        }
        prop_assert_eq!(Some(best), first_least);
        // And never shorter than the straight-line distance.
        prop_assert!(best.length() >= (goal.position - start.position).length() * (1.0 - 1e-12));
    }

    #[test]
    fn replanning_from_a_sample_gives_the_rest_of_the_path(
        (start, goal, rho) in query(),
        u in 0.0..1.0f64,
        at_join in 0..4usize,
    ) {
        let d = Dubins::new(start, goal, rho).unwrap();
        let best = d.shortest();
        let path = best.to_path();
        let length = path.length();
        // A random point, or exactly a join, or the end, where the rounding is nastiest.
        let s = match at_join {
            0 | 1 => joins(&path)[at_join],
            2 => length,
            _ => u * length,
        };
        let from = path.pose_at(s);
        let again = Dubins::new(from, goal, rho).unwrap().shortest();
        let tol = 1e-9 * scale(&start, &goal, rho);
        prop_assert!(
            (again.length() - (length - s)).abs() <= tol,
            "re-planned {} {} from s = {s} of {} {length}: expected {}",
            again.word(), again.length(), best.word(), length - s
        );
    }

    #[test]
    fn mirrored_queries_give_mirrored_paths((start, goal, rho) in query()) {
        let mirror = |p: Pose| Pose::from_xy(p.position.x, -p.position.y, -p.heading);
        let a = Dubins::new(start, goal, rho).unwrap().shortest();
        let b = Dubins::new(mirror(start), mirror(goal), rho).unwrap().shortest();
        prop_assert!((a.length() - b.length()).abs() <= 1e-9 * scale(&start, &goal, rho));
    }
}

// A goal straight ahead with the same heading is a single line whatever the heading: headings
// that are multiples of π/4 put the rounding right on the 0/2π boundary of both turns.
#[test]
fn straight_ahead_never_loops() {
    for k in -8..16 {
        let h = k as f64 * PI / 4.0;
        for dist in [0.5, 1.0, 2.0, 10.0, 1e3] {
            let start = Pose::from_xy(1.0, -2.0, h);
            let goal = Pose::from_xy(1.0 + dist * h.cos(), -2.0 + dist * h.sin(), h);
            let s = Dubins::new(start, goal, 1.0).unwrap().shortest();
            assert!(
                (s.length() - dist).abs() < 1e-12 * dist.max(1.0),
                "{h} {dist}: {} {:?}",
                s.word(),
                s.params()
            );
        }
    }
}
