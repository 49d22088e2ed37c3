//! Discs with an optional edge ring (`shaders/disc.wgsl`): obstacles, safety circles, markers.

use super::{color_target, ColorSpace};
use crate::theme::Srgba;

/// One disc: centre and radius in metres, ring width in physical pixels (0 for none).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DiscInstance {
    pub center: [f32; 2],
    pub radius: f32,
    pub stroke_px: f32,
    pub fill: Srgba,
    pub stroke: Srgba,
}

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
    instances: wgpu::Buffer,
    capacity: usize,
    count: u32,
    staging: Vec<GpuDisc>,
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
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("veer discs"),
            layout: Some(layout),
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs_main"),
                compilation_options: Default::default(),
                buffers: &[Some(wgpu::VertexBufferLayout {
                    array_stride: std::mem::size_of::<GpuDisc>() as u64,
                    step_mode: wgpu::VertexStepMode::Instance,
                    attributes: &ATTRIBUTES,
                })],
            },
            primitive: wgpu::PrimitiveState {
                topology: wgpu::PrimitiveTopology::TriangleStrip,
                ..Default::default()
            },
            depth_stencil: None,
            multisample: wgpu::MultisampleState::default(),
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some("fs_main"),
                compilation_options: Default::default(),
                targets: &[Some(color_target(format))],
            }),
            multiview_mask: None,
            cache: None,
        });
        let capacity = 64;
        Self {
            instances: Self::buffer(device, capacity),
            pipeline,
            capacity,
            count: 0,
            staging: Vec::with_capacity(capacity),
        }
    }

    fn buffer(device: &wgpu::Device, capacity: usize) -> wgpu::Buffer {
        device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("veer disc instances"),
            size: (capacity * std::mem::size_of::<GpuDisc>()) as u64,
            usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        })
    }

    /// Writes this frame's discs, growing the buffer (doubling) only when they do not fit.
    pub(super) fn upload(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        colors: ColorSpace,
        discs: &[DiscInstance],
    ) {
        self.staging.clear();
        self.staging.extend(discs.iter().map(|d| GpuDisc {
            center: d.center,
            radius: d.radius,
            stroke_px: d.stroke_px,
            fill: colors.convert(d.fill),
            stroke: colors.convert(d.stroke),
        }));
        if self.staging.len() > self.capacity {
            self.capacity = self.staging.len().next_power_of_two();
            self.instances = Self::buffer(device, self.capacity);
        }
        if !self.staging.is_empty() {
            queue.write_buffer(&self.instances, 0, bytemuck::cast_slice(&self.staging));
        }
        self.count = self.staging.len() as u32;
    }

    pub(super) fn draw(&self, pass: &mut wgpu::RenderPass<'_>) {
        if self.count == 0 {
            return;
        }
        pass.set_pipeline(&self.pipeline);
        pass.set_vertex_buffer(0, self.instances.slice(..));
        pass.draw(0..4, 0..self.count);
    }
}
