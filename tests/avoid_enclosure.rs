//! "No path" proven: a ring of safety circles, each overlapping the next, that separates the
//! start from the goal (`avoid::enclosure`, `AvoidError::Enclosed`), checked against an
//! independent computation of the ring's overlaps and winding numbers.

mod common;

use std::f64::consts::TAU;

use common::Rng;
use glam::DVec2;
use veer::avoid::{enclosure, Obstacles, Planner};
use veer::error::AvoidError;
use veer::geom::{Circle, Pose};

const RHO: f64 = 40.0;

/// `n` circles of radius `r` evenly round a circle of radius `big` about `c`.
fn ring(c: DVec2, big: f64, n: usize, r: f64) -> Vec<Circle> {
    (0..n)
        .map(|k| {
            let t = TAU * k as f64 / n as f64;
            Circle::new(c + big * DVec2::new(t.cos(), t.sin()), r)
        })
        .collect()
}

/// The winding number of the closed polygon through `pts` about `p` (an angle sum).
fn winding(pts: &[DVec2], p: DVec2) -> i64 {
    let mut sum = 0.0;
    for (k, a) in pts.iter().enumerate() {
        let b = pts[(k + 1) % pts.len()];
        let (u, v) = (*a - p, b - p);
        sum += u.perp_dot(v).atan2(u.dot(v));
    }
    (sum / TAU).round() as i64
}

/// Checks that `ring` is a proof that it separates `a` from `b` among `circles`.
fn assert_separates(circles: &[Circle], ring: &[usize], a: DVec2, b: DVec2) {
    assert!(ring.len() >= 3, "{ring:?}");
    let mut sorted = ring.to_vec();
    sorted.sort_unstable();
    sorted.dedup();
    assert_eq!(sorted.len(), ring.len(), "each obstacle once: {ring:?}");
    for (k, &i) in ring.iter().enumerate() {
        let j = ring[(k + 1) % ring.len()];
        let (ci, cj) = (&circles[i], &circles[j]);
        assert!(
            ci.center.distance(cj.center) < ci.radius + cj.radius,
            "{i} and {j} do not overlap"
        );
    }
    for p in [a, b] {
        assert!(circles.iter().all(|c| c.center.distance(p) > c.radius));
    }
    let centres: Vec<DVec2> = ring.iter().map(|&i| circles[i].center).collect();
    assert_ne!(
        winding(&centres, a),
        winding(&centres, b),
        "the ring does not separate them"
    );
}

fn plan(start: Pose, goal: Pose, circles: &[Circle]) -> Result<veer::avoid::Chosen, AvoidError> {
    let o = Obstacles::new(circles).unwrap();
    Planner::new().plan(&o, start, goal, RHO).unwrap().chosen
}

#[test]
fn a_ring_round_the_goal_is_named_as_the_proof() {
    let circles = ring(DVec2::ZERO, 200.0, 12, 60.0);
    let (start, goal) = (
        Pose::from_xy(-1000.0, 0.0, 0.0),
        Pose::from_xy(0.0, 0.0, 0.0),
    );
    match plan(start, goal, &circles) {
        Err(AvoidError::Enclosed { end, ring }) => {
            assert_eq!(end, "goal");
            assert_eq!(ring.len(), 12, "{ring:?}");
            assert_separates(&circles, &ring, start.position, goal.position);
        }
        other => panic!("expected a proof, got {other:?}"),
    }
    // And leaving it.
    match plan(goal, start, &circles) {
        Err(AvoidError::Enclosed { end, ring }) => {
            assert_eq!(end, "start");
            assert_separates(&circles, &ring, goal.position, start.position);
        }
        other => panic!("expected a proof, got {other:?}"),
    }
    // The message names every obstacle of the ring, in order.
    let e = AvoidError::Enclosed {
        end: "goal",
        ring: vec![3, 4, 5],
    };
    assert_eq!(
        e.describe(|i| format!("o{i}")),
        "no path exists: the goal is enclosed by a ring of 3 safety circles, each overlapping the next (o3, o4 and o5)"
    );
}

#[test]
fn a_ring_with_a_gap_or_round_both_ends_proves_nothing() {
    let mut circles = ring(DVec2::ZERO, 200.0, 12, 60.0);
    let o = Obstacles::new(&circles).unwrap();
    // Both ends inside: the ring does not separate them.
    let (a, b) = (DVec2::new(-30.0, 0.0), DVec2::new(30.0, 10.0));
    assert_eq!(enclosure::separating_ring(&o, a, b, 1e-9), None);
    // A gap wide enough: a path leaves.
    circles.remove(0);
    let (start, goal) = (
        Pose::from_xy(-1000.0, 0.0, 0.0),
        Pose::from_xy(0.0, 0.0, 0.0),
    );
    let o = Obstacles::new(&circles).unwrap();
    assert_eq!(
        enclosure::separating_ring(&o, start.position, goal.position, 1e-9),
        None
    );
    assert!(plan(start, goal, &circles).is_ok());
    // Circles that only touch do not close a ring (a path may pass at the touching point).
    let touching = ring(
        DVec2::ZERO,
        200.0,
        4,
        200.0 * std::f64::consts::FRAC_1_SQRT_2,
    );
    let o = Obstacles::new(&touching).unwrap();
    assert_eq!(
        enclosure::separating_ring(&o, DVec2::new(-1000.0, 0.0), DVec2::ZERO, 1e-9),
        None
    );
}

