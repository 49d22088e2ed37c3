// Aircraft glyphs for start and goal poses: an arrowhead pointing along the heading, filled
// (start) or outlined (goal), sized in pixels so it reads the same at any zoom.
//
// Signed distance to a polygon (Inigo Quilez's exact formula for a closed polygon), evaluated in
// the glyph's own frame: x forward along the heading, y to the left, units of pixels.

// `globals` (shaders/globals.wgsl) is prepended by the renderer.

struct Instance {
    @location(0) center: vec2<f32>,
    // (heading in radians, size in px, outline: 0 filled / 1 outline, unused)
    @location(1) params: vec4<f32>,
    @location(2) color: vec4<f32>,
};

struct VsOut {
    @builtin(position) position: vec4<f32>,
    // Fragment position in the glyph frame, in units of the glyph size (nose at x = 0.5).
    @location(0) local: vec2<f32>,
    @location(1) @interpolate(flat) params: vec4<f32>,
    @location(2) @interpolate(flat) color: vec4<f32>,
};

@vertex
fn vs_main(@builtin(vertex_index) vertex: u32, inst: Instance) -> VsOut {
    let corner = vec2<f32>(f32(vertex & 1u), f32((vertex >> 1u) & 1u)) * 2.0 - 1.0;
    let size = inst.params.y;
    // The quad spans ±0.6 glyph sizes plus a pixel of anti-aliasing.
    let half_px = 0.6 * size + 1.0;
    let local_px = corner * half_px;
    let c = cos(inst.params.x);
    let s = sin(inst.params.x);
    let rotated = vec2<f32>(c * local_px.x - s * local_px.y, s * local_px.x + c * local_px.y);
    let center_px = (inst.center - globals.center) * globals.pixels_per_metre;
    let clip = (center_px + rotated) * 2.0 / globals.viewport_px;

    var out: VsOut;
    out.position = vec4<f32>(clip, 0.0, 1.0);
    out.local = local_px / size;
    out.params = inst.params;
    out.color = inst.color;
    return out;
}

fn sd_arrowhead(p: vec2<f32>) -> f32 {
    // Nose, left wing tip, tail notch, right wing tip.
    var v = array<vec2<f32>, 4>(
        vec2<f32>(0.5, 0.0),
        vec2<f32>(-0.5, 0.4),
        vec2<f32>(-0.25, 0.0),
        vec2<f32>(-0.5, -0.4),
    );
    var d = dot(p - v[0], p - v[0]);
    var sign = 1.0;
    var j = 3;
    for (var i = 0; i < 4; i = i + 1) {
        let e = v[j] - v[i];
        let w = p - v[i];
        let b = w - e * clamp(dot(w, e) / dot(e, e), 0.0, 1.0);
        d = min(d, dot(b, b));
        let c1 = p.y >= v[i].y;
        let c2 = p.y < v[j].y;
        let c3 = e.x * w.y > e.y * w.x;
        if ((c1 && c2 && c3) || (!c1 && !c2 && !c3)) {
            sign = -sign;
        }
        j = i;
    }
    return sign * sqrt(d);
}

@fragment
fn fs_main(in: VsOut) -> @location(0) vec4<f32> {
    let size = in.params.y;
    // Distance in pixels; negative inside.
    let d = sd_arrowhead(in.local) * size;
    var coverage = clamp(0.5 - d, 0.0, 1.0);
    if (in.params.z > 0.5) {
        // Outline: a 2 px band centred 1 px inside the edge.
        coverage = clamp(1.5 - abs(d + 1.0), 0.0, 1.0);
    }
    let c = in.color;
    return vec4<f32>(c.rgb * c.a, c.a) * coverage;
}
