//! The standard normal cumulative distribution function Φ.

use std::f64::consts::SQRT_2;

/// Standard normal CDF, `Φ(x) = ½·erfc(−x/√2)`.
///
/// `erfc` is `statrs::function::erf::erfc`, a port of the Boost.Math
/// rational (minimax) approximations, accurate to a few ulp in *relative*
/// terms over the whole real line; writing Φ through `erfc` (not
/// `1 + erf`) keeps the lower tail accurate in relative terms too
/// (`Φ(−10) ≈ 7.6e-24` to ~1e-15 relative). Tested against 40-digit values
/// (`tests/test_normal_cdf_tabulated.rs`). `Φ(±∞) = 1, 0`; `Φ(NaN) = NaN`.
pub fn standard_normal_cdf(x: f64) -> f64 {
    0.5 * statrs::function::erf::erfc(-x / SQRT_2)
}
