#![cfg(not(target_arch = "wasm32"))]
//! The scenario and plan formats are contracts: these tests hold docs/formats.md, the example
//! scenario and the planner to them, and check every validation rule.

use serde_json::Value;
use veer::plan::{plan, Plan, CHOSEN_DIRECT};
use veer::scenario::ScenarioError;
use veer::scenario::{Obstacle, Scenario, Velocity};

const EXAMPLE: &str = include_str!("fixtures/scenario.json");
const DOC: &str = include_str!("../docs/formats.md");

/// The ```json blocks of docs/formats.md, in order.
fn doc_json_blocks() -> Vec<&'static str> {
    DOC.split("```json\n")
        .skip(1)
        .map(|rest| rest.split("```").next().unwrap_or(""))
        .collect()
}

/// Equal as JSON, numbers to a relative 1e-12 (the docs are not regenerated for a change in
/// the last bit).
fn json_close(a: &Value, b: &Value) -> bool {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            (x - y).abs() <= 1e-12 * x.abs().max(y.abs()).max(1.0)
        }
        (Value::Array(x), Value::Array(y)) => {
            x.len() == y.len() && x.iter().zip(y).all(|(a, b)| json_close(a, b))
        }
        (Value::Object(x), Value::Object(y)) => {
            x.len() == y.len()
                && x.iter()
                    .all(|(k, v)| y.get(k).is_some_and(|w| json_close(v, w)))
        }
        _ => a == b,
    }
}

fn keys(v: &Value) -> Vec<&str> {
    let mut k: Vec<&str> = v.as_object().unwrap().keys().map(String::as_str).collect();
    k.sort_unstable();
    k
}

#[test]
fn the_documented_scenario_is_the_example_and_parses() {
    let blocks = doc_json_blocks();
    assert_eq!(
        blocks.len(),
        3,
        "docs/formats.md has a scenario, a plan and a timed vehicle's example"
    );
    let documented = Scenario::from_json(blocks[0]).unwrap();
    assert_eq!(documented, Scenario::from_json(EXAMPLE).unwrap());
    let v = &documented.vehicles[0];
    assert_eq!(v.id, "uav1");
    assert_eq!(v.turn_radius, 50.0);
    assert_eq!(v.speed, Some(20.0));
    assert_eq!(v.goal.heading, 90.0);
    assert_eq!(documented.obstacles[0].safety_radius(), 40.0);
}

#[test]
fn the_documented_plan_is_what_the_planner_writes() {
    let blocks = doc_json_blocks();
    let documented: Plan = serde_json::from_str(blocks[1]).unwrap();
    let planned = plan(&Scenario::from_json(EXAMPLE).unwrap()).unwrap();
    let (a, b) = (
        serde_json::to_value(&documented).unwrap(),
        serde_json::to_value(&planned).unwrap(),
    );
    assert!(
        json_close(&a, &b),
        "docs/formats.md is out of date:\n{}",
        planned.to_json()
    );
}

#[test]
fn the_documented_timed_entry_is_what_the_planner_writes() {
    // Two UAVs swapping places: `west`'s entry, without `direct` and the candidates' segments.
    let documented: Value = serde_json::from_str(doc_json_blocks()[2]).unwrap();
    let swap = include_str!("fixtures/dynamic/swap.json");
    let planned = plan(&Scenario::from_json(swap).unwrap()).unwrap();
    let mut west = serde_json::to_value(&planned).unwrap()["vehicles"][1].clone();
    west.as_object_mut().unwrap().remove("direct");
    for c in west["candidates"].as_array_mut().unwrap() {
        c.as_object_mut().unwrap().remove("segments");
    }
    assert!(
        json_close(&documented, &west),
        "docs/formats.md is out of date:\n{west:#}"
    );
}

