//! Why avoidance has no plan ([`AvoidError`], [`TimedError`]), with the obstacles and movers
//! named by index, and [`AvoidError::describe`] to name them by id.

use crate::geom::GeomError;

/// Why obstacle avoidance has no plan for a vehicle (see [`crate::avoid`]). Obstacles are named
/// by their index in the obstacle list (`#3`); [`AvoidError::describe`] names them by id.
#[derive(Clone, Debug, PartialEq)]
pub enum AvoidError {
    /// The start, goal or turn radius cannot be planned with (non-finite, ρ ≤ 0, overflow).
    Geom(GeomError),
    /// An obstacle with a non-finite centre or a safety radius that is not a positive number.
    BadObstacle {
        /// Index of the obstacle.
        index: usize,
        /// `"x"`, `"y"` or `"safety radius"`.
        field: &'static str,
        /// The value given.
        value: f64,
    },
    /// More obstacles than the planner accepts.
    TooManyObstacles {
        /// How many were given.
        count: usize,
        /// [`crate::avoid::MAX_OBSTACLES`].
        max: usize,
    },
    /// The start position is strictly inside an obstacle's safety circle.
    StartInside {
        /// Index of the obstacle.
        obstacle: usize,
        /// Distance from the obstacle's centre.
        distance: f64,
        /// Radius + margin.
        safety_radius: f64,
    },
    /// The goal position is strictly inside an obstacle's safety circle.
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
    Enclosed {
        /// `"start"` or `"goal"`.
        end: &'static str,
        /// Indices of the obstacles, in order round the ring.
        ring: Vec<usize>,
        /// Whether the end's own tightest turn circles close the ring.
        turns: bool,
    },
    /// The search gave up after `limit` steps without a safe path.
    SearchLimit {
        /// Index of the first obstacle the direct path hits.
        obstacle: usize,
        /// The step limit.
        limit: usize,
    },
    /// A failure of planning in time against moving obstacles or other UAVs.
    Timed(TimedError),
    /// A waypoint of the route is strictly inside an obstacle's safety circle. (Routes are
    /// feature `route`, see [`crate::route`].)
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
#[derive(Clone, Debug, PartialEq)]
pub enum TimedError {
    /// At time 0 the start is strictly inside a mover's safety circle (or closer to another
    /// UAV than the minimum separation).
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
    NoSafePath {
        /// Index of the first mover the direct path meets.
        mover: usize,
        /// When it first meets it (s).
        time: f64,
    },
}

impl From<GeomError> for AvoidError {
    fn from(e: GeomError) -> Self {
        AvoidError::Geom(e)
    }
}

impl From<TimedError> for AvoidError {
    fn from(e: TimedError) -> Self {
        AvoidError::Timed(e)
    }
}

impl std::error::Error for AvoidError {}

/// How a message names what an error's indices point at.
struct Names<'a> {
    /// A static obstacle, by its index.
    obstacle: &'a dyn Fn(usize) -> String,
    /// A mover (a moving obstacle or another UAV), by its index in the traffic.
    mover: &'a dyn Fn(usize) -> String,
    /// Whether an enclosing ring's obstacles are listed (they are, once named).
    ring: bool,
}

