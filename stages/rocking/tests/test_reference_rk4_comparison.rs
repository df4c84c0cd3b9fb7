//! Independent high-accuracy reference: the same thesis equations re-typed in `common/mod.rs`
//! (eq 3.16–3.17 + 3.29 for the block, eq 4.27–4.28 for the wall) integrated with fixed-step
//! classical RK4 (h = 2e-5 s, or dt/50 for the record) and bisection-located events. The crate's
//! adaptive Dormand–Prince + event-location result must agree on peak rotation, peak angular
//! acceleration (relative 1e-4) and the overturning flag, for safe-rocking cases:
//! block bare / single / clutched under sine and cosine pulses, PT wall (bare and σ = 1) under a
//! Ricker pulse, and the Ch. 3 block under a real PEER record.
mod common;
use common::*;
use rockfrag_rocking::*;

fn settings() -> SolverSettings {
    SolverSettings::with_tolerances(1e-10, 1e-13).unwrap()
}

fn check(label: &str, sim: &Response, r: &RefResult) {
    let e_rot = rel(sim.peak_rotation_rad, r.peak_rotation);
    let e_acc = rel(sim.peak_angular_acceleration_rad_s2, r.peak_acceleration);
    eprintln!(
        "{label}: theta_max {:.6e} vs {:.6e} (rel {e_rot:.1e}); thdd_max {:.6e} vs {:.6e} (rel {e_acc:.1e}); impacts {} vs {}; overturned {} vs {}",
        sim.peak_rotation_rad, r.peak_rotation, sim.peak_angular_acceleration_rad_s2, r.peak_acceleration, sim.impacts, r.impacts, sim.overturned, r.overturned
    );
    assert_eq!(sim.overturned, r.overturned, "{label}: overturning flag");
    assert!(sim.uplifted && r.uplifted, "{label}: must uplift");
    assert!(e_rot < 1e-4, "{label}: peak rotation rel error {e_rot}");
    assert!(e_acc < 1e-4, "{label}: peak acceleration rel error {e_acc}");
}

#[test]
fn block_under_pulses_matches_rk4_reference() {
    let alpha: f64 = 10f64.to_radians();
    let r = 3.0;
    let p = (3.0 * G / (4.0 * r)).sqrt();
    let w = 4.0 * p;
    let tp = 2.0 * std::f64::consts::PI / w;
    let duration = 3.0;
    let housner = 1.0 - 1.5 * alpha.sin().powi(2);
    // Eq 3.29 (the default) applies r_σ at every impact, clutch engaged or not; the documented
    // option `InerterCorrectedIfEngaged` falls back to Housner's r when the clutch is free.
    for (label, inerter, sigma, clutch, restitution) in [
        ("bare", InerterConfiguration::None, 0.0, Clutch::Always, BlockRestitution::InerterCorrected),
        ("single", InerterConfiguration::Single { apparent_mass_ratio: 0.5 }, 0.5, Clutch::Always, BlockRestitution::InerterCorrected),
        ("clutched", InerterConfiguration::ClutchedPair { apparent_mass_ratio: 0.5 }, 0.5, Clutch::Clutched, BlockRestitution::InerterCorrected),
        ("clutched if-engaged", InerterConfiguration::ClutchedPair { apparent_mass_ratio: 0.5 }, 0.5, Clutch::Clutched, BlockRestitution::InerterCorrectedIfEngaged),
    ] {
        let q = 0.75 * sigma * alpha.cos().powi(2);
        let e_sigma = (1.0 - 1.5 * alpha.sin().powi(2) + q) / (1.0 + q);
        let block = RigidBlock::new(RigidBlockParameters::new(alpha, r).with_inerter(inerter).with_restitution(restitution, RestitutionConvention::EnergyRatio)).unwrap();
        let e_free = if restitution == BlockRestitution::InerterCorrectedIfEngaged { housner } else { e_sigma };
        let rm = RefModel::Block { alpha, r, sigma, clutch, e_engaged: e_sigma, e_free };
        for (shape, amp) in [("sine", 1.5 * G * alpha), ("cosine", 1.2 * G * alpha)] {
            let (sim, refr) = if shape == "sine" {
                let exc = SinePulse::new(amp, w, duration).unwrap();
                let ag = move |t: f64, tm: f64| if tm < tp { amp * (w * t).sin() } else { 0.0 };
                (simulate(&Model::from(block), &exc, &InitialState::at_rest(), &settings(), false), reference(rm, &ag, duration, tp / 50000.0))
            } else {
                let exc = CosinePulse::new(amp, w, duration).unwrap();
                let ag = move |t: f64, tm: f64| if tm < tp { amp * (w * t).cos() } else { 0.0 };
                (simulate(&Model::from(block), &exc, &InitialState::at_rest(), &settings(), false), reference(rm, &ag, duration, tp / 50000.0))
            };
            check(&format!("block {label} {shape}"), &sim.response, &refr);
        }
    }
}

