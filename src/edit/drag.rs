//! Dragging a target: the grab offset is kept, so an object does not jump to the pointer, and
//! values are rounded to the pointer's resolution ([`super::quantum`]).

use glam::DVec2;

use super::{quantum, round_heading, round_to, Target};
use crate::scenario::Scenario;

/// A drag in progress.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Drag {
    /// What is dragged.
    pub target: Target,
    /// Target point minus pointer at the grab (world metres).
    offset: DVec2,
}

impl Drag {
    /// Grabs `target` with the pointer at `at` (world metres); `None` if it does not exist.
    pub fn begin(scenario: &Scenario, target: Target, at: DVec2) -> Option<Drag> {
        let anchor = match target {
            Target::Obstacle(i) => scenario.obstacles.get(i)?.center(),
            Target::Start(i) => scenario.vehicles.get(i)?.start.to_pose().position,
            Target::Goal(i) => scenario.vehicles.get(i)?.goal.to_pose().position,
            // Edges and headings follow the pointer itself.
            Target::ObstacleEdge(i) => scenario.obstacles.get(i).map(|_| at)?,
            Target::StartHeading(i) | Target::GoalHeading(i) => {
                scenario.vehicles.get(i).map(|_| at)?
            }
        };
        Some(Drag {
            target,
            offset: anchor - at,
        })
    }

    /// Moves the target to follow the pointer at `at`; returns whether the scenario changed.
    /// `metres_per_css_px` sets the rounding. Non-finite input changes nothing.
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
                let changed = (o.x, o.y) != (x, y);
                (o.x, o.y) = (x, y);
                changed
            }
            Target::ObstacleEdge(i) => {
                let Some(o) = scenario.obstacles.get_mut(i) else {
                    return false;
                };
                let margin = round_to((to.distance(o.center()) - o.radius).max(0.0), q);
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
                let d = to - DVec2::new(pose.x, pose.y);
                if d.length_squared() == 0.0 {
                    return false;
                }
                let heading = round_heading(d.y.atan2(d.x).to_degrees());
                let changed = pose.heading != heading;
                pose.heading = heading;
                changed
            }
        }
    }
}
