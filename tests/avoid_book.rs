#![cfg(not(target_arch = "wasm32"))]
//! The book's cases (Tsourdos, White & Shanmugavel 2011, ch. 4) as hand-built scenes with known
//! answers. Expected lengths come from an independent construction in this file: tangent lines
//! found from the normal form of a line (n·x = p at distance ±r from each centre) and checked
//! against the direction of flight, not from the crate's tangent formula. The book's
//! construction is the planner's first answer ([`Planner::plan_first`]); every case also
//! checks that the shortest plan is no longer on either side.

use std::f64::consts::{PI, TAU};

use glam::DVec2;
use veer::avoid::{plan_vehicle, AvoidError, Chosen, Obstacles, Planner, Side, VehicleAvoidance};
use veer::geom::{Circle, Pose};
use veer::path::Segment;

/// An oriented circle of the reference construction.
#[derive(Clone, Copy)]
struct C {
    c: DVec2,
    r: f64,
    ccw: bool,
}

fn velocity(k: &C, p: DVec2) -> DVec2 {
    let v = (p - k.c).perp().normalize();
    if k.ccw {
        v
    } else {
        -v
    }
}

/// The tangent from `a` to `b` flown in their directions: the line n·x = p with
/// n·cₐ − p = sₐrₐ and n·c_b − p = s_b r_b, so n·(cₐ − c_b) = sₐrₐ − s_b r_b; of the (up to
/// eight) lines, the one whose direction agrees with the flight direction at both points.
fn ref_tangent(a: &C, b: &C) -> Option<(DVec2, DVec2)> {
    let dv = a.c - b.c;
    let d = dv.length();
    for sa in [-1.0, 1.0] {
        for sb in [-1.0, 1.0] {
            let k = sa * a.r - sb * b.r;
            if k.abs() > d {
                continue;
            }
            let base = dv.y.atan2(dv.x);
            let off = (k / d).acos();
            for phi in [base + off, base - off] {
                let n = DVec2::new(phi.cos(), phi.sin());
                let (ta, tb) = (a.c - sa * a.r * n, b.c - sb * b.r * n);
                let u = tb - ta;
                if u.length() < 1e-12 {
                    continue;
                }
                let u = u.normalize();
                if velocity(a, ta).dot(u) > 1.0 - 1e-9 && velocity(b, tb).dot(u) > 1.0 - 1e-9 {
                    return Some((ta, tb));
                }
            }
        }
    }
    None
}

/// Arc length flown on `k` from `p` to `q`.
fn ref_arc(k: &C, p: DVec2, q: DVec2) -> f64 {
    let (u, v) = (p - k.c, q - k.c);
    let turn = v.y.atan2(v.x) - u.y.atan2(u.x);
    let turn = if k.ccw { turn } else { -turn };
    k.r * turn.rem_euclid(TAU)
}

/// Length of the path start → circles (tangent to tangent) → goal.
fn ref_length(start: DVec2, goal: DVec2, circles: &[C]) -> f64 {
    let mut total = 0.0;
    let mut entry = start;
    for w in circles.windows(2) {
        let (ta, tb) = ref_tangent(&w[0], &w[1]).expect("tangent exists");
        total += ref_arc(&w[0], entry, ta) + (tb - ta).length();
        entry = tb;
    }
    total + ref_arc(circles.last().unwrap(), entry, goal)
}

fn turn_circle(p: &Pose, rho: f64, ccw: bool) -> C {
    let s = if ccw { 1.0 } else { -1.0 };
    C {
        c: p.position + s * rho * DVec2::new(-p.heading.sin(), p.heading.cos()),
        r: rho,
        ccw,
    }
}

/// The book's construction: the planner's first answer ([`Planner::plan_first`]). The
/// shortest plan ([`plan_vehicle`]) is checked on the way to be no longer on either side.
fn plan(start: Pose, goal: Pose, rho: f64, obstacles: &[Circle]) -> VehicleAvoidance {
    let o = Obstacles::new(obstacles).unwrap();
    let book = Planner::new().plan_first(&o, start, goal, rho).unwrap();
    let shortest = plan_vehicle(&o, start, goal, rho).unwrap();
    assert_eq!(shortest.conflicts, book.conflicts);
    for c in &book.candidates {
        let s = shortest
            .candidate(c.side)
            .expect("the shortest plan has that side too");
        assert!(
            s.path.length() <= c.path.length() + 1e-9,
            "{:?}: {} longer than the book's {}",
            c.side,
            s.path.length(),
            c.path.length()
        );
    }
    book
}

