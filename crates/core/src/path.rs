//! The path model: [`Segment`]s ([`Arc`] or [`Line`]) joined into a [`Path`].
//!
//! A path is a start pose and a sequence of segments, each starting where the previous one ends
//! with the same heading (G1 continuity). Arc length s runs from 0 at the start to
//! [`Path::length`] at the end.

use std::f64::consts::{FRAC_PI_2, TAU};

use glam::DVec2;

use crate::geom::GeomError;
use crate::geom::{angle, Circle, Pose, Turn};

/// The most poses [`Path::sample`] returns, so that a tiny step cannot exhaust memory.
pub const MAX_SAMPLES: usize = 10_000_000;

/// An arc of a circle flown in direction `turn`, from polar angle `start_angle` through
/// `sweep` radians.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Arc {
    /// Centre of the circle.
    pub center: DVec2,
    /// Radius (metres), > 0.
    pub radius: f64,
    /// Direction of travel.
    pub turn: Turn,
    /// Polar angle of the start point about the centre (radians from +x).
    pub start_angle: f64,
    /// Angle turned through, ≥ 0 (radians); the direction is `turn`'s.
    pub sweep: f64,
}

impl Arc {
    /// The arc a vehicle at `start` flies turning `turn` on radius `radius` through `sweep`.
    pub fn from_pose(start: &Pose, radius: f64, turn: Turn, sweep: f64) -> Self {
        Self::from_pose_along(start, start.direction(), radius, turn, sweep)
    }

    /// [`Arc::from_pose`] given `start`'s [`Pose::direction`], `dir` (made once where a line
    /// ends and an arc begins at the same pose: the same bits, one sine and cosine fewer).
    #[inline]
    pub(crate) fn from_pose_along(
        start: &Pose,
        dir: DVec2,
        radius: f64,
        turn: Turn,
        sweep: f64,
    ) -> Self {
        let center = start.position + turn.sign() * radius * dir.perp();
        Arc {
            center,
            radius,
            turn,
            start_angle: start.heading - turn.sign() * FRAC_PI_2,
            sweep,
        }
    }

    /// Length: r · sweep.
    #[inline]
    pub fn length(&self) -> f64 {
        self.radius * self.sweep
    }

    /// How many whole turns (2π each, to a relative 10⁻⁹) the arc sweeps: the loops it flies
    /// beyond what a turn to the same heading needs.
    pub fn whole_loops(&self) -> u32 {
        (self.sweep / std::f64::consts::TAU + 1e-9).floor() as u32
    }

    /// Signed curvature σ/r (positive turning left).
    #[inline]
    pub fn curvature(&self) -> f64 {
        self.turn.sign() / self.radius
    }

    /// The polar angle after arc length `u` from the start.
    #[inline]
    fn angle_at(&self, u: f64) -> f64 {
        self.start_angle + self.turn.sign() * (u / self.radius)
    }

    /// The pose after arc length `u` (0 ≤ u ≤ length) from the start.
    pub fn pose_at(&self, u: f64) -> Pose {
        let a = self.angle_at(u);
        Pose::new(
            Circle::new(self.center, self.radius).point_at(a),
            angle::wrap_2pi(a + self.turn.sign() * FRAC_PI_2),
        )
    }

    /// The start point.
    pub fn start(&self) -> DVec2 {
        Circle::new(self.center, self.radius).point_at(self.start_angle)
    }

    /// The end point.
    pub fn end(&self) -> DVec2 {
        Circle::new(self.center, self.radius).point_at(self.angle_at(self.length()))
    }

    /// The pose at the start.
    pub fn start_pose(&self) -> Pose {
        self.pose_at(0.0)
    }

    /// The pose at the end.
    pub fn end_pose(&self) -> Pose {
        self.pose_at(self.length())
    }
}

/// A straight segment from `start` to `end`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Line {
    /// Start point.
    pub start: DVec2,
    /// End point.
    pub end: DVec2,
}

