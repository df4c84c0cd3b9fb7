//! Degenerate data give a `Degenerate` status (never an error or a panic);
//! invalid data give errors naming the offending value.
//!
//! Source: existence conditions of the probit MLE (Albert & Anderson 1984:
//! no MLE under complete or quasi-complete separation). Exact comparisons.

mod common;

use proptest::prelude::*;
use rockfrag_fragility::{fit_lognormal, DegenerateReason, FitStatus, FragilityError, MleSettings};

fn status(im: &[f64], y: &[u8]) -> FitStatus {
    fit_lognormal(im, y, &MleSettings::default())
        .unwrap()
        .status
}

#[test]
fn one_class_data() {
    let im = [0.5, 1.0, 2.0];
    assert_eq!(
        status(&im, &[0, 0, 0]),
        FitStatus::Degenerate {
            reason: DegenerateReason::AllOutcomesZero
        }
    );
    assert_eq!(
        status(&im, &[1, 1, 1]),
        FitStatus::Degenerate {
            reason: DegenerateReason::AllOutcomesOne
        }
    );
    assert_eq!(
        status(&[1.0], &[1]),
        FitStatus::Degenerate {
            reason: DegenerateReason::AllOutcomesOne
        }
    );
}

#[test]
fn separated_and_quasi_separated_data() {
    let fit = fit_lognormal(
        &[0.5, 0.8, 1.2, 2.0],
        &[0, 0, 1, 1],
        &MleSettings::default(),
    )
    .unwrap();
    assert_eq!(
        fit.status,
        FitStatus::Degenerate {
            reason: DegenerateReason::PerfectlySeparated {
                max_im_without: 0.8,
                min_im_with: 1.2
            }
        }
    );
    assert_eq!(
        (fit.median, fit.beta, fit.log_likelihood),
        (None, None, None)
    );
    // A tie at the boundary (quasi-complete separation).
    assert!(matches!(
        status(&[0.5, 1.0, 1.0, 2.0], &[0, 0, 1, 1]),
        FitStatus::Degenerate {
            reason: DegenerateReason::PerfectlySeparated { .. }
        }
    ));
    // All IMs equal with mixed outcomes: β not identifiable.
    assert!(matches!(
        status(&[1.0, 1.0, 1.0], &[0, 1, 0]),
        FitStatus::Degenerate {
            reason: DegenerateReason::PerfectlySeparated { .. }
        }
    ));
}

#[test]
fn anti_ordered_data_have_unbounded_dispersion() {
    // Exceedances only at low IM: the best increasing fragility is flat (β → ∞).
    let s = status(&[0.5, 0.8, 1.2, 2.0], &[1, 1, 0, 0]);
    assert!(
        matches!(
            s,
            FitStatus::Degenerate {
                reason: DegenerateReason::UnboundedDispersion { .. }
            }
        ),
        "{s:?}"
    );
}

#[test]
fn invalid_inputs_name_the_offending_value() {
    let s = MleSettings::default();
    assert_eq!(fit_lognormal(&[], &[], &s), Err(FragilityError::EmptyData));
    assert_eq!(
        fit_lognormal(&[1.0, 0.0], &[0, 1], &s),
        Err(FragilityError::NonPositiveIm {
            index: 1,
            value: 0.0
        })
    );
    assert_eq!(
        fit_lognormal(&[1.0, 2.0], &[0, 2], &s),
        Err(FragilityError::InvalidOutcome { index: 1, value: 2 })
    );
    assert_eq!(
        fit_lognormal(&[1.0], &[0, 1], &s),
        Err(FragilityError::LengthMismatch {
            ims: 1,
            outcomes: 2
        })
    );
    assert!(matches!(
        fit_lognormal(&[f64::NAN], &[0], &s),
        Err(FragilityError::NonPositiveIm { index: 0, .. })
    ));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Any valid small data set: a result (never a panic); a non-degenerate
    /// fit has finite positive parameters and a finite log-likelihood <= 0.
    #[test]
    fn never_panics_on_valid_data(seed in any::<u64>(), n in 1usize..12) {
        let mut rng = common::SplitMix64::new(seed);
        let im: Vec<f64> = (0..n).map(|_| (6.0 * rng.uniform() - 3.0).exp()).collect();
        let y: Vec<u8> = (0..n).map(|_| u8::from(rng.uniform() < 0.5)).collect();
        let fit = fit_lognormal(&im, &y, &MleSettings::default()).unwrap();
        if !matches!(fit.status, FitStatus::Degenerate { .. }) {
            let (m, b, l) = (fit.median.unwrap(), fit.beta.unwrap(), fit.log_likelihood.unwrap());
            prop_assert!(m.is_finite() && m > 0.0 && b.is_finite() && b > 0.0);
            prop_assert!(l.is_finite() && l <= 0.0);
        }
    }
}
