//! The canvas's backing-store size in physical pixels. The page's ResizeObserver reports it
//! (`App.setCanvasSize`, from `devicePixelContentBoxSize` where the browser has it, so the
//! backing store matches the device pixels exactly); before its first report, and where there
//! is no observer, it is read from the CSS size and the pixel ratio.

use web_sys::HtmlCanvasElement;

/// CSS size of the canvas, the device pixel ratio, and the device-pixel size when observed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CanvasSize {
    pub css: [f64; 2],
    pub pixel_ratio: f64,
    /// Exact device pixels of the content box, from a ResizeObserver.
    pub device_px: Option<[u32; 2]>,
}

impl CanvasSize {
    /// Reads the size now (the first frame's, before any observer has reported).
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
            device_px: None,
        }
    }

    /// A size reported by the page's ResizeObserver; `None` when a number is not usable.
    pub fn observed(css: [f64; 2], device_px: [f64; 2], pixel_ratio: f64) -> Option<Self> {
        let ok = |x: f64| x.is_finite() && x >= 0.0;
        if !(css.iter().chain(&device_px).all(|&x| ok(x))
            && pixel_ratio.is_finite()
            && pixel_ratio > 0.0)
        {
            return None;
        }
        Some(Self {
            css,
            pixel_ratio,
            device_px: Some(device_px.map(|d| d.round().min(f64::from(u32::MAX)) as u32)),
        })
    }

    /// Physical pixels, never 0×0 (a zero-sized surface is invalid).
    pub fn physical(self) -> [u32; 2] {
        self.device_px
            .unwrap_or_else(|| self.css.map(|c| (c * self.pixel_ratio).round() as u32))
            .map(|p| p.max(1))
    }
}
