//! The plan format (JSON, see docs/formats.md) and the planner that fills it: each vehicle's
//! direct (Dubins) path, the obstacles it hits, and the best safe paths passing the first of
//! them on the left and on the right ([`veer_core::avoid`]); in time, with moving obstacles and
//! several UAVs, arrival times and closest approaches ([`veer_core::fleet`]).

use serde::{Deserialize, Serialize};

use crate::scenario::Scenario;
use crate::scenario::ScenarioError;
use veer_core::arrival::{ArrivalError, TeamVehicle};
use veer_core::avoid::traffic::Who;
use veer_core::avoid::AvoidError;
use veer_core::avoid::{
    Candidate, Chosen, Obstacles, Planner, Rotation, Side, VehicleAvoidance, MAX_OBSTACLES,
};
use veer_core::fleet::{self, Closest, FleetEntry};
use veer_core::geom::Turn;
use veer_core::geom::{Circle, Pose};
use veer_core::path::{Path, Segment};

mod read;
pub use read::read_path;

/// The value of [`VehiclePlan::chosen`] when the vehicle flies its direct path, as written.
pub const CHOSEN_DIRECT: &str = "direct";

/// A plan: one entry per vehicle of the scenario, in the same order.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Plan {
    /// The vehicles' plans.
    pub vehicles: Vec<VehiclePlan>,
    /// The minimum separation between UAVs used (m): the scenario's, or its default.
    #[serde(default)]
    pub min_separation: f64,
    /// The common arrival time, where the scenario asks the vehicles to arrive together;
    /// absent otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub arrival: Option<ArrivalJson>,
}

/// When the vehicles arrive together, as written.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ArrivalJson {
    /// The arrival time T of every vehicle (s).
    pub time: f64,
    /// The time the scenario asked for, or `null` (then T is the earliest possible).
    pub requested: Option<f64>,
    /// The id of the vehicle whose earliest arrival is the latest (it sets T when none was
    /// asked for); `null` without vehicles.
    pub latest: Option<String>,
}

/// How a vehicle's path was stretched to arrive at T, as written.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StretchJson {
    /// `"speed"` (the path as planned, flown slower), `"radius"` (a Dubins leg at a larger
    /// turn radius), `"loiter"` (whole loiter turns at the start) or `"waypoint"` (a detour
    /// round a waypoint beside one of its lines).
    pub method: String,
    /// The length of its shortest safe path, before the stretch (m).
    pub unstretched_length: f64,
    /// The speed flown (m/s): `path.length` / T.
    pub speed: f64,
    /// The turn radius of the grown leg, the loiter turns or the detour (m); `null` for
    /// `"speed"`.
    pub radius: Option<f64>,
    /// The whole loiter turns; `null` unless `"loiter"`.
    pub turns: Option<usize>,
    /// The direction of the loiter turns, or the side of the line the waypoint is on, `"L"` or
    /// `"R"`; `null` for `"speed"` and `"radius"`.
    pub turn: Option<Turn>,
    /// Where the detour passes (`[x, y]`); `null` unless `"waypoint"`.
    pub waypoint: Option<[f64; 2]>,
    /// The path flown.
    pub path: PathJson,
}

/// What kind of object a closest approach or conflict is with.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Kind {
    /// An obstacle (static or moving).
    Obstacle,
    /// Another vehicle.
    Vehicle,
}

/// The conflict the candidates pass on the left or right.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConflictJson {
    /// The obstacle's or vehicle's id.
    pub with: String,
    /// `"obstacle"` or `"vehicle"`.
    pub kind: Kind,
    /// When the direct path first comes inside its safety circle (s); `null` when not timed.
    pub time: Option<f64>,
}

/// A closest approach of the chosen path to another object, as written.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ApproachJson {
    /// The obstacle's or vehicle's id.
    pub with: String,
    /// `"obstacle"` or `"vehicle"`.
    pub kind: Kind,
    /// When (s from the start).
    pub time: f64,
    /// The distance between the UAV and the object's centre (or the other UAV) then (m).
    pub distance: f64,
    /// `distance` − the safety radius (obstacle) or the minimum separation (vehicle).
    pub clearance: f64,
    /// Where the UAV is then.
    pub uav: [f64; 2],
    /// Where the other object is then.
    pub other: [f64; 2],
}

