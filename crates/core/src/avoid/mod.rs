//! Obstacle avoidance with safety circles (Tsourdos, White & Shanmugavel 2011, *Cooperative
//! Path Planning of Unmanned Aerial Vehicles*, ch. 4), made exact and general.
//!
//! Every obstacle has a safety circle (radius + margin). A path is safe when no point of it is
//! strictly inside any safety circle; touching is allowed, to a tolerance of
//! [`TOLERANCE`] × the scene's scale. For each vehicle the planner
//!
//! 1. computes the direct (Dubins) path and where it enters safety circles ([`Hit`]s,
//!    [`Obstacles::hits`], analytic: [`collide`]);
//! 2. if it hits any, builds candidates that pass the first obstacle hit on its **left**
//!    (clockwise round it) and on its **right** (counter-clockwise): the book's five-segment
//!    paths and arc remedies ([`single`]) and the shortest paths over the tangent graph of all
//!    obstacles (`graph`); keeps the shortest safe one on each side ([`Candidate`]);
//! 3. chooses the shorter of the two ([`Chosen`]), or says why there is none ([`AvoidError`]).
//!
//! The entry point is [`Planner::plan`] (buffers reused between calls, for re-planning on
//! every pointer move) or [`plan_vehicle`].
//!
//! **In time** ([`Planner::plan_timed`], module [`dynamic`]): the UAV flies at constant speed
//! from t = 0 among moving obstacles and other UAVs ([`traffic`]); the same steps run with
//! every piece of every path checked against the movers over the time it is flown, and the
//! first conflict in time (static or moving) is the one passed on the left or right.

// `!(x > 0.0)` is deliberate throughout: unlike `x <= 0.0` it is also true for NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod collide;
pub mod dynamic;
pub mod enclosure;
mod error;
pub(crate) mod graph;
pub(crate) mod index;
pub(crate) mod shortest;
pub mod single;
pub mod traffic;

use glam::DVec2;
use serde::{Deserialize, Serialize};

use crate::dubins::Dubins;
use crate::geom::{Circle, Pose, Turn};
use crate::path::{Path, Segment};
pub use error::{AvoidError, TimedError};
pub use graph::KeyHasher;
use index::Grid;

/// The most obstacles the planner accepts (more are refused with
/// [`AvoidError::TooManyObstacles`]).
pub const MAX_OBSTACLES: usize = 100_000;

/// Relative tolerance of "touching": a point is inside a safety circle of radius R when it is
/// closer than R − TOLERANCE × scale to its centre, scale being the scene's largest coordinate,
/// radius or turn radius.
pub const TOLERANCE: f64 = 1e-9;

/// Which side of an obstacle a path passes it on, seen by the UAV flying the path.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    /// The UAV keeps to the left of the obstacle: it goes round it clockwise.
    Left,
    /// The UAV keeps to the right: counter-clockwise round it.
    Right,
}

impl Side {
    /// Both sides, left first.
    pub const BOTH: [Side; 2] = [Side::Left, Side::Right];

    /// `"left"` or `"right"`, as the plan JSON writes it.
    pub const fn name(self) -> &'static str {
        match self {
            Side::Left => "left",
            Side::Right => "right",
        }
    }

    /// The sense of rotation round the obstacle: left is clockwise.
    pub const fn rotation(self) -> Rotation {
        match self {
            Side::Left => Rotation::Cw,
            Side::Right => Rotation::Ccw,
        }
    }

    /// The turn direction of an arc flown round the obstacle on this side.
    pub const fn turn(self) -> Turn {
        match self {
            Side::Left => Turn::Right,
            Side::Right => Turn::Left,
        }
    }
}

/// A sense of rotation round an obstacle's centre.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Rotation {
    /// Clockwise (negative).
    Cw,
    /// Counter-clockwise (positive).
    Ccw,
}

/// Which path a vehicle flies.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Chosen {
    /// The direct Dubins path (it is safe).
    Direct,
    /// The left candidate.
    Left,
    /// The right candidate.
    Right,
}

impl Chosen {
    /// `"direct"`, `"left"` or `"right"`, as the plan JSON writes it.
    pub const fn name(self) -> &'static str {
        match self {
            Chosen::Direct => "direct",
            Chosen::Left => "left",
            Chosen::Right => "right",
        }
    }
}

