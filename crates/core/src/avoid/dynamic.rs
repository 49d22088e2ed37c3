//! Avoidance in time: [`Planner::plan_timed`] plans a UAV flying at constant speed V from
//! t = 0 round static obstacles and [`Traffic`] (moving obstacles, other UAVs' flights).
//!
//! 1. The direct path is checked against the static safety circles (as in the static case)
//!    and against every mover over time ([`Traffic::path_hits`]); the **first conflict in
//!    time** (a static hit at s_enter is met at s_enter / V) is the one whose left and right
//!    are told apart. For a mover, its *ghost* — its safety circle where it is at the direct
//!    path's closest approach — is the pivot circle.
//! 2. Candidates are the static constructions ([`super::single`]: five-segment paths, grown
//!    turns, waypoints) round the static conflicts and round every ghost, and the best paths
//!    of the tangent graph (`avoid::graph`) over static obstacles plus ghosts, whose every
//!    arc and tangent is checked against the movers over the time it is flown. A candidate is
//!    kept only if it is statically safe and its whole timed flight meets no mover.
//! 3. Where a side has none, the movers that blocked paths are added as ghosts where they were
//!    met and the search is repeated (at most [`ROUNDS`] rounds, [`MAX_GHOSTS`] ghosts).
//! 4. Then, as the static planner does, touching and free turns (`avoid::shortest`) round the
//!    static circles and the ghosts as frozen circles; a route a mover blocks is searched again
//!    round that mover's ghost widened to hold it where it blocked (the least circle holding
//!    both), so that a turn may touch where the mover is while the UAV passes.
//! 5. Where neither side has a path, a delayed arrival is tried: one to [`MAX_LOITERS`] full
//!    loiter circles on a start turn circle, then the direct path (each loop delays arrival
//!    by 2πρ / V).
//!
//! Static obstacles behave exactly as in [`Planner::plan`]: with no movers the result is the
//! static plan's. Ghost circles and first-arrival labels make the search a heuristic in time:
//! every path it returns is proven safe, but a safe path may exist that it does not find.

use super::traffic::{TimedHit, Traffic};
use super::{
    graph, keep, shortest, single, winding, winding_between, AvoidError, Candidate, Chosen,
    Obstacles, Planner, Raw, Side, VehicleAvoidance,
};
use crate::avoid::TimedError;
use crate::geom::GeomError;
use crate::geom::{Circle, Pose, Turn};
use crate::path::{Arc, Path, Segment};

/// Rounds of "add the movers that blocked paths as ghosts and search again".
pub const ROUNDS: usize = 4;
/// The most ghost circles of one plan.
pub const MAX_GHOSTS: usize = 12;
/// Searches with touching and free turns ([`Planner::plan_timed`] step 4): the frozen circles,
/// then once more round the ghosts widened where movers blocked the routes found. A third and
/// fourth widening shorten busy scenes by about 10⁻⁴ more at 1.3–2.7× the time (measured on
/// the presets and `busy_traffic`).
pub const SHORTEST_ROUNDS: usize = 2;
/// The most loiter circles tried before the direct path when no detour is found.
pub const MAX_LOITERS: usize = 3;

/// A moving obstacle's safety circle frozen where it was met: a circle for the planner to fly
/// round (it does not block statically).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ghost {
    /// Index of the mover in the traffic.
    pub mover: usize,
    /// Its safety circle at `time`.
    pub circle: Circle,
    /// When (s).
    pub time: f64,
}

/// The conflict whose left and right the candidates pass.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Conflict {
    /// A static obstacle (index in the obstacles).
    Obstacle(usize),
    /// A mover (index in the traffic).
    Mover(usize),
}

/// What a plan in time adds to [`VehicleAvoidance`].
#[derive(Clone, Debug, PartialEq)]
pub struct TimedAvoidance {
    /// The UAV's speed (m/s).
    pub speed: f64,
    /// The movers the direct path comes inside of, with the first time, ordered by time.
    pub hits: Vec<TimedHit>,
    /// The first conflict in time of the direct path (static or moving), if any.
    pub first: Option<Conflict>,
    /// When the direct path first meets `first` (s).
    pub first_time: Option<f64>,
    /// The ghost circles built. In [`Candidate::around`], index `obstacles.len() + k` is
    /// `ghosts[k]` (lower indices are static obstacles).
    pub ghosts: Vec<Ghost>,
    /// Full loiter circles flown at the start by the chosen path (0 unless a delayed arrival
    /// was needed).
    pub loiters: usize,
}

