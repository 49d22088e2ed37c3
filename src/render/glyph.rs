//! Aircraft glyphs for poses (`shaders/glyph.wgsl`).

use super::{color_target, ColorSpace, InstanceBuffer};
use crate::draw::{Glyph, GlyphInstance};

/// GPU layout; matches `struct Instance` in `glyph.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct GpuGlyph {
    center: [f32; 2],
    params: [f32; 4],
    color: [f32; 4],
}

const ATTRIBUTES: [wgpu::VertexAttribute; 3] =
    wgpu::vertex_attr_array![0 => Float32x2, 1 => Float32x4, 2 => Float32x4];

pub(super) struct GlyphPipeline {
    pipeline: wgpu::RenderPipeline,
    instances: InstanceBuffer<GpuGlyph>,
}

impl GlyphPipeline {
    pub(super) fn new(
        device: &wgpu::Device,
        layout: &wgpu::PipelineLayout,
        format: wgpu::TextureFormat,
    ) -> Self {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("glyph.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("../../shaders/glyph.wgsl").into()),
        });
        let pipeline = super::instanced_pipeline(
            device,
            layout,
            &module,
            "veer glyphs",
            wgpu::VertexBufferLayout {
                array_stride: std::mem::size_of::<GpuGlyph>() as u64,
                step_mode: wgpu::VertexStepMode::Instance,
                attributes: &ATTRIBUTES,
            },
            color_target(format),
        );
        Self {
            pipeline,
            instances: InstanceBuffer::new(device, "veer glyph instances"),
        }
    }

    pub(super) fn upload(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        colors: ColorSpace,
        glyphs: &[GlyphInstance],
    ) {
        self.instances.upload(
            device,
            queue,
            glyphs.iter().map(|g| GpuGlyph {
                center: g.center,
                params: [
                    g.heading,
                    g.size_px,
                    f32::from(u8::from(g.glyph == Glyph::AircraftOutline)),
                    0.0,
                ],
                color: colors.convert(g.color),
            }),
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
