//! Moving things a timed UAV must keep away from: obstacles moving at constant velocity
//! (centre p0 + v·t, for all t ≥ 0) and other UAVs flying their planned paths (only while they
//! fly, 0 ≤ t ≤ their arrival time). Each has a radius the UAV must stay outside of: an
//! obstacle's safety radius, or the minimum separation between two UAVs.
//!
//! Checks are per segment over the time interval the UAV spends on it ([`crate::timed`]):
//! each mover's reach (`Reach`: one disc per time interval, kept beside the movers) rejects most
//! of them, a disc bound per piece far pairs, then the closed form (line against a moving
//! point or a line) or the proven branch and bound (an arc involved) decides.

use glam::DVec2;

use crate::path::{Path, Segment};
use crate::timed::{self, Approach, Piece};

/// What a mover is, as the caller names it (e.g. an index in the scenario).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Who {
    /// A moving obstacle: its index in the caller's obstacle list.
    Obstacle(usize),
    /// Another UAV: its index in the caller's vehicle list.
    Vehicle(usize),
}

/// One moving thing: its pieces of motion and the radius to keep out of.
#[derive(Clone, Debug, PartialEq)]
pub struct Mover {
    /// Who it is.
    pub who: Who,
    /// The radius about its position that a UAV must not enter (m).
    pub radius: f64,
    /// Its motion, in time order.
    pub pieces: Vec<Piece>,
}

impl Mover {
    /// Its position at time `t`, if it exists then (an obstacle always; a UAV while flying).
    pub fn position_at(&self, t: f64) -> Option<DVec2> {
        self.pieces
            .iter()
            .find(|p| p.t0 <= t && t <= p.t1)
            .map(|p| p.at(t))
    }
}

/// Where a timed path first comes inside a mover's radius.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimedHit {
    /// Index of the mover in the [`Traffic`].
    pub mover: usize,
    /// When the UAV first comes inside (s).
    pub time: f64,
}

/// Where a mover can be during any time interval, in a few numbers: within `extent` of
/// p + v·(t − t0) while t0 ≤ t ≤ t1 (an obstacle: its one linear piece, `extent` 0; a UAV:
/// a disc holding its whole flight, v = 0). Over [a, b] that is a disc about the position at
/// (a + b)/2 of radius `extent` + |v|·(b − a)/2, so a piece whose own disc is farther than the
/// mover's radius from it is rejected without reading the mover's pieces: the check of a
/// segment against a hundred movers is mostly these rejections.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Reach {
    p: DVec2,
    v: DVec2,
    speed: f64,
    extent: f64,
    t0: f64,
    t1: f64,
    /// The mover's radius.
    radius: f64,
}