impl TimedAvoidance {
    /// The mover behind index `i` of [`Candidate::around`], if it is a ghost.
    pub fn ghost_mover(&self, i: usize, static_count: usize) -> Option<usize> {
        i.checked_sub(static_count)
            .and_then(|k| self.ghosts.get(k))
            .map(|g| g.mover)
    }
}

/// `loops` full circles on the start's `turn` circle, then `direct` (which starts there too).
fn loiter(start: Pose, rho: f64, turn: Turn, loops: usize, direct: &Path) -> Path {
    let mut segments = loiter_circles(start, rho, turn, loops);
    segments.extend_from_slice(direct.segments());
    Path::new(start, segments)
}

/// `turns` whole circles of radius `radius` turning `turn` from `start`, back at `start`: two
/// half circles each (an arc is written with a sweep below 360°). A delayed arrival here, a
/// stretch to arrive together in [`crate::arrival`].
pub(crate) fn loiter_circles(start: Pose, radius: f64, turn: Turn, turns: usize) -> Vec<Segment> {
    let half = Arc::from_pose(&start, radius, turn, std::f64::consts::PI);
    let other = Arc {
        start_angle: half.start_angle + turn.sign() * std::f64::consts::PI,
        ..half
    };
    (0..turns)
        .flat_map(|_| [Segment::Arc(half), Segment::Arc(other)])
        .collect()
}

impl Planner {
    /// Plans a vehicle flying at `speed` (m/s, > 0) from `start` at t = 0 to `goal` with turn
    /// radius `rho`, round the static `obstacles` and the moving `traffic` (see the module
    /// docs). With empty traffic it is [`Planner::plan`] plus the timing.
    ///
    /// `Err` only when the direct path cannot be computed or `speed` is not a positive finite
    /// number; every other failure is in [`VehicleAvoidance::chosen`]. Candidates'
    /// `min_clearance` counts the movers too (distance at closest approach − radius).
    pub fn plan_timed(
        &mut self,
        obstacles: &Obstacles,
        traffic: &Traffic,
        start: Pose,
        goal: Pose,
        rho: f64,
        speed: f64,
    ) -> Result<VehicleAvoidance, AvoidError> {
        check_speed(speed)?;
        let (mut out, tol) = if traffic.is_empty() {
            let out = self.plan(obstacles, start, goal, rho)?;
            (out, 0.0)
        } else {
            self.begin(obstacles, start, goal, rho)?
        };
        let mut timed = TimedAvoidance {
            speed,
            hits: Vec::new(),
            first: out.conflicts.first().copied().map(Conflict::Obstacle),
            first_time: out.hits.first().map(|h| h.s_enter / speed),
            ghosts: Vec::new(),
            loiters: 0,
        };
        if !traffic.is_empty() {
            let f = Flight {
                obstacles,
                traffic,
                start,
                goal,
                rho,
                speed,
                tol,
            };
            timed.hits = traffic.path_hits(&out.direct, speed, tol);
            if let Some(first) = first_conflict(&mut out, &timed, &f) {
                self.search_in_time(&mut out, &mut timed, first, &f);
            }
        }
        out.timed = Some(timed);
        Ok(out)
    }

