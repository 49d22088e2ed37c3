#![cfg(not(target_arch = "wasm32"))]
//! Closest approach in time (`veer::timed`): the closed form for lines against a hand
//! calculation, and the branch and bound for arcs against a dense brute force (10⁵ samples):
//! its lower bound is never above the sampled minimum and its attained distance is within the
//! tolerance of it.

use std::f64::consts::TAU;

use glam::DVec2;
use veer::geom::{Pose, Turn};
use veer::path::{Arc, Line, Segment};
use veer::random::SplitMix64;
use veer::timed::{closest, first_inside, Piece};

/// Uniform in [0, 1).
fn rng(g: &mut SplitMix64) -> f64 {
    g.unit()
}

/// The least distance of 10⁵ + 1 evenly spaced instants of the common interval.
fn brute(a: &Piece, b: &Piece) -> (f64, f64) {
    let (t0, t1) = (a.t0.max(b.t0), a.t1.min(b.t1));
    let n = 100_000;
    (0..=n)
        .map(|i| {
            let t = t0 + (t1 - t0) * i as f64 / n as f64;
            ((a.at(t) - b.at(t)).length(), t)
        })
        .fold((f64::INFINITY, 0.0), |x, y| if y.0 < x.0 { y } else { x })
}

#[test]
fn crossing_intruder_closed_form_matches_the_hand_calculation() {
    // UAV east along y = 0 at 20 m/s; intruder from (300, −200) north at 10 m/s.
    // r(t) = (20t − 300, 200 − 10t); d|r|²/dt = 1000t − 16000 = 0 at t = 16 s, r = (20, 40),
    // d = √2000 m.
    let uav = Piece::of_segment(
        &Segment::Line(Line {
            start: DVec2::ZERO,
            end: DVec2::new(1000.0, 0.0),
        }),
        0.0,
        20.0,
    );
    let intruder = Piece::linear_from_zero(DVec2::new(300.0, -200.0), DVec2::new(0.0, 10.0));
    let a = closest(&uav, &intruder, 1e-9).unwrap();
    assert!((a.time - 16.0).abs() < 1e-12, "{a:?}");
    assert!((a.distance - 2000f64.sqrt()).abs() < 1e-12, "{a:?}");
    assert_eq!(a.lower, a.distance);
    assert!((a.uav - DVec2::new(320.0, 0.0)).length() < 1e-12);
    assert!((a.other - DVec2::new(300.0, -40.0)).length() < 1e-12);
    // Inside 50 m: |r|² = 2500 ⇔ t² − 32t + 255 = 0, first at t = 15 s.
    let t = first_inside(&uav, &intruder, 50.0, 1e-9).unwrap();
    assert!((t - 15.0).abs() < 1e-9, "{t}");
    assert_eq!(first_inside(&uav, &intruder, 44.0, 1e-9), None);
    assert!((a.clearance(50.0) - (2000f64.sqrt() - 50.0)).abs() < 1e-12);
}

#[test]
fn pieces_that_do_not_overlap_in_time_have_no_approach() {
    let line = Segment::Line(Line {
        start: DVec2::ZERO,
        end: DVec2::new(100.0, 0.0),
    });
    let a = Piece::of_segment(&line, 0.0, 10.0);
    let b = Piece::of_segment(&line, 20.0, 10.0);
    assert!(closest(&a, &b, 1e-9).is_none());
    assert!(first_inside(&a, &b, 1e9, 1e-9).is_none());
}

fn random_arc(seed: &mut SplitMix64) -> Segment {
    let start = Pose::from_xy(
        400.0 * rng(seed) - 200.0,
        400.0 * rng(seed) - 200.0,
        TAU * rng(seed),
    );
    let turn = if rng(seed) < 0.5 {
        Turn::Left
    } else {
        Turn::Right
    };
    Segment::Arc(Arc::from_pose(
        &start,
        5.0 + 95.0 * rng(seed),
        turn,
        0.05 + 6.2 * rng(seed),
    ))
}

