//! Routes round obstacles ([`plan_round`]) and in time ([`plan_in_time`]): each leg that its
//! Dubins path cannot fly safely is planned round the obstacles like any path (see the parent
//! module's docs).

use super::{headings, plan, stops_at, Legs, Route, Stop, Waypoint};
use crate::avoid::dynamic::{Conflict, TimedAvoidance};
use crate::avoid::traffic::Traffic;
use crate::avoid::AvoidError;
use crate::avoid::{self, Candidate, Chosen, Obstacles, Planner, VehicleAvoidance};
use crate::dubins::{Dubins, DubinsPath};
use crate::geom::{Circle, Pose};
use crate::path::{Path, Segment};

/// A planner of one leg round static obstacles: [`Planner::plan`] or [`Planner::plan_first`].
pub type LegPlanner =
    fn(&mut Planner, &Obstacles, Pose, Pose, f64) -> Result<VehicleAvoidance, AvoidError>;

/// A route planned round obstacles: what the planner says of any vehicle, its path through
/// the waypoints, and where it passes them.
#[derive(Clone, Debug, PartialEq)]
pub struct RoutePlan {
    /// `direct` is the route with obstacles ignored ([`plan`]); the candidate, where it is not
    /// safe, the route flown round them (one, on the side of the first conflict it passes).
    pub avoidance: VehicleAvoidance,
    /// The waypoints as the path flown passes them (the direct route's where it is safe, or
    /// where there is no path).
    pub stops: Vec<Stop>,
}

/// Legs flown round static obstacles: the Dubins path where it is safe, else the planner's.
struct Avoided<'a> {
    planner: &'a mut Planner,
    obstacles: &'a Obstacles,
    tol: f64,
    leg: LegPlanner,
}

impl Avoided<'_> {
    /// The leg flown from `d`'s start to its end: its segments and the obstacles it goes round,
    /// or why it has none.
    fn fly(&mut self, d: &DubinsPath) -> Result<(Vec<Segment>, Vec<usize>), AvoidError> {
        let segments = d.segments();
        if self.obstacles.segments_safe(&segments, self.tol) {
            return Ok((segments.to_vec(), Vec::new()));
        }
        let a = (self.leg)(
            self.planner,
            self.obstacles,
            d.start(),
            d.end_pose(),
            d.radius(),
        )?;
        let side = a.chosen.clone()?.side();
        let candidate = side.and_then(|s| a.candidate(s));
        match (a.chosen_path(), candidate) {
            (Some(p), c) => Ok((
                p.segments().to_vec(),
                c.map_or_else(Vec::new, |c| c.around.clone()),
            )),
            (None, _) => Err(AvoidError::NoSafePath {
                obstacle: a.conflicts.first().copied().unwrap_or(0),
            }),
        }
    }
}

impl Legs for Avoided<'_> {
    fn length(&mut self, _: usize, d: &DubinsPath) -> f64 {
        match self.fly(d) {
            Ok((segments, _)) => segments.iter().map(Segment::length).sum(),
            Err(_) => f64::INFINITY,
        }
    }
}

/// Appends `o` unless it is the last already (a route going on round the same obstacle).
fn push_new(around: &mut Vec<usize>, o: usize) {
    if around.last() != Some(&o) {
        around.push(o);
    }
}

/// The touching tolerance of a route: the largest of its legs' ([`Obstacles::tolerance`]).
fn tolerance(obstacles: &Obstacles, poses: &[Pose], rho: f64) -> f64 {
    poses
        .windows(2)
        .map(|w| obstacles.tolerance(&w[0], &w[1], rho))
        .fold(0.0, f64::max)
}

/// The direct route's avoidance before any detour: its path, hits and conflicts, and whether
/// a stop is inside a safety circle; with the tolerance.
fn begin(
    obstacles: &Obstacles,
    direct: &Route,
    waypoints: &[Waypoint],
    rho: f64,
) -> (VehicleAvoidance, Vec<Stop>, f64) {
    let path = direct.path();
    let tol = tolerance(obstacles, &direct.poses, rho);
    let hits = obstacles.hits(&path, tol);
    let mut conflicts: Vec<usize> = Vec::new();
    for h in &hits {
        if !conflicts.contains(&h.obstacle) {
            conflicts.push(h.obstacle);
        }
    }
    let n = direct.poses.len();
    // Each leg a Dubins path of three segments.
    let at: Vec<usize> = (1..n - 1).map(|i| 3 * i).collect();
    let stops = stops_at(&path, waypoints, &at);
    let circles = obstacles.circles();
    let mut chosen = Ok(Chosen::Direct);
    for (i, p) in direct.poses.iter().enumerate().rev() {
        if let Some((obstacle, distance)) = obstacles.containing(p.position, tol) {
            let safety_radius = circles[obstacle].radius;
            chosen = Err(if i == 0 {
                AvoidError::StartInside {
                    obstacle,
                    distance,
                    safety_radius,
                }
            } else if i + 1 == n {
                AvoidError::GoalInside {
                    obstacle,
                    distance,
                    safety_radius,
                }
            } else {
                AvoidError::WaypointInside {
                    waypoint: i - 1,
                    obstacle,
                    distance,
                    safety_radius,
                }
            });
        }
    }
    let out = VehicleAvoidance {
        direct: path,
        hits,
        conflicts,
        candidates: Vec::new(),
        chosen,
        timed: None,
    };
    (out, stops, tol)
}

