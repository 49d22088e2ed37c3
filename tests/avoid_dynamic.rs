#![cfg(not(target_arch = "wasm32"))]
//! Avoidance in time (`Planner::plan_timed`, `fleet::plan_fleet`) on closed-form scenes, and
//! property tests on random dynamic scenes: every returned path, flown at its speed from
//! t = 0, is checked by an independent dense check over time (fine steps, with the most the
//! distance can drop between two steps allowed for) plus the analytic minimum per segment,
//! against every moving obstacle's safety circle and every other UAV's separation.
//!
//! 48 random scenes by default; `VEER_AVOID_CASES=2000 cargo test --release --test
//! avoid_dynamic` runs more.

use glam::DVec2;
use proptest::prelude::*;
use veer::avoid::dynamic::Conflict;
use veer::avoid::traffic::{Traffic, Who};
use veer::avoid::TimedError;
use veer::avoid::{AvoidError, Chosen, Obstacles, Planner};
use veer::fleet::{plan_fleet, FleetObstacle, FleetVehicle};
use veer::geom::{Circle, Pose};
use veer::path::Path;
use veer::timed::{self, Piece};

const RHO: f64 = 50.0;
const SPEED: f64 = 20.0;

fn east(len: f64) -> (Pose, Pose) {
    (Pose::from_xy(0.0, 0.0, 0.0), Pose::from_xy(len, 0.0, 0.0))
}

