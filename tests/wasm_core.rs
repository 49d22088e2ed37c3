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
