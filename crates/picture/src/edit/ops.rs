//! The edits the keyboard and the panel make: move, rotate, resize, add, delete, cycle the
//! selection, and set a parameter. Each either applies fully or leaves the scenario as it was.

use glam::DVec2;

use super::drag::waypoint_mut;
use super::{round_heading, Target};
use veer_formats::scenario::{Obstacle, Scenario};
use veer_formats::scenario::{ScenarioError, ScenarioWaypoint};

/// Moves `target`'s object by `delta` metres; returns whether it changed.
pub fn move_by(scenario: &mut Scenario, target: Target, delta: DVec2) -> bool {
    if !delta.is_finite() || delta == DVec2::ZERO {
        return false;
    }
    let before = scenario.clone();
    match target.object() {
        Target::Obstacle(i) => {
            if let Some(o) = scenario.obstacles.get_mut(i) {
                o.x += delta.x;
                o.y += delta.y;
            }
        }
        Target::Start(i) => {
            if let Some(v) = scenario.vehicles.get_mut(i) {
                v.start.x += delta.x;
                v.start.y += delta.y;
            }
        }
        Target::Goal(i) => {
            if let Some(v) = scenario.vehicles.get_mut(i) {
                v.goal.x += delta.x;
                v.goal.y += delta.y;
            }
        }
        Target::Waypoint(i, k) => {
            if let Some(w) = waypoint_mut(scenario, i, k) {
                w.x += delta.x;
                w.y += delta.y;
            }
        }
        _ => {}
    }
    keep_if_valid(scenario, before)
}

/// Rotates a pose (start or goal, or its heading handle), or a waypoint's given heading, by
/// `degrees` counter-clockwise; a free waypoint has none to rotate ([`set_waypoint_heading`]).
pub fn rotate(scenario: &mut Scenario, target: Target, degrees: f64) -> bool {
    if !degrees.is_finite() {
        return false;
    }
    let heading = match target.object() {
        Target::Start(i) => scenario.vehicles.get_mut(i).map(|v| &mut v.start.heading),
        Target::Goal(i) => scenario.vehicles.get_mut(i).map(|v| &mut v.goal.heading),
        Target::Waypoint(i, k) => waypoint_mut(scenario, i, k).and_then(|w| w.heading.as_mut()),
        _ => None,
    };
    let Some(heading) = heading else { return false };
    let rotated = round_heading(*heading + degrees);
    let changed = rotated != *heading;
    *heading = rotated;
    changed
}

/// Gives waypoint `k` of vehicle `i` the heading `heading` (degrees, rounded to 0.1°), or
/// frees it (`None`: chosen to make the route shortest). Returns whether it changed; a
/// non-finite heading or a missing waypoint changes nothing.
pub fn set_waypoint_heading(
    scenario: &mut Scenario,
    i: usize,
    k: usize,
    heading: Option<f64>,
) -> bool {
    if heading.is_some_and(|h| !h.is_finite()) {
        return false;
    }
    let Some(w) = waypoint_mut(scenario, i, k) else {
        return false;
    };
    let heading = heading.map(round_heading);
    let changed = w.heading != heading;
    w.heading = heading;
    changed
}

