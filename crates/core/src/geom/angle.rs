//! Angle reduction, with the snapping that keeps Dubins paths free of spurious full loops.

use std::f64::consts::{PI, TAU};

/// Turns closer than this to a full turn (radians) are taken to be no turn at all.
///
/// A turn that should be 0 but comes out of the arithmetic as −1e-16 would otherwise be reduced
/// to 2π − 1e-16: a spurious full loop (AndrewWalker Dubins-Curves#15, pydubins PR #11). OMPL's
/// `DubinsStateSpace` snaps within 5e-7; veer uses a tighter bound so that snapping moves an end
/// point by at most 1e-10·ρ.
pub const LOOP_EPS: f64 = 1e-10;

/// (sin x, cos x), bit for bit `f64::sin_cos`'s: in wasm with feature `wasm-sincos`, libm's
/// `sincos`, whose one argument reduction and kernels are those of the `sin` and `cos` that
/// std calls there one after the other (FreeBSD msun, as in musl); elsewhere std's.
#[inline]
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    #[cfg(all(target_arch = "wasm32", feature = "wasm-sincos"))]
    {
        libm::sincos(x)
    }
    #[cfg(not(all(target_arch = "wasm32", feature = "wasm-sincos")))]
    {
        x.sin_cos()
    }
}

/// Whether [`wrap_2pi`] reduces small angles without `fmod` (feature `fast-wrap`, on but in
/// the app's own wasm, whose bytes go to the first frame: the 32 bytes this takes).
const WRAP_FAST: bool = cfg!(feature = "fast-wrap");

/// `x` reduced to [0, 2π).
///
/// For |x| < 4π without `fmod` (a call natively, a software loop in wasm) and with
/// `rem_euclid`'s results, bit for bit: its remainder x mod 2π is x ± 2π there, exact
/// (Sterbenz), and a negative one gets 2π added.
#[inline]
pub fn wrap_2pi(x: f64) -> f64 {
    let r = if !WRAP_FAST {
        x.rem_euclid(TAU)
    } else if (0.0..TAU).contains(&x) {
        x
    } else if (-TAU < x) & (x < 0.0) {
        x + TAU
    } else if (TAU..2.0 * TAU).contains(&x) {
        x - TAU
    } else if (-2.0 * TAU < x) & (x < -TAU) {
        (x + TAU) + TAU
    } else {
        x.rem_euclid(TAU)
    };
    // rem_euclid may round up to exactly 2π for tiny negative x.
    if r >= TAU {
        0.0
    } else {
        r
    }
}

/// `x` reduced to (−π, π].
#[inline]
pub fn wrap_pi(x: f64) -> f64 {
    let r = wrap_2pi(x);
    if r > PI {
        r - TAU
    } else {
        r
    }
}

/// A turn angle reduced to [0, 2π), with values within [`LOOP_EPS`] of 2π snapped to 0.
///
/// Cheap for |x| < 4π (the range the Dubins formulas produce): no division, no branches.
/// Always inlined with feature `force-inline` (the native builds): at opt-level "z" it would
/// otherwise be a call, twice per Dubins query; the wasm builds leave it to the size-optimising
/// inliner.
#[cfg_attr(feature = "force-inline", inline(always))]
#[cfg_attr(not(feature = "force-inline"), inline)]
pub fn turn_2pi(x: f64) -> f64 {
    let mut r = x;
    if !(-2.0 * TAU..2.0 * TAU).contains(&r) {
        r = r.rem_euclid(TAU);
    }
    // At most two steps of 2π either way, as selects rather than loops (no branches to
    // mispredict on the sign of a random angle).
    r = if r < 0.0 { r + TAU } else { r };
    r = if r < 0.0 { r + TAU } else { r };
    r = if r >= TAU { r - TAU } else { r };
    if r > TAU - LOOP_EPS {
        0.0
    } else {
        r + 0.0 // −0 → +0
    }
}

/// The signed difference `a − b` reduced to (−π, π]: how far apart two headings are.
#[inline]
pub fn diff(a: f64, b: f64) -> f64 {
    wrap_pi(a - b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn turns_near_a_full_turn_snap_to_none() {
        assert_eq!(turn_2pi(-1e-16), 0.0);
        assert_eq!(turn_2pi(TAU - 1e-12), 0.0);
        assert_eq!(turn_2pi(TAU), 0.0);
        assert!((turn_2pi(TAU - 1e-9) - (TAU - 1e-9)).abs() < 1e-15);
        assert!((turn_2pi(-1e-9) - (TAU - 1e-9)).abs() < 1e-15);
        assert!((turn_2pi(100.0) - 100f64.rem_euclid(TAU)).abs() < 1e-12);
        assert_eq!(turn_2pi(-0.0).to_bits(), 0.0f64.to_bits());
    }

    /// `wrap_2pi` as it was before its fast paths: `rem_euclid`, 2π folded to 0.
    fn wrap_2pi_by_rem_euclid(x: f64) -> f64 {
        let r = x.rem_euclid(TAU);
        if r >= TAU {
            0.0
        } else {
            r
        }
    }

    #[test]
    fn wrap_2pi_equals_rem_euclid_bit_for_bit() {
        // Spread over ±10π by the golden ratio's fractional parts (Weyl's sequence).
        let mut xs: Vec<f64> = (0..200_000)
            .map(|i| (i as f64 * 0.618_033_988_749_894_9).fract() * 20.0 * PI - 10.0 * PI)
            .collect();
        // The edges of each fast path, and a few ulps either side.
        for k in -3..=3 {
            let e = k as f64 * TAU;
            let mut v = e;
            let mut w = e;
            for _ in 0..4 {
                xs.extend([v, w]);
                v = v.next_up();
                w = w.next_down();
            }
        }
        xs.extend([
            0.0,
            -0.0,
            -1e-20,
            1e-300,
            -1e-300,
            f64::NAN,
            f64::INFINITY,
            1e6,
            -1e6,
        ]);
        for x in xs {
            let (a, b) = (wrap_2pi(x), wrap_2pi_by_rem_euclid(x));
            assert!(
                a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()),
                "{x:e}: {a:e} vs {b:e}"
            );
        }
    }

    #[test]
    fn wraps_land_in_their_ranges() {
        for i in -4000..4000 {
            let x = i as f64 * 0.0123;
            assert!((0.0..TAU).contains(&wrap_2pi(x)), "{x}");
            assert!(wrap_pi(x) > -PI && wrap_pi(x) <= PI, "{x}");
            assert!(
                (wrap_2pi(x) - x)
                    .rem_euclid(TAU)
                    .min((x - wrap_2pi(x)).rem_euclid(TAU))
                    < 1e-9
            );
        }
        // rem_euclid rounds this up to exactly 2π, which is not in [0, 2π).
        assert_eq!(wrap_2pi(-1e-20), 0.0);
        assert!((diff(0.1, TAU - 0.1) - 0.2).abs() < 1e-15);
    }
}
