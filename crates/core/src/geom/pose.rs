//! [`Pose`]: where a vehicle is and which way it points.

use glam::DVec2;

use crate::geom::GeomError;

/// A position and a heading (radians, counter-clockwise from +x).
///
/// The heading is not reduced: 0 and 2π are the same pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// Position (metres).
    pub position: DVec2,
    /// Heading (radians, counter-clockwise from +x).
    pub heading: f64,
}

impl Pose {
    /// A pose at `position` heading `heading` radians.
    pub const fn new(position: DVec2, heading: f64) -> Self {
        Self { position, heading }
    }

    /// A pose from coordinates and a heading in radians.
    pub const fn from_xy(x: f64, y: f64, heading: f64) -> Self {
        Self::new(DVec2::new(x, y), heading)
    }

    /// A pose from coordinates and a heading in degrees (the unit of the JSON formats).
    pub fn from_degrees(x: f64, y: f64, heading_deg: f64) -> Self {
        Self::from_xy(x, y, heading_deg.to_radians())
    }

    /// The unit vector of the heading, (cos ψ, sin ψ).
    #[inline]
    pub fn direction(&self) -> DVec2 {
        let (s, c) = super::angle::sin_cos(self.heading);
        DVec2::new(c, s)
    }

    /// The unit normal to the left of the heading, (−sin ψ, cos ψ).
    #[inline]
    pub fn left(&self) -> DVec2 {
        self.direction().perp()
    }

    /// Whether all three numbers are finite.
    pub fn is_finite(&self) -> bool {
        self.position.is_finite() && self.heading.is_finite()
    }

    /// `Ok(self)` if finite, else an error naming `name` (e.g. `"start"`).
    pub fn check_finite(self, name: &'static str) -> Result<Self, GeomError> {
        for (part, value) in [
            ("x", self.position.x),
            ("y", self.position.y),
            ("heading", self.heading),
        ] {
            if !value.is_finite() {
                return Err(GeomError::NonFinite { name, part, value });
            }
        }
        Ok(self)
    }
}
