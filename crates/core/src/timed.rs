//! Time along paths and the closest approach of two moving points.
//!
//! A UAV flies its path at constant speed V from t = 0, so it is at arc length s = V·t
//! (t = s / V). A moving obstacle's centre is p0 + v·t. Each piece of motion is a [`Piece`]: a
//! point moving linearly or round a circle at constant angular rate during [t0, t1].
//!
//! [`closest`] gives the least distance between two pieces over their common time interval,
//! with the time and both positions:
//!
//! - **both linear** (a line flown against a linearly moving point or another line): the
//!   relative position r(t) = r0 + w·τ is linear in τ = t − T0, so |r|² is a quadratic with its
//!   minimum at τ* = clamp(−(r0·w)/|w|², 0, T) (the closest point of approach, geometry notes
//!   "Moving obstacles"); exact.
//! - **an arc involved**: d(t) = |r(t)| is not monotone and not convex, so it is minimised by
//!   branch and bound with proven lower bounds on every interval [a, b] (w = b − a):
//!   1. Lipschitz: |d'| ≤ L = |p1'| + |p2'| (V for a UAV, R·ω on an arc), so
//!      d ≥ (d(a) + d(b) − L·w) / 2 on [a, b];
//!   2. curvature: g = d² has g'' = 2(|r'|² + r·r'') ≤ M = 2(L² + A·D), with A = Σ R·ω² the
//!      accelerations and D = (d(a) + d(b) + L·w)/2 ≥ |r| on [a, b]; a C² function with
//!      |g''| ≤ M lies above its chord minus M·w²/8, so g ≥ min(g(a), g(b)) − M·w²/8.
//!
//!   The interval of least bound is split until the best value found is within the
//!   tolerance of the least bound (which is then a lower bound of the true minimum): the
//!   result carries both, `distance` (attained at `time`) and `lower` ≤ the true minimum.
//!
//! [`first_inside`] decides, with the same bounds, whether two pieces ever come closer than a
//! radius, and when first.

// `!(x > 0.0)` is deliberate: unlike `x <= 0.0` it is also true for NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use glam::DVec2;

use crate::geom::angle::sin_cos;
use crate::path::{Path, Segment};

/// The most intervals a branch-and-bound search splits; past it the result is still proven
/// (`lower` is a true lower bound) but looser than asked.
pub const MAX_SPLITS: usize = 20_000;

/// The least tolerance (m) a branch-and-bound search takes: a smaller one asked is raised to it.
pub(crate) const MIN_TOL: f64 = 1e-12;

/// How a point moves during a [`Piece`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Motion {
    /// p(t) = `p0` + `v`·(t − t0).
    Linear {
        /// Position at t0.
        p0: DVec2,
        /// Velocity (m/s).
        v: DVec2,
    },
    /// p(t) = `center` + `radius`·(cos θ, sin θ), θ = `angle0` + `omega`·(t − t0).
    Circular {
        /// Centre of the circle.
        center: DVec2,
        /// Radius (m), > 0.
        radius: f64,
        /// Polar angle at t0.
        angle0: f64,
        /// Signed angular rate (rad/s; positive counter-clockwise).
        omega: f64,
    },
}

/// A point moving by `motion` during the time interval [`t0`, `t1`] (t1 may be +∞).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Piece {
    /// How it moves.
    pub motion: Motion,
    /// Start time (s).
    pub t0: f64,
    /// End time (s), ≥ t0.
    pub t1: f64,
}

impl Piece {
    /// A point at `p` at time 0 moving with velocity `v` for all t ≥ 0 (a moving obstacle's
    /// centre p0 + v·t).
    pub fn linear_from_zero(p: DVec2, v: DVec2) -> Self {
        Piece {
            motion: Motion::Linear { p0: p, v },
            t0: 0.0,
            t1: f64::INFINITY,
        }
    }