#[test]
fn arc_against_a_moving_point_agrees_with_a_dense_brute_force() {
    let mut seed = SplitMix64::new(7);
    let tol = 1e-6;
    for case in 0..150 {
        let arc = random_arc(&mut seed);
        let speed = 5.0 + 40.0 * rng(&mut seed);
        let t0 = 10.0 * rng(&mut seed);
        let uav = Piece::of_segment(&arc, t0, speed);
        let p = DVec2::new(
            600.0 * rng(&mut seed) - 300.0,
            600.0 * rng(&mut seed) - 300.0,
        );
        let v = DVec2::new(60.0 * rng(&mut seed) - 30.0, 60.0 * rng(&mut seed) - 30.0);
        let other = Piece::linear_from_zero(p, v);
        let a = closest(&uav, &other, tol).unwrap();
        let (b, _) = brute(&uav, &other);
        // lower ≤ true minimum ≤ brute; distance is attained, so ≥ the true minimum.
        assert!(
            a.lower <= b + 1e-9,
            "case {case}: lower {} above brute {b}",
            a.lower
        );
        assert!(a.distance - a.lower <= tol + 1e-9, "case {case}: {a:?}");
        assert!(
            a.distance <= b + tol + 1e-9,
            "case {case}: {a:?} vs brute {b}"
        );
        // The sampled minimum is at most one half-step of relative motion above the truth.
        let step = (uav.t1 - uav.t0) / 100_000.0;
        assert!(b - a.distance <= (speed + v.length()) * step, "case {case}");
        // Reported positions are the pieces' positions at the time.
        assert!((a.uav - uav.at(a.time)).length() < 1e-9);
        assert!((a.other - other.at(a.time)).length() < 1e-9);
        // first_inside agrees: clearly inside → found; found → really inside.
        for r in [b - 1.0, b + 1.0, a.distance + 1e-3] {
            match first_inside(&uav, &other, r, 1e-9) {
                Some(t) => assert!((uav.at(t) - other.at(t)).length() < r, "case {case}"),
                None => assert!(b >= r - 1e-9, "case {case}: missed {r} (brute {b})"),
            }
        }
    }
}

#[test]
fn arc_against_an_arc_agrees_with_a_dense_brute_force() {
    let mut seed = SplitMix64::new(11);
    let tol = 1e-6;
    for case in 0..100 {
        let a1 = Piece::of_segment(&random_arc(&mut seed), 0.0, 10.0 + 30.0 * rng(&mut seed));
        let a2 = Piece::of_segment(
            &random_arc(&mut seed),
            5.0 * rng(&mut seed),
            10.0 + 30.0 * rng(&mut seed),
        );
        let Some(a) = closest(&a1, &a2, tol) else {
            continue;
        };
        let (b, _) = brute(&a1, &a2);
        assert!(a.lower <= b + 1e-9, "case {case}");
        assert!(a.distance <= b + tol + 1e-9, "case {case}: {a:?} vs {b}");
    }
}

#[test]
fn first_inside_finds_the_earliest_entry_on_an_arc() {
    // A UAV on a left turn of radius 100 about the origin from (100, 0) at 10 m/s; a point
    // resting at (0, 100): the UAV passes through it at t = (π/2)·100/10.
    let arc = Segment::Arc(Arc::from_pose(
        &Pose::from_xy(100.0, 0.0, std::f64::consts::FRAC_PI_2),
        100.0,
        Turn::Left,
        std::f64::consts::PI,
    ));
    let uav = Piece::of_segment(&arc, 0.0, 10.0);
    let rest = Piece::linear_from_zero(DVec2::new(0.0, 100.0), DVec2::ZERO);
    let t = first_inside(&uav, &rest, 10.0, 1e-9).unwrap();
    // Inside 10 m when the chord 2·100·sin(Δθ/2) < 10: Δθ = 2 asin(0.05).
    let expect = (std::f64::consts::FRAC_PI_2 - 2.0 * 0.05f64.asin()) * 10.0;
    assert!((t - expect).abs() < 1e-6, "{t} vs {expect}");
    let a = closest(&uav, &rest, 1e-9).unwrap();
    assert!(
        a.distance < 1e-6 && (a.time - 5.0 * std::f64::consts::PI).abs() < 1e-3,
        "{a:?}"
    );
}

