//! Known outcomes on the overturning maps of bare rigid blocks (thesis §3.5, Fig 3.13; Housner 1963,
//! Zhang & Makris 2001 for the shape of the maps).
//!
//! * Clearly overturning: a long strong pulse, ω_g/p = 1 with a_g/(g tanα) = 10, is deep in
//!   Region 1 ("overturning without impact", the area above the upper curves of Fig 3.13: low
//!   frequency ratio, large amplitude), for sine and cosine pulses and α = 10°, 20°. Expected: the
//!   status is Overturned, with no impact.
//! * Clearly safe: a short weak pulse, ω_g/p = 10 with a_g/(g tanα) = 1.5, is far below both
//!   overturning regions of Fig 3.13 (the minimum overturning amplitude grows with ω_g/p); the
//!   demands at a_g/(g tanα) = 2 are plotted as safe rocking over the whole frequency range of
//!   Fig 3.17. Expected: uplift, impacts, Completed, θ_max/α < 1.
//! * Fig 3.14b (§3.5): the bare slender block (α = 10°) under a sine pulse ω_g/p = 8,
//!   a_g/(gα) = 10 rocks safely ("the second half of the pulse ... can effectively help to restrain
//!   the motion"). The restitution of that figure is not stated; with r = 0.85 (the value of Fig 3.11,
//!   §3.4) read either way the block survives, as asserted here. (With Housner's r = 0.912,
//!   eq 3.4, this model overturns after one impact: the point is close to Region 2.)
//! Tolerance: exact flags (qualitative outcomes).
use rockfrag_rocking::*;

fn block(deg: f64) -> RigidBlockParameters {
    RigidBlockParameters::new(deg.to_radians(), 1.5)
}

#[test]
fn long_strong_pulse_overturns_without_impact() {
    let settings = SweepSettings::default();
    for deg in [10.0, 20.0] {
        let model: Model = RigidBlock::new(block(deg)).unwrap().into();
        for kind in [PulseKind::Sine, PulseKind::Cosine] {
            let r = evaluate(&model, kind, &SweepPoint::new(1.0, 10.0).unwrap(), &settings).unwrap();
            assert!(r.overturned && r.uplifted && r.impacts == 0, "α = {deg}° {kind:?}: {r:?}");
            assert!(matches!(r.status, SolveStatus::Overturned { .. }));
            assert_eq!(r.overturning_indicator(), 1.0);
            assert!(r.spectrum_rotation().is_nan() && r.spectrum_acceleration().is_nan());
        }
    }
}

#[test]
fn short_weak_pulse_rocks_safely() {
    let settings = SweepSettings::default();
    for deg in [10.0, 20.0] {
        let model: Model = RigidBlock::new(block(deg)).unwrap().into();
        for kind in [PulseKind::Sine, PulseKind::Cosine, PulseKind::Ricker] {
            let r = evaluate(&model, kind, &SweepPoint::new(10.0, 1.5).unwrap(), &settings).unwrap();
            eprintln!("α = {deg}° {kind:?}: θmax/α = {:.4}, θ̈max/(p²α) = {:.4}, {} impacts", r.normalised_peak_rotation, r.normalised_peak_acceleration, r.impacts);
            assert!(!r.overturned && r.uplifted && r.impacts > 0, "α = {deg}° {kind:?}: {r:?}");
            assert_eq!(r.status, SolveStatus::Completed);
            assert!(r.normalised_peak_rotation > 0.0 && r.normalised_peak_rotation < 1.0);
            assert_eq!(r.spectrum_rotation(), r.normalised_peak_rotation);
            assert_eq!(r.overturning_indicator(), 0.0);
        }
    }
}

#[test]
fn fig_3_14b_bare_slender_block_survives() {
    let a = 10f64.to_radians();
    let settings = SweepSettings::default();
    for convention in [RestitutionConvention::EnergyRatio, RestitutionConvention::VelocityRatio] {
        let model: Model = RigidBlock::new(block(10.0).with_restitution(BlockRestitution::Coefficient(0.85), convention)).unwrap().into();
        // a_g/(gα) = 10  →  a_g/(g tanα) = 10·α/tanα.
        let r = evaluate(&model, PulseKind::Sine, &SweepPoint::new(8.0, 10.0 * a / a.tan()).unwrap(), &settings).unwrap();
        eprintln!("{convention:?}: θmax/α = {:.4}, {} impacts", r.normalised_peak_rotation, r.impacts);
        assert!(!r.overturned && r.impacts > 0, "{convention:?}: {r:?}");
    }
}