/// The side of the circle centred at `pivot` that `path` passes, against the direct path's
/// winding outside `circle` ([`avoid::side_of`]).
fn side_against(direct: &Path, circle: &Circle, path: &Path) -> avoid::Side {
    let spans = avoid::path_spans(direct, circle);
    let enter = spans.first().map_or(f64::INFINITY, |s| s.0);
    let exit = spans.last().map_or(f64::NEG_INFINITY, |s| s.1);
    let t_ref = avoid::winding_between(direct, 0.0, enter, circle.center)
        + avoid::winding_between(direct, exit, f64::INFINITY, circle.center);
    avoid::side_of(avoid::winding(path, circle.center), t_ref)
}

/// The shortest route from `start` through `waypoints` to `goal` round the safety circles of
/// `obstacles` (see the module docs), each blocked leg planned by `leg`.
///
/// `Err` only for numbers the route cannot be computed with; a stop inside a safety circle or
/// a leg without a safe path is in the avoidance's `chosen` ([`AvoidError::WaypointInside`],
/// [`AvoidError::Leg`]).
#[allow(clippy::too_many_arguments)]
pub fn plan_round(
    planner: &mut Planner,
    obstacles: &Obstacles,
    start: Pose,
    waypoints: &[Waypoint],
    goal: Pose,
    rho: f64,
    leg: LegPlanner,
) -> Result<RoutePlan, AvoidError> {
    let direct = plan(start, waypoints, goal, rho)?;
    let (out, stops, tol) = begin(obstacles, &direct, waypoints, rho);
    let (Some(&first), true) = (out.conflicts.first(), out.chosen.is_ok()) else {
        return Ok(RoutePlan {
            avoidance: out,
            stops,
        });
    };
    // The headings searched with each blocked leg priced by the planner's first answer (the
    // book's constructions and the tangent graph: a fraction of the shortest planner's time),
    // the direct route's headings a seed; then the route flown with `leg` at those headings or
    // at the direct route's, whichever is shorter: never longer than the direct route's
    // headings with each leg avoided.
    let mut search = Avoided {
        planner: &mut *planner,
        obstacles,
        tol,
        leg: Planner::plan_first,
    };
    let poses = headings(
        start,
        waypoints,
        goal,
        rho,
        &mut search,
        Some(&direct.poses),
    )?;
    let mut legs = Avoided {
        planner,
        obstacles,
        tol,
        leg,
    };
    let found = fly_route(&mut legs, &poses, rho)?;
    // Where the search kept the seed's headings, that route is the one just flown.
    let seed = match poses == direct.poses {
        true => None,
        false => Some(fly_route(&mut legs, &direct.poses, rho)?),
    };
    let (segments, around, at) = match (found, seed) {
        (Ok(a), Some(Ok(b))) => {
            let len = |f: &Flown| f.0.iter().map(Segment::length).sum::<f64>();
            if len(&b) < len(&a) {
                b
            } else {
                a
            }
        }
        (Ok(a), _) | (Err(_), Some(Ok(a))) => a,
        (Err((j, error)), _) => return Ok(leg_failed(out, stops, j, error)),
    };
    let pivot = obstacles.circles()[first];
    let flown = Path::new(start, segments);
    Ok(flown_round(
        out, &pivot, flown, around, obstacles, waypoints, &at,
    ))
}

/// A route flown leg by leg: its segments, the obstacles it goes round, and the index of the
/// segment after each waypoint.
type Flown = (Vec<Segment>, Vec<usize>, Vec<usize>);

/// The route through `poses` flown by `legs`, or the first leg without a path and why.
fn fly_route(
    legs: &mut Avoided,
    poses: &[Pose],
    rho: f64,
) -> Result<Result<Flown, (usize, AvoidError)>, AvoidError> {
    let mut segments = Vec::new();
    let mut around: Vec<usize> = Vec::new();
    let mut at = Vec::with_capacity(poses.len().saturating_sub(2));
    for (j, w) in poses.windows(2).enumerate() {
        if j > 0 {
            at.push(segments.len());
        }
        let d = Dubins::new(w[0], w[1], rho)?.shortest();
        match legs.fly(&d) {
            Ok((s, a)) => {
                segments.extend(s);
                for o in a {
                    push_new(&mut around, o);
                }
            }
            Err(error) => return Ok(Err((j, error))),
        }
    }
    Ok(Ok((segments, around, at)))
}