impl Reach {
    /// The reach of `mover` (its pieces in time order, each within its interval).
    fn of(mover: &Mover) -> Reach {
        let pieces = &mover.pieces[..];
        let still = |p: DVec2, extent: f64, (t0, t1): (f64, f64)| Reach {
            p,
            v: DVec2::ZERO,
            speed: 0.0,
            extent,
            t0,
            t1,
            radius: mover.radius,
        };
        let (Some(first), Some(last)) = (pieces.first(), pieces.last()) else {
            // Never there: no interval meets [+∞, −∞].
            return still(DVec2::ZERO, 0.0, (f64::INFINITY, f64::NEG_INFINITY));
        };
        let span = (first.t0, last.t1);
        if let [piece] = pieces {
            if let timed::Motion::Linear { p0, v } = piece.motion {
                return Reach {
                    p: p0,
                    v,
                    speed: v.length(),
                    ..still(DVec2::ZERO, 0.0, span)
                };
            }
        }
        if !pieces.iter().all(|p| p.t0.is_finite() && p.t1.is_finite()) {
            // Not a flight made by this module: no quick answer.
            return still(DVec2::ZERO, f64::INFINITY, span);
        }
        // A flight: the disc about the middle of its pieces' discs that holds them all.
        let discs: Vec<(DVec2, f64)> = pieces.iter().map(|p| p.bounds(p.t0, p.t1)).collect();
        let (lo, hi) = discs.iter().fold(
            (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
            |(lo, hi), &(c, r)| (lo.min(c - r), hi.max(c + r)),
        );
        let p = (lo + hi) * 0.5;
        let extent = discs
            .iter()
            .map(|&(c, r)| (c - p).length() + r)
            .fold(0.0, f64::max);
        still(p, extent, span)
    }

    /// Whether a point that stays in the disc `own` during [a, b] (finite) stays out of the
    /// mover's radius less `tol` (> 0 left) by more than rounding, or they never exist at once:
    /// then none of the mover's pieces comes inside. A margin far above the rounding of both
    /// discs keeps this to what the pieces' own bounds would have decided.
    #[inline(always)]
    fn clear(&self, a: f64, b: f64, (center, radius): (DVec2, f64), tol: f64) -> bool {
        let r = self.radius - tol;
        let s0 = if a > self.t0 { a } else { self.t0 };
        let s1 = if b < self.t1 { b } else { self.t1 };
        if !(r > 0.0) || !(s0 <= s1) {
            return true;
        }
        let at = self.p + self.v * (0.5 * (s0 + s1) - self.t0);
        let reach = self.extent + self.speed * (0.5 * (s1 - s0));
        let scale = at.abs().max_element() + center.abs().max_element() + radius + reach + r;
        let need = radius + reach + r + 1e-9 * (1.0 + scale);
        (center - at).length_squared() > need * need
    }
}

/// The movers.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Traffic {
    movers: Vec<Mover>,
    /// `reach[m]`: [`Reach::of`] mover `m`.
    reach: Vec<Reach>,
}

impl Traffic {
    /// No movers.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds an obstacle at `center` at time 0 moving with `velocity`, of safety radius
    /// `radius`.
    pub fn add_obstacle(&mut self, who: Who, center: DVec2, velocity: DVec2, radius: f64) {
        self.push(Mover {
            who,
            radius,
            pieces: vec![Piece::linear_from_zero(center, velocity)],
        });
    }

    /// Adds a UAV flying `path` at `speed` from time 0, to be kept `separation` away from.
    pub fn add_flight(&mut self, who: Who, path: &Path, speed: f64, separation: f64) {
        self.push(Mover {
            who,
            radius: separation,
            pieces: timed::pieces(path, speed, 0.0),
        });
    }

    /// Adds `mover`, with its reach.
    fn push(&mut self, mover: Mover) {
        self.reach.push(Reach::of(&mover));
        self.movers.push(mover);
    }

    /// The same traffic seen from time `dt` (s): every mover where it is at `dt` at the new
    /// time 0 (each piece's interval moved back by `dt`; pieces over by then dropped), for a
    /// flight that starts at `dt`, such as a later leg of a route. Mover indices are kept.
    pub fn shifted(&self, dt: f64) -> Traffic {
        let mut out = Traffic::new();
        let movers = self.movers.iter().map(|m| Mover {
            pieces: m
                .pieces
                .iter()
                .filter(|p| p.t1 >= dt)
                .map(|p| Piece {
                    t0: p.t0 - dt,
                    t1: p.t1 - dt,
                    ..*p
                })
                .collect(),
            ..m.clone()
        });
        for m in movers {
            out.push(m);
        }
        out
    }

    /// The movers.
    pub fn movers(&self) -> &[Mover] {
        &self.movers
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.movers.is_empty()
    }

    /// The first time the UAV on `piece` comes strictly inside mover `m`'s radius shrunk by
    /// `tol` (see [`timed::first_inside`]); `own` is [`timed::own_disc`]`(piece)`, made once
    /// for all movers. Most movers are far: their [`Reach`] answers, inline, in a few
    /// operations.
    #[inline(always)]
    fn piece_first_inside(
        &self,
        m: usize,
        piece: &Piece,
        own: Option<(DVec2, f64)>,
        tol: f64,
    ) -> Option<f64> {
        match own {
            Some(disc) if self.reach[m].clear(piece.t0, piece.t1, disc, tol) => None,
            _ => self.pieces_first_inside(m, piece, own, tol),
        }
    }

