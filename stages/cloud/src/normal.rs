//! The standard normal cumulative distribution function Φ, shared with `rockfrag-fragility`
//! (one implementation for the whole project: an all-positive erf series for |z| ≤ 1.5 and the
//! Mills-ratio continued fraction beyond, accurate to ~1e-15; statrs 0.19's Φ = ½ erfc is only
//! ~1e-10 accurate and is not used — see rockfrag-fragility's
//! `tests/test_distribution_accuracy_vs_statrs.rs`).

/// Standard normal CDF Φ(x). `Φ(±∞) = 1, 0`; `Φ(NaN) = NaN`.
pub fn standard_normal_cdf(x: f64) -> f64 {
    rockfrag_fragility::normal_cdf(x)
}