fn close(a: f64, b: f64, what: &str) {
    assert!(
        (a - b).abs() <= 1e-9 * b.abs().max(1.0),
        "{what}: {a} vs {b}"
    );
}

fn side_len(a: &VehicleAvoidance, side: Side) -> f64 {
    a.candidate(side)
        .expect("candidate on that side")
        .path
        .length()
}

const RHO: f64 = 50.0;

#[test]
fn one_obstacle_on_the_straight_segment_both_sides() {
    let (start, goal) = (
        Pose::from_xy(0.0, 0.0, 0.0),
        Pose::from_xy(1000.0, 0.0, 0.0),
    );
    let o = Circle::new(DVec2::new(500.0, 0.0), 100.0);
    let a = plan(start, goal, RHO, &[o]);
    assert_eq!(a.conflicts, [0]);
    // The direct line enters the safety circle at x = 400 and leaves at x = 600.
    assert_eq!(a.hits.len(), 1);
    close(a.hits[0].s_enter, 400.0, "s_enter");
    close(a.hits[0].s_exit, 600.0, "s_exit");
    // Left: turn left, cross to the obstacle flown clockwise over its top, cross back, turn
    // left onto the goal heading. Right: the mirror image.
    let left = ref_length(
        start.position,
        goal.position,
        &[
            turn_circle(&start, RHO, true),
            C {
                c: o.center,
                r: 100.0,
                ccw: false,
            },
            turn_circle(&goal, RHO, true),
        ],
    );
    let right = ref_length(
        start.position,
        goal.position,
        &[
            turn_circle(&start, RHO, false),
            C {
                c: o.center,
                r: 100.0,
                ccw: true,
            },
            turn_circle(&goal, RHO, false),
        ],
    );
    close(left, right, "mirror images");
    close(side_len(&a, Side::Left), left, "left");
    close(side_len(&a, Side::Right), right, "right");
    let l = a.candidate(Side::Left).unwrap();
    assert_eq!(l.path.word(), "LSRSL");
    assert_eq!(l.around, [0]);
    assert!(l.min_clearance.abs() < 1e-9, "it touches the safety circle");
    assert!(matches!(a.chosen, Ok(Chosen::Left | Chosen::Right)));
    // The left path flies above the obstacle, the right one below.
    assert!(l.path.pose_at(l.path.length() / 2.0).position.y > 99.0);
    let r = a.candidate(Side::Right).unwrap();
    assert!(r.path.pose_at(r.path.length() / 2.0).position.y < -99.0);
}

#[test]
fn a_safety_circle_tighter_than_the_turn_is_flown_at_the_turn_radius() {
    let (start, goal) = (
        Pose::from_xy(0.0, 0.0, 0.0),
        Pose::from_xy(1000.0, 0.0, 0.0),
    );
    let o = Circle::new(DVec2::new(500.0, 10.0), 20.0);
    let a = plan(start, goal, RHO, &[o]);
    let left = ref_length(
        start.position,
        goal.position,
        &[
            turn_circle(&start, RHO, true),
            C {
                c: o.center,
                r: RHO,
                ccw: false,
            },
            turn_circle(&goal, RHO, true),
        ],
    );
    close(side_len(&a, Side::Left), left, "left");
    let c = a.candidate(Side::Left).unwrap();
    close(c.min_clearance, RHO - 20.0, "clearance = ρ − safety radius");
    for seg in c.path.segments() {
        if let Segment::Arc(arc) = seg {
            assert!(arc.radius >= RHO);
        }
    }
}

