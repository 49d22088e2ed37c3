//! In headless Chromium: open a real wgpu device on each backend, draw with veer's renderer into an
//! offscreen texture, read the pixels back and check them against the colours asked for.
#![cfg(target_arch = "wasm32")]

use veer::draw::{DiscInstance, FrameData, View};
use veer::render::readback::OffscreenTarget;
use veer::render::Renderer;
use veer::theme::Srgba;
use veer_app::gpu::{self, Allow, Backend};
use wasm_bindgen::JsCast;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

#[path = "../../../tests/support/render_cases.rs"]
mod render_cases;

const SIZE: u32 = 64;
const BACKGROUND: Srgba = Srgba::hex(0xf7f7f2);
const FILL: Srgba = Srgba::hex(0xd1495b);
const RING: Srgba = Srgba::hex(0x1d4e89);

fn canvas() -> web_sys::HtmlCanvasElement {
    let document = web_sys::window().unwrap().document().unwrap();
    let canvas: web_sys::HtmlCanvasElement = document
        .create_element("canvas")
        .unwrap()
        .dyn_into()
        .unwrap();
    canvas.set_width(SIZE);
    canvas.set_height(SIZE);
    document.body().unwrap().append_child(&canvas).unwrap();
    canvas
}

/// Draws one disc of radius 10 m at the origin, 2 px per metre (radius 20 px at the centre of a
/// 64×64 image), with a 4 px ring, and returns the RGBA pixels.
async fn draw_disc(allow: Allow, expected: Backend) -> Vec<u8> {
    let gpu = gpu::open(&canvas(), allow, SIZE, SIZE)
        .await
        .expect("the GPU opens");
    assert_eq!(gpu.backend, expected);
    let target = OffscreenTarget::new(&gpu.device, SIZE, SIZE);
    let mut renderer = Renderer::new(&gpu.device, OffscreenTarget::FORMAT);
    let mut frame = FrameData::default();
    frame.background = Some(BACKGROUND);
    frame.discs.push(DiscInstance {
        center: [0.0, 0.0],
        radius: 10.0,
        stroke_px: 4.0,
        fill: FILL,
        stroke: RING,
    });
    let view = View {
        center: [0.0, 0.0],
        pixels_per_metre: 2.0,
        viewport_px: [SIZE, SIZE],
    };
    let commands = renderer.render(&gpu.device, &gpu.queue, &target.view, view, &frame);
    gpu.queue.submit([commands]);
    target
        .read_rgba(&gpu.device, &gpu.queue)
        .await
        .expect("pixels read back")
}

fn at(pixels: &[u8], x: u32, y: u32) -> [u8; 4] {
    let i = ((y * SIZE + x) * 4) as usize;
    [pixels[i], pixels[i + 1], pixels[i + 2], pixels[i + 3]]
}

fn assert_picture(pixels: &[u8]) {
    assert_eq!(pixels.len(), (SIZE * SIZE * 4) as usize);
    // Corner: only the clear colour. Centre: the fill, fully covered.
    assert_eq!(at(pixels, 0, 0), BACKGROUND.0);
    assert_eq!(at(pixels, 32, 32), FILL.0);
    assert_eq!(at(pixels, 32, 40), FILL.0);
    // The ring straddles the circle: 20 px from the centre is ring colour (pixel centres at .5,
    // so x = 51 is 19.5 px right of the centre, well inside the 4 px ring).
    assert_eq!(at(pixels, 51, 32), RING.0);
    assert_eq!(at(pixels, 12, 32), RING.0);
    // 25 px out (beyond ring and anti-aliasing): background again.
    assert_eq!(at(pixels, 57, 32), BACKGROUND.0);
}

#[wasm_bindgen_test]
async fn webgpu_draws_a_disc_that_reads_back_in_the_colours_asked_for() {
    assert_picture(&draw_disc(Allow::WebGpu, Backend::WebGpu).await);
}

#[wasm_bindgen_test]
async fn webgl2_draws_the_same_disc() {
    assert_picture(&draw_disc(Allow::WebGl2, Backend::WebGl2).await);
}

/// The renderer's pixel cases (shared with the native test) on each browser backend.
async fn render_cases_on(allow: Allow, expected: Backend) {
    let gpu = gpu::open(&canvas(), allow, SIZE, SIZE)
        .await
        .expect("the GPU opens");
    assert_eq!(gpu.backend, expected);
    let failures = render_cases::run_all(&gpu.device, &gpu.queue, expected.label()).await;
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[wasm_bindgen_test]
async fn render_cases_match_their_references_on_webgpu() {
    render_cases_on(Allow::WebGpu, Backend::WebGpu).await;
}

#[wasm_bindgen_test]
async fn render_cases_match_their_references_on_webgl2() {
    render_cases_on(Allow::WebGl2, Backend::WebGl2).await;
}
