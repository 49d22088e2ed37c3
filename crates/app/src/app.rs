//! The app's state: the scenario, its plans, the camera and the scene, and one frame of drawing.

use glam::DVec2;

use veer_core::avoid::AvoidError;
use veer_core::avoid::{Chosen, Obstacles, Planner, VehicleAvoidance};
use veer_core::geom::Circle;
use veer_core::path::Path;
use veer_formats::scenario::Scenario;
use veer_picture::camera::Camera;
use veer_picture::draw::View;
use veer_picture::edit::{Drag, History, Target};
use veer_picture::scene::{self, Scene};
use veer_picture::theme::{Srgba, Theme};
use veer_render::Renderer;

use super::canvas::CanvasSize;
use super::gpu::Gpu;

/// The scenario the page opens with: the formats' example, an obstacle across the direct path.
pub(crate) const DEFAULT_SCENARIO: &str = include_str!("../../../tests/fixtures/scenario.json");

/// Radius of an added obstacle, in CSS pixels at the current zoom.
const NEW_OBSTACLE_PX: f64 = 24.0;

/// Margin round the scene when the camera fits it, in CSS pixels.
const FIT_MARGIN_CSS: f64 = 40.0;

pub(crate) struct AppState {
    pub(crate) gpu: Gpu,
    renderer: Renderer,
    pub(crate) theme: Theme,
    pub(crate) scenario: Scenario,
    planner: Planner,
    circles: Vec<Circle>,
    obstacles: Obstacles,
    pub(crate) plans: Vec<Option<VehicleAvoidance>>,
    /// Why a vehicle has no plan (`plans[i]` is `None` exactly when this is `Some`).
    pub(crate) plan_errors: Vec<Option<AvoidError>>,
    pub(crate) scene: Scene,
    pub(crate) options: scene::Options,
    pub(crate) camera: Camera,
    pub(crate) size: CanvasSize,
    pub(crate) frames: u32,
    pub(crate) labels: super::labels::Labels,
    /// Something changed since the last frame.
    pub(crate) dirty: bool,
    /// Undo/redo of scenario edits.
    pub(crate) history: History,
    /// The drag in progress and the scenario before it (one undo step per drag).
    pub(crate) drag: Option<(Drag, Scenario)>,
    /// Counts scenario changes; the page compares it to know when to refresh.
    pub(crate) revision: u64,
    /// The page is told at the next frame: `Some(true)` when an edit was completed (a new undo
    /// step, a load), `Some(false)` for a change in progress (a drag), or a view change.
    pub(crate) notify: Option<bool>,
    /// Milliseconds of the last replan and of recent replans and frames (benchmarks read these).
    pub(crate) plan_ms: f64,
    pub(crate) timings: Timings,
    /// Margin (metres) given to new obstacles; the panel's global margin sets it.
    pub(crate) default_margin: f64,
    /// The page's change handler (`App.onChange`).
    pub(crate) on_change: Option<js_sys::Function>,
    /// A drag changed the scenario since the last plan.
    replan_pending: bool,
    /// The canvas size the page's ResizeObserver last reported.
    pub(crate) observed_size: Option<CanvasSize>,
    /// Arc length marked on the first vehicle's chosen path (the profile plot's cursor).
    pub(crate) marker_s: Option<f64>,
    /// The plan of a scene planned whole (in time, or a route: [`veer_formats::plan::planned_whole`]),
    /// from the extras wasm; the last one stays on show until the next lands.
    whole: Option<Whole>,
    /// The timeline's time (s) the page asked for; shown clamped to the duration.
    pub(crate) time: f64,
    /// A static scene's plan as `veer plan` plans it (its one vehicle's, with the shortest
    /// path) and the revision it is of, from the extras wasm ([`AppState::set_planned`]).
    best: Option<(u64, Option<VehicleAvoidance>)>,
    /// The size and view to go back to after an export's scaled frame ([`AppState::render_scaled`]).
    scaled: Option<(CanvasSize, Camera)>,
}