    /// Steps 2 to 5 of the module docs for the direct path `out` that meets `first` first:
    /// the candidates found round it, `out.chosen` the shorter side, or why there is none.
    fn search_in_time(
        &mut self,
        out: &mut VehicleAvoidance,
        timed: &mut TimedAvoidance,
        first: Conflict,
        f: &Flight,
    ) {
        timed.first = Some(first);
        let pivot_circle = pivot_circle(first, out, timed, f);
        let pivot = pivot_circle.center;
        let t_ref = reference_winding(first, out, &pivot_circle);
        let mut best: [Option<Candidate>; 2] = [None, None];
        let limited = self.ghost_rounds(out, timed, f, (pivot, t_ref), &mut best);
        // Touching and free turns ([`super::shortest`]) round the static circles and the ghosts
        // as frozen circles, kept where the whole timed flight meets no mover.
        let mut conflicts = out.conflicts.clone();
        if let Conflict::Mover(_) = first {
            // The pivot's ghost, ghosts[0].
            conflicts.insert(0, f.obstacles.len());
        }
        self.shortest_in_time(
            f.obstacles,
            &mut timed.ghosts,
            &conflicts,
            f.traffic,
            (f.start, f.goal, f.rho, f.speed, f.tol),
            (pivot, t_ref),
            &mut best,
        );
        if best.iter().all(Option::is_none) {
            timed.loiters = delayed_arrival(&out.direct, f, (pivot, t_ref), &mut best);
        }
        out.candidates = best.into_iter().flatten().collect();
        for c in &mut out.candidates {
            let clearance = f.obstacles.min_clearance(&c.path);
            c.min_clearance = f
                .traffic
                .least_clearance(&c.path, f.speed, f.tol, clearance);
        }
        out.chosen = match super::shortest_side(&out.candidates) {
            Some(side) => Ok(side),
            None => Err(match first {
                Conflict::Obstacle(o) if limited => AvoidError::SearchLimit {
                    obstacle: o,
                    limit: graph::WORK_LIMIT,
                },
                Conflict::Obstacle(o) => AvoidError::NoSafePath { obstacle: o },
                Conflict::Mover(m) => TimedError::NoSafePath {
                    mover: m,
                    time: timed.first_time.unwrap_or(0.0),
                }
                .into(),
            }),
        };
    }

    /// Steps 2 and 3 of the module docs: the book's constructions round the static conflicts
    /// and every ghost, and the timed tangent graph over the static circles and the ghosts,
    /// each path kept in `best` where it is statically safe and its timed flight meets no
    /// mover; then, while a side has none, ghosts for the movers that blocked paths where they
    /// were met, and again. Whether a search stopped at its work limit.
    fn ghost_rounds(
        &mut self,
        out: &VehicleAvoidance,
        timed: &mut TimedAvoidance,
        f: &Flight,
        (pivot, t_ref): (glam::DVec2, f64),
        best: &mut [Option<Candidate>; 2],
    ) -> bool {
        let (obstacles, traffic) = (f.obstacles, f.traffic);
        let n = obstacles.len();
        let mut limited = false;
        let mut raws = Vec::new();
        // Static single-obstacle constructions round the static conflicts.
        if !out.conflicts.is_empty() {
            self.single_obstacle(out, obstacles, f.start, f.goal, f.rho, f.tol, &mut raws);
        }
        let mut ghosts_tried = 0;
        for round in 0..ROUNDS {
            let mut blocked: Vec<TimedHit> = Vec::new();
            let mut circles: Vec<Circle> = obstacles.circles().to_vec();
            circles.extend(timed.ghosts.iter().map(|g| g.circle));
            // Ghost circles come from finite positions and radii: this cannot fail, but an
            // error would only skip the graph.
            let ghosted_ok = self.ghosted.set(&circles).is_ok();
            for (k, g) in timed.ghosts.iter().enumerate().skip(ghosts_tried) {
                for side in Side::BOTH {
                    let avoid = single::avoidance_circle(&g.circle, f.rho, side.turn());
                    for path in single::five_segment(f.start, f.goal, f.rho, &avoid) {
                        raws.push(Raw {
                            path,
                            around: vec![n + k],
                        });
                    }
                }
            }
            ghosts_tried = timed.ghosts.len();
            if ghosted_ok {
                let ghosted = std::mem::take(&mut self.ghosted);
                for full in [false, true] {
                    if full
                        && (ghosted.len() <= graph::FULL_GRAPH_MAX
                            || best.iter().any(Option::is_some))
                    {
                        break;
                    }
                    if full && ghosted.len() > graph::FALLBACK_MAX {
                        limited = true;
                        break;
                    }
                    let found = self.graph.search(&graph::Query {
                        obstacles: &ghosted,
                        start: f.start,
                        goal: f.goal,
                        rho: f.rho,
                        tol: f.tol,
                        pivot,
                        t_ref,
                        full,
                        ghosts_from: n,
                        timed: Some(graph::Timed {
                            traffic,
                            speed: f.speed,
                        }),
                    });
                    limited |= found.limited;
                    blocked.extend(found.rejected.iter().copied());
                    for (cs, around) in [found.left, found.right].into_iter().flatten() {
                        if let Some(path) = single::chain(f.start, f.goal, &cs) {
                            raws.push(Raw { path, around });
                        }
                    }
                }
                self.ghosted = ghosted;
            }
            for raw in raws.drain(..) {
                if !obstacles.is_safe(&raw.path, f.tol) {
                    continue;
                }
                if let Some(h) = traffic.path_first_hit(&raw.path, f.speed, f.tol) {
                    blocked.push(h);
                    continue;
                }
                keep(best, raw, pivot, t_ref);
            }
            if best.iter().all(Option::is_some) || round + 1 == ROUNDS {
                break;
            }
            if !add_ghosts(timed, traffic, &blocked) {
                break;
            }
        }
        limited
    }

