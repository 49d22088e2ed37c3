//! Typed errors of the planning core: bad numbers ([`GeomError`]) and bad scenario files
//! ([`ScenarioError`]). Bad input gives one of these, never a panic.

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

/// A scenario file that cannot be planned: not JSON of the scenario format, or values out of
/// range. The message always names the field, as a path like `vehicles[0].turn_radius`.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum ScenarioError {
    /// Not valid JSON, or not the shape of the scenario format (unknown or missing field, wrong
    /// type, a number too large for f64 such as `1e999`).
    #[error("{path}: {message}")]
    Parse {
        /// Where in the document (`.` for the top level).
        path: String,
        /// What is wrong, from the JSON parser (includes line and column).
        message: String,
    },
    /// Well-formed, but a value is out of range (e.g. a negative radius) or an id is repeated.
    #[error("{field}: {reason}")]
    Invalid {
        /// The field, e.g. `obstacles[1].radius`.
        field: String,
        /// What is wrong with it.
        reason: String,
    },
}
