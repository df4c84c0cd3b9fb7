//! σ = 0 reproduces the bare model exactly: single inerter, clutched pair and r_σ (eq 3.29 → eq 3.4)
//! with σ = 0 give bit-identical responses and histories to the bare block / wall (tolerance: 0,
//! bit-identical; source: eq 3.16–3.17 and 4.27–4.28 reduce to eq 3.2 / 4.23 at σ = 0).
use rockfrag_rocking::*;

#[test]
fn block_sigma_zero_is_bit_identical_to_bare() {
    let alpha: f64 = 10f64.to_radians();
    let exc = SinePulse::new(1.5 * GRAVITY * alpha, 4.0 * (3.0 * GRAVITY / 12.0f64).sqrt(), 4.0).unwrap();
    let settings = SolverSettings::default();
    let bare = Model::from(RigidBlock::new(RigidBlockParameters::new(alpha, 3.0)).unwrap());
    let reference = simulate(&bare, &exc, &InitialState::at_rest(), &settings, true);
    assert!(reference.response.uplifted && reference.response.impacts > 0);
    for inerter in [InerterConfiguration::Single { apparent_mass_ratio: 0.0 }, InerterConfiguration::ClutchedPair { apparent_mass_ratio: 0.0 }] {
        for restitution in [BlockRestitution::Housner, BlockRestitution::InerterCorrected] {
            let m = Model::from(RigidBlock::new(RigidBlockParameters::new(alpha, 3.0).with_inerter(inerter).with_restitution(restitution, RestitutionConvention::EnergyRatio)).unwrap());
            let sim = simulate(&m, &exc, &InitialState::at_rest(), &settings, true);
            assert_eq!(sim.response, reference.response, "{inerter:?} {restitution:?}");
            assert_eq!(sim.history, reference.history, "{inerter:?} {restitution:?}");
        }
    }
}

#[test]
fn wall_sigma_zero_is_bit_identical_to_bare() {
    let alpha: f64 = 10f64.to_radians();
    let p = PostTensionedWallParameters::new(alpha, 9.0, 5.0, 1.5 / alpha.tan().powi(2), 5.0);
    let bare = PostTensionedWall::new(p).unwrap();
    let exc = RickerWavelet::centred(9.0 * GRAVITY * alpha.tan() / 5.0, 4.0 * bare.frequency_parameter(), 6.0).unwrap();
    let settings = SolverSettings::default();
    let reference = simulate(&Model::from(bare), &exc, &InitialState::at_rest(), &settings, true);
    assert!(reference.response.uplifted);
    for inerter in [InerterConfiguration::Single { apparent_mass_ratio: 0.0 }, InerterConfiguration::ClutchedPair { apparent_mass_ratio: 0.0 }] {
        let w = PostTensionedWall::new(p.with_inerter(inerter)).unwrap();
        let sim = simulate(&Model::from(w), &exc, &InitialState::at_rest(), &settings, true);
        assert_eq!(sim.response, reference.response);
        assert_eq!(sim.history, reference.history);
    }
}
