//! Routes through waypoints (issue 17): start → waypoints → goal, one Dubins leg between each
//! stop and the next, where a waypoint without a heading gets the heading that makes the whole
//! route shortest.
//!
//! 1. Dynamic programming over [`HEADINGS`] headings per free waypoint (every 10°): the route's
//!    length is the sum of its legs', and a leg depends only on the headings at its two ends,
//!    so the best route over the sampled headings is exact (Bellman), in Σ Kᵢ·Kᵢ₊₁ Dubins legs.
//! 2. Each free heading is then refined continuously, one at a time with the others held, by
//!    Brent's method on the two legs it joins (coordinate descent, `minimize`), in a
//!    bracket that shrinks as the headings settle, so that the answer is not quantised by the
//!    samples. Only improvements are kept.
//!
//! Round obstacles ([`plan_round`]) a leg that its Dubins path cannot fly safely costs the
//! length of the planner's first answer round them ([`crate::avoid::Planner::plan_first`], a
//! fraction of the shortest planner's time): the Dubins length stays a lower bound, so the
//! programme evaluates a leg's avoided length only where that bound could still win, and
//! stays exact over the sampled headings for that cost. The route is then flown with the
//! planner the caller names, at those headings or the obstacle-free route's if shorter. In time
//! ([`plan_in_time`]) the headings are chosen round the static obstacles, then each leg is
//! planned in time from when the one before it ends, among the movers seen from then.
//!
//! Exact: every leg (closed-form Dubins words, or the planner's path), the route's length.
//! Searched: the headings (the best sampled route, then a local optimum from it).

use std::f64::consts::TAU;

use glam::DVec2;
use thiserror::Error;

use crate::dubins::{Dubins, DubinsPath};
use crate::geom::angle::wrap_2pi;
use crate::geom::GeomError;
use crate::geom::Pose;
use crate::minimize::brent;
use crate::path::{Path, Segment};

// Round obstacles and in time.
mod avoided;
pub use avoided::{plan_in_time, plan_round, LegPlanner, RoutePlan};

/// Headings sampled per free waypoint by the dynamic programme (every 10°). Refinement takes
/// the rest: on `benches/route.rs` 5° gives the same lengths at 3.4× the time, and on
/// `tests/route.rs` the result is no longer than a brute-force search at 1°.
pub const HEADINGS: usize = 36;
/// Refinement stops when no free heading moves by more than this (radians): near its optimum
/// the length is quadratic in a heading, so this is far below 10⁻⁹ m.
pub const HEADING_TOL: f64 = 1e-8;
/// The most coordinate-descent sweeps of one refinement.
const MAX_SWEEPS: usize = 64;

/// A point the route passes through, with the heading to pass it at, or `None` to choose it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Waypoint {
    /// Where (m).
    pub position: DVec2,
    /// Heading (radians, counter-clockwise from +x); `None`: free.
    pub heading: Option<f64>,
}

/// A route: the pose at every stop (start, each waypoint, goal) and the Dubins leg from each to
/// the next.
#[derive(Clone, Debug, PartialEq)]
pub struct Route {
    /// Start, the waypoints with their headings (given or chosen), goal.
    pub poses: Vec<Pose>,
    /// `poses.len() − 1` legs.
    pub legs: Vec<DubinsPath>,
}

impl Route {
    /// Total length (m).
    pub fn length(&self) -> f64 {
        self.legs.iter().map(DubinsPath::length).sum()
    }

    /// The route as one path: the legs' segments in order.
    pub fn path(&self) -> Path {
        let segments: Vec<Segment> = self.legs.iter().flat_map(|l| l.segments()).collect();
        Path::new(self.poses[0], segments)
    }

    /// The arc length at which stop `i` is passed (0 at the start).
    pub fn length_at(&self, i: usize) -> f64 {
        self.legs[..i.min(self.legs.len())]
            .iter()
            .map(DubinsPath::length)
            .sum()
    }
}

/// A waypoint as a planned route passes it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stop {
    /// Where and at which heading (given, or chosen by the planner).
    pub pose: Pose,
    /// Whether the heading was given.
    pub given: bool,
    /// The index in the path's segments of the first segment after it.
    pub segment: usize,
    /// The arc length along the path at which it is passed (m).
    pub s: f64,
}

/// The stops of `path` at segment indices `at` (one per waypoint, in order).
pub fn stops_at(path: &Path, waypoints: &[Waypoint], at: &[usize]) -> Vec<Stop> {
    let segs = path.segments();
    let mut out = Vec::with_capacity(at.len());
    let (mut s, mut k) = (0.0, 0);
    for (w, &i) in waypoints.iter().zip(at) {
        while k < i.min(segs.len()) {
            s += segs[k].length();
            k += 1;
        }
        out.push(Stop {
            pose: Pose::new(w.position, w.heading.unwrap_or(path.pose_at(s).heading)),
            given: w.heading.is_some(),
            segment: i,
            s,
        });
    }
    out
}

