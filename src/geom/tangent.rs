//! Tangent lines between two oriented circles: the straight legs of Dubins paths and of the
//! obstacle-avoiding paths built later (Tsourdos, White & Shanmugavel 2011, ch. 4).

use glam::DVec2;

use super::circle::TurnCircle;

/// Relative tolerance on the existence condition d ≥ |k|: circles that touch to within this
/// (times the scale d + |k|) are taken to touch exactly, so that rounding does not make a
/// tangent vanish.
pub const TOUCH_EPS: f64 = 1e-12;

/// A directed tangent segment leaving one oriented circle and joining another, so that a
/// vehicle flying the first circle, this segment and then the second circle never reverses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tangent {
    /// Where the segment leaves the first circle.
    pub start: DVec2,
    /// Where the segment reaches the second circle.
    pub end: DVec2,
    /// Heading of travel along the segment (radians, (−π, π]).
    pub heading: f64,
    /// Length, √(d² − k²) (0 for circles that touch).
    pub length: f64,
}

/// The tangent from oriented circle `from` to oriented circle `to`, if there is one.
///
/// With D = c₂ − c₁, d = |D| and k = σ₂r₂ − σ₁r₁ (σ = +1 left, −1 right), a tangent exists iff
/// d ≥ |k|; it has length L = √(d² − k²), heading θ = ∠D − atan2(k, L), and with
/// N = (−sin θ, cos θ) it leaves at c₁ − σ₁r₁N and arrives at c₂ − σ₂r₂N. Equal directions give
/// the outer tangent, opposite ones the inner (crossing) tangent. Circles that are the same
/// oriented circle (d = 0 = k) have no unique tangent: `None`.
pub fn tangent(from: &TurnCircle, to: &TurnCircle) -> Option<Tangent> {
    let d_vec = to.center - from.center;
    let d = d_vec.length();
    let k = to.signed_radius() - from.signed_radius();
    let l2 = (d - k) * (d + k);
    let scale = d + k.abs();
    if scale.is_nan() || scale <= 0.0 || l2 < -TOUCH_EPS * scale * scale {
        return None;
    }
    let l = if l2 > 0.0 { l2.sqrt() } else { 0.0 };
    // Rotate D by −atan2(k, L): one atan2 instead of two.
    let dir = DVec2::new(l * d_vec.x + k * d_vec.y, l * d_vec.y - k * d_vec.x);
    let heading = dir.y.atan2(dir.x);
    let unit = dir / dir.length();
    let n = unit.perp();
    Some(Tangent {
        start: from.center - from.signed_radius() * n,
        end: to.center - to.signed_radius() * n,
        heading,
        length: l,
    })
}
