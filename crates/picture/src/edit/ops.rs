//! The edits the keyboard and the panel make: move, rotate, resize, add, delete, cycle the
//! selection, and set a parameter. Each either applies fully or leaves the scenario as it was.

use glam::DVec2;

use super::{round_heading, Target};
use veer_formats::scenario::ScenarioError;
use veer_formats::scenario::{Obstacle, Scenario};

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
        _ => {}
    }
    keep_if_valid(scenario, before)
}

/// Rotates a pose (start or goal, or its heading handle) by `degrees` counter-clockwise.
pub fn rotate(scenario: &mut Scenario, target: Target, degrees: f64) -> bool {
    if !degrees.is_finite() {
        return false;
    }
    let pose = match target.object() {
        Target::Start(i) => scenario.vehicles.get_mut(i).map(|v| &mut v.start),
        Target::Goal(i) => scenario.vehicles.get_mut(i).map(|v| &mut v.goal),
        _ => None,
    };
    let Some(pose) = pose else { return false };
    let heading = round_heading(pose.heading + degrees);
    let changed = heading != pose.heading;
    pose.heading = heading;
    changed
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

/// Removes the obstacle `target` belongs to; vehicles are not deleted. Returns whether it did.
pub fn delete(scenario: &mut Scenario, target: Target) -> bool {
    match target.object() {
        Target::Obstacle(i) if i < scenario.obstacles.len() => {
            scenario.obstacles.remove(i);
            true
        }
        _ => false,
    }
}

/// The next object after `current` in Tab order (each vehicle's start then goal, then the
/// obstacles), or the previous one when `back`; `None` past either end, so that focus can
/// leave the canvas.
pub fn cycle(scenario: &Scenario, current: Option<Target>, back: bool) -> Option<Target> {
    let order: Vec<Target> = scenario
        .vehicles
        .iter()
        .enumerate()
        .flat_map(|(i, _)| [Target::Start(i), Target::Goal(i)])
        .chain((0..scenario.obstacles.len()).map(Target::Obstacle))
        .collect();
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