/// What one vehicle flies.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehiclePlan {
    /// The vehicle's id.
    pub id: String,
    /// The shortest path ignoring obstacles; `null` only when `error` is set.
    pub direct: Option<PathJson>,
    /// Ids of the obstacles whose safety circles the direct path enters, in the order it first
    /// enters them.
    pub conflicts: Vec<String>,
    /// The best safe path passing `conflicts[0]` on the left, then the best on the right (a
    /// side with no safe path is left out); empty when the direct path is safe.
    pub candidates: Vec<CandidateJson>,
    /// Which path is flown: `"direct"`, `"left"` or `"right"`; `null` when `error` is set.
    pub chosen: Option<Chosen>,
    /// Why this vehicle has no plan, or `null`.
    pub error: Option<String>,
    /// Whether the vehicle was planned in time (it has a `speed`); without, obstacles are
    /// avoided where they are at time 0.
    #[serde(default)]
    pub timed: bool,
    /// Time (s) to fly the chosen path; `null` without a speed or a path.
    #[serde(default)]
    pub arrival_time: Option<f64>,
    /// The first conflict of the direct path in time, whose left and right `candidates` pass.
    #[serde(default)]
    pub first_conflict: Option<ConflictJson>,
    /// Closest approaches of the chosen path, ordered by time (empty when not timed).
    #[serde(default)]
    pub closest_approaches: Vec<ApproachJson>,
    /// The least distance to any other timed vehicle during the common flight (m); `null` if
    /// there is none.
    #[serde(default)]
    pub separation: Option<f64>,
    /// Other vehicles the chosen path comes closer to than `min_separation`.
    #[serde(default)]
    pub residual_conflicts: Vec<ApproachJson>,
    /// Where the vehicles arrive together: how the chosen path was stretched, and the path
    /// flown (`arrival_time` and `closest_approaches` are its); absent otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stretch: Option<StretchJson>,
    /// A route's waypoints as the path flown (the chosen path, or the stretched one) passes
    /// them, in order; absent for a vehicle without waypoints, or without a path.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub waypoints: Vec<WaypointJson>,
}

/// A waypoint as the path flown passes it, as written.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WaypointJson {
    /// x (m).
    pub x: f64,
    /// y (m).
    pub y: f64,
    /// The heading it is passed at (degrees, counter-clockwise from +x): the scenario's, or
    /// the one chosen to make the route shortest.
    pub heading: f64,
    /// Whether the scenario gave the heading.
    pub given: bool,
    /// The arc length along the path flown at which it is passed (m).
    pub s: f64,
    /// When it is passed (s); `null` without a speed.
    pub time: Option<f64>,
}

impl WaypointJson {
    /// The stops of a path flown at `speed` (if any), as written.
    fn list(stops: &[veer_core::route::Stop], speed: Option<f64>) -> Vec<Self> {
        stops
            .iter()
            .map(|st| WaypointJson {
                x: st.pose.position.x,
                y: st.pose.position.y,
                heading: veer_core::geom::angle::wrap_2pi(st.pose.heading).to_degrees(),
                given: st.given,
                s: st.s,
                time: speed.map(|v| st.s / v),
            })
            .collect()
    }
}

/// A path as written in a plan.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PathJson {
    /// Total length (metres).
    pub length: f64,
    /// One letter per segment, e.g. `"LSR"`.
    pub word: String,
    /// The segments in flight order.
    pub segments: Vec<SegmentJson>,
}

/// An obstacle-avoiding path as written in a plan: which side of the first conflicting
/// obstacle it passes, round which obstacles, the PATH fields, and its clearance.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CandidateJson {
    /// `"left"` (the UAV keeps left of the obstacle, going round it clockwise) or `"right"`.
    pub side: Side,
    /// `"cw"` for left, `"ccw"` for right.
    pub rotation: Rotation,
    /// Ids of the obstacles the path goes round, in flight order.
    pub around: Vec<String>,
    /// Total length (metres).
    pub length: f64,
    /// One letter per segment, e.g. `"RSRSL"`.
    pub word: String,
    /// The segments in flight order.
    pub segments: Vec<SegmentJson>,
    /// Least distance (metres) from the path to any safety circle: ≥ 0 up to rounding, 0 where
    /// the path touches one.
    pub min_clearance: f64,
}

