//! Settings and results survive a JSON round trip, and deserialisation
//! re-validates settings (invalid periods, damping or thresholds are
//! rejected exactly as by the constructors). Exact comparisons (serde_json
//! with `float_roundtrip`).

use rockfrag_ims::{compute, GroundMotion, ImSettings, IntensityMeasures, SpectrumSettings};

#[test]
fn settings_round_trip_and_are_revalidated() {
    let spec = SpectrumSettings::new(vec![0.0, 0.1, 1.0], 0.05).unwrap();
    let settings = ImSettings::new(vec![0.5, 1.5], spec).unwrap();
    let json = serde_json::to_string(&settings).unwrap();
    assert_eq!(
        json,
        r#"{"t_uni_thresholds_m_s2":[0.5,1.5],"spectrum":{"periods":[0.0,0.1,1.0],"damping":0.05}}"#
    );
    let back: ImSettings = serde_json::from_str(&json).unwrap();
    assert_eq!(back, settings);

    let bad_period = r#"{"periods":[0.1,-1.0],"damping":0.05}"#;
    let err = serde_json::from_str::<SpectrumSettings>(bad_period).unwrap_err();
    assert!(err.to_string().contains("period 1"), "{err}");
    let bad_damping = r#"{"periods":[0.1],"damping":1.0}"#;
    assert!(serde_json::from_str::<SpectrumSettings>(bad_damping).is_err());
    let bad_threshold =
        r#"{"t_uni_thresholds_m_s2":[0.0],"spectrum":{"periods":[0.1],"damping":0.05}}"#;
    assert!(serde_json::from_str::<ImSettings>(bad_threshold).is_err());
    let unknown = r#"{"periods":[0.1],"damping":0.05,"extra":1}"#;
    assert!(serde_json::from_str::<SpectrumSettings>(unknown).is_err());
}

#[test]
fn intensity_measures_round_trip() {
    let a: Vec<f64> = (0..400).map(|i| (i as f64 * 0.05).sin() * 2.0).collect();
    let gm = GroundMotion::new(&a, 0.01).unwrap();
    let spec = SpectrumSettings::new(vec![0.0, 0.3, 2.0], 0.05).unwrap();
    let im = compute(&gm, &ImSettings::new(vec![1.0], spec).unwrap());
    let json = serde_json::to_string(&im).unwrap();
    let back: IntensityMeasures = serde_json::from_str(&json).unwrap();
    assert_eq!(back, im);
}
