#![cfg(not(target_arch = "wasm32"))]
//! Bad input to the avoidance planner: typed errors, never a panic or a hang.

use std::time::{Duration, Instant};

use glam::DVec2;
use veer::avoid::{plan_vehicle, AvoidError, Chosen, Obstacles, MAX_OBSTACLES};
use veer::geom::{Circle, Pose};
use veer::plan::plan;
use veer::random::SplitMix64;
use veer::scenario::Scenario;

/// Uniform in [0, 1).
fn rng(g: &mut SplitMix64) -> f64 {
    g.unit()
}

#[test]
fn bad_obstacles_are_typed_errors() {
    let good = Circle::new(DVec2::new(1.0, 2.0), 3.0);
    for (bad, field) in [
        (Circle::new(DVec2::new(f64::NAN, 0.0), 1.0), "x"),
        (Circle::new(DVec2::new(0.0, f64::INFINITY), 1.0), "y"),
        (Circle::new(DVec2::ZERO, 0.0), "safety radius"),
        (Circle::new(DVec2::ZERO, -4.0), "safety radius"),
        (Circle::new(DVec2::ZERO, f64::NAN), "safety radius"),
    ] {
        match Obstacles::new(&[good, bad]) {
            Err(AvoidError::BadObstacle {
                index: 1, field: f, ..
            }) => assert_eq!(f, field),
            other => panic!("{bad:?}: {other:?}"),
        }
    }
}

#[test]
fn bad_poses_and_radii_are_typed_errors() {
    let obs = Obstacles::new(&[Circle::new(DVec2::new(50.0, 0.0), 10.0)]).unwrap();
    let p = Pose::from_xy(0.0, 0.0, 0.0);
    let q = Pose::from_xy(100.0, 0.0, 0.0);
    for (start, goal, rho) in [
        (Pose::from_xy(f64::NAN, 0.0, 0.0), q, 10.0),
        (p, Pose::from_xy(0.0, 0.0, f64::INFINITY), 10.0),
        (p, q, 0.0),
        (p, q, -1.0),
        (p, q, f64::NAN),
        (
            Pose::from_xy(-1e308, 0.0, 0.0),
            Pose::from_xy(1e308, 0.0, 0.0),
            1e-300,
        ),
    ] {
        assert!(
            matches!(
                plan_vehicle(&obs, start, goal, rho),
                Err(AvoidError::Geom(_))
            ),
            "{start:?} {goal:?} {rho}"
        );
    }
}

#[test]
fn overlapping_start_and_goal_are_fine() {
    let obs = Obstacles::new(&[Circle::new(DVec2::new(0.0, 60.0), 10.0)]).unwrap();
    let p = Pose::from_xy(0.0, 0.0, 0.0);
    // The same pose: the zero-length path, safe.
    let a = plan_vehicle(&obs, p, p, 20.0).unwrap();
    assert_eq!(a.chosen, Ok(Chosen::Direct));
    assert_eq!(a.direct.length(), 0.0);
    // Same place, opposite heading: a turn of 2ρ diameter; the left one meets the obstacle.
    let a = plan_vehicle(&obs, p, Pose::from_xy(0.0, 0.0, std::f64::consts::PI), 25.0).unwrap();
    assert!(a.chosen.is_ok(), "{:?}", a.chosen);
    let path = a.chosen_path().unwrap();
    assert!(obs.min_clearance(path) > -1e-9);
}

#[test]
fn start_or_goal_inside_names_the_obstacle_and_others_still_plan() {
    let text = include_str!("fixtures/avoid/goal_inside.json");
    let p = plan(&Scenario::from_json(text).unwrap()).unwrap();
    let e = p.vehicles[0].error.as_deref().unwrap();
    assert!(e.contains("goal") && e.contains("obstacle o3"), "{e}");
    assert!(p.vehicles[0].chosen.is_none() && p.vehicles[0].direct.is_some());
    assert!(p.vehicles[1].error.is_none() && p.vehicles[1].chosen.is_some());
    let obs = Obstacles::new(&[Circle::new(DVec2::ZERO, 10.0)]).unwrap();
    let a = plan_vehicle(
        &obs,
        Pose::from_xy(1.0, 0.0, 0.0),
        Pose::from_xy(90.0, 0.0, 0.0),
        5.0,
    )
    .unwrap();
    assert!(matches!(
        a.chosen,
        Err(AvoidError::StartInside { obstacle: 0, .. })
    ));
}

/// 10⁵ random obstacles: answers (a path or a clear error) in bounded time; one more is
/// refused with the limit in the message.
#[test]
fn a_hundred_thousand_obstacles_answer_without_hanging() {
    let mut seed = SplitMix64::new(7);
    let circles: Vec<Circle> = (0..MAX_OBSTACLES)
        .map(|_| {
            Circle::new(
                DVec2::new(rng(&mut seed) * 20_000.0, rng(&mut seed) * 20_000.0),
                5.0 + 15.0 * rng(&mut seed),
            )
        })
        .collect();
    let t = Instant::now();
    let obs = Obstacles::new(&circles).unwrap();
    let mut answered = 0;
    for k in 0..3 {
        let y = 5_000.0 + 5_000.0 * k as f64;
        let a = plan_vehicle(
            &obs,
            Pose::from_xy(-100.0, y, 0.0),
            Pose::from_xy(20_100.0, y, 0.0),
            30.0,
        )
        .unwrap();
        match &a.chosen {
            Ok(_) => {
                let path = a.chosen_path().unwrap();
                assert!(obs.is_safe(path, 1e-9 * 20_100.0));
                answered += 1;
            }
            Err(e) => assert!(
                matches!(
                    e,
                    AvoidError::NoSafePath { .. } | AvoidError::SearchLimit { .. }
                ),
                "{e}"
            ),
        }
    }
    assert!(t.elapsed() < Duration::from_secs(60), "{:?}", t.elapsed());
    eprintln!(
        "10^5 obstacles: {answered} of 3 planned in {:?}",
        t.elapsed()
    );
    let mut more = circles;
    more.push(Circle::new(DVec2::ZERO, 1.0));
    let e = Obstacles::new(&more).unwrap_err();
    assert!(
        matches!(e, AvoidError::TooManyObstacles { count, max } if count == MAX_OBSTACLES + 1 && max == MAX_OBSTACLES)
    );
    assert!(e.to_string().contains("limit of 100000"), "{e}");
}

#[test]
fn too_many_obstacles_in_a_scenario_is_refused_naming_the_limit() {
    let obstacles: Vec<String> = (0..=MAX_OBSTACLES)
        .map(|i| {
            format!(
                r#"{{"id":"o{i}","x":{},"y":0,"radius":1,"margin":0}}"#,
                i * 10
            )
        })
        .collect();
    let text = format!(
        r#"{{"vehicles":[{{"id":"u","start":{{"x":0,"y":50,"heading":0}},"goal":{{"x":100,"y":50,"heading":0}},"turn_radius":10}}],"obstacles":[{}]}}"#,
        obstacles.join(",")
    );
    let s = Scenario::from_json(&text).unwrap();
    let e = plan(&s).unwrap_err().to_string();
    assert!(
        e.starts_with("obstacles:") && e.contains("limit of 100000"),
        "{e}"
    );
}
