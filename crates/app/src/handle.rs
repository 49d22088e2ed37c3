//! The `App` handle JavaScript holds: queries (panel state, debug state, timings) and the
//! edits the page's controls and keys make. Every method that takes input returns a readable
//! error and changes nothing on bad input.

use std::cell::RefCell;
use std::rc::Rc;

use glam::DVec2;
use wasm_bindgen::prelude::*;

use super::app::AppState;
use super::report;
use veer_formats::scenario::Scenario;
use veer_formats::share;
use veer_picture::edit::{self, ops, Target};

/// The running app, handed to JavaScript.
#[wasm_bindgen]
pub struct App {
    pub(super) state: Rc<RefCell<AppState>>,
}

fn err(e: impl std::fmt::Display) -> JsError {
    JsError::new(&e.to_string())
}

/// An edit of the scenario by `op` (one undo step where it changes it), or `op`'s refusal as
/// the page's error, the scene unchanged. Whether it changed.
fn edit_or_refuse<E: std::fmt::Display>(
    s: &mut AppState,
    op: impl FnOnce(&mut Scenario) -> Result<bool, E>,
) -> Result<bool, JsError> {
    let mut error = None;
    let changed = s
        .edit(|sc| match op(sc) {
            Ok(changed) => changed,
            Err(e) => {
                error = Some(e);
                false
            }
        })
        .map_err(err)?;
    match error {
        Some(e) => Err(err(e)),
        None => Ok(changed),
    }
}

/// A number the panel sets (`App.set`); in TypeScript the union of these strings.
#[wasm_bindgen]
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Param {
    /// The selected vehicle's turn radius (the first vehicle's when none is selected).
    TurnRadius = "turn_radius",
    /// The selected vehicle's cruise speed (the first vehicle's when none is selected).
    Speed = "speed",
    /// The selected obstacle's safety margin.
    Margin = "margin",
    /// The selected obstacle's radius.
    Radius = "radius",
    /// The selected obstacle's velocity, x.
    VelocityX = "velocity_x",
    /// The selected obstacle's velocity, y.
    VelocityY = "velocity_y",
    /// Every obstacle's safety margin, and new ones'.
    AllMargins = "all_margins",
}

/// A layer the page shows or hides (`App.setLayer`); in TypeScript the union of these strings.
#[wasm_bindgen]
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Layer {
    /// The direct Dubins path.
    Direct = "direct",
    /// The left candidate.
    Left = "left",
    /// The right candidate.
    Right = "right",
    /// The construction: turn circles, avoidance arcs, notes.
    Construction = "construction",
    /// The chosen path's emphasis.
    Chosen = "chosen",
}

