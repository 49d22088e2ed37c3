//! The page's figure export, as its own small wasm (this crate, without the web app
//! and GPU code): loaded only when the user exports an SVG, so that the app's download stays
//! within its budget. It runs exactly the code of `veer svg`, so the page and the CLI write the
//! same figure for the same scene and options.
#![cfg(target_arch = "wasm32")]

/// The wasm's allocator.
#[global_allocator]
static TALC: talc::wasm::WasmDynamicTalc = talc::wasm::new_wasm_dynamic_allocator();

use serde::Deserialize;
use wasm_bindgen::prelude::*;

use veer_formats::scenario::Scenario;
use veer_picture::svg::{self, SvgOptions};

/// What the page asks for: the `veer svg` flags as JSON.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Options {
    /// `[x0, y0, x1, y1]` in world metres (`--view`), or absent to fit the scene.
    view: Option<[f64; 4]>,
    /// `[width, height]` in px (`--width`, `--height`).
    size: [u32; 2],
    direct: bool,
    left: bool,
    right: bool,
    construction: bool,
}

/// The SVG figure of `scenario` (the CLI's JSON), with `options` (the `veer svg` flags as JSON: `view`, `size`, the layers).
#[wasm_bindgen]
pub fn svg(scenario: &str, options: &str) -> Result<String, JsError> {
    let o: Options =
        serde_json::from_str(options).map_err(|e| JsError::new(&format!("figure options: {e}")))?;
    let view = match o.view {
        Some(v) => Some(svg::view_box(v).map_err(|e| JsError::new(&e))?),
        None => None,
    };
    let scenario = Scenario::from_json(scenario).map_err(|e| JsError::new(&e.to_string()))?;
    let options = SvgOptions {
        shown: veer_picture::scene::Shown {
            direct: o.direct,
            left: o.left,
            right: o.right,
            construction: o.construction,
            ..veer_picture::scene::Shown::default()
        },
        view,
        size_px: o.size.map(|s| s.clamp(1, svg::MAX_SIZE_PX)),
        ..SvgOptions::default()
    };
    svg::figure_for(&scenario, &options).map_err(|e| JsError::new(&e.to_string()))
}