impl From<RouteError> for crate::avoid::AvoidError {
    fn from(e: RouteError) -> Self {
        use crate::avoid::AvoidError;
        match e {
            RouteError::Geom(g) => AvoidError::Geom(g),
            RouteError::NonFinite { part, value, .. } => AvoidError::Geom(GeomError::NonFinite {
                name: "waypoint",
                part,
                value,
            }),
        }
    }
}

/// Why a route cannot be computed.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum RouteError {
    /// The start, the goal or the turn radius is unusable (non-finite, ρ ≤ 0, overflow).
    #[error(transparent)]
    Geom(#[from] GeomError),
    /// A waypoint's coordinate or heading is not a finite number.
    #[error("waypoint {index}: {part} must be a finite number, got {value}")]
    NonFinite {
        /// Index of the waypoint.
        index: usize,
        /// `x`, `y` or `heading`.
        part: &'static str,
        /// The value.
        value: f64,
    },
}

/// The cost of a route's legs: at least the Dubins length of the leg's end poses.
pub(crate) trait Legs {
    /// The length of leg `j` (from stop j to stop j + 1) whose shortest Dubins path is `d`;
    /// +∞ where it cannot be flown.
    fn length(&mut self, j: usize, d: &DubinsPath) -> f64;

    /// Whether [`Legs::length`] is always the Dubins length (so it costs nothing to ask).
    fn free(&self) -> bool {
        false
    }
}

/// Legs flown as Dubins paths, obstacles ignored.
pub(crate) struct Free;

impl Legs for Free {
    fn length(&mut self, _: usize, d: &DubinsPath) -> f64 {
        d.length()
    }

    fn free(&self) -> bool {
        true
    }
}

/// Checks the waypoints' numbers, then the start, the goal and ρ (the error names which).
fn check(start: Pose, waypoints: &[Waypoint], goal: Pose, rho: f64) -> Result<(), RouteError> {
    for (index, w) in waypoints.iter().enumerate() {
        let parts = [("x", w.position.x), ("y", w.position.y)];
        for (part, value) in parts.into_iter().chain(w.heading.map(|h| ("heading", h))) {
            if !value.is_finite() {
                return Err(RouteError::NonFinite { index, part, value });
            }
        }
    }
    Dubins::new(start, goal, rho)?;
    Ok(())
}

/// The stops' positions: start, waypoints, goal.
fn positions(start: Pose, waypoints: &[Waypoint], goal: Pose) -> Vec<DVec2> {
    std::iter::once(start.position)
        .chain(waypoints.iter().map(|w| w.position))
        .chain(std::iter::once(goal.position))
        .collect()
}

/// The shortest route from `start` through `waypoints` (in order) to `goal` with turn radius
/// `rho`, over the free waypoints' headings (see the module docs).
pub fn plan(
    start: Pose,
    waypoints: &[Waypoint],
    goal: Pose,
    rho: f64,
) -> Result<Route, RouteError> {
    check(start, waypoints, goal, rho)?;
    let poses = headings(start, waypoints, goal, rho, &mut Free, None)?;
    let legs = poses
        .windows(2)
        .map(|w| Ok(Dubins::new(w[0], w[1], rho)?.shortest()))
        .collect::<Result<_, RouteError>>()?;
    Ok(Route { poses, legs })
}

