//! Choosing the backend and opening the GPU: WebGPU where the browser really offers an adapter,
//! otherwise WebGL2. Decided before the surface exists, because a canvas keeps the first
//! context type it hands out.

use web_sys::HtmlCanvasElement;

/// The graphics API veer ended up on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Backend {
    WebGpu,
    WebGl2,
}

impl Backend {
    /// The name shown in the page.
    pub fn label(self) -> &'static str {
        match self {
            Backend::WebGpu => "WebGPU",
            Backend::WebGl2 => "WebGL2",
        }
    }
}

/// Which backends [`open`] may use.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Allow {
    /// WebGPU when available, else WebGL2 (the app).
    Any,
    /// Only WebGPU (tests).
    WebGpu,
    /// Only WebGL2 (tests).
    WebGl2,
}

impl Allow {
    fn backends(self) -> wgpu::Backends {
        match self {
            Allow::Any => wgpu::Backends::BROWSER_WEBGPU | wgpu::Backends::GL,
            Allow::WebGpu => wgpu::Backends::BROWSER_WEBGPU,
            Allow::WebGl2 => wgpu::Backends::GL,
        }
    }
}

/// Why the GPU could not be opened; the message is shown in the page as is.
#[derive(Debug, thiserror::Error)]
pub enum GpuError {
    #[error("this browser offers neither WebGPU nor WebGL2 (or refused GPU access): {0}")]
    Surface(#[from] wgpu::CreateSurfaceError),
    #[error("no graphics adapter is available for WebGPU or WebGL2: {0}")]
    Adapter(#[from] wgpu::RequestAdapterError),
    #[error("the graphics device could not be opened: {0}")]
    Device(#[from] wgpu::RequestDeviceError),
    #[error(
        "this build of veer has none of the backends asked for (WebGL2 needs the `webgl` feature)"
    )]
    NoBackend,
}

/// An open GPU with a surface on the page's canvas.
pub struct Gpu {
    pub surface: wgpu::Surface<'static>,
    pub adapter: wgpu::Adapter,
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
    pub config: wgpu::SurfaceConfiguration,
    pub backend: Backend,
    /// The canvas, whose backing store follows the surface's size.
    canvas: HtmlCanvasElement,
}

/// Opens the GPU for `canvas` with a `width`×`height` (physical pixels) surface.
pub async fn open(
    canvas: &HtmlCanvasElement,
    allow: Allow,
    width: u32,
    height: u32,
) -> Result<Gpu, GpuError> {
    let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
    desc.backends = allow.backends() & wgpu::Instance::enabled_backend_features();
    if desc.backends.is_empty() {
        return Err(GpuError::NoBackend);
    }
    // Asks the browser for a real WebGPU adapter; drops WebGPU from the set if there is none.
    let instance = wgpu::util::new_instance_with_webgpu_detection(desc).await;
    let surface = instance.create_surface(wgpu::SurfaceTarget::Canvas(canvas.clone()))?;
    let adapter = instance
        .request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::default(),
            force_fallback_adapter: false,
            compatible_surface: Some(&surface),
            apply_limit_buckets: false,
        })
        .await?;
    let backend = match adapter.get_info().backend {
        wgpu::Backend::BrowserWebGpu => Backend::WebGpu,
        _ => Backend::WebGl2,
    };
    // Ask only for what WebGL2 guarantees, at the adapter's texture sizes, so both backends run
    // the same code.
    let limits = wgpu::Limits::downlevel_webgl2_defaults().using_resolution(adapter.limits());
    let (device, queue) = adapter
        .request_device(&wgpu::DeviceDescriptor {
            label: Some("veer"),
            required_features: wgpu::Features::empty(),
            required_limits: limits,
            ..Default::default()
        })
        .await?;
    // wgpu's default handler panics, and the release build's panics carry no message: show the
    // error in the page instead.
    device.on_uncaptured_error(std::sync::Arc::new(|e: wgpu::Error| {
        super::panic::show_error(&format!("veer's graphics failed: {e}"));
    }));

    let caps = surface.get_capabilities(&adapter);
    // Prefer a non-sRGB format: blending then happens in sRGB space, as the page's CSS does,
    // and the same bytes come out on WebGPU and WebGL2.
    let format = caps
        .formats
        .iter()
        .copied()
        .find(|f| !f.is_srgb())
        .or_else(|| caps.formats.first().copied())
        .unwrap_or(wgpu::TextureFormat::Rgba8Unorm);
    let config = wgpu::SurfaceConfiguration {
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
        format,
        width: width.max(1),
        height: height.max(1),
        present_mode: wgpu::PresentMode::Fifo,
        desired_maximum_frame_latency: 2,
        alpha_mode: caps
            .alpha_modes
            .first()
            .copied()
            .unwrap_or(wgpu::CompositeAlphaMode::Auto),
        view_formats: vec![],
        color_space: Default::default(),
    };
    surface.configure(&device, &config);
    Ok(Gpu {
        canvas: canvas.clone(),
        surface,
        adapter,
        device,
        queue,
        config,
        backend,
    })
}

impl Gpu {
    /// Resizes the surface (physical pixels), clamped to 1..=the device's texture limit.
    pub fn resize(&mut self, width: u32, height: u32) {
        let max = self.device.limits().max_texture_dimension_2d;
        self.config.width = width.clamp(1, max);
        self.config.height = height.clamp(1, max);
        self.canvas.set_width(self.config.width);
        self.canvas.set_height(self.config.height);
        self.surface.configure(&self.device, &self.config);
    }
}
