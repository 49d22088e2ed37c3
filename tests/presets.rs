#![cfg(not(target_arch = "wasm32"))]
//! The example scenes (`veer::presets`), as a specification: every preset is a valid scenario
//! of UAVs with ρ = 50 m and 20 m/s; the static ones have one vehicle `uav1`, and each book
//! case, planned, shows the situation it is named for; each scene in time (issue 7) shows its
//! conflict and keeps clear of it in flight; the busy sky is the same for a seed, another for
//! another seed, has the number of obstacles asked for, and never puts the start or goal inside
//! a safety circle.

use std::collections::HashSet;

use glam::DVec2;
use veer::avoid::{Chosen, Side};
use veer::avoid::{Hit, VehicleAvoidance, MAX_OBSTACLES};
use veer::plan::{plan, VehiclePlan};
use veer::presets::PresetError;
use veer::presets::{busy_sky, preset, BUSY_COUNT, PRESETS};
use veer::scenario::Scenario;

/// The scenes in time: moving obstacles or several UAVs.
const TIMED: [&str; 5] = ["head-on", "crossing", "swap", "gap", "together"];

const BOOK: [&str; 6] = [
    "straight",
    "start-arc",
    "final-arc",
    "two",
    "overlap",
    "ring",
];

fn scene(id: &str) -> Scenario {
    preset(id, 1).unwrap()
}

/// The plan of the scene's only vehicle, as the app gets it.
fn plan_of(s: &Scenario) -> VehiclePlan {
    let mut p = plan(s).unwrap();
    assert_eq!(p.vehicles.len(), 1);
    p.vehicles.remove(0)
}

/// The avoidance result of the scene's only vehicle, with the hits' arc lengths.
fn avoidance(s: &Scenario) -> VehicleAvoidance {
    let obstacles = veer::plan::static_obstacles(s).unwrap();
    veer::plan::static_plans(s, &obstacles).remove(0).unwrap()
}

/// The index of the direct path's segment holding the whole hit, and that segment's letter.
fn segment_of(a: &VehicleAvoidance, hit: &Hit) -> (usize, char) {
    let mut s0 = 0.0;
    for (i, seg) in a.direct.segments().iter().enumerate() {
        let s1 = s0 + seg.length();
        if hit.s_enter >= s0 - 1e-9 && hit.s_exit <= s1 + 1e-9 {
            return (i, seg.letter());
        }
        s0 = s1;
    }
    panic!("hit {hit:?} spans segments of {}", a.direct.word())
}

#[test]
fn the_list_has_every_preset_once_in_plain_words() {
    let ids: Vec<&str> = PRESETS.iter().map(|p| p.id).collect();
    assert_eq!(
        ids,
        [
            "straight",
            "start-arc",
            "final-arc",
            "two",
            "overlap",
            "ring",
            "head-on",
            "crossing",
            "swap",
            "gap",
            "together",
            "survey",
            "busy"
        ]
    );
    for p in PRESETS {
        assert!(!p.title.is_empty() && p.title.len() <= 40, "{p:?}");
        // One sentence.
        assert!(p.description.ends_with('.'), "{p:?}");
        assert_eq!(p.description.matches(". ").count(), 0, "{p:?}");
        assert!(
            p.id.bytes().all(|b| b.is_ascii_lowercase() || b == b'-'),
            "{p:?}"
        );
    }
}

#[test]
fn every_preset_is_a_valid_scene_and_the_static_ones_are_of_uav1() {
    for p in PRESETS {
        let s = preset(p.id, 0).unwrap();
        s.validate().unwrap();
        // Reading the JSON back gives the same scene.
        assert_eq!(Scenario::from_json(&s.to_json()).unwrap(), s);
        for v in &s.vehicles {
            assert_eq!((v.turn_radius, v.speed), (50.0, Some(20.0)), "{}", p.id);
        }
        if TIMED.contains(&p.id) {
            continue;
        }
        assert_eq!(s.vehicles.len(), 1, "{}", p.id);
        let v = &s.vehicles[0];
        assert_eq!(
            (v.id.as_str(), v.turn_radius, v.speed),
            ("uav1", 50.0, Some(20.0)),
            "{}",
            p.id
        );
        assert!(!s.obstacles.is_empty(), "{}", p.id);
        for (k, o) in s.obstacles.iter().enumerate() {
            assert_eq!(o.id, format!("o{}", k + 1), "{}", p.id);
            assert_eq!(o.velocity, None);
        }
    }
}

