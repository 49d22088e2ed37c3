//! Pointer and wheel input on the canvas (Pointer Events with capture, so a drag survives
//! leaving the canvas): grab what is under the pointer and drag it, pan by dragging empty
//! space, double-click or double-tap empty space to add an obstacle, wheel or pinch to zoom,
//! hover to highlight. Editing itself is `veer_picture::edit`; this file only turns events into it.

use std::cell::RefCell;
use std::rc::Rc;

use glam::DVec2;
use wasm_bindgen::prelude::*;
use web_sys::{HtmlCanvasElement, PointerEvent, WheelEvent};

use super::app::{now_ms, AppState};
use veer_picture::edit::{self, Target};

/// Wheel zoom per pixel of scroll: 100 px of wheel ≈ ×1.2.
const WHEEL_ZOOM_PER_PX: f64 = 0.0018;
/// A press that moves less than this (CSS px) before release is a tap.
const TAP_SLOP_PX: f64 = 5.0;
/// Two taps on empty space within this time (ms) and distance (CSS px) add an obstacle.
const DOUBLE_TAP_MS: f64 = 450.0;
const DOUBLE_TAP_PX: f64 = 24.0;

/// Hit tolerance in CSS pixels by pointer type: fingers get large targets.
fn slop_px(pointer_type: &str) -> f64 {
    match pointer_type {
        "touch" => 16.0,
        "pen" => 10.0,
        _ => 6.0,
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Gesture {
    Idle,
    Pan,
    Drag,
    Pinch,
}

struct Pointers {
    /// Active pointers: id and last position (physical pixels).
    down: Vec<(i32, DVec2)>,
    gesture: Gesture,
    /// Where the first pointer went down, and whether it has moved beyond a tap since.
    press: DVec2,
    moved: bool,
    /// The last tap on empty space: time (ms) and position (physical px).
    last_tap: Option<(f64, DVec2)>,
}

impl Default for Pointers {
    fn default() -> Self {
        Self {
            down: Vec::new(),
            gesture: Gesture::Idle,
            press: DVec2::ZERO,
            moved: false,
            last_tap: None,
        }
    }
}

/// The event position in physical pixels of the canvas's content box (inside its border).
fn position(canvas: &HtmlCanvasElement, x: f64, y: f64, state: &AppState) -> DVec2 {
    let rect = canvas.get_bounding_client_rect();
    let left = rect.left() + f64::from(canvas.client_left());
    let top = rect.top() + f64::from(canvas.client_top());
    DVec2::new(x - left, y - top) * state.size.pixel_ratio
}

fn event_position(canvas: &HtmlCanvasElement, e: &PointerEvent, state: &AppState) -> DVec2 {
    position(
        canvas,
        f64::from(e.client_x()),
        f64::from(e.client_y()),
        state,
    )
}

/// The CSS cursor over `target`.
fn cursor(target: Option<Target>, dragging: bool) -> &'static str {
    match target {
        None => "default",
        Some(_) if dragging => "grabbing",
        Some(Target::ObstacleEdge(_)) => "ew-resize",
        Some(Target::StartHeading(_) | Target::GoalHeading(_) | Target::WaypointHeading(..)) => {
            "crosshair"
        }
        Some(_) => "grab",
    }
}

fn set_cursor(canvas: &HtmlCanvasElement, value: &str) {
    let _ = canvas.style().set_property("cursor", value);
}

fn report(result: Result<(), String>) {
    if let Err(e) = result {
        super::panic::show_error(&e);
    }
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
        st.redraw();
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
        // Only the main button edits; other buttons are left to the browser.
        if e.pointer_type() == "mouse" && e.button() != 0 {
            return;
        }
        // (The page focuses the canvas for the keys, without scrolling: see www/ui.js.)
        e.prevent_default();
        let _ = c.set_pointer_capture(e.pointer_id());
        let mut st = s.borrow_mut();
        let at = event_position(&c, &e, &st);
        let mut ptrs = p.borrow_mut();
        ptrs.down.retain(|(id, _)| *id != e.pointer_id());
        ptrs.down.push((e.pointer_id(), at));
        if ptrs.down.len() >= 2 {
            // A second finger turns any gesture into a pinch; a drag so far is kept.
            st.end_drag(true);
            ptrs.gesture = Gesture::Pinch;
            return;
        }
        ptrs.press = at;
        ptrs.moved = false;
        let world = st.camera.screen_to_world(at);
        let m = st.metres_per_css_px();
        match edit::hit_at(
            &st.scenario,
            &st.plans,
            world,
            m,
            slop_px(&e.pointer_type()),
            st.shown_time(),
        ) {
            Some(target) => {
                st.begin_drag(target, world);
                st.options.hover = Some(target);
                ptrs.gesture = Gesture::Drag;
                set_cursor(&c, cursor(Some(target), true));
            }
            None => {
                let now = now_ms();
                let double = ptrs.last_tap.is_some_and(|(t, q)| {
                    now - t <= DOUBLE_TAP_MS
                        && q.distance(at) <= DOUBLE_TAP_PX * st.size.pixel_ratio
                });
                if double {
                    ptrs.last_tap = None;
                    ptrs.gesture = Gesture::Idle;
                    // Shift + double-click: a waypoint on the selected UAV's route.
                    let added = if e.shift_key() {
                        st.add_waypoint_at(Some(world))
                    } else {
                        st.add_obstacle_at(world)
                    };
                    report(added.map(|_| ()));
                } else {
                    ptrs.gesture = Gesture::Pan;
                }
            }
        }
    });
    canvas.add_event_listener_with_callback("pointerdown", down.as_ref().unchecked_ref())?;
    down.forget();

    let (c, s, p) = (canvas.clone(), state.clone(), pointers.clone());
    let moved = Closure::<dyn FnMut(PointerEvent)>::new(move |e: PointerEvent| {
        let mut ptrs = p.borrow_mut();
        let mut st = s.borrow_mut();
        let at = event_position(&c, &e, &st);
        let Some(i) = ptrs.down.iter().position(|(id, _)| *id == e.pointer_id()) else {
            // No button down: hover shows what a drag would take.
            let world = st.camera.screen_to_world(at);
            let m = st.metres_per_css_px();
            let hover = edit::hit_at(
                &st.scenario,
                &st.plans,
                world,
                m,
                slop_px(&e.pointer_type()),
                st.shown_time(),
            );
            if hover.is_none() {
                st.hover_path(world, slop_px(&e.pointer_type()));
            }
            if hover != st.options.hover {
                st.options.hover = hover;
                st.redraw();
                set_cursor(&c, cursor(hover, false));
            }
            return;
        };
        let before = ptrs.down[i].1;
        ptrs.down[i].1 = at;
        if at.distance(ptrs.press) > TAP_SLOP_PX * st.size.pixel_ratio {
            ptrs.moved = true;
        }
        match ptrs.gesture {
            Gesture::Drag => {
                let world = st.camera.screen_to_world(at);
                report(st.drag_to(world));
            }
            Gesture::Pinch if ptrs.down.len() >= 2 => {
                // Zoom by the change in finger distance about their midpoint.
                let other = ptrs.down[if i == 0 { 1 } else { 0 }].1;
                let (d0, d1) = ((before - other).length(), (at - other).length());
                if d0 > 1.0 {
                    st.camera.zoom_about((at + other) / 2.0, d1 / d0);
                }
                st.camera.pan_by_screen((at - before) / 2.0);
                st.redraw();
            }
            Gesture::Pan => {
                st.camera.pan_by_screen(at - before);
                st.redraw();
            }
            _ => {}
        }
    });
    canvas.add_event_listener_with_callback("pointermove", moved.as_ref().unchecked_ref())?;
    moved.forget();

    for (name, keep) in [("pointerup", true), ("pointercancel", false)] {
        let (c, s, p) = (canvas.clone(), state.clone(), pointers.clone());
        let up = Closure::<dyn FnMut(PointerEvent)>::new(move |e: PointerEvent| {
            let mut ptrs = p.borrow_mut();
            let Some(i) = ptrs.down.iter().position(|(id, _)| *id == e.pointer_id()) else {
                return;
            };
            let (_, at) = ptrs.down.remove(i);
            let mut st = s.borrow_mut();
            match ptrs.gesture {
                Gesture::Drag => {
                    st.end_drag(keep);
                    set_cursor(&c, cursor(st.options.hover, false));
                }
                Gesture::Pan if keep && !ptrs.moved => {
                    // A tap on empty space: deselect (not with Shift, which keeps the UAV
                    // a Shift + double-click adds a waypoint to), and remember it for a
                    // double tap.
                    if !e.shift_key() && st.options.selected.take().is_some() {
                        st.redraw();
                    }
                    ptrs.last_tap = Some((now_ms(), at));
                }
                _ => {}
            }
            if ptrs.down.is_empty() {
                ptrs.gesture = Gesture::Idle;
            } else if ptrs.gesture == Gesture::Pinch && ptrs.down.len() == 1 {
                // One finger left after a pinch pans; it does not grab.
                ptrs.gesture = Gesture::Pan;
                ptrs.moved = true;
            }
        });
        canvas.add_event_listener_with_callback(name, up.as_ref().unchecked_ref())?;
        up.forget();
    }

    let (c, s) = (canvas.clone(), state);
    let left = Closure::<dyn FnMut(PointerEvent)>::new(move |_e: PointerEvent| {
        let mut st = s.borrow_mut();
        if st.drag.is_none() && st.options.hover.take().is_some() {
            st.dirty = true;
            set_cursor(&c, "default");
        }
        // The path's marker followed the pointer (`hover_path`): it leaves with it.
        if st.drag.is_none() {
            st.set_marker(None);
        }
    });
    canvas.add_event_listener_with_callback("pointerleave", left.as_ref().unchecked_ref())?;
    left.forget();
    Ok(())
}
