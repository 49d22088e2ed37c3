//! veer: Dubins path planning around obstacles for fixed-wing UAVs, drawn with wgpu in the
//! browser. This crate is the `veer` CLI and, as a library, veer's parts under one name, each
//! module from the crate that owns it (see ARCHITECTURE.md):
//!
//! - `veer_core`, the planning core: [`geom`], [`path`], [`dubins`], [`avoid`], [`timed`],
//!   [`fleet`], [`arrival`], [`route`], [`random`];
//! - `veer_formats`, the files and what plans them whole: [`scenario`], [`json_path`], [`plan`],
//!   [`share`], [`presets`], [`timeline`];
//! - `veer_picture`, what is shown, without a GPU: [`camera`], [`theme`], [`draw`], [`scene`],
//!   [`svg`], [`edit`], [`summary`], [`explain`];
//! - `veer_render`, the wgpu renderer: [`render`], and natively `render::raster` (`veer png`).

pub use veer_core::{arrival, avoid, dubins, fleet, geom, glam, path, random, route, timed};
pub use veer_formats::{json_path, plan, presets, scenario, share, timeline};
pub use veer_picture::{camera, draw, edit, explain, scene, summary, svg, theme};
pub use veer_render as render;