/// The smallest radius of a turn from `p` (right if `!ccw`) whose circle contains the safety
/// circle, by bisection (independent of the closed form in the geometry notes).
fn enclosing_radius(p: &Pose, ccw: bool, o: &Circle) -> f64 {
    let encloses = |r: f64| (turn_circle(p, r, ccw).c - o.center).length() + o.radius <= r;
    let (mut lo, mut hi) = (1e-3, 1e6);
    assert!(encloses(hi));
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if encloses(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    hi
}

#[test]
fn obstacle_on_the_start_arc_grows_the_turn() {
    // Start heading north, goal 300 m east heading south: the direct path is RSR, its first
    // arc on the circle about (50, 0). The obstacle sits on that arc at polar angle 135°.
    let (start, goal) = (
        Pose::from_degrees(0.0, 0.0, 90.0),
        Pose::from_degrees(300.0, 0.0, -90.0),
    );
    let o = Circle::new(
        DVec2::new(50.0 - 50.0 * 0.5f64.sqrt(), 50.0 * 0.5f64.sqrt()),
        10.0,
    );
    let a = plan(start, goal, RHO, &[o]);
    assert_eq!(a.direct.word(), "RSR");
    assert_eq!(a.conflicts, [0]);
    // The arc point at angle φ is 2ρ·sin(|φ − 135°|/2) from the obstacle's centre: inside
    // for |φ − 135°| < 2·asin(R/2ρ); the arc starts at φ = 180°.
    let half = 2.0 * (10.0f64 / (2.0 * RHO)).asin();
    close(a.hits[0].s_enter, RHO * (PI / 4.0 - half), "s_enter");
    close(a.hits[0].s_exit, RHO * (PI / 4.0 + half), "s_exit");
    // Left (clockwise round it): the start turn grown until it encloses the safety circle.
    let c = a.candidate(Side::Left).expect("left candidate");
    let Segment::Arc(first) = c.path.segments()[0] else {
        panic!("starts with a turn")
    };
    let need = enclosing_radius(&start, false, &o);
    assert!(
        first.radius >= need && first.radius <= need * (1.0 + 1e-6),
        "{} vs {need}",
        first.radius
    );
    let expected = ref_length(
        start.position,
        goal.position,
        &[
            turn_circle(&start, first.radius, false),
            turn_circle(&goal, RHO, false),
        ],
    );
    close(c.path.length(), expected, "grown RSR");
    assert!(a.candidate(Side::Right).is_some());
    assert_eq!(a.chosen, Ok(Chosen::Left));
}

#[test]
fn obstacle_on_the_final_arc_grows_the_final_turn() {
    // The mirror image in time: the goal's right turn circle about (−50, 0), obstacle at 45°.
    let (start, goal) = (
        Pose::from_degrees(-300.0, 0.0, 90.0),
        Pose::from_degrees(0.0, 0.0, -90.0),
    );
    let o = Circle::new(
        DVec2::new(-50.0 + 50.0 * 0.5f64.sqrt(), 50.0 * 0.5f64.sqrt()),
        10.0,
    );
    let a = plan(start, goal, RHO, &[o]);
    let len = a.direct.length();
    let half = 2.0 * (10.0f64 / (2.0 * RHO)).asin();
    close(a.hits[0].s_exit, len - RHO * (PI / 4.0 - half), "s_exit");
    let c = a.candidate(Side::Left).expect("left candidate");
    let Some(Segment::Arc(last)) = c.path.segments().last().copied() else {
        panic!("ends with a turn")
    };
    // Flown backwards from the goal, the final turn is a left turn from the reversed pose.
    let reversed = Pose::new(goal.position, goal.heading + PI);
    let need = enclosing_radius(&reversed, true, &o);
    assert!(last.radius >= need && last.radius <= need * (1.0 + 1e-6));
    let expected = ref_length(
        start.position,
        goal.position,
        &[
            turn_circle(&start, RHO, false),
            turn_circle(&goal, last.radius, false),
        ],
    );
    close(c.path.length(), expected, "grown RSR");
}

#[test]
fn an_obstacle_tangent_to_the_path_needs_no_avoidance() {
    let (start, goal) = (
        Pose::from_xy(0.0, 0.0, 0.0),
        Pose::from_xy(1000.0, 0.0, 0.0),
    );
    let touching = Circle::new(DVec2::new(500.0, 100.0), 100.0);
    let a = plan(start, goal, RHO, &[touching]);
    assert!(a.hits.is_empty() && a.conflicts.is_empty() && a.candidates.is_empty());
    assert_eq!(a.chosen, Ok(Chosen::Direct));
    // A micrometre closer is a hit (the tolerance is 1e-9 × the scene's scale, here 1 µm).
    let a = plan(
        start,
        goal,
        RHO,
        &[Circle::new(DVec2::new(500.0, 100.0 - 2e-6), 100.0)],
    );
    assert_eq!(a.conflicts, [0]);
}

#[test]
fn two_obstacles_in_a_row() {
    let (start, goal) = (
        Pose::from_xy(0.0, 0.0, 0.0),
        Pose::from_xy(1500.0, 0.0, 0.0),
    );
    let (oa, ob) = (
        Circle::new(DVec2::new(500.0, 10.0), 100.0),
        Circle::new(DVec2::new(1000.0, -10.0), 100.0),
    );
    let a = plan(start, goal, RHO, &[oa, ob]);
    assert_eq!(a.conflicts, [0, 1]);
    for (side, ccw) in [(Side::Left, false), (Side::Right, true)] {
        let expected = ref_length(
            start.position,
            goal.position,
            &[
                turn_circle(&start, RHO, !ccw),
                C {
                    c: oa.center,
                    r: 100.0,
                    ccw,
                },
                C {
                    c: ob.center,
                    r: 100.0,
                    ccw,
                },
                turn_circle(&goal, RHO, !ccw),
            ],
        );
        let c = a.candidate(side).unwrap();
        close(c.path.length(), expected, "round both");
        assert_eq!(c.around, [0, 1]);
    }
}

#[test]
fn two_overlapping_obstacles() {
    let (start, goal) = (
        Pose::from_xy(0.0, 0.0, 0.0),
        Pose::from_xy(1000.0, 0.0, 0.0),
    );
    let (oa, ob) = (
        Circle::new(DVec2::new(450.0, 30.0), 100.0),
        Circle::new(DVec2::new(550.0, -30.0), 100.0),
    );
    assert!((oa.center - ob.center).length() < 200.0, "they overlap");
    let a = plan(start, goal, RHO, &[oa, ob]);
    assert_eq!(a.conflicts, [0, 1]);
    // Left goes over the top of the upper one (a), right under the lower one (b); each
    // path's tangents clear the other obstacle.
    let left = ref_length(
        start.position,
        goal.position,
        &[
            turn_circle(&start, RHO, true),
            C {
                c: oa.center,
                r: 100.0,
                ccw: false,
            },
            turn_circle(&goal, RHO, true),
        ],
    );
    close(side_len(&a, Side::Left), left, "left");
    close(side_len(&a, Side::Right), left, "right (mirror image)");
    let obs = Obstacles::new(&[oa, ob]).unwrap();
    for c in &a.candidates {
        assert!(obs.min_clearance(&c.path) > -1e-9);
    }
}

#[test]
fn a_ring_enclosing_the_goal_is_infeasible() {
    let ring: Vec<Circle> = (0..12)
        .map(|k| {
            let t = TAU * k as f64 / 12.0;
            Circle::new(200.0 * DVec2::new(t.cos(), t.sin()), 60.0)
        })
        .collect();
    // Neighbours 2·200·sin(15°) ≈ 103.5 m apart, less than 2 × 60: the ring is closed.
    assert!(2.0 * 200.0 * (PI / 12.0).sin() < 120.0);
    let start = Pose::from_xy(-1000.0, 0.0, 0.0);
    let goal = Pose::from_xy(0.0, 0.0, 0.0);
    let a = plan(start, goal, RHO, &ring);
    assert!(!a.conflicts.is_empty());
    assert!(a.candidates.is_empty());
    match a.chosen {
        Err(AvoidError::NoSafePath { obstacle }) => assert_eq!(obstacle, a.conflicts[0]),
        other => panic!("expected no safe path, got {other:?}"),
    }
    // Leaving the ring is just as impossible.
    let a = plan(goal, start, RHO, &ring);
    assert!(matches!(a.chosen, Err(AvoidError::NoSafePath { .. })));
    // With one obstacle of the ring removed, the gap lets the UAV in.
    let a = plan(start, goal, RHO, &ring[1..]);
    assert!(a.chosen.is_ok(), "{:?}", a.chosen);
}
