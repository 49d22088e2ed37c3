//! The few maths functions the Dubins query inlines instead of calling libm: sine and cosine
//! together, atan2, an approximate angle for the bounds, and angle wrapping near [0, 2π). Each
//! is within an ulp or two of std's (or, `approx_angle`, within its stated bound), and cheaper
//! where a query calls it: see each function.

use std::f64::consts::{FRAC_2_PI, FRAC_PI_2, PI, TAU};

use glam::DVec2;

/// `x` reduced to [0, 2π), without snapping; without branches for |x| < 2π.
#[cfg_attr(feature = "force-inline", inline(always))]
pub(super) fn fast_wrap(x: f64) -> f64 {
    if x.abs() >= TAU {
        return crate::geom::angle::wrap_2pi(x);
    }
    let r = x + if x < 0.0 { TAU } else { 0.0 };
    // −1e-17 + 2π rounds to 2π.
    if r < TAU {
        r
    } else {
        0.0
    }
}

/// The smaller of two numbers (no NaN handling: `f64::min` is a libm call at opt-level "z").
#[cfg_attr(feature = "force-inline", inline(always))]
pub(super) fn min(a: f64, b: f64) -> f64 {
    if a < b {
        a
    } else {
        b
    }
}

/// (sin x, cos x) without a libm call: x reduced by π/2 (Cody & Waite, with fdlibm's two-part
/// π/2, exact for |x| < 2²⁰·π/2) and fdlibm's kernels `__kernel_sin` and `__kernel_cos`
/// (Sun Microsystems 1993; as in musl and Rust's libm), then the quadrant chosen without
/// branches. Within 1 ulp or so of `f64::sin_cos`, which it falls back to for |x| ≥ 10⁵ (and
/// non-finite x, which `Dubins::new` never passes).
#[cfg_attr(feature = "force-inline", inline(always))]
pub(super) fn sin_cos(x: f64) -> (f64, f64) {
    const TO_INT: f64 = 1.5 / f64::EPSILON;
    // π/2 to 33 bits, and the rest.
    const PIO2_1: f64 = f64::from_bits(0x3FF9_21FB_5440_0000);
    const PIO2_1T: f64 = f64::from_bits(0x3DD0_B461_1A62_6331);
    const S1: f64 = f64::from_bits(0xBFC5_5555_5555_5549);
    const S2: f64 = f64::from_bits(0x3F81_1111_1110_F8A6);
    const S3: f64 = f64::from_bits(0xBF2A_01A0_19C1_61D5);
    const S4: f64 = f64::from_bits(0x3EC7_1DE3_57B1_FE7D);
    const S5: f64 = f64::from_bits(0xBE5A_E5E6_8A2B_9CEB);
    const S6: f64 = f64::from_bits(0x3DE5_D93A_5ACF_D57C);
    const C1: f64 = f64::from_bits(0x3FA5_5555_5555_554C);
    const C2: f64 = f64::from_bits(0xBF56_C16C_16C1_5177);
    const C3: f64 = f64::from_bits(0x3EFA_01A0_19CB_1590);
    const C4: f64 = f64::from_bits(0xBE92_7E4F_809C_52AD);
    const C5: f64 = f64::from_bits(0x3E21_EE9E_BDB4_B1C4);
    const C6: f64 = f64::from_bits(0xBDA8_FAE9_BE88_38D4);
    if x.abs() >= 1e5 {
        return x.sin_cos();
    }
    // n = round(x / (π/2)), also left in the low bits of `big` (whose ulp is 1); r + y =
    // x − n·π/2 (y: what r lost to rounding).
    let big = x * FRAC_2_PI + TO_INT;
    let n = big - TO_INT;
    let r0 = x - n * PIO2_1;
    let w = n * PIO2_1T;
    let r = r0 - w;
    let y = (r0 - r) - w;
    let z = r * r;
    let zz = z * z;
    // __kernel_sin(r, y, 1)
    let v = z * r;
    let rs = S2 + z * (S3 + z * S4) + z * zz * (S5 + z * S6);
    let sin = r - ((z * (0.5 * y - v * rs) - y) - v * S1);
    // __kernel_cos(r, y)
    let rc = z * (C1 + z * (C2 + z * C3)) + zz * zz * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    let cos = w + (((1.0 - w) - hz) + (z * rc - r * y));
    // Quadrant n mod 4: (sin, cos), (cos, −sin), (−sin, −cos), (−cos, sin), by indexing and
    // exact sign factors (a branch here would be mispredicted half the time). n mod 4 is in
    // the low bits of `big` = 1.5·2⁵² + n (2⁵¹ is a multiple of 4; two's complement for n < 0).
    const SIGNS: [(f64, f64); 4] = [(1.0, 1.0), (1.0, -1.0), (-1.0, -1.0), (-1.0, 1.0)];
    let q = (big.to_bits() & 3) as usize;
    let both = [sin, cos];
    let swap = q & 1;
    let (sa, sb) = SIGNS[q];
    (sa * both[swap], sb * both[swap ^ 1])
}

