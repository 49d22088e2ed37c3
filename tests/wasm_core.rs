#![cfg(target_arch = "wasm32")]
//! The planning core compiled to wasm gives the native answers: the shortest paths of
//! tests/fixtures/dubins_cases.json (computed natively, checked by tests/dubins_fixture.rs)
//! to 1e-9. Runs in Node: `cargo test --target wasm32-unknown-unknown --test wasm_core`.

#[path = "common/cases.rs"]
mod cases;

use veer::dubins::Dubins;
use veer::plan::plan;
use veer::scenario::Scenario;
use wasm_bindgen_test::*;

#[wasm_bindgen_test]
fn shortest_paths_equal_the_native_ones() {
    let cases = cases::load();
    assert!(cases.len() >= 30);
    for c in &cases {
        let d = Dubins::new(c.start_pose(), c.goal_pose(), c.rho).unwrap();
        let best = d.shortest();
        assert!(
            (best.length() - c.length).abs() <= 1e-9 * c.length.max(1.0),
            "{c:?}: wasm gives {} {}",
            best.length(),
            best.word()
        );
        assert!(
            c.tie || best.word().as_str() == c.word,
            "{c:?}: wasm gives {}",
            best.word()
        );
        let end = best.end_pose();
        let goal = c.goal_pose();
        assert!((end.position - goal.position).length() <= 1e-9 * (c.rho + goal.position.length()));
    }
}

#[wasm_bindgen_test]
fn the_example_scenario_plans_in_wasm() {
    let scenario = Scenario::from_json(include_str!("fixtures/scenario.json")).unwrap();
    let p = plan(&scenario).unwrap();
    let direct = p.vehicles[0].direct.as_ref().unwrap();
    let expected = cases::load()
        .into_iter()
        .find(|c| c.goal == [400.0, 100.0, 90.0])
        .unwrap();
    assert_eq!(direct.word, expected.word);
    assert!((direct.length - expected.length).abs() <= 1e-9 * expected.length);
    // Bad input is an error in wasm too, not a panic (a panic would abort the page).
    assert!(Scenario::from_json(r#"{"vehicles": 1e999}"#).is_err());
}

/// The web app's links are exact in wasm although its serde_json reads floats with the fast
/// (not `float_roundtrip`) reader: every value the app writes is rounded by `edit::round_to` to
/// a power of ten of the zoom, headings by `edit::round_heading`, and such short decimals read
/// back bit for bit (docs/formats.md, "Scene links").
#[wasm_bindgen_test]
fn links_of_edited_scenes_come_back_bit_for_bit_in_wasm() {
    use veer::edit::{quantum, round_heading, round_to};
    use veer::share::{decode, encode};
    /// xorshift64 (Marsaglia 2003): a deterministic walk, uniform in [0, 1).
    struct Walk(u64);
    impl Walk {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
        /// A coordinate up to ±10⁶ m, rounded to `q`.
        fn coordinate(&mut self, q: f64) -> f64 {
            let scale = 2e6 * 10f64.powf(-6.0 * self.next());
            round_to((self.next() - 0.5) * scale, q)
        }
    }
    let mut walk = Walk(0x9e37_79b9_7f4a_7c15);
    let mut scenario = Scenario::from_json(include_str!("fixtures/scenario.json")).unwrap();
    for _ in 0..20_000 {
        // Zooms from 1 µm to 10 km per CSS pixel.
        let q = quantum(10f64.powf(walk.next() * 10.0 - 6.0));
        let (ox, oy) = (walk.coordinate(q), walk.coordinate(q));
        let margin = round_to(walk.next() * 100.0, q);
        let (gx, gy) = (walk.coordinate(q), walk.coordinate(q));
        let heading = round_heading(walk.next() * 720.0 - 360.0);
        let o = &mut scenario.obstacles[0];
        (o.x, o.y, o.margin) = (ox, oy, margin);
        let v = &mut scenario.vehicles[0];
        (v.goal.x, v.goal.y, v.goal.heading) = (gx, gy, heading);
        let back = decode(&encode(&scenario)).unwrap();
        assert_eq!(back, scenario, "q = {q}");
    }
}

/// Routes are read and planned in wasm as natively (the page edits them; its extras plan them):
/// the plan passes every waypoint exactly.
#[wasm_bindgen_test]
fn a_route_is_read_and_planned_through_every_waypoint() {
    let s = Scenario::from_json(include_str!("fixtures/route/static.json")).unwrap();
    assert_eq!(s.vehicles[0].waypoints.len(), 2);
    let planned = plan(&s).unwrap();
    let passed = &planned.vehicles[0].waypoints;
    assert_eq!(passed.len(), 2);
    for (p, w) in passed.iter().zip(&s.vehicles[0].waypoints) {
        assert_eq!((p.x, p.y), (w.x, w.y));
    }
}
