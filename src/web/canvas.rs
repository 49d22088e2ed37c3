//! The canvas's backing-store size in physical pixels, from its CSS size and the pixel ratio.

use web_sys::HtmlCanvasElement;

/// CSS size of the canvas and the device pixel ratio.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CanvasSize {
    pub css: [f64; 2],
    pub pixel_ratio: f64,
}

impl CanvasSize {
    pub fn read(canvas: &HtmlCanvasElement) -> Self {
        let pixel_ratio = web_sys::window()
            .map(|w| w.device_pixel_ratio())
            .filter(|r| r.is_finite() && *r > 0.0)
            .unwrap_or(1.0);
        Self {
            css: [
                f64::from(canvas.client_width()),
                f64::from(canvas.client_height()),
            ],
            pixel_ratio,
        }
    }

    /// Physical pixels, never 0×0 (a zero-sized surface is invalid).
    pub fn physical(self) -> [u32; 2] {
        self.css
            .map(|c| ((c * self.pixel_ratio).round() as u32).max(1))
    }
}
