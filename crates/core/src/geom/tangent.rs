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
    let (dir, l) = direction(from, to)?;
    let leg = leg_along(from, to, dir, l);
    Some(Tangent {
        start: leg.start,
        end: leg.end,
        heading: dir.y.atan2(dir.x),
        length: l,
    })
}

/// A tangent without its heading: where it leaves and reaches the circles, and its length.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Leg {
    /// Where it leaves the first circle.
    pub start: DVec2,
    /// Where it reaches the second.
    pub end: DVec2,
    /// |end − start|.
    pub length: f64,
}

/// [`tangent`] without the heading, for the avoidance search, which never uses it: the heading's
/// atan2 (a call neither the native nor the wasm build removes) was a fifth of a plan's
/// instructions on the busy sky. The same arithmetic, so the same bits.
pub fn leg(from: &TurnCircle, to: &TurnCircle) -> Option<Leg> {
    let (dir, l) = direction(from, to)?;
    Some(leg_along(from, to, dir, l))
}

/// The tangent's direction, D rotated by −atan2(k, L) and scaled by √(L² + k²) (one atan2
/// fewer than rotating by angles), and its length L; `None` where there is no tangent.
#[inline]
fn direction(from: &TurnCircle, to: &TurnCircle) -> Option<(DVec2, f64)> {
    let d_vec = to.center - from.center;
    let d = d_vec.length();
    let k = to.signed_radius() - from.signed_radius();
    let l2 = (d - k) * (d + k);
    let scale = d + k.abs();
    if scale.is_nan() || scale <= 0.0 || l2 < -TOUCH_EPS * scale * scale {
        return None;
    }
    let l = if l2 > 0.0 { l2.sqrt() } else { 0.0 };
    Some((
        DVec2::new(l * d_vec.x + k * d_vec.y, l * d_vec.y - k * d_vec.x),
        l,
    ))
}

/// The end points of the tangent along `dir` of length `l`.
#[inline]
fn leg_along(from: &TurnCircle, to: &TurnCircle, dir: DVec2, l: f64) -> Leg {
    let n = (dir / dir.length()).perp();
    Leg {
        start: from.center - from.signed_radius() * n,
        end: to.center - to.signed_radius() * n,
        length: l,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Turn;

    /// `leg` is `tangent` less the heading, to the bit: random circle pairs of both turns,
    /// including touching, nested, equal and concentric ones.
    #[test]
    fn leg_matches_tangent() {
        let mut seed = 0x5EED_u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) * 200.0 - 100.0
        };
        let mut pairs = Vec::new();
        for _ in 0..20_000 {
            let a = DVec2::new(next(), next());
            let b = DVec2::new(next(), next()).round() * 0.25;
            let (ra, rb) = (next().abs() + 1e-3, next().abs() + 1e-3);
            pairs.push((a, ra, b, rb));
            // Touching from outside and inside, equal, concentric.
            let d = (b - a).length();
            pairs.push((a, ra, b, (d - ra).abs()));
            pairs.push((a, ra, b, d + ra));
            pairs.push((a, ra, a, ra));
            pairs.push((a, ra, a, rb));
        }
        for (a, ra, b, rb) in pairs {
            for (ta, tb) in [
                (Turn::Left, Turn::Left),
                (Turn::Left, Turn::Right),
                (Turn::Right, Turn::Left),
                (Turn::Right, Turn::Right),
            ] {
                let (from, to) = (TurnCircle::new(a, ra, ta), TurnCircle::new(b, rb, tb));
                let want = tangent(&from, &to).map(|t| Leg {
                    start: t.start,
                    end: t.end,
                    length: t.length,
                });
                let got = leg(&from, &to);
                assert_eq!(
                    got.map(|l| (
                        l.start.to_array().map(f64::to_bits),
                        l.end.to_array().map(f64::to_bits),
                        l.length.to_bits()
                    )),
                    want.map(|l| (
                        l.start.to_array().map(f64::to_bits),
                        l.end.to_array().map(f64::to_bits),
                        l.length.to_bits()
                    )),
                    "{from:?} -> {to:?}"
                );
            }
        }
    }
}
