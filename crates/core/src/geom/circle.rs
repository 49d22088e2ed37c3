//! [`Circle`], turn directions ([`Turn`]) and oriented turn circles ([`TurnCircle`]).

use glam::DVec2;
use serde::{Deserialize, Serialize};

use super::angle;
use super::pose::Pose;

/// Which way a vehicle turns: left is counter-clockwise (positive curvature).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Turn {
    /// Counter-clockwise, σ = +1; written `"L"`.
    #[serde(rename = "L")]
    Left,
    /// Clockwise, σ = −1; written `"R"`.
    #[serde(rename = "R")]
    Right,
}

impl Turn {
    /// σ: +1 for left, −1 for right; the sign of the curvature.
    #[inline]
    pub const fn sign(self) -> f64 {
        match self {
            Turn::Left => 1.0,
            Turn::Right => -1.0,
        }
    }

    /// The letter of the turn in a path word: `'L'` or `'R'`.
    pub const fn letter(self) -> char {
        match self {
            Turn::Left => 'L',
            Turn::Right => 'R',
        }
    }

    /// The other direction.
    pub const fn opposite(self) -> Turn {
        match self {
            Turn::Left => Turn::Right,
            Turn::Right => Turn::Left,
        }
    }
}

/// A circle: centre and radius (metres).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Circle {
    /// Centre.
    pub center: DVec2,
    /// Radius, > 0 for a meaningful circle.
    pub radius: f64,
}

impl Circle {
    /// A circle of `radius` about `center`.
    pub const fn new(center: DVec2, radius: f64) -> Self {
        Self { center, radius }
    }

    /// The point at polar angle `angle` (radians from +x about the centre).
    #[inline]
    pub fn point_at(&self, angle: f64) -> DVec2 {
        let (s, c) = super::angle::sin_cos(angle);
        self.center + self.radius * DVec2::new(c, s)
    }

    /// The polar angle of `point` about the centre, in (−π, π].
    #[inline]
    pub fn angle_of(&self, point: DVec2) -> f64 {
        let v = point - self.center;
        v.y.atan2(v.x)
    }
}

/// A circle flown in one direction: the turn circle of a vehicle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TurnCircle {
    /// Centre.
    pub center: DVec2,
    /// Radius (metres), > 0.
    pub radius: f64,
    /// Direction of travel around the circle.
    pub turn: Turn,
}

impl TurnCircle {
    /// The circle `center`, `radius` flown in direction `turn`.
    pub const fn new(center: DVec2, radius: f64, turn: Turn) -> Self {
        Self {
            center,
            radius,
            turn,
        }
    }

    /// The turn circle of a vehicle at `pose` turning `turn` with radius `radius`:
    /// centre P + σρ(−sin ψ, cos ψ) (geometry notes; Shkel & Lumelsky 2001, §2).
    pub fn of_pose(pose: &Pose, radius: f64, turn: Turn) -> Self {
        Self::new(
            pose.position + turn.sign() * radius * pose.left(),
            radius,
            turn,
        )
    }

    /// The unoriented circle.
    pub const fn circle(&self) -> Circle {
        Circle::new(self.center, self.radius)
    }

    /// σ·r: the signed radius used by the tangent formula.
    #[inline]
    pub fn signed_radius(&self) -> f64 {
        self.turn.sign() * self.radius
    }

    /// The heading of travel at polar angle `angle` on the circle: angle + σπ/2.
    #[inline]
    pub fn heading_at(&self, angle: f64) -> f64 {
        angle + self.turn.sign() * std::f64::consts::FRAC_PI_2
    }

    /// The polar angle of the point where travel has heading `heading`: heading − σπ/2.
    #[inline]
    pub fn angle_for_heading(&self, heading: f64) -> f64 {
        heading - self.turn.sign() * std::f64::consts::FRAC_PI_2
    }

    /// The arc length travelled on this circle from point `a` to point `b` (both on the
    /// circle), in [0, 2πr): r · mod2π(σ(∠(b−c) − ∠(a−c))) (geometry notes). A turn within
    /// [`angle::LOOP_EPS`] of a full circle counts as none.
    pub fn arc_length(&self, a: DVec2, b: DVec2) -> f64 {
        let c = self.circle();
        self.radius * angle::turn_2pi(self.turn.sign() * (c.angle_of(b) - c.angle_of(a)))
    }
}
