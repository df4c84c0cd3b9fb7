//! Self-similarity of sweep results (thesis §3.4, eq 3.32–3.36, Fig 3.11): two blocks with the
//! same α, σ and restitution but different size R (hence different p), evaluated at the same grid
//! point (ω_g/p, a_g/(g tanα)), give the same SweepResult: same flags and impact count, and
//! θ_max/α, θ̈_max/(p²α) equal to 1e-8 (relative). The analysis window (pulse + free time in
//! periods 2π/p) scales with 1/p, so the whole simulation is the same in p·t.
//! Tolerances (solver tolerances 1e-12/1e-15):
//! * flags, impact count and status kind: exact;
//! * θ_max/α: 1e-8 relative at every point (as in test_block_self_similarity.rs; observed ≤ 3e-12);
//! * θ̈_max/(p²α): 1e-8 under the smooth Ricker pulse (observed ≤ 5e-13); under the one-cycle
//!   sine/cosine pulses only 1e-5 (observed up to 5.4e-6, at a_g/(g tanα) = 4). The crate samples
//!   |θ̈| at step ends and three interior points and refines only interior maxima, so a peak next to
//!   a step end is resolved to O(h²); the step sequences of the two sizes differ (max_step and atol
//!   are not scaled by p), hence the difference. Not a failure of similarity: a resolution limit of
//!   the peak-acceleration sampler in simulate.rs.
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
    let (mut worst_rot, mut worst_acc_smooth, mut worst_acc_pulse) = (0.0f64, 0.0f64, 0.0f64);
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
                let (er, ea) = (rel(a.normalised_peak_rotation, b.normalised_peak_rotation), rel(a.normalised_peak_acceleration, b.normalised_peak_acceleration));
                assert!(er < 1e-8, "{ctx}\nθ_max/α relative difference {er:e}");
                let acc_tol = if kind == PulseKind::Ricker { 1e-8 } else { 1e-5 };
                assert!(ea < acc_tol, "{ctx}\nθ̈_max/(p²α) relative difference {ea:e}");
                worst_rot = worst_rot.max(er);
                let w = if kind == PulseKind::Ricker { &mut worst_acc_smooth } else { &mut worst_acc_pulse };
                *w = w.max(ea);
                compared += 1;
            }
        }
    }
    eprintln!("{compared} point pairs; worst relative difference: θ_max/α {worst_rot:e}, θ̈_max/(p²α) Ricker {worst_acc_smooth:e}, sine/cosine {worst_acc_pulse:e}");
}
