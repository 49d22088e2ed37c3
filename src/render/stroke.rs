//! Thick strokes of lines and circular arcs (`shaders/stroke.wgsl`): paths, safety circles,
//! turn circles, the grid. Arcs are drawn analytically, so they stay exact at any zoom.

use super::{color_target, ColorSpace};
use crate::theme::Srgba;

/// The centre line of a stroke, in metres.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StrokeShape {
    Line {
        start: [f32; 2],
        end: [f32; 2],
    },
    /// From `start_angle` through `sweep` radians (positive: counter-clockwise); |sweep| ≥ 2π
    /// is the whole circle.
    Arc {
        center: [f32; 2],
        radius: f32,
        start_angle: f32,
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
                let at = |a: f32| [center[0] + radius * a.cos(), center[1] + radius * a.sin()];
                let mut b = {
                    let (p, q) = (at(start_angle), at(start_angle + sweep));
                    [
                        p[0].min(q[0]),
                        p[1].min(q[1]),
                        p[0].max(q[0]),
                        p[1].max(q[1]),
                    ]
                };
                let tau = std::f32::consts::TAU;
                for k in 0..4 {
                    let axis = k as f32 * std::f32::consts::FRAC_PI_2;
                    // Angle from the start to this axis point, in the direction of travel.
                    let along = ((axis - start_angle) * sweep.signum()).rem_euclid(tau);
                    if sweep.abs() >= tau || along <= sweep.abs() {
                        let p = at(axis);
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
    pub shape: StrokeShape,
    pub half_width_px: f32,
    /// Dash and gap lengths (pixels); 0 for a solid stroke.
    pub dash_px: f32,
    pub gap_px: f32,
    pub s0: f32,
    pub color: Srgba,
}

/// GPU layout; matches `struct Instance` in `stroke.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct GpuStroke {
    p0: [f32; 2],
    p1: [f32; 2],
    shape: [f32; 2],
    bounds: [f32; 4],
    style: [f32; 4],
    color: [f32; 4],
}

impl GpuStroke {
    fn new(s: &StrokeInstance, colors: ColorSpace) -> Self {
        let (p0, p1, shape) = match s.shape {
            StrokeShape::Line { start, end } => (start, end, [0.0, 0.0]),
            StrokeShape::Arc {
                center,
                radius,
                start_angle,
                sweep,
            } => (center, [radius, start_angle], [sweep, 1.0]),
        };
        Self {
            p0,
            p1,
            shape,
            bounds: s.shape.bounds(),
            style: [s.half_width_px, s.dash_px, s.gap_px, s.s0],
            color: colors.convert(s.color),
        }
    }
}

const ATTRIBUTES: [wgpu::VertexAttribute; 6] = wgpu::vertex_attr_array![
    0 => Float32x2, 1 => Float32x2, 2 => Float32x2, 3 => Float32x4, 4 => Float32x4, 5 => Float32x4
];

pub(super) struct StrokePipeline {
    pipeline: wgpu::RenderPipeline,
    instances: super::InstanceBuffer<GpuStroke>,
}

impl StrokePipeline {
    pub(super) fn new(
        device: &wgpu::Device,
        layout: &wgpu::PipelineLayout,
        format: wgpu::TextureFormat,
    ) -> Self {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("stroke.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("../../shaders/stroke.wgsl").into()),
        });
        let pipeline = super::instanced_pipeline(
            device,
            layout,
            &module,
            "veer strokes",
            wgpu::VertexBufferLayout {
                array_stride: std::mem::size_of::<GpuStroke>() as u64,
                step_mode: wgpu::VertexStepMode::Instance,
                attributes: &ATTRIBUTES,
            },
            color_target(format),
        );
        Self {
            pipeline,
            instances: super::InstanceBuffer::new(device, "veer stroke instances"),
        }
    }

    pub(super) fn upload(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        colors: ColorSpace,
        strokes: &[StrokeInstance],
    ) {
        self.instances.upload(
            device,
            queue,
            strokes.iter().map(|s| GpuStroke::new(s, colors)),
        );
    }

    pub(super) fn draw(
        &self,
        pass: &mut wgpu::RenderPass<'_>,
        range: std::ops::Range<u32>,
    ) -> bool {
        self.instances.draw(pass, &self.pipeline, range)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f32::consts::{FRAC_PI_2, PI, TAU};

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
