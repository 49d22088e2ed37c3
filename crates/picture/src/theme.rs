//! Colours and widths of everything veer draws, in one place.
//!
//! Colours are 8-bit sRGB with straight alpha, as CSS writes them; the renderer converts them
//! to whatever its target expects (see [`Srgba::to_linear`]).

/// An 8-bit sRGB colour with straight (not premultiplied) alpha.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Srgba(pub [u8; 4]);

impl Srgba {
    /// An opaque colour from `0xRRGGBB`.
    pub const fn hex(rgb: u32) -> Self {
        Self([(rgb >> 16) as u8, (rgb >> 8) as u8, rgb as u8, 255])
    }

    /// The same colour with alpha `a`.
    pub const fn with_alpha(self, a: u8) -> Self {
        let [r, g, b, _] = self.0;
        Self([r, g, b, a])
    }

    /// Channels scaled to 0..=1, still sRGB-encoded: what a non-sRGB render target stores as is.
    pub fn to_unorm(self) -> [f32; 4] {
        self.0.map(|c| f32::from(c) / 255.0)
    }

    /// Colour channels decoded to linear light (alpha unchanged): what an `*Srgb` render target
    /// expects, since it encodes on write. IEC 61966-2-1 transfer function.
    pub fn to_linear(self) -> [f32; 4] {
        let [r, g, b, a] = self.to_unorm();
        let decode = |c: f32| {
            if c <= 0.04045 {
                c / 12.92
            } else {
                // x^2.4 as e^(2.4 ln x): `exp` and `ln` are in the wasm already, `powf` not.
                (((f64::from(c) + 0.055) / 1.055).ln() * 2.4).exp() as f32
            }
        };
        [decode(r), decode(g), decode(b), a]
    }

    /// `#rrggbb` (or `#rrggbbaa` when not opaque), for the page and SVG.
    pub fn css(self) -> String {
        let [r, g, b, a] = self.0;
        if a == 255 {
            format!("#{r:02x}{g:02x}{b:02x}")
        } else {
            format!("#{r:02x}{g:02x}{b:02x}{a:02x}")
        }
    }
}

/// The look of a veer picture.
#[derive(Clone, Debug, PartialEq)]
pub struct Theme {
    /// What the picture is drawn on.
    pub background: Srgba,
    /// An obstacle's disc.
    pub obstacle_fill: Srgba,
    /// An obstacle's safety circle.
    pub safety_ring: Srgba,
    /// Width of the safety-circle ring, in CSS pixels.
    pub safety_ring_px: f32,
    /// The start pose.
    pub start: Srgba,
    /// The goal pose (and a route's waypoints).
    pub goal: Srgba,
    /// Radius of a pose marker, in CSS pixels.
    pub pose_marker_px: f32,
    /// The path passing the first obstacle on its left (clockwise round it), and on its right.
    /// Okabe & Ito's blue and vermillion: distinguishable with every common colour-vision
    /// deficiency; the two also differ in line pattern.
    pub left_path: Srgba,
    /// See [`Theme::left_path`].
    pub right_path: Srgba,
    /// The direct Dubins path, ignoring obstacles.
    pub direct_path: Srgba,
    /// Half width of path strokes, in CSS pixels; the chosen path is drawn `chosen_scale` wider.
    pub path_half_width_px: f32,
    /// See [`Theme::path_half_width_px`].
    pub chosen_scale: f32,
    /// The chosen path when it is the direct one (no detour needed).
    pub chosen_direct: Srgba,
    /// Length of a pose glyph, nose to tail, in CSS pixels.
    pub pose_glyph_px: f32,
    /// The grid lines.
    pub grid: Srgba,
    /// Turn circles and tangent points.
    pub construction: Srgba,
    /// Hover and selection rings; the conflict a detour is for.
    pub highlight: Srgba,
    /// Moving obstacles' velocity arrows.
    pub velocity: Srgba,
    /// A UAV in flight at the timeline's time.
    pub uav: Srgba,
    /// Closest-approach marks and the predicted positions (ghosts) there.
    pub approach: Srgba,
    /// Half width of the thin lines (the grid, the construction's circles), in CSS pixels.
    pub thin_half_px: f32,
    /// Half width of the construction the chosen path uses (its turn circles, the arrowheads of
    /// the sense round each obstacle) and of a closest approach the detour is for, in CSS px.
    pub bold_half_px: f32,
    /// Half width of the heading stems, waypoint stems, velocity arrows and other closest
    /// approaches, in CSS pixels.
    pub stem_half_px: f32,
    /// The direct path's width as a fraction of a path's (it is the reference, not the plan).
    pub direct_scale: f32,
    /// Dash patterns (dash, gap) in CSS pixels: the safety circles, the construction's
    /// avoidance circles, the unsafe stretches of the direct path, the closest approaches, and
    /// the right trajectory (which differs from the left in pattern as well as colour, for
    /// readers who cannot tell the colours apart).
    pub safety_dash_px: [f32; 2],
    /// See [`Theme::safety_dash_px`].
    pub construction_dash_px: [f32; 2],
    /// See [`Theme::safety_dash_px`].
    pub unsafe_dash_px: [f32; 2],
    /// See [`Theme::safety_dash_px`].
    pub approach_dash_px: [f32; 2],
    /// See [`Theme::safety_dash_px`].
    pub right_dash_px: [f32; 2],
    /// Radius of a tangent point's dot and of a closest approach's, in CSS pixels.
    pub tangent_dot_px: f32,
    /// See [`Theme::tangent_dot_px`].
    pub approach_dot_px: f32,
    /// Ring width of a knob (heading, velocity, the profile's marker) and of a waypoint, in CSS
    /// pixels.
    pub knob_stroke_px: f32,
    /// Length of a velocity arrow's barbs, in CSS pixels.
    pub arrow_barb_px: f32,
    /// A given waypoint heading's stem in the SVG figure, in waypoint-marker radii (the canvas
    /// draws a knob to drag instead, as for poses).
    pub waypoint_stem: f64,
    /// Alpha of a heading stem and of a closest approach's ghost circle (of 255).
    pub stem_alpha: u8,
    /// See [`Theme::stem_alpha`].
    pub ghost_alpha: u8,
    /// Ring widths round what the pointer is over and round the selection (or the obstacle an
    /// Explain step points at), and the profile marker's, in CSS pixels.
    pub hover_ring_px: f32,
    /// See [`Theme::hover_ring_px`].
    pub selected_ring_px: f32,
    /// See [`Theme::hover_ring_px`].
    pub marker_ring_px: f32,
    /// How far outside what it rings a highlight ring lies, in CSS pixels.
    pub ring_gap_px: f32,
    /// The second, third, … UAV's own colour, in turn (issue 14: a fleet told apart): its
    /// poses, its icon in flight and its paths (left solid, right dashed). The first UAV keeps
    /// the colours above. Okabe & Ito's bluish green, reddish purple, sky blue and orange.
    pub fleet: [Srgba; 4],
}

