//! What a geometric query refuses: numbers it cannot work with.

use thiserror::Error;

/// A geometric query given numbers it cannot work with.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum GeomError {
    /// A NaN or infinite coordinate, heading or radius.
    #[error("{name}.{part} must be a finite number, got {value}")]
    NonFinite {
        /// What was given (e.g. `"start"`).
        name: &'static str,
        /// Which part of it (e.g. `"heading"`).
        part: &'static str,
        /// The value given.
        value: f64,
    },
    /// A radius or step that must be positive.
    #[error("{name} must be greater than 0, got {value}")]
    NotPositive {
        /// What was given (e.g. `"turn radius"`).
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A sampling step so small it would give an unreasonable number of poses.
    #[error("sampling a path of length {length} every {step} would give more than {max} poses")]
    TooManySamples {
        /// The step asked for.
        step: f64,
        /// The path's length.
        length: f64,
        /// The most poses allowed.
        max: usize,
    },
}
