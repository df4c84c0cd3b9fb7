//! Property tests of the flexible oscillator (24 cases): for random α ∈ [0.08, 0.35],
//! ω_n/p ∈ [3, 40], ξ_fc, ξ_up ∈ {0} ∪ [0, 0.05], σ ∈ [0, 1], single or clutched, VVEL or ADJ, under
//! a sine pulse of ω_g/p ∈ [2, 10] and a_g/(g tanα) ∈ [0.5, 3]: the run never fails
//! (status Completed or Overturned), every peak is finite and non-negative, no uplift means no
//! rotation and no impact, with ξ_fc = ξ_up = 0 a peak |u| below the critical deformation of
//! eq 5.5 means no uplift, and every VVEL impact ends with θ̇₂ = 0 (eq 5.56).
use proptest::prelude::*;
use rockfrag_rocking::*;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn runs_complete_with_finite_peaks(
        alpha in 0.08f64..0.35, ratio in 3.0f64..40.0, xi_fc in prop_oneof![Just(0.0f64), 0.0f64..0.05], xi_up in prop_oneof![Just(0.0f64), 0.0f64..0.05],
        sigma in 0.0f64..1.0, clutched in any::<bool>(), adj in any::<bool>(), wg in 2.0f64..10.0, amp in 0.5f64..3.0,
    ) {
        let p = 1.5;
        let inerter = if clutched { InerterConfiguration::ClutchedPair { apparent_mass_ratio: sigma } } else { InerterConfiguration::Single { apparent_mass_ratio: sigma } };
        let impact = if adj { FlexibleImpactModel::AdaptedAdj } else { FlexibleImpactModel::Vvel };
        let o = FlexibleOscillator::new(
            FlexibleOscillatorParameters::new(alpha, p, ratio * p, xi_fc).with_damping(xi_fc, xi_up).with_inerter(inerter).with_impact_model(impact),
        ).unwrap();
        let exc = SinePulse::new(amp * GRAVITY * alpha.tan(), wg * p, 6.0).unwrap();
        let sim = simulate(&Model::from(o), &exc, &InitialState::at_rest(), &SolverSettings::default(), true);
        let r = &sim.response;
        prop_assert!(matches!(r.status, SolveStatus::Completed | SolveStatus::Overturned { .. }), "{:?}", r.status);
        for v in [r.peak_rotation_rad, r.peak_angular_velocity_rad_s, r.peak_angular_acceleration_rad_s2, r.peak_inerter_force,
                  r.peak_deformation_m.unwrap(), r.peak_drift.unwrap(), r.peak_abs_acceleration_g.unwrap()] {
            prop_assert!(v.is_finite() && v >= 0.0);
        }
        if !r.uplifted {
            prop_assert!(r.peak_rotation_rad == 0.0 && r.impacts == 0);
        }
        if xi_fc == 0.0 && xi_up == 0.0 && r.peak_deformation_m.unwrap() < o.static_critical_deformation() {
            prop_assert!(!r.uplifted);
        }
        if !adj {
            for e in sim.history.unwrap().events.iter().filter(|e| e.kind == EventKind::Impact) {
                prop_assert_eq!(e.angular_velocity_after, 0.0);
            }
        }
    }
}
