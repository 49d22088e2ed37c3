//! The plan format (JSON, see docs/formats.md) and the planner that fills it: for now each
//! vehicle's direct path is its shortest Dubins path; obstacles are validated but not avoided.

use serde::{Deserialize, Serialize};

use crate::dubins;
use crate::error::ScenarioError;
use crate::geom::Turn;
use crate::path::{Path, Segment};
use crate::scenario::Scenario;

/// The value of [`VehiclePlan::chosen`] when the vehicle flies its direct path.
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
    /// Ids of the obstacles the direct path violates (not yet computed: always empty).
    pub conflicts: Vec<String>,
    /// Obstacle-avoiding alternatives (not yet computed: always empty).
    pub candidates: Vec<PathJson>,
    /// Which path is flown: `"direct"`, or `null` when `error` is set.
    pub chosen: Option<String>,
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

/// Validates `scenario` and plans every vehicle.
pub fn plan(scenario: &Scenario) -> Result<Plan, ScenarioError> {
    scenario.validate()?;
    let vehicles = scenario
        .vehicles
        .iter()
        .map(
            |v| match dubins::shortest(v.start.to_pose(), v.goal.to_pose(), v.turn_radius) {
                Ok(d) => VehiclePlan {
                    id: v.id.clone(),
                    direct: Some(PathJson::from(&d.to_path())),
                    conflicts: Vec::new(),
                    candidates: Vec::new(),
                    chosen: Some(CHOSEN_DIRECT.to_owned()),
                    error: None,
                },
                Err(e) => VehiclePlan {
                    id: v.id.clone(),
                    direct: None,
                    conflicts: Vec::new(),
                    candidates: Vec::new(),
                    chosen: None,
                    error: Some(e.to_string()),
                },
            },
        )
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
