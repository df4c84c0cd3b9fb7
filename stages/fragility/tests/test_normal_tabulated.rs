//! Φ and ln Φ against tabulated values.
//!
//! Source: 40-digit values from mpmath 1.3 (`mp.ncdf`, `mp.log(mp.ncdf)`),
//! which agree with Abramowitz & Stegun Table 26.1 where that table overlaps.
//! Tolerances: 1e-14 relative for Φ where Φ >= 1e-100 and 1e-13 below
//! (exp(−z²/2) carries a relative error ~ z²/2·ε), 1e-14 for
//! ln Φ (a few ulps of erfc / the Mills-ratio continued fraction), 1e-12
//! relative for ln Φ in the positive tail where it is ~ −Φ(−z).

#![allow(clippy::excessive_precision, clippy::approx_constant)] // reference values quoted as tabulated

use rockfrag_fragility::{inverse_mills_ratio, normal_cdf, normal_ln_cdf, normal_pdf};

const TABLE: &[(f64, f64, f64)] = &[
    (-38.0, 2.885_428_360_068_784_3e-316, -726.557_216_018_820_13),
    (-30.0, 4.906_713_927_148_187e-198, -454.321_243_956_343_2),
    (-20.0, 2.753_624_118_606_233_7e-89, -203.917_155_371_097_26),
    (-10.0, 7.619_853_024_160_526e-24, -53.231_285_150_512_47),
    (-5.0, 2.866_515_718_791_939e-7, -15.064_998_393_988_726),
    (-1.96, 0.024_997_895_148_220_436, -3.688_963_651_729_638_6),
    (-1.0, 0.158_655_253_931_457_05, -1.841_021_645_009_263_5),
    (-0.5, 0.308_537_538_725_986_9, -1.175_911_761_593_618_6),
    (0.0, 0.5, -0.693_147_180_559_945_3),
    (0.5, 0.691_462_461_274_013_1, -0.368_946_415_288_656_4),
    (1.0, 0.841_344_746_068_542_9, -0.172_753_779_023_449_9),
    (1.96, 0.975_002_104_851_779_6, -0.025_315_649_164_282_115),
    (5.0, 0.999_999_713_348_428_1, -2.866_516_129_637_636e-7),
    (8.0, 0.999_999_999_999_999_4, -6.220_960_574_271_786e-16),
    (10.0, 1.0, -7.619_853_024_160_526e-24),
];

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

#[test]
fn cdf_matches_table() {
    for &(z, p, _) in TABLE {
        let tol = if p >= 1e-100 { 1e-14 } else { 1e-13 };
        assert!(
            rel(normal_cdf(z), p) < tol,
            "Phi({z}) = {:e} vs {p:e}",
            normal_cdf(z)
        );
    }
}

#[test]
fn ln_cdf_matches_table() {
    for &(z, _, lp) in TABLE {
        let tol = if z > 0.0 { 1e-12 } else { 1e-14 };
        assert!(
            rel(normal_ln_cdf(z), lp) < tol,
            "lnPhi({z}) = {} vs {lp}",
            normal_ln_cdf(z)
        );
    }
}

#[test]
fn ln_cdf_far_tail_is_finite_and_accurate() {
    // Source: mpmath, ln Φ(−40) = −804.60844201375378817 (Φ underflows).
    assert!(rel(normal_ln_cdf(-40.0), -804.608_442_013_753_8) < 1e-14);
    // Continuity across the erfc / continued-fraction switches at |z| = 1.5:
    // the jump is below 1e-14 relative (d ln Φ/dz ≈ 1.9 at −1.5, ≈ 0.14 at 1.5).
    for z in [-1.5f64, 1.5] {
        let (a, b) = (normal_ln_cdf(z), normal_ln_cdf(z + z.signum() * 1e-12));
        assert!(((a - b) / a).abs() < 1e-11, "jump at {z}: {a} {b}");
        let (p, q) = (normal_cdf(z), normal_cdf(z + z.signum() * 1e-12));
        assert!(((p - q) / p).abs() < 1e-11, "jump at {z}: {p} {q}");
    }
    for z in [-1e3, -1e6, -1e100, 1e100] {
        assert!(normal_ln_cdf(z).is_finite(), "lnPhi({z})");
    }
    assert_eq!(normal_ln_cdf(40.0), 0.0);
}

#[test]
fn pdf_and_mills_ratio() {
    // φ(0) = 1/√(2π); λ(z) → −z as z → −∞ (mpmath:
    // φ/Φ at −40 = 40.024968847207264); λ(0) = 2φ(0).
    assert!(rel(normal_pdf(0.0), 0.398_942_280_401_432_7) < 1e-15);
    assert!(rel(inverse_mills_ratio(0.0), 2.0 * 0.398_942_280_401_432_7) < 1e-15);
    assert!(rel(inverse_mills_ratio(-40.0), 40.024_968_847_207_264) < 1e-12);
    assert!(inverse_mills_ratio(40.0) < 1e-300);
}
