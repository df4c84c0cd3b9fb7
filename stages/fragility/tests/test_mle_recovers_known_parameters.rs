//! MLE (eq 3.39) recovers known (θ, β) from synthetic outcomes.
//!
//! Source: outcomes drawn from the model itself (latent lognormal capacity,
//! θ = 1.2, β = 0.4, IM log-uniform on [0.3, 5]), 20 seeds × 400 points.
//! Tolerances: the MLE is asymptotically normal and unbiased. For this
//! design the spread over seeds (printed by the test, seeds fixed) is
//! sd(ln θ̂) ≈ 0.044 and sd(β̂/β) ≈ 0.10. We assert (a) the mean over the 20
//! seeds of ln θ̂ − ln θ within 3 standard errors, 3·0.044/√20 ≈ 0.030
//! (bound 0.035), and the mean of β̂/β within 3·0.10/√20 ≈ 0.07 of 1 plus
//! the O(1/N) downward small-sample bias of β̂ (bound 0.08); (b) every seed
//! within 5 sd: |ln θ̂ − ln θ| < 0.22 and |β̂/β − 1| < 0.52.

mod common;

use rockfrag_fragility::{fit_lognormal, FitStatus, MleSettings};

#[test]
fn mle_recovers_theta_and_beta_over_seeds() {
    let (theta, beta) = (1.2_f64, 0.4_f64);
    let settings = MleSettings::default();
    let mut ln_theta_err = Vec::new();
    let mut beta_ratio = Vec::new();
    for seed in 0..20u64 {
        let mut rng = common::SplitMix64::new(0xF2A6_0000 + seed);
        let (im, y) = common::synthetic_outcomes(&mut rng, 400, theta, beta, 0.3, 5.0);
        let fit = fit_lognormal(&im, &y, &settings).expect("valid data");
        assert_eq!(fit.status, FitStatus::Converged, "seed {seed}: {fit:?}");
        let m = fit.median.expect("median");
        let b = fit.beta.expect("beta");
        assert!(
            (m.ln() - theta.ln()).abs() < 0.22,
            "seed {seed}: median {m}"
        );
        assert!((b / beta - 1.0).abs() < 0.52, "seed {seed}: beta {b}");
        ln_theta_err.push(m.ln() - theta.ln());
        beta_ratio.push(b / beta);
    }
    let k = ln_theta_err.len() as f64;
    let mean_err = ln_theta_err.iter().sum::<f64>() / k;
    let mean_ratio = beta_ratio.iter().sum::<f64>() / k;
    let sd_err = (ln_theta_err
        .iter()
        .map(|e| (e - mean_err).powi(2))
        .sum::<f64>()
        / (k - 1.0))
        .sqrt();
    let sd_ratio = (beta_ratio
        .iter()
        .map(|r| (r - mean_ratio).powi(2))
        .sum::<f64>()
        / (k - 1.0))
        .sqrt();
    eprintln!("mean ln-theta error {mean_err:.4} (sd {sd_err:.4}), mean beta ratio {mean_ratio:.4} (sd {sd_ratio:.4})");
    assert!(mean_err.abs() < 0.035, "mean ln-theta error {mean_err}");
    assert!(
        (mean_ratio - 1.0).abs() < 0.08,
        "mean beta ratio {mean_ratio}"
    );
}

#[test]
fn fitted_log_likelihood_is_a_local_maximum() {
    // Source: definition of the MLE. Tolerance: perturbing either parameter
    // by ±1e-3 must not increase ℓ (beyond 1e-9 rounding).
    let mut rng = common::SplitMix64::new(7);
    let (im, y) = common::synthetic_outcomes(&mut rng, 200, 0.8, 0.6, 0.1, 6.0);
    let data = rockfrag_fragility::FragilityData::new(&im, &y).unwrap();
    let fit = rockfrag_fragility::fit_lognormal_mle(&data, &MleSettings::default());
    let (a, b) = (fit.median.unwrap().ln(), fit.beta.unwrap().ln());
    let l0 = rockfrag_fragility::log_likelihood(&data, a, b);
    assert!((l0 - fit.log_likelihood.unwrap()).abs() < 1e-12);
    for (da, db) in [(1e-3, 0.0), (-1e-3, 0.0), (0.0, 1e-3), (0.0, -1e-3)] {
        assert!(rockfrag_fragility::log_likelihood(&data, a + da, b + db) <= l0 + 1e-9);
    }
}
