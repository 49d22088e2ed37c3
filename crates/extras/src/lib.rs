//! What the page fetches after it has started, as a wasm of its own (this crate,
//! without the app and GPU code), so that the app's first download stays within its budget:
//! planning as `veer plan` does (in time for moving obstacles and several UAVs; the shortest
//! paths, beyond the first answer the app draws, for a static scene) and the example scenes.
//!
//! `plan` plans once and returns the result twice: as numbers for the app to draw
//! ([`veer_formats::timeline::wire`]) and as the CLI's plan JSON for the panel, so the page shows
//! exactly what `veer plan` prints.
#![cfg(target_arch = "wasm32")]

/// The wasm's allocator.
#[global_allocator]
static TALC: talc::wasm::WasmDynamicTalc = talc::wasm::new_wasm_dynamic_allocator();

use wasm_bindgen::prelude::*;

use veer_formats::presets;
use veer_formats::scenario::Scenario;
use veer_formats::timeline::{wire, Timeline};

thread_local! {
    /// The last plan's inputs and vehicles' plans ([`veer_core::fleet::FleetMemo`]).
    static MEMO: std::cell::RefCell<veer_core::fleet::FleetMemo> = Default::default();
}

/// A scene planned in time.
#[wasm_bindgen]
pub struct Planned {
    wire: Vec<f64>,
    json: String,
    shorter: String,
    arrival: Option<String>,
}

#[wasm_bindgen]
impl Planned {
    /// The plan for `App.setPlanned`, as numbers ([`wire::encode`]).
    #[wasm_bindgen(getter)]
    pub fn wire(&self) -> Vec<f64> {
        self.wire.clone()
    }

    /// The plan JSON, as `veer plan` prints it but without the indentation (the page parses it:
    /// in a busy sky the indentation is half its bytes).
    #[wasm_bindgen(getter)]
    pub fn json(&self) -> String {
        self.json.clone()
    }

    /// For a static scene, per vehicle, `null` or where its path is shorter than the first
    /// answer the app drew, and why ([`veer_picture::summary::shorter_each`]): `{side, word, length,
    /// min_clearance, profile, first_length, touches: [id], free_turns, sentence}` (`profile` as
    /// the panel's: [`veer_picture::summary::Profile`]).
    #[wasm_bindgen(getter)]
    pub fn shorter(&self) -> String {
        self.shorter.clone()
    }

    /// For a team arriving together, the panel's sentence of it ([`veer_picture::summary::arrival`]):
    /// T, what set it, how each path lasts it; `undefined` otherwise.
    #[wasm_bindgen(getter)]
    pub fn arrival(&self) -> Option<String> {
        self.arrival.clone()
    }
}

/// `scenario` (the CLI's JSON) read and planned as `veer plan` plans it, reusing the last
/// plan's vehicles ([`MEMO`]; a team arriving together is planned whole): what [`plan`] and
/// [`explain`] both start from, with the plan JSON.
fn planned(scenario: &str) -> Result<(Scenario, Timeline, veer_formats::plan::Plan), JsError> {
    use veer_formats::plan;
    let scenario = Scenario::from_json(scenario).map_err(|e| JsError::new(&e.to_string()))?;
    if scenario.together() {
        let together = plan::together(&scenario).map_err(|e| JsError::new(&e.to_string()))?;
        let timeline = Timeline::of_together(&scenario, &together);
        let json = plan::of_together(&scenario, &together);
        return Ok((scenario, timeline, json));
    }
    // Kept between plans: an edit of one UAV replans it and those after it only.
    let fleet = MEMO
        .with_borrow_mut(|memo| scenario.plan_fleet_with(memo))
        .map_err(|e| JsError::new(&e.describe(|i| scenario.obstacle_name(i))))?;
    let timeline = Timeline::of_fleet(&scenario, &fleet);
    let json = plan::of_fleet(&scenario, &fleet);
    Ok((scenario, timeline, json))
}

