//! Regression: simultaneous events lost the clutch switch (issue 10, part 2).
//!
//! With ξ_up = 0 (the thesis default, §5.2.3) the flexible oscillator's full-contact uplift-rate
//! event `∂G/∂t ∝ u̇` crosses zero at the very instant of the clutch event `Ẋ = u̇ = 0`. The
//! driver handled only the first located event, so when the uplift-rate event came first the
//! clutch was not toggled: under RSN185 (Imperial Valley-06, Holtville P.O. 225°) with a clutched
//! pair σ = 0.5 the clutch released at 0.178455 s, then at 0.32147 s (u̇ = 0, ü < 0, so Ẋ·Ẍ turns
//! positive) failed to re-engage and stayed free until ≈0.494 s; the peak rotation then jumped
//! between 0.0030 and 0.0045 rad as rtol went from 1e-8 to 1e-13.
//!
//! Checks (oscillator of Fig 5.15: p = 1 rad/s, α = 0.15, ξ_fc = 0.02, ξ_up = 0, ω_n/p = 10, VVEL):
//! * the clutch re-engages at the u̇ = 0 instant near 0.32147 s (tolerance 1e-4 s on the time;
//!   the instant itself is located to 1e-15 relative);
//! * in full contact the recorded clutch state always equals the sign rule of eq 5.43: at every
//!   step end before the first uplift, engaged ⇔ u̇·ü > 0 (ü from eq 5.3 with the engaged σ),
//!   i.e. the inerter force σü is 0 whenever u̇·ü < 0 (tolerance: exact, away from the switch
//!   instants themselves where u̇ or ü is within 1e-12 of 0);
//! * the switches alternate (engaged, released, engaged, …);
//! * the peak rotation converges under rtol: relative change < 1e-6 from rtol 1e-9 to 1e-12
//!   (before the fix the change was ~50 %).
mod common;
use common::read_at2;
use rockfrag_rocking::*;

fn oscillator() -> FlexibleOscillator {
    FlexibleOscillator::new(
        FlexibleOscillatorParameters::new(0.15, 1.0, 10.0, 0.02).with_inerter(InerterConfiguration::ClutchedPair { apparent_mass_ratio: 0.5 }),
    )
    .unwrap()
}

fn record() -> SampledMotion {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../catalogue/data/records/RSN185_IMPVALL.H_H-HVP225.AT2.gz");
    let (acc, dt) = read_at2(path);
    let n = ((20.0 / dt).round() as usize + 1).min(acc.len());
    SampledMotion::new(acc[..n].to_vec(), dt, 1.0).unwrap()
}

#[test]
fn clutch_reengages_when_uplift_rate_event_coincides() {
    let o = oscillator();
    let exc = record();
    let sim = simulate(&Model::from(o), &exc, &InitialState::at_rest(), &SolverSettings::default(), true);
    let h = sim.history.as_ref().unwrap();
    let switches: Vec<&EventRecord> = h.events.iter().filter(|e| matches!(e.kind, EventKind::ClutchEngaged | EventKind::ClutchReleased)).collect();
    for e in switches.iter().take(6) {
        eprintln!("{:.6} {:?}", e.t, e.kind);
    }
    let release = switches.iter().find(|e| e.kind == EventKind::ClutchReleased).expect("a release");
    assert!((release.t - 0.178455).abs() < 1e-4, "first release at {}", release.t);
    let reengage = switches.iter().find(|e| e.t > release.t).expect("a switch after the release");
    assert_eq!(reengage.kind, EventKind::ClutchEngaged);
    assert!((reengage.t - 0.32147).abs() < 1e-4, "re-engagement at {}", reengage.t);
    for w in switches.windows(2) {
        assert_ne!(w[0].kind, w[1].kind, "switches must alternate: {:?} then {:?}", w[0], w[1]);
    }

    // Eq 5.43 in full contact, at every recorded point before the first uplift.
    let t_uplift = h.events.iter().find(|e| e.kind == EventKind::Uplift).map_or(f64::INFINITY, |e| e.t);
    let sigma = 0.5;
    let mut checked = 0;
    for k in 0..h.t.len() {
        let t = h.t[k];
        if t >= t_uplift {
            break;
        }
        let (u, ud, f) = (h.deformation[k], h.deformation_velocity[k], h.inerter_force[k]);
        let engaged = f != 0.0 || ud == 0.0;
        let se = if engaged { sigma } else { 0.0 };
        let udd = (-exc.acceleration(t) - 2.0 * 0.02 * 10.0 * ud - 100.0 * u) / (1.0 + se);
        if ud.abs() < 1e-12 || udd.abs() < 1e-12 {
            continue;
        }
        assert_eq!(engaged, ud * udd > 0.0, "t = {t}: u' = {ud}, u'' = {udd}, inerter force {f}");
        checked += 1;
    }
    assert!(checked > 20, "{checked}");
}

#[test]
fn peak_rotation_converges_under_rtol() {
    let o = oscillator();
    let exc = record();
    let peak = |rtol: f64| {
        let s = SolverSettings::with_tolerances(rtol, rtol * 1e-3).unwrap();
        let r = simulate(&Model::from(o), &exc, &InitialState::at_rest(), &s, false).response;
        assert_eq!(r.status, SolveStatus::Completed);
        r.peak_rotation_rad
    };
    let (coarse, fine) = (peak(1e-9), peak(1e-12));
    eprintln!("peak theta: rtol 1e-9 {coarse:.12e}, rtol 1e-12 {fine:.12e}, rel change {:.2e}", (coarse - fine).abs() / fine);
    assert!((coarse - fine).abs() < 1e-6 * fine);
}
