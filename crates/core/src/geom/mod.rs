//! Plane geometry for fixed-wing paths: angles, poses, (oriented) circles and the tangent lines
//! between them.
//!
//! Conventions throughout veer: metres, radians inside the library (degrees only in the JSON
//! formats and the CLI), headings counter-clockwise from +x with y up.

pub mod angle;
mod circle;
mod error;
mod pose;
mod tangent;

pub use circle::{Circle, Turn, TurnCircle};
pub use error::GeomError;
pub use pose::Pose;
pub use tangent::{leg, tangent, Leg, Tangent};
