//! The browser app: wasm-bindgen entry points, split by concern (after egui's `eframe::web`):
//! `gpu` opens the device, `canvas` sizes it, `panic` shows errors in the page.

mod canvas;
mod demo;
pub mod gpu;
pub mod panic;

use std::cell::RefCell;
use std::rc::Rc;

use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

use crate::draw::View;
use crate::render::Renderer;
use canvas::CanvasSize;
use demo::DemoScene;

struct State {
    canvas: HtmlCanvasElement,
    gpu: gpu::Gpu,
    renderer: Renderer,
    scene: DemoScene,
    size: CanvasSize,
    view: View,
    frames: u32,
}

impl State {
    /// Follows the canvas's CSS size and pixel ratio; true when it changed.
    fn track_size(&mut self) -> bool {
        let size = CanvasSize::read(&self.canvas);
        if size == self.size {
            return false;
        }
        self.size = size;
        let [w, h] = size.physical();
        self.canvas.set_width(w);
        self.canvas.set_height(h);
        self.gpu.resize(w, h);
        true
    }

    fn render(&mut self) -> Result<(), String> {
        let config = &self.gpu.config;
        self.view = self.scene.fit([config.width, config.height]);
        let frame = self.scene.frame(&self.view, self.size.pixel_ratio as f32);
        let texture = match self.gpu.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(t)
            | wgpu::CurrentSurfaceTexture::Suboptimal(t) => t,
            wgpu::CurrentSurfaceTexture::Timeout | wgpu::CurrentSurfaceTexture::Occluded => {
                return Ok(())
            }
            wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Lost => {
                self.gpu
                    .surface
                    .configure(&self.gpu.device, &self.gpu.config);
                return Ok(());
            }
            other => return Err(format!("the canvas has no drawable surface ({other:?})")),
        };
        let target = texture.texture.create_view(&Default::default());
        let commands = self.renderer.render(
            &self.gpu.device,
            &self.gpu.queue,
            &target,
            self.view,
            &frame,
        );
        self.gpu.queue.submit([commands]);
        self.gpu.queue.present(texture);
        self.frames += 1;
        Ok(())
    }

    /// CSS pixel (origin top-left of the canvas) of a world point.
    fn world_to_css(&self, p: [f64; 2]) -> [f64; 2] {
        let v = &self.view;
        let ppm = f64::from(v.pixels_per_metre);
        let px = (p[0] - f64::from(v.center[0])) * ppm + f64::from(v.viewport_px[0]) / 2.0;
        let py = f64::from(v.viewport_px[1]) / 2.0 - (p[1] - f64::from(v.center[1])) * ppm;
        [px / self.size.pixel_ratio, py / self.size.pixel_ratio]
    }
}

/// The running app, handed to JavaScript.
#[wasm_bindgen]
pub struct App {
    state: Rc<RefCell<State>>,
}

/// Starts veer on `canvas`: opens the GPU, draws the first frame, then redraws whenever the
/// canvas's size or pixel ratio changes. `backend` is `"webgpu"`, `"webgl2"`, or absent/`"auto"`
/// for WebGPU where the browser offers an adapter, else WebGL2. Rejects with a readable message.
#[wasm_bindgen]
pub async fn start(canvas: HtmlCanvasElement, backend: Option<String>) -> Result<App, JsError> {
    panic::install_hook();
    let allow = match backend.as_deref() {
        None | Some("auto") => gpu::Allow::Any,
        Some("webgpu") => gpu::Allow::WebGpu,
        Some("webgl2") => gpu::Allow::WebGl2,
        Some(other) => {
            return Err(JsError::new(&format!(
                "unknown backend {other:?}: expected \"webgpu\", \"webgl2\" or \"auto\""
            )))
        }
    };
    let size = CanvasSize::read(&canvas);
    let [w, h] = size.physical();
    canvas.set_width(w);
    canvas.set_height(h);
    let gpu = gpu::open(&canvas, allow, w, h)
        .await
        .map_err(|e| JsError::new(&e.to_string()))?;
    let renderer = Renderer::new(&gpu.device, gpu.config.format);
    let scene = DemoScene::default();
    let view = scene.fit([w, h]);
    let state = Rc::new(RefCell::new(State {
        canvas,
        gpu,
        renderer,
        scene,
        size,
        view,
        frames: 0,
    }));
    state.borrow_mut().render().map_err(|e| JsError::new(&e))?;
    animate(state.clone());
    Ok(App { state })
}

/// A requestAnimationFrame loop that redraws only when the canvas size changed.
fn animate(state: Rc<RefCell<State>>) {
    type Tick = Rc<RefCell<Option<Closure<dyn FnMut()>>>>;
    let tick: Tick = Rc::new(RefCell::new(None));
    let again = tick.clone();
    *tick.borrow_mut() = Some(Closure::new(move || {
        let mut s = state.borrow_mut();
        if s.track_size() {
            if let Err(e) = s.render() {
                panic::show_error(&e);
                return;
            }
        }
        request_frame(again.borrow().as_ref());
    }));
    request_frame(tick.borrow().as_ref());
}

fn request_frame(f: Option<&Closure<dyn FnMut()>>) {
    if let (Some(w), Some(f)) = (web_sys::window(), f) {
        let _ = w.request_animation_frame(f.as_ref().unchecked_ref());
    }
}

#[wasm_bindgen]
impl App {
    /// "WebGPU" or "WebGL2".
    pub fn backend(&self) -> String {
        self.state.borrow().gpu.backend.label().to_owned()
    }

    /// Frames presented so far.
    pub fn frames(&self) -> u32 {
        self.state.borrow().frames
    }

    /// What the app drew, as JSON: backend, frame count, canvas size and probe points (CSS pixel
    /// positions with the colour drawn there). End-to-end tests compare these to the pixels.
    #[wasm_bindgen(js_name = debugState)]
    pub fn debug_state(&self) -> String {
        let s = self.state.borrow();
        let probes: Vec<_> = s
            .scene
            .probes()
            .iter()
            .map(|p| {
                serde_json::json!({
                    "name": p.name,
                    "css": s.world_to_css(p.world),
                    "color": p.color.css(),
                })
            })
            .collect();
        serde_json::json!({
            "backend": s.gpu.backend.label(),
            "frames": s.frames,
            "canvas_px": [s.gpu.config.width, s.gpu.config.height],
            "pixel_ratio": s.size.pixel_ratio,
            "background": s.scene.theme.background.css(),
            "probes": probes,
        })
        .to_string()
    }
}
