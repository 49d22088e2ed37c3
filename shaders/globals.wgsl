// Uniforms shared by every shader, prepended to each of them by the renderer (WGSL has no
// includes). Layout matches `struct Globals` in src/render/mod.rs.

struct Globals {
    // World point at the centre of the viewport, in metres.
    center: vec2<f32>,
    // Zoom: physical pixels per metre.
    pixels_per_metre: f32,
    _pad0: f32,
    // Viewport size in physical pixels.
    viewport_px: vec2<f32>,
    _pad1: vec2<f32>,
};

@group(0) @binding(0) var<uniform> globals: Globals;