#[test]
fn an_unknown_preset_lists_the_known_ones() {
    let err = preset("loop", 0).unwrap_err();
    assert_eq!(err, PresetError::Unknown { id: "loop".into() });
    assert_eq!(
        err.to_string(),
        "unknown example scene \"loop\"; the known ones are straight, start-arc, final-arc, two, overlap, ring, head-on, crossing, swap, gap, together, survey, busy"
    );
    // A long id is quoted in part.
    let PresetError::Unknown { id } = preset(&"x".repeat(1000), 0).unwrap_err();
    assert_eq!(id.len(), 32);
    assert!(preset("", 0).is_err() && preset("Straight", 0).is_err());
}

#[test]
fn the_book_and_timed_presets_ignore_the_seed() {
    for id in BOOK.iter().chain(&TIMED).chain(&["survey"]) {
        assert_eq!(preset(id, 1).unwrap(), preset(id, 99).unwrap(), "{id}");
    }
}

#[test]
fn straight_is_hit_on_the_straight_segment_and_has_both_sides() {
    let s = scene("straight");
    let a = avoidance(&s);
    assert_eq!(a.hits.len(), 1);
    assert_eq!(segment_of(&a, &a.hits[0]).1, 'S');
    // As in the book test: the line enters the safety circle at x = 400 and leaves at 600.
    assert!((a.hits[0].s_enter - 400.0).abs() < 1e-9);
    assert!((a.hits[0].s_exit - 600.0).abs() < 1e-9);
    let p = plan_of(&s);
    assert_eq!(p.conflicts, ["o1"]);
    let sides: Vec<Side> = p.candidates.iter().map(|c| c.side).collect();
    assert_eq!(sides, [Side::Left, Side::Right]);
    assert!(matches!(p.chosen, Some(Chosen::Left | Chosen::Right)));
    assert_eq!(p.error, None);
}

#[test]
fn start_arc_is_hit_on_the_first_turn() {
    let s = scene("start-arc");
    let a = avoidance(&s);
    assert_eq!(a.direct.word(), "RSR");
    assert_eq!(segment_of(&a, &a.hits[0]), (0, 'R'));
    let p = plan_of(&s);
    assert_eq!(p.conflicts, ["o1"]);
    assert_eq!(p.chosen, Some(Chosen::Left));
}

#[test]
fn final_arc_is_hit_on_the_last_turn() {
    let s = scene("final-arc");
    let a = avoidance(&s);
    assert_eq!(a.direct.word(), "RSR");
    assert_eq!(segment_of(&a, &a.hits[0]), (2, 'R'));
    let p = plan_of(&s);
    assert_eq!(p.conflicts, ["o1"]);
    assert!(p.chosen.is_some() && p.error.is_none());
}

#[test]
fn two_has_two_obstacles_in_a_row() {
    let p = plan_of(&scene("two"));
    assert_eq!(p.conflicts, ["o1", "o2"]);
    assert_eq!(p.candidates.len(), 2);
    for c in &p.candidates {
        assert_eq!(c.around, ["o1", "o2"], "{:?}", c.side);
    }
    assert!(p.chosen.is_some());
}

#[test]
fn overlap_has_overlapping_circles_and_the_path_goes_round_the_pair() {
    let s = scene("overlap");
    let (a, b) = (&s.obstacles[0], &s.obstacles[1]);
    assert!(
        (a.center() - b.center()).length() < a.safety_radius() + b.safety_radius(),
        "the safety circles overlap"
    );
    let p = plan_of(&s);
    assert_eq!(p.conflicts, ["o1", "o2"]);
    let chosen = match p.chosen {
        Some(Chosen::Left) => Side::Left,
        Some(Chosen::Right) => Side::Right,
        other => panic!("expected a candidate, got {other:?}"),
    };
    let c = p.candidates.iter().find(|c| c.side == chosen).unwrap();
    assert!(
        c.min_clearance > -1e-9,
        "clear of both: {}",
        c.min_clearance
    );
    // Round the pair, not between: sampled, the path is outside both safety circles and on the
    // chosen side of both centres where it passes them.
    let av = avoidance(&s);
    let path = &av.candidate(chosen).unwrap().path;
    let poses = path.sample(1.0).unwrap();
    for o in [a, b] {
        for q in &poses {
            assert!((q.position - o.center()).length() > o.safety_radius() - 1e-6);
        }
        let q = poses
            .iter()
            .min_by(|p, q| {
                let d = |p: &DVec2| (p.x - o.x).abs();
                d(&p.position).total_cmp(&d(&q.position))
            })
            .unwrap();
        let above = q.position.y > o.y;
        assert_eq!(
            above,
            chosen == Side::Left,
            "{} passed on the {chosen:?}",
            o.id
        );
    }
}

