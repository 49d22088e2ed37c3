//! The panel's summary: which path is flown and why, each path's marked word, and where a
//! failure is.

use veer::scenario::Scenario;
use veer::summary;

fn summarise(s: &Scenario) -> summary::VehicleSummary {
    let obstacles = veer::plan::static_obstacles(s).unwrap();
    let plan = veer::plan::static_plans(s, &obstacles).remove(0);
    summary::vehicle(s, 0, plan.as_ref(), &obstacles)
}

fn example() -> Scenario {
    Scenario::from_json(include_str!("fixtures/scenario.json")).unwrap()
}

#[test]
fn an_obstacle_on_the_path_gives_a_detour_with_its_arc_in_brackets() {
    let s = example();
    let sum = summarise(&s);
    assert_eq!(sum.id, "uav1");
    let names: Vec<_> = sum.paths.iter().map(|p| p.name).collect();
    assert_eq!(names, ["direct", "left", "right"]);
    let direct = &sum.paths[0];
    assert!(direct.min_clearance < 0.0, "the direct path enters o1");
    assert!(!direct.word.contains('['));
    let chosen: Vec<_> = sum.paths.iter().filter(|p| p.chosen).collect();
    assert_eq!(chosen.len(), 1);
    assert_eq!(Some(chosen[0].name), sum.chosen);
    assert_ne!(sum.chosen, Some("direct"));
    for p in &sum.paths[1..] {
        // Five segments, the middle one round o1.
        assert_eq!(p.word.split(' ').count(), 5, "{}", p.word);
        assert_eq!(
            p.word.split(' ').nth(2).map(|w| w.starts_with('[')),
            Some(true),
            "{}",
            p.word
        );
        assert!(p.min_clearance > -1e-6);
    }
    let (l, r) = (sum.paths[1].length, sum.paths[2].length);
    assert!(sum.reason.contains("o1's safety circle"), "{}", sum.reason);
    assert!(
        sum.reason
            .contains(&format!("{:.1} m shorter", (l - r).abs())),
        "{}",
        sum.reason
    );
    assert!(sum.fault.is_none());
}

#[test]
fn a_clear_sky_flies_the_direct_path() {
    let mut s = example();
    s.obstacles.clear();
    let sum = summarise(&s);
    assert_eq!(sum.chosen, Some("direct"));
    assert_eq!(sum.paths.len(), 1);
    assert!(sum.paths[0].chosen);
    assert!(
        sum.reason.starts_with("The direct Dubins path ("),
        "{}",
        sum.reason
    );
    assert_eq!(sum.paths[0].min_clearance, f64::INFINITY);
}

#[test]
fn a_goal_inside_a_safety_circle_is_reported_at_the_goal() {
    let mut s = example();
    s.obstacles[0].x = s.vehicles[0].goal.x;
    s.obstacles[0].y = s.vehicles[0].goal.y - 5.0;
    let sum = summarise(&s);
    assert_eq!(sum.chosen, None);
    let fault = sum.fault.expect("a fault");
    assert!(
        fault
            .message
            .starts_with("uav1: the goal is inside the safety circle of obstacle o1"),
        "{}",
        fault.message
    );
    assert_eq!(fault.at, s.vehicles[0].goal.to_pose().position);
}

#[test]
fn marked_word_spaces_letters() {
    let s = example();
    let sum = summarise(&s);
    let w = &sum.paths[0].word;
    assert_eq!(w.len(), 5, "{w}");
    assert!(w.chars().enumerate().all(|(i, c)| if i % 2 == 1 {
        c == ' '
    } else {
        "LSR".contains(c)
    }));
}

#[test]
fn sides_equal_to_the_tenth_shown_read_as_a_tie() {
    // The straight preset is symmetric: left and right are equally long (issue 14: not
    // "0.0 m shorter", never "-0.0 m").
    for id in ["straight", "two"] {
        let s = veer::presets::preset(id, 1).unwrap();
        let sum = summarise(&s);
        assert!(
            sum.reason.contains("both sides are equally long; the"),
            "{id}: {}",
            sum.reason
        );
        assert!(
            !sum.reason.contains("0.0 m shorter"),
            "{id}: {}",
            sum.reason
        );
    }
    // A scene that is not symmetric still says by how much.
    let sum = summarise(&example());
    assert!(
        sum.reason.contains(" m shorter than on the "),
        "{}",
        sum.reason
    );
}

