//! Hit testing: which [`Target`] is under the pointer. Tolerances are in CSS pixels so that
//! touch gets larger targets than a mouse at any zoom.

use glam::DVec2;

use super::{waypoint_heading, Target};
use veer_core::avoid::VehicleAvoidance;
use veer_core::geom::Pose;
use veer_formats::scenario::{Obstacle, Scenario, Vehicle};

/// Distance from a pose's centre to its heading handle, in CSS pixels (beyond the glyph).
pub const HEADING_HANDLE_PX: f64 = 34.0;
/// Radius within which a pose's glyph is grabbed, in CSS pixels (before the slop).
pub const POSE_GRAB_PX: f64 = 11.0;

/// Where the heading handle of `pose` is drawn and grabbed (world metres).
pub fn heading_handle(pose: Pose, metres_per_css_px: f64) -> DVec2 {
    pose.position + pose.direction() * HEADING_HANDLE_PX * metres_per_css_px
}

/// Where waypoint `k` of `vehicle` has its heading knob (world metres), along the heading it
/// is given or that its route `plan` passes it at ([`waypoint_heading`]); `None` for a free
/// waypoint without a plan.
pub fn waypoint_handle(
    vehicle: &Vehicle,
    plan: Option<&VehicleAvoidance>,
    k: usize,
    metres_per_css_px: f64,
) -> Option<DVec2> {
    let w = vehicle.waypoints.get(k)?;
    let h = waypoint_heading(vehicle, plan, k)?;
    Some(heading_handle(
        Pose::from_degrees(w.x, w.y, h),
        metres_per_css_px,
    ))
}

/// Seconds of flight a velocity arrow spans: its tip is where the obstacle will be that much
/// later, so the arrow's length shows the speed on the map's own scale.
pub const VELOCITY_ARROW_S: f64 = 10.0;

/// Where the tip of moving obstacle `o`'s velocity arrow is drawn and grabbed at time `t` (s):
/// its centre [`VELOCITY_ARROW_S`] later, `p0 + v·(t + VELOCITY_ARROW_S)`.
pub fn velocity_handle(o: &Obstacle, t: f64) -> DVec2 {
    o.center_at(t + VELOCITY_ARROW_S)
}

/// The target at world point `p` in the scene at time 0, without plans (so no knob on a free
/// waypoint); see [`hit_at`].
pub fn hit(scenario: &Scenario, p: DVec2, metres_per_css_px: f64, slop_px: f64) -> Option<Target> {
    hit_at(scenario, &[], p, metres_per_css_px, slop_px, 0.0)
}

/// The target at world point `p` with the obstacles where they are at time `t` (s), or `None`
/// for empty space; `plans` (per vehicle, as drawn) place free waypoints' knobs
/// ([`super::waypoint_heading`]). `slop_px` is the pointer's tolerance in CSS pixels (e.g. 6
/// for a mouse, 16 for touch). Handles come first (heading knobs, velocity tips), then poses
/// and waypoints, then obstacle edges and bodies; among obstacles the top-most (last) wins.
pub fn hit_at(
    scenario: &Scenario,
    plans: &[Option<VehicleAvoidance>],
    p: DVec2,
    metres_per_css_px: f64,
    slop_px: f64,
    t: f64,
) -> Option<Target> {
    let m = metres_per_css_px;
    let slop = slop_px * m;
    let mut best = Nearest::default();
    for (i, o) in scenario.obstacles.iter().enumerate() {
        if o.is_moving() {
            best.consider(p.distance(velocity_handle(o, t)), slop, Target::Velocity(i));
        }
    }
    for (i, v) in scenario.vehicles.iter().enumerate() {
        let (start, goal) = (v.start.to_pose(), v.goal.to_pose());
        best.consider(
            p.distance(heading_handle(start, m)),
            slop,
            Target::StartHeading(i),
        );
        best.consider(
            p.distance(heading_handle(goal, m)),
            slop,
            Target::GoalHeading(i),
        );
        let plan = plans.get(i).and_then(Option::as_ref);
        for k in 0..v.waypoints.len() {
            if let Some(knob) = waypoint_handle(v, plan, k, m) {
                best.consider(p.distance(knob), slop, Target::WaypointHeading(i, k));
            }
        }
    }
    if let Some(t) = best.target() {
        return Some(t);
    }
    for (i, v) in scenario.vehicles.iter().enumerate() {
        let reach = POSE_GRAB_PX * m + slop;
        best.consider(
            p.distance(v.start.to_pose().position),
            reach,
            Target::Start(i),
        );
        best.consider(
            p.distance(v.goal.to_pose().position),
            reach,
            Target::Goal(i),
        );
        for (k, w) in v.waypoints.iter().enumerate() {
            best.consider(
                p.distance(DVec2::new(w.x, w.y)),
                reach,
                Target::Waypoint(i, k),
            );
        }
    }
    if let Some(t) = best.target() {
        return Some(t);
    }
    for (i, o) in scenario.obstacles.iter().enumerate().rev() {
        let d = p.distance(o.center_at(t));
        let sr = o.safety_radius();
        // The edge ring, on its outer side always and inside it while clear of the body's core.
        if (d - sr).abs() <= slop && d >= 0.6 * sr {
            return Some(Target::ObstacleEdge(i));
        }
        if d <= sr {
            return Some(Target::Obstacle(i));
        }
    }
    None
}

/// The nearest target within reach so far.
#[derive(Default)]
struct Nearest(Option<(f64, Target)>);

impl Nearest {
    fn consider(&mut self, d: f64, reach: f64, t: Target) {
        if d <= reach && self.0.is_none_or(|(bd, _)| d < bd) {
            self.0 = Some((d, t));
        }
    }

    fn target(&self) -> Option<Target> {
        self.0.map(|(_, t)| t)
    }
}