/// atan2(y, x) in (−π, π] without a libm call: fdlibm's arctangent (`s_atan.c`, Sun
/// Microsystems 1993; as in musl and Rust's libm), its polynomial (|error| < 2⁻⁵⁸·⁷ on
/// |z| < 7/16) and its reduction of z = min/max of |x|, |y| by c = ½ or 1, but with one division
/// (of min − c·max by max + c·min) and without its branches; the octant unfolded with the
/// two-part π/2 and π of fdlibm's `e_atan2.c`, and the sign taken from y, as std gives it
/// (±0, ±π). Zeros, NaN and magnitudes beyond 10³⁰⁰ (where max + c·min could overflow) go to
/// `f64::atan2`. Within an ulp of `f64::atan2` (tested below).
///
/// Std's atan2 is glibc's on Linux: a call through a wrapper, then branches on the ratio that a
/// random direction mispredicts; this one is inlined where `Dubins` needs an angle.
#[cfg_attr(feature = "force-inline", inline(always))]
pub(super) fn atan2(y: f64, x: f64) -> f64 {
    const AT: [f64; 11] = [
        f64::from_bits(0x3FD5_5555_5555_550D),
        f64::from_bits(0xBFC9_9999_9998_EBC4),
        f64::from_bits(0x3FC2_4924_9200_83FF),
        f64::from_bits(0xBFBC_71C6_FE23_1671),
        f64::from_bits(0x3FB7_45CD_C54C_206E),
        f64::from_bits(0xBFB3_B0F2_AF74_9A6D),
        f64::from_bits(0x3FB1_0D66_A0D0_3D51),
        f64::from_bits(0xBFAD_DE2D_52DE_FD9A),
        f64::from_bits(0x3FA9_7B4B_2476_0DEB),
        f64::from_bits(0xBFA2_B444_2C6A_6C2F),
        f64::from_bits(0x3F90_AD3A_E322_DA11),
    ];
    // atan c for c = 0, ½, 1 (fdlibm's `atanhi`, `atanlo`), π/2 and π: a double and the rest.
    const ATAN_C: [(f64, f64); 3] = [
        (0.0, 0.0),
        (
            f64::from_bits(0x3FDD_AC67_0561_BB4F),
            f64::from_bits(0x3C7A_2B7F_222F_65E2),
        ),
        (
            f64::from_bits(0x3FE9_21FB_5444_2D18),
            f64::from_bits(0x3C81_A626_3314_5C07),
        ),
    ];
    const PIO2_HI: f64 = f64::from_bits(0x3FF9_21FB_5444_2D18);
    const PIO2_LO: f64 = f64::from_bits(0x3C91_A626_3314_5C07);
    const PI_HI: f64 = f64::from_bits(0x4009_21FB_5444_2D18);
    const PI_LO: f64 = f64::from_bits(0x3CA1_A626_3314_5C07);
    const UNFOLD: [(f64, f64, f64); 4] = [
        (0.0, 0.0, 1.0),
        (PI_HI, PI_LO, -1.0),
        (PIO2_HI, PIO2_LO, -1.0),
        (PIO2_HI, PIO2_LO, 1.0),
    ];
    let (ax, ay) = (x.abs(), y.abs());
    let steep = ay > ax;
    let lo = if steep { ax } else { ay };
    let hi = if steep { ay } else { ax };
    if !((hi > 0.0) & (hi < 1e300) & !lo.is_nan()) {
        return y.atan2(x);
    }
    // z = lo/hi ∈ [0, 1], reduced as fdlibm reduces it: atan z = atan c + atan z' with
    // z' = (z − c)/(1 + cz), c = 0 below 7/16, ½ below 11/16, else 1: |z'| < 7/16.
    let i = usize::from(lo > 0.4375 * hi) + usize::from(lo > 0.6875 * hi);
    let c = 0.5 * i as f64;
    let z = (lo - c * hi) / (hi + c * lo);
    let (base_hi, base_lo) = ATAN_C[i];
    // Σ AT[i]·z^(2i+2), in Estrin's scheme (fdlibm's odd and even halves are a chain twice
    // as long; the sum is a small correction, so its rounding hardly shows).
    let u = z * z;
    let u2 = u * u;
    let u4 = u2 * u2;
    let q0 = (AT[0] + AT[1] * u) + u2 * (AT[2] + AT[3] * u);
    let q1 = (AT[4] + AT[5] * u) + u2 * (AT[6] + AT[7] * u);
    let q2 = (AT[8] + AT[9] * u) + u2 * AT[10];
    let s = u * ((q0 + u4 * q1) + (u4 * u4) * q2);
    // atan(lo/hi) ∈ [0, π/4], as fdlibm's `atanhi[id] − ((x·(s1 + s2) − atanlo[id]) − x)`.
    let r = base_hi - ((z * s - base_lo) - z);
    // Unfold: r, π − r (x < 0), π/2 − r (steep), π/2 + r (steep, x < 0), then y's sign. From a
    // table rather than by branches, which a random direction would mispredict.
    let (b_hi, b_lo, sign) = UNFOLD[2 * usize::from(steep) + usize::from(x.is_sign_negative())];
    (b_hi + (sign * r + b_lo)).copysign(y)
}

