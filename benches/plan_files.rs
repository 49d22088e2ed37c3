//! In-process planning time of scenario files, for comparison scripts such as
//! `benches/ompl_compare.py`: for each file given, plans it (`veer::plan::plan`, what
//! `veer plan` runs) repeatedly for at least 0.2 s and prints one JSON line
//! `{"file", "error", "chosen", "length", "micros"}`: the first vehicle's chosen side and
//! length (`null` without a path) and the mean time per plan in microseconds.
//!
//! Run: `cargo bench --bench plan_files -- SCENE.json...` (with no file it prints nothing:
//! `cargo bench` runs it too).

use std::time::{Duration, Instant};

use veer::plan::{plan, VehiclePlan};
use veer::scenario::Scenario;

/// The chosen path's length of a vehicle's plan, if it has one.
fn chosen_length(v: &VehiclePlan) -> Option<f64> {
    match v.chosen? {
        veer::avoid::Chosen::Direct => v.direct.as_ref().map(|d| d.length),
        side => v
            .candidates
            .iter()
            .find(|c| veer::avoid::Chosen::from(c.side) == side)
            .map(|c| c.length),
    }
}

fn main() {
    let files: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with("--"))
        .collect();
    for file in files {
        let text = match std::fs::read_to_string(&file) {
            Ok(t) => t,
            Err(e) => {
                println!(
                    "{}",
                    serde_json::json!({"file": file, "error": e.to_string()})
                );
                continue;
            }
        };
        let scenario = match Scenario::from_json(&text) {
            Ok(s) => s,
            Err(e) => {
                println!(
                    "{}",
                    serde_json::json!({"file": file, "error": e.to_string()})
                );
                continue;
            }
        };
        let first = match plan(&scenario) {
            Ok(p) => p,
            Err(e) => {
                println!(
                    "{}",
                    serde_json::json!({"file": file, "error": e.to_string()})
                );
                continue;
            }
        };
        let t = Instant::now();
        let mut runs = 0u32;
        while t.elapsed() < Duration::from_millis(200) || runs < 3 {
            std::hint::black_box(plan(std::hint::black_box(&scenario)).ok());
            runs += 1;
        }
        let micros = t.elapsed().as_secs_f64() * 1e6 / f64::from(runs);
        let v = first.vehicles.first();
        println!(
            "{}",
            serde_json::json!({
                "file": file,
                "error": v.and_then(|v| v.error.clone()),
                "chosen": v.and_then(|v| v.chosen.map(|c| c.name())),
                "length": v.and_then(chosen_length),
                "micros": micros,
            })
        );
    }
}
