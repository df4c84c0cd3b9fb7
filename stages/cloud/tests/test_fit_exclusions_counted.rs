//! Exclusions are counted by reason and errors carry the offending values.
//!
//! Source: the exclusion rules documented on `fit_power_law`. Exact
//! (integer counts, error variants); the fit of the remaining points must be
//! bit-identical to the fit of those points alone.

use rockfrag_cloud::{fit_power_law, CloudError, CloudPoint, ExclusionReason, MIN_POINTS};

fn good() -> Vec<CloudPoint> {
    vec![
        CloudPoint::new(0.1, 0.02),
        CloudPoint::new(0.3, 0.05),
        CloudPoint::new(0.9, 0.4),
        CloudPoint::new(2.0, 0.7),
    ]
}

#[test]
fn exclusions_are_counted_and_ignored() {
    let mut pts = good();
    pts.insert(1, CloudPoint::excluded(0.5, f64::INFINITY, ExclusionReason::Overturned));
    pts.push(CloudPoint::excluded(f64::NAN, f64::NAN, ExclusionReason::Overturned));
    pts.push(CloudPoint::excluded(1.0, 3.0, ExclusionReason::NotConverged));
    pts.push(CloudPoint::excluded(1.0, 3.0, ExclusionReason::NonPositive));
    pts.push(CloudPoint::new(0.0, 0.3)); // IM = 0: automatic NonPositive
    pts.push(CloudPoint::new(0.4, 0.0)); // EDP = 0
    pts.push(CloudPoint::new(0.4, -1.0)); // negative EDP
    let m = fit_power_law(&pts).unwrap();
    assert_eq!(m.n, 4);
    assert_eq!(m.excluded_overturned, 2);
    assert_eq!(m.excluded_not_converged, 1);
    assert_eq!(m.excluded_non_positive, 4);
    let alone = fit_power_law(&good()).unwrap();
    assert_eq!((m.a, m.b, m.beta, m.r_squared), (alone.a, alone.b, alone.beta, alone.r_squared));
    assert_eq!(
        (alone.excluded_overturned, alone.excluded_not_converged, alone.excluded_non_positive),
        (0, 0, 0)
    );
}

#[test]
fn too_few_usable_points_is_an_error() {
    let mut pts = good();
    pts.truncate(2);
    pts.push(CloudPoint::excluded(1.0, 1.0, ExclusionReason::NotConverged));
    pts.push(CloudPoint::new(-1.0, 1.0));
    assert_eq!(
        fit_power_law(&pts),
        Err(CloudError::TooFewPoints { usable: 2, required: MIN_POINTS, excluded: 2 })
    );
    assert!(matches!(
        fit_power_law(&[]),
        Err(CloudError::TooFewPoints { usable: 0, .. })
    ));
    assert!(fit_power_law(&good()[..3]).is_ok());
}

#[test]
fn non_finite_values_report_index_field_and_value() {
    let mut pts = good();
    pts[2].edp = f64::NAN;
    match fit_power_law(&pts) {
        Err(CloudError::NonFinite { index: 2, field: "edp", value }) => assert!(value.is_nan()),
        other => panic!("unexpected {other:?}"),
    }
    let mut pts = good();
    pts[3].im = f64::NEG_INFINITY;
    assert_eq!(
        fit_power_law(&pts),
        Err(CloudError::NonFinite { index: 3, field: "im", value: f64::NEG_INFINITY })
    );
    let msg = fit_power_law(&pts).unwrap_err().to_string();
    assert!(msg.contains("point 3") && msg.contains("im"), "{msg}");
}

#[test]
fn identical_ims_have_zero_variance() {
    let pts: Vec<_> = [0.1, 0.2, 0.3]
        .iter()
        .map(|&edp| CloudPoint::new(0.3, edp))
        .collect();
    assert_eq!(fit_power_law(&pts), Err(CloudError::ZeroImVariance { n: 3, im: 0.3 }));
}