/// What the extras wasm planned of a scene planned whole, beyond each vehicle's plan (which
/// `AppState::plans` holds): for a route without speeds, no marks, flights or duration.
pub(crate) struct Whole {
    pub(crate) marks: Vec<veer_formats::timeline::ApproachMark>,
    /// Each vehicle's stretched flight, where the team arrives together (empty otherwise).
    pub(crate) flown: Vec<Option<veer_formats::timeline::Flown>>,
    /// The latest arrival (s).
    pub(crate) duration: f64,
    /// The scenario revision it was planned for.
    pub(crate) revision: u64,
}

/// Recent replan and frame times (ms), bounded.
#[derive(Default)]
pub(crate) struct Timings {
    pub(crate) replan_ms: Vec<f64>,
    pub(crate) frame_ms: Vec<f64>,
}

impl Timings {
    const KEEP: usize = 4096;

    fn push(list: &mut Vec<f64>, ms: f64) {
        if list.len() == Self::KEEP {
            list.remove(0);
        }
        list.push(ms);
    }
}

/// [`AppState::best`] as the scene takes it (one plan per vehicle, or none).
fn best_slice(best: &Option<(u64, Option<VehicleAvoidance>)>) -> &[Option<VehicleAvoidance>] {
    best.as_ref()
        .map_or(&[][..], |(_, b)| std::slice::from_ref(b))
}

/// `performance.now()` in ms (0 where the page has no performance clock).
pub(crate) fn now_ms() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map_or(0.0, |p| p.now())
}

/// A point the app drew, with the colour it drew there: for tests and screen readers.
pub struct Probe {
    pub name: &'static str,
    pub world: DVec2,
    pub color: Srgba,
}

impl AppState {
    pub(crate) fn new(gpu: Gpu, size: CanvasSize) -> Result<Self, String> {
        let renderer = Renderer::new(&gpu.device, gpu.config.format);
        let scenario = Scenario::from_json(DEFAULT_SCENARIO).map_err(|e| e.to_string())?;
        let mut state = Self {
            gpu,
            renderer,
            theme: Theme::default(),
            scenario,
            planner: Planner::new(),
            circles: Vec::new(),
            obstacles: Obstacles::default(),
            plans: Vec::new(),
            plan_errors: Vec::new(),
            scene: Scene::default(),
            options: scene::Options::default(),
            camera: Camera::fit(DVec2::ZERO, DVec2::ONE, size.physical(), 0.0),
            size,
            frames: 0,
            labels: Default::default(),
            dirty: true,
            history: History::default(),
            drag: None,
            revision: 0,
            notify: Some(true),
            plan_ms: 0.0,
            timings: Timings::default(),
            default_margin: 10.0,
            on_change: None,
            replan_pending: false,
            observed_size: None,
            marker_s: None,
            whole: None,
            time: 0.0,
            best: None,
            scaled: None,
        };
        if let Some(o) = state.scenario.obstacles.first() {
            state.default_margin = o.margin;
        }
        state.replan()?;
        state.fit();
        Ok(state)
    }

    /// Plans every vehicle again (after any edit), timing it.
    pub(crate) fn replan(&mut self) -> Result<(), String> {
        let t0 = now_ms();
        self.replan_pending = false;
        // Replanning follows every edit: the circle buffer is reused, as are the planner's.
        self.circles.clear();
        self.circles
            .extend(self.scenario.obstacles.iter().map(|o| o.safety_circle()));
        self.obstacles
            .set(&self.circles)
            .map_err(|e| e.to_string())?;
        self.best = None;
        let n = self.scenario.vehicles.len();
        if veer_formats::plan::planned_whole(&self.scenario) {
            // Planned whole (in time, or a route) by the page's extras wasm, which hands the
            // result to `set_planned`; until then the last plans it gave stay on show.
            if self.whole.is_none() || self.plans.len() != n {
                self.whole = None;
                self.show_plans(std::iter::repeat_with(|| Err(None)).take(n));
            }
        } else {
            self.whole = None;
            self.plans.clear();
            self.plan_errors.clear();
            for i in 0..n {
                let v = &self.scenario.vehicles[i];
                let (start, goal) = (v.start.to_pose(), v.goal.to_pose());
                let plan = self
                    .planner
                    .plan_first(&self.obstacles, start, goal, v.turn_radius);
                self.push_plan(plan.map_err(Some));
            }
        }
        self.plan_ms = now_ms() - t0;
        self.revision += 1;
        self.after_plan();
        Timings::push(&mut self.timings.replan_ms, self.plan_ms);
        Ok(())
    }