    /// The shortest routes with touching and free turns round `obstacles` and the ghosts
    /// (movers frozen where they were met; [`super::shortest_raws`]), each kept in `best`
    /// where it is statically safe and its timed flight meets no mover: the static planner's
    /// wider search, checked in time like every other candidate. A route that a mover blocks
    /// is searched again round a wider frozen circle: for a mover with a ghost, the least circle
    /// holding that ghost and the mover where it blocked the route (a path touching it is clear
    /// of the mover between the two times, and the ghost is still what it goes round); for one
    /// without, a new ghost. At most [`SHORTEST_ROUNDS`] searches. `conflicts` are the circles to sample
    /// first (ghost `k` as `obstacles.len() + k`).
    #[allow(clippy::too_many_arguments)]
    fn shortest_in_time(
        &mut self,
        obstacles: &Obstacles,
        ghosts: &mut Vec<Ghost>,
        conflicts: &[usize],
        traffic: &Traffic,
        (start, goal, rho, speed, tol): (Pose, Pose, f64, f64, f64),
        (pivot, t_ref): (glam::DVec2, f64),
        best: &mut [Option<Candidate>; 2],
    ) {
        let n = obstacles.len();
        // Widened ghosts: the circle, and the ghost it widens.
        let mut wider: Vec<(Circle, usize)> = Vec::new();
        // The circles only grow from round to round: each reuses the legs of those before.
        self.leg_memo.borrow_mut().clear();
        for round in 0..SHORTEST_ROUNDS {
            let mut circles: Vec<Circle> = obstacles.circles().to_vec();
            circles.extend(ghosts.iter().map(|g| g.circle));
            circles.extend(wider.iter().map(|w| w.0));
            if self.ghosted.set(&circles).is_err() {
                return;
            }
            let ghosted = std::mem::take(&mut self.ghosted);
            let ctx = shortest::Ctx {
                obstacles: &ghosted,
                start,
                goal,
                rho,
                tol,
                memo: Some(&self.leg_memo),
            };
            let mut first = conflicts.to_vec();
            first.extend((0..wider.len()).map(|k| n + ghosts.len() + k));
            let raws = super::shortest_raws(&ctx, &first, pivot, t_ref, best, false);
            self.ghosted = ghosted;
            let mut blocked: Vec<TimedHit> = Vec::new();
            for mut raw in raws {
                if !obstacles.is_safe(&raw.path, tol) {
                    continue;
                }
                if let Some(h) = traffic.path_first_hit(&raw.path, speed, tol) {
                    blocked.push(h);
                    continue;
                }
                // A widened circle is named by the ghost it widens.
                for k in &mut raw.around {
                    if let Some(w) = k.checked_sub(n + ghosts.len()) {
                        *k = n + wider[w].1;
                    }
                }
                raw.around.dedup();
                keep(best, raw, pivot, t_ref);
            }
            if round + 1 == SHORTEST_ROUNDS {
                break;
            }
            let before = (ghosts.len(), wider.len());
            for h in blocked {
                let mover = &traffic.movers()[h.mover];
                let Some(at) = mover.position_at(h.time) else {
                    continue;
                };
                let met = Circle::new(at, mover.radius);
                let nearest = (0..ghosts.len())
                    .filter(|&k| ghosts[k].mover == h.mover)
                    .min_by(|&a, &b| {
                        let d = |k: usize| (ghosts[k].time - h.time).abs();
                        d(a).total_cmp(&d(b))
                    });
                match nearest {
                    Some(k) if wider.len() < MAX_GHOSTS => {
                        let grown = wider.iter().rev().find(|w| w.1 == k).map(|w| w.0);
                        let circle = enclosing(grown.unwrap_or(ghosts[k].circle), met);
                        wider.push((circle, k));
                    }
                    None if ghosts.len() < MAX_GHOSTS => ghosts.push(Ghost {
                        mover: h.mover,
                        circle: met,
                        time: h.time,
                    }),
                    _ => {}
                }
            }
            if (ghosts.len(), wider.len()) == before {
                break;
            }
        }
    }
}

