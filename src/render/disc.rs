//! Discs with an optional edge ring (`shaders/disc.wgsl`): obstacles, markers, highlights.

use super::{color_target, ColorSpace, InstanceBuffer};
use crate::draw::DiscInstance;

/// GPU layout of a [`DiscInstance`]; matches `struct Instance` in `disc.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct GpuDisc {
    center: [f32; 2],
    radius: f32,
    stroke_px: f32,
    fill: [f32; 4],
    stroke: [f32; 4],
}

const ATTRIBUTES: [wgpu::VertexAttribute; 5] = wgpu::vertex_attr_array![
    0 => Float32x2, 1 => Float32, 2 => Float32, 3 => Float32x4, 4 => Float32x4
];

pub(super) struct DiscPipeline {
    pipeline: wgpu::RenderPipeline,
    instances: InstanceBuffer<GpuDisc>,
}

impl DiscPipeline {
    pub(super) fn new(
        device: &wgpu::Device,
        layout: &wgpu::PipelineLayout,
        format: wgpu::TextureFormat,
    ) -> Self {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("disc.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("../../shaders/disc.wgsl").into()),
        });
        let pipeline = super::instanced_pipeline(
            device,
            layout,
            &module,
            "veer discs",
            wgpu::VertexBufferLayout {
                array_stride: std::mem::size_of::<GpuDisc>() as u64,
                step_mode: wgpu::VertexStepMode::Instance,
                attributes: &ATTRIBUTES,
            },
            color_target(format),
        );
        Self {
            pipeline,
            instances: InstanceBuffer::new(device, "veer disc instances"),
        }
    }

    pub(super) fn upload(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        colors: ColorSpace,
        discs: &[DiscInstance],
    ) {
        self.instances.upload(
            device,
            queue,
            discs.iter().map(|d| GpuDisc {
                center: d.center,
                radius: d.radius,
                stroke_px: d.stroke_px,
                fill: colors.convert(d.fill),
                stroke: colors.convert(d.stroke),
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