    /// The UAV flying `seg` at `speed` (> 0), entering it at time `t0`.
    pub fn of_segment(seg: &Segment, t0: f64, speed: f64) -> Self {
        let t1 = t0 + seg.length() / speed;
        let motion = match seg {
            Segment::Line(l) => {
                let len = l.length();
                let v = if len > 0.0 {
                    (l.end - l.start) * (speed / len)
                } else {
                    DVec2::ZERO
                };
                Motion::Linear { p0: l.start, v }
            }
            Segment::Arc(a) => Motion::Circular {
                center: a.center,
                radius: a.radius,
                angle0: a.start_angle,
                omega: a.turn.sign() * speed / a.radius,
            },
        };
        Piece { motion, t0, t1 }
    }

    /// Position at time `t` (not clamped to the interval).
    #[inline]
    pub fn at(&self, t: f64) -> DVec2 {
        let tau = t - self.t0;
        match self.motion {
            Motion::Linear { p0, v } => p0 + v * tau,
            Motion::Circular {
                center,
                radius,
                angle0,
                omega,
            } => {
                let (s, c) = sin_cos(angle0 + omega * tau);
                center + radius * DVec2::new(c, s)
            }
        }
    }

    /// |p'|: the speed.
    #[inline]
    fn speed(&self) -> f64 {
        match self.motion {
            Motion::Linear { v, .. } => v.length(),
            Motion::Circular { radius, omega, .. } => radius * omega.abs(),
        }
    }

    /// |p''|: R·ω² on a circle, 0 on a line.
    #[inline]
    fn accel(&self) -> f64 {
        match self.motion {
            Motion::Linear { .. } => 0.0,
            Motion::Circular { radius, omega, .. } => radius * omega * omega,
        }
    }

    /// The velocity, for a linear piece.
    #[inline]
    fn velocity(&self) -> Option<DVec2> {
        match self.motion {
            Motion::Linear { v, .. } => Some(v),
            Motion::Circular { .. } => None,
        }
    }

    /// A disc containing every position during [a, b] (a ≤ b finite, within the interval).
    pub fn bounds(&self, a: f64, b: f64) -> (DVec2, f64) {
        match self.motion {
            Motion::Linear { .. } => {
                let (p, q) = (self.at(a), self.at(b));
                ((p + q) * 0.5, (q - p).length() * 0.5)
            }
            Motion::Circular {
                center,
                radius,
                omega,
                ..
            } => {
                let sweep = (omega * (b - a)).abs();
                if sweep >= std::f64::consts::PI {
                    (center, radius)
                } else {
                    // An arc of less than π projects onto its chord and lies within the sagitta
                    // of it: every point is within √(half² + sag²) ≤ half + sag of the chord's
                    // midpoint.
                    let (s, c) = sin_cos(0.5 * sweep);
                    let half = radius * s;
                    let sag = radius * (1.0 - c);
                    let (p, q) = (self.at(a), self.at(b));
                    ((p + q) * 0.5, half + sag)
                }
            }
        }
    }
}

/// The pieces of `path` flown at `speed` from time `t_start`, one per segment.
pub fn pieces(path: &Path, speed: f64, t_start: f64) -> Vec<Piece> {
    let mut t = t_start;
    path.segments()
        .iter()
        .map(|seg| {
            let p = Piece::of_segment(seg, t, speed);
            t = p.t1;
            p
        })
        .collect()
}

/// The time to fly `path` at `speed`: length / speed.
pub fn duration(path: &Path, speed: f64) -> f64 {
    path.length() / speed
}

/// The closest approach of two moving points.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Approach {
    /// When (s).
    pub time: f64,
    /// The distance then (m): attained, so an upper bound of the minimum.
    pub distance: f64,
    /// A proven lower bound of the minimum distance (m), within the tolerance of `distance`
    /// (equal to it for two linear pieces).
    pub lower: f64,
    /// Where the first point (the UAV) is then.
    pub uav: DVec2,
    /// Where the second point (the other object) is then.
    pub other: DVec2,
}

