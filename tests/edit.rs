//! Editing by hand: hit testing, drags, keyboard and panel edits, undo/redo (the pure half of
//! the interactive app; the page only turns events into these calls).

use veer::edit::{self, ops, Drag, History, Target};
use veer::glam::DVec2;
use veer::scenario::Scenario;

fn example() -> Scenario {
    Scenario::from_json(include_str!("fixtures/scenario.json")).unwrap()
}

/// One CSS pixel = 0.5 m (a 900 px wide view of 450 m).
const M: f64 = 0.5;

#[test]
fn hit_finds_obstacle_body_edge_poses_and_heading_handles() {
    let s = example();
    let o = &s.obstacles[0];
    let (c, sr) = (o.center(), o.safety_radius());
    assert_eq!(edit::hit(&s, c, M, 6.0), Some(Target::Obstacle(0)));
    assert_eq!(
        edit::hit(&s, c + DVec2::X * (sr + 2.0 * M), M, 6.0),
        Some(Target::ObstacleEdge(0))
    );
    assert_eq!(
        edit::hit(&s, c + DVec2::Y * (sr - 2.0 * M), M, 6.0),
        Some(Target::ObstacleEdge(0))
    );
    // Well outside the safety circle: empty space.
    assert_eq!(edit::hit(&s, c + DVec2::X * (sr + 20.0 * M), M, 6.0), None);
    let start = s.vehicles[0].start.to_pose();
    assert_eq!(
        edit::hit(&s, start.position, M, 6.0),
        Some(Target::Start(0))
    );
    let knob = edit::heading_handle(start, M);
    assert_eq!(knob.distance(start.position), edit::HEADING_HANDLE_PX * M);
    assert_eq!(edit::hit(&s, knob, M, 6.0), Some(Target::StartHeading(0)));
    let goal = s.vehicles[0].goal.to_pose();
    assert_eq!(
        edit::hit(&s, edit::heading_handle(goal, M), M, 6.0),
        Some(Target::GoalHeading(0))
    );
}

#[test]
fn touch_slop_reaches_farther_than_a_mouse() {
    let s = example();
    let knob = edit::heading_handle(s.vehicles[0].start.to_pose(), M);
    let near = knob + DVec2::new(0.0, 12.0 * M);
    assert_ne!(edit::hit(&s, near, M, 6.0), Some(Target::StartHeading(0)));
    assert_eq!(edit::hit(&s, near, M, 16.0), Some(Target::StartHeading(0)));
}

#[test]
fn the_top_most_of_two_overlapping_obstacles_is_hit() {
    let mut s = example();
    let at = s.obstacles[0].center();
    ops::add_obstacle(&mut s, at, 10.0, 0.0).unwrap();
    assert_eq!(edit::hit(&s, at, M, 6.0), Some(Target::Obstacle(1)));
}

#[test]
fn dragging_an_obstacle_keeps_the_grab_offset_and_rounds_to_the_pointer() {
    let mut s = example();
    let c = s.obstacles[0].center();
    let grab = c + DVec2::new(5.0, -3.0);
    let drag = Drag::begin(&s, Target::Obstacle(0), grab).unwrap();
    assert!(drag.update(&mut s, grab + DVec2::new(40.123, 10.0), M));
    // 0.5 m per pixel → a 0.1 m resolution.
    assert_eq!((s.obstacles[0].x, s.obstacles[0].y), (240.1, 50.0));
    // Same place again: no change.
    assert!(!drag.update(&mut s, grab + DVec2::new(40.123, 10.0), M));
    // Non-finite pointer: nothing happens.
    assert!(!drag.update(&mut s, DVec2::NAN, M));
    assert_eq!((s.obstacles[0].x, s.obstacles[0].y), (240.1, 50.0));
}

