//! [`Record`]: one component time series in SI units, with its header.
use std::path::PathBuf;

use crate::processing::{integrate_piecewise_linear, integrate_trapezoid};
use crate::{Header, Quantity, RecordError};

/// One component time series read from a PEER file, values in SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    /// File the record came from (as given by the caller).
    pub path: PathBuf,
    /// Parsed header.
    pub header: Header,
    /// Quantity of `values`.
    pub quantity: Quantity,
    /// Time step (s), > 0.
    pub dt: f64,
    /// Samples in SI units (m/s², m/s or m), `values.len() == header.npts`.
    pub values: Vec<f64>,
}

impl Record {
    /// Duration (npts − 1)·dt in seconds.
    pub fn duration(&self) -> f64 {
        self.values.len().saturating_sub(1) as f64 * self.dt
    }

    /// Largest absolute sample (SI units): PGA, PGV or PGD depending on [`quantity`](Self::quantity).
    /// 0 for an empty series.
    pub fn peak_abs(&self) -> f64 {
        self.values.iter().fold(0.0, |m, v| m.max(v.abs()))
    }

    /// Time of sample `i`, `i·dt` (s); the first sample is at t = 0.
    pub fn time(&self, i: usize) -> f64 {
        i as f64 * self.dt
    }

    /// A copy with every sample multiplied by `factor` (amplitude scaling; negative flips polarity).
    ///
    /// Errors with [`RecordError::InvalidScaleFactor`] if `factor` is NaN or infinite. The header is
    /// kept as is: it describes the source file, not the scaled copy.
    pub fn scaled(&self, factor: f64) -> Result<Record, RecordError> {
        if !factor.is_finite() {
            return Err(RecordError::InvalidScaleFactor {
                path: self.path.clone(),
                factor,
            });
        }
        Ok(Record {
            values: self.values.iter().map(|v| v * factor).collect(),
            ..self.clone()
        })
    }

    /// Velocity time series (m/s), same length and dt, starting from rest (v₀ = 0).
    ///
    /// * acceleration → cumulative trapezoid ([`integrate_trapezoid`]), exact for piecewise-linear
    ///   acceleration;
    /// * velocity → the values themselves;
    /// * displacement → [`RecordError::UnsupportedConversion`] (no differentiation).
    pub fn velocity(&self) -> Result<Vec<f64>, RecordError> {
        match self.quantity {
            Quantity::Acceleration => Ok(integrate_trapezoid(&self.values, self.dt, 0.0)),
            Quantity::Velocity => Ok(self.values.clone()),
            Quantity::Displacement => Err(RecordError::UnsupportedConversion {
                path: self.path.clone(),
                from: self.quantity,
                to: Quantity::Velocity,
            }),
        }
    }

    /// Displacement time series (m), same length and dt, starting from rest (v₀ = d₀ = 0).
    ///
    /// * acceleration → velocity by trapezoid, displacement by
    ///   [`integrate_piecewise_linear`] (exact for piecewise-linear acceleration);
    /// * velocity → cumulative trapezoid;
    /// * displacement → the values themselves.
    ///
    /// No baseline correction is applied (PEER records are already processed).
    pub fn displacement(&self) -> Result<Vec<f64>, RecordError> {
        match self.quantity {
            Quantity::Acceleration => {
                let v = integrate_trapezoid(&self.values, self.dt, 0.0);
                Ok(integrate_piecewise_linear(&self.values, &v, self.dt, 0.0))
            }
            Quantity::Velocity => Ok(integrate_trapezoid(&self.values, self.dt, 0.0)),
            Quantity::Displacement => Ok(self.values.clone()),
        }
    }
}
