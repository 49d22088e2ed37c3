//! Reading rendered pixels back to the CPU: for pixel tests and (later) PNG export.
//!
//! Natively we block on the device. In the browser a buffer mapping completes only after the JS
//! event loop turns (WebGL sync objects signal then), so we poll without blocking and yield to
//! the event loop in between.

use std::sync::{Arc, Mutex};

/// An offscreen RGBA8 image that can be rendered into and read back.
pub struct OffscreenTarget {
    /// The texture drawn into.
    pub texture: wgpu::Texture,
    /// Its view, the render pass's target.
    pub view: wgpu::TextureView,
    /// Its width, pixels.
    pub width: u32,
    /// Its height, pixels.
    pub height: u32,
}

/// wgpu requires rows of a texture-to-buffer copy to be 256-byte aligned.
fn padded_row_bytes(width: u32) -> u32 {
    let unpadded = width * 4;
    unpadded.div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT
}

impl OffscreenTarget {
    /// The texture's format (8-bit RGBA, not sRGB-encoded: the shaders write display values).
    pub const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

    /// A `width` × `height` target on `device`.
    pub fn new(device: &wgpu::Device, width: u32, height: u32) -> Self {
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("veer offscreen"),
            size: wgpu::Extent3d {
                width,
                height,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: Self::FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        let view = texture.create_view(&Default::default());
        Self {
            texture,
            view,
            width,
            height,
        }
    }

    /// Copies the texture to the CPU: tightly packed RGBA8 rows, top row first.
    pub async fn read_rgba(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
    ) -> Result<Vec<u8>, ReadbackError> {
        let row = padded_row_bytes(self.width);
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("veer readback"),
            size: u64::from(row) * u64::from(self.height),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        let mut encoder = device.create_command_encoder(&Default::default());
        encoder.copy_texture_to_buffer(
            self.texture.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &buffer,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(row),
                    rows_per_image: Some(self.height),
                },
            },
            wgpu::Extent3d {
                width: self.width,
                height: self.height,
                depth_or_array_layers: 1,
            },
        );
        queue.submit([encoder.finish()]);

        type Outcome = Option<Result<(), wgpu::BufferAsyncError>>;
        let done: Arc<Mutex<Outcome>> = Arc::new(Mutex::new(None));
        let signal = done.clone();
        buffer.map_async(wgpu::MapMode::Read, .., move |r| {
            if let Ok(mut slot) = signal.lock() {
                *slot = Some(r);
            }
        });
        let take = || done.lock().ok().and_then(|mut slot| slot.take());
        // Natively, waiting on the device completes the mapping (poll errors surface as a
        // failed mapping).
        #[cfg(not(target_arch = "wasm32"))]
        let result = {
            let _ = device.poll(wgpu::PollType::wait_indefinitely());
            take().ok_or(ReadbackError::MapFailed)?
        };
        // In the browser the callback runs only after the event loop turns.
        #[cfg(target_arch = "wasm32")]
        let result = loop {
            let _ = device.poll(wgpu::PollType::Poll);
            if let Some(r) = take() {
                break r;
            }
            yield_to_event_loop().await;
        };
        result.map_err(|_| ReadbackError::MapFailed)?;

        let mapped = buffer
            .get_mapped_range(..)
            .map_err(|e| ReadbackError::MapRange(e.to_string()))?;
        let mut pixels = Vec::with_capacity((self.width * self.height * 4) as usize);
        for y in 0..self.height as usize {
            let start = y * row as usize;
            pixels.extend_from_slice(&mapped[start..start + self.width as usize * 4]);
        }
        drop(mapped);
        buffer.unmap();
        Ok(pixels)
    }
}

/// Why pixels could not be read back.
#[derive(Debug, thiserror::Error)]
pub enum ReadbackError {
    /// The buffer could not be mapped.
    #[error("mapping the readback buffer failed (device lost?)")]
    MapFailed,
    /// The mapped buffer could not be read (the browser's message).
    #[error("the mapped readback buffer could not be viewed: {0}")]
    MapRange(String),
}

/// Resolves after a zero-delay `setTimeout`, letting the browser run its pending callbacks.
#[cfg(target_arch = "wasm32")]
async fn yield_to_event_loop() {
    use wasm_bindgen::JsCast;
    let promise = js_sys::Promise::new(&mut |resolve, _reject| {
        let global = js_sys::global();
        let set_timeout = js_sys::Reflect::get(&global, &"setTimeout".into())
            .ok()
            .and_then(|f| f.dyn_into::<js_sys::Function>().ok());
        match set_timeout {
            Some(f) => {
                let _ = f.call2(&global, &resolve, &0.into());
            }
            None => {
                let _ = resolve.call0(&wasm_bindgen::JsValue::UNDEFINED);
            }
        }
    });
    let _ = wasm_bindgen_futures::JsFuture::from(promise).await;
}
