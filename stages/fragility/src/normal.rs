//! The standard normal distribution: `φ`, `Φ`, a robust `ln Φ`, the
//! inverse Mills ratio `φ/Φ`, valid for every finite argument, and the
//! quantile `Φ⁻¹`.
//!
//! The density `φ` and `ln φ` are statrs' (`Normal::standard()`, 0.19):
//! as accurate as possible in double precision (`exp(−z²/2)/√(2π)`, one
//! rounding fewer than `exp(−z²/2 − ln√(2π))`; `ln φ` bit-identical to the
//! former hand-written one). `Φ`, `ln Φ` and `φ/Φ` stay here:
//! statrs' `Φ = ½ erfc(−z/√2)` has relative errors up to ~1e-10 (measured
//! 1.0e-10 at z = −0.75 and 7e-11 in the lower tail against 50-digit mpmath;
//! ours ≤ 1e-15) and it has no `ln Φ` (ln of its `Φ` is −∞ below
//! z ≈ −38.5) nor `φ/Φ`. The quantile `Φ⁻¹` is statrs' `inverse_cdf`
//! (5e-16 relative; it replaced Acklam's approximation with a Halley step,
//! 9e-16), reflected here so that antisymmetry holds by construction. Figures:
//! `tests/test_distribution_accuracy_vs_statrs.rs`.

use statrs::distribution::{Continuous, ContinuousCDF, Normal};

/// For `|z| > 1.5` the tails use the Mills-ratio continued fraction, inside
/// the positive-term series of `erf`.
const TAIL: f64 = 1.5;

/// Terms of the continued fraction; 200 give machine precision for
/// `x >= 1.5` (checked against 40-digit mpmath values: < 1e-16 relative).
const CF_TERMS: u32 = 200;

/// Mills ratio `R(x) = Φ(−x)/φ(x)` for `x >= 1.5` by the continued fraction
/// `R(x) = 1/(x + 1/(x + 2/(x + 3/(x + …))))` evaluated backwards.
fn mills_ratio(x: f64) -> f64 {
    let mut t = x;
    for k in (1..=CF_TERMS).rev() {
        t = x + f64::from(k) / t;
    }
    1.0 / t
}

/// `erf(x)` for `|x| <= 1.07` by the positive-term series
/// `erf x = (2/√π) e^{−x²} Σ_n 2ⁿ x^{2n+1} / (1·3·…·(2n+1))` (no cancellation).
fn erf_series(x: f64) -> f64 {
    let x2 = x * x;
    let mut term = x;
    let mut sum = x;
    let mut n = 0.0;
    while term.abs() > 1e-17 * sum.abs() && n < 100.0 {
        n += 1.0;
        term *= 2.0 * x2 / (2.0 * n + 1.0);
        sum += term;
    }
    std::f64::consts::FRAC_2_SQRT_PI * (-x2).exp() * sum
}

/// Standard normal density `φ(z) = exp(−z²/2)/√(2π)` (statrs' `Normal::pdf`).
#[must_use]
pub fn normal_pdf(z: f64) -> f64 {
    Normal::standard().pdf(z)
}

/// Natural logarithm of the standard normal density, `−z²/2 − ln√(2π)`
/// (statrs' `Normal::ln_pdf`).
#[must_use]
pub fn normal_ln_pdf(z: f64) -> f64 {
    Normal::standard().ln_pdf(z)
}

/// Standard normal CDF: `½(1 + erf(z/√2))` for `|z| <= 1.5`, `φ(z)·R(−z)`
/// below and `1 − φ(z)·R(z)` above (`R` the Mills ratio by continued
/// fraction); relative accuracy ~1e-15 until underflow.
#[must_use]
pub fn normal_cdf(z: f64) -> f64 {
    if z < -TAIL {
        normal_pdf(z) * mills_ratio(-z)
    } else if z > TAIL {
        1.0 - normal_pdf(z) * mills_ratio(z)
    } else {
        0.5 * (1.0 + erf_series(z / std::f64::consts::SQRT_2))
    }
}

/// `ln Φ(z)`, finite for every finite `z` (never `ln 0`).
///
/// * `z < −1.5`: `ln φ(z) + ln R(−z)` (no underflow: `ln φ` is a polynomial);
/// * `|z| <= 1.5`: `ln Φ(z)`;
/// * `z > 1.5`: `ln_1p(−φ(z)·R(z))`, accurate where `Φ ≈ 1`.
///
/// `NaN` maps to `NaN`; `+∞` to 0 and `−∞` to `−∞`.
#[must_use]
pub fn normal_ln_cdf(z: f64) -> f64 {
    if z.is_nan() {
        f64::NAN
    } else if z == f64::NEG_INFINITY {
        f64::NEG_INFINITY
    } else if z == f64::INFINITY {
        0.0
    } else if z < -TAIL {
        normal_ln_pdf(z) + mills_ratio(-z).ln()
    } else if z <= TAIL {
        normal_cdf(z).ln()
    } else {
        (-normal_pdf(z) * mills_ratio(z)).ln_1p()
    }
}

/// Inverse Mills ratio `λ(z) = φ(z)/Φ(z)`: `1/R(−z)` for `z < −1.5` (≈ `−z`),
/// else `φ(z)/Φ(z)`; finite everywhere, → 0 for large positive `z`.
#[must_use]
pub fn inverse_mills_ratio(z: f64) -> f64 {
    if z < -TAIL {
        1.0 / mills_ratio(-z)
    } else {
        normal_pdf(z) / normal_cdf(z)
    }
}

/// Standard normal quantile `Φ⁻¹(p)`: statrs' `Normal::inverse_cdf`
/// (`−√2·erfc⁻¹(2p)`, Boost's rational approximations of `erfc⁻¹`; within
/// 5e-16 relative of 50-digit mpmath on `p ∈ [1e-300, 0.99]`), evaluated on
/// the lower half `p <= ½` and reflected (`Φ⁻¹(p) = −Φ⁻¹(1 − p)`, `1 − p`
/// exact for `p >= ½`) so that it is exactly antisymmetric.
///
/// `p = 0` gives `−∞`, `p = 1` gives `+∞`; `p` outside `[0, 1]` or `NaN`
/// gives `NaN`.
#[must_use]
pub fn normal_quantile(p: f64) -> f64 {
    if p.is_nan() || !(0.0..=1.0).contains(&p) {
        f64::NAN
    } else if p == 0.0 {
        f64::NEG_INFINITY
    } else if p == 1.0 {
        f64::INFINITY
    } else if p > 0.5 {
        -Normal::standard().inverse_cdf(1.0 - p)
    } else {
        Normal::standard().inverse_cdf(p)
    }
}
