//! Moving things a timed UAV must keep away from: obstacles moving at constant velocity
//! (centre p0 + v·t, for all t ≥ 0) and other UAVs flying their planned paths (only while they
//! fly, 0 ≤ t ≤ their arrival time). Each has a radius the UAV must stay outside of: an
//! obstacle's safety radius, or the minimum separation between two UAVs.
//!
//! Checks are per segment over the time interval the UAV spends on it ([`crate::timed`]):
//! a disc bound rejects far pairs, then the closed form (line against a moving point or a
//! line) or the proven branch and bound (an arc involved) decides.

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

/// The movers.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Traffic {
    movers: Vec<Mover>,
}

impl Traffic {
    /// No movers.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds an obstacle at `center` at time 0 moving with `velocity`, of safety radius
    /// `radius`.
    pub fn add_obstacle(&mut self, who: Who, center: DVec2, velocity: DVec2, radius: f64) {
        self.movers.push(Mover {
            who,
            radius,
            pieces: vec![Piece::linear_from_zero(center, velocity)],
        });
    }

    /// Adds a UAV flying `path` at `speed` from time 0, to be kept `separation` away from.
    pub fn add_flight(&mut self, who: Who, path: &Path, speed: f64, separation: f64) {
        self.movers.push(Mover {
            who,
            radius: separation,
            pieces: timed::pieces(path, speed, 0.0),
        });
    }

    /// The same traffic seen from time `dt` (s): every mover where it is at `dt` at the new
    /// time 0 (each piece's interval moved back by `dt`; pieces over by then dropped), for a
    /// flight that starts at `dt`, such as a later leg of a route. Mover indices are kept.
    pub fn shifted(&self, dt: f64) -> Traffic {
        let movers = self
            .movers
            .iter()
            .map(|m| Mover {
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
            })
            .collect();
        Traffic { movers }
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
    /// for all movers.
    fn piece_first_inside(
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
        let ps = timed::pieces(path, speed, 0.0);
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
            if clear(lower_bound(&ps, pieces, COARSE_TOL) - self.movers[m].radius) {
                continue;
            }
            if let Some(a) = closest_pieces(&ps, pieces, tol) {
                clearance = clearance.min(a.distance - self.movers[m].radius);
            }
        }
        clearance
    }
}

/// The closest approach of `path` flown at `speed` from time 0 to a point moving by `pieces`,
/// to `tol`: the least over every pair of pieces overlapping in time.
pub fn closest_to(pieces: &[Piece], path: &Path, speed: f64, tol: f64) -> Option<Approach> {
    closest_pieces(&timed::pieces(path, speed, 0.0), pieces, tol)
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

/// [`closest_to`] of the path's pieces `flown` ([`timed::pieces`] from time 0).
pub(crate) fn closest_pieces(flown: &[Piece], pieces: &[Piece], tol: f64) -> Option<Approach> {
    let mut best: Option<Approach> = None;
    for p in flown {
        for q in pieces {
            if let (Some(b), Some(lo)) = (best, timed::quick_lower(p, q)) {
                if lo > b.distance {
                    continue;
                }
            }
            if let Some(a) = timed::closest(p, q, tol) {
                if best.is_none_or(|b| a.distance < b.distance) {
                    best = Some(a);
                }
            }
        }
    }
    best
}
