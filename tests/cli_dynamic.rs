#![cfg(not(target_arch = "wasm32"))]
//! `veer plan` in time (tests/fixtures/dynamic/): arrival times, closest approaches with time
//! and distance, the first conflict in time, separations between UAVs; and field-named errors
//! for bad timing input.

use serde_json::Value;

#[path = "support/cli.rs"]
mod cli;

use cli::run;

fn plan(name: &str) -> Value {
    let path = format!(
        "{}/tests/fixtures/dynamic/{name}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let (ok, out, err) = run(&["plan", &path], None);
    assert!(ok, "{err}");
    serde_json::from_str(&out).expect("a plan")
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap()
}

#[test]
fn crossing_intruder_reports_its_closest_approach() {
    let p = plan("crossing");
    let v = &p["vehicles"][0];
    assert_eq!(v["timed"], true);
    assert_eq!(v["conflicts"], serde_json::json!(["intruder"]));
    // Entering the 50 m circle at t = 15 s (t² − 32t + 255 = 0 on the direct path).
    let fc = &v["first_conflict"];
    assert_eq!(
        (fc["with"].as_str(), fc["kind"].as_str()),
        (Some("intruder"), Some("obstacle"))
    );
    assert!((f(&fc["time"]) - 15.0).abs() < 1e-6, "{fc}");
    let chosen = v["chosen"].as_str().unwrap();
    assert_ne!(chosen, "direct");
    let ca = &v["closest_approaches"][0];
    assert_eq!(ca["with"], "intruder");
    assert!(f(&ca["clearance"]) >= -1e-6, "{ca}");
    assert!((f(&ca["distance"]) - 50.0 - f(&ca["clearance"])).abs() < 1e-9);
    let (u, o) = (&ca["uav"], &ca["other"]);
    let d = (f(&u[0]) - f(&o[0])).hypot(f(&u[1]) - f(&o[1]));
    assert!((d - f(&ca["distance"])).abs() < 1e-9);
    // The intruder is at (300, −200 + 10 t).
    assert!((f(&o[1]) - (-200.0 + 10.0 * f(&ca["time"]))).abs() < 1e-9);
    let cands = v["candidates"].as_array().unwrap();
    let flown = cands.iter().find(|c| c["side"] == chosen).unwrap();
    assert!((f(&v["arrival_time"]) - f(&flown["length"]) / 20.0).abs() < 1e-9);
}

#[test]
fn head_on_intruder_detours_and_passing_behind_does_not() {
    let p = plan("head_on");
    let v = &p["vehicles"][0];
    assert_ne!(v["chosen"], "direct");
    assert_eq!(v["candidates"].as_array().unwrap().len(), 2);
    assert_eq!(
        v["candidates"][0]["around"],
        serde_json::json!(["intruder"])
    );
    let p = plan("passes_behind");
    let v = &p["vehicles"][0];
    assert_eq!(v["chosen"], "direct");
    assert_eq!(v["conflicts"], serde_json::json!([]));
    assert_eq!(v["first_conflict"], Value::Null);
    assert!((f(&v["arrival_time"]) - 50.0).abs() < 1e-9);
    // Closest at t = 5 s, 447.2 m (|(20t − 500, −40t)| is least there).
    let ca = &v["closest_approaches"][0];
    assert!(
        (f(&ca["time"]) - 5.0).abs() < 1e-9
            && (f(&ca["distance"]) - 200.0 * 5f64.sqrt()).abs() < 1e-9
    );
}

#[test]
fn two_uavs_swapping_places_keep_the_separation() {
    let p = plan("swap");
    assert_eq!(p["min_separation"], 40.0);
    let (a, b) = (&p["vehicles"][0], &p["vehicles"][1]);
    assert_eq!(a["chosen"], "direct");
    assert_ne!(b["chosen"], "direct");
    assert_eq!(b["first_conflict"]["kind"], "vehicle");
    assert_eq!(b["first_conflict"]["with"], "east");
    for v in [a, b] {
        assert!(f(&v["separation"]) >= 40.0 - 1e-6, "{}", v["separation"]);
        assert_eq!(v["residual_conflicts"], serde_json::json!([]));
        let ca = v["closest_approaches"].as_array().unwrap();
        assert!(ca.iter().any(|c| c["kind"] == "vehicle"));
    }
}

#[test]
fn untimed_vehicles_avoid_obstacles_at_time_zero() {
    let text = r#"{"vehicles":[{"id":"u","start":{"x":0,"y":0,"heading":0},"goal":{"x":1000,"y":0,"heading":0},"turn_radius":50}],
        "obstacles":[{"id":"o","x":500,"y":0,"radius":20,"margin":10,"velocity":{"x":0,"y":40}}]}"#;
    let (ok, out, err) = run(&["plan", "-"], Some(text));
    assert!(ok, "{err}");
    let p: Value = serde_json::from_str(&out).unwrap();
    let v = &p["vehicles"][0];
    assert_eq!(v["timed"], false);
    assert_eq!(v["arrival_time"], Value::Null);
    assert_eq!(v["conflicts"], serde_json::json!(["o"]));
    assert_eq!(v["closest_approaches"], serde_json::json!([]));
}

#[test]
fn bad_min_separation_is_a_field_named_error() {
    let base = r#"{"vehicles":[],"obstacles":[],"min_separation":SEP}"#;
    for (sep, expect) in [
        ("-1", "min_separation: must be at least 0, got -1"),
        ("1e999", "min_separation"),
        ("\"x\"", "min_separation"),
    ] {
        let (ok, _, err) = run(&["plan", "-"], Some(&base.replace("SEP", sep)));
        assert!(!ok, "{sep}");
        assert!(err.contains(expect), "{sep}: {err}");
    }
    let (ok, out, _) = run(&["plan", "-"], Some(&base.replace("SEP", "0")));
    assert!(ok);
    assert!(out.contains("\"min_separation\": 0.0"));
}
