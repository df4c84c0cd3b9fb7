//! EN 1998-1 Type 1 spectrum: closed-form plateau values and continuity at T_B, T_C, T_D.
use rockfrag_design::spectrum::PeriodRule;
use rockfrag_design::{DampingCorrection, ElasticSpectrum, GroundType, SpectrumType};
use std::f64::consts::PI;

const G: f64 = 9.81;

#[test]
fn plateau_and_zero_period_closed_form() {
    // Reference: EN 1998-1 eq 3.2-3.3, Table 3.2 (S, T_B, T_C, T_D); tolerance 1e-12 relative.
    for (ground, s) in [(GroundType::A, 1.0), (GroundType::B, 1.2), (GroundType::C, 1.15), (GroundType::D, 1.35), (GroundType::E, 1.4)] {
        let sp = ElasticSpectrum::new(0.4 * G, ground, SpectrumType::Type1, DampingCorrection::ThesisEq712).unwrap();
        let sh = sp.shape();
        let plateau = sp.acceleration(0.5 * (sh.period_b + sh.period_c), 0.05).unwrap();
        assert!((plateau / (0.4 * G * s * 2.5) - 1.0).abs() < 1e-12);
        assert!((sp.acceleration(0.0, 0.2).unwrap() / (0.4 * G * s) - 1.0).abs() < 1e-12);
    }
}

#[test]
fn continuity_at_corner_periods() {
    // Limit case: both branch formulas agree at T_B, T_C, T_D; tolerance 1e-7 relative over ±1e-10 s (slope × step ≲ 3e-9).
    for ground in [GroundType::A, GroundType::B, GroundType::C, GroundType::D, GroundType::E] {
        for kind in [SpectrumType::Type1, SpectrumType::Type2] {
            let sp = ElasticSpectrum::new(3.0, ground, kind, DampingCorrection::ThesisEq712).unwrap();
            let sh = sp.shape();
            for t in [sh.period_b, sh.period_c, sh.period_d] {
                for xi in [0.02, 0.05, 0.13] {
                    let a = sp.acceleration(t - 1e-10, xi).unwrap();
                    let b = sp.acceleration(t + 1e-10, xi).unwrap();
                    assert!((a / b - 1.0).abs() < 1e-7, "{ground:?} {kind:?} T={t}");
                }
            }
        }
    }
}

#[test]
fn damping_factor_formulas() {
    // Thesis eq 7.12 and EN 1998-1 eq 3.6, exact; both are 1 at 5 %.
    let th = ElasticSpectrum::new(1.0, GroundType::B, SpectrumType::Type1, DampingCorrection::ThesisEq712).unwrap();
    let ec = ElasticSpectrum::new(1.0, GroundType::B, SpectrumType::Type1, DampingCorrection::En1998).unwrap();
    assert!((th.damping_factor(0.05).unwrap() - 1.0).abs() < 1e-15);
    assert!((ec.damping_factor(0.05).unwrap() - 1.0).abs() < 1e-15);
    assert!((th.damping_factor(0.13).unwrap() - (0.07f64 / 0.15).sqrt()).abs() < 1e-15);
    assert_eq!(ec.damping_factor(0.5).unwrap(), 0.55); // lower bound
    assert!(th.damping_factor(-0.01).is_err());
}

#[test]
fn displacement_spectrum_and_inverse() {
    // S_De = S_e (T/2π)² (EN 1998-1 eq 3.7) and bisection inverse: round trip to 1e-9 s;
    // beyond the corner eq 7.24 is the linear continuation of the T_C–T_D branch.
    let sp = ElasticSpectrum::new(0.4 * G, GroundType::B, SpectrumType::Type1, DampingCorrection::ThesisEq712).unwrap();
    let t: f64 = 1.3;
    let sd = sp.displacement(t, 0.11).unwrap();
    assert!((sd - sp.acceleration(t, 0.11).unwrap() * (t / (2.0 * PI)).powi(2)).abs() < 1e-15);
    for t in [0.1, 0.3, 0.8, 1.7, 1.99] {
        let (te, rule) = sp.period_for_displacement(sp.displacement(t, 0.13).unwrap(), 0.13).unwrap();
        assert!((te - t).abs() < 1e-9 && rule == PeriodRule::Spectrum);
    }
    let corner = sp.corner_displacement(0.11).unwrap();
    let (te, rule) = sp.period_for_displacement(1.1 * corner, 0.11).unwrap();
    assert_eq!(rule, PeriodRule::CornerPeriod);
    assert!((te - 2.2).abs() < 1e-12);
    // constant displacement beyond T_D
    assert!((sp.displacement(3.0, 0.11).unwrap() / corner - 1.0).abs() < 1e-12);
}

/// EN 1998-1 eq 3.2–3.5 and 3.7 written out here: S_De(T) = S_e(T)·(T/2π)², with η given.
fn ec8_displacement(t: f64, ag: f64, s: f64, tb: f64, tc: f64, td: f64, eta: f64) -> f64 {
    let se = if t <= tb {
        ag * s * (1.0 + t / tb * (eta * 2.5 - 1.0))
    } else if t <= tc {
        ag * s * eta * 2.5
    } else if t <= td {
        ag * s * eta * 2.5 * (tc / t)
    } else {
        ag * s * eta * 2.5 * (tc * td / (t * t))
    };
    se * (t / (2.0 * PI)).powi(2)
}

#[test]
fn two_percent_displacement_spectrum_matches_en1998_formula() {
    // The §7.5 selection target: the 2 %-damped displacement design spectrum. Reference: EN 1998-1
    // eq 3.2–3.5, 3.7 above with Table 3.2 (ground B: S = 1.2, T_B = 0.15, T_C = 0.5, T_D = 2 s),
    // a_g = 0.4·9.81 m/s², and η for ξ = 0.02 from thesis eq 7.12, (0.07/(0.02 + 0.02))^½, or
    // EN 1998-1 eq 3.6, max((0.10/(0.05 + 0.02))^½, 0.55); tolerance 1e-12 relative over 0.1–2.5 s
    // and beyond T_D.
    let ag = 0.4 * G;
    for (correction, eta) in [(DampingCorrection::ThesisEq712, (0.07f64 / 0.04).sqrt()), (DampingCorrection::En1998, (0.10f64 / 0.07).sqrt().max(0.55))] {
        let sp = ElasticSpectrum::new(ag, GroundType::B, SpectrumType::Type1, correction).unwrap();
        for j in 0..=60 {
            let t = 0.05 * 80f64.powf(j as f64 / 60.0);
            let ours = sp.displacement(t, 0.02).unwrap();
            let reference = ec8_displacement(t, ag, 1.2, 0.15, 0.5, 2.0, eta);
            assert!((ours / reference - 1.0).abs() < 1e-12, "{correction:?} T = {t}: {ours} vs {reference}");
        }
    }
}
