//! Energy bookkeeping of the flexible oscillator with no damping (ξ_fc = ξ_up = 0), no forcing,
//! released from a rotation θ₀ = 0.6α with an undeformed column (so θ and u exchange energy):
//! * between impacts the mechanical energy of eq 5.61 (per unit mass, with the inerter's `½σẊ²`)
//!   is conserved — the Lagrangian 5.7–5.16 keeps every inerter term, so this holds for σ > 0 too;
//! * at each VVEL impact (eq 5.55–5.58) exactly the vertical kinetic energy `½(aθ̇₁)²` is lost
//!   (`a = u − sB`), i.e. there is no other impact loss;
//! * the adapted ADJ model never increases the energy at impact.
//!
//! Tolerance: 1e-8·E₀ (rtol = 1e-11) on every recorded point.
use rockfrag_rocking::*;

fn settings() -> SolverSettings {
    SolverSettings::with_tolerances(1e-11, 1e-14).unwrap()
}

fn side_of(theta: f64, thd: f64) -> f64 {
    if theta.abs() > 1e-12 {
        theta.signum()
    } else {
        -thd.signum() // θ ≈ 0 with θ̇ ≠ 0 only just before an impact (VVEL)
    }
}

#[test]
fn vvel_energy_balance() {
    for sigma in [0.0, 0.5] {
        let alpha = 0.2;
        let o = FlexibleOscillator::new(
            FlexibleOscillatorParameters::new(alpha, 1.5, 10.0 * 1.5, 0.0)
                .with_damping(0.0, 0.0)
                .with_inerter(InerterConfiguration::Single { apparent_mass_ratio: sigma }),
        )
        .unwrap();
        let init = InitialState::released_from(0.6 * alpha).unwrap();
        let sim = simulate(&Model::from(o), &FreeVibration::new(6.0).unwrap(), &init, &settings(), true);
        assert!(matches!(sim.response.status, SolveStatus::Completed), "{:?}", sim.response.status);
        assert!(sim.response.impacts >= 2);
        let h = sim.history.unwrap();
        let e0 = o.energy([0.6 * alpha, 0.0, 0.0, 0.0], 1.0, true);
        let mut expected = e0;
        let mut worst: f64 = 0.0;
        let mut lost = 0.0;
        let mut i = 0;
        while i < h.t.len() {
            let st = [h.rotation[i], h.angular_velocity[i], h.deformation[i], h.deformation_velocity[i]];
            let s = side_of(st[0], st[1]);
            let e = o.energy(st, s, true);
            worst = worst.max((e - expected).abs());
            if st[0].abs() <= 1e-12 && st[1] != 0.0 {
                // Pre-impact point(s): the next point with θ̇ = 0 is the post-impact state.
                let a = st[2] - s * o.half_width();
                let loss = 0.5 * (a * st[1]).powi(2);
                let mut j = i;
                while j < h.t.len() && h.angular_velocity[j] != 0.0 {
                    j += 1;
                }
                expected -= loss;
                lost += loss;
                i = j;
                continue;
            }
            i += 1;
        }
        eprintln!("sigma={sigma}: E0 {e0:.6e}, lost at {} impacts {lost:.6e}, worst |E - E_expected|/E0 = {:.2e}", sim.response.impacts, worst / e0);
        assert!(worst < 1e-8 * e0, "sigma={sigma}: {}", worst / e0);
        assert!(lost > 0.0);
    }
}

#[test]
fn adj_never_gains_energy() {
    for sigma in [0.0, 0.5] {
        let alpha = 0.2;
        let o = FlexibleOscillator::new(
            FlexibleOscillatorParameters::new(alpha, 1.5, 15.0, 0.0)
                .with_damping(0.0, 0.0)
                .with_inerter(InerterConfiguration::Single { apparent_mass_ratio: sigma })
                .with_impact_model(FlexibleImpactModel::AdaptedAdj),
        )
        .unwrap();
        let init = InitialState::released_from(0.6 * alpha).unwrap();
        let sim = simulate(&Model::from(o), &FreeVibration::new(6.0).unwrap(), &init, &settings(), true);
        assert!(matches!(sim.response.status, SolveStatus::Completed), "{:?}", sim.response.status);
        let h = sim.history.unwrap();
        let e0 = o.energy([0.6 * alpha, 0.0, 0.0, 0.0], 1.0, true);
        let mut prev = e0;
        for i in 0..h.t.len() {
            if h.rotation[i].abs() <= 1e-12 && h.angular_velocity[i] != 0.0 {
                continue; // ambiguous pivot at θ = 0
            }
            let st = [h.rotation[i], h.angular_velocity[i], h.deformation[i], h.deformation_velocity[i]];
            let e = o.energy(st, side_of(st[0], st[1]), true);
            assert!(e <= prev + 1e-8 * e0, "sigma={sigma}: energy rose from {prev} to {e} at t={}", h.t[i]);
            prev = e;
        }
        eprintln!("sigma={sigma}: ADJ impacts {}, E_end/E0 = {:.4}", sim.response.impacts, prev / e0);
        assert!(prev < e0);
    }
}