    /// [`Traffic::piece_first_inside`] from mover `m`'s pieces.
    #[inline(never)]
    fn pieces_first_inside(
        &self,
        m: usize,
        piece: &Piece,
        own: Option<(DVec2, f64)>,
        tol: f64,
    ) -> Option<f64> {
        let mover = &self.movers[m];
        let r = mover.radius - tol;
        if !(r > 0.0) {
            return None;
        }
        let mut first: Option<f64> = None;
        for other in &mover.pieces {
            if let Some(q) = timed::quick_lower_own(piece, own, other) {
                if q >= r {
                    continue;
                }
            }
            if let Some(t) = timed::first_inside(piece, other, r, tol) {
                first = Some(first.map_or(t, |f: f64| f.min(t)));
                // Pieces are in time order: no later one can be earlier.
                break;
            }
        }
        first
    }

    /// The earliest conflict of the UAV flying `seg` at `speed`, entered at time `t0`: the
    /// mover it first comes inside of (radius shrunk by `tol`) and when.
    pub fn segment_first_hit(
        &self,
        seg: &Segment,
        t0: f64,
        speed: f64,
        tol: f64,
    ) -> Option<TimedHit> {
        let piece = Piece::of_segment(seg, t0, speed);
        let own = timed::own_disc(&piece);
        let mut best: Option<TimedHit> = None;
        for m in 0..self.movers.len() {
            if let Some(time) = self.piece_first_inside(m, &piece, own, tol) {
                if best.is_none_or(|b| time < b.time) {
                    best = Some(TimedHit { mover: m, time });
                }
            }
        }
        best
    }

    /// Whether the UAV flying `seg` at `speed` from time `t0` stays out of every mover's
    /// radius shrunk by `tol`; the first mover met otherwise.
    pub fn segment_clear(
        &self,
        seg: &Segment,
        t0: f64,
        speed: f64,
        tol: f64,
    ) -> Result<(), TimedHit> {
        let piece = Piece::of_segment(seg, t0, speed);
        let own = timed::own_disc(&piece);
        for m in 0..self.movers.len() {
            if let Some(time) = self.piece_first_inside(m, &piece, own, tol) {
                return Err(TimedHit { mover: m, time });
            }
        }
        Ok(())
    }

    /// For every mover that the UAV flying `path` at `speed` from time 0 comes inside of, the
    /// first time it does; ordered by time.
    pub fn path_hits(&self, path: &Path, speed: f64, tol: f64) -> Vec<TimedHit> {
        let ps = timed::pieces(path, speed, 0.0);
        let owns: Vec<_> = ps.iter().map(timed::own_disc).collect();
        let mut out = Vec::new();
        for m in 0..self.movers.len() {
            let mut first = ps
                .iter()
                .zip(&owns)
                .map(|(p, &own)| self.piece_first_inside(m, p, own, tol));
            if let Some(time) = first.find_map(|t| t) {
                out.push(TimedHit { mover: m, time });
            }
        }
        out.sort_by(|a, b| a.time.total_cmp(&b.time).then(a.mover.cmp(&b.mover)));
        out
    }

    /// The first mover the UAV flying `path` at `speed` meets, if any.
    pub fn path_first_hit(&self, path: &Path, speed: f64, tol: f64) -> Option<TimedHit> {
        let mut t = 0.0;
        for seg in path.segments() {
            if let Some(h) = self.segment_first_hit(seg, t, speed, tol) {
                return Some(h);
            }
            t += seg.length() / speed;
        }
        None
    }

    /// Whether `path` flown at `speed` from time 0 meets no mover.
    pub fn path_clear(&self, path: &Path, speed: f64, tol: f64) -> bool {
        let mut t = 0.0;
        path.segments().iter().all(|seg| {
            let ok = self.segment_clear(seg, t, speed, tol).is_ok();
            t += seg.length() / speed;
            ok
        })
    }