impl CandidateJson {
    /// The candidate as written, obstacles named by `ids`.
    pub fn new(c: &Candidate, ids: &[&str]) -> Self {
        Self::named(c, |i| ids[i].to_owned())
    }

    /// The candidate as written, `around` entries named by `name`.
    pub fn named(c: &Candidate, name: impl Fn(usize) -> String) -> Self {
        let path = PathJson::from(&c.path);
        CandidateJson {
            side: c.side,
            rotation: c.rotation,
            around: c.around.iter().map(|&i| name(i)).collect(),
            length: path.length,
            word: path.word,
            segments: path.segments,
            min_clearance: c.min_clearance,
        }
    }
}

/// A segment as written in a plan: points as `[x, y]`, lengths in metres, sweep in degrees.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase", deny_unknown_fields)]
pub enum SegmentJson {
    /// A turn of `sweep_deg` (≥ 0) degrees in direction `turn` about `center`.
    Arc {
        /// Centre of the circle.
        center: [f64; 2],
        /// Radius.
        radius: f64,
        /// `"L"` (counter-clockwise) or `"R"`.
        turn: Turn,
        /// Start point.
        start: [f64; 2],
        /// End point.
        end: [f64; 2],
        /// Angle turned through (degrees, ≥ 0).
        sweep_deg: f64,
        /// Arc length.
        length: f64,
    },
    /// A straight segment.
    Line {
        /// Start point.
        start: [f64; 2],
        /// End point.
        end: [f64; 2],
        /// Length.
        length: f64,
    },
}

impl From<&Segment> for SegmentJson {
    fn from(seg: &Segment) -> Self {
        match seg {
            Segment::Arc(a) => SegmentJson::Arc {
                center: a.center.to_array(),
                radius: a.radius,
                turn: a.turn,
                start: a.start().to_array(),
                end: a.end().to_array(),
                sweep_deg: a.sweep.to_degrees(),
                length: a.length(),
            },
            Segment::Line(l) => SegmentJson::Line {
                start: l.start.to_array(),
                end: l.end.to_array(),
                length: l.length(),
            },
        }
    }
}

impl From<&Path> for PathJson {
    fn from(path: &Path) -> Self {
        PathJson {
            length: path.length(),
            word: path.word(),
            segments: path.segments().iter().map(SegmentJson::from).collect(),
        }
    }
}

/// The planner's view of `scenario`'s obstacles at time 0: their safety circles, indexed.
/// Errors (too many, or values validation would refuse) name the obstacle by its id.
pub fn static_obstacles(scenario: &Scenario) -> Result<Obstacles, ScenarioError> {
    let circles: Vec<Circle> = scenario
        .obstacles
        .iter()
        .map(|o| o.safety_circle())
        .collect();
    Obstacles::new(&circles).map_err(|e| obstacles_error(scenario, &e))
}

/// The planner's refusal of `scenario`'s obstacles as a whole, with each named by its id.
fn obstacles_error(scenario: &Scenario, e: &AvoidError) -> ScenarioError {
    ScenarioError::Invalid {
        field: "obstacles".into(),
        reason: e.describe(|i| scenario.obstacle_name(i)),
    }
}

/// Every vehicle of `scenario` planned on its own round `obstacles` by `plan` (one of
/// [`Planner`]'s static planners), in order.
fn each_vehicle(
    scenario: &Scenario,
    obstacles: &Obstacles,
    plan: fn(&mut Planner, &Obstacles, Pose, Pose, f64) -> Result<VehicleAvoidance, AvoidError>,
) -> Vec<Result<VehicleAvoidance, AvoidError>> {
    let mut planner = Planner::new();
    scenario
        .vehicles
        .iter()
        .map(|v| {
            let (start, goal) = (v.start.to_pose(), v.goal.to_pose());
            if !v.waypoints.is_empty() {
                let (route, rho) = (v.route(), v.turn_radius);
                return veer_core::route::plan_round(
                    &mut planner,
                    obstacles,
                    start,
                    &route,
                    goal,
                    rho,
                    plan,
                )
                .map(|r| r.avoidance);
            }
            plan(&mut planner, obstacles, start, goal, v.turn_radius)
        })
        .collect()
}

