// Filled discs with an optional ring (stroke) on their edge: obstacles, safety circles, pose dots.
//
// One instanced quad per disc; the fragment shader evaluates the signed distance to the circle
// in *screen pixels*, so edges are anti-aliased over one pixel at any zoom and pixel ratio.
// Colours arrive premultiplied by nothing (straight alpha); the output is premultiplied.

// `globals` (shaders/globals.wgsl) is prepended by the renderer.

struct Instance {
    @location(0) center: vec2<f32>,
    @location(1) radius: f32,
    @location(2) stroke_px: f32,
    @location(3) fill: vec4<f32>,
    @location(4) stroke: vec4<f32>,
};

struct VsOut {
    @builtin(position) position: vec4<f32>,
    // Offset of this fragment from the disc centre, in pixels.
    @location(0) local_px: vec2<f32>,
    @location(1) @interpolate(flat) radius_px: f32,
    @location(2) @interpolate(flat) stroke_px: f32,
    @location(3) @interpolate(flat) fill: vec4<f32>,
    @location(4) @interpolate(flat) stroke: vec4<f32>,
};

@vertex
fn vs_main(@builtin(vertex_index) vertex: u32, inst: Instance) -> VsOut {
    // Triangle strip corners (-1,-1), (1,-1), (-1,1), (1,1).
    let corner = vec2<f32>(f32(vertex & 1u), f32((vertex >> 1u) & 1u)) * 2.0 - 1.0;
    let radius_px = inst.radius * globals.pixels_per_metre;
    // Half the quad: the disc, half the ring outside it, and one pixel for anti-aliasing.
    let half = radius_px + 0.5 * inst.stroke_px + 1.0;
    let local = corner * half;
    let center_px = (inst.center - globals.center) * globals.pixels_per_metre;
    let clip = (center_px + local) * 2.0 / globals.viewport_px;

    var out: VsOut;
    out.position = vec4<f32>(clip, 0.0, 1.0);
    out.local_px = local;
    out.radius_px = radius_px;
    out.stroke_px = inst.stroke_px;
    out.fill = inst.fill;
    out.stroke = inst.stroke;
    return out;
}

@fragment
fn fs_main(in: VsOut) -> @location(0) vec4<f32> {
    // Signed distance to the circle, in pixels: negative inside.
    let d = length(in.local_px) - in.radius_px;
    let fill_coverage = clamp(0.5 - d, 0.0, 1.0);
    let ring_coverage = select(0.0, clamp(0.5 * in.stroke_px + 0.5 - abs(d), 0.0, 1.0), in.stroke_px > 0.0);

    let fill = vec4<f32>(in.fill.rgb * in.fill.a, in.fill.a) * fill_coverage;
    let ring = vec4<f32>(in.stroke.rgb * in.stroke.a, in.stroke.a) * ring_coverage;
    // Ring over fill, premultiplied "over".
    return ring + fill * (1.0 - ring.a);
}
