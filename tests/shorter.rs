//! What the page adds once its extras wasm has planned a static scene as `veer plan` does:
//! where the shortest path is shorter than the first answer the app drew at once, and why, in
//! the construction's terms (`summary::shorter_each`, `summary::shorter`, `summary::turn_kind`).

mod common;

use common::Rng;
use glam::DVec2;
use veer::avoid::AvoidError;
use veer::avoid::{Chosen, Side};
use veer::path::{Arc, Path, Segment};
use veer::scenario::Scenario;
use veer::summary::{self, TurnKind};
use veer::timeline::{wire, Timeline};

fn fixture(name: &str) -> Scenario {
    let text = std::fs::read_to_string(format!(
        "{}/tests/fixtures/{name}.json",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    Scenario::from_json(&text).unwrap()
}

/// Vehicle 0's chosen side and path length in `veer plan`'s JSON of `s`.
fn cli_chosen(s: &Scenario) -> (String, f64) {
    let plan = veer::plan::plan(s).unwrap();
    let json: serde_json::Value = serde_json::from_str(&plan.to_json()).unwrap();
    let v = &json["vehicles"][0];
    let chosen = v["chosen"].as_str().unwrap();
    let c = v["candidates"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["side"] == chosen)
        .unwrap();
    (chosen.to_owned(), c["length"].as_f64().unwrap())
}

/// What the page gets: the scene planned as `veer plan` plans it (the extras wasm's `plan`).
fn shorter(s: &Scenario) -> Vec<Option<summary::Shorter>> {
    veer::summary::shorter_each(s, &Timeline::plan(s).unwrap().plans)
}

/// The first answer's chosen path (what the app draws at once).
fn first_path(s: &Scenario) -> Path {
    let plans = veer::plan::drawn_plans(s).unwrap();
    plans[0].as_ref().unwrap().chosen_path().unwrap().clone()
}

#[test]
fn a_turn_touching_the_safety_circle_is_named_with_the_lengths_it_saves() {
    let s = fixture("shortest/touching_goal");
    let found = shorter(&s);
    let sh = found[0]
        .as_ref()
        .expect("shorter than the book's construction");
    let (side, length) = cli_chosen(&s);
    assert_eq!(sh.side.name(), side);
    assert_eq!(sh.length, length, "the length veer plan reports");
    let first = first_path(&s).length();
    assert_eq!(sh.first_length, Some(first));
    assert!(length < first - 400.0, "{length} vs {first}");
    assert_eq!(sh.touches, [0]);
    let saved = first - length;
    for part in [
        format!("{length:.1} m, {saved:.1} m ({:.1} %) shorter", 100.0 * saved / first),
        format!("a turn of radius ρ = {:.1} m touches o0's safety circle instead of circling its centre", s.vehicles[0].turn_radius),
        sh.word.clone(),
    ] {
        assert!(sh.sentence.contains(&part), "{:?} lacks {part:?}", sh.sentence);
    }
    // The first answer here passes on the left too: no side named.
    assert!(!sh.sentence.contains("it passes"), "{}", sh.sentence);
}

#[test]
fn a_change_of_side_is_said() {
    let s = fixture("shortest/free_turn");
    let sh = shorter(&s)[0].clone().unwrap();
    let first = veer::plan::drawn_plans(&s).unwrap()[0].clone().unwrap();
    assert_eq!(first.chosen, Ok(Chosen::Right));
    assert_eq!(sh.side, Side::Left);
    assert!(
        sh.sentence.contains("than the right path above"),
        "{}",
        sh.sentence
    );
    assert!(
        sh.sentence.contains("it passes o0 on the left"),
        "{}",
        sh.sentence
    );
}

#[test]
fn nothing_is_said_where_the_first_answer_is_the_shortest_or_no_detour_is_needed() {
    let s = fixture("avoid/two_in_a_row");
    assert_eq!(shorter(&s), [None]);
    let (_, length) = cli_chosen(&s);
    assert_eq!(length, first_path(&s).length());
    let mut clear = fixture("scenario");
    clear.obstacles[0].y = 400.0;
    assert_eq!(shorter(&clear), [None]);
}

#[test]
fn a_scene_in_time_gets_nothing_the_app_draws_its_plan_as_is() {
    let s = fixture("avoid/ring");
    assert!(veer::timeline::is_timed(&s));
    assert!(shorter(&s).iter().all(Option::is_none));
}

#[test]
fn a_path_where_the_first_answer_found_none_is_said_as_found() {
    let s = fixture("shortest/touching_goal");
    let obstacles = veer::plan::static_obstacles(&s).unwrap();
    let best = Timeline::plan(&s).unwrap().plans.remove(0).unwrap();
    let none = AvoidError::NoSafePath { obstacle: 0 };
    let sh = summary::shorter(&s, 0, Err(&none), &best, &obstacles).unwrap();
    assert_eq!(sh.first_length, None);
    assert!(
        sh.sentence.starts_with("A wider search found a path: "),
        "{}",
        sh.sentence
    );
}

#[test]
fn the_app_gets_the_shortest_path_through_the_wire() {
    let s = fixture("shortest/touching_goal");
    let tl = Timeline::plan(&s).unwrap();
    let d = wire::decode(&wire::encode(&tl, &tl.marks(&s))).unwrap();
    let path = d.plans[0].as_ref().unwrap().chosen_path().unwrap();
    assert_eq!(path.length(), cli_chosen(&s).1);
}

/// The distance from `c` to the farthest and the nearest point of a circle (centre `o`,
/// radius `r`), sampled every 10⁻³ rad: an independent look at how two circles sit.
fn reach(c: DVec2, o: DVec2, r: f64) -> (f64, f64) {
    let (mut far, mut near) = (0.0f64, f64::INFINITY);
    for k in 0..6283 {
        let t = k as f64 * 1e-3;
        let d = (o + r * DVec2::new(t.cos(), t.sin())).distance(c);
        (far, near) = (far.max(d), near.min(d));
    }
    (far, near)
}

/// What each arc of the shortest paths on random scenes is said to be, checked against the
/// geometry: a touching turn's circle (radius ρ) holds the safety circle and meets it; a free
/// turn's circle meets no safety circle and is no pose's turn circle.
#[test]
fn every_turn_is_what_it_is_said_to_be() {
    let mut rng = Rng::new(13);
    let (mut touching, mut free, mut scenes) = (0, 0, 0);
    for _ in 0..600 {
        let rho = rng.range(20.0, 80.0);
        // A third of the goals within 3ρ of the start, where CCC words and free turns occur.
        let far = if rng.unit() < 0.33 { 3.0 * rho } else { 700.0 };
        let goal = DVec2::new(rng.range(0.4, 1.0) * far, rng.range(-0.5, 0.5) * far);
        let obstacles: Vec<serde_json::Value> = (0..rng.range(1.0, 5.0) as usize)
            .map(|k| {
                // Half of them near the goal, where its turn circles may be blocked.
                let along = if k % 2 == 1 {
                    rng.range(0.9, 1.1)
                } else {
                    rng.range(0.2, 0.9)
                };
                let at = goal * along + DVec2::new(rng.range(-60.0, 60.0), rng.range(-60.0, 60.0));
                serde_json::json!({"id": format!("o{k}"), "x": at.x, "y": at.y,
                    "radius": rng.range(5.0, 1.3 * rho), "margin": rng.range(0.0, 8.0)})
            })
            .collect();
        let json = serde_json::json!({
            "vehicles": [{"id": "uav1", "start": {"x": 0, "y": 0, "heading": rng.range(-180.0, 180.0)},
                "goal": {"x": goal.x, "y": goal.y, "heading": rng.range(-180.0, 180.0)}, "turn_radius": rho}],
            "obstacles": obstacles,
        });
        let Ok(s) = Scenario::from_json(&json.to_string()) else {
            continue;
        };
        let Ok(tl) = Timeline::plan(&s) else { continue };
        let Some(Some(sh)) = veer::summary::shorter_each(&s, &tl.plans).pop() else {
            continue;
        };
        scenes += 1;
        let path = tl.plans[0].as_ref().unwrap().chosen_path().unwrap();
        assert!(sh.length < sh.first_length.unwrap());
        let v = &s.vehicles[0];
        let arcs: Vec<&Arc> = path
            .segments()
            .iter()
            .filter_map(|seg| match seg {
                Segment::Arc(a) => Some(a),
                Segment::Line(_) => None,
            })
            .collect();
        let mut frees = 0;
        for a in arcs {
            match summary::turn_kind(&s, v, a) {
                TurnKind::Touches(k) => {
                    let o = &s.obstacles[k];
                    let (far, _) = reach(a.center, o.center(), o.safety_radius());
                    assert!(
                        (a.radius - rho).abs() < 1e-9 && far <= rho + 1e-6 && far >= rho - 1e-4,
                        "{far} vs ρ {rho}"
                    );
                    assert!(sh.touches.contains(&k));
                    touching += 1;
                }
                TurnKind::Free => {
                    for o in &s.obstacles {
                        let (far, near) = reach(a.center, o.center(), o.safety_radius());
                        assert!((far - a.radius).abs() > 1e-6 && (near - a.radius).abs() > 1e-6, "a free turn touches {}: {a:?} far {far} near {near} r {} c {} d {} rho {rho}", o.id, o.safety_radius(), o.center(), a.center.distance(o.center()));
                    }
                    for pose in [v.start.to_pose(), v.goal.to_pose()] {
                        assert!(
                            (a.center.distance(pose.position) - rho).abs() > 1e-6
                                || a.center.distance(pose.position) > rho * 1.5
                        );
                    }
                    frees += 1;
                }
                _ => {}
            }
        }
        assert_eq!(frees, sh.free_turns);
        free += frees;
    }
    eprintln!("{scenes} scenes shorter than the first answer: {touching} touching turns, {free} free turns");
    assert!(
        scenes >= 30 && touching >= 30 && free >= 1,
        "{scenes} scenes, {touching} touching, {free} free turns"
    );
}

/// docs/formats.md quotes what the page says of the example scenario: keep it true.
#[test]
fn the_formats_documentation_quotes_the_example_s_sentence() {
    let s = fixture("scenario");
    let sh = shorter(&s)[0]
        .clone()
        .expect("the example has a shorter path");
    let docs = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/formats.md"))
        .unwrap()
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ");
    assert!(
        docs.contains(&format!("(\"{}\")", sh.sentence)),
        "docs/formats.md should quote: {}",
        sh.sentence
    );
}
