//! Housner (1963) free vibration of the linearised block: released from rest at θ₀ the block
//! reaches θ = 0 at p_σ·T/4 = arccosh(1/(1 − θ₀/α)) (thesis §3.2.1, from eq 3.18 with ü_g = 0).
//! Tolerance: 1e-8 relative on the event time located by the crate's event finder.
use rockfrag_rocking::*;

fn first_impact(block: RigidBlock, theta0: f64) -> f64 {
    let settings = SolverSettings::with_tolerances(1e-12, 1e-14).unwrap();
    let sim = simulate(&Model::from(block), &FreeVibration::new(20.0).unwrap(), &InitialState::released_from(theta0).unwrap(), &settings, true);
    let h = sim.history.unwrap();
    h.events.iter().find(|e| e.kind == EventKind::Impact).expect("an impact").t
}

#[test]
fn linearised_quarter_period_matches_housner() {
    for &(alpha, r, sigma, ratio) in &[(0.2, 1.0, 0.0, 0.5), (0.1, 3.0, 0.0, 0.9), (0.25, 0.5, 0.0, 0.1), (0.15, 2.0, 0.7, 0.6), (0.15, 2.0, 2.0, 0.95)] {
        let params = RigidBlockParameters::new(alpha, r)
            .with_formulation(Formulation::Linearised)
            .with_inerter(if sigma > 0.0 { InerterConfiguration::Single { apparent_mass_ratio: sigma } } else { InerterConfiguration::None });
        let block = RigidBlock::new(params).unwrap();
        let t = first_impact(block, ratio * alpha);
        let p_sigma = block.reduced_frequency_parameter();
        let expected = (1.0 / (1.0 - ratio)).acosh();
        let err = (p_sigma * t - expected).abs() / expected;
        eprintln!("alpha={alpha} sigma={sigma} theta0/alpha={ratio}: p t = {} expected {expected} rel err {err:e}", p_sigma * t);
        assert!(err < 1e-8, "relative error {err}");
    }
}
