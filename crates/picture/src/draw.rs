//! Draw data: what a frame shows, as plain values (no GPU types). The scene module fills a
//! [`FrameData`]; the renderer uploads it. Positions are metres (f32), widths physical pixels.

use crate::theme::Srgba;

/// The camera as the shaders see it: which world point is at the viewport centre and how many
/// physical pixels a metre spans. World y points up, as in the scenario format.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// The world point at the viewport's centre (metres).
    pub center: [f32; 2],
    /// Physical pixels per metre.
    pub pixels_per_metre: f32,
    /// Viewport size in physical pixels.
    pub viewport_px: [u32; 2],
}

/// One disc: centre and radius in metres, ring width in physical pixels (0 for none).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DiscInstance {
    /// Centre (metres).
    pub center: [f32; 2],
    /// Radius (metres).
    pub radius: f32,
    /// Width of its ring (physical pixels), inside the radius; 0 for none.
    pub stroke_px: f32,
    /// Colour inside the ring.
    pub fill: Srgba,
    /// Colour of the ring.
    pub stroke: Srgba,
}

/// The centre line of a stroke, in metres.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StrokeShape {
    /// A straight line.
    Line {
        /// Where it starts.
        start: [f32; 2],
        /// Where it ends.
        end: [f32; 2],
    },
    /// From `start_angle` through `sweep` radians (positive: counter-clockwise); |sweep| ≥ 2π
    /// is the whole circle.
    Arc {
        /// The circle's centre.
        center: [f32; 2],
        /// The circle's radius.
        radius: f32,
        /// Polar angle of the start (radians from +x).
        start_angle: f32,
        /// Angle swept (radians, signed).
        sweep: f32,
    },
}

impl StrokeShape {
    /// Axis-aligned bounds of the centre line: end points, plus the circle's extreme points
    /// (angles 0, π/2, π, 3π/2) that the sweep passes.
    pub fn bounds(&self) -> [f32; 4] {
        match *self {
            StrokeShape::Line { start, end } => [
                start[0].min(end[0]),
                start[1].min(end[1]),
                start[0].max(end[0]),
                start[1].max(end[1]),
            ],
            StrokeShape::Arc {
                center,
                radius,
                start_angle,
                sweep,
            } => {
                let tau = std::f32::consts::TAU;
                let (cx, cy) = (center[0], center[1]);
                // A whole circle (every safety ring): its box, without trigonometry.
                if sweep.abs() >= tau {
                    return [cx - radius, cy - radius, cx + radius, cy + radius];
                }
                // In f64: the one sine and cosine the wasm already has (f32's would add its own).
                let at = |a: f32| {
                    let (sin, cos) = f64::from(a).sin_cos();
                    [cx + radius * cos as f32, cy + radius * sin as f32]
                };
                let mut b = {
                    let (p, q) = (at(start_angle), at(start_angle + sweep));
                    [
                        p[0].min(q[0]),
                        p[1].min(q[1]),
                        p[0].max(q[0]),
                        p[1].max(q[1]),
                    ]
                };
                // The extreme points at 0, π/2, π, 3π/2 where the arc passes them.
                let axes = [[radius, 0.0], [0.0, radius], [-radius, 0.0], [0.0, -radius]];
                for (k, [dx, dy]) in axes.into_iter().enumerate() {
                    let axis = k as f32 * std::f32::consts::FRAC_PI_2;
                    // Angle from the start to this axis point, in the direction of travel.
                    let along = ((axis - start_angle) * sweep.signum()).rem_euclid(tau);
                    if along <= sweep.abs() {
                        let p = [cx + dx, cy + dy];
                        b = [
                            b[0].min(p[0]),
                            b[1].min(p[1]),
                            b[2].max(p[0]),
                            b[3].max(p[1]),
                        ];
                    }
                }
                b
            }
        }
    }
}

/// One stroked segment. Widths and dash lengths are in physical pixels; `s0` is the path length
/// (metres) at the segment's start, so dashes run on across joins.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StrokeInstance {
    /// Its centre line.
    pub shape: StrokeShape,
    /// Half its width (physical pixels).
    pub half_width_px: f32,
    /// Dash and gap lengths (pixels); 0 for a solid stroke.
    pub dash_px: f32,
    /// See [`StrokeInstance::dash_px`].
    pub gap_px: f32,
    /// The path length (metres) at the start of the shape, where its dashes take up.
    pub s0: f32,
    /// Its colour.
    pub color: Srgba,
}

/// The glyph a [`GlyphInstance`] draws.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Glyph {
    /// A filled aircraft (arrowhead) pointing along the heading: a start pose.
    Aircraft,
    /// The same outline, unfilled: a goal pose.
    AircraftOutline,
}

/// A glyph centred on a point and rotated to a heading; its size is in physical pixels, so it
/// reads the same at any zoom.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GlyphInstance {
    /// Which glyph.
    pub glyph: Glyph,
    /// Where it is centred (metres).
    pub center: [f32; 2],
    /// Radians counter-clockwise from +x.
    pub heading: f32,
    /// Length from nose to tail, in pixels.
    pub size_px: f32,
    /// Its colour.
    pub color: Srgba,
}