/// The closest approach of a flight to a path is the pair of pieces that comes closest, the
/// first in the path's × the flight's order where several tie (`closest_to` skips a pair only
/// where a quick bound proves it farther than the best so far).
#[test]
fn closest_to_is_the_first_closest_pair_of_pieces() {
    use veer::avoid::traffic::closest_to;
    use veer::dubins::Dubins;
    use veer::timed::pieces;
    let mut s = SplitMix64::new(11);
    let pose = |s: &mut SplitMix64| Pose::from_xy(400.0 * rng(s), 400.0 * rng(s), TAU * rng(s));
    for _ in 0..300 {
        let path = Dubins::new(pose(&mut s), pose(&mut s), 20.0 + 40.0 * rng(&mut s))
            .unwrap()
            .shortest()
            .to_path();
        let other = Dubins::new(pose(&mut s), pose(&mut s), 20.0 + 40.0 * rng(&mut s))
            .unwrap()
            .shortest()
            .to_path();
        let (speed, other_speed) = (10.0 + 20.0 * rng(&mut s), 10.0 + 20.0 * rng(&mut s));
        let flight = pieces(&other, other_speed, 30.0 * rng(&mut s));
        let mut first: Option<veer::timed::Approach> = None;
        for p in &pieces(&path, speed, 0.0) {
            for q in &flight {
                if let Some(a) = closest(p, q, 1e-6) {
                    if first.is_none_or(|b| a.distance < b.distance) {
                        first = Some(a);
                    }
                }
            }
        }
        assert_eq!(closest_to(&flight, &path, speed, 1e-6), first);
    }
}

/// Two arcs turning at the same rate (two UAVs with the same speed and turn radius, or radii in
/// the ratio of their speeds): the closed form's approach is the least distance of a dense
/// brute force, the earliest where it is constant (two UAVs looping in step).
#[test]
fn co_rotating_arcs_agree_with_a_dense_brute_force() {
    use veer::timed::Motion;
    let mut seed = SplitMix64::new(29);
    for case in 0..200 {
        let omega = (0.05 + 0.5 * rng(&mut seed)) * if case % 2 == 0 { 1.0 } else { -1.0 };
        let piece = |seed: &mut SplitMix64, t0: f64| Piece {
            motion: Motion::Circular {
                center: DVec2::new(200.0 * rng(seed), 200.0 * rng(seed)),
                radius: 20.0 + 80.0 * rng(seed),
                angle0: TAU * rng(seed),
                omega,
            },
            t0,
            t1: t0 + 5.0 + 60.0 * rng(seed),
        };
        let a1 = piece(&mut seed, 0.0);
        let t0 = 10.0 * rng(&mut seed);
        let mut a2 = piece(&mut seed, t0);
        if case % 5 == 0 {
            // The same loop, half a turn apart: a constant distance.
            a2.motion = match (a1.motion, a2.motion) {
                (
                    Motion::Circular {
                        center,
                        radius,
                        angle0,
                        ..
                    },
                    _,
                ) => Motion::Circular {
                    center,
                    radius,
                    angle0: angle0 + std::f64::consts::PI + omega * a2.t0,
                    omega,
                },
                (m, _) => m,
            };
        }
        let Some(a) = closest(&a1, &a2, 1e-6) else {
            continue;
        };
        let (b, _) = brute(&a1, &a2);
        assert!(a.distance <= b + 1e-9, "case {case}: {a:?} vs brute {b}");
        // Below the samples only by what falls between them.
        assert!(a.distance >= b - 1e-4, "case {case}: {a:?} vs brute {b}");
        assert_eq!(a.lower, a.distance, "case {case}: exact");
        assert!(
            a.time >= a1.t0.max(a2.t0) && a.time <= a1.t1.min(a2.t1),
            "case {case}"
        );
        if case % 5 == 0 {
            assert_eq!(
                a.time,
                a1.t0.max(a2.t0),
                "case {case}: constant, the earliest"
            );
        }
    }
}
