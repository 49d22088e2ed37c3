// Thick anti-aliased strokes of lines and circular arcs, with round caps and optional dashes.
//
// One instanced quad per segment covers the segment's bounding box grown by the half width. The
// fragment shader computes the exact distance to the line or arc (arcs analytically, so they stay
// round at any zoom) and the arc length along it (for dashes, which are measured in pixels so
// they look the same at every zoom). Round caps on every segment make round joins.

// `globals` (shaders/globals.wgsl) is prepended by the renderer.

const TAU: f32 = 6.283185307179586;

struct Instance {
    // Line: start. Arc: centre.
    @location(0) p0: vec2<f32>,
    // Line: end. Arc: (radius, start angle).
    @location(1) p1: vec2<f32>,
    // (sweep in radians, signed: + counter-clockwise; kind: 0 line, 1 arc).
    @location(2) shape: vec2<f32>,
    // World bounding box of the centre line.
    @location(3) bounds: vec4<f32>,
    // (half width px, dash px, gap px, path length at the segment start in metres).
    @location(4) style: vec4<f32>,
    @location(5) color: vec4<f32>,
};

struct VsOut {
    @builtin(position) position: vec4<f32>,
    @location(0) world: vec2<f32>,
    @location(1) @interpolate(flat) p0: vec2<f32>,
    @location(2) @interpolate(flat) p1: vec2<f32>,
    @location(3) @interpolate(flat) shape: vec2<f32>,
    @location(4) @interpolate(flat) style: vec4<f32>,
    @location(5) @interpolate(flat) color: vec4<f32>,
};

@vertex
fn vs_main(@builtin(vertex_index) vertex: u32, inst: Instance) -> VsOut {
    let corner = vec2<f32>(f32(vertex & 1u), f32((vertex >> 1u) & 1u));
    let grow = (inst.style.x + 1.0) / globals.pixels_per_metre;
    let lo = inst.bounds.xy - vec2<f32>(grow);
    let hi = inst.bounds.zw + vec2<f32>(grow);
    let world = mix(lo, hi, corner);
    let clip = (world - globals.center) * globals.pixels_per_metre * 2.0 / globals.viewport_px;

    var out: VsOut;
    out.position = vec4<f32>(clip, 0.0, 1.0);
    out.world = world;
    out.p0 = inst.p0;
    out.p1 = inst.p1;
    out.shape = inst.shape;
    out.style = inst.style;
    out.color = inst.color;
    return out;
}

// Distance (metres) from p to the segment and arc length (metres) of the nearest point.
fn line_distance(p: vec2<f32>, a: vec2<f32>, b: vec2<f32>) -> vec2<f32> {
    let ab = b - a;
    let len2 = dot(ab, ab);
    let t = select(clamp(dot(p - a, ab) / len2, 0.0, 1.0), 0.0, len2 <= 0.0);
    return vec2<f32>(length(p - (a + ab * t)), t * sqrt(len2));
}

fn arc_distance(p: vec2<f32>, c: vec2<f32>, radius: f32, start: f32, sweep: f32) -> vec2<f32> {
    let q = p - c;
    let along = abs(sweep);
    let dir = select(-1.0, 1.0, sweep >= 0.0);
    // Angle from the arc's start in its direction of travel, in [0, 2π).
    var t = (atan2(q.y, q.x) - start) * dir;
    t = t - TAU * floor(t / TAU);
    if (t <= along || along >= TAU) {
        return vec2<f32>(abs(length(q) - radius), t * radius);
    }
    // Outside the sweep: the nearer end point (round cap).
    let a = c + radius * vec2<f32>(cos(start), sin(start));
    let b = c + radius * vec2<f32>(cos(start + sweep), sin(start + sweep));
    let da = length(p - a);
    let db = length(p - b);
    return select(vec2<f32>(db, along * radius), vec2<f32>(da, 0.0), da <= db);
}

@fragment
fn fs_main(in: VsOut) -> @location(0) vec4<f32> {
    var ds: vec2<f32>;
    if (in.shape.y < 0.5) {
        ds = line_distance(in.world, in.p0, in.p1);
    } else {
        ds = arc_distance(in.world, in.p0, in.p1.x, in.p1.y, in.shape.x);
    }
    let ppm = globals.pixels_per_metre;
    let half_width = in.style.x;
    var coverage = clamp(half_width + 0.5 - ds.x * ppm, 0.0, 1.0);

    let dash = in.style.y;
    let gap = in.style.z;
    if (dash > 0.0 && gap > 0.0) {
        let period = dash + gap;
        let u = ((in.style.w + ds.y) * ppm) % period;
        // Anti-aliased along the path too: a one-pixel ramp at both ends of each dash.
        coverage = coverage * clamp(min(u, dash - u) + 0.5, 0.0, 1.0);
    }
    let c = in.color;
    return vec4<f32>(c.rgb * c.a, c.a) * coverage;
}
