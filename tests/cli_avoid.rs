#![cfg(not(target_arch = "wasm32"))]
//! `veer plan` on one scene per book case (tests/fixtures/avoid/): the plan JSON carries the
//! conflicts, both candidates, the choice, and per-vehicle errors naming the obstacle.

use std::process::Command;

use serde_json::Value;

fn plan(name: &str) -> Value {
    let path = format!(
        "{}/tests/fixtures/avoid/{name}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let out = Command::new(env!("CARGO_BIN_EXE_veer"))
        .args(["plan", &path])
        .output()
        .expect("veer runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("a plan")
}

fn strs(v: &Value) -> Vec<&str> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_str().unwrap())
        .collect()
}

/// Checks the candidates' fields and that `chosen` names the shortest; returns the vehicle.
fn avoided<'a>(p: &'a Value, conflicts: &[&str]) -> &'a Value {
    let v = &p["vehicles"][0];
    assert_eq!(v["error"], Value::Null);
    assert_eq!(strs(&v["conflicts"]), conflicts);
    let c = v["candidates"].as_array().unwrap();
    assert_eq!(c.len(), 2, "{v}");
    assert_eq!(
        (c[0]["side"].as_str(), c[0]["rotation"].as_str()),
        (Some("left"), Some("cw"))
    );
    assert_eq!(
        (c[1]["side"].as_str(), c[1]["rotation"].as_str()),
        (Some("right"), Some("ccw"))
    );
    for k in c {
        let sum: f64 = k["segments"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s["length"].as_f64().unwrap())
            .sum();
        assert!((sum - k["length"].as_f64().unwrap()).abs() < 1e-9 * sum);
        assert_eq!(
            k["word"].as_str().unwrap().len(),
            k["segments"].as_array().unwrap().len()
        );
        assert!(k["min_clearance"].as_f64().unwrap() > -1e-6);
        assert!(k["length"].as_f64() >= v["direct"]["length"].as_f64());
    }
    let shorter = if c[0]["length"].as_f64() <= c[1]["length"].as_f64() {
        "left"
    } else {
        "right"
    };
    assert_eq!(v["chosen"], shorter);
    v
}

#[test]
fn obstacle_on_the_straight_segment() {
    let p = plan("straight");
    let v = avoided(&p, &["o1"]);
    assert_eq!(v["candidates"][0]["word"], "LSRSL");
    assert_eq!(v["candidates"][1]["word"], "RSLSR");
    assert_eq!(strs(&v["candidates"][0]["around"]), ["o1"]);
}

/// Whether `seg` is a turn of radius `rho` whose circle contains the safety circle (centre
/// `c`, radius `r` < ρ) and touches it: its centre ρ − r from the obstacle's.
fn touching_turn(seg: &Value, c: [f64; 2], r: f64, rho: f64) -> bool {
    let center = &seg["center"];
    let (x, y) = (center[0].as_f64().unwrap(), center[1].as_f64().unwrap());
    seg["kind"] == "arc"
        && (seg["radius"].as_f64().unwrap() - rho).abs() < 1e-9
        && ((x - c[0]).hypot(y - c[1]) - (rho - r)).abs() < 1e-6
}

/// The book grows the start turn until it encloses the obstacle (462.9 m, `tests/avoid_book.rs`);
/// the shortest path turns left first, then passes the obstacle on a touching turn.
#[test]
fn obstacle_on_the_start_arc() {
    let p = plan("start_arc");
    let v = avoided(&p, &["o1"]);
    let left = &v["candidates"][0];
    assert_eq!(left["word"], "LSRSR");
    assert!(
        left["length"].as_f64().unwrap() < 462.9,
        "{}",
        left["length"]
    );
    let segs = left["segments"].as_array().unwrap();
    let o = [14.644660940672622, 35.35533905932738];
    assert!(touching_turn(&segs[2], o, 10.0, 50.0), "{}", segs[2]);
}

/// The mirror image in time: the touching turn is the last but one segment.
#[test]
fn obstacle_on_the_final_arc() {
    let p = plan("final_arc");
    let v = avoided(&p, &["o1"]);
    let left = &v["candidates"][0];
    assert_eq!(left["word"], "RSRSL");
    assert!(
        left["length"].as_f64().unwrap() < 462.9,
        "{}",
        left["length"]
    );
    let segs = left["segments"].as_array().unwrap();
    let o = [-14.644660940672622, 35.35533905932738];
    assert!(touching_turn(&segs[2], o, 10.0, 50.0), "{}", segs[2]);
}

#[test]
fn obstacle_tangent_to_the_path() {
    let p = plan("tangent");
    let v = &p["vehicles"][0];
    assert_eq!(v["chosen"], "direct");
    assert_eq!(v["conflicts"], Value::Array(vec![]));
    assert_eq!(v["candidates"], Value::Array(vec![]));
}

#[test]
fn two_obstacles_in_a_row() {
    let p = plan("two_in_a_row");
    let v = avoided(&p, &["a", "b"]);
    assert_eq!(strs(&v["candidates"][0]["around"]), ["a", "b"]);
}

#[test]
fn two_overlapping_obstacles() {
    let p = plan("overlapping");
    let v = avoided(&p, &["a", "b"]);
    assert_eq!(strs(&v["candidates"][0]["around"]), ["a"]);
    assert_eq!(strs(&v["candidates"][1]["around"]), ["b"]);
}

#[test]
fn a_ring_enclosing_the_goal_is_an_error_for_that_vehicle_only() {
    let p = plan("ring");
    let v = &p["vehicles"][0];
    let e = v["error"].as_str().unwrap();
    // Proven, with the ring named: every one of its twelve obstacles, each overlapping the next.
    assert!(
        e.starts_with("no path exists: the goal is enclosed by a ring of 12 safety circles, each overlapping the next ("),
        "{e}"
    );
    for k in 0..12 {
        assert!(e.contains(&format!("r{k}")), "{e}");
    }
    assert_eq!(v["chosen"], Value::Null);
    assert_eq!(v["candidates"], Value::Array(vec![]));
    let other = &p["vehicles"][1];
    assert_eq!(other["error"], Value::Null);
    assert_eq!(other["chosen"], "direct");
}

#[test]
fn goal_inside_a_safety_circle_names_it() {
    let p = plan("goal_inside");
    let e = p["vehicles"][0]["error"].as_str().unwrap();
    assert!(
        e.contains("goal is inside the safety circle of obstacle o3"),
        "{e}"
    );
    assert_eq!(p["vehicles"][1]["chosen"], "direct");
}

#[test]
fn an_end_boxed_in_by_its_tightest_turns_is_an_error_naming_the_chain() {
    let p = plan("boxed");
    // Heading into three overlapping circles that both its tightest turns run into.
    let e = p["vehicles"][0]["error"].as_str().unwrap();
    assert_eq!(
        e,
        "no path exists: the start is boxed in: even its tightest turns meet a chain of 3 safety circles, each overlapping the next (n, mid and s)"
    );
    assert_eq!(p["vehicles"][0]["chosen"], Value::Null);
    // The second must arrive flying away from a circle just behind its goal: no way in.
    let e = p["vehicles"][1]["error"].as_str().unwrap();
    assert_eq!(
        e,
        "no path exists: the goal is boxed in: even its tightest turns meet a safety circle (wall)"
    );
}
