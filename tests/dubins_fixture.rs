#![cfg(not(target_arch = "wasm32"))]
//! Produces and checks tests/fixtures/dubins_cases.json, the native answers that the wasm test
//! (tests/wasm_core.rs) must reproduce. `VEER_BLESS=1 cargo test --test dubins_fixture`
//! rewrites the file from the queries below; without it the file must still match.

#[path = "common/cases.rs"]
mod cases;
mod common;

use cases::Case;
use common::Rng;
use veer::dubins::Dubins;
use veer::geom::Pose;

/// The queries: hand-checked ones, degenerate ones, and seeded random ones, some re-planned
/// from a point of their own path (where rounding is hardest).
fn queries() -> Vec<([f64; 3], [f64; 3], f64)> {
    let s3 = 3f64.sqrt();
    let mut q = vec![
        ([0.0, 0.0, 0.0], [10.0, 4.0, 180.0], 1.0),
        ([0.0, 0.0, 0.0], [10.0, -4.0, 180.0], 1.0),
        ([0.0, 0.0, 0.0], [10.0, 2.0, 0.0], 1.0),
        ([0.0, 0.0, 0.0], [10.0, -2.0, 0.0], 1.0),
        ([0.0, 0.0, 0.0], [-1.0 + s3 / 2.0, 1.5 - s3, 120.0], 1.0),
        ([0.0, 0.0, 0.0], [-1.0 + s3 / 2.0, -(1.5 - s3), -120.0], 1.0),
        ([0.0, 0.0, 0.0], [400.0, 100.0, 90.0], 50.0),
        ([3.0, -7.0, 37.0], [3.0, -7.0, 397.0], 20.0),
        ([0.0, 0.0, 0.0], [1.0, 0.0, 180.0], 1.0),
        ([1.0, 1.0, 45.0], [11.0, 11.0, 45.0], 3.0),
    ];
    let mut rng = Rng::new(0xF1C5);
    for i in 0..30 {
        let (a, b, rho) = common::random_query(&mut rng);
        let a = if i % 3 == 0 {
            let path = Dubins::new(a, b, rho).unwrap().shortest().to_path();
            path.pose_at(path.segments()[0].length())
        } else {
            a
        };
        let deg = |p: Pose| [p.position.x, p.position.y, p.heading.to_degrees()];
        q.push((deg(a), deg(b), rho));
    }
    q
}

fn solve(start: [f64; 3], goal: [f64; 3], rho: f64) -> Case {
    let mut case = Case {
        start,
        goal,
        rho,
        length: 0.0,
        word: String::new(),
        tie: false,
    };
    let d = Dubins::new(case.start_pose(), case.goal_pose(), rho).unwrap();
    let best = d.shortest();
    case.length = best.length();
    case.word = best.word().to_string();
    case.tie = d
        .all()
        .iter()
        .flatten()
        .any(|p| p.word() != best.word() && p.length() - best.length() <= 1e-9 * rho);
    case
}

#[test]
fn fixture_matches_the_native_planner() {
    let fresh: Vec<Case> = queries()
        .into_iter()
        .map(|(a, b, r)| solve(a, b, r))
        .collect();
    if std::env::var_os("VEER_BLESS").is_some() {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/tests/fixtures/dubins_cases.json"
        );
        let text = serde_json::to_string_pretty(&fresh).unwrap() + "\n";
        std::fs::write(path, text).unwrap();
        return;
    }
    let stored = cases::load();
    assert_eq!(stored.len(), fresh.len(), "re-run with VEER_BLESS=1");
    for (s, f) in stored.iter().zip(&fresh) {
        assert_eq!(
            (s.start, s.goal, s.rho),
            (f.start, f.goal, f.rho),
            "re-run with VEER_BLESS=1"
        );
        // Computed from the stored inputs, the planner still gives the stored answer.
        let again = solve(s.start, s.goal, s.rho);
        assert!(
            (again.length - s.length).abs() <= 1e-9 * s.length.max(1.0),
            "{s:?} vs {again:?}"
        );
        assert!(s.tie || again.word == s.word, "{s:?} vs {again:?}");
    }
    // The fixture covers every word.
    for w in ["LSL", "LSR", "RSL", "RSR", "RLR", "LRL"] {
        assert!(
            stored.iter().any(|c| c.word == w && !c.tie),
            "no case for {w}"
        );
    }
}
