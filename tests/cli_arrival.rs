#![cfg(not(target_arch = "wasm32"))]
//! `veer plan` of scenarios whose vehicles arrive together (tests/fixtures/arrival/): the
//! common arrival time, each vehicle's stretch (speed, radius, loiter) and the path flown, and
//! the refusals (a time earlier than a vehicle can arrive; one so late that no stretch is
//! safe), each naming the vehicle.

use serde_json::Value;

#[path = "support/cli.rs"]
mod cli;

/// `veer plan` of `text` on standard input.
fn run_stdin(text: &str) -> (bool, String, String) {
    cli::run(&["plan", "-"], Some(text))
}

fn path_of(name: &str) -> String {
    cli::fixture("arrival", name)
}

fn plan(name: &str) -> Value {
    cli::plan_fixture("arrival", name)
}

fn f(v: &Value) -> f64 {
    cli::num(v)
}

/// Every vehicle arrives at the plan's `arrival.time`, flying `stretch.path` at `stretch.speed`, and the
/// methods are `methods`.
fn arrives_together(p: &Value, methods: &[&str]) -> f64 {
    let t = f(&p["arrival"]["time"]);
    let vs = p["vehicles"].as_array().unwrap();
    assert_eq!(vs.len(), methods.len());
    for (v, m) in vs.iter().zip(methods) {
        let st = &v["stretch"];
        assert_eq!(st["method"], *m, "{}", v["id"]);
        assert!((f(&v["arrival_time"]) - t).abs() <= 1e-6, "{}", v["id"]);
        let length = f(&st["path"]["length"]);
        assert!(
            (length - f(&st["speed"]) * t).abs() <= 1e-9 * length,
            "{}",
            v["id"]
        );
        let sum: f64 = st["path"]["segments"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| f(&s["length"]))
            .sum();
        assert!((sum - length).abs() <= 1e-9 * length);
        assert!(v["residual_conflicts"].as_array().unwrap().is_empty());
        for a in v["closest_approaches"].as_array().unwrap() {
            assert!(f(&a["clearance"]) >= -1e-6, "{a}");
        }
    }
    t
}

#[test]
fn speed_alone_absorbs_the_difference() {
    let p = plan("speed");
    let t = arrives_together(&p, &["speed", "speed"]);
    assert!((t - 40.0).abs() < 1e-9);
    assert_eq!(p["arrival"]["latest"], "uav1");
    assert_eq!(p["arrival"]["requested"], Value::Null);
    let st = &p["vehicles"][1]["stretch"];
    assert!((f(&st["speed"]) - 22.5).abs() < 1e-9);
    assert_eq!(f(&st["unstretched_length"]), f(&st["path"]["length"]));
    assert_eq!((&st["radius"], &st["turns"]), (&Value::Null, &Value::Null));
}

#[test]
fn a_dubins_path_grows_its_turn_radius() {
    let p = plan("radius");
    let t = arrives_together(&p, &["radius", "speed"]);
    assert!((t - 22.5).abs() < 1e-9);
    let st = &p["vehicles"][0]["stretch"];
    let r = f(&st["radius"]);
    assert!(r > 50.0, "{r}");
    assert_eq!(st["path"]["word"], "LSL");
    for s in st["path"]["segments"].as_array().unwrap() {
        if s["kind"] == "arc" {
            assert_eq!(f(&s["radius"]), r);
        }
    }
    assert!((f(&st["path"]["length"]) - 450.0).abs() < 1e-9);
    assert!((f(&st["unstretched_length"]) - 432.09320693301856).abs() < 1e-9);
}

#[test]
fn a_straight_path_loiters_clear_of_the_obstacle() {
    let p = plan("loiter");
    arrives_together(&p, &["loiter", "speed"]);
    let st = &p["vehicles"][0]["stretch"];
    assert_eq!(
        (st["turns"].as_u64(), st["turn"].as_str()),
        (Some(1), Some("R"))
    );
    assert!((f(&st["radius"]) - 600.0 / std::f64::consts::TAU).abs() < 1e-9);
    // Two half turns, then the direct LSL (its turns of zero length kept).
    assert_eq!(st["path"]["word"], "RRLSL");
}

#[test]
fn a_mover_in_the_way_of_the_slower_flight_moves_it_to_a_loiter() {
    let p = plan("mover");
    // uav1 meets the intruder flying 1000 m in 60 s; uav2, 300 m north, does not.
    let t = arrives_together(&p, &["loiter", "speed"]);
    assert_eq!(t, 60.0);
    assert_eq!(p["arrival"]["requested"], 60.0);
}

