//! The crate's single error type.

use thiserror::Error;

/// Errors raised when a parameter set, excitation or solver setting is invalid.
///
/// Every variant carries the offending value so that the caller (CLI, sweep driver) can report it
/// without re-deriving it. Solving itself never fails with an error: non-convergence is reported
/// through [`crate::SolveStatus`].
#[non_exhaustive]
#[derive(Debug, Clone, PartialEq, Error)]
pub enum RockingError {
    /// A parameter that must be finite and strictly positive is not.
    #[error("{name} must be finite and > 0, got {value}")]
    NotPositive {
        /// Parameter name.
        name: &'static str,
        /// Offending value.
        value: f64,
    },
    /// A parameter that must be finite and non-negative is not.
    #[error("{name} must be finite and >= 0, got {value}")]
    Negative {
        /// Parameter name.
        name: &'static str,
        /// Offending value.
        value: f64,
    },
    /// A parameter that must be finite is NaN or infinite.
    #[error("{name} must be finite, got {value}")]
    NotFinite {
        /// Parameter name.
        name: &'static str,
        /// Offending value.
        value: f64,
    },
    /// A parameter lies outside its admissible range.
    #[error("{name} = {value} is outside the admissible range [{min}, {max}]")]
    OutOfRange {
        /// Parameter name.
        name: &'static str,
        /// Offending value.
        value: f64,
        /// Lower bound (inclusive unless stated in the parameter's documentation).
        min: f64,
        /// Upper bound (inclusive unless stated in the parameter's documentation).
        max: f64,
    },
    /// A sampled motion has too few samples to interpolate.
    #[error("a sampled motion needs at least 2 samples, got {len}")]
    TooFewSamples {
        /// Number of samples given.
        len: usize,
    },
    /// A sample of a sampled motion is not finite.
    #[error("sample {index} of the sampled motion is not finite ({value})")]
    NonFiniteSample {
        /// Index of the offending sample.
        index: usize,
        /// Offending value.
        value: f64,
    },
    /// The maximum number of steps must be at least one.
    #[error("max_steps must be >= 1, got {value}")]
    ZeroMaxSteps {
        /// Offending value.
        value: u64,
    },
}

pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, RockingError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(RockingError::NotPositive { name, value })
    }
}

pub(crate) fn non_negative(name: &'static str, value: f64) -> Result<f64, RockingError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(RockingError::Negative { name, value })
    }
}

pub(crate) fn finite(name: &'static str, value: f64) -> Result<f64, RockingError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(RockingError::NotFinite { name, value })
    }
}

pub(crate) fn in_range(name: &'static str, value: f64, min: f64, max: f64) -> Result<f64, RockingError> {
    if value.is_finite() && value >= min && value <= max {
        Ok(value)
    } else {
        Err(RockingError::OutOfRange { name, value, min, max })
    }
}