#[test]
fn a_whole_loop_flown_is_said() {
    // A UAV that waits by flying a whole loop says so (issue 14: in the gap preset two UAVs
    // looped, described only as "passing it on the left"). The example's chosen detour with a
    // whole loiter circle flown first, as the planner in time builds one.
    use veer::path::{Arc, Path, Segment};
    let s = example();
    let obstacles = veer::plan::static_obstacles(&s).unwrap();
    let mut plan = veer::plan::static_plans(&s, &obstacles).remove(0).unwrap();
    let plain = summary::vehicle(&s, 0, Ok(&plan), &obstacles);
    assert!(!plain.reason.contains("loop"), "{}", plain.reason);
    let chosen = match plan.chosen {
        Ok(veer::avoid::Chosen::Left) => veer::avoid::Side::Left,
        Ok(veer::avoid::Chosen::Right) => veer::avoid::Side::Right,
        ref other => panic!("a detour expected, got {other:?}"),
    };
    let rho = s.vehicles[0].turn_radius;
    // (Both sides loop, so that one is still that much shorter than the other.)
    assert!(plan.candidates.iter().any(|c| c.side == chosen));
    for c in &mut plan.candidates {
        let start = c.path.start();
        let Segment::Arc(first) = c.path.segments()[0] else {
            panic!("an arc first")
        };
        let mut segments = vec![Segment::Arc(Arc::from_pose(
            &start,
            rho,
            first.turn,
            std::f64::consts::TAU,
        ))];
        segments.extend_from_slice(c.path.segments());
        c.path = Path::new(start, segments);
    }
    let looped = summary::vehicle(&s, 0, Ok(&plan), &obstacles);
    let want = format!(
        "it flies 1 whole loop ({:.1} m each) more than its turns need, which makes it arrive later.",
        std::f64::consts::TAU * rho
    );
    assert!(looped.reason.ends_with(&want), "{}", looped.reason);
    assert!(
        looped
            .reason
            .starts_with(plain.reason.trim_end_matches('.')),
        "{}",
        looped.reason
    );
}

/// The profile plot's data: each segment's length and signed curvature, whose heading change
/// (curvature × length) adds up from the start heading to the goal's, and whose lengths add up
/// to the path's.
#[test]
fn a_profile_integrates_to_the_paths_length_and_end_heading() {
    let s = example();
    let obstacles = veer::plan::static_obstacles(&s).unwrap();
    let plan = veer::plan::static_plans(&s, &obstacles).remove(0).unwrap();
    let mut paths = vec![&plan.direct];
    paths.extend(plan.candidates.iter().map(|c| &c.path));
    assert!(paths.len() >= 2, "the example has candidates");
    for path in paths {
        let p = summary::profile(path);
        assert_eq!(p.pieces.len(), path.segments().len());
        assert_eq!(p.start_heading, path.start().heading.to_degrees());
        let length: f64 = p.pieces.iter().map(|q| q.length).sum();
        assert!((length - path.length()).abs() < 1e-9 * path.length());
        let turned: f64 = p.pieces.iter().map(|q| q.curvature * q.length).sum();
        let end = path.start().heading + turned;
        let want = path.end_pose().heading;
        let off = (end - want).rem_euclid(std::f64::consts::TAU);
        assert!(
            off.min(std::f64::consts::TAU - off) < 1e-9,
            "ends at {end}, not {want}"
        );
        for (q, seg) in p.pieces.iter().zip(path.segments()) {
            match seg {
                veer::path::Segment::Arc(a) => {
                    assert_eq!(q.curvature.abs(), 1.0 / a.radius);
                    assert_eq!(q.curvature > 0.0, a.turn == veer::geom::Turn::Left);
                }
                veer::path::Segment::Line(_) => assert_eq!(q.curvature, 0.0),
            }
        }
    }
}