/// A plan in time's query: what the vehicle flies round, where from and to, how.
struct Flight<'a> {
    obstacles: &'a Obstacles,
    traffic: &'a Traffic,
    start: Pose,
    goal: Pose,
    rho: f64,
    speed: f64,
    /// The tolerance of the safety tests (the start's or goal's overlap with a circle).
    tol: f64,
}

/// `speed` as [`Planner::plan_timed`] takes it: finite and positive.
fn check_speed(speed: f64) -> Result<(), AvoidError> {
    if !speed.is_finite() {
        return Err(GeomError::NonFinite {
            name: "speed",
            part: "value",
            value: speed,
        }
        .into());
    }
    if !(speed > 0.0) {
        return Err(GeomError::NotPositive {
            name: "speed",
            value: speed,
        }
        .into());
    }
    Ok(())
}

/// Step 1 of the module docs: the conflict of the direct path `out` met first in time, static
/// or moving (`timed.hits`); `None` where there is nothing to search, `out.chosen` then saying
/// why (the static plan's error about the start or goal, the start inside a mover's circle, or
/// the direct path clear).
fn first_conflict(
    out: &mut VehicleAvoidance,
    timed: &TimedAvoidance,
    f: &Flight,
) -> Option<Conflict> {
    // Errors of the static plan about the start or goal stand.
    if out.chosen.is_err() {
        return None;
    }
    for (m, mover) in f.traffic.movers().iter().enumerate() {
        if let Some(p) = mover.position_at(0.0) {
            let distance = (f.start.position - p).length();
            if distance < mover.radius - f.tol {
                out.chosen = Err(TimedError::StartInside {
                    mover: m,
                    distance,
                    radius: mover.radius,
                }
                .into());
                return None;
            }
        }
    }
    let static_time = out.hits.first().map(|h| h.s_enter / f.speed);
    match (static_time, timed.hits.first()) {
        (None, None) => {
            out.chosen = Ok(Chosen::Direct);
            None
        }
        (Some(ts), Some(h)) if h.time < ts => Some(Conflict::Mover(h.mover)),
        (None, Some(h)) => Some(Conflict::Mover(h.mover)),
        _ => Some(Conflict::Obstacle(
            out.conflicts.first().copied().unwrap_or(0),
        )),
    }
}

