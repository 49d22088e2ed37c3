#![cfg(not(target_arch = "wasm32"))]
//! The page's timeline (`veer::timeline`), as a specification: which scenes are planned in
//! time; a timeline reads like a static plan (every obstacle index is the input's, a moving
//! obstacle met first heads the conflicts); its marks are the plan JSON's closest approaches;
//! and its wire format gives back exactly what was encoded, while a damaged list is refused
//! without a panic.

use proptest::prelude::*;
use veer::avoid::VehicleAvoidance;
use veer::plan::Kind;
use veer::presets::preset;
use veer::scenario::{Obstacle, Scenario, Velocity};
use veer::timeline::wire::{self, WireError};
use veer::timeline::{is_timed, Timeline};

const TIMED: [&str; 4] = ["head-on", "crossing", "swap", "gap"];

fn scene(id: &str) -> Scenario {
    preset(id, 0).unwrap()
}

/// The crossing intruder behind a static obstacle that is off the path: static o1, mover o2.
fn crossing_behind_a_static_one() -> Scenario {
    let mut s = scene("crossing");
    let intruder = s.obstacles.remove(0);
    s.obstacles.push(Obstacle {
        id: "far".into(),
        x: 500.0,
        y: 400.0,
        radius: 30.0,
        margin: 5.0,
        velocity: None,
    });
    s.obstacles.push(intruder);
    s
}

/// What the wire gives back of a plan: all but its `timed` part.
fn untimed(
    plans: &[Result<VehicleAvoidance, veer::avoid::AvoidError>],
) -> Vec<Result<VehicleAvoidance, veer::avoid::AvoidError>> {
    plans
        .iter()
        .map(|p| p.clone().map(|a| VehicleAvoidance { timed: None, ..a }))
        .collect()
}

#[test]
fn a_scene_is_timed_with_a_moving_obstacle_or_several_uavs() {
    for id in TIMED {
        assert!(is_timed(&scene(id)), "{id}");
    }
    for id in ["straight", "two", "ring", "busy"] {
        assert!(!is_timed(&scene(id)), "{id}");
    }
    let mut s = scene("straight");
    s.obstacles[0].velocity = Some(Velocity { x: 0.0, y: 1.0 });
    assert!(is_timed(&s));
}

#[test]
fn a_timeline_names_obstacles_by_their_input_index() {
    let s = crossing_behind_a_static_one();
    let tl = Timeline::plan(&s).unwrap();
    let a = tl.plans[0].as_ref().unwrap();
    // The mover is obstacle 1 of the input (mover 0 of the traffic, not static obstacle 0).
    assert_eq!(a.conflicts.first(), Some(&1));
    assert!(!a.candidates.is_empty());
    for c in &a.candidates {
        assert!(
            c.around.iter().all(|&i| i < s.obstacles.len()),
            "{:?}",
            c.around
        );
    }
    assert_eq!(
        tl.flights[0].first.map(|(w, _)| w),
        Some(veer::avoid::traffic::Who::Obstacle(1))
    );
    // The summary the panel shows names the intruder.
    let obstacles = veer::plan::static_obstacles(&s).unwrap();
    let sum = veer::summary::vehicle(&s, 0, tl.plans[0].as_ref(), &obstacles);
    assert_eq!(s.obstacles[1].id, "o1");
    // In time: at rest the direct path clears o1 (issue 14), so the reason says it moves.
    assert!(
        sum.reason.contains("would meet o1 in flight (it moves)"),
        "{}",
        sum.reason
    );
    assert!(!sum.reason.contains("safety circle"), "{}", sum.reason);
}

#[test]
fn the_marks_are_the_plan_json_closest_approaches() {
    let s = scene("crossing");
    let tl = Timeline::plan(&s).unwrap();
    let plan = veer::plan::plan(&s).unwrap();
    let a = plan.vehicles[0]
        .closest_approaches
        .iter()
        .find(|a| a.kind == Kind::Obstacle && a.with == "o1")
        .unwrap();
    let marks = tl.marks(&s);
    assert_eq!(marks.len(), 1);
    let m = marks[0];
    assert_eq!((m.uav.to_array(), m.other.to_array()), (a.uav, a.other));
    assert_eq!(m.radius, s.obstacles[0].safety_radius());
    // The detour is for it.
    assert!(m.caused_detour);
    // The duration is the arrival.
    assert_eq!(Some(tl.duration), plan.vehicles[0].arrival_time);
}

#[test]
fn each_pair_of_uavs_is_marked_once() {
    let s = scene("swap");
    let marks = Timeline::plan(&s).unwrap().marks(&s);
    // uav1's approach to uav2 (the later one); uav2's detour is for uav1, marked as such.
    assert_eq!(marks.iter().filter(|m| !m.caused_detour).count(), 1);
    assert_eq!(marks.iter().filter(|m| m.caused_detour).count(), 1);
    for m in &marks {
        assert_eq!(m.radius, 40.0);
    }
}

