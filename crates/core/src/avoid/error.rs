//! Why avoidance has no plan ([`AvoidError`], [`TimedError`]), with the obstacles and movers
//! named by index, and [`AvoidError::describe`] to name them by id.

use thiserror::Error;

use crate::geom::GeomError;

/// Why obstacle avoidance has no plan for a vehicle (see [`crate::avoid`]). Obstacles are named
/// by their index in the obstacle list (`#3`); [`AvoidError::describe`] names them by id.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum AvoidError {
    /// The start, goal or turn radius cannot be planned with (non-finite, ρ ≤ 0, overflow).
    #[error(transparent)]
    Geom(#[from] GeomError),
    /// An obstacle with a non-finite centre or a safety radius that is not a positive number.
    #[error("obstacle #{index}: {field} must be a finite number greater than 0, got {value}")]
    BadObstacle {
        /// Index of the obstacle.
        index: usize,
        /// `"x"`, `"y"` or `"safety radius"`.
        field: &'static str,
        /// The value given.
        value: f64,
    },
    /// More obstacles than the planner accepts.
    #[error("{count} obstacles is more than the limit of {max} the planner accepts")]
    TooManyObstacles {
        /// How many were given.
        count: usize,
        /// [`crate::avoid::MAX_OBSTACLES`].
        max: usize,
    },
    /// The start position is strictly inside an obstacle's safety circle.
    #[error("the start is inside the safety circle of obstacle #{obstacle} ({distance} m from its centre, safety radius {safety_radius} m)")]
    StartInside {
        /// Index of the obstacle.
        obstacle: usize,
        /// Distance from the obstacle's centre.
        distance: f64,
        /// Radius + margin.
        safety_radius: f64,
    },
    /// The goal position is strictly inside an obstacle's safety circle.
    #[error("the goal is inside the safety circle of obstacle #{obstacle} ({distance} m from its centre, safety radius {safety_radius} m)")]
    GoalInside {
        /// Index of the obstacle.
        obstacle: usize,
        /// Distance from the obstacle's centre.
        distance: f64,
        /// Radius + margin.
        safety_radius: f64,
    },
    /// No path the planner searched avoids every safety circle, and no ring of overlapping
    /// circles separates the start from the goal (else [`AvoidError::Enclosed`]); `obstacle` is
    /// the first one the direct path hits.
    #[error("no safe path found: the direct path hits obstacle #{obstacle} and no path searched around it avoids every safety circle")]
    NoSafePath {
        /// Index of the first obstacle the direct path hits.
        obstacle: usize,
    },
    /// Proven: a ring of safety circles, each overlapping the next and the last the first,
    /// separates the start from the goal, so every path between them enters one (see
    /// [`crate::avoid::enclosure`]); or, where `turns`, the UAV cannot turn tightly enough to
    /// get away from the `end` (at the goal, to come in to it): its two tightest turns and a
    /// chain of safety circles close round it ([`crate::avoid::enclosure::boxed_in`]). `ring`
    /// names the obstacles in order round the ring (along the chain); `end` is `"start"` or
    /// `"goal"`, the one it encloses.
    #[error("no path exists: the {end} is {}", ring_words(*.turns, .ring.len()))]
    Enclosed {
        /// `"start"` or `"goal"`.
        end: &'static str,
        /// Indices of the obstacles, in order round the ring.
        ring: Vec<usize>,
        /// Whether the end's own tightest turn circles close the ring.
        turns: bool,
    },
    /// The search gave up after `limit` steps without a safe path.
    #[error(
        "no safe path found around obstacle #{obstacle} within the search limit of {limit} steps"
    )]
    SearchLimit {
        /// Index of the first obstacle the direct path hits.
        obstacle: usize,
        /// The step limit.
        limit: usize,
    },
    /// A failure of planning in time against moving obstacles or other UAVs.
    #[error(transparent)]
    Timed(#[from] TimedError),
    /// A waypoint of the route is strictly inside an obstacle's safety circle. (Routes are
    /// feature `route`, see [`crate::route`].)
    #[cfg(feature = "route")]
    #[error("waypoint {waypoint} is inside the safety circle of obstacle #{obstacle} ({distance} m from its centre, safety radius {safety_radius} m)")]
    WaypointInside {
        /// Index of the waypoint in the vehicle's `waypoints`.
        waypoint: usize,
        /// Index of the obstacle.
        obstacle: usize,
        /// Distance from the obstacle's centre.
        distance: f64,
        /// Radius + margin.
        safety_radius: f64,
    },
    /// One leg of a route (from stop `leg` to stop `leg + 1`; stop 0 is the start, stop k the
    /// waypoint k − 1, the last the goal) has no path; `error` says why, its "start" and
    /// "goal" being the leg's.
    #[cfg(feature = "route")]
    #[error("leg {leg} of the route: {error}")]
    Leg {
        /// Index of the leg (0: from the start to the first waypoint).
        leg: usize,
        /// Why the leg has no path.
        error: Box<AvoidError>,
    },
}

