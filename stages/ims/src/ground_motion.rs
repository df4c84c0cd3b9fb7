//! The validated input record: a uniformly sampled ground acceleration.

use crate::error::ImsError;

/// A borrowed, validated, uniformly sampled ground-acceleration history.
///
/// * `accel` — samples `a_i = a(i·dt)` in m/s², `i = 0..n`;
/// * `dt` — sampling interval in s.
///
/// Between samples the acceleration is taken to vary **linearly**; every
/// measure in this crate is computed exactly for that piecewise-linear
/// function. The record spans `t ∈ [0, (n − 1)·dt]`.
///
/// Construct with [`GroundMotion::new`], which guarantees that the record is
/// non-empty, `dt` is finite and strictly positive and all samples are
/// finite. The fields are private so that this invariant always holds.
/// Magnitudes are otherwise unchecked: samples so large that their squares
/// overflow (|a| ≳ 1e154 m/s²) give infinite energy measures.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GroundMotion<'a> {
    accel: &'a [f64],
    dt: f64,
}

impl<'a> GroundMotion<'a> {
    /// Validates and wraps an acceleration history (m/s²) sampled every `dt` s.
    ///
    /// # Errors
    /// * [`ImsError::Empty`] if `accel` is empty;
    /// * [`ImsError::InvalidTimeStep`] if `dt` is not finite or `dt <= 0`;
    /// * [`ImsError::NonFiniteSample`] for the first NaN/infinite sample.
    pub fn new(accel: &'a [f64], dt: f64) -> Result<Self, ImsError> {
        if accel.is_empty() {
            return Err(ImsError::Empty);
        }
        if !(dt.is_finite() && dt > 0.0) {
            return Err(ImsError::InvalidTimeStep { dt });
        }
        if let Some((index, &value)) = accel.iter().enumerate().find(|(_, a)| !a.is_finite()) {
            return Err(ImsError::NonFiniteSample { index, value });
        }
        Ok(Self { accel, dt })
    }

    /// The acceleration samples (m/s²).
    #[must_use]
    pub fn accel(&self) -> &'a [f64] {
        self.accel
    }

    /// The sampling interval (s).
    #[must_use]
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// Number of samples (always ≥ 1).
    #[must_use]
    pub fn len(&self) -> usize {
        self.accel.len()
    }

    /// Always `false` (a validated record has at least one sample); provided
    /// for API symmetry with [`len`](Self::len).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.accel.is_empty()
    }

    /// Duration spanned by the samples, `(n − 1)·dt` (s).
    #[must_use]
    pub fn duration(&self) -> f64 {
        (self.accel.len() - 1) as f64 * self.dt
    }
}