/// `out` with the candidate `path` (going round `around`, passing the waypoints at segments
/// `at`) chosen, on the side of `pivot` it passes.
fn flown_round(
    mut out: VehicleAvoidance,
    pivot: &Circle,
    path: Path,
    around: Vec<usize>,
    obstacles: &Obstacles,
    waypoints: &[Waypoint],
    at: &[usize],
) -> RoutePlan {
    let side = side_against(&out.direct, pivot, &path);
    let stops = stops_at(&path, waypoints, at);
    out.candidates.push(Candidate {
        side,
        rotation: side.rotation(),
        around,
        min_clearance: obstacles.min_clearance(&path),
        path,
    });
    out.chosen = Ok(side.into());
    RoutePlan {
        avoidance: out,
        stops,
    }
}

/// `out` (the direct route's, with its `stops`) where leg `leg` has no path, for `error`.
fn leg_failed(
    mut out: VehicleAvoidance,
    stops: Vec<Stop>,
    leg: usize,
    error: AvoidError,
) -> RoutePlan {
    out.chosen = Err(AvoidError::Leg {
        leg,
        error: Box::new(error),
    });
    RoutePlan {
        avoidance: out,
        stops,
    }
}

/// [`plan_round`] in time: the UAV flies at `speed` from t = 0 round the static `obstacles`
/// and the `traffic`. The headings are those of the shortest route round the static
/// obstacles (searched as in [`plan_round`]); each leg is then planned in time ([`Planner::plan_timed`]) from when the leg
/// before it ends, among the movers as they are then ([`Traffic::shifted`]).
#[allow(clippy::too_many_arguments)]
pub fn plan_in_time(
    planner: &mut Planner,
    obstacles: &Obstacles,
    traffic: &Traffic,
    start: Pose,
    waypoints: &[Waypoint],
    goal: Pose,
    rho: f64,
    speed: f64,
) -> Result<RoutePlan, AvoidError> {
    let direct = plan(start, waypoints, goal, rho)?;
    let (mut out, stops, tol) = begin(obstacles, &direct, waypoints, rho);
    let static_first = out.conflicts.first().copied();
    let mut timed = TimedAvoidance {
        speed,
        hits: traffic.path_hits(&out.direct, speed, tol),
        first: static_first.map(Conflict::Obstacle),
        first_time: out.hits.first().map(|h| h.s_enter / speed),
        ghosts: Vec::new(),
        loiters: 0,
    };
    if let Some(h) = timed.hits.first() {
        if timed.first_time.is_none_or(|t| h.time < t) {
            timed.first = Some(Conflict::Mover(h.mover));
            timed.first_time = Some(h.time);
        }
    }
    let pivot = match (timed.first, timed.first_time) {
        (Some(Conflict::Obstacle(o)), _) => Some(obstacles.circles()[o]),
        (Some(Conflict::Mover(m)), Some(t)) => {
            let mover = &traffic.movers()[m];
            mover.position_at(t).map(|center| Circle {
                center,
                radius: mover.radius,
            })
        }
        _ => None,
    };
    let (Some(pivot), true) = (pivot, out.chosen.is_ok()) else {
        out.timed = Some(timed);
        return Ok(RoutePlan {
            avoidance: out,
            stops,
        });
    };
    let poses = if out.conflicts.is_empty() {
        direct.poses.clone()
    } else {
        // Priced as in `plan_round`, by the planner's first answer.
        let mut legs = Avoided {
            planner: &mut *planner,
            obstacles,
            tol,
            leg: Planner::plan_first,
        };
        headings(start, waypoints, goal, rho, &mut legs, Some(&direct.poses))?
    };
    let n_static = obstacles.len();
    let mut segments: Vec<Segment> = Vec::new();
    let mut around: Vec<usize> = Vec::new();
    let mut at = Vec::with_capacity(waypoints.len());
    let mut t = 0.0;
    for (j, w) in poses.windows(2).enumerate() {
        if j > 0 {
            at.push(segments.len());
        }
        let here = traffic.shifted(t);
        let a = planner.plan_timed(obstacles, &here, w[0], w[1], rho, speed)?;
        let (Some(path), Ok(chosen)) = (a.chosen_path(), a.chosen.clone()) else {
            let error = a.chosen.err().unwrap_or(AvoidError::NoSafePath {
                obstacle: a.conflicts.first().copied().unwrap_or(0),
            });
            out.timed = Some(timed);
            return Ok(leg_failed(out, stops, j, error));
        };
        let t0 = t;
        t += path.length() / speed;
        segments.extend_from_slice(path.segments());
        if let Some(leg) = a.timed.as_ref() {
            let offset = timed.ghosts.len();
            if let Some(c) = chosen.side().and_then(|s| a.candidate(s)) {
                for &i in &c.around {
                    push_new(&mut around, if i < n_static { i } else { i + offset });
                }
            }
            timed
                .ghosts
                .extend(leg.ghosts.iter().map(|g| crate::avoid::dynamic::Ghost {
                    time: g.time + t0,
                    ..*g
                }));
            timed.loiters += leg.loiters;
        }
    }
    out.timed = Some(timed);
    let flown = Path::new(start, segments);
    Ok(flown_round(
        out, &pivot, flown, around, obstacles, waypoints, &at,
    ))
}
