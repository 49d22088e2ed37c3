//! The plan format (JSON, see docs/formats.md) and the planner that fills it: each vehicle's
//! direct (Dubins) path, the obstacles it hits, and the best safe paths passing the first of
//! them on the left and on the right ([`crate::avoid`]).

use serde::{Deserialize, Serialize};

use crate::avoid::{Candidate, Obstacles, Planner, MAX_OBSTACLES};
pub use crate::avoid::{Chosen, Rotation, Side};
use crate::error::ScenarioError;
use crate::geom::{Circle, Turn};
use crate::path::{Path, Segment};
use crate::scenario::Scenario;

/// The value of [`VehiclePlan::chosen`] when the vehicle flies its direct path, as written.
pub const CHOSEN_DIRECT: &str = "direct";

/// A plan: one entry per vehicle of the scenario, in the same order.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Plan {
    /// The vehicles' plans.
    pub vehicles: Vec<VehiclePlan>,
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
        let path = PathJson::from(&c.path);
        CandidateJson {
            side: c.side,
            rotation: c.rotation,
            around: c.around.iter().map(|&i| ids[i].to_owned()).collect(),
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

/// Validates `scenario` and plans every vehicle round the obstacles (their positions at time
/// 0). A vehicle that cannot be planned (start or goal inside a safety circle, no safe path,
/// overflow) gets an `error` entry; the others are planned as usual. More than
/// [`MAX_OBSTACLES`] obstacles are refused as a whole.
pub fn plan(scenario: &Scenario) -> Result<Plan, ScenarioError> {
    scenario.validate()?;
    if scenario.obstacles.len() > MAX_OBSTACLES {
        return Err(ScenarioError::Invalid {
            field: "obstacles".into(),
            reason: format!(
                "{} obstacles is more than the limit of {MAX_OBSTACLES} the planner accepts",
                scenario.obstacles.len()
            ),
        });
    }
    let circles: Vec<Circle> = scenario
        .obstacles
        .iter()
        .map(|o| o.safety_circle())
        .collect();
    let ids: Vec<&str> = scenario.obstacles.iter().map(|o| o.id.as_str()).collect();
    // Validation has checked everything Obstacles checks.
    let obstacles = Obstacles::new(&circles).map_err(|e| ScenarioError::Invalid {
        field: "obstacles".into(),
        reason: e.describe(|i| ids[i].to_owned()),
    })?;
    let name = |i: usize| ids[i].to_owned();
    let mut planner = Planner::new();
    let vehicles = scenario
        .vehicles
        .iter()
        .map(|v| {
            let id = v.id.clone();
            match planner.plan(
                &obstacles,
                v.start.to_pose(),
                v.goal.to_pose(),
                v.turn_radius,
            ) {
                Ok(a) => VehiclePlan {
                    id,
                    direct: Some(PathJson::from(&a.direct)),
                    conflicts: a.conflicts.iter().map(|&i| name(i)).collect(),
                    candidates: a
                        .candidates
                        .iter()
                        .map(|c| CandidateJson::new(c, &ids))
                        .collect(),
                    chosen: a.chosen.as_ref().ok().copied(),
                    error: a.chosen.as_ref().err().map(|e| e.describe(name)),
                },
                Err(e) => VehiclePlan {
                    id,
                    direct: None,
                    conflicts: Vec::new(),
                    candidates: Vec::new(),
                    chosen: None,
                    error: Some(e.describe(name)),
                },
            }
        })
        .collect();
    Ok(Plan { vehicles })
}

impl Plan {
    /// The plan as JSON (pretty-printed).
    pub fn to_json(&self) -> String {
        // Plain data with string keys; non-finite numbers cannot occur in a plan of a valid
        // scenario, and serde_json writes them as null anyway.
        serde_json::to_string_pretty(self).unwrap_or_default()
    }
}