#[test]
fn ring_has_no_path_and_proves_it() {
    let s = scene("ring");
    assert_eq!(s.obstacles.len(), 12);
    let p = plan_of(&s);
    assert!(!p.conflicts.is_empty());
    assert!(p.candidates.is_empty());
    assert_eq!(p.chosen, None);
    let err = p.error.expect("an error");
    assert!(
        err.starts_with("no path exists: the goal is enclosed by a ring of 12 safety circles"),
        "{err}"
    );
    assert!(p.direct.is_some(), "the direct path is still shown");
}

fn check_busy(s: &Scenario) {
    s.validate().unwrap();
    let v = &s.vehicles[0];
    let ids: HashSet<&str> = s.obstacles.iter().map(|o| o.id.as_str()).collect();
    assert_eq!(ids.len(), s.obstacles.len(), "ids unique");
    for o in &s.obstacles {
        for pose in [v.start, v.goal] {
            let d = (DVec2::new(pose.x, pose.y) - o.center()).length();
            // Outside the safety circle, with room for the turn circles (2ρ, up to 1 m of
            // rounding).
            assert!(
                d >= o.safety_radius() + 2.0 * v.turn_radius - 1.0,
                "{} is {d} m from ({}, {})",
                o.id,
                pose.x,
                pose.y
            );
        }
        assert!((15.0..=60.0).contains(&o.radius) && (0.0..=20.0).contains(&o.margin));
        // In the start–goal box widened by 200 m, or pushed out from the start or the goal.
        let in_box = (-200.0..=2200.0).contains(&o.x) && (-200.0..=1200.0).contains(&o.y);
        let pushed = [v.start, v.goal].iter().any(|p| {
            let d = (DVec2::new(p.x, p.y) - o.center()).length();
            d <= o.safety_radius() + 2.0 * v.turn_radius + 2.0
        });
        assert!(in_box || pushed, "{} at ({}, {})", o.id, o.x, o.y);
    }
}

#[test]
fn busy_is_the_same_sky_for_a_seed_and_another_for_another() {
    let a = preset("busy", 42).unwrap();
    assert_eq!(a.obstacles.len(), BUSY_COUNT);
    assert_eq!(BUSY_COUNT, 40);
    assert_eq!(a, preset("busy", 42).unwrap());
    assert_eq!(a, busy_sky(42, 40));
    assert_ne!(a.obstacles, preset("busy", 43).unwrap().obstacles);
    check_busy(&a);
    // The plan is made without a panic, safe or not.
    let p = plan_of(&a);
    assert!(p.chosen.is_some() || p.error.is_some());
}

#[test]
fn busy_is_the_same_on_every_platform() {
    // Pinned values: the wasm build must give the same (splitmix64 and exact f64 steps).
    let s = busy_sky(1, 3);
    let got: Vec<(f64, f64, f64, f64)> = s
        .obstacles
        .iter()
        .map(|o| (o.x, o.y, o.radius, o.margin))
        .collect();
    assert_eq!(got, PINNED_SEED_1);
}

const PINNED_SEED_1: [(f64, f64, f64, f64); 3] = [
    (1160.0, 844.0, 59.0, 9.0),
    (866.0, 868.0, 54.0, 10.0),
    (485.0, 912.0, 33.0, 12.0),
];

#[test]
fn busy_has_as_many_obstacles_as_asked_up_to_the_planner_limit() {
    for count in [0, 1, 40, 200, 10_000] {
        let s = busy_sky(7, count);
        assert_eq!(s.obstacles.len(), count);
        check_busy(&s);
        // Obstacle k does not depend on how many there are.
        let fewer = busy_sky(7, count / 2);
        assert_eq!(fewer.obstacles[..], s.obstacles[..count / 2]);
    }
    assert_eq!(
        busy_sky(7, MAX_OBSTACLES + 1).obstacles.len(),
        MAX_OBSTACLES
    );
    assert_eq!(busy_sky(7, usize::MAX).obstacles.len(), MAX_OBSTACLES);
    // 200 obstacles still plan (the app's replan follows every edit).
    let p = plan_of(&busy_sky(7, 200));
    assert!(p.chosen.is_some() || p.error.is_some());
}

/// Every vehicle of a timed preset is planned in time, with no residual conflict, and keeps
/// clear of every obstacle and the separation from every other UAV at its closest approaches.
fn timed_plan(id: &str) -> veer::plan::Plan {
    let p = plan(&scene(id)).unwrap();
    for v in &p.vehicles {
        assert!(v.timed && v.error.is_none(), "{id} {}: {:?}", v.id, v.error);
        assert!(v.residual_conflicts.is_empty(), "{id} {}", v.id);
        for a in &v.closest_approaches {
            assert!(a.clearance >= -1e-6, "{id} {} comes within {a:?}", v.id);
        }
    }
    p
}

