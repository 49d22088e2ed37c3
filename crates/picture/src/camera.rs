//! The camera: world metres ↔ screen pixels, pan, zoom about a point, fit to a box.
//!
//! World y points up (as in the scenario format); screen y points down, origin at the top-left
//! of the canvas, in *physical* pixels (CSS pixels × device pixel ratio).

use glam::DVec2;

use crate::draw::View;

/// Zoom limits, pixels per metre: from 1 px per 10 km to 10,000 px per metre.
pub const MIN_ZOOM: f64 = 1e-4;
/// See [`MIN_ZOOM`].
pub const MAX_ZOOM: f64 = 1e4;

/// A 2-D camera over a viewport.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// World point at the viewport's centre.
    pub center: DVec2,
    /// Physical pixels per metre.
    pub pixels_per_metre: f64,
    /// Viewport size in physical pixels (each ≥ 1).
    pub viewport_px: [u32; 2],
}

impl Camera {
    /// A camera that shows `[lo, hi]` (world) inside a viewport, leaving `margin_px` on each side.
    pub fn fit(lo: DVec2, hi: DVec2, viewport_px: [u32; 2], margin_px: f64) -> Self {
        let mut c = Camera {
            center: DVec2::ZERO,
            pixels_per_metre: 1.0,
            viewport_px,
        };
        c.fit_to(lo, hi, margin_px);
        c
    }

    /// Re-aims this camera at `[lo, hi]`; a degenerate box keeps a sensible zoom.
    pub fn fit_to(&mut self, lo: DVec2, hi: DVec2, margin_px: f64) {
        let size = self.size();
        let span = (hi - lo).max(DVec2::splat(1e-9));
        let room = (size - DVec2::splat(2.0 * margin_px)).max(DVec2::splat(1.0));
        let zoom = (room / span).min_element();
        self.center = (lo + hi) / 2.0;
        self.pixels_per_metre = if zoom.is_finite() {
            zoom.clamp(MIN_ZOOM, MAX_ZOOM)
        } else {
            1.0
        };
    }

    fn size(&self) -> DVec2 {
        DVec2::new(
            f64::from(self.viewport_px[0].max(1)),
            f64::from(self.viewport_px[1].max(1)),
        )
    }

    /// Screen pixel (physical, y down) of a world point.
    pub fn world_to_screen(&self, p: DVec2) -> DVec2 {
        let d = (p - self.center) * self.pixels_per_metre;
        self.size() / 2.0 + DVec2::new(d.x, -d.y)
    }

    /// World point under a screen pixel; the inverse of [`Self::world_to_screen`].
    pub fn screen_to_world(&self, s: DVec2) -> DVec2 {
        let d = s - self.size() / 2.0;
        self.center + DVec2::new(d.x, -d.y) / self.pixels_per_metre
    }

    /// Moves the picture by `delta_px` screen pixels (a drag).
    pub fn pan_by_screen(&mut self, delta_px: DVec2) {
        self.center -= DVec2::new(delta_px.x, -delta_px.y) / self.pixels_per_metre;
    }

    /// Zooms by `factor` (> 1 zooms in) keeping the world point under `screen` fixed, as wheel and
    /// pinch zoom do; the zoom is clamped to [`MIN_ZOOM`]..=[`MAX_ZOOM`]. Ignores non-finite or
    /// non-positive factors.
    pub fn zoom_about(&mut self, screen: DVec2, factor: f64) {
        if !(factor.is_finite() && factor > 0.0) {
            return;
        }
        let anchor = self.screen_to_world(screen);
        self.pixels_per_metre = (self.pixels_per_metre * factor).clamp(MIN_ZOOM, MAX_ZOOM);
        // Put `anchor` back under `screen`.
        let moved = self.screen_to_world(screen);
        self.center += anchor - moved;
    }

    /// Follows a new viewport size, keeping centre and zoom.
    pub fn resize(&mut self, viewport_px: [u32; 2]) {
        self.viewport_px = viewport_px.map(|v| v.max(1));
    }

    /// The world rectangle visible on screen: (lower-left, upper-right).
    pub fn visible(&self) -> (DVec2, DVec2) {
        let half = self.size() / 2.0 / self.pixels_per_metre;
        (self.center - half, self.center + half)
    }

