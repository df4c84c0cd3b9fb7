//! Flexible oscillator → rigid point-mass block as ω_n/p → ∞ (thesis §5.4.2). The rigid limit of
//! the bare model is a block with `p² = g/R₀` (i.e. a `RigidBlock` of half-diagonal `R = 3R₀/4`)
//! and, for VVEL, the velocity restitution `cos²α`: the horizontal momentum of the mass is kept
//! and projected on the rigid-rocking direction about the new pivot (mass-orthogonal to the fast
//! column mode). Sine pulse ω_g = 4p, a_g = 1.5·g·tanα, α = 0.2, ξ_fc = ξ_up = 0.05.
//! Observed (rtol 1e-9): relative error of the peak rotation 1.67e-3, 2.55e-5, 2.55e-7 at
//! ω_n/p = 1e2, 1e3, 1e4, i.e. second-order convergence ∝ (p/ω_n)². Asserted: < 3e-3, 5e-5, 5e-7
//! and each decade reduces the error by more than 50×.
use rockfrag_rocking::*;

#[test]
fn peak_rotation_converges_to_rigid_block() {
    let (alpha, p) = (0.2f64, 2.0);
    let amp = 1.5 * GRAVITY * alpha.tan();
    let exc = SinePulse::new(amp, 4.0 * p, 4.0).unwrap();
    let s = SolverSettings::with_tolerances(1e-9, 1e-12).unwrap();
    let r0 = GRAVITY / (p * p);
    let block = RigidBlock::new(
        RigidBlockParameters::new(alpha, 0.75 * r0)
            .with_restitution(BlockRestitution::Coefficient(alpha.cos().powi(2)), RestitutionConvention::VelocityRatio),
    )
    .unwrap();
    let rb = simulate(&Model::from(block), &exc, &InitialState::at_rest(), &s, false).response;
    assert!(rb.uplifted && !rb.overturned);
    let mut errors = Vec::new();
    for ratio in [1e2, 1e3, 1e4] {
        let o = FlexibleOscillator::new(FlexibleOscillatorParameters::new(alpha, p, ratio * p, 0.05).with_damping(0.05, 0.05)).unwrap();
        let r = simulate(&Model::from(o), &exc, &InitialState::at_rest(), &s, false).response;
        assert!(matches!(r.status, SolveStatus::Completed), "{:?}", r.status);
        let e = (r.peak_rotation_rad - rb.peak_rotation_rad).abs() / rb.peak_rotation_rad;
        eprintln!(
            "omega_n/p = {ratio:e}: theta_max {:.8e} vs rigid {:.8e} (rel {e:.2e}); u_max {:.3e}; impacts {} vs {}; steps {}",
            r.peak_rotation_rad, rb.peak_rotation_rad, r.peak_deformation_m.unwrap(), r.impacts, rb.impacts, r.stats.steps
        );
        errors.push(e);
    }
    assert!(errors[0] < 3e-3 && errors[1] < 5e-5 && errors[2] < 5e-7, "{errors:?}");
    assert!(errors[1] < errors[0] / 50.0 && errors[2] < errors[1] / 50.0, "{errors:?}");
}