impl Chosen {
    /// The side of the first conflict a detour passes; `None` for the direct path.
    pub const fn side(self) -> Option<Side> {
        match self {
            Chosen::Direct => None,
            Chosen::Left => Some(Side::Left),
            Chosen::Right => Some(Side::Right),
        }
    }
}

impl From<Side> for Chosen {
    fn from(side: Side) -> Self {
        match side {
            Side::Left => Chosen::Left,
            Side::Right => Chosen::Right,
        }
    }
}

/// Where a path is strictly inside a safety circle: from arc length `s_enter` to `s_exit`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    /// Index of the obstacle.
    pub obstacle: usize,
    /// Arc length where the path enters the safety circle.
    pub s_enter: f64,
    /// Arc length where it leaves.
    pub s_exit: f64,
}

/// A safe path passing the first conflicting obstacle on one side.
#[derive(Clone, Debug, PartialEq)]
pub struct Candidate {
    /// The side of the first conflicting obstacle it passes on.
    pub side: Side,
    /// `side.rotation()`: the sense of rotation round that obstacle.
    pub rotation: Rotation,
    /// Obstacles whose avoidance circles the path flies arcs of (or, for a grown turn or a
    /// waypoint, that it was built round), in flight order.
    pub around: Vec<usize>,
    /// The path.
    pub path: Path,
    /// Least distance from the path to any safety circle (≥ −tolerance; about 0 where it
    /// touches one).
    pub min_clearance: f64,
}

/// The avoidance result of one vehicle.
#[derive(Clone, Debug, PartialEq)]
pub struct VehicleAvoidance {
    /// The shortest path ignoring obstacles.
    pub direct: Path,
    /// Where `direct` is inside safety circles, ordered by `s_enter`.
    pub hits: Vec<Hit>,
    /// The obstacles `direct` hits, in the order it first enters them.
    pub conflicts: Vec<usize>,
    /// The best safe path on the left and on the right of `conflicts[0]` (left first; a side
    /// with no safe path is missing; empty when `direct` is safe).
    pub candidates: Vec<Candidate>,
    /// The path flown, or why there is none.
    pub chosen: Result<Chosen, AvoidError>,
    /// For a plan in time ([`Planner::plan_timed`]): the moving conflicts and what the
    /// candidates were built round; `None` for a static plan.
    pub timed: Option<dynamic::TimedAvoidance>,
}

impl VehicleAvoidance {
    /// The path flown: `direct` or the chosen candidate; `None` when there is no safe path.
    pub fn chosen_path(&self) -> Option<&Path> {
        match self.chosen {
            Ok(Chosen::Direct) => Some(&self.direct),
            Ok(Chosen::Left) => self.candidate(Side::Left).map(|c| &c.path),
            Ok(Chosen::Right) => self.candidate(Side::Right).map(|c| &c.path),
            Err(_) => None,
        }
    }

    /// The candidate on `side`, if there is one.
    pub fn candidate(&self, side: Side) -> Option<&Candidate> {
        self.candidates.iter().find(|c| c.side == side)
    }
}

/// The obstacles' safety circles and a spatial index over them.
#[derive(Clone, Debug, Default)]
pub struct Obstacles {
    circles: Vec<Circle>,
    grid: Grid,
    scale: f64,
}

impl Obstacles {
    /// Checks and indexes `circles` (safety circles: centre, radius + margin).
    pub fn new(circles: &[Circle]) -> Result<Self, AvoidError> {
        let mut o = Obstacles::default();
        o.set(circles)?;
        Ok(o)
    }

    /// Replaces the circles, reusing the buffers. On error the set is left empty.
    pub fn set(&mut self, circles: &[Circle]) -> Result<(), AvoidError> {
        self.circles.clear();
        self.grid.build(&[]);
        self.scale = 0.0;
        if circles.len() > MAX_OBSTACLES {
            return Err(AvoidError::TooManyObstacles {
                count: circles.len(),
                max: MAX_OBSTACLES,
            });
        }
        let mut scale: f64 = 0.0;
        for (index, c) in circles.iter().enumerate() {
            for (field, value) in [("x", c.center.x), ("y", c.center.y)] {
                if !value.is_finite() {
                    return Err(AvoidError::BadObstacle {
                        index,
                        field,
                        value,
                    });
                }
            }
            if !(c.radius.is_finite() && c.radius > 0.0) {
                return Err(AvoidError::BadObstacle {
                    index,
                    field: "safety radius",
                    value: c.radius,
                });
            }
            scale = scale.max(c.center.abs().max_element() + c.radius);
        }
        self.circles.extend_from_slice(circles);
        self.grid.build(circles);
        self.scale = scale;
        Ok(())
    }

