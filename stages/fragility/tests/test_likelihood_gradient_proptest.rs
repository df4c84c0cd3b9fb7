//! Analytic gradient of the eq 3.39 log-likelihood vs central finite
//! differences.
//!
//! Source: calculus (the gradient formula in the crate docs). Tolerance:
//! |g_fd − g| <= 1e-6·max(|g|, 1) per component, with step h = 1e-5: the
//! truncation error h²·ℓ'''/6 and the rounding error ε·|ℓ|/h are both
//! < 1e-8 for these data sizes. 64 random cases of parameters, IMs and
//! outcomes (seeded PRNG inside each case).

mod common;

use proptest::prelude::*;
use rockfrag_fragility::{log_likelihood, log_likelihood_gradient, FragilityData};

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn gradient_matches_central_differences(
        ln_theta in -2.0f64..2.0,
        ln_beta in (0.1f64).ln()..(2.0f64).ln(),
        n in 1usize..80,
        seed in any::<u64>(),
    ) {
        let mut rng = common::SplitMix64::new(seed);
        let im: Vec<f64> = (0..n).map(|_| (4.0 * rng.uniform() - 2.0).exp()).collect();
        let y: Vec<u8> = (0..n).map(|_| u8::from(rng.uniform() < 0.5)).collect();
        let data = FragilityData::new(&im, &y).unwrap();
        let g = log_likelihood_gradient(&data, ln_theta, ln_beta);
        let h = 1e-5;
        let fd = [
            (log_likelihood(&data, ln_theta + h, ln_beta) - log_likelihood(&data, ln_theta - h, ln_beta)) / (2.0 * h),
            (log_likelihood(&data, ln_theta, ln_beta + h) - log_likelihood(&data, ln_theta, ln_beta - h)) / (2.0 * h),
        ];
        for k in 0..2 {
            prop_assert!(
                (fd[k] - g[k]).abs() <= 1e-6 * g[k].abs().max(1.0),
                "component {}: analytic {} vs fd {}", k, g[k], fd[k]
            );
        }
    }
}