/// Plans `scenario` (the CLI's JSON) as `veer plan` does: in time where it has movers or
/// several UAVs; a static scene with the shortest paths, which the app draws in place of its
/// first answer where they are shorter.
#[wasm_bindgen]
pub fn plan(scenario: &str) -> Result<Planned, JsError> {
    let (scenario, timeline, json) = planned(scenario)?;
    let marks = timeline.marks(&scenario);
    let shorter: Vec<serde_json::Value> = veer_picture::summary::shorter_each(
        &scenario,
        &timeline.plans,
    )
    .into_iter()
    .map(|s| match s {
        None => serde_json::Value::Null,
        Some(s) => serde_json::json!({
            "side": s.side.name(),
            "word": s.word,
            "length": s.length,
            "min_clearance": s.min_clearance,
            "profile": s.profile,
            "first_length": s.first_length,
            "touches": s.touches.iter().map(|&k| scenario.obstacle_name(k)).collect::<Vec<_>>(),
            "free_turns": s.free_turns,
            "sentence": s.sentence,
        }),
    })
    .collect();
    Ok(Planned {
        wire: wire::encode(&timeline, &marks),
        json: json.to_json_compact(),
        shorter: serde_json::Value::Array(shorter).to_string(),
        arrival: timeline
            .together
            .as_ref()
            .map(|t| veer_picture::summary::arrival(&scenario, t)),
    })
}

/// Explain's steps for `scenario` (the CLI's JSON, validated by the page), as JSON: a list of
/// [`veer_picture::explain::Step`] (`{title, caption, formula, layers, reveal, emphasis, time, focus,
/// words, marks, circles, about}`), written from the plan the page shows: a static scene's first
/// answer and its shortest path, a scene in time as planned here (the last plan's vehicles
/// reused).
#[wasm_bindgen]
pub fn explain(scenario: &str) -> Result<String, JsError> {
    let (scenario, timeline, _) = planned(scenario)?;
    serde_json::to_string(&veer_picture::explain::steps(&scenario, &timeline))
        .map_err(|e| JsError::new(&e.to_string()))
}

/// The theme's colours the page needs beyond the app's (which has no bytes to report them), as
/// CSS: `{start, goal, obstacle, safety, left, right, direct, chosen_direct, uav, velocity,
/// approach, highlight, fleet: [the second, third, … UAV's own]}` — the legend's symbols and the
/// panel's swatches for a fleet.
#[wasm_bindgen(js_name = themeColors)]
pub fn theme_colors() -> String {
    let t = veer_picture::theme::Theme::default();
    let fleet: Vec<String> = t.fleet.iter().map(|c| c.css()).collect();
    serde_json::json!({
        "start": t.start.css(),
        "goal": t.goal.css(),
        "obstacle": t.obstacle_fill.css(),
        "safety": t.safety_ring.css(),
        "left": t.left_path.css(),
        "right": t.right_path.css(),
        "direct": t.direct_path.css(),
        "chosen_direct": t.chosen_direct.css(),
        "uav": t.uav.css(),
        "velocity": t.velocity.css(),
        "approach": t.approach.css(),
        "highlight": t.highlight.css(),
        "fleet": fleet,
    })
    .to_string()
}

/// The example scenes as JSON: `[{id, title, description}]`, in the order the page lists them.
#[wasm_bindgen]
pub fn presets() -> String {
    let list: Vec<serde_json::Value> = presets::PRESETS
        .iter()
        .map(|p| serde_json::json!({"id": p.id, "title": p.title, "description": p.description}))
        .collect();
    serde_json::Value::Array(list).to_string()
}

/// Example scene `id` as scenario JSON; `seed` chooses the random ones.
#[wasm_bindgen]
pub fn preset(id: &str, seed: u32) -> Result<String, JsError> {
    presets::preset(id, u64::from(seed))
        .map(|s| s.to_json())
        .map_err(|e| JsError::new(&e.to_string()))
}

/// A busy sky of `count` obstacles from `seed`, as scenario JSON (benchmarks).
#[wasm_bindgen(js_name = busySky)]
pub fn busy_sky(seed: u32, count: u32) -> String {
    presets::busy_sky(u64::from(seed), count as usize).to_json()
}

/// A route through `waypoints` waypoints with free headings from `seed`, as scenario JSON (the
/// browser's benchmark of routes; see `presets::busy_route`).
#[wasm_bindgen(js_name = busyRoute)]
pub fn busy_route(seed: u32, waypoints: u32) -> String {
    presets::busy_route(u64::from(seed), waypoints as usize).to_json()
}

/// Busy traffic of `movers` moving obstacles and `uavs` UAVs from `seed`, as scenario JSON
/// (the browser's benchmark of planning in time; see `presets::busy_traffic`).
#[wasm_bindgen(js_name = busyTraffic)]
pub fn busy_traffic(seed: u32, movers: u32, uavs: u32) -> String {
    presets::busy_traffic(u64::from(seed), movers as usize, uavs.min(64) as usize).to_json()
}
