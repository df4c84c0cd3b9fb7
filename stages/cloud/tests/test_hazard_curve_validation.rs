//! Hazard-curve validation and the log-log interpolation.
//!
//! Source: the validation rules and interpolation documented on
//! `HazardCurve`. Exact error variants; interpolation of a power law is
//! exact to 1e-14 relative; serde goes through the same validation.

use rockfrag_cloud::{CloudError, HazardCurve};

#[test]
fn invalid_curves_are_rejected_with_values() {
    use CloudError::*;
    let cases: Vec<(Vec<f64>, Vec<f64>, CloudError)> = vec![
        (vec![0.1, 0.2], vec![1e-2], HazardLengthMismatch { im_len: 2, mafe_len: 1 }),
        (vec![0.1], vec![1e-2], HazardTooShort { len: 1 }),
        (vec![], vec![], HazardTooShort { len: 0 }),
        (vec![0.0, 0.2], vec![1e-2, 1e-3], HazardInvalidIm { index: 0, value: 0.0 }),
        (vec![0.1, f64::INFINITY], vec![1e-2, 1e-3], HazardInvalidIm { index: 1, value: f64::INFINITY }),
        (vec![0.1, 0.1], vec![1e-2, 1e-3], HazardImNotIncreasing { index: 1, previous: 0.1, value: 0.1 }),
        (vec![0.2, 0.1], vec![1e-2, 1e-3], HazardImNotIncreasing { index: 1, previous: 0.2, value: 0.1 }),
        (vec![0.1, 0.2], vec![1e-2, 0.0], HazardInvalidMafe { index: 1, value: 0.0 }),
        (vec![0.1, 0.2], vec![-1.0, 0.1], HazardInvalidMafe { index: 0, value: -1.0 }),
        (vec![0.1, 0.2], vec![1e-3, 1e-2], HazardMafeIncreasing { index: 1, previous: 1e-3, value: 1e-2 }),
    ];
    for (im, mafe, want) in cases {
        assert_eq!(HazardCurve::new(im.clone(), mafe.clone()), Err(want), "{im:?} {mafe:?}");
    }
    // Flat segments are allowed (non-increasing).
    assert!(HazardCurve::new(vec![0.1, 0.2, 0.3], vec![1e-2, 1e-2, 1e-3]).is_ok());
}

#[test]
fn interpolation_is_log_log_linear() {
    let (k0, k) = (1e-4, 2.7);
    let im = vec![0.05, 0.2, 1.0, 3.0];
    let mafe: Vec<f64> = im.iter().map(|&x: &f64| k0 * x.powf(-k)).collect();
    let h = HazardCurve::new(im, mafe).unwrap();
    for &x in &[0.05, 0.07, 0.2, 0.55, 1.0, 2.9, 3.0] {
        let want = k0 * f64::powf(x, -k);
        let got = h.mafe_at(x).unwrap();
        assert!(((got - want) / want).abs() < 1e-14, "λ({x}) = {got} vs {want}");
    }
    assert_eq!(h.mafe_at(0.049), None);
    assert_eq!(h.mafe_at(3.01), None);
    assert_eq!(h.mafe_at(f64::NAN), None);
    // Between two nodes: geometric-mean IM gets the geometric-mean MAFE.
    let h = HazardCurve::new(vec![0.1, 0.4], vec![1e-2, 1e-4]).unwrap();
    assert!((h.mafe_at(0.2).unwrap() - 1e-3).abs() < 1e-17);
}

#[test]
fn serde_roundtrip_and_validation_on_deserialisation() {
    let h = HazardCurve::new(vec![0.1, 0.4], vec![1e-2, 1e-4]).unwrap();
    let json = serde_json::to_string(&h).unwrap();
    assert_eq!(json, r#"{"im":[0.1,0.4],"mafe":[0.01,0.0001]}"#);
    assert_eq!(serde_json::from_str::<HazardCurve>(&json).unwrap(), h);
    let bad = r#"{"im":[0.4,0.1],"mafe":[0.01,0.0001]}"#;
    let err = serde_json::from_str::<HazardCurve>(bad).unwrap_err().to_string();
    assert!(err.contains("strictly increasing"), "{err}");
}