/// Independent check: positions every `dt` (UAV by arc length along the path, the mover by
/// its own law), each at least R − slack − (relative speed bound)·dt/2 from the mover.
fn dense_min(path: &Path, speed: f64, other: impl Fn(f64) -> Option<DVec2>, t_end: f64) -> f64 {
    let n = 20_000;
    let t_end = t_end.min(path.length() / speed);
    (0..=n)
        .filter_map(|i| {
            let t = t_end * i as f64 / n as f64;
            other(t).map(|o| (path.pose_at(speed * t).position - o).length())
        })
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn crossing_intruder_first_conflict_time_is_the_hand_calculation() {
    // UAV east at 20 m/s; intruder from (300, −200) north at 10 m/s, safety radius 50 m:
    // inside first at t = 15 s (tests/timed.rs), closest at t = 16 s, √2000 m.
    let (s, g) = east(1000.0);
    let mut traffic = Traffic::new();
    traffic.add_obstacle(
        Who::Obstacle(0),
        DVec2::new(300.0, -200.0),
        DVec2::new(0.0, 10.0),
        50.0,
    );
    let a = Planner::new()
        .plan_timed(&Obstacles::default(), &traffic, s, g, RHO, SPEED)
        .unwrap();
    let t = a.timed.as_ref().unwrap();
    assert_eq!(t.first, Some(Conflict::Mover(0)));
    assert!((t.first_time.unwrap() - 15.0).abs() < 1e-6, "{t:?}");
    assert_eq!(t.hits.len(), 1);
    let path = a.chosen_path().expect("a detour");
    assert_ne!(a.chosen, Ok(Chosen::Direct));
    assert!(traffic.path_clear(path, SPEED, 1e-9));
    let ca = traffic.closest(0, &a.direct, SPEED, 1e-9).unwrap();
    assert!((ca.time - 16.0).abs() < 1e-9 && (ca.distance - 2000f64.sqrt()).abs() < 1e-9);
}

#[test]
fn a_head_on_intruder_forces_a_detour() {
    let (s, g) = east(1000.0);
    let mut traffic = Traffic::new();
    traffic.add_obstacle(
        Who::Obstacle(0),
        DVec2::new(1000.0, 0.0),
        DVec2::new(-20.0, 0.0),
        30.0,
    );
    let a = Planner::new()
        .plan_timed(&Obstacles::default(), &traffic, s, g, RHO, SPEED)
        .unwrap();
    assert_eq!(a.timed.as_ref().unwrap().first, Some(Conflict::Mover(0)));
    assert_eq!(a.candidates.len(), 2, "{:?}", a.chosen);
    let path = a.chosen_path().unwrap();
    assert!(path.length() > a.direct.length());
    let m = dense_min(
        path,
        SPEED,
        |t| Some(DVec2::new(1000.0 - 20.0 * t, 0.0)),
        f64::INFINITY,
    );
    assert!(m >= 30.0 - 1e-6, "{m}");
    for c in &a.candidates {
        assert!(c.min_clearance >= -1e-6, "{c:?}");
    }
}

#[test]
fn an_intruder_passing_behind_needs_no_detour_though_the_static_plan_detours() {
    // At t = 0 the intruder sits on the path at x = 500 but flies north at 40 m/s: it is
    // 500 m away when the UAV gets there.
    let (s, g) = east(1000.0);
    let at_zero = Obstacles::new(&[Circle::new(DVec2::new(500.0, 0.0), 30.0)]).unwrap();
    let frozen = Planner::new().plan(&at_zero, s, g, RHO).unwrap();
    assert_ne!(frozen.chosen, Ok(Chosen::Direct), "the static plan detours");
    let mut traffic = Traffic::new();
    traffic.add_obstacle(
        Who::Obstacle(0),
        DVec2::new(500.0, 0.0),
        DVec2::new(0.0, 40.0),
        30.0,
    );
    let a = Planner::new()
        .plan_timed(&Obstacles::default(), &traffic, s, g, RHO, SPEED)
        .unwrap();
    assert_eq!(a.chosen, Ok(Chosen::Direct));
    assert!(a.candidates.is_empty() && a.timed.unwrap().hits.is_empty());
}

#[test]
fn static_obstacles_plan_exactly_as_before_in_time() {
    let (s, g) = east(1000.0);
    let o = Obstacles::new(&[Circle::new(DVec2::new(500.0, 10.0), 40.0)]).unwrap();
    let mut p = Planner::new();
    let before = p.plan(&o, s, g, RHO).unwrap();
    let mut timed = p.plan_timed(&o, &Traffic::new(), s, g, RHO, SPEED).unwrap();
    let t = timed.timed.take().unwrap();
    assert_eq!(timed, before);
    assert_eq!(t.first, Some(Conflict::Obstacle(0)));
}

/// The worst case of issue 13 (`tests/fixtures/shortest/touching_goal.json`): one static
/// obstacle by the goal, tighter than ρ.
fn touching_goal() -> (Obstacles, Pose, Pose, f64) {
    let o = Obstacles::new(&[Circle::new(DVec2::new(614.002, 637.569), 22.623 + 5.728)]).unwrap();
    let start = Pose::new(DVec2::new(61.504, 75.185), 149.557f64.to_radians());
    let goal = Pose::new(DVec2::new(628.565, 674.884), 28.863f64.to_radians());
    (o, start, goal, 63.746)
}

#[test]
fn in_time_a_static_obstacle_is_passed_on_the_same_touching_turn() {
    // A mover far from the flight makes the plan one in time; the static obstacle is then
    // passed as the static planner passes it: a turn of radius ρ touching its safety circle
    // (886.0 m is what OMPL's BIT* reached in 10 s; the book's construction flies 1302.1 m).
    let (o, start, goal, rho) = touching_goal();
    let mut traffic = Traffic::new();
    traffic.add_obstacle(
        Who::Obstacle(1),
        DVec2::new(-5000.0, -5000.0),
        DVec2::new(-10.0, 0.0),
        30.0,
    );
    let mut p = Planner::new();
    let alone = p.plan(&o, start, goal, rho).unwrap();
    let timed = p.plan_timed(&o, &traffic, start, goal, rho, SPEED).unwrap();
    let (a, b) = (alone.chosen_path().unwrap(), timed.chosen_path().unwrap());
    assert!(b.length() <= 886.0, "{}", b.length());
    assert!(
        (a.length() - b.length()).abs() <= 1e-6,
        "{} vs {}",
        a.length(),
        b.length()
    );
    assert!(o.is_safe(b, 0.0) && traffic.path_clear(b, SPEED, 0.0));
}

#[test]
fn in_time_a_mover_that_draws_away_is_passed_on_a_touching_turn() {
    // UAV east at 20 m/s, ρ = 50 m; a mover of safety radius 30 m from (500, 40) south at
    // 2 m/s meets the direct path (at x = 500 at t = 25 s, the mover at y = −10). Passed on the
    // north, the side it draws away from, on a turn of radius ρ that touches where the mover
    // is while the UAV passes (its ghost, widened to hold it from a little earlier, when it
    // was higher): shorter than the book's avoidance circle round the ghost (the concentric
    // circle of radius ρ), and clear at every instant.
    let (s, g) = east(1000.0);
    let (centre, velocity, r) = (DVec2::new(500.0, 40.0), DVec2::new(0.0, -2.0), 30.0);
    let mut traffic = Traffic::new();
    traffic.add_obstacle(Who::Obstacle(0), centre, velocity, r);
    let a = Planner::new()
        .plan_timed(&Obstacles::default(), &traffic, s, g, RHO, SPEED)
        .unwrap();
    let t = a.timed.as_ref().unwrap();
    assert_eq!(t.first, Some(Conflict::Mover(0)));
    let ghost = t.ghosts[0].circle;
    let path = a.chosen_path().expect("a path");
    // The turn past the mover: radius ρ, clockwise, its centre below the ghost's (not the
    // concentric circle), its top below the concentric circle's.
    let turn = path.segments().iter().find_map(|seg| match seg {
        veer::path::Segment::Arc(arc) if (arc.center.x - 500.0).abs() < 1e-6 => Some(*arc),
        _ => None,
    });
    let turn = turn.unwrap_or_else(|| panic!("{path:?}"));
    assert_eq!(turn.turn, veer::geom::Turn::Right);
    assert!((turn.radius - RHO).abs() < 1e-9);
    assert!(turn.center.y < ghost.center.y - 1.0, "{turn:?} {ghost:?}");
    assert_eq!(
        a.candidate(veer::avoid::Side::Left).unwrap().around,
        vec![0]
    );
    let frozen = Obstacles::new(&[ghost]).unwrap();
    let book = Planner::new().plan_first(&frozen, s, g, RHO).unwrap();
    let book = book.chosen_path().unwrap().length();
    assert!(path.length() < book - 1.0, "{} vs {book}", path.length());
    let m = dense_min(path, SPEED, |t| Some(centre + velocity * t), f64::INFINITY);
    let dt = path.length() / SPEED / 20_000.0;
    assert!(m >= r - (SPEED + 2.0) * dt * 0.5 - 1e-6, "{m}");
}

#[test]
fn bad_speed_and_a_start_inside_a_mover_are_typed_errors() {
    let (s, g) = east(1000.0);
    let mut p = Planner::new();
    let none = Traffic::new();
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            p.plan_timed(&Obstacles::default(), &none, s, g, RHO, bad),
            Err(AvoidError::Geom(_))
        ));
    }
    let mut traffic = Traffic::new();
    traffic.add_obstacle(
        Who::Obstacle(0),
        DVec2::new(5.0, 0.0),
        DVec2::new(1.0, 0.0),
        30.0,
    );
    let a = p
        .plan_timed(&Obstacles::default(), &traffic, s, g, RHO, SPEED)
        .unwrap();
    assert!(matches!(
        a.chosen,
        Err(AvoidError::Timed(TimedError::StartInside { mover: 0, .. }))
    ));
    let msg = a
        .chosen
        .unwrap_err()
        .describe_timed(|i| format!("o{i}"), |_| "obstacle x".into());
    assert!(msg.contains("obstacle x at time 0"), "{msg}");
}