impl Approach {
    /// The distance minus a safety radius: negative inside the safety circle.
    pub fn clearance(&self, safety_radius: f64) -> f64 {
        self.distance - safety_radius
    }
}

/// The common time interval of two pieces, if it is not empty.
fn common(a: &Piece, b: &Piece) -> Option<(f64, f64)> {
    let (t0, t1) = (a.t0.max(b.t0), a.t1.min(b.t1));
    (t0 <= t1 && t0.is_finite()).then_some((t0, t1))
}

fn approach_at(a: &Piece, b: &Piece, t: f64) -> Approach {
    let (pa, pb) = (a.at(t), b.at(t));
    let d = (pa - pb).length();
    Approach {
        time: t,
        distance: d,
        lower: d,
        uav: pa,
        other: pb,
    }
}

/// Closed form for two linear pieces over [t0, t1]: τ* = clamp(−(r0·w)/|w|², 0, t1 − t0).
fn closest_linear(a: &Piece, b: &Piece, t0: f64, t1: f64, wa: DVec2, wb: DVec2) -> Approach {
    let r0 = a.at(t0) - b.at(t0);
    let w = wa - wb;
    let w2 = w.length_squared();
    let tau = if w2 > 0.0 {
        (-r0.dot(w) / w2).clamp(0.0, t1 - t0)
    } else {
        0.0
    };
    approach_at(a, b, t0 + tau)
}

/// Closed form for two arcs turning at the same rate ω over [t0, t1]: their offset is
/// r(t) = C + Rot(ω(t − t0))·K, with C the centres' offset and K the radii's offset at t0, so
/// |r|² = |C|² + |K|² + 2 C·Rot(θ)K is least where Rot(θ)K points against C; the earliest such
/// time in the interval, or the nearer end. (The branch and bound would refine a distance that
/// is constant, as for two UAVs looping in step, to its split limit.)
fn closest_co_rotating(a: &Piece, b: &Piece, t0: f64, t1: f64) -> Option<Approach> {
    let (
        Motion::Circular {
            center: ca,
            omega: wa,
            ..
        },
        Motion::Circular {
            center: cb,
            omega: wb,
            ..
        },
    ) = (a.motion, b.motion)
    else {
        return None;
    };
    if wa != wb || wa == 0.0 {
        return None;
    }
    let c = ca - cb;
    let k = (a.at(t0) - ca) - (b.at(t0) - cb);
    if c.length_squared() == 0.0 || k.length_squared() == 0.0 {
        // A constant distance (one loop flown in step, or one centre and one phase).
        return Some(approach_at(a, b, t0));
    }
    // Rot(θ*)K against C: θ* = arg(−C) − arg(K), the first such turn in the direction of ω.
    let turn = (-c).to_angle() - k.to_angle();
    let theta = if wa > 0.0 {
        turn.rem_euclid(std::f64::consts::TAU)
    } else {
        -(-turn).rem_euclid(std::f64::consts::TAU)
    };
    let t = t0 + theta / wa;
    let inside = (t > t0 && t < t1).then_some(t);
    [Some(t0), Some(t1), inside]
        .into_iter()
        .flatten()
        .map(|t| approach_at(a, b, t))
        .reduce(|x, y| {
            if y.distance < x.distance || (y.distance == x.distance && y.time < x.time) {
                y
            } else {
                x
            }
        })
}

#[derive(Clone, Copy)]
struct Interval {
    a: f64,
    b: f64,
    da: f64,
    db: f64,
    lb: f64,
}

