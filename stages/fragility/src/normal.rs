//! The standard normal distribution: `φ`, `Φ`, a robust `ln Φ` and the
//! inverse Mills ratio `φ/Φ`, valid for every finite argument.

use statrs::function::erf::erfc;

/// `ln √(2π)`.
const LN_SQRT_2PI: f64 = 0.918_938_533_204_672_8;

/// Below this argument `ln Φ` uses the asymptotic (Mills-ratio) series:
/// `erfc(−z/√2)` would underflow near `z ≈ −37.5`.
const ASYMPTOTIC_BELOW: f64 = -30.0;

/// Standard normal density `φ(z) = exp(−z²/2)/√(2π)`.
#[must_use]
pub fn normal_pdf(z: f64) -> f64 {
    (-0.5 * z * z - LN_SQRT_2PI).exp()
}

/// Natural logarithm of the standard normal density, `−z²/2 − ln√(2π)`.
#[must_use]
pub fn normal_ln_pdf(z: f64) -> f64 {
    -0.5 * z * z - LN_SQRT_2PI
}

/// Standard normal CDF `Φ(z) = ½ erfc(−z/√2)` (relative accuracy near
/// machine precision in both tails until underflow).
#[must_use]
pub fn normal_cdf(z: f64) -> f64 {
    0.5 * erfc(-z / std::f64::consts::SQRT_2)
}

/// `ln Φ(z)`, finite for every finite `z` (never `ln 0`).
///
/// * `z > 0`: `ln(1 − ½ erfc(z/√2))` by `ln_1p`, accurate where `Φ ≈ 1`;
/// * `−30 <= z <= 0`: `ln(½ erfc(−z/√2))`, erfc being relatively accurate;
/// * `z < −30`: the asymptotic series
///   `ln Φ(z) = −z²/2 − ln(−z) − ln√(2π) + ln(1 − 1/z² + 3/z⁴ − 15/z⁶ + 105/z⁸ − 945/z¹⁰)`,
///   whose truncation error is below `10395/z¹² < 2·10⁻¹⁴` there.
///
/// `NaN` maps to `NaN`; `+∞` to 0 and `−∞` to `−∞`.
#[must_use]
pub fn normal_ln_cdf(z: f64) -> f64 {
    if z.is_nan() {
        return f64::NAN;
    }
    if z > 0.0 {
        (-0.5 * erfc(z / std::f64::consts::SQRT_2)).ln_1p()
    } else if z >= ASYMPTOTIC_BELOW {
        (0.5 * erfc(-z / std::f64::consts::SQRT_2)).ln()
    } else if z == f64::NEG_INFINITY {
        f64::NEG_INFINITY
    } else {
        let w = 1.0 / (z * z);
        let series = 1.0 + w * (-1.0 + w * (3.0 + w * (-15.0 + w * (105.0 - w * 945.0))));
        -0.5 * z * z - (-z).ln() - LN_SQRT_2PI + series.ln()
    }
}

/// Inverse Mills ratio `λ(z) = φ(z)/Φ(z)`, evaluated as
/// `exp(ln φ(z) − ln Φ(z))` so that it stays finite (≈ `−z`) for large
/// negative `z` and tends to 0 for large positive `z`.
#[must_use]
pub fn inverse_mills_ratio(z: f64) -> f64 {
    (normal_ln_pdf(z) - normal_ln_cdf(z)).exp()
}
