#![cfg(not(target_arch = "wasm32"))]
//! The shortest planner (`avoid::shortest`): touching and free turns, checked independently of
//! the planner's own geometry.
//!
//! - The two scenes where OMPL's BIT* (10 s) beat the book's construction by up to half: veer
//!   is no longer than BIT* reached, and every path is flyable and clear.
//! - A touching turn equals a brute-force minimum over the contact angle (1e-3 rad over the
//!   whole circle, then 1e-6 rad about the best), with every Dubins word on each side and an
//!   exact clearance test written here.
//! - On random scenes: never longer than the first answer (the book's constructions and the
//!   tangent graph), nor than a safe path through any single intermediate pose (Dubins start →
//!   pose → goal), never shorter than the straight line, no non-finite number.

use std::f64::consts::{FRAC_PI_2, TAU};
use std::process::Command;

use glam::DVec2;
use proptest::prelude::*;
use serde_json::Value;
use veer::avoid::{Obstacles, Planner};
use veer::dubins::{Dubins, Word};
use veer::geom::{Circle, Pose};
use veer::path::{Path, Segment};

fn plan_fixture(name: &str) -> Value {
    let path = format!(
        "{}/tests/fixtures/shortest/{name}.json",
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

fn pt(v: &Value) -> DVec2 {
    DVec2::new(v[0].as_f64().unwrap(), v[1].as_f64().unwrap())
}

/// Least distance from segment JSON `s` to point `c`, computed here: a line by projection, an
/// arc by whether the direction to `c` lies within its sweep.
fn distance_json(s: &Value, c: DVec2) -> f64 {
    let (a, b) = (pt(&s["start"]), pt(&s["end"]));
    if s["kind"] == "line" {
        let d = b - a;
        let t = ((c - a).dot(d) / d.length_squared().max(1e-300)).clamp(0.0, 1.0);
        return (a + d * t - c).length();
    }
    let o = pt(&s["center"]);
    let r = s["radius"].as_f64().unwrap();
    let sweep = s["sweep_deg"].as_f64().unwrap().to_radians();
    let sigma = if s["turn"] == "L" { 1.0 } else { -1.0 };
    let a0 = (a - o).y.atan2((a - o).x);
    let v = c - o;
    let along = (sigma * (v.y.atan2(v.x) - a0)).rem_euclid(TAU);
    if v.length() > 0.0 && along <= sweep {
        (v.length() - r).abs()
    } else {
        (a - c).length().min((b - c).length())
    }
}

/// Flyable (joins in position and heading, no arc tighter than ρ, starts and ends at the poses)
/// and outside every safety circle (to 1e-6 m).
fn check_json_path(c: &Value, scenario: &Value) {
    let v = &scenario["vehicles"][0];
    let rho = v["turn_radius"].as_f64().unwrap();
    let start = pt(&serde_json::json!([v["start"]["x"], v["start"]["y"]]));
    let goal = pt(&serde_json::json!([v["goal"]["x"], v["goal"]["y"]]));
    let segs = c["segments"].as_array().unwrap();
    let mut at = start;
    let mut heading = v["start"]["heading"].as_f64().unwrap().to_radians();
    let diff =
        |a: f64, b: f64| (a - b + std::f64::consts::PI).rem_euclid(TAU) - std::f64::consts::PI;
    for s in segs {
        assert!((pt(&s["start"]) - at).length() < 1e-6, "gap before {s}");
        let (h0, h1) = if s["kind"] == "line" {
            let d = pt(&s["end"]) - pt(&s["start"]);
            let h = d.y.atan2(d.x);
            (h, h)
        } else {
            assert!(
                s["radius"].as_f64().unwrap() >= rho * (1.0 - 1e-12),
                "tighter than ρ"
            );
            let o = pt(&s["center"]);
            let sigma = if s["turn"] == "L" { 1.0 } else { -1.0 };
            let (a, b) = (pt(&s["start"]) - o, pt(&s["end"]) - o);
            (
                a.y.atan2(a.x) + sigma * FRAC_PI_2,
                b.y.atan2(b.x) + sigma * FRAC_PI_2,
            )
        };
        assert!(diff(h0, heading).abs() < 1e-7, "heading jumps before {s}");
        heading = h1;
        at = pt(&s["end"]);
    }
    assert!((at - goal).length() < 1e-6, "misses the goal");
    let gh = v["goal"]["heading"].as_f64().unwrap().to_radians();
    assert!(diff(heading, gh).abs() < 1e-7, "goal heading");
    for o in scenario["obstacles"].as_array().unwrap() {
        let center = DVec2::new(o["x"].as_f64().unwrap(), o["y"].as_f64().unwrap());
        let r = o["radius"].as_f64().unwrap() + o["margin"].as_f64().unwrap();
        for s in segs {
            let d = distance_json(s, center);
            assert!(
                d >= r - 1e-6,
                "{} comes {d} from {}: inside its {r} m circle",
                c["word"],
                o["id"]
            );
        }
    }
    let sum: f64 = segs.iter().map(|s| s["length"].as_f64().unwrap()).sum();
    assert!((sum - c["length"].as_f64().unwrap()).abs() < 1e-9 * sum);
}

fn shortest_fixture(name: &str, bit_star: f64) {
    let scenario: Value = serde_json::from_str(
        &std::fs::read_to_string(format!(
            "{}/tests/fixtures/shortest/{name}.json",
            env!("CARGO_MANIFEST_DIR")
        ))
        .unwrap(),
    )
    .unwrap();
    let p = plan_fixture(name);
    let v = &p["vehicles"][0];
    assert_eq!(v["error"], Value::Null);
    let cands = v["candidates"].as_array().unwrap();
    assert_eq!(cands.len(), 2, "both sides");
    for c in cands {
        check_json_path(c, &scenario);
        assert!(c["min_clearance"].as_f64().unwrap() >= 0.0);
    }
    let chosen = cands
        .iter()
        .find(|c| c["side"] == v["chosen"])
        .expect("the chosen side");
    let len = chosen["length"].as_f64().unwrap();
    assert!(
        len <= bit_star,
        "{name}: {len} m, BIT* reached {bit_star} m"
    );
}

/// OMPL's BIT* flies 885.9 m after 10 s; the book's construction 1302.1 m.
#[test]
fn obstacle_at_the_goal_is_passed_on_a_touching_turn() {
    shortest_fixture("touching_goal", 886.0);
}

/// OMPL's BIT* flies 673.7 m after 10 s; the book's construction 970.8 m.
#[test]
fn a_free_turn_before_a_blocked_goal_circle() {
    shortest_fixture("free_turn", 673.8);
}

/// 13 obstacles (benches/ompl_compare.py, seed 2, scene 36): the shortest path goes round o11
/// and o2, which are neither conflicts nor near the start or goal. Sampling only the first
/// eight obstacles flew 1280.3 m, 0.44 % longer than OMPL's BIT* (1274.7 m after 5 s); the
/// search now samples every obstacle a path no longer than the best so far can touch.
#[test]
fn an_obstacle_far_from_the_conflicts_can_be_the_one_to_touch() {
    shortest_fixture("beyond_the_first_eight", 1274.7);
}

/// Whether `seg` keeps outside circle `c` (to `tol`), by an exact test written here.
fn seg_clear(seg: &Segment, c: &Circle, tol: f64) -> bool {
    let d = match seg {
        Segment::Line(l) => {
            let d = l.end - l.start;
            let t = ((c.center - l.start).dot(d) / d.length_squared().max(1e-300)).clamp(0.0, 1.0);
            (l.start + d * t - c.center).length()
        }
        Segment::Arc(a) => {
            let v = c.center - a.center;
            let along = (a.turn.sign() * (v.y.atan2(v.x) - a.start_angle)).rem_euclid(TAU);
            if v.length() > 0.0 && along <= a.sweep {
                (v.length() - a.radius).abs()
            } else {
                (a.start() - c.center)
                    .length()
                    .min((a.end() - c.center).length())
            }
        }
    };
    d >= c.radius - tol
}

/// The shortest start → q → goal over every pair of Dubins words, q the pose touching `c` at
/// polar angle `phi` flown clockwise (`cw`) or counter-clockwise round it; +∞ if none is clear.
fn through_contact(start: Pose, goal: Pose, rho: f64, c: &Circle, phi: f64, cw: bool) -> f64 {
    let p = c.center + c.radius * DVec2::new(phi.cos(), phi.sin());
    let q = Pose::new(p, if cw { phi - FRAC_PI_2 } else { phi + FRAC_PI_2 });
    let clear = |path: &Path| path.segments().iter().all(|s| seg_clear(s, c, 1e-9));
    let best = |a: Pose, b: Pose| {
        Word::ALL
            .iter()
            .filter_map(|&w| Dubins::new(a, b, rho).ok()?.word(w))
            .map(|d| d.to_path())
            .filter(|p| clear(p))
            .map(|p| p.length())
            .fold(f64::INFINITY, f64::min)
    };
    best(start, q) + best(q, goal)
}

/// The book's "obstacle on the start arc" (tests/fixtures/avoid/start_arc.json): the left
/// candidate is one touching turn, and its length is the brute-force minimum over the contact.
#[test]
fn a_touching_turn_is_the_minimum_over_the_contact_angle() {
    let rho = 50.0;
    let start = Pose::from_degrees(0.0, 0.0, 90.0);
    let goal = Pose::from_degrees(300.0, 0.0, -90.0);
    let c = Circle::new(
        DVec2::new(50.0 - 50.0 * 0.5f64.sqrt(), 50.0 * 0.5f64.sqrt()),
        10.0,
    );
    let a = Planner::new()
        .plan(&Obstacles::new(&[c]).unwrap(), start, goal, rho)
        .unwrap();
    let left = a
        .candidate(veer::avoid::Side::Left)
        .expect("a left candidate");
    // Clockwise round the obstacle (passing it on the left).
    let f = |phi: f64| through_contact(start, goal, rho, &c, phi, true);
    let coarse = (0..6284).map(|i| i as f64 * 1e-3);
    let (mut phi, mut best) = (0.0, f64::INFINITY);
    for x in coarse {
        let l = f(x);
        if l < best {
            (phi, best) = (x, l);
        }
    }
    for i in -2000..=2000 {
        let x = phi + i as f64 * 1e-6;
        best = best.min(f(x));
    }
    let len = left.path.length();
    assert!(
        (len - best).abs() < 1e-6,
        "planner {len} m, brute force {best} m"
    );
    // And it is shorter than the book's grown start turn.
    let book = Planner::new()
        .plan_first(&Obstacles::new(&[c]).unwrap(), start, goal, rho)
        .unwrap();
    assert!(
        len < book
            .candidate(veer::avoid::Side::Left)
            .unwrap()
            .path
            .length()
            - 1.0
    );
}

/// A scene as in tests/avoid_props.rs: ρ, start, goal, obstacles near the start–goal line.
fn scene() -> impl Strategy<Value = (f64, Pose, Pose, Vec<Circle>)> {
    let obstacle = (0.0..1.0f64, -1.0..1.0f64, 2.0..90.0f64);
    (
        5.0..60.0f64,
        (-300.0..300.0f64, -300.0..300.0f64, 0.0..TAU),
        (100.0..900.0f64, 0.0..TAU, 0.0..TAU),
        prop::collection::vec(obstacle, 1..7),
        (0.0..1.0f64, -1.0..1.0f64, 0.0..TAU),
    )
        .prop_map(|(rho, (x, y, h), (dist, dir, gh), obs, _)| {
            let start = Pose::from_xy(x, y, h);
            let goal = Pose::from_xy(x + dist * dir.cos(), y + dist * dir.sin(), gh);
            let along = goal.position - start.position;
            let circles = obs
                .into_iter()
                .map(|(t, off, r)| {
                    let c = start.position + along * t + along.perp().normalize() * off * 150.0;
                    Circle::new(c, r)
                })
                .collect();
            (rho, start, goal, circles)
        })
}

fn finite(p: &Path) -> bool {
    p.segments().iter().all(|s| match s {
        Segment::Arc(a) => {
            a.center.is_finite()
                && a.radius.is_finite()
                && a.start_angle.is_finite()
                && a.sweep.is_finite()
        }
        Segment::Line(l) => l.start.is_finite() && l.end.is_finite(),
    })
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 1000,
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn the_chosen_path_is_never_beaten_by_a_simpler_one(
        (rho, start, goal, obs) in scene(),
        (wt, woff, wh) in (0.0..1.0f64, -1.0..1.0f64, 0.0..TAU),
    ) {
        let o = Obstacles::new(&obs).unwrap();
        let a = Planner::new().plan(&o, start, goal, rho).unwrap();
        let first = Planner::new().plan_first(&o, start, goal, rho).unwrap();
        let tol = o.tolerance(&start, &goal, rho);
        // Every side the first answer has, the shortest has too, no longer.
        for c in &first.candidates {
            let s = a.candidate(c.side);
            prop_assert!(s.is_some(), "{:?} lost", c.side);
            prop_assert!(s.unwrap().path.length() <= c.path.length() + 1e-9);
        }
        let Some(chosen) = a.chosen_path() else {
            prop_assert!(first.chosen_path().is_none());
            return Ok(());
        };
        prop_assert!(finite(chosen));
        prop_assert!(chosen.length() >= (goal.position - start.position).length() - 1e-9);
        if let Some(l) = via_pose(rho, start, goal, &obs, (wt, woff, wh), tol) {
            prop_assert!(chosen.length() <= l + 1e-6, "{} longer than {} via a pose", chosen.length(), l);
        }
    }
}

/// The length of Dubins start → w → goal (shortest words) where it keeps out of every circle;
/// w is at fraction `t` along the start–goal line, `off` × 200 m to its left, heading `h`.
fn via_pose(
    rho: f64,
    start: Pose,
    goal: Pose,
    obs: &[Circle],
    (t, off, h): (f64, f64, f64),
    tol: f64,
) -> Option<f64> {
    let along = goal.position - start.position;
    let w = Pose::new(
        start.position + along * t + along.perp().normalize() * off * 200.0,
        h,
    );
    let p = veer::dubins::shortest(start, w, rho).ok()?;
    let q = veer::dubins::shortest(w, goal, rho).ok()?;
    let segs = p
        .to_path()
        .segments()
        .iter()
        .chain(q.to_path().segments())
        .copied()
        .collect::<Vec<_>>();
    let clear = segs
        .iter()
        .all(|s| obs.iter().all(|c| seg_clear(s, c, tol)));
    clear.then(|| p.length() + q.length())
}

/// The property above is not vacuous: in many scenes the path through the random pose is
/// clear, and in most of those the direct path is not (so it competes with a detour).
#[test]
fn paths_through_a_random_pose_are_often_clear_detours() {
    use proptest::strategy::ValueTree;
    use proptest::test_runner::TestRunner;
    let mut runner = TestRunner::deterministic();
    let (mut clear, mut detours) = (0, 0);
    let n = 300;
    for _ in 0..n {
        let (rho, start, goal, obs) = scene().new_tree(&mut runner).unwrap().current();
        let w = (0.0..1.0f64, -1.0..1.0f64, 0.0..TAU)
            .new_tree(&mut runner)
            .unwrap()
            .current();
        let o = Obstacles::new(&obs).unwrap();
        let tol = o.tolerance(&start, &goal, rho);
        if via_pose(rho, start, goal, &obs, w, tol).is_some() {
            clear += 1;
            let a = Planner::new().plan(&o, start, goal, rho).unwrap();
            detours += usize::from(!a.conflicts.is_empty());
        }
    }
    eprintln!(
        "{clear} of {n} via-pose paths clear, {detours} of them beside a blocked direct path"
    );
    assert!(
        clear >= n / 10 && detours >= n / 20,
        "{clear} clear, {detours} detours"
    );
}