    /// The safety circles.
    pub fn circles(&self) -> &[Circle] {
        &self.circles
    }

    /// How many.
    pub fn len(&self) -> usize {
        self.circles.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.circles.is_empty()
    }

    /// The spatial index.
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// The touching tolerance for a vehicle flying from `start` to `goal` with turn radius
    /// `rho`: [`TOLERANCE`] × the largest of the coordinates, radii and ρ.
    pub fn tolerance(&self, start: &Pose, goal: &Pose, rho: f64) -> f64 {
        TOLERANCE
            * self
                .scale
                .max(rho)
                .max(start.position.abs().max_element())
                .max(goal.position.abs().max_element())
                .max(1e-300)
    }

    /// Calls `f` with every obstacle that may meet `seg` (from the index; some twice).
    fn near_segment(&self, seg: &Segment, mut f: impl FnMut(usize) -> bool) -> bool {
        match seg {
            Segment::Line(l) => self.grid.any_on_segment(l.start, l.end, |i| f(i as usize)),
            Segment::Arc(a) => {
                self.grid
                    .any_in_box(a.center - a.radius, a.center + a.radius, |i| f(i as usize))
            }
        }
    }

    /// The hits of `path`, written to `out` (cleared first): for every safety circle that the
    /// path comes strictly inside of by more than `tol`, the exact stretches (arc length, at
    /// the circle's true radius) where it is inside, one [`Hit`] per contiguous stretch per
    /// obstacle (merged across segment joins), ordered by `s_enter`.
    pub fn hits_into(&self, path: &Path, tol: f64, out: &mut Vec<Hit>) {
        out.clear();
        let mut s0 = 0.0;
        for seg in path.segments() {
            self.near_segment(seg, |i| {
                let c = &self.circles[i];
                // Whether it is a hit is decided with the tolerance; where it is, exactly.
                if collide::segment_spans(seg, c, tol).1 == 0 {
                    return false;
                }
                let (spans, n) = collide::segment_spans(seg, c, 0.0);
                for &(a, b) in &spans[..n] {
                    out.push(Hit {
                        obstacle: i,
                        s_enter: s0 + a,
                        s_exit: s0 + b,
                    });
                }
                false
            });
            s0 += seg.length();
        }
        // Merge: same obstacle, overlapping or touching stretches (duplicates from the index
        // overlap exactly).
        sort_hits(out, true);
        let mut w = 0;
        for r in 0..out.len() {
            if w > 0
                && out[w - 1].obstacle == out[r].obstacle
                && out[r].s_enter <= out[w - 1].s_exit + tol
            {
                out[w - 1].s_exit = out[w - 1].s_exit.max(out[r].s_exit);
            } else {
                out[w] = out[r];
                w += 1;
            }
        }
        out.truncate(w);
        // (Ties were in obstacle order: stable by entry alone, the same order.)
        sort_hits(out, false);
    }

    /// The hits of `path` (see [`Obstacles::hits_into`]).
    pub fn hits(&self, path: &Path, tol: f64) -> Vec<Hit> {
        let mut out = Vec::new();
        self.hits_into(path, tol, &mut out);
        out
    }

    /// Whether `path` enters no safety circle shrunk by `tol`.
    pub fn is_safe(&self, path: &Path, tol: f64) -> bool {
        self.segments_safe(path.segments(), tol)
    }

    /// Whether `segments` enter no safety circle shrunk by `tol` ([`Obstacles::is_safe`] of
    /// a path's pieces).
    pub fn segments_safe(&self, segments: &[Segment], tol: f64) -> bool {
        segments.iter().all(|seg| {
            !self.near_segment(seg, |i| collide::segment_hits(seg, &self.circles[i], tol))
        })
    }

