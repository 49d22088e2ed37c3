//! Helpers shared by the native core tests and the benchmark: a small deterministic RNG,
//! random Dubins queries, and pose comparisons.
#![allow(dead_code)]

use std::f64::consts::TAU;

use veer::geom::Pose;

/// The tests' seeded generator (the presets' own).
pub use veer::random::SplitMix64 as Rng;

/// A random query: turn radius in [5, 50], start in a 400 m box, goal within 10ρ of it (so that
/// all six words, CCC included, get their turn), headings uniform.
pub fn random_query(rng: &mut Rng) -> (Pose, Pose, f64) {
    let rho = rng.range(5.0, 50.0);
    let start = Pose::from_xy(
        rng.range(-200.0, 200.0),
        rng.range(-200.0, 200.0),
        rng.range(0.0, TAU),
    );
    let goal = Pose::from_xy(
        start.position.x + rng.range(-10.0, 10.0) * rho,
        start.position.y + rng.range(-10.0, 10.0) * rho,
        rng.range(0.0, TAU),
    );
    (start, goal, rho)
}

/// |a − b| as angles, in [0, π].
pub fn angle_err(a: f64, b: f64) -> f64 {
    (a - b).rem_euclid(TAU).min((b - a).rem_euclid(TAU))
}

/// The length scale of a query: rounding errors grow with coordinates as well as with ρ.
pub fn scale(start: &Pose, goal: &Pose, rho: f64) -> f64 {
    rho.max(start.position.abs().max_element())
        .max(goal.position.abs().max_element())
        .max((goal.position - start.position).length())
}

/// Position error (metres) and heading error (radians) between two poses.
pub fn pose_err(a: &Pose, b: &Pose) -> (f64, f64) {
    (
        (a.position - b.position).length(),
        angle_err(a.heading, b.heading),
    )
}
