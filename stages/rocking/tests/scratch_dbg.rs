mod common;
use common::*;
use rockfrag_rocking::*;
#[test]
fn dbg() {
    let alpha: f64 = 10f64.to_radians();
    let r = 3.0;
    let p = (3.0 * G / (4.0 * r)).sqrt();
    let w = 4.0 * p;
    let tp = 2.0 * std::f64::consts::PI / w;
    let amp = 1.2 * G * alpha;
    let housner = 1.0 - 1.5 * alpha.sin().powi(2);
    let q = 0.75 * 0.5 * alpha.cos().powi(2);
    let e_sigma = (1.0 - 1.5 * alpha.sin().powi(2) + q) / (1.0 + q);
    let block = RigidBlock::new(RigidBlockParameters::new(alpha, r).with_inerter(InerterConfiguration::ClutchedPair { apparent_mass_ratio: 0.5 }).with_restitution(BlockRestitution::InerterCorrected, RestitutionConvention::EnergyRatio)).unwrap();
    let exc = CosinePulse::new(amp, w, 3.0).unwrap();
    let ag = move |t: f64, tm: f64| if tm < tp { amp * (w * t).cos() } else { 0.0 };
    let sim = simulate(&Model::from(block), &exc, &InitialState::at_rest(), &SolverSettings::with_tolerances(1e-10, 1e-13).unwrap(), true);
    let rf = reference(RefModel::Block { alpha, r, sigma: 0.5, clutch: Clutch::Clutched, e_engaged: e_sigma, e_free: housner }, &ag, 3.0, tp / 50000.0);
    let ev = sim.history.unwrap().events;
    for i in 0..ev.len().max(rf.events.len()).min(60) {
        let a = ev.get(i).map(|e| format!("{:.9} {:?} v={:.3e}->{:.3e}", e.t, e.kind, e.angular_velocity_before, e.angular_velocity_after)).unwrap_or_default();
        let b = rf.events.get(i).map(|e| format!("{:.9} {}", e.0, e.1)).unwrap_or_default();
        eprintln!("{i}: {a:60} | {b}");
    }
    eprintln!("tp={tp}");
}
