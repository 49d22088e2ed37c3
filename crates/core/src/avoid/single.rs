//! Paths built from a chain of oriented circles, and the book's single-obstacle constructions
//! (Tsourdos, White & Shanmugavel 2011, §4.3–4.4):
//!
//! - the five-segment path: start arc, tangent, arc on the obstacle's avoidance circle,
//!   tangent, final arc ([`five_segment`]), with both turn circles at each end;
//! - obstacle on the start or final arc: grow that turn's radius until the turn circle
//!   encloses the safety circle ([`grown_radius`]), or fly via an intermediate waypoint on the
//!   avoidance circle ([`waypoint`]).
//!
//! None of these checks safety: the caller keeps the safe ones.

use glam::DVec2;

use crate::dubins;
use crate::geom::{angle, leg, Circle, Pose, Turn, TurnCircle};
use crate::path::{Arc, Line, Path, Segment};

/// The arc flown on `c` from point `a` to point `b` (both on the circle).
fn arc_between(c: &TurnCircle, a: DVec2, b: DVec2) -> Arc {
    let circle = c.circle();
    let start_angle = circle.angle_of(a);
    Arc {
        center: c.center,
        radius: c.radius,
        turn: c.turn,
        start_angle,
        sweep: angle::turn_2pi(c.turn.sign() * (circle.angle_of(b) - start_angle)),
    }
}

/// The path that leaves `start` on `circles[0]`, follows the tangent to each next circle in
/// turn and arrives at `goal` on the last circle; zero-length pieces are left out. The first
/// circle must be a turn circle of `start` and the last one of `goal`. `None` if a tangent
/// does not exist, or for a single circle unless start and goal both lie on it.
pub fn chain(start: Pose, goal: Pose, circles: &[TurnCircle]) -> Option<Path> {
    let mut segments = Vec::with_capacity(2 * circles.len());
    let mut entry = start.position;
    for (i, c) in circles.iter().enumerate() {
        let (exit, next) = match circles.get(i + 1) {
            Some(n) => {
                let t = leg(c, n)?;
                (t.start, Some(t))
            }
            None => (goal.position, None),
        };
        let arc = arc_between(c, entry, exit);
        if arc.sweep > 0.0 {
            segments.push(Segment::Arc(arc));
        }
        if let Some(t) = next {
            if t.length > 0.0 {
                segments.push(Segment::Line(Line {
                    start: t.start,
                    end: t.end,
                }));
            }
            entry = t.end;
        }
    }
    Some(Path::new(start, segments))
}

/// The avoidance circle of a safety circle for turn radius `rho`: the safety circle itself, or
/// the concentric circle of radius ρ when the safety circle is tighter than the UAV can turn.
pub fn avoidance_circle(safety: &Circle, rho: f64, turn: Turn) -> TurnCircle {
    TurnCircle::new(safety.center, safety.radius.max(rho), turn)
}

/// The five-segment paths round `avoid` (start arc, tangent, arc on `avoid`, tangent, final
/// arc), one for each choice of start and goal turn circle (LL, LR, RL, RR), where the
/// tangents exist.
pub fn five_segment(
    start: Pose,
    goal: Pose,
    rho: f64,
    avoid: &TurnCircle,
) -> impl Iterator<Item = Path> + '_ {
    [Turn::Left, Turn::Right]
        .into_iter()
        .flat_map(|a| [(a, Turn::Left), (a, Turn::Right)])
        .filter_map(move |(ts, tg)| {
            let s = TurnCircle::of_pose(&start, rho, ts);
            let g = TurnCircle::of_pose(&goal, rho, tg);
            chain(start, goal, &[s, *avoid, g])
        })
}

/// The smallest radius ≥ `rho` of a turn in direction `turn` from `pose` whose circle encloses
/// the safety circle `safety` (so the turn flies round it), if any (geometry notes, "Obstacle
/// on a turn arc"): with n the left normal, h = σ n·(C − P) and R the safety radius, every
/// ρ' ≥ (|P − C|² − R²) / (2(h − R)) works when h > R. Slightly enlarged (relative 1e-9 plus
/// `tol`) so that rounding cannot leave the arc touching from inside.
pub fn grown_radius(pose: &Pose, turn: Turn, safety: &Circle, rho: f64, tol: f64) -> Option<f64> {
    let rel = safety.center - pose.position;
    let h = turn.sign() * pose.left().dot(rel);
    let r = safety.radius;
    if !(h > r) {
        return None;
    }
    let need = (rel.length_squared() - r * r) / (2.0 * (h - r));
    let grown = (need * (1.0 + 1e-9) + 2.0 * tol).max(rho);
    grown.is_finite().then_some(grown)
}

/// Paths whose start turn is grown to `radius` (turning `turn`), then a tangent to either goal
/// turn circle of radius `rho`.
pub fn grown_start(
    start: Pose,
    goal: Pose,
    rho: f64,
    turn: Turn,
    radius: f64,
) -> impl Iterator<Item = Path> {
    let s = TurnCircle::of_pose(&start, radius, turn);
    [Turn::Left, Turn::Right].into_iter().filter_map(move |tg| {
        let g = TurnCircle::of_pose(&goal, rho, tg);
        chain(start, goal, &[s, g])
    })
}

/// Paths from either start turn circle of radius `rho` to the goal's turn `turn` grown to
/// `radius`.
pub fn grown_goal(
    start: Pose,
    goal: Pose,
    rho: f64,
    turn: Turn,
    radius: f64,
) -> impl Iterator<Item = Path> {
    let g = TurnCircle::of_pose(&goal, radius, turn);
    [Turn::Left, Turn::Right].into_iter().filter_map(move |ts| {
        let s = TurnCircle::of_pose(&start, rho, ts);
        chain(start, goal, &[s, g])
    })
}

/// The path through an intermediate waypoint: the point of the avoidance circle (radius
/// `radius` about `center`) abeam of the direct path's heading `heading` at the hit, on the
/// side flown round in direction `turn` (clockwise: the left of the heading), with that
/// heading; two Dubins paths, start → waypoint → goal.
pub fn waypoint(
    start: Pose,
    goal: Pose,
    rho: f64,
    center: DVec2,
    radius: f64,
    heading: f64,
    turn: Turn,
) -> Option<Path> {
    let left = Pose::new(DVec2::ZERO, heading).left();
    let wp = Pose::new(center - turn.sign() * radius * left, heading);
    let a = dubins::shortest(start, wp, rho).ok()?.to_path();
    let b = dubins::shortest(wp, goal, rho).ok()?.to_path();
    let segments = a
        .segments()
        .iter()
        .chain(b.segments())
        .filter(|s| s.length() > 0.0)
        .copied()
        .collect();
    Some(Path::new(start, segments))
}