#[test]
fn two_uavs_swapping_places_are_kept_apart() {
    let a = FleetVehicle {
        start: Pose::from_xy(0.0, 0.0, 0.0),
        goal: Pose::from_xy(1000.0, 0.0, 0.0),
        rho: RHO,
        speed: Some(SPEED),
        waypoints: Vec::new(),
    };
    let b = FleetVehicle {
        start: Pose::from_xy(1000.0, 0.0, std::f64::consts::PI),
        goal: Pose::from_xy(0.0, 0.0, std::f64::consts::PI),
        rho: RHO,
        speed: Some(SPEED),
        waypoints: Vec::new(),
    };
    let f = plan_fleet(&[], &[a, b], 40.0).unwrap();
    let (pa, pb) = (f.vehicles[0].path().unwrap(), f.vehicles[1].path().unwrap());
    assert!(
        (pa.length() - 1000.0).abs() < 1e-6,
        "the first one flies straight"
    );
    assert!(f.vehicles[1].residual.is_empty() && !f.vehicles[1].ignores_vehicles);
    assert!(pb.length() > 1000.0 + 1e-6, "the second one detours");
    let qa = timed::pieces(pa, SPEED, 0.0);
    let m = dense_min(
        pb,
        SPEED,
        |t| qa.iter().find(|p| p.t0 <= t && t <= p.t1).map(|p| p.at(t)),
        pa.length() / SPEED,
    );
    assert!(
        m >= 40.0 - 1e-6 - 2.0 * SPEED * (1000.0 / SPEED / 20_000.0),
        "{m}"
    );
    let sep = f.vehicles[0]
        .approaches
        .iter()
        .find(|c| c.who == Who::Vehicle(1))
        .unwrap();
    assert!(
        sep.approach.distance >= 40.0 - 1e-6 && sep.clearance >= -1e-6,
        "{sep:?}"
    );
}

