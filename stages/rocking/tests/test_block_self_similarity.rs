//! Self-similarity (thesis §3.4, eq 3.32–3.36, Fig 3.11): two blocks with the same α, σ, r, ω_g/p
//! and a_g/(g tanα) have identical θ as a function of p·t. Checked on every located event (p·t of
//! each uplift/impact/clutch switch and θ̇/p there) and on the peak rotation, for bare, single and
//! clutched σ = 0.5 blocks under a sine pulse (ω_g/p = 4, gα/a_g = 0.57, r = 0.85).
//! Tolerance: 1e-8 (absolute on p·t and θ̇/p, relative on θ_max).
use rockfrag_rocking::*;

#[test]
fn response_collapses_in_pt() {
    let alpha: f64 = 10f64.to_radians();
    let settings = SolverSettings::with_tolerances(1e-12, 1e-15).unwrap();
    for inerter in [InerterConfiguration::None, InerterConfiguration::Single { apparent_mass_ratio: 0.5 }, InerterConfiguration::ClutchedPair { apparent_mass_ratio: 0.5 }] {
        let mut runs = Vec::new();
        for r in [1.0, 6.0] {
            let block = RigidBlock::new(RigidBlockParameters::new(alpha, r).with_inerter(inerter).with_restitution(BlockRestitution::Coefficient(0.85), RestitutionConvention::EnergyRatio)).unwrap();
            let p = block.frequency_parameter();
            let exc = SinePulse::new(GRAVITY * alpha / 0.57, 4.0 * p, 12.0 / p).unwrap();
            let sim = simulate(&Model::from(block), &exc, &InitialState::at_rest(), &settings, true);
            let ev: Vec<(f64, f64)> = sim.history.unwrap().events.iter().map(|e| (p * e.t, e.angular_velocity_after / p)).collect();
            runs.push((sim.response.peak_rotation_rad, ev));
        }
        let (a, b) = (&runs[0], &runs[1]);
        assert!(a.1.len() > 3, "{inerter:?}: too few events");
        assert_eq!(a.1.len(), b.1.len(), "{inerter:?}: event counts differ");
        let mut worst: f64 = 0.0;
        for (x, y) in a.1.iter().zip(&b.1) {
            worst = worst.max((x.0 - y.0).abs()).max((x.1 - y.1).abs());
        }
        let peak_err = (a.0 - b.0).abs() / a.0;
        eprintln!("{inerter:?}: {} events, worst event mismatch {worst:e}, peak rotation rel diff {peak_err:e}", a.1.len());
        assert!(worst < 1e-8 && peak_err < 1e-8);
    }
}