impl std::fmt::Display for AvoidError {
    /// The message with obstacles and movers named by index (`#3`), as the planner knows them.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let index = |i: usize| format!("#{i}");
        let names = Names {
            obstacle: &index,
            mover: &index,
            ring: false,
        };
        self.write(f, &names)
    }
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
        let names = Names {
            obstacle: &obstacle,
            mover: &mover,
            ring: true,
        };
        let mut out = String::new();
        let _ = self.write(&mut out, &names);
        out
    }

    /// The message with obstacles named by `name(index)` (e.g. their ids) instead of `#index`.
    pub fn describe(&self, name: impl Fn(usize) -> String) -> String {
        self.describe_timed(name, |i| format!("#{i}"))
    }

    /// Writes the message, naming obstacles and movers as `names` says: every message of the
    /// planner, in one place.
    fn write(&self, f: &mut dyn std::fmt::Write, names: &Names<'_>) -> std::fmt::Result {
        let obstacle = names.obstacle;
        match self {
            AvoidError::Geom(e) => write!(f, "{e}"),
            AvoidError::BadObstacle {
                index,
                field,
                value,
            } => write!(
                f,
                "obstacle {}: {field} must be a finite number greater than 0, got {value}",
                obstacle(*index)
            ),
            AvoidError::TooManyObstacles { count, max } => write!(
                f,
                "{count} obstacles is more than the limit of {max} the planner accepts"
            ),
            AvoidError::StartInside {
                obstacle: i,
                distance,
                safety_radius,
            } => write!(
                f,
                "the start is inside the safety circle of obstacle {} ({distance} m from its \
                 centre, safety radius {safety_radius} m)",
                obstacle(*i)
            ),
            AvoidError::GoalInside {
                obstacle: i,
                distance,
                safety_radius,
            } => write!(
                f,
                "the goal is inside the safety circle of obstacle {} ({distance} m from its \
                 centre, safety radius {safety_radius} m)",
                obstacle(*i)
            ),
            AvoidError::NoSafePath { obstacle: i } => write!(
                f,
                "no safe path found: the direct path hits obstacle {} and no path searched \
                 around it avoids every safety circle",
                obstacle(*i)
            ),
            AvoidError::Enclosed { end, ring, turns } => {
                let words = ring_words(*turns, ring.len());
                write!(f, "no path exists: the {end} is {words}")?;
                // The ring, named in order: "(o3, o4 and o5)". Written out rather than with
                // `summary::list` (the same wording): this is in the app's wasm.
                if names.ring {
                    for (k, &i) in ring.iter().enumerate() {
                        f.write_str(match k {
                            0 => " (",
                            _ if k + 1 == ring.len() => " and ",
                            _ => ", ",
                        })?;
                        f.write_str(&obstacle(i))?;
                    }
                    f.write_str(")")?;
                }
                Ok(())
            }
            AvoidError::SearchLimit { obstacle: i, limit } => write!(
                f,
                "no safe path found around obstacle {} within the search limit of {limit} steps",
                obstacle(*i)
            ),
            AvoidError::Timed(e) => e.write(f, names.mover),
            AvoidError::WaypointInside {
                waypoint,
                obstacle: i,
                distance,
                safety_radius,
            } => write!(
                f,
                "waypoint {waypoint} is inside the safety circle of obstacle {} ({distance} m \
                 from its centre, safety radius {safety_radius} m)",
                obstacle(*i)
            ),
            AvoidError::Leg { leg, error } => {
                write!(f, "leg {leg} of the route: ")?;
                error.write(f, names)
            }
        }
    }
}

impl std::fmt::Display for TimedError {
    /// The message with movers named by index (`#2`).
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.write(f, &|i| format!("#{i}"))
    }
}

impl std::error::Error for TimedError {}

impl TimedError {
    /// Writes the message, naming movers by `mover(index)`.
    fn write(
        &self,
        f: &mut dyn std::fmt::Write,
        mover: &dyn Fn(usize) -> String,
    ) -> std::fmt::Result {
        match self {
            TimedError::StartInside {
                mover: i,
                distance,
                radius,
            } => write!(
                f,
                "the start is inside the safety circle of {} at time 0 ({distance} m from it, \
                 radius {radius} m)",
                mover(*i)
            ),
            TimedError::NoSafePath { mover: i, time } => write!(
                f,
                "no safe path in time: the direct path meets {} at t = {time} s and no path \
                 found round it keeps clear of every safety circle at every instant",
                mover(*i)
            ),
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_what_the_indices_point_at() {
        let e = AvoidError::StartInside {
            obstacle: 1,
            distance: 1.5,
            safety_radius: 2.0,
        };
        assert_eq!(
            e.to_string(),
            "the start is inside the safety circle of obstacle #1 (1.5 m from its centre, \
             safety radius 2 m)"
        );
        // An id that reads like another index is still the one named.
        let ids = ["#1", "#0"];
        assert_eq!(
            e.describe(|i| ids[i].to_owned()),
            "the start is inside the safety circle of obstacle #0 (1.5 m from its centre, \
             safety radius 2 m)"
        );
        let ring = AvoidError::Enclosed {
            end: "goal",
            ring: vec![1, 0],
            turns: false,
        };
        assert_eq!(
            ring.to_string(),
            "no path exists: the goal is enclosed by a ring of 2 safety circles, each \
             overlapping the next"
        );
        assert_eq!(
            ring.describe(|i| ids[i].to_owned()),
            "no path exists: the goal is enclosed by a ring of 2 safety circles, each \
             overlapping the next (#0 and #1)"
        );
        let timed = AvoidError::Timed(TimedError::NoSafePath {
            mover: 0,
            time: 4.0,
        });
        assert_eq!(
            timed.describe_timed(|i| format!("obstacle o{i}"), |i| format!("vehicle v{i}")),
            "no safe path in time: the direct path meets vehicle v0 at t = 4 s and no path \
             found round it keeps clear of every safety circle at every instant"
        );
        // Without mover names, movers keep their index.
        assert!(timed.describe(|i| format!("o{i}")).contains("meets #0 at"));
    }
}
