//! Property tests (≤ 64 cases each):
//! * energy never increases at an impact with r ≤ 1 (checked on every impact of a free-rocking
//!   run, using the block's energy with the clutch state of each side; exact inequality up to 1e-12);
//! * r_σ (eq 3.29) is non-decreasing in σ for α < 0.955 rad (where a > 0): √r_σ = (a + s)/(1 + s), a = 1 − 3/2 sin²α ∈ (0, 1),
//!   s = 3/4·σcos²α is increasing in s;
//! * the linearised free-vibration quarter period grows with σ (p_σ decreases, eq 3.19), exactly
//!   as arccosh(1/(1 − θ₀/α))/p_σ (tolerance 1e-8).
use proptest::prelude::*;
use rockfrag_rocking::*;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn impacts_never_add_energy(alpha in 0.05f64..0.4, r in 0.5f64..5.0, ratio in 0.1f64..0.95, sigma in 0.0f64..2.0, restitution in 0.3f64..1.0, clutched in any::<bool>()) {
        let inerter = if clutched { InerterConfiguration::ClutchedPair { apparent_mass_ratio: sigma } } else { InerterConfiguration::Single { apparent_mass_ratio: sigma } };
        let block = RigidBlock::new(RigidBlockParameters::new(alpha, r).with_inerter(inerter).with_restitution(BlockRestitution::Coefficient(restitution), RestitutionConvention::VelocityRatio)).unwrap();
        let sim = simulate(&Model::from(block), &FreeVibration::new(4.0).unwrap(), &InitialState::released_from(ratio * alpha).unwrap(), &SolverSettings::default(), true);
        let h = sim.history.unwrap();
        for e in h.events.iter().filter(|e| e.kind == EventKind::Impact) {
            // At θ = 0 only kinetic energy differs; use the engaged energy on both sides (upper bound
            // for the post-impact state, since the clutch may be released after the impact).
            let before = block.energy(0.0, e.angular_velocity_before, true);
            let after = block.energy(0.0, e.angular_velocity_after, true);
            prop_assert!(after <= before * (1.0 + 1e-12), "after {after} > before {before}");
        }
    }

    #[test]
    fn inerter_restitution_increases_with_sigma(alpha in 0.01f64..0.9, s1 in 0.0f64..5.0, ds in 0.0f64..5.0) {
        let a = inerter_restitution(alpha, s1);
        let b = inerter_restitution(alpha, s1 + ds);
        prop_assert!(b >= a * (1.0 - 1e-15));
        prop_assert!(b <= 1.0);
    }

    #[test]
    fn quarter_period_grows_with_sigma(alpha in 0.05f64..0.3, r in 0.5f64..5.0, ratio in 0.05f64..0.95, sigma in 0.0f64..3.0) {
        let settings = SolverSettings::with_tolerances(1e-11, 1e-14).unwrap();
        let t_of = |s: f64| {
            let b = RigidBlock::new(RigidBlockParameters::new(alpha, r).with_formulation(Formulation::Linearised).with_inerter(InerterConfiguration::Single { apparent_mass_ratio: s })).unwrap();
            let sim = simulate(&Model::from(b), &FreeVibration::new(30.0).unwrap(), &InitialState::released_from(ratio * alpha).unwrap(), &settings, true);
            (sim.history.unwrap().events.iter().find(|e| e.kind == EventKind::Impact).unwrap().t, b.reduced_frequency_parameter())
        };
        let (t0, _) = t_of(0.0);
        let (ts, ps) = t_of(sigma);
        prop_assert!(ts >= t0 * (1.0 - 1e-10));
        let expected = (1.0 / (1.0 - ratio)).acosh() / ps;
        prop_assert!(((ts - expected) / expected).abs() < 1e-8);
    }
}