    /// The least distance from `path` to any safety circle (negative inside one; +∞ with no
    /// obstacles). Exact: for each segment, the obstacles in its bounding box grown by m are
    /// measured, m doubling until the nearest one found is closer than m (any circle that comes
    /// within m of the segment has its box in that grown box).
    pub fn min_clearance(&self, path: &Path) -> f64 {
        let mut best = f64::INFINITY;
        if self.circles.is_empty() {
            return best;
        }
        for seg in path.segments() {
            let (lo, hi) = match seg {
                Segment::Line(l) => (l.start.min(l.end), l.start.max(l.end)),
                Segment::Arc(a) => (a.center - a.radius, a.center + a.radius),
            };
            let mut m = self.grid.cell_size().max(1e-300);
            loop {
                let mut near = f64::INFINITY;
                self.grid.any_in_box(lo - m, hi + m, |i| {
                    let c = &self.circles[i as usize];
                    near = near.min(collide::distance_to_segment(seg, c.center) - c.radius);
                    false
                });
                // A grid without cells lists every circle in every query: all measured.
                if near <= m || !m.is_finite() || self.grid.cell_size() == 0.0 {
                    best = best.min(near);
                    break;
                }
                if m > 4.0 * self.scale.max(1.0) {
                    // The box covers every obstacle: measure them all.
                    for c in &self.circles {
                        best = best.min(collide::distance_to_segment(seg, c.center) - c.radius);
                    }
                    break;
                }
                m *= 2.0;
            }
        }
        best
    }

    /// The first obstacle (lowest index) whose safety circle shrunk by `tol` strictly
    /// contains `p`, with the distance from its centre.
    pub fn containing(&self, p: DVec2, tol: f64) -> Option<(usize, f64)> {
        let mut found: Option<(usize, f64)> = None;
        self.grid.any_in_box(p, p, |i| {
            let c = &self.circles[i as usize];
            let d = (p - c.center).length();
            if d < c.radius - tol && found.is_none_or(|(j, _)| (i as usize) < j) {
                found = Some((i as usize, d));
            }
            false
        });
        found
    }
}

/// Sorts hits by obstacle then entry (`by_obstacle`), or by entry then obstacle: one
/// comparator for both, so that the wasm carries one sort of hits.
fn sort_hits(hits: &mut [Hit], by_obstacle: bool) {
    hits.sort_by(|a, b| {
        let (o, s) = (a.obstacle.cmp(&b.obstacle), a.s_enter.total_cmp(&b.s_enter));
        if by_obstacle {
            o.then(s)
        } else {
            s.then(o)
        }
    });
}

/// The arc-length spans of `path` strictly inside `c` (in flight order).
pub(crate) fn path_spans(path: &Path, c: &Circle) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut s0 = 0.0;
    for seg in path.segments() {
        let (sp, n) = collide::segment_spans(seg, c, 0.0);
        out.extend(sp[..n].iter().map(|&(a, b)| (s0 + a, s0 + b)));
        s0 += seg.length();
    }
    out
}

/// The winding angle about `c` of the part of `path` between arc lengths `s0` and `s1`.
pub fn winding_between(path: &Path, s0: f64, s1: f64, c: DVec2) -> f64 {
    let mut total = 0.0;
    let mut at = 0.0;
    for seg in path.segments() {
        let len = seg.length();
        let (a, b) = ((s0 - at).max(0.0), (s1 - at).min(len));
        if a < b {
            total += collide::segment_winding(&seg.part(a, b), c);
        }
        at += len;
    }
    total
}

/// The winding angle about `c` of the whole path.
pub fn winding(path: &Path, c: DVec2) -> f64 {
    path.segments()
        .iter()
        .map(|s| collide::segment_winding(s, c))
        .sum()
}

/// Which side of the obstacle centred at `pivot` a path with winding `delta` passes, given the
/// direct path's winding `t_ref` outside that obstacle (see `graph`): left iff Δ − T < 0.
pub fn side_of(delta: f64, t_ref: f64) -> Side {
    if delta - t_ref < 0.0 {
        Side::Left
    } else {
        Side::Right
    }
}

