//! Aircraft glyphs for poses (`shaders/glyph.wgsl`).

use super::{ColorSpace, Primitive};
use veer_picture::draw::{Glyph, GlyphInstance};

/// GPU layout; matches `struct Instance` in `glyph.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
pub(super) struct GpuGlyph {
    center: [f32; 2],
    params: [f32; 4],
    color: [f32; 4],
}

const ATTRIBUTES: [wgpu::VertexAttribute; 3] =
    wgpu::vertex_attr_array![0 => Float32x2, 1 => Float32x4, 2 => Float32x4];

pub(super) fn primitive(
    device: &wgpu::Device,
    layout: &wgpu::PipelineLayout,
    format: wgpu::TextureFormat,
) -> Primitive<GpuGlyph> {
    let source = super::shader!("glyph.wgsl");
    Primitive::new(device, layout, format, "veer glyphs", source, &ATTRIBUTES)
}

pub(super) fn gpu(g: &GlyphInstance, colors: ColorSpace) -> GpuGlyph {
    let outline = f32::from(u8::from(g.glyph == Glyph::AircraftOutline));
    GpuGlyph {
        center: g.center,
        params: [g.heading, g.size_px, outline, 0.0],
        color: colors.convert(g.color),
    }
}