impl Line {
    /// The line a vehicle at `start` flies straight ahead for `length`.
    pub fn from_pose(start: &Pose, length: f64) -> Self {
        Self::from_pose_along(start, start.direction(), length)
    }

    /// [`Line::from_pose`] given `start`'s [`Pose::direction`], `dir`.
    #[inline]
    pub(crate) fn from_pose_along(start: &Pose, dir: DVec2, length: f64) -> Self {
        Line {
            start: start.position,
            end: start.position + length * dir,
        }
    }

    /// Length |end − start|.
    #[inline]
    pub fn length(&self) -> f64 {
        (self.end - self.start).length()
    }

    /// Heading of travel, or `None` for a zero-length line (which has none).
    pub fn heading(&self) -> Option<f64> {
        let v = self.end - self.start;
        (v != DVec2::ZERO).then(|| angle::wrap_2pi(v.y.atan2(v.x)))
    }

    /// The point after length `u` from the start.
    pub fn point_at(&self, u: f64) -> DVec2 {
        let len = self.length();
        if len > 0.0 {
            self.start + (self.end - self.start) * (u / len)
        } else {
            self.start
        }
    }
}

/// One piece of a path: a turn at constant radius or a straight line.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Segment {
    /// A turn.
    Arc(Arc),
    /// A straight line.
    Line(Line),
}

impl Segment {
    /// Length (metres).
    pub fn length(&self) -> f64 {
        match self {
            Segment::Arc(a) => a.length(),
            Segment::Line(l) => l.length(),
        }
    }

    /// Signed curvature: σ/r on an arc, 0 on a line.
    pub fn curvature(&self) -> f64 {
        match self {
            Segment::Arc(a) => a.curvature(),
            Segment::Line(_) => 0.0,
        }
    }

    /// The letter of the segment in a path word: `L`, `R` or `S`.
    pub fn letter(&self) -> char {
        match self {
            Segment::Arc(a) => a.turn.letter(),
            Segment::Line(_) => 'S',
        }
    }

    /// The start point.
    pub fn start(&self) -> DVec2 {
        match self {
            Segment::Arc(a) => a.start(),
            Segment::Line(l) => l.start,
        }
    }

    /// The end point.
    pub fn end(&self) -> DVec2 {
        match self {
            Segment::Arc(a) => a.end(),
            Segment::Line(l) => l.end,
        }
    }

    /// The corners (lo, hi) of its axis-aligned bounding box: the end points, and on an arc the
    /// points of its circle at angles 0, π/2, π and 3π/2 that it passes (an arc bulges past its
    /// end points).
    pub fn bounds(&self) -> (DVec2, DVec2) {
        let (a, b) = (self.start(), self.end());
        let (mut lo, mut hi) = (a.min(b), a.max(b));
        if let Segment::Arc(arc) = self {
            let circle = Circle::new(arc.center, arc.radius);
            for k in 0..4 {
                let axis = f64::from(k) * FRAC_PI_2;
                // Angle from the start to this axis point, in the direction of travel.
                let along = ((axis - arc.start_angle) * arc.turn.sign()).rem_euclid(TAU);
                if arc.sweep >= TAU || along <= arc.sweep {
                    let p = circle.point_at(axis);
                    (lo, hi) = (lo.min(p), hi.max(p));
                }
            }
        }
        (lo, hi)
    }

    /// The part between lengths `u0` and `u1` along it (0 ≤ u0 ≤ u1 ≤ its length), cut exactly:
    /// a line's ends moved along it, an arc's start angle and sweep (its centre and radius
    /// kept). The segment itself, bit for bit, when that is all of it.
    pub fn part(&self, u0: f64, u1: f64) -> Segment {
        if u0 <= 0.0 && u1 >= self.length() {
            return *self;
        }
        match self {
            Segment::Line(l) => Segment::Line(Line {
                start: l.point_at(u0),
                end: l.point_at(u1),
            }),
            Segment::Arc(a) => Segment::Arc(Arc {
                start_angle: a.start_angle + a.turn.sign() * u0 / a.radius,
                sweep: (u1 - u0) / a.radius,
                ..*a
            }),
        }
    }