/// Plans one vehicle with fresh buffers (see [`Planner::plan`]).
pub fn plan_vehicle(
    obstacles: &Obstacles,
    start: Pose,
    goal: Pose,
    rho: f64,
) -> Result<VehicleAvoidance, AvoidError> {
    Planner::new().plan(obstacles, start, goal, rho)
}

/// The hits of any path against the obstacles, at the default tolerance for the path's scale.
pub fn path_hits(path: &Path, obstacles: &Obstacles) -> Vec<Hit> {
    let end = path.end_pose();
    let rho = path
        .segments()
        .iter()
        .map(|s| match s {
            Segment::Arc(a) => a.radius,
            Segment::Line(_) => 0.0,
        })
        .fold(0.0, f64::max);
    let tol = obstacles.tolerance(&path.start(), &end, rho);
    obstacles.hits(path, tol)
}

/// Keeps in `best` (left, right) the shortest safe path of `raws` on each side of the pivot.
fn keep_best(
    best: &mut [Option<Candidate>; 2],
    raws: Vec<Raw>,
    obstacles: &Obstacles,
    tol: f64,
    pivot: DVec2,
    t_ref: f64,
) {
    for raw in raws {
        // No shorter than the best on both sides: not kept, whichever side it is on.
        let len = raw.path.length();
        if let [Some(l), Some(r)] = &*best {
            if len >= l.path.length() && len >= r.path.length() {
                continue;
            }
        }
        if obstacles.is_safe(&raw.path, tol) {
            keep(best, raw, pivot, t_ref);
        }
    }
}

/// The side of the shortest of `candidates` (the first of equals: left before right), which a
/// plan chooses, static or in time.
pub(crate) fn shortest_side(candidates: &[Candidate]) -> Option<Chosen> {
    candidates
        .iter()
        .min_by(|a, b| a.path.length().total_cmp(&b.path.length()))
        .map(|c| c.side.into())
}

/// Keeps `raw` as the best candidate of its side if it is the shortest so far.
pub(crate) fn keep(best: &mut [Option<Candidate>; 2], raw: Raw, pivot: DVec2, t_ref: f64) {
    let side = side_of(winding(&raw.path, pivot), t_ref);
    let k = usize::from(side == Side::Right);
    let len = raw.path.length();
    if best[k].as_ref().is_none_or(|b| len < b.path.length()) {
        best[k] = Some(Candidate {
            side,
            rotation: side.rotation(),
            around: raw.around,
            min_clearance: 0.0,
            path: raw.path,
        });
    }
}

/// The proof that no path joins `start` to `goal` because the UAV cannot turn away from the
/// start or into the goal ([`enclosure::boxed_in`]; the goal's test flies its pose backwards).
/// Cheap (the circles within 2ρ of each end), so tried before any search.
fn boxed_proof(
    obstacles: &Obstacles,
    start: Pose,
    goal: Pose,
    rho: f64,
    tol: f64,
) -> Option<AvoidError> {
    let back = Pose::new(goal.position, goal.heading + std::f64::consts::PI);
    let ends = [
        ("start", start, goal.position),
        ("goal", back, start.position),
    ];
    ends.into_iter().find_map(|(end, pose, other)| {
        enclosure::boxed_in(obstacles, pose, other, rho, tol).map(|ring| AvoidError::Enclosed {
            end,
            ring,
            turns: true,
        })
    })
}

/// Why no candidate was found round obstacle `first`: the search's work limit, or none.
fn not_found(limited: bool, first: usize) -> AvoidError {
    if limited {
        AvoidError::SearchLimit {
            obstacle: first,
            limit: graph::WORK_LIMIT,
        }
    } else {
        AvoidError::NoSafePath { obstacle: first }
    }
}