/// Every vehicle of `scenario` planned on its own round `obstacles` at their positions at time
/// 0, in order: what the page and the figures draw, the planner's first answer (the book's
/// constructions and the tangent graph, [`Planner::plan_first`]). [`plan`] plans in time where
/// it can, and gives the shortest paths ([`Planner::plan`]: touching and free turns too).
pub fn static_plans(
    scenario: &Scenario,
    obstacles: &Obstacles,
) -> Vec<Result<VehicleAvoidance, AvoidError>> {
    each_vehicle(scenario, obstacles, Planner::plan_first)
}

/// Whether the page plans `scenario` whole, off its main thread, and draws that plan alone: a
/// scene in time ([`crate::timeline::is_timed`]) or a route through waypoints. Otherwise it
/// draws the first answer at once ([`static_plans`]) and the shortest paths over it.
pub fn planned_whole(scenario: &Scenario) -> bool {
    crate::timeline::is_timed(scenario) || scenario.vehicles.iter().any(|v| !v.waypoints.is_empty())
}

/// Every vehicle of `scenario` as the page and the figures draw it, `None` where planning
/// failed outright: of a static scene, the first answer ([`static_obstacles`],
/// [`static_plans`]; [`best_plans`] gives the chosen paths drawn over it); of a scene planned
/// whole ([`planned_whole`]), its plan, in input obstacle indices, as the page shows it once
/// planned (a team arriving together on its own clocks: the figures draw [`drawn`]'s).
pub fn drawn_plans(scenario: &Scenario) -> Result<Vec<Option<VehicleAvoidance>>, ScenarioError> {
    if planned_whole(scenario) {
        let timeline =
            crate::timeline::Timeline::plan(scenario).map_err(|e| obstacles_error(scenario, &e))?;
        return Ok(timeline.plans.into_iter().map(Result::ok).collect());
    }
    let obstacles = static_obstacles(scenario)?;
    Ok(static_plans(scenario, &obstacles)
        .into_iter()
        .map(Result::ok)
        .collect())
}

/// What the figures draw of `scenario`, as the page shows it once planned ([`drawn`]).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Drawn {
    /// Each vehicle's plan ([`drawn_plans`]).
    pub plans: Vec<Option<VehicleAvoidance>>,
    /// A static scene's shortest paths, drawn as the chosen ones ([`best_plans`]).
    pub best: Vec<Option<VehicleAvoidance>>,
    /// Where the team arrives together, each vehicle's stretched flight, drawn as its chosen
    /// path (empty otherwise).
    pub flown: Vec<Option<crate::timeline::Flown>>,
    /// Where the team arrives together, how it was planned (T, what set it, each stretch).
    pub together: Option<veer_core::arrival::Together>,
}

/// What the figures draw of valid `scenario`: [`drawn_plans`] and [`best_plans`]; for a team
/// arriving together, its plan ([`together`]) with each vehicle's stretched flight
/// ([`crate::timeline::Timeline::of_together`]), as the page draws it. A team refused as a
/// whole (`veer plan` says why) is drawn as planned before any stretch.
pub fn drawn(scenario: &Scenario) -> Result<Drawn, ScenarioError> {
    if scenario.together() {
        if let Ok(t) = together(scenario) {
            let timeline = crate::timeline::Timeline::of_together(scenario, &t);
            return Ok(Drawn {
                plans: timeline.plans.into_iter().map(Result::ok).collect(),
                best: Vec::new(),
                flown: timeline.flights.into_iter().map(|f| f.flown).collect(),
                together: Some(t),
            });
        }
    }
    Ok(Drawn {
        plans: drawn_plans(scenario)?,
        best: best_plans(scenario)?,
        flown: Vec::new(),
        together: None,
    })
}

