//! Thick strokes of lines and circular arcs (`shaders/stroke.wgsl`): paths, safety circles,
//! turn circles, the grid. Arcs are drawn analytically, so they stay exact at any zoom.

use super::{ColorSpace, Primitive};
use veer_picture::draw::{StrokeInstance, StrokeShape};

/// GPU layout; matches `struct Instance` in `stroke.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
pub(super) struct GpuStroke {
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

pub(super) fn primitive(
    device: &wgpu::Device,
    layout: &wgpu::PipelineLayout,
    format: wgpu::TextureFormat,
) -> Primitive<GpuStroke> {
    let source = super::shader!("stroke.wgsl");
    Primitive::new(device, layout, format, "veer strokes", source, &ATTRIBUTES)
}

pub(super) fn gpu(s: &StrokeInstance, colors: ColorSpace) -> GpuStroke {
    GpuStroke::new(s, colors)
}