/// Everything one frame draws: instances of each primitive, grouped in layers drawn bottom to
/// top (within a layer: discs, then strokes, then glyphs). Reuse one `FrameData` across frames:
/// [`clear`] keeps the allocations.
///
/// [`clear`]: FrameData::clear
#[derive(Clone, Debug, Default)]
pub struct FrameData {
    /// The colour the frame is cleared to (`None`: left as it is).
    pub background: Option<Srgba>,
    /// Every disc, layer by layer.
    pub discs: Vec<DiscInstance>,
    /// Every stroke, layer by layer.
    pub strokes: Vec<StrokeInstance>,
    /// Every glyph, layer by layer.
    pub glyphs: Vec<GlyphInstance>,
    /// Start indices (discs, strokes, glyphs) of each layer after the first.
    layer_starts: Vec<[u32; 3]>,
}

/// Instance ranges of one layer: discs, strokes, glyphs.
pub type LayerRanges = [std::ops::Range<u32>; 3];

impl FrameData {
    /// Empties the frame, keeping its buffers.
    pub fn clear(&mut self) {
        self.background = None;
        self.discs.clear();
        self.strokes.clear();
        self.glyphs.clear();
        self.layer_starts.clear();
    }

    fn counts(&self) -> [u32; 3] {
        [self.discs.len(), self.strokes.len(), self.glyphs.len()].map(|n| n as u32)
    }

    /// Starts a new layer: everything pushed from now on is drawn above everything before.
    pub fn new_layer(&mut self) {
        let counts = self.counts();
        self.layer_starts.push(counts);
    }

    /// The instance ranges of each layer, bottom first.
    pub fn layers(&self) -> impl Iterator<Item = LayerRanges> + '_ {
        let starts = std::iter::once([0; 3]).chain(self.layer_starts.iter().copied());
        let ends = self
            .layer_starts
            .iter()
            .copied()
            .chain(std::iter::once(self.counts()));
        starts
            .zip(ends)
            .map(|(s, e)| [s[0]..e[0], s[1]..e[1], s[2]..e[2]])
    }

    /// How many draw calls the renderer issues for this frame: one per non-empty (layer,
    /// primitive) pair.
    pub fn draw_calls(&self) -> usize {
        self.layers()
            .map(|l| l.iter().filter(|r| !r.is_empty()).count())
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f32::consts::{FRAC_PI_2, PI, TAU};

    fn disc() -> DiscInstance {
        DiscInstance {
            center: [0.0, 0.0],
            radius: 1.0,
            stroke_px: 0.0,
            fill: Srgba::hex(0),
            stroke: Srgba::hex(0),
        }
    }

    fn line() -> StrokeInstance {
        StrokeInstance {
            shape: StrokeShape::Line {
                start: [0.0, 0.0],
                end: [1.0, 0.0],
            },
            half_width_px: 1.0,
            dash_px: 0.0,
            gap_px: 0.0,
            s0: 0.0,
            color: Srgba::hex(0),
        }
    }

    #[test]
    fn layers_partition_the_instances_in_push_order() {
        let mut f = FrameData::default();
        f.discs.push(disc());
        f.new_layer();
        f.strokes.extend([line(), line()]);
        f.new_layer();
        f.discs.push(disc());
        f.strokes.push(line());
        let layers: Vec<_> = f.layers().collect();
        assert_eq!(
            layers,
            vec![[0..1, 0..0, 0..0], [1..1, 0..2, 0..0], [1..2, 2..3, 0..0]]
        );
        assert_eq!(f.draw_calls(), 4);
    }

    #[test]
    fn draw_calls_do_not_grow_with_the_number_of_instances() {
        let mut f = FrameData::default();
        for n in [1, 10_000] {
            f.clear();
            f.discs.extend(std::iter::repeat_n(disc(), n));
            f.new_layer();
            f.strokes.extend(std::iter::repeat_n(line(), n));
            assert_eq!(f.draw_calls(), 2);
        }
    }

    fn arc(start_angle: f32, sweep: f32) -> StrokeShape {
        StrokeShape::Arc {
            center: [10.0, 20.0],
            radius: 2.0,
            start_angle,
            sweep,
        }
    }

    fn close(a: [f32; 4], b: [f32; 4]) -> bool {
        a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-5)
    }

    #[test]
    fn line_bounds_are_its_end_points() {
        let l = StrokeShape::Line {
            start: [3.0, -1.0],
            end: [-2.0, 4.0],
        };
        assert_eq!(l.bounds(), [-2.0, -1.0, 3.0, 4.0]);
    }

    #[test]
    fn arc_bounds_include_the_extreme_points_it_passes() {
        // A quarter from angle 0 to π/2 counter-clockwise: (12,20)…(10,22).
        assert!(close(
            arc(0.0, FRAC_PI_2).bounds(),
            [10.0, 20.0, 12.0, 22.0]
        ));
        // The same quarter flown clockwise from π/2 to 0 has the same bounds.
        assert!(close(
            arc(FRAC_PI_2, -FRAC_PI_2).bounds(),
            [10.0, 20.0, 12.0, 22.0]
        ));
        // Half a turn from -π/2 counter-clockwise passes angle 0: x reaches 12.
        assert!(close(
            arc(-FRAC_PI_2, PI).bounds(),
            [10.0, 18.0, 12.0, 22.0]
        ));
        // The same half clockwise passes π: x reaches 8.
        assert!(close(
            arc(-FRAC_PI_2, -PI).bounds(),
            [8.0, 18.0, 10.0, 22.0]
        ));
        // A full circle.
        assert!(close(arc(1.0, TAU).bounds(), [8.0, 18.0, 12.0, 22.0]));
    }
}
