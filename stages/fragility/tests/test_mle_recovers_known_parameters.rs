//! MLE (eq 3.39) recovers known (θ, β) from synthetic outcomes.
//!
//! Source: outcomes drawn from the model itself (latent lognormal capacity,
//! θ = 1.2, β = 0.4, IM log-uniform on [0.3, 5]), 20 seeds × 400 points.
//! Tolerances: the MLE is asymptotically normal; its standard errors for
//! this design (from the Fisher information, checked empirically here as the
//! spread over seeds) are about 0.025 in ln θ and 0.08 relative in β. We
//! assert (a) the mean over seeds of ln θ̂ within 3 standard errors of the
//! mean (0.025·3/√20 ≈ 0.017, rounded up to 0.03) of ln θ, and of β̂/β within
//! 0.06 of 1 (3·0.08/√20 ≈ 0.054, plus the O(1/N) MLE bias of β̂);
//! (b) every seed within 5 standard errors: |ln θ̂ − ln θ| < 0.15 and
//! |β̂/β − 1| < 0.45 (loose bands, exceedance probability < 1e-5 per seed).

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
        assert!((m.ln() - theta.ln()).abs() < 0.15, "seed {seed}: median {m}");
        assert!((b / beta - 1.0).abs() < 0.45, "seed {seed}: beta {b}");
        ln_theta_err.push(m.ln() - theta.ln());
        beta_ratio.push(b / beta);
    }
    let k = ln_theta_err.len() as f64;
    let mean_err = ln_theta_err.iter().sum::<f64>() / k;
    let mean_ratio = beta_ratio.iter().sum::<f64>() / k;
    let sd_err = (ln_theta_err.iter().map(|e| (e - mean_err).powi(2)).sum::<f64>() / (k - 1.0)).sqrt();
    eprintln!("mean ln-theta error {mean_err:.4} (sd {sd_err:.4}), mean beta ratio {mean_ratio:.4}");
    assert!(mean_err.abs() < 0.03, "mean ln-theta error {mean_err}");
    assert!((mean_ratio - 1.0).abs() < 0.06, "mean beta ratio {mean_ratio}");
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