/// Rotation per `[`/`]` press, and with Shift (degrees).
const ROTATE_STEP_DEG: f64 = 5.0;
/// Arrow-key step in CSS pixels at the current zoom (×10 with Shift).
const NUDGE_PX: f64 = 5.0;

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

    /// Calls `callback(committed)` after each frame that follows a change: `committed` is true
    /// when an edit was completed (a new undo step, a load), false while one is in progress or
    /// for a view change.
    #[wasm_bindgen(js_name = onChange)]
    pub fn on_change(&self, callback: js_sys::Function) {
        let mut s = self.state.borrow_mut();
        s.on_change = Some(callback);
        s.notify = Some(true);
    }

    /// What the panel shows, as JSON (see `www/ui.js` and `report::Panel`).
    pub fn panel(&self) -> String {
        report::to_json(&report::panel(&self.state.borrow()))
    }

    /// The theme's colours the page draws with itself, as JSON (`report::Colors`: `{left,
    /// right, direct, chosen_direct, highlight, uav, velocity}`, CSS).
    pub fn colors(&self) -> String {
        report::to_json(&report::colors(&self.state.borrow().theme))
    }

    /// What the app drew, as JSON (`report::Debug`): end-to-end tests compare it to
    /// the pixels and aim their pointer moves with it.
    #[wasm_bindgen(js_name = debugState)]
    pub fn debug_state(&self) -> String {
        report::to_json(&report::debug(&self.state.borrow()))
    }

    /// The canvas's size from the page's ResizeObserver: CSS content box, device-pixel content
    /// box and pixel ratio. The backing store follows at the next frame; unusable numbers are
    /// ignored (the size then keeps being read from the CSS size).
    #[wasm_bindgen(js_name = setCanvasSize)]
    pub fn set_canvas_size(
        &self,
        css_w: f64,
        css_h: f64,
        device_w: f64,
        device_h: f64,
        pixel_ratio: f64,
    ) {
        let size =
            super::canvas::CanvasSize::observed([css_w, css_h], [device_w, device_h], pixel_ratio);
        self.state.borrow_mut().observed_size = size;
    }

    /// The scenario's revision (it grows with every change).
    pub fn revision(&self) -> f64 {
        self.state.borrow().revision as f64
    }

    /// Takes what the extras wasm planned for scenario revision `revision`: `Planned.wire` (a
    /// scene in time) or `Shortest.wire` (a static scene's shortest path, drawn as the chosen
    /// one); false, changing nothing, when the scene has changed since.
    #[wasm_bindgen(js_name = setPlanned)]
    pub fn set_planned(&self, wire: &[f64], revision: f64) -> Result<bool, JsError> {
        self.state
            .borrow_mut()
            .set_planned(wire, revision as u64)
            .map_err(err)
    }

    /// Shows the scene at time `t` (s), clamped to the timeline (`panel().timeline.duration`);
    /// a static scene has no timeline and ignores it.
    #[wasm_bindgen(js_name = setTime)]
    pub fn set_time(&self, t: f64) {
        self.state.borrow_mut().set_time(t);
    }

    /// Marks arc length `s` (metres) of the first vehicle's chosen path on the canvas, or
    /// nothing for `undefined`/NaN (the profile plot's cursor).
    #[wasm_bindgen(js_name = setMarker)]
    pub fn set_marker(&self, s: Option<f64>) {
        self.state.borrow_mut().set_marker(s);
    }

    /// What the canvas shows, for the figure export: `[x0, y0, x1, y1]` in world metres
    /// (lower-left, upper-right), rounded to the zoom's resolution so that the same decimals
    /// reach `veer svg --view` and the export, and the CSS size `[width, height]`.
    #[wasm_bindgen(js_name = viewBox)]
    pub fn view_box(&self) -> Vec<f64> {
        let s = self.state.borrow();
        let q = edit::quantum(s.metres_per_css_px());
        let [w, h] = s.camera.viewport_px.map(f64::from);
        let lo = s.camera.screen_to_world(DVec2::new(0.0, h));
        let hi = s.camera.screen_to_world(DVec2::new(w, 0.0));
        let [cw, ch] = s.size.css;
        vec![
            edit::round_to(lo.x, q),
            edit::round_to(lo.y, q),
            edit::round_to(hi.x, q),
            edit::round_to(hi.y, q),
            cw.round(),
            ch.round(),
        ]
    }

    /// Shows at least the world rectangle (`x0`, `y0`)–(`x1`, `y1`) m, centred, at the canvas's
    /// latest size: `viewBox`'s first four numbers, as an embed is given them. A rectangle
    /// that is not finite or has no area changes nothing.
    #[wasm_bindgen(js_name = setView)]
    pub fn set_view(&self, x0: f64, y0: f64, x1: f64, y1: f64) {
        let (lo, hi) = (DVec2::new(x0, y0), DVec2::new(x1, y1));
        if !(lo.is_finite() && hi.is_finite() && hi.x > lo.x && hi.y > lo.y) {
            return;
        }
        let mut s = self.state.borrow_mut();
        let size = s.observed_size.unwrap_or(s.size);
        s.camera.resize(size.physical());
        s.camera.fit_to(lo, hi, 0.0);
        s.dirty = true;
        s.notify.get_or_insert(false);
    }

    /// CSS pixel position (from the canvas's content-box corner) of world point (`x`, `y`) m.
    #[wasm_bindgen(js_name = worldToCss)]
    pub fn world_to_css(&self, x: f64, y: f64) -> Vec<f64> {
        self.state
            .borrow()
            .world_to_css(DVec2::new(x, y))
            .to_array()
            .to_vec()
    }

    /// The scenario as JSON, in the CLI's format (for export).
    #[wasm_bindgen(js_name = scenarioJson)]
    pub fn scenario_json(&self) -> String {
        self.state.borrow().scenario.to_json()
    }

    /// Replaces the scene with a scenario file's text (an undo step); on error nothing changes.
    #[wasm_bindgen(js_name = loadScenario)]
    pub fn load_scenario(&self, text: &str) -> Result<(), JsError> {
        let scenario = share::import(text).map_err(err)?;
        self.load(scenario)
    }

    /// Replaces the scene with the one in a link's fragment; on error nothing changes.
    #[wasm_bindgen(js_name = loadLink)]
    pub fn load_link(&self, fragment: &str) -> Result<(), JsError> {
        let scenario = share::decode(fragment).map_err(err)?;
        self.load(scenario)
    }

    /// Undoes the last edit; false when there is none.
    pub fn undo(&self) -> Result<bool, JsError> {
        self.state.borrow_mut().step_history(true).map_err(err)
    }

    /// Redoes the last undone edit; false when there is none.
    pub fn redo(&self) -> Result<bool, JsError> {
        self.state.borrow_mut().step_history(false).map_err(err)
    }

    /// Selects the next object in Tab order (the previous with `back`); false past the end (the
    /// selection is cleared, so that Tab can move on).
    #[wasm_bindgen(js_name = selectNext)]
    pub fn select_next(&self, back: bool) -> bool {
        let mut s = self.state.borrow_mut();
        let next = ops::cycle(&s.scenario, s.options.selected, back);
        s.options.selected = next;
        s.redraw();
        next.is_some()
    }

    /// Whether something is selected (the keys that edit it are only taken then).
    #[wasm_bindgen(js_name = hasSelection)]
    pub fn has_selection(&self) -> bool {
        self.state.borrow().options.selected.is_some()
    }

    /// Selects nothing.
    #[wasm_bindgen(js_name = clearSelection)]
    pub fn clear_selection(&self) {
        let mut s = self.state.borrow_mut();
        s.options.selected = None;
        s.redraw();
    }

    /// Moves the selection one step in screen direction (`dx`, `dy`: −1, 0 or 1; `dy` = 1 is
    /// up); `fast` moves ten steps.
    pub fn nudge(&self, dx: f64, dy: f64, fast: bool) -> Result<bool, JsError> {
        let mut s = self.state.borrow_mut();
        let Some(t) = s.options.selected else {
            return Ok(false);
        };
        let step = edit::quantum(NUDGE_PX * s.metres_per_css_px()) * if fast { 10.0 } else { 1.0 };
        let delta = DVec2::new(dx.clamp(-1.0, 1.0), dy.clamp(-1.0, 1.0)) * step;
        s.edit(|sc| ops::move_by(sc, t, delta)).map_err(err)
    }

    /// Rotates the selected pose by `steps` × 5° counter-clockwise (negative: clockwise).
    #[wasm_bindgen(js_name = rotateSelected)]
    pub fn rotate_selected(&self, steps: f64) -> Result<bool, JsError> {
        let mut s = self.state.borrow_mut();
        let Some(t) = s.options.selected else {
            return Ok(false);
        };
        s.edit(|sc| ops::rotate(sc, t, steps * ROTATE_STEP_DEG))
            .map_err(err)
    }

    /// Grows (`grow`) or shrinks the selected obstacle by 10 % (a pose: its turn radius).
    #[wasm_bindgen(js_name = resizeSelected)]
    pub fn resize_selected(&self, grow: bool) -> Result<bool, JsError> {
        let mut s = self.state.borrow_mut();
        let Some(t) = s.options.selected else {
            return Ok(false);
        };
        let factor = if grow { 1.1 } else { 1.0 / 1.1 };
        s.edit(|sc| ops::resize(sc, t, factor)).map_err(err)
    }

    /// Deletes the selected obstacle or waypoint.
    #[wasm_bindgen(js_name = deleteSelected)]
    pub fn delete_selected(&self) -> Result<bool, JsError> {
        let mut s = self.state.borrow_mut();
        let Some(t) = s.options.selected else {
            return Ok(false);
        };
        let deleted = s.edit(|sc| ops::delete(sc, t)).map_err(err)?;
        if deleted {
            s.options.selected = None;
        }
        Ok(deleted)
    }

    /// Adds an obstacle at the centre of the view and selects it.
    #[wasm_bindgen(js_name = addObstacle)]
    pub fn add_obstacle(&self) -> Result<bool, JsError> {
        let mut s = self.state.borrow_mut();
        let centre = s.camera.center;
        s.add_obstacle_at(centre).map_err(err)
    }

    /// Adds a waypoint with a free heading to the selected UAV's route (the first UAV's when
    /// none is selected), halfway along its longest straight line between stops, and selects
    /// it; a full route is refused, naming the field.
    #[wasm_bindgen(js_name = addWaypoint)]
    pub fn add_waypoint(&self) -> Result<bool, JsError> {
        self.state.borrow_mut().add_waypoint_at(None).map_err(err)
    }

    /// Gives the selected waypoint `heading` (degrees, rounded to 0.1°), or frees it
    /// (`undefined`: chosen to make the route shortest), as one undo step; whether it changed
    /// (not without a selected waypoint).
    #[wasm_bindgen(js_name = setWaypointHeading)]
    pub fn set_waypoint_heading(&self, heading: Option<f64>) -> Result<bool, JsError> {
        let mut s = self.state.borrow_mut();
        let Some(Target::Waypoint(i, k)) = s.options.selected.map(Target::object) else {
            return Ok(false);
        };
        s.edit(|sc| ops::set_waypoint_heading(sc, i, k, heading))
            .map_err(err)
    }

    /// Sets a number from the panel ([`Param`]). Refused values leave the scene unchanged.
    pub fn set(&self, param: Param, value: f64) -> Result<bool, JsError> {
        let mut s = self.state.borrow_mut();
        let vehicle = s.selected_vehicle();
        let obstacle = match s.options.selected {
            Some(Target::Obstacle(i)) => Some(i),
            _ => None,
        };
        let need_obstacle = || JsError::new("select an obstacle first");
        let p = match param {
            Param::TurnRadius => ops::Param::TurnRadius(vehicle),
            Param::Speed => ops::Param::Speed(vehicle),
            Param::Margin => ops::Param::Margin(obstacle.ok_or_else(need_obstacle)?),
            Param::Radius => ops::Param::Radius(obstacle.ok_or_else(need_obstacle)?),
            Param::VelocityX => ops::Param::VelocityX(obstacle.ok_or_else(need_obstacle)?),
            Param::VelocityY => ops::Param::VelocityY(obstacle.ok_or_else(need_obstacle)?),
            Param::AllMargins => ops::Param::AllMargins,
            // A string that is none of them (JavaScript is not checked).
            _ => return Err(JsError::new("unknown parameter")),
        };
        let changed = edit_or_refuse(&mut s, |sc| ops::set(sc, p, value))?;
        if p == ops::Param::AllMargins {
            s.default_margin = value;
        }
        Ok(changed)
    }

    /// Asks the UAVs to arrive together (`together`), at `time` (s) where given (`undefined`
    /// or NaN: as early as all can); off, each on its own clock. One undo step; refused (a UAV
    /// without a speed, a time out of range) with the field named, the scene unchanged.
    #[wasm_bindgen(js_name = setArrival)]
    pub fn set_arrival(&self, together: bool, time: Option<f64>) -> Result<bool, JsError> {
        let time = time.filter(|t| !t.is_nan());
        let mut s = self.state.borrow_mut();
        edit_or_refuse(&mut s, |sc| ops::set_arrival(sc, together, time))
    }

    /// Shows or hides a layer ([`Layer`]).
    #[wasm_bindgen(js_name = setLayer)]
    pub fn set_layer(&self, layer: Layer, on: bool) -> Result<(), JsError> {
        let mut s = self.state.borrow_mut();
        let o = &mut s.options;
        let flag = match layer {
            Layer::Direct => &mut o.shown.direct,
            Layer::Left => &mut o.shown.left,
            Layer::Right => &mut o.shown.right,
            Layer::Construction => &mut o.shown.construction,
            Layer::Chosen => &mut o.show_chosen,
            _ => return Err(JsError::new("unknown layer")),
        };
        *flag = on;
        s.redraw();
        Ok(())
    }

    /// Draws only the first `left` and `right` segments of the left and right candidates (the
    /// Explain steps; negative: all of them).
    #[wasm_bindgen(js_name = setReveal)]
    pub fn set_reveal(&self, left: i32, right: i32) {
        let mut s = self.state.borrow_mut();
        s.options.reveal = [left, right].map(|n| usize::try_from(n).unwrap_or(usize::MAX));
        s.redraw();
    }

    /// Rings obstacle `index` (the Explain step that shows the hit; negative: none).
    #[wasm_bindgen(js_name = setEmphasis)]
    pub fn set_emphasis(&self, index: i32) {
        let mut s = self.state.borrow_mut();
        s.options.emphasis = usize::try_from(index).ok();
        s.redraw();
    }

    /// Draws the current view into the canvas at `scale` pixels per CSS pixel (1, 2, 4: the PNG
    /// export, which reads the canvas at once and then calls `endScaled`). Returns
    /// `[width, height]`; refuses a scale out of 0.25–8 or larger than the GPU draws.
    #[wasm_bindgen(js_name = renderScaled)]
    pub fn render_scaled(&self, scale: f64) -> Result<Vec<u32>, JsError> {
        let mut s = self.state.borrow_mut();
        s.render_scaled(scale).map(|wh| wh.to_vec()).map_err(err)
    }

    /// Back to the canvas's size and view after `renderScaled` (the next frame does it too).
    #[wasm_bindgen(js_name = endScaled)]
    pub fn end_scaled(&self) {
        self.state.borrow_mut().end_scaled();
    }

    /// Aims the camera at the whole scene.
    pub fn fit(&self) {
        let mut s = self.state.borrow_mut();
        s.fit();
        s.notify.get_or_insert(false);
    }

    /// Recent replan and frame CPU times in ms, as JSON `{replan_ms: [...], frame_ms: [...]}`.
    pub fn timings(&self) -> String {
        let s = self.state.borrow();
        #[derive(serde::Serialize)]
        struct Timings<'a> {
            replan_ms: &'a [f64],
            frame_ms: &'a [f64],
        }
        report::to_json(&Timings {
            replan_ms: &s.timings.replan_ms,
            frame_ms: &s.timings.frame_ms,
        })
    }

    /// Forgets the recorded timings.
    #[wasm_bindgen(js_name = clearTimings)]
    pub fn clear_timings(&self) {
        let mut s = self.state.borrow_mut();
        s.timings.replan_ms.clear();
        s.timings.frame_ms.clear();
    }
}

impl App {
    fn load(&self, scenario: Scenario) -> Result<(), JsError> {
        let mut s = self.state.borrow_mut();
        s.end_drag(true);
        s.set_scenario(scenario, true).map_err(err)?;
        s.options.selected = None;
        s.fit();
        Ok(())
    }
}
