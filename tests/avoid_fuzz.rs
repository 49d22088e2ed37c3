#![cfg(not(target_arch = "wasm32"))]
//! Fuzzing scenario JSON → plan: random scenarios (valid, near-valid and mangled text: extreme
//! and degenerate numbers, coincident and nested obstacles, missing and unknown fields,
//! truncated and byte-flipped documents) must give a plan or a typed error, never a panic.
//!
//! A short run (2 s) is part of `cargo test`; the long one is
//! `VEER_FUZZ_SECS=600 cargo test --release --test avoid_fuzz -- --nocapture`.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::time::{Duration, Instant};

use veer::plan::plan;
use veer::scenario::Scenario;

use veer::random::SplitMix64 as Rng;

/// A number as JSON text: mostly ordinary, sometimes extreme or degenerate.
fn num(r: &mut Rng, scale: f64) -> String {
    match r.below(24) {
        0 => "0".into(),
        1 => "-0.0".into(),
        2 => "1e308".into(),
        3 => "-1e308".into(),
        4 => "1e-308".into(),
        5 => "5e-324".into(),
        6 => "1e999".into(),
        7 => format!("{}", -scale * r.unit()),
        8 => format!("{}", r.below(4) as f64 * 90.0),
        9 => format!("{}", 1e12 * (r.unit() - 0.5)),
        _ => format!("{}", scale * (r.unit() - 0.5)),
    }
}

fn scenario_text(r: &mut Rng) -> String {
    let span = [10.0, 1000.0, 1e5][r.below(3) as usize];
    let nv = r.below(4);
    let no = [0, 1, 3, 12, 60][r.below(5) as usize];
    let mut vehicles = Vec::new();
    for i in 0..nv {
        let pose = |r: &mut Rng| {
            format!(
                r#"{{"x":{},"y":{},"heading":{}}}"#,
                num(r, span),
                num(r, span),
                num(r, 720.0)
            )
        };
        let (s, g) = (pose(r), pose(r));
        let rho = if r.below(4) == 0 {
            num(r, span)
        } else {
            format!("{}", 1.0 + 0.1 * span * r.unit())
        };
        vehicles.push(format!(
            r#"{{"id":"v{i}","start":{s},"goal":{g},"turn_radius":{rho}}}"#
        ));
    }
    let mut obstacles = Vec::new();
    let (cx, cy) = (span * (r.unit() - 0.5), span * (r.unit() - 0.5));
    for j in 0..no {
        // Clustered (overlapping, nested, coincident) or scattered.
        let (x, y) = if r.below(2) == 0 {
            (
                format!("{}", cx + 0.05 * span * r.unit()),
                format!("{}", cy),
            )
        } else {
            (num(r, span), num(r, span))
        };
        let radius = if r.below(8) == 0 {
            num(r, span)
        } else {
            format!("{}", 0.2 * span * r.unit() + 1e-3)
        };
        let margin = if r.below(8) == 0 {
            num(r, span)
        } else {
            format!("{}", 0.02 * span * r.unit())
        };
        obstacles.push(format!(
            r#"{{"id":"o{j}","x":{x},"y":{y},"radius":{radius},"margin":{margin}}}"#
        ));
    }
    let mut text = format!(
        r#"{{"vehicles":[{}],"obstacles":[{}]}}"#,
        vehicles.join(","),
        obstacles.join(",")
    );
    match r.below(10) {
        0 => text.truncate(r.below(text.len() as u64 + 1) as usize),
        1 => {
            let mut bytes = text.into_bytes();
            for _ in 0..1 + r.below(4) {
                let k = r.below(bytes.len() as u64) as usize;
                bytes[k] = b"{}[],:\"0-e.x"[r.below(12) as usize];
            }
            text = String::from_utf8_lossy(&bytes).into_owned();
        }
        2 => text = text.replacen("\"margin\"", "\"colour\"", 1),
        3 => text = text.replacen(",\"margin\":", ",\"margin\":null,\"m\":", 1),
        _ => {}
    }
    text
}

fn fuzz(duration: Duration, seed: u64) -> (u64, u64) {
    let mut r = Rng::new(seed);
    let t = Instant::now();
    let (mut runs, mut planned) = (0u64, 0u64);
    while t.elapsed() < duration {
        let text = scenario_text(&mut r);
        let result = catch_unwind(AssertUnwindSafe(|| {
            Scenario::from_json(&text)
                .ok()
                .map(|s| plan(&s).map(|p| p.to_json()))
        }));
        match result {
            Ok(Some(Ok(_))) => planned += 1,
            Ok(_) => {}
            Err(_) => panic!("panicked on scenario:\n{text}"),
        }
        runs += 1;
    }
    (runs, planned)
}

#[test]
fn scenario_json_to_plan_never_panics() {
    let secs: u64 = std::env::var("VEER_FUZZ_SECS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(2);
    let seed = std::env::var("VEER_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0xF022);
    let (runs, planned) = fuzz(Duration::from_secs(secs), seed);
    eprintln!("fuzz: {runs} scenarios in {secs} s, {planned} planned, 0 panics");
    assert!(runs > 0 && planned > 0);
}
