//! Routes through waypoints (`veer::route`): every waypoint passed exactly, given headings kept,
//! free headings no worse than a brute-force search at 1° over the same legs and never worse
//! than pointing at the next waypoint; round obstacles, every leg flown safely (checked by an
//! independent sampler), never longer than the obstacle-free route's headings with each leg
//! avoided; in time, clear of the movers at every instant; arriving together, the stretched
//! path still passes every waypoint.

mod common;
#[path = "support/flight.rs"]
mod flight;

use std::f64::consts::TAU;

use common::Rng;
use glam::DVec2;
use veer::avoid::AvoidError;
use veer::avoid::{Obstacles, Planner};
use veer::dubins;
use veer::geom::{Circle, Pose};
use veer::path::Path;
use veer::route::{self, RouteError, RoutePlan, Stop, Waypoint};
use veer::scenario::Scenario;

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

/// Up to `count` safety circles of radius 30–80 m near the middles of random legs of the
/// obstacle-free route, none containing a stop (nor within ρ of one, so that a stop's turns
/// stay free).
fn obstacles_on(rng: &mut Rng, poses: &[Pose], rho: f64, count: usize) -> Vec<Circle> {
    let mut out = Vec::new();
    for _ in 0..count * 4 {
        if out.len() == count {
            break;
        }
        let k = (rng.unit() * (poses.len() - 1) as f64) as usize;
        let (a, b) = (poses[k].position, poses[k + 1].position);
        let center = (a + b) / 2.0 + DVec2::new(rng.range(-40.0, 40.0), rng.range(-40.0, 40.0));
        let radius = rng.range(30.0, 80.0);
        if poses
            .iter()
            .all(|p| p.position.distance(center) > radius + 2.0 * rho)
        {
            out.push(Circle { center, radius });
        }
    }
    out
}

/// The length of the route through `poses` with each leg flown as its Dubins path where that
/// is safe, else as [`Planner::plan`] flies it round `obstacles` (+∞ without a path).
fn avoided_legs(poses: &[Pose], rho: f64, obstacles: &Obstacles) -> f64 {
    let mut planner = Planner::new();
    poses
        .windows(2)
        .map(|w| {
            let a = planner.plan(obstacles, w[0], w[1], rho).unwrap();
            a.chosen_path().map_or(f64::INFINITY, Path::length)
        })
        .sum()
}

/// Panics unless `path` passes each waypoint at its stop: the segment after the stop starts at
/// the waypoint (1e-9 m) with the given heading (1e-9 rad), at arc length `stop.s`.
fn assert_passes(path: &Path, waypoints: &[Waypoint], stops: &[Stop]) {
    assert_eq!(stops.len(), waypoints.len());
    let segs = path.segments();
    for (k, (w, st)) in waypoints.iter().zip(stops).enumerate() {
        let ((p, h), _) = flight::ends(&segs[st.segment]);
        assert!(
            p.distance(w.position) <= 1e-9,
            "waypoint {k}: missed by {}",
            p.distance(w.position)
        );
        if let Some(given) = w.heading {
            assert!(
                flight::angle_diff(h, given).abs() <= 1e-9,
                "waypoint {k}: heading {h}"
            );
            assert!(st.given && st.pose.heading == given);
        }
        let s: f64 = segs[..st.segment].iter().map(flight::seg_len).sum();
        assert!(
            (s - st.s).abs() <= 1e-9 * s.max(1.0),
            "waypoint {k}: s {} vs {s}",
            st.s
        );
    }
}

/// Panics unless `path` stays outside every circle, sampled every 0.25 m.
fn assert_outside(path: &Path, circles: &[Circle]) {
    let length: f64 = path.segments().iter().map(flight::seg_len).sum();
    let n = (length / 0.25).ceil() as usize;
    for i in 0..=n {
        let p = flight::position(path, 1.0, length * i as f64 / n as f64).unwrap();
        for c in circles {
            let d = p.distance(c.center);
            assert!(d >= c.radius - 1e-6, "inside a circle by {}", c.radius - d);
        }
    }
}

