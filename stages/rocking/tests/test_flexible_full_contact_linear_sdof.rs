//! Full-contact phase of the flexible oscillator below uplift = the linear SDOF of eq 5.3,
//! `(1+σ)ü + 2ξ_fc ω_n u̇ + ω_n² u = −ü_g`. Reference: closed forms (exact damped free vibration
//! with `ω_e = ω_n/√(1+σ)`, `ζ_e = ξ/√(1+σ)`; undamped response from rest to `a·sin Ωt`).
//! Tolerance: 1e-8 of the peak deformation on every recorded point (rtol = 1e-11).
use rockfrag_rocking::*;

fn settings() -> SolverSettings {
    SolverSettings::with_tolerances(1e-11, 1e-16).unwrap()
}

fn osc(xi: f64, sigma: f64) -> FlexibleOscillator {
    FlexibleOscillator::new(
        FlexibleOscillatorParameters::new(0.15, 1.0, 10.0, xi).with_inerter(InerterConfiguration::Single { apparent_mass_ratio: sigma }),
    )
    .unwrap()
}

#[test]
fn damped_free_vibration_matches_closed_form() {
    for (xi, sigma) in [(0.0, 0.0), (0.05, 0.0), (0.02, 0.5)] {
        let o = osc(xi, sigma);
        let ucr = o.static_critical_deformation();
        let (u0, v0) = (0.3 * ucr, 0.2 * ucr * o.natural_frequency());
        let init = InitialState::at_rest().with_deformation(u0, v0).unwrap();
        let sim = simulate(&Model::from(o), &FreeVibration::new(5.0).unwrap(), &init, &settings(), true);
        let r = &sim.response;
        assert!(matches!(r.status, SolveStatus::Completed) && !r.uplifted && r.impacts == 0);
        let h = sim.history.unwrap();
        let we = o.natural_frequency() / (1.0 + sigma).sqrt();
        let ze = xi / (1.0 + sigma).sqrt();
        let wd = we * (1.0 - ze * ze).sqrt();
        let mut err: f64 = 0.0;
        let mut peak: f64 = 0.0;
        for (i, &t) in h.t.iter().enumerate() {
            let e = (-ze * we * t).exp();
            let u = e * (u0 * (wd * t).cos() + (v0 + ze * we * u0) / wd * (wd * t).sin());
            err = err.max((h.deformation[i] - u).abs());
            peak = peak.max(u.abs());
            assert_eq!(h.rotation[i], 0.0);
        }
        eprintln!("xi={xi} sigma={sigma}: max |u - u_exact| / peak = {:.2e} over {} points", err / peak, h.t.len());
        assert!(err / peak < 1e-8, "xi={xi} sigma={sigma}: {}", err / peak);
        let pd = r.peak_deformation_m.unwrap();
        assert!((pd - peak).abs() / peak < 1e-8, "peak deformation {pd} vs {peak}");
    }
}

#[test]
fn undamped_harmonic_from_rest_matches_closed_form() {
    let sigma = 0.5;
    let o = osc(0.0, sigma);
    let we = o.natural_frequency() / (1.0 + sigma).sqrt();
    let om = 3.0;
    let amp = 0.2 * o.static_uplift_threshold();
    let exc = Harmonic::new(amp, om, 0.0, 4.0).unwrap();
    let sim = simulate(&Model::from(o), &exc, &InitialState::at_rest(), &settings(), true);
    assert!(!sim.response.uplifted);
    let h = sim.history.unwrap();
    let k = -amp / (1.0 + sigma) / (we * we - om * om);
    let mut err: f64 = 0.0;
    let mut peak: f64 = 0.0;
    for (i, &t) in h.t.iter().enumerate() {
        let u = k * ((om * t).sin() - om / we * (we * t).sin());
        err = err.max((h.deformation[i] - u).abs());
        peak = peak.max(u.abs());
    }
    eprintln!("harmonic: max |u - u_exact| / peak = {:.2e}", err / peak);
    assert!(err / peak < 1e-8);
    // Absolute acceleration of the mass in full contact: ü + ü_g.
    assert!(sim.response.peak_abs_acceleration_g.unwrap() > 0.0);
}