/// Adds a waypoint with a free heading to vehicle `i`'s route, at `at` where given (inserted
/// between the two stops, start, waypoints or goal, whose straight line it lengthens least),
/// else halfway along the longest straight line between two stops whose middle is clear of
/// every safety circle (at time 0; the first line where none is). Returns its index in the
/// route, `None` for a missing vehicle or a non-finite `at`. Like [`add_obstacle`], it leaves
/// validation to the caller: a route past the format's limit of waypoints
/// ([`Scenario::validate`] names the field).
pub fn add_waypoint(scenario: &mut Scenario, i: usize, at: Option<DVec2>) -> Option<usize> {
    if at.is_some_and(|p| !p.is_finite()) {
        return None;
    }
    let scenario_obstacles = &scenario.obstacles;
    let v = scenario.vehicles.get_mut(i)?;
    let n = v.waypoints.len();
    // Stop j: the start, the waypoints, the goal (j = n + 1).
    let stop = |j: usize| match j {
        0 => DVec2::new(v.start.x, v.start.y),
        j if j <= n => DVec2::new(v.waypoints[j - 1].x, v.waypoints[j - 1].y),
        _ => DVec2::new(v.goal.x, v.goal.y),
    };
    // Leg j runs from stop j to stop j + 1; the new waypoint becomes waypoint j.
    let clear = |p: DVec2| {
        scenario_obstacles
            .iter()
            .all(|o| p.distance(o.center()) > o.safety_radius())
    };
    let (mut j, mut least) = (0, f64::INFINITY);
    for leg in 0..=n {
        let (a, b) = (stop(leg), stop(leg + 1));
        let cost = match at {
            Some(p) => p.distance(a) + p.distance(b) - a.distance(b),
            None if clear((a + b) / 2.0) => -a.distance(b),
            None => f64::MAX,
        };
        if cost < least {
            (j, least) = (leg, cost);
        }
    }
    let p = at.unwrap_or((stop(j) + stop(j + 1)) / 2.0);
    v.waypoints.insert(
        j,
        ScenarioWaypoint {
            x: p.x,
            y: p.y,
            heading: None,
        },
    );
    Some(j)
}

/// Scales an obstacle's radius by `factor` (its margin for an edge target); a vehicle's turn
/// radius for a pose. Returns whether it changed; results that fail validation are refused.
pub fn resize(scenario: &mut Scenario, target: Target, factor: f64) -> bool {
    if !(factor.is_finite() && factor > 0.0) || factor == 1.0 {
        return false;
    }
    let before = scenario.clone();
    match target {
        Target::ObstacleEdge(i) => {
            if let Some(o) = scenario.obstacles.get_mut(i) {
                // A zero margin grows from a small step rather than staying zero.
                o.margin = if o.margin == 0.0 && factor > 1.0 {
                    o.radius * 0.1
                } else {
                    o.margin * factor
                };
            }
        }
        t => match t.object() {
            Target::Obstacle(i) => {
                if let Some(o) = scenario.obstacles.get_mut(i) {
                    o.radius *= factor;
                }
            }
            Target::Start(i) | Target::Goal(i) => {
                if let Some(v) = scenario.vehicles.get_mut(i) {
                    v.turn_radius *= factor;
                }
            }
            _ => {}
        },
    }
    keep_if_valid(scenario, before)
}

/// Adds an obstacle at `at` with a fresh id (`o1`, `o2`, … the first unused); returns its index.
pub fn add_obstacle(scenario: &mut Scenario, at: DVec2, radius: f64, margin: f64) -> Option<usize> {
    if !(at.is_finite()
        && radius.is_finite()
        && radius > 0.0
        && margin.is_finite()
        && margin >= 0.0)
    {
        return None;
    }
    let id = (1..)
        .map(|n| format!("o{n}"))
        .find(|id| scenario.obstacles.iter().all(|o| &o.id != id))?;
    scenario.obstacles.push(Obstacle {
        id,
        x: at.x,
        y: at.y,
        radius,
        margin,
        velocity: None,
    });
    Some(scenario.obstacles.len() - 1)
}

/// Removes the obstacle or waypoint `target` belongs to; vehicles are not deleted. Returns
/// whether it did.
pub fn delete(scenario: &mut Scenario, target: Target) -> bool {
    match target.object() {
        Target::Obstacle(i) if i < scenario.obstacles.len() => {
            scenario.obstacles.remove(i);
            true
        }
        Target::Waypoint(i, k) if target.exists_in(scenario) => {
            scenario.vehicles[i].waypoints.remove(k);
            true
        }
        _ => false,
    }
}

/// The next object after `current` in Tab order (each vehicle's start, its waypoints in route
/// order, its goal; then the obstacles), or the previous one when `back`; `None` past either
/// end, so that focus can leave the canvas.
pub fn cycle(scenario: &Scenario, current: Option<Target>, back: bool) -> Option<Target> {
    let mut order = Vec::new();
    for (i, v) in scenario.vehicles.iter().enumerate() {
        order.push(Target::Start(i));
        order.extend((0..v.waypoints.len()).map(|k| Target::Waypoint(i, k)));
        order.push(Target::Goal(i));
    }
    order.extend((0..scenario.obstacles.len()).map(Target::Obstacle));
    let at = current.and_then(|c| order.iter().position(|&t| t == c.object()));
    match (at, back) {
        (None, false) => order.first().copied(),
        (None, true) => order.last().copied(),
        (Some(i), false) => order.get(i + 1).copied(),
        (Some(i), true) => i.checked_sub(1).and_then(|j| order.get(j).copied()),
    }
}

