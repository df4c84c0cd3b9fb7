//! Uplift thresholds are hit exactly: eq 3.1 (|ü_g| > g tanα, block) and eq 4.21
//! (ü_g > (P0/W + 1)·g·tanα/m_ratio, wall). A pulse of peak 1e-9 below the threshold never uplifts;
//! 1e-9 above, it does. Tolerance: relative 1e-9 on the amplitude (the threshold exceedance window is
//! ~1e-4 s wide and must still be found).
use rockfrag_rocking::*;

fn uplifts(model: &Model, exc: &dyn Excitation) -> bool {
    let r = simulate(model, exc, &InitialState::at_rest(), &SolverSettings::default(), false).response;
    assert!(matches!(r.status, SolveStatus::Completed));
    r.uplifted
}

#[test]
fn block_threshold_eq_3_1() {
    let alpha: f64 = 10f64.to_radians();
    let block = RigidBlock::new(RigidBlockParameters::new(alpha, 3.0)).unwrap();
    let thr = GRAVITY * alpha.tan();
    assert_eq!(block.uplift_threshold(), thr);
    let model = Model::from(block);
    for factor in [1.0 - 1e-9, 1.0 + 1e-9] {
        let above = factor > 1.0;
        for sign in [1.0, -1.0] {
            let a = sign * thr * factor;
            assert_eq!(uplifts(&model, &SinePulse::new(a, 7.3, 3.0).unwrap()), above, "sine {a}");
            assert_eq!(uplifts(&model, &CosinePulse::new(a, 7.3, 3.0).unwrap()), above, "cosine {a}");
            assert_eq!(uplifts(&model, &Harmonic::new(a, 11.0, 0.3, 3.0).unwrap()), above, "harmonic {a}");
            let samples = vec![0.0, 0.3 * a, a, 0.2 * a, -0.5 * a, 0.0];
            assert_eq!(uplifts(&model, &SampledMotion::new(samples, 0.01, 1.0).unwrap().with_duration(2.0).unwrap()), above, "sampled {a}");
        }
    }
}

#[test]
fn wall_threshold_eq_4_21() {
    let alpha: f64 = 10f64.to_radians();
    let wall = PostTensionedWall::new(PostTensionedWallParameters::new(alpha, 9.0, 5.0, 1.5 / alpha.tan().powi(2), 5.0)).unwrap();
    let thr = (5.0 + 1.0) * GRAVITY * alpha.tan() / 5.0;
    assert!((wall.uplift_threshold() - thr).abs() <= 1e-15 * thr);
    let model = Model::from(wall);
    for factor in [1.0 - 1e-9, 1.0 + 1e-9] {
        let above = factor > 1.0;
        let a = wall.uplift_threshold() * factor;
        assert_eq!(uplifts(&model, &RickerWavelet::centred(a, 4.0 * wall.frequency_parameter(), 12.0).unwrap()), above, "ricker {a}");
        assert_eq!(uplifts(&model, &SinePulse::new(-a, 3.0, 5.0).unwrap()), above, "sine {a}");
    }
}