/// Why planning in time ([`crate::avoid::Planner::plan_timed`]) has no plan. Movers (moving
/// obstacles, other UAVs) are named by their index in the traffic (`#2`);
/// [`AvoidError::describe_timed`] names them.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum TimedError {
    /// At time 0 the start is strictly inside a mover's safety circle (or closer to another
    /// UAV than the minimum separation).
    #[error("the start is inside the safety circle of #{mover} at time 0 ({distance} m from it, radius {radius} m)")]
    StartInside {
        /// Index of the mover.
        mover: usize,
        /// Distance from the mover then.
        distance: f64,
        /// Its safety radius (or the separation).
        radius: f64,
    },
    /// The direct path meets a mover and no path around it found keeps clear of every
    /// safety circle in time (a delayed arrival was tried too).
    #[error("no safe path in time: the direct path meets #{mover} at t = {time} s and no path found round it keeps clear of every safety circle at every instant")]
    NoSafePath {
        /// Index of the first mover the direct path meets.
        mover: usize,
        /// When it first meets it (s).
        time: f64,
    },
}

impl AvoidError {
    /// The message with static obstacles named by `obstacle(index)` and movers (moving
    /// obstacles, other UAVs: their index in the traffic) by `mover(index)`, e.g.
    /// `"obstacle o2"` / `"vehicle uav1"`, instead of `#index`.
    pub fn describe_timed(
        &self,
        obstacle: impl Fn(usize) -> String,
        mover: impl Fn(usize) -> String,
    ) -> String {
        match self {
            AvoidError::Timed(TimedError::StartInside { mover: i, .. })
            | AvoidError::Timed(TimedError::NoSafePath { mover: i, .. }) => {
                self.to_string().replacen(&format!("#{i}"), &mover(*i), 1)
            }
            #[cfg(feature = "route")]
            AvoidError::Leg { leg, error } => {
                format!(
                    "leg {leg} of the route: {}",
                    error.describe_timed(obstacle, mover)
                )
            }
            _ => self.describe(obstacle),
        }
    }

    /// The message with obstacles named by `name(index)` (e.g. their ids) instead of `#index`.
    pub fn describe(&self, name: impl Fn(usize) -> String) -> String {
        let text = self.to_string();
        match self {
            AvoidError::BadObstacle { index: i, .. }
            | AvoidError::StartInside { obstacle: i, .. }
            | AvoidError::GoalInside { obstacle: i, .. }
            | AvoidError::NoSafePath { obstacle: i }
            | AvoidError::SearchLimit { obstacle: i, .. } => {
                text.replacen(&format!("#{i}"), &name(*i), 1)
            }
            #[cfg(feature = "route")]
            AvoidError::WaypointInside { obstacle: i, .. } => {
                text.replacen(&format!("#{i}"), &name(*i), 1)
            }
            #[cfg(feature = "route")]
            AvoidError::Leg { leg, error } => {
                format!("leg {leg} of the route: {}", error.describe(name))
            }
            // The ring, named in order: "(o3, o4 and o5)". Written out rather than with
            // `summary::list` (the same wording): this is in the app's wasm, where sharing it
            // cost 0.2 KB of its download budget.
            AvoidError::Enclosed { ring, .. } => {
                let mut out = text;
                for (k, &i) in ring.iter().enumerate() {
                    out.push_str(match k {
                        0 => " (",
                        _ if k + 1 == ring.len() => " and ",
                        _ => ", ",
                    });
                    out.push_str(&name(i));
                }
                out.push(')');
                out
            }
            AvoidError::Geom(_) | AvoidError::TooManyObstacles { .. } | AvoidError::Timed(_) => {
                text
            }
        }
    }
}

/// [`AvoidError::Enclosed`]'s ring in words: of circles alone, or closed by the end's turns.
fn ring_words(turns: bool, n: usize) -> String {
    let (what, shape) = if turns {
        ("boxed in: even its tightest turns meet", "chain")
    } else {
        ("enclosed by", "ring")
    };
    match n {
        1 => format!("{what} a safety circle"),
        _ => format!("{what} a {shape} of {n} safety circles, each overlapping the next"),
    }
}
