#![warn(missing_docs)]
//! Drawing with wgpu, split as in rerun's re_renderer: a long-lived [`Renderer`] owns the
//! pipelines and GPU buffers; the caller hands it a [`FrameData`] (what to draw) each frame.
//!
//! Every primitive has its own file and shader, drawn as instanced quads with per-instance data
//! in vertex buffers (WebGL2 has no storage buffers). A frame is a fixed, small number of
//! layers; each layer costs at most one draw call per primitive, so the number of draw calls does
//! not grow with the number of obstacles or segments.

mod disc;
mod glyph;
#[cfg(not(target_arch = "wasm32"))]
pub mod headless;
pub mod readback;
mod stroke;
// `veer png`: the figure rendered on a headless GPU.
#[cfg(not(target_arch = "wasm32"))]
pub mod raster;

use veer_picture::draw::{FrameData, View};
use veer_picture::theme::Srgba;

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
    disc: Primitive<disc::GpuDisc>,
    stroke: Primitive<stroke::GpuStroke>,
    glyph: Primitive<glyph::GpuGlyph>,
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
            disc: disc::primitive(device, &layout, format),
            stroke: stroke::primitive(device, &layout, format),
            glyph: glyph::primitive(device, &layout, format),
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
        let discs = frame.discs.iter().map(|d| disc::gpu(d, colors));
        self.disc.upload(device, queue, discs);
        let strokes = frame.strokes.iter().map(|s| stroke::gpu(s, colors));
        self.stroke.upload(device, queue, strokes);
        let glyphs = frame.glyphs.iter().map(|g| glyph::gpu(g, colors));
        self.glyph.upload(device, queue, glyphs);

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
            for [discs, strokes, glyphs] in frame.layers() {
                self.disc.draw(&mut pass, discs);
                self.stroke.draw(&mut pass, strokes);
                self.glyph.draw(&mut pass, glyphs);
            }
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

/// `shaders/globals.wgsl` followed by `shaders/$name`, at compile time (WGSL has no includes).
macro_rules! shader {
    ($name:literal) => {
        concat!(
            include_str!("../../../shaders/globals.wgsl"),
            "\n",
            include_str!(concat!("../../../shaders/", $name))
        )
    };
}
pub(crate) use shader;

/// One primitive's pipeline and instance buffer: a 4-vertex triangle strip per instance, drawn
/// by `vs_main` / `fs_main` of `source` (see [`shader!`]).
pub(crate) struct Primitive<T: bytemuck::Pod> {
    pipeline: wgpu::RenderPipeline,
    instances: InstanceBuffer<T>,
}

impl<T: bytemuck::Pod> Primitive<T> {
    pub(crate) fn new(
        device: &wgpu::Device,
        layout: &wgpu::PipelineLayout,
        format: wgpu::TextureFormat,
        label: &'static str,
        source: &'static str,
        attributes: &[wgpu::VertexAttribute],
    ) -> Self {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some(label),
            source: wgpu::ShaderSource::Wgsl(source.into()),
        });
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some(label),
            layout: Some(layout),
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs_main"),
                compilation_options: Default::default(),
                buffers: &[Some(wgpu::VertexBufferLayout {
                    array_stride: std::mem::size_of::<T>() as u64,
                    step_mode: wgpu::VertexStepMode::Instance,
                    attributes,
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
        Self {
            pipeline,
            instances: InstanceBuffer::new(device, label),
        }
    }

    /// Writes this frame's instances.
    pub(crate) fn upload(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        items: impl Iterator<Item = T>,
    ) {
        self.instances.upload(device, queue, items);
    }

    /// Draws instances `range`; false (and no draw call) when it is empty.
    pub(crate) fn draw(
        &self,
        pass: &mut wgpu::RenderPass<'_>,
        range: std::ops::Range<u32>,
    ) -> bool {
        self.instances.draw(pass, &self.pipeline, range)
    }
}

/// A vertex buffer of per-instance data that grows (doubling) only when a frame needs more, with
/// a CPU staging vector reused across frames.
pub(crate) struct InstanceBuffer<T: bytemuck::Pod> {
    label: &'static str,
    buffer: wgpu::Buffer,
    capacity: usize,
    staging: Vec<T>,
}

impl<T: bytemuck::Pod> InstanceBuffer<T> {
    const INITIAL: usize = 64;

    pub(crate) fn new(device: &wgpu::Device, label: &'static str) -> Self {
        Self {
            label,
            buffer: Self::allocate(device, label, Self::INITIAL),
            capacity: Self::INITIAL,
            staging: Vec::with_capacity(Self::INITIAL),
        }
    }

    fn allocate(device: &wgpu::Device, label: &str, capacity: usize) -> wgpu::Buffer {
        device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size: (capacity * std::mem::size_of::<T>()) as u64,
            usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        })
    }

    pub(crate) fn upload(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        items: impl Iterator<Item = T>,
    ) {
        self.staging.clear();
        self.staging.extend(items);
        if self.staging.len() > self.capacity {
            self.capacity = self.staging.len().next_power_of_two();
            self.buffer = Self::allocate(device, self.label, self.capacity);
        }
        if !self.staging.is_empty() {
            queue.write_buffer(&self.buffer, 0, bytemuck::cast_slice(&self.staging));
        }
    }

    /// Draws instances `range` with `pipeline`; false (and no draw call) when it is empty.
    pub(crate) fn draw(
        &self,
        pass: &mut wgpu::RenderPass<'_>,
        pipeline: &wgpu::RenderPipeline,
        range: std::ops::Range<u32>,
    ) -> bool {
        if range.is_empty() || range.end as usize > self.staging.len() {
            return false;
        }
        pass.set_pipeline(pipeline);
        pass.set_vertex_buffer(0, self.buffer.slice(..));
        pass.draw(0..4, range);
        true
    }
}
