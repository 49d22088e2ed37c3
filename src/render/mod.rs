//! Drawing with wgpu, split as in rerun's re_renderer: a long-lived [`Renderer`] owns the
//! pipelines and GPU buffers; the caller hands it a fresh [`FrameData`] (what to draw) each frame.
//!
//! Every primitive has its own file and one instanced draw call, so the number of draw calls per
//! frame does not grow with the number of things drawn. Per-instance data travels in vertex
//! buffers (WebGL2 has no storage buffers).

mod disc;
pub mod readback;

pub use disc::DiscInstance;

use crate::theme::Srgba;

/// The camera: which world point is at the viewport centre and how many physical pixels a metre
/// spans. World y points up, as in the scenario format.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    pub center: [f32; 2],
    pub pixels_per_metre: f32,
    /// Viewport size in physical pixels.
    pub viewport_px: [u32; 2],
}

/// Uniforms shared by every shader in `shaders/`; layout matches `struct Globals` there.
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct Globals {
    center: [f32; 2],
    pixels_per_metre: f32,
    _pad0: f32,
    viewport_px: [f32; 2],
    _pad1: [f32; 2],
}

impl From<View> for Globals {
    fn from(v: View) -> Self {
        Self {
            center: v.center,
            pixels_per_metre: v.pixels_per_metre,
            _pad0: 0.0,
            viewport_px: [v.viewport_px[0] as f32, v.viewport_px[1] as f32],
            _pad1: [0.0; 2],
        }
    }
}

/// Everything one frame draws, in painter's order by primitive.
#[derive(Clone, Debug, Default)]
pub struct FrameData {
    pub background: Option<Srgba>,
    pub discs: Vec<DiscInstance>,
}

/// Converts theme colours into what the render target stores.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ColorSpace {
    srgb_target: bool,
}

impl ColorSpace {
    pub(crate) fn convert(self, c: Srgba) -> [f32; 4] {
        if self.srgb_target {
            c.to_linear()
        } else {
            c.to_unorm()
        }
    }
}

/// Long-lived GPU state: pipelines, the globals uniform, and growable instance buffers.
pub struct Renderer {
    format: wgpu::TextureFormat,
    globals: wgpu::Buffer,
    globals_bind_group: wgpu::BindGroup,
    disc: disc::DiscPipeline,
}

impl Renderer {
    /// Builds every pipeline for targets of `format`.
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat) -> Self {
        let globals = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("veer globals"),
            size: std::mem::size_of::<Globals>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let globals_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("veer globals layout"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            }],
        });
        let globals_bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("veer globals"),
            layout: &globals_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: globals.as_entire_binding(),
            }],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("veer pipeline layout"),
            bind_group_layouts: &[Some(&globals_layout)],
            immediate_size: 0,
        });
        Self {
            format,
            globals,
            globals_bind_group,
            disc: disc::DiscPipeline::new(device, &layout, format),
        }
    }

    /// The target format the pipelines were built for.
    pub fn format(&self) -> wgpu::TextureFormat {
        self.format
    }

    fn color_space(&self) -> ColorSpace {
        ColorSpace {
            srgb_target: self.format.is_srgb(),
        }
    }

    /// Records one frame into `target` (a view of a texture of [`Self::format`]).
    pub fn render(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        target: &wgpu::TextureView,
        view: View,
        frame: &FrameData,
    ) -> wgpu::CommandBuffer {
        let colors = self.color_space();
        queue.write_buffer(&self.globals, 0, bytemuck::bytes_of(&Globals::from(view)));
        self.disc.upload(device, queue, colors, &frame.discs);

        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("veer frame"),
        });
        {
            let clear = frame.background.map_or(wgpu::Color::TRANSPARENT, |c| {
                let [r, g, b, a] = colors.convert(c).map(f64::from);
                wgpu::Color { r, g, b, a }
            });
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("veer scene"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: target,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(clear),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: None,
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_bind_group(0, &self.globals_bind_group, &[]);
            self.disc.draw(&mut pass);
        }
        encoder.finish()
    }
}

/// Blend state for the premultiplied colours the shaders output.
pub(crate) fn color_target(format: wgpu::TextureFormat) -> wgpu::ColorTargetState {
    wgpu::ColorTargetState {
        format,
        blend: Some(wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING),
        write_mask: wgpu::ColorWrites::ALL,
    }
}