#[test]
fn dragging_the_edge_sets_the_margin_never_below_zero() {
    let mut s = example();
    let o = s.obstacles[0].clone();
    let drag = Drag::begin(&s, Target::ObstacleEdge(0), o.center() + DVec2::X * 40.0).unwrap();
    drag.update(&mut s, o.center() + DVec2::X * 55.0, M);
    assert_eq!(s.obstacles[0].margin, 55.0 - o.radius);
    assert_eq!(s.obstacles[0].radius, o.radius);
    drag.update(&mut s, o.center() + DVec2::X * 3.0, M);
    assert_eq!(s.obstacles[0].margin, 0.0);
}

#[test]
fn dragging_a_heading_handle_rotates_the_pose_about_its_centre() {
    let mut s = example();
    let p = s.vehicles[0].goal;
    let at = DVec2::new(p.x, p.y);
    let drag = Drag::begin(&s, Target::GoalHeading(0), at + DVec2::X * 17.0).unwrap();
    drag.update(&mut s, at + DVec2::new(0.0, -17.0), M);
    assert_eq!(s.vehicles[0].goal.heading, 270.0);
    assert_eq!((s.vehicles[0].goal.x, s.vehicles[0].goal.y), (p.x, p.y));
    drag.update(&mut s, at + DVec2::new(-10.0, 10.0), M);
    assert_eq!(s.vehicles[0].goal.heading, 135.0);
}

#[test]
fn dragging_a_start_pose_moves_it() {
    let mut s = example();
    let p = s.vehicles[0].start;
    let drag = Drag::begin(&s, Target::Start(0), DVec2::new(p.x, p.y)).unwrap();
    drag.update(&mut s, DVec2::new(p.x - 20.0, p.y + 7.0), M);
    assert_eq!(
        (s.vehicles[0].start.x, s.vehicles[0].start.y),
        (p.x - 20.0, p.y + 7.0)
    );
    assert_eq!(s.vehicles[0].start.heading, p.heading);
}

#[test]
fn a_drag_of_something_missing_does_not_begin() {
    let s = example();
    assert!(Drag::begin(&s, Target::Obstacle(9), DVec2::ZERO).is_none());
    assert!(Drag::begin(&s, Target::GoalHeading(3), DVec2::ZERO).is_none());
}

#[test]
fn quantum_follows_the_zoom() {
    assert_eq!(edit::quantum(0.5), 0.1);
    assert_eq!(edit::quantum(1.0), 1.0);
    assert_eq!(edit::quantum(0.003), 0.001);
    assert_eq!(edit::quantum(25.0), 10.0);
    assert_eq!(edit::quantum(f64::NAN), 1e-3);
    assert_eq!(edit::round_to(12.34999, 0.1), 12.3);
    assert_eq!(edit::round_heading(-90.04), 270.0);
    assert_eq!(edit::round_heading(359.99), 0.0);
}

#[test]
fn keyboard_edits_move_rotate_resize_add_and_delete() {
    let mut s = example();
    let before = s.clone();
    assert!(ops::move_by(
        &mut s,
        Target::Obstacle(0),
        DVec2::new(10.0, -5.0)
    ));
    assert_eq!(s.obstacles[0].x, before.obstacles[0].x + 10.0);
    assert!(ops::rotate(&mut s, Target::Start(0), 15.0));
    assert_eq!(s.vehicles[0].start.heading, 15.0);
    assert!(ops::rotate(&mut s, Target::StartHeading(0), -30.0));
    assert_eq!(s.vehicles[0].start.heading, 345.0);
    assert!(
        !ops::rotate(&mut s, Target::Obstacle(0), 15.0),
        "obstacles have no heading"
    );
    assert!(ops::resize(&mut s, Target::Obstacle(0), 1.5));
    assert_eq!(s.obstacles[0].radius, before.obstacles[0].radius * 1.5);
    assert!(ops::resize(&mut s, Target::ObstacleEdge(0), 2.0));
    assert_eq!(s.obstacles[0].margin, before.obstacles[0].margin * 2.0);
    let i = ops::add_obstacle(&mut s, DVec2::new(100.0, 100.0), 20.0, 5.0).unwrap();
    assert_eq!(s.obstacles[i].id, "o2");
    assert!(s.validate().is_ok());
    assert!(ops::delete(&mut s, Target::ObstacleEdge(0)));
    assert_eq!(s.obstacles.len(), 1);
    assert_eq!(s.obstacles[0].id, "o2");
    // A fresh id fills the first gap.
    let j = ops::add_obstacle(&mut s, DVec2::ZERO, 5.0, 0.0).unwrap();
    assert_eq!(s.obstacles[j].id, "o1");
    assert!(
        !ops::delete(&mut s, Target::Start(0)),
        "vehicles are not deleted"
    );
    assert!(!ops::delete(&mut s, Target::Obstacle(7)));
}

