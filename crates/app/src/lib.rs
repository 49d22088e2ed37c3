//! The browser app: wasm-bindgen entry points, split by concern (after egui's `eframe::web`):
//! `gpu` opens the device, `canvas` sizes it, `input` turns pointer and wheel events into edits
//! and camera moves, `app` holds the state and draws a frame, `handle` is the `App` object the
//! page's script calls (panel, keys, files, links), `labels` places text, `panic` shows errors.
#![cfg(target_arch = "wasm32")]

/// The wasm's allocator.
#[global_allocator]
static TALC: talc::wasm::WasmDynamicTalc = talc::wasm::new_wasm_dynamic_allocator();

mod app;
mod canvas;
pub mod gpu;
mod handle;
mod input;
mod labels;
pub mod panic;
mod report;

use std::cell::RefCell;
use std::rc::Rc;

use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

use app::AppState;
use canvas::CanvasSize;

pub use handle::App;

/// Starts veer on `canvas`: opens the GPU, plans the default scenario, draws the first frame,
/// then redraws whenever something changed (input, canvas size or pixel ratio). `backend` is
/// `"webgpu"`, `"webgl2"`, or absent/`"auto"` for WebGPU where the browser offers an adapter,
/// else WebGL2. Rejects with a readable message.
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
    let state = AppState::new(gpu, size).map_err(|e| JsError::new(&e))?;
    let state = Rc::new(RefCell::new(state));
    draw(&canvas, &mut state.borrow_mut()).map_err(|e| JsError::new(&e))?;
    input::install(&canvas, state.clone())
        .map_err(|_| JsError::new("cannot listen to pointer input"))?;
    animate(canvas, state.clone());
    Ok(App { state })
}

/// Draws a frame, places the grid labels and states the result on the canvas for screen readers.
fn draw(canvas: &HtmlCanvasElement, state: &mut AppState) -> Result<(), String> {
    state.render()?;
    let ratio = state.size.pixel_ratio;
    state
        .labels
        .update(&state.scene.labels, &state.scene.notes, ratio);
    let _ = canvas.set_attribute("aria-label", &state.describe());
    Ok(())
}

/// A requestAnimationFrame loop that follows the canvas size and redraws only when needed.
fn animate(canvas: HtmlCanvasElement, state: Rc<RefCell<AppState>>) {
    type Tick = Rc<RefCell<Option<Closure<dyn FnMut()>>>>;
    let tick: Tick = Rc::new(RefCell::new(None));
    let again = tick.clone();
    *tick.borrow_mut() = Some(Closure::new(move || {
        let mut s = state.borrow_mut();
        s.end_scaled();
        let size = s.observed_size.unwrap_or_else(|| CanvasSize::read(&canvas));
        if size != s.size {
            // (The backing store follows the surface: `Gpu::resize`.)
            s.resize(size);
        }
        if let Err(e) = s.replan_if_pending() {
            panic::show_error(&e);
        }
        if s.dirty {
            if let Err(e) = draw(&canvas, &mut s) {
                panic::show_error(&e);
                return;
            }
        }
        // Tell the page after the frame, with the state released (its callback reads it).
        let notify = s
            .notify
            .take()
            .and_then(|committed| s.on_change.clone().map(|f| (f, committed)));
        drop(s);
        if let Some((callback, committed)) = notify {
            if let Err(e) = callback.call1(&JsValue::NULL, &JsValue::from_bool(committed)) {
                web_sys::console::error_2(&"veer: the page's change handler failed".into(), &e);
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
