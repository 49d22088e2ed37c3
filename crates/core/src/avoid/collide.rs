//! Analytic hit tests of path segments against safety circles, clearances, and the winding
//! angle of a path about a point (which side of an obstacle a path passes).
//!
//! "Inside" is strict and shrunk by a tolerance: a point p is inside the safety circle (c, R)
//! when |p − c| < R − tol, so a path touching the circle (an arc flown on it, a tangent line) is
//! safe (Tsourdos, White & Shanmugavel 2011, §4.2: the path may touch the safety circle).

use std::f64::consts::TAU;

use glam::DVec2;

use crate::geom::{angle, Circle, Turn};
use crate::path::{Arc, Segment};

/// Where, in arc length from the segment's start, a line a→b is strictly inside circle `c`
/// shrunk by `tol`: `None` if nowhere (a zero-length line is never reported: its point is the
/// end of the neighbouring segments).
///
/// Closest point: with u the unit direction and m = a − c, the foot of the perpendicular is at
/// t* = −m·u and the squared distance there is |m + t*u|²; inside iff that is < R'², and then
/// the chord is t* ± √(R'² − dist²), clamped to [0, |b − a|].
#[inline]
pub fn line_span(a: DVec2, b: DVec2, c: &Circle, tol: f64) -> Option<(f64, f64)> {
    let r = c.radius - tol;
    if !(r > 0.0) {
        return None;
    }
    let d = b - a;
    let len2 = d.length_squared();
    if !(len2 > 0.0) {
        return None;
    }
    let m = a - c.center;
    let len = len2.sqrt();
    let u = d / len;
    let t = -m.dot(u);
    let dist2 = (m + u * t).length_squared();
    let r2 = r * r;
    if dist2 >= r2 {
        return None;
    }
    let half = (r2 - dist2).sqrt();
    let s0 = (t - half).max(0.0);
    let s1 = (t + half).min(len);
    (s0 < s1).then_some((s0, s1))
}

/// The part of a circle (centre `o`, radius `r`) strictly inside another circle `c` shrunk by
/// `tol`: circle–circle intersection.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Blocked {
    /// No point of the circle is inside.
    None,
    /// Every point is inside.
    All,
    /// The open range of polar angles (mid − half, mid + half), 0 < half < π.
    Range {
        /// Polar angle (about `o`) of the direction to `c`'s centre.
        mid: f64,
        /// Half-width of the range.
        half: f64,
    },
}

/// Which polar angles of circle (o, r) lie strictly inside safety circle `c` shrunk by `tol`.
///
/// With d = |c − o| and R' = R − tol, the point at angle φ is at distance² d² + r² − 2dr·cos(φ −
/// ∠(c − o)) from c (law of cosines), so it is inside iff cos(φ − mid) > (d² + r² − R'²)/(2dr).
pub fn blocked(o: DVec2, r: f64, c: &Circle, tol: f64) -> Blocked {
    let rr = c.radius - tol;
    if !(rr > 0.0) {
        return Blocked::None;
    }
    let v = c.center - o;
    let d = v.length();
    if d == 0.0 {
        return if r < rr { Blocked::All } else { Blocked::None };
    }
    let cos = (d * d + r * r - rr * rr) / (2.0 * d * r);
    if !(cos < 1.0) {
        Blocked::None
    } else if cos <= -1.0 {
        Blocked::All
    } else {
        Blocked::Range {
            mid: v.y.atan2(v.x),
            half: cos.acos(),
        }
    }
}

/// An arc in counter-clockwise form: it covers polar angles [lo, lo + width].
#[inline]
fn ccw_form(start_angle: f64, sweep: f64, turn: Turn) -> f64 {
    match turn {
        Turn::Left => start_angle,
        Turn::Right => start_angle - sweep,
    }
}

/// Whether the arc of polar angles starting at `start_angle` and turning `sweep` ≥ 0 in
/// direction `turn` meets the open angle range (mid ± half).
#[inline]
pub fn arc_meets_range(start_angle: f64, sweep: f64, turn: Turn, mid: f64, half: f64) -> bool {
    let lo = ccw_form(start_angle, sweep, turn);
    let u = angle::wrap_2pi(mid - half - lo);
    u < sweep || u + 2.0 * half > TAU
}

/// The arc-length spans (from the arc's start, in flight order) where `arc` is strictly inside
/// `c` shrunk by `tol`: circle–circle intersection, then the overlap of the inside range with
/// the arc's sweep. At most two spans (an arc of nearly a full turn can enter a circle at both
/// ends).
pub fn arc_spans(arc: &Arc, c: &Circle, tol: f64) -> ([(f64, f64); 2], usize) {
    let mut out = [(0.0, 0.0); 2];
    let mut n = 0;
    let w = arc.sweep;
    let (mid, half) = match blocked(arc.center, arc.radius, c, tol) {
        Blocked::None => return (out, 0),
        Blocked::All => {
            if w > 0.0 {
                out[0] = (0.0, arc.length());
                return (out, 1);
            }
            return (out, 0);
        }
        Blocked::Range { mid, half } => (mid, half),
    };
    let lo = ccw_form(arc.start_angle, w, arc.turn);
    let u = angle::wrap_2pi(mid - half - lo);
    // The inside range in arc-relative ccw angles: (u, u + 2h) and its copy shifted by −2π.
    let mut pieces = [(0.0, 0.0); 2];
    let mut k = 0;
    for (a, b) in [(u, u + 2.0 * half), (u - TAU, u + 2.0 * half - TAU)] {
        let (a, b) = (a.max(0.0), b.min(w));
        if a < b {
            pieces[k] = (a, b);
            k += 1;
        }
    }
    for &(a, b) in &pieces[..k] {
        let (s0, s1) = match arc.turn {
            Turn::Left => (a, b),
            Turn::Right => (w - b, w - a),
        };
        out[n] = (s0 * arc.radius, s1 * arc.radius);
        n += 1;
    }
    if n == 2 && out[1].0 < out[0].0 {
        out.swap(0, 1);
    }
    (out, n)
}

