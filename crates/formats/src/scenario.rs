//! The scenario format: vehicles with start and goal poses, and obstacles (JSON, see
//! docs/formats.md). Parsing names the offending field in every error; [`Scenario::validate`]
//! checks the ranges the planner relies on.

use std::collections::HashSet;
use std::hash::BuildHasherDefault;

use glam::DVec2;
use serde::{Deserialize, Serialize};
use thiserror::Error;

use veer_core::avoid::{AvoidError, KeyHasher};
use veer_core::fleet::{self, Fleet, FleetMemo, FleetObstacle, FleetVehicle};
use veer_core::geom::{Circle, Pose};

/// The ids seen so far, to refuse a repeated one.
type Ids<'a> = HashSet<&'a str, BuildHasherDefault<KeyHasher>>;

/// The largest |x| or |y| of any position (m): a scene up to 20 000 km across, where f64
/// rounding (~10⁻⁹ m) stays far below the touching tolerance.
pub const MAX_COORDINATE: f64 = 1e7;
/// The smallest turn radius (m) accepted.
pub const MIN_TURN_RADIUS: f64 = 1e-3;
/// The largest turn radius (m) accepted.
pub const MAX_TURN_RADIUS: f64 = 1e6;
/// The largest obstacle radius, margin or minimum separation (m).
pub const MAX_RADIUS: f64 = 1e7;
/// The largest speed, or velocity component, (m/s).
pub const MAX_SPEED: f64 = 1e4;
/// The latest arrival time (s) a scenario may ask for: about 11.6 days, so that a UAV at
/// [`MAX_SPEED`] flies at most 10¹⁰ m and every length stays far from overflow.
pub const MAX_ARRIVAL_TIME: f64 = 1e6;
/// The most waypoints of one vehicle's route: the route's search grows with their number
/// (36² Dubins legs per free waypoint, more where legs are planned round obstacles).
pub const MAX_WAYPOINTS: usize = 100;

/// A planning problem: vehicles to route and obstacles to avoid.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// The vehicles, each planned on its own.
    pub vehicles: Vec<Vehicle>,
    /// The obstacles: static, or moving at constant velocity.
    pub obstacles: Vec<Obstacle>,
    /// The least distance (m) two UAVs may come to each other at the same time, ≥ 0;
    /// optional, [`Scenario::separation`] gives the default.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min_separation: Option<f64>,
    /// Whether the timed vehicles must arrive at the same time (Tsourdos, White &
    /// Shanmugavel 2011, ch. 5); optional, default `false`: each on its own clock.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub arrive_together: bool,
    /// The time (s) at which they must arrive, > 0, ≤ [`MAX_ARRIVAL_TIME`]; optional (needs
    /// `arrive_together`), absent: the earliest at which every vehicle can.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub arrival_time: Option<f64>,
}

/// A UAV: where it starts, where it must arrive, how tightly it can turn.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Vehicle {
    /// Unique among the vehicles, non-empty.
    pub id: String,
    /// Start pose.
    pub start: ScenarioPose,
    /// Goal pose.
    pub goal: ScenarioPose,
    /// Minimum turn radius ρ (metres), > 0.
    pub turn_radius: f64,
    /// Airspeed (m/s), > 0; optional.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed: Option<f64>,
    /// The least speed (m/s) it may fly at to arrive with the others, > 0, ≤ `speed`;
    /// optional (needs `speed`), absent: `speed`. Flat fields rather than a range object:
    /// each nested object costs the app's parser about 1 KB of wasm.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min_speed: Option<f64>,
    /// The greatest speed (m/s), ≥ `speed`, ≤ [`MAX_SPEED`]; optional (needs `speed`), absent:
    /// `speed`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_speed: Option<f64>,
    /// The points to pass between start and goal, in order ([`veer_core::route`]); optional,
    /// absent or empty: a single leg.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub waypoints: Vec<ScenarioWaypoint>,
}

impl Vehicle {
    /// A vehicle without a speed (planned round the obstacles at time 0) or waypoints.
    pub fn new(
        id: impl Into<String>,
        start: ScenarioPose,
        goal: ScenarioPose,
        turn_radius: f64,
    ) -> Self {
        Vehicle {
            id: id.into(),
            start,
            goal,
            turn_radius,
            speed: None,
            min_speed: None,
            max_speed: None,
            waypoints: Vec::new(),
        }
    }

    /// The route's waypoints (empty for a single leg).
    pub fn waypoints(&self) -> &[ScenarioWaypoint] {
        &self.waypoints
    }