#[test]
fn edits_that_would_break_the_scenario_are_refused_whole() {
    let mut s = example();
    let before = s.clone();
    // Beyond the supported range (|x| ≤ 10⁷ m) or overflowing to infinity: refused whole.
    assert!(!ops::move_by(
        &mut s,
        Target::Obstacle(0),
        DVec2::new(f64::MAX, 0.0)
    ));
    assert_eq!(s, before);
    // To the edge of the range (o1 is at x = 200) is fine; a metre further is not.
    assert!(ops::move_by(
        &mut s,
        Target::Obstacle(0),
        DVec2::new(1e7 - 200.0, 0.0)
    ));
    let far = s.clone();
    assert!(!ops::move_by(
        &mut s,
        Target::Obstacle(0),
        DVec2::new(1.0, 0.0)
    ));
    assert_eq!(s, far);
    s = before.clone();
    assert!(!ops::resize(&mut s, Target::Obstacle(0), f64::INFINITY));
    assert!(!ops::resize(&mut s, Target::Obstacle(0), -1.0));
    assert!(ops::add_obstacle(&mut s, DVec2::NAN, 5.0, 0.0).is_none());
    assert!(ops::add_obstacle(&mut s, DVec2::ZERO, 0.0, 0.0).is_none());
    assert_eq!(s, before);
    let e = ops::set(&mut s, ops::Param::TurnRadius(0), -5.0).unwrap_err();
    assert!(e.to_string().contains("vehicles[0].turn_radius"), "{e}");
    let e = ops::set(&mut s, ops::Param::AllMargins, f64::NAN).unwrap_err();
    assert!(e.to_string().contains("margin"), "{e}");
    assert!(ops::set(&mut s, ops::Param::Radius(5), 3.0).is_err());
    assert_eq!(s, before, "a refused edit loses nothing");
    assert!(ops::set(&mut s, ops::Param::Speed(0), 35.0).unwrap());
    assert_eq!(s.vehicles[0].speed, Some(35.0));
    assert!(ops::set(&mut s, ops::Param::AllMargins, 4.0).unwrap());
    assert!(s.obstacles.iter().all(|o| o.margin == 4.0));
}

#[test]
fn tab_order_visits_poses_then_obstacles_then_lets_focus_go() {
    let mut s = example();
    ops::add_obstacle(&mut s, DVec2::ZERO, 5.0, 0.0);
    let mut seen = vec![];
    let mut at = None;
    while let Some(t) = ops::cycle(&s, at, false) {
        seen.push(t);
        at = Some(t);
    }
    assert_eq!(
        seen,
        [
            Target::Start(0),
            Target::Goal(0),
            Target::Obstacle(0),
            Target::Obstacle(1)
        ]
    );
    assert_eq!(ops::cycle(&s, None, true), Some(Target::Obstacle(1)));
    assert_eq!(
        ops::cycle(&s, Some(Target::StartHeading(0)), false),
        Some(Target::Goal(0))
    );
    assert_eq!(ops::cycle(&s, Some(Target::Start(0)), true), None);
}