/// The shortest routes with touching and free turns ([`shortest`]): the best sampled route on
/// each side of the pivot, and the routes of the `best` candidates so far, each refined
/// continuously. `fill`: sample more obstacles, up to the most, from those a shorter path could
/// touch (the static plan; a plan in time, round many ghosts, keeps to the conflicts and the
/// ends, for the worker's frame budget).
fn shortest_raws(
    ctx: &shortest::Ctx,
    conflicts: &[usize],
    pivot: DVec2,
    t_ref: f64,
    best: &[Option<Candidate>; 2],
    fill: bool,
) -> Vec<Raw> {
    let mut first: Vec<usize> = conflicts.iter().copied().take(4).collect();
    for c in best.iter().flatten() {
        first.extend_from_slice(&c.around);
    }
    // Routes longer than the best so far by more than the margin are not refined: no need
    // to search past them. Where one side has no path yet, search on to half as long again as
    // the other's (a longer one would not be flown); where neither has, to the limit.
    let bound = match best {
        [Some(l), Some(r)] => {
            l.path.length().max(r.path.length()) * (1.0 + shortest::REFINE_MARGIN)
        }
        [Some(c), None] | [None, Some(c)] => c.path.length() * 1.5,
        [None, None] => f64::INFINITY,
    };
    let relevant = ctx.relevant(&first, bound, fill);
    let found = ctx.search(&relevant, pivot, t_ref, bound);
    // Refined: the sampled routes that may beat the best so far on their side, and the routes
    // of the best so far that touch a circle tighter than ρ (flown on the concentric circle,
    // not touching it). A route of tangents and arcs on followable circles alone is already
    // exact.
    let mut routes: Vec<(Vec<shortest::Contact>, f64)> = Vec::with_capacity(4);
    for (k, found) in [found.left, found.right].into_iter().enumerate() {
        let bound = best[k].as_ref().map_or(f64::INFINITY, |c| c.path.length());
        if let Some((route, len)) = found {
            if len <= bound * (1.0 + shortest::REFINE_MARGIN) {
                routes.push((route, len));
            }
        }
    }
    for c in best.iter().flatten() {
        let route = ctx.route_of(&c.path, &c.around);
        // Unless a sampled route touches the same circles in the same senses (it starts
        // nearer the same optimum).
        let same = |r: &Vec<shortest::Contact>| {
            r.len() == route.len()
                && r.iter()
                    .zip(&route)
                    .all(|(a, b)| a.obstacle == b.obstacle && a.turn == b.turn)
        };
        if route.iter().any(|c| !ctx.followable(c.obstacle)) && !routes.iter().any(|r| same(&r.0)) {
            routes.push((route, f64::INFINITY));
        }
    }
    let mut raws = Vec::with_capacity(routes.len());
    for (route, len) in routes {
        let mut around: Vec<usize> = Vec::new();
        for c in &route {
            if around.last() != Some(&c.obstacle) {
                around.push(c.obstacle);
            }
        }
        // Tangents between followed circles, where they are no longer than the sampled route,
        // are what refining it would reach; else refine.
        if let Some(path) = ctx.tangent_path(&route).filter(|p| p.length() <= len) {
            raws.push(Raw { path, around });
            continue;
        }
        let (route, len) = ctx.refine(&route);
        if !len.is_finite() {
            continue;
        }
        if let Some(path) = ctx.path(&route) {
            raws.push(Raw { path, around });
        }
    }
    raws
}

/// The planner, holding buffers that are reused from one call to the next.
#[derive(Default)]
pub struct Planner {
    graph: graph::Scratch,
    hits: Vec<Hit>,
    /// Static obstacles plus ghosts, for a timed plan.
    ghosted: Obstacles,
    /// The legs of a timed plan's searches with touching and free turns.
    leg_memo: std::cell::RefCell<shortest::LegMemo>,
}

/// A candidate before it is kept: path and the obstacles it goes round.
pub(crate) struct Raw {
    pub(crate) path: Path,
    pub(crate) around: Vec<usize>,
}

impl Planner {
    /// A planner with empty buffers.
    pub fn new() -> Self {
        Self::default()
    }

    /// Plans a vehicle from `start` to `goal` with turn radius `rho` round `obstacles`: the
    /// shortest path found on each side of the first conflict, over the book's constructions,
    /// the tangent graph, and touching and free turns (`shortest`, the module of that search).
    ///
    /// `Err` only when the direct path itself cannot be computed (non-finite input, ρ ≤ 0,
    /// overflow); every other failure (start or goal inside a safety circle, no safe path) is
    /// in [`VehicleAvoidance::chosen`], with the direct path and its hits still given.
    pub fn plan(
        &mut self,
        obstacles: &Obstacles,
        start: Pose,
        goal: Pose,
        rho: f64,
    ) -> Result<VehicleAvoidance, AvoidError> {
        self.plan_in::<true>(obstacles, start, goal, rho)
    }

