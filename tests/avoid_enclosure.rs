//! "No path" proven: a ring of safety circles, each overlapping the next, that separates the
//! start from the goal (`avoid::enclosure`, `AvoidError::Enclosed`), checked against an
//! independent computation of the ring's overlaps and winding numbers.

mod common;

use std::f64::consts::TAU;

use common::Rng;
use glam::DVec2;
use veer::avoid::AvoidError;
use veer::avoid::{enclosure, Obstacles, Planner};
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
        Err(AvoidError::Enclosed {
            end,
            ring,
            turns: false,
        }) => {
            assert_eq!(end, "goal");
            assert_eq!(ring.len(), 12, "{ring:?}");
            assert_separates(&circles, &ring, start.position, goal.position);
        }
        other => panic!("expected a proof, got {other:?}"),
    }
    // And leaving it.
    match plan(goal, start, &circles) {
        Err(AvoidError::Enclosed {
            end,
            ring,
            turns: false,
        }) => {
            assert_eq!(end, "start");
            assert_separates(&circles, &ring, goal.position, start.position);
        }
        other => panic!("expected a proof, got {other:?}"),
    }
    // The message names every obstacle of the ring, in order.
    let e = AvoidError::Enclosed {
        end: "goal",
        ring: vec![3, 4, 5],
        turns: false,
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

/// `tests/fixtures/avoid/{name}.json` and its plan as the page's timeline has it.
fn planned_fixture(name: &str) -> (veer::scenario::Scenario, veer::timeline::Timeline) {
    let path = format!(
        "{}/tests/fixtures/avoid/{name}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(path).unwrap();
    let s = veer::scenario::Scenario::from_json(&text).unwrap();
    let tl = veer::timeline::Timeline::plan(&s).unwrap();
    (s, tl)
}

/// The page gets a plan's errors as numbers (`timeline::wire`): a ring comes back whole, and a
/// list cut inside it is refused.
#[test]
fn the_wire_carries_the_ring() {
    let (s, tl) = planned_fixture("ring");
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

/// Whether a random flight of curvature ≤ 1/ρ from `start` (pieces of random turn, straight or
/// tightest, flown exactly and sampled every ρ/400) comes inside `slack` of a circle before it
/// first gets 2ρ from the start: what [`enclosure::boxed_in`] claims of every flight.
fn stopped_before_2rho(rng: &mut Rng, start: Pose, circles: &[Circle], slack: f64) -> bool {
    let (mut p, mut h) = (start.position, start.heading);
    let ds = RHO / 400.0;
    let pieces = rng.range(1.0, 6.0) as usize;
    let mut left = std::f64::consts::PI * RHO;
    for k in 0..pieces {
        let kappa = match rng.range(0.0, 4.0) as u32 {
            0 => -1.0 / RHO,
            1 => 1.0 / RHO,
            2 => 0.0,
            _ => rng.range(-1.0, 1.0) / RHO,
        };
        let len = if k + 1 == pieces {
            left
        } else {
            rng.range(0.0, left)
        };
        left -= len;
        for _ in 0..(len / ds).ceil() as usize {
            // The exact step along the piece's arc (or line).
            let h1 = h + kappa * ds;
            p += if kappa == 0.0 {
                ds * DVec2::new(h.cos(), h.sin())
            } else {
                DVec2::new(h1.sin() - h.sin(), h.cos() - h1.cos()) / kappa
            };
            h = h1;
            if circles
                .iter()
                .any(|c| c.center.distance(p) < c.radius + slack)
            {
                return true;
            }
            if p.distance(start.position) >= 2.0 * RHO {
                return false;
            }
        }
    }
    // By the bow lemma a flight of length πρ is 2ρ from its start: this one got there.
    false
}

#[test]
fn a_wall_too_close_to_turn_away_from_is_named_as_the_proof() {
    // Heading straight at a circle 15 m ahead that both tightest turns (ρ = 40 m) run into.
    let wall = [Circle::new(DVec2::new(60.0, 0.0), 45.0)];
    let start = Pose::from_xy(0.0, 0.0, 0.0);
    let goal = Pose::from_xy(1000.0, 0.0, 0.0);
    match plan(start, goal, &wall) {
        Err(AvoidError::Enclosed {
            end,
            ring,
            turns: true,
        }) => {
            assert_eq!((end, ring), ("start", vec![0]));
        }
        other => panic!("expected a proof, got {other:?}"),
    }
    // Every flight from the start meets it (checked by flying, not by the proof's argument).
    let mut rng = Rng::new(5);
    for _ in 0..2000 {
        assert!(stopped_before_2rho(&mut rng, start, &wall, 0.0));
    }
    // Arriving: the same wall just behind the goal leaves no way in (flown backwards, the goal
    // heads into it).
    let behind = [Circle::new(DVec2::new(-60.0, 0.0), 45.0)];
    let far = Pose::from_xy(-1000.0, 300.0, 0.0);
    match plan(far, start, &behind) {
        Err(AvoidError::Enclosed {
            end,
            ring,
            turns: true,
        }) => assert_eq!((end, ring), ("goal", vec![0])),
        other => panic!("expected a proof, got {other:?}"),
    }
    let e = AvoidError::Enclosed {
        end: "start",
        ring: vec![3, 4],
        turns: true,
    };
    assert_eq!(
        e.describe(|i| format!("o{i}")),
        "no path exists: the start is boxed in: even its tightest turns meet a chain of 2 safety circles, each overlapping the next (o3 and o4)"
    );
}

#[test]
fn room_to_turn_away_or_a_gap_in_the_chain_proves_nothing() {
    let start = Pose::from_xy(0.0, 0.0, 0.0);
    let goal = Pose::from_xy(1000.0, 0.0, 0.0);
    // Farther ahead: the tightest turn clears it.
    let ahead = [Circle::new(DVec2::new(120.0, 0.0), 45.0)];
    let o = Obstacles::new(&ahead).unwrap();
    assert_eq!(
        enclosure::boxed_in(&o, start, goal.position, RHO, 1e-9),
        None
    );
    assert!(plan(start, goal, &ahead).is_ok());
    // Two circles that each block one turn, with a gap between them: straight through.
    let pair = [
        Circle::new(DVec2::new(45.0, 48.0), 30.0),
        Circle::new(DVec2::new(45.0, -48.0), 30.0),
    ];
    let o = Obstacles::new(&pair).unwrap();
    assert_eq!(
        enclosure::boxed_in(&o, start, goal.position, RHO, 1e-9),
        None
    );
    assert!(plan(start, goal, &pair).is_ok());
    // Closed by a third between them: boxed, the chain named in order from one turn to the
    // other.
    let mut closed = pair.to_vec();
    closed.push(Circle::new(DVec2::new(60.0, 0.0), 25.0));
    let o = Obstacles::new(&closed).unwrap();
    let ring = enclosure::boxed_in(&o, start, goal.position, RHO, 1e-9).expect("boxed in");
    assert!(ring == [0, 2, 1] || ring == [1, 2, 0], "{ring:?}");
    // A goal inside the box, reached before the tightest turns must leave it, is not cut off.
    assert_eq!(
        enclosure::boxed_in(&o, start, DVec2::new(20.0, 0.0), RHO, 1e-9),
        None
    );
}

/// On random scenes of circles round a pose: each is decided (a path, or a proof that there is
/// none), every proof holds for random flights, and where the planner finds a path no proof is
/// given.
#[test]
fn every_box_is_a_proof_and_none_stands_in_a_path_s_way() {
    let mut rng = Rng::new(29);
    let (mut boxes, mut paths, mut unproven) = (0, 0, 0);
    for _ in 0..600 {
        let start = Pose::from_xy(0.0, 0.0, rng.range(0.0, TAU));
        let n = rng.range(1.0, 6.0) as usize;
        let circles: Vec<Circle> = (0..n)
            .map(|_| {
                let t = start.heading + rng.range(-2.0, 2.0);
                let d = rng.range(0.8, 3.0) * RHO;
                Circle::new(d * DVec2::new(t.cos(), t.sin()), rng.range(0.3, 1.6) * RHO)
            })
            .collect();
        if circles
            .iter()
            .any(|c| c.center.distance(start.position) <= c.radius)
        {
            continue;
        }
        let t = rng.range(0.0, TAU);
        let goal = Pose::new(
            rng.range(300.0, 800.0) * DVec2::new(t.cos(), t.sin()),
            rng.range(0.0, TAU),
        );
        if circles
            .iter()
            .any(|c| c.center.distance(goal.position) <= c.radius)
        {
            continue;
        }
        let o = Obstacles::new(&circles).unwrap();
        let proof = enclosure::boxed_in(&o, start, goal.position, RHO, 1e-9);
        if let Some(ring) = &proof {
            boxes += 1;
            let mut sorted = ring.clone();
            sorted.sort_unstable();
            sorted.dedup();
            assert_eq!(sorted.len(), ring.len(), "each obstacle once: {ring:?}");
            for _ in 0..300 {
                assert!(
                    stopped_before_2rho(&mut rng, start, &circles, 1e-6),
                    "a flight got out of {ring:?} in {circles:?} from {start:?}"
                );
            }
        }
        match plan(start, goal, &circles) {
            Ok(_) => {
                paths += 1;
                assert!(
                    proof.is_none(),
                    "a path got out of {proof:?} in {circles:?}"
                );
            }
            Err(AvoidError::Enclosed {
                end: "start",
                ring,
                turns: true,
            }) => assert_eq!(Some(ring), proof),
            Err(_) => unproven += 1,
        }
    }
    eprintln!("{boxes} boxes, {paths} paths, {unproven} neither");
    // Every scene decided: a path, or a proof that there is none.
    assert_eq!(unproven, 0, "{boxes} boxes, {paths} paths");
    assert!(boxes >= 40 && paths >= 100, "{boxes} boxes, {paths} paths");
}

/// A box comes back whole from the wire too (the end, the chain, and that the turns close it).
#[test]
fn the_wire_carries_the_box() {
    let (s, tl) = planned_fixture("boxed");
    for (k, end) in [(0, "start"), (1, "goal")] {
        assert!(
            matches!(&tl.plans[k], Ok(a) if matches!(&a.chosen, Err(AvoidError::Enclosed { end: e, turns: true, .. }) if *e == end)),
            "{:?}",
            tl.plans[k]
        );
    }
    let list = veer::timeline::wire::encode(&tl, &tl.marks(&s));
    let d = veer::timeline::wire::decode(&list).unwrap();
    for k in 0..2 {
        assert_eq!(
            d.plans[k].as_ref().unwrap().chosen,
            tl.plans[k].as_ref().unwrap().chosen
        );
    }
}
