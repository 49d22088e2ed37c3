#![cfg(not(target_arch = "wasm32"))]
//! `veer plan` of routes through waypoints (tests/fixtures/route/): each waypoint as the path
//! flown passes it (its heading, given or chosen, its arc length and time), round a static
//! obstacle, among a mover, arriving together; a waypoint inside a safety circle named in the
//! vehicle's error; bad waypoints refused naming the field.

use serde_json::Value;

#[path = "support/cli.rs"]
mod cli;

fn path_of(name: &str) -> String {
    cli::fixture("route", name)
}

fn plan(name: &str) -> Value {
    cli::plan_fixture("route", name)
}

fn f(v: &Value) -> f64 {
    cli::num(v)
}

/// The scenario's waypoints of vehicle `i` of fixture `name`.
fn given(name: &str, i: usize) -> Vec<Value> {
    let text = std::fs::read_to_string(path_of(name)).unwrap();
    let s: Value = serde_json::from_str(&text).unwrap();
    s["vehicles"][i]["waypoints"].as_array().unwrap().clone()
}

/// The waypoints of plan vehicle `v` are the scenario's `given` in order, passed at increasing
/// arc lengths within `length`, with the given headings kept; returns their `s`.
fn passes(v: &Value, given: &[Value], length: f64) -> Vec<f64> {
    let ws = v["waypoints"].as_array().expect("waypoints");
    assert_eq!(ws.len(), given.len());
    let mut last = 0.0;
    let mut out = Vec::new();
    for (w, g) in ws.iter().zip(given) {
        assert_eq!(w["x"], g["x"].as_f64().map(Value::from).unwrap());
        assert_eq!(w["y"], g["y"].as_f64().map(Value::from).unwrap());
        assert_eq!(w["given"], Value::Bool(g.get("heading").is_some()));
        if let Some(h) = g.get("heading") {
            assert!((f(&w["heading"]) - f(h)).rem_euclid(360.0) < 1e-9);
        }
        let h = f(&w["heading"]);
        assert!((0.0..360.0).contains(&h), "{h}");
        let s = f(&w["s"]);
        assert!(s > last && s < length, "{s} after {last}, within {length}");
        last = s;
        out.push(s);
    }
    out
}

/// The length of the chosen path of plan vehicle `v`.
fn chosen_length(v: &Value) -> f64 {
    match v["chosen"].as_str().unwrap() {
        "direct" => f(&v["direct"]["length"]),
        side => v["candidates"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["side"] == side)
            .map(|c| f(&c["length"]))
            .unwrap(),
    }
}

#[test]
fn a_route_round_an_obstacle_gives_each_waypoint_as_it_is_passed() {
    let p = plan("static");
    let v = &p["vehicles"][0];
    assert_eq!(v["conflicts"], serde_json::json!(["o1"]));
    // One candidate, the route flown round o1, on the side of o1 it passes.
    let candidates = v["candidates"].as_array().unwrap();
    assert_eq!(candidates.len(), 1);
    assert_eq!(v["chosen"], candidates[0]["side"]);
    assert_eq!(candidates[0]["around"], serde_json::json!(["o1"]));
    assert!(f(&candidates[0]["min_clearance"]) > -1e-6);
    let length = chosen_length(v);
    assert!(length > f(&v["direct"]["length"]));
    passes(v, &given("static", 0), length);
    for w in v["waypoints"].as_array().unwrap() {
        assert_eq!(w["time"], Value::Null);
    }
}

#[test]
fn a_route_in_time_passes_each_waypoint_at_its_time() {
    let p = plan("in_time");
    let v = &p["vehicles"][0];
    assert_eq!(v["timed"], Value::Bool(true));
    assert_eq!(v["first_conflict"]["with"], "intruder");
    let length = chosen_length(v);
    assert!((f(&v["arrival_time"]) - length / 20.0).abs() < 1e-9);
    let s = passes(v, &given("in_time", 0), length);
    for (w, s) in v["waypoints"].as_array().unwrap().iter().zip(s) {
        assert!((f(&w["time"]) - s / 20.0).abs() < 1e-9);
    }
    // Clear of the intruder at its closest approach.
    let approaches = v["closest_approaches"].as_array().unwrap();
    assert!(approaches.iter().all(|a| f(&a["clearance"]) > -1e-6));
}

