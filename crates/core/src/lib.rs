//! The planning core of veer: pure geometry for fixed-wing UAVs that cannot stop or turn on the
//! spot. Dubins paths, obstacles in safety circles and analytic hit tests, the avoidance
//! construction of Tsourdos, White and Shanmugavel, *Cooperative Path Planning of UAVs* (2011),
//! ch. 4, and the shortest path beside it; planning in time round moving obstacles and other
//! UAVs; fleets in priority order, arrival together and routes through waypoints.
//!
//! No web, GPU or file-format types: [`glam`]'s `DVec2`, serde and thiserror only.
#![warn(missing_docs)]

/// The vector crate of every public type (`DVec2`), re-exported so that users name the same one.
pub use glam;

pub mod arrival;
pub mod avoid;
pub mod dubins;
pub mod fleet;
pub mod geom;
pub(crate) mod minimize;
pub mod path;
pub mod random;
pub mod route;
pub mod timed;