    /// What the shaders need.
    pub fn view(&self) -> View {
        View {
            center: self.center.as_vec2().to_array(),
            pixels_per_metre: self.pixels_per_metre as f32,
            viewport_px: self.viewport_px.map(|v| v.max(1)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cam() -> Camera {
        Camera {
            center: DVec2::new(100.0, 50.0),
            pixels_per_metre: 2.0,
            viewport_px: [800, 600],
        }
    }

    fn near(a: DVec2, b: DVec2) -> bool {
        (a - b).length() < 1e-9 * (1.0 + a.length())
    }

    #[test]
    fn the_centre_is_mid_screen_and_world_y_points_up() {
        let c = cam();
        assert!(near(c.world_to_screen(c.center), DVec2::new(400.0, 300.0)));
        // 10 m up in the world is 20 px up (smaller y) on screen.
        assert!(near(
            c.world_to_screen(DVec2::new(100.0, 60.0)),
            DVec2::new(400.0, 280.0)
        ));
        assert!(near(
            c.world_to_screen(DVec2::new(110.0, 50.0)),
            DVec2::new(420.0, 300.0)
        ));
    }

    #[test]
    fn screen_to_world_inverts_world_to_screen() {
        let c = cam();
        for p in [
            DVec2::new(-3.0, 7.5),
            DVec2::new(1e4, -2e3),
            DVec2::new(100.0, 50.0),
        ] {
            assert!(near(c.screen_to_world(c.world_to_screen(p)), p));
        }
    }

    #[test]
    fn zooming_about_a_point_keeps_it_under_the_cursor() {
        let mut c = cam();
        let cursor = DVec2::new(123.0, 456.0);
        let under = c.screen_to_world(cursor);
        c.zoom_about(cursor, 3.0);
        assert!((c.pixels_per_metre - 6.0).abs() < 1e-12);
        assert!(near(c.world_to_screen(under), cursor));
        c.zoom_about(cursor, 0.25);
        assert!(near(c.world_to_screen(under), cursor));
    }

    #[test]
    fn zoom_is_clamped_and_bad_factors_are_ignored() {
        let mut c = cam();
        c.zoom_about(DVec2::ZERO, 1e30);
        assert_eq!(c.pixels_per_metre, MAX_ZOOM);
        c.zoom_about(DVec2::ZERO, 1e-60);
        assert_eq!(c.pixels_per_metre, MIN_ZOOM);
        let before = c;
        for f in [f64::NAN, 0.0, -2.0, f64::INFINITY] {
            c.zoom_about(DVec2::new(5.0, 5.0), f);
        }
        assert_eq!(c, before);
    }

    #[test]
    fn panning_moves_the_picture_with_the_pointer() {
        let mut c = cam();
        let p = DVec2::new(90.0, 40.0);
        let s = c.world_to_screen(p);
        c.pan_by_screen(DVec2::new(30.0, -12.0));
        assert!(near(c.world_to_screen(p), s + DVec2::new(30.0, -12.0)));
    }

    #[test]
    fn fit_shows_the_whole_box_inside_the_margins() {
        let (lo, hi) = (DVec2::new(-10.0, 0.0), DVec2::new(410.0, 120.0));
        let c = Camera::fit(lo, hi, [800, 600], 20.0);
        for corner in [lo, hi, DVec2::new(lo.x, hi.y), DVec2::new(hi.x, lo.y)] {
            let s = c.world_to_screen(corner);
            assert!(s.x >= 20.0 - 1e-9 && s.x <= 780.0 + 1e-9, "{s}");
            assert!(s.y >= 20.0 - 1e-9 && s.y <= 580.0 + 1e-9, "{s}");
        }
        // The wide box fills the width exactly.
        assert!((c.world_to_screen(hi).x - 780.0).abs() < 1e-9);
        // A point or an empty viewport still gives a usable camera.
        let p = Camera::fit(DVec2::ONE, DVec2::ONE, [0, 0], 10.0);
        assert!(p.pixels_per_metre.is_finite() && p.pixels_per_metre > 0.0);
        assert_eq!(p.view().viewport_px, [1, 1]);
    }
}