    /// The route's waypoints in the library's units (headings in radians).
    pub fn route(&self) -> Vec<veer_core::route::Waypoint> {
        self.waypoints()
            .iter()
            .map(ScenarioWaypoint::to_waypoint)
            .collect()
    }

    /// The least and greatest speed (m/s): `min_speed` and `max_speed`, each `speed` where
    /// absent; `None` without a speed.
    pub fn speeds(&self) -> Option<(f64, f64)> {
        let speed = self.speed?;
        Some((
            self.min_speed.unwrap_or(speed),
            self.max_speed.unwrap_or(speed),
        ))
    }
}

/// A pose as written in a scenario: metres, heading in degrees counter-clockwise from +x.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioPose {
    /// x (metres).
    pub x: f64,
    /// y (metres, up).
    pub y: f64,
    /// Heading (degrees, counter-clockwise from +x).
    pub heading: f64,
}

impl ScenarioPose {
    /// The pose in the library's units (heading in radians).
    pub fn to_pose(&self) -> Pose {
        Pose::from_degrees(self.x, self.y, self.heading)
    }
}

/// A waypoint as written in a scenario: metres, and a heading in degrees counter-clockwise
/// from +x, or none for the planner to choose.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioWaypoint {
    /// x (metres).
    pub x: f64,
    /// y (metres, up).
    pub y: f64,
    /// Heading (degrees, counter-clockwise from +x); optional, absent: chosen to make the
    /// route shortest.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heading: Option<f64>,
}

impl ScenarioWaypoint {
    /// The waypoint in the library's units (heading in radians).
    pub fn to_waypoint(&self) -> veer_core::route::Waypoint {
        veer_core::route::Waypoint {
            position: glam::DVec2::new(self.x, self.y),
            heading: self.heading.map(f64::to_radians),
        }
    }
}

/// A circular obstacle, possibly moving at constant velocity.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Obstacle {
    /// Unique among the obstacles, non-empty.
    pub id: String,
    /// Centre x (metres) at time 0.
    pub x: f64,
    /// Centre y (metres) at time 0.
    pub y: f64,
    /// Radius (metres), > 0.
    pub radius: f64,
    /// Extra clearance to keep (metres), ≥ 0.
    pub margin: f64,
    /// Velocity (m/s); optional, absent means at rest.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub velocity: Option<Velocity>,
}

impl Obstacle {
    /// Centre at time 0.
    pub fn center(&self) -> DVec2 {
        DVec2::new(self.x, self.y)
    }

    /// Centre at time `t` (s): `p0 + v·t`, moving at its constant velocity.
    pub fn center_at(&self, t: f64) -> DVec2 {
        self.center() + self.velocity() * t
    }

    /// Radius plus margin: how close a path may come to the centre.
    pub fn safety_radius(&self) -> f64 {
        self.radius + self.margin
    }

    /// The safety circle at time 0: what the planner avoids.
    pub fn safety_circle(&self) -> Circle {
        Circle::new(self.center(), self.safety_radius())
    }

    /// Whether it moves (a velocity other than zero).
    pub fn is_moving(&self) -> bool {
        self.velocity() != DVec2::ZERO
    }

    /// Velocity, zero when absent.
    pub fn velocity(&self) -> DVec2 {
        self.velocity.map_or(DVec2::ZERO, |v| DVec2::new(v.x, v.y))
    }
}

/// A velocity (m/s).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Velocity {
    /// x component.
    pub x: f64,
    /// y component.
    pub y: f64,
}

impl Scenario {
    /// Plans every vehicle in order ([`fleet::plan_fleet`] with its obstacles, vehicles and
    /// separation). The scenario should be valid; errors name obstacles by input index.
    pub fn plan_fleet(&self) -> Result<Fleet, AvoidError> {
        self.plan_fleet_with(&mut FleetMemo::default())
    }

    /// [`Scenario::plan_fleet`] reusing what `memo` kept of the last plan
    /// ([`fleet::plan_fleet_with`]).
    pub fn plan_fleet_with(&self, memo: &mut FleetMemo) -> Result<Fleet, AvoidError> {
        let (obstacles, vehicles) = self.fleet_inputs();
        fleet::plan_fleet_with(memo, &obstacles, &vehicles, self.separation())
    }

    /// Its obstacles and vehicles as [`fleet::plan_fleet`] takes them.
    pub fn fleet_inputs(&self) -> (Vec<FleetObstacle>, Vec<FleetVehicle>) {
        let obstacles = self
            .obstacles
            .iter()
            .map(|o| FleetObstacle {
                circle: o.safety_circle(),
                velocity: o.velocity(),
            })
            .collect();
        let vehicles = self
            .vehicles
            .iter()
            .map(|v| FleetVehicle {
                start: v.start.to_pose(),
                goal: v.goal.to_pose(),
                rho: v.turn_radius,
                speed: v.speed,
                waypoints: v.route(),
            })
            .collect();
        (obstacles, vehicles)
    }

