//! The JSON the page reads: `App.panel()` (what the panel shows) and `App.debugState()` (what
//! was drawn, for tests). Typed `Serialize` structs borrowing the app's state, so the shapes
//! are written down here; cheaper in wasm than building `serde_json::Value`s.

use glam::DVec2;
use serde::Serialize;

use super::app::AppState;
use veer_core::avoid::VehicleAvoidance;
use veer_formats::scenario::Scenario;
use veer_picture::edit::{self, Target};
use veer_picture::scene::Layer;
use veer_picture::summary;
use veer_picture::theme::Theme;

type Point = [f64; 2];

#[derive(Serialize)]
pub struct Panel<'a> {
    revision: u64,
    backend: &'static str,
    plan_ms: f64,
    can_undo: bool,
    can_redo: bool,
    obstacles: usize,
    default_margin: f64,
    layers: Layers,
    vehicle: Option<FirstVehicle<'a>>,
    selected: Option<Selected<'a>>,
    marker_s: Option<f64>,
    hover: Option<Hover>,
    vehicles: Vec<Option<VehicleReport>>,
    timeline: Option<Timeline>,
    /// Present for a scene planned whole by the extras (in time, or a route).
    whole: Option<WholeReport>,
    description: String,
    /// The scenario asks its vehicles to arrive together (`arrive_together`).
    arrive_together: bool,
    /// The time asked for (`arrival_time`), if any.
    arrival_time: Option<f64>,
}

/// A scene planned whole ([`veer_formats::plan::planned_whole`]): the revision of the plan shown
/// (`None` until the first lands).
#[derive(Serialize)]
struct WholeReport {
    planned_revision: Option<u64>,
}

#[derive(Serialize)]
struct Layers {
    direct: bool,
    left: bool,
    right: bool,
    construction: bool,
    chosen: bool,
}

#[derive(Serialize)]
struct FirstVehicle<'a> {
    id: &'a str,
    turn_radius: f64,
    speed: Option<f64>,
}

/// The selected object's editable values (an obstacle's, a pose's or a waypoint's fields; a
/// waypoint's `index` is its vehicle's, `waypoint` its place in the route).
#[derive(Serialize)]
struct Selected<'a> {
    kind: &'static str,
    index: usize,
    id: &'a str,
    x: f64,
    y: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    waypoint: Option<usize>,
    /// A waypoint's: the one given, else the one its route passes it at (`heading_free`).
    #[serde(skip_serializing_if = "Option::is_none")]
    heading: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    heading_free: Option<bool>,
    #[serde(skip_serializing_if = "Option::is_none")]
    radius: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    margin: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    velocity: Option<Point>,
    #[serde(skip_serializing_if = "Option::is_none")]
    turn_radius: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    speed: Option<Option<f64>>,
}

#[derive(Serialize)]
struct Hover {
    kind: &'static str,
    index: usize,
}

#[derive(Serialize)]
struct VehicleReport {
    id: String,
    chosen: Option<&'static str>,
    reason: String,
    profiles: Option<Profiles>,
    paths: Vec<PathRow>,
    fault: Option<Fault>,
}

#[derive(Serialize)]
struct PathRow {
    name: &'static str,
    word: String,
    length: f64,
    /// Null where infinite (no obstacle).
    min_clearance: f64,
    chosen: bool,
}

#[derive(Serialize)]
struct Fault {
    message: String,
    css: Point,
}

/// Each path's curvature profile for the plot ([`summary::Profile`]).
#[derive(Serialize)]
struct Profiles {
    direct: summary::Profile,
    #[serde(skip_serializing_if = "Option::is_none")]
    left: Option<summary::Profile>,
    #[serde(skip_serializing_if = "Option::is_none")]
    right: Option<summary::Profile>,
}

/// A scene in time: the time shown, the duration, the scenario revision the plan in time shown
/// is of (the page shows that plan's JSON), and where each UAV is at the time shown (world
/// metres; null without a path or speed).
#[derive(Serialize)]
struct Timeline {
    time: f64,
    duration: Option<f64>,
    planned_revision: Option<u64>,
    uavs: Vec<Option<Point>>,
}