#[test]
fn nested_rings_the_inner_one_encloses_the_start() {
    let mut circles = ring(DVec2::ZERO, 400.0, 20, 80.0);
    circles.extend(ring(DVec2::new(20.0, 0.0), 120.0, 8, 60.0));
    let (start, goal) = (Pose::from_xy(0.0, 0.0, 0.0), Pose::from_xy(250.0, 0.0, 0.0));
    let o = Obstacles::new(&circles).unwrap();
    let (ring, at_start) = enclosure::separating_ring(&o, start.position, goal.position, 1e-9)
        .expect("the inner ring separates them");
    assert!(at_start);
    assert_separates(&circles, &ring, start.position, goal.position);
    assert!(
        ring.iter().all(|&i| i >= 20),
        "only the inner ring: {ring:?}"
    );
}

/// On random scenes: every ring given is a proof, and where the planner finds a safe path no
/// ring is given (a path would cross it).
#[test]
fn every_ring_is_a_proof_and_none_stands_in_a_path_s_way() {
    let mut rng = Rng::new(17);
    let (mut rings, mut paths) = (0, 0);
    for _ in 0..400 {
        let n = rng.range(3.0, 14.0) as usize;
        let centre = DVec2::new(rng.range(-50.0, 50.0), rng.range(-50.0, 50.0));
        let big = rng.range(100.0, 250.0);
        let circles: Vec<Circle> = (0..n)
            .map(|k| {
                let t = TAU * (k as f64 + rng.range(-0.3, 0.3)) / n as f64;
                let r = rng.range(0.95, 1.6) * big * (TAU / n as f64) / 2.0;
                Circle::new(
                    centre + big * rng.range(0.8, 1.2) * DVec2::new(t.cos(), t.sin()),
                    r,
                )
            })
            .collect();
        let (a, b) = (
            DVec2::new(rng.range(-40.0, 40.0), rng.range(-40.0, 40.0)),
            DVec2::new(-900.0, rng.range(-300.0, 300.0)),
        );
        if circles
            .iter()
            .any(|c| c.center.distance(a) <= c.radius || c.center.distance(b) <= c.radius)
        {
            continue;
        }
        let o = Obstacles::new(&circles).unwrap();
        let found = enclosure::separating_ring(&o, a, b, 1e-9);
        if let Some((ring, _)) = &found {
            assert_separates(&circles, ring, a, b);
            rings += 1;
        }
        let (start, goal) = (
            Pose::new(a, rng.range(0.0, TAU)),
            Pose::new(b, rng.range(0.0, TAU)),
        );
        if let Ok(chosen) = plan(start, goal, &circles) {
            assert!(
                found.is_none(),
                "a path was found through the ring {found:?} ({chosen:?})"
            );
            paths += 1;
        } else if found.is_some() {
            assert!(matches!(
                plan(start, goal, &circles),
                Err(AvoidError::Enclosed { .. })
            ));
        }
    }
    eprintln!("{rings} rings, {paths} paths");
    assert!(rings >= 40 && paths >= 100, "{rings} rings, {paths} paths");
}

/// The page gets a plan's errors as numbers (`timeline::wire`): a ring comes back whole, and a
/// list cut inside it is refused.
#[test]
fn the_wire_carries_the_ring() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/avoid/ring.json"
    ))
    .unwrap();
    let s = veer::scenario::Scenario::from_json(&text).unwrap();
    let tl = veer::timeline::Timeline::plan(&s).unwrap();
    assert!(
        matches!(&tl.plans[0], Ok(a) if matches!(&a.chosen, Err(AvoidError::Enclosed { ring, .. }) if ring.len() == 12))
    );
    let list = veer::timeline::wire::encode(&tl, &tl.marks(&s));
    let d = veer::timeline::wire::decode(&list).unwrap();
    assert_eq!(
        d.plans[0].as_ref().unwrap().chosen,
        tl.plans[0].as_ref().unwrap().chosen
    );
    // Cut anywhere: refused, never a panic.
    for n in 0..list.len() {
        assert!(veer::timeline::wire::decode(&list[..n]).is_err());
    }
}
