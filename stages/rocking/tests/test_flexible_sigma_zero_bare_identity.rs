//! σ = 0 (single or clutched) is bit-identical to the bare flexible oscillator (no inerter),
//! for both impact models, under a sine pulse that uplifts it. Tolerance: exact equality.
use rockfrag_rocking::*;

#[test]
fn sigma_zero_equals_bare() {
    for impact in [FlexibleImpactModel::Vvel, FlexibleImpactModel::AdaptedAdj] {
        let base = FlexibleOscillatorParameters::new(0.2, 1.5, 15.0, 0.02).with_impact_model(impact);
        let bare = FlexibleOscillator::new(base).unwrap();
        let exc = SinePulse::new(2.0 * GRAVITY * 0.2f64.tan(), 8.0 * 1.5, 6.0).unwrap();
        let s = SolverSettings::default();
        let rb = simulate(&Model::from(bare), &exc, &InitialState::at_rest(), &s, false).response;
        assert!(rb.uplifted && rb.impacts > 0, "{impact:?}: {rb:?}");
        for inerter in [InerterConfiguration::Single { apparent_mass_ratio: 0.0 }, InerterConfiguration::ClutchedPair { apparent_mass_ratio: 0.0 }] {
            let o = FlexibleOscillator::new(base.with_inerter(inerter)).unwrap();
            let r = simulate(&Model::from(o), &exc, &InitialState::at_rest(), &s, false).response;
            assert_eq!(r, rb, "{impact:?} {inerter:?}");
        }
        eprintln!("{impact:?}: theta_max {:.6e}, u_max {:.6e}, impacts {}", rb.peak_rotation_rad, rb.peak_deformation_m.unwrap(), rb.impacts);
    }
}