    /// The closest approach of `path` flown at `speed` from time 0 to mover `m` (to `tol`), if
    /// they exist at a common time.
    pub fn closest(&self, m: usize, path: &Path, speed: f64, tol: f64) -> Option<Approach> {
        closest_to(&self.movers[m].pieces, path, speed, tol)
    }

    /// The least of `clearance` and every mover's clearance from `path` flown at `speed` from
    /// time 0 (distance at the closest approach to `tol`, [`Traffic::closest`], minus its
    /// radius). The same value as taking them all: a mover whose distance from the path is
    /// bounded (by discs, [`timed::quick_lower`]) above the least clearance so far is not
    /// measured.
    pub fn least_clearance(&self, path: &Path, speed: f64, tol: f64, clearance: f64) -> f64 {
        let flown = Flown::new(timed::pieces(path, speed, 0.0));
        let ps = &flown.pieces;
        let owns: Vec<_> = ps.iter().map(timed::own_disc).collect();
        // Each mover's lower bound of its clearance, least first.
        let mut order: Vec<(f64, usize)> = self
            .movers
            .iter()
            .enumerate()
            .map(|(m, mover)| {
                let mut lower = f64::INFINITY;
                for (p, &own) in ps.iter().zip(&owns) {
                    for q in &mover.pieces {
                        lower = lower.min(timed::quick_lower_own(p, own, q).unwrap_or(0.0));
                    }
                }
                (lower - mover.radius, m)
            })
            .collect();
        order.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
        let mut clearance = clearance;
        for (lower, m) in order {
            // A margin far above the rounding of the bound: skipped only where it is clear.
            let clear = |lower: f64| lower > clearance + 1e-9 * (1.0 + lower.abs());
            if clear(lower) {
                break;
            }
            // A proven bound to a metre first: most movers near the path are still farther.
            let pieces = &self.movers[m].pieces;
            if clear(lower_bound(ps, pieces, COARSE_TOL) - self.movers[m].radius) {
                continue;
            }
            if let Some(a) = closest_pieces(&flown, pieces, tol) {
                clearance = clearance.min(a.distance - self.movers[m].radius);
            }
        }
        clearance
    }
}

/// The closest approach of `path` flown at `speed` from time 0 to a point moving by `pieces`,
/// to `tol`: the least over every pair of pieces overlapping in time.
pub fn closest_to(pieces: &[Piece], path: &Path, speed: f64, tol: f64) -> Option<Approach> {
    closest_pieces(&Flown::new(timed::pieces(path, speed, 0.0)), pieces, tol)
}

/// The tolerance (m) of [`Traffic::least_clearance`]'s first, coarse bound of a mover.
const COARSE_TOL: f64 = 1.0;

/// A proven lower bound, to `tol`, of the distance between the pieces `flown` and a point moving
/// by `pieces` while both exist (+∞ if never): the least [`Approach::lower`] over the pairs.
fn lower_bound(flown: &[Piece], pieces: &[Piece], tol: f64) -> f64 {
    let mut lower = f64::INFINITY;
    for p in flown {
        for q in pieces {
            if let Some(a) = timed::closest(p, q, tol) {
                lower = lower.min(a.lower);
            }
        }
    }
    lower
}

/// [`closest_to`] of the path's pieces `flown` ([`timed::pieces`] from time 0): the earliest
/// least [`timed::closest`] over the pairs of pieces in order, a pair not measured where its
/// disc bound ([`timed::quick_lower`]) exceeds the best so far.
///
/// Nor, even before there is a best, where its bound exceeds by more than the tolerance a
/// distance the two motions attain ([`Flown::attained`]): such a pair
/// cannot be the answer, and a pair measured only for want of it is farther than the answer.
/// That argument needs every pair measured to come within the tolerance of its minimum; where
/// one does not (its splits ran out), every pair is measured as before. So the answer is the
/// same, bit for bit, with far fewer branch-and-bound searches of far movers.
pub(crate) fn closest_pieces(flown: &Flown, pieces: &[Piece], tol: f64) -> Option<Approach> {
    let tol = tol.max(timed::MIN_TOL);
    let attained = flown.attained(pieces);
    let beyond = attained + tol + 1e-9 * (1.0 + attained);
    match closest_in_order(&flown.pieces, pieces, tol, beyond) {
        (best, true) => best,
        _ => closest_in_order(&flown.pieces, pieces, tol, f64::INFINITY).0,
    }
}