#[test]
fn undo_and_redo_restore_the_exact_scenes() {
    let mut s = example();
    let mut h = History::default();
    assert!(!h.can_undo() && !h.can_redo());
    let v0 = s.clone();
    ops::move_by(&mut s, Target::Obstacle(0), DVec2::new(1.0, 2.0));
    assert!(h.record_if_changed(&v0, &s));
    let v1 = s.clone();
    ops::rotate(&mut s, Target::Goal(0), 10.0);
    h.record(v1.clone());
    let v2 = s.clone();
    assert!(!h.record_if_changed(&v2, &s), "no change, no entry");
    s = h.undo(&s).unwrap();
    assert_eq!(s, v1);
    s = h.undo(&s).unwrap();
    assert_eq!(s, v0);
    assert!(h.undo(&s).is_none());
    s = h.redo(&s).unwrap();
    assert_eq!(s, v1);
    // A new edit after an undo drops the redo branch.
    h.record(s.clone());
    assert!(!h.can_redo());
    assert!(h.redo(&s).is_none());
}

#[test]
fn history_keeps_a_bounded_depth() {
    let mut s = example();
    let mut h = History::default();
    for _ in 0..edit::history::DEPTH + 50 {
        let before = s.clone();
        ops::move_by(&mut s, Target::Obstacle(0), DVec2::X);
        h.record(before);
    }
    let mut n = 0;
    while let Some(prev) = h.undo(&s) {
        s = prev;
        n += 1;
    }
    assert_eq!(n, edit::history::DEPTH);
}

/// The example with its obstacle moving at (3, −4) m/s.
fn moving() -> Scenario {
    let mut s = example();
    s.obstacles[0].velocity = Some(veer::scenario::Velocity { x: 3.0, y: -4.0 });
    s
}

#[test]
fn a_moving_obstacle_is_hit_where_it_is_at_the_time_shown() {
    let s = moving();
    let o = &s.obstacles[0];
    let t = 7.0;
    assert_eq!(o.center_at(t), o.center() + DVec2::new(21.0, -28.0));
    assert_eq!(
        edit::hit_at(&s, &[], o.center_at(t), M, 6.0, t),
        Some(Target::Obstacle(0))
    );
    // Its velocity arrow's tip is where it will be VELOCITY_ARROW_S later.
    let tip = edit::velocity_handle(o, t);
    assert_eq!(tip, o.center_at(t + edit::VELOCITY_ARROW_S));
    assert_eq!(
        edit::hit_at(&s, &[], tip, M, 6.0, t),
        Some(Target::Velocity(0))
    );
    assert_eq!(Target::Velocity(0).object(), Target::Obstacle(0));
    assert_eq!(Target::Velocity(0).kind(), "velocity");
    // A static obstacle has no arrow.
    let still = example();
    let o = &still.obstacles[0];
    assert_ne!(
        edit::hit(&still, o.center() + DVec2::X * 1e-3, M, 6.0),
        Some(Target::Velocity(0))
    );
}

#[test]
fn dragging_a_moving_obstacle_at_a_time_keeps_it_under_the_pointer() {
    let mut s = moving();
    let t = 7.0;
    let grab = s.obstacles[0].center_at(t);
    let drag = Drag::begin_at(&s, Target::Obstacle(0), grab, t).unwrap();
    assert!(drag.update(&mut s, grab + DVec2::new(10.0, 20.0), M));
    let o = &s.obstacles[0];
    assert_eq!(o.center_at(t), grab + DVec2::new(10.0, 20.0));
    assert_eq!(o.velocity(), DVec2::new(3.0, -4.0), "it keeps its velocity");
}