/// The stops' poses with the free headings that make the route shortest for the leg costs
/// `legs` (see the module docs). Refinement starts from the best sampled route, or from
/// `seed` (every stop's heading) where that is shorter.
pub(crate) fn headings(
    start: Pose,
    waypoints: &[Waypoint],
    goal: Pose,
    rho: f64,
    legs: &mut dyn Legs,
    seed: Option<&[Pose]>,
) -> Result<Vec<Pose>, RouteError> {
    let positions = positions(start, waypoints, goal);
    // Candidate headings per stop.
    let step = TAU / HEADINGS as f64;
    let options: Vec<Vec<f64>> = std::iter::once(vec![start.heading])
        .chain(waypoints.iter().map(|w| match w.heading {
            Some(h) => vec![h],
            None => (0..HEADINGS).map(|k| k as f64 * step).collect(),
        }))
        .chain(std::iter::once(vec![goal.heading]))
        .collect();
    let dubins = |a: Pose, b: Pose| -> Result<DubinsPath, RouteError> {
        Ok(Dubins::new(a, b, rho)?.shortest())
    };
    // Bellman: best[k] the least length to stop j at heading options[j][k]; from[j][k] the
    // heading index at stop j − 1 it came from.
    // Free legs: the previous stop's headings are tried best first, and no further once its
    // best plus the straight distance (a lower bound of any leg) cannot beat the least found.
    // Dear legs: asked for only where their Dubins length (a lower bound) could still win,
    // best bound first. Exact either way.
    let mut best: Vec<f64> = vec![0.0];
    let mut from: Vec<Vec<usize>> = vec![vec![0]];
    let mut order: Vec<usize> = Vec::with_capacity(HEADINGS);
    let mut bounds: Vec<(f64, usize, DubinsPath)> = Vec::with_capacity(HEADINGS);
    for j in 1..positions.len() {
        order.clear();
        order.extend(0..best.len());
        order.sort_by(|&a, &b| best[a].total_cmp(&best[b]));
        let chord = (positions[j] - positions[j - 1]).length();
        let mut next = Vec::with_capacity(options[j].len());
        let mut came = Vec::with_capacity(options[j].len());
        for &h in &options[j] {
            let to = Pose::new(positions[j], h);
            let mut least = (f64::INFINITY, 0);
            if legs.free() {
                for &k in &order {
                    if best[k] + chord >= least.0 {
                        break;
                    }
                    let d = dubins(Pose::new(positions[j - 1], options[j - 1][k]), to)?;
                    let total = best[k] + d.length();
                    if total < least.0 {
                        least = (total, k);
                    }
                }
            } else {
                // A leg's cost is dear (planned round obstacles where its Dubins path is not
                // safe): every previous heading's bound first, then the costs best bound
                // first, until a bound cannot win.
                bounds.clear();
                for &k in &order {
                    // (Unreachable headings, +∞, come last.)
                    if !best[k].is_finite() {
                        break;
                    }
                    let d = dubins(Pose::new(positions[j - 1], options[j - 1][k]), to)?;
                    bounds.push((best[k] + d.length(), k, d));
                }
                bounds.sort_by(|a, b| a.0.total_cmp(&b.0));
                for (bound, k, d) in &bounds {
                    if *bound >= least.0 {
                        break;
                    }
                    let total = best[*k] + legs.length(j - 1, d);
                    if total < least.0 {
                        least = (total, *k);
                    }
                }
            }
            next.push(least.0);
            came.push(least.1);
        }
        best = next;
        from.push(came);
    }
    let mut headings = vec![0.0; positions.len()];
    let mut k = 0;
    for j in (0..positions.len()).rev() {
        headings[j] = options[j][k];
        k = from[j][k];
    }
    if let Some(seed) = seed.filter(|s| s.len() == positions.len()) {
        let mut total = 0.0;
        for w in seed.windows(2).enumerate() {
            total += legs.length(w.0, &dubins(w.1[0], w.1[1])?);
        }
        if total < best[0] {
            headings = seed.iter().map(|p| p.heading).collect();
        }
    }
    // Coordinate descent on the free headings.
    let free: Vec<usize> = (1..positions.len() - 1)
        .filter(|&j| waypoints[j - 1].heading.is_none())
        .collect();
    // Brent's method takes a plain function: the legs are borrowed for each call.
    let legs = std::cell::RefCell::new(legs);
    let joined = |headings: &[f64], j: usize, h: f64| -> f64 {
        let at = Pose::new(positions[j], h);
        let before = dubins(Pose::new(positions[j - 1], headings[j - 1]), at);
        let after = dubins(at, Pose::new(positions[j + 1], headings[j + 1]));
        match (before, after) {
            (Ok(a), Ok(b)) => {
                let mut legs = legs.borrow_mut();
                legs.length(j - 1, &a) + legs.length(j, &b)
            }
            _ => f64::INFINITY,
        }
    };
    let mut half = step;
    for _ in 0..MAX_SWEEPS {
        let mut moved: f64 = 0.0;
        for &j in &free {
            let h0 = headings[j];
            let f0 = joined(&headings, j, h0);
            let (h, fh) = brent(
                |h| joined(&headings, j, h),
                h0 - half,
                h0 + half,
                h0,
                f0,
                0.25 * HEADING_TOL,
            );
            if fh < f0 {
                headings[j] = h;
                moved = moved.max((h - h0).abs());
            }
        }
        if moved <= HEADING_TOL {
            break;
        }
        half = (2.0 * moved).clamp(16.0 * HEADING_TOL, step);
    }
    for &j in &free {
        headings[j] = wrap_2pi(headings[j]);
    }
    Ok(positions
        .iter()
        .zip(&headings)
        .map(|(&p, &h)| Pose::new(p, h))
        .collect())
}
