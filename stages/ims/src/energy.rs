//! Energy-type measures: Arias intensity, the Husid curve and the cumulative
//! absolute velocity (CAV).
//!
//! All integrals are exact for the piecewise-linear acceleration. On an
//! interval with end values `a0`, `a1` and length `dt`:
//!
//! ```text
//! ∫ a² dt  = dt·(a0² + a0·a1 + a1²)/3
//! ∫ |a| dt = dt·(|a0| + |a1|)/2              if a0·a1 >= 0
//!          = dt·(a0² + a1²)/(2(|a0| + |a1|))  otherwise (sign change inside)
//! ```

use crate::ground_motion::GroundMotion;
use crate::STANDARD_GRAVITY;

/// `∫ a² dt` over one interval, exact for linear `a`.
#[inline]
pub(crate) fn interval_square_integral(a0: f64, a1: f64, dt: f64) -> f64 {
    dt * (a0 * a0 + a0 * a1 + a1 * a1) / 3.0
}

/// `∫ |a| dt` over one interval, exact for linear `a`.
#[inline]
fn interval_abs_integral(a0: f64, a1: f64, dt: f64) -> f64 {
    let (p, q) = (a0.abs(), a1.abs());
    if a0 * a1 >= 0.0 {
        0.5 * dt * (p + q)
    } else {
        // Two triangles on either side of the zero crossing.
        0.5 * dt * (p * p + q * q) / (p + q)
    }
}

/// `∫₀^T a² dt` (m²/s³), exact for the piecewise-linear acceleration.
#[must_use]
pub fn integral_of_squared_acceleration(gm: &GroundMotion<'_>) -> f64 {
    let dt = gm.dt();
    gm.accel()
        .windows(2)
        .map(|w| interval_square_integral(w[0], w[1], dt))
        .sum()
}

/// Arias intensity `Ia = π/(2g)·∫₀^T a² dt` (m/s), with `g` =
/// [`STANDARD_GRAVITY`], exact for the piecewise-linear acceleration.
#[must_use]
pub fn arias_intensity(gm: &GroundMotion<'_>) -> f64 {
    std::f64::consts::PI / (2.0 * STANDARD_GRAVITY) * integral_of_squared_acceleration(gm)
}

/// Husid curve: cumulative Arias intensity `Ia(t_i)` (m/s) at every sample
/// (first entry 0, last entry [`arias_intensity`]). Divide by the last entry
/// for the normalised curve.
#[must_use]
pub fn husid(gm: &GroundMotion<'_>) -> Vec<f64> {
    let dt = gm.dt();
    let k = std::f64::consts::PI / (2.0 * STANDARD_GRAVITY);
    let mut out = Vec::with_capacity(gm.len());
    let mut acc = 0.0_f64;
    out.push(0.0);
    for w in gm.accel().windows(2) {
        acc += interval_square_integral(w[0], w[1], dt);
        out.push(k * acc);
    }
    out
}

/// Cumulative absolute velocity `CAV = ∫₀^T |a| dt` (m/s), exact for the
/// piecewise-linear acceleration (zero crossings inside an interval are
/// located by linear interpolation). This is the plain CAV (no 0.025 g
/// windowing of the EPRI 1991 "standardised" variant).
#[must_use]
pub fn cav(gm: &GroundMotion<'_>) -> f64 {
    let dt = gm.dt();
    gm.accel()
        .windows(2)
        .map(|w| interval_abs_integral(w[0], w[1], dt))
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn single_intervals() {
        assert_eq!(interval_abs_integral(-1.0, 1.0, 1.0), 0.5);
        assert_eq!(interval_abs_integral(-3.0, 1.0, 2.0), 2.5);
        assert_eq!(interval_abs_integral(0.0, -2.0, 1.0), 1.0);
        assert!((interval_square_integral(0.0, 1.0, 1.0) - 1.0 / 3.0).abs() < 1e-16);
        assert!((interval_square_integral(-1.0, 1.0, 1.0) - 1.0 / 3.0).abs() < 1e-16);
    }

    #[test]
    fn husid_ends_at_arias() {
        let a = [0.0, 1.0, -2.0, 0.5];
        let gm = GroundMotion::new(&a, 0.1).unwrap();
        let h = husid(&gm);
        assert_eq!(h.len(), 4);
        assert_eq!(h[0], 0.0);
        assert!((h[3] - arias_intensity(&gm)).abs() < 1e-15);
    }
}