#[test]
fn dragging_the_velocity_tip_sets_the_velocity_that_puts_it_there() {
    let mut s = moving();
    let t = 5.0;
    let tip = edit::velocity_handle(&s.obstacles[0], t);
    let drag = Drag::begin_at(&s, Target::Velocity(0), tip, t).unwrap();
    let p0 = s.obstacles[0].center();
    // Pull the tip to 150 m east of the start point: v = 150 / (t + 10 s) = 10 m/s.
    assert!(drag.update(&mut s, p0 + DVec2::new(150.0, 0.0), M));
    assert_eq!(s.obstacles[0].velocity(), DVec2::new(10.0, 0.0));
    assert_eq!(s.obstacles[0].center(), p0, "the start point stays");
    assert_eq!(
        edit::velocity_handle(&s.obstacles[0], t),
        p0 + DVec2::new(150.0, 0.0)
    );
    // Onto the start point: it stops (no velocity is written).
    assert!(drag.update(&mut s, p0, M));
    assert_eq!(s.obstacles[0].velocity, None);
    assert!(!drag.update(&mut s, DVec2::NAN, M));
    // Values are rounded as finely as the pointer moves them: 1 px = 0.5 m → 0.01 m/s here.
    let drag = Drag::begin_at(&moving(), Target::Velocity(0), tip, t).unwrap();
    let mut s = moving();
    drag.update(&mut s, p0 + DVec2::new(150.123, 30.0), M);
    assert_eq!(s.obstacles[0].velocity(), DVec2::new(10.01, 2.0));
}

#[test]
fn the_panel_sets_a_velocity_and_zero_makes_it_static() {
    let mut s = example();
    assert!(ops::set(&mut s, ops::Param::VelocityX(0), 4.0).unwrap());
    assert_eq!(s.obstacles[0].velocity(), DVec2::new(4.0, 0.0));
    assert!(ops::set(&mut s, ops::Param::VelocityY(0), -2.5).unwrap());
    assert_eq!(s.obstacles[0].velocity(), DVec2::new(4.0, -2.5));
    assert!(ops::set(&mut s, ops::Param::VelocityX(0), 0.0).unwrap());
    assert!(ops::set(&mut s, ops::Param::VelocityY(0), 0.0).unwrap());
    assert_eq!(s.obstacles[0].velocity, None);
    // A non-finite velocity is refused whole, naming the field.
    let before = s.clone();
    let e = ops::set(&mut s, ops::Param::VelocityX(0), f64::NAN).unwrap_err();
    assert!(e.to_string().contains("obstacles[0].velocity"), "{e}");
    assert_eq!(s, before);
    assert!(ops::set(&mut s, ops::Param::VelocityX(5), 1.0).is_err());
}