/// Every vehicle of static `scenario` as [`plan`] plans it (the shortest paths,
/// [`Planner::plan`]; `None` where planning failed), which the figures draw as the chosen paths
/// over [`drawn_plans`]' construction, as the page does once it has planned; empty for a scene
/// planned whole ([`planned_whole`]), whose [`drawn_plans`] are already its plans.
pub fn best_plans(scenario: &Scenario) -> Result<Vec<Option<VehicleAvoidance>>, ScenarioError> {
    if planned_whole(scenario) {
        return Ok(Vec::new());
    }
    let obstacles = static_obstacles(scenario)?;
    let plans = each_vehicle(scenario, &obstacles, Planner::plan);
    Ok(plans.into_iter().map(Result::ok).collect())
}

/// Validates `scenario` and plans every vehicle in order ([`veer_core::fleet`]): a vehicle with a
/// `speed` in time round static and moving obstacles and the vehicles before it; one without
/// round the obstacles at their positions at time 0. A vehicle that cannot be planned (start
/// or goal inside a safety circle, no safe path, overflow) gets an `error` entry; the others
/// are planned as usual. More than [`MAX_OBSTACLES`] obstacles are refused as a whole.
pub fn plan(scenario: &Scenario) -> Result<Plan, PlanError> {
    scenario.validate()?;
    if scenario.obstacles.len() > MAX_OBSTACLES {
        return Err(ScenarioError::Invalid {
            field: "obstacles".into(),
            reason: format!(
                "{} obstacles is more than the limit of {MAX_OBSTACLES} the planner accepts",
                scenario.obstacles.len()
            ),
        }
        .into());
    }
    if scenario.together() {
        return plan_together(scenario);
    }
    // Validation has checked everything the planner checks.
    let fleet = scenario
        .plan_fleet()
        .map_err(|error| PlanError::Obstacles {
            error,
            obstacles: obstacle_ids(scenario),
        })?;
    Ok(of_fleet(scenario, &fleet))
}

/// Why a scenario was not planned: it is not a valid scenario, or the planner refused it as a
/// whole. The planner's errors are kept with the ids they name (their messages name obstacles
/// and vehicles by id, as `veer plan` prints them).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PlanError {
    /// Not a valid scenario: the field and what is wrong with it.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// The planner refused the obstacles as a whole.
    #[error("obstacles: {}", .error.describe(|i| id(.obstacles, i)))]
    Obstacles {
        /// The planner's error (obstacles by index).
        error: AvoidError,
        /// The obstacles' ids, by index.
        obstacles: Vec<String>,
    },
    /// The team cannot arrive together (`arrive_together`), or not at the time asked
    /// (`arrival_time`).
    #[error("{}: {}", arrival_field(.error), .error.describe(|i| id(.vehicles, i), |j| id(.obstacles, j)))]
    Arrival {
        /// Why not (vehicles and obstacles by index).
        error: ArrivalError,
        /// The vehicles' ids, by index.
        vehicles: Vec<String>,
        /// The obstacles' ids, by index.
        obstacles: Vec<String>,
    },
}

impl PlanError {
    /// The scenario's field the error is about (`obstacles`, `arrival_time`,
    /// `vehicles[1].speed`, …), or `None` for a document that is not JSON or not a scenario.
    pub fn field(&self) -> Option<&str> {
        match self {
            PlanError::Scenario(ScenarioError::Parse { path, .. }) => {
                (path != ".").then_some(path.as_str())
            }
            PlanError::Scenario(ScenarioError::Invalid { field, .. }) => Some(field),
            PlanError::Obstacles { .. } => Some("obstacles"),
            PlanError::Arrival { error, .. } => Some(arrival_field(error)),
        }
    }
}

/// The field a team's refusal is about.
fn arrival_field(e: &ArrivalError) -> &'static str {
    match e {
        ArrivalError::Avoid(_) => "obstacles",
        ArrivalError::TooEarly { .. } => "arrival_time",
        _ => "arrive_together",
    }
}

