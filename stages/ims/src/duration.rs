//! Duration measures: the uniform duration `t_uni` of rocking-structure
//! studies and the Trifunac–Brady significant duration.

use crate::energy::interval_square_integral;
use crate::error::ImsError;
use crate::ground_motion::GroundMotion;

/// Uniform duration `t_uni` (s): the total time during which
/// `|a(t)| > threshold`, with `a(t)` linear between samples.
///
/// Threshold crossings inside an interval are located by linear
/// interpolation, so the result is exact for the piecewise-linear record and
/// not quantised to `dt`. In rocking studies the threshold is the uplift
/// acceleration, e.g. `g·tan α` for a free-standing block or
/// `(P0/W + 1)·g·tan α / m_ratio` for a post-tensioned wall (thesis
/// Eq. 4.21).
///
/// # Errors
/// [`ImsError::InvalidThreshold`] unless `threshold_m_s2` is finite and `> 0`.
pub fn uniform_duration(gm: &GroundMotion<'_>, threshold_m_s2: f64) -> Result<f64, ImsError> {
    check_threshold(threshold_m_s2)?;
    Ok(uniform_duration_unchecked(gm, threshold_m_s2))
}

pub(crate) fn check_threshold(value: f64) -> Result<(), ImsError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(ImsError::InvalidThreshold { value })
    }
}

pub(crate) fn uniform_duration_unchecked(gm: &GroundMotion<'_>, c: f64) -> f64 {
    let fraction: f64 = gm
        .accel()
        .windows(2)
        .map(|w| fraction_above(w[0], w[1], c) + fraction_above(-w[0], -w[1], c))
        .sum();
    fraction * gm.dt()
}

/// Measure of `{s ∈ [0, 1] : a0 + (a1 − a0)s > c}`.
#[inline]
fn fraction_above(a0: f64, a1: f64, c: f64) -> f64 {
    match (a0 > c, a1 > c) {
        (true, true) => 1.0,
        (false, false) => 0.0,
        // Exactly one end is above c, so a1 != a0 and the crossing lies in [0, 1].
        (true, false) => ((a0 - c) / (a0 - a1)).clamp(0.0, 1.0),
        (false, true) => ((a1 - c) / (a1 - a0)).clamp(0.0, 1.0),
    }
}

/// Dimensionless uniform duration `p·t_uni`, with `p` (rad/s) the frequency
/// parameter of a rocking block, `p = √(3g/(4R))` for a rectangular block of
/// half-diagonal `R` (thesis §3.7.1, Fig. 3.18). No validation: this is a
/// plain product.
#[must_use]
pub fn dimensionless_uniform_duration(t_uni: f64, p: f64) -> f64 {
    p * t_uni
}

/// Significant duration (s) between the instants at which the Husid curve
/// reaches the fractions `lo` and `hi` of the total Arias intensity:
/// `D = t(hi) − t(lo)` with `t(f) = min{t : Ia(t) >= f·Ia(T)}`.
///
/// Within an interval the Husid curve is the exact cubic of the
/// piecewise-linear record, `∫₀^s a² = dt·(a0²s + a0(a1−a0)s² + (a1−a0)²s³/3)`
/// (`s` = fraction of the interval), which is inverted to machine precision
/// by bisection; no linear interpolation of the Husid curve is involved.
/// `significant_duration(gm, 0.05, 0.95)` is the common D5-95.
///
/// A record with zero Arias intensity has a significant duration of 0.
///
/// # Errors
/// [`ImsError::InvalidFraction`] unless `0 <= lo < hi <= 1`.
pub fn significant_duration(gm: &GroundMotion<'_>, lo: f64, hi: f64) -> Result<f64, ImsError> {
    if !(lo >= 0.0 && hi <= 1.0 && lo < hi) {
        return Err(ImsError::InvalidFraction { lo, hi });
    }
    Ok(significant_duration_unchecked(gm, lo, hi))
}

pub(crate) fn significant_duration_unchecked(gm: &GroundMotion<'_>, lo: f64, hi: f64) -> f64 {
    let a = gm.accel();
    let dt = gm.dt();
    let total: f64 = a
        .windows(2)
        .map(|w| interval_square_integral(w[0], w[1], dt))
        .sum();
    if total <= 0.0 {
        return 0.0;
    }
    let t_lo = time_at_energy(a, dt, lo * total);
    let t_hi = time_at_energy(a, dt, hi * total);
    (t_hi - t_lo).max(0.0)
}

/// Smallest `t` with `∫₀^t a² >= target`, for `0 <= target <= total`.
fn time_at_energy(a: &[f64], dt: f64, target: f64) -> f64 {
    if target <= 0.0 {
        return 0.0;
    }
    let mut before = 0.0_f64;
    for (i, w) in a.windows(2).enumerate() {
        let (a0, a1) = (w[0], w[1]);
        let e = interval_square_integral(a0, a1, dt);
        if before + e >= target {
            let need = target - before;
            let s = invert_cubic(a0, a1, dt, need);
            return (i as f64 + s) * dt;
        }
        before += e;
    }
    // Only reachable through rounding when target ≈ total.
    (a.len().saturating_sub(1)) as f64 * dt
}

/// Smallest `s ∈ [0, 1]` with `F(s) >= need`, where
/// `F(s) = dt·(a0²s + a0δs² + δ²s³/3)`, `δ = a1 − a0`, is non-decreasing.
fn invert_cubic(a0: f64, a1: f64, dt: f64, need: f64) -> f64 {
    let d = a1 - a0;
    let f = |s: f64| dt * s * (a0 * a0 + s * (a0 * d + s * d * d / 3.0));
    let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
    for _ in 0..64 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if f(mid) >= need {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    hi
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fraction_above_cases() {
        assert_eq!(fraction_above(2.0, 3.0, 1.0), 1.0);
        assert_eq!(fraction_above(0.0, 0.5, 1.0), 0.0);
        assert_eq!(fraction_above(0.0, 2.0, 1.0), 0.5);
        assert_eq!(fraction_above(2.0, 0.0, 1.0), 0.5);
        assert_eq!(fraction_above(1.0, 1.0, 1.0), 0.0);
    }

    #[test]
    fn validation() {
        let a = [0.0, 1.0];
        let gm = GroundMotion::new(&a, 1.0).unwrap();
        assert_eq!(
            uniform_duration(&gm, 0.0),
            Err(ImsError::InvalidThreshold { value: 0.0 })
        );
        assert!(uniform_duration(&gm, f64::NAN).is_err());
        assert!(significant_duration(&gm, 0.5, 0.5).is_err());
        assert!(significant_duration(&gm, -0.1, 0.5).is_err());
        assert!(significant_duration(&gm, 0.1, 1.1).is_err());
        assert!(significant_duration(&gm, f64::NAN, 0.5).is_err());
        let z = [0.0; 5];
        let gz = GroundMotion::new(&z, 1.0).unwrap();
        assert_eq!(significant_duration(&gz, 0.05, 0.95), Ok(0.0));
        assert_eq!(dimensionless_uniform_duration(2.0, 3.0), 6.0);
    }
}