#[test]
fn a_time_earlier_than_possible_is_refused_naming_the_vehicle() {
    let (ok, out, err) = cli::run(&["plan", &path_of("too_early")], None);
    assert!(!ok && out.is_empty());
    assert!(
        err.contains("arrival_time: vehicle uav2 cannot arrive by 30 s")
            && err.contains("at its top speed 30 m/s arrives at 40 s at the earliest"),
        "{err}"
    );
}

#[test]
fn a_time_so_late_that_no_stretch_is_safe_is_refused_with_the_reasons() {
    let (ok, out, err) = cli::run(&["plan", &path_of("too_late")], None);
    assert!(!ok && out.is_empty());
    assert!(
        err.contains(
            "arrive_together: vehicle uav1 cannot arrive at 300 s: no stretch of its path is safe"
        ),
        "{err}"
    );
    assert!(
        err.contains("speed: flying the path in T needs 2 m/s"),
        "{err}"
    );
    assert!(err.contains("radius: no turn radius"), "{err}");
    assert!(
        err.contains("loiter: the stretched path enters the safety circle of obstacle"),
        "{err}"
    );
    assert!(err.contains("waypoint: no waypoint"), "{err}");
}

#[test]
fn a_short_stretch_detours_round_a_waypoint() {
    let p = plan("waypoint");
    arrives_together(&p, &["waypoint", "speed"]);
    let st = &p["vehicles"][0]["stretch"];
    assert!((f(&st["waypoint"][0]) - 300.0).abs() < 1e-6, "{st}");
    assert_eq!(f(&st["radius"]), 50.0);
}

#[test]
fn arriving_together_needs_every_speed_and_a_range_holding_it() {
    let text = std::fs::read_to_string(path_of("speed")).unwrap();
    let cases = [
        (
            r#""speed": 20, "min_speed""#,
            r#""min_speed""#,
            "vehicles[0].min_speed: needs a speed",
        ),
        (
            r#""min_speed": 15"#,
            r#""min_speed": 21"#,
            "vehicles[0].min_speed: must be at most speed (20), got 21",
        ),
        (
            r#""max_speed": 25"#,
            r#""max_speed": 19"#,
            "vehicles[0].max_speed: must be at least speed (20), got 19",
        ),
        (
            r#""max_speed": 25"#,
            r#""max_speed": 2e4"#,
            "vehicles[0].max_speed: must be at most 10000",
        ),
        (
            r#""arrive_together": true"#,
            r#""arrival_time": 5"#,
            r#"arrival_time: needs "arrive_together": true"#,
        ),
        (
            r#""arrive_together": true"#,
            r#""arrive_together": true, "arrival_time": 0"#,
            "arrival_time: must be greater than 0, got 0",
        ),
        (
            r#""arrive_together": true"#,
            r#""arrive_together": true, "arrival_time": 2e6"#,
            "arrival_time: must be at most 1000000",
        ),
        (
            r#""arrive_together": true"#,
            r#""arrive_together": 1"#,
            "arrive_together: invalid type: integer `1`, expected a boolean",
        ),
    ];
    for (from, to, want) in cases {
        let bad = text.replacen(from, to, 1);
        assert_ne!(bad, text, "{from}");
        let (ok, _, err) = run_stdin(&bad);
        assert!(!ok && err.contains(want), "{want}: {err}");
    }
    // Without its speed, a vehicle cannot arrive with the others.
    let untimed = text.replacen(r#""speed": 20, "min_speed": 15, "max_speed": 25"#, "", 1);
    let untimed = untimed.replacen(r#""turn_radius": 50,"#, r#""turn_radius": 50"#, 1);
    let (ok, _, err) = run_stdin(&untimed);
    assert!(
        !ok && err.contains("vehicles[0].speed: arrive together needs a speed"),
        "{err}"
    );
}

#[test]
fn together_false_plans_as_without_arrival() {
    let text = std::fs::read_to_string(path_of("radius")).unwrap();
    let apart = text.replacen(
        r#""arrive_together": true"#,
        r#""arrive_together": false"#,
        1,
    );
    let without = text.replacen(
        r#",
  "arrive_together": true"#,
        "",
        1,
    );
    assert_ne!(without, text);
    let (a, b) = (run_stdin(&apart), run_stdin(&without));
    assert!(a.0 && b.0, "{} {}", a.2, b.2);
    assert_eq!(a.1, b.1);
    assert!(!a.1.contains("stretch") && !a.1.contains("\"arrival\""));
}