/// "Arrive together" from the panel: on, at a time or the earliest; off drops the time; a
/// vehicle without a speed, or a time out of range, is refused naming the field, the scene
/// unchanged.
#[test]
fn set_arrival_asks_for_a_common_arrival_or_refuses_naming_the_field() {
    let mut s = example();
    s.vehicles[0].speed = Some(20.0);
    assert_eq!(ops::set_arrival(&mut s, true, None), Ok(true));
    assert!(s.arrive_together && s.arrival_time.is_none());
    assert_eq!(ops::set_arrival(&mut s, true, Some(90.0)), Ok(true));
    assert_eq!(s.arrival_time, Some(90.0));
    assert_eq!(
        ops::set_arrival(&mut s, true, Some(90.0)),
        Ok(false),
        "no change"
    );
    let before = s.clone();
    match ops::set_arrival(&mut s, true, Some(-1.0)) {
        Err(veer::scenario::ScenarioError::Invalid { field, .. }) => {
            assert_eq!(field, "arrival_time")
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(s, before);
    assert_eq!(ops::set_arrival(&mut s, false, Some(90.0)), Ok(true));
    assert!(
        !s.arrive_together && s.arrival_time.is_none(),
        "off drops the time"
    );
    s.vehicles[0].speed = None;
    let before = s.clone();
    match ops::set_arrival(&mut s, true, None) {
        Err(veer::scenario::ScenarioError::Invalid { field, .. }) => {
            assert_eq!(field, "vehicles[0].speed")
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(s, before);
}

fn route() -> Scenario {
    Scenario::from_json(include_str!("fixtures/route/static.json")).unwrap()
}

/// The plans the page draws of `s` (a route: planned whole, as the extras plan it).
fn drawn(s: &Scenario) -> Vec<Option<veer::avoid::VehicleAvoidance>> {
    veer::plan::drawn_plans(s).unwrap()
}

#[test]
fn a_waypoint_is_hit_and_dragged_and_its_knob_gives_it_a_heading() {
    let mut s = route();
    let plans = drawn(&s);
    let w = DVec2::new(400.0, 300.0);
    assert_eq!(
        edit::hit_at(&s, &plans, w + DVec2::X * 3.0 * M, M, 6.0, 0.0),
        Some(Target::Waypoint(0, 0))
    );
    // The free waypoint's knob lies along the heading its route passes it at.
    let knob = edit::waypoint_handle(&s.vehicles[0], plans[0].as_ref(), 0, M).unwrap();
    assert_eq!(
        edit::hit_at(&s, &plans, knob, M, 6.0, 0.0),
        Some(Target::WaypointHeading(0, 0))
    );
    // Without plans a free waypoint has no knob; a given heading always has one.
    assert_ne!(
        edit::hit(&s, knob, M, 6.0),
        Some(Target::WaypointHeading(0, 0))
    );
    let given = edit::heading_handle(veer::geom::Pose::from_degrees(800.0, -300.0, 0.0), M);
    assert_eq!(
        edit::hit(&s, given, M, 6.0),
        Some(Target::WaypointHeading(0, 1))
    );

    // Dragged by its ring: the grab offset is kept, the position rounded to the pointer.
    let grab = w + DVec2::new(2.0, -1.0);
    let drag = Drag::begin(&s, Target::Waypoint(0, 0), grab).unwrap();
    assert!(drag.update(&mut s, grab + DVec2::new(50.26, -20.04), M));
    assert_eq!(
        (s.vehicles[0].waypoints[0].x, s.vehicles[0].waypoints[0].y),
        (450.3, 280.0)
    );
    assert_eq!(s.vehicles[0].waypoints[0].heading, None);

    // Its knob dragged to due north of it: heading 90°, now given.
    let at = DVec2::new(450.3, 280.0);
    let drag = Drag::begin(&s, Target::WaypointHeading(0, 0), knob).unwrap();
    assert!(drag.update(&mut s, at + DVec2::Y * 40.0, M));
    assert_eq!(s.vehicles[0].waypoints[0].heading, Some(90.0));
    s.validate().unwrap();
}

#[test]
fn a_free_waypoints_heading_is_the_one_its_route_passes_it_at() {
    let s = route();
    let plans = drawn(&s);
    let plan = veer::plan::plan(&s).unwrap();
    let stops = &plan.vehicles[0].waypoints;
    for (k, stop) in stops.iter().enumerate() {
        let h = edit::waypoint_heading(&s.vehicles[0], plans[0].as_ref(), k).unwrap();
        // As `veer plan` reports it, to the 0.1° the page rounds a heading to.
        let diff = (h - stop.heading + 540.0).rem_euclid(360.0) - 180.0;
        assert!(
            diff.abs() <= 0.05 + 1e-9,
            "waypoint {k}: {h} against {}",
            stop.heading
        );
        assert_eq!(stop.given, s.vehicles[0].waypoints[k].heading.is_some());
    }
    // Without a plan only a given heading is known.
    assert_eq!(edit::waypoint_heading(&s.vehicles[0], None, 0), None);
    assert_eq!(edit::waypoint_heading(&s.vehicles[0], None, 1), Some(0.0));
    assert_eq!(edit::waypoint_heading(&s.vehicles[0], None, 2), None);
}

#[test]
fn waypoints_are_added_where_they_lengthen_the_route_least_moved_turned_and_deleted() {
    let mut s = route();
    // Near the line from the start (0, 0) to the first waypoint (400, 300): first in the route.
    assert_eq!(
        ops::add_waypoint(&mut s, 0, Some(DVec2::new(200.0, 160.0))),
        Some(0)
    );
    let w = &s.vehicles[0].waypoints;
    assert_eq!(
        (w.len(), w[0].x, w[0].y, w[0].heading),
        (3, 200.0, 160.0, None)
    );
    // Near the goal (1200, 0): between the last waypoint and the goal.
    assert_eq!(
        ops::add_waypoint(&mut s, 0, Some(DVec2::new(1000.0, -100.0))),
        Some(3)
    );
    // Without a place: halfway along the longest straight line whose middle is clear. That of
    // (400, 300)–(800, −300), (600, 0), is inside o1; the next, (800, −300)–(1000, −100), is not.
    assert_eq!(ops::add_waypoint(&mut s, 0, None), Some(3));
    let w = &s.vehicles[0].waypoints[3];
    assert_eq!((w.x, w.y), (900.0, -200.0));
    // No such vehicle, or nowhere.
    assert_eq!(ops::add_waypoint(&mut s, 1, None), None);
    assert_eq!(ops::add_waypoint(&mut s, 0, Some(DVec2::NAN)), None);
    s.validate().unwrap();

    // The keyboard: move it, give it a heading, turn it, free it, delete it.
    let t = Target::Waypoint(0, 3);
    assert!(ops::move_by(&mut s, t, DVec2::new(5.0, -5.0)));
    assert_eq!(
        (s.vehicles[0].waypoints[3].x, s.vehicles[0].waypoints[3].y),
        (905.0, -205.0)
    );
    assert!(
        !ops::rotate(&mut s, t, 5.0),
        "a free heading has nothing to turn"
    );
    assert!(ops::set_waypoint_heading(&mut s, 0, 3, Some(-30.04)));
    assert_eq!(s.vehicles[0].waypoints[3].heading, Some(330.0));
    assert!(ops::rotate(&mut s, Target::WaypointHeading(0, 3), 45.0));
    assert_eq!(s.vehicles[0].waypoints[3].heading, Some(15.0));
    assert!(!ops::set_waypoint_heading(&mut s, 0, 3, Some(f64::NAN)));
    assert!(ops::set_waypoint_heading(&mut s, 0, 3, None));
    assert!(!ops::set_waypoint_heading(&mut s, 0, 9, None));
    assert_eq!(s.vehicles[0].waypoints[3].heading, None);
    assert!(ops::delete(&mut s, Target::WaypointHeading(0, 3)));
    assert_eq!(s.vehicles[0].waypoints.len(), 4);
    assert!(!ops::delete(&mut s, Target::Waypoint(0, 4)));
    assert!(!Target::Waypoint(0, 4).exists_in(&s));
    assert!(Target::Waypoint(0, 3).exists_in(&s));
}

#[test]
fn a_route_past_the_formats_limit_is_refused_naming_the_field() {
    let mut s = route();
    while s.vehicles[0].waypoints.len() < veer::scenario::MAX_WAYPOINTS {
        ops::add_waypoint(&mut s, 0, None).unwrap();
    }
    s.validate().unwrap();
    ops::add_waypoint(&mut s, 0, None).unwrap();
    let e = s.validate().unwrap_err().to_string();
    assert!(e.starts_with("vehicles[0].waypoints:"), "{e}");
}

#[test]
fn tab_order_visits_a_routes_waypoints_between_its_start_and_goal() {
    let s = route();
    let mut order = Vec::new();
    let mut at = None;
    while let Some(t) = ops::cycle(&s, at, false) {
        order.push(t);
        at = Some(t);
    }
    use Target::*;
    assert_eq!(
        order,
        [
            Start(0),
            Waypoint(0, 0),
            Waypoint(0, 1),
            Goal(0),
            Obstacle(0)
        ]
    );
    assert_eq!(
        ops::cycle(&s, Some(WaypointHeading(0, 1)), true),
        Some(Waypoint(0, 0))
    );
    assert_eq!(Target::WaypointHeading(0, 1).kind(), "waypoint-heading");
    assert_eq!(Target::WaypointHeading(0, 1).index(), 0);
    assert_eq!(Target::WaypointHeading(0, 1).waypoint(), Some(1));
}
