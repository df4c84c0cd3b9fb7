//! Settings are validated on construction and on deserialisation; cloud
//! inputs are validated with the offending values. Exact comparisons.

use rockfrag_fragility::{
    cloud_to_ida, CloudFit, CloudPoint, CloudToIdaSettings, FragilityError, MleSettings,
    RerunOutcome,
};

#[test]
fn mle_settings() {
    assert!(MleSettings::new(100, 1e-8, 50.0).is_ok());
    assert!(matches!(
        MleSettings::new(0, 1e-8, 50.0),
        Err(FragilityError::InvalidSetting {
            name: "max_iterations",
            ..
        })
    ));
    assert!(matches!(
        MleSettings::new(10, -1.0, 50.0),
        Err(FragilityError::InvalidSetting { name: "gradient_tolerance", value, .. }) if value == -1.0
    ));
    let json = serde_json::to_string(&MleSettings::default()).unwrap();
    assert_eq!(
        serde_json::from_str::<MleSettings>(&json).unwrap(),
        MleSettings::default()
    );
    assert!(serde_json::from_str::<MleSettings>(
        r#"{"max_iterations":0,"gradient_tolerance":1e-6,"max_beta":100.0}"#
    )
    .is_err());
}

#[test]
fn cloud_to_ida_settings() {
    let d = CloudToIdaSettings::default();
    assert_eq!(
        (
            d.min_records(),
            d.max_scale(),
            d.im_box_factor(),
            d.dcr_box_factor()
        ),
        (20, 1.5, 0.25, 0.5)
    );
    assert!(matches!(
        d.with_max_scale(1.0),
        Err(FragilityError::InvalidSetting {
            name: "max_scale",
            ..
        })
    ));
    assert!(matches!(
        d.with_min_records(0),
        Err(FragilityError::InvalidSetting {
            name: "min_records",
            ..
        })
    ));
    assert!(matches!(
        d.with_widening(0.9, 3),
        Err(FragilityError::InvalidSetting {
            name: "widening_factor",
            ..
        })
    ));
    assert!(matches!(
        d.with_refinement(2, 0.0),
        Err(FragilityError::InvalidSetting {
            name: "tolerance",
            ..
        })
    ));
    assert!(matches!(
        d.with_box_factors(0.25, f64::NAN),
        Err(FragilityError::InvalidSetting {
            name: "dcr_box_factor",
            ..
        })
    ));
    let s: CloudToIdaSettings = serde_json::from_str(r#"{"min_records":5}"#).unwrap();
    assert_eq!(s, d.with_min_records(5).unwrap());
    assert!(serde_json::from_str::<CloudToIdaSettings>(r#"{"max_scale":0.5}"#).is_err());
}

#[test]
fn cloud_inputs() {
    assert!(
        matches!(CloudFit::new(0.0, -1.0, 0.3), Err(FragilityError::InvalidCloudFit { b, .. }) if b == -1.0)
    );
    assert!(matches!(
        CloudFit::new(0.0, 1.0, 0.0),
        Err(FragilityError::InvalidCloudFit { .. })
    ));
    let p = |record, im, dcr| CloudPoint { record, im, dcr };
    assert_eq!(
        CloudFit::from_points(&[p(0, 1.0, 1.0), p(1, -2.0, 1.0), p(2, 3.0, 1.0)]),
        Err(FragilityError::NonPositiveIm {
            index: 1,
            value: -2.0
        })
    );
    assert_eq!(
        CloudFit::from_points(&[p(0, 1.0, 1.0), p(1, 2.0, 0.0), p(2, 3.0, 1.0)]),
        Err(FragilityError::NonPositiveDcr {
            index: 1,
            value: 0.0
        })
    );
    assert_eq!(
        CloudFit::from_points(&[p(4, 1.0, 1.0), p(5, 2.0, 1.5), p(4, 3.0, 1.0)]),
        Err(FragilityError::DuplicateRecord {
            record: 4,
            first: 0,
            second: 2
        })
    );
    assert_eq!(
        CloudFit::from_points(&[p(0, 1.0, 1.0), p(1, 2.0, 2.0)]),
        Err(FragilityError::TooFewCloudPoints { count: 2 })
    );
    assert_eq!(CloudFit::from_points(&[]), Err(FragilityError::EmptyData));
    let fit = CloudFit::new(0.0, 1.0, 0.3).unwrap();
    let mut never = |_: usize, _: f64| -> RerunOutcome { unreachable!() };
    assert_eq!(
        cloud_to_ida(&[], &fit, &CloudToIdaSettings::default(), &mut never),
        Err(FragilityError::EmptyData)
    );
}

#[test]
fn cloud_regression_recovers_exact_coefficients() {
    // Source: OLS algebra. ln DCR = 0.7 + 1.3 ln IM ± 0.2 alternating on a
    // symmetric design: residuals ±0.2 are orthogonal to (1, ln IM), so
    // ln a = 0.7, b = 1.3, β = √(N·0.04/(N−2)) exactly (1e-12).
    let xs = [-1.5f64, -0.5, 0.5, 1.5, -1.25, -0.25, 0.75, 1.75];
    let signs = [1.0, -1.0, -1.0, 1.0, 1.0, -1.0, -1.0, 1.0];
    let pts: Vec<CloudPoint> = xs
        .iter()
        .zip(signs)
        .enumerate()
        .map(|(i, (&x, s))| CloudPoint {
            record: i,
            im: x.exp(),
            dcr: (0.7 + 1.3 * x + 0.2 * s).exp(),
        })
        .collect();
    // Check orthogonality of the chosen signs to (1, x) first.
    assert_eq!(signs.iter().sum::<f64>(), 0.0);
    assert!(xs.iter().zip(signs).map(|(x, s)| x * s).sum::<f64>().abs() < 1e-15);
    let fit = CloudFit::from_points(&pts).unwrap();
    assert!((fit.ln_a() - 0.7).abs() < 1e-12 && (fit.b() - 1.3).abs() < 1e-12);
    assert!((fit.beta() - (8.0 * 0.04 / 6.0f64).sqrt()).abs() < 1e-12);
    assert!((fit.im_at_dcr1() - (-0.7f64 / 1.3).exp()).abs() < 1e-12);
}