/// `ids[i]`, or `#i` past their end (as [`Scenario::obstacle_name`]).
fn id(ids: &[String], i: usize) -> String {
    ids.get(i).cloned().unwrap_or_else(|| format!("#{i}"))
}

/// The ids of `scenario`'s obstacles, by index.
fn obstacle_ids(scenario: &Scenario) -> Vec<String> {
    scenario.obstacles.iter().map(|o| o.id.clone()).collect()
}

/// The scenario JSON `text` parsed, validated and planned ([`Scenario::from_json`], [`plan`]):
/// the plan JSON `veer plan` prints (without its final newline) and the Python package returns,
/// or the error naming the field.
pub fn plan_json(text: &str) -> Result<String, PlanError> {
    Ok(plan(&Scenario::from_json(text)?)?.to_json())
}

/// The plan JSON of `fleet`, planned from `scenario` ([`Scenario::plan_fleet`]).
pub fn of_fleet(scenario: &Scenario, fleet: &fleet::Fleet) -> Plan {
    let ids: Vec<&str> = scenario.obstacles.iter().map(|o| o.id.as_str()).collect();
    let separation = scenario.separation();
    let vids: Vec<&str> = scenario.vehicles.iter().map(|v| v.id.as_str()).collect();
    let who_name = |w: Who| match w {
        Who::Obstacle(j) => (ids[j].to_owned(), Kind::Obstacle),
        Who::Vehicle(i) => (vids[i].to_owned(), Kind::Vehicle),
    };
    let vehicles = fleet
        .vehicles
        .iter()
        .zip(&scenario.vehicles)
        .map(|(e, v)| vehicle_plan(e, &v.id, &fleet.static_index, &ids, &who_name, v.speed))
        .collect();
    Plan {
        vehicles,
        min_separation: separation,
        arrival: None,
    }
}

/// The team of `scenario` (valid, [`Scenario::together`]) planned to arrive together
/// ([`veer_core::arrival::plan_together`]): at its `arrival_time` where given, else as early as
/// all can; refused naming the vehicle or the field ([`PlanError::Arrival`]).
pub fn together(scenario: &Scenario) -> Result<veer_core::arrival::Together, PlanError> {
    let (obstacles, vehicles) = scenario.fleet_inputs();
    let team: Vec<TeamVehicle> = vehicles
        .iter()
        .zip(&scenario.vehicles)
        .map(|(vehicle, v)| {
            // Validation has made sure that every vehicle has a speed.
            let (min_speed, max_speed) = v.speeds().unwrap_or((f64::NAN, f64::NAN));
            TeamVehicle {
                vehicle: vehicle.clone(),
                min_speed,
                max_speed,
            }
        })
        .collect();
    veer_core::arrival::plan_together(
        &obstacles,
        &team,
        scenario.separation(),
        scenario.arrival_time,
    )
    .map_err(|error| PlanError::Arrival {
        error,
        vehicles: scenario.vehicles.iter().map(|v| v.id.clone()).collect(),
        obstacles: obstacle_ids(scenario),
    })
}

/// [`plan`] of a scenario whose vehicles arrive together ([`veer_core::arrival`]): the plan of
/// their unstretched paths, each with its stretch, `arrival_time` = T and the closest
/// approaches of the stretched flights. Refused as a whole where the team cannot arrive
/// together: `arrival_time` where it is earlier than a vehicle can arrive, else
/// `arrive_together`.
fn plan_together(scenario: &Scenario) -> Result<Plan, PlanError> {
    Ok(of_together(scenario, &together(scenario)?))
}

