//! Discs with an optional edge ring (`shaders/disc.wgsl`): obstacles, markers, highlights.

use super::{ColorSpace, Primitive};
use veer_picture::draw::DiscInstance;

/// GPU layout of a [`DiscInstance`]; matches `struct Instance` in `disc.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
pub(super) struct GpuDisc {
    center: [f32; 2],
    radius: f32,
    stroke_px: f32,
    fill: [f32; 4],
    stroke: [f32; 4],
}

const ATTRIBUTES: [wgpu::VertexAttribute; 5] = wgpu::vertex_attr_array![
    0 => Float32x2, 1 => Float32, 2 => Float32, 3 => Float32x4, 4 => Float32x4
];

pub(super) fn primitive(
    device: &wgpu::Device,
    layout: &wgpu::PipelineLayout,
    format: wgpu::TextureFormat,
) -> Primitive<GpuDisc> {
    let source = super::shader!("disc.wgsl");
    Primitive::new(device, layout, format, "veer discs", source, &ATTRIBUTES)
}

pub(super) fn gpu(d: &DiscInstance, colors: ColorSpace) -> GpuDisc {
    GpuDisc {
        center: d.center,
        radius: d.radius,
        stroke_px: d.stroke_px,
        fill: colors.convert(d.fill),
        stroke: colors.convert(d.stroke),
    }
}