#[test]
fn the_wire_gives_back_what_was_encoded() {
    let mut scenes: Vec<Scenario> = TIMED.iter().map(|id| scene(id)).collect();
    scenes.push(crossing_behind_a_static_one());
    // A failure of each kind: start inside a mover, and no path at all (the goal ringed).
    let mut inside = scene("head-on");
    inside.obstacles[0].x = 10.0;
    scenes.push(inside);
    let mut ring = scene("ring");
    ring.obstacles[0].velocity = Some(Velocity { x: 0.0, y: 0.0001 });
    scenes.push(ring);
    for s in &scenes {
        let tl = Timeline::plan(s).unwrap();
        let marks = tl.marks(s);
        let d = wire::decode(&wire::encode(&tl, &marks)).unwrap();
        assert_eq!(d.plans, untimed(&tl.plans));
        assert_eq!(d.marks, marks);
        assert_eq!(d.duration, tl.duration);
    }
    let failures: usize = scenes
        .iter()
        .map(|s| {
            let tl = Timeline::plan(s).unwrap();
            tl.plans
                .iter()
                .filter(|p| p.as_ref().map_or(true, |a| a.chosen.is_err()))
                .count()
        })
        .sum();
    assert!(failures >= 2, "{failures}");
}

#[test]
fn a_damaged_list_is_refused() {
    let s = scene("gap");
    let tl = Timeline::plan(&s).unwrap();
    let list = wire::encode(&tl, &tl.marks(&s));
    for n in 0..list.len() {
        assert_eq!(wire::decode(&list[..n]), Err(WireError), "cut at {n}");
    }
    let mut longer = list.clone();
    longer.push(0.0);
    assert_eq!(wire::decode(&longer), Err(WireError));
    let mut other_version = list.clone();
    other_version[0] = wire::VERSION + 1.0;
    assert_eq!(wire::decode(&other_version), Err(WireError));
    let mut huge_count = list;
    huge_count[2] = 1e300;
    assert_eq!(wire::decode(&huge_count), Err(WireError));
}

proptest! {
    #[test]
    fn any_list_decodes_or_is_refused_without_a_panic(
        list in prop::collection::vec(prop_oneof![
            Just(0.0), Just(1.0), Just(2.0), Just(3.0), Just(-1.0), Just(0.5),
            Just(f64::NAN), Just(f64::INFINITY), -1e3..1e3f64,
        ], 0..200)
    ) {
        let _ = wire::decode(&list);
        let mut v = vec![wire::VERSION, 10.0];
        v.extend(&list);
        let _ = wire::decode(&v);
    }
}

fn arrival_fixture(name: &str) -> Scenario {
    let path = format!(
        "{}/tests/fixtures/arrival/{name}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    Scenario::from_json(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// A team arriving together plays as `veer plan` plans it: each vehicle flies its stretched
/// path at its stretch's speed and every one lands at T; the timeline runs to T; the wire
/// gives those flights back exactly.
#[test]
fn a_team_arriving_together_flies_its_stretched_paths_and_lands_at_t() {
    for name in ["speed", "radius", "loiter", "mover"] {
        let s = arrival_fixture(name);
        assert!(is_timed(&s), "{name}");
        let together = veer::plan::together(&s).unwrap();
        let tl = Timeline::of_together(&s, &together);
        let t = together.time;
        assert!(
            (tl.duration - t).abs() < 1e-6,
            "{name}: runs to {}, T = {t}",
            tl.duration
        );
        for (k, (f, st)) in tl.flights.iter().zip(&together.stretches).enumerate() {
            let flown = f.flown.as_ref().unwrap();
            assert_eq!(
                flown.path, st.path,
                "{name}: vehicle {k} flies its stretched path"
            );
            assert_eq!(flown.speed, st.speed);
            let arrival = flown.path.length() / flown.speed;
            assert!(
                (arrival - t).abs() < 1e-6,
                "{name}: vehicle {k} lands at {arrival}, T = {t}"
            );
            assert_eq!(f.arrival, Some(arrival));
        }
        // The plan JSON the page shows is veer plan's.
        assert_eq!(
            veer::plan::of_together(&s, &together).to_json(),
            veer::plan::plan(&s).unwrap().to_json(),
            "{name}"
        );
        let marks = tl.marks(&s);
        let d = wire::decode(&wire::encode(&tl, &marks)).unwrap();
        let flown: Vec<_> = tl.flights.iter().map(|f| f.flown.clone()).collect();
        assert_eq!(d.flown, flown, "{name}");
        assert_eq!(d.plans, untimed(&tl.plans));
        assert_eq!(d.duration, tl.duration);
    }
}

/// A lone UAV asked to arrive at a time is a scene in time (its timeline runs to that time);
/// without the request it is static.
#[test]
fn a_lone_uav_asked_to_arrive_at_a_time_is_timed() {
    let mut s = arrival_fixture("speed");
    s.vehicles.truncate(1);
    assert!(is_timed(&s));
    s.arrive_together = false;
    assert!(!is_timed(&s));
}