/// A path's pieces flown from time 0 ([`timed::pieces`]), with where each begins: what
/// [`closest_pieces`] measures movers against, made once for them all.
pub(crate) struct Flown {
    pub(crate) pieces: Vec<Piece>,
    starts: Vec<DVec2>,
}

impl Flown {
    pub(crate) fn new(pieces: Vec<Piece>) -> Self {
        let starts = pieces.iter().map(|p| p.at(p.t0)).collect();
        Flown { pieces, starts }
    }

    /// A distance to a point moving by `pieces` that is attained (so no less than the least):
    /// the least where each of the path's pieces begins, +∞ if it is never there then.
    fn attained(&self, pieces: &[Piece]) -> f64 {
        let mut least = f64::INFINITY;
        for (p, &at) in self.pieces.iter().zip(&self.starts) {
            let t = p.t0;
            if let Some(q) = pieces.iter().find(|q| q.t0 <= t && t <= q.t1) {
                least = least.min((at - q.at(t)).length());
            }
        }
        least
    }
}

/// The earliest least [`timed::closest`] over the pairs of pieces in order, a pair skipped
/// where its disc bound exceeds the best so far or `beyond`; and whether every pair measured
/// came within `tol` of its minimum.
fn closest_in_order(
    flown: &[Piece],
    pieces: &[Piece],
    tol: f64,
    beyond: f64,
) -> (Option<Approach>, bool) {
    let mut best: Option<Approach> = None;
    let mut converged = true;
    for p in flown {
        for q in pieces {
            if let Some(lo) = timed::quick_lower(p, q) {
                if lo > beyond || best.is_some_and(|b| lo > b.distance) {
                    continue;
                }
            }
            if let Some(a) = timed::closest(p, q, tol) {
                converged &= a.distance - a.lower <= tol;
                if best.is_none_or(|b| a.distance < b.distance) {
                    best = Some(a);
                }
            }
        }
    }
    (best, converged)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::{Pose, Turn};
    use crate::path::{Arc, Line};
    use crate::random::SplitMix64;

    /// A random line or arc from `pose`.
    fn segment_from(s: &mut SplitMix64, pose: Pose) -> Segment {
        if s.below(2) == 0 {
            Line::from_pose(&pose, s.range(0.0, 200.0)).into()
        } else {
            let turn = if s.below(2) == 0 {
                Turn::Left
            } else {
                Turn::Right
            };
            Arc::from_pose(&pose, s.range(5.0, 80.0), turn, s.range(0.0, 6.0)).into()
        }
    }

    fn pose(s: &mut SplitMix64) -> Pose {
        Pose::from_xy(
            s.range(-300.0, 300.0),
            s.range(-300.0, 300.0),
            s.range(-7.0, 7.0),
        )
    }

    /// Random traffic: obstacles moving from anywhere, and flights of four segments.
    fn traffic(s: &mut SplitMix64) -> Traffic {
        let mut t = Traffic::new();
        for k in 0..40 {
            let p = DVec2::new(s.range(-600.0, 600.0), s.range(-600.0, 600.0));
            let v = DVec2::new(s.range(-30.0, 30.0), s.range(-30.0, 30.0));
            t.add_obstacle(Who::Obstacle(k), p, v, s.range(5.0, 60.0));
        }
        for k in 0..4 {
            let start = pose(s);
            let mut path = Path::new(start, Vec::new());
            for _ in 0..4 {
                let next = segment_from(s, path.end_pose());
                let mut segments = path.segments().to_vec();
                segments.push(next);
                path = Path::new(start, segments);
            }
            t.add_flight(
                Who::Vehicle(k),
                &path,
                s.range(5.0, 30.0),
                s.range(10.0, 40.0),
            );
        }
        t
    }

    /// Every mover checked from its pieces alone, without its reach.
    fn first_hit_from_pieces(
        t: &Traffic,
        seg: &Segment,
        t0: f64,
        speed: f64,
        tol: f64,
    ) -> Option<TimedHit> {
        let piece = Piece::of_segment(seg, t0, speed);
        let own = timed::own_disc(&piece);
        let mut best: Option<TimedHit> = None;
        for m in 0..t.movers().len() {
            if let Some(time) = t.pieces_first_inside(m, &piece, own, tol) {
                if best.is_none_or(|b| time < b.time) {
                    best = Some(TimedHit { mover: m, time });
                }
            }
        }
        best
    }

    #[test]
    fn the_reach_never_changes_an_answer() {
        let mut s = SplitMix64::new(16);
        let mut hits = 0;
        for _ in 0..200 {
            let whole = traffic(&mut s);
            let dt = s.range(0.0, 20.0);
            for t in [whole.clone(), whole.shifted(dt)] {
                for _ in 0..20 {
                    let from = pose(&mut s);
                    let seg = segment_from(&mut s, from);
                    let (t0, speed, tol) =
                        (s.range(0.0, 30.0), s.range(5.0, 40.0), s.range(0.0, 1.0));
                    let hit = t.segment_first_hit(&seg, t0, speed, tol);
                    assert_eq!(hit, first_hit_from_pieces(&t, &seg, t0, speed, tol));
                    hits += usize::from(hit.is_some());
                    let first_bad = first_hit_from_pieces(&t, &seg, t0, speed, tol).is_some();
                    assert_eq!(t.segment_clear(&seg, t0, speed, tol).is_err(), first_bad);
                }
            }
        }
        // Both answers are common among these scenes.
        assert!((1_000..7_000).contains(&hits), "{hits} hits of 8000");
    }

    #[test]
    fn a_reach_holds_its_mover_at_every_time() {
        let mut s = SplitMix64::new(17);
        for _ in 0..100 {
            let t = traffic(&mut s);
            for (mover, reach) in t.movers.iter().zip(&t.reach) {
                for piece in &mover.pieces {
                    let end = if piece.t1.is_finite() {
                        piece.t1
                    } else {
                        piece.t0 + 100.0
                    };
                    for k in 0..=20 {
                        let a = piece.t0 + (end - piece.t0) * f64::from(k) / 20.0;
                        let b = a + s.range(0.0, 5.0);
                        // The mover's position at a lies in the reach's disc over [a, b].
                        let mid = reach.p
                            + reach.v * (0.5 * (a.max(reach.t0) + b.min(reach.t1)) - reach.t0);
                        let r =
                            reach.extent + reach.speed * 0.5 * (b.min(reach.t1) - a.max(reach.t0));
                        assert!(
                            (piece.at(a) - mid).length()
                                <= r + 1e-9 * (1.0 + r + mid.abs().max_element())
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn closest_pieces_is_every_pair_measured_in_order() {
        let mut s = SplitMix64::new(18);
        let mut seen = 0;
        for _ in 0..300 {
            let t = traffic(&mut s);
            let start = pose(&mut s);
            let mut path = Path::new(start, Vec::new());
            for _ in 0..5 {
                let next = segment_from(&mut s, path.end_pose());
                let mut segments = path.segments().to_vec();
                segments.push(next);
                path = Path::new(start, segments);
            }
            let flown = Flown::new(timed::pieces(&path, s.range(5.0, 40.0), 0.0));
            for mover in t.movers() {
                for tol in [1e-6, 1e-3] {
                    let fast = closest_pieces(&flown, &mover.pieces, tol);
                    let all = closest_in_order(&flown.pieces, &mover.pieces, tol, f64::INFINITY).0;
                    assert_eq!(
                        fast.map(|a| a.time.to_bits()),
                        all.map(|a| a.time.to_bits())
                    );
                    assert_eq!(fast, all);
                    seen += usize::from(fast.is_some());
                }
            }
        }
        assert!(seen > 20_000, "{seen}");
    }
}