    /// The pose after length `u` along the segment; `heading_in` is the heading on arrival,
    /// used by a zero-length line, which has no heading of its own.
    pub fn pose_at(&self, u: f64, heading_in: f64) -> Pose {
        match self {
            Segment::Arc(a) => a.pose_at(u),
            Segment::Line(l) => Pose::new(l.point_at(u), l.heading().unwrap_or(heading_in)),
        }
    }
}

impl From<Arc> for Segment {
    fn from(a: Arc) -> Self {
        Segment::Arc(a)
    }
}

impl From<Line> for Segment {
    fn from(l: Line) -> Self {
        Segment::Line(l)
    }
}

/// A start pose and the segments flown from it, in order.
///
/// The segments are meant to join with G1 continuity (each starts where and as the previous
/// one ends); [`Path::new`] does not check this, [`Path::join_error`] measures it.
#[derive(Clone, Debug, PartialEq)]
pub struct Path {
    start: Pose,
    segments: Vec<Segment>,
}

impl Path {
    /// A path from `start` through `segments`.
    pub fn new(start: Pose, segments: Vec<Segment>) -> Self {
        Self { start, segments }
    }

    /// The pieces of the path between arc lengths `from` and `to`, in flight order, each with
    /// the arc lengths at which it starts and ends: every segment that overlaps (from, to), cut
    /// to it ([`Segment::part`]), and every zero-length segment within [from, to].
    pub fn pieces(&self, from: f64, to: f64) -> impl Iterator<Item = (f64, f64, Segment)> + '_ {
        let mut s0 = 0.0;
        self.segments.iter().filter_map(move |seg| {
            let len = seg.length();
            let at = s0;
            s0 += len;
            let (a, b) = (from.max(at), to.min(at + len));
            let within = b > a || (len == 0.0 && a == b && from <= at && at <= to);
            within.then(|| (a, b, seg.part(a - at, b - at)))
        })
    }

    /// The part of the path between arc lengths `from` and `to`, as a path: its pieces of
    /// positive length ([`Path::pieces`]), from the pose at `from` (the start itself where
    /// `from` ≤ 0).
    pub fn part(&self, from: f64, to: f64) -> Path {
        let segments = self
            .pieces(from, to)
            .filter(|&(a, b, _)| b > a)
            .map(|(_, _, seg)| seg)
            .collect();
        let start = if from <= 0.0 {
            self.start
        } else {
            self.pose_at(from)
        };
        Path::new(start, segments)
    }

    /// The start pose.
    pub fn start(&self) -> Pose {
        self.start
    }

    /// The segments, in flight order.
    pub fn segments(&self) -> &[Segment] {
        &self.segments
    }

    /// Total length: the sum of the segment lengths.
    pub fn length(&self) -> f64 {
        self.segments.iter().map(Segment::length).sum()
    }

    /// The word: one letter per segment, e.g. `"LSR"` (empty for a path with no segments).
    pub fn word(&self) -> String {
        self.segments.iter().map(Segment::letter).collect()
    }

    /// The segment that contains arc length `s`, the length into it, and the heading on
    /// arrival at it. `s` is clamped to [0, length]; at a join the later segment is chosen
    /// (the last one at the very end).
    fn locate(&self, s: f64) -> Option<(&Segment, f64, f64)> {
        let mut rest = if s > 0.0 { s } else { 0.0 };
        let mut heading = self.start.heading;
        let n = self.segments.len();
        for (i, seg) in self.segments.iter().enumerate() {
            let len = seg.length();
            if rest < len || i + 1 == n {
                return Some((seg, rest.min(len), heading));
            }
            rest -= len;
            heading = seg.pose_at(len, heading).heading;
        }
        None
    }

    /// The pose at arc length `s` from the start (clamped to [0, length]).
    pub fn pose_at(&self, s: f64) -> Pose {
        match self.locate(s) {
            Some((seg, u, heading)) => seg.pose_at(u, heading),
            None => self.start,
        }
    }

    /// The signed curvature at arc length `s` (σ/r on arcs, 0 on lines and on an empty path);
    /// at a join, the curvature of the later segment.
    pub fn curvature_at(&self, s: f64) -> f64 {
        self.locate(s).map_or(0.0, |(seg, _, _)| seg.curvature())
    }

    /// The point of the path nearest `p`: its arc length from the start and its distance, or
    /// `None` for an empty path or a non-finite `p`. Exact per segment: a line's foot of the
    /// perpendicular, clamped to it; an arc's radial projection where it lies within the sweep,
    /// else the nearer end.
    pub fn closest(&self, p: DVec2) -> Option<(f64, f64)> {
        if !p.is_finite() {
            return None;
        }
        let mut best: Option<(f64, f64)> = None;
        let mut s0 = 0.0;
        for seg in &self.segments {
            let len = seg.length();
            let u = match seg {
                Segment::Line(l) if len > 0.0 => {
                    ((p - l.start).dot(l.end - l.start) / len).clamp(0.0, len)
                }
                Segment::Line(_) => 0.0,
                Segment::Arc(a) => {
                    let d = p - a.center;
                    // Angle turned from the start to p's direction, in the turn's sense.
                    let phi = ((d.y.atan2(d.x) - a.start_angle) * a.turn.sign()).rem_euclid(TAU);
                    if phi <= a.sweep || d == DVec2::ZERO {
                        phi.min(a.sweep) * a.radius
                    } else if p.distance(a.start()) <= p.distance(a.end()) {
                        0.0
                    } else {
                        len
                    }
                }
            };
            let at = match seg {
                Segment::Line(l) => l.point_at(u),
                Segment::Arc(a) => a.pose_at(u).position,
            };
            let d = p.distance(at);
            if best.is_none_or(|(_, bd)| d < bd) {
                best = Some((s0 + u, d));
            }
            s0 += len;
        }
        best
    }

    /// The pose at the end.
    pub fn end_pose(&self) -> Pose {
        let mut pose = self.start;
        for seg in &self.segments {
            pose = seg.pose_at(seg.length(), pose.heading);
        }
        pose
    }

    /// Poses at arc lengths 0, step, 2·step, … and at the end (always included).
    ///
    /// Errors if `step` is not a positive finite number or would give more than
    /// [`MAX_SAMPLES`] poses.
    pub fn sample(&self, step: f64) -> Result<Vec<Pose>, GeomError> {
        if !step.is_finite() {
            return Err(GeomError::NonFinite {
                name: "step",
                part: "value",
                value: step,
            });
        }
        if step <= 0.0 {
            return Err(GeomError::NotPositive {
                name: "step",
                value: step,
            });
        }
        let length = self.length();
        let count = (length / step).floor();
        if count >= MAX_SAMPLES as f64 {
            return Err(GeomError::TooManySamples {
                step,
                length,
                max: MAX_SAMPLES,
            });
        }
        let count = count as usize;
        let mut out = Vec::with_capacity(count + 2);
        out.extend((0..=count).map(|i| self.pose_at(i as f64 * step)));
        if (count as f64) * step < length {
            out.push(self.end_pose());
        }
        Ok(out)
    }

    /// The largest gap in position between the end of one segment and the start of the next
    /// (and between the start pose and the first segment): 0 for an exactly joined path.
    pub fn join_error(&self) -> f64 {
        let mut prev = self.start.position;
        let mut worst: f64 = 0.0;
        for seg in &self.segments {
            worst = worst.max((seg.start() - prev).length());
            prev = seg.end();
        }
        worst
    }
}