fn cases() -> u32 {
    std::env::var("VEER_AVOID_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .map_or(48, |n: u32| n.min(1_000_000))
}

type Scene = (Vec<FleetObstacle>, Vec<FleetVehicle>, f64);

fn scene() -> impl Strategy<Value = Scene> {
    let moving = (
        0.0..1.0f64,
        -1.0..1.0f64,
        10.0..40.0f64,
        0.0..std::f64::consts::TAU,
        0.0..25.0f64,
    );
    let fixed = (0.1..0.9f64, -1.0..1.0f64, 10.0..40.0f64);
    (
        prop::collection::vec(moving, 1..5),
        prop::collection::vec(fixed, 0..3),
        prop::collection::vec(
            (-100.0..100.0f64, 0.0..std::f64::consts::TAU, 10.0..30.0f64),
            1..4,
        ),
        0.0..40.0f64,
    )
        .prop_map(|(mv, fx, vs, sep)| {
            let mut obstacles: Vec<FleetObstacle> = mv
                .into_iter()
                .map(|(t, off, r, dir, sp)| FleetObstacle {
                    circle: Circle::new(DVec2::new(1000.0 * t, 300.0 * off), r),
                    velocity: sp * DVec2::new(dir.cos(), dir.sin()),
                })
                .collect();
            obstacles.extend(fx.into_iter().map(|(t, off, r)| FleetObstacle {
                circle: Circle::new(DVec2::new(1000.0 * t, 150.0 * off), r),
                velocity: DVec2::ZERO,
            }));
            let vehicles = vs
                .into_iter()
                .enumerate()
                .map(|(i, (dy, h, speed))| FleetVehicle {
                    start: Pose::from_xy(-200.0, 250.0 * i as f64 + dy - 250.0, h),
                    goal: Pose::from_xy(1200.0, 250.0 - 250.0 * i as f64, 0.0),
                    rho: 40.0,
                    speed: Some(speed),
                    waypoints: Vec::new(),
                })
                .collect();
            (obstacles, vehicles, sep)
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    #[test]
    fn every_timed_path_keeps_clear_at_every_instant((obstacles, vehicles, sep) in scene()) {
        let f = plan_fleet(&obstacles, &vehicles, sep).unwrap();
        for (k, e) in f.vehicles.iter().enumerate() {
            let Some(path) = e.path() else { continue };
            let speed = vehicles[k].speed.unwrap();
            let t_end = path.length() / speed;
            let dt = t_end / 20_000.0;
            for o in &obstacles {
                // Dense: the distance drops at most (V + |v|)·dt/2 between two instants.
                let slack = (speed + o.velocity.length()) * dt * 0.5 + 1e-6;
                let m = dense_min(path, speed, |t| Some(o.circle.center + o.velocity * t), f64::INFINITY);
                prop_assert!(m >= o.circle.radius - slack, "vehicle {k}: {m} < {}", o.circle.radius);
                // Analytic minimum per segment.
                let q = Piece::linear_from_zero(o.circle.center, o.velocity);
                for p in timed::pieces(path, speed, 0.0) {
                    let a = timed::closest(&p, &q, 1e-7).unwrap();
                    prop_assert!(a.distance >= o.circle.radius - 1e-5, "vehicle {k}: {a:?}");
                }
            }
            for (i, other) in f.vehicles.iter().enumerate() {
                let Some(op) = other.path() else { continue };
                if i == k || sep == 0.0 {
                    continue;
                }
                let residual = e.residual.iter().any(|c| c.who == Who::Vehicle(i));
                let os = vehicles[i].speed.unwrap();
                let qs = timed::pieces(op, os, 0.0);
                let slack = (speed + os) * dt * 0.5 + 1e-6;
                let m = dense_min(path, speed, |t| qs.iter().find(|p| p.t0 <= t && t <= p.t1).map(|p| p.at(t)), op.length() / os);
                if !residual {
                    prop_assert!(m >= sep - slack, "vehicles {k}, {i}: {m} < {sep}");
                } else {
                    prop_assert!(e.ignores_vehicles || other.ignores_vehicles);
                }
                // Residual conflicts are reported on both vehicles of the pair.
                prop_assert_eq!(residual, other.residual.iter().any(|c| c.who == Who::Vehicle(k)));
            }
        }
    }
}