/// What the panel shows (see `www/ui.js`).
pub fn panel(s: &AppState) -> Panel<'_> {
    let o = &s.options;
    Panel {
        revision: s.revision,
        backend: s.gpu.backend.label(),
        plan_ms: s.plan_ms,
        can_undo: s.history.can_undo(),
        can_redo: s.history.can_redo(),
        obstacles: s.scenario.obstacles.len(),
        default_margin: s.default_margin,
        layers: Layers {
            direct: o.shown.direct,
            left: o.shown.left,
            right: o.shown.right,
            construction: o.shown.construction,
            chosen: o.show_chosen,
        },
        vehicle: s.scenario.vehicles.first().map(|v| FirstVehicle {
            id: &v.id,
            turn_radius: v.turn_radius,
            speed: v.speed,
        }),
        selected: o.selected.and_then(|t| selected(&s.scenario, &s.plans, t)),
        marker_s: s.marker_s,
        hover: o.hover.map(|t| Hover {
            kind: t.kind(),
            index: t.index(),
        }),
        vehicles: (0..s.scenario.vehicles.len())
            .map(|i| vehicle(s, i))
            .collect(),
        timeline: veer_formats::timeline::is_timed(&s.scenario).then(|| Timeline {
            time: s.shown_time(),
            duration: s.timeline().map(|t| t.duration),
            planned_revision: s.timeline().map(|t| t.revision),
            uavs: s.flying().iter().map(|p| p.map(|p| p.to_array())).collect(),
        }),
        whole: veer_formats::plan::planned_whole(&s.scenario).then(|| WholeReport {
            planned_revision: s.whole_revision(),
        }),
        description: s.describe(),
        arrive_together: s.scenario.together(),
        arrival_time: s.scenario.arrival_time,
    }
}

fn vehicle(s: &AppState, i: usize) -> Option<VehicleReport> {
    let plan = match (&s.plans[i], &s.plan_errors[i]) {
        (Some(p), _) => Ok(p),
        (None, Some(e)) => Err(e),
        (None, None) => return None,
    };
    let sum = summary::vehicle(&s.scenario, i, plan, s.obstacles());
    Some(VehicleReport {
        id: sum.id,
        chosen: sum.chosen,
        reason: sum.reason,
        profiles: plan.ok().map(profiles),
        paths: sum
            .paths
            .into_iter()
            .map(|p| PathRow {
                name: p.name,
                word: p.word,
                length: p.length,
                min_clearance: p.min_clearance,
                chosen: p.chosen,
            })
            .collect(),
        fault: sum.fault.map(|f| Fault {
            message: f.message,
            css: s.world_to_css(f.at).to_array(),
        }),
    })
}

fn profiles(plan: &VehicleAvoidance) -> Profiles {
    let one = summary::profile;
    let side = |side| plan.candidate(side).map(|c| one(&c.path));
    Profiles {
        direct: one(&plan.direct),
        left: side(veer_core::avoid::Side::Left),
        right: side(veer_core::avoid::Side::Right),
    }
}

/// The selected object's editable values.
fn selected<'a>(
    s: &'a Scenario,
    plans: &[Option<VehicleAvoidance>],
    t: Target,
) -> Option<Selected<'a>> {
    let none = Selected {
        kind: "",
        index: t.index(),
        id: "",
        x: 0.0,
        y: 0.0,
        waypoint: None,
        heading: None,
        heading_free: None,
        radius: None,
        margin: None,
        velocity: None,
        turn_radius: None,
        speed: None,
    };
    Some(match t.object() {
        Target::Obstacle(i) => {
            let o = s.obstacles.get(i)?;
            let v = o.velocity();
            Selected {
                kind: "obstacle",
                id: &o.id,
                x: o.x,
                y: o.y,
                radius: Some(o.radius),
                margin: Some(o.margin),
                velocity: Some([v.x, v.y]),
                ..none
            }
        }
        Target::Start(i) | Target::Goal(i) => {
            let v = s.vehicles.get(i)?;
            let (kind, p) = if matches!(t.object(), Target::Start(_)) {
                ("start", v.start)
            } else {
                ("goal", v.goal)
            };
            Selected {
                kind,
                id: &v.id,
                x: p.x,
                y: p.y,
                heading: Some(p.heading),
                turn_radius: Some(v.turn_radius),
                speed: Some(v.speed),
                ..none
            }
        }
        Target::Waypoint(i, k) => {
            let v = s.vehicles.get(i)?;
            let w = v.waypoints.get(k)?;
            Selected {
                kind: "waypoint",
                id: &v.id,
                x: w.x,
                y: w.y,
                waypoint: Some(k),
                heading: veer_picture::edit::waypoint_heading(v, plans.get(i)?.as_ref(), k),
                heading_free: Some(w.heading.is_none()),
                ..none
            }
        }
        _ => return None,
    })
}

#[derive(Serialize)]
pub struct Debug<'a> {
    backend: &'static str,
    frames: u32,
    revision: u64,
    canvas_px: [u32; 2],
    pixel_ratio: f64,
    size_from: &'static str,
    background: String,
    draw_calls: usize,
    /// Per layer, bottom first: `[index in Layer::ALL, discs, strokes, glyphs]`.
    layers: Vec<[u32; 4]>,
    notes: Vec<NoteReport<'a>>,
    marker_css: Option<Point>,
    time: Option<f64>,
    uavs_css: Vec<Option<Point>>,
    description: String,
    pixels_per_metre: f64,
    probes: Vec<Probe>,
    obstacles: Vec<ObstacleReport<'a>>,
    vehicles: Vec<PoseReport<'a>>,
    chosen: Vec<Option<&'static str>>,
    candidates: Vec<usize>,
    colors: Colors,
}