impl Theme {
    /// Vehicle `k`'s own colour, `None` for the first (which has the colours of each kind).
    pub fn vehicle(&self, k: usize) -> Option<Srgba> {
        k.checked_sub(1).map(|i| self.fleet[i % self.fleet.len()])
    }
}

impl Default for Theme {
    fn default() -> Self {
        Self {
            background: Srgba::hex(0xf7f7f2),
            obstacle_fill: Srgba::hex(0x5b6770),
            safety_ring: Srgba::hex(0xd1495b),
            safety_ring_px: 2.0,
            start: Srgba::hex(0x2a7f62),
            goal: Srgba::hex(0x1d4e89),
            pose_marker_px: 6.0,
            left_path: Srgba::hex(0x0072b2),
            right_path: Srgba::hex(0xd55e00),
            direct_path: Srgba::hex(0x8a8a84),
            path_half_width_px: 1.5,
            chosen_scale: 2.0,
            chosen_direct: Srgba::hex(0x1f2a33),
            pose_glyph_px: 22.0,
            grid: Srgba::hex(0xe4e4dc),
            construction: Srgba::hex(0x9aa5ad),
            highlight: Srgba::hex(0xf0b400),
            velocity: Srgba::hex(0x7a3e9d),
            uav: Srgba::hex(0x202020),
            approach: Srgba::hex(0x7a3e9d),
            thin_half_px: 0.5,
            bold_half_px: 1.25,
            stem_half_px: 0.75,
            direct_scale: 0.75,
            safety_dash_px: [6.0, 4.0],
            construction_dash_px: [5.0, 4.0],
            unsafe_dash_px: [4.0, 4.0],
            approach_dash_px: [3.0, 3.0],
            right_dash_px: [10.0, 5.0],
            tangent_dot_px: 3.0,
            approach_dot_px: 3.5,
            knob_stroke_px: 1.5,
            arrow_barb_px: 9.0,
            waypoint_stem: 2.5,
            stem_alpha: 160,
            ghost_alpha: 150,
            hover_ring_px: 2.0,
            selected_ring_px: 3.0,
            marker_ring_px: 2.0,
            ring_gap_px: 4.0,
            fleet: [
                Srgba::hex(0x009e73),
                Srgba::hex(0xcc79a7),
                Srgba::hex(0x56b4e9),
                Srgba::hex(0xe69f00),
            ],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hex_splits_channels_and_is_opaque() {
        assert_eq!(Srgba::hex(0x123456).0, [0x12, 0x34, 0x56, 0xff]);
        assert_eq!(Srgba::hex(0x123456).css(), "#123456");
        assert_eq!(Srgba::hex(0x123456).with_alpha(0x80).css(), "#12345680");
    }

    #[test]
    fn linear_decoding_matches_the_srgb_standard() {
        // Black and white are fixed points; sRGB 0.5 (128/255) is 0.2158 linear.
        assert_eq!(Srgba([0, 0, 0, 255]).to_linear(), [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(Srgba([255, 255, 255, 7]).to_linear()[..3], [1.0, 1.0, 1.0]);
        let mid = Srgba([128, 128, 128, 255]).to_linear()[0];
        assert!((mid - 0.21586).abs() < 1e-4, "{mid}");
        // Below the knee the curve is linear: 10/255 / 12.92.
        let low = Srgba([10, 0, 0, 255]).to_linear()[0];
        assert!((low - 10.0 / 255.0 / 12.92).abs() < 1e-7);
    }
}
