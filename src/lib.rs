//! veer: Dubins path planning around obstacles for fixed-wing UAVs, drawn with wgpu in the browser.
//!
//! The crate is layered one way: the planning core (pure geometry, no web or GPU types, tested
//! natively) → `render` (wgpu) → `web` (the page). See ARCHITECTURE.md.

/// The vector crate of every public type (`DVec2`), re-exported so that users name the same one.
pub use glam;

// --- planning core (no web or GPU types) -------------------------------------------------
// (planning modules are declared here)
/// The wasm builds' allocator.
#[cfg(target_arch = "wasm32")]
#[global_allocator]
static TALC: talc::wasm::WasmDynamicTalc = talc::wasm::new_wasm_dynamic_allocator();

pub mod arrival;
pub mod avoid;
pub mod dubins;
pub mod edit;
pub mod explain;
pub mod fleet;
pub mod geom;
pub mod json_path;
pub(crate) mod minimize;
pub mod path;
pub mod plan;
pub mod presets;
pub mod route;
pub mod scenario;
pub mod share;
pub mod summary;
pub mod timed;
pub mod timeline;

pub mod theme;

// --- what to draw (plain values) and the drawing ---------------------------------------------
pub mod camera;
pub mod draw;
pub mod scene;
// SVG figures of a scene (pure: also in wasm, for the page's export).
pub mod svg;

// wgpu; native for pixel tests, WebGPU/WebGL2 in the browser.
pub mod render;
// `veer png`: the figure rendered on a headless GPU (native only).
#[cfg(not(target_arch = "wasm32"))]
pub mod raster;

// --- browser-only layer --------------------------------------------------------------------
// The app, in the builds with a graphics backend.
#[cfg(all(target_arch = "wasm32", any(feature = "webgpu", feature = "webgl")))]
pub mod web;
// The figure export, a wasm of its own loaded on demand (`--features figure`).
#[cfg(all(target_arch = "wasm32", feature = "figure"))]
pub mod figure;
// Planning in time and the example scenes, a wasm the page fetches after it starts.
#[cfg(all(target_arch = "wasm32", feature = "extras"))]
pub mod extras;