#[test]
fn head_on_intruder_forces_a_detour_that_keeps_clear_of_it() {
    let p = timed_plan("head-on");
    let v = &p.vehicles[0];
    assert_ne!(v.chosen, Some(Chosen::Direct));
    let first = v.first_conflict.as_ref().unwrap();
    // Closing at 40 m/s from 1000 m, the 30 m safety circle is met after (1000 − 30) / 40 s.
    assert_eq!(first.with, "o1");
    assert!(
        (first.time.unwrap() - 970.0 / 40.0).abs() < 1e-6,
        "{first:?}"
    );
}

#[test]
fn crossing_intruder_is_avoided_where_it_will_be_not_where_it_is() {
    let s = scene("crossing");
    // At time 0 the intruder is off the line, so the static plan flies straight through.
    assert_eq!(avoidance(&s).chosen, Ok(veer::avoid::Chosen::Direct));
    let p = timed_plan("crossing");
    let v = &p.vehicles[0];
    assert_ne!(v.chosen, Some(Chosen::Direct));
    assert_eq!(v.first_conflict.as_ref().unwrap().with, "o1");
    assert!(v.closest_approaches.iter().any(|a| a.with == "o1"));
}

#[test]
fn two_uavs_swapping_places_keep_the_separation() {
    let p = timed_plan("swap");
    assert_eq!(p.vehicles.len(), 2);
    assert_eq!(p.min_separation, 40.0);
    let a = p.vehicles[1]
        .closest_approaches
        .iter()
        .find(|a| a.with == "uav1")
        .unwrap();
    assert!(a.distance >= 40.0 - 1e-6, "{a:?}");
    // The second one planned gives way.
    assert_ne!(p.vehicles[1].chosen, Some(Chosen::Direct));
}

#[test]
fn four_uavs_all_fly_through_the_one_gap() {
    let s = scene("gap");
    let p = timed_plan("gap");
    assert_eq!(p.vehicles.len(), 4);
    let obstacles = veer::plan::static_obstacles(&s).unwrap();
    let fleet = s.plan_fleet().unwrap();
    for (k, e) in fleet.vehicles.iter().enumerate() {
        let path = e.path().unwrap();
        assert!(obstacles.min_clearance(path) >= -1e-6);
        // Where it crosses the wall's line x = 600, it is inside the gap (|y| < 80).
        let n = 20_000;
        let crossing = (0..n)
            .map(|i| {
                path.pose_at(path.length() * f64::from(i) / f64::from(n))
                    .position
            })
            .collect::<Vec<DVec2>>()
            .windows(2)
            .find(|w| (w[0].x - 600.0) * (w[1].x - 600.0) <= 0.0)
            .map(|w| w[0])
            .unwrap();
        assert!(
            crossing.y.abs() < 80.0,
            "uav{} crosses at {crossing}",
            k + 1
        );
    }
}

#[test]
fn busy_traffic_has_the_movers_and_uavs_asked_for_clear_of_every_pose() {
    let s = veer::presets::busy_traffic(3, 100, 10);
    s.validate().unwrap();
    assert_eq!((s.obstacles.len(), s.vehicles.len()), (100, 10));
    assert_eq!(s.min_separation, Some(veer::presets::TRAFFIC_UAV.2));
    assert_eq!(
        s,
        veer::presets::busy_traffic(3, 100, 10),
        "the same for a seed"
    );
    assert_ne!(s, veer::presets::busy_traffic(4, 100, 10));
    for (k, o) in s.obstacles.iter().enumerate() {
        assert_eq!(o.id, format!("o{}", k + 1));
        let v = o.velocity();
        assert!((5.0 - 0.01..=25.0 + 0.01).contains(&v.length()), "{v}");
        for u in &s.vehicles {
            for p in [u.start.to_pose().position, u.goal.to_pose().position] {
                assert!(p.distance(o.center()) > o.safety_radius() + 2.5 * u.turn_radius);
            }
        }
    }
    assert_eq!(Scenario::from_json(&s.to_json()).unwrap(), s);
    // Every UAV is planned in time, as the benchmark counts.
    let fleet = veer::presets::busy_traffic(1, 10, 4).plan_fleet().unwrap();
    assert!(fleet.vehicles.iter().all(|e| e.path().is_some()));
}