/// The plan JSON of a team planned to arrive together ([`together`]): the plan of their
/// unstretched paths, each with its stretch, `arrival_time` = T, and the arrival.
pub fn of_together(scenario: &Scenario, together: &veer_core::arrival::Together) -> Plan {
    let mut plan = of_fleet(scenario, &together.fleet);
    for ((p, s), entry) in plan
        .vehicles
        .iter_mut()
        .zip(&together.stretches)
        .zip(&together.fleet.vehicles)
    {
        p.arrival_time = Some(s.path.length() / s.speed);
        p.stretch = Some(StretchJson {
            method: s.method.name().into(),
            unstretched_length: s.unstretched_length,
            speed: s.speed,
            radius: s.radius,
            turns: s.turns,
            turn: s.turn,
            waypoint: s.waypoint.map(|w| w.to_array()),
            path: PathJson::from(&s.path),
        });
        if !entry.stops.is_empty() {
            let waypoints: Vec<veer_core::route::Waypoint> = entry
                .stops
                .iter()
                .map(|st| veer_core::route::Waypoint {
                    position: st.pose.position,
                    heading: st.given.then_some(st.pose.heading),
                })
                .collect();
            let stops = veer_core::route::stops_at(&s.path, &waypoints, &s.stops);
            p.waypoints = WaypointJson::list(&stops, Some(s.speed));
        }
    }
    plan.arrival = Some(ArrivalJson {
        time: together.time,
        requested: together.requested,
        latest: together.latest.map(|i| scenario.vehicles[i].id.clone()),
    });
    plan
}

fn approach_json(c: &Closest, who_name: &dyn Fn(Who) -> (String, Kind)) -> ApproachJson {
    let (with, kind) = who_name(c.who);
    ApproachJson {
        with,
        kind,
        time: c.approach.time,
        distance: c.approach.distance,
        clearance: c.clearance,
        uav: c.approach.uav.to_array(),
        other: c.approach.other.to_array(),
    }
}

/// One vehicle's entry: obstacles of a timed plan are named through `static_index` (static
/// ones) and the entry's movers (moving obstacles, vehicles, ghosts).
fn vehicle_plan(
    e: &FleetEntry,
    id: &str,
    static_index: &[usize],
    ids: &[&str],
    who_name: &dyn Fn(Who) -> (String, Kind),
    speed: Option<f64>,
) -> VehiclePlan {
    let names = Names {
        e,
        static_index,
        ids,
        who_name,
    };
    let a = match &e.avoidance {
        Ok(a) => a,
        Err(err) => return VehiclePlan::failed(id, e.timed, names.error(err)),
    };
    VehiclePlan {
        id: id.to_owned(),
        direct: Some(PathJson::from(&a.direct)),
        conflicts: conflicts_met(a, &names),
        candidates: a
            .candidates
            .iter()
            .map(|c| CandidateJson::named(c, |i| names.around(a, i)))
            .collect(),
        chosen: a.chosen.as_ref().ok().copied(),
        error: a.chosen.as_ref().err().map(|err| names.error(err)),
        timed: e.timed,
        arrival_time: match (e.timed, speed, a.chosen_path()) {
            (true, Some(s), Some(p)) => Some(p.length() / s),
            _ => None,
        },
        first_conflict: first_conflict(a, &names),
        closest_approaches: e
            .approaches
            .iter()
            .map(|c| approach_json(c, who_name))
            .collect(),
        separation: e
            .approaches
            .iter()
            .filter(|c| matches!(c.who, Who::Vehicle(_)))
            .map(|c| c.approach.distance)
            .reduce(f64::min),
        residual_conflicts: e
            .residual
            .iter()
            .map(|c| approach_json(c, who_name))
            .collect(),
        stretch: None,
        waypoints: match a.chosen_path() {
            Some(_) => WaypointJson::list(&e.stops, speed.filter(|_| e.timed)),
            None => Vec::new(),
        },
    }
}

impl VehiclePlan {
    /// The plan of a vehicle with no direct path: only its id, whether it is timed and why.
    fn failed(id: &str, timed: bool, error: String) -> Self {
        VehiclePlan {
            id: id.to_owned(),
            direct: None,
            conflicts: Vec::new(),
            candidates: Vec::new(),
            chosen: None,
            error: Some(error),
            timed,
            arrival_time: None,
            first_conflict: None,
            closest_approaches: Vec::new(),
            separation: None,
            residual_conflicts: Vec::new(),
            stretch: None,
            waypoints: Vec::new(),
        }
    }
}

/// How a fleet entry's plan names what it meets: a static obstacle by its id (in a plan in
/// time the planner's index is into the static obstacles alone), a mover (a moving obstacle or
/// an earlier vehicle) by id and kind, a ghost by its mover.
struct Names<'a> {
    e: &'a FleetEntry,
    static_index: &'a [usize],
    ids: &'a [&'a str],
    who_name: &'a dyn Fn(Who) -> (String, Kind),
}