#[test]
fn wall_under_ricker_matches_rk4_reference() {
    let alpha: f64 = 10f64.to_radians();
    let (r, m, ea, p0) = (9.0, 5.0, 1.5 / alpha.tan().powi(2), 5.0);
    let pw = (G / (r * m)).sqrt();
    let amp = 9.0 * G * alpha.tan() / m;
    let w = 4.0 * pw;
    let duration = 8.0;
    for (label, sigma) in [("bare", 0.0), ("sigma=1", 1.0)] {
        let wall = PostTensionedWall::new(PostTensionedWallParameters::new(alpha, r, m, ea, p0).with_inerter(InerterConfiguration::Single { apparent_mass_ratio: sigma })).unwrap();
        let exc = RickerWavelet::centred(amp, w, duration).unwrap();
        let tc = exc.center_time();
        let tg = exc.period();
        let ag = move |t: f64, _tm: f64| {
            let x = std::f64::consts::PI * (t - tc) / tg;
            amp * (1.0 - 2.0 * x * x) * (-x * x).exp()
        };
        let sim = simulate(&Model::from(wall), &exc, &InitialState::at_rest(), &settings(), false);
        let refr = reference(RefModel::Wall { alpha, r, m, ea, p0, sigma, e: 0.85f64.sqrt() }, &ag, duration, 2e-5);
        check(&format!("wall {label} ricker"), &sim.response, &refr);
        assert!(sim.response.peak_base_shear.unwrap() >= alpha.sin() * (1.0 + p0) * (1.0 - 1e-12));
    }
}

#[test]
fn block_under_real_record_matches_rk4_reference() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../catalogue/data/records/RSN1044_NORTHR_NWH360.AT2.gz");
    let (acc, dt) = read_at2(path);
    let n = ((8.0 / dt).round() as usize).min(acc.len());
    let acc: Vec<f64> = acc[..n].to_vec();
    let pga = acc.iter().fold(0.0f64, |a, &x| a.max(x.abs()));
    let alpha: f64 = 10f64.to_radians();
    let r = 3.0;
    let scale = 1.6 * G * alpha.tan() / pga;
    let exc = SampledMotion::new(acc.clone(), dt, scale).unwrap();
    let duration = exc.duration();
    let block = RigidBlock::new(RigidBlockParameters::new(alpha, r)).unwrap();
    let sim = simulate(&Model::from(block), &exc, &InitialState::at_rest(), &settings(), false);
    let ag = move |_t: f64, tm: f64| {
        let k = (tm / dt).floor() as usize;
        if k + 1 >= acc.len() {
            return 0.0;
        }
        let t0 = k as f64 * dt;
        scale * (acc[k] + (acc[k + 1] - acc[k]) * (_t - t0) / dt)
    };
    let housner = 1.0 - 1.5 * alpha.sin().powi(2);
    let refr = reference(RefModel::Block { alpha, r, sigma: 0.0, clutch: Clutch::Always, e_engaged: housner, e_free: housner }, &ag, duration, dt / 50.0);
    check("block bare NWH360 record", &sim.response, &refr);
}