#[test]
fn a_route_round_obstacles_passes_every_waypoint_and_keeps_outside_every_circle() {
    let mut rng = Rng::new(23);
    let (mut planned, mut blocked, cases) = (0, 0, 40);
    for case in 0..cases {
        let (start, waypoints, goal, rho) = random_route(&mut rng, 3, 0.3);
        let free = route::plan(start, &waypoints, goal, rho).unwrap();
        let circles = obstacles_on(&mut rng, &free.poses, rho, 2);
        let obstacles = Obstacles::new(&circles).unwrap();
        let RoutePlan { avoidance, stops } = route::plan_round(
            &mut Planner::new(),
            &obstacles,
            start,
            &waypoints,
            goal,
            rho,
            Planner::plan,
        )
        .unwrap();
        // The direct route is the obstacle-free one.
        assert_eq!(avoidance.direct, free.path(), "case {case}");
        if !avoidance.conflicts.is_empty() {
            blocked += 1;
        }
        let Some(path) = avoidance.chosen_path() else {
            continue;
        };
        planned += 1;
        flight::assert_flyable(
            path,
            (start.position, start.heading),
            (goal.position, goal.heading),
            rho,
            1e-6,
            &format!("case {case}"),
        );
        assert_passes(path, &waypoints, &stops);
        assert_outside(path, &circles);
        // Never longer than flying the obstacle-free route's headings, each leg avoided.
        let baseline = avoided_legs(&free.poses, rho, &obstacles);
        assert!(
            path.length() <= baseline + 1e-9,
            "case {case}: {} > {baseline}",
            path.length()
        );
    }
    assert!(
        blocked >= cases / 2,
        "only {blocked} of {cases} routes met an obstacle"
    );
    assert!(
        planned >= cases * 9 / 10,
        "only {planned} of {cases} routes planned"
    );
}

#[test]
fn round_obstacles_a_free_heading_is_no_worse_than_a_brute_force_search_at_one_degree() {
    let mut rng = Rng::new(41);
    let mut tried = 0;
    while tried < 6 {
        let (start, mut waypoints, goal, rho) = random_route(&mut rng, 1, 0.0);
        waypoints[0].heading = None;
        let free = route::plan(start, &waypoints, goal, rho).unwrap();
        let circles = obstacles_on(&mut rng, &free.poses, rho, 1);
        let obstacles = Obstacles::new(&circles).unwrap();
        let plan = route::plan_round(
            &mut Planner::new(),
            &obstacles,
            start,
            &waypoints,
            goal,
            rho,
            Planner::plan,
        )
        .unwrap();
        if plan.avoidance.conflicts.is_empty() {
            continue;
        }
        tried += 1;
        let ours = plan
            .avoidance
            .chosen_path()
            .map_or(f64::INFINITY, Path::length);
        let w = waypoints[0].position;
        let brute = (0..360)
            .map(|i| {
                let at = Pose::new(w, (i as f64).to_radians());
                avoided_legs(&[start, at, goal], rho, &obstacles)
            })
            .fold(f64::INFINITY, f64::min);
        assert!(ours <= brute + 1e-9, "{ours} > {brute} at 1°");
    }
}

#[test]
fn a_waypoint_inside_a_safety_circle_is_named() {
    let start = Pose::from_xy(0.0, 0.0, 0.0);
    let goal = Pose::from_xy(1200.0, 0.0, 0.0);
    let waypoints = [
        Waypoint {
            position: DVec2::new(400.0, 300.0),
            heading: None,
        },
        Waypoint {
            position: DVec2::new(610.0, 20.0),
            heading: None,
        },
    ];
    let circle = Circle {
        center: DVec2::new(600.0, 0.0),
        radius: 70.0,
    };
    let obstacles = Obstacles::new(&[circle]).unwrap();
    let plan = route::plan_round(
        &mut Planner::new(),
        &obstacles,
        start,
        &waypoints,
        goal,
        50.0,
        Planner::plan,
    )
    .unwrap();
    let e = plan.avoidance.chosen.unwrap_err();
    assert!(
        matches!(
            e,
            AvoidError::WaypointInside {
                waypoint: 1,
                obstacle: 0,
                ..
            }
        ),
        "{e:?}"
    );
    assert_eq!(
        e.describe(|_| "o1".into()),
        "waypoint 1 is inside the safety circle of obstacle o1 (22.360679774997898 m from its centre, safety radius 70 m)"
    );
}

#[test]
fn a_waypoint_enclosed_by_a_ring_names_the_leg_that_cannot_reach_it() {
    let start = Pose::from_xy(0.0, 0.0, 0.0);
    let goal = Pose::from_xy(2000.0, 0.0, 0.0);
    let centre = DVec2::new(1000.0, 600.0);
    // Eight circles of radius 60 whose centres are 117.8 m apart round the waypoint.
    let ring: Vec<Circle> = (0..8)
        .map(|k| Circle {
            center: centre + 150.0 * DVec2::from_angle(k as f64 * TAU / 8.0),
            radius: 60.0,
        })
        .collect();
    let obstacles = Obstacles::new(&ring).unwrap();
    let waypoints = [Waypoint {
        position: centre,
        heading: None,
    }];
    let plan = route::plan_round(
        &mut Planner::new(),
        &obstacles,
        start,
        &waypoints,
        goal,
        30.0,
        Planner::plan,
    )
    .unwrap();
    let e = plan.avoidance.chosen.unwrap_err();
    match &e {
        AvoidError::Leg { leg: 0, error } => {
            assert!(
                matches!(**error, AvoidError::Enclosed { end: "goal", .. }),
                "{error:?}"
            )
        }
        other => panic!("{other:?}"),
    }
    assert!(
        e.describe(|i| format!("r{i}")).starts_with(
            "leg 0 of the route: no path exists: the goal is enclosed by a ring of 8 safety circles"
        ),
        "{}",
        e.describe(|i| format!("r{i}"))
    );
}

