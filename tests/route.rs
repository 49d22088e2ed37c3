//! Routes through waypoints (`veer::route`): every waypoint passed exactly, given headings kept,
//! free headings no worse than a brute-force search at 1° over the same legs and never worse
//! than pointing at the next waypoint.

mod common;

use std::f64::consts::TAU;

use common::Rng;
use glam::DVec2;
use veer::dubins;
use veer::geom::Pose;
use veer::route::{self, RouteError, Waypoint};

/// The length of the Dubins legs through `poses`.
fn legs(poses: &[Pose], rho: f64) -> f64 {
    poses
        .windows(2)
        .map(|w| dubins::shortest(w[0], w[1], rho).unwrap().length())
        .sum()
}

/// A random route: ρ in [20, 60], `n` waypoints 150–400 m apart in a wandering line, each
/// free or (with probability `fixed`) with a random heading.
fn random_route(rng: &mut Rng, n: usize, fixed: f64) -> (Pose, Vec<Waypoint>, Pose, f64) {
    let rho = rng.range(20.0, 60.0);
    let mut p = DVec2::new(rng.range(-100.0, 100.0), rng.range(-100.0, 100.0));
    let start = Pose::new(p, rng.range(0.0, TAU));
    let mut dir = rng.range(0.0, TAU);
    let mut waypoints = Vec::new();
    for _ in 0..n {
        dir += rng.range(-1.5, 1.5);
        p += DVec2::from_angle(dir) * rng.range(150.0, 400.0);
        let heading = (rng.unit() < fixed).then(|| rng.range(0.0, TAU));
        waypoints.push(Waypoint {
            position: p,
            heading,
        });
    }
    dir += rng.range(-1.5, 1.5);
    p += DVec2::from_angle(dir) * rng.range(150.0, 400.0);
    (start, waypoints, Pose::new(p, rng.range(0.0, TAU)), rho)
}

#[test]
fn a_route_passes_every_waypoint_exactly_and_keeps_given_headings() {
    let mut rng = Rng::new(17);
    for _ in 0..50 {
        let (start, waypoints, goal, rho) = random_route(&mut rng, 5, 0.4);
        let r = route::plan(start, &waypoints, goal, rho).unwrap();
        assert_eq!(r.poses.len(), waypoints.len() + 2);
        assert_eq!(r.poses[0], start);
        assert_eq!(*r.poses.last().unwrap(), goal);
        for (w, p) in waypoints.iter().zip(&r.poses[1..]) {
            assert_eq!(p.position, w.position);
            if let Some(h) = w.heading {
                assert_eq!(p.heading, h);
            }
        }
        // One path, G1 at every stop: each leg ends where the next starts, in position and
        // heading, to 1e-9 m / rad; the lengths add up.
        for (k, l) in r.legs.iter().enumerate() {
            let end = l.end_pose();
            let next = r.poses[k + 1];
            assert!((end.position - next.position).length() < 1e-9 * (1.0 + rho));
            let dh = (end.heading - next.heading).rem_euclid(TAU);
            assert!(dh.min(TAU - dh) < 1e-9, "heading at stop {}", k + 1);
            assert!((r.length_at(k + 1) - r.length_at(k) - l.length()).abs() < 1e-9);
        }
        assert!((r.path().length() - r.length()).abs() < 1e-6);
        assert!((legs(&r.poses, rho) - r.length()).abs() < 1e-9);
    }
}

#[test]
fn free_headings_are_no_worse_than_a_brute_force_search_at_one_degree() {
    let mut rng = Rng::new(5);
    for case in 0..40 {
        // Two free waypoints: every pair of whole-degree headings (360² routes).
        let (start, mut waypoints, goal, rho) = random_route(&mut rng, 2, 0.0);
        for w in &mut waypoints {
            w.heading = None;
        }
        let ours = route::plan(start, &waypoints, goal, rho).unwrap().length();
        let degree = TAU / 360.0;
        let (a, b) = (waypoints[0].position, waypoints[1].position);
        // The first leg for each heading at a, the last for each at b, then every pair.
        let first: Vec<f64> = (0..360)
            .map(|i| legs(&[start, Pose::new(a, i as f64 * degree)], rho))
            .collect();
        let last: Vec<f64> = (0..360)
            .map(|j| legs(&[Pose::new(b, j as f64 * degree), goal], rho))
            .collect();
        let mut brute = f64::INFINITY;
        for (i, f) in first.iter().enumerate() {
            for (j, l) in last.iter().enumerate() {
                let middle = legs(
                    &[
                        Pose::new(a, i as f64 * degree),
                        Pose::new(b, j as f64 * degree),
                    ],
                    rho,
                );
                brute = brute.min(f + middle + l);
            }
        }
        assert!(ours <= brute + 1e-9, "case {case}: {ours} > {brute} at 1°");
    }
}

#[test]
fn free_headings_beat_pointing_at_the_next_waypoint() {
    let mut rng = Rng::new(99);
    let (mut better, cases) = (0, 40);
    for _ in 0..cases {
        let (start, waypoints, goal, rho) = random_route(&mut rng, 6, 0.0);
        let ours = route::plan(start, &waypoints, goal, rho).unwrap().length();
        // Each waypoint's heading toward the next stop.
        let mut poses = vec![start];
        for (k, w) in waypoints.iter().enumerate() {
            let next = waypoints.get(k + 1).map_or(goal.position, |n| n.position);
            let d = next - w.position;
            poses.push(Pose::new(w.position, d.y.atan2(d.x)));
        }
        poses.push(goal);
        let naive = legs(&poses, rho);
        assert!(ours <= naive + 1e-9, "{ours} > {naive}");
        if ours < naive - 1e-6 {
            better += 1;
        }
    }
    assert!(
        better >= cases * 9 / 10,
        "shorter in only {better} of {cases}"
    );
}

#[test]
fn without_waypoints_a_route_is_the_dubins_path() {
    let start = Pose::from_xy(0.0, 0.0, 0.0);
    let goal = Pose::from_xy(400.0, 100.0, 90f64.to_radians());
    let r = route::plan(start, &[], goal, 50.0).unwrap();
    assert_eq!(r.legs, vec![dubins::shortest(start, goal, 50.0).unwrap()]);
}

#[test]
fn bad_input_is_refused_naming_the_waypoint() {
    let start = Pose::from_xy(0.0, 0.0, 0.0);
    let goal = Pose::from_xy(400.0, 0.0, 0.0);
    let bad = [
        Waypoint {
            position: DVec2::new(100.0, 0.0),
            heading: None,
        },
        Waypoint {
            position: DVec2::new(200.0, f64::NAN),
            heading: None,
        },
    ];
    let e = route::plan(start, &bad, goal, 50.0).unwrap_err();
    assert!(
        matches!(
            e,
            RouteError::NonFinite {
                index: 1,
                part: "y",
                ..
            }
        ),
        "{e:?}"
    );
    assert_eq!(
        e.to_string(),
        "waypoint 1: y must be a finite number, got NaN"
    );
    let heading = [Waypoint {
        position: DVec2::new(100.0, 0.0),
        heading: Some(f64::INFINITY),
    }];
    let e = route::plan(start, &heading, goal, 50.0).unwrap_err();
    assert!(matches!(
        e,
        RouteError::NonFinite {
            index: 0,
            part: "heading",
            ..
        }
    ));
    assert!(matches!(
        route::plan(start, &[], goal, -1.0),
        Err(RouteError::Geom(_))
    ));
}
