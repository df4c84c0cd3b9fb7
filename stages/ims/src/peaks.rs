//! Peak ground acceleration, velocity and displacement.
//!
//! Velocity and displacement are integrated from rest (`v_0 = d_0 = 0`)
//! exactly for the piecewise-linear acceleration:
//!
//! ```text
//! v_{i+1} = v_i + (a_i + a_{i+1})·dt/2
//! d_{i+1} = d_i + v_i·dt + (2a_i + a_{i+1})·dt²/6
//! ```
//!
//! No baseline correction or filtering is applied; the peaks are maxima of
//! the absolute value **over the samples** (the continuous-time peak of `d`
//! between samples can exceed the sampled one by `O(dt²)`).

use serde::{Deserialize, Serialize};

use crate::ground_motion::GroundMotion;

/// The three classical peak ground-motion parameters (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PeakGroundMotion {
    /// Peak ground acceleration `max |a_i|` (m/s²).
    pub pga: f64,
    /// Peak ground velocity `max |v_i|` (m/s).
    pub pgv: f64,
    /// Peak ground displacement `max |d_i|` (m).
    pub pgd: f64,
}

/// PGA, PGV and PGD in a single pass over the record.
#[must_use]
pub fn peak_ground_motion(gm: &GroundMotion<'_>) -> PeakGroundMotion {
    let a = gm.accel();
    let dt = gm.dt();
    let dt2_6 = dt * dt / 6.0;
    let (mut v, mut d) = (0.0_f64, 0.0_f64);
    let mut pga = a.first().map_or(0.0, |x| x.abs());
    let (mut pgv, mut pgd) = (0.0_f64, 0.0_f64);
    for w in a.windows(2) {
        let (a0, a1) = (w[0], w[1]);
        d += v * dt + (2.0 * a0 + a1) * dt2_6;
        v += 0.5 * (a0 + a1) * dt;
        pga = pga.max(a1.abs());
        pgv = pgv.max(v.abs());
        pgd = pgd.max(d.abs());
    }
    PeakGroundMotion { pga, pgv, pgd }
}

/// Peak ground acceleration `max_i |a_i|` (m/s²).
#[must_use]
pub fn pga(gm: &GroundMotion<'_>) -> f64 {
    gm.accel().iter().fold(0.0_f64, |m, a| m.max(a.abs()))
}

/// Peak ground velocity `max_i |v_i|` (m/s), trapezoidal integration from rest.
#[must_use]
pub fn pgv(gm: &GroundMotion<'_>) -> f64 {
    peak_ground_motion(gm).pgv
}

/// Peak ground displacement `max_i |d_i|` (m), exact double integration of the
/// piecewise-linear acceleration from rest.
#[must_use]
pub fn pgd(gm: &GroundMotion<'_>) -> f64 {
    peak_ground_motion(gm).pgd
}

/// Ground velocity history `v_i` (m/s) at the samples, from rest.
#[must_use]
pub fn ground_velocity(gm: &GroundMotion<'_>) -> Vec<f64> {
    let dt = gm.dt();
    let mut out = Vec::with_capacity(gm.len());
    let mut v = 0.0_f64;
    out.push(v);
    for w in gm.accel().windows(2) {
        v += 0.5 * (w[0] + w[1]) * dt;
        out.push(v);
    }
    out
}

/// Ground displacement history `d_i` (m) at the samples, from rest, exact for
/// the piecewise-linear acceleration.
#[must_use]
pub fn ground_displacement(gm: &GroundMotion<'_>) -> Vec<f64> {
    let dt = gm.dt();
    let dt2_6 = dt * dt / 6.0;
    let mut out = Vec::with_capacity(gm.len());
    let (mut v, mut d) = (0.0_f64, 0.0_f64);
    out.push(d);
    for w in gm.accel().windows(2) {
        d += v * dt + (2.0 * w[0] + w[1]) * dt2_6;
        v += 0.5 * (w[0] + w[1]) * dt;
        out.push(d);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constant_acceleration_is_integrated_exactly() {
        // a = 2 m/s² for 1 s: v = 2t, d = t².
        let a = vec![2.0; 11];
        let gm = GroundMotion::new(&a, 0.1).unwrap();
        let p = peak_ground_motion(&gm);
        assert_eq!(p.pga, 2.0);
        assert!((p.pgv - 2.0).abs() < 1e-12);
        assert!((p.pgd - 1.0).abs() < 1e-12);
        let d = ground_displacement(&gm);
        assert!((d[5] - 0.25).abs() < 1e-12);
        assert_eq!(pgd(&gm), p.pgd);
        assert_eq!(pgv(&gm), p.pgv);
        assert_eq!(pga(&gm), p.pga);
        assert_eq!(ground_velocity(&gm).len(), 11);
    }

    #[test]
    fn ramp_displacement_is_cubic() {
        // a = t on [0, 1]: d = t³/6 exactly even with one interval.
        let a = [0.0, 1.0];
        let gm = GroundMotion::new(&a, 1.0).unwrap();
        let d = ground_displacement(&gm);
        assert!((d[1] - 1.0 / 6.0).abs() < 1e-15);
    }
}