    /// Takes what the extras wasm planned for scenario revision `revision` (as `veer plan` plans
    /// it, numbers from [`veer_formats::timeline::wire::encode`]): a scene in time is shown as planned;
    /// a static scene keeps its first answer's candidates (the book's construction) and shows
    /// this plan's chosen path, the shortest. Returns false, changing nothing, for a stale
    /// revision.
    pub(crate) fn set_planned(&mut self, wire: &[f64], revision: u64) -> Result<bool, String> {
        if revision != self.revision {
            return Ok(false);
        }
        let decoded = veer_formats::timeline::wire::decode(wire).map_err(|e| e.to_string())?;
        if decoded.plans.len() != self.scenario.vehicles.len() {
            return Err("the plan is for another scene".into());
        }
        if veer_formats::plan::planned_whole(&self.scenario) {
            self.show_plans(decoded.plans.into_iter().map(|p| p.map_err(Some)));
            let flown = if decoded.flown.iter().any(Option::is_some) {
                decoded.flown
            } else {
                Vec::new()
            };
            self.whole = Some(Whole {
                marks: decoded.marks,
                flown,
                duration: decoded.duration,
                revision,
            });
        } else {
            // A static scene has one vehicle.
            let best = decoded.plans.into_iter().next().and_then(Result::ok);
            self.best = Some((revision, best));
        }
        self.after_plan();
        self.notify.get_or_insert(false);
        Ok(true)
    }

    /// Something on show changed, not the scenario (a layer, the selection, the time): draw
    /// it at the next frame and tell the page then.
    pub(crate) fn redraw(&mut self) {
        self.dirty = true;
        self.notify.get_or_insert(false);
    }

    /// Shows `plans` (one per vehicle) in place of those on show: each a plan, or why there is
    /// none (`None`: not planned yet).
    fn show_plans(
        &mut self,
        plans: impl Iterator<Item = Result<VehicleAvoidance, Option<AvoidError>>>,
    ) {
        self.plans.clear();
        self.plan_errors.clear();
        for plan in plans {
            self.push_plan(plan);
        }
    }

    /// Appends one vehicle's plan, or why it has none (`None`: not planned yet).
    fn push_plan(&mut self, plan: Result<VehicleAvoidance, Option<AvoidError>>) {
        let (plan, error) = match plan {
            Ok(a) => (Some(a), None),
            Err(e) => (None, e),
        };
        self.plans.push(plan);
        self.plan_errors.push(error);
    }

    /// The scenario revision of the plan shown of a scene planned whole.
    pub(crate) fn whole_revision(&self) -> Option<u64> {
        self.whole.as_ref().map(|w| w.revision)
    }

    /// The plan in time the timeline plays: a scene planned whole that is in time.
    pub(crate) fn timeline(&self) -> Option<&Whole> {
        self.whole
            .as_ref()
            .filter(|_| veer_formats::timeline::is_timed(&self.scenario))
    }

    /// Follows new plans: the timeline's time and the profile marker.
    fn after_plan(&mut self) {
        self.options.time = self.timeline().map(|tl| self.time.clamp(0.0, tl.duration));
        if let Some(s) = self.marker_s {
            self.options.marker = self.profiled_path().map(|p| p.pose_at(s).position);
        }
        self.dirty = true;
    }

    /// The obstacles as the planner sees them (for clearances).
    pub(crate) fn obstacles(&self) -> &Obstacles {
        &self.obstacles
    }

    /// Replaces the scenario (an undo, a load, a preset) after validating it; the old one
    /// becomes an undo step when `record` is set. On error nothing changes.
    pub(crate) fn set_scenario(&mut self, scenario: Scenario, record: bool) -> Result<(), String> {
        scenario.validate().map_err(|e| e.to_string())?;
        let before = std::mem::replace(&mut self.scenario, scenario);
        if let Err(e) = self.replan() {
            self.scenario = before;
            self.replan()?;
            return Err(e);
        }
        if record {
            self.history.record(before);
        }
        self.forget_missing_targets();
        self.notify = Some(true);
        Ok(())
    }