#[derive(Serialize)]
struct NoteReport<'a> {
    text: &'a str,
    css: Point,
}

#[derive(Serialize)]
struct Probe {
    name: &'static str,
    css: Point,
    color: String,
}

#[derive(Serialize)]
struct ObstacleReport<'a> {
    id: &'a str,
    css: Point,
    velocity_handle: Option<Point>,
    radius_css: f64,
    safety_css: f64,
}

#[derive(Serialize)]
struct PoseReport<'a> {
    id: &'a str,
    start: Point,
    goal: Point,
    start_handle: Point,
    goal_handle: Point,
}

/// The theme's colours the page's own drawing and swatches use (the swatches of the panel, the
/// profile plot's marker), as CSS.
#[derive(Serialize)]
pub struct Colors {
    left: String,
    right: String,
    direct: String,
    chosen_direct: String,
    highlight: String,
    uav: String,
    velocity: String,
}

/// What the app drew: backend, frame count, canvas size, draw calls and instances per layer,
/// the result in words, probe points (CSS pixel positions with the colour drawn there), and
/// where each object and handle is on screen. End-to-end tests compare these to the pixels and
/// aim their pointer moves with them.
pub fn debug(s: &AppState) -> Debug<'_> {
    let css = |p: DVec2| s.world_to_css(p).to_array();
    let m = s.metres_per_css_px();
    let t = s.shown_time();
    let theme = &s.theme;
    let count = |r: std::ops::Range<u32>| r.end - r.start;
    Debug {
        backend: s.gpu.backend.label(),
        frames: s.frames,
        revision: s.revision,
        canvas_px: [s.gpu.config.width, s.gpu.config.height],
        pixel_ratio: s.size.pixel_ratio,
        size_from: if s.size.device_px.is_some() {
            "resize-observer"
        } else {
            "css"
        },
        background: theme.background.css(),
        draw_calls: s.scene.frame.draw_calls(),
        layers: (0..Layer::ALL.len())
            .map(|i| {
                let [d, k, g] = s.scene.ranges(Layer::ALL[i]);
                [i as u32, count(d), count(k), count(g)]
            })
            .collect(),
        notes: s
            .scene
            .notes
            .iter()
            .map(|n| NoteReport {
                text: &n.text,
                css: (n.screen / s.size.pixel_ratio).to_array(),
            })
            .collect(),
        marker_css: s.options.marker.map(css),
        time: s.options.time,
        uavs_css: s.flying().iter().map(|p| p.map(css)).collect(),
        description: s.describe(),
        pixels_per_metre: s.camera.pixels_per_metre,
        probes: s
            .probes()
            .iter()
            .map(|p| Probe {
                name: p.name,
                css: css(p.world),
                color: p.color.css(),
            })
            .collect(),
        obstacles: s
            .scenario
            .obstacles
            .iter()
            .map(|o| ObstacleReport {
                id: &o.id,
                css: css(o.center_at(t)),
                velocity_handle: o.is_moving().then(|| css(edit::velocity_handle(o, t))),
                radius_css: o.radius / m,
                safety_css: o.safety_radius() / m,
            })
            .collect(),
        vehicles: s
            .scenario
            .vehicles
            .iter()
            .map(|v| {
                let (a, b) = (v.start.to_pose(), v.goal.to_pose());
                PoseReport {
                    id: &v.id,
                    start: css(a.position),
                    goal: css(b.position),
                    start_handle: css(edit::heading_handle(a, m)),
                    goal_handle: css(edit::heading_handle(b, m)),
                }
            })
            .collect(),
        chosen: s
            .plans
            .iter()
            .map(|p| {
                p.as_ref()
                    .and_then(|p| p.chosen.as_ref().ok())
                    .map(|c| c.name())
            })
            .collect(),
        candidates: s
            .plans
            .iter()
            .map(|p| p.as_ref().map_or(0, |p| p.candidates.len()))
            .collect(),
        colors: colors(theme),
    }
}

/// [`Colors`] of `theme`.
pub fn colors(theme: &Theme) -> Colors {
    Colors {
        left: theme.left_path.css(),
        right: theme.right_path.css(),
        direct: theme.direct_path.css(),
        chosen_direct: theme.chosen_direct.css(),
        highlight: theme.highlight.css(),
        uav: theme.uav.css(),
        velocity: theme.velocity.css(),
    }
}

/// `value` as JSON (plain data: it cannot fail).
pub fn to_json(value: &impl Serialize) -> String {
    serde_json::to_string(value).expect("the panel and debug state serialise")
}
