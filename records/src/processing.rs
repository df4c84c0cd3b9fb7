//! Integration of records: acceleration → velocity → displacement.
//!
//! Samples `xᵢ = x(i·dt)` are taken as the nodes of a piecewise-linear signal (the usual reading of
//! a PEER record). From rest (`v₀ = d₀ = 0` unless given):
//!
//! * velocity, cumulative trapezoid: `v_{i+1} = v_i + (a_i + a_{i+1})·dt/2`
//! * displacement from acceleration, exact for piecewise-linear `a`:
//!   `d_{i+1} = d_i + v_i·dt + (2·a_i + a_{i+1})·dt²/6`
//! * displacement from velocity, trapezoid: `d_{i+1} = d_i + (v_i + v_{i+1})·dt/2`
//!
//! No baseline correction or filtering is done: PEER NGA-West2 records are already
//! baseline-corrected and band-pass filtered by PEER (Ancheta et al. 2014), and re-processing them
//! would silently change them. Drift in a derived displacement is a property of the record.
use crate::{Quantity, Record, RecordError};

/// Cumulative trapezoidal integral of `values` sampled at `dt`, starting at `initial`; same length
/// as `values` (empty in, empty out). `out[0] = initial`,
/// `out[i+1] = out[i] + (values[i] + values[i+1])·dt/2`.
pub fn integrate_trapezoid(values: &[f64], dt: f64, initial: f64) -> Vec<f64> {
    let mut out = Vec::with_capacity(values.len());
    let mut acc = initial;
    if !values.is_empty() {
        out.push(acc);
    }
    for w in values.windows(2) {
        acc += 0.5 * (w[0] + w[1]) * dt;
        out.push(acc);
    }
    out
}

/// Displacement from acceleration `a` and its trapezoid velocity `v` (same length), exact when `a`
/// is linear between samples: `d_0 = initial`,
/// `d_{i+1} = d_i + v_i·dt + (2·a_i + a_{i+1})·dt²/6`. The output has the length of the shorter input.
pub fn integrate_piecewise_linear(
    acceleration: &[f64],
    velocity: &[f64],
    dt: f64,
    initial: f64,
) -> Vec<f64> {
    let n = acceleration.len().min(velocity.len());
    let mut out = Vec::with_capacity(n);
    let mut d = initial;
    if n > 0 {
        out.push(d);
    }
    let c = dt * dt / 6.0;
    let steps = acceleration.windows(2).zip(velocity);
    for (a, v) in steps.take(n.saturating_sub(1)) {
        d += v * dt + (2.0 * a[0] + a[1]) * c;
        out.push(d);
    }
    out
}

fn derived(record: &Record, quantity: Quantity, values: Vec<f64>) -> Record {
    Record {
        path: record.path.clone(),
        header: record.header.clone(),
        quantity,
        dt: record.dt,
        values,
    }
}

/// Velocity record (m/s) from an acceleration record, by [`integrate_trapezoid`] from rest.
///
/// The result keeps the source's path and header (which still describe the acceleration file).
/// Errors with [`RecordError::UnsupportedConversion`] if `record` is not an acceleration.
pub fn acceleration_to_velocity(record: &Record) -> Result<Record, RecordError> {
    if record.quantity != Quantity::Acceleration {
        return Err(RecordError::UnsupportedConversion {
            path: record.path.clone(),
            from: record.quantity,
            to: Quantity::Velocity,
        });
    }
    Ok(derived(record, Quantity::Velocity, record.velocity()?))
}

/// Displacement record (m) from an acceleration, velocity or displacement record, from rest; see
/// [`Record::displacement`] for the scheme used. Keeps the source's path and header.
pub fn to_displacement(record: &Record) -> Result<Record, RecordError> {
    Ok(derived(
        record,
        Quantity::Displacement,
        record.displacement()?,
    ))
}
