//! A Table 5.1-style case (thesis §5.5): flexible oscillator p = 1 rad/s (the spec's reading of
//! "p = 1 Hz"), α = 0.15, ξ_fc = 0.02, ξ_up = 0, σ = 0.5 with a clutched pair (eq 5.43), VVEL
//! and adapted ADJ, ω_n/p ∈ {5, 10, 20}, under the first 20 s of Rinaldi (RSN1063 RRS228,
//! unscaled). Must run to completion (status Completed or Overturned — never a step failure)
//! with finite, consistent peaks; the clutched pair must switch. No numeric reference: the
//! thesis gives only figures for these records.
mod common;
use common::read_at2;
use rockfrag_rocking::*;

#[test]
fn rinaldi_clutched_runs_to_completion() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../catalogue/data/records/RSN1063_NORTHR_RRS228.AT2.gz");
    let (acc, dt) = read_at2(path);
    let n = ((20.0 / dt).round() as usize).min(acc.len());
    let exc = SampledMotion::new(acc[..n].to_vec(), dt, 1.0).unwrap();
    for impact in [FlexibleImpactModel::Vvel, FlexibleImpactModel::AdaptedAdj] {
        for ratio in [5.0, 10.0, 20.0] {
            let o = FlexibleOscillator::new(
                FlexibleOscillatorParameters::new(0.15, 1.0, ratio, 0.02)
                    .with_inerter(InerterConfiguration::ClutchedPair { apparent_mass_ratio: 0.5 })
                    .with_impact_model(impact),
            )
            .unwrap();
            let sim = simulate(&Model::from(o), &exc, &InitialState::at_rest(), &SolverSettings::default(), true);
            let r = &sim.response;
            let h = sim.history.as_ref().unwrap();
            let switches = h.events.iter().filter(|e| matches!(e.kind, EventKind::ClutchEngaged | EventKind::ClutchReleased)).count();
            eprintln!(
                "{impact:?} wn/p={ratio}: {:?} theta/alpha {:.3} u {:.4} m drift {:.4} acc {:.3} g F_r {:.3} m/s2 impacts {} switches {switches} steps {}",
                r.status,
                r.peak_rotation_rad / 0.15,
                r.peak_deformation_m.unwrap(),
                r.peak_drift.unwrap(),
                r.peak_abs_acceleration_g.unwrap(),
                r.peak_inerter_force,
                r.impacts,
                r.stats.steps
            );
            assert!(matches!(r.status, SolveStatus::Completed | SolveStatus::Overturned { .. }), "{:?}", r.status);
            assert!(r.uplifted && switches > 0);
            for v in [r.peak_rotation_rad, r.peak_angular_acceleration_rad_s2, r.peak_inerter_force] {
                assert!(v.is_finite() && v > 0.0);
            }
            let (u, d, a) = (r.peak_deformation_m.unwrap(), r.peak_drift.unwrap(), r.peak_abs_acceleration_g.unwrap());
            assert!(u.is_finite() && u > 0.0 && d.is_finite() && d > 0.0 && a.is_finite() && a > 0.0);
            if !r.overturned {
                // Drift combines rotation and deformation: max|X|/H never exceeds θ_max + u_max/H (small angles, to 1 %).
                assert!(d <= (r.peak_rotation_rad + u / o.height()) * 1.01);
            }
        }
    }
}