    /// Applies `edit` to the scenario as one undo step; replans when it changed something.
    /// Returns whether it did.
    pub(crate) fn edit(
        &mut self,
        edit: impl FnOnce(&mut Scenario) -> bool,
    ) -> Result<bool, String> {
        let mut next = self.scenario.clone();
        if !edit(&mut next) {
            return Ok(false);
        }
        self.set_scenario(next, true).map(|()| true)
    }

    /// Undo (`back`) or redo; returns whether there was a step.
    pub(crate) fn step_history(&mut self, back: bool) -> Result<bool, String> {
        self.end_drag(false);
        let other = if back {
            self.history.undo(&self.scenario)
        } else {
            self.history.redo(&self.scenario)
        };
        match other {
            Some(s) => self.set_scenario(s, false).map(|()| true),
            None => Ok(false),
        }
    }

    /// Adds an obstacle at world point `at` (rounded to the zoom's resolution), 24 CSS px in
    /// radius with the default margin, as one undo step, and selects it.
    pub(crate) fn add_obstacle_at(&mut self, at: DVec2) -> Result<bool, String> {
        let m = self.metres_per_css_px();
        let q = veer_picture::edit::quantum(m);
        let centre = at.map(|c| veer_picture::edit::round_to(c, q));
        let radius = veer_picture::edit::round_to(NEW_OBSTACLE_PX * m, q);
        let margin = self.default_margin;
        let mut added = None;
        let changed = self.edit(|sc| {
            added = veer_picture::edit::ops::add_obstacle(sc, centre, radius, margin);
            added.is_some()
        })?;
        if let Some(i) = added {
            self.options.selected = Some(Target::Obstacle(i));
        }
        Ok(changed)
    }

    /// The vehicle the panel's numbers and a new waypoint are for: the selected one (its pose
    /// or waypoint), else the first.
    pub(crate) fn selected_vehicle(&self) -> usize {
        match self.options.selected {
            Some(t @ (Target::Start(_) | Target::Goal(_) | Target::Waypoint(..))) => t.index(),
            _ => 0,
        }
    }

    /// Adds a waypoint with a free heading to the selected vehicle's route, at world point
    /// `at` (rounded to the zoom's resolution) where given, else halfway along its longest
    /// straight line between stops ([`veer_picture::edit::ops::add_waypoint`]), as one undo
    /// step, and selects it. A full route is refused with the format's error, naming the field.
    pub(crate) fn add_waypoint_at(&mut self, at: Option<DVec2>) -> Result<bool, String> {
        let q = veer_picture::edit::quantum(self.metres_per_css_px());
        let at = at.map(|p| p.map(|c| veer_picture::edit::round_to(c, q)));
        let i = self.selected_vehicle();
        let mut added = None;
        let changed = self.edit(|sc| {
            added = veer_picture::edit::ops::add_waypoint(sc, i, at);
            added.is_some()
        })?;
        if let Some(k) = added {
            self.options.selected = Some(Target::Waypoint(i, k));
        }
        Ok(changed)
    }

    /// The time the scene is shown at (s): the timeline's, or 0 for a static scene.
    pub(crate) fn shown_time(&self) -> f64 {
        self.options.time.unwrap_or(0.0)
    }

    /// Where each UAV is at the time shown, along its chosen path at its speed (at the goal
    /// once arrived); `None` without a path or a speed, or for a static scene.
    pub(crate) fn flying(&self) -> Vec<Option<DVec2>> {
        let t = self.options.time;
        self.scenario
            .vehicles
            .iter()
            .zip(&self.plans)
            .enumerate()
            .map(|(i, (v, plan))| {
                // A team arriving together flies its stretched paths at their own speeds.
                let flown = self.timeline().and_then(|tl| tl.flown.get(i)?.as_ref());
                let (path, speed) = match flown {
                    Some(f) => (&f.path, f.speed),
                    None => (plan.as_ref()?.chosen_path()?, v.speed?),
                };
                let s = (speed * t?).clamp(0.0, path.length());
                Some(path.pose_at(s).position)
            })
            .collect()
    }

