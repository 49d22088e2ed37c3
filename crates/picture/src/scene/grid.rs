//! The background grid: lines at a round spacing (1, 2 or 5 × 10ᵏ metres) chosen so that they
//! stay a readable distance apart at any zoom, and where their metre labels go.

use glam::DVec2;

use crate::camera::Camera;

/// Lines closer than this on screen (physical pixels) would clutter the picture.
pub const MIN_SPACING_PX: f64 = 80.0;
/// A bound on lines per axis, whatever the viewport.
pub const MAX_LINES: usize = 200;

/// Where a grid label goes: world position of the line's end on the left or bottom edge.
#[derive(Clone, Debug, PartialEq)]
pub struct GridLabel {
    /// Screen position (physical pixels, y down) at the viewport edge.
    pub screen: DVec2,
    /// The line's coordinate in metres, e.g. "200 m".
    pub text: String,
    /// True for a vertical line (an x value), false for a horizontal one (a y value).
    pub vertical: bool,
}

/// The smallest of 1, 2, 5 × 10ᵏ metres that is at least `min_px` pixels on screen.
pub fn spacing(pixels_per_metre: f64, min_px: f64) -> f64 {
    let raw = min_px / pixels_per_metre;
    let decade = power_of_ten(decade_of(raw));
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * decade)
        .find(|s| *s >= raw * (1.0 - 1e-12))
        .unwrap_or(10.0 * decade)
}

/// The largest k with 10ᵏ ≤ `x` (within ±300; 0 for a value that is not a positive number).
/// Counted, not `log10`, which would bring libm's `log10` and `pow` into the wasm.
fn decade_of(x: f64) -> i32 {
    if !(x.is_finite() && x > 0.0) {
        return 0;
    }
    let mut k = 0;
    while k < 300 && power_of_ten(k + 1) <= x {
        k += 1;
    }
    while k > -300 && power_of_ten(k) > x {
        k -= 1;
    }
    k
}

/// 10ᵏ, correctly rounded for |k| ≤ 22 (exact integers, and 1/10ⁿ rounds once).
fn power_of_ten(k: i32) -> f64 {
    let p = (0..k.unsigned_abs()).fold(1.0, |p, _| p * 10.0);
    if k < 0 {
        1.0 / p
    } else {
        p
    }
}

/// Grid line coordinates visible in `[lo, hi]` at `step` spacing (at most [`MAX_LINES`]).
pub fn lines(lo: f64, hi: f64, step: f64) -> impl Iterator<Item = f64> {
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    let count = (last - first + 1).clamp(0, MAX_LINES as i64);
    (0..count).map(move |i| (first + i) as f64 * step)
}

/// Formats a coordinate for a label: no trailing zeros, no "-0".
pub fn label(value: f64, step: f64) -> String {
    let decimals = (-decade_of(step)).max(0) as usize;
    // Snap to the grid (coordinates are multiples of the step) and drop the sign of zero.
    let v = (value / step).round() * step + 0.0;
    format!("{v:.decimals$} m")
}

/// Labels for the visible lines of `camera`.
pub fn labels(camera: &Camera, step: f64, out: &mut Vec<GridLabel>) {
    let (lo, hi) = camera.visible();
    for x in lines(lo.x, hi.x, step) {
        let s = camera.world_to_screen(DVec2::new(x, lo.y));
        out.push(GridLabel {
            screen: s,
            text: label(x, step),
            vertical: true,
        });
    }
    for y in lines(lo.y, hi.y, step) {
        let s = camera.world_to_screen(DVec2::new(lo.x, y));
        out.push(GridLabel {
            screen: s,
            text: label(y, step),
            vertical: false,
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decades_are_counted_exactly() {
        for (x, k) in [
            (1.0, 0),
            (9.99, 0),
            (10.0, 1),
            (0.1, -1),
            (0.099, -2),
            (2e5, 5),
            (5e-4, -4),
        ] {
            assert_eq!(decade_of(x), k, "{x}");
        }
        assert_eq!(
            [decade_of(0.0), decade_of(f64::NAN), decade_of(-5.0)],
            [0, 0, 0]
        );
        assert_eq!(power_of_ten(-3), 1e-3);
        assert_eq!(power_of_ten(22), 1e22);
    }

    #[test]
    fn spacing_is_the_smallest_round_step_wide_enough() {
        // 2 px/m: 80 px is 40 m → 50 m.
        assert_eq!(spacing(2.0, 80.0), 50.0);
        // 1 px/m: 80 m → 100 m.
        assert_eq!(spacing(1.0, 80.0), 100.0);
        // 8 px/m: 10 m exactly.
        assert_eq!(spacing(8.0, 80.0), 10.0);
        // Zoomed far in: 1000 px/m → 0.08 m → 0.1 m.
        assert!((spacing(1000.0, 80.0) - 0.1).abs() < 1e-15);
        for ppm in [1e-4, 0.37, 3.0, 77.0, 1e4] {
            let s = spacing(ppm, 80.0);
            assert!(
                s * ppm >= 80.0 * (1.0 - 1e-9) && s * ppm < 80.0 * 2.5 + 1e-9,
                "{ppm}: {s}"
            );
        }
    }

    #[test]
    fn lines_cover_the_visible_range_on_multiples_of_the_step() {
        let v: Vec<f64> = lines(-120.0, 260.0, 100.0).collect();
        assert_eq!(v, vec![-100.0, 0.0, 100.0, 200.0]);
        assert_eq!(lines(5.0, 6.0, 10.0).count(), 0);
        assert_eq!(lines(-1e12, 1e12, 1.0).count(), MAX_LINES);
    }

    #[test]
    fn labels_read_as_metres() {
        assert_eq!(label(200.0, 100.0), "200 m");
        assert_eq!(label(-0.0000001, 0.5), "0.0 m");
        assert_eq!(label(-0.0, 100.0), "0 m");
        assert_eq!(label(-300.0000001, 100.0), "-300 m");
        assert_eq!(label(0.25, 0.05), "0.25 m");
    }
}
