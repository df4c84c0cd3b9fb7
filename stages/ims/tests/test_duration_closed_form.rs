//! Duration and energy measures against closed-form results.
//!
//! Sources: elementary integrals of sin, of constants and of linear ramps;
//! t_uni of a sine from the arcsin crossing times. Tolerances: 1e-12
//! (relative) where the input is exactly piecewise linear; otherwise the
//! stated O((ΩΔt)²) interpolation bound of the sampled sine.

mod common;

use rockfrag_ims::{
    arias_intensity, cav, compute, dimensionless_uniform_duration, significant_duration,
    uniform_duration, GroundMotion, ImSettings, SpectrumSettings, STANDARD_GRAVITY,
};
use std::f64::consts::PI;

fn sine(amp: f64, big_w: f64, cycles: usize, dt: f64) -> Vec<f64> {
    let dur = cycles as f64 * 2.0 * PI / big_w;
    let n = (dur / dt).round() as usize + 1;
    (0..n)
        .map(|i| amp * (big_w * i as f64 * dt).sin())
        .collect()
}

/// t_uni of A sin Ωt over N cycles: 2N(π − 2 arcsin(c/A))/Ω.
/// Tolerance: the chord interpolant differs from the sine by at most
/// δ = A(ΩΔt)²/8, shifting each of the 4N crossings by at most
/// δ/(AΩ√(1 − (c/A)²)); we allow twice the sum.
#[test]
fn uniform_duration_of_sine_matches_arcsin() {
    let (amp, big_w, cycles) = (3.0, 2.0 * PI / 1.6, 10);
    let dt = 1.6 / 1600.0; // exactly 1600 samples per cycle
    let a = sine(amp, big_w, cycles, dt);
    let gm = GroundMotion::new(&a, dt).unwrap();
    for &r in &[0.1, 0.5, 0.9] {
        let c = r * amp;
        let expected = 2.0 * cycles as f64 * (PI - 2.0 * r.asin()) / big_w;
        let delta = (big_w * dt).powi(2) / 8.0;
        let tol = 2.0 * 4.0 * cycles as f64 * delta / (big_w * (1.0 - r * r).sqrt());
        let got = uniform_duration(&gm, c).unwrap();
        assert!(
            (got - expected).abs() <= tol,
            "c/A={r}: {got} vs {expected} (tol {tol})"
        );
    }
    // Above the peak: zero.
    assert_eq!(uniform_duration(&gm, 1.01 * amp).unwrap(), 0.0);
}

/// Triangular pulses (exactly piecewise linear, crossings between samples):
/// t_uni = (1 − c/P)(t_rise + t_fall) exactly; sign-symmetric.
#[test]
fn uniform_duration_of_triangular_pulse_is_exact() {
    let dt = 0.01;
    let p = 2.0;
    let a: Vec<f64> = (0..150)
        .map(|i| match i {
            10..=47 => p * (i - 10) as f64 / 37.0,
            48..=97 => p * (97 - i) as f64 / 50.0,
            _ => 0.0,
        })
        .collect();
    let neg: Vec<f64> = a.iter().map(|x| -x).collect();
    for data in [&a, &neg] {
        let gm = GroundMotion::new(data, dt).unwrap();
        for &c in &[0.3, 1.0, 1.234_567, 1.999] {
            let expected = (1.0 - c / p) * (0.37 + 0.50);
            let got = uniform_duration(&gm, c).unwrap();
            assert!(
                common::rel(got, expected, 0.0) <= 1e-12,
                "c={c}: {got} vs {expected}"
            );
        }
        assert_eq!(uniform_duration(&gm, p).unwrap(), 0.0);
    }
    assert_eq!(dimensionless_uniform_duration(0.5, 2.0 * PI), PI);
}

/// Constant a = c over T: Ia = πc²T/(2g), CAV = |c|T, D5-95 = 0.9T,
/// t_uni(c/2) = T, t_uni(|c|) = 0 (strict exceedance). Tolerance 1e-12.
#[test]
fn constant_motion_closed_forms() {
    let (c, dt, n) = (-1.7, 0.005, 2001);
    let t = (n - 1) as f64 * dt;
    let a = vec![c; n];
    let gm = GroundMotion::new(&a, dt).unwrap();
    let ia = PI * c * c * t / (2.0 * STANDARD_GRAVITY);
    assert!(common::rel(arias_intensity(&gm), ia, 0.0) <= 1e-12);
    assert!(common::rel(cav(&gm), c.abs() * t, 0.0) <= 1e-12);
    let d = significant_duration(&gm, 0.05, 0.95).unwrap();
    assert!(
        common::rel(d, 0.9 * t, 0.0) <= 1e-12,
        "D5-95 {d} vs {}",
        0.9 * t
    );
    let d2 = significant_duration(&gm, 0.0, 1.0).unwrap();
    assert!(common::rel(d2, t, 0.0) <= 1e-12);
    assert!(common::rel(uniform_duration(&gm, 0.85).unwrap(), t, 0.0) <= 1e-12);
    assert_eq!(uniform_duration(&gm, 1.7).unwrap(), 0.0);
}