    /// Shows the scene at time `t` (s, clamped to the timeline); ignored for a static scene.
    pub(crate) fn set_time(&mut self, t: f64) {
        let Some(tl) = self.timeline() else { return };
        if !t.is_finite() {
            return;
        }
        self.time = t.clamp(0.0, tl.duration);
        if self.options.time != Some(self.time) {
            self.options.time = Some(self.time);
            self.redraw();
        }
    }

    /// Starts dragging `target` grabbed at world point `at`.
    pub(crate) fn begin_drag(&mut self, target: Target, at: DVec2) {
        if let Some(drag) = Drag::begin_at(&self.scenario, target, at, self.shown_time()) {
            self.drag = Some((drag, self.scenario.clone()));
            self.options.selected = Some(target.object());
            // The panel shows the selection: tell the page at the next frame.
            self.redraw();
        }
    }

    /// Follows the pointer at world point `at` with the drag in progress; replans on a change.
    pub(crate) fn drag_to(&mut self, at: DVec2) -> Result<(), String> {
        let m = self.metres_per_css_px();
        let Some((drag, _)) = &self.drag else {
            return Ok(());
        };
        let drag = *drag;
        let snapshot = self.scenario.clone();
        if drag.update(&mut self.scenario, at, m) {
            if self.scenario.validate().is_err() {
                self.scenario = snapshot;
                return Ok(());
            }
            // Planned at the next frame, once for however many moves came in between: a big
            // scene plans on the latest state only.
            self.replan_pending = true;
            self.redraw();
        }
        Ok(())
    }

    /// Replans if a drag moved something since the last frame (called before drawing).
    pub(crate) fn replan_if_pending(&mut self) -> Result<(), String> {
        if self.replan_pending {
            self.replan()?;
        }
        Ok(())
    }

    /// Ends the drag: keeps the result as one undo step, or (`keep` false, e.g. a cancelled
    /// pointer) restores the scene from before it.
    pub(crate) fn end_drag(&mut self, keep: bool) {
        let Some((_, before)) = self.drag.take() else {
            return;
        };
        if keep {
            if self.history.record_if_changed(&before, &self.scenario) {
                self.notify = Some(true);
            }
        } else if before != self.scenario {
            self.scenario = before;
            let _ = self.replan();
            self.notify = Some(true);
        }
    }

    /// The first vehicle's chosen path (what the profile plot shows).
    pub(crate) fn profiled_path(&self) -> Option<&veer_core::path::Path> {
        self.flown(0).map(|(_, p)| p)
    }

    /// Vehicle `i`'s path drawn as the chosen one, and which it is: that of its plan as `veer
    /// plan` plans it once the page has it ([`AppState::set_planned`]), else of the first answer.
    fn flown(&self, i: usize) -> Option<(Chosen, &Path)> {
        scene::shown_chosen(best_slice(&self.best), i, self.plans.get(i)?)
    }

    /// Marks arc length `s` of the profiled path (clamped), or nothing.
    pub(crate) fn set_marker(&mut self, s: Option<f64>) {
        let s = s.filter(|s| s.is_finite());
        let point = s.and_then(|s| self.profiled_path().map(|p| p.pose_at(s).position));
        let s = point.and(
            s.zip(self.profiled_path())
                .map(|(s, p)| s.clamp(0.0, p.length())),
        );
        if (s, point) != (self.marker_s, self.options.marker) {
            (self.marker_s, self.options.marker) = (s, point);
            self.redraw();
        }
    }

    /// Marks the profiled path where the pointer (world `at`) is within `slop_px` of it.
    pub(crate) fn hover_path(&mut self, at: DVec2, slop_px: f64) {
        let reach = slop_px * self.metres_per_css_px();
        let s = self
            .profiled_path()
            .and_then(|p| p.closest(at))
            .filter(|&(_, d)| d <= reach)
            .map(|(s, _)| s);
        self.set_marker(s);
    }