#[test]
fn plan_field_names_are_exactly_the_contract() {
    let planned = plan(&Scenario::from_json(EXAMPLE).unwrap()).unwrap();
    let v: Value = serde_json::from_str(&planned.to_json()).unwrap();
    assert_eq!(keys(&v), ["min_separation", "vehicles"]);
    let entry = &v["vehicles"][0];
    // The fields of issue 7 (time, moving obstacles, several UAVs) are additive.
    assert_eq!(
        keys(entry),
        [
            "arrival_time",
            "candidates",
            "chosen",
            "closest_approaches",
            "conflicts",
            "direct",
            "error",
            "first_conflict",
            "id",
            "residual_conflicts",
            "separation",
            "timed"
        ]
    );
    assert_eq!(entry["error"], Value::Null);
    // The example's direct line passes about 12 m from o1's centre, inside its 40 m safety
    // circle: one conflict, a candidate on each side, the shorter one chosen.
    assert_eq!(entry["conflicts"], serde_json::json!(["o1"]));
    let candidates = entry["candidates"].as_array().unwrap();
    assert_eq!(candidates.len(), 2);
    for (c, (side, rotation)) in candidates.iter().zip([("left", "cw"), ("right", "ccw")]) {
        assert_eq!(
            keys(c),
            [
                "around",
                "length",
                "min_clearance",
                "rotation",
                "segments",
                "side",
                "word"
            ]
        );
        assert_eq!(
            (c["side"].as_str(), c["rotation"].as_str()),
            (Some(side), Some(rotation))
        );
    }
    let shorter = if candidates[0]["length"].as_f64() <= candidates[1]["length"].as_f64() {
        "left"
    } else {
        "right"
    };
    assert_eq!(entry["chosen"], shorter);
    assert_ne!(entry["chosen"], CHOSEN_DIRECT);
    let direct = &entry["direct"];
    assert_eq!(keys(direct), ["length", "segments", "word"]);
    let all_segments = direct["segments"].as_array().unwrap().iter().chain(
        candidates
            .iter()
            .flat_map(|c| c["segments"].as_array().unwrap()),
    );
    for seg in all_segments {
        match seg["kind"].as_str().unwrap() {
            "arc" => {
                assert_eq!(
                    keys(seg),
                    [
                        "center",
                        "end",
                        "kind",
                        "length",
                        "radius",
                        "start",
                        "sweep_deg",
                        "turn"
                    ]
                );
                assert!(seg["turn"] == "L" || seg["turn"] == "R");
            }
            "line" => assert_eq!(keys(seg), ["end", "kind", "length", "start"]),
            other => panic!("unknown segment kind {other}"),
        }
    }
}

#[test]
fn the_plan_is_the_shortest_dubins_path_and_joins_up() {
    let scenario = Scenario::from_json(EXAMPLE).unwrap();
    let v = &scenario.vehicles[0];
    let planned = plan(&scenario).unwrap();
    let direct = planned.vehicles[0].direct.as_ref().unwrap();
    let expected =
        veer::dubins::shortest(v.start.to_pose(), v.goal.to_pose(), v.turn_radius).unwrap();
    assert_eq!(direct.word, expected.word().as_str());
    assert!((direct.length - expected.length()).abs() < 1e-9);
    let ends: Vec<([f64; 2], [f64; 2], f64)> = direct
        .segments
        .iter()
        .map(|s| match s {
            veer::plan::SegmentJson::Arc {
                start, end, length, ..
            }
            | veer::plan::SegmentJson::Line { start, end, length } => (*start, *end, *length),
        })
        .collect();
    let close = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).hypot(a[1] - b[1]) < 1e-9;
    assert!(close(ends[0].0, [v.start.x, v.start.y]));
    assert!(close(ends[ends.len() - 1].1, [v.goal.x, v.goal.y]));
    for w in ends.windows(2) {
        assert!(close(w[0].1, w[1].0));
    }
    let total: f64 = ends.iter().map(|e| e.2).sum();
    assert!((total - direct.length).abs() < 1e-9);
}

#[test]
fn optional_fields_may_be_left_out() {
    let text = r#"{"vehicles":[{"id":"a","start":{"x":0,"y":0,"heading":0},
        "goal":{"x":10,"y":0,"heading":0},"turn_radius":1}],
        "obstacles":[{"id":"o","x":5,"y":5,"radius":1,"margin":0}]}"#;
    let s = Scenario::from_json(text).unwrap();
    assert_eq!(s.vehicles[0].speed, None);
    assert_eq!(s.obstacles[0].velocity, None);
    // And they stay out when written back.
    let back: Value = serde_json::from_str(&s.to_json()).unwrap();
    assert_eq!(
        keys(&back["vehicles"][0]),
        ["goal", "id", "start", "turn_radius"]
    );
    assert_eq!(Scenario::from_json(&s.to_json()).unwrap(), s);
}

