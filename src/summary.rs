//! The result in words and numbers, for the app's panel and screen readers (pure): per vehicle
//! which path is flown and why, each path's word, length and clearance, and where a failure is.

use glam::DVec2;

use crate::avoid::{Chosen, Obstacles, Side, VehicleAvoidance};
use crate::error::AvoidError;
use crate::path::{Path, Segment};
use crate::scenario::{Scenario, Vehicle};

/// One path as the panel lists it.
#[derive(Clone, Debug, PartialEq)]
pub struct PathSummary {
    /// `"direct"`, `"left"` or `"right"`.
    pub name: &'static str,
    /// Letters spaced, the arcs round obstacles in brackets, e.g. `"R S [L] S R"`.
    pub word: String,
    /// Metres.
    pub length: f64,
    /// Least distance to any safety circle (negative: the path enters one).
    pub min_clearance: f64,
    /// Whether this is the path flown.
    pub chosen: bool,
}

/// What went wrong, and the world point it is about (a pose or an obstacle).
#[derive(Clone, Debug, PartialEq)]
pub struct Fault {
    pub message: String,
    pub at: DVec2,
}

/// A vehicle's result.
#[derive(Clone, Debug, PartialEq)]
pub struct VehicleSummary {
    pub id: String,
    /// `"direct"`, `"left"`, `"right"`, or `None` when there is no plan.
    pub chosen: Option<&'static str>,
    /// Why that path, in one sentence.
    pub reason: String,
    /// Direct first, then the candidates.
    pub paths: Vec<PathSummary>,
    pub fault: Option<Fault>,
}

/// Summarises vehicle `index` of `scenario`, planned as `plan`, obstacles named by their ids.
pub fn vehicle(
    scenario: &Scenario,
    index: usize,
    plan: Result<&VehicleAvoidance, &AvoidError>,
    obstacles: &Obstacles,
) -> VehicleSummary {
    let name = |i: usize| scenario.obstacle_name(i);
    let v = &scenario.vehicles[index];
    let plan = match plan {
        Ok(p) => p,
        Err(e) => return failed(v, e, scenario, &name),
    };
    let chosen = plan.chosen.as_ref().ok().copied();
    let mut paths = vec![PathSummary {
        name: "direct",
        word: marked_word(&plan.direct, &[]),
        length: plan.direct.length(),
        min_clearance: obstacles.min_clearance(&plan.direct),
        chosen: chosen == Some(Chosen::Direct),
    }];
    for c in &plan.candidates {
        let centres: Vec<DVec2> = c
            .around
            .iter()
            .filter_map(|&i| scenario.obstacles.get(i).map(|o| o.center()))
            .collect();
        paths.push(PathSummary {
            name: c.side.name(),
            word: marked_word(&c.path, &centres),
            length: c.path.length(),
            min_clearance: c.min_clearance,
            chosen: chosen == Some(c.side.into()),
        });
    }
    let (chosen_name, reason, fault) = match &plan.chosen {
        Ok(Chosen::Direct) => (
            "direct",
            format!(
                "The direct Dubins path ({}, {:.1} m) clears every safety circle.",
                plan.direct.word(),
                plan.direct.length()
            ),
            None,
        ),
        Ok(side @ (Chosen::Left | Chosen::Right)) => {
            let first = plan
                .conflicts
                .first()
                .map_or_else(String::new, |&i| name(i));
            let side = if *side == Chosen::Left {
                Side::Left
            } else {
                Side::Right
            };
            let other = match side {
                Side::Left => Side::Right,
                Side::Right => Side::Left,
            };
            let why = match (plan.candidate(side), plan.candidate(other)) {
                (Some(a), Some(b)) => format!(
                    "passing it on the {} is {:.1} m shorter than on the {}",
                    side.name(),
                    b.path.length() - a.path.length(),
                    other.name()
                ),
                _ => format!("only the {} side has a safe path", side.name()),
            };
            let what = if first.is_empty() {
                // Planned in time round another UAV only (no obstacle is in the way).
                "comes closer to another UAV in flight than the separation".to_owned()
            } else {
                format!("enters {first}'s safety circle")
            };
            (side.name(), format!("The direct path {what}; {why}."), None)
        }
        Err(e) => return failed_with_paths(v, e, scenario, &name, paths),
    };
    VehicleSummary {
        id: v.id.clone(),
        chosen: Some(chosen_name),
        reason,
        paths,
        fault,
    }
}

fn failed(
    v: &Vehicle,
    e: &AvoidError,
    scenario: &Scenario,
    name: &dyn Fn(usize) -> String,
) -> VehicleSummary {
    failed_with_paths(v, e, scenario, name, Vec::new())
}

fn failed_with_paths(
    v: &Vehicle,
    e: &AvoidError,
    scenario: &Scenario,
    name: &dyn Fn(usize) -> String,
    paths: Vec<PathSummary>,
) -> VehicleSummary {
    let message = format!("{}: {}", v.id, e.describe(name));
    let obstacle_at = |i: usize| scenario.obstacles.get(i).map(|o| o.center());
    let at = match e {
        AvoidError::StartInside { .. } | AvoidError::Geom(_) => Some(v.start.to_pose().position),
        AvoidError::GoalInside { .. } => Some(v.goal.to_pose().position),
        AvoidError::NoSafePath { obstacle } | AvoidError::SearchLimit { obstacle, .. } => {
            obstacle_at(*obstacle)
        }
        AvoidError::BadObstacle { index, .. } => obstacle_at(*index),
        AvoidError::TooManyObstacles { .. } | AvoidError::Timed(_) => None,
    };
    VehicleSummary {
        id: v.id.clone(),
        chosen: None,
        reason: message.clone(),
        paths,
        fault: at.filter(|p| p.is_finite()).map(|at| Fault { message, at }),
    }
}

/// The path's word with spaces, arcs about one of `centres` (the obstacles it goes round) in
/// brackets: `"R S [L] S R"`.
pub fn marked_word(path: &Path, centres: &[DVec2]) -> String {
    let mut out = String::new();
    for seg in path.segments() {
        if !out.is_empty() {
            out.push(' ');
        }
        match seg {
            Segment::Line(_) => out.push('S'),
            Segment::Arc(a) => {
                let letter = a.turn.letter();
                let scale = 1e-9 * a.radius.max(1.0);
                if centres.iter().any(|c| c.distance(a.center) <= scale) {
                    out.push('[');
                    out.push(letter);
                    out.push(']');
                } else {
                    out.push(letter);
                }
            }
        }
    }
    out
}
