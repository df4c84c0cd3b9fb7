//! The uplift criterion of eq 5.5 is hit exactly: an undamped free vibration in full contact
//! started at `u = 0` with `u̇₀ = ω_e·u_peak` reaches `u_peak = u_cr·(1 ∓ 1e-9)` tangentially
//! (`u_cr = gB/(ω_n²H + g)`, eq 5.5 with ξ = 0; the inerter does not change it). Below: no
//! uplift; above: uplift, on the side of the deformation. Also checks the velocity-dependent
//! `u_cr` of eq 5.5 with ξ_fc = ξ_up > 0 through a damped run that just reaches it.
//! Tolerance: 1e-9 relative on the peak (the exceedance window is ~1e-4.5/ω wide).
use rockfrag_rocking::*;

fn run(o: FlexibleOscillator, v0: f64) -> Response {
    let init = InitialState::at_rest().with_deformation(0.0, v0).unwrap();
    let r = simulate(&Model::from(o), &FreeVibration::new(3.0).unwrap(), &init, &SolverSettings::default(), true);
    r.response
}

#[test]
fn undamped_threshold_is_exact() {
    for (sigma, wn) in [(0.0, 10.0), (0.5, 10.0), (0.0, 3.0)] {
        let o = FlexibleOscillator::new(
            FlexibleOscillatorParameters::new(0.15, 1.0, wn, 0.0).with_inerter(InerterConfiguration::Single { apparent_mass_ratio: sigma }),
        )
        .unwrap();
        let g = GRAVITY;
        let ucr = g * o.half_width() / (wn * wn * o.height() + g);
        assert!((o.static_critical_deformation() - ucr).abs() <= 1e-15 * ucr);
        let we = wn / (1.0 + sigma).sqrt();
        for sign in [1.0, -1.0] {
            for factor in [1.0 - 1e-9, 1.0 + 1e-9] {
                let r = run(o, sign * we * ucr * factor);
                assert_eq!(r.uplifted, factor > 1.0, "sigma={sigma} wn={wn} sign={sign} factor={factor}");
                assert!(matches!(r.status, SolveStatus::Completed), "{:?} impacts {} theta {:e}", r.status, r.impacts, r.peak_rotation_rad);
            }
        }
    }
}

/// Damped case (ξ_fc = ξ_up = 0.05, σ = 0.5): the velocity-dependent criterion of eq 5.5,
/// `s·u(ω_n²H + g) + 2sHξω_n u̇ > gB`, evaluated on the exact damped free vibration from
/// `(0, v₀)`; `v₀` is scaled so that the maximum of the left side is `gB·(1 ∓ 1e-9)`.
#[test]
fn damped_velocity_dependent_threshold_is_exact() {
    let (wn, xi, sigma) = (10.0, 0.05, 0.5);
    let o = FlexibleOscillator::new(
        FlexibleOscillatorParameters::new(0.15, 1.0, wn, xi)
            .with_damping(xi, xi)
            .with_inerter(InerterConfiguration::Single { apparent_mass_ratio: sigma }),
    )
    .unwrap();
    let (b, h, g) = (o.half_width(), o.height(), GRAVITY);
    let we = wn / (1.0f64 + sigma).sqrt();
    let ze = xi / (1.0f64 + sigma).sqrt();
    let wd = we * (1.0 - ze * ze).sqrt();
    // Left side of the criterion for v₀ = 1 (s = +1).
    let f = |t: f64| {
        let e = (-ze * we * t).exp();
        let u = e * (wd * t).sin() / wd;
        let ud = e * ((wd * t).cos() - ze * we / wd * (wd * t).sin());
        u * (wn * wn * h + g) + 2.0 * h * xi * wn * ud
    };
    // Maximum over the first half period: scan, then golden section.
    let tmax = std::f64::consts::PI / wd;
    let n = 2000;
    let mut best = 0;
    for k in 0..=n {
        if f(tmax * k as f64 / n as f64) > f(tmax * best as f64 / n as f64) {
            best = k;
        }
    }
    let (mut lo, mut hi) = (tmax * (best.max(1) - 1) as f64 / n as f64, tmax * (best + 1) as f64 / n as f64);
    for _ in 0..200 {
        let m1 = lo + (hi - lo) * 0.381966;
        let m2 = lo + (hi - lo) * 0.618034;
        if f(m1) < f(m2) {
            lo = m1
        } else {
            hi = m2
        }
    }
    let fmax = f(0.5 * (lo + hi));
    for sign in [1.0, -1.0] {
        for factor in [1.0 - 1e-9, 1.0 + 1e-9] {
            let v0 = sign * g * b / fmax * factor;
            let r = run(o, v0);
            assert_eq!(r.uplifted, factor > 1.0, "sign={sign} factor={factor}");
            assert!(matches!(r.status, SolveStatus::Completed), "{:?}", r.status);
        }
    }
}
