//! The picture the page shows until the scene module (issue 5) draws whole plans: the obstacle,
//! its safety circle and the start and goal poses of the formats' example scenario.

use crate::draw::{DiscInstance, FrameData, View};
use crate::theme::Theme;

/// A named point the page drew, with the colour it drew there (for tests and screen readers).
pub struct Probe {
    pub name: &'static str,
    pub world: [f64; 2],
    pub color: crate::theme::Srgba,
}

pub struct DemoScene {
    pub theme: Theme,
    obstacle: ([f64; 2], f64, f64),
    start: [f64; 2],
    goal: [f64; 2],
}

impl Default for DemoScene {
    fn default() -> Self {
        // docs/formats.md example: obstacle o1 at (200, 40), radius 30, margin 10;
        // uav1 from (0, 0) to (400, 100).
        Self {
            theme: Theme::default(),
            obstacle: ([200.0, 40.0], 30.0, 10.0),
            start: [0.0, 0.0],
            goal: [400.0, 100.0],
        }
    }
}

impl DemoScene {
    /// A view that fits the scene with a margin into `viewport_px`.
    pub fn fit(&self, viewport_px: [u32; 2]) -> View {
        let (c, r, m) = self.obstacle;
        let lo = [
            self.start[0].min(self.goal[0]).min(c[0] - r - m),
            self.start[1].min(self.goal[1]).min(c[1] - r - m),
        ];
        let hi = [
            self.start[0].max(self.goal[0]).max(c[0] + r + m),
            self.start[1].max(self.goal[1]).max(c[1] + r + m),
        ];
        let span = [
            (hi[0] - lo[0]).max(1.0) * 1.25,
            (hi[1] - lo[1]).max(1.0) * 1.25,
        ];
        let ppm = (f64::from(viewport_px[0]) / span[0]).min(f64::from(viewport_px[1]) / span[1]);
        View {
            center: [
                ((lo[0] + hi[0]) / 2.0) as f32,
                ((lo[1] + hi[1]) / 2.0) as f32,
            ],
            pixels_per_metre: ppm as f32,
            viewport_px,
        }
    }

    /// Draw data at `pixel_ratio` physical pixels per CSS pixel.
    pub fn frame(&self, view: &View, pixel_ratio: f32) -> FrameData {
        let t = &self.theme;
        let (c, r, m) = self.obstacle;
        let marker = |p: [f64; 2], color| DiscInstance {
            center: p.map(|v| v as f32),
            radius: t.pose_marker_px * pixel_ratio / view.pixels_per_metre,
            stroke_px: 0.0,
            fill: color,
            stroke: color,
        };
        let mut frame = FrameData::default();
        frame.background = Some(t.background);
        frame.discs.extend([
            // Safety circle: a ring of radius + margin with no fill.
            DiscInstance {
                center: c.map(|v| v as f32),
                radius: (r + m) as f32,
                stroke_px: t.safety_ring_px * pixel_ratio,
                fill: t.background.with_alpha(0),
                stroke: t.safety_ring,
            },
            DiscInstance {
                center: c.map(|v| v as f32),
                radius: r as f32,
                stroke_px: 0.0,
                fill: t.obstacle_fill,
                stroke: t.obstacle_fill,
            },
            marker(self.start, t.start),
            marker(self.goal, t.goal),
        ]);
        frame
    }

    pub fn probes(&self) -> Vec<Probe> {
        let t = &self.theme;
        let (c, r, m) = self.obstacle;
        vec![
            Probe {
                name: "obstacle",
                world: c,
                color: t.obstacle_fill,
            },
            // Half-way between the obstacle's edge and its safety circle: background shows.
            Probe {
                name: "margin",
                world: [c[0] + r + m / 2.0, c[1]],
                color: t.background,
            },
            Probe {
                name: "start",
                world: self.start,
                color: t.start,
            },
            Probe {
                name: "goal",
                world: self.goal,
                color: t.goal,
            },
        ]
    }
}