    /// Metres per CSS pixel at the current zoom.
    pub(crate) fn metres_per_css_px(&self) -> f64 {
        self.size.pixel_ratio / self.camera.pixels_per_metre
    }

    /// Drops hover and selection that point at objects no longer there.
    fn forget_missing_targets(&mut self) {
        for t in [&mut self.options.hover, &mut self.options.selected] {
            if t.is_some_and(|t| !t.exists_in(&self.scenario)) {
                *t = None;
            }
        }
        self.dirty = true;
    }

    /// Aims the camera at everything: poses, obstacles' safety circles and the planned paths
    /// (`scene::bounds`, as the figures fit them).
    pub(crate) fn fit(&mut self) {
        let (lo, hi) = scene::bounds(&self.scenario, &self.plans, best_slice(&self.best));
        self.camera.resize(self.size.physical());
        self.camera
            .fit_to(lo, hi, FIT_MARGIN_CSS * self.size.pixel_ratio);
        self.dirty = true;
    }

    /// Follows a new canvas size (keeps what is at the centre, and the zoom).
    pub(crate) fn resize(&mut self, size: CanvasSize) {
        let [w, h] = size.physical();
        self.size = size;
        self.gpu.resize(w, h);
        self.camera
            .resize([self.gpu.config.width, self.gpu.config.height]);
        self.dirty = true;
    }

    /// Builds the scene and draws it to the canvas, timing the CPU side (scene build, buffer
    /// fill, encoding, submit).
    pub(crate) fn render(&mut self) -> Result<(), String> {
        let t0 = now_ms();
        let result = self.render_frame();
        Timings::push(&mut self.timings.frame_ms, now_ms() - t0);
        result
    }

