//! Property-based invariants on random piecewise-linear records
//! (64 cases each, to keep CI fast).
//!
//! * Linearity of the SDOF (source: linear ODE): Sa, Sd, PSV of k·a equal
//!   |k| times those of a; tolerance 1e-10 relative (round-off only).
//! * t_uni is non-increasing in the threshold and lies in [0, duration]
//!   (source: set inclusion {|a| > c2} ⊆ {|a| > c1} for c1 < c2); exact.
//! * CAV ≥ PGV ≥ 0 (|v(t)| = |∫a| ≤ ∫|a|) and Arias ≥ 0; 1e-12 slack.
//! * 0 ≤ D5-95 ≤ duration.

use proptest::prelude::*;
use rockfrag_ims::{
    arias_intensity, cav, peak_ground_motion, response_spectrum, significant_duration,
    uniform_duration, GroundMotion, SpectrumSettings,
};

fn record() -> impl Strategy<Value = (Vec<f64>, f64)> {
    (
        prop::collection::vec(-20.0_f64..20.0, 1..300),
        0.002_f64..0.05,
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn spectrum_is_linear_in_amplitude((a, dt) in record(), k in -5.0_f64..5.0, xi in 0.0_f64..0.5) {
        let scaled: Vec<f64> = a.iter().map(|x| k * x).collect();
        let g1 = GroundMotion::new(&a, dt).unwrap();
        let g2 = GroundMotion::new(&scaled, dt).unwrap();
        let settings = SpectrumSettings::new(vec![0.0, 0.01, 0.05, 0.2, 1.0, 3.0, 10.0], xi).unwrap();
        let s1 = response_spectrum(&g1, &settings);
        let s2 = response_spectrum(&g2, &settings);
        for i in 0..settings.periods().len() {
            let tol = 1e-10 * (k.abs() * s1.sa[i]).max(1e-300);
            prop_assert!((s2.sa[i] - k.abs() * s1.sa[i]).abs() <= tol, "Sa {} vs {}", s2.sa[i], k.abs() * s1.sa[i]);
            let tol = 1e-10 * (k.abs() * s1.sd[i]).max(1e-300);
            prop_assert!((s2.sd[i] - k.abs() * s1.sd[i]).abs() <= tol);
            let tol = 1e-10 * (k.abs() * s1.psv[i]).max(1e-300);
            prop_assert!((s2.psv[i] - k.abs() * s1.psv[i]).abs() <= tol);
        }
    }

    #[test]
    fn uniform_duration_non_increasing_in_threshold((a, dt) in record(), c1 in 0.001_f64..25.0, c2 in 0.001_f64..25.0) {
        let gm = GroundMotion::new(&a, dt).unwrap();
        let (lo, hi) = if c1 <= c2 { (c1, c2) } else { (c2, c1) };
        let t_lo = uniform_duration(&gm, lo).unwrap();
        let t_hi = uniform_duration(&gm, hi).unwrap();
        prop_assert!(t_lo >= t_hi, "t_uni({lo}) = {t_lo} < t_uni({hi}) = {t_hi}");
        prop_assert!(t_hi >= 0.0);
        prop_assert!(t_lo <= gm.duration() * (1.0 + 1e-12));
    }

    #[test]
    fn cav_arias_and_d5_95_are_well_behaved((a, dt) in record()) {
        let gm = GroundMotion::new(&a, dt).unwrap();
        let c = cav(&gm);
        let p = peak_ground_motion(&gm);
        prop_assert!(c >= 0.0);
        prop_assert!(c >= p.pgv * (1.0 - 1e-12) - 1e-12, "CAV {c} < PGV {}", p.pgv);
        prop_assert!(arias_intensity(&gm) >= 0.0);
        let d = significant_duration(&gm, 0.05, 0.95).unwrap();
        prop_assert!(d >= 0.0 && d <= gm.duration() * (1.0 + 1e-12));
    }
}
