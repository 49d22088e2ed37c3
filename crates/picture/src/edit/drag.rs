//! Dragging a target: the grab offset is kept, so an object does not jump to the pointer, and
//! values are rounded to the pointer's resolution ([`super::quantum`]).

use glam::DVec2;

use super::{quantum, round_heading, round_to, Target, VELOCITY_ARROW_S};
use veer_formats::scenario::{Scenario, ScenarioWaypoint, Velocity};

/// A drag in progress.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Drag {
    /// What is dragged.
    pub target: Target,
    /// Target point minus pointer at the grab (world metres).
    offset: DVec2,
    /// The time (s) the scene is shown at: obstacles are dragged where they are then.
    t: f64,
}

impl Drag {
    /// Grabs `target` in the scene at time 0; see [`Drag::begin_at`].
    pub fn begin(scenario: &Scenario, target: Target, at: DVec2) -> Option<Drag> {
        Self::begin_at(scenario, target, at, 0.0)
    }

    /// Grabs `target` with the pointer at `at` (world metres) in the scene shown at time `t`
    /// (s, finite); `None` if it does not exist.
    pub fn begin_at(scenario: &Scenario, target: Target, at: DVec2, t: f64) -> Option<Drag> {
        let t = if t.is_finite() { t.max(0.0) } else { 0.0 };
        let anchor = match target {
            Target::Obstacle(i) => scenario.obstacles.get(i)?.center_at(t),
            Target::Start(i) => scenario.vehicles.get(i)?.start.to_pose().position,
            Target::Goal(i) => scenario.vehicles.get(i)?.goal.to_pose().position,
            // Edges and headings follow the pointer itself.
            Target::ObstacleEdge(i) | Target::Velocity(i) => {
                scenario.obstacles.get(i).map(|_| at)?
            }
            Target::StartHeading(i) | Target::GoalHeading(i) => {
                scenario.vehicles.get(i).map(|_| at)?
            }
            Target::Waypoint(i, k) => {
                let w = scenario.vehicles.get(i)?.waypoints.get(k)?;
                DVec2::new(w.x, w.y)
            }
            Target::WaypointHeading(i, k) => {
                scenario.vehicles.get(i)?.waypoints.get(k).map(|_| at)?
            }
        };
        Some(Drag {
            target,
            offset: anchor - at,
            t,
        })
    }

    /// Moves the target to follow the pointer at `at`; returns whether the scenario changed.
    /// `metres_per_css_px` sets the rounding. Non-finite input changes nothing. A moving
    /// obstacle keeps its velocity, and its start point moves so that it is under the pointer
    /// at the drag's time; a velocity tip sets the velocity that puts the tip there.
    pub fn update(&self, scenario: &mut Scenario, at: DVec2, metres_per_css_px: f64) -> bool {
        if !at.is_finite() {
            return false;
        }
        let q = quantum(metres_per_css_px);
        let to = at + self.offset;
        let (x, y) = (round_to(to.x, q), round_to(to.y, q));
        match self.target {
            Target::Obstacle(i) => {
                let Some(o) = scenario.obstacles.get_mut(i) else {
                    return false;
                };
                let p0 = to - o.velocity() * self.t;
                let (x, y) = (round_to(p0.x, q), round_to(p0.y, q));
                let changed = (o.x, o.y) != (x, y);
                (o.x, o.y) = (x, y);
                changed
            }
            Target::Velocity(i) => {
                let Some(o) = scenario.obstacles.get_mut(i) else {
                    return false;
                };
                // velocity_handle: tip = p0 + v·(t + A), solved for v and rounded as finely as
                // one CSS pixel of tip movement changes it.
                let span = self.t + VELOCITY_ARROW_S;
                let v = (to - o.center()) / span;
                let qv = quantum(metres_per_css_px / span);
                let v = Velocity {
                    x: round_to(v.x, qv),
                    y: round_to(v.y, qv),
                };
                let v = (v.x != 0.0 || v.y != 0.0).then_some(v);
                let changed = o.velocity != v;
                o.velocity = v;
                changed
            }
            Target::ObstacleEdge(i) => {
                let Some(o) = scenario.obstacles.get_mut(i) else {
                    return false;
                };
                let margin = round_to((to.distance(o.center_at(self.t)) - o.radius).max(0.0), q);
                let changed = o.margin != margin;
                o.margin = margin;
                changed
            }
            Target::Start(i) | Target::Goal(i) => {
                let Some(v) = scenario.vehicles.get_mut(i) else {
                    return false;
                };
                let pose = if matches!(self.target, Target::Start(_)) {
                    &mut v.start
                } else {
                    &mut v.goal
                };
                let changed = (pose.x, pose.y) != (x, y);
                (pose.x, pose.y) = (x, y);
                changed
            }
            Target::StartHeading(i) | Target::GoalHeading(i) => {
                let Some(v) = scenario.vehicles.get_mut(i) else {
                    return false;
                };
                let pose = if matches!(self.target, Target::StartHeading(_)) {
                    &mut v.start
                } else {
                    &mut v.goal
                };
                let Some(heading) = heading_to(DVec2::new(pose.x, pose.y), to) else {
                    return false;
                };
                let changed = pose.heading != heading;
                pose.heading = heading;
                changed
            }
            Target::Waypoint(i, k) => {
                let Some(w) = waypoint_mut(scenario, i, k) else {
                    return false;
                };
                let changed = (w.x, w.y) != (x, y);
                (w.x, w.y) = (x, y);
                changed
            }
            Target::WaypointHeading(i, k) => {
                let Some(w) = waypoint_mut(scenario, i, k) else {
                    return false;
                };
                let Some(heading) = heading_to(DVec2::new(w.x, w.y), to) else {
                    return false;
                };
                let changed = w.heading != Some(heading);
                w.heading = Some(heading);
                changed
            }
        }
    }
}

/// The heading (degrees, rounded) from `from` towards `to`; `None` where they coincide.
fn heading_to(from: DVec2, to: DVec2) -> Option<f64> {
    let d = to - from;
    (d.length_squared() != 0.0).then(|| round_heading(d.y.atan2(d.x).to_degrees()))
}

/// Waypoint `k` of vehicle `i`'s route, to edit.
pub(crate) fn waypoint_mut(
    scenario: &mut Scenario,
    i: usize,
    k: usize,
) -> Option<&mut ScenarioWaypoint> {
    scenario.vehicles.get_mut(i)?.waypoints.get_mut(k)
}
