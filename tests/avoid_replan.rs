//! Replanning with one `Planner` kept between plans (as the web app does on every pointer
//! move, reusing the tangent tries of the previous search) gives exactly what a fresh planner
//! gives: obstacles dragged one at a time, several at once, added and removed, and a second
//! vehicle planned in between.

use glam::DVec2;
use veer::avoid::{plan_vehicle, Obstacles, Planner};
use veer::geom::{Circle, Pose};

/// The busy sky's safety circles, start and goal, and turn radius.
fn sky(seed: u64, count: usize) -> (Vec<Circle>, Pose, Pose, f64) {
    let sc = veer::presets::busy_sky(seed, count);
    let v = &sc.vehicles[0];
    let circles = sc.obstacles.iter().map(|o| o.safety_circle()).collect();
    (circles, v.start.to_pose(), v.goal.to_pose(), v.turn_radius)
}

/// Plans with the kept planner and with a fresh one, and asserts they agree.
fn check(planner: &mut Planner, circles: &[Circle], start: Pose, goal: Pose, rho: f64) {
    let Ok(obstacles) = Obstacles::new(circles) else {
        panic!("bad obstacles");
    };
    let kept = planner.plan(&obstacles, start, goal, rho);
    let fresh = plan_vehicle(&obstacles, start, goal, rho);
    assert_eq!(kept, fresh);
}

/// The obstacle whose centre is nearest `p`.
fn nearest(circles: &[Circle], p: DVec2) -> usize {
    (0..circles.len())
        .min_by(|&a, &b| {
            (circles[a].center - p)
                .length()
                .total_cmp(&(circles[b].center - p).length())
        })
        .unwrap_or(0)
}

#[test]
fn dragging_one_obstacle_replans_as_a_fresh_planner() {
    for seed in 1..=4 {
        let (mut circles, start, goal, rho) = sky(seed, 200);
        let mut planner = Planner::new();
        for at in [DVec2::new(1000.0, 500.0), DVec2::new(400.0, 150.0)] {
            let k = nearest(&circles, at);
            let c0 = circles[k].center;
            for i in 0..=24 {
                let a = i as f64 / 24.0 * std::f64::consts::TAU;
                circles[k].center = c0 + 150.0 * DVec2::new(a.sin(), 1.0 - a.cos());
                check(&mut planner, &circles, start, goal, rho);
            }
        }
    }
}

#[test]
fn other_edits_between_replans_give_a_fresh_planners_plan() {
    let (mut circles, start, goal, rho) = sky(7, 150);
    let mut planner = Planner::new();
    check(&mut planner, &circles, start, goal, rho);
    // Several obstacles moved and one grown at once.
    for k in [3, 40, 77] {
        circles[k].center += DVec2::new(35.0, -20.0);
    }
    circles[10].radius += 25.0;
    check(&mut planner, &circles, start, goal, rho);
    // Too many changed to replay.
    for c in circles.iter_mut().take(20) {
        c.center.x += 5.0;
    }
    check(&mut planner, &circles, start, goal, rho);
    // An obstacle removed, then one added.
    circles.remove(5);
    check(&mut planner, &circles, start, goal, rho);
    circles.push(Circle::new(DVec2::new(1000.0, 500.0), 60.0));
    check(&mut planner, &circles, start, goal, rho);
    // Another vehicle, then this one again with the goal turned, then the turn radius changed.
    check(&mut planner, &circles, goal, start, rho);
    check(&mut planner, &circles, start, goal, rho);
    let turned = Pose::from_xy(goal.position.x, goal.position.y, 1.0);
    check(&mut planner, &circles, start, turned, rho);
    check(&mut planner, &circles, start, turned, rho + 10.0);
    // An obstacle moved onto the start, then back.
    let k = nearest(&circles, start.position);
    let was = circles[k].center;
    circles[k].center = start.position + DVec2::new(60.0, 0.0);
    check(&mut planner, &circles, start, goal, rho);
    circles[k].center = was;
    check(&mut planner, &circles, start, goal, rho);
}
