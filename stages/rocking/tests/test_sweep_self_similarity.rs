//! Self-similarity of sweep results (thesis §3.4, eq 3.32–3.36, Fig 3.11): two blocks with the
//! same α, σ and restitution but different size R (hence different p), evaluated at the same grid
//! point (ω_g/p, a_g/(g tanα)), give the same SweepResult: same flags and impact count, and
//! θ_max/α, θ̈_max/(p²α) equal to 1e-8 (relative). The analysis window (pulse + free time in
//! periods 2π/p) scales with 1/p, so the whole simulation is the same in p·t.
//! Tolerance 1e-8 as in test_block_self_similarity.rs (tight solver tolerances 1e-12/1e-15).
use rockfrag_rocking::*;

fn rel(a: f64, b: f64) -> f64 {
    if a == b {
        0.0
    } else {
        (a - b).abs() / a.abs().max(b.abs())
    }
}

#[test]
fn sweep_results_collapse_for_different_sizes() {
    let alpha: f64 = 20f64.to_radians();
    let solver = SolverSettings::with_tolerances(1e-12, 1e-15).unwrap();
    let settings = SweepSettings::new(solver, 4.0).unwrap();
    let grid = SweepGrid::new(vec![2.0, 5.0], vec![1.5, 4.0]).unwrap();
    let mut worst: f64 = 0.0;
    let mut compared = 0;
    for inerter in [InerterConfiguration::None, InerterConfiguration::Single { apparent_mass_ratio: 0.5 }, InerterConfiguration::ClutchedPair { apparent_mass_ratio: 0.5 }] {
        for kind in [PulseKind::Sine, PulseKind::Cosine, PulseKind::Ricker] {
            let make = |r: f64| -> Model { RigidBlock::new(RigidBlockParameters::new(alpha, r).with_inerter(inerter)).unwrap().into() };
            let (small, large) = (make(0.8), make(7.0));
            for pt in grid.points() {
                let a = evaluate(&small, kind, &pt, &settings).unwrap();
                let b = evaluate(&large, kind, &pt, &settings).unwrap();
                let ctx = format!("{inerter:?} {kind:?} {pt:?}\n{a:?}\n{b:?}");
                assert_eq!((a.frequency_ratio, a.amplitude_ratio), (b.frequency_ratio, b.amplitude_ratio));
                assert_eq!((a.uplifted, a.overturned, a.impacts), (b.uplifted, b.overturned, b.impacts), "{ctx}");
                assert_eq!(std::mem::discriminant(&a.status), std::mem::discriminant(&b.status), "{ctx}");
                let e = rel(a.normalised_peak_rotation, b.normalised_peak_rotation).max(rel(a.normalised_peak_acceleration, b.normalised_peak_acceleration));
                assert!(e < 1e-8, "{ctx}\nrelative difference {e:e}");
                worst = worst.max(e);
                compared += 1;
            }
        }
    }
    eprintln!("{compared} point pairs, worst relative difference {worst:e}");
}
