//! `veer png`: the figure as an image (native only). The scene the page draws, for the view
//! `veer svg` shows (`svg::camera`), rendered by the same renderer on a headless GPU (any Vulkan
//! driver; Mesa's lavapipe without a GPU) at `scale` pixels per figure pixel and encoded with the
//! `png` crate. Text (grid labels) is the page's, not the renderer's: for a labelled figure use
//! the page's Export PNG or `veer svg`.

use crate::headless::{self, HeadlessError};
use crate::readback::{OffscreenTarget, ReadbackError};
use crate::Renderer;
use veer_formats::scenario::Scenario;
use veer_formats::scenario::ScenarioError;
use veer_picture::scene::{self, Options, Scene};
use veer_picture::svg::{self, SvgOptions};

/// The scales `veer png` draws at (pixels per figure pixel).
pub const SCALES: [u32; 3] = [1, 2, 4];

/// Why no image was made.
#[derive(Debug, thiserror::Error)]
pub enum RasterError {
    /// The scenario is not valid.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// A scale other than [`SCALES`].
    #[error("the scale must be 1, 2 or 4, not {0}")]
    Scale(u32),
    /// The image is larger than the GPU's textures.
    #[error("{width} × {height} px is more than the GPU draws ({max} px a side); choose a smaller size or scale")]
    TooLarge {
        /// The image's width, pixels.
        width: u32,
        /// Its height, pixels.
        height: u32,
        /// The GPU's largest texture side, pixels.
        max: u32,
    },
    /// No headless GPU.
    #[error(transparent)]
    Gpu(#[from] HeadlessError),
    /// The pixels could not be read back.
    #[error("reading the image back: {0}")]
    Readback(#[from] ReadbackError),
    /// The PNG encoder failed.
    #[error("encoding the PNG: {0}")]
    Encode(#[from] png::EncodingError),
}

/// The PNG of `scenario` (planned as the page draws it: the first answer, and over it the
/// shortest paths as the chosen ones, as [`svg::figure_for`]) with `options`' layers, view and size,
/// at `scale` (1, 2 or 4) pixels per figure pixel.
pub fn png_for(
    scenario: &Scenario,
    options: &SvgOptions,
    scale: u32,
) -> Result<Vec<u8>, RasterError> {
    if !SCALES.contains(&scale) {
        return Err(RasterError::Scale(scale));
    }
    scenario.validate()?;
    let drawn = veer_formats::plan::drawn(scenario)?;
    let (plans, best, flown) = (&drawn.plans, &drawn.best, &drawn.flown);
    let [width, height] = options.size_px.map(|v| v.max(1) * scale);
    let gpu = pollster::block_on(headless::open())?;
    let max = gpu.device.limits().max_texture_dimension_2d;
    if width.max(height) > max {
        return Err(RasterError::TooLarge { width, height, max });
    }
    // The figure's camera, with `scale` times the pixels.
    let mut camera = svg::camera_flown(scenario, plans, best, flown, options);
    camera.resize([width, height]);
    camera.pixels_per_metre *= f64::from(scale);
    let mut scene = Scene::default();
    let view = Options {
        shown: options.shown,
        pixel_ratio: scale as f32,
        ..Options::default()
    };
    scene::build_flown(
        &mut scene,
        scenario,
        plans,
        best,
        flown,
        &camera,
        &options.theme,
        &view,
    );
    let target = OffscreenTarget::new(&gpu.device, width, height);
    let mut renderer = Renderer::new(&gpu.device, OffscreenTarget::FORMAT);
    let commands = renderer.render(
        &gpu.device,
        &gpu.queue,
        &target.view,
        camera.view(),
        &scene.frame,
    );
    gpu.queue.submit([commands]);
    let rgba = pollster::block_on(target.read_rgba(&gpu.device, &gpu.queue))?;
    let mut out = Vec::new();
    let mut encoder = png::Encoder::new(&mut out, width, height);
    encoder.set_color(png::ColorType::Rgba);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_source_srgb(png::SrgbRenderingIntent::Perceptual);
    encoder.write_header()?.write_image_data(&rgba)?;
    Ok(out)
}
