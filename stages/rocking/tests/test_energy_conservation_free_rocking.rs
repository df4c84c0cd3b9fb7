//! With r = 1 (velocity factor 1) and no forcing, mechanical energy is conserved through rocking
//! and impacts: bare nonlinear/linearised block, linearised block with a single inerter, nonlinear
//! and linearised PT wall. Tolerance: 1e-8 of the initial energy over 10 s (≈ 5–20 impacts) with
//! rtol = 1e-11. (A *nonlinear* single inerter does not conserve the stored energy exactly because
//! the thesis' equation neglects the centripetal term; that case is checked only to be bounded.)
use rockfrag_rocking::*;

fn max_energy_drift(model: &Model, theta0: f64, energy: &dyn Fn(f64, f64) -> f64) -> (f64, u64) {
    let settings = SolverSettings::with_tolerances(1e-11, 1e-14).unwrap();
    let sim = simulate(model, &FreeVibration::new(10.0).unwrap(), &InitialState::released_from(theta0).unwrap(), &settings, true);
    assert_eq!(sim.response.status, SolveStatus::Completed);
    let h = sim.history.unwrap();
    let e0 = energy(theta0, 0.0);
    let drift = h.rotation.iter().zip(&h.angular_velocity).map(|(&th, &v)| (energy(th, v) - e0).abs() / e0).fold(0.0, f64::max);
    (drift, sim.response.impacts)
}

#[test]
fn block_energy_is_conserved_with_unit_restitution() {
    let alpha = 0.2;
    for (formulation, sigma) in [(Formulation::Nonlinear, 0.0), (Formulation::Linearised, 0.0), (Formulation::Linearised, 1.0)] {
        let b = RigidBlock::new(
            RigidBlockParameters::new(alpha, 1.5)
                .with_formulation(formulation)
                .with_inerter(InerterConfiguration::Single { apparent_mass_ratio: sigma })
                .with_restitution(BlockRestitution::Coefficient(1.0), RestitutionConvention::EnergyRatio),
        )
        .unwrap();
        let (drift, impacts) = max_energy_drift(&Model::from(b), 0.7 * alpha, &|th, v| b.energy(th, v, true));
        eprintln!("{formulation:?} sigma={sigma}: max relative energy drift {drift:e} over {impacts} impacts");
        assert!(impacts >= 3);
        assert!(drift < 1e-8, "drift {drift}");
    }
    // Nonlinear single inerter: not exactly conservative (neglected centripetal term), but bounded.
    let b = RigidBlock::new(
        RigidBlockParameters::new(alpha, 1.5)
            .with_inerter(InerterConfiguration::Single { apparent_mass_ratio: 1.0 })
            .with_restitution(BlockRestitution::Coefficient(1.0), RestitutionConvention::EnergyRatio),
    )
    .unwrap();
    let (drift, _) = max_energy_drift(&Model::from(b), 0.7 * alpha, &|th, v| b.energy(th, v, true));
    eprintln!("Nonlinear sigma=1 (not conservative by construction): max relative energy deviation {drift:e}");
    assert!(drift < 0.05);
}

#[test]
fn wall_energy_is_conserved_with_unit_restitution() {
    let alpha: f64 = 10f64.to_radians();
    for formulation in [Formulation::Nonlinear, Formulation::Linearised] {
        let w = PostTensionedWall::new(
            PostTensionedWallParameters::new(alpha, 9.0, 5.0, 1.5 / alpha.tan().powi(2), 5.0)
                .with_formulation(formulation)
                .with_restitution(1.0, RestitutionConvention::EnergyRatio),
        )
        .unwrap();
        let (drift, impacts) = max_energy_drift(&Model::from(w), 0.8 * alpha, &|th, v| w.energy(th, v, true));
        eprintln!("wall {formulation:?}: max relative energy drift {drift:e} over {impacts} impacts");
        assert!(impacts >= 3);
        assert!(drift < 1e-8, "drift {drift}");
    }
}