/// The cooperative example: three UAVs from different places, each with a speed range, asked
/// to arrive together at goals in one area; `veer plan` plans them to land at one T.
#[test]
fn the_together_preset_lands_three_uavs_at_one_time() {
    let s = preset("together", 0).unwrap();
    assert!(s.arrive_together && s.arrival_time.is_none());
    assert_eq!(s.vehicles.len(), 3);
    let starts: Vec<_> = s.vehicles.iter().map(|v| (v.start.x, v.start.y)).collect();
    assert!(
        starts.windows(2).all(|w| w[0] != w[1]),
        "from different places"
    );
    let plan = veer::plan::plan(&s).unwrap();
    let t = plan.arrival.as_ref().unwrap().time;
    for v in &plan.vehicles {
        let arrival = v.arrival_time.unwrap();
        assert!(
            (arrival - t).abs() < 1e-6,
            "{} lands at {arrival}, T = {t}",
            v.id
        );
        assert!(v.stretch.is_some(), "{}", v.id);
    }
    // Not every path is the one that sets T: some are lengthened.
    let lengthened = plan
        .vehicles
        .iter()
        .filter(|v| {
            let st = v.stretch.as_ref().unwrap();
            st.method != "speed" || st.speed < 20.0 - 1e-9 || st.speed > 20.0 + 1e-9
        })
        .count();
    assert!(lengthened >= 1, "{lengthened}");
}

#[test]
fn survey_passes_six_waypoints_at_headings_chosen_shorter_than_pointing_at_the_next() {
    let s = scene("survey");
    let v = plan_of(&s);
    assert_eq!(v.chosen, Some(Chosen::Right), "round o1 on its first line");
    assert_eq!(v.waypoints.len(), 6);
    let route = &s.vehicles[0].waypoints;
    for (w, given) in v.waypoints.iter().zip(route) {
        assert_eq!((w.x, w.y), (given.x, given.y), "passed exactly");
        assert!(!w.given && given.heading.is_none(), "every heading free");
    }
    let flown = v
        .candidates
        .iter()
        .find(|c| Some(Chosen::from(c.side)) == v.chosen)
        .unwrap();
    assert!(flown.min_clearance >= -1e-6, "{}", flown.min_clearance);
    assert_eq!(flown.around, ["o1"]);
    // Each heading given as the direction to the next stop: a longer route.
    let mut pointed = s.clone();
    let stops: Vec<DVec2> = route
        .iter()
        .map(|w| DVec2::new(w.x, w.y))
        .chain([DVec2::new(1000.0, 850.0)])
        .collect();
    for (k, w) in pointed.vehicles[0].waypoints.iter_mut().enumerate() {
        let d = stops[k + 1] - stops[k];
        w.heading = Some(d.y.atan2(d.x).to_degrees());
    }
    let p = plan_of(&pointed);
    let pointed_length = match p.chosen {
        Some(Chosen::Direct) => p.direct.as_ref().unwrap().length,
        _ => {
            p.candidates
                .iter()
                .find(|c| Some(Chosen::from(c.side)) == p.chosen)
                .unwrap()
                .length
        }
    };
    assert!(
        flown.length < pointed_length - 10.0,
        "{} against {pointed_length}",
        flown.length
    );
}

#[test]
fn busy_route_is_a_free_route_of_whole_metres_the_same_for_a_seed() {
    use veer::presets::{busy_route, ROUTE_RHO};
    let s = busy_route(3, 20);
    s.validate().unwrap();
    assert_eq!(s, busy_route(3, 20));
    assert_ne!(s, busy_route(4, 20));
    assert_eq!(Scenario::from_json(&s.to_json()).unwrap(), s);
    let v = &s.vehicles[0];
    assert_eq!(
        (v.turn_radius, v.speed, s.obstacles.len()),
        (ROUTE_RHO, None, 0)
    );
    assert_eq!(v.waypoints.len(), 20);
    let mut last = DVec2::new(v.start.x, v.start.y);
    let stops = v
        .waypoints
        .iter()
        .map(|w| (w.x, w.y, w.heading))
        .chain([(v.goal.x, v.goal.y, None)]);
    for (x, y, heading) in stops {
        assert_eq!((x.fract(), y.fract(), heading), (0.0, 0.0, None));
        let d = DVec2::new(x, y).distance(last);
        assert!((149.0..=401.0).contains(&d), "{d} m from the stop before");
        last = DVec2::new(x, y);
    }
    assert_eq!(
        busy_route(3, 5000).vehicles[0].waypoints.len(),
        veer::scenario::MAX_WAYPOINTS
    );
    // It plans, through every waypoint.
    assert_eq!(plan_of(&s).waypoints.len(), 20);
}
