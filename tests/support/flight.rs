//! An independent reading of paths for the tests: positions and headings evaluated from the
//! segments' own numbers (not the library's `Path` methods), and a flight at constant speed.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use glam::DVec2;
use veer::path::{Path, Segment};

/// Start position and heading of a segment, and its end, from its own numbers.
pub fn ends(seg: &Segment) -> ((DVec2, f64), (DVec2, f64)) {
    match seg {
        Segment::Arc(a) => {
            let s = a.turn.sign();
            let at = |ang: f64| a.center + a.radius * DVec2::new(ang.cos(), ang.sin());
            let a1 = a.start_angle + s * a.sweep;
            (
                (at(a.start_angle), a.start_angle + s * FRAC_PI_2),
                (at(a1), a1 + s * FRAC_PI_2),
            )
        }
        Segment::Line(l) => {
            let d = l.end - l.start;
            let h = d.y.atan2(d.x);
            ((l.start, h), (l.end, h))
        }
    }
}

/// The position after arc length `u` into a segment.
pub fn point(seg: &Segment, u: f64) -> DVec2 {
    match seg {
        Segment::Arc(a) => {
            let ang = a.start_angle + a.turn.sign() * u / a.radius;
            a.center + a.radius * DVec2::new(ang.cos(), ang.sin())
        }
        Segment::Line(l) => {
            let len = (l.end - l.start).length();
            if len > 0.0 {
                l.start + (l.end - l.start) * (u / len)
            } else {
                l.start
            }
        }
    }
}

/// A segment's length from its own numbers.
pub fn seg_len(seg: &Segment) -> f64 {
    match seg {
        Segment::Arc(a) => a.radius * a.sweep,
        Segment::Line(l) => (l.end - l.start).length(),
    }
}

/// `a − b` wrapped into [−π, π).
pub fn angle_diff(a: f64, b: f64) -> f64 {
    (a - b + PI).rem_euclid(TAU) - PI
}

/// Where a UAV flying `path` at `speed` is at `t` (`None` before 0 or after arriving).
pub fn position(path: &Path, speed: f64, t: f64) -> Option<DVec2> {
    let total: f64 = path.segments().iter().map(seg_len).sum();
    // Rounding may put speed × T a few units in the last place past the end.
    let s = speed * t;
    if !(0.0..=total * (1.0 + 1e-12)).contains(&s) {
        return None;
    }
    let mut rest = s;
    for seg in path.segments() {
        let len = seg_len(seg);
        if rest <= len {
            return Some(point(seg, rest));
        }
        rest -= len;
    }
    path.segments().last().map(|seg| point(seg, seg_len(seg)))
}

/// Panics unless `path` is flyable with turn radius `rho` from `from` to `to` (position and
/// heading, within `tol`): every segment starts where the one before ends, with its heading
/// (G1), and no arc is tighter than ρ. `what` names it in the message.
pub fn assert_flyable(
    path: &Path,
    from: (DVec2, f64),
    to: (DVec2, f64),
    rho: f64,
    tol: f64,
    what: &str,
) {
    let mut at = from;
    for (k, seg) in path.segments().iter().enumerate() {
        let (a, b) = ends(seg);
        assert!(
            a.0.distance(at.0) <= tol,
            "{what}: a gap of {} before segment {k}",
            a.0.distance(at.0)
        );
        if seg_len(seg) > 1e-9 {
            assert!(
                angle_diff(a.1, at.1).abs() <= tol,
                "{what}: a kink before segment {k}"
            );
            at = b;
        } else {
            at.0 = b.0;
        }
        if let Segment::Arc(arc) = seg {
            assert!(
                arc.radius >= rho * (1.0 - 1e-12),
                "{what}: an arc of radius {}",
                arc.radius
            );
        }
    }
    assert!(
        at.0.distance(to.0) <= tol,
        "{what}: misses the end by {}",
        at.0.distance(to.0)
    );
    assert!(
        angle_diff(at.1, to.1).abs() <= tol,
        "{what}: ends at the wrong heading"
    );
}