/// The spans of `seg` strictly inside `c` shrunk by `tol` (arc length from the segment start).
pub fn segment_spans(seg: &Segment, c: &Circle, tol: f64) -> ([(f64, f64); 2], usize) {
    match seg {
        Segment::Line(l) => match line_span(l.start, l.end, c, tol) {
            Some(s) => ([s, (0.0, 0.0)], 1),
            None => ([(0.0, 0.0); 2], 0),
        },
        Segment::Arc(a) => arc_spans(a, c, tol),
    }
}

/// Whether `seg` has any point strictly inside `c` shrunk by `tol`.
#[inline]
pub fn segment_hits(seg: &Segment, c: &Circle, tol: f64) -> bool {
    match seg {
        Segment::Line(l) => line_span(l.start, l.end, c, tol).is_some(),
        Segment::Arc(a) => match blocked(a.center, a.radius, c, tol) {
            Blocked::None => false,
            Blocked::All => a.sweep > 0.0,
            Blocked::Range { mid, half } => {
                arc_meets_range(a.start_angle, a.sweep, a.turn, mid, half)
            }
        },
    }
}

/// The least distance from `p` to the segment.
pub fn distance_to_segment(seg: &Segment, p: DVec2) -> f64 {
    match seg {
        Segment::Line(l) => {
            let d = l.end - l.start;
            let len2 = d.length_squared();
            let t = if len2 > 0.0 {
                ((p - l.start).dot(d) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            (l.start + d * t - p).length()
        }
        Segment::Arc(a) => {
            // The nearest point of the full circle is at p's polar angle; it is on the arc if
            // that angle lies in the sweep, else the nearest point is an end.
            let v = p - a.center;
            let d = v.length();
            let lo = ccw_form(a.start_angle, a.sweep, a.turn);
            if d > 0.0 && angle::wrap_2pi(v.y.atan2(v.x) - lo) <= a.sweep {
                (d - a.radius).abs()
            } else if d == 0.0 {
                a.radius
            } else {
                (a.start() - p).length().min((a.end() - p).length())
            }
        }
    }
}

/// The signed angle a → b as seen from `c`, in (−π, π] (the winding of a line segment not
/// through `c`).
#[inline]
pub fn chord_winding(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    let (u, v) = (a - c, b - c);
    u.perp_dot(v).atan2(u.dot(v))
}

/// The total signed angle that the direction from `c` to a point turns through while the point
/// flies `seg` (positive counter-clockwise). Exact for any segment that does not pass through
/// `c`.
///
/// A line turns through its chord angle. An arc's whole turns each turn σ·2π about the points
/// inside its circle (σ its direction) and 0 about those outside; what is left, less than a
/// turn, turns through its chord angle plus 2πσ if `c` lies in the region between it and its
/// chord (the closed curve arc + reversed chord winds once, in the arc's direction, round the
/// points of that region and not at all round the others).
pub fn segment_winding(seg: &Segment, c: DVec2) -> f64 {
    match seg {
        Segment::Line(l) => chord_winding(l.start, l.end, c),
        Segment::Arc(a) => arc_winding(a.center, a.radius, a.turn, a.start_angle, a.sweep, c),
    }
}

/// [`segment_winding`] of the arc on circle (`o`, `r`) flown in direction `turn` from polar
/// angle `start_angle` through `sweep`.
pub fn arc_winding(o: DVec2, r: f64, turn: Turn, start_angle: f64, sweep: f64, c: DVec2) -> f64 {
    if !(sweep > 0.0) {
        return 0.0;
    }
    let sigma = turn.sign();
    let inside = (c - o).length_squared() < r * r;
    let loops = (sweep / TAU).floor();
    let mut total = if inside { sigma * TAU * loops } else { 0.0 };
    if sweep > loops * TAU {
        let circle = Circle::new(o, r);
        let (u, v) = (
            circle.point_at(start_angle) - c,
            circle.point_at(start_angle + sigma * sweep) - c,
        );
        // The chord's angle, and on the same cross product (its sign bit, for ±0 alike) which
        // side of the chord `c` is: the arc bulges to the right of its chord for σ = +1.
        let cross = u.perp_dot(v);
        total += cross.atan2(u.dot(v));
        if inside && (sigma * cross).is_sign_negative() {
            total += sigma * TAU;
        }
    }
    total
}
