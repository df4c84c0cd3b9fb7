//! Free vibration of the linearised post-tensioned wall (eq 4.18–4.20): the time from rest at θ₀ to
//! θ = 0 is T/4 with T·p_w from eq 4.20, read with arccos for EAα²/W > 1 and the α (not α²) t² term
//! for EAα²/W = 1 (spec README, "Misprints"). Tolerance: 1e-8 relative on the located impact time.
use rockfrag_rocking::*;

fn quarter_period_pt(k: f64, ratio: f64, prestress: f64) -> f64 {
    // k = EAα²/W, ratio = θ₀/α.
    let a = 1.0 + prestress;
    if (k - 1.0).abs() < 1e-12 {
        (2.0 * ratio / a).sqrt()
    } else if k < 1.0 {
        (1.0 / (1.0 - ratio * (1.0 - k) / a)).acosh() / (1.0 - k).sqrt()
    } else {
        (1.0 / (1.0 + ratio * (k - 1.0) / a)).acos() / (k - 1.0).sqrt()
    }
}

#[test]
fn linearised_quarter_period_matches_eq_4_20() {
    let alpha: f64 = 10f64.to_radians();
    for &(k, prestress, ratio, sigma) in &[(0.0, 0.0, 0.5, 0.0), (0.5, 2.0, 0.8, 0.0), (1.0, 5.0, 0.7, 0.0), (1.5, 5.0, 0.9, 0.0), (3.0, 1.0, 2.5, 0.0), (1.5, 5.0, 0.9, 1.0)] {
        let params = PostTensionedWallParameters::new(alpha, 9.0, 5.0, k / (alpha * alpha), prestress)
            .with_formulation(Formulation::Linearised)
            .with_inerter(InerterConfiguration::Single { apparent_mass_ratio: sigma });
        let wall = PostTensionedWall::new(params).unwrap();
        let settings = SolverSettings::with_tolerances(1e-12, 1e-14).unwrap();
        let sim = simulate(&Model::from(wall), &FreeVibration::new(30.0).unwrap(), &InitialState::released_from(ratio * alpha).unwrap(), &settings, true);
        let t = sim.history.unwrap().events.iter().find(|e| e.kind == EventKind::Impact).expect("impact").t;
        let p = wall.frequency_parameter() / (1.0 + sigma).sqrt(); // eq 4.30
        let expected = quarter_period_pt(k, ratio, prestress);
        let err = (p * t - expected).abs() / expected;
        eprintln!("EAa2/W={k} P0/W={prestress} theta0/alpha={ratio} sigma={sigma}: p t = {} expected {expected} rel err {err:e}", p * t);
        assert!(err < 1e-8, "relative error {err}");
    }
}