    fn render_frame(&mut self) -> Result<(), String> {
        self.options.pixel_ratio = self.size.pixel_ratio as f32;
        scene::build_flown(
            &mut self.scene,
            &self.scenario,
            &self.plans,
            best_slice(&self.best),
            self.whole.as_ref().map_or(&[], |w| &w.flown),
            &self.camera,
            &self.theme,
            &self.options,
        );
        if let Some(tl) = &self.whole {
            scene::mark_approaches(
                &mut self.scene,
                &tl.marks,
                &self.camera,
                &self.theme,
                &self.options,
            );
        }
        let texture = match self.gpu.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(t)
            | wgpu::CurrentSurfaceTexture::Suboptimal(t) => t,
            // A validation error also reaches the page through wgpu's error callback; like a
            // timeout or an occluded canvas, this frame is skipped and the next one tries again.
            wgpu::CurrentSurfaceTexture::Timeout
            | wgpu::CurrentSurfaceTexture::Occluded
            | wgpu::CurrentSurfaceTexture::Validation => return Ok(()),
            wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Lost => {
                self.gpu
                    .surface
                    .configure(&self.gpu.device, &self.gpu.config);
                return Ok(());
            }
        };
        let target = texture.texture.create_view(&Default::default());
        let view: View = self.camera.view();
        let commands = self.renderer.render(
            &self.gpu.device,
            &self.gpu.queue,
            &target,
            view,
            &self.scene.frame,
        );
        self.gpu.queue.submit([commands]);
        self.gpu.queue.present(texture);
        self.frames += 1;
        self.dirty = false;
        Ok(())
    }

    /// Draws the current view into the canvas at `scale` physical pixels per CSS pixel, for a
    /// PNG export the page reads from the canvas at once; [`AppState::end_scaled`] (or the next
    /// frame) goes back. Returns the size drawn, in pixels.
    pub(crate) fn render_scaled(&mut self, scale: f64) -> Result<[u32; 2], String> {
        if !(scale.is_finite() && (0.25..=8.0).contains(&scale)) {
            return Err(format!("an image scale is from 0.25 to 8, not {scale}"));
        }
        self.end_scaled();
        let [w, h] = self.size.css.map(|c| (c * scale).round().max(1.0) as u32);
        let max = self.gpu.device.limits().max_texture_dimension_2d;
        if w.max(h) > max {
            return Err(format!(
                "{w} × {h} px is more than this GPU draws ({max} px a side); choose a smaller scale"
            ));
        }
        let zoom = f64::from(w) / f64::from(self.gpu.config.width);
        self.scaled = Some((self.size, self.camera));
        self.size = CanvasSize {
            pixel_ratio: scale,
            device_px: Some([w, h]),
            ..self.size
        };
        self.gpu.resize(w, h);
        self.camera.resize([w, h]);
        self.camera.pixels_per_metre *= zoom;
        self.render()?;
        Ok([w, h])
    }

    /// Back to the canvas's own size and view after [`AppState::render_scaled`].
    pub(crate) fn end_scaled(&mut self) {
        if let Some((size, camera)) = self.scaled.take() {
            self.size = size;
            let [w, h] = size.physical();
            self.gpu.resize(w, h);
            self.camera = camera;
            self.dirty = true;
        }
    }

    /// CSS pixel (origin top-left of the canvas) of a world point.
    pub(crate) fn world_to_css(&self, p: DVec2) -> DVec2 {
        self.camera.world_to_screen(p) / self.size.pixel_ratio
    }

    /// Named points and the colours drawn there, from the current scene.
    pub(crate) fn probes(&self) -> Vec<Probe> {
        let t = &self.theme;
        let mut probes = Vec::new();
        // A grid cell's centre near the top-left corner: only background there.
        let step = scene::grid::spacing(
            self.camera.pixels_per_metre,
            scene::grid::MIN_SPACING_PX * self.size.pixel_ratio,
        );
        let corner = self
            .camera
            .screen_to_world(DVec2::splat(8.0 * self.size.pixel_ratio));
        let cell = DVec2::new(
            (corner.x / step).ceil() + 0.5,
            (corner.y / step).floor() - 0.5,
        ) * step;
        probes.push(Probe {
            name: "background",
            world: cell,
            color: t.background,
        });
        for o in &self.scenario.obstacles {
            probes.push(Probe {
                name: "obstacle",
                world: o.center(),
                color: t.obstacle_fill,
            });
        }
        for v in &self.scenario.vehicles {
            probes.push(Probe {
                name: "start",
                world: v.start.to_pose().position,
                color: t.start,
            });
        }
        for i in 0..self.scenario.vehicles.len() {
            // Half-way along the chosen path's longest segment (clear of the circles it touches
            // at its ends, where a pointer would grab a safety circle's edge).
            if let Some((chosen, path)) = self.flown(i) {
                let color = match chosen {
                    Chosen::Direct => t.chosen_direct,
                    Chosen::Left => t.left_path,
                    Chosen::Right => t.right_path,
                };
                let (mut s, mut at) = (0.0, None);
                let mut longest = 0.0;
                for seg in path.segments() {
                    let l = seg.length();
                    if l > longest {
                        (longest, at) = (l, Some(s + l / 2.0));
                    }
                    s += l;
                }
                // A zero-length path (start = goal) has no segment: no probe.
                if let Some(at) = at {
                    probes.push(Probe {
                        name: "chosen",
                        world: path.pose_at(at).position,
                        color,
                    });
                }
            }
        }
        probes
    }

    /// The result in words, for the canvas's accessible label.
    pub(crate) fn describe(&self) -> String {
        let mut parts = Vec::new();
        for (i, (v, plan)) in self.scenario.vehicles.iter().zip(&self.plans).enumerate() {
            let error = plan
                .as_ref()
                .map_or(self.plan_errors[i].as_ref(), |p| p.chosen.as_ref().err());
            let text = match (self.flown(i), error) {
                (Some((c, path)), _) => {
                    let how = match c {
                        Chosen::Direct => "the direct path",
                        Chosen::Left => "round the obstacle on its left",
                        Chosen::Right => "round the obstacle on its right",
                    };
                    format!("{} flies {how}, {:.0} m", v.id, path.length())
                }
                (None, Some(e)) => format!(
                    "{}: {}",
                    v.id,
                    e.describe(|k| self.scenario.obstacle_name(k))
                ),
                (None, None) => format!("{}: no plan", v.id),
            };
            parts.push(text);
        }
        if parts.is_empty() {
            "No vehicles.".to_owned()
        } else {
            parts.join("; ")
        }
    }
}