fn scenario(name: &str) -> Scenario {
    let path = format!(
        "{}/tests/fixtures/route/{name}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    Scenario::from_json(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn a_route_in_time_keeps_clear_of_the_movers_at_every_instant() {
    let s = scenario("in_time");
    let fleet = s.plan_fleet().unwrap();
    let e = &fleet.vehicles[0];
    let a = e.avoidance.as_ref().unwrap();
    // The direct route meets the intruder in time (it is clear of it at rest).
    let t = a.timed.as_ref().unwrap();
    assert!(!t.hits.is_empty() && a.hits.is_empty());
    let path = e.path().unwrap();
    let v = &s.vehicles[0];
    let speed = v.speed.unwrap();
    let (start, goal) = (v.start.to_pose(), v.goal.to_pose());
    flight::assert_flyable(
        path,
        (start.position, start.heading),
        (goal.position, goal.heading),
        v.turn_radius,
        1e-6,
        "in_time",
    );
    assert_passes(path, &v.route(), &e.stops);
    let duration = path.length() / speed;
    let steps = 20_000;
    for k in 0..=steps {
        let t = duration * k as f64 / steps as f64;
        let p = flight::position(path, speed, t).unwrap();
        for o in &s.obstacles {
            let d = p.distance(o.center_at(t));
            assert!(d >= o.safety_radius() - 1e-6, "in {} at t = {t}: {d}", o.id);
        }
    }
}

#[test]
fn arriving_together_a_stretched_route_still_passes_every_waypoint() {
    let s = scenario("together");
    let (obstacles, vehicles) = s.fleet_inputs();
    let team: Vec<veer::arrival::TeamVehicle> = vehicles
        .into_iter()
        .zip(&s.vehicles)
        .map(|(vehicle, v)| {
            let (min_speed, max_speed) = v.speeds().unwrap();
            veer::arrival::TeamVehicle {
                vehicle,
                min_speed,
                max_speed,
            }
        })
        .collect();
    let out =
        veer::arrival::plan_together(&obstacles, &team, s.separation(), s.arrival_time).unwrap();
    let st = &out.stretches[0];
    // The fixture's time is late enough that speed alone cannot absorb it.
    assert_ne!(st.method, veer::arrival::Method::Speed);
    assert!((st.path.length() / st.speed - out.time).abs() <= 1e-6);
    let v = &s.vehicles[0];
    let (start, goal) = (v.start.to_pose(), v.goal.to_pose());
    flight::assert_flyable(
        &st.path,
        (start.position, start.heading),
        (goal.position, goal.heading),
        v.turn_radius,
        1e-6,
        "together",
    );
    let stops = route::stops_at(&st.path, &v.route(), &st.stops);
    assert_passes(&st.path, &v.route(), &stops);
    assert_outside(
        &st.path,
        &s.obstacles
            .iter()
            .map(|o| o.safety_circle())
            .collect::<Vec<_>>(),
    );
}

#[test]
fn the_wire_carries_a_routes_errors() {
    use veer::timeline::{wire, Timeline};
    // A waypoint inside o1; and a waypoint ringed by eight circles (its leg has no path).
    let mut inside = scenario("waypoint_inside");
    inside.vehicles[0].speed = Some(20.0);
    let ring: Vec<String> = (0..8)
        .map(|k| {
            let a = k as f64 * TAU / 8.0;
            let (x, y) = (1000.0 + 150.0 * a.cos(), 600.0 + 150.0 * a.sin());
            format!(r#"{{"id":"r{k}","x":{x},"y":{y},"radius":60,"margin":0}}"#)
        })
        .collect();
    let ringed = Scenario::from_json(&format!(
        r#"{{"vehicles":[{{"id":"u","start":{{"x":0,"y":0,"heading":0}},"goal":{{"x":2000,"y":0,"heading":0}},"turn_radius":30,"speed":20,"waypoints":[{{"x":1000,"y":600}}]}}],"obstacles":[{}]}}"#,
        ring.join(",")
    ))
    .unwrap();
    for (s, leg) in [(inside, false), (ringed, true)] {
        let tl = Timeline::plan(&s).unwrap();
        let chosen = &tl.plans[0].as_ref().unwrap().chosen;
        assert_eq!(
            matches!(chosen, Err(AvoidError::Leg { .. })),
            leg,
            "{chosen:?}"
        );
        assert_eq!(
            matches!(chosen, Err(AvoidError::WaypointInside { .. })),
            !leg
        );
        let list = wire::encode(&tl, &tl.marks(&s));
        let d = wire::decode(&list).unwrap();
        assert_eq!(&d.plans[0].as_ref().unwrap().chosen, chosen);
        for n in 0..list.len() {
            assert!(wire::decode(&list[..n]).is_err(), "cut at {n}");
        }
    }
}
