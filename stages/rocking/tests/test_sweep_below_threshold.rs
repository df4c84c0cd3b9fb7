//! Below the uplift threshold nothing uplifts: the amplitude ratio is `a_g/a_up` with `a_up` the
//! model's uplift threshold (`g tanα`, eq 3.1, for the block; `(1 + P0/W) g tanα/m_ratio`, eq 4.21,
//! for the wall), and every pulse peaks at exactly `a_g`, so ratios < 1 must leave the body at
//! rest: not uplifted, no impact, zero peak rotation and acceleration (exact).
use rockfrag_rocking::*;

fn check(model: &Model) {
    let grid = SweepGrid::new(SweepGrid::log_axis(0.25, 12.0, 4).unwrap(), vec![0.3, 0.9, 0.999]).unwrap();
    let settings = SweepSettings::new(SolverSettings::default(), 2.0).unwrap();
    for kind in [PulseKind::Sine, PulseKind::Cosine, PulseKind::Ricker] {
        for r in evaluate_grid(model, kind, &grid, &settings).unwrap() {
            assert!(!r.uplifted && !r.overturned, "{kind:?} {r:?}");
            assert_eq!((r.impacts, r.normalised_peak_rotation, r.normalised_peak_acceleration), (0, 0.0, 0.0), "{kind:?} {r:?}");
            assert_eq!(r.status, SolveStatus::Completed);
            assert_eq!(r.overturning_indicator(), 0.0);
        }
    }
}

#[test]
fn blocks_do_not_uplift_below_threshold() {
    let a = 20f64.to_radians();
    check(&RigidBlock::new(RigidBlockParameters::new(a, 1.5)).unwrap().into());
    let lin = RigidBlockParameters::new(10f64.to_radians(), 3.0)
        .with_formulation(Formulation::Linearised)
        .with_inerter(InerterConfiguration::ClutchedPair { apparent_mass_ratio: 0.5 });
    check(&RigidBlock::new(lin).unwrap().into());
}

#[test]
fn walls_do_not_uplift_below_threshold() {
    // Walls like those of Fig 4.12 (§4.4.1: P0/W = 5, positive post-uplift stiffness, read as
    // EA/W = 3/(2 tan²α) so that EA·α²/W > 1), m_ratio = 5, σ = 1.
    let a = 10f64.to_radians();
    let w = PostTensionedWallParameters::new(a, 5.0, 5.0, 1.5 / a.tan().powi(2), 5.0)
        .with_inerter(InerterConfiguration::Single { apparent_mass_ratio: 1.0 });
    check(&PostTensionedWall::new(w).unwrap().into());
}

#[test]
fn just_above_threshold_uplifts() {
    // Sanity of the normalisation from the other side: ratio 1.05 uplifts under every pulse.
    let model: Model = RigidBlock::new(RigidBlockParameters::new(20f64.to_radians(), 1.5)).unwrap().into();
    let settings = SweepSettings::new(SolverSettings::default(), 2.0).unwrap();
    for kind in [PulseKind::Sine, PulseKind::Cosine, PulseKind::Ricker] {
        let r = evaluate(&model, kind, &SweepPoint::new(2.0, 1.05).unwrap(), &settings).unwrap();
        assert!(r.uplifted && r.normalised_peak_rotation > 0.0, "{kind:?} {r:?}");
    }
}