/// A number the panel sets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Param {
    /// `vehicles[i].turn_radius`.
    TurnRadius(usize),
    /// `vehicles[i].speed`.
    Speed(usize),
    /// `obstacles[i].margin`.
    Margin(usize),
    /// Every obstacle's margin (the global default; new obstacles take it too).
    AllMargins,
    /// `obstacles[i].radius`.
    Radius(usize),
    /// `obstacles[i].velocity.x` (m/s); both components 0 make it static.
    VelocityX(usize),
    /// `obstacles[i].velocity.y` (m/s).
    VelocityY(usize),
}

/// Sets `param` to `value`; on a value the scenario format refuses, returns that error (naming
/// the field) and leaves the scenario unchanged.
pub fn set(scenario: &mut Scenario, param: Param, value: f64) -> Result<bool, ScenarioError> {
    let before = scenario.clone();
    let missing = |what: &str, i: usize| ScenarioError::Invalid {
        field: format!("{what}[{i}]"),
        reason: "does not exist".into(),
    };
    match param {
        Param::TurnRadius(i) => {
            scenario
                .vehicles
                .get_mut(i)
                .ok_or_else(|| missing("vehicles", i))?
                .turn_radius = value
        }
        Param::Speed(i) => {
            scenario
                .vehicles
                .get_mut(i)
                .ok_or_else(|| missing("vehicles", i))?
                .speed = Some(value)
        }
        Param::Margin(i) => {
            scenario
                .obstacles
                .get_mut(i)
                .ok_or_else(|| missing("obstacles", i))?
                .margin = value
        }
        Param::Radius(i) => {
            scenario
                .obstacles
                .get_mut(i)
                .ok_or_else(|| missing("obstacles", i))?
                .radius = value
        }
        Param::AllMargins => scenario.obstacles.iter_mut().for_each(|o| o.margin = value),
        Param::VelocityX(i) | Param::VelocityY(i) => {
            let o = scenario
                .obstacles
                .get_mut(i)
                .ok_or_else(|| missing("obstacles", i))?;
            let v = o.velocity();
            let (x, y) = if matches!(param, Param::VelocityX(_)) {
                (value, v.y)
            } else {
                (v.x, value)
            };
            o.velocity =
                (x != 0.0 || y != 0.0).then_some(veer_formats::scenario::Velocity { x, y });
        }
    }
    keep_or_refuse(scenario, before)
}

/// Keeps the edit if the scenario still validates, else restores `before` and returns the
/// format's error (naming the field). Whether the scenario changed.
fn keep_or_refuse(scenario: &mut Scenario, before: Scenario) -> Result<bool, ScenarioError> {
    if let Err(e) = scenario.validate() {
        *scenario = before;
        return Err(e);
    }
    Ok(*scenario != before)
}

/// Asks the vehicles to arrive together (`together`), at `time` (s) where given, else as early
/// as all can; off, each is on its own clock again (and `time` is dropped). A request the
/// format refuses (a vehicle without a speed, a time out of range) returns that error, naming
/// the field, and leaves the scenario unchanged. Returns whether it changed.
pub fn set_arrival(
    scenario: &mut Scenario,
    together: bool,
    time: Option<f64>,
) -> Result<bool, ScenarioError> {
    let before = scenario.clone();
    scenario.arrive_together = together;
    scenario.arrival_time = time.filter(|_| together);
    keep_or_refuse(scenario, before)
}

/// Keeps the edit if the scenario still validates (e.g. no overflow to infinity), else restores
/// `before`. Returns whether the scenario changed.
fn keep_if_valid(scenario: &mut Scenario, before: Scenario) -> bool {
    keep_or_refuse(scenario, before).unwrap_or(false)
}
