//! The single error type of the crate.

use thiserror::Error;

/// Everything that can go wrong when validating inputs or settings.
///
/// Every variant carries the offending value(s) so that callers can report
/// exactly what was rejected. The enum is `#[non_exhaustive]`: new checks may
/// add variants without a breaking change.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum ImsError {
    /// The acceleration history has no samples.
    #[error("ground motion has no samples")]
    Empty,

    /// The time step is not finite and strictly positive.
    #[error("time step must be finite and > 0 s, got {dt}")]
    InvalidTimeStep {
        /// The rejected time step (s).
        dt: f64,
    },

    /// An acceleration sample is NaN or infinite.
    #[error("acceleration sample {index} is not finite: {value}")]
    NonFiniteSample {
        /// Zero-based index of the sample.
        index: usize,
        /// The rejected value (m/s²).
        value: f64,
    },

    /// A spectral period is negative, NaN or infinite.
    #[error("period {index} must be finite and >= 0 s, got {value}")]
    InvalidPeriod {
        /// Zero-based index of the period in the list (0 for single-period calls).
        index: usize,
        /// The rejected period (s).
        value: f64,
    },

    /// A damping ratio outside `[0, 1)` (or NaN).
    #[error("damping ratio must lie in [0, 1), got {value}")]
    InvalidDamping {
        /// The rejected damping ratio (fraction of critical).
        value: f64,
    },

    /// A uniform-duration acceleration threshold that is not finite and > 0.
    #[error("acceleration threshold must be finite and > 0 m/s², got {value}")]
    InvalidThreshold {
        /// The rejected threshold (m/s²).
        value: f64,
    },

    /// Arias-intensity fractions for a significant duration that do not
    /// satisfy `0 <= lo < hi <= 1`.
    #[error("Arias fractions must satisfy 0 <= lo < hi <= 1, got lo = {lo}, hi = {hi}")]
    InvalidFraction {
        /// Lower fraction.
        lo: f64,
        /// Upper fraction.
        hi: f64,
    },

    /// Arguments of [`log_spaced_periods`](crate::log_spaced_periods) that do
    /// not describe a usable range.
    #[error(
        "log-spaced periods need finite 0 < t_min <= t_max and count >= 1, \
         got t_min = {t_min}, t_max = {t_max}, count = {count}"
    )]
    InvalidPeriodRange {
        /// Shortest period requested (s).
        t_min: f64,
        /// Longest period requested (s).
        t_max: f64,
        /// Number of periods requested.
        count: usize,
    },
}