impl PartialEq for Interval {
    fn eq(&self, o: &Self) -> bool {
        self.cmp(o) == Ordering::Equal
    }
}
impl Eq for Interval {}
impl PartialOrd for Interval {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Interval {
    fn cmp(&self, o: &Self) -> Ordering {
        // Min-heap on the lower bound; ties to the earlier interval.
        o.lb.total_cmp(&self.lb).then(o.a.total_cmp(&self.a))
    }
}

/// The proven lower bound of d on [a, b] from d(a), d(b) (see the module docs).
#[inline]
fn lower_bound(da: f64, db: f64, w: f64, l: f64, acc: f64) -> f64 {
    let lip = 0.5 * (da + db - l * w);
    let dmax = 0.5 * (da + db + l * w);
    let m = 2.0 * (l * l + acc * dmax);
    let g = da.min(db).powi(2) - m * w * w / 8.0;
    lip.max(if g > 0.0 { g.sqrt() } else { 0.0 }).max(0.0)
}

struct Bb<'p> {
    a: &'p Piece,
    b: &'p Piece,
    l: f64,
    acc: f64,
}

impl Bb<'_> {
    fn d(&self, t: f64) -> f64 {
        (self.a.at(t) - self.b.at(t)).length()
    }
    fn interval(&self, a: f64, b: f64, da: f64, db: f64) -> Interval {
        Interval {
            a,
            b,
            da,
            db,
            lb: lower_bound(da, db, b - a, self.l, self.acc),
        }
    }
}

/// The closest approach of pieces `a` (the UAV) and `b` over their common time interval, to
/// within `tol` (m, > 0) where an arc is involved; `None` if they do not overlap in time.
pub fn closest(a: &Piece, b: &Piece, tol: f64) -> Option<Approach> {
    let (t0, t1) = common(a, b)?;
    if let (Some(wa), Some(wb)) = (a.velocity(), b.velocity()) {
        return Some(closest_linear(a, b, t0, t1, wa, wb));
    }
    if !t1.is_finite() {
        return None;
    }
    if let Some(out) = closest_co_rotating(a, b, t0, t1) {
        return Some(out);
    }
    let bb = Bb {
        a,
        b,
        l: a.speed() + b.speed(),
        acc: a.accel() + b.accel(),
    };
    let tol = tol.max(MIN_TOL);
    let (d0, d1) = (bb.d(t0), bb.d(t1));
    let (mut best_t, mut best) = if d1 < d0 { (t1, d1) } else { (t0, d0) };
    let mut heap = BinaryHeap::new();
    heap.push(bb.interval(t0, t1, d0, d1));
    // Bounds of intervals too small to split, which leave the heap unrefined.
    let mut floor = f64::INFINITY;
    let mut lower = best;
    let mut splits = 0;
    while let Some(iv) = heap.pop() {
        // The heap's least bound is below every interval still open, and intervals dropped
        // had bounds ≥ best: the true minimum is ≥ min(that, best, floor).
        lower = iv.lb.min(best).min(floor);
        if best - iv.lb <= tol || splits >= MAX_SPLITS {
            break;
        }
        splits += 1;
        let m = 0.5 * (iv.a + iv.b);
        if !(m > iv.a && m < iv.b) {
            floor = floor.min(iv.lb);
            continue;
        }
        let dm = bb.d(m);
        if dm < best {
            best = dm;
            best_t = m;
        }
        for half in [
            bb.interval(iv.a, m, iv.da, dm),
            bb.interval(m, iv.b, dm, iv.db),
        ] {
            if half.lb < best {
                heap.push(half);
            }
        }
        lower = best.min(floor);
    }
    let mut out = approach_at(a, b, best_t);
    out.lower = lower.clamp(0.0, out.distance);
    Some(out)
}