    /// [`Planner::plan`]'s first answer: the book's constructions and the tangent graph only,
    /// without touching and free turns (the web app's replan on every pointer move; compiled
    /// without `shortest`, so that the app's wasm does not carry it).
    pub fn plan_first(
        &mut self,
        obstacles: &Obstacles,
        start: Pose,
        goal: Pose,
        rho: f64,
    ) -> Result<VehicleAvoidance, AvoidError> {
        self.plan_in::<false>(obstacles, start, goal, rho)
    }

    /// [`Planner::plan`] (`SHORTEST`) or [`Planner::plan_first`].
    fn plan_in<const SHORTEST: bool>(
        &mut self,
        obstacles: &Obstacles,
        start: Pose,
        goal: Pose,
        rho: f64,
    ) -> Result<VehicleAvoidance, AvoidError> {
        let (mut out, tol) = self.begin(obstacles, start, goal, rho)?;
        if out.chosen.is_err() {
            return Ok(out);
        }
        let circles = obstacles.circles();
        let Some(&first) = out.conflicts.first() else {
            return Ok(out);
        };
        // An end the UAV cannot turn away from (or into): proven at once, no search needed.
        if SHORTEST {
            if let Some(e) = boxed_proof(obstacles, start, goal, rho, tol) {
                out.chosen = Err(e);
                return Ok(out);
            }
        }
        // The direct path's winding about the first obstacle, outside it: T.
        let pivot = circles[first].center;
        let spans = out.hits.iter().filter(|h| h.obstacle == first);
        let enter = spans
            .clone()
            .map(|h| h.s_enter)
            .fold(f64::INFINITY, f64::min);
        let exit = spans.map(|h| h.s_exit).fold(f64::NEG_INFINITY, f64::max);
        let t_ref = winding_between(&out.direct, 0.0, enter, pivot)
            + winding_between(&out.direct, exit, f64::INFINITY, pivot);

        let mut raws = Vec::new();
        self.single_obstacle(&out, obstacles, start, goal, rho, tol, &mut raws);
        let mut limited = false;
        for full in [false, true] {
            // The search with tangents to nearby obstacles only found nothing: repeat it over
            // the whole graph where that is affordable, else report the limit.
            if full && (obstacles.len() <= graph::FULL_GRAPH_MAX || !raws.is_empty()) {
                break;
            }
            if full && obstacles.len() > graph::FALLBACK_MAX {
                limited = true;
                break;
            }
            let found = self.graph.search_static(&graph::Query {
                obstacles,
                start,
                goal,
                rho,
                tol,
                pivot,
                t_ref,
                full,
                ghosts_from: obstacles.len(),
                timed: None,
            });
            limited |= found.limited;
            for (circles, around) in [found.left, found.right].into_iter().flatten() {
                if let Some(path) = single::chain(start, goal, &circles) {
                    raws.push(Raw { path, around });
                }
            }
        }
        // Keep the shortest safe path on each side; then the shortest routes with touching and
        // free turns, seeded by those.
        let mut best: [Option<Candidate>; 2] = [None, None];
        keep_best(&mut best, raws, obstacles, tol, pivot, t_ref);
        if SHORTEST {
            let ctx = shortest::Ctx {
                obstacles,
                start,
                goal,
                rho,
                tol,
                memo: None,
            };
            let more = shortest_raws(&ctx, &out.conflicts, pivot, t_ref, &best, true);
            keep_best(&mut best, more, obstacles, tol, pivot, t_ref);
        }
        out.candidates = best.into_iter().flatten().collect();
        for c in &mut out.candidates {
            c.min_clearance = obstacles.min_clearance(&c.path);
        }
        out.chosen = match shortest_side(&out.candidates) {
            Some(side) => Ok(side),
            // Where a ring of overlapping circles separates the start from the goal, say so:
            // that is proven, not only not found (the first answer leaves it out, for size).
            None if SHORTEST => {
                match enclosure::separating_ring(obstacles, start.position, goal.position, tol) {
                    Some((ring, at_start)) => Err(AvoidError::Enclosed {
                        end: if at_start { "start" } else { "goal" },
                        ring,
                        turns: false,
                    }),
                    None => Err(not_found(limited, first)),
                }
            }
            None => Err(not_found(limited, first)),
        };
        Ok(out)
    }

