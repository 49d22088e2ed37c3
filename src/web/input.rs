//! Pointer and wheel input on the canvas: wheel zoom about the cursor, drag to pan, two-finger
//! pinch to zoom (Pointer Events with capture, so a drag survives leaving the canvas).

use std::cell::RefCell;
use std::rc::Rc;

use glam::DVec2;
use wasm_bindgen::prelude::*;
use web_sys::{HtmlCanvasElement, PointerEvent, WheelEvent};

use super::app::AppState;

/// Wheel zoom per pixel of scroll: 100 px of wheel ≈ ×1.2.
const WHEEL_ZOOM_PER_PX: f64 = 0.0018;

#[derive(Default)]
struct Pointers {
    /// Active pointers: id and last position (physical pixels).
    down: Vec<(i32, DVec2)>,
}

/// The event position in physical pixels of the canvas's content box (inside its border).
fn position(canvas: &HtmlCanvasElement, x: f64, y: f64, state: &AppState) -> DVec2 {
    let rect = canvas.get_bounding_client_rect();
    let left = rect.left() + f64::from(canvas.client_left());
    let top = rect.top() + f64::from(canvas.client_top());
    DVec2::new(x - left, y - top) * state.size.pixel_ratio
}

/// Registers the listeners; they live as long as the page.
pub fn install(canvas: &HtmlCanvasElement, state: Rc<RefCell<AppState>>) -> Result<(), JsValue> {
    let pointers = Rc::new(RefCell::new(Pointers::default()));

    let (c, s) = (canvas.clone(), state.clone());
    let wheel = Closure::<dyn FnMut(WheelEvent)>::new(move |e: WheelEvent| {
        e.prevent_default();
        let mut st = s.borrow_mut();
        let at = position(&c, f64::from(e.client_x()), f64::from(e.client_y()), &st);
        // Lines and pages scroll more than pixels.
        let unit = match e.delta_mode() {
            1 => 16.0,
            2 => 400.0,
            _ => 1.0,
        };
        st.camera
            .zoom_about(at, (-e.delta_y() * unit * WHEEL_ZOOM_PER_PX).exp());
        st.dirty = true;
    });
    let options = web_sys::AddEventListenerOptions::new();
    options.set_passive(false);
    canvas.add_event_listener_with_callback_and_add_event_listener_options(
        "wheel",
        wheel.as_ref().unchecked_ref(),
        &options,
    )?;
    wheel.forget();

    let (c, s, p) = (canvas.clone(), state.clone(), pointers.clone());
    let down = Closure::<dyn FnMut(PointerEvent)>::new(move |e: PointerEvent| {
        let st = s.borrow();
        let at = position(&c, f64::from(e.client_x()), f64::from(e.client_y()), &st);
        let _ = c.set_pointer_capture(e.pointer_id());
        let mut ptrs = p.borrow_mut();
        ptrs.down.retain(|(id, _)| *id != e.pointer_id());
        ptrs.down.push((e.pointer_id(), at));
    });
    canvas.add_event_listener_with_callback("pointerdown", down.as_ref().unchecked_ref())?;
    down.forget();

    let (c, s, p) = (canvas.clone(), state.clone(), pointers.clone());
    let moved = Closure::<dyn FnMut(PointerEvent)>::new(move |e: PointerEvent| {
        let mut ptrs = p.borrow_mut();
        let Some(i) = ptrs.down.iter().position(|(id, _)| *id == e.pointer_id()) else {
            return;
        };
        let mut st = s.borrow_mut();
        let at = position(&c, f64::from(e.client_x()), f64::from(e.client_y()), &st);
        let before = ptrs.down[i].1;
        if ptrs.down.len() >= 2 {
            // Pinch: zoom by the change in finger distance about their midpoint.
            let other = ptrs.down[if i == 0 { 1 } else { 0 }].1;
            let (d0, d1) = ((before - other).length(), (at - other).length());
            if d0 > 1.0 {
                st.camera.zoom_about((at + other) / 2.0, d1 / d0);
            }
            st.camera.pan_by_screen((at - before) / 2.0);
        } else {
            st.camera.pan_by_screen(at - before);
        }
        ptrs.down[i].1 = at;
        st.dirty = true;
    });
    canvas.add_event_listener_with_callback("pointermove", moved.as_ref().unchecked_ref())?;
    moved.forget();

    let p = pointers;
    let up = Closure::<dyn FnMut(PointerEvent)>::new(move |e: PointerEvent| {
        p.borrow_mut().down.retain(|(id, _)| *id != e.pointer_id());
    });
    for name in ["pointerup", "pointercancel"] {
        canvas.add_event_listener_with_callback(name, up.as_ref().unchecked_ref())?;
    }
    up.forget();
    Ok(())
}