/// The first time in the common interval of `a` and `b` at which they are closer than
/// `radius`, to within `tol` (m) of distance: `Some(t)` with d(t) < radius, or `None` when
/// d ≥ radius − tol is proven on the whole interval. When the search runs out of splits
/// ([`MAX_SPLITS`]) undecided, it answers `Some` (a conflict is assumed, never missed).
pub fn first_inside(a: &Piece, b: &Piece, radius: f64, tol: f64) -> Option<f64> {
    let (t0, t1) = common(a, b)?;
    if !(radius > 0.0) {
        return None;
    }
    if let (Some(wa), Some(wb)) = (a.velocity(), b.velocity()) {
        // |r0 + w τ|² < R²: the earlier root of the quadratic, clamped to the interval.
        let r0 = a.at(t0) - b.at(t0);
        let w = wa - wb;
        let (qa, qb, qc) = (
            w.length_squared(),
            r0.dot(w),
            r0.length_squared() - radius * radius,
        );
        if qc < 0.0 {
            return Some(t0);
        }
        if !(qa > 0.0) || qb >= 0.0 {
            return None;
        }
        let disc = qb * qb - qa * qc;
        if !(disc > 0.0) {
            return None;
        }
        let tau = (-qb - disc.sqrt()) / qa;
        return (t0 + tau <= t1).then_some(t0 + tau);
    }
    if !t1.is_finite() {
        return None;
    }
    let bb = Bb {
        a,
        b,
        l: a.speed() + b.speed(),
        acc: a.accel() + b.accel(),
    };
    let tol = tol.max(MIN_TOL);
    // Depth first, earliest half first: the first interval with a point inside gives the
    // first time (to the resolution at which its left neighbours were proven clear).
    let mut stack = vec![bb.interval(t0, t1, bb.d(t0), bb.d(t1))];
    let mut splits = 0;
    while let Some(iv) = stack.pop() {
        if iv.da < radius {
            return Some(iv.a);
        }
        if iv.lb >= radius - tol {
            continue;
        }
        if iv.db < radius && iv.b - iv.a <= tol / bb.l.max(1e-300) {
            return Some(iv.b);
        }
        splits += 1;
        let m = 0.5 * (iv.a + iv.b);
        if splits > MAX_SPLITS || !(m > iv.a && m < iv.b) {
            return Some(iv.a);
        }
        let dm = bb.d(m);
        stack.push(bb.interval(m, iv.b, dm, iv.db));
        stack.push(bb.interval(iv.a, m, iv.da, dm));
    }
    None
}

/// A quick proven lower bound of the distance between `a` and `b` over their common time
/// interval, from discs holding each one's positions then; `None` if they do not overlap in
/// time or the interval is unbounded.
pub fn quick_lower(a: &Piece, b: &Piece) -> Option<f64> {
    let (t0, t1) = common(a, b)?;
    if !t1.is_finite() {
        // Only a finite piece against an unbounded linear one: bound a, track b exactly.
        return None;
    }
    Some(disc_gap(a.bounds(t0, t1), b.bounds(t0, t1)))
}

/// The gap between two discs (centre, radius), 0 where they overlap.
#[inline]
fn disc_gap((ca, ra): (DVec2, f64), (cb, rb): (DVec2, f64)) -> f64 {
    ((ca - cb).length() - ra - rb).max(0.0)
}

/// The disc holding `a` over its whole interval ([`Piece::bounds`]), for [`quick_lower_own`];
/// `None` where the interval is unbounded or empty.
pub(crate) fn own_disc(a: &Piece) -> Option<(DVec2, f64)> {
    (a.t0 <= a.t1 && a.t0.is_finite() && a.t1.is_finite()).then(|| a.bounds(a.t0, a.t1))
}

/// [`quick_lower`] given `own` = [`own_disc`]`(a)`: where `b` lasts over all of `a`'s interval
/// (a moving obstacle), the same value without bounding `a` again for every `b`.
#[inline]
pub(crate) fn quick_lower_own(a: &Piece, own: Option<(DVec2, f64)>, b: &Piece) -> Option<f64> {
    match own {
        Some(disc) if b.t0 <= a.t0 && a.t1 <= b.t1 => Some(disc_gap(disc, b.bounds(a.t0, a.t1))),
        _ => quick_lower(a, b),
    }
}