    /// Parses and validates a scenario. Errors name the field, e.g.
    /// `vehicles[0].turn_radius: must be greater than 0, got -5`.
    pub fn from_json(text: &str) -> Result<Self, ScenarioError> {
        let scenario: Scenario = serde_json::from_str(text).map_err(|e| ScenarioError::Parse {
            path: crate::json_path::at(text, e.line(), e.column(), e.classify()),
            message: e.to_string(),
        })?;
        scenario.validate()?;
        Ok(scenario)
    }

    /// The scenario as JSON (pretty-printed).
    pub fn to_json(&self) -> String {
        // Plain data with string keys: serialising cannot fail.
        serde_json::to_string_pretty(self).expect("a scenario serialises")
    }

    /// The minimum separation between UAVs (m): `min_separation` if given, else twice the
    /// largest obstacle margin (0 without obstacles: UAVs are then not kept apart).
    pub fn separation(&self) -> f64 {
        self.min_separation.unwrap_or_else(|| {
            (2.0 * self.obstacles.iter().map(|o| o.margin).fold(0.0, f64::max)).min(f64::MAX)
        })
    }

    /// Whether the vehicles must arrive together (`arrive_together`).
    pub fn together(&self) -> bool {
        self.arrive_together
    }

    /// The id of obstacle `i`, or `#i` when there is none (for messages naming obstacles).
    pub fn obstacle_name(&self, i: usize) -> String {
        self.obstacles
            .get(i)
            .map_or_else(|| format!("#{i}"), |o| o.id.clone())
    }

    /// Checks that every number is finite and in its supported range (see docs/formats.md:
    /// |x|, |y| ≤ [`MAX_COORDINATE`], [`MIN_TURN_RADIUS`] ≤ ρ ≤ [`MAX_TURN_RADIUS`], radii,
    /// margins and separation ≤ [`MAX_RADIUS`], speeds ≤ [`MAX_SPEED`], speed ranges holding
    /// the speed, arrival times ≤ [`MAX_ARRIVAL_TIME`]) and that ids are unique and non-empty;
    /// arriving together needs every vehicle's speed.
    pub fn validate(&self) -> Result<(), ScenarioError> {
        if let Some(sep) = self.min_separation {
            finite(sep, "min_separation")?;
            if sep < 0.0 {
                return Err(invalid(
                    "min_separation",
                    format!("must be at least 0, got {sep}"),
                ));
            }
            at_most(sep, MAX_RADIUS, "min_separation")?;
        }
        let mut ids = Ids::default();
        for (i, v) in self.vehicles.iter().enumerate() {
            let at = |f: &str| format!("vehicles[{i}].{f}");
            check_id(&v.id, &mut ids, &at("id"))?;
            for (name, pose) in [("start", &v.start), ("goal", &v.goal)] {
                coordinate(pose.x, &at(&format!("{name}.x")))?;
                coordinate(pose.y, &at(&format!("{name}.y")))?;
                finite(pose.heading, &at(&format!("{name}.heading")))?;
            }
            let waypoints = v.waypoints();
            if waypoints.len() > MAX_WAYPOINTS {
                let reason = format!(
                    "{} waypoints is more than the limit of {MAX_WAYPOINTS}",
                    waypoints.len()
                );
                return Err(invalid(&at("waypoints"), reason));
            }
            for (k, w) in waypoints.iter().enumerate() {
                coordinate(w.x, &at(&format!("waypoints[{k}].x")))?;
                coordinate(w.y, &at(&format!("waypoints[{k}].y")))?;
                if let Some(h) = w.heading {
                    finite(h, &at(&format!("waypoints[{k}].heading")))?;
                }
            }
            positive(v.turn_radius, &at("turn_radius"))?;
            if v.turn_radius < MIN_TURN_RADIUS {
                return Err(invalid(
                    &at("turn_radius"),
                    format!(
                        "must be at least {MIN_TURN_RADIUS} m (the supported range), got {}",
                        v.turn_radius
                    ),
                ));
            }
            at_most(v.turn_radius, MAX_TURN_RADIUS, &at("turn_radius"))?;
            if let Some(speed) = v.speed {
                positive(speed, &at("speed"))?;
                at_most(speed, MAX_SPEED, &at("speed"))?;
            }
            for (name, value) in [("min_speed", v.min_speed), ("max_speed", v.max_speed)] {
                let Some(value) = value else { continue };
                let Some(speed) = v.speed else {
                    return Err(invalid(&at(name), "needs a speed".into()));
                };
                positive(value, &at(name))?;
                at_most(value, MAX_SPEED, &at(name))?;
                let (ok, bound) = if name == "min_speed" {
                    (value <= speed, "at most")
                } else {
                    (value >= speed, "at least")
                };
                if !ok {
                    let reason = format!("must be {bound} speed ({speed}), got {value}");
                    return Err(invalid(&at(name), reason));
                }
            }
            if self.arrive_together && v.speed.is_none() {
                return Err(invalid(
                    &at("speed"),
                    "arrive together needs a speed".into(),
                ));
            }
        }
        if let Some(time) = self.arrival_time {
            positive(time, "arrival_time")?;
            at_most(time, MAX_ARRIVAL_TIME, "arrival_time")?;
            if !self.arrive_together {
                return Err(invalid(
                    "arrival_time",
                    "needs \"arrive_together\": true".into(),
                ));
            }
        }
        let mut ids = Ids::default();
        for (i, o) in self.obstacles.iter().enumerate() {
            let at = |f: &str| format!("obstacles[{i}].{f}");
            check_id(&o.id, &mut ids, &at("id"))?;
            coordinate(o.x, &at("x"))?;
            coordinate(o.y, &at("y"))?;
            positive(o.radius, &at("radius"))?;
            at_most(o.radius, MAX_RADIUS, &at("radius"))?;
            finite(o.margin, &at("margin"))?;
            at_most(o.margin, MAX_RADIUS, &at("margin"))?;
            if o.margin < 0.0 {
                return Err(invalid(
                    &at("margin"),
                    format!("must be at least 0, got {}", o.margin),
                ));
            }
            if !(o.radius + o.margin).is_finite() {
                return Err(invalid(&at("margin"), "radius + margin overflows".into()));
            }
            if let Some(vel) = o.velocity {
                finite(vel.x, &at("velocity.x"))?;
                finite(vel.y, &at("velocity.y"))?;
                at_most(vel.x.abs(), MAX_SPEED, &at("velocity.x"))?;
                at_most(vel.y.abs(), MAX_SPEED, &at("velocity.y"))?;
            }
        }
        Ok(())
    }
}