/// Constant-amplitude motion preceded and followed by silence: the 5 % and
/// 95 % points fall inside the strong phase, so D5-95 = 0.9 × its length.
#[test]
fn d5_95_of_constant_amplitude_burst() {
    let dt = 0.01;
    let mut a = vec![0.0; 100];
    a.extend(std::iter::repeat(3.0).take(1001)); // 10 s at 3 m/s² (+ ramps of 1 step)
    a.extend(vec![0.0; 100]);
    let gm = GroundMotion::new(&a, dt).unwrap();
    // Husid of the ramps: ∫ of (3s)² over one step = 3 dt each side; strong phase 9·10 = 90 (m²/s³).
    // Energy fractions: ramps are < 0.04 % each, so the 5 % and 95 % points lie on the plateau.
    let e_ramp = 9.0 * dt / 3.0;
    let total = 2.0 * e_ramp + 9.0 * 10.0;
    let t5 = 1.0 + (0.05 * total - e_ramp) / 9.0;
    let t95 = 1.0 + (0.95 * total - e_ramp) / 9.0;
    let d = significant_duration(&gm, 0.05, 0.95).unwrap();
    assert!(common::rel(d, t95 - t5, 0.0) <= 1e-12);
    assert!(common::rel(d, 0.9 * total / 9.0, 0.0) <= 1e-12);
}

/// Linear ramp a = t on [0, 1]: the Husid curve is t³/3, so
/// t(f) = f^{1/3} and D5-95 = 0.95^{1/3} − 0.05^{1/3}, with one interval or
/// many (shows the Husid curve is inverted exactly within intervals, not
/// linearly). Tolerance 1e-12.
#[test]
fn d5_95_of_ramp_inverts_the_cubic_exactly() {
    let expected = 0.95_f64.cbrt() - 0.05_f64.cbrt();
    for &n in &[1usize, 7, 100] {
        let dt = 1.0 / n as f64;
        let a: Vec<f64> = (0..=n).map(|i| i as f64 * dt).collect();
        let gm = GroundMotion::new(&a, dt).unwrap();
        let d = significant_duration(&gm, 0.05, 0.95).unwrap();
        assert!((d - expected).abs() <= 1e-12, "n={n}: {d} vs {expected}");
        let ia = PI / (2.0 * STANDARD_GRAVITY) / 3.0;
        assert!(common::rel(arias_intensity(&gm), ia, 0.0) <= 1e-12);
    }
}

/// Sine over N full cycles: Ia = π/(2g)·A²·T/2, CAV = 4NA/Ω.
/// Tolerance 1e-5 relative: the chord interpolant underestimates ∫a² by
/// ≈ (ΩΔt)²/6 and ∫|a| by ≈ (ΩΔt)²/12 (here ΩΔt = 3.9e-3 → 2.6e-6, 1.3e-6).
#[test]
fn arias_and_cav_of_sine() {
    let (amp, big_w, cycles) = (3.0, 2.0 * PI / 1.6, 10);
    let dt = 1.6 / 1600.0;
    let a = sine(amp, big_w, cycles, dt);
    let gm = GroundMotion::new(&a, dt).unwrap();
    let t = cycles as f64 * 1.6;
    let ia = PI / (2.0 * STANDARD_GRAVITY) * amp * amp * t / 2.0;
    let cav_exact = 4.0 * cycles as f64 * amp / big_w;
    assert!(common::rel(arias_intensity(&gm), ia, 0.0) <= 1e-5);
    assert!(common::rel(cav(&gm), cav_exact, 0.0) <= 1e-5);
    // D5-95 of a sine: H(t) = A²(t/2 − sin 2Ωt/(4Ω)) deviates from the linear
    // ramp by at most A²/(4Ω), i.e. by 1/(2Ω) s in time at each end.
    let d = significant_duration(&gm, 0.05, 0.95).unwrap();
    assert!((d - 0.9 * t).abs() <= 1.0 / big_w, "{d} vs {}", 0.9 * t);
}

/// Sign change inside an interval: [-1, 1] over 1 s has CAV = 0.5 exactly.
#[test]
fn cav_handles_sign_change_within_interval() {
    let a = [-1.0, 1.0, -3.0];
    let gm = GroundMotion::new(&a, 1.0).unwrap();
    // 0.25 + 0.25 for the first interval; (1 + 9)/(2·4) = 1.25 for the second.
    assert!((cav(&gm) - 1.75).abs() <= 1e-15);
}

/// `compute` bundles the individual measures (same values, same order).
#[test]
fn compute_bundles_all_measures() {
    let rec = common::load(common::RECORDS[0]);
    let gm = GroundMotion::new(&rec.accel, rec.dt).unwrap();
    let spec = SpectrumSettings::new(vec![0.0, 0.5, 1.0], 0.05).unwrap();
    let settings = ImSettings::new(vec![2.0, 0.5, 1.0], spec).unwrap();
    let im = compute(&gm, &settings);
    assert_eq!(im.t_uni.len(), 3);
    assert_eq!(im.t_uni[0], uniform_duration(&gm, 2.0).unwrap());
    assert_eq!(im.t_uni[1], uniform_duration(&gm, 0.5).unwrap());
    assert!(im.t_uni[1] >= im.t_uni[2] && im.t_uni[2] >= im.t_uni[0]);
    assert_eq!(im.arias, arias_intensity(&gm));
    assert_eq!(im.cav, cav(&gm));
    assert_eq!(im.spectrum.sa[0], im.pga);
    assert!(im.d5_95 > 0.0 && im.d5_95 < gm.duration());
}