#[test]
fn arriving_together_a_route_gives_its_waypoints_on_the_stretched_path() {
    let p = plan("together");
    assert_eq!(f(&p["arrival"]["time"]), 200.0);
    let v = &p["vehicles"][0];
    let st = &v["stretch"];
    assert_ne!(st["method"], "speed");
    let length = f(&st["path"]["length"]);
    assert!((length / f(&st["speed"]) - 200.0).abs() < 1e-6);
    let s = passes(v, &given("together", 0), length);
    for (w, s) in v["waypoints"].as_array().unwrap().iter().zip(s) {
        assert!((f(&w["time"]) - s / f(&st["speed"])).abs() < 1e-9);
    }
    assert!((f(&p["vehicles"][1]["arrival_time"]) - 200.0).abs() < 1e-6);
}

#[test]
fn a_waypoint_inside_a_safety_circle_is_the_vehicles_error() {
    let p = plan("waypoint_inside");
    let v = &p["vehicles"][0];
    assert_eq!(v["chosen"], Value::Null);
    assert_eq!(
        v["error"],
        "waypoint 1 is inside the safety circle of obstacle o1 (22.360679774997898 m from its centre, safety radius 70 m)"
    );
    assert!(v.get("waypoints").is_none());
}

/// `veer plan` of one vehicle with `waypoints` (JSON text) on standard input.
fn with_waypoints(waypoints: &str) -> (bool, String, String) {
    let text = format!(
        r#"{{"vehicles":[{{"id":"u","start":{{"x":0,"y":0,"heading":0}},"goal":{{"x":1000,"y":0,"heading":0}},"turn_radius":50,"waypoints":{waypoints}}}],"obstacles":[]}}"#
    );
    cli::run(&["plan", "-"], Some(&text))
}

#[test]
fn bad_waypoints_are_refused_naming_the_field() {
    let many: Vec<String> = (0..101).map(|i| format!(r#"{{"x":{i},"y":0}}"#)).collect();
    let many = format!("[{}]", many.join(","));
    for (waypoints, says) in [
        (
            r#"[{"x":500,"y":1e8}]"#,
            "vehicles[0].waypoints[0].y: must be within ±10000000 m",
        ),
        (
            r#"[{"x":500,"y":0,"heading":"n"}]"#,
            "vehicles[0].waypoints[0].heading: invalid type",
        ),
        (
            r#"[{"x":500,"y":0,"z":1}]"#,
            "vehicles[0].waypoints[0].z: unknown field `z`",
        ),
        (
            r#"[{"x":500}]"#,
            "vehicles[0].waypoints[0]: missing field `y`",
        ),
        (
            "{}",
            "vehicles[0].waypoints: invalid type: map, expected a sequence",
        ),
        (
            &many,
            "vehicles[0].waypoints: 101 waypoints is more than the limit of 100",
        ),
    ] {
        let (ok, out, err) = with_waypoints(waypoints);
        assert!(!ok && out.is_empty(), "{waypoints}");
        assert!(err.contains(says), "{waypoints}: {err}");
    }
}

#[test]
fn no_waypoints_plan_as_a_single_leg() {
    let (ok, none, _) = cli::run(
        &["plan", "-"],
        Some(
            r#"{"vehicles":[{"id":"u","start":{"x":0,"y":0,"heading":0},"goal":{"x":1000,"y":0,"heading":0},"turn_radius":50}],"obstacles":[]}"#,
        ),
    );
    assert!(ok);
    let (ok, empty, _) = with_waypoints("[]");
    assert!(ok);
    assert_eq!(none, empty);
    assert!(!none.contains("waypoints"));
}
