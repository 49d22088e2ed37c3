//! Editing a scenario by hand (pure Rust, no web types): what the pointer can grab
//! ([`hit()`]), dragging it ([`drag`]), the keyboard's and panel's edits ([`ops`]), and undo/redo
//! ([`history`]). The web layer only turns events into these calls.

use glam::DVec2;

use veer_core::avoid::VehicleAvoidance;
use veer_formats::scenario::Vehicle;

pub mod drag;
pub mod history;
pub mod hit;
pub mod ops;

pub use drag::Drag;
pub use history::History;
pub use hit::{
    heading_handle, hit, hit_at, velocity_handle, waypoint_handle, HEADING_HANDLE_PX,
    VELOCITY_ARROW_S,
};

/// Something the user can grab or select.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Target {
    /// An obstacle's body: dragging moves it.
    Obstacle(usize),
    /// An obstacle's safety-circle edge: dragging resizes its margin.
    ObstacleEdge(usize),
    /// A vehicle's start pose: dragging moves it.
    Start(usize),
    /// A vehicle's goal pose.
    Goal(usize),
    /// The heading handle of a start pose: dragging rotates it.
    StartHeading(usize),
    /// The heading handle of a goal pose.
    GoalHeading(usize),
    /// The tip of a moving obstacle's velocity arrow: dragging sets its velocity.
    Velocity(usize),
    /// Waypoint `.1` of vehicle `.0`'s route: dragging moves it.
    Waypoint(usize, usize),
    /// A waypoint's heading knob ([`waypoint_heading`]): dragging gives the waypoint that heading.
    WaypointHeading(usize, usize),
}

impl Target {
    /// The object a handle belongs to (an edge → its obstacle, a heading handle → its pose), so
    /// that selection and keyboard edits act on the whole object.
    pub fn object(self) -> Target {
        match self {
            Target::ObstacleEdge(i) | Target::Velocity(i) => Target::Obstacle(i),
            Target::StartHeading(i) => Target::Start(i),
            Target::GoalHeading(i) => Target::Goal(i),
            Target::WaypointHeading(i, k) => Target::Waypoint(i, k),
            t => t,
        }
    }

    /// Whether the target still exists in `scenario`.
    pub fn exists_in(self, scenario: &veer_formats::scenario::Scenario) -> bool {
        match self.object() {
            Target::Obstacle(i) => i < scenario.obstacles.len(),
            Target::Start(i) | Target::Goal(i) => i < scenario.vehicles.len(),
            Target::Waypoint(i, k) => scenario
                .vehicles
                .get(i)
                .is_some_and(|v| k < v.waypoints.len()),
            _ => false,
        }
    }

    /// Machine-readable kind for the page: `"obstacle"`, `"edge"`, `"start"`, `"goal"`,
    /// `"start-heading"`, `"goal-heading"`, `"velocity"`, `"waypoint"`, `"waypoint-heading"`.
    pub fn kind(self) -> &'static str {
        match self {
            Target::Obstacle(_) => "obstacle",
            Target::ObstacleEdge(_) => "edge",
            Target::Start(_) => "start",
            Target::Goal(_) => "goal",
            Target::StartHeading(_) => "start-heading",
            Target::GoalHeading(_) => "goal-heading",
            Target::Velocity(_) => "velocity",
            Target::Waypoint(..) => "waypoint",
            Target::WaypointHeading(..) => "waypoint-heading",
        }
    }

    /// The index of its obstacle or vehicle.
    pub fn index(self) -> usize {
        match self {
            Target::Obstacle(i)
            | Target::ObstacleEdge(i)
            | Target::Start(i)
            | Target::Goal(i)
            | Target::StartHeading(i)
            | Target::GoalHeading(i)
            | Target::Velocity(i)
            | Target::Waypoint(i, _)
            | Target::WaypointHeading(i, _) => i,
        }
    }

    /// The index of its waypoint in the vehicle's route, for a waypoint or its knob.
    pub fn waypoint(self) -> Option<usize> {
        match self {
            Target::Waypoint(_, k) | Target::WaypointHeading(_, k) => Some(k),
            _ => None,
        }
    }
}

/// The heading (degrees) of waypoint `k` of `vehicle`, where its knob is drawn and grabbed:
/// the one given, else the one its route `plan` passes it at (its chosen path's, else the
/// direct route's, which passes every waypoint), rounded to 0.1° as edits round it; `None`
/// for a free waypoint without a plan.
pub fn waypoint_heading(
    vehicle: &Vehicle,
    plan: Option<&VehicleAvoidance>,
    k: usize,
) -> Option<f64> {
    let w = vehicle.waypoints.get(k)?;
    if w.heading.is_some() {
        return w.heading;
    }
    let plan = plan?;
    let path = plan.chosen_path().unwrap_or(&plan.direct);
    // A route passes its waypoints where one segment ends and the next begins: the end
    // nearest the waypoint, and the heading there.
    let at = DVec2::new(w.x, w.y);
    let mut heading = path.start().heading;
    let mut best = (f64::INFINITY, heading);
    for seg in path.segments() {
        let end = seg.pose_at(seg.length(), heading);
        heading = end.heading;
        let d = end.position.distance(at);
        if d < best.0 {
            best = (d, heading);
        }
    }
    Some(round_heading(best.1.to_degrees()))
}

/// Powers of ten edits may round to, from a micrometre to a thousand kilometres (literals, so
/// exact to the nearest double, and no `pow`/`log10` in the wasm).
const POWERS_OF_TEN: [f64; 13] = [
    1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6,
];

/// The resolution edits round to: the largest power of ten not above one CSS pixel in metres,
/// so that dragged values are as precise as the pointer and short when written in a link.
pub fn quantum(metres_per_css_px: f64) -> f64 {
    if !(metres_per_css_px.is_finite() && metres_per_css_px > 0.0) {
        return 1e-3;
    }
    POWERS_OF_TEN
        .iter()
        .rev()
        .copied()
        .find(|&p| p <= metres_per_css_px)
        .unwrap_or(POWERS_OF_TEN[0])
}

/// `value` rounded to a multiple of `q`, one of the powers of ten of [`quantum`]. Below 1 the
/// division is by 1/q (an exact integer) so that 12.3 comes out as the double nearest 12.3, not
/// 12.300000000000001; that double is written back exactly by the shortest float form.
pub fn round_to(value: f64, q: f64) -> f64 {
    if q < 1.0 {
        let n = (1.0 / q).round();
        (value * n).round() / n
    } else {
        (value / q).round() * q
    }
}

/// A heading in degrees, normalised to [0, 360) and rounded to 0.1°.
pub fn round_heading(deg: f64) -> f64 {
    let d = round_to(deg.rem_euclid(360.0), 0.1);
    if d >= 360.0 {
        0.0
    } else {
        d
    }
}