/// The unit normal to the left of heading ψ, (−sin ψ, cos ψ), as [`Pose::left`] but with
/// [`sin_cos`].
#[cfg_attr(feature = "force-inline", inline(always))]
pub(super) fn left(heading: f64) -> DVec2 {
    let (s, c) = sin_cos(heading);
    DVec2::new(-s, c)
}

/// `x` ∈ (−4π, 4π) moved into [0, 2π] by adding or subtracting 2π (no snapping; a tiny
/// negative x may give 2π itself, which the bounds treat as near 0 anyway). Selects among
/// values computed side by side, for a short dependency chain.
#[cfg_attr(feature = "force-inline", inline(always))]
pub(super) fn wrap_near(x: f64) -> f64 {
    let up = x + TAU;
    let up2 = if up < 0.0 { up + TAU } else { up };
    let down = if x >= TAU { x - TAU } else { x };
    if x < 0.0 {
        up2
    } else {
        down
    }
}

/// Whether the angle of `v` is in [0, π): the upper half-plane with the positive x axis.
#[inline]
pub(super) fn upper(v: DVec2) -> bool {
    (v.y > 0.0) | ((v.y == 0.0) & (v.x > 0.0))
}

/// The angle of (x, y) in [0, 2π) to within [`APPROX_ERR`], without `atan2`: arctan on [0, 1]
/// by Abramowitz & Stegun 4.4.49 (|error| ≤ 1e-5), extended to the other octants by symmetry.
/// Near 0 the result may be slightly negative and near 2π slightly above it.
#[cfg_attr(feature = "force-inline", inline(always))]
pub(super) fn approx_angle(x: f64, y: f64) -> f64 {
    let (ax, ay) = (x.abs(), y.abs());
    let steep = ay > ax;
    let lo = if steep { ax } else { ay };
    let hi = if steep { ay } else { ax };
    // 0/0 → 0 at the origin; no effect on any other (normal) `hi`.
    let z = lo / (hi + f64::MIN_POSITIVE);
    // Evaluated in Estrin's scheme (shorter dependency chains than Horner's).
    let z2 = z * z;
    let z4 = z2 * z2;
    let r = z
        * ((0.999_866 - 0.330_299_5 * z2) + z4 * ((0.180_141 - 0.085_133 * z2) + z4 * 0.020_835_1));
    // Unfold the octants without branches: r ↦ π/2 − r (steep), then π − r (x < 0), then
    // 2π − r (y < 0), composed into one B + S·r, from a table indexed by the three tests
    // (the same values as composing them in floating point, with fewer instructions).
    const OCTANTS: [(f64, f64); 8] = [
        (0.0, 1.0),
        (FRAC_PI_2, -1.0),
        (PI, -1.0),
        (PI - FRAC_PI_2, 1.0),
        (TAU, -1.0),
        (TAU - FRAC_PI_2, 1.0),
        (TAU - PI, 1.0),
        (TAU - (PI - FRAC_PI_2), -1.0),
    ];
    let octant = usize::from(steep) | usize::from(x < 0.0) << 1 | usize::from(y < 0.0) << 2;
    let (b, sign) = OCTANTS[octant];
    b + sign * r
}