fn parse_err(text: &str) -> ScenarioError {
    Scenario::from_json(text).expect_err("should be rejected")
}

fn with_vehicle_field(field: &str, value: &str) -> String {
    EXAMPLE.replacen(
        r#""turn_radius":50"#,
        &format!(r#""turn_radius":50,"{field}":{value}"#),
        1,
    )
}

#[test]
fn unknown_fields_are_rejected_by_name_at_every_level() {
    let e = parse_err(&with_vehicle_field("colour", r#""red""#)).to_string();
    assert!(
        e.contains("vehicles[0].colour") && e.contains("unknown field `colour`"),
        "{e}"
    );
    let e = parse_err(&EXAMPLE.replacen(r#""heading":0"#, r#""heading":0,"z":1"#, 1)).to_string();
    assert!(e.contains("vehicles[0].start") && e.contains("`z`"), "{e}");
    let e = parse_err(&EXAMPLE.replacen(r#""margin":10"#, r#""margin":10,"kind":"wall""#, 1))
        .to_string();
    assert!(e.contains("obstacles[0]") && e.contains("`kind`"), "{e}");
    let e = parse_err(&EXAMPLE.replacen('{', r#"{"version":2,"#, 1)).to_string();
    assert!(e.contains("`version`"), "{e}");
}

#[test]
fn missing_and_mistyped_fields_are_named() {
    let e = parse_err(&EXAMPLE.replacen(r#","turn_radius":50"#, "", 1)).to_string();
    assert!(
        e.contains("vehicles[0]") && e.contains("missing field `turn_radius`"),
        "{e}"
    );
    let e = parse_err(&EXAMPLE.replacen(r#""turn_radius":50"#, r#""turn_radius":"big""#, 1))
        .to_string();
    assert!(e.contains("vehicles[0].turn_radius"), "{e}");
}

#[test]
fn numbers_too_large_for_f64_are_named() {
    let e = parse_err(&EXAMPLE.replacen(r#""turn_radius":50"#, r#""turn_radius":1e999"#, 1));
    match &e {
        ScenarioError::Parse { path, message } => {
            assert_eq!(path, "vehicles[0].turn_radius");
            assert!(message.contains("out of range"), "{message}");
        }
        other => panic!("{other:?}"),
    }
    let e = parse_err(&EXAMPLE.replacen(r#""x":200"#, r#""x":-1e400"#, 1)).to_string();
    assert!(e.contains("obstacles[0].x"), "{e}");
}

#[test]
fn bad_json_says_where() {
    let e = parse_err(r#"{"vehicles": [{"id": "a" "start": 1}]}"#).to_string();
    assert!(
        e.contains("vehicles[0]") && e.contains("line 1 column"),
        "{e}"
    );
    assert!(matches!(parse_err(""), ScenarioError::Parse { .. }));
}

fn invalid_field(text: &str) -> String {
    match parse_err(text) {
        ScenarioError::Invalid { field, .. } => field,
        other => panic!("expected a range error, got {other}"),
    }
}

#[test]
fn values_out_of_range_are_rejected_by_field() {
    let swap = |from: &str, to: &str| EXAMPLE.replacen(from, to, 1);
    assert_eq!(
        invalid_field(&swap(r#""turn_radius":50"#, r#""turn_radius":0"#)),
        "vehicles[0].turn_radius"
    );
    assert_eq!(
        invalid_field(&swap(r#""turn_radius":50"#, r#""turn_radius":-5"#)),
        "vehicles[0].turn_radius"
    );
    assert_eq!(
        invalid_field(&swap(r#""speed":20"#, r#""speed":0"#)),
        "vehicles[0].speed"
    );
    assert_eq!(
        invalid_field(&swap(r#""radius":30"#, r#""radius":-30"#)),
        "obstacles[0].radius"
    );
    assert_eq!(
        invalid_field(&swap(r#""margin":10"#, r#""margin":-1"#)),
        "obstacles[0].margin"
    );
    assert_eq!(
        invalid_field(&swap(r#""id":"uav1""#, r#""id":"""#)),
        "vehicles[0].id"
    );
    let msg = parse_err(&swap(r#""radius":30"#, r#""radius":-30"#)).to_string();
    assert_eq!(msg, "obstacles[0].radius: must be greater than 0, got -30");
}

/// The example with one field (a JSON pointer) set to `value`, parsed and validated.
fn with_value(pointer: &str, value: Value) -> Result<Scenario, ScenarioError> {
    let mut v: Value = serde_json::from_str(EXAMPLE).unwrap();
    *v.pointer_mut(pointer).expect("the field exists") = value;
    Scenario::from_json(&v.to_string())
}

/// Values beyond the supported range (docs/formats.md) are refused with the field named, not
/// planned into a wrong answer: far beyond any airspace, ρ = 3 planned a direct path of length
/// 0.0 (start x = 1e200, goal x = −1e200), and ρ = 1e300 printed `"length": null`.
#[test]
fn values_beyond_the_supported_range_are_refused_by_field() {
    use serde_json::json;
    let refused =
        |pointer: &str, value: Value, field: &str| match with_value(pointer, value.clone()) {
            Err(ScenarioError::Invalid { field: f, reason }) => {
                assert_eq!(f, field, "{pointer} = {value}");
                assert!(reason.contains("supported range"), "{reason}");
            }
            other => panic!("{pointer} = {value}: {other:?}"),
        };
    refused("/vehicles/0/start/x", json!(1e200), "vehicles[0].start.x");
    refused("/vehicles/0/goal/x", json!(-1e200), "vehicles[0].goal.x");
    refused(
        "/vehicles/0/goal/y",
        json!(1.0000001e7),
        "vehicles[0].goal.y",
    );
    refused(
        "/vehicles/0/turn_radius",
        json!(1e300),
        "vehicles[0].turn_radius",
    );
    refused(
        "/vehicles/0/turn_radius",
        json!(1e-4),
        "vehicles[0].turn_radius",
    );
    refused("/vehicles/0/speed", json!(2e4), "vehicles[0].speed");
    refused("/obstacles/0/x", json!(-3e7), "obstacles[0].x");
    refused("/obstacles/0/radius", json!(1e8), "obstacles[0].radius");
    refused("/obstacles/0/margin", json!(1e8), "obstacles[0].margin");
    refused(
        "/obstacles/0/velocity/y",
        json!(-1e5),
        "obstacles[0].velocity.y",
    );
    let e = with_value("/vehicles/0/start/x", json!(1e200)).unwrap_err();
    assert_eq!(
        e.to_string(),
        "vehicles[0].start.x: must be within ±10000000 m (the supported range)"
    );
    // The limits themselves are inside the range, and plan to finite numbers.
    for (pointer, value) in [
        ("/vehicles/0/start/x", json!(-1e7)),
        ("/vehicles/0/goal/x", json!(1e7)),
        ("/vehicles/0/turn_radius", json!(1e-3)),
        ("/vehicles/0/turn_radius", json!(1e6)),
    ] {
        let s = with_value(pointer, value).expect("in range");
        let text = plan(&s).expect("plans").to_json();
        let v: Value = serde_json::from_str(&text).unwrap();
        let direct = &v["vehicles"][0]["direct"]["length"];
        let (a, b) = (&s.vehicles[0].start, &s.vehicles[0].goal);
        let straight = (b.x - a.x).hypot(b.y - a.y);
        assert!(
            direct
                .as_f64()
                .is_some_and(|l| l >= straight * (1.0 - 1e-12)),
            "{pointer}: {direct}"
        );
    }
}

#[test]
fn ids_must_be_unique() {
    let mut s = Scenario::from_json(EXAMPLE).unwrap();
    s.vehicles.push(s.vehicles[0].clone());
    assert!(
        matches!(s.validate(), Err(ScenarioError::Invalid { field, .. }) if field == "vehicles[1].id")
    );
    let mut s = Scenario::from_json(EXAMPLE).unwrap();
    s.obstacles.push(s.obstacles[0].clone());
    assert!(
        matches!(s.validate(), Err(ScenarioError::Invalid { field, .. }) if field == "obstacles[1].id")
    );
    // A vehicle and an obstacle may share a name: they are different kinds of thing.
    let mut s = Scenario::from_json(EXAMPLE).unwrap();
    s.obstacles[0].id = "uav1".into();
    assert!(s.validate().is_ok());
}

// JSON cannot carry NaN or infinity, but a scenario built in code (the web page) can.
#[test]
fn non_finite_values_built_in_code_are_rejected() {
    let base = Scenario::from_json(EXAMPLE).unwrap();
    let mut s = base.clone();
    s.vehicles[0].start.heading = f64::NAN;
    assert!(
        matches!(s.validate(), Err(ScenarioError::Invalid { field, .. }) if field == "vehicles[0].start.heading")
    );
    let mut s = base.clone();
    s.vehicles[0].goal.y = f64::INFINITY;
    assert!(
        matches!(s.validate(), Err(ScenarioError::Invalid { field, .. }) if field == "vehicles[0].goal.y")
    );
    let mut s = base.clone();
    s.obstacles[0] = Obstacle {
        velocity: Some(Velocity {
            x: 0.0,
            y: f64::NEG_INFINITY,
        }),
        ..s.obstacles[0].clone()
    };
    assert!(
        matches!(s.validate(), Err(ScenarioError::Invalid { field, .. }) if field == "obstacles[0].velocity.y")
    );
    let mut s = base;
    s.vehicles[0].turn_radius = f64::NAN;
    // plan() validates too, so the web page cannot skip it.
    assert!(plan(&s).is_err());
}

/// A query that would overflow (start and goal 2·10³⁰⁸ apart) is beyond the supported range:
/// refused naming the field, before the planner (whose own overflow error is tested in
/// tests/dubins_words.rs).
#[test]
fn a_query_that_would_overflow_is_refused_by_field() {
    let mut s = Scenario::from_json(EXAMPLE).unwrap();
    s.vehicles[0].goal.x = 1e308;
    s.vehicles[0].start.x = -1e308;
    match plan(&s) {
        Err(veer::plan::PlanError::Scenario(ScenarioError::Invalid { field, .. })) => {
            assert_eq!(field, "vehicles[0].start.x")
        }
        other => panic!("{other:?}"),
    }
}

/// The route example of docs/formats.md ("Routes through waypoints") is `veer plan`'s output for
/// tests/fixtures/route/static.json, field for field.
#[test]
fn the_documented_route_waypoints_are_what_the_planner_writes() {
    let text = include_str!("fixtures/route/static.json");
    let planned = plan(&Scenario::from_json(text).unwrap()).unwrap();
    let v: Value = serde_json::from_str(&planned.to_json()).unwrap();
    let waypoints = &v["vehicles"][0]["waypoints"];
    for w in waypoints.as_array().unwrap() {
        assert_eq!(keys(w), ["given", "heading", "s", "time", "x", "y"]);
    }
    // Written as the doc writes it: one line, ", " and ": " between items.
    let written: Vec<String> = waypoints
        .as_array()
        .unwrap()
        .iter()
        .map(|w| {
            format!(
                r#"{{"x": {}, "y": {}, "heading": {}, "given": {}, "s": {}, "time": {}}}"#,
                json_number(&w["x"]),
                json_number(&w["y"]),
                json_number(&w["heading"]),
                w["given"],
                json_number(&w["s"]),
                w["time"]
            )
        })
        .collect();
    let line = format!(r#""waypoints": [{}]"#, written.join(", "));
    let doc: String = DOC.split_whitespace().collect::<Vec<_>>().join(" ");
    assert!(doc.contains(&line), "docs/formats.md should say:\n{line}");
}

/// A JSON number as the plan writes it (`400.0`, not `400`).
fn json_number(v: &Value) -> String {
    let x = v.as_f64().unwrap();
    if x.fract() == 0.0 && x.abs() < 1e15 {
        format!("{x:.1}")
    } else {
        format!("{x}")
    }
}