fn invalid(field: &str, reason: String) -> ScenarioError {
    ScenarioError::Invalid {
        field: field.to_owned(),
        reason,
    }
}

fn finite(value: f64, field: &str) -> Result<(), ScenarioError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(invalid(
            field,
            format!("must be a finite number, got {value}"),
        ))
    }
}

/// A finite position coordinate within ±[`MAX_COORDINATE`].
fn coordinate(value: f64, field: &str) -> Result<(), ScenarioError> {
    finite(value, field)?;
    if value.abs() <= MAX_COORDINATE {
        Ok(())
    } else {
        Err(invalid(
            field,
            format!("must be within ±{MAX_COORDINATE} m (the supported range)"),
        ))
    }
}

/// A finite value (or magnitude) of at most `max`.
fn at_most(value: f64, max: f64, field: &str) -> Result<(), ScenarioError> {
    if value <= max {
        Ok(())
    } else {
        Err(invalid(
            field,
            format!("must be at most {max} (the supported range)"),
        ))
    }
}

fn positive(value: f64, field: &str) -> Result<(), ScenarioError> {
    finite(value, field)?;
    if value > 0.0 {
        Ok(())
    } else {
        Err(invalid(
            field,
            format!("must be greater than 0, got {value}"),
        ))
    }
}

fn check_id<'a>(id: &'a str, seen: &mut Ids<'a>, field: &str) -> Result<(), ScenarioError> {
    if id.is_empty() {
        return Err(invalid(field, "must not be empty".into()));
    }
    if !seen.insert(id) {
        return Err(invalid(field, format!("duplicate id {id:?}")));
    }
    Ok(())
}

/// A scenario file that cannot be planned: not JSON of the scenario format, or values out of
/// range. The message always names the field, as a path like `vehicles[0].turn_radius`.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum ScenarioError {
    /// Not valid JSON, or not the shape of the scenario format (unknown or missing field, wrong
    /// type, a number too large for f64 such as `1e999`).
    #[error("{path}: {message}")]
    Parse {
        /// Where in the document (`.` for the top level).
        path: String,
        /// What is wrong, from the JSON parser (includes line and column).
        message: String,
    },
    /// Well-formed, but a value is out of range (e.g. a negative radius) or an id is repeated.
    #[error("{field}: {reason}")]
    Invalid {
        /// The field, e.g. `obstacles[1].radius`.
        field: String,
        /// What is wrong with it.
        reason: String,
    },
}