/// The circle whose left and right the candidates pass: the static obstacle's safety circle,
/// or the mover's ghost where the direct path comes closest to it (pushed as `ghosts[0]`, and
/// its time the first conflict's).
fn pivot_circle(
    first: Conflict,
    out: &VehicleAvoidance,
    timed: &mut TimedAvoidance,
    f: &Flight,
) -> Circle {
    match first {
        Conflict::Obstacle(o) => f.obstacles.circles()[o],
        Conflict::Mover(m) => {
            let h = timed.hits.first().copied().unwrap_or(TimedHit {
                mover: m,
                time: 0.0,
            });
            timed.first_time = Some(h.time);
            let mover = &f.traffic.movers()[m];
            let at = f
                .traffic
                .closest(m, &out.direct, f.speed, f.tol)
                .map_or(mover.position_at(h.time), |a| Some(a.other))
                .unwrap_or(f.start.position);
            let circle = Circle::new(at, mover.radius);
            timed.ghosts.push(Ghost {
                mover: m,
                circle,
                time: h.time,
            });
            circle
        }
    }
}

/// The direct path's winding round the pivot outside where it is inside the pivot circle:
/// the reference a candidate's side is told by ([`super::keep`]).
fn reference_winding(first: Conflict, out: &VehicleAvoidance, pivot_circle: &Circle) -> f64 {
    let pivot = pivot_circle.center;
    match first {
        Conflict::Obstacle(o) => {
            let sp = out.hits.iter().filter(|h| h.obstacle == o);
            let enter = sp.clone().map(|h| h.s_enter).fold(f64::INFINITY, f64::min);
            let exit = sp.map(|h| h.s_exit).fold(f64::NEG_INFINITY, f64::max);
            winding_between(&out.direct, 0.0, enter, pivot)
                + winding_between(&out.direct, exit, f64::INFINITY, pivot)
        }
        Conflict::Mover(_) => {
            let sp = super::path_spans(&out.direct, pivot_circle);
            match (sp.first(), sp.last()) {
                (Some(a), Some(b)) => {
                    winding_between(&out.direct, 0.0, a.0, pivot)
                        + winding_between(&out.direct, b.1, f64::INFINITY, pivot)
                }
                _ => winding(&out.direct, pivot),
            }
        }
    }
}

/// Ghosts for the movers that `blocked` paths, where they were met (at most four more a round
/// and [`MAX_GHOSTS`] in all, none near one of the same mover). Whether any was added.
fn add_ghosts(timed: &mut TimedAvoidance, traffic: &Traffic, blocked: &[TimedHit]) -> bool {
    let before = timed.ghosts.len();
    for h in blocked {
        if timed.ghosts.len() >= MAX_GHOSTS || timed.ghosts.len() >= before + 4 {
            break;
        }
        let mover = &traffic.movers()[h.mover];
        let Some(at) = mover.position_at(h.time) else {
            continue;
        };
        let near = timed
            .ghosts
            .iter()
            .any(|g| g.mover == h.mover && (g.circle.center - at).length() < 0.5 * mover.radius);
        if !near && mover.radius > 0.0 {
            timed.ghosts.push(Ghost {
                mover: h.mover,
                circle: Circle::new(at, mover.radius),
                time: h.time,
            });
        }
    }
    timed.ghosts.len() > before
}

/// Step 5 of the module docs: one to [`MAX_LOITERS`] loiter circles at the start, then
/// `direct`, the first statically safe and clear of the movers kept in `best`. The circles
/// flown (0: none is).
fn delayed_arrival(
    direct: &Path,
    f: &Flight,
    (pivot, t_ref): (glam::DVec2, f64),
    best: &mut [Option<Candidate>; 2],
) -> usize {
    for loops in 1..=MAX_LOITERS {
        for turn in [Turn::Left, Turn::Right] {
            let path = loiter(f.start, f.rho, turn, loops, direct);
            if f.obstacles.is_safe(&path, f.tol) && f.traffic.path_clear(&path, f.speed, f.tol) {
                let raw = Raw {
                    path,
                    around: Vec::new(),
                };
                keep(best, raw, pivot, t_ref);
                return loops;
            }
        }
    }
    0
}

/// The least circle holding circles `a` and `b`.
fn enclosing(a: Circle, b: Circle) -> Circle {
    let d = (b.center - a.center).length();
    if d + b.radius <= a.radius {
        return a;
    }
    if d + a.radius <= b.radius {
        return b;
    }
    let radius = 0.5 * (d + a.radius + b.radius);
    let center = a.center + (b.center - a.center) * ((radius - a.radius) / d);
    Circle::new(center, radius)
}
