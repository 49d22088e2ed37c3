//! A GPU without a window (native only): pixel tests and image export on any Vulkan driver,
//! Mesa's software lavapipe included (`mesa-vulkan-drivers`; what CI uses).

/// An open device with no surface.
pub struct Headless {
    /// The device.
    pub device: wgpu::Device,
    /// Its queue.
    pub queue: wgpu::Queue,
    /// Which adapter it is (lavapipe in CI).
    pub info: wgpu::AdapterInfo,
}

/// Why no headless GPU could be opened.
#[derive(Debug, thiserror::Error)]
pub enum HeadlessError {
    #[error(
        "no Vulkan adapter found ({0}); install Mesa's software driver with \
         `apt-get install mesa-vulkan-drivers` (cargo xtask setup does)"
    )]
    /// No adapter of the backends asked for.
    Adapter(#[from] wgpu::RequestAdapterError),
    /// The adapter refused the device.
    #[error("the graphics device could not be opened: {0}")]
    Device(#[from] wgpu::RequestDeviceError),
}

/// Opens the first adapter of the backends in `WGPU_BACKEND` (default: Vulkan), asking only for
/// what WebGL2 guarantees so that native tests exercise the browser's limits.
pub async fn open() -> Result<Headless, HeadlessError> {
    let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
    desc.backends = wgpu::Backends::from_env().unwrap_or(wgpu::Backends::VULKAN);
    let instance = wgpu::Instance::new(desc);
    let adapter = instance
        .request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::default(),
            force_fallback_adapter: false,
            compatible_surface: None,
            apply_limit_buckets: false,
        })
        .await?;
    let (device, queue) = adapter
        .request_device(&wgpu::DeviceDescriptor {
            label: Some("veer headless"),
            required_limits: wgpu::Limits::downlevel_webgl2_defaults()
                .using_resolution(adapter.limits()),
            ..Default::default()
        })
        .await?;
    Ok(Headless {
        device,
        queue,
        info: adapter.get_info(),
    })
}
