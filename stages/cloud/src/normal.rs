//! The standard normal cumulative distribution function Φ.
//!
//! Two classical expansions, each used where it is accurate in double
//! precision (no fitted coefficients, so nothing to mistranscribe):
//!
//! * `|x| < 2.5` — Marsaglia's (2004) everywhere-convergent series
//!   `Φ(x) = ½ + φ(x)·Σ_{n>=0} x^{2n+1}/(2n+1)!!` (positive terms, ratio
//!   `x²/(2n+3)`; at most ~30 terms), absolute error ~1e-16, relative error
//!   of the lower tail `<= 5e-14` (`Φ(−2.5) ≈ 6e-3`).
//! * `|x| >= 2.5` — the upper tail `Q(t) = 1 − Φ(t) = φ(t)/R(t)` through
//!   Laplace's continued fraction for the Mills ratio,
//!   `R(t) = t + 1/(t + 2/(t + 3/(t + …)))`, evaluated by the modified
//!   Lentz algorithm (Press et al., *Numerical Recipes*, §5.2) to
//!   `|Δ − 1| <= ε`; at most ~70 terms at `t = 2.5`, fewer beyond. Relative
//!   error ~1e-15 in the tail down to `x ≈ −37.5`, below which `Φ` is
//!   subnormal (it underflows to 0 near `x = −38.5`).
//!
//! `φ(t) = e^{−t²/2}/√(2π)` with `t²` split exactly into `hi + lo` (fused
//! multiply–add), so that the rounding of `t²` does not cost `~t²` ulps in the
//! far tail. (`statrs` 0.18's `erfc` was tried first and rejected: its
//! interval constants are truncated to 10 digits, giving `Φ(1)` wrong by
//! 1.4e-11; statrs-dev/statrs PR #412.)
//!
//! Reference: Marsaglia, G. (2004). Evaluating the normal distribution.
//! *J. Stat. Softw.* 11(4), 1–11.

/// `1/√(2π)`.
const FRAC_1_SQRT_2PI: f64 = 0.398_942_280_401_432_7;

/// Switch between the series and the continued fraction.
const SERIES_LIMIT: f64 = 2.5;

/// Iteration cap of the continued fraction (about 70 are needed at the
/// switch point; more would only be reached for pathological rounding).
const MAX_CF_TERMS: usize = 500;

/// Standard normal CDF `Φ(x) = ½·erfc(−x/√2)`, accurate to ~3e-16 absolute
/// everywhere and to `<= 5e-14` relative in the lower tail (~1e-15 below
/// `x = −2.5`; measured against 40-digit mpmath on a 2400-point sweep of
/// `[−38, 9]`).
///
/// `Φ(+∞) = 1`, `Φ(−∞) = 0`, `Φ(NaN) = NaN`. Tested against 40-digit values
/// (`tests/test_normal_cdf_tabulated.rs`).
pub fn standard_normal_cdf(x: f64) -> f64 {
    if x.is_nan() {
        return f64::NAN;
    }
    let t = x.abs();
    if t < SERIES_LIMIT {
        return 0.5 + density(x) * marsaglia_series(x);
    }
    let q = upper_tail(t);
    if x < 0.0 {
        q
    } else {
        1.0 - q
    }
}

/// `φ(t) = e^{−t²/2}/√(2π)` with the rounding error of `t²` compensated.
fn density(t: f64) -> f64 {
    let hi = t * t;
    if !hi.is_finite() {
        return 0.0;
    }
    let lo = t.mul_add(t, -hi); // exact: t² = hi + lo
    FRAC_1_SQRT_2PI * (-0.5 * hi).exp() * (1.0 - 0.5 * lo)
}

/// `Σ_{n>=0} x^{2n+1}/(2n+1)!!`, summed until the terms no longer change it.
fn marsaglia_series(x: f64) -> f64 {
    let x2 = x * x;
    let (mut sum, mut term) = (x, x);
    let mut k = 3.0;
    loop {
        term *= x2 / k;
        let next = sum + term;
        if next == sum {
            return sum;
        }
        sum = next;
        k += 2.0;
    }
}

/// `Q(t) = φ(t)/R(t)` for `t >= 2.5` (Laplace's continued fraction).
fn upper_tail(t: f64) -> f64 {
    if t == f64::INFINITY {
        return 0.0;
    }
    // Modified Lentz for R = t + 1/(t + 2/(t + 3/(t + …))): b_n = t, a_n = n.
    const TINY: f64 = 1e-300;
    let (mut f, mut c, mut d) = (t, t, 0.0);
    for n in 1..=MAX_CF_TERMS {
        let a = n as f64;
        d = t + a * d;
        if d == 0.0 {
            d = TINY;
        }
        c = t + a / c;
        if c == 0.0 {
            c = TINY;
        }
        d = 1.0 / d;
        let delta = c * d;
        f *= delta;
        if (delta - 1.0).abs() <= f64::EPSILON {
            break;
        }
    }
    density(t) / f
}