impl Names<'_> {
    /// Static obstacle `i` of the plan.
    fn fixed(&self, i: usize) -> String {
        if self.e.timed {
            self.ids[self.static_index[i]].to_owned()
        } else {
            self.ids[i].to_owned()
        }
    }

    /// Mover `m` of the plan.
    fn mover(&self, m: usize) -> (String, Kind) {
        (self.who_name)(self.e.movers[m])
    }

    /// The circles the plan's indices below this are static obstacles (above: ghosts).
    fn static_count(&self) -> usize {
        if self.e.timed {
            self.static_index.len()
        } else {
            self.ids.len()
        }
    }

    /// Circle `i` of a candidate's `around`: a static obstacle, or a ghost's mover.
    fn around(&self, a: &VehicleAvoidance, i: usize) -> String {
        let n = self.static_count();
        if i < n {
            self.fixed(i)
        } else {
            a.timed
                .as_ref()
                .and_then(|t| t.ghost_mover(i, n))
                .map_or_else(String::new, |m| self.mover(m).0)
        }
    }

    /// `err`'s message, naming what it is about.
    fn error(&self, err: &AvoidError) -> String {
        err.describe_timed(
            |i| self.fixed(i),
            |m| {
                let (n, k) = self.mover(m);
                format!("{} {n}", kind_word(k))
            },
        )
    }
}

/// The obstacles the direct path meets, static hits and moving obstacles, in the order they are
/// first met (by time in a plan in time, else by arc length).
fn conflicts_met(a: &VehicleAvoidance, names: &Names) -> Vec<String> {
    let mut firsts: Vec<(f64, String)> = Vec::new();
    for &o in &a.conflicts {
        let s = a
            .hits
            .iter()
            .filter(|h| h.obstacle == o)
            .map(|h| h.s_enter)
            .fold(f64::INFINITY, f64::min);
        let t = a.timed.as_ref().map_or(s, |t| s / t.speed);
        firsts.push((t, names.fixed(o)));
    }
    if let Some(t) = &a.timed {
        for h in &t.hits {
            if let (name, Kind::Obstacle) = names.mover(h.mover) {
                firsts.push((h.time, name));
            }
        }
    }
    firsts.sort_by(|x, y| x.0.total_cmp(&y.0));
    firsts.into_iter().map(|(_, n)| n).collect()
}

/// The direct path's first conflict: in time, the planner's (static or moving, with when);
/// else the first obstacle it hits.
fn first_conflict(a: &VehicleAvoidance, names: &Names) -> Option<ConflictJson> {
    match &a.timed {
        Some(t) => t.first.map(|c| {
            let (with, kind) = match c {
                veer_core::avoid::dynamic::Conflict::Obstacle(o) => {
                    (names.fixed(o), Kind::Obstacle)
                }
                veer_core::avoid::dynamic::Conflict::Mover(m) => names.mover(m),
            };
            ConflictJson {
                with,
                kind,
                time: t.first_time,
            }
        }),
        None => a.conflicts.first().map(|&o| ConflictJson {
            with: names.fixed(o),
            kind: Kind::Obstacle,
            time: None,
        }),
    }
}

fn kind_word(k: Kind) -> &'static str {
    match k {
        Kind::Obstacle => "obstacle",
        Kind::Vehicle => "vehicle",
    }
}

impl Plan {
    /// The plan as JSON (pretty-printed).
    pub fn to_json(&self) -> String {
        // Plain data with string keys, so serialising cannot fail (serde_json writes a
        // non-finite number as null).
        serde_json::to_string_pretty(self).expect("a plan serialises")
    }

    /// The plan as JSON without indentation (what the planning worker hands the page, which
    /// only parses it), the same numbers as [`Plan::to_json`]. Written here, where the
    /// serialiser is built for speed, not in the extras' glue.
    pub fn to_json_compact(&self) -> String {
        serde_json::to_string(self).expect("a plan serialises")
    }
}
