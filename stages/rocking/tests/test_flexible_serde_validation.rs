//! The flexible oscillator serialises inside `Model` like the other models, re-validates on
//! deserialisation, rejects invalid parameters, and exposes the thesis' derived quantities
//! (eq 5.5–5.6, 5.41). Exact / 1e-14 relative checks.
use rockfrag_rocking::*;

#[test]
fn serde_round_trip_and_validation() {
    let o = FlexibleOscillator::new(
        FlexibleOscillatorParameters::new(0.15, 1.0, 10.0, 0.02)
            .with_damping(0.02, 0.01)
            .with_inerter(InerterConfiguration::ClutchedPair { apparent_mass_ratio: 0.5 })
            .with_impact_model(FlexibleImpactModel::AdaptedAdj),
    )
    .unwrap();
    let m = Model::from(o);
    let json = serde_json::to_string(&m).unwrap();
    assert!(json.contains("\"model\":\"flexible_oscillator\""), "{json}");
    let back: Model = serde_json::from_str(&json).unwrap();
    assert_eq!(back, m);
    let bad = json.replace("\"natural_frequency\":10.0", "\"natural_frequency\":-1.0");
    assert!(serde_json::from_str::<Model>(&bad).is_err());
    for p in [
        FlexibleOscillatorParameters::new(0.0, 1.0, 10.0, 0.02),
        FlexibleOscillatorParameters::new(0.15, 0.0, 10.0, 0.02),
        FlexibleOscillatorParameters::new(0.15, 1.0, f64::NAN, 0.02),
        FlexibleOscillatorParameters::new(0.15, 1.0, 10.0, -0.1),
        FlexibleOscillatorParameters::new(0.15, 1.0, 10.0, 0.02).with_damping(0.02, 1.5),
        FlexibleOscillatorParameters::new(0.15, 1.0, 10.0, 0.02).with_inerter(InerterConfiguration::Single { apparent_mass_ratio: -1.0 }),
    ] {
        assert!(FlexibleOscillator::new(p).is_err(), "{p:?}");
    }
    // Initial deformation serialises only when non-zero and round-trips.
    let init = InitialState::at_rest().with_deformation(0.01, -0.2).unwrap();
    let j = serde_json::to_string(&init).unwrap();
    assert_eq!(serde_json::from_str::<InitialState>(&j).unwrap(), init);
    assert!(!serde_json::to_string(&InitialState::at_rest()).unwrap().contains("deformation"));
    assert!(serde_json::from_str::<InitialState>("{\"rotation_rad\":0.0,\"angular_velocity_rad_s\":0.0}").is_ok());
    // Geometry and derived quantities.
    let (r0, b, h, w) = (GRAVITY, o.half_width(), o.height(), 10.0);
    assert!((o.half_diagonal() - r0).abs() < 1e-14 * r0);
    assert!((b - r0 * 0.15f64.sin()).abs() < 1e-14 && (h - r0 * 0.15f64.cos()).abs() < 1e-14);
    let ucr = GRAVITY * b / (w * w * h + GRAVITY);
    assert!((o.static_critical_deformation() - ucr).abs() < 1e-15);
    let ud = 0.3;
    let expected = (GRAVITY * b - 2.0 * h * 0.02 * w * ud) / (w * w * h + GRAVITY);
    assert!((o.critical_deformation(ud, 1.0, 0.02) - expected).abs() < 1e-15);
    let wup = ((r0 * r0 + h * h * 0.5) / (b * b * 1.5)).sqrt() * w;
    assert!((o.uplifted_frequency() - wup).abs() < 1e-12 * wup);
    assert!((m.uplift_threshold() - w * w * ucr).abs() < 1e-14);
}