    /// The direct path, its hits and conflicts, and the start and goal checks (an error in
    /// `chosen` if either is inside a safety circle, else `Ok(Direct)`); and the tolerance.
    fn begin(
        &mut self,
        obstacles: &Obstacles,
        start: Pose,
        goal: Pose,
        rho: f64,
    ) -> Result<(VehicleAvoidance, f64), AvoidError> {
        let dubins = Dubins::new(start, goal, rho)?;
        let direct = dubins.shortest().to_path();
        let tol = obstacles.tolerance(&start, &goal, rho);
        obstacles.hits_into(&direct, tol, &mut self.hits);
        let hits = self.hits.clone();
        let mut conflicts: Vec<usize> = Vec::new();
        for h in &hits {
            if !conflicts.contains(&h.obstacle) {
                conflicts.push(h.obstacle);
            }
        }
        let mut out = VehicleAvoidance {
            direct,
            hits,
            conflicts,
            candidates: Vec::new(),
            chosen: Ok(Chosen::Direct),
            timed: None,
        };
        let circles = obstacles.circles();
        if let Some((obstacle, distance)) = obstacles.containing(start.position, tol) {
            out.chosen = Err(AvoidError::StartInside {
                obstacle,
                distance,
                safety_radius: circles[obstacle].radius,
            });
            return Ok((out, tol));
        }
        if let Some((obstacle, distance)) = obstacles.containing(goal.position, tol) {
            out.chosen = Err(AvoidError::GoalInside {
                obstacle,
                distance,
                safety_radius: circles[obstacle].radius,
            });
            return Ok((out, tol));
        }
        Ok((out, tol))
    }

    /// The book's single-obstacle constructions for each conflicting obstacle: five-segment
    /// paths round it on both sides, and where it hits the start or final arc, the grown turn
    /// and the waypoint remedies.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn single_obstacle(
        &self,
        out: &VehicleAvoidance,
        obstacles: &Obstacles,
        start: Pose,
        goal: Pose,
        rho: f64,
        tol: f64,
        raws: &mut Vec<Raw>,
    ) {
        let segs = out.direct.segments();
        let first_len = segs.first().map_or(0.0, Segment::length);
        let last_from = out.direct.length() - segs.last().map_or(0.0, Segment::length);
        for &o in out.conflicts.iter().take(8) {
            let safety = obstacles.circles()[o];
            for side in Side::BOTH {
                let avoid = single::avoidance_circle(&safety, rho, side.turn());
                for path in single::five_segment(start, goal, rho, &avoid) {
                    raws.push(Raw {
                        path,
                        around: vec![o],
                    });
                }
                let hit = out.hits.iter().find(|h| h.obstacle == o);
                if let Some(h) = hit {
                    let heading = out.direct.pose_at(0.5 * (h.s_enter + h.s_exit)).heading;
                    let r = avoid.radius * (1.0 + 1e-9) + 2.0 * tol;
                    if let Some(path) =
                        single::waypoint(start, goal, rho, safety.center, r, heading, side.turn())
                    {
                        raws.push(Raw {
                            path,
                            around: vec![o],
                        });
                    }
                }
            }
            let on_first = out
                .hits
                .iter()
                .any(|h| h.obstacle == o && h.s_enter < first_len);
            let on_last = out
                .hits
                .iter()
                .any(|h| h.obstacle == o && h.s_exit > last_from);
            for turn in [Turn::Left, Turn::Right] {
                if on_first {
                    if let Some(r) = single::grown_radius(&start, turn, &safety, rho, tol) {
                        for path in single::grown_start(start, goal, rho, turn, r) {
                            raws.push(Raw {
                                path,
                                around: vec![o],
                            });
                        }
                    }
                }
                if on_last {
                    // The final turn flown backwards from the goal: the same circle.
                    if let Some(r) = single::grown_radius(&goal, turn, &safety, rho, tol) {
                        for path in single::grown_goal(start, goal, rho, turn, r) {
                            raws.push(Raw {
                                path,
                                around: vec![o],
                            });
                        }
                    }
                }
            }
        }
    }
}
